"""Scenarios: the workspace, obstacles, named regions of interest, robot starts and a mission.

A scenario file is YAML or JSON with one structure (2D form)::

    name: example
    workspace: [0, 0, 10, 10]     # [xmin, ymin, xmax, ymax], or a polygon [[x, y], ...]
    obstacles:                    # optional: polygons, or {box: [xmin, ymin, xmax, ymax]}
      - [[4, 4], [6, 4], [6, 6], [4, 6]]
      - {box: [7, 1, 8, 2], blocks: [ground]}   # a low obstacle: blocks ground robots only
    regions:                      # named regions of interest; they may overlap each other
      Y1: [[1, 7], [3, 7], [3, 9], [1, 9]]
    robots:                       # start positions, one per robot (r0, r1, ...), or entries
      - [0.5, 0.5]                #   {name: r1, at: [x, y], type: ground}
    types:                        # optional robot types (``robot`` is always declared)
      ground: {radius: 0.2, speed: 1.0, avoid: [Y2]}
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
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, ClassVar, Literal, NamedTuple

import numpy as np
import shapely
from shapely.geometry import Polygon

from petriplan.errors import InputError, ScenarioError
from petriplan.scenario.common import (
    START_EDGE_BAND,
    TOP_KEYS,
    Checker,
    DecompositionOptions,
    RobotType,
    ScenarioBase,
    describe,
    is_flat_numbers,
    on_boundary,
)
from petriplan.scenario.team import (
    ZONE_PREFIX,
    LowObstacle,
    check_team,
    default_types,
    normalise_team,
    parse_blocks,
    parse_robots,
    parse_types,
    split_blocks,
)

__all__ = ["Scenario", "planar_scenario_from_dict"]


@dataclass(frozen=True)
class Scenario(ScenarioBase):
    """A validated 2D planning problem; geometry is held as shapely polygons.

    Attributes
    ----------
    workspace
        The workspace polygon.
    obstacles
        Obstacle polygons, inside the workspace.
    region_names, region_polygons
        The named regions of interest, in the file's order (they may overlap).
    robots
        Start positions, ``(N, 2)``, read-only.
    spec
        The scenario's Boolean mission, if any.
    decomposition
        The default decomposition, if the file names one.
    warnings
        Problems that do not stop planning (a region no robot can reach).
    robot_radius
        Planning keeps the robots' centres this far from obstacles and walls.
    robot_names, robot_types
        Each robot's name (default ``r0, r1, ...``) and type (default ``robot``).
    types
        Type name -> :class:`~petriplan.scenario.RobotType`, ``robot`` among them.
    low_obstacles
        The obstacles that block some types only; they are not in ``obstacles`` nor cut out
        of ``free_space`` (see :meth:`zones`).
    """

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
    robot_radius: float = 0.0
    robot_names: tuple[str, ...] = ()
    robot_types: tuple[str, ...] = ()
    types: Mapping[str, RobotType] = field(default_factory=default_types)
    low_obstacles: tuple[LowObstacle, ...] = ()
    tasks: Mapping[str, str] = field(default_factory=dict)

    dim: ClassVar[Literal[2]] = 2

    def __post_init__(self) -> None:
        names, types, tmap = normalise_team(
            self.n_robots, self.robot_names, self.robot_types, self.types
        )
        object.__setattr__(self, "robot_names", names)
        object.__setattr__(self, "robot_types", types)
        object.__setattr__(self, "types", tmap)

    @property
    def regions(self) -> dict[str, Polygon]:
        """Region name -> polygon."""
        return dict(zip(self.region_names, self.region_polygons, strict=True))

    @cached_property
    def obstacle_union(self) -> Any:
        """The union of the obstacles (an empty polygon when there are none)."""
        if not self.obstacles:
            return Polygon()
        return shapely.union_all(self.obstacles)

    @cached_property
    def free_space(self) -> Any:
        """Workspace minus obstacles: a (Multi)Polygon, closed (obstacle boundaries are free)."""
        if not self.obstacles:
            return self.workspace
        return self.workspace.difference(self.obstacle_union)

    @cached_property
    def scale(self) -> float:
        """The workspace diameter: the length unit that tolerances are relative to."""
        xmin, ymin, xmax, ymax = self.workspace.bounds
        return float(math.hypot(xmax - xmin, ymax - ymin))

    def inflated(self, clearance: float) -> tuple[Any, tuple[Polygon, ...]]:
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

    def zones(self, type_name: str) -> Any:
        """Where a robot of type ``type_name`` may not be besides the obstacles, or None.

        The regions the type avoids and the low obstacles that block it, each grown (mitred)
        by the type's radius; and when that radius exceeds ``robot_radius``, what lies within
        it of the walls and the obstacles; clipped to the workspace.  Computed on the
        scenario as loaded (not on :meth:`for_planning`'s, whose obstacles are grown already).

        Raises
        ------
        InputError
            For an undeclared type.
        """
        if type_name not in self.types:
            raise InputError(
                f"unknown robot type {type_name!r} (declared types: {', '.join(self.types)})",
                field="type",
            )
        rtype = self.types[type_name]
        radius = self.type_radius(type_name)
        regions = self.regions
        parts = [grow(regions[rname], radius) for rname in rtype.avoid]
        parts += [grow(o.polygon, radius) for o in self.low_obstacles if type_name in o.blocks]
        if radius > self.robot_radius:
            parts.append(self.band(radius))
        if not parts:
            return None
        zone = shapely.intersection(shapely.union_all(parts), self.workspace)
        polys = [p for p in shapely.get_parts(zone) if p.geom_type == "Polygon" and p.area > 0]
        area = sum(p.area for p in polys)
        if area <= 1e-12 * self.scale**2:
            return None
        return shapely.normalize(shapely.union_all(polys))

    def band(self, radius: float) -> Any:
        """What lies within ``radius`` of the walls or the obstacles (obstacles included)."""
        if radius >= self.scale:
            return self.workspace
        ws, obstacles = self.inflated(radius)
        free = ws.difference(shapely.union_all(obstacles)) if obstacles else ws
        return self.workspace.difference(free)

    def zone_regions(self) -> dict[str, Any]:
        """``"~zone:<type>"`` -> :meth:`zones` for every type with a zone: hidden regions for
        the decomposition, so that every cell is wholly inside or outside each zone."""
        out = {}
        for t in self.types:
            zone = self.zones(t)
            if zone is not None:
                out[f"{ZONE_PREFIX}{t}"] = zone
        return out

    def for_planning(self, radius: float | None = None) -> Scenario:
        """The scenario that planning decomposes: obstacles grown and the workspace shrunk by
        ``radius`` (default: ``robot_radius``), with ``robot_radius`` 0.  Radius 0 gives the
        scenario itself.  Raises :class:`ScenarioError` when a start is closer than the radius
        to an obstacle or a wall, or nothing is left of the free space.  The team (names,
        types, low obstacles) is kept as it is: take :meth:`zones` from the scenario as
        loaded."""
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
        return dataclasses.replace(self, workspace=ws, obstacles=obstacles, robot_radius=0.0)


def grow(poly: Any, radius: float) -> Any:
    """``poly`` grown by ``radius`` (mitred, so boxes stay boxes); itself for radius 0."""
    if radius <= 0:
        return poly
    return poly.buffer(radius, join_style="mitre", mitre_limit=10.0)


# --------------------------------------------------------------------------------------------
# Loading


class _Frame(NamedTuple):
    """The workspace and the tolerances derived from its size."""

    workspace: Polygon
    scale: float  # the workspace diameter
    tol: float  # 1e-9 x scale
    grown: Any  # the workspace grown by tol: what obstacles and regions must lie in


def planar_scenario_from_dict(data: Mapping[str, Any], chk: Checker, name: str) -> Scenario:
    """Validate the 2D form of a scenario document (called by
    :func:`petriplan.scenario.scenario_from_dict`, which checked the top level and ``name``).

    Raises
    ------
    ScenarioError
        For the first field that is wrong, with its line.
    """
    chk.keys(data, TOP_KEYS, "")
    frame = _workspace(chk, data["workspace"])
    entries = _obstacles(chk, data.get("obstacles") or [], frame)
    names, polys = _regions(chk, data.get("regions") or {}, frame)
    types = parse_types(chk, data.get("types"), names)
    obstacles, low, low_index = _split_obstacles(chk, entries, types)
    free = (
        frame.workspace.difference(shapely.union_all(obstacles)) if obstacles else frame.workspace
    )
    if free.area <= 1e-12 * frame.scale**2:
        raise chk.error("obstacles", "the obstacles cover the whole workspace: no free space")
    warnings = [
        f"region {rname} lies inside obstacles: no robot can ever visit it"
        for rname, poly in zip(names, polys, strict=True)
        if poly.intersection(free).area <= 1e-12 * frame.scale**2
    ]
    team = parse_robots(chk, data["robots"], 2)
    check_team(chk, team, types, names)
    robots = _robots(chk, team.starts, free, frame)
    _refuse_starts_on_region_edges(chk, robots, names, polys, frame.scale)
    robots.setflags(write=False)
    radius = chk.optional_nonnegative(data, "robot_radius", 0.0)
    decomposition = chk.decomposition_options(data.get("decomposition"))
    spec = chk.spec(data.get("spec"), names, team.names, tuple(types))
    scenario = Scenario(
        name=name,
        workspace=frame.workspace,
        obstacles=tuple(obstacles),
        region_names=tuple(names),
        region_polygons=tuple(polys),
        robots=robots,
        spec=spec,
        decomposition=decomposition,
        source=chk.source,
        warnings=tuple(warnings),
        robot_radius=radius,
        robot_names=team.names,
        robot_types=team.types,
        types=types,
        low_obstacles=tuple(low),
        tasks=chk.tasks(data.get("tasks"), team.names),
    )
    if radius > 0:
        scenario = _with_radius_warnings(chk, scenario, frame.scale)
    _refuse_starts_in_zones(chk, scenario, low_index)
    return scenario


def _workspace(chk: Checker, raw: Any) -> _Frame:
    workspace = (
        chk.box(raw, "workspace") if is_flat_numbers(raw, 4) else chk.polygon(raw, "workspace")
    )
    scale = float(np.hypot(*np.subtract(workspace.bounds[2:], workspace.bounds[:2])))
    tol = 1e-9 * scale
    return _Frame(workspace, scale, tol, workspace.buffer(tol, join_style="mitre"))


def _obstacles(chk: Checker, raw: Any, frame: _Frame) -> list[tuple[Polygon, Any]]:
    """The obstacles as (polygon, the raw ``blocks`` list or None), each in the workspace."""
    if not isinstance(raw, list | tuple):
        raise chk.error("obstacles", f"expected a list of polygons, found {describe(raw)}")
    obstacles = []
    for i, o in enumerate(raw):
        shape, blocks = split_blocks(chk, o, f"obstacles[{i}]")
        poly = chk.polygon(shape, f"obstacles[{i}]")
        if not frame.grown.covers(poly):
            raise chk.error(f"obstacles[{i}]", "the obstacle is not inside the workspace")
        obstacles.append((poly, blocks))
    return obstacles


def _split_obstacles(
    chk: Checker, entries: list[tuple[Polygon, Any]], types: Mapping[str, RobotType]
) -> tuple[list[Polygon], list[LowObstacle], list[int]]:
    """(the obstacles that block every type, the low ones, the low ones' indices in the file)."""
    obstacles: list[Polygon] = []
    low: list[LowObstacle] = []
    index: list[int] = []
    for i, (poly, raw_blocks) in enumerate(entries):
        blocks = (
            None
            if raw_blocks is None
            else parse_blocks(chk, raw_blocks, f"obstacles[{i}].blocks", types)
        )
        if blocks is None:
            obstacles.append(poly)
        else:
            low.append(LowObstacle(poly, blocks))
            index.append(i)
    return obstacles, low, index


def _regions(chk: Checker, raw: Any, frame: _Frame) -> tuple[list[str], list[Polygon]]:
    if not isinstance(raw, Mapping):
        raise chk.error(
            "regions", f"expected a mapping of region names to polygons, found {describe(raw)}"
        )
    names: list[str] = []
    polys: list[Polygon] = []
    for key, value in raw.items():
        rname = chk.region_name(key)
        fld = f"regions.{rname}"
        poly = chk.polygon(value, fld)
        if not frame.grown.covers(poly):
            raise chk.error(fld, "the region is not inside the workspace")
        names.append(rname)
        polys.append(poly)
    return names, polys


def _robots(chk: Checker, robots: np.ndarray, free: Any, frame: _Frame) -> np.ndarray:
    """The starts ``(N, 2)``, each checked to lie in the free space (up to the tolerance)."""
    free_grown = free.buffer(frame.tol, join_style="mitre")
    inside = shapely.covers(free_grown, shapely.points(robots))
    for i in np.flatnonzero(~inside):
        x, y = robots[i]
        what = (
            "inside an obstacle"
            if frame.workspace.covers(shapely.Point(x, y))
            else "outside the workspace"
        )
        raise chk.error(f"robots[{i}]", f"the start ({x:g}, {y:g}) is {what}")
    return robots


def _refuse_starts_in_zones(chk: Checker, scenario: Scenario, low_index: list[int]) -> None:
    """Every start lies outside its type's zone (:meth:`Scenario.zones`), off its boundary."""
    eps = START_EDGE_BAND * scenario.scale
    regions = scenario.regions
    for i, t in enumerate(scenario.robot_types):
        rtype = scenario.types[t]
        radius = scenario.type_radius(t)
        pt = shapely.Point(scenario.robots[i])
        at = f"the start ({pt.x:g}, {pt.y:g})"
        shapes = [
            (o.polygon, f"an obstacle that blocks type {t} (obstacles[{k}])")
            for o, k in zip(scenario.low_obstacles, low_index, strict=True)
            if t in o.blocks
        ]
        shapes += [(regions[r], f"region {r}, which type {t} avoids") for r in rtype.avoid]
        for shape, what in shapes:
            if shape.distance(pt) <= eps:
                where = "on" if what.startswith("an obstacle") else "in"
                raise chk.error(f"robots[{i}]", f"{at} is {where} {what}")
            if radius > 0 and grow(shape, radius).distance(pt) <= eps:
                raise chk.error(f"robots[{i}]", f"{at} is within radius {radius:g} of {what}")
        if radius > scenario.robot_radius and scenario.band(radius).distance(pt) <= eps:
            raise chk.error(
                f"robots[{i}]",
                f"{at} is within radius {radius:g} (type {t}'s) of an obstacle or the "
                "workspace boundary",
            )


def _refuse_starts_on_region_edges(
    chk: Checker, robots: np.ndarray, names: list[str], polys: list[Polygon], scale: float
) -> None:
    pts = shapely.points(robots)
    for rname, poly in zip(names, polys, strict=True):
        on_edge = shapely.dwithin(poly.boundary, pts, START_EDGE_BAND * scale)
        for i in np.flatnonzero(on_edge):
            raise chk.error(f"robots[{i}]", on_boundary(robots[i], rname))


def _with_radius_warnings(chk: Checker, scenario: Scenario, scale: float) -> Scenario:
    """``scenario`` checked for planning with its robot radius, warned of the regions the
    radius puts out of reach."""
    try:
        planning = scenario.for_planning()
    except ScenarioError as exc:
        raise chk.error(exc.field or "robot_radius", exc.message) from None
    warnings = list(scenario.warnings)
    for rname, poly in zip(scenario.region_names, scenario.region_polygons, strict=True):
        if poly.intersection(planning.free_space).area <= 1e-12 * scale**2:
            warnings.append(
                f"region {rname} lies within robot_radius of obstacles or walls: no robot "
                "can ever visit it"
            )
    if warnings != list(scenario.warnings):
        scenario = dataclasses.replace(scenario, warnings=tuple(warnings))
    return scenario
