"""Boolean-specification planning on the team Petri net (the seed's MILP, formulation (2)).

::

    min  lambda * w' * sum_i sigma_i + mu * b
    s.t. m_i = m_{i-1} + C sigma_i,  m_{i-1} - Pre sigma_i >= 0             i = 1..k
         one row per clause: sum_g alpha_j(g) x_g >= 1 + sum_g min(alpha_j(g), 0)
         N x_g >= V_g m_k,  x_g <= V_g m_k                                 final propositions
         N (k+1) x_g >= V_g sum_{i=0..k} m_i,  x_g <= V_g sum_{i=0..k} m_i  trajectory propositions
         Post sum_i sigma_i <= b 1                                          congestion
         sigma_i integer >= 0, m_i >= 0, x binary, b >= 0

Columns: ``m_1..m_k`` (k|P|), ``sigma_1..sigma_k`` (k|T|), trajectory ``x^T`` (|Pi|), final
``x^F`` (|Pi|), ``b``, then the Tseitin auxiliaries of a non-CNF formula.  A CNF formula gives
k(|P|+|T|) + 2|Pi| + 1 variables, k|T| integer, 2|Pi| binary, k|P| equalities and
k|P| + clauses + 4|Pi| + |P| inequalities.

**Choosing k.**  ``m_{i-1} >= Pre sigma_i`` lets every robot move at most one cell a step, so k
bounds the number of hops.  Feasibility is monotone in k (robots may idle), so the automatic
search starts from a lower bound (the largest hop distance from the team to a region the mission
requires, avoiding cells the mission forbids) and grows k by half until the MILP is feasible;
then, because more steps can only lower the cost, it grows k again while the optimum improves.
It stops at ``K* = (|R_phi| + 1) (c - 1)``, with |R_phi| the number of regions the formula
names and c the size of the largest connected set of allowed cells that holds a robot: a bound
that provably suffices, because any satisfying plan can be shortened so that each robot walks,
inside the cells its own plan already used, along shortest paths from its start through one cell
of each region it was the witness for (at most |R_phi| of them) to its final cell, every leg at
most c - 1 hops, without changing which regions are visited or occupied at the end.  An
infeasible MILP at ``K*`` therefore proves the mission infeasible.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components, shortest_path

from petriplan.errors import InputError
from petriplan.petri.runs import token_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.plan import Attempt, Plan, PlanStatus
from petriplan.solve.milp import MilpProblem, MilpResult, MilpStatus, SolveOptions, solve
from petriplan.spec.boolean import Const, Final, Formula, Visit, atoms, evaluate, format_formula
from petriplan.spec.clauses import ClauseForm, simplify, to_clauses

__all__ = [
    "BooleanOptions",
    "plan_boolean",
    "build_boolean_milp",
    "BooleanLayout",
    "horizon_bounds",
]

METHOD = "boolean-milp"
#: time for the horizon-free relaxation (a lower bound and a fast infeasibility proof)
AGGREGATE_BUDGET_S = 3.0
#: relative MIP gap of the horizon-free relaxation (HiGHS's default is 1e-4)
AGGREGATE_GAP = 1e-6
FORMULATIONS = ("crossings", "entries", "seed")


@dataclass(frozen=True)
class BooleanOptions:
    #: fixed horizon; ``None`` chooses it automatically (see the module docstring)
    k: int | None = None
    #: cap on the automatic horizon (default: the proven bound K*)
    k_max: int | None = None
    lam: float = 1.0
    mu: float = 1000.0
    solver: SolveOptions = field(default_factory=SolveOptions)
    #: with automatic k, keep growing k while the optimum improves
    refine: bool = True
    #: "crossings" (default, tightest LP), "entries" or "seed" (the printed rows); see
    #: build_boolean_milp
    formulation: str = "crossings"
    #: time for each refinement solve (default: the first plan's solve time, 0.25 .. 10 s)
    refine_budget_s: float | None = None
    #: the automatic search never builds a MILP larger than this (memory guard)
    max_variables: int = 3_000_000
    #: first try to realise the horizon-free relaxation's optimum as robot walks (exact when it
    #: works: see plan_boolean); False always solves the k-step MILP
    flow_first: bool = True

    def __post_init__(self) -> None:
        for name in ("k", "k_max"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise InputError(f"{name} must be a whole number >= 1, not {v}", field=name)
        for name in ("lam", "mu"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(f"{name} must be a finite number >= 0, not {v}", field=name)


@dataclass(frozen=True)
class BooleanLayout:
    """Column offsets of the MILP blocks."""

    k: int
    n_places: int
    n_transitions: int
    n_regions: int
    n_aux: int

    @property
    def m(self) -> int:
        return 0

    @property
    def sigma(self) -> int:
        return self.k * self.n_places

    @property
    def x_traj(self) -> int:
        return self.sigma + self.k * self.n_transitions

    @property
    def x_final(self) -> int:
        return self.x_traj + self.n_regions

    @property
    def b(self) -> int:
        return self.x_final + self.n_regions

    @property
    def aux(self) -> int:
        return self.b + 1

    @property
    def n_vars(self) -> int:
        return self.aux + self.n_aux


def _clause_columns(model: TeamModel, cf: ClauseForm, layout: BooleanLayout) -> np.ndarray:
    """Column of every clause variable (index 1.. of ``cf``; entry 0 unused)."""
    cols = np.zeros(cf.n_vars + 1, dtype=np.int64)
    gidx = {g: i for i, g in enumerate(model.region_names)}
    for v, atom in enumerate(cf.atoms, start=1):
        g = gidx[atom.region]  # type: ignore[attr-defined]
        cols[v] = (layout.x_traj if isinstance(atom, Visit) else layout.x_final) + g
    for a in range(cf.n_aux):
        cols[len(cf.atoms) + 1 + a] = layout.aux + a
    return cols


def build_boolean_milp(
    model: TeamModel,
    clauses: ClauseForm,
    k: int,
    *,
    lam: float = 1.0,
    mu: float = 1000.0,
    forbidden_places: np.ndarray | None = None,
    formulation: str = "crossings",
    aggregate: bool = False,
) -> tuple[MilpProblem, BooleanLayout]:
    """The seed's MILP for horizon ``k`` (rows in the order of the module docstring).

    ``formulation="seed"`` writes the upper trajectory row as printed,
    ``x_g <= V_g sum_{i=0..k} m_i``.  ``"entries"`` writes it as
    ``x_g <= V_g m_0 + V_g Post sum_i sigma_i`` (a robot that is in a region at some marking
    started there or entered one of its cells), and the default ``"crossings"`` as
    ``x_g <= V_g m_0 + X_g sum_i sigma_i`` with ``X_g[t] = 1`` when transition t moves from a
    cell outside region g to a cell inside it (a robot in g started there or crossed into it).
    All three have the same integer solutions and the same size; the later ones have much
    tighter LP relaxations: a fraction of a token lingering in a region, or shuttling between
    two of its cells, no longer counts as a whole visit.

    ``aggregate=True`` (with ``k=1``) builds a relaxation valid for *every* horizon: sigma is the
    total firing count of a whole plan, the enabling rows and the lower trajectory rows are
    dropped and visits are counted by entries.  Its optimum is a lower bound on the cost of any
    plan, whatever k: when a plan reaches it, no larger horizon can do better.
    """
    if aggregate and k != 1:
        raise ValueError("the aggregate relaxation has one step")
    if formulation not in FORMULATIONS:
        raise InputError(
            f"unknown formulation '{formulation}' (choose one of {', '.join(FORMULATIONS)})",
            field="formulation",
        )
    P, T, G, N = model.n_places, model.n_transitions, model.n_regions, model.n_robots
    L = BooleanLayout(k, P, T, G, clauses.n_aux)
    n = L.n_vars
    m0 = model.m0.astype(float)
    Ik = sp.identity(k, format="csr")
    Sk = sp.eye(k, k, -1, format="csr")  # sub-diagonal: step i refers to m_{i-1}
    IP = sp.identity(P, format="csr")
    C, pre, post, V = model.C, model.pre, model.post, model.V

    def hcat(blocks: list[tuple[int, sp.spmatrix]], rows: int) -> sp.csr_matrix:
        """Place column blocks (offset, matrix) into a rows x n matrix."""
        parts = []
        for off, M in blocks:
            M = sp.coo_matrix(M)
            parts.append((M.row, M.col + off, M.data))
        r = np.concatenate([p[0] for p in parts])
        c = np.concatenate([p[1] for p in parts])
        d = np.concatenate([p[2] for p in parts])
        return sp.csr_matrix((d, (r, c)), shape=(rows, n))

    inf = np.inf
    first_step = np.zeros(k * P)
    first_step[:P] = m0
    rows: list[tuple[sp.csr_matrix, np.ndarray, np.ndarray]] = []
    # (1) state equation: m_i - m_{i-1} - C sigma_i = [m0; 0; ...]
    A_eq = hcat([(L.m, sp.kron(Ik - Sk, IP)), (L.sigma, -sp.kron(Ik, C))], k * P)
    rows.append((A_eq, first_step, first_step))
    # (2) enabling: Pre sigma_i - m_{i-1} <= [m0; 0; ...]
    if not aggregate:
        A_en = hcat([(L.m, -sp.kron(Sk, IP)), (L.sigma, sp.kron(Ik, pre))], k * P)
        rows.append((A_en, np.full(k * P, -inf), first_step))

    # (3) clauses: sum_pos x - sum_neg x >= 1 - #neg
    cols = _clause_columns(model, clauses, L)
    cr, cc, cd, clo = [], [], [], []
    for j, clause in enumerate(clauses.clauses):
        neg = 0
        for lit in clause:
            cr.append(j)
            cc.append(cols[abs(lit)])
            cd.append(1.0 if lit > 0 else -1.0)
            neg += lit < 0
        clo.append(1.0 - neg)
    nc = len(clauses.clauses)
    A_cl = sp.csr_matrix((cd, (cr, cc)), shape=(nc, n))
    rows.append((A_cl, np.asarray(clo, dtype=float), np.full(nc, inf)))

    # (4) final propositions: N xF - V m_k >= 0 ; xF - V m_k <= 0
    IG = sp.identity(G, format="csr")
    last = (L.m + (k - 1) * P, -V)
    rows.append((hcat([(L.x_final, N * IG), last], G), np.zeros(G), np.full(G, inf)))
    rows.append((hcat([(L.x_final, IG), last], G), np.full(G, -inf), np.zeros(G)))
    # (5) trajectory: N(k+1) xT - V sum_{i>=1} m_i >= V m0 ; xT - V sum m_i <= V m0
    Vm0 = V @ m0
    Vsum = sp.kron(np.ones((1, k)), -V)
    if not aggregate:
        A_tr_lo = hcat([(L.x_traj, N * (k + 1) * IG), (L.m, Vsum)], G)
        rows.append((A_tr_lo, Vm0, np.full(G, inf)))
    if formulation == "seed" and not aggregate:
        A_tr_hi = hcat([(L.x_traj, IG), (L.m, Vsum)], G)
    else:  # xT - V Post sum_i sigma_i <= V m0: count entries into the region, not presence
        if formulation == "crossings":  # only moves into a region from outside it count
            crossing = V @ post - V @ pre
            crossing.data = np.maximum(crossing.data, 0)
            crossing.eliminate_zeros()
            entries = sp.kron(np.ones((1, k)), -crossing)
        else:
            entries = sp.kron(np.ones((1, k)), -(V @ post))
        A_tr_hi = hcat([(L.x_traj, IG), (L.sigma, entries)], G)
    rows.append((A_tr_hi, np.full(G, -inf), Vm0))
    # (6) congestion: Post sum_i sigma_i - b <= 0
    A_cg = hcat([(L.sigma, sp.kron(np.ones((1, k)), post)), (L.b, -np.ones((P, 1)))], P)
    rows.append((A_cg, np.full(P, -inf), np.zeros(P)))

    A = sp.vstack([r[0] for r in rows], format="csr")
    row_lower = np.concatenate([r[1] for r in rows])
    row_upper = np.concatenate([r[2] for r in rows])

    col_lower = np.zeros(n)
    col_upper = np.empty(n)
    col_upper[: L.sigma] = N
    col_upper[L.sigma : L.x_traj] = inf if aggregate else N
    col_upper[L.x_traj : L.b] = 1
    col_upper[L.b] = inf
    col_upper[L.aux :] = 1
    if forbidden_places is not None and len(forbidden_places):
        fp = np.asarray(forbidden_places, dtype=np.int64)
        for i in range(k):
            col_upper[L.m + i * P + fp] = 0
        into = np.flatnonzero(np.isin(model.dst, fp))
        for i in range(k):
            col_upper[L.sigma + i * T + into] = 0
    integrality = np.zeros(n, dtype=bool)
    integrality[L.sigma :] = True
    integrality[L.b] = False

    c = np.zeros(n)
    c[L.sigma : L.x_traj] = lam * np.tile(model.w, k)
    c[L.b] = mu
    blocks = {
        "m": (L.m, L.sigma),
        "sigma": (L.sigma, L.x_traj),
        "x_traj": (L.x_traj, L.x_final),
        "x_final": (L.x_final, L.b),
        "b": (L.b, L.b + 1),
        "aux": (L.aux, L.n_vars),
    }
    problem = MilpProblem(c, A, row_lower, row_upper, col_lower, col_upper, integrality, blocks)
    return problem, L


# --------------------------------------------------------------------------------------------
# Horizon bounds


def _unit_literals(cf: ClauseForm) -> tuple[list[Formula], list[Formula]]:
    """Atoms forced true and forced false by unit clauses."""
    pos, neg = [], []
    for c in cf.clauses:
        if len(c) == 1 and abs(c[0]) <= len(cf.atoms):
            (pos if c[0] > 0 else neg).append(cf.atoms[abs(c[0]) - 1])
    return pos, neg


def _place_graph(model: TeamModel, allowed: np.ndarray) -> sp.csr_matrix:
    keep = allowed[model.src] & allowed[model.dst]
    return sp.csr_matrix(
        (np.ones(int(keep.sum())), (model.src[keep], model.dst[keep])),
        shape=(model.n_places, model.n_places),
    )


def horizon_bounds(model: TeamModel, cf: ClauseForm) -> tuple[int, int, np.ndarray, list[str]]:
    """``(k_lower, k_star, forbidden_places, reasons)``.

    ``forbidden_places`` are cells of regions whose visit the formula forbids by a unit clause;
    ``reasons`` explain a mission that is infeasible for structural reasons (then non-empty).
    """
    pos, neg = _unit_literals(cf)
    gidx = {g: i for i, g in enumerate(model.region_names)}
    V = model.V.toarray().astype(bool)
    forbidden = np.zeros(model.n_places, dtype=bool)
    for a in neg:
        if isinstance(a, Visit):
            forbidden |= V[gidx[a.region]]
    reasons: list[str] = []
    for a in pos:
        if a in neg:
            reasons.append(f"the mission both requires and forbids visiting {a.region}")
    for r, p in enumerate(model.robot_places):
        if forbidden[p]:
            bad = [a.region for a in neg if isinstance(a, Visit) and V[gidx[a.region], p]]
            reasons.append(f"robot {r} starts in {bad[0]}, which the mission forbids visiting")
    allowed = ~forbidden
    graph = _place_graph(model, allowed)
    starts = np.unique(model.robot_places[allowed[model.robot_places]])
    k_lower = 1
    if len(starts):
        dist = shortest_path(graph, unweighted=True, directed=True, indices=starts)
        best = dist.min(axis=0)
        for a in pos:
            if a in neg:
                continue
            region = V[gidx[a.region]]  # type: ignore[attr-defined]
            cells = np.flatnonzero(region & allowed)
            d = best[cells].min() if len(cells) else np.inf
            if not np.isfinite(d):
                kind = "end in" if isinstance(a, Final) else "visit"
                if not region.any():
                    why = "it has no free cell (it lies inside obstacles)"
                elif not len(cells):
                    why = "the mission forbids visiting every cell of it"
                else:
                    why = "no robot can reach it without entering a forbidden region"
                    if not forbidden.any():
                        why = "no robot can reach it (it is in another part of the free space)"
                reasons.append(
                    f"the mission requires a robot to {kind} {a.region}, but {why}"  # type: ignore[attr-defined]
                )
            else:
                k_lower = max(k_lower, int(d))
        _, comp = connected_components(graph, directed=False)
        sizes = np.bincount(comp[allowed])
        c = int(max(sizes[np.unique(comp[starts])]))
    else:
        c = 1
    n_regions = len({a.region for a in cf.atoms})  # type: ignore[attr-defined]
    k_star = max(1, (n_regions + 1) * (c - 1))
    return k_lower, k_star, np.flatnonzero(forbidden), reasons


# --------------------------------------------------------------------------------------------
# Planning


def _extract(model: TeamModel, L: BooleanLayout, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    P, T, k = L.n_places, L.n_transitions, L.k
    sig = x[L.sigma : L.x_traj].reshape(k, T)
    s = np.rint(sig)
    if np.abs(sig - s).max(initial=0.0) > 1e-6:
        raise AssertionError("the solver returned fractional firing counts")
    s = np.maximum(s, 0).astype(np.int64)
    markings = np.empty((k + 1, P), dtype=np.int64)
    markings[0] = model.m0
    C = model.C
    for i in range(k):
        markings[i + 1] = markings[i] + (C @ s[i]).astype(np.int64)
    m_solver = np.rint(x[L.m : L.sigma].reshape(k, P))
    if not np.array_equal(m_solver.astype(np.int64), markings[1:]):
        raise AssertionError("the solver's markings disagree with its firing counts")
    return markings, s


def _completion(model: TeamModel, cf: ClauseForm, L: BooleanLayout):
    """Complete an LP point whose firing counts are integral: markings follow from them, and the
    indicator, congestion and auxiliary variables follow from the markings."""
    P, T, k = L.n_places, L.n_transitions, L.k
    V = model.V
    cols = _clause_columns(model, cf, L)

    def complete(x: np.ndarray) -> np.ndarray | None:
        sig = x[L.sigma : L.x_traj].reshape(k, T)
        s = np.rint(sig)
        if np.abs(sig - s).max(initial=0.0) > 1e-7:
            return None
        y = x.copy()
        y[L.sigma : L.x_traj] = s.ravel()
        m = model.m0.astype(float)
        total = V @ m
        for i in range(k):
            m = m + model.C @ s[i]
            y[L.m + i * P : L.m + (i + 1) * P] = m
            total = total + V @ m
        final = V @ m
        y[L.x_traj : L.x_final] = total > 0.5
        y[L.x_final : L.b] = final > 0.5
        y[L.b] = (model.post @ s.sum(axis=0)).max(initial=0.0)
        if cf.n_aux:
            names = model.region_names
            visited = {names[g] for g in np.flatnonzero(total > 0.5)}
            ended = {names[g] for g in np.flatnonzero(final > 0.5)}
            for a, f in enumerate(cf.aux_formulas):
                y[cols[len(cf.atoms) + 1 + a]] = evaluate(f, visited, ended)
        return y

    return complete


def _milp_for(
    model, cf, k, options: BooleanOptions, forbidden
) -> tuple[MilpProblem, BooleanLayout]:
    """The k-step MILP with the options' weights and formulation."""
    return build_boolean_milp(
        model,
        cf,
        k,
        lam=options.lam,
        mu=options.mu,
        forbidden_places=forbidden,
        formulation=options.formulation,
    )


