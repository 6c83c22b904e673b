"""Following accepting runs of the automaton with horizon-free stage MILPs on the team net (the
"following runs in Büchi" line of Kloetzer & Mahulea, DEDS 2020): the fast path of the
Petri-net LTL planner.

A *stage plan* is a path of the automaton, ``s_0 -e_1-> s_1 -e_2-> ... -e_J-> s_J``, and
markings ``M_0 = m0, M_1 .. M_J``.  In stage j the team moves from ``M_{j-1}`` to ``M_j``
(``M_j = M_{j-1} + C sigma_j``, any number of hops, no time steps), the automaton waits in
``s_{j-1}`` and takes ``e_j`` on the stage's last letter.  How it waits is the stage's *mode*:

* a **cube** ``h1 & ... & !g1 & ...`` of ``s_{j-1}``'s self-loop: for every negative region
  g, no robot is in it when the stage starts, no robot leaves one of its cells and at most one
  robot enters one, last; for every positive region h, some robot that is in h when the stage
  starts never leaves it (``sum of firings leaving h <= V_h M_{j-1} - 1``).  Every letter
  before the last one then satisfies the cube;
* **none** (for any state): every move keeps its robot's letter, except at most one move
  between cells whose letters are nested (then the step shows only the letters before and
  after it, no third one).

The stage's last marking satisfies a cube of ``e_j``'s guard (``V_g M_j >= 1`` for its
positive regions, ``V_g M_j = 0`` for its negative ones); the last state accepts ``M_J``'s
letter repeated forever (a cube of :func:`~petriplan.spec.automata.stay_guards`), or the plan
ends in a cycle of stages back to the marking and automaton state where the cycle began,
through an accepting state.  For an automaton that is not stutter-invariant every stage must
also change the team's letter.

Each stage's motion is a flow on the state machine (firings decompose into robot walks,
:mod:`petriplan.petri.flows`); the robots then walk it with at most one letter change per step
and the entering robot of a cube stage last, so every letter before the stage's last one keeps
the automaton waiting.  The plan's word is therefore accepted: the method is **sound**.  It is
not complete (the modes are sufficient conditions, paths are simple and their number capped)
and not optimal over all plans (the cheapest over the paths tried); the composed k-step MILP
(:mod:`petriplan.planners.temporal.petri`) is the complete fallback.  Collisions are soft only.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace
from typing import Any, NamedTuple

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InternalError
from petriplan.petri.flows import robot_walks
from petriplan.petri.runs import firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.result import (
    Attempt,
    AttemptKind,
    AttemptStatus,
    PlanMetrics,
    PlanStatus,
)
from petriplan.planners.temporal.common import (
    LtlPlan,
    TeamLetters,
    check_plan,
    close_cycle,
    cycle_fields,
)
from petriplan.planners.temporal.prepare import Prepared
from petriplan.planners.temporal.stats import Cycle, ObjectiveWeights, PetriStats, StageSearch
from petriplan.solve import MilpProblem, MilpResult, SolveOptions, solve
from petriplan.spec.automata import Automaton, Guard

__all__ = ["plan_stages", "StageBudget", "METHOD"]

METHOD = "ltl-petri-stages"


@dataclass(frozen=True)
class StageBudget:
    """Caps of the stage search (:func:`plan_stages`)."""

    #: stage MILPs to solve at most
    max_candidates: int = 60
    #: wall-clock budget of the whole stage search
    time_limit_s: float = 20.0
    #: longest automaton path (stages)
    max_stages: int = 12
    #: after the first plan, also try paths this many stages longer (they may be cheaper)
    extra_stages: int = 2


@dataclass(frozen=True)
class _Stage:
    src: int
    dst: int
    pos: int  # edge cube
    neg: int
    mode: tuple[int, int] | None  # (pos, neg) of a waiting cube, or None for mode "none"


#: how a candidate path ends: a stay cube (pos, neg) of its last state, or (a lasso) the index
#: of the stage where its cycle starts
_End = tuple[int, int] | int


def _modes(aut: Automaton, s: int, every: bool) -> list[tuple[int, int] | None]:
    """How the automaton may wait in ``s``: the cubes ``(pos, neg)`` of its self-loop, fewest
    literals first, and "none" (None); with ``every=False`` "none" only when there is no cube."""
    out: set[tuple[int, int]] = set()
    for e in aut.edges:
        if e.src == s and e.dst == s:
            out.update(e.guard.cubes)
    cubes = sorted(out, key=lambda c: (bin(c[0]).count("1") + bin(c[1]).count("1"), c))
    ordered: list[tuple[int, int] | None] = list(cubes)
    return ordered + [None] if every or not ordered else ordered


def _candidates(
    aut: Automaton,
    S0: Sequence[int],
    stay: Sequence[Guard],
    lasso: bool,
    max_stages: int,
    every: bool,
    cap: int = 20000,
) -> Iterator[tuple[tuple[_Stage, ...], _End]]:
    """Automaton paths, fewest stages first (generated level by level, at most ``cap``
    partial paths kept): ``(stages, end)`` where ``end`` is a stay cube ``(pos, neg)`` of the
    last state or, for a lasso, the stage index where the cycle starts."""
    S = aut.n_states
    arcs: list[list[tuple[int, int, int]]] = [[] for _ in range(S)]
    for e in aut.edges:
        for p, n in e.guard.cubes:
            arcs[e.src].append((e.dst, p, n))
    modes = [_modes(aut, s, every) for s in range(S)]
    acc = aut.accepting
    level: list[tuple[tuple[int, ...], tuple[_Stage, ...]]] = [((s0,), ()) for s0 in S0]
    for length in range(max_stages + 1):
        nxt: list[tuple[tuple[int, ...], tuple[_Stage, ...]]] = []
        for states, stages in level:
            s = states[-1]
            if not lasso:
                for cube in stay[s].cubes:
                    yield stages, cube
            if length == max_stages:
                continue
            for dst, p, n in arcs[s]:
                for mode in modes[s]:
                    st = _Stage(s, dst, p, n, mode)
                    if dst in states:
                        if lasso:
                            start = states.index(dst)
                            if any(q in acc for q in states[start:]):
                                yield (*stages, st), start
                        continue
                    if len(nxt) < cap:
                        nxt.append(((*states, dst), (*stages, st)))
        # (cycles that close on a self-loop of the state they leave are not enumerated here;
        # the quotient check and the composed MILP cover them)
        level = nxt
        if not level:
            return


class _StageNet:
    """Per-model pieces of the stage MILPs, built once."""

    def __init__(self, model: TeamModel, tl: TeamLetters) -> None:
        P, T = model.n_places, model.n_transitions
        self.P, self.T, self.N = P, T, model.n_robots
        a = sp.hstack([sp.identity(P), -model.C], format="coo")
        self.eq_r, self.eq_c, self.eq_v = a.row, a.col, a.data.astype(float)
        post = model.cell_post.tocoo()  # congestion per cell, every class counted
        self.post_r, self.post_c = post.row, post.col
        self.cells = model.cells
        self.cell = tl.cell
        self.G = len(tl.propositions)
        self.region = [np.flatnonzero((tl.cell >> g) & 1) for g in range(self.G)]
        ls, ld = tl.cell[model.src], tl.cell[model.dst]
        self.changes = tl.changes
        self.nested = ((ls & ld) == ls) | ((ls & ld) == ld)
        self.src, self.dst = model.src, model.dst
        self.m0 = model.m0.astype(float)
        self.y0 = tl.marking(model.m0)
        self.w = model.w


class _StageRows:
    """The rows of a stage MILP, gathered as COO pieces."""

    def __init__(self) -> None:
        self.R: list[np.ndarray] = []
        self.C: list[np.ndarray] = []
        self.V: list[np.ndarray] = []
        self.lo: list[np.ndarray] = []
        self.hi: list[np.ndarray] = []
        self.n = 0

    def block(self, r, c, v, lower, upper, count: int) -> None:
        """``count`` rows: entries (r, c, v) with r relative to the first of them."""
        self.R.append(np.asarray(r, dtype=np.int64) + self.n)
        self.C.append(np.asarray(c, dtype=np.int64))
        self.V.append(np.asarray(v, dtype=float))
        self.lo.append(np.broadcast_to(np.asarray(lower, dtype=float), (count,)))
        self.hi.append(np.broadcast_to(np.asarray(upper, dtype=float), (count,)))
        self.n += count

    def row(self, c, v, lower, upper) -> None:
        """One row ``lower <= sum v x[c] <= upper``."""
        c = np.asarray(c, dtype=np.int64).reshape(-1)
        v = np.broadcast_to(np.asarray(v, dtype=float), c.shape)
        self.block(np.zeros(len(c)), c, v, lower, upper, 1)

    def matrix(self, n: int) -> tuple[sp.csr_matrix, np.ndarray, np.ndarray]:
        A = sp.csr_matrix(
            (np.concatenate(self.V), (np.concatenate(self.R), np.concatenate(self.C))),
            shape=(self.n, n),
        )
        return A, np.concatenate(self.lo), np.concatenate(self.hi)


@dataclass(frozen=True)
class _StageLayout:
    """Columns of a stage MILP: the firings sigma_j and markings M_j of every stage, the
    letters y_j and their changes d_j (exact reading only), the congestion b."""

    J: int
    P: int
    T: int
    G: int
    exact: bool

    @property
    def n_sig(self) -> int:
        return self.J * self.T

    @property
    def OM(self) -> int:
        return self.n_sig

    @property
    def OY(self) -> int:
        return self.n_sig + self.J * self.P

    @property
    def ny(self) -> int:
        return self.J * self.G if self.exact else 0

    @property
    def OD(self) -> int:
        return self.OY + self.ny

    @property
    def OB(self) -> int:
        return self.OD + self.ny

    @property
    def n(self) -> int:
        return self.OB + 1

    def sig(self, j: int) -> int:
        """First column of sigma_j (j >= 1)."""
        return (j - 1) * self.T

    def m(self, j: int) -> int:
        """First column of M_j (j >= 1)."""
        return self.OM + (j - 1) * self.P


def _motion_rows(rows: _StageRows, net: _StageNet, L: _StageLayout, j: int) -> None:
    """M_j - M_{j-1} - C sigma_j = 0."""
    P = net.P
    mj, sig = L.m(j), L.sig(j)
    cols = np.where(net.eq_c < P, mj + net.eq_c, sig + net.eq_c - P)
    if j == 1:
        rows.block(net.eq_r, cols, net.eq_v, net.m0, net.m0, P)
    else:
        r = np.r_[net.eq_r, np.arange(P)]
        c = np.r_[cols, L.m(j - 1) + np.arange(P)]
        rows.block(r, c, np.r_[net.eq_v, -np.ones(P)], 0.0, 0.0, P)


def _cube_wait_rows(
    rows: _StageRows,
    net: _StageNet,
    L: _StageLayout,
    j: int,
    mode: tuple[int, int],
    col_upper: np.ndarray,
) -> bool:
    """Stage j waits on the cube ``mode`` (see the module docstring); False when it can never
    start."""
    hold, avoid = mode
    cell, sig = net.cell, L.sig(j)
    bad = (cell & avoid) != 0  # cells of the regions the stage must not show
    if j == 1:
        if (net.m0[bad] > 0).any():
            return False
    elif bad.any():
        rows.row(L.m(j - 1) + np.flatnonzero(bad), 1.0, 0.0, 0.0)
    out_bad = bad[net.src]
    col_upper[sig + np.flatnonzero(out_bad)] = 0.0
    into = np.flatnonzero(bad[net.dst] & ~out_bad)
    if len(into):
        rows.row(sig + into, 1.0, -np.inf, 1.0)
    for g in range(net.G):  # a robot stays in every region the cube needs
        if not hold >> g & 1:
            continue
        in_g = (cell >> g) & 1 == 1
        leave = np.flatnonzero(in_g[net.src] & ~in_g[net.dst])
        if j == 1:
            have = float(net.m0[in_g].sum())
            if have < 1:
                return False
            if len(leave):
                rows.row(sig + leave, 1.0, -np.inf, have - 1.0)
        else:
            prev_g = L.m(j - 1) + np.flatnonzero(in_g)
            rows.row(
                np.r_[sig + leave, prev_g],
                np.r_[np.ones(len(leave)), -np.ones(len(prev_g))],
                -np.inf,
                -1.0,
            )
    return True


def _plain_wait(rows: _StageRows, net: _StageNet, L: _StageLayout, j: int, col_upper) -> None:
    """Mode "none": every move keeps its letter but at most one between nested letters."""
    sig = L.sig(j)
    col_upper[sig + np.flatnonzero(net.changes & ~net.nested)] = 0.0
    ok = np.flatnonzero(net.changes & net.nested)
    if len(ok):
        rows.row(sig + ok, 1.0, -np.inf, 1.0)


def _change_rows(rows: _StageRows, net: _StageNet, L: _StageLayout, j: int) -> None:
    """Exact reading: y_j is M_j's letter, and stage j changes at least one of its bits."""
    G, N, mj = net.G, net.N, L.m(j)
    yj, dj = L.OY + (j - 1) * G, L.OD + (j - 1) * G
    for g in range(G):
        cg = net.region[g]
        rows.row(np.r_[yj + g, mj + cg], np.r_[1.0, -np.ones(len(cg))], -np.inf, 0.0)
        rows.row(np.r_[mj + cg, yj + g], np.r_[np.ones(len(cg)), -float(N)], -np.inf, 0.0)
        if j == 1:
            bit = float((net.y0 >> g) & 1)
            rows.row([dj + g, yj + g], [1.0, -1.0], -np.inf, bit)
            rows.row([dj + g, yj + g], [1.0, 1.0], -np.inf, 2.0 - bit)
        else:
            yp = L.OY + (j - 2) * G
            rows.row([dj + g, yj + g, yp + g], [1.0, -1.0, -1.0], -np.inf, 0.0)
            rows.row([dj + g, yj + g, yp + g], [1.0, 1.0, 1.0], -np.inf, 2.0)
    rows.row(dj + np.arange(G), 1.0, 1.0, np.inf)


