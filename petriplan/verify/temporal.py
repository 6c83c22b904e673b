"""Temporal verification: the team's word read off timed trajectories, judged against an LTL
formula, a regular mission or a Büchi automaton.

Like :mod:`petriplan.verify` it uses only the scenario's geometry and the trajectories, with the
same predicates (a region is *observed* while some robot is in its interior shrunk by
``1e-9`` x the workspace diameter; 3D: the drones' prisms, :mod:`petriplan.scenario.shapes3d`).

**The team's word.**  Each robot's trajectory is piecewise linear between its timed points
``[t, x, y(, z)]`` and the robot stays at its last point.  The instants where some robot
crosses the boundary of some region's interior are computed exactly (segment against
boundary); between two consecutive instants the observed set is constant, and the trajectories
are sampled there (at the midpoint).  The word is the sequence of observed sets, each kept once
while it lasts (consecutive repetitions removed), starting with the observation at time 0.  A
plan that stops extends it forever with its last letter (the robots stay), as in the seed; a
plan with a suffix cycle (the trajectories of one period, starting where the prefix ends) gives
the lasso ``prefix . cycle^omega``.  Instants alone (a robot touching a boundary) are no
letters.  The mission reads this word restricted to the regions it names (repetitions removed
again, :func:`mission_word`), as the planners do: ``X`` is therefore "at the next change of
the observed set of the mission's regions"; the verdict's ``word`` keeps every region.

**Selectors.**  A mission of a heterogeneous team may name ``Y1@r1`` (robot r1 is in Y1) and
``Y1@ground`` (some robot of type ground is in Y1); the letters then hold these too, for the
selectors the mission names (:func:`selectors_of`).

**Counts.**  A proposition ``count(Y@NAME)>=n`` holds while at least n robots (of the
selector) have their centres in Y; with a ``radius`` (2D) a count that bodies partly in Y
could decide either way is undecided, a problem (:func:`verify_timed`).

The checks: every trajectory starts at its robot's start, its times never decrease, it stays
in free space and out of where its robot's type may not be (:func:`~petriplan.verify.regions.
zone_entry`); a cycle starts and ends where the prefix ends; the word satisfies the mission.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import shapely
from shapely.geometry import LineString

from petriplan.paths.timing import sample
from petriplan.spec.automata import count_proposition
from petriplan.verify.regions import (
    REL_TOL,
    RegionGeometry2D,
    RegionGeometry3D,
    region_geometry,
    zone_entry,
)

if TYPE_CHECKING:
    from petriplan.scenario import Scenario, Scenario3D

__all__ = [
    "TemporalVerdict",
    "team_word",
    "verify_timed",
    "mission_holds",
    "observed_regions",
    "selectors_of",
    "robot_propositions",
    "CountAtom",
    "counts_of",
    "segment_crossings",
    "checked_trajectories",
    "selector_members",
]


@dataclass(frozen=True)
class TemporalVerdict:
    """The judgement of timed trajectories against a temporal mission.

    Attributes
    ----------
    ok
        No problem at all: the trajectories are sound and the word satisfies the mission.
    spec
        The mission, as text.
    satisfied
        The team's word satisfies the mission.
    word, times, cycle
        The team's word (letters are region names), when each letter begins, and one period
        of the suffix cycle.
    problems
        What is wrong, one line each.
    """

    ok: bool
    spec: str
    satisfied: bool
    #: the word's letters (region names), from time 0
    word: tuple[tuple[str, ...], ...]
    #: the time each letter of ``word`` begins
    times: tuple[float, ...]
    #: one period of the suffix cycle (empty: the last letter repeats forever)
    cycle: tuple[tuple[str, ...], ...]
    problems: tuple[str, ...]

    def summary(self) -> str:
        """One line when the plan is good, else its problems, one a line."""
        if self.ok:
            tail = " (then the cycle forever)" if self.cycle else " (the last one forever)"
            return (
                f"the plan meets the mission '{self.spec}' on the team's word of "
                f"{len(self.word)} letter(s){tail}"
            )
        return "the plan does not meet the mission:\n  - " + "\n  - ".join(self.problems)


def format_letter(letter: Sequence[str]) -> str:
    return "{" + ", ".join(letter) + "}"


def segment_crossings(bounds: Sequence[Any], a: np.ndarray, b: np.ndarray) -> list[float]:
    """The fractions of the segment a -> b at which it meets each of ``bounds`` (boundaries)."""
    d = b - a
    dd = float(d @ d)
    if dd <= 0:
        return []
    seg = LineString([a, b])
    out: list[float] = []
    for bd in bounds:
        hit = shapely.intersection(seg, bd)
        if not hit.is_empty:
            out.extend(float(((p - a) @ d) / dd) for p in shapely.get_coordinates(hit))
    return out


class _Regions2D:
    def __init__(self, scenario: Scenario, tol: float):
        self.geo = RegionGeometry2D(scenario, tol)
        self.bounds = [inner.boundary for inner in self.geo.interiors]

    def crossings(self, a: np.ndarray, b: np.ndarray) -> list[float]:
        return segment_crossings(self.bounds, a, b)

    def observed(self, pts: np.ndarray) -> np.ndarray:
        """(len(pts), n_regions) bool."""
        return (
            np.stack(
                [
                    shapely.intersects_xy(inner, pts[:, 0], pts[:, 1])
                    for inner in self.geo.interiors
                ],
                axis=1,
            )
            if self.geo.interiors
            else np.zeros((len(pts), 0), dtype=bool)
        )


class _Regions3D:
    def __init__(self, scenario: Scenario3D, tol: float):
        self.geo = RegionGeometry3D(scenario, tol)
        self.tol = tol
        self.fps = []
        for r in self.geo.regions:
            inner = r.footprint.buffer(-tol, join_style="mitre") if tol > 0 else r.footprint
            self.fps.append((inner, inner.boundary, r.zmin + tol, r.zmax - tol))

    def crossings(self, a: np.ndarray, b: np.ndarray) -> list[float]:
        d = b - a
        out: list[float] = []
        for _inner, bd, zlo, zhi in self.fps:
            if abs(d[2]) > 0:
                for z in (zlo, zhi):
                    out.append(float((z - a[2]) / d[2]))
            dxy = d[:2]
            dd = float(dxy @ dxy)
            if dd > 0 and not bd.is_empty:
                hit = shapely.intersection(LineString([a[:2], b[:2]]), bd)
                if not hit.is_empty:
                    for p in shapely.get_coordinates(hit):
                        out.append(float(((p - a[:2]) @ dxy) / dd))
        return out

    def observed(self, pts: np.ndarray) -> np.ndarray:
        return (
            np.stack([r.contains_points(pts, self.tol) for r in self.geo.regions], axis=1)
            if self.geo.regions
            else np.zeros((len(pts), 0), dtype=bool)
        )


def _regions(scenario: Scenario | Scenario3D) -> _Regions2D | _Regions3D:
    tol = REL_TOL * scenario.scale
    if scenario.dim == 3:
        return _Regions3D(scenario, tol)
    return _Regions2D(scenario, tol)


def observed_regions(scenario: Scenario | Scenario3D, points: np.ndarray) -> np.ndarray:
    """(n, n_regions) bool: which region interiors contain each point (the verifier's
    predicate)."""
    return _regions(scenario).observed(np.asarray(points, dtype=float))


def selectors_of(propositions: Iterable[str]) -> tuple[str, ...]:
    """The robot and type names that propositions ``Y1@NAME`` (and counts
    ``count(Y1@NAME)>=n``) name, sorted."""
    atoms = [c[0] if (c := count_proposition(p)) is not None else p for p in propositions]
    return tuple(sorted({p.partition("@")[2] for p in atoms if "@" in p}))


@dataclass(frozen=True)
class CountAtom:
    """A count proposition ``count(Y@NAME)>=n`` of a temporal mission: at least ``n`` robots
    (covered by the selector NAME, or any) are in region ``Y`` at once."""

    name: str
    region: str
    selector: str | None
    n: int


def counts_of(propositions: Iterable[str]) -> tuple[CountAtom, ...]:
    """The count propositions among ``propositions``
    (:func:`~petriplan.spec.automata.count_name`)."""
    out = []
    for p in propositions:
        c = count_proposition(p)
        if c is not None:
            region, at, who = c[0].partition("@")
            out.append(CountAtom(p, region, who if at else None, c[1]))
    return tuple(out)


class _Bodies2D:
    """Where a robot's body (a disk of the radius) meets a counted region's interior: the
    region grown by the radius (less the tolerance), for the counts' third value."""

    def __init__(self, scenario: Scenario, counts: Sequence[CountAtom], radius: float, tol: float):
        polys = dict(zip(scenario.region_names, scenario.region_polygons, strict=True))
        self.grown = [polys[c.region].buffer(max(radius - tol, 0.0)) for c in counts]
        self.bounds = [g.boundary for g in self.grown]

    def crossings(self, a: np.ndarray, b: np.ndarray) -> list[float]:
        return segment_crossings(self.bounds, a, b)

    def observed(self, pts: np.ndarray) -> np.ndarray:
        cols = [shapely.intersects_xy(g, pts[:, 0], pts[:, 1]) for g in self.grown]
        return np.stack(cols, axis=1) if cols else np.zeros((len(pts), 0), dtype=bool)


