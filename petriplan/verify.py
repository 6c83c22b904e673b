"""An independent plan checker that judges continuous paths on the scenario's geometry.

It uses neither the decomposition nor the Petri net: only the workspace, the obstacles, the
regions and the robots' paths (polylines).

* every path starts at its robot's start and stays in free space (obstacle boundaries are free;
  with a ``robot_radius``, the centre keeps that distance from every obstacle and wall);
* a robot *visits* a region when its path enters the region's interior (a start inside counts);
* a robot *ends* in a region when its last point lies in the region's interior;
* the Boolean mission is evaluated on the team's visited and final regions.

"Interior" is taken with a tolerance of ``1e-9`` times the workspace diameter, so round-off on a
region's boundary decides nothing: touching or sliding along a boundary is neither a visit nor an
end inside.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, Point

from petriplan.spec.boolean import (
    And,
    Const,
    Final,
    Formula,
    Not,
    Visit,
    evaluate,
    format_formula,
)

__all__ = ["Verdict", "RobotVerdict", "verify_paths", "REL_TOL"]

REL_TOL = 1e-9


@dataclass(frozen=True)
class RobotVerdict:
    index: int
    visited: tuple[str, ...]
    final: tuple[str, ...]
    problems: tuple[str, ...]
    length: float


@dataclass(frozen=True)
class Verdict:
    ok: bool
    spec: str
    satisfied: bool
    visited: tuple[str, ...]
    final: tuple[str, ...]
    robots: tuple[RobotVerdict, ...]
    problems: tuple[str, ...]

    def summary(self) -> str:
        if self.ok:
            return f"the plan meets the mission '{self.spec}'"
        return "the plan does not meet the mission:\n  - " + "\n  - ".join(self.problems)


def _geom(path: np.ndarray):
    return Point(path[0]) if len(path) == 1 else LineString(path)


def _fmt(p) -> str:
    return "(" + ", ".join(f"{v:g}" for v in p) + ")"


class _Geometry2D:
    """Free space, region interiors and the checks of one 2D scenario."""

    def __init__(self, scenario, tol: float):
        self.tol = tol
        radius = float(getattr(scenario, "robot_radius", 0.0) or 0.0)
        if radius > 0:  # the robot's centre keeps its radius from every obstacle and wall
            ws, obstacles = scenario.inflated(radius)
            free = ws.difference(shapely.union_all(obstacles)) if obstacles else ws
            self.what_obstacle = "comes within robot_radius of an obstacle"
            self.what_wall = "comes within robot_radius of a wall or leaves the workspace"
        else:
            ws, free = scenario.workspace, scenario.free_space
            self.what_obstacle = "crosses an obstacle"
            self.what_wall = "leaves the workspace"
        self.workspace = ws.buffer(tol, join_style="mitre")
        self.free = free.buffer(tol, join_style="mitre")
        shapely.prepare(self.free)
        self.interiors = []
        for poly in scenario.region_polygons:
            inner = poly.buffer(-tol, join_style="mitre")
            shapely.prepare(inner)
            self.interiors.append(inner)

    def collision(self, path: np.ndarray) -> tuple[int, str] | None:
        if self.free.covers(_geom(path)):
            return None
        for i in range(max(len(path) - 1, 1)):
            seg = _geom(path[i : i + 2])
            if not self.free.covers(seg):
                inside = self.workspace.covers(seg)
                return i, self.what_obstacle if inside else self.what_wall
        return None  # pragma: no cover - the whole path was not covered, so a segment is not

    def visits(self, path: np.ndarray) -> list[bool]:
        geom = _geom(path)
        return [inner.intersects(geom) for inner in self.interiors]

    def ends(self, path: np.ndarray) -> list[bool]:
        end = Point(path[-1])
        return [inner.intersects(end) for inner in self.interiors]


class _Geometry3D:
    """The same for a 3D scenario: a drone of ``robot_radius`` must not touch anything."""

    def __init__(self, scenario, tol: float):
        from petriplan.shapes3d import point_inside, segment_enters

        self.tol = tol
        self.enters, self.inside = segment_enters, point_inside
        self.workspace, self.obstacles = scenario.inflated(scenario.robot_radius)
        self.regions = scenario.region_prisms

    def _segments(self, path: np.ndarray):
        if len(path) == 1:
            return [(path[0], path[0])]
        return list(zip(path[:-1], path[1:], strict=True))

    def collision(self, path: np.ndarray) -> tuple[int, str] | None:
        for i, (a, b) in enumerate(self._segments(path)):
            if not self.workspace.covers_points(np.array([a, b]), self.tol).all():
                return i, "comes too close to a wall (within robot_radius) or leaves the workspace"
            if any(self.enters(a, b, o, self.tol) for o in self.obstacles):
                return i, "comes within robot_radius of an obstacle"
        return None

    def visits(self, path: np.ndarray) -> list[bool]:
        segs = self._segments(path)
        return [
            self.inside(path[0], r, self.tol)
            or any(self.enters(a, b, r, self.tol) for a, b in segs)
            for r in self.regions
        ]

    def ends(self, path: np.ndarray) -> list[bool]:
        return [self.inside(path[-1], r, self.tol) for r in self.regions]


def verify_paths(
    scenario,
    spec: Formula,
    paths: Sequence[Sequence[Sequence[float]]],
    *,
    start_tolerance: float | None = None,
) -> Verdict:
    """Judge ``paths`` (one polyline per robot, in robot order) against ``spec`` on ``scenario``
    (2D: points [x, y]; 3D: points [x, y, z], checked with the drones' ``robot_radius``).

    A path must start within ``start_tolerance`` of its robot's start (default: a millionth of
    the workspace diameter; a flown trajectory is allowed its tracking error)."""
    tol = REL_TOL * scenario.scale
    dim = getattr(scenario, "dim", 2)
    geo = _Geometry3D(scenario, tol) if dim == 3 else _Geometry2D(scenario, tol)
    names = scenario.region_names
    problems: list[str] = []
    if len(paths) != scenario.n_robots:
        problems.append(
            f"the plan has {len(paths)} robot path(s), the scenario {scenario.n_robots} robot(s)"
        )
    robots: list[RobotVerdict] = []
    who_visits: dict[str, list[int]] = {n: [] for n in names}
    who_ends: dict[str, list[int]] = {n: [] for n in names}
    point = "[x, y, z]" if dim == 3 else "[x, y]"
    for r, raw in enumerate(paths):
        mine: list[str] = []
        path = np.asarray(raw, dtype=float)
        if path.ndim != 2 or path.shape[0] == 0 or path.shape[1] != dim:
            problems.append(f"robot {r}: the path is not a list of {point} points")
            robots.append(RobotVerdict(r, (), (), tuple(mine), 0.0))
            continue
        if not np.isfinite(path).all():
            problems.append(f"robot {r}: the path has non-finite coordinates")
            robots.append(RobotVerdict(r, (), (), tuple(mine), 0.0))
            continue
        if r < scenario.n_robots:
            start = scenario.robots[r]
            allowed = 1e3 * tol if start_tolerance is None else start_tolerance
            if np.linalg.norm(path[0] - start) > allowed:
                mine.append(
                    f"robot {r}: the path starts at {_fmt(path[0])}, "
                    f"not at the robot's start {_fmt(start)}"
                )
        hit = geo.collision(path)
        if hit is not None:
            i, what = hit
            b = path[min(i + 1, len(path) - 1)]
            mine.append(f"robot {r}: segment {i} from {_fmt(path[i])} to {_fmt(b)} {what}")
        visited = tuple(n for n, ok in zip(names, geo.visits(path), strict=True) if ok)
        final = tuple(n for n, ok in zip(names, geo.ends(path), strict=True) if ok)
        for n in visited:
            who_visits[n].append(r)
        for n in final:
            who_ends[n].append(r)
        problems.extend(mine)
        length = (
            float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0
        )
        robots.append(RobotVerdict(r, visited, final, tuple(mine), length))

    team_visited = tuple(n for n in names if who_visits[n])
    team_final = tuple(n for n in names if who_ends[n])
    satisfied = evaluate(spec, team_visited, team_final)
    if not satisfied:
        problems.extend(_explain(spec, who_visits, who_ends))
    return Verdict(
        ok=not problems,
        spec=format_formula(spec),
        satisfied=satisfied,
        visited=team_visited,
        final=team_final,
        robots=tuple(robots),
        problems=tuple(problems),
    )


def _robots(ids: list[int]) -> str:
    return ("robot " if len(ids) == 1 else "robots ") + ", ".join(map(str, ids))


def _explain(spec: Formula, who_visits, who_ends) -> list[str]:
    """Why ``spec`` is false: one line per false top-level conjunct."""
    visited = [n for n, ids in who_visits.items() if ids]
    final = [n for n, ids in who_ends.items() if ids]
    conjuncts = spec.args if isinstance(spec, And) else (spec,)
    out = []
    for c in conjuncts:
        if evaluate(c, visited, final):
            continue
        text = format_formula(c)
        if isinstance(c, Visit):
            out.append(f"'{text}' is false: no robot visits {c.region}")
        elif isinstance(c, Final):
            out.append(f"'{text}' is false: no robot ends in {c.region}")
        elif isinstance(c, Not) and isinstance(c.arg, Visit):
            out.append(
                f"'{text}' is false: {_robots(who_visits[c.arg.region])} visit(s) {c.arg.region}"
            )
        elif isinstance(c, Not) and isinstance(c.arg, Final):
            out.append(
                f"'{text}' is false: {_robots(who_ends[c.arg.region])} end(s) in {c.arg.region}"
            )
        elif isinstance(c, Const):
            out.append("the mission is 'false'")
        else:
            out.append(
                f"'{text}' is false (visited: {', '.join(visited) or 'none'}; "
                f"ended in: {', '.join(final) or 'none'})"
            )
    return out
