"""An independent plan checker that judges continuous paths on the scenario's geometry.

It uses neither the decomposition nor the Petri net: only the workspace, the obstacles, the
regions and the robots' paths (polylines).

* every path starts at its robot's start and stays in free space (obstacle boundaries are free;
  with a radius -- ``radius``, default the scenario's ``robot_radius`` -- the centre keeps that
  distance from every obstacle and wall);
* a robot *visits* a region when its path (its centre) enters the region's interior (a start
  inside counts); it *touches* a region when its body, a disc (3D: a ball) of the radius around
  the centre, meets the region's interior somewhere along the path;
* a robot *ends* in a region when its last point lies in the region's interior, and its body
  touches the region at the end when the disc around its last point meets that interior;
* the Boolean mission must hold whatever counts between the two readings: a region the team
  visits (ends in) is true, one it does not even touch is false, one it touches without
  visiting is undecided, and the mission is evaluated in Kleene's three-valued logic, which
  must give true.  So a region under a negation (``!Y2``, ``!final(Y1)``) must not be touched
  by any robot's body, and a region to visit must be entered by a robot's centre.  With radius
  0 the robots are points: both readings agree, and a path may touch a boundary.

"Interior" is taken with a tolerance of ``1e-9`` times the workspace diameter, so round-off on a
region's boundary decides nothing: touching or sliding along a boundary is neither a visit nor an
end inside.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from petriplan.spec.automata import Automaton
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
from petriplan.verify.regions import (
    REL_TOL,
    RegionGeometry2D,
    RegionGeometry3D,
    format_point,
    region_geometry,
    zone_entry,
)
from petriplan.verify.team import (
    kleene,
    needs_team_reading,
    task_problems,
    team_problems,
    team_value,
)

if TYPE_CHECKING:
    from petriplan.scenario import Scenario, Scenario3D

__all__ = ["Verdict", "RobotVerdict", "verify_paths", "robustly_true"]


@dataclass(frozen=True)
class RobotVerdict:
    """One robot's reading: the regions its centre visits and ends in, its body touches (along
    the path and at its end), its problems and its path's length."""

    index: int
    visited: tuple[str, ...]
    final: tuple[str, ...]
    problems: tuple[str, ...]
    length: float
    #: regions the robot's body touches along its path / at its end (see the module)
    touched: tuple[str, ...] = ()
    touched_final: tuple[str, ...] = ()


@dataclass(frozen=True)
class Verdict:
    """The judgement of a team's paths against a Boolean mission.

    Attributes
    ----------
    ok
        No problem at all: the paths are sound and the mission holds for the robots' bodies.
    spec
        The mission, as text.
    satisfied
        The mission holds (for the bodies, in Kleene's logic; see the module).
    visited, final, touched, touched_final
        The regions the team visits, ends in, and touches along the paths / at the end.
    robots
        Every robot's reading.
    problems
        What is wrong, one line each.
    """

    ok: bool
    spec: str
    satisfied: bool
    visited: tuple[str, ...]
    final: tuple[str, ...]
    robots: tuple[RobotVerdict, ...]
    problems: tuple[str, ...]
    touched: tuple[str, ...] = ()
    touched_final: tuple[str, ...] = ()

    def summary(self) -> str:
        """One line when the plan is good, else its problems, one a line."""
        if self.ok:
            return f"the plan meets the mission '{self.spec}'"
        return "the plan does not meet the mission:\n  - " + "\n  - ".join(self.problems)


@dataclass(frozen=True)
class _Team:
    """Which robots visit, end in, touch and touch at the end each region."""

    visits: dict[str, list[int]]
    ends: dict[str, list[int]]
    touches: dict[str, list[int]]
    touches_end: dict[str, list[int]]

    @classmethod
    def of(cls, names: Sequence[str], robots: Sequence[RobotVerdict]) -> _Team:
        def who(field: str) -> dict[str, list[int]]:
            out: dict[str, list[int]] = {n: [] for n in names}
            for rv in robots:
                for n in getattr(rv, field):
                    out[n].append(rv.index)
            return out

        return cls(who("visited"), who("final"), who("touched"), who("touched_final"))

    @staticmethod
    def anyone(who: dict[str, list[int]]) -> tuple[str, ...]:
        return tuple(n for n, ids in who.items() if ids)


