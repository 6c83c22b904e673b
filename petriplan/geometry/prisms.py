"""3D decomposition into vertical prisms: a 2D decomposition of every footprint times altitude
layers cut at every obstacle and region z bound.

The altitude axis is cut at every z bound of the (inflated) obstacles and the regions; inside one
layer the set of obstacles and regions present is constant, and the layer's free footprint is
decomposed in 2D (triangular or rectangular) with the regions present as labels.  A cell is a 2D
cell times its layer: convex, and wholly inside or outside every region.

Adjacency is a shared face of positive area: *lateral* faces (a shared 2D edge times the layer
height) inside a layer, and *vertical* faces (the overlap of two footprints) between consecutive
layers.  Waypoints go through face centroids.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any, ClassVar, Literal, NamedTuple

import numpy as np
import shapely
from shapely.geometry import Point, Polygon

from petriplan.errors import InputError, InternalError
from petriplan.geometry.cells import CellGraph, Decomposition, build_decomposition, check_cell_count
from petriplan.geometry.connectivity import check_connected, free_components_layers
from petriplan.geometry.rectangular import rectangular_cells
from petriplan.geometry.triangular import triangular_cells
from petriplan.scenario.shapes3d import Prism

if TYPE_CHECKING:
    from petriplan.scenario import Scenario3D

__all__ = ["Decomposition3D", "prism_decomposition"]


@dataclass(frozen=True, eq=False)
class Decomposition3D(CellGraph):
    """A 3D decomposition: convex prisms covering the planning free space, layer by layer,
    each wholly inside or outside every region (a :class:`~petriplan.geometry.CellComplex`).

    Attributes
    ----------
    cells
        The prisms, index = place number of the Petri net; layer by layer, bottom up.
    centroids, volumes, labels, region_names, edges
        As in :class:`~petriplan.geometry.Decomposition` (``centroids`` is ``(n, 3)``).
    edge_midpoints
        ``(m, 3)``: the centroid of each shared face.
    face_areas, face_vertical
        ``(m,)``: each face's area, and whether it lies between two layers.
    layers, layer_offsets
        ``(L + 1,)``: the z cuts, and the first cell index of every layer.
    layer_cells
        Every layer's 2D decomposition (None for a layer with no room).
    method, parameters
        What made it (recorded in plans).
    """

    cells: tuple[Prism, ...]
    centroids: np.ndarray  # (n, 3)
    volumes: np.ndarray  # (n,)
    labels: np.ndarray  # (n, n_regions) bool
    region_names: tuple[str, ...]
    edges: np.ndarray  # (m, 2)
    edge_midpoints: np.ndarray  # (m, 3) face centroids
    face_areas: np.ndarray  # (m,)
    face_vertical: np.ndarray  # (m,) bool: True for a face between two layers
    layers: np.ndarray  # (L + 1,) z cuts
    layer_cells: tuple[Decomposition | None, ...]  # every layer's 2D one (None: no room)
    layer_offsets: np.ndarray  # (L + 1,) first cell index of every layer
    method: str
    parameters: dict[str, Any] = field(default_factory=dict)

    dim: ClassVar[Literal[3]] = 3

    @property
    def n_cells(self) -> int:
        return len(self.cells)

    @property
    def measures(self) -> np.ndarray:
        """The cell volumes."""
        return self.volumes

    @property
    def layer_of(self) -> np.ndarray:
        """``(n,)``: the layer of every cell."""
        return np.searchsorted(self.layer_offsets, np.arange(self.n_cells), side="right") - 1

    @cached_property
    def scale(self) -> float:
        """The diameter of the cells' bounding box."""
        x0, y0, x1, y1 = shapely.total_bounds([c.footprint for c in self.cells])
        z0, z1 = float(self.layers[0]), float(self.layers[-1])
        return float(math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2))

    def locate(self, points: np.ndarray) -> np.ndarray:
        """The cell containing each point (n, 3); on a shared boundary the lowest index, -1 if
        none."""
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        out = np.full(len(pts), -1, dtype=np.int64)
        z = self.layers
        tol = 1e-9 * self.scale
        for j, dec in enumerate(self.layer_cells):
            inside = (pts[:, 2] >= z[j] - tol) & (pts[:, 2] <= z[j + 1] + tol) & (out < 0)
            if not inside.any() or dec is None:
                continue
            found = dec.locate(pts[inside, :2])
            ids = np.where(found >= 0, found + self.layer_offsets[j], -1)
            out[np.flatnonzero(inside)] = ids
        return out

    def boundary_distance(self, cell: int, point: Any) -> float:
        """Distance from ``point`` (inside ``cell``) to the prism's boundary."""
        pr = self.cells[cell]
        p = np.asarray(point, dtype=float)
        d2 = pr.footprint.exterior.distance(Point(float(p[0]), float(p[1])))
        return float(min(d2, p[2] - pr.zmin, pr.zmax - p[2]))

    def cells_in_region(self, name: str) -> np.ndarray:
        """The indices of the cells inside region ``name``."""
        return np.flatnonzero(self.labels[:, self.region_names.index(name)])