def selector_members(scenario: Scenario | Scenario3D, selector: str) -> list[int]:
    """The robots a selector covers: the robot of that name, or the robots of that type."""
    return [
        r
        for r, (name, kind) in enumerate(
            zip(scenario.robot_names, scenario.robot_types, strict=True)
        )
        if selector in (name, kind)
    ]


def robot_propositions(
    scenario: Scenario | Scenario3D, r: int, regions: Iterable[str], selectors: Sequence[str]
) -> set[str]:
    """What robot ``r`` in ``regions`` shows: the regions, and ``Y@s`` for every region ``Y``
    and every selector ``s`` of ``selectors`` that covers the robot (its name or type)."""
    inside = list(regions)
    mine = [s for s in selectors if s in (scenario.robot_names[r], scenario.robot_types[r])]
    return set(inside) | {f"{y}@{s}" for s in mine for y in inside}


def _event_times(
    reg: _Regions2D | _Regions3D | _Bodies2D, timed: Sequence[np.ndarray]
) -> np.ndarray:
    ev = []
    for tr in timed:
        t, p = tr[:, 0], tr[:, 1:]
        for j in range(len(tr) - 1):
            if t[j + 1] <= t[j] or np.array_equal(p[j], p[j + 1]):
                continue
            for u in reg.crossings(p[j], p[j + 1]):
                if 0.0 <= u <= 1.0:
                    ev.append(t[j] + u * (t[j + 1] - t[j]))
        ev.extend([float(t[0]), float(t[-1])])
    return np.unique(np.asarray(ev, dtype=float))