def _end_rows(rows: _StageRows, net: _StageNet, L: _StageLayout, end: _End, lasso: bool) -> None:
    """A lasso returns to the marking where its cycle starts; a plan that stops ends on a stay
    cube."""
    P = net.P
    last = L.m(L.J)
    if lasso:
        if not isinstance(end, int):
            raise InternalError("a lasso stage path ends with the stage its cycle starts at")
        if end == 0:
            rows.block(np.arange(P), last + np.arange(P), np.ones(P), net.m0, net.m0, P)
        else:
            first = L.m(end)
            rows.block(
                np.r_[np.arange(P), np.arange(P)],
                np.r_[last + np.arange(P), first + np.arange(P)],
                np.r_[np.ones(P), -np.ones(P)],
                0.0,
                0.0,
                P,
            )
    else:
        if isinstance(end, int):
            raise InternalError("a stage path that stops ends with a stay cube")
        _cube_rows(rows, net, last, end[0], end[1])


def _stage_milp(
    net: _StageNet,
    stages: tuple[_Stage, ...],
    end: _End,
    lasso: bool,
    lam: float,
    mu: float,
    exact: bool,
) -> MilpProblem | None:
    """The joint MILP of one candidate path (None when a stage can never start)."""
    P, T, N = net.P, net.T, net.N
    L = _StageLayout(len(stages), P, T, net.G, exact)
    J, n, OB = L.J, L.n, L.OB
    rows = _StageRows()
    col_upper = np.full(n, float(N))
    col_upper[L.OY : OB] = 1.0
    col_upper[OB] = np.inf
    for j, st in enumerate(stages, start=1):
        _motion_rows(rows, net, L, j)
        if st.mode is None:
            _plain_wait(rows, net, L, j, col_upper)
        elif not _cube_wait_rows(rows, net, L, j, st.mode, col_upper):
            return None
        _cube_rows(rows, net, L.m(j), st.pos, st.neg)
        if exact:
            _change_rows(rows, net, L, j)
    _end_rows(rows, net, L, end, lasso)
    # congestion: Post sum_j sigma_j - b <= 0
    nc = net.cells
    r = np.concatenate([net.post_r for _ in range(J)] + [np.arange(nc)])
    c = np.concatenate([j * T + net.post_c for j in range(J)] + [np.full(nc, OB)])
    v = np.r_[np.ones(J * len(net.post_r)), -np.ones(nc)]
    rows.block(r, c, v, -np.inf, 0.0, nc)
    A, lo, hi = rows.matrix(n)
    cost = np.zeros(n)
    cost[: L.n_sig] = lam * np.tile(net.w, J)
    cost[OB] = mu
    integrality = np.zeros(n, dtype=bool)
    integrality[: L.n_sig] = True
    integrality[L.OY : L.OY + L.ny] = True
    blocks = {"sigma": (0, L.n_sig), "m": (L.OM, L.OM + J * P)}
    return MilpProblem(cost, A, lo, hi, np.zeros(n), col_upper, integrality, blocks)


