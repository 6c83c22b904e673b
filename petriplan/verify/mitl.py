"""MITL verification: the plan's timed trajectories judged against a MITL mission, exactly.

**Signals.**  Each robot's trajectory is piecewise linear between its rows ``[t, x, y(, z)]``;
before its first row it is at its first point, after its last row it stays at its last point
forever.  A robot is *in* region R for the closure of the set of instants its position is in
R's interior: a finite union of closed time intervals.  They are computed exactly: every
segment is cut where it crosses the boundary of some region (segment against polygon, and in
3D against the prisms' floors and ceilings), so that on each piece the robot is inside a region
or outside it throughout; a piece is inside when its midpoint is in the region's interior
shrunk by ``1e-9`` x the workspace diameter (the temporal verifier's predicate,
:func:`~petriplan.verify.temporal.observed_regions`: a robot grazing a boundary is not in).
The atom ``R`` holds while at least one robot is in R (the union over robots), ``R@NAME``
while robot NAME, or a robot of type NAME, is.

**Time.**  Every instant where an atom changes is read to the nanosecond (rounded to the
nearest multiple of ``1e-9`` s), and so are the formula's interval bounds; from there on the
evaluation is exact integer arithmetic.  So a stay of exactly 10 s satisfies ``G[0,10]`` even
when its crossings are computed with round-off, and one of 9.999999 s does not.

**Operators** (Maler and Nickovic 2004) on lists of disjoint intervals of ``[0, inf)`` whose
ends are each open or closed (:class:`Span`): negation is the complement (the complement of
a closed stay is open: ``Y1 & !Y1`` holds nowhere); ``F[a,b] p`` holds on every
``(l - b, u - a)`` for a maximal interval ``(l, u)`` of p, each end as closed as p's;
``G[a,b] p`` is ``!F[a,b] !p``; ``p U[a,b] q`` holds on
``J /\\ F[a,b](q /\\ J+)`` for every maximal interval J of p (``J+``: J with its right end
closed: the strict until needs p on ``[t, t')`` only), and on q itself when ``a = 0``.  The
mission holds when its formula holds at 0.  Everything is exact on the signals above (no
sampling); the cost is linear in the number of intervals per operator (quadratic for U).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import shapely
from shapely.geometry import LineString

from petriplan.spec.automata import proposition_problem
from petriplan.spec.mitl import (
    INF,
    Always,
    And,
    Atom,
    Const,
    Eventually,
    Interval,
    Mitl,
    MitlFormula,
    Not,
    Or,
    Until,
    conjuncts,
    format_mitl,
)
from petriplan.verify.regions import REL_TOL, region_geometry
from petriplan.verify.temporal import (
    checked_trajectories,
    observed_regions,
    segment_crossings,
    selector_members,
)

if TYPE_CHECKING:
    from petriplan.scenario import Scenario, Scenario3D
    from petriplan.scenario.shapes3d import Prism

__all__ = [
    "TICKS",
    "Span",
    "Signal",
    "MitlVerdict",
    "ticks",
    "normalize",
    "complement",
    "intersect",
    "union",
    "eventually",
    "always",
    "until",
    "robot_signals",
    "atom_signals",
    "formula_signal",
    "verify_mitl",
]

#: instants per second: signals and bounds are read to the nanosecond
TICKS = 10**9


class Span(NamedTuple):
    """An interval of time in ticks (nanoseconds): ``lo`` and ``hi`` (``hi`` may be ``inf``,
    never included), each end closed or open."""

    lo: float
    hi: float
    lc: bool = True
    hc: bool = True

    @property
    def empty(self) -> bool:
        return not (self.lo < self.hi or (self.lo == self.hi and self.lc and self.hc))


#: a signal: sorted, disjoint, maximal spans of ``[0, inf)`` where a formula holds
Signal = tuple[Span, ...]

_ALL: Signal = (Span(0, INF, True, False),)


def ticks(seconds: float) -> float:
    """``seconds`` in ticks: the nearest integer number of nanoseconds (``inf`` stays)."""
    return INF if seconds == INF else int(round(seconds * TICKS))


def normalize(spans: Iterable[Span]) -> Signal:
    """The signal of the union of ``spans``: clipped to ``[0, inf)``, sorted, empty spans
    dropped and spans that overlap or touch at an included end merged."""
    kept = []
    for s in spans:
        lo, lc = (0, True) if s.lo < 0 else (s.lo, s.lc)
        span = Span(lo, s.hi, lc, s.hc and s.hi != INF)
        if not span.empty:
            kept.append(span)
    kept.sort(key=lambda s: (s.lo, not s.lc))
    out: list[Span] = []
    for s in kept:
        if out:
            last = out[-1]
            if s.lo < last.hi or (s.lo == last.hi and (last.hc or s.lc)):
                if s.hi > last.hi or (s.hi == last.hi and s.hc and not last.hc):
                    out[-1] = Span(last.lo, s.hi, last.lc, s.hc)
                continue
        out.append(s)
    return tuple(out)


def complement(sig: Signal) -> Signal:
    """Where ``sig`` does not hold, on ``[0, inf)``."""
    out = []
    cur, cur_closed = 0.0, True
    for s in sig:
        out.append(Span(cur, s.lo, cur_closed, not s.lc))
        cur, cur_closed = s.hi, not s.hc
    if cur != INF:
        out.append(Span(cur, INF, cur_closed, False))
    return normalize(out)


def intersect(a: Signal, b: Signal) -> Signal:
    """Where both ``a`` and ``b`` hold."""
    out = []
    i = j = 0
    while i < len(a) and j < len(b):
        x, y = a[i], b[j]
        if x.lo != y.lo:
            lo, lc = (x.lo, x.lc) if x.lo > y.lo else (y.lo, y.lc)
        else:
            lo, lc = x.lo, x.lc and y.lc
        if x.hi != y.hi:
            hi, hc = (x.hi, x.hc) if x.hi < y.hi else (y.hi, y.hc)
        else:
            hi, hc = x.hi, x.hc and y.hc
        out.append(Span(lo, hi, lc, hc))
        if x.hi < y.hi or (x.hi == y.hi and not x.hc):
            i += 1
        else:
            j += 1
    return normalize(out)


def union(*sigs: Signal) -> Signal:
    """Where at least one of ``sigs`` holds."""
    return normalize(s for sig in sigs for s in sig)


def _window(iv: Interval) -> tuple[float, float]:
    return ticks(iv.lo), ticks(iv.hi)


def eventually(sig: Signal, iv: Interval) -> Signal:
    """``F[a,b] sig``: the instants t with ``sig`` at some instant of ``[t + a, t + b]``."""
    a, b = _window(iv)
    return normalize(Span(s.lo - b, s.hi - a, s.lc, s.hc) for s in sig)


def always(sig: Signal, iv: Interval) -> Signal:
    """``G[a,b] sig``: the instants t with ``sig`` at every instant of ``[t + a, t + b]``."""
    return complement(eventually(complement(sig), iv))


def until(p: Signal, q: Signal, iv: Interval) -> Signal:
    """``p U[a,b] q``: the instants t with ``q`` at some ``t'`` in ``[t + a, t + b]`` and ``p``
    at every instant of ``[t, t')`` (Maler and Nickovic's construction, per maximal span of
    ``p``)."""
    out: list[Span] = []
    for J in p:
        closed_right = Span(J.lo, J.hi, J.lc, J.hi != INF)
        reach = intersect((closed_right,), q)
        if reach:
            out.extend(intersect((J,), eventually(reach, iv)))
    if ticks(iv.lo) == 0:
        out.extend(q)
    return normalize(out)


# --------------------------------------------------------------------------------------------
# signals of the trajectories


def _crossings_3d(prisms: Sequence[Prism], a: np.ndarray, b: np.ndarray) -> list[float]:
    """Fractions of the segment a -> b where it meets a prism's floor, ceiling or walls."""
    d = b - a
    out: list[float] = []
    dxy = d[:2]
    dd = float(dxy @ dxy)
    seg = LineString([a[:2], b[:2]]) if dd > 0 else None
    for pr in prisms:
        if abs(d[2]) > 0:
            out.extend(float((z - a[2]) / d[2]) for z in (pr.zmin, pr.zmax))
        if seg is not None:
            hit = shapely.intersection(seg, pr.footprint.boundary)
            if not hit.is_empty:
                out.extend(float(((p - a[:2]) @ dxy) / dd) for p in shapely.get_coordinates(hit))
    return out