def team_word(
    scenario: Scenario | Scenario3D,
    timed: Sequence[np.ndarray],
    *,
    t_begin: float | None = None,
    selectors: Sequence[str] = (),
    counts: Sequence[CountAtom] = (),
    radius: float = 0.0,
    undecided: list[str] | None = None,
) -> tuple[list[tuple[str, ...]], list[float]]:
    """The reduced word of timed trajectories (one ``[[t, x, y(, z)], ...]`` array per robot)
    and the time each letter begins.  ``t_begin`` (default: the earliest time) is where the
    word starts; letters also hold ``Y@s`` for the ``selectors`` s (robot or type names) that
    cover a robot in region ``Y``, and the ``counts`` that hold: at least ``n`` robots' centres
    in the region at once.  With a ``radius`` (2D), a count that the robots' bodies partly in
    its region could decide either way is undecided: a line for ``undecided``."""
    reg = _regions(scenario)
    arrs = [np.asarray(t, dtype=float) for t in timed]
    from petriplan.scenario import Scenario as Planar

    bodies = None
    if counts and radius > 0 and isinstance(scenario, Planar):
        bodies = _Bodies2D(scenario, counts, radius, REL_TOL * scenario.scale)
    events = _event_times(reg, arrs)
    if bodies is not None:
        events = np.unique(np.r_[events, _event_times(bodies, arrs)])
    t0 = float(min(a[0, 0] for a in arrs)) if t_begin is None else float(t_begin)
    events = events[events >= t0]
    t_end = float(max(a[-1, 0] for a in arrs))
    # keep distinct instants (merge round-off)
    span = max(t_end - t0, 1.0)
    keep = np.r_[True, np.diff(events) > 1e-12 * span] if len(events) else np.zeros(0, bool)
    events = events[keep]
    samples = [t0]
    starts = [t0]
    for a, b in zip(events[:-1], events[1:], strict=True):
        if b > t0:
            samples.append(0.5 * (max(a, t0) + b))
            starts.append(max(a, t0))
    samples.append(t_end + 1.0)
    starts.append(t_end)
    ts = np.asarray(samples)
    G = len(scenario.region_names)
    obs = np.zeros((len(ts), G * (1 + len(selectors))), dtype=bool)
    groups = [selector_members(scenario, s) for s in selectors] if selectors else []
    seen = []
    for r, a in enumerate(arrs):
        pts = sample(a, ts)
        here = reg.observed(pts)
        seen.append((here, None if bodies is None else bodies.observed(pts)))
        obs[:, :G] |= here
        for k, members in enumerate(groups, start=1):
            if r in members:
                obs[:, k * G : (k + 1) * G] |= here
    counted = _count_columns(scenario, counts, seen, starts, undecided)
    obs = np.concatenate([obs, counted], axis=1)
    names = [*scenario.region_names]
    names += [f"{y}@{s}" for s in selectors for y in scenario.region_names]
    names += [c.name for c in counts]
    word: list[tuple[str, ...]] = []
    times: list[float] = []
    for row, s in zip(obs, starts, strict=True):
        letter = tuple(n for n, on in zip(names, row, strict=True) if on)
        if not word or word[-1] != letter:
            word.append(letter)
            times.append(float(s))
    return word, times