def solve_at_horizon(model, cf, k, options, forbidden=None, deadline=None, budget=None):
    """Build and solve the MILP for one horizon ``k``: ``(problem, layout, result)``."""
    problem, layout = _milp_for(model, cf, k, options, forbidden)
    solver = options.solver
    limits = [
        x
        for x in (budget, None if deadline is None else deadline - time.perf_counter())
        if x is not None
    ]
    if limits:
        solver = replace(solver, time_limit_s=max(min(limits), 1e-3))
    return problem, layout, solve(problem, solver, _completion(model, cf, layout))


def _grow(k: int) -> int:
    return max(k + 1, math.ceil(1.5 * k))


def _firings_of_runs(model: TeamModel, runs: np.ndarray) -> np.ndarray:
    k = runs.shape[1] - 1
    firings = np.zeros((k, model.n_transitions), dtype=np.int64)
    for i in range(k):
        moved = runs[:, i] != runs[:, i + 1]
        for a, b in zip(runs[moved, i], runs[moved, i + 1], strict=True):
            firings[i, model.transition(int(a), int(b))] += 1
    return firings


def _walk_plan(model, spec, sigma, k_fixed):
    """Robot walks that make every firing of ``sigma`` some robot can make (firings on empty
    cycles are dropped: they only cost), as ``(runs, markings, firings, faked)``; ``faked`` are
    the regions whose visit the dropped firings were needed for (the mission fails without
    them).  ``None`` when the walks do not fit in ``k_fixed`` steps."""
    from petriplan.petri.flows import robot_walks, runs_from_walks
    from petriplan.petri.runs import markings_of_runs

    walks, empty = robot_walks(model, sigma)
    longest = max(len(w) - 1 for w in walks)
    if k_fixed is not None and longest > k_fixed:
        return None
    runs = runs_from_walks(walks, k_fixed)
    markings = markings_of_runs(runs, model.n_places)
    firings = _firings_of_runs(model, runs)
    V = model.V.toarray().astype(bool)
    names = model.region_names
    visited = {names[g] for g in np.flatnonzero(V @ markings.sum(axis=0) > 0)}
    ended = {names[g] for g in np.flatnonzero(V @ markings[-1] > 0)}
    faked: list[int] = []
    if not evaluate(spec, visited, ended):
        touched = np.zeros(model.n_places, dtype=bool)
        for comp in empty:
            touched[comp] = True
        faked = [
            g for g in range(model.n_regions) if names[g] not in visited and (V[g] & touched).any()
        ]
        if not faked:  # pragma: no cover - the relaxation's x agree with its real visits
            faked = [-1]
    return runs, markings, firings, faked, empty


