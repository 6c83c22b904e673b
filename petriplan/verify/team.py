"""The verifier's reading of missions that tell robots apart: selectors and counts.

``Y1@ground`` holds when some robot of type ground (or named ground) visits Y1, ``Y1@r1`` when
robot r1 does; ``count(final(Depot@ground)) >= 2`` when at least two ground robots end in
Depot.  As for the team's atoms (:mod:`petriplan.verify.boolean`), each robot is read twice:
its centre (a visit) and its body (a touch); an atom whose robots' bodies touch the region
without their centres entering it is undecided, and a count lies between the robots whose
centres count and those whose bodies might.  The mission must be true in Kleene's logic.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any, Protocol

import numpy as np
from shapely.geometry import LineString

from petriplan.spec.automata import Automaton, accepts_lasso, letter_names
from petriplan.spec.boolean import (
    And,
    Const,
    Count,
    Final,
    Formula,
    Iff,
    Implies,
    Not,
    Or,
    Visit,
    atoms,
    format_formula,
    selectors_used,
)
from petriplan.verify.temporal import observed_regions

__all__ = [
    "kleene",
    "needs_team_reading",
    "robot_word",
    "task_problems",
    "team_problems",
    "team_value",
]


class Reading(Protocol):
    """What the verifier read of one robot (a :class:`~petriplan.verify.RobotVerdict`)."""

    @property
    def visited(self) -> tuple[str, ...]: ...
    @property
    def final(self) -> tuple[str, ...]: ...
    @property
    def touched(self) -> tuple[str, ...]: ...
    @property
    def touched_final(self) -> tuple[str, ...]: ...


def needs_team_reading(spec: Formula) -> bool:
    """Whether ``spec`` names robots or types, or counts."""
    return bool(selectors_used(spec)) or any(isinstance(a, Count) for a in atoms(spec))


def _compare(lo: int, hi: int, op: str, n: int) -> bool | None:
    """``c op n`` for every ``c`` in ``lo..hi``: True for all, False for none, else None."""
    table = {
        ">=": lambda c: c >= n,
        ">": lambda c: c > n,
        "<=": lambda c: c <= n,
        "<": lambda c: c < n,
        "==": lambda c: c == n,
        "!=": lambda c: c != n,
    }
    test = table[op]
    values = {test(c) for c in range(lo, hi + 1)}
    return values.pop() if len(values) == 1 else None


def team_value(
    spec: Formula,
    robots: Sequence[Reading],
    names: Sequence[str],
    types: Sequence[str],
    *,
    bodies: bool,
) -> bool | None:
    """Kleene's value of ``spec`` on the robots' readings (``bodies=False``: the centres
    alone, two-valued).

    Parameters
    ----------
    spec : Formula
        The mission.
    robots : sequence of RobotVerdict
        Every robot's reading, in robot order.
    names, types : sequence of str
        Every robot's name and type.
    bodies : bool
        Whether a body touching a region leaves its atom undecided.
    """

    def mine(who: str | None) -> list[int]:
        return [r for r in range(len(robots)) if who is None or who in (names[r], types[r])]

    def holds(a: Visit | Final, r: int) -> tuple[bool, bool]:
        """(centre, body) of robot r for the atom."""
        rv = robots[r]
        if isinstance(a, Visit):
            return a.region in rv.visited, a.region in rv.visited or a.region in rv.touched
        end = a.region in rv.final
        return end, end or a.region in rv.touched_final

    def atom(a: Visit | Final) -> bool | None:
        seen = [holds(a, r) for r in mine(a.who)]
        if any(c for c, _ in seen):
            return True
        return None if bodies and any(b for _, b in seen) else False

    def count(c: Count) -> bool | None:
        seen = [holds(c.atom, r) for r in mine(c.atom.who)]
        lo = sum(1 for x, _ in seen if x)
        hi = sum(1 for x, b in seen if x or b) if bodies else lo
        return _compare(lo, hi, c.op, c.n)

    def leaf(g: Formula) -> bool | None:
        if isinstance(g, Count):
            return count(g)
        if isinstance(g, Visit | Final):
            return atom(g)
        raise TypeError(f"not a formula node: {g!r}")

    return kleene(spec, leaf)


def kleene(spec: Formula, leaf: Callable[[Formula], bool | None]) -> bool | None:
    """Kleene's three-valued value of ``spec`` (None: unknown), its atoms valued by ``leaf``."""

    def ev(g: Formula) -> bool | None:
        if isinstance(g, Const):
            return g.value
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
        return leaf(g)

    return ev(spec)