def verify_paths(
    scenario: Scenario | Scenario3D,
    spec: Formula,
    paths: Sequence[Sequence[Sequence[float]] | np.ndarray],
    *,
    start_tolerance: float | None = None,
    radius: float | None = None,
    tasks: Mapping[str, Automaton] | None = None,
) -> Verdict:
    """Judge the robots' paths against a Boolean mission on the scenario's geometry alone.

    Parameters
    ----------
    scenario
        The scenario (2D: points ``[x, y]``; 3D: points ``[x, y, z]``).
    spec
        The mission.
    paths
        One polyline per robot, in robot order.
    start_tolerance
        How far a path may start from its robot's start (default: a millionth of the workspace
        diameter; a flown trajectory is allowed its tracking error).
    radius
        The robots' radius (default: the scenario's ``robot_radius``; see the module for what a
        body touching a region means).
    tasks
        Robot name -> the automaton of its own task: its path must do it (its word, then its
        last letter forever, accepted; :func:`petriplan.verify.team.robot_word`).

    Returns
    -------
    Verdict
        Its ``problems`` list every fault: path shape, start, collision, mission.
    """
    tol = REL_TOL * scenario.scale
    geo = region_geometry(scenario, tol, radius)
    names = scenario.region_names
    problems: list[str] = []
    if len(paths) != scenario.n_robots:
        problems.append(
            f"the plan has {len(paths)} robot path(s), the scenario {scenario.n_robots} robot(s)"
        )
    allowed = 1e3 * tol if start_tolerance is None else start_tolerance
    robots: list[RobotVerdict] = []
    for r, raw in enumerate(paths):
        verdict, shape_problem = _judge_robot(scenario, geo, r, raw, allowed)
        if shape_problem is None:
            verdict = _judge_zone(scenario, verdict, np.asarray(raw, dtype=float), tol)
        problems.extend([shape_problem] if shape_problem else verdict.problems)
        robots.append(verdict)
    team = _Team.of(names, robots)
    visited, final = team.anyone(team.visits), team.anyone(team.ends)
    touched, touched_end = team.anyone(team.touches), team.anyone(team.touches_end)
    if needs_team_reading(spec) and len(robots) == scenario.n_robots:
        who, kinds = scenario.robot_names, scenario.robot_types
        satisfied = team_value(spec, robots, who, kinds, bodies=False) is True
        robust = satisfied and team_value(spec, robots, who, kinds, bodies=True) is True
        if not robust:
            problems.extend(team_problems(spec, robots, who, kinds))
            satisfied = False
    elif needs_team_reading(spec):
        satisfied = False  # the paths' count is wrong (said above): no robot can be named
    else:
        satisfied = evaluate(spec, visited, final)
        robust = satisfied and robustly_true(spec, visited, touched, final, touched_end)
        if not satisfied:
            problems.extend(_explain(spec, team.visits, team.ends))
        elif not robust:
            problems.extend(
                _explain_bodies(spec, team.visits, team.ends, team.touches, team.touches_end)
            )
            satisfied = False
    if tasks and len(paths) == scenario.n_robots:
        problems.extend(task_problems(scenario, [np.asarray(p, dtype=float) for p in paths], tasks))
    return Verdict(
        ok=not problems,
        spec=format_formula(spec),
        satisfied=satisfied,
        visited=visited,
        final=final,
        robots=tuple(robots),
        problems=tuple(problems),
        touched=touched,
        touched_final=touched_end,
    )


