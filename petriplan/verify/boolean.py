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

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from petriplan.spec.boolean import (
    And,
    Const,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    evaluate,
    format_formula,
)
from petriplan.verify.regions import REL_TOL, format_point, region_geometry

__all__ = ["Verdict", "RobotVerdict", "verify_paths", "robustly_true"]


@dataclass(frozen=True)
class RobotVerdict:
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
        if self.ok:
            return f"the plan meets the mission '{self.spec}'"
        return "the plan does not meet the mission:\n  - " + "\n  - ".join(self.problems)


def verify_paths(
    scenario,
    spec: Formula,
    paths: Sequence[Sequence[Sequence[float]]],
    *,
    start_tolerance: float | None = None,
    radius: float | None = None,
) -> Verdict:
    """Judge ``paths`` (one polyline per robot, in robot order) against ``spec`` on ``scenario``
    (2D: points [x, y]; 3D: points [x, y, z]) for robots of ``radius`` (default: the
    scenario's ``robot_radius``; see the module for what a body touching a region means).

    A path must start within ``start_tolerance`` of its robot's start (default: a millionth of
    the workspace diameter; a flown trajectory is allowed its tracking error)."""
    tol = REL_TOL * scenario.scale
    dim = getattr(scenario, "dim", 2)
    geo = region_geometry(scenario, tol, radius)
    names = scenario.region_names
    problems: list[str] = []
    if len(paths) != scenario.n_robots:
        problems.append(
            f"the plan has {len(paths)} robot path(s), the scenario {scenario.n_robots} robot(s)"
        )
    robots: list[RobotVerdict] = []
    who_visits: dict[str, list[int]] = {n: [] for n in names}
    who_ends: dict[str, list[int]] = {n: [] for n in names}
    who_touches: dict[str, list[int]] = {n: [] for n in names}
    who_touches_end: dict[str, list[int]] = {n: [] for n in names}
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
        visited = tuple(n for n, ok in zip(names, geo.visits(path), strict=True) if ok)
        final = tuple(n for n, ok in zip(names, geo.ends(path), strict=True) if ok)
        touched = tuple(
            n for n, ok in zip(names, geo.touches(path), strict=True) if ok or n in visited
        )
        touched_end = tuple(
            n for n, ok in zip(names, geo.touches_at_end(path), strict=True) if ok or n in final
        )
        for n in visited:
            who_visits[n].append(r)
        for n in final:
            who_ends[n].append(r)
        for n in touched:
            who_touches[n].append(r)
        for n in touched_end:
            who_touches_end[n].append(r)
        problems.extend(mine)
        length = (
            float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0
        )
        robots.append(RobotVerdict(r, visited, final, tuple(mine), length, touched, touched_end))

    team_visited = tuple(n for n in names if who_visits[n])
    team_final = tuple(n for n in names if who_ends[n])
    team_touched = tuple(n for n in names if who_touches[n])
    team_touched_end = tuple(n for n in names if who_touches_end[n])
    satisfied = evaluate(spec, team_visited, team_final)
    robust = satisfied and robustly_true(
        spec, team_visited, team_touched, team_final, team_touched_end
    )
    if not satisfied:
        problems.extend(_explain(spec, who_visits, who_ends))
    elif not robust:
        problems.extend(_explain_bodies(spec, who_visits, who_ends, who_touches, who_touches_end))
        satisfied = False
    return Verdict(
        ok=not problems,
        spec=format_formula(spec),
        satisfied=satisfied,
        visited=team_visited,
        final=team_final,
        robots=tuple(robots),
        problems=tuple(problems),
        touched=team_touched,
        touched_final=team_touched_end,
    )


def robustly_true(spec: Formula, visited, touched, final, touched_final) -> bool:
    """Kleene's three-valued value of ``spec`` is true: an atom is true when the team's centres
    visit (end in) the region, false when no body touches it (at the end), else unknown."""
    vis, tch, fin, tfin = set(visited), set(touched) | set(visited), set(final), set(touched_final)
    tfin |= fin

    def ev(g: Formula):
        if isinstance(g, Const):
            return g.value
        if isinstance(g, Visit):
            return True if g.region in vis else (None if g.region in tch else False)
        if isinstance(g, Final):
            return True if g.region in fin else (None if g.region in tfin else False)
        if isinstance(g, Not):
            v = ev(g.arg)
            return None if v is None else not v
        if isinstance(g, And | Or):
            vals = [ev(a) for a in g.args]
            stop = isinstance(g, Or)  # Or: any True wins; And: any False wins
            if any(v is stop for v in vals):
                return stop
            return None if any(v is None for v in vals) else not stop
        if isinstance(g, Implies):
            return ev(Or((Not(g.left), g.right)))
        if isinstance(g, Iff):
            a, b = ev(g.left), ev(g.right)
            return None if a is None or b is None else a == b
        raise TypeError(f"not a formula node: {g!r}")

    return ev(spec) is True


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
