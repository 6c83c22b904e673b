"""Scenarios: the workspace, obstacles, named regions of interest, robot starts and a mission.

A scenario file is YAML or JSON with one structure (2D form)::

    name: example
    workspace: [0, 0, 10, 10]     # [xmin, ymin, xmax, ymax], or a polygon [[x, y], ...]
    obstacles:                    # optional: polygons, or {box: [xmin, ymin, xmax, ymax]}
      - [[4, 4], [6, 4], [6, 6], [4, 6]]
    regions:                      # named regions of interest; they may overlap each other
      Y1: [[1, 7], [3, 7], [3, 9], [1, 9]]
    robots:                       # start positions, one per robot
      - [0.5, 0.5]
    spec: "Y1 & !Y2 & final(Y3)"  # optional Boolean mission
    decomposition:                # optional default decomposition
      method: triangular          # triangular | rectangular | trapezoidal | polytopal | grid
      cell_size: 1.0              # rectangular: largest cell side; grid: the squares' side
    robot_radius: 0.2             # optional, default 0: planning keeps the robots' centres this
                                  # far from obstacles and walls (obstacles grown, workspace shrunk)

Everything is validated on load; a problem raises :class:`~petriplan.errors.ScenarioError`
naming the file, the line (YAML), the field and what is wrong.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry import LinearRing, Polygon, box

from petriplan.errors import ScenarioError, SpecError
from petriplan.files.documents import Lines as _Lines
from petriplan.files.documents import load_document, read_document
from petriplan.spec.boolean import KEYWORDS, NAME_PATTERN, Formula, parse

__all__ = [
    "Scenario",
    "ScenarioBase",
    "DecompositionOptions",
    "load_scenario",
    "scenario_from_dict",
    "DECOMPOSITION_METHODS",
    "MAX_COORDINATE",
    "START_EDGE_BAND",
]

DECOMPOSITION_METHODS = ("triangular", "rectangular", "trapezoidal", "polytopal", "grid")
TOP_KEYS = (
    "name",
    "workspace",
    "obstacles",
    "regions",
    "robots",
    "spec",
    "decomposition",
    "robot_radius",
)
_DECOMP_KEYS = ("method", "cell_size")
#: the largest magnitude of a number in a scenario (coordinates, sizes, radii).  Geometry is in
#: double precision with tolerances relative to the workspace size: at 1e9 a coordinate still
#: resolves 1e-7 (a tenth of a micrometre in metres), areas (1e18) and the products of the
#: decompositions and the MILP's costs stay far from overflow (1e308), which is what a number
#: near 1e308 hits; no workspace of ground or aerial robots comes near a million kilometres.
MAX_COORDINATE = 1e9
#: a start closer than this (x the workspace's diameter) to a region's boundary is refused: the
#: verifier observes a region in its interior shrunk by 1e-9 x the diameter, while the planner
#: puts the robot in a cell on one side, so the two would read the start differently
START_EDGE_BAND = 1e-7


@dataclass(frozen=True)
class DecompositionOptions:
    """How to split the free space into convex cells."""

    method: str = "triangular"
    #: rectangular only: no cell side longer than this (``None``: only the boundaries' grid).
    cell_size: float | None = None

    def __post_init__(self) -> None:
        if self.method not in DECOMPOSITION_METHODS:
            raise ScenarioError(
                f"unknown decomposition method '{self.method}' "
                f"(choose one of {', '.join(DECOMPOSITION_METHODS)})",
                field="decomposition.method",
            )
        if self.cell_size is not None and not (
            math.isfinite(self.cell_size) and self.cell_size > 0
        ):
            raise ScenarioError(
                f"cell_size must be a positive number, not {self.cell_size}",
                field="decomposition.cell_size",
            )


class ScenarioBase:
    """What 2D and 3D scenarios share: the team size and parsing missions against the
    scenario's region names."""

    robots: np.ndarray
    spec: str | None
    source: str
    region_names: tuple[str, ...]

    @property
    def n_robots(self) -> int:
        return int(self.robots.shape[0])

    def parse_spec(self, text: str | None = None, *, source: str | None = None) -> Formula:
        """Parse ``text`` (default: the scenario's own spec) against this scenario's regions."""
        if text is None:
            if self.spec is None:
                raise ScenarioError(
                    "the scenario has no 'spec' and none was given (use --spec)",
                    source=self.source,
                    field="spec",
                )
            return parse(self.spec, self.region_names, source=self.source, field="spec")
        return parse(text, self.region_names, source=source or "--spec")