def _with_reachability(
    model: TeamModel, problem: MilpProblem, layout, regions_wanted
) -> MilpProblem:
    """Add to the horizon-free relaxation, for every region g of ``regions_wanted`` (where no
    robot starts), a unit of flow ``f^g`` from the robots' start places to the
    cells of g along fired transitions only (``f^g_t <= sigma_t``), with at least ``x_g`` of it
    arriving.  A visit then needs fired transitions that connect a start to g, so cycles that
    no robot reaches cannot fake it; every plan satisfies these rows (the robot that visits g
    walks such a path)."""
    V = model.V.toarray().astype(bool)
    regions = [g for g in sorted(regions_wanted) if not (V[g] & (model.m0 > 0)).any()]
    if not regions:
        return problem
    P, T = model.n_places, model.n_transitions
    starts = np.flatnonzero(model.m0 > 0)
    n0 = problem.n_vars
    blocks_r, blocks_c, blocks_v = [], [], []
    row_lo, row_hi = [], []
    col_count = 0
    n_rows = problem.n_rows
    extra_rows = 0
    for g in regions:
        cells = np.flatnonzero(V[g])
        f0 = n0 + col_count  # f^g_t
        s0 = f0 + T  # supply at start places
        d0 = s0 + len(starts)  # demand at the cells of g
        col_count += T + len(starts) + len(cells)
        # conservation at every place: in - out + supply - demand = 0
        r = n_rows + extra_rows
        blocks_r += [r + model.dst, r + model.src]
        blocks_c += [f0 + np.arange(T), f0 + np.arange(T)]
        blocks_v += [np.ones(T), -np.ones(T)]
        blocks_r += [r + starts, r + cells]
        blocks_c += [s0 + np.arange(len(starts)), d0 + np.arange(len(cells))]
        blocks_v += [np.ones(len(starts)), -np.ones(len(cells))]
        row_lo.append(np.zeros(P))
        row_hi.append(np.zeros(P))
        extra_rows += P
        # capacity: f^g_t - sigma_t <= 0
        r = n_rows + extra_rows
        blocks_r += [r + np.arange(T), r + np.arange(T)]
        blocks_c += [f0 + np.arange(T), layout.sigma + np.arange(T)]
        blocks_v += [np.ones(T), -np.ones(T)]
        row_lo.append(np.full(T, -np.inf))
        row_hi.append(np.zeros(T))
        extra_rows += T
        # arrival: sum demand - x_g >= 0
        r = n_rows + extra_rows
        blocks_r += [np.full(len(cells), r), np.array([r])]
        blocks_c += [d0 + np.arange(len(cells)), np.array([layout.x_traj + g])]
        blocks_v += [np.ones(len(cells)), -np.ones(1)]
        row_lo.append(np.zeros(1))
        row_hi.append(np.full(1, np.inf))
        extra_rows += 1
    n = n0 + col_count
    extra = sp.csr_matrix(
        (np.concatenate(blocks_v), (np.concatenate(blocks_r) - n_rows, np.concatenate(blocks_c))),
        shape=(extra_rows, n),
    )
    A = sp.vstack([sp.hstack([problem.A, sp.csr_matrix((n_rows, col_count))]), extra], format="csr")
    return MilpProblem(
        np.concatenate([problem.c, np.zeros(col_count)]),
        A,
        np.concatenate([problem.row_lower, *row_lo]),
        np.concatenate([problem.row_upper, *row_hi]),
        np.concatenate([problem.col_lower, np.zeros(col_count)]),
        np.concatenate([problem.col_upper, np.ones(col_count)]),
        np.concatenate([problem.integrality, np.zeros(col_count, dtype=bool)]),
        {**problem.blocks, "reach": (n0, n)},
    )


