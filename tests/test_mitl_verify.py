"""The MITL verifier on hand-written timed trajectories (deadlines and stays by a hair, G
windows, until, patrols, unbounded operators after the plan's end, the team's union,
selectors, 2D and 3D) and against an independent brute-force reference: dense sampling of
the trajectories with margins, on random formulas and trajectories."""

from __future__ import annotations

import math
import random
from pathlib import Path

import numpy as np
import pytest
import shapely

from petriplan.scenario import load_scenario, scenario_from_dict
from petriplan.spec.mitl import (
    INF,
    Always,
    And,
    Atom,
    Const,
    Eventually,
    Interval,
    MitlFormula,
    Not,
    Or,
    Until,
    atoms,
    format_mitl,
    parse_mitl,
)
from petriplan.verify.mitl import (
    Span,
    always,
    atom_signals,
    complement,
    eventually,
    formula_signal,
    intersect,
    robot_signals,
    ticks,
    until,
    verify_mitl,
)

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

#: a corridor: A, C and B side by side (C touches both), D apart; a robot at x = 1 and one at 9
STRIP = {
    "name": "strip",
    "workspace": [0, 0, 12, 2],
    "regions": {
        "A": {"box": [2, 0, 4, 2]},
        "C": {"box": [4, 0, 6, 2]},
        "B": {"box": [6, 0, 8, 2]},
        "D": {"box": [10, 0, 12, 1]},
    },
    "types": {"ground": {}, "air": {}},
    "robots": [
        {"name": "r0", "at": [1, 0.5], "type": "ground"},
        {"name": "r1", "at": [9, 0.5], "type": "air"},
    ],
}


@pytest.fixture(scope="module")
def strip():
    return scenario_from_dict(STRIP)


@pytest.fixture(scope="module")
def seed():
    return load_scenario(EXAMPLES / "seed.yaml")


def path(*rows, y=0.5):
    """A 1D trajectory along the corridor: rows (t, x)."""
    return np.array([[t, x, y] for t, x in rows], dtype=float)


STILL = path((0, 9))  # robot r1 stays at its start, between B and D


def judge(sc, text, timed, **kw):
    f = parse_mitl(text, sc.region_names, robots=sc.robot_names, types=sc.type_names)
    return verify_mitl(sc, f, timed, **kw)


def holds(sc, text, timed):
    v = judge(sc, text, timed)
    assert v.satisfied == v.ok, v.problems  # the trajectories themselves are sound here
    return v.satisfied


# --------------------------------------------------------------------------------------------
# the interval algebra


def sig(*spans):
    return tuple(Span(ticks(lo), ticks(hi), lc, hc) for lo, hi, lc, hc in spans)


def test_complement_keeps_ends_apart():
    s = sig((1, 3, True, True), (5, 5, True, True))
    assert complement(s) == sig((0, 1, True, False), (3, 5, False, False), (5, INF, False, False))
    assert complement(complement(s)) == s
    assert intersect(s, complement(s)) == ()  # Y1 & !Y1 holds nowhere, not even at 1 or 3


def test_eventually_always_and_until_on_spans():
    s = sig((10, 20, True, True))
    assert eventually(s, Interval(0, 5)) == sig((5, 20, True, True))
    assert eventually(s, Interval(2, INF)) == sig((0, 18, True, True))
    assert always(s, Interval(0, 10)) == sig((10, 10, True, True))  # a point: the 10 s stay
    assert always(s, Interval(0, 10.000000001)) == ()
    p, q = sig((0, 5, True, False)), sig((5, 6, True, True))
    # p on [0, 5), q from 5: the strict until needs p only before the instant q holds
    assert until(p, q, Interval(0, 10)) == sig((0, 6, True, True))
    assert until(p, q, Interval(0, 4)) == sig((1, 6, True, True))
    assert until(p, q, Interval(5.5, 10)) == ()  # p fails at 5, q must come after 5.5


# --------------------------------------------------------------------------------------------
# deadlines and stays, exactly