@dataclass(frozen=True)
class Scenario(ScenarioBase):
    """A validated 2D planning problem.  Geometry is held as shapely polygons."""

    name: str
    workspace: Polygon
    obstacles: tuple[Polygon, ...]
    region_names: tuple[str, ...]
    region_polygons: tuple[Polygon, ...]
    robots: np.ndarray  # (N, 2), read-only
    spec: str | None = None
    decomposition: DecompositionOptions | None = None
    source: str = "<scenario>"
    warnings: tuple[str, ...] = field(default=())
    #: the robots' radius: planning keeps their centres this far from obstacles and walls
    robot_radius: float = 0.0

    dim = 2

    @property
    def regions(self) -> dict[str, Polygon]:
        return dict(zip(self.region_names, self.region_polygons, strict=True))

    @cached_property
    def obstacle_union(self):
        if not self.obstacles:
            return Polygon()
        return shapely.union_all(self.obstacles)

    @cached_property
    def free_space(self):
        """Workspace minus obstacles: a (Multi)Polygon, closed (obstacle boundaries are free)."""
        if not self.obstacles:
            return self.workspace
        return self.workspace.difference(self.obstacle_union)

    @cached_property
    def scale(self) -> float:
        """The workspace diameter: the length unit that tolerances are relative to."""
        xmin, ymin, xmax, ymax = self.workspace.bounds
        return float(math.hypot(xmax - xmin, ymax - ymin))

    def inflated(self, clearance: float):
        """(the workspace shrunk by ``clearance``, the obstacles grown by it): mitred, so boxes
        stay boxes; grown obstacles that overlap are merged.  The workspace may come apart
        (a (Multi)Polygon) or vanish (empty)."""
        if clearance == 0:
            return self.workspace, self.obstacles
        ws = self.workspace.buffer(-clearance, join_style="mitre", mitre_limit=10.0)
        if ws.is_empty or not self.obstacles:
            return ws, ()
        grown = shapely.union_all(
            [o.buffer(clearance, join_style="mitre", mitre_limit=10.0) for o in self.obstacles]
        )
        parts = shapely.get_parts(shapely.intersection(grown, ws))
        return ws, tuple(
            shapely.normalize(p) for p in parts if p.geom_type == "Polygon" and p.area > 0
        )

    def for_planning(self, radius: float | None = None) -> Scenario:
        """The scenario that planning decomposes: obstacles grown and the workspace shrunk by
        ``radius`` (default: ``robot_radius``), with ``robot_radius`` 0.  Radius 0 gives the
        scenario itself.  Raises :class:`ScenarioError` when a start is closer than the radius
        to an obstacle or a wall, or nothing is left of the free space."""
        r = self.robot_radius if radius is None else float(radius)
        if not (math.isfinite(r) and r >= 0):
            raise ScenarioError(f"the robot radius must be >= 0, not {r}", field="robot_radius")
        if r == 0:
            return self
        if r >= self.scale:  # no room at all; spares shapely a buffer that overflows near 1e308
            free = Polygon()
        else:
            ws, obstacles = self.inflated(r)
            free = ws.difference(shapely.union_all(obstacles)) if obstacles else ws
        if free.is_empty or free.area <= 1e-12 * self.scale**2:
            raise ScenarioError(
                f"a robot radius of {r:g} leaves no free space",
                source=self.source,
                field="robot_radius",
            )
        tol = 1e-9 * self.scale
        ok = shapely.covers(
            free.buffer(tol, join_style="mitre"), shapely.points(np.asarray(self.robots))
        )
        for i in np.flatnonzero(~ok):
            x, y = self.robots[i]
            raise ScenarioError(
                f"the start ({x:g}, {y:g}) is closer than the robot radius {r:g} to an "
                "obstacle or the workspace boundary",
                source=self.source,
                field=f"robots[{i}]",
            )
        return Scenario(
            name=self.name,
            workspace=ws,
            obstacles=obstacles,
            region_names=self.region_names,
            region_polygons=self.region_polygons,
            robots=self.robots,
            spec=self.spec,
            decomposition=self.decomposition,
            source=self.source,
            warnings=self.warnings,
            robot_radius=0.0,
        )


# --------------------------------------------------------------------------------------------
# Loading


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    """Load and validate a scenario file (``.yaml``/``.yml``/``.json``) through the bounded
    reader :func:`petriplan.files.documents.read_document` (size, depth, aliases, duplicate
    keys)."""
    data, lines = read_document(path, error=ScenarioError)
    return scenario_from_dict(data, source=str(path), _lines=lines, default_name=Path(path).stem)