def _solve_relaxation(model, cf, spec, problem, layout, opts, realise, k_fixed, forbidden):
    """Solve the horizon-free relaxation and, with ``realise``, try to turn its optimum into
    robot walks.  Firings on cycles that no robot reaches only cost and are dropped; when the
    mission then fails, those cycles faked the visit of some regions, and the relaxation is
    solved again with reachability flows for them (:func:`_with_reachability`), until the walks
    carry the mission or no new region is faked.  Returns ``(result, problem, plan or None)``."""
    t0 = time.perf_counter()
    budget = opts.time_limit_s
    base = problem
    res = solve(problem, opts)
    plan = None
    flows: set[int] = set()
    while realise and res.status == MilpStatus.OPTIMAL:
        sig = res.x[layout.sigma : layout.x_traj]
        s = np.rint(sig)
        if np.abs(sig - s).max(initial=0.0) > 1e-7:
            break
        attempt = _walk_plan(model, spec, s.astype(np.int64), k_fixed)
        if attempt is None:
            break
        runs, markings, firings, faked, _empty = attempt
        if not faked:
            plan = (runs, markings, firings)
            break
        new = {g for g in faked if g >= 0} - flows
        if not new:
            break
        flows |= new
        problem = _with_reachability(model, base, layout, flows)
        left = None if budget is None else budget - (time.perf_counter() - t0)
        if left is not None and left <= 0:
            break
        res = solve(problem, replace(opts, time_limit_s=left))
    res = replace(res, solve_seconds=time.perf_counter() - t0)
    return res, problem, plan