Crossing = Callable[[np.ndarray, np.ndarray], list[float]]


def _crossing(scenario: Scenario | Scenario3D) -> Crossing:
    """The fractions of a segment where it meets some region's boundary (true boundaries: a
    signal's ends are the instants of entry and exit, not those of the shrunk interior)."""
    from petriplan.scenario import Scenario3D as Spatial

    if isinstance(scenario, Spatial):
        prisms = scenario.region_prisms
        return lambda p, q: _crossings_3d(prisms, p, q)
    bounds = [poly.boundary for poly in scenario.region_polygons]
    return lambda p, q: segment_crossings(bounds, p, q)


def _pieces(
    cross: Crossing, a: np.ndarray, tol: float
) -> tuple[list[tuple[float, float]], np.ndarray]:
    """One robot's pieces ``(t0, t1)`` (seconds; ``t1`` may be inf) on which it is inside or
    outside each region throughout, and a point of each (its midpoint).  A boundary crossed
    within ``tol`` of a row's point is crossed at that row's instant (a plan that reaches an
    edge's midpoint at a deadline meets it, whatever the rounding of the intersection)."""
    t, pos = a[:, 0], a[:, 1:]
    spans: list[tuple[float, float]] = []
    points: list[np.ndarray] = []
    if t[0] > 0:
        spans.append((0.0, float(t[0])))
        points.append(pos[0])
    for j in range(len(a) - 1):
        dt = t[j + 1] - t[j]
        if dt <= 0:
            continue
        d = pos[j + 1] - pos[j]
        cuts = [0.0, 1.0]
        if np.any(d != 0):
            near = tol / float(np.linalg.norm(d))
            cuts += [u for u in cross(pos[j], pos[j + 1]) if near < u < 1.0 - near]
        cuts = sorted(set(cuts))
        for u0, u1 in zip(cuts[:-1], cuts[1:], strict=True):
            spans.append((float(t[j] + u0 * dt), float(t[j] + u1 * dt)))
            points.append(pos[j] + 0.5 * (u0 + u1) * d)
    spans.append((float(t[-1]), INF))
    points.append(pos[-1])
    return spans, np.asarray(points, dtype=float)