def _load_yaml(text: str, source: str):
    """``(data, lines)`` of a YAML scenario text (bounded; raises :class:`ScenarioError`)."""
    return load_document(text, source, kind="yaml", error=ScenarioError)


class _Checker:
    """Validation helpers that know the file name and the line of every field."""

    def __init__(self, source: str, lines: _Lines):
        self.source = source
        self.lines = lines

    def error(self, field: str, message: str) -> ScenarioError:
        return ScenarioError(message, source=self.source, field=field, line=self.lines.get(field))

    def number(self, value: Any, field: str) -> float:
        """A finite number of magnitude at most :data:`MAX_COORDINATE`."""
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(field, f"expected a number, found {describe(value)}")
        if isinstance(value, float) and not math.isfinite(value):
            raise self.error(field, f"expected a finite number, found {value}")
        if abs(value) > MAX_COORDINATE:
            shown = (
                f"{value:.6g}"
                if isinstance(value, float)
                else f"a {len(str(abs(value)))}-digit number"
            )
            raise self.error(
                field,
                f"{shown} is out of range: numbers in a scenario lie within "
                f"+-{_short(MAX_COORDINATE)} (petriplan's coordinate bound)",
            )
        return float(value)

    def optional_nonnegative(self, data: Mapping[str, Any], field: str, default: float) -> float:
        """``data[field]`` as a number >= 0, or ``default`` when the key is absent."""
        if field not in data:
            return default
        v = self.number(data[field], field)
        if v < 0:
            raise self.error(field, f"must be >= 0, found {v:g}")
        return v

    def point(self, value: Any, field: str, dim: int = 2) -> tuple[float, ...]:
        if not isinstance(value, list | tuple) or len(value) != dim:
            raise self.error(field, f"expected a point [x, y], found {describe(value)}")
        return tuple(self.number(v, f"{field}[{i}]") for i, v in enumerate(value))

    def polygon(self, value: Any, field: str) -> Polygon:
        """A simple, non-degenerate polygon from ``[[x, y], ...]`` or ``{box: [...]}``."""
        if isinstance(value, Mapping):
            keys = set(value)
            if keys == {"box"}:
                return self.box(value["box"], f"{field}.box")
            if keys == {"polygon"}:
                return self.polygon(value["polygon"], f"{field}.polygon")
            raise self.error(
                field,
                "expected a polygon [[x, y], ...], {box: [xmin, ymin, xmax, ymax]} or "
                f"{{polygon: [...]}}, found keys {sorted(map(str, keys))}",
            )
        if not isinstance(value, list | tuple):
            raise self.error(field, f"expected a polygon [[x, y], ...], found {describe(value)}")
        pts = [self.point(v, f"{field}[{i}]") for i, v in enumerate(value)]
        if len(pts) > 1 and pts[0] == pts[-1]:
            pts = pts[:-1]
        dedup = [q for i, q in enumerate(pts) if i == 0 or q != pts[i - 1]]
        if len(dedup) < 3:
            raise self.error(
                field, f"a polygon needs at least 3 distinct vertices, found {len(dedup)}"
            )
        ring = LinearRing(dedup)
        xmin, ymin, xmax, ymax = ring.bounds
        extent = max(xmax - xmin, ymax - ymin)
        centred = np.asarray(dedup) - np.asarray(dedup[0])
        if np.linalg.matrix_rank(centred, tol=1e-12 * max(extent, 1e-300)) < 2:
            raise self.error(field, "the polygon is degenerate (all its vertices on one line)")
        if not ring.is_simple:
            raise self.error(field, "the polygon is not simple: its edges cross or touch")
        poly = Polygon(ring)
        if poly.area <= 1e-12 * extent**2:
            raise self.error(field, "the polygon is degenerate (zero area)")
        if not poly.is_valid:
            raise self.error(field, "the polygon is not valid: " + shapely.is_valid_reason(poly))
        return shapely.normalize(poly)

    def box(self, value: Any, field: str) -> Polygon:
        if not isinstance(value, list | tuple) or len(value) != 4:
            raise self.error(field, f"expected [xmin, ymin, xmax, ymax], found {describe(value)}")
        xmin, ymin, xmax, ymax = (self.number(v, f"{field}[{i}]") for i, v in enumerate(value))
        if not (xmin < xmax and ymin < ymax):
            raise self.error(
                field, f"empty box: need xmin < xmax and ymin < ymax, found {list(value)}"
            )
        return box(xmin, ymin, xmax, ymax)

    def region_name(self, key: Any) -> str:
        rname = str(key)
        if not isinstance(key, str) or not NAME_PATTERN.match(rname) or rname in KEYWORDS:
            raise self.error(
                f"regions.{rname}",
                f"invalid region name {rname!r}: use letters, digits and '_', not starting "
                "with a digit, and not 'true', 'false' or 'final'",
            )
        return rname

    def decomposition_options(self, dec_raw: Any) -> DecompositionOptions | None:
        if dec_raw is None:
            return None
        if isinstance(dec_raw, str):
            dec_raw = {"method": dec_raw}
        if not isinstance(dec_raw, Mapping):
            raise self.error(
                "decomposition", f"expected a method name or a mapping, found {describe(dec_raw)}"
            )
        self.keys(dec_raw, _DECOMP_KEYS, "decomposition")
        method = dec_raw.get("method", "triangular")
        if not isinstance(method, str) or method not in DECOMPOSITION_METHODS:
            raise self.error(
                "decomposition.method",
                f"unknown method {method!r} (choose one of {', '.join(DECOMPOSITION_METHODS)})",
            )
        cell = dec_raw.get("cell_size")
        if cell is not None:
            cell = self.number(cell, "decomposition.cell_size")
            if cell <= 0:
                raise self.error("decomposition.cell_size", f"must be positive, found {cell:g}")
            if method not in ("rectangular", "grid"):
                raise self.error(
                    "decomposition.cell_size",
                    f"the {method} decomposition takes no cell size (rectangular and grid do)",
                )
        return DecompositionOptions(method=method, cell_size=cell)

    def spec(self, spec: Any, names: Sequence[str]) -> str | None:
        if spec is None:
            return None
        if not isinstance(spec, str):
            raise self.error("spec", f"expected a formula as text, found {describe(spec)}")
        try:
            parse(spec, names, source=self.source, field="spec")
        except SpecError as exc:
            exc.line = self.lines.get("spec")
            raise
        return spec

    def keys(self, value: Mapping, allowed: Sequence[str], field: str) -> None:
        for k in value:
            if k not in allowed:
                where = f"{field}.{k}" if field else str(k)
                close = difflib.get_close_matches(str(k), allowed, n=1)
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                raise self.error(
                    where, f"unknown key '{k}'{hint}; allowed keys: {', '.join(allowed)}"
                )