def test_a_deadline_met_and_missed_by_a_hair(strip):
    on_time = [path((0, 1), (60, 2), (61, 3)), STILL]  # enters A at 60 s exactly
    assert holds(strip, "F[0,60] A", on_time)
    late = [path((0, 1), (60.001, 2), (61, 3)), STILL]
    on_the_edge = [path((0, 1), (60, 2)), STILL]  # stops on A's edge: never inside
    assert not holds(strip, "F A", on_the_edge)
    v = judge(strip, "F[0,60] A", late)
    assert not v.satisfied
    assert v.problems == (
        "F[0,60] A: no robot is in A during [0, 60] s; the first arrival is at 60.001 s",
    )
    assert not holds(strip, "F[0,59.999] A", on_time)
    assert holds(strip, "F[60,61] A", on_time) and holds(strip, "F[60,60] A", on_time)


def stay(seconds):
    """Robot r0 enters A at 1 s, stays ``seconds``, leaves A (through C) at 1 + seconds."""
    return [path((0, 1), (1, 2), (2, 3), (seconds, 3), (seconds + 1, 4), (seconds + 2, 5)), STILL]


def test_a_stay_must_last_its_whole_interval(strip):
    assert holds(strip, "F (A & G[0,10] A)", stay(10.0))
    v = judge(strip, "F (A & G[0,10] A)", stay(9.9))
    assert v.problems == ("F (A & G[0,10] A): the longest stay in A lasts 9.9 s (it needs 10 s)",)
    assert holds(strip, "F[0,1] G[0,10] A", stay(10.0))
    assert not holds(strip, "F[0,0.999] G[0,10] A", stay(10.0))


def test_a_stay_broken_by_a_brief_exit_fails(strip):
    # in A from 1 s to 12 s, but out of it (x < 2) during about 0.1 s around 6 s
    broken = path((0, 1), (1, 2), (2, 3), (5, 3), (5.95, 1.95), (6.05, 1.95), (7, 3), (12, 3))
    timed = [np.vstack([broken, path((13, 4), (14, 5))]), STILL]
    v = judge(strip, "F (A & G[0,10] A)", timed)
    assert not v.satisfied
    assert "the longest stay in A lasts 6.905 s" in v.problems[0]
    assert holds(strip, "F (A & G[0,4.9] A)", timed)
    # touching A's boundary from inside does not break a stay (closure of the interior)
    grazing = path((0, 1), (1, 2), (2, 3), (5, 3), (6, 2), (7, 3), (12, 3), (13, 4))
    assert holds(strip, "F (A & G[0,11] A)", [grazing, STILL])


def test_adjacent_regions_share_the_crossing_instant(strip):
    # r0 goes straight from A into C at 3 s: in both at that instant only
    timed = [path((0, 1), (5, 6)), STILL]
    assert holds(strip, "F (A & C)", timed)
    assert not holds(strip, "F (A & C & G[0,0.001] C & G[0,0.001] A)", timed)
    assert not holds(strip, "F (A & !A)", timed)


# --------------------------------------------------------------------------------------------
# G windows, until, patrols, the unbounded tail


def test_g_windows(strip):
    timed = [path((0, 1), (1, 2), (3, 4), (5, 6), (6, 7)), STILL]  # A [1, 3], C [3, 5], B from 5
    v = judge(strip, "G[0,300] !C", timed)
    assert v.problems == ("G[0,300] !C: robot r0 is in C during [3, 5] s",)
    assert holds(strip, "G[5.001,300] !C", timed)
    assert not holds(strip, "G[5,300] !C", timed)  # r0 is in C's closure at 5 s
    assert holds(strip, "G[5,inf) B", timed)  # and then in B forever
    v = judge(strip, "G[0,10] (A | C)", timed)
    assert v.problems == ("G[0,10] (A | C): A | C fails during [0, 1) s",)