def _judge_robot(
    scenario: Scenario | Scenario3D,
    geo: RegionGeometry2D | RegionGeometry3D,
    r: int,
    raw: Sequence[Sequence[float]] | np.ndarray,
    allowed: float,
) -> tuple[RobotVerdict, str | None]:
    """Robot ``r``'s reading of its path, and the problem of a path that is no list of points
    (then the reading is empty)."""
    dim = scenario.dim
    path = np.asarray(raw, dtype=float)
    if path.ndim != 2 or path.shape[0] == 0 or path.shape[1] != dim:
        point = "[x, y, z]" if dim == 3 else "[x, y]"
        return RobotVerdict(
            r, (), (), (), 0.0
        ), f"robot {r}: the path is not a list of {point} points"
    if not np.isfinite(path).all():
        return RobotVerdict(r, (), (), (), 0.0), f"robot {r}: the path has non-finite coordinates"
    mine: list[str] = []
    if r < scenario.n_robots:
        start = scenario.robots[r]
        if np.linalg.norm(path[0] - start) > allowed:
            mine.append(
                f"robot {r}: the path starts at {format_point(path[0])}, "
                f"not at the robot's start {format_point(start)}"
            )
    hit = geo.collision(path)
    if hit is not None:
        i, what = hit
        b = path[min(i + 1, len(path) - 1)]
        mine.append(
            f"robot {r}: segment {i} from {format_point(path[i])} to {format_point(b)} {what}"
        )
    names = scenario.region_names
    visited = tuple(n for n, ok in zip(names, geo.visits(path), strict=True) if ok)
    final = tuple(n for n, ok in zip(names, geo.ends(path), strict=True) if ok)
    touched = tuple(n for n, ok in zip(names, geo.touches(path), strict=True) if ok or n in visited)
    touched_end = tuple(
        n for n, ok in zip(names, geo.touches_at_end(path), strict=True) if ok or n in final
    )
    length = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0
    return RobotVerdict(r, visited, final, tuple(mine), length, touched, touched_end), None


def _judge_zone(
    scenario: Scenario | Scenario3D, verdict: RobotVerdict, path: np.ndarray, tol: float
) -> RobotVerdict:
    """``verdict`` with a problem when the robot's path enters where its type may not be."""
    r = verdict.index
    if r >= scenario.n_robots:
        return verdict
    kind = scenario.robot_types[r]
    i = zone_entry(scenario, kind, path, tol)
    if i is None:
        return verdict
    b = path[min(i + 1, len(path) - 1)]
    problem = (
        f"robot {scenario.robot_names[r]} ({kind}): segment {i} from {format_point(path[i])} "
        f"to {format_point(b)} enters where type {kind} may not be (a region it avoids or an "
        "obstacle that blocks it, with its radius)"
    )
    return dataclasses.replace(verdict, problems=(*verdict.problems, problem))


def robustly_true(spec: Formula, visited, touched, final, touched_final) -> bool:
    """Kleene's three-valued value of ``spec`` is true: an atom is true when the team's centres
    visit (end in) the region, false when no body touches it (at the end), else unknown."""
    vis, tch, fin, tfin = set(visited), set(touched) | set(visited), set(final), set(touched_final)
    tfin |= fin

    def leaf(g: Formula) -> bool | None:
        if isinstance(g, Visit):
            return True if g.region in vis else (None if g.region in tch else False)
        if isinstance(g, Final):
            return True if g.region in fin else (None if g.region in tfin else False)
        raise TypeError(f"not a formula node: {g!r}")

    return kleene(spec, leaf) is True


def _explain_bodies(spec: Formula, who_visits, who_ends, who_touches, who_touches_end):
    """Why ``spec`` holds on the centres but not for the bodies: the regions touched (at the
    end) and not visited (ended in)."""
    out = []
    for n, ids in who_touches.items():
        if ids and not who_visits[n]:
            out.append(f"the body of {_robots(ids)} touches {n} (the centre never enters it)")
    for n, ids in who_touches_end.items():
        if ids and not who_ends[n]:
            out.append(f"the body of {_robots(ids)} touches {n} at the end")
    out.append(f"so '{format_formula(spec)}' does not hold for the robots' bodies")
    return out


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
