"""The MITL baseline: the team's time-expanded transition system times a monitor of the
formula, searched exhaustively on the MILP's grid (``petriplan plan --mitl F --planner
product``).

The state after step ``t`` is every robot's place on the grid (at a centroid, ``k`` steps into
a move, or on its start leg; robots keep their identities: the labelled product) and the
monitor's: which deadlines ``F[a,b] p`` are met and how long the current stay of every
``F[a,b] (p & G[0,d] q)`` has lasted.  Every step every robot at a centroid waits or starts a
move; the search goes layer by layer in time, keeps the cheapest way (travelled distance) to
every state and, at the horizon, the cheapest state whose monitor accepts.  It reads the grid
as the MILP does (a property per unit interval, surely or possibly in a region; a deadline on
an atom also met at the instant a robot enters it), so on its fragment it is exact on the grid
and its optimum is the MILP's.  Its fragment: conjunctions of ``F[a,b] p``, ``G[a,b] p`` and
``F[a,b] (p & G[0,d] q)`` with ``p``, ``q`` Boolean over regions.  Its size is exponential in
the team: ``(cells + moves in progress) ^ robots`` states per step.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from petriplan.errors import InputError, InternalError
from petriplan.planners.result import PlanMetrics, PlanStatus
from petriplan.planners.timed.encode import ceil_steps, floor_steps
from petriplan.planners.timed.model import Arcs, TimedTeam, grid_steps
from petriplan.planners.timed.motion import motion_of
from petriplan.planners.timed.options import TimedMove, TimedOptions, TimedPlan
from petriplan.planners.timed.planner import Grid, atom_parts, motion_plan, prepare, status_plan
from petriplan.spec.mitl import (
    INF,
    Always,
    And,
    Atom,
    Const,
    Eventually,
    Mitl,
    Not,
    Or,
    atoms,
    conjuncts,
    format_mitl,
)

__all__ = ["DEFAULT_MAX_STATES", "METHOD", "plan_timed_product"]

METHOD = "mitl-grid-product"
#: the default cap on the states the search keeps (all layers)
DEFAULT_MAX_STATES = 2_000_000

#: a robot's place after a step: ("c", cell) at a centroid, ("m", arc, k) k steps into a move,
#: ("s", m) m steps from the end of its start leg
Place = tuple[Any, ...]


@dataclass(frozen=True)
class _Step:
    """One robot's unit interval: where it ends, the closed cell it is surely in, the cell it
    is possibly in too (-1: none), the cell it enters at the interval's end (-1), the cost,
    and the move it starts (or None)."""

    to: Place
    sure: int
    possibly: int
    enters: int
    cost: float
    move: int | None


@dataclass(frozen=True)
class _Deadline:
    lo: int
    hi: int
    what: Mitl
    atom: str | None  # an atom: also met at the instant a robot enters it


@dataclass(frozen=True)
class _Window:
    lo: int
    hi: int
    what: Mitl


@dataclass(frozen=True)
class _Stay:
    lo: int
    hi: int
    first: Mitl  # p at the stay's first unit interval
    held: Mitl  # q on every unit interval of the stay
    length: int  # unit intervals q must hold from the first on


def _window(iv: Any, dt: float, T: int, outward: bool) -> tuple[int, int]:
    """An interval in steps: inward (F: ceil a, floor b) or outward (G: floor a, ceil b)."""
    a, b = iv.lo / dt, iv.hi / dt
    lo = floor_steps(a) if outward else ceil_steps(a)
    hi = T if b == INF else (ceil_steps(b) if outward else floor_steps(b))
    return lo, hi


def _state_formula(t: Mitl) -> bool:
    if isinstance(t, (Const, Atom)):
        return True
    if isinstance(t, Not):
        return isinstance(t.child, Atom)
    if isinstance(t, (And, Or)):
        return all(_state_formula(c) for c in t.children)
    return False


def _obligations(tree: Mitl, dt: float, T: int) -> tuple[list, list, list]:
    """The formula's conjuncts as deadlines, windows and stays.

    Raises
    ------
    InputError
        For a conjunct outside the fragment.
    """
    deadlines, windows, stays = [], [], []
    for c in conjuncts(tree):
        if isinstance(c, Always) and _state_formula(c.child):
            windows.append(_Window(*_window(c.interval, dt, T, True), c.child))
            continue
        if isinstance(c, Eventually) and _state_formula(c.child):
            atom = c.child.name if isinstance(c.child, Atom) else None
            deadlines.append(_Deadline(*_window(c.interval, dt, T, False), c.child, atom))
            continue
        if isinstance(c, Eventually) and isinstance(c.child, And):
            held = [x for x in c.child.children if isinstance(x, Always)]
            first = [x for x in c.child.children if not isinstance(x, Always)]
            if (
                len(held) == 1
                and held[0].interval.lo == 0
                and held[0].interval.bounded
                and _state_formula(held[0].child)
                and all(_state_formula(x) for x in first)
            ):
                lo, hi = _window(c.interval, dt, T, False)
                n = ceil_steps(held[0].interval.hi / dt) + 1
                stays.append(_Stay(lo, hi, And(tuple(first)), held[0].child, n))
                continue
        if isinstance(c, Const) and c.value:
            continue
        raise InputError(
            f"the product baseline plans conjunctions of F[a,b] p, G[a,b] p and F[a,b] (p & "
            f"G[0,d] q) with p, q Boolean over regions, not {format_mitl(c)}: use the MILP "
            "(`planner` petri)",
            field="planner",
        )
    return deadlines, windows, stays


class _Letters:
    """Which robots are surely / possibly in which region during one unit interval."""

    def __init__(self, masks: dict[str, tuple[np.ndarray, frozenset[int]]]) -> None:
        self.masks = masks

    def value(self, t: Mitl, steps: tuple[_Step, ...]) -> bool:
        if isinstance(t, Const):
            return t.value
        if isinstance(t, Atom):
            mask, robots = self.masks[t.name]
            return any(r in robots and mask[s.sure] for r, s in enumerate(steps))
        if isinstance(t, Not):
            mask, robots = self.masks[t.child.name]  # type: ignore[union-attr]  # NNF: an atom
            return not any(
                r in robots and (mask[s.sure] or (s.possibly >= 0 and mask[s.possibly]))
                for r, s in enumerate(steps)
            )
        if isinstance(t, And):
            return all(self.value(c, steps) for c in t.children)
        if isinstance(t, Or):
            return any(self.value(c, steps) for c in t.children)
        raise InternalError(f"not a state formula: {format_mitl(t)}")

    def entered(self, atom: str, steps: tuple[_Step, ...]) -> bool:
        mask, robots = self.masks[atom]
        return any(r in robots and s.enters >= 0 and mask[s.enters] for r, s in enumerate(steps))


class _Robot:
    """One robot's unit intervals from each of its places (cached)."""

    def __init__(self, team: TimedTeam, r: int, arcs: Arcs, dt: float, start_steps: int) -> None:
        v = team.speeds[r]
        ok = team.allowed[r][arcs.src] & team.allowed[r][arcs.dst]
        self.arcs = arcs
        self.n1 = grid_steps(arcs.d1 / v, dt)
        self.n2 = grid_steps(arcs.d2 / v, dt)
        self.out: dict[int, list[int]] = {}
        for j in np.flatnonzero(ok):
            self.out.setdefault(int(arcs.src[j]), []).append(int(j))
        self.cell = int(team.start_cells[r])
        self.first: Place = ("s", start_steps) if start_steps > 0 else ("c", self.cell)
        self.cache: dict[Place, tuple[_Step, ...]] = {}

    def _move(self, j: int, k: int) -> _Step:
        """Unit interval ``k -> k + 1`` of move ``j``."""
        a = self.arcs
        n1, n = int(self.n1[j]), int(self.n1[j] + self.n2[j])
        src, dst = int(a.src[j]), int(a.dst[j])
        to: Place = ("m", j, k + 1) if k + 1 < n else ("c", dst)
        cost = float(a.d1[j] + a.d2[j]) if k == 0 else 0.0
        move = j if k == 0 else None
        if k < n1:
            at_mid = k + 1 == n1
            return _Step(to, src, dst if at_mid else -1, dst if at_mid else -1, cost, move)
        return _Step(to, dst, src if k == n1 else -1, -1, cost, move)

    def steps(self, place: Place) -> tuple[_Step, ...]:
        got = self.cache.get(place)
        if got is not None:
            return got
        if place[0] == "s":
            m = place[1]
            to: Place = ("s", m - 1) if m > 1 else ("c", self.cell)
            out: tuple[_Step, ...] = (_Step(to, self.cell, -1, -1, 0.0, None),)
        elif place[0] == "c":
            c = place[1]
            wait = _Step(place, c, -1, -1, 0.0, None)
            out = (wait, *(self._move(j, 0) for j in self.out.get(c, ())))
        else:
            out = (self._move(place[1], place[2]),)
        self.cache[place] = out
        return out