def _finish_flow(
    model,
    cf,
    spec_text,
    options,
    fast,
    *,
    agg,
    agg_res,
    base_stats,
    attempts,
    k_lower,
    k_star,
    t_start,
    schedule_fixed,
    forbidden,
):
    runs, markings, firings = fast
    k = runs.shape[1] - 1
    total_firings = firings.sum(axis=0)
    distance = float(model.w @ total_firings)
    congestion = int((model.post @ total_firings).max(initial=0))
    objective = options.lam * distance + options.mu * congestion
    sized, _ = _milp_for(model, cf, k, options, forbidden)
    search = {
        "k_lower": k_lower,
        "k_star": k_star,
        "lower_bound": agg_res.bound,
        "optimal_for_every_k": True,
        "total_seconds": time.perf_counter() - t_start,
        "attempts": [a.__dict__ for a in attempts],
        "relaxation": agg.statistics(),
    }
    stats = {
        **base_stats,
        **sized.statistics(),
        "k": k,
        "solve_seconds": agg_res.solve_seconds,
        "objective": objective,
        "congestion": congestion,
        "distance": distance,
        "moves": int(total_firings.sum()),
        "mip_gap": (
            None
            if agg_res.bound is None
            else max(0.0, objective - agg_res.bound) / max(1.0, abs(objective))
        ),
        "nodes": agg_res.nodes,
        "solved_by": "horizon-free relaxation + flow decomposition",
        "lp_seconds": agg_res.lp_seconds,
        "lambda": options.lam,
        "mu": options.mu,
        "formulation": options.formulation,
        "search": search,
    }
    how = "fixed" if schedule_fixed else "automatic: the longest walk"
    msg = (
        f"optimal plan for '{spec_text}' with k = {k} ({how}); it meets the horizon-free "
        "lower bound, so no horizon can do better (within the MIP gap)"
    )
    return Plan(
        PlanStatus.OPTIMAL,
        msg,
        METHOD,
        k=k,
        markings=markings,
        firings=firings,
        runs=runs,
        objective=objective,
        stats=stats,
        attempts=tuple(attempts),
    )


