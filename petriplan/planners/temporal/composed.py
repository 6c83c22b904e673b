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

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InternalError
from petriplan.petri.runs import token_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.result import Attempt, PlanStatus
from petriplan.planners.temporal.common import (
    LtlPlan,
    check_plan,
    close_cycle,
    cycle_fields,
)
from petriplan.planners.temporal.prepare import Prepared
from petriplan.solve.milp import MilpProblem, MilpStatus, solve

__all__ = ["build_ltl_milp", "LtlLayout", "plan_composed", "METHOD"]

METHOD = "ltl-petri-milp"


@dataclass(frozen=True)
class LtlLayout:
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
    module docstring."""
    aut, tl = prep.aut, prep.tl
    P, T, N = model.n_places, model.n_transitions, model.n_robots
    G, S = len(tl.propositions), aut.n_states
    K = k + k_cycle
    lasso = k_cycle > 0
    exact = not aut.stutter_invariant
    stay_cubes = [] if lasso else [(s, p, n) for s in range(S) for p, n in prep.stay[s].cubes]
    L = LtlLayout(K, k, P, T, G, S, len(prep.cubes), len(stay_cubes), exact, not hard)
    n = L.n_vars
    rows = _Rows(n)
    C, pre, post = model.C, model.pre, model.post
    m0 = model.m0.astype(float)
    # region incidence for the propositions
    bits = ((tl.cell[None, :] >> np.arange(G)[:, None]) & 1).astype(float)  # (G, P)
    Vg = sp.csr_matrix(bits)
    out_g = sp.csr_matrix(
        (
            ((tl.cell[model.src][None, :] >> np.arange(G)[:, None]) & 1)
            & ~((tl.cell[model.dst][None, :] >> np.arange(G)[:, None]) & 1)
        ).astype(float)
    )  # (G, T): t leaves g
    chg = np.flatnonzero(tl.changes)
    IP = sp.identity(P, format="csr")

    def mcol(i):  # columns of m_i (i >= 1)
        return L.m + (i - 1) * P + np.arange(P)

    def scol(i):
        return L.sigma + (i - 1) * T + np.arange(T)

    def ycol(i):
        return L.y + (i - 1) * G + np.arange(G)

    def xcol(i):
        return L.x + (i - 1) * G + np.arange(G)

    for i in range(1, K + 1):
        prev = m0 if i == 1 else None
        # state equation
        if prev is None:
            A = sp.hstack([IP, -IP, -C])
            rows.add_block(A, np.r_[mcol(i), mcol(i - 1), scol(i)], 0.0, 0.0)
        else:
            rows.add_block(sp.hstack([IP, -C]), np.r_[mcol(i), scol(i)], prev, prev)
        # enabling
        if prev is None:
            rows.add_block(sp.hstack([pre, -IP]), np.r_[scol(i), mcol(i - 1)], -np.inf, 0.0)
        else:
            rows.add_block(pre, scol(i), -np.inf, prev)
        # at most one robot changes its letter
        if len(chg):
            rows.add(L.sigma + (i - 1) * T + chg, 1.0, -np.inf, 1.0)
        if hard:
            if prev is None:
                rows.add_block(sp.hstack([post, IP]), np.r_[scol(i), mcol(i - 1)], -np.inf, 1.0)
            else:
                rows.add_block(post, scol(i), -np.inf, 1.0 - prev)
        # arrival letter y_i
        IG = sp.identity(G, format="csr")
        rows.add_block(sp.hstack([IG, -Vg]), np.r_[ycol(i), mcol(i)], -np.inf, 0.0)
        rows.add_block(sp.hstack([Vg, -N * IG]), np.r_[mcol(i), ycol(i)], -np.inf, 0.0)
        # crossing letter x_i: x <= V m_{i-1} - Out sigma_i <= N x
        if prev is None:
            rows.add_block(
                sp.hstack([IG, -Vg, out_g]), np.r_[xcol(i), mcol(i - 1), scol(i)], -np.inf, 0.0
            )
            rows.add_block(
                sp.hstack([Vg, -out_g, -N * IG]),
                np.r_[mcol(i - 1), scol(i), xcol(i)],
                -np.inf,
                0.0,
            )
        else:
            vm0 = Vg @ prev
            rows.add_block(sp.hstack([IG, out_g]), np.r_[xcol(i), scol(i)], -np.inf, vm0)
            rows.add_block(sp.hstack([-out_g, -N * IG]), np.r_[scol(i), xcol(i)], -np.inf, -vm0)
    # idle steps only at the end (of the prefix, and of the cycle): removes symmetric copies
    for i in range(1, K):
        if i == k:
            continue
        rows.add(
            np.r_[scol(i + 1), scol(i)], np.r_[np.ones(T), -float(N) * np.ones(T)], -np.inf, 0.0
        )
    if not hard:
        A = sp.hstack([sp.kron(np.ones((1, K)), post), -np.ones((P, 1))])
        rows.add_block(A, np.r_[L.sigma + np.arange(K * T), L.b], -np.inf, 0.0)
    if lasso:
        rows.add_block(sp.hstack([IP, -IP]), np.r_[mcol(K), mcol(k)], 0.0, 0.0)

    # automaton: edge-cubes, skip arcs
    EC = len(prep.cubes)
    ec_src = np.array([c[0] for c in prep.cubes], dtype=np.int64)
    ec_dst = np.array([c[1] for c in prep.cubes], dtype=np.int64)
    ec_pos = np.array([c[2] for c in prep.cubes], dtype=np.int64)
    ec_neg = np.array([c[3] for c in prep.cubes], dtype=np.int64)

    def ucol(p):
        return L.u + (p - 1) * EC + np.arange(EC)

    def vcol(p):
        return L.v + (p - 1) * S + np.arange(S)

    def letter(p):
        """("const", mask) or ("var", columns of the letter read at position p)."""
        if p == 0:
            return ("const", prep.y0)
        i = (p + 1) // 2
        return ("var", xcol(i) if p % 2 == 1 else ycol(i))

    def in_cols(p, s):
        """Columns (and coefficients) of 'the automaton is in s after position p'."""
        if p == 0:
            return np.array([L.z0 + s]), np.array([1.0])
        cols = np.r_[ucol(p)[ec_dst == s], vcol(p)[s]]
        return cols, np.ones(len(cols))

    def out_cols(p, s):
        cols = np.r_[ucol(p)[ec_src == s], vcol(p)[s]]
        return cols, np.ones(len(cols))

    rows.add(L.z0 + np.arange(S), 1.0, 1.0, 1.0)
    for p in range(0, 2 * K):
        for s in range(S):
            ci, vi = in_cols(p, s)
            co, vo = out_cols(p + 1, s)
            rows.add(np.r_[ci, co], np.r_[vi, -vo], 0.0, 0.0)
    for p in range(1, 2 * K + 1):
        kind, cols = letter(p)
        _, pcols = letter(p - 1)
        pkind = letter(p - 1)[0]
        uc = ucol(p)
        for g in range(G):
            has_pos = (ec_pos >> g) & 1 == 1
            has_neg = (ec_neg >> g) & 1 == 1
            if has_pos.any():
                rows.add(
                    np.r_[uc[has_pos], cols[g]], np.r_[np.ones(has_pos.sum()), -1.0], -np.inf, 0.0
                )
            if has_neg.any():
                rows.add(
                    np.r_[uc[has_neg], cols[g]], np.r_[np.ones(has_neg.sum()), 1.0], -np.inf, 1.0
                )
            # skip only when the letter repeats: skip + l - l' <= 1, skip - l + l' <= 1
            vc = vcol(p)
            if pkind == "const":
                bit = float((prep.y0 >> g) & 1)
                rows.add(np.r_[vc, cols[g]], np.r_[np.ones(S), 1.0], -np.inf, 1.0 + bit)
                rows.add(np.r_[vc, cols[g]], np.r_[np.ones(S), -1.0], -np.inf, 1.0 - bit)
            else:
                rows.add(np.r_[vc, cols[g], pcols[g]], np.r_[np.ones(S), 1.0, -1.0], -np.inf, 1.0)
                rows.add(np.r_[vc, cols[g], pcols[g]], np.r_[np.ones(S), -1.0, 1.0], -np.inf, 1.0)
        if exact:
            dc = L.d + (p - 1) * G + np.arange(G)
            for g in range(G):
                if pkind == "const":
                    bit = float((prep.y0 >> g) & 1)
                    # d <= l + bit and d <= 2 - l - bit
                    rows.add(np.r_[dc[g], cols[g]], [1.0, -1.0], -np.inf, bit)
                    rows.add(np.r_[dc[g], cols[g]], [1.0, 1.0], -np.inf, 2.0 - bit)
                else:
                    rows.add(np.r_[dc[g], cols[g], pcols[g]], [1.0, -1.0, -1.0], -np.inf, 0.0)
                    rows.add(np.r_[dc[g], cols[g], pcols[g]], [1.0, 1.0, 1.0], -np.inf, 2.0)
            rows.add(np.r_[dc, vcol(p)], 1.0, 1.0, np.inf)
    if lasso:
        for s in range(S):
            ci, vi = in_cols(2 * K, s)
            cp, vp = in_cols(2 * k, s)
            rows.add(np.r_[ci, cp], np.r_[vi, -vp], 0.0, 0.0)
        acc = sorted(aut.accepting)
        cols = []
        for p in range(2 * k + 1, 2 * K + 1):
            for s in acc:
                cols.append(in_cols(p, s)[0])
        if cols:
            rows.add(np.concatenate(cols), 1.0, 1.0, np.inf)
        else:
            rows.add(np.array([L.z0]), 0.0, 1.0, np.inf)  # no accepting state: infeasible
        skips = np.concatenate([vcol(p) for p in range(2 * k + 1, 2 * K + 1)])
        rows.add(skips, 1.0, -np.inf, 2 * k_cycle - 1)
    else:
        fc_state = np.array([c[0] for c in stay_cubes], dtype=np.int64)
        fc_pos = np.array([c[1] for c in stay_cubes], dtype=np.int64)
        fc_neg = np.array([c[2] for c in stay_cubes], dtype=np.int64)
        fcols = L.f + np.arange(len(stay_cubes))
        for s in range(S):
            ci, vi = in_cols(2 * K, s)
            mine = fcols[fc_state == s]
            rows.add(np.r_[ci, mine], np.r_[vi, -np.ones(len(mine))], 0.0, 0.0)
        yk = ycol(K)
        for g in range(G):
            hp = (fc_pos >> g) & 1 == 1
            hn = (fc_neg >> g) & 1 == 1
            if hp.any():
                rows.add(np.r_[fcols[hp], yk[g]], np.r_[np.ones(hp.sum()), -1.0], -np.inf, 0.0)
            if hn.any():
                rows.add(np.r_[fcols[hn], yk[g]], np.r_[np.ones(hn.sum()), 1.0], -np.inf, 1.0)

    A, lo, hi = rows.matrix()
    col_lower = np.zeros(n)
    col_upper = np.ones(n)
    cap = 1.0 if hard else float(N)
    col_upper[L.m : L.sigma] = cap
    col_upper[L.sigma : L.y] = cap
    z_ok = np.zeros(S, dtype=bool)
    z_ok[prep.S0] = True
    col_upper[L.z0 : L.z0 + S] = z_ok.astype(float)
    if not hard:
        col_upper[L.b] = np.inf
    integrality = np.zeros(n, dtype=bool)
    integrality[L.sigma : L.z0 + S] = True  # firings, letters, initial state
    if lasso:
        integrality[L.u : L.v] = True
    integrality[L.f : L.b] = True
    c = np.zeros(n)
    c[L.sigma : L.y] = lam * np.tile(model.w, K)
    if not hard:
        c[L.b] = mu
    blocks = {
        "m": (L.m, L.sigma),
        "sigma": (L.sigma, L.y),
        "y": (L.y, L.x),
        "x": (L.x, L.z0),
        "automaton": (L.z0, L.f),
        "final": (L.f, L.b),
    }
    return MilpProblem(c, A, lo, hi, col_lower, col_upper, integrality, blocks), L


def _decode(model: TeamModel, L: LtlLayout, x: np.ndarray):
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


def plan_composed(model, prep, options, lasso, hard, attempts, deadline, base, t_start) -> LtlPlan:
    """The composed-MILP plan for ``prep`` ending with the robots stopping or (``lasso``) with
    a suffix cycle, searching the horizon as in the module docstring.  ``options`` is the
    planner's :class:`~petriplan.planners.temporal.petri.LtlPetriOptions`; the MILP attempts are
    appended to ``attempts``; ``deadline`` (a :func:`time.perf_counter` time) caps the search."""
    fixed = options.k is not None
    k = int(options.k) if fixed else prep.k_lower
    k_cap = int(options.k) if fixed else (options.k_max or prep.k_auto_max)
    k = min(k, k_cap)
    best = None
    per_step = model.n_places + model.n_transitions
    size_capped = False
    while True:
        K = 2 * k if lasso else k
        if K * per_step > options.max_variables:
            size_capped = True
            break
        problem, layout = build_ltl_milp(
            model,
            prep,
            k,
            k_cycle=k if lasso else 0,
            hard=hard,
            lam=options.lam,
            mu=options.mu,
        )
        solver = options.solver
        limits = []
        if deadline is not None:
            limits.append(deadline - time.perf_counter())
        if best is not None:
            limits.append(min(max(0.25, best[2].solve_seconds), 10.0))
        if limits:
            if min(limits) <= 0:
                break
            solver = replace(solver, time_limit_s=max(min(limits), 1e-3))
        res = solve(problem, solver)
        attempts.append(Attempt(k, res.status.value, res.solve_seconds, res.objective))
        if res.status.has_solution:
            improved = best is None or res.objective < best[2].objective - 1e-9 * max(
                1.0, abs(best[2].objective)
            )
            if improved:
                best = (problem, layout, res)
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
    stats = {**base, "attempts": [a.__dict__ for a in attempts], "k_lower": prep.k_lower}
    stats["k_cap"] = k_cap
    shape = "a suffix cycle" if lasso else "the robots stopping"
    if best is None:
        stats["seconds"] = time.perf_counter() - t_start
        last = attempts[-1] if attempts else None
        if size_capped:
            msg = (
                f"no plan ending with {shape} up to k = {last.k if last else k}; a larger "
                f"horizon would exceed {options.max_variables} variables"
            )
            return LtlPlan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))
        if last is not None and last.status == MilpStatus.INFEASIBLE.value:
            how = "fixed" if fixed else ("k_max" if options.k_max else "the automatic cap")
            msg = (
                f"no plan ending with {shape} within k = {last.k} steps ({how}); the Petri-net "
                "planner is complete only up to its horizon (raise --k-max, or decide it "
                "exactly with --planner product)"
            )
            return LtlPlan(
                PlanStatus.INFEASIBLE, msg, METHOD, stats=stats, attempts=tuple(attempts)
            )
        why = "the time limit" if last is None else f"the solver ({last.status})"
        msg = f"{why} stopped the search before a plan ending with {shape} was found"
        return LtlPlan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))
    problem, L, res = best
    markings, firings = _decode(model, L, res.x)
    runs_all = token_runs(model, markings, firings)
    kp = L.k_prefix
    runs = runs_all[:, : kp + 1]
    cycle_kw = {}
    cycle_runs = None
    if lasso:
        cycle_runs = close_cycle(model, runs[:, -1], firings[kp:])
        cycle_kw = cycle_fields(model, cycle_runs, stats)
    word, cyc = check_plan(prep.aut, prep.tl, runs, cycle_runs)
    pf = firings[:kp]
    total = firings.sum(axis=0)
    stats.update(problem.statistics())
    stats.update(
        k=kp,
        solve_seconds=sum(a.seconds for a in attempts),
        objective=res.objective,
        distance=float(model.w @ pf.sum(axis=0)),
        congestion=int((model.post @ total).max(initial=0)),
        moves=int(pf.sum()),
        mip_gap=res.mip_gap,
        solved_by="LP relaxation (integral)" if res.method == "lp" else "MILP",
        seconds=time.perf_counter() - t_start,
        lam=options.lam,
        mu=options.mu,
    )
    status = PlanStatus.OPTIMAL if res.status == MilpStatus.OPTIMAL else PlanStatus.FEASIBLE
    how = "fixed" if fixed else "automatic"
    best = (
        "the best" if status == PlanStatus.OPTIMAL else f"within gap {res.mip_gap:.3g} of the best"
    )
    msg = (
        f"{status.value} plan ending with {shape} for k = {kp} ({how}): {best} of the plans "
        f"of {kp} steps in lambda x distance + mu x congestion; not compared with other "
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
        objective=res.objective,
        stats=stats,
        attempts=tuple(attempts),
        propositions=prep.tl.propositions,
        word=tuple(word),
        cycle_word=tuple(cyc),
        **cycle_kw,
    )