def test_until(strip):
    timed = [path((0, 1), (1, 2), (3, 4), (5, 6), (6, 7)), STILL]
    assert holds(strip, "!C U A", timed)
    assert holds(strip, "!B U[0,5] B", timed)
    assert not holds(strip, "!B U[0,4.99] B", timed)
    v = judge(strip, "!C U[0,10] B", timed)
    assert v.problems == (
        "!C U[0,10] B: !C stops holding at 3 s, before B holds in the window (first at 5 s)",
    )
    assert "D does not hold during [0, 10] s" in judge(strip, "A U[0,10] D", timed).problems[0]


def shuttle(gaps):
    """r0 enters A at 1.2 s, then shuttles to B and back: out of A for each of ``gaps``
    seconds (unit speed, waiting in B), each visit of A lasting 1 s; it ends in A."""
    rows, t = [(0.0, 1.0), (3.0, 3.5)], 3.0
    for gap in gaps:
        wait = gap - 6.0  # leaving A at x = 4 and coming back to it takes 6 s of travel
        rows += [(t + 3.5, 7.0), (t + 3.5 + wait, 7.0), (t + 7.0 + wait, 3.5)]
        t += 7.0 + wait
    return [path(*rows), STILL]


def test_a_patrol(strip):
    ok = shuttle([12.0, 12.0, 12.0, 12.0, 12.0, 12.0, 12.0, 12.0, 12.0])
    assert holds(strip, "G[0,100] F[0,20] A", ok)
    bad = shuttle([12.0, 12.0, 24.0, 12.0, 12.0, 12.0, 12.0])
    v = judge(strip, "G[0,100] F[0,20] A", bad)
    assert not v.satisfied and v.problems[0].startswith("G[0,100] F[0,20] A: F[0,20] A fails")
    assert holds(strip, "G[0,20] F[0,20] A", bad)


def test_unbounded_operators_after_the_end(strip):
    ends_in_b = [path((0, 1), (7, 8)), STILL]
    ends_in_b[0][-1, 1] = 7.0  # stops inside B at 6 s
    assert holds(strip, "F G B", ends_in_b) and holds(strip, "G F B", ends_in_b)
    assert holds(strip, "F[100,inf) B", ends_in_b) and holds(strip, "G[100,inf) B", ends_in_b)
    assert not holds(strip, "F G A", ends_in_b) and holds(strip, "G F[0,3] !A", ends_in_b)
    assert not holds(strip, "G F[0,2] !A", ends_in_b)  # A lasts 7/3 s
    assert holds(strip, "F (B & G B)", ends_in_b)
    assert (
        holds(strip, "!D U B", ends_in_b)
        and not holds(strip, "!A U B", ends_in_b)
        and holds(strip, "true U[1000,1000] B", ends_in_b)
    )
    v = judge(strip, "F G A", ends_in_b)
    assert v.problems == ("F G A: G A never holds",)


# --------------------------------------------------------------------------------------------
# the team and selectors


def test_the_team_union_and_selectors(strip):
    r0 = path((0, 1), (1, 2), (2, 3), (6, 3), (7, 2), (8, 1))  # in A [1, 7]
    r1 = path((0, 9), (1, 8), (2, 5), (3, 3), (12, 3), (13, 5))  # in A from 2.5 to 12.5 - 0.5
    timed = [r0, r1]
    assert holds(strip, "F (A & G[0,11] A)", timed)  # the team's A: [1, 12.5]
    assert not holds(strip, "F (A@r0 & G[0,11] A@r0)", timed)
    assert holds(strip, "F (A@air & G[0,9] A@air)", timed)
    v = judge(strip, "G[0,5] !A@ground", timed)
    assert v.problems == ("G[0,5] !A@ground: robot r0 is in A during [1, 7] s",)
    v = judge(strip, "F[0,0.5] B@r1", timed)
    assert v.problems[0].startswith("F[0,0.5] B@r1: robot r1 is not in B during [0, 0.5] s")
    assert not holds(strip, "F[0,1] A@air", timed)


# --------------------------------------------------------------------------------------------
# the seed, 3D, and the trajectories' checks