def _cube_rows(rows: _StageRows, net: _StageNet, mcol0: int, pos: int, neg: int) -> None:
    """The marking at columns ``mcol0..`` satisfies the cube (pos, neg)."""
    for g in range(net.G):
        cg = net.region[g]
        if pos >> g & 1:
            rows.row(mcol0 + cg, 1.0, 1.0, np.inf)
        if neg >> g & 1 and len(cg):
            rows.row(mcol0 + cg, 1.0, 0.0, 0.0)


def _schedule(
    model: TeamModel,
    tl: TeamLetters,
    here: np.ndarray,
    sigma: np.ndarray,
    mode: tuple[int, int] | None,
) -> tuple[np.ndarray, list[np.ndarray]]:
    """Robot runs (N, s+1) walking the firings ``sigma`` of one stage from the robots' cells
    ``here``: at most one letter change a step, and the robot that enters a region of the
    waiting cube ``mode`` last."""
    sub = model.with_robots(here)
    walks, empty = robot_walks(sub, sigma)
    n = len(walks)
    special = None
    if mode is not None:
        avoid = mode[1]
        for r, w in enumerate(walks):
            if len(w) > 1 and tl.cell[w[-1]] & avoid and not tl.cell[w[-2]] & avoid:
                if special is not None:
                    raise InternalError("two robots enter a forbidden region in one stage")
                special = r
    pos = [0] * n
    runs = [np.asarray(here, dtype=np.int64).copy()]
    cur = runs[0].copy()

    def remaining(r: int) -> int:
        left = len(walks[r]) - 1 - pos[r]
        return left - 1 if r == special else left

    while any(remaining(r) > 0 for r in range(n)):
        changed = False
        nxt = cur.copy()
        for r in range(n):
            if remaining(r) <= 0:
                continue
            a, b = walks[r][pos[r]], walks[r][pos[r] + 1]
            if tl.cell[a] != tl.cell[b]:
                if changed:
                    continue
                changed = True
            nxt[r] = b
            pos[r] += 1
        cur = nxt
        runs.append(cur.copy())
    if special is not None:
        w = walks[special]
        while pos[special] < len(w) - 1:
            pos[special] += 1
            cur = cur.copy()
            cur[special] = w[pos[special]]
            runs.append(cur.copy())
    return np.stack(runs, axis=1), empty


