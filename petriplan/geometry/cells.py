"""The :class:`Decomposition` data type: convex cells, their labels and their adjacency.

Every 2D decomposition method produces the same object, built by :func:`build_decomposition`
from a list of convex cell polygons; :class:`CellComplex` is what it shares with the 3D
:class:`~petriplan.geometry.prisms.Decomposition3D`.  Adjacency means a shared boundary of
positive length; for each adjacent pair the shared edge (its two end points) and its midpoint
are kept.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, ClassVar, Literal, Protocol

import numpy as np
import scipy.sparse as sp
import shapely
from shapely.geometry import Polygon

from petriplan.errors import InputError, InternalError

__all__ = [
    "CellComplex",
    "CellGraph",
    "Decomposition",
    "build_decomposition",
    "is_convex",
    "shared_edges",
    "check_cell_count",
    "DEFAULT_MAX_CELLS",
]

#: The largest decomposition made unless the caller raises ``max_cells``: a grid of 200,000
#: squares takes about 10 s and 1 GB to decompose and model; a mistyped cell size (1e-9) would
#: otherwise ask for billions of cells and hundreds of GB.
DEFAULT_MAX_CELLS = 200_000


def check_cell_count(
    method: str, n: int, max_cells: int | None, cell_size: float | None = None
) -> None:
    """Raise :class:`~petriplan.errors.InputError` when ``n`` cells exceed ``max_cells``
    (``None``: :data:`DEFAULT_MAX_CELLS`)."""
    limit = DEFAULT_MAX_CELLS if max_cells is None else int(max_cells)
    if n > limit:
        size = f" of side {cell_size:g}" if cell_size is not None else ""
        raise InputError(
            f"the {method} decomposition{size} would make about {n:,} cells; the limit is "
            f"{limit:,} (raise `max_cells` or use larger cells)",
            field="max_cells",
        )


class CellComplex(Protocol):
    """What a decomposition offers, in 2D (:class:`Decomposition`) and 3D
    (:class:`~petriplan.geometry.prisms.Decomposition3D`): convex cells (polygons or prisms),
    their region labels and their adjacency through shared edges (faces in 3D)."""

    @property
    def dim(self) -> int:
        """2 or 3."""
        ...

    @property
    def cells(self) -> Sequence[Any]:
        """The cells (shapely polygons, or :class:`~petriplan.scenario.Prism`)."""
        ...

    @property
    def n_cells(self) -> int: ...

    @property
    def n_edges(self) -> int: ...

    @property
    def centroids(self) -> np.ndarray:
        """``(n, dim)``."""
        ...

    @property
    def measures(self) -> np.ndarray:
        """Cell areas (2D) or volumes (3D), ``(n,)``."""
        ...

    @property
    def labels(self) -> np.ndarray:
        """``(n, n_regions)`` bool: ``labels[c, g]`` when cell ``c`` lies in region ``g``."""
        ...

    @property
    def region_names(self) -> tuple[str, ...]: ...

    @property
    def edges(self) -> np.ndarray:
        """``(m, 2)`` adjacent cell pairs ``(i, j)``, ``i < j``."""
        ...

    @property
    def edge_midpoints(self) -> np.ndarray:
        """``(m, dim)``: the midpoint of each shared edge (a face's centroid in 3D)."""
        ...

    @property
    def method(self) -> str: ...

    @property
    def parameters(self) -> dict[str, Any]: ...

    @property
    def scale(self) -> float:
        """The diameter of the cells' bounding box."""
        ...

    @property
    def adjacency(self) -> sp.csr_matrix: ...

    def edge_index(self, a: int, b: int) -> int: ...

    def locate(self, points: np.ndarray) -> np.ndarray: ...

    def boundary_distance(self, cell: int, point: Any) -> float: ...

    def cells_in_region(self, name: str) -> np.ndarray: ...


class CellGraph:
    """Adjacency helpers shared by the 2D and 3D decompositions (needs ``edges``, ``n_cells``)."""

    edges: np.ndarray

    @property
    def n_cells(self) -> int:
        """The number of cells (given by each decomposition)."""
        raise NotImplementedError

    @property
    def n_edges(self) -> int:
        return int(self.edges.shape[0])

    @cached_property
    def adjacency(self) -> sp.csr_matrix:
        """Symmetric cell adjacency, entry = 1 + index of the shared edge (face in 3D)."""
        n = self.n_cells
        i, j = self.edges[:, 0], self.edges[:, 1]
        e = np.arange(self.n_edges) + 1
        return sp.csr_matrix(
            (np.concatenate([e, e]), (np.concatenate([i, j]), np.concatenate([j, i]))),
            shape=(n, n),
        )

    def edge_index(self, a: int, b: int) -> int:
        """Index of the shared edge of adjacent cells ``a`` and ``b`` (KeyError otherwise)."""
        k = int(self.adjacency[a, b])
        if k == 0:
            raise KeyError(f"cells {a} and {b} are not adjacent")
        return k - 1


@dataclass(frozen=True, eq=False)
class Decomposition(CellGraph):
    """A 2D decomposition: convex cells covering the free space, each wholly inside or outside
    every region (a :class:`CellComplex`).

    Attributes
    ----------
    cells:
        the cell polygons (convex), index = place number of the Petri net.
    centroids: (n, 2)
    areas: (n,)
    labels: (n, n_regions) bool
        ``labels[c, g]`` is True when cell ``c`` lies inside region ``g``.
    region_names:
        the region order of ``labels``' columns.
    edges: (m, 2) int
        adjacent cell pairs ``(i, j)`` with ``i < j``.
    edge_segments: (m, 2, 2)
        the end points of the shared edge of each pair.
    edge_midpoints: (m, 2)
    method, parameters:
        what made it (recorded in plans).
    """

    cells: tuple[Polygon, ...]
    centroids: np.ndarray
    areas: np.ndarray
    labels: np.ndarray
    region_names: tuple[str, ...]
    edges: np.ndarray
    edge_segments: np.ndarray
    edge_midpoints: np.ndarray
    method: str
    parameters: dict[str, Any] = field(default_factory=dict)

    dim: ClassVar[Literal[2]] = 2

    @property
    def n_cells(self) -> int:
        return len(self.cells)

    @property
    def measures(self) -> np.ndarray:
        """Cell areas (the 3D decomposition gives volumes)."""
        return self.areas

    @cached_property
    def _tree(self) -> shapely.STRtree:
        return shapely.STRtree(list(self.cells))

    def boundary_distance(self, cell: int, point: Any) -> float:
        """Distance from ``point`` (inside ``cell``) to the cell's boundary."""
        return float(self.cells[cell].exterior.distance(shapely.Point(point)))

    def locate(self, points: np.ndarray) -> np.ndarray:
        """The cell containing each point (the lowest index on shared boundaries), -1 if none."""
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        out = np.full(len(pts), -1, dtype=np.int64)
        if len(pts) == 0:
            return out
        geoms = shapely.points(pts)
        pi, ci = self._tree.query(geoms, predicate="intersects")
        if len(pi):
            order = np.lexsort((ci, pi))
            pi, ci = pi[order], ci[order]
            first = np.r_[True, pi[1:] != pi[:-1]]
            out[pi[first]] = ci[first]
        missing = np.flatnonzero(out < 0)
        if len(missing):  # points a hair outside (round-off): take the nearest cell within tol
            tol = 1e-9 * self.scale
            for k in missing:
                idx = self._tree.query_nearest(geoms[k], max_distance=tol)
                if len(idx):
                    out[k] = int(np.min(idx))
        return out

    @cached_property
    def scale(self) -> float:
        """The diameter of the cells' bounding box."""
        b = shapely.total_bounds(list(self.cells))
        return float(math.hypot(b[2] - b[0], b[3] - b[1]))

    def cells_in_region(self, name: str) -> np.ndarray:
        """The indices of the cells inside region ``name``."""
        g = self.region_names.index(name)
        return np.flatnonzero(self.labels[:, g])


def is_convex(poly: Polygon, rel_tol: float = 1e-9) -> bool:
    """True when ``poly`` has no holes and equals its convex hull (up to round-off)."""
    if len(poly.interiors):
        return False
    hull = poly.convex_hull.area
    return hull - poly.area <= rel_tol * max(hull, 1e-300)


def build_decomposition(
    cells: Sequence[Polygon],
    region_names: Sequence[str],
    region_polygons: Sequence[Polygon],
    method: str,
    parameters: dict[str, Any] | None = None,
) -> Decomposition:
    """Label ``cells`` and find their adjacency.  ``cells`` must be convex with disjoint interiors,
    each wholly inside or outside every region (the decomposition methods guarantee it)."""
    cell_arr = np.array(list(cells), dtype=object)
    n = len(cell_arr)
    if n == 0:
        raise InternalError(f"the {method} decomposition made no cells")
    cell_arr = shapely.simplify(cell_arr, 0.0)  # drop collinear vertices; geometry unchanged
    centroids = shapely.get_coordinates(shapely.centroid(cell_arr)).reshape(n, 2)
    areas = shapely.area(cell_arr)
    labels = np.zeros((n, len(region_names)), dtype=bool)
    for g, poly in enumerate(region_polygons):
        shapely.prepare(poly)
        labels[:, g] = shapely.contains_xy(poly, centroids[:, 0], centroids[:, 1])

    b = shapely.total_bounds(cell_arr)
    scale = float(math.hypot(b[2] - b[0], b[3] - b[1]))
    edges, segments = shared_edges(cell_arr, scale)
    midpoints = segments.mean(axis=1) if len(segments) else np.zeros((0, 2))
    for arr in (centroids, areas, labels, edges, segments, midpoints):
        arr.setflags(write=False)
    return Decomposition(
        cells=tuple(cell_arr),
        centroids=centroids,
        areas=areas,
        labels=labels,
        region_names=tuple(region_names),
        edges=edges,
        edge_segments=segments,
        edge_midpoints=midpoints,
        method=method,
        parameters=dict(parameters or {}),
    )


def shared_edges(cells: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Pairs of cells whose boundaries share a segment of positive length, and that segment."""
    tree = shapely.STRtree(cells)
    grid = 1e-10 * scale
    # candidates within round-off of each other: two cells whose common side was computed in
    # two ways may be 1e-16 apart and still share it
    a, b = tree.query(cells, predicate="dwithin", distance=grid)
    keep = a < b
    a, b = a[keep], b[keep]
    if len(a) == 0:
        return np.zeros((0, 2), dtype=np.int64), np.zeros((0, 2, 2))
    boundaries = shapely.boundary(cells)
    shared = shapely.intersection(boundaries[a], boundaries[b], grid_size=grid)
    length = shapely.length(shared)
    ok = length > 1e-8 * scale
    a, b, shared = a[ok], b[ok], shared[ok]
    segs = np.empty((len(a), 2, 2))
    for k, geom in enumerate(shared):
        pts = shapely.get_coordinates(geom)
        # the shared boundary of two convex cells is one segment: take its extreme points
        d = pts[np.argmax(np.linalg.norm(pts - pts[0], axis=1))]
        e = pts[np.argmax(np.linalg.norm(pts - d, axis=1))]
        segs[k] = (d, e)
    order = np.lexsort((b, a))
    edges = np.stack([a, b], axis=1)[order].astype(np.int64)
    return edges, segs[order]