def test_the_seed(seed):
    s = seed.robots
    # robot 1 goes up into Y5 (x 1..3.5, y 7..9.5) and waits; the others stay
    r1 = np.array([[0, *s[1]], [4, 2.25, 8.25], [30, 2.25, 8.25]])
    timed = [np.array([[0, *s[0]]]), r1, np.array([[0, *s[2]]])]
    assert holds(seed, "F[0,4] (Y5 & G[0,20] Y5) & G !Y2", timed)
    assert not holds(seed, "F[0,2] Y5", timed)
    v = judge(seed, "F[0,60] Y3 & G[0,300] !Y2 & F (Y5 & G[0,30] Y5)", timed)
    assert len(v.problems) == 1 and v.problems[0].startswith("F[0,60] Y3: no robot is in Y3")
    assert "nor ever" in v.problems[0]
    assert holds(seed, "F (Y5@r1 & G[0,30] Y5)", timed) and not holds(seed, "F Y5@r0", timed)


def test_3d(tmp_path):
    sc = load_scenario(EXAMPLES / "small3d.yaml")
    s = sc.robots
    # robot 0 climbs above A (z 0.4..1.0) and descends into it: enters at z = 1.0
    r0 = np.array([[0, *s[0]], [2, 0.3, 0.3, 1.3], [4, 0.5, 1.55, 1.3], [7, 0.5, 1.55, 0.7]])
    timed = [r0, np.array([[0, *s[1]]]), np.array([[0, *s[2]]])]
    assert holds(sc, "F[0,5.5] A & G[0,5.49] !A & F (A & G A)", timed)
    assert not holds(sc, "F[0,5.499] A", timed)


def test_broken_trajectories_are_problems(strip):
    f = parse_mitl("F A", strip.region_names)
    good = path((0, 1), (2, 3))
    v = verify_mitl(strip, f, [path((0, 2), (2, 3)), STILL])
    assert "does not start at the robot's start" in v.problems[0] and v.satisfied and not v.ok
    v = verify_mitl(strip, f, [path((0, 1), (2, 3), (1, 3)), STILL])
    assert any("times decrease" in p for p in v.problems)
    v = verify_mitl(strip, f, [path((0, 1), (2, 1), (2, 3)), STILL])
    assert any("jumps at 2 s" in p for p in v.problems)
    v = verify_mitl(strip, f, [np.array([[0, 1, 0.5], [2, 1, 5.0]]), STILL])
    assert any("leaves the workspace" in p for p in v.problems)
    v = verify_mitl(strip, f, [good])
    assert not v.ok and "1 trajectory(ies)" in v.problems[0]
    v = verify_mitl(strip, MitlFormula("F Q", Eventually(Interval(), Atom("Q")), ("Q",)), [good])
    assert not v.ok and "unknown region 'Q'" in v.problems[0]
    v = verify_mitl(strip, f, [good, STILL])
    assert v.ok and v.summary().startswith("the plan meets the MITL mission 'F A'")


# --------------------------------------------------------------------------------------------
# an independent reference: dense sampling with margins