class _Best(NamedTuple):
    """The cheapest stage plan so far: its path, how it ends, and its MILP (None when the
    robots need not move at all)."""

    stages: tuple[_Stage, ...]
    end: _End
    result: MilpResult | None
    problem: MilpProblem | None

    @property
    def objective(self) -> float:
        return _objective(self.result) if self.result is not None else 0.0


class _Found(NamedTuple):
    best: _Best | None
    #: stage MILPs solved
    tried: int
    seconds: float


def _objective(res: MilpResult) -> float:
    if res.objective is None:
        raise InternalError("the solver reported a solution without its objective")
    return res.objective


def _search(
    model: TeamModel,
    prep: Prepared,
    lasso: bool,
    lam: float,
    mu: float,
    solver: SolveOptions,
    budget: StageBudget,
) -> _Found:
    """Solve the stage MILPs of the candidate paths, waiting cubes first ("none" modes only in
    a second pass), within the budget."""
    aut = prep.aut
    t0 = time.perf_counter()
    exact = not aut.stutter_invariant
    net = _StageNet(model, prep.tl)
    best: _Best | None = None
    best_len = None
    tried = 0
    for every in (False, True):
        for stages, end in _candidates(aut, prep.S0, prep.stay, lasso, budget.max_stages, every):
            if best_len is not None and len(stages) > best_len + budget.extra_stages:
                break
            if tried >= budget.max_candidates or time.perf_counter() - t0 > budget.time_limit_s:
                break
            if not stages:  # the robots need not move at all
                if isinstance(end, int):  # pragma: no cover - a lasso has a stage
                    raise InternalError("a lasso stage path without stages")
                pos, neg = end
                if prep.y0 & pos == pos and not prep.y0 & neg:
                    best = _Best((), end, None, None)
                    best_len = 0
                continue
            if every and all(st.mode is not None for st in stages):
                continue  # tried in the first pass
            problem = _stage_milp(net, stages, end, lasso, lam, mu, exact)
            if problem is None:
                continue
            tried += 1
            left = budget.time_limit_s - (time.perf_counter() - t0)
            lim = min(left, solver.time_limit_s) if solver.time_limit_s else left
            res = solve(problem, replace(solver, time_limit_s=max(lim, 1e-3)))
            if not res.status.has_solution:
                continue
            if best is None or (
                best.result is not None and _objective(res) < best.objective - 1e-9
            ):
                best = _Best(stages, end, res, problem)
                best_len = len(stages) if best_len is None else best_len
        if best is not None:
            break
    return _Found(best, tried, time.perf_counter() - t0)