def team_problems(
    spec: Formula, robots: Sequence[Reading], names: Sequence[str], types: Sequence[str]
) -> list[str]:
    """Why ``spec`` does not hold: one line per top-level conjunct that is not true, saying
    which robots visit / end in its regions."""
    conjuncts = spec.args if isinstance(spec, And) else (spec,)
    out = []
    for c in conjuncts:
        centres = team_value(c, robots, names, types, bodies=False)
        if centres is True and team_value(c, robots, names, types, bodies=True) is True:
            continue
        facts = []
        for a in sorted(atoms(c), key=format_formula):
            inner = a.atom if isinstance(a, Count) else a
            if not isinstance(inner, Visit | Final):
                continue
            field = "visited" if isinstance(inner, Visit) else "final"
            who = [names[r] for r, rv in enumerate(robots) if inner.region in getattr(rv, field)]
            verb = "visit" if isinstance(inner, Visit) else "end in"
            facts.append(f"{verb} {inner.region}: {', '.join(who) or 'no robot'}")
        how = "false" if centres is not True else "undecided for the robots' bodies"
        out.append(f"'{format_formula(c)}' is {how} ({'; '.join(sorted(set(facts)))})")
    return out


def _crossings_2d(scenario: Any, a: np.ndarray, b: np.ndarray, regions: Sequence[str]) -> list:
    """Where the segment a-b meets the boundaries of ``regions`` (fractions of its length)."""
    seg = LineString([a, b])
    polys = dict(zip(scenario.region_names, scenario.region_polygons, strict=True))
    ts = []
    length = float(np.linalg.norm(b - a))
    for name in regions:
        hit = seg.intersection(polys[name].boundary)
        for g in getattr(hit, "geoms", [hit]):
            if g.is_empty:
                continue
            for x, y in np.asarray(g.coords if hasattr(g, "coords") else [], dtype=float):
                ts.append(float(np.linalg.norm(np.array([x, y]) - a)) / max(length, 1e-300))
    return ts


def _crossings_3d(scenario: Any, a: np.ndarray, b: np.ndarray, regions: Sequence[str]) -> list:
    prisms = dict(zip(scenario.region_names, scenario.region_prisms, strict=True))
    ts = []
    d = b - a
    for name in regions:
        pr = prisms[name]
        for z in (pr.zmin, pr.zmax):
            if abs(d[2]) > 1e-15:
                ts.append((z - a[2]) / d[2])
        flat = LineString([a[:2], b[:2]])
        hit = flat.intersection(pr.footprint.boundary)
        length = float(np.linalg.norm(d[:2]))
        for g in getattr(hit, "geoms", [hit]):
            if g.is_empty or not hasattr(g, "coords"):
                continue
            for x, y in np.asarray(g.coords, dtype=float):
                ts.append(float(np.linalg.norm(np.array([x, y]) - a[:2])) / max(length, 1e-300))
    return ts


def robot_word(scenario: Any, path: np.ndarray, automaton: Automaton) -> list[int]:
    """The letters one robot reads along its path: the sets of ``automaton``'s regions whose
    interiors hold it, as the path runs (each change once; exact: every segment is cut where
    it meets a region's boundary)."""
    path = np.asarray(path, dtype=float)
    props = list(automaton.propositions)
    cross = _crossings_3d if scenario.dim == 3 else _crossings_2d
    points = [path[0]]
    for a, b in zip(path[:-1], path[1:], strict=True):
        ts = sorted({0.0, 1.0, *(t for t in cross(scenario, a, b, props) if 0.0 < t < 1.0)})
        for t0, t1 in zip(ts[:-1], ts[1:], strict=True):
            points.append(a + 0.5 * (t0 + t1) * (b - a))
            points.append(a + t1 * (b - a))
    seen = observed_regions(scenario, np.asarray(points))
    cols = [list(scenario.region_names).index(p) for p in props]
    letters: list[int] = []
    for row in seen[:, cols]:
        letter = int(sum(1 << g for g, inside in enumerate(row) if inside))
        if not letters or letters[-1] != letter:
            letters.append(letter)
    return letters


def task_problems(
    scenario: Any, paths: Sequence[np.ndarray], tasks: Mapping[str, Automaton]
) -> list[str]:
    """A line for every robot whose path does not do its own task (its word, then its last
    letter forever, is not accepted)."""
    out = []
    for name, aut in tasks.items():
        r = list(scenario.robot_names).index(name)
        word = robot_word(scenario, paths[r], aut)
        if not accepts_lasso(aut, word):
            shown = " ".join(
                "{" + ",".join(letter_names(x, aut.propositions)) + "}" for x in word[:12]
            )
            out.append(f"robot {name} does not do its task '{aut.source}' (it reads {shown})")
    return out