def robot_signals(
    scenario: Scenario | Scenario3D, timed: Sequence[np.ndarray]
) -> list[list[Signal]]:
    """Per robot and region (in ``scenario.region_names`` order), when the robot is in the
    region: the closure of the instants its position is in the region's interior."""
    cross = _crossing(scenario)
    tol = REL_TOL * scenario.scale
    out = []
    for a in timed:
        spans, points = _pieces(cross, np.asarray(a, dtype=float), tol)
        inside = observed_regions(scenario, points)
        per_region = []
        for g in range(len(scenario.region_names)):
            per_region.append(
                normalize(
                    Span(ticks(t0), ticks(t1), True, True)
                    for (t0, t1), on in zip(spans, inside[:, g], strict=True)
                    if on
                )
            )
        out.append(per_region)
    return out


def _atom_robots(scenario: Scenario | Scenario3D, name: str) -> tuple[str, list[int]]:
    """An atom's region and the robots it reads."""
    region, at, who = name.partition("@")
    robots = selector_members(scenario, who) if at else list(range(scenario.n_robots))
    return region, robots


def atom_signals(
    scenario: Scenario | Scenario3D, names: Iterable[str], per_robot: Sequence[Sequence[Signal]]
) -> dict[str, Signal]:
    """The team's signal of each atom: ``R`` while some robot is in R, ``R@NAME`` while
    robot NAME or a robot of type NAME is (``per_robot``: :func:`robot_signals`)."""
    index = {n: g for g, n in enumerate(scenario.region_names)}
    out = {}
    for name in names:
        region, robots = _atom_robots(scenario, name)
        out[name] = union(*(per_robot[r][index[region]] for r in robots))
    return out


def formula_signal(
    t: Mitl, atoms: Mapping[str, Signal], memo: dict[int, Signal] | None = None
) -> Signal:
    """Where the formula ``t`` holds, from the atoms' signals (``memo``: each sub-formula's
    signal by its id, filled in)."""
    memo = {} if memo is None else memo
    key = id(t)
    if key in memo:
        return memo[key]
    if isinstance(t, Const):
        out = _ALL if t.value else ()
    elif isinstance(t, Atom):
        out = atoms[t.name]
    elif isinstance(t, Not):
        out = complement(formula_signal(t.child, atoms, memo))
    elif isinstance(t, And):
        out = _ALL
        for c in t.children:
            out = intersect(out, formula_signal(c, atoms, memo))
    elif isinstance(t, Or):
        out = union(*(formula_signal(c, atoms, memo) for c in t.children))
    elif isinstance(t, Eventually):
        out = eventually(formula_signal(t.child, atoms, memo), t.interval)
    elif isinstance(t, Always):
        out = always(formula_signal(t.child, atoms, memo), t.interval)
    else:
        p, q = formula_signal(t.left, atoms, memo), formula_signal(t.right, atoms, memo)
        out = until(p, q, t.interval)
    memo[key] = out
    return out


