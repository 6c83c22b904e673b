"""The Petri-net LTL planner's exact method: the team net composed with the Büchi automaton in
one MILP over a horizon of k steps (after Hustiu, Mahulea, Kloetzer, Lesage, TAC 2024, "Büchi
included"), and the search over k (:func:`plan_composed`).

The composed MILP follows the word semantics of :mod:`petriplan.planners.temporal.common`: in
step i the net fires ``sigma_i`` (every token moves at most one hop, at most one of them
changing its letter), and the automaton reads two letters, the crossing letter ``x_i`` and the
arrival letter ``y_i`` (position 2i-1 and 2i; position 0 is the initial marking's letter).  ::

    m_i = m_{i-1} + C sigma_i,  Pre sigma_i <= m_{i-1},  chg' sigma_i <= 1          motion
    y_ig <= V_g m_i <= N y_ig                                            arrival letter
    x_ig <= V_g m_{i-1} - Out_g sigma_i <= N x_ig                        crossing letter
    sum_{e in out(s)} u_{p,e} + v_{p,s} = sum_{e in in(s)} u_{p-1,e} + v_{p-1,s}    automaton
    sum_{e: g in pos(e)} u_{p,e} <= l_pg,  sum_{e: g in neg(e)} u_{p,e} <= 1 - l_pg     guards
    skip_p = sum_s v_{p,s} <= 1 - |l_pg - l_(p-1)g|         a skip only repeats a letter

A count proposition ``count(Y)>=n`` (at least n robots in Y) replaces its letter rows by
``c - n z >= 0`` and ``c - (N - n + 1) z <= n - 1`` with ``c = V_Y m_i`` (arrival) or
``c = V_Y m_{i-1} - Out_Y sigma_i`` (crossing): its bit z is 1 exactly when ``c >= n``.

``u_{p,e}`` takes automaton edge-cube e at position p (``Out_g[t] = 1`` when t leaves region
g; ``l_p`` is the letter read at p).  A repeated letter is skipped (the word has no
repetitions); for a formula that is not stutter-invariant the skip is also *forced*
(``sum_g d_pg + skip_p >= 1`` with ``d_pg <= l_pg xor l_(p-1)g``), otherwise the automaton may
read the repetition, which changes nothing.  Idle steps come last.  The plan ends in one of two
ways:

* **stop** (default): at position 2k the automaton state s must accept the last letter
  repeated forever: a cube of :func:`~petriplan.spec.automata.stay_guards` of s holds on y_k;
* **lasso** (a suffix cycle of k steps after a prefix of k): ``m_2k = m_k``, the automaton is
  back in the state it had at position 2k, an accepting state is visited and a letter is read
  in between.

Collisions: *soft* (default) adds the seed's congestion ``Post sum sigma_i <= b`` with cost
``mu b``; *hard* requires ``m_{i-1} + Post sigma_i <= 1`` (a robot enters only an empty cell,
one robot per cell, no swaps).  The cost is ``lambda w' sum sigma_i (+ mu b)``.

**Horizon.**  The k-step MILP is complete up to its horizon: if a plan of at most k steps
exists, it finds the cheapest one.  :func:`plan_composed` searches k from the lower bound of
:func:`~petriplan.planners.temporal.prepare.prepare` (hop distances to the regions the automaton
must see) and grows it by half until the MILP is feasible, then while the optimum improves; a
plan is decoded into robot runs and its word checked against the automaton before returning.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Any, NamedTuple

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InternalError
from petriplan.petri.runs import token_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.result import Attempt, AttemptStatus, PlanMetrics, PlanStatus
from petriplan.planners.temporal.common import (
    LtlPlan,
    TeamLetters,
    check_plan,
    close_cycle,
    cycle_fields,
)
from petriplan.planners.temporal.options import LtlPetriOptions
from petriplan.planners.temporal.prepare import Prepared
from petriplan.planners.temporal.stats import HorizonSearch, ObjectiveWeights, PetriStats
from petriplan.solve import MilpProblem, MilpResult, MilpStatus, solve

__all__ = ["build_ltl_milp", "LtlLayout", "plan_composed", "METHOD"]

METHOD = "ltl-petri-milp"


@dataclass(frozen=True)
class LtlLayout:
    """Where the composed MILP's blocks of columns start (see the module docstring): the
    markings, the firings, the letters (arrival y, crossing x), the initial automaton state
    z0, the edge-cubes taken u, the skips v, the letter changes d (exact reading), the stay
    cubes f and the congestion b (soft collisions)."""

    k: int  # total steps
    k_prefix: int  # steps before the cycle (== k without a cycle)
    P: int
    T: int
    G: int
    S: int
    EC: int  # automaton edge-cubes
    FC: int  # stay cubes (0 for a lasso)
    exact: bool
    soft: bool

    @property
    def m(self) -> int:
        return 0

    @property
    def sigma(self) -> int:
        return self.k * self.P

    @property
    def y(self) -> int:
        return self.sigma + self.k * self.T

    @property
    def x(self) -> int:
        return self.y + self.k * self.G

    @property
    def z0(self) -> int:
        return self.x + self.k * self.G

    @property
    def u(self) -> int:
        return self.z0 + self.S

    @property
    def v(self) -> int:
        return self.u + 2 * self.k * self.EC

    @property
    def d(self) -> int:
        return self.v + 2 * self.k * self.S

    @property
    def f(self) -> int:
        return self.d + (2 * self.k * self.G if self.exact else 0)

    @property
    def b(self) -> int:
        return self.f + self.FC

    @property
    def n_vars(self) -> int:
        return self.b + (1 if self.soft else 0)

    @property
    def lasso(self) -> bool:
        """Whether the horizon ends in a suffix cycle."""
        return self.k > self.k_prefix

    def m_cols(self, i: int) -> np.ndarray:
        """Columns of the marking m_i (i >= 1)."""
        return self.m + (i - 1) * self.P + np.arange(self.P)

    def s_cols(self, i: int) -> np.ndarray:
        """Columns of the firings sigma_i."""
        return self.sigma + (i - 1) * self.T + np.arange(self.T)

    def y_cols(self, i: int) -> np.ndarray:
        """Columns of the arrival letter y_i."""
        return self.y + (i - 1) * self.G + np.arange(self.G)

    def x_cols(self, i: int) -> np.ndarray:
        """Columns of the crossing letter x_i."""
        return self.x + (i - 1) * self.G + np.arange(self.G)


class _Rows:
    def __init__(self, n: int):
        self.n = n
        self.r: list[np.ndarray] = []
        self.c: list[np.ndarray] = []
        self.v: list[np.ndarray] = []
        self.lo: list[float] = []
        self.hi: list[float] = []

    def add(self, cols, vals, lo, hi) -> None:
        row = len(self.lo)
        cols = np.asarray(cols, dtype=np.int64).reshape(-1)
        vals = np.broadcast_to(np.asarray(vals, dtype=float), cols.shape)
        self.r.append(np.full(len(cols), row, dtype=np.int64))
        self.c.append(cols)
        self.v.append(np.array(vals, dtype=float))
        self.lo.append(lo)
        self.hi.append(hi)

    def add_block(self, A: sp.spmatrix, offsets: np.ndarray, lo, hi) -> None:
        """Rows ``lo <= A x[offsets] <= hi`` (A is rows x len(offsets))."""
        A = sp.coo_matrix(A)
        base = len(self.lo)
        nr = A.shape[0]
        self.r.append(A.row.astype(np.int64) + base)
        self.c.append(np.asarray(offsets, dtype=np.int64)[A.col])
        self.v.append(A.data.astype(float))
        self.lo.extend(np.broadcast_to(np.asarray(lo, dtype=float), (nr,)).tolist())
        self.hi.extend(np.broadcast_to(np.asarray(hi, dtype=float), (nr,)).tolist())

    def matrix(self) -> tuple[sp.csr_matrix, np.ndarray, np.ndarray]:
        m = len(self.lo)
        if self.r:
            r, c, v = np.concatenate(self.r), np.concatenate(self.c), np.concatenate(self.v)
        else:
            r = c = np.zeros(0, dtype=np.int64)
            v = np.zeros(0)
        A = sp.csr_matrix((v, (r, c)), shape=(m, self.n))
        return A, np.array(self.lo, dtype=float), np.array(self.hi, dtype=float)


class _Net(NamedTuple):
    """The net's pieces the composed MILP's motion and letter rows use."""

    C: sp.spmatrix
    pre: sp.spmatrix
    post: sp.spmatrix
    m0: np.ndarray
    #: (G, P): the cells of every proposition's region
    Vg: sp.csr_matrix
    #: (G, T): t leaves the region g
    out_g: sp.csr_matrix
    #: the transitions that change their robot's letter
    chg: np.ndarray
    N: int
    #: (cells, T) the transitions entering each cell, and (cells, P) the places of each cell
    #: (a coloured net's collisions and congestion count every class in a cell)
    cell_post: sp.csr_matrix
    cell_map: sp.csr_matrix
    #: the letter bits that hold when some robot is in their region, and the counts' bits
    #: with their thresholds (``count(Y)>=n``: at least n robots in Y)
    ors: np.ndarray
    counted: np.ndarray
    thresholds: np.ndarray


def _net(model: TeamModel, tl: TeamLetters) -> _Net:
    G = len(tl.propositions)
    bits = ((tl.cell[None, :] >> np.arange(G)[:, None]) & 1).astype(float)  # (G, P)
    out_g = sp.csr_matrix(
        (
            ((tl.cell[model.src][None, :] >> np.arange(G)[:, None]) & 1)
            & ~((tl.cell[model.dst][None, :] >> np.arange(G)[:, None]) & 1)
        ).astype(float)
    )
    m0 = model.m0.astype(float)
    chg = np.flatnonzero(tl.changes)
    counted = np.array([bit for bit, _n in tl.counts], dtype=np.int64)
    thresholds = np.array([n for _bit, n in tl.counts], dtype=float)
    return _Net(
        model.C,
        model.pre,
        model.post,
        m0,
        sp.csr_matrix(bits),
        out_g,
        chg,
        model.n_robots,
        model.cell_post,
        model.cell_map,
        np.setdiff1d(np.arange(G), counted),
        counted,
        thresholds,
    )


def _step_rows(rows: _Rows, L: LtlLayout, net: _Net, i: int, hard: bool) -> None:
    """Step i's motion (state equation, enabling, one letter change, hard collisions) and its
    letters (arrival y_i, crossing x_i)."""
    P, N = L.P, net.N
    IP = sp.identity(P, format="csr")
    IG = sp.identity(L.G, format="csr")
    Vg, out_g = net.Vg, net.out_g
    m, m_prev, s, y, x = L.m_cols(i), L.m_cols(i - 1), L.s_cols(i), L.y_cols(i), L.x_cols(i)
    prev = net.m0 if i == 1 else None
    if prev is None:
        rows.add_block(sp.hstack([IP, -IP, -net.C]), np.r_[m, m_prev, s], 0.0, 0.0)
        rows.add_block(sp.hstack([net.pre, -IP]), np.r_[s, m_prev], -np.inf, 0.0)
    else:
        rows.add_block(sp.hstack([IP, -net.C]), np.r_[m, s], prev, prev)
        rows.add_block(net.pre, s, -np.inf, prev)
    if len(net.chg):  # at most one robot changes its letter
        rows.add(L.sigma + (i - 1) * L.T + net.chg, 1.0, -np.inf, 1.0)
    if hard:  # a robot enters only an empty cell (whatever the classes in it)
        if prev is None:
            rows.add_block(sp.hstack([net.cell_post, net.cell_map]), np.r_[s, m_prev], -np.inf, 1.0)
        else:
            rows.add_block(net.cell_post, s, -np.inf, 1.0 - net.cell_map @ prev)
    if len(net.counted):  # the counts' bits have rows of their own (_count_rows)
        _count_rows(rows, L, net, i, prev)
        keep = net.ors
        IG, Vg, out_g = IG[keep], Vg[keep], out_g[keep]
    # arrival letter y_i
    rows.add_block(sp.hstack([IG, -Vg]), np.r_[y, m], -np.inf, 0.0)
    rows.add_block(sp.hstack([Vg, -N * IG]), np.r_[m, y], -np.inf, 0.0)
    # crossing letter x_i: x <= V m_{i-1} - Out sigma_i <= N x
    if prev is None:
        rows.add_block(sp.hstack([IG, -Vg, out_g]), np.r_[x, m_prev, s], -np.inf, 0.0)
        rows.add_block(sp.hstack([Vg, -out_g, -N * IG]), np.r_[m_prev, s, x], -np.inf, 0.0)
    else:
        vm0 = Vg @ prev
        rows.add_block(sp.hstack([IG, out_g]), np.r_[x, s], -np.inf, vm0)
        rows.add_block(sp.hstack([-out_g, -N * IG]), np.r_[s, x], -np.inf, -vm0)


def _count_rows(rows: _Rows, L: LtlLayout, net: _Net, i: int, prev: np.ndarray | None) -> None:
    """Step i's count bits: with c the robots in the count's region (``V_Y m_i`` on arrival,
    ``V_Y m_{i-1} - Out_Y sigma_i`` on the crossing, the robot on the shared edge left out
    when it leaves Y) and n the threshold, ``c - n z >= 0`` and ``c - (N - n + 1) z <= n - 1``:
    the bit z is 1 exactly when ``c >= n`` (the Boolean planner's count rows)."""
    cb, n, N = net.counted, net.thresholds, float(net.N)
    sel = sp.csr_matrix((np.ones(len(cb)), (np.arange(len(cb)), cb)), shape=(len(cb), L.G))
    lo_z, hi_z = sp.diags(n) @ sel, sp.diags(N - n + 1.0) @ sel
    Vc, out_c = net.Vg[cb], net.out_g[cb]
    m, s, y, x = L.m_cols(i), L.s_cols(i), L.y_cols(i), L.x_cols(i)
    rows.add_block(sp.hstack([Vc, -lo_z]), np.r_[m, y], 0.0, np.inf)
    rows.add_block(sp.hstack([Vc, -hi_z]), np.r_[m, y], -np.inf, n - 1.0)
    if prev is None:
        m_prev = L.m_cols(i - 1)
        rows.add_block(sp.hstack([Vc, -out_c, -lo_z]), np.r_[m_prev, s, x], 0.0, np.inf)
        rows.add_block(sp.hstack([Vc, -out_c, -hi_z]), np.r_[m_prev, s, x], -np.inf, n - 1.0)
    else:
        c0 = Vc @ prev
        rows.add_block(sp.hstack([-out_c, -lo_z]), np.r_[s, x], -c0, np.inf)
        rows.add_block(sp.hstack([-out_c, -hi_z]), np.r_[s, x], -np.inf, n - 1.0 - c0)


def _net_rows(rows: _Rows, L: LtlLayout, net: _Net, hard: bool) -> None:
    """Every step's rows, then idle steps last, the congestion and a lasso's closing marking."""
    K, k, T, P = L.k, L.k_prefix, L.T, L.P
    for i in range(1, K + 1):
        _step_rows(rows, L, net, i, hard)
    # idle steps only at the end (of the prefix, and of the cycle): removes symmetric copies
    for i in range(1, K):
        if i == k:
            continue
        rows.add(
            np.r_[L.s_cols(i + 1), L.s_cols(i)],
            np.r_[np.ones(T), -float(net.N) * np.ones(T)],
            -np.inf,
            0.0,
        )
    if not hard:  # congestion: the robots entering each cell, every class counted
        cells = net.cell_post.shape[0]
        A = sp.hstack([sp.kron(np.ones((1, K)), net.cell_post), -np.ones((cells, 1))])
        rows.add_block(A, np.r_[L.sigma + np.arange(K * T), L.b], -np.inf, 0.0)
    if L.lasso:  # the cycle returns to the prefix's last marking
        IP = sp.identity(P, format="csr")
        rows.add_block(sp.hstack([IP, -IP]), np.r_[L.m_cols(K), L.m_cols(k)], 0.0, 0.0)


class _Reading:
    """The automaton's columns: edge-cubes taken, skips, and the letter read at a position."""

    def __init__(self, L: LtlLayout, prep: Prepared):
        self.L = L
        self.y0 = prep.y0
        cubes = prep.cubes
        self.src = np.array([c[0] for c in cubes], dtype=np.int64)
        self.dst = np.array([c[1] for c in cubes], dtype=np.int64)
        self.pos = np.array([c[2] for c in cubes], dtype=np.int64)
        self.neg = np.array([c[3] for c in cubes], dtype=np.int64)

    def u(self, p: int) -> np.ndarray:
        """Columns of the edge-cubes taken at position p."""
        L = self.L
        return L.u + (p - 1) * L.EC + np.arange(L.EC)

    def v(self, p: int) -> np.ndarray:
        """Columns of the skips (per state) at position p."""
        L = self.L
        return L.v + (p - 1) * L.S + np.arange(L.S)

    def letter(self, p: int) -> np.ndarray | None:
        """Columns of the letter read at position p (None at position 0: the constant y0)."""
        if p == 0:
            return None
        i = (p + 1) // 2
        return self.L.x_cols(i) if p % 2 == 1 else self.L.y_cols(i)

    def into(self, p: int, s: int) -> tuple[np.ndarray, np.ndarray]:
        """Columns (and coefficients) of 'the automaton is in s after position p'."""
        if p == 0:
            return np.array([self.L.z0 + s]), np.array([1.0])
        cols = np.r_[self.u(p)[self.dst == s], self.v(p)[s]]
        return cols, np.ones(len(cols))

    def out_of(self, p: int, s: int) -> tuple[np.ndarray, np.ndarray]:
        cols = np.r_[self.u(p)[self.src == s], self.v(p)[s]]
        return cols, np.ones(len(cols))


def _guard_rows(
    rows: _Rows, rd: _Reading, p: int, cols: np.ndarray, pcols: np.ndarray | None
) -> None:
    """Position p: the guards of the edge-cubes taken hold on the letter read, and a skip only
    repeats the previous letter (``pcols`` None: the constant initial letter)."""
    S, y0 = rd.L.S, rd.y0
    uc, vc = rd.u(p), rd.v(p)
    for g in range(rd.L.G):
        has_pos = (rd.pos >> g) & 1 == 1
        has_neg = (rd.neg >> g) & 1 == 1
        if has_pos.any():
            rows.add(np.r_[uc[has_pos], cols[g]], np.r_[np.ones(has_pos.sum()), -1.0], -np.inf, 0.0)
        if has_neg.any():
            rows.add(np.r_[uc[has_neg], cols[g]], np.r_[np.ones(has_neg.sum()), 1.0], -np.inf, 1.0)
        # skip only when the letter repeats: skip + l - l' <= 1, skip - l + l' <= 1
        if pcols is None:
            bit = float((y0 >> g) & 1)
            rows.add(np.r_[vc, cols[g]], np.r_[np.ones(S), 1.0], -np.inf, 1.0 + bit)
            rows.add(np.r_[vc, cols[g]], np.r_[np.ones(S), -1.0], -np.inf, 1.0 - bit)
        else:
            rows.add(np.r_[vc, cols[g], pcols[g]], np.r_[np.ones(S), 1.0, -1.0], -np.inf, 1.0)
            rows.add(np.r_[vc, cols[g], pcols[g]], np.r_[np.ones(S), -1.0, 1.0], -np.inf, 1.0)


def _forced_skip_rows(
    rows: _Rows, rd: _Reading, p: int, cols: np.ndarray, pcols: np.ndarray | None
) -> None:
    """Exact reading: position p either changes a letter bit (d_pg <= l_pg xor l_(p-1)g) or
    skips."""
    L = rd.L
    dc = L.d + (p - 1) * L.G + np.arange(L.G)
    for g in range(L.G):
        if pcols is None:
            bit = float((rd.y0 >> g) & 1)
            # d <= l + bit and d <= 2 - l - bit
            rows.add(np.r_[dc[g], cols[g]], [1.0, -1.0], -np.inf, bit)
            rows.add(np.r_[dc[g], cols[g]], [1.0, 1.0], -np.inf, 2.0 - bit)
        else:
            rows.add(np.r_[dc[g], cols[g], pcols[g]], [1.0, -1.0, -1.0], -np.inf, 0.0)
            rows.add(np.r_[dc[g], cols[g], pcols[g]], [1.0, 1.0, 1.0], -np.inf, 2.0)
    rows.add(np.r_[dc, rd.v(p)], 1.0, 1.0, np.inf)


def _automaton_rows(rows: _Rows, rd: _Reading) -> None:
    """One initial state, the automaton's flow from position to position, its guards."""
    L = rd.L
    K, S = L.k, L.S
    rows.add(L.z0 + np.arange(S), 1.0, 1.0, 1.0)
    for p in range(0, 2 * K):
        for s in range(S):
            ci, vi = rd.into(p, s)
            co, vo = rd.out_of(p + 1, s)
            rows.add(np.r_[ci, co], np.r_[vi, -vo], 0.0, 0.0)
    for p in range(1, 2 * K + 1):
        cols = rd.letter(p)
        if cols is None:  # pragma: no cover - p >= 1
            raise InternalError("position 0 has no letter columns")
        pcols = rd.letter(p - 1)
        _guard_rows(rows, rd, p, cols, pcols)
        if L.exact:
            _forced_skip_rows(rows, rd, p, cols, pcols)


def _lasso_rows(rows: _Rows, rd: _Reading, accepting: frozenset[int]) -> None:
    """The cycle ends in the automaton state it began in, visits an accepting state and reads a
    letter."""
    L = rd.L
    K, k = L.k, L.k_prefix
    for s in range(L.S):
        ci, vi = rd.into(2 * K, s)
        cp, vp = rd.into(2 * k, s)
        rows.add(np.r_[ci, cp], np.r_[vi, -vp], 0.0, 0.0)
    cols = [rd.into(p, s)[0] for p in range(2 * k + 1, 2 * K + 1) for s in sorted(accepting)]
    if cols:
        rows.add(np.concatenate(cols), 1.0, 1.0, np.inf)
    else:
        rows.add(np.array([L.z0]), 0.0, 1.0, np.inf)  # no accepting state: infeasible
    skips = np.concatenate([rd.v(p) for p in range(2 * k + 1, 2 * K + 1)])
    rows.add(skips, 1.0, -np.inf, 2 * (K - k) - 1)


def _stop_rows(rows: _Rows, rd: _Reading, stay_cubes: list[tuple[int, int, int]]) -> None:
    """The last automaton state accepts the last letter repeated forever: one of its stay
    cubes holds on y_K."""
    L = rd.L
    fc_state = np.array([c[0] for c in stay_cubes], dtype=np.int64)
    fc_pos = np.array([c[1] for c in stay_cubes], dtype=np.int64)
    fc_neg = np.array([c[2] for c in stay_cubes], dtype=np.int64)
    fcols = L.f + np.arange(len(stay_cubes))
    for s in range(L.S):
        ci, vi = rd.into(2 * L.k, s)
        mine = fcols[fc_state == s]
        rows.add(np.r_[ci, mine], np.r_[vi, -np.ones(len(mine))], 0.0, 0.0)
    yk = L.y_cols(L.k)
    for g in range(L.G):
        hp = (fc_pos >> g) & 1 == 1
        hn = (fc_neg >> g) & 1 == 1
        if hp.any():
            rows.add(np.r_[fcols[hp], yk[g]], np.r_[np.ones(hp.sum()), -1.0], -np.inf, 0.0)
        if hn.any():
            rows.add(np.r_[fcols[hn], yk[g]], np.r_[np.ones(hn.sum()), 1.0], -np.inf, 1.0)


class _Columns(NamedTuple):
    cost: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    integrality: np.ndarray


def _columns(L: LtlLayout, w: np.ndarray, S0: list[int], N: int, lam: float, mu: float) -> _Columns:
    """The columns' bounds, integrality and cost."""
    n, S, hard = L.n_vars, L.S, not L.soft
    upper = np.ones(n)
    cap = 1.0 if hard else float(N)
    upper[L.m : L.sigma] = cap
    upper[L.sigma : L.y] = cap
    z_ok = np.zeros(S, dtype=bool)
    z_ok[S0] = True
    upper[L.z0 : L.z0 + S] = z_ok.astype(float)
    if not hard:
        upper[L.b] = np.inf
    integrality = np.zeros(n, dtype=bool)
    integrality[L.sigma : L.z0 + S] = True  # firings, letters, initial state
    if L.lasso:
        integrality[L.u : L.v] = True
    integrality[L.f : L.b] = True
    cost = np.zeros(n)
    cost[L.sigma : L.y] = lam * np.tile(w, L.k)
    if not hard:
        cost[L.b] = mu
    return _Columns(cost, np.zeros(n), upper, integrality)


def build_ltl_milp(
    model: TeamModel,
    prep: Prepared,
    k: int,
    *,
    k_cycle: int = 0,
    hard: bool = False,
    lam: float = 1.0,
    mu: float = 1000.0,
) -> tuple[MilpProblem, LtlLayout]:
    """The composed MILP for ``k`` prefix steps (plus ``k_cycle`` cycle steps), rows as in the
    module docstring, and the layout of its columns."""
    aut, tl = prep.aut, prep.tl
    G, S = len(tl.propositions), aut.n_states
    lasso = k_cycle > 0
    stay_cubes = [] if lasso else [(s, p, n) for s in range(S) for p, n in prep.stay[s].cubes]
    L = LtlLayout(
        k + k_cycle,
        k,
        model.n_places,
        model.n_transitions,
        G,
        S,
        len(prep.cubes),
        len(stay_cubes),
        not aut.stutter_invariant,
        not hard,
    )
    rows = _Rows(L.n_vars)
    _net_rows(rows, L, _net(model, tl), hard)
    rd = _Reading(L, prep)
    _automaton_rows(rows, rd)
    if lasso:
        _lasso_rows(rows, rd, aut.accepting)
    else:
        _stop_rows(rows, rd, stay_cubes)
    A, lo, hi = rows.matrix()
    cols = _columns(L, model.w, prep.S0, model.n_robots, lam, mu)
    blocks = {
        "m": (L.m, L.sigma),
        "sigma": (L.sigma, L.y),
        "y": (L.y, L.x),
        "x": (L.x, L.z0),
        "automaton": (L.z0, L.f),
        "final": (L.f, L.b),
    }
    problem = MilpProblem(cols.cost, A, lo, hi, cols.lower, cols.upper, cols.integrality, blocks)
    return problem, L


def _decode(model: TeamModel, L: LtlLayout, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Markings (K+1, P) and firings (K, T) of a solution."""
    K, P, T = L.k, L.P, L.T
    sig = x[L.sigma : L.y].reshape(K, T)
    s = np.rint(sig)
    if np.abs(sig - s).max(initial=0.0) > 1e-6:
        raise InternalError("the solver returned fractional firing counts")
    s = np.maximum(s, 0).astype(np.int64)
    markings = np.empty((K + 1, P), dtype=np.int64)
    markings[0] = model.m0
    for i in range(K):
        markings[i + 1] = markings[i] + (model.C @ s[i]).astype(np.int64)
    if (markings < 0).any():
        raise InternalError("the solver's firings empty a place")
    return markings, s


def _grow(k: int) -> int:
    return max(k + 1, math.ceil(1.5 * k))


class _Solved(NamedTuple):
    """The best MILP solution of the horizon search so far."""

    problem: MilpProblem
    layout: LtlLayout
    result: MilpResult
    x: np.ndarray
    objective: float


class _Search(NamedTuple):
    """How the horizon search ended."""

    best: _Solved | None
    #: the last horizon tried (or about to be)
    k: int
    k_cap: int
    fixed: bool
    #: a larger horizon would exceed ``max_variables``
    size_capped: bool


def _solved(problem: MilpProblem, layout: LtlLayout, res: MilpResult) -> _Solved:
    if res.x is None or res.objective is None:
        raise InternalError("the solver reported a solution without its values")
    return _Solved(problem, layout, res, res.x, res.objective)


def _search(
    model: TeamModel,
    prep: Prepared,
    options: LtlPetriOptions,
    lasso: bool,
    hard: bool,
    attempts: list[Attempt],
    deadline: float | None,
) -> _Search:
    """Search the horizon k as in the module docstring; every solve is appended to
    ``attempts``."""
    fixed = options.k is not None
    k = int(options.k) if options.k is not None else prep.k_lower
    k_cap = int(options.k) if options.k is not None else (options.k_max or prep.k_auto_max)
    k = min(k, k_cap)
    best: _Solved | None = None
    per_step = model.n_places + model.n_transitions
    while True:
        if (2 * k if lasso else k) * per_step > options.max_variables:
            return _Search(best, k, k_cap, fixed, True)
        problem, layout = build_ltl_milp(
            model, prep, k, k_cycle=k if lasso else 0, hard=hard, lam=options.lam, mu=options.mu
        )
        solver = options.solver
        limits = []
        if deadline is not None:
            limits.append(deadline - time.perf_counter())
        if best is not None:
            limits.append(min(max(0.25, best.result.solve_seconds), 10.0))
        if limits:
            if min(limits) <= 0:
                break
            solver = replace(solver, time_limit_s=max(min(limits), 1e-3))
        res = solve(problem, solver)
        attempts.append(Attempt(k, AttemptStatus.of(res.status), res.solve_seconds, res.objective))
        if res.status.has_solution:
            now = _solved(problem, layout, res)
            improved = best is None or now.objective < best.objective - 1e-9 * max(
                1.0, abs(best.objective)
            )
            if improved:
                best = now
            if fixed or not options.refine or not improved or k >= k_cap:
                break
            if res.status != MilpStatus.OPTIMAL:
                break
        elif res.status == MilpStatus.INFEASIBLE:
            if best is not None or k >= k_cap:
                break
        else:
            break
        if deadline is not None and time.perf_counter() >= deadline:
            break
        k = min(_grow(k), k_cap)
    return _Search(best, k, k_cap, fixed, False)


def _shape(lasso: bool) -> str:
    return "a suffix cycle" if lasso else "the robots stopping"


def _no_plan(
    search: _Search,
    options: LtlPetriOptions,
    lasso: bool,
    attempts: list[Attempt],
    stats: PetriStats,
) -> LtlPlan:
    """The plan of a search that found none: a limit, or infeasible up to the horizon."""
    shape = _shape(lasso)
    last = attempts[-1] if attempts else None
    if search.size_capped:
        msg = (
            f"no plan ending with {shape} up to k = {last.k if last else search.k}; a larger "
            f"horizon would exceed {options.max_variables} variables"
        )
        return LtlPlan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))
    if last is not None and last.label == AttemptStatus.INFEASIBLE.value:
        how = "fixed" if search.fixed else ("k_max" if options.k_max else "the automatic cap")
        msg = (
            f"no plan ending with {shape} within k = {last.k} steps ({how}); the Petri-net "
            "planner is complete only up to its horizon (raise `k_max`, or decide it "
            "exactly with `planner` product)"
        )
        return LtlPlan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats, attempts=tuple(attempts))
    why = "the time limit" if last is None else f"the solver ({last.label})"
    msg = f"{why} stopped the search before a plan ending with {shape} was found"
    return LtlPlan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))


def _plan_of(
    model: TeamModel,
    prep: Prepared,
    options: LtlPetriOptions,
    lasso: bool,
    search: _Search,
    best: _Solved,
    attempts: list[Attempt],
    stats: PetriStats,
    t_start: float,
) -> LtlPlan:
    """The plan of the best solution (``stats``: the search's, the plan's added): decoded into
    robot runs, its word checked."""
    L, res = best.layout, best.result
    markings, firings = _decode(model, L, best.x)
    runs_all = token_runs(model, markings, firings)
    kp = L.k_prefix
    runs = runs_all[:, : kp + 1]
    cycle_kw: dict[str, Any] = {}
    cycle_runs = None
    cycle = None
    if lasso:
        cycle_runs = close_cycle(model, runs[:, -1], firings[kp:])
        cycle_kw, cycle = cycle_fields(model, cycle_runs)
    word, cyc = check_plan(prep.aut, prep.tl, runs, cycle_runs)
    pf = firings[:kp]
    total = firings.sum(axis=0)
    stats = replace(
        stats,
        cycle=cycle,
        milp=best.problem.size(),
        k=kp,
        solve_seconds=sum(a.seconds for a in attempts),
        metrics=PlanMetrics(
            objective=best.objective,
            distance=float(model.w @ pf.sum(axis=0)),
            congestion=int((model.cell_post @ total).max(initial=0)),
            moves=int(pf.sum()),
        ),
        mip_gap=res.mip_gap,
        solved_by="LP relaxation (integral)" if res.method == "lp" else "MILP",
        seconds=time.perf_counter() - t_start,
        weights=ObjectiveWeights(lam=options.lam, mu=options.mu),
    )
    status = PlanStatus.OPTIMAL if res.status == MilpStatus.OPTIMAL else PlanStatus.FEASIBLE
    how = "fixed" if search.fixed else "automatic"
    quality = (
        "the best" if status == PlanStatus.OPTIMAL else f"within gap {res.mip_gap:.3g} of the best"
    )
    msg = (
        f"{status.value} plan ending with {_shape(lasso)} for k = {kp} ({how}): {quality} of the "
        f"plans of {kp} steps in lambda x distance + mu x congestion; not compared with other "
        "horizons (a longer one may be shorter)"
    )
    return LtlPlan(
        status,
        msg,
        METHOD,
        k=kp,
        markings=markings[: kp + 1],
        firings=pf,
        runs=runs,
        objective=best.objective,
        stats=stats,
        attempts=tuple(attempts),
        propositions=prep.tl.propositions,
        word=tuple(word),
        cycle_word=tuple(cyc),
        **cycle_kw,
    )


def plan_composed(
    model: TeamModel,
    prep: Prepared,
    options: LtlPetriOptions,
    lasso: bool,
    hard: bool,
    attempts: list[Attempt],
    deadline: float | None,
    base: PetriStats,
    t_start: float,
) -> LtlPlan:
    """The composed-MILP plan for ``prep`` ending with the robots stopping or (``lasso``) with
    a suffix cycle, searching the horizon as in the module docstring.

    Parameters
    ----------
    options : LtlPetriOptions
        The Petri-net planner's options.
    attempts : list of Attempt
        The MILP solves are appended to it.
    deadline : float or None
        A :func:`time.perf_counter` time that caps the search.
    base : PetriStats
        The statistics every plan of the planner carries.
    t_start : float
        When the planner started (for ``stats.seconds``).
    """
    search = _search(model, prep, options, lasso, hard, attempts, deadline)
    stats = replace(
        base,
        attempts=tuple(attempts),
        horizon=HorizonSearch(k_lower=prep.k_lower, k_cap=search.k_cap),
    )
    if search.best is None:
        stats = replace(stats, seconds=time.perf_counter() - t_start)
        return _no_plan(search, options, lasso, attempts, stats)
    return _plan_of(model, prep, options, lasso, search, search.best, attempts, stats, t_start)