def _count_columns(
    scenario: Scenario | Scenario3D,
    counts: Sequence[CountAtom],
    seen: Sequence[tuple[np.ndarray, np.ndarray | None]],
    starts: Sequence[float],
    undecided: list[str] | None,
) -> np.ndarray:
    """(samples, counts) bool: whether each count holds at each sample, read on the robots'
    centres (``seen``: per robot, its centre's regions and, with bodies, where its body meets
    each counted region); a count the bodies leave open is reported to ``undecided``."""
    out = np.zeros((len(starts), len(counts)), dtype=bool)
    names = list(scenario.region_names)
    for k, c in enumerate(counts):
        g = names.index(c.region)
        members = range(len(seen)) if c.selector is None else selector_members(scenario, c.selector)
        lo = np.zeros(len(starts), dtype=np.int64)
        hi = np.zeros(len(starts), dtype=np.int64)
        for r in members:
            centre, body = seen[r]
            lo += centre[:, g]
            hi += centre[:, g] if body is None else centre[:, g] | body[:, k]
        out[:, k] = lo >= c.n
        open_ = (lo < c.n) & (hi >= c.n)
        if undecided is not None and open_.any():
            i = int(np.flatnonzero(open_)[0])
            undecided.append(
                f"'{c.name}' is undecided from t = {starts[i]:.4g}: {int(lo[i])} robot(s) in "
                f"{c.region}, {int(hi[i])} with the bodies partly in it"
            )
    return out


def mission_word(
    spec, prefix: Sequence[tuple[str, ...]], cycle: Sequence[tuple[str, ...]] = ()
) -> tuple[list[tuple[str, ...]], list[tuple[str, ...]]]:
    """The word a mission reads: each letter restricted to the mission's propositions, then
    repetitions removed again (in the cycle, also against the letter before it).  A region the
    mission does not name is invisible to it, as in the planners' word; without this a robot
    passing such a region would add a letter and shift every ``X``."""
    props = getattr(spec, "propositions", None)
    if props is None:
        return list(prefix), list(cycle)
    keep = frozenset(props)
    seen: list[tuple[str, ...]] = []
    for x in prefix:
        y = tuple(n for n in x if n in keep)
        if not seen or seen[-1] != y:
            seen.append(y)
    seen_cycle: list[tuple[str, ...]] = []
    for x in cycle:
        y = tuple(n for n in x if n in keep)
        if (seen_cycle[-1] if seen_cycle else seen[-1] if seen else None) != y:
            seen_cycle.append(y)
    return seen, seen_cycle


