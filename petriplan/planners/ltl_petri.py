"""LTL (co-safe and general) missions on the team Petri net.

:func:`plan_ltl_petri` tries, in order (``method="auto"``):

1. **stage MILPs along accepting runs of the automaton** (:mod:`petriplan.planners.ltl_stages`,
   after Kloetzer & Mahulea, DEDS 2020): horizon-free, a few milliseconds each; sound, not
   complete, not proven optimal; soft collisions;
2. **the quotient check**: the product search (:mod:`petriplan.planners.product`) on the quotient
   net, whose places are the connected sets of cells of one letter (RMTool's reduced system).
   A robot moving inside a merged place keeps its letter, so the quotient has exactly the
   feasible missions of the full net (with soft collisions): "infeasible" there is a proof, and
   a quotient plan is walked out in the full net (sound, not optimal).  It is small when the
   regions are few, but it is a product: it grows with the team, and it is capped;
3. **the net composed with the Büchi automaton** in one MILP over a horizon of k steps (below;
   after Hustiu, Mahulea, Kloetzer, Lesage, TAC 2024, "Büchi included"): exact for its horizon
   and the only method for hard collisions.

The composed MILP follows the word semantics of :mod:`petriplan.planners.ltl_common`: in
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

**Guarantees.**  Every method is sound: a plan decodes to robot runs whose word the automaton
accepts (checked again before returning, and verified on the continuous trajectories by the
pipeline).  The composed MILP is complete up to its horizon: if a plan of at most k steps
exists, the k-step MILP finds the cheapest one; k is searched from a lower bound (hop distances
to the regions the automaton must see) and grown by half until the MILP is feasible, then while
the optimum improves.  ``stats['proof']`` says why a mission is infeasible: "structural" (no
accepting run over the letters the team can show, after removing the cells no accepting run
can enter), "quotient" (the exact quotient check), or "horizon" (no plan within k_max steps:
not a proof).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import shortest_path

from petriplan.errors import InputError, InternalError
from petriplan.petri.runs import markings_of_runs, token_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.ltl_common import (
    LtlPlan,
    TeamLetters,
    check_plan,
    close_cycle,
    firings_of_runs,
    quotient,
    realise_quotient,
    team_letters,
)
from petriplan.planners.ltl_stages import StageBudget, plan_stages
from petriplan.planners.plan import Attempt, PlanStatus
from petriplan.planners.product import ProductOptions, plan_product
from petriplan.solve.milp import MilpProblem, MilpStatus, SolveOptions, solve
from petriplan.spec.automata import (
    MAX_TABLE_PROPS,
    Automaton,
    Edge,
    Guard,
    stay_guards,
    step,
    trim,
)

__all__ = ["LtlPetriOptions", "plan_ltl_petri", "build_ltl_milp", "LtlLayout", "METHOD"]

METHOD = "ltl-petri-milp"
COLLISIONS = ("soft", "hard")
SUFFIX = ("auto", "never", "always")
METHODS = ("auto", "stages", "composed")


@dataclass(frozen=True)
class LtlPetriOptions:
    #: fixed horizon (steps; for a lasso, of the prefix and of the cycle each); None: search
    k: int | None = None
    #: cap on the automatic horizon (default: (automaton states + 1) x the hop diameter)
    k_max: int | None = None
    lam: float = 1.0
    mu: float = 1000.0
    #: "soft" (congestion cost mu b) or "hard" (at most one robot per cell, no swaps)
    collisions: str = "soft"
    #: "auto": stop if possible, else (formulas that are not co-safe) a suffix cycle;
    #: "never": stop only; "always": a suffix cycle
    suffix: str = "auto"
    solver: SolveOptions = field(default_factory=SolveOptions)
    #: keep growing k while the optimum improves
    refine: bool = True
    #: never build a MILP larger than this
    max_variables: int = 2_000_000
    #: "auto": stage MILPs along automaton runs first (fast, soft collisions), then the
    #: composed k-step MILP; "stages" or "composed" alone
    method: str = "auto"
    stages: StageBudget = field(default_factory=StageBudget)
    #: wall-clock cap of the whole planner (None: no cap)
    time_limit_s: float | None = 300.0
    #: caps of the quotient check
    quotient_max_states: int = 2_000_000
    quotient_max_memory_mb: float = 1024.0
    quotient_time_limit_s: float = 60.0

    def __post_init__(self) -> None:
        for name in ("k", "k_max"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise InputError(f"{name} must be a whole number >= 1, not {v}", field=name)
        for name in ("lam", "mu"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(f"{name} must be a finite number >= 0, not {v}", field=name)
        if self.collisions not in COLLISIONS:
            raise InputError(
                f"unknown collision mode '{self.collisions}' (choose soft or hard)",
                field="collisions",
            )
        if self.method not in METHODS:
            raise InputError(
                f"unknown method '{self.method}' (choose auto, stages or composed)",
                field="method",
            )
        if self.suffix not in SUFFIX:
            raise InputError(
                f"unknown suffix mode '{self.suffix}' (choose auto, never or always)",
                field="suffix",
            )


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


@dataclass(frozen=True)
class _Prepared:
    aut: Automaton
    tl: TeamLetters
    cubes: list  # (src, dst, pos, neg) per edge-cube
    stay: tuple[Guard, ...]
    S0: list[int]
    y0: int
    k_lower: int
    k_auto_max: int
    proof: str | None  # a reason the mission is infeasible, when structural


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


def _reachable(model: TeamModel, live: np.ndarray) -> np.ndarray:
    """Cells some robot can reach through ``live`` cells (starts count when live)."""
    P = model.n_places
    ok = live[model.src] & live[model.dst]
    g = sp.csr_matrix((np.ones(int(ok.sum())), (model.src[ok], model.dst[ok])), shape=(P, P))
    starts = np.unique(model.robot_places)
    starts = starts[live[starts]]
    if not len(starts):
        return np.zeros(P, dtype=bool)
    dist = shortest_path(g, unweighted=True, directed=True, indices=starts)
    return np.isfinite(dist).any(axis=0)


def _achievable_letters(model: TeamModel, tl: TeamLetters, reach: np.ndarray) -> np.ndarray:
    """(2**G,) bool: letters the team can possibly show with robots in the ``reach`` cells (an
    over-approximation: unions of N cell letters or crossing letters)."""
    G = len(tl.propositions)
    pool = set(tl.cell[reach].tolist())
    t_ok = reach[model.src] & reach[model.dst]
    pool |= set((tl.cell[model.src[t_ok]] & tl.cell[model.dst[t_ok]]).tolist())
    pool |= {int(tl.cell[p]) for p in model.robot_places}
    pool_arr = np.array(sorted(pool), dtype=np.int64)
    cur = pool_arr.copy()
    for _ in range(model.n_robots - 1):
        nxt = np.unique(np.bitwise_or.outer(cur, pool_arr).ravel())
        if len(nxt) == len(cur):
            break
        cur = nxt
    care = np.zeros(1 << G, dtype=bool)
    care[cur] = True
    return care


def _prune(model: TeamModel, tl: TeamLetters, aut: Automaton):
    """Drop the edge-cubes no achievable letter satisfies, and the cells no accepting run can
    enter (a robot there makes every remaining edge false), until nothing changes.  Returns
    the pruned automaton, the letters that can occur and the reachable live cells."""
    live = np.ones(model.n_places, dtype=bool)
    cur = aut
    for _ in range(2 * model.n_places + 2):
        reach = _reachable(model, live)
        care = _achievable_letters(model, tl, reach)
        letters = np.flatnonzero(care)
        edges = []
        for e in cur.edges:
            cubes = [
                (p, n)
                for p, n in e.guard.cubes
                if (((letters & p) == p) & ((letters & n) == 0)).any()
            ]
            if cubes:
                edges.append(Edge(e.src, e.dst, Guard(tuple(cubes))))
        nxt = trim(replace_edges(cur, edges))
        negs = np.array([n for e in nxt.edges for _, n in e.guard.cubes], dtype=np.int64)
        ok = (np.bitwise_and.outer(tl.cell, negs) == 0).any(axis=1) if len(negs) else live & False
        new_live = live & ok
        same = nxt.n_edges == cur.n_edges and nxt.n_states == cur.n_states
        cur = nxt
        if same and np.array_equal(new_live, live):
            break
        live = new_live
    return cur, care, reach & live


def _prepare(model: TeamModel, aut: Automaton, lasso: bool) -> _Prepared:
    tl = team_letters(model, aut)
    G = len(tl.propositions)
    pruned, care, _live = _prune(model, tl, aut)
    y0 = tl.marking(model.m0)
    S0 = sorted(step(pruned, [pruned.initial], y0))
    proof = None
    if not S0:
        proof = "the team's first observation already violates the mission"
    stay = stay_guards(pruned, care) if G <= MAX_TABLE_PROPS else None
    if stay is None:  # pragma: no cover - guarded by the caller
        raise InputError(f"the Petri-net planner supports at most {MAX_TABLE_PROPS} regions")
    cubes = [(e.src, e.dst, p, n) for e in pruned.edges for p, n in e.guard.cubes]
    # hop distance from the team to every proposition (a letter holding g needs that many steps)
    P = model.n_places
    g = sp.csr_matrix((np.ones(model.n_transitions), (model.src, model.dst)), shape=(P, P))
    dist = shortest_path(g, unweighted=True, directed=True, indices=np.unique(model.robot_places))
    best = dist.min(axis=0)
    reach = np.isfinite(best)
    diameter = int(best[reach].max()) if reach.any() else 0
    d_prop = np.full(G, np.inf)
    for q in range(G):
        cells = np.flatnonzero((tl.cell >> q) & 1)
        if len(cells):
            d_prop[q] = best[cells].min()

    def need(pos: int) -> float:
        bits = [q for q in range(G) if pos >> q & 1]
        return max((d_prop[q] for q in bits), default=0.0)

    # earliest step (lower bound) at which each automaton state can be reached
    S = pruned.n_states
    early = np.full(S, np.inf)
    for s in S0:
        early[s] = 0.0
    for _ in range(S + 1):
        changed = False
        for src, dst, p, _n in cubes:
            if math.isfinite(early[src]):
                t = max(early[src] + 0.5, need(p))
                if t < early[dst] - 1e-12:
                    early[dst] = t
                    changed = True
        if not changed:
            break
    if proof is None:
        if lasso:
            useful = [s for s in range(S) if math.isfinite(early[s])]
            if not pruned.accepting or not useful:
                proof = "the automaton has no accepting run over the letters the team can show"
            k_lower = 1
        else:
            targets = [
                max(early[s], min(need(p) for p, _ in stay[s].cubes))
                for s in range(S)
                if math.isfinite(early[s]) and stay[s].cubes
            ]
            if not targets:
                proof = (
                    "no run of the automaton over the letters the team can show ends in a "
                    "state that accepts the robots stopping"
                )
                k_lower = 1
            else:
                k_lower = max(1, math.ceil(min(targets)))
    else:
        k_lower = 1
    k_auto_max = max(8, (S + 1) * max(diameter, 1))
    return _Prepared(pruned, tl, cubes, stay, S0, y0, k_lower, k_auto_max, proof)


def replace_edges(aut: Automaton, edges) -> Automaton:
    return Automaton(
        aut.propositions,
        aut.n_states,
        aut.initial,
        aut.accepting,
        tuple(edges),
        aut.kind,
        aut.source,
        aut.stutter_invariant,
        aut.cosafe,
    )


def build_ltl_milp(
    model: TeamModel,
    prep: _Prepared,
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


def plan_ltl_petri(
    model: TeamModel, aut: Automaton, options: LtlPetriOptions | None = None
) -> LtlPlan:
    """Plan the team for the automaton ``aut`` on its Petri net.

    ``method="auto"`` (default): (1) stage MILPs along accepting runs of the automaton
    (:mod:`petriplan.planners.ltl_stages`; soft collisions); (2) if none works, the quotient
    check: the product search on the quotient net (cells of one letter merged), which decides
    feasibility exactly: "infeasible" there is a proof, and with soft collisions its plan is
    realised in the full net; (3) the composed k-step MILP (hard collisions, or when the
    quotient is too large).  ``"stages"`` and ``"composed"`` run one method alone."""
    options = options or LtlPetriOptions()
    t_start = time.perf_counter()
    hard = options.collisions == "hard"
    if hard and (model.m0 > 1).any():
        raise InputError(
            "hard collision avoidance needs the robots to start in distinct cells",
            field="robots",
        )
    if len(aut.propositions) > MAX_TABLE_PROPS:
        raise InputError(
            f"the mission names {len(aut.propositions)} regions; the Petri-net LTL planner "
            f"supports at most {MAX_TABLE_PROPS} (use the product baseline)"
        )
    modes = []
    if options.suffix in ("auto", "never"):
        modes.append(False)
    if options.suffix == "always" or (options.suffix == "auto" and not aut.cosafe):
        modes.append(True)
    base = {
        "places": model.n_places,
        "transitions": model.n_transitions,
        "robots": model.n_robots,
        "automaton_states": aut.n_states,
        "automaton_edges": aut.n_edges,
        "collisions": options.collisions,
        "exact_reading": not aut.stutter_invariant,
    }
    attempts: list[Attempt] = []
    deadline = None
    if options.time_limit_s is not None:
        deadline = t_start + options.time_limit_s
    if options.solver.time_limit_s is not None:
        end = t_start + options.solver.time_limit_s
        deadline = end if deadline is None else min(deadline, end)

    def finish(plan: LtlPlan) -> LtlPlan:
        plan.stats["attempts"] = [a.__dict__ for a in attempts]
        plan.stats["seconds"] = time.perf_counter() - t_start
        return replace(plan, attempts=tuple(attempts))

    def infeasible(msg: str, proof: str) -> LtlPlan:
        stats = {**base, "proof": proof}
        return finish(LtlPlan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats))

    cache: dict[bool, _Prepared] = {}

    def prep_of(lasso: bool) -> _Prepared:
        if lasso not in cache:
            cache[lasso] = _prepare(model, aut, lasso)
        return cache[lasso]

    any_prep = prep_of(modes[0])
    base.update(
        automaton_states_used=any_prep.aut.n_states, automaton_edge_cubes=len(any_prep.cubes)
    )
    if all(prep_of(m).proof is not None for m in modes):
        return infeasible(f"no plan satisfies the mission: {any_prep.proof}", "structural")
    # (1) stages
    if options.method != "composed" and not hard:
        for lasso in modes:
            prep = prep_of(lasso)
            if prep.proof is not None:
                continue
            budget = options.stages
            if deadline is not None:
                left = max(deadline - time.perf_counter(), 1e-3)
                budget = replace(budget, time_limit_s=min(budget.time_limit_s, left))
            staged = plan_stages(
                model,
                prep,
                lasso=lasso,
                lam=options.lam,
                mu=options.mu,
                solver=options.solver,
                budget=budget,
                attempts=attempts,
                base_stats=dict(base),
            )
            if staged is not None:
                return finish(staged)
        if options.method == "stages":
            return infeasible(
                "no stage plan along the automaton runs tried (the stage method is not "
                "complete: use method 'auto' or 'composed')",
                "none",
            )
    # (2) the quotient decides feasibility
    if options.method == "auto":
        found = _quotient_plan(model, any_prep, options, attempts, deadline)
        if found is not None and found[0] == "infeasible":
            return infeasible(
                "no plan satisfies the mission: the product of the quotient net (cells of one "
                f"letter merged, {found[1]} states) with the automaton has no accepting run",
                "quotient",
            )
        if found is not None and found[0] == "plan" and not hard:
            plan = _realised(model, any_prep, found[1], found[2], options, base)
            return finish(plan)
    # (3) the composed MILP
    last = None
    for lasso in modes:
        prep = prep_of(lasso)
        if prep.proof is not None:
            continue
        result = _search(model, prep, options, lasso, hard, attempts, deadline, base, t_start)
        if result.status.has_plan or result.status == PlanStatus.LIMIT:
            return finish(result)
        last = result
    stats = {**base, "proof": "horizon"}
    msg = last.message if last is not None else "no plan"
    return finish(LtlPlan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats))


def _quotient_plan(model, prep, options, attempts, deadline):
    """("infeasible", states) | ("plan", quotient, plan) | None (the search hit a cap)."""
    t0 = time.perf_counter()
    q = quotient(model, prep.tl)
    left = options.quotient_time_limit_s
    if deadline is not None:
        left = min(left, max(deadline - time.perf_counter(), 1e-3))
    lasso = {"auto": None, "never": False, "always": True}[options.suffix]
    res = plan_product(
        q.model,
        prep.aut,
        ProductOptions(
            max_states=options.quotient_max_states,
            max_memory_mb=options.quotient_max_memory_mb,
            time_limit_s=left,
            lasso=lasso,
        ),
    )
    attempts.append(
        Attempt(0, f"quotient-{res.status.value}", time.perf_counter() - t0, res.objective)
    )
    if res.status == PlanStatus.INFEASIBLE:
        return ("infeasible", res.stats.get("product_states", 0))
    if res.status.has_plan:
        return ("plan", q, res)
    return None


def _realised(model, prep, q, qplan, options, base) -> LtlPlan:
    runs, cycle_runs = realise_quotient(model, q, qplan.runs, qplan.cycle_runs)
    word, cyc = check_plan(prep.aut, prep.tl, runs, cycle_runs)
    firings = firings_of_runs(model, runs)
    kw = {}
    stats = dict(base)
    total = firings.sum(axis=0)
    if cycle_runs is not None:
        cf = firings_of_runs(model, cycle_runs)
        total = total + cf.sum(axis=0)
        kw = dict(
            cycle_runs=cycle_runs,
            cycle_markings=markings_of_runs(cycle_runs, model.n_places),
            cycle_firings=cf,
        )
        stats["cycle_steps"] = int(cycle_runs.shape[1] - 1)
        stats["cycle_distance"] = float(model.w @ cf.sum(axis=0))
    distance = float(model.w @ firings.sum(axis=0))
    congestion = int((model.post @ total).max(initial=0))
    objective = options.lam * float(model.w @ total) + options.mu * congestion
    k = runs.shape[1] - 1
    stats.update(
        k=k,
        distance=distance,
        congestion=congestion,
        objective=objective,
        moves=int(firings.sum()),
        quotient_places=q.model.n_places,
        quotient_product_states=qplan.stats.get("product_states"),
        solved_by="quotient product, realised in the full net",
    )
    shape = "a suffix cycle" if cycle_runs is not None else "the robots stopping"
    msg = (
        f"feasible plan ending with {shape}, k = {k}: a plan of the quotient net "
        f"({q.model.n_places} merged places) walked out in the full net (sound, not optimal)"
    )
    return LtlPlan(
        PlanStatus.FEASIBLE,
        msg,
        "ltl-petri-quotient",
        k=k,
        markings=markings_of_runs(runs, model.n_places),
        firings=firings,
        runs=runs,
        objective=objective,
        stats=stats,
        propositions=prep.tl.propositions,
        word=tuple(word),
        cycle_word=tuple(cyc),
        **kw,
    )


def _grow(k: int) -> int:
    return max(k + 1, math.ceil(1.5 * k))


def _search(model, prep, options, lasso, hard, attempts, deadline, base, t_start) -> LtlPlan:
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
        cf = firings_of_runs(model, cycle_runs)
        cycle_kw = dict(
            cycle_runs=cycle_runs,
            cycle_markings=markings_of_runs(cycle_runs, model.n_places),
            cycle_firings=cf,
        )
        stats["cycle_steps"] = int(cycle_runs.shape[1] - 1)
        stats["cycle_distance"] = float(model.w @ cf.sum(axis=0))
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
    msg = (
        f"{status.value} plan ending with {shape} for k = {kp} ({how}; optimal for this "
        "horizon" + (")" if status == PlanStatus.OPTIMAL else f", gap {res.mip_gap:.3g})")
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