@dataclass(frozen=True)
class _Monitor:
    """The formula's obligations on the grid and how a unit interval advances them."""

    deadlines: tuple[_Deadline, ...]
    windows: tuple[_Window, ...]
    stays: tuple[_Stay, ...]
    letters: _Letters
    T: int

    def advance(
        self, t: int, steps: tuple[_Step, ...], done: int, counts: tuple[int, ...]
    ) -> tuple[int, tuple[int, ...]] | None:
        """The monitor after unit interval ``t`` (``t = T``: from the horizon on, forever);
        None when a window is broken."""
        T, lt = self.T, self.letters
        for w in self.windows:
            if min(w.lo, T) <= t <= min(w.hi, T) and not lt.value(w.what, steps):
                return None
        for i, dl in enumerate(self.deadlines):
            if done >> i & 1:
                continue
            lo, hi = min(dl.lo, T), min(dl.hi, T)
            met = lo <= t <= hi and lt.value(dl.what, steps)
            if not met and dl.atom is not None and t < T and lo < t + 1 <= hi:
                met = lt.entered(dl.atom, steps)
            if met:
                done |= 1 << i
        new = list(counts)
        base = len(self.deadlines)
        for i, st in enumerate(self.stays):
            if done >> (base + i) & 1:
                continue
            c = counts[i]
            if not lt.value(st.held, steps):
                c = 0
            elif c > 0:
                c += 1
            elif min(st.lo, T) <= t <= min(st.hi, T) and lt.value(st.first, steps):
                c = 1
            if c >= st.length or (t == T and c > 0):  # the tail lasts forever
                done |= 1 << (base + i)
                c = 0
            new[i] = c
        return done, tuple(new)

    @property
    def all_done(self) -> int:
        return (1 << (len(self.deadlines) + len(self.stays))) - 1