def mission_holds(spec, prefix, cycle=()) -> bool:
    """Evaluate a mission (an :class:`~petriplan.spec.ltl.LtlFormula`, a
    :class:`~petriplan.spec.regex.RegularMission`, an
    :class:`~petriplan.spec.automata.Automaton` or any mission that carries its automaton as
    ``automaton``, e.g. an omega-regular one) on ``prefix . cycle^omega`` (letters are
    region-name sets)."""
    from petriplan.spec.automata import Automaton, accepts_lasso, letter_mask
    from petriplan.spec.ltl import LtlFormula, evaluate_lasso
    from petriplan.spec.regex import RegularMission, regex_matches

    if isinstance(spec, LtlFormula):
        return evaluate_lasso(spec.tree, prefix, cycle)
    if isinstance(spec, RegularMission):
        return regex_matches(spec, prefix, cycle)
    aut = spec if isinstance(spec, Automaton) else getattr(spec, "automaton", None)
    if isinstance(aut, Automaton):
        props = aut.propositions
        return accepts_lasso(
            aut, [letter_mask(x, props) for x in prefix], [letter_mask(x, props) for x in cycle]
        )
    raise TypeError(f"not a temporal mission: {type(spec).__name__}")


def _explain(spec, prefix, cycle) -> list[str]:
    from petriplan.spec.ltl import LtlFormula, evaluate_lasso, format_ltl

    shown = ", ".join(format_letter(x) for x in prefix[:12]) + (", ..." if len(prefix) > 12 else "")
    tail = (
        " then repeating " + ", ".join(format_letter(x) for x in cycle)
        if cycle
        else " (the last letter forever)"
    )
    out = []
    if isinstance(spec, LtlFormula) and spec.tree.op == "and":
        for c in spec.tree.args:
            if not evaluate_lasso(c, prefix, cycle):
                out.append(f"'{format_ltl(c)}' is false on the team's word")
    out.append(f"the team's word is {shown}{tail}")
    return out


def checked_trajectories(
    scenario: Scenario | Scenario3D,
    geo: RegionGeometry2D | RegionGeometry3D,
    trs: Sequence[Sequence[Sequence[float]] | np.ndarray],
    what: str,
    problems: list[str],
) -> list[np.ndarray] | None:
    """The trajectories as arrays, their problems added to ``problems`` (a robot where its type
    may not be among them); None when they are too broken to read a word from."""
    dim = scenario.dim
    if len(trs) != scenario.n_robots:
        problems.append(
            f"the {what} has {len(trs)} trajectory(ies), the scenario {scenario.n_robots} robot(s)"
        )
        return None
    out = []
    for r, raw in enumerate(trs):
        a = np.asarray(raw, dtype=float)
        if a.ndim != 2 or a.shape[0] == 0 or a.shape[1] != dim + 1:
            row = "[t, x, y, z]" if dim == 3 else "[t, x, y]"
            problems.append(f"robot {r}: the {what} is not a list of {row} rows")
            return None
        if not np.isfinite(a).all():
            problems.append(f"robot {r}: the {what} has non-finite values")
            return None
        if (np.diff(a[:, 0]) < 0).any():
            problems.append(f"robot {r}: the {what}'s times decrease")
        hit = geo.collision(a[:, 1:])
        if hit is not None:
            i, why = hit
            problems.append(f"robot {r}: {what} segment {i} {why}")
        kind = scenario.robot_types[r]
        entry = zone_entry(scenario, kind, a[:, 1:], geo.tol)
        if entry is not None:
            problems.append(
                f"robot {scenario.robot_names[r]} ({kind}): {what} segment {entry} enters where "
                f"type {kind} may not be (a region it avoids or an obstacle that blocks it)"
            )
        out.append(a)
    return out