class Sampled:
    """Three-valued values of formulas on a time grid of step h (at instants k*h, from -3h):
    ``under[k]`` implies the formula holds on all of ``[kh - h, kh + h]``, ``not over[k]``
    that it fails on all of it.  Atoms from distances to the regions (robots move at most at
    ``vmax``); windows widened or narrowed by the grid's slack; the tail (robots stay) is the
    last sample."""

    def __init__(self, sc, timed, h, t_max):
        self.h = h
        self.times = np.arange(-3, int(math.ceil(t_max / h)) + 1) * h
        self.n = len(self.times)
        speeds = [
            np.max(
                np.linalg.norm(np.diff(a[:, 1:], axis=0), axis=1) / np.diff(a[:, 0]), initial=0.0
            )
            for a in timed
        ]
        reach = max(speeds) * h * 1.001 + 1e-7 * sc.scale
        self.atoms = {}
        for g, name in enumerate(sc.region_names):
            poly = sc.region_polygons[g]
            for r, a in enumerate(timed):
                xs = np.interp(self.times, a[:, 0], a[:, 1])
                ys = np.interp(self.times, a[:, 0], a[:, 2])
                pts = shapely.points(xs, ys)
                dist = shapely.distance(poly, pts)
                depth = shapely.distance(poly.boundary, pts) * (dist == 0)
                under, over = depth > reach, dist < reach
                for key in (name, f"{name}@{sc.robot_names[r]}", f"{name}@{sc.robot_types[r]}"):
                    u0, o0 = self.atoms.get(key, (np.zeros(self.n, bool), np.zeros(self.n, bool)))
                    self.atoms[key] = (u0 | under, o0 | over)

    def window(self, iv, tight):
        """Sample offsets [lo, hi] of a window: tight (under F) or wide (over F)."""
        h, inf = self.h, self.n
        if tight:
            lo = math.ceil(iv.lo / h - 1e-9)
            hi = inf if iv.hi == INF else math.floor(iv.hi / h + 1e-9)
        else:
            lo = math.floor(iv.lo / h - 1.5 - 1e-9)
            hi = inf if iv.hi == INF else math.ceil(iv.hi / h + 1.5 + 1e-9)
        return lo, hi

    def any_in(self, x, lo, hi):
        """any(x[k+lo .. k+hi]) for every k (indices clipped to the grid: the tail is x[-1])."""
        c = np.r_[0, np.cumsum(x)]
        k = np.arange(self.n)
        a = np.clip(k + lo, 0, self.n - 1)
        b = np.clip(k + hi, 0, self.n - 1)
        return (b >= a) & (c[b + 1] - c[a] > 0) & (k + lo <= k + hi)

    def ev(self, t, under):
        if isinstance(t, Const):
            return np.full(self.n, t.value)
        if isinstance(t, Atom):
            return self.atoms[t.name][0 if under else 1]
        if isinstance(t, Not):
            return ~self.ev(t.child, not under)
        if isinstance(t, (And, Or)):
            kids = [self.ev(c, under) for c in t.children]
            return np.logical_and.reduce(kids) if isinstance(t, And) else np.logical_or.reduce(kids)
        if isinstance(t, Eventually):
            return self.any_in(self.ev(t.child, under), *self.window(t.interval, under))
        if isinstance(t, Always):
            bad = ~self.ev(t.child, under)
            return ~self.any_in(bad, *self.window(t.interval, not under))
        return self.until(t, under)

    def until(self, t, under):
        """under: q at some j of the tight window and p on [k, j]; over: q at some j of the
        wide window and p on [k, j - 2] (the instants just before t' need not be seen)."""
        p, q = self.ev(t.left, under), self.ev(t.right, under)
        lo, hi = self.window(t.interval, under)
        n = self.n
        fails = np.full(n + 1, n)  # the first index >= k where p fails (n: never)
        for k in range(n - 1, -1, -1):
            fails[k] = k if not p[k] else fails[k + 1]
        c = np.r_[0, np.cumsum(q)]
        out = np.zeros(n, bool)
        for k in range(n):
            a, b = max(min(k + lo, n - 1), 0), min(k + hi, n - 1)
            if fails[k] < n:
                b = min(b, fails[k] - 1 if under else fails[k] + 1)
            out[k] = lo <= hi and a <= b and c[b + 1] - c[a] > 0
        return out

    def value_at_zero(self, t):
        return bool(self.ev(t, True)[3]), bool(self.ev(t, False)[3])


REGIONS = ("A", "C", "B", "D")


def random_formula(rng, depth):
    if depth == 0 or rng.random() < 0.25:
        return Atom(rng.choice([*REGIONS, "A@r0", "B@air", "C@ground"]))
    bounds = [0, 0.5, 1, 2, 3.5, 5, INF]
    lo = rng.choice([0, 0, 0.5, 1, 2, 3.5])
    iv = Interval(lo, rng.choice([x for x in bounds if x >= lo]))
    k = rng.randrange(7)
    if k == 0:
        return Not(random_formula(rng, depth - 1))
    if k in (1, 2):
        kids = (random_formula(rng, depth - 1), random_formula(rng, depth - 1))
        return And(kids) if k == 1 else Or(kids)
    if k == 3:
        return Eventually(iv, random_formula(rng, depth - 1))
    if k == 4:
        return Always(iv, random_formula(rng, depth - 1))
    return Until(iv, random_formula(rng, depth - 1), random_formula(rng, depth - 1))