def _cuts(values: list[float], lo: float, hi: float, tol: float) -> np.ndarray:
    v = np.unique(np.clip(np.asarray(values + [lo, hi], dtype=float), lo, hi))
    keep = np.r_[True, np.diff(v) > tol]
    v = v[keep]
    v[-1] = hi
    return v


class _Stack(NamedTuple):
    """The planning workspace cut into altitude layers."""

    footprint: Polygon  # the shrunk workspace's footprint
    obstacles: list[Prism]  # the inflated obstacles that reach into the workspace
    regions: tuple[Prism, ...]
    layers: np.ndarray  # (L + 1,) z cuts


class _Layer(NamedTuple):
    """One layer's 2D decomposition and the regions present in it."""

    dec: Decomposition
    free: Any  # the free footprint
    active: np.ndarray  # (n_regions,) bool: the regions present in the layer


@dataclass
class _Faces:
    """The shared faces found so far, in the order found."""

    pairs: list[tuple[int, int]] = field(default_factory=list)
    mids: list[list[float]] = field(default_factory=list)
    areas: list[float] = field(default_factory=list)
    vertical: list[bool] = field(default_factory=list)

    def add(self, a: int, b: int, mid: list[float], area: float, vertical: bool) -> None:
        self.pairs.append((a, b))
        self.mids.append(mid)
        self.areas.append(area)
        self.vertical.append(vertical)


def prism_decomposition(
    scenario: Scenario3D,
    method: str = "triangular",
    cell_size: float | None = None,
    *,
    max_cells: int | None = None,
) -> Decomposition3D:
    """Decompose a :class:`~petriplan.scenario.Scenario3D` for planning (obstacles inflated by
    ``robot_radius + margin``, the workspace shrunk by it).

    Every altitude layer gets its own 2D decomposition of its free footprint (the workspace
    minus the obstacles present in that layer, with the regions present as labels), so a layer
    has only the cells it needs.  Cells of consecutive layers whose footprints overlap with
    positive area share the (convex) overlap as a vertical face.

    Raises
    ------
    InputError
        For a footprint method other than ``triangular`` and ``rectangular``, or too many cells.
    """
    if method not in ("triangular", "rectangular"):
        raise InputError(
            f"unknown footprint decomposition {method!r} (choose triangular or rectangular)",
            field="decomposition",
        )
    stack = _stack(scenario)
    names = tuple(scenario.region_names)
    L = len(stack.layers) - 1
    cells: list[Prism] = []
    centroids: list[list[float]] = []
    volumes: list[float] = []
    labels: list[np.ndarray] = []
    layer_decs: list[Decomposition | None] = []
    footprints: list[Any] = []  # each layer's free footprint, for the connectivity check
    offsets = [0]
    faces = _Faces()
    for j in range(L):
        z0, z1 = float(stack.layers[j]), float(stack.layers[j + 1])
        zm = 0.5 * (z0 + z1)
        layer = _layer(stack, j, names, method, cell_size, max_cells)
        if layer is None:
            footprints.append(None)
            layer_decs.append(None)
            offsets.append(offsets[-1])
            continue
        dec = layer.dec
        footprints.append(layer.free)
        layer_decs.append(dec)
        base = offsets[-1]
        check_cell_count(f"prism-{method}", base + dec.n_cells, max_cells, cell_size)
        for c in range(dec.n_cells):
            cells.append(Prism(dec.cells[c], z0, z1))
            centroids.append([*dec.centroids[c], zm])
            volumes.append(dec.areas[c] * (z1 - z0))
            labels.append(dec.labels[c] & layer.active)
        for e, (a, b) in enumerate(dec.edges):
            seg = dec.edge_segments[e]
            area = float(np.linalg.norm(seg[1] - seg[0])) * (z1 - z0)
            faces.add(base + a, base + b, [*dec.edge_midpoints[e], zm], area, False)
        offsets.append(base + dec.n_cells)
    _vertical_faces(faces, layer_decs, offsets, stack)
    n = len(cells)
    edges = np.array(faces.pairs, dtype=np.int64).reshape(-1, 2)
    edges = np.sort(edges, axis=1)
    order = np.lexsort((edges[:, 1], edges[:, 0])) if len(edges) else np.zeros(0, dtype=np.int64)
    edges = edges[order]
    arrays = dict(
        centroids=np.array(centroids, dtype=float).reshape(n, 3),
        volumes=np.array(volumes, dtype=float),
        labels=np.array(labels, dtype=bool).reshape(n, len(stack.regions)),
        edges=edges,
        edge_midpoints=np.array(faces.mids, dtype=float).reshape(-1, 3)[order],
        face_areas=np.array(faces.areas, dtype=float)[order],
        face_vertical=np.array(faces.vertical, dtype=bool)[order],
        layers=stack.layers,
        layer_offsets=np.array(offsets, dtype=np.int64),
    )
    for arr in arrays.values():
        arr.setflags(write=False)
    check_connected(
        f"prism-{method}",
        n,
        edges,
        free_components_layers(footprints, 1e-12 * stack.footprint.area),
    )
    return Decomposition3D(
        cells=tuple(cells),
        region_names=names,
        layer_cells=tuple(layer_decs),
        method=f"prism-{method}",
        parameters={"cell_size": cell_size, "layers": L, "clearance_m": scenario.clearance},
        **arrays,
    )