def _cycle_word(
    scenario: Scenario | Scenario3D,
    pre: list[np.ndarray],
    cyc: list[np.ndarray],
    word: list[tuple[str, ...]],
    allowed: float,
    problems: list[str],
    selectors: Sequence[str] = (),
    counts: Sequence[CountAtom] = (),
    radius: float = 0.0,
) -> list[tuple[str, ...]]:
    """The cycle's letters (repetitions removed, also against the prefix's last letter), its
    problems added to ``problems``."""
    t_end = max(a[-1, 0] for a in pre)
    for r, (a, c) in enumerate(zip(pre, cyc, strict=True)):
        if (
            np.linalg.norm(c[0, 1:] - a[-1, 1:]) > allowed
            or np.linalg.norm(c[-1, 1:] - c[0, 1:]) > allowed
        ):
            problems.append(f"robot {r}: the cycle does not start and end where the prefix ends")
        if c[0, 0] < t_end - 1e-9 * max(1.0, t_end):
            problems.append(f"robot {r}: the cycle begins before the prefix ends")
    letters, _ = team_word(
        scenario, cyc, selectors=selectors, counts=counts, radius=radius, undecided=problems
    )
    cyc_word: list[tuple[str, ...]] = []
    for x in letters:
        if (cyc_word[-1] if cyc_word else word[-1]) != x:
            cyc_word.append(x)
    if cyc_word and cyc_word[-1] != word[-1]:
        problems.append("the cycle does not come back to the observation it began with")
    return cyc_word


def verify_timed(
    scenario: Scenario | Scenario3D,
    spec: Any,
    timed: Sequence[Sequence[Sequence[float]] | np.ndarray],
    *,
    cycle: Sequence[Sequence[Sequence[float]] | np.ndarray] | None = None,
    start_tolerance: float | None = None,
    radius: float = 0.0,
) -> TemporalVerdict:
    """Judge timed trajectories against a temporal mission on the scenario's geometry alone.

    Parameters
    ----------
    scenario
        The scenario (2D or 3D).
    spec
        The mission: an LTL formula, a regular mission or a Büchi automaton
        (see :func:`mission_holds`).
    timed
        One trajectory per robot, rows ``[t, x, y(, z)]``.
    cycle
        One period of a suffix cycle per robot (None: the robots stay at their last point).
    start_tolerance
        How far a trajectory may start from its robot's start (default: a millionth of the
        workspace diameter).
    radius
        The robots' radius for the mission's counts (2D): a count that robots whose bodies are
        partly in its region could decide either way is undecided, a problem (0: the centres
        alone, as every other proposition is read).

    Returns
    -------
    TemporalVerdict
        The team's word and every problem found.
    """
    tol = REL_TOL * scenario.scale
    geo = region_geometry(scenario, tol)
    problems: list[str] = []
    text = str(getattr(spec, "text", None) or getattr(spec, "source", None) or spec)
    if hasattr(spec, "normalized") and spec.normalized:
        text = spec.normalized

    pre = checked_trajectories(scenario, geo, timed, "trajectory", problems)
    cyc = (
        checked_trajectories(scenario, geo, cycle, "cycle", problems) if cycle is not None else None
    )
    if pre is None or (cycle is not None and cyc is None):
        return TemporalVerdict(False, text, False, (), (), (), tuple(problems))
    allowed = 1e3 * tol if start_tolerance is None else start_tolerance
    for r, a in enumerate(pre):
        if np.linalg.norm(a[0, 1:] - scenario.robots[r]) > allowed:
            problems.append(f"robot {r}: the trajectory does not start at the robot's start")
    props = getattr(spec, "propositions", ())
    selectors, counts = selectors_of(props), counts_of(props)
    word, times = team_word(
        scenario, pre, selectors=selectors, counts=counts, radius=radius, undecided=problems
    )
    cyc_word = (
        _cycle_word(scenario, pre, cyc, word, allowed, problems, selectors, counts, radius)
        if cyc is not None
        else []
    )
    seen, seen_cycle = mission_word(spec, word, cyc_word)
    satisfied = mission_holds(spec, seen, seen_cycle)
    if not satisfied:
        problems.extend(_explain(spec, seen, seen_cycle))
    return TemporalVerdict(
        ok=not problems,
        spec=text,
        satisfied=satisfied,
        word=tuple(word),
        times=tuple(times),
        cycle=tuple(cyc_word),
        problems=tuple(problems),
    )