def random_path(rng, start, t_end):
    rows, t, x = [(0.0, start)], 0.0, start
    while t < t_end:
        t += rng.choice([0.5, 1.0, 1.5, 2.5]) * rng.random() + 0.2
        x = x if rng.random() < 0.3 else min(11.5, max(0.5, x + rng.uniform(-3, 3)))
        rows.append((t, x))
    return path(*rows, y=0.5 if rng.random() < 0.7 else 0.4)


def finite_horizon(t):
    """The sum of the finite interval ends along the deepest branch (lows for unbounded)."""
    if isinstance(t, (Const, Atom)):
        return 0.0
    if isinstance(t, Not):
        return finite_horizon(t.child)
    if isinstance(t, (And, Or)):
        return max(finite_horizon(c) for c in t.children)
    end = t.interval.hi if t.interval.bounded else t.interval.lo
    kids = [t.child] if isinstance(t, (Eventually, Always)) else [t.left, t.right]
    return end + max(finite_horizon(c) for c in kids)


def contains(signal, seconds):
    x = ticks(seconds)
    return any(s.lo < x < s.hi or (x == s.lo and s.lc) or (x == s.hi and s.hc) for s in signal)


def test_agreement_with_dense_sampling():
    rng = random.Random(2013)
    at_zero = {True: 0, False: 0}
    instants = 0
    for _trial in range(20):
        starts = [rng.uniform(0.5, 11.5), rng.uniform(0.5, 11.5)]
        sc = scenario_from_dict(
            {
                **STRIP,
                "robots": [
                    {**r, "at": [x, 0.5]} for r, x in zip(STRIP["robots"], starts, strict=True)
                ],
            }
        )
        timed = [random_path(rng, x, 12) for x in starts]
        for a in timed:
            a[0, 2] = 0.5
        formulas = [random_formula(rng, rng.randint(1, 3)) for _ in range(12)]
        t_end = max(a[-1, 0] for a in timed)
        grid = Sampled(sc, timed, 0.02, t_end + max(finite_horizon(f) for f in formulas) + 1.0)
        per_robot = robot_signals(sc, timed)
        names = sorted({n for f in formulas for n in atoms(f)})
        env = atom_signals(sc, names, per_robot)
        for tree in formulas:
            f = MitlFormula(format_mitl(tree), tree, atoms(tree))
            v = verify_mitl(sc, f, timed)
            under, over = grid.ev(tree, True), grid.ev(tree, False)
            assert not (under & ~over).any(), format_mitl(tree)  # the reference is consistent
            if under[3] or not over[3]:  # instant 0, robustly decided
                assert v.satisfied == under[3], (format_mitl(tree), timed)
                at_zero[v.satisfied] += 1
            exact = formula_signal(tree, env)
            for k in range(3, grid.n, 11):
                if under[k] or not over[k]:
                    instants += 1
                    assert contains(exact, grid.times[k]) == under[k], (
                        format_mitl(tree),
                        grid.times[k],
                        timed,
                    )
    # not vacuous: both outcomes at 0, and many instants decided by the reference
    assert min(at_zero.values()) >= 40, at_zero
    assert instants >= 20 * 12 * 50, instants


def test_the_reference_itself_sees_a_stay(strip):
    # the sampled reference must not be vacuous: it decides the plain cases one way and other
    timed = stay(10.5)
    grid = Sampled(strip, timed, 0.02, 40)
    assert grid.value_at_zero(parse_mitl("F (A & G[0,10] A)", None).tree) == (True, True)
    assert grid.value_at_zero(parse_mitl("F (A & G[0,11] A)", None).tree) == (False, False)