def holds_at_zero(sig: Signal) -> bool:
    """Does ``sig`` hold at instant 0?"""
    return bool(sig) and sig[0].lo == 0 and sig[0].lc


# --------------------------------------------------------------------------------------------
# the verdict and its explanations


@dataclass(frozen=True)
class MitlVerdict:
    """The judgement of timed trajectories against a MITL mission.

    Attributes
    ----------
    ok
        No problem at all: the trajectories are sound and they satisfy the mission.
    satisfied
        The mission's formula holds at instant 0.
    text
        The mission, as text.
    problems
        What is wrong, one line each: a broken trajectory, or each top-level conjunct that
        fails, with what failed and when.
    t_end
        The plan's last instant (s): every robot stays where it is from then on.
    """

    ok: bool
    satisfied: bool
    text: str
    problems: tuple[str, ...]
    t_end: float = 0.0

    def summary(self) -> str:
        """One line when the plan is good, else its problems, one a line."""
        if self.ok:
            return (
                f"the plan meets the MITL mission '{self.text}' (judged on the timed "
                f"trajectories; the robots stay where they are from {self.t_end:g} s on)"
            )
        return "the plan does not meet the MITL mission:\n  - " + "\n  - ".join(self.problems)


def _seconds(x: float, *others: float) -> str:
    """Ticks ``x`` in seconds, with the fewest decimals (3 to 9) that tell it from
    ``others``."""
    if x == INF:
        return "inf"
    for digits in range(3, 10):
        text = f"{x / TICKS:.{digits}f}".rstrip("0").rstrip(".")
        if all(o == x or text != f"{o / TICKS:.{digits}f}".rstrip("0").rstrip(".") for o in others):
            return text
    return text


def _span_text(s: Span, *others: float) -> str:
    """``[a, b] s`` (each end as open or closed as it is)."""
    lo, hi = _seconds(s.lo, *others), _seconds(s.hi, *others)
    return f"{'[' if s.lc else '('}{lo}, {hi}{']' if s.hc else ')'} s"


def _when(s: Span, *others: float) -> str:
    """``during [a, b] s``, ``at a s`` or ``from a s on``."""
    if s.hi == INF:
        return f"from {_seconds(s.lo, *others)} s on"
    if s.lo == s.hi:
        return f"at {_seconds(s.lo, *others)} s"
    return f"during {_span_text(s, *others)}"


def _window_span(iv: Interval) -> Span:
    a, b = _window(iv)
    return Span(a, b, True, b != INF)


def _absent(scenario: Scenario | Scenario3D, name: str) -> str:
    """``no robot is in R``, ``robot r1 is not in R``, ``no robot of type ground is in R``."""
    region, at, who = name.partition("@")
    if not at:
        return f"no robot is in {region}"
    if who in scenario.robot_names:
        return f"robot {who} is not in {region}"
    return f"no robot of type {who} is in {region}"