class _Walked(NamedTuple):
    """The robot runs of a stage plan: the prefix and, for a lasso, the cycle."""

    runs: np.ndarray
    cycle_runs: np.ndarray | None
    cycle_kw: dict[str, Any]
    cycle: Cycle | None


def _walk(model: TeamModel, tl: TeamLetters, best: _Best, lasso: bool) -> _Walked:
    """The robots walk every stage's firings (:func:`_schedule`); a lasso's cycle is closed."""
    J, T = len(best.stages), model.n_transitions
    if J:
        if best.result is None or best.result.x is None:
            raise InternalError("a stage plan without its solution")
        sig = np.rint(best.result.x[: J * T].reshape(J, T)).astype(np.int64)
    else:
        sig = np.zeros((0, T), int)
    here = np.asarray(model.robot_places, dtype=np.int64)
    parts = [here[:, None]]
    cycle_from = None
    for j, st in enumerate(best.stages):
        if lasso and j == best.end:
            cycle_from = sum(p.shape[1] for p in parts) - 1
        runs_j, _ = _schedule(model, tl, here, sig[j], st.mode)
        parts.append(runs_j[:, 1:])
        here = runs_j[:, -1]
    runs_all = np.concatenate(parts, axis=1)
    cycle_runs = None
    kw: dict[str, Any] = {}
    cycle = None
    if lasso:
        if cycle_from is None:  # pragma: no cover - a lasso has a cycle
            raise InternalError("a lasso stage plan without its cycle")
        runs = runs_all[:, : cycle_from + 1]
        first = runs_all[:, cycle_from:]
        cycle_runs = close_cycle(model, first[:, 0], firings_of_runs(model, first))
        kw, cycle = cycle_fields(model, cycle_runs)
    else:
        runs = runs_all
    if runs.shape[1] < 2:  # the robots need not move: one idle step keeps shapes regular
        runs = np.concatenate([runs, runs], axis=1)
    return _Walked(runs, cycle_runs, kw, cycle)