def plan_boolean(model: TeamModel, spec: Formula, options: BooleanOptions | None = None) -> Plan:
    """Plan the team for a Boolean ``spec``; the status tells whether a plan was found."""
    options = options or BooleanOptions()
    t_start = time.perf_counter()
    spec_text = format_formula(spec)
    unknown = {a.region for a in atoms(spec)} - set(model.region_names)
    if unknown:
        raise InputError(f"unknown region(s) in the mission: {', '.join(sorted(unknown))}")
    cf = to_clauses(spec)
    base_stats = {
        "places": model.n_places,
        "transitions": model.n_transitions,
        "regions": model.n_regions,
        "robots": model.n_robots,
        "clauses": len(cf.clauses),
        "auxiliary_variables": cf.n_aux,
        "cnf": cf.is_cnf,
    }

    if isinstance(simplify(spec), Const) and not simplify(spec).value or cf.trivially_false:
        return Plan(
            PlanStatus.INFEASIBLE,
            "the mission is a contradiction (always false)",
            METHOD,
            stats=base_stats,
        )
    k_lower, k_star, forbidden, reasons = horizon_bounds(model, cf)
    if reasons:
        return Plan(PlanStatus.INFEASIBLE, "; ".join(reasons), METHOD, stats=base_stats)

    deadline = None
    if options.solver.time_limit_s is not None:
        deadline = t_start + options.solver.time_limit_s
    if options.k is not None:
        schedule_fixed = True
        k = int(options.k)
        k_cap = k
    else:
        schedule_fixed = False
        k_cap = min(k_star, options.k_max) if options.k_max is not None else k_star
        k = min(k_lower, k_cap)

    attempts: list[Attempt] = []
    best: tuple[int, MilpProblem, BooleanLayout, MilpResult] | None = None
    lower_bound = None
    all_k_optimal = False
    agg, agg_layout = build_boolean_milp(
        model, cf, 1, lam=options.lam, mu=options.mu, forbidden_places=forbidden, aggregate=True
    )
    # the horizon-free relaxation: a bound, an infeasibility proof and, often, the plan itself;
    # it never gets more than a few seconds
    agg_opts = replace(
        options.solver,
        time_limit_s=min(AGGREGATE_BUDGET_S, options.solver.time_limit_s or AGGREGATE_BUDGET_S),
        # its plan is claimed optimal for every horizon: solve it to a tight gap
        mip_rel_gap=AGGREGATE_GAP
        if options.solver.mip_rel_gap is None
        else options.solver.mip_rel_gap,
    )
    agg_res, agg, fast = _solve_relaxation(
        model,
        cf,
        spec,
        agg,
        agg_layout,
        agg_opts,
        options.flow_first,
        int(options.k) if schedule_fixed else None,
        forbidden,
    )
    attempts.append(
        Attempt(0, f"relaxation-{agg_res.status.value}", agg_res.solve_seconds, agg_res.objective)
    )
    if agg_res.status == MilpStatus.INFEASIBLE:
        stats = {
            **base_stats,
            "search": {
                "k_lower": k_lower,
                "k_star": k_star,
                "attempts": [a.__dict__ for a in attempts],
            },
        }
        return Plan(
            PlanStatus.INFEASIBLE,
            "no plan satisfies the mission at any horizon: even the relaxation that "
            "ignores time steps is infeasible",
            METHOD,
            stats=stats,
            attempts=tuple(attempts),
        )
    if agg_res.bound is not None:
        lower_bound = agg_res.bound
    if fast is not None:
        return _finish_flow(
            model,
            cf,
            spec_text,
            options,
            fast,
            agg=agg,
            agg_res=agg_res,
            base_stats=base_stats,
            attempts=attempts,
            k_lower=k_lower,
            k_star=k_star,
            t_start=t_start,
            schedule_fixed=schedule_fixed,
            forbidden=forbidden,
        )
    refine_stopped = False
    size_capped = False
    per_step = model.n_places + model.n_transitions
    while True:
        if (
            not schedule_fixed
            and k * per_step > options.max_variables
            and attempts
            and best is None
        ):
            size_capped = True
            break
        budget = None
        if best is not None:  # refining: an optional improvement gets a bounded time budget
            budget = options.refine_budget_s
            if budget is None:
                budget = min(max(0.25, best[3].solve_seconds), 10.0)
        problem, layout, res = solve_at_horizon(model, cf, k, options, forbidden, deadline, budget)
        attempts.append(Attempt(k, res.status.value, res.solve_seconds, res.objective))
        if best is not None and res.status != MilpStatus.OPTIMAL:
            refine_stopped = True  # the refinement hit its budget: keep the proven plan
            break
        if res.status.has_solution:
            improved = best is None or res.objective < best[3].objective - 1e-9 * max(
                1.0, abs(best[3].objective)
            )
            if improved:
                best = (k, problem, layout, res)
            if (
                lower_bound is not None
                and res.status == MilpStatus.OPTIMAL
                and res.objective <= lower_bound + 1e-7 * max(1.0, abs(lower_bound))
            ):
                all_k_optimal = True  # no horizon can beat the horizon-free lower bound
                break
            if schedule_fixed or not options.refine or not improved or k >= k_cap:
                break
            if res.status != MilpStatus.OPTIMAL:
                break  # a limit was hit: stop searching
        elif res.status == MilpStatus.INFEASIBLE:
            if best is not None or schedule_fixed or k >= k_cap:
                break
        else:  # limit without a solution, unbounded or error
            break
        if deadline is not None and time.perf_counter() >= deadline:
            break
        k = min(_grow(k), k_cap)

    total = time.perf_counter() - t_start
    search = {
        "k_lower": k_lower,
        "k_star": k_star,
        "k_cap": k_cap,
        "lower_bound": lower_bound,
        "optimal_for_every_k": all_k_optimal,
        "refinement_stopped_by_budget": refine_stopped,
        "total_seconds": total,
        "attempts": [a.__dict__ for a in attempts],
    }
    if best is None and size_capped:
        stats = {**base_stats, "search": search}
        tried = [a.k for a in attempts if a.k > 0]
        what = f"no plan up to k = {tried[-1]}; a larger" if tried else "the first"
        msg = (
            f"{what} horizon would exceed the model size cap of {options.max_variables} "
            f"variables (the proven bound is k* = {k_star}); fix --k or raise the cap"
        )
        return Plan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))
    if best is None:
        last = attempts[-1]
        stats = {
            **base_stats,
            **problem.statistics(),
            "k": k,
            "solve_seconds": res.solve_seconds,
            "search": search,
        }
        if res.status == MilpStatus.INFEASIBLE:
            if schedule_fixed:
                msg = f"no plan satisfies the mission within k = {k} steps (try a larger --k)"
            elif k_cap >= k_star:
                msg = (
                    f"no plan satisfies the mission: infeasible at k = {k}, and "
                    f"k* = {k_star} steps provably suffice"
                )
            else:
                msg = f"no plan within the cap k_max = {k_cap} (the proven bound is {k_star})"
            return Plan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats, attempts=tuple(attempts))
        msg = (
            f"the solver stopped ({res.message}) at k = {last.k} before finding a plan; "
            "raise --time-limit or fix --k"
        )
        return Plan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=tuple(attempts))

    k, problem, layout, res = best
    markings, firings = _extract(model, layout, res.x)
    runs = token_runs(model, markings, firings)
    b = float(res.x[layout.b])
    stats = {
        **base_stats,
        **problem.statistics(),
        "k": k,
        "solve_seconds": res.solve_seconds,
        "objective": res.objective,
        "congestion": int(round(b)),
        "distance": float(model.w @ firings.sum(axis=0)),
        "moves": int(firings.sum()),
        "mip_gap": res.mip_gap,
        "nodes": res.nodes,
        "solved_by": "LP relaxation (integral)" if res.method == "lp" else "MILP",
        "lp_seconds": res.lp_seconds,
        "lambda": options.lam,
        "mu": options.mu,
        "formulation": options.formulation,
        "search": search,
    }
    status = PlanStatus.OPTIMAL if res.status == MilpStatus.OPTIMAL else PlanStatus.FEASIBLE
    how = "fixed" if schedule_fixed else "automatic"
    msg = f"{status.value} plan for '{spec_text}' with k = {k} ({how})"
    if all_k_optimal:
        msg += (
            "; no longer horizon can do better (it meets the horizon-free lower bound, "
            "within the MIP gap)"
        )
    if status == PlanStatus.FEASIBLE:
        msg += f"; a limit stopped the optimality proof (gap {res.mip_gap:.3g})"
    return Plan(
        status,
        msg,
        METHOD,
        k=k,
        markings=markings,
        firings=firings,
        runs=runs,
        objective=res.objective,
        stats=stats,
        attempts=tuple(attempts),
    )