class _Cap(Exception):
    pass


@dataclass
class _Layer:
    """The states after one step: key -> index, and per index the cost, the parent's index
    and the moves started in the step ((robot, arc), ...)."""

    index: dict[tuple[Any, ...], int]
    cost: list[float]
    parent: list[int]
    moves: list[tuple[tuple[int, int], ...]]

    @staticmethod
    def empty() -> _Layer:
        return _Layer({}, [], [], [])

    def offer(self, key: tuple[Any, ...], cost: float, parent: int, moves: Any) -> bool:
        i = self.index.get(key)
        if i is None:
            self.index[key] = len(self.cost)
            self.cost.append(cost)
            self.parent.append(parent)
            self.moves.append(moves)
            return True
        if cost < self.cost[i] - 1e-12:
            self.cost[i], self.parent[i], self.moves[i] = cost, parent, moves
        return False


def _search(
    robots: list[_Robot], monitor: _Monitor, T: int, max_states: int, deadline_s: float
) -> tuple[list[_Layer], int | None, int]:
    """The layers 0..T and the index of the cheapest accepting state at T (None: none)."""
    start = _Layer.empty()
    start.offer((tuple(rb.first for rb in robots), 0, (0,) * len(monitor.stays)), 0.0, -1, ())
    layers, total = [start], 1
    for t in range(T):
        cur, nxt = layers[-1], _Layer.empty()
        for key, i in cur.index.items():
            if time.perf_counter() > deadline_s:
                raise _Cap(f"the time limit, at step {t} of {T}")
            places, done, counts = key
            for combo in itertools.product(
                *(rb.steps(p) for rb, p in zip(robots, places, strict=True))
            ):
                adv = monitor.advance(t, combo, done, counts)
                if adv is None:
                    continue
                moves = tuple((r, s.move) for r, s in enumerate(combo) if s.move is not None)
                new_key = (tuple(s.to for s in combo), adv[0], adv[1])
                if nxt.offer(new_key, cur.cost[i] + sum(s.cost for s in combo), i, moves):
                    total += 1
                    if total > max_states:
                        raise _Cap(f"{max_states:,} states (`max_states`), at step {t} of {T}")
        layers.append(nxt)
    best, best_cost = None, math.inf
    last = layers[-1]
    for key, i in last.index.items():
        places, done, counts = key
        if any(p[0] != "c" for p in places):
            continue
        tail = tuple(rb.steps(p)[0] for rb, p in zip(robots, places, strict=True))  # everyone waits
        adv = monitor.advance(T, tail, done, counts)
        if adv is not None and adv[0] == monitor.all_done and last.cost[i] < best_cost:
            best, best_cost = i, last.cost[i]
    return layers, best, total


