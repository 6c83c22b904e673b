"""An independent plan checker that judges continuous paths on the scenario's geometry.

It uses neither the decomposition nor the Petri net: only the workspace, the obstacles, the
regions and the robots' paths (polylines).

* every path starts at its robot's start and stays in free space (obstacle boundaries are free);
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


def verify_paths(scenario, spec: Formula, paths: Sequence[Sequence[Sequence[float]]]) -> Verdict:
    """Judge ``paths`` (one polyline per robot, in robot order) against ``spec`` on ``scenario``."""
    tol = REL_TOL * scenario.scale
    free = scenario.free_space.buffer(tol, join_style="mitre")
    shapely.prepare(free)
    interiors = []
    for poly in scenario.region_polygons:
        inner = poly.buffer(-tol, join_style="mitre")
        shapely.prepare(inner)
        interiors.append(inner)
    names = scenario.region_names
    problems: list[str] = []
    if len(paths) != scenario.n_robots:
        problems.append(
            f"the plan has {len(paths)} robot path(s), the scenario {scenario.n_robots} robot(s)"
        )
    robots: list[RobotVerdict] = []
    who_visits: dict[str, list[int]] = {n: [] for n in names}
    who_ends: dict[str, list[int]] = {n: [] for n in names}
    for r, raw in enumerate(paths):
        mine: list[str] = []
        path = np.asarray(raw, dtype=float)
        if path.ndim != 2 or path.shape[0] == 0 or path.shape[1] != 2:
            problems.append(f"robot {r}: the path is not a list of [x, y] points")
            robots.append(RobotVerdict(r, (), (), tuple(mine), 0.0))
            continue
        if not np.isfinite(path).all():
            problems.append(f"robot {r}: the path has non-finite coordinates")
            robots.append(RobotVerdict(r, (), (), tuple(mine), 0.0))
            continue
        if r < scenario.n_robots:
            start = scenario.robots[r]
            if np.linalg.norm(path[0] - start) > 1e3 * tol:
                mine.append(
                    f"robot {r}: the path starts at ({path[0][0]:g}, {path[0][1]:g}), "
                    f"not at the robot's start ({start[0]:g}, {start[1]:g})"
                )
        geom = _geom(path)
        if not free.covers(geom):
            for i in range(max(len(path) - 1, 1)):
                seg = _geom(path[i : i + 2])
                if not free.covers(seg):
                    a, b = path[i], path[min(i + 1, len(path) - 1)]
                    what = "leaves the workspace"
                    if scenario.workspace.buffer(tol, join_style="mitre").covers(seg):
                        what = "crosses an obstacle"
                    mine.append(
                        f"robot {r}: segment {i} from ({a[0]:g}, {a[1]:g}) to "
                        f"({b[0]:g}, {b[1]:g}) {what}"
                    )
                    break
        end = Point(path[-1])
        visited = tuple(
            n for n, inner in zip(names, interiors, strict=True) if inner.intersects(geom)
        )
        final = tuple(n for n, inner in zip(names, interiors, strict=True) if inner.intersects(end))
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