def plan_stages(
    model: TeamModel,
    prep: Prepared,
    *,
    lasso: bool,
    lam: float,
    mu: float,
    solver: SolveOptions,
    budget: StageBudget,
    attempts: list[Attempt],
    base: PetriStats,
) -> LtlPlan | None:
    """The cheapest stage plan over the automaton paths tried, or None when none works.

    The search is appended to ``attempts`` (one :class:`Attempt`); the plan's statistics are
    ``base`` with the plan's."""
    aut, tl = prep.aut, prep.tl
    found = _search(model, prep, lasso, lam, mu, solver, budget)
    best, tried, seconds = found
    attempts.append(
        Attempt(
            0,
            AttemptStatus.FOUND if best else AttemptStatus.NONE,
            seconds,
            best.objective if best else None,
            AttemptKind.STAGES,
        )
    )
    if best is None:
        return None
    J = len(best.stages)
    walked = _walk(model, tl, best, lasso)
    runs, kw = walked.runs, walked.cycle_kw
    word, cyc = check_plan(aut, tl, runs, walked.cycle_runs)
    firings = firings_of_runs(model, runs)
    total = firings.sum(axis=0) + (kw["cycle_firings"].sum(axis=0) if kw else 0)
    k = runs.shape[1] - 1
    stats = replace(
        base,
        cycle=walked.cycle,
        milp=best.problem.size() if best.problem is not None else None,
        k=k,
        stage_search=StageSearch(
            stages=J,
            path=tuple((s.src, s.dst) for s in best.stages),
            candidates_tried=tried,
        ),
        solve_seconds=seconds,
        metrics=PlanMetrics(
            objective=best.objective,
            distance=float(model.w @ firings.sum(axis=0)),
            congestion=int((model.cell_post @ total).max(initial=0)),
            moves=int(firings.sum()),
        ),
        solved_by="stage MILPs along automaton runs",
        weights=ObjectiveWeights(lam=lam, mu=mu),
    )
    shape = "a suffix cycle" if lasso else "the robots stopping"
    msg = (
        f"feasible plan ending with {shape}, k = {k}: {J} stage(s) along an accepting run of "
        f"the automaton, the cheapest of {tried} run(s) tried (sound, not proven optimal)"
    )
    return LtlPlan(
        PlanStatus.FEASIBLE,
        msg,
        METHOD,
        k=k,
        markings=markings_of_runs(runs, model.n_places),
        firings=firings,
        runs=runs,
        objective=best.objective,
        stats=stats,
        propositions=tl.propositions,
        word=tuple(word),
        cycle_word=tuple(cyc),
        **kw,
    )