@dataclass
class _Judge:
    """What the explanations read: the scenario, the robots' signals, the atoms' and every
    sub-formula's signal."""

    scenario: Scenario | Scenario3D
    per_robot: list[list[Signal]]
    atoms: dict[str, Signal]
    memo: dict[int, Signal]

    def sig(self, t: Mitl) -> Signal:
        return formula_signal(t, self.atoms, self.memo)

    def present(self, name: str, window: Span) -> str:
        """Which robots of atom ``name`` are in its region during ``window``, and when."""
        region, robots = _atom_robots(self.scenario, name)
        g = self.scenario.region_names.index(region)
        said = []
        for r in robots:
            mine = self.per_robot[r][g]
            if intersect(mine, (window,)):
                first = next(s for s in mine if intersect((s,), (window,)))
                said.append(f"robot {self.scenario.robot_names[r]} is in {region} {_when(first)}")
        return "; ".join(said[:3]) + ("; ..." if len(said) > 3 else "")

    def explain(self, c: Mitl) -> str:
        """Why the top-level conjunct ``c`` does not hold at 0."""
        if isinstance(c, Eventually):
            why = self.eventually(c)
        elif isinstance(c, Always):
            why = self.always(c)
        elif isinstance(c, Until):
            why = self.until(c)
        elif isinstance(c, Atom):
            why = f"{_absent(self.scenario, c.name)} at 0 s"
        elif isinstance(c, Not) and isinstance(c.child, Atom):
            why = self.present(c.child.name, Span(0, 0))
        else:
            why = "it does not hold at 0 s"
        return f"{format_mitl(c)}: {why}"

    def eventually(self, c: Eventually) -> str:
        window = _window_span(c.interval)
        stay = _stay(c.child)
        if stay is not None:
            name, need = stay
            return self.longest_stay(name, need, c.interval)
        sig = self.sig(c.child)
        span = _span_text(window)
        later = [s for s in sig if s.lo >= window.hi]
        earlier = [s for s in sig if s.hi <= window.lo]
        if isinstance(c.child, Atom):
            head = f"{_absent(self.scenario, c.child.name)} during {span}"
            if later:
                return f"{head}; the first arrival is at {_seconds(later[0].lo, window.hi)} s"
            if earlier:
                return f"{head}; the last stay ends at {_seconds(earlier[-1].hi, window.lo)} s"
            return f"{head}, nor ever"
        if window.lo == 0 and window.hi == INF:
            return f"{format_mitl(c.child)} never holds"
        head = f"{format_mitl(c.child)} does not hold during {span}"
        if later:
            return f"{head}; it first holds at {_seconds(later[0].lo, window.hi)} s"
        return f"{head}; it holds only before" if earlier else f"{head}, nor ever"

    def longest_stay(self, name: str, need: float, iv: Interval) -> str:
        a, b = _window(iv)
        window = Span(a, b + need, True, b != INF)
        stays = intersect(self.atoms[name], (window,))
        region = name.partition("@")[0]
        where = "" if (a == 0 and b == INF) else f" during {_span_text(window)}"
        if not stays:
            return f"{_absent(self.scenario, name)}{where}"
        longest = max(s.hi - s.lo for s in stays)
        return (
            f"the longest stay in {region}{where} lasts {_seconds(longest, need)} s "
            f"(it needs {_seconds(need)} s)"
        )

    def always(self, c: Always) -> str:
        window = _window_span(c.interval)
        bad = intersect(complement(self.sig(c.child)), (window,))
        if isinstance(c.child, Not) and isinstance(c.child.child, Atom):
            return self.present(c.child.child.name, window)
        if isinstance(c.child, Atom):
            return f"{_absent(self.scenario, c.child.name)} {_when(bad[0])}"
        return f"{format_mitl(c.child)} fails {_when(bad[0])}"

    def until(self, c: Until) -> str:
        window = _window_span(c.interval)
        q = intersect(self.sig(c.right), (window,))
        right, left = format_mitl(c.right), format_mitl(c.left)
        if not q:
            return f"{right} does not hold {_when(window)}"
        fails = complement(self.sig(c.left))
        x = _seconds(fails[0].lo, q[0].lo) if fails else "?"
        return (
            f"{left} stops holding at {x} s, before {right} holds in the window "
            f"(first at {_seconds(q[0].lo, fails[0].lo if fails else 0)} s)"
        )


def _stay(t: Mitl) -> tuple[str, float] | None:
    """``(R, d)`` when ``t`` is a stay, ``R & G[0,d] R`` (either order), d in ticks."""
    if not isinstance(t, And) or len(t.children) != 2:
        return None
    a, g = t.children
    if isinstance(a, Always):
        a, g = g, a
    if (
        isinstance(a, Atom)
        and isinstance(g, Always)
        and g.child == a
        and g.interval.lo == 0
        and g.interval.bounded
    ):
        return a.name, ticks(g.interval.hi)
    return None


def _name_problems(scenario: Scenario | Scenario3D, formula: MitlFormula) -> list[str]:
    out = []
    for name in formula.propositions:
        problem = proposition_problem(
            name, scenario.region_names, scenario.robot_names, scenario.type_names
        )
        if problem is not None:
            out.append(f"the mission's atom '{name}': {problem[0]}")
    return out