def _moves_of(
    layers: list[_Layer], best: int, robots: list[_Robot]
) -> tuple[tuple[TimedMove, ...], ...]:
    """Every robot's moves along the parents of state ``best`` of the last layer."""
    started: list[list[TimedMove]] = [[] for _ in robots]
    i = best
    for t in range(len(layers) - 1, 0, -1):
        for r, j in layers[t].moves[i]:
            rb = robots[r]
            a = rb.arcs
            mv = TimedMove(t - 1, int(a.src[j]), int(a.dst[j]), int(rb.n1[j]), int(rb.n2[j]))
            started[r].append(mv)
        i = layers[t].parent[i]
    return tuple(tuple(reversed(m)) for m in started)


def plan_timed_product(
    decomposition: Any,
    team: TimedTeam,
    formula: Mitl,
    options: TimedOptions | None = None,
    *,
    max_states: int = DEFAULT_MAX_STATES,
) -> TimedPlan:
    """Plan the MITL ``formula`` by the exhaustive product search on the MILP's grid (the
    module's docstring): optimal in travelled distance on the grid, for the fragment.

    Raises
    ------
    InputError
        For a formula outside the fragment, hard collisions, or what :func:`prepare` refuses.
    """
    t0 = time.perf_counter()
    options = options or TimedOptions()
    if options.collisions == "hard":
        raise InputError("the product baseline plans `collisions` soft only", field="collisions")
    d = decomposition
    pre = prepare(d, team, formula, options)
    grid, stats = pre.grid, pre.stats
    if pre.late is not None:
        return status_plan(
            PlanStatus.INFEASIBLE, pre.late, grid, stats.done(t0), pre.fastest, METHOD
        )
    T = grid.steps
    deadlines, windows, stays = _obligations(pre.tree, grid.dt, T)
    masks = {}
    for name in {a for c in conjuncts(pre.tree) for a in atoms(c)}:
        mask, who = atom_parts(d, name)
        masks[name] = (mask, frozenset(team.selected(who)))
    monitor = _Monitor(tuple(deadlines), tuple(windows), tuple(stays), _Letters(masks), T)
    robots = [
        _Robot(team, r, pre.arcs, grid.dt, int(grid.start_steps[r])) for r in range(team.n_robots)
    ]
    limit = options.time_limit_s if options.time_limit_s is not None else math.inf
    t1 = time.perf_counter()
    try:
        layers, best, total = _search(robots, monitor, T, max_states, t0 + limit)
    except _Cap as cap:
        msg = f"the product search stopped at {cap}"
        return status_plan(PlanStatus.LIMIT, msg, grid, stats.done(t0), pre.fastest, METHOD)
    if best is None:
        msg = (
            f"no plan meets the mission on the `dt` = {grid.dt:g} s grid within "
            f"{T * grid.dt:g} s: an exact search of {total:,} product states"
        )
        return status_plan(PlanStatus.INFEASIBLE, msg, grid, stats.done(t0), pre.fastest, METHOD)
    searched = time.perf_counter() - t1
    return _found(d, team, grid, layers, best, robots, pre, stats, (total, searched), t0)


def _found(d, team, grid: Grid, layers, best, robots, pre, stats, size, t0) -> TimedPlan:
    total, searched = size
    moves = _moves_of(layers, best, robots)
    motion = motion_of(d, team, grid.dt, grid.steps, grid.start_steps, moves)
    cost = layers[-1].cost[best]
    metrics = PlanMetrics(
        objective=cost,
        distance=motion.distance,
        moves=sum(len(m) for m in moves),
        makespan=motion.makespan,
    )
    T, dt = grid.steps, grid.dt
    msg = (
        f"optimal plan on the `dt` = {dt:g} s grid ({T} steps, {T * dt:g} s) of distance "
        f"{cost:.4g} over all plans: an exact search of {total:,} product states"
    )
    st = stats.done(t0, metrics=metrics, solved_by="product search", solve_seconds=searched)
    return motion_plan(PlanStatus.OPTIMAL, msg, METHOD, grid, motion, cost, st, pre.fastest)