def _stack(scenario: Scenario3D) -> _Stack:
    """The workspace shrunk and the obstacles grown by the clearance, cut at every z bound of
    the obstacles and the regions."""
    ws, obstacles = scenario.inflated(scenario.clearance)
    if ws.is_empty:
        raise InternalError(
            "no room left in the workspace (the scenario's loader checks that a start fits)"
        )
    ws_fp = ws.footprint
    obs = [o for o in obstacles if o.zmax > ws.zmin and o.zmin < ws.zmax]
    regs = scenario.region_prisms
    scale = math.sqrt(ws_fp.length**2 + (ws.zmax - ws.zmin) ** 2)
    zs = [o.zmin for o in obs] + [o.zmax for o in obs]
    zs += [r.zmin for r in regs] + [r.zmax for r in regs]
    return _Stack(ws_fp, obs, regs, _cuts(zs, ws.zmin, ws.zmax, 1e-9 * scale))


def _layer(
    stack: _Stack,
    j: int,
    names: tuple[str, ...],
    method: str,
    cell_size: float | None,
    max_cells: int | None,
) -> _Layer | None:
    """The 2D decomposition of layer ``j``'s free footprint (None: no room in the layer)."""
    ws_fp = stack.footprint
    zm = 0.5 * (float(stack.layers[j]) + float(stack.layers[j + 1]))
    active_o = [o.footprint for o in stack.obstacles if o.zmin < zm < o.zmax]
    free = ws_fp.difference(shapely.union_all(active_o)) if active_o else ws_fp
    active = np.array([r.zmin < zm < r.zmax for r in stack.regions], dtype=bool)
    fps = [
        r.footprint.intersection(ws_fp) if a else Polygon()
        for r, a in zip(stack.regions, active, strict=True)
    ]
    if free.is_empty or free.area <= 1e-14 * ws_fp.area:
        return None
    used = [f for f in fps if not f.is_empty]
    if method == "triangular":
        c2 = triangular_cells(ws_fp, active_o, used, free)
    else:
        c2 = rectangular_cells(
            ws_fp, active_o, used, free, cell_size=cell_size, max_cells=max_cells
        )
    dec = build_decomposition(c2, names, fps, method=method, parameters={"cell_size": cell_size})
    return _Layer(dec, free, active)


def _vertical_faces(
    faces: _Faces, layer_decs: list[Decomposition | None], offsets: list[int], stack: _Stack
) -> None:
    """Add the faces between consecutive layers: positive-area overlaps of footprints."""
    for j in range(len(layer_decs) - 1):
        lo, hi = layer_decs[j], layer_decs[j + 1]
        if lo is None or hi is None:
            continue
        a_cells = np.array(lo.cells, dtype=object)
        b_cells = np.array(hi.cells, dtype=object)
        ai, bi = shapely.STRtree(b_cells).query(a_cells, predicate="intersects")
        if not len(ai):
            continue
        # swap: query returns (input index, tree index)
        over = shapely.intersection(a_cells[ai], b_cells[bi])
        area = shapely.area(over)
        ok = area > 1e-12 * stack.footprint.area
        cent = shapely.get_coordinates(shapely.centroid(over[ok]))
        z = float(stack.layers[j + 1])
        for a, b, ar, c in zip(ai[ok], bi[ok], area[ok], cent, strict=True):
            faces.add(offsets[j] + a, offsets[j + 1] + b, [c[0], c[1], z], float(ar), True)