def _motion_problems(
    scenario: Scenario | Scenario3D, arrs: Sequence[np.ndarray], allowed: float
) -> list[str]:
    """Starts, times before 0 and jumps (two rows at one instant, apart)."""
    out = []
    for r, a in enumerate(arrs):
        name = scenario.robot_names[r]
        if np.linalg.norm(a[0, 1:] - scenario.robots[r]) > allowed:
            out.append(f"robot {name}: the trajectory does not start at the robot's start")
        if a[0, 0] < 0:
            out.append(f"robot {name}: the trajectory begins before 0 s ({a[0, 0]:g} s)")
        same = np.flatnonzero(np.diff(a[:, 0]) == 0)
        far = [j for j in same if np.linalg.norm(a[j + 1, 1:] - a[j, 1:]) > allowed]
        if far:
            out.append(
                f"robot {name}: the trajectory jumps at {a[far[0], 0]:g} s (rows {far[0]} and "
                f"{far[0] + 1} are at one instant and apart)"
            )
    return out


#: relative slack on a robot's speed (the rows' times are rounded to the nanosecond)
SPEED_SLACK = 1e-6


def speed_problems(
    scenario: Scenario | Scenario3D, arrs: Sequence[np.ndarray], speeds: Sequence[float]
) -> list[str]:
    """Each robot whose trajectory goes faster than its speed somewhere (the first place)."""
    out = []
    tol = REL_TOL * scenario.scale
    for r, a in enumerate(arrs):
        dt = np.diff(a[:, 0])
        step = np.linalg.norm(np.diff(a[:, 1:], axis=0), axis=1)
        v = float(speeds[r])
        fast = np.flatnonzero((dt > 0) & (step > v * dt * (1 + SPEED_SLACK) + tol))
        if len(fast):
            j = int(fast[0])
            out.append(
                f"robot {scenario.robot_names[r]} moves at {step[j] / dt[j]:.4g} per second "
                f"during [{a[j, 0]:g}, {a[j + 1, 0]:g}] s, faster than its speed {v:g}"
            )
    return out


def verify_mitl(
    scenario: Scenario | Scenario3D,
    formula: MitlFormula,
    timed: Sequence[Sequence[Sequence[float]] | np.ndarray],
    *,
    start_tolerance: float | None = None,
    speeds: Sequence[float] | None = None,
) -> MitlVerdict:
    """Judge timed trajectories against a MITL mission on the scenario's geometry alone.

    Parameters
    ----------
    scenario
        The scenario (2D or 3D).
    formula
        The mission (:func:`~petriplan.spec.mitl.parse_mitl`).
    timed
        One trajectory per robot, rows ``[t, x, y(, z)]`` (seconds, non-decreasing); after its
        last row a robot stays at its last point forever.
    start_tolerance
        How far a trajectory may start from its robot's start (default: a millionth of the
        workspace diameter).
    speeds
        Every robot's speed (units per second): a trajectory faster somewhere is a problem
        (None: not checked).

    Returns
    -------
    MitlVerdict
        Whether the formula holds at 0 (exactly, module docstring), and every problem: a
        trajectory that does not start at its robot's start, goes back in time, jumps, leaves
        free space or enters where its type may not be; each top-level conjunct that fails.
    """
    tol = REL_TOL * scenario.scale
    geo = region_geometry(scenario, tol)
    problems = _name_problems(scenario, formula)
    named_badly = bool(problems)
    arrs = checked_trajectories(scenario, geo, timed, "trajectory", problems)
    if arrs is None or named_badly:
        return MitlVerdict(False, False, formula.text, tuple(problems))
    allowed = 1e3 * tol if start_tolerance is None else start_tolerance
    problems += _motion_problems(scenario, arrs, allowed)
    if speeds is not None:
        problems += speed_problems(scenario, arrs, speeds)
    per_robot = robot_signals(scenario, arrs)
    judge = _Judge(scenario, per_robot, atom_signals(scenario, formula.propositions, per_robot), {})
    satisfied = holds_at_zero(judge.sig(formula.tree))
    if not satisfied:
        problems += [
            judge.explain(c) for c in conjuncts(formula.tree) if not holds_at_zero(judge.sig(c))
        ]
    t_end = max(float(a[-1, 0]) for a in arrs)
    return MitlVerdict(not problems, satisfied, formula.text, tuple(problems), max(t_end, 0.0))