def _is_flat_numbers(value: Any, n: int) -> bool:
    return (
        isinstance(value, list | tuple)
        and len(value) == n
        and all(not isinstance(v, list | tuple | Mapping) for v in value)
    )


def describe(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({str(value).lower()})"
    if isinstance(value, str):
        return f"the text {value!r}"
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list | tuple):
        return f"a list of {len(value)} item{'s' if len(value) != 1 else ''}"
    return repr(value)


def scenario_from_dict(
    data: Any,
    *,
    source: str = "<scenario>",
    default_name: str = "scenario",
    _lines: _Lines | None = None,
) -> Scenario:
    """Validate a parsed scenario document and build a :class:`Scenario`."""
    chk = _Checker(source, _lines or _Lines())
    if not isinstance(data, Mapping):
        raise ScenarioError(
            f"the top level must be a mapping of keys ({', '.join(TOP_KEYS)}), "
            f"found {describe(data)}",
            source=source,
        )
    for required in ("workspace", "robots"):
        if required not in data:
            raise ScenarioError(f"missing required key '{required}'", source=source, field=required)

    name = data.get("name", default_name)
    if not isinstance(name, str) or not name.strip():
        raise chk.error("name", f"expected a non-empty text, found {describe(name)}")

    # Workspace
    ws_raw = data["workspace"]
    if _is_flat_numbers(ws_raw, 6):
        from petriplan.scenario.spatial import scenario3d_from_dict

        return scenario3d_from_dict(data, chk, name)
    chk.keys(data, TOP_KEYS, "")
    if _is_flat_numbers(ws_raw, 4):
        workspace = chk.box(ws_raw, "workspace")
    else:
        workspace = chk.polygon(ws_raw, "workspace")
    scale = float(np.hypot(*np.subtract(workspace.bounds[2:], workspace.bounds[:2])))
    tol = 1e-9 * scale
    ws_grown = workspace.buffer(tol, join_style="mitre")

    # Obstacles
    obs_raw = data.get("obstacles") or []
    if not isinstance(obs_raw, list | tuple):
        raise chk.error("obstacles", f"expected a list of polygons, found {describe(obs_raw)}")
    obstacles = []
    for i, o in enumerate(obs_raw):
        poly = chk.polygon(o, f"obstacles[{i}]")
        if not ws_grown.covers(poly):
            raise chk.error(f"obstacles[{i}]", "the obstacle is not inside the workspace")
        obstacles.append(poly)

    # Regions
    reg_raw = data.get("regions") or {}
    if not isinstance(reg_raw, Mapping):
        raise chk.error(
            "regions", f"expected a mapping of region names to polygons, found {describe(reg_raw)}"
        )
    names: list[str] = []
    polys: list[Polygon] = []
    for key, value in reg_raw.items():
        rname = chk.region_name(key)
        fld = f"regions.{rname}"
        poly = chk.polygon(value, fld)
        if not ws_grown.covers(poly):
            raise chk.error(fld, "the region is not inside the workspace")
        names.append(rname)
        polys.append(poly)

    warnings: list[str] = []
    free = workspace.difference(shapely.union_all(obstacles)) if obstacles else workspace
    if free.area <= 1e-12 * scale**2:
        raise chk.error("obstacles", "the obstacles cover the whole workspace: no free space")
    for rname, poly in zip(names, polys, strict=True):
        if poly.intersection(free).area <= 1e-12 * scale**2:
            warnings.append(f"region {rname} lies inside obstacles: no robot can ever visit it")

    # Robots
    rob_raw = data["robots"]
    if not isinstance(rob_raw, list | tuple):
        raise chk.error(
            "robots", f"expected a list of start points [x, y], found {describe(rob_raw)}"
        )
    if len(rob_raw) == 0:
        raise chk.error("robots", "the team is empty: give at least one robot start [x, y]")
    robots = np.array([chk.point(r, f"robots[{i}]") for i, r in enumerate(rob_raw)], dtype=float)
    free_grown = free.buffer(tol, join_style="mitre")
    inside = shapely.covers(free_grown, shapely.points(robots))
    for i in np.flatnonzero(~inside):
        x, y = robots[i]
        what = (
            "inside an obstacle"
            if workspace.covers(shapely.Point(x, y))
            else "outside the workspace"
        )
        raise chk.error(f"robots[{i}]", f"the start ({x:g}, {y:g}) is {what}")
    pts = shapely.points(robots)
    for rname, poly in zip(names, polys, strict=True):
        on_edge = shapely.dwithin(poly.boundary, pts, START_EDGE_BAND * scale)
        for i in np.flatnonzero(on_edge):
            raise chk.error(f"robots[{i}]", on_boundary(robots[i], rname))
    robots.setflags(write=False)

    radius = chk.optional_nonnegative(data, "robot_radius", 0.0)

    decomposition = chk.decomposition_options(data.get("decomposition"))
    spec = chk.spec(data.get("spec"), names)

    scenario = Scenario(
        name=name,
        workspace=workspace,
        obstacles=tuple(obstacles),
        region_names=tuple(names),
        region_polygons=tuple(polys),
        robots=robots,
        spec=spec,
        decomposition=decomposition,
        source=source,
        warnings=tuple(warnings),
        robot_radius=radius,
    )
    if radius > 0:
        try:
            planning = scenario.for_planning()
        except ScenarioError as exc:
            fld = exc.field or "robot_radius"
            raise chk.error(fld, exc.message) from None
        for rname, poly in zip(names, polys, strict=True):
            if poly.intersection(planning.free_space).area <= 1e-12 * scale**2:
                warnings.append(
                    f"region {rname} lies within robot_radius of obstacles or walls: no robot "
                    "can ever visit it"
                )
        if warnings != list(scenario.warnings):
            scenario = dataclasses.replace(scenario, warnings=tuple(warnings))
    return scenario


def on_boundary(point, region: str) -> str:
    where = ", ".join(f"{v:g}" for v in point)
    return (
        f"the start ({where}) lies on the boundary of region {region}: whether the robot is in "
        f"{region} is ambiguous (the planner's cell and the verifier could disagree); move the "
        "start inside or outside the region"
    )


def _short(x: float) -> str:
    """``1e+09`` written ``1e9``."""
    return f"{x:g}".replace("e+0", "e").replace("e+", "e")
