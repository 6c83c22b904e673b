"""The k-step MILP of Boolean-specification planning (the seed's formulation (2)).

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

:class:`BooleanLayout` holds the column offsets of these blocks and :func:`build_boolean_milp`
writes the rows (with ``aggregate=True`` also the horizon-free relaxation that
:mod:`petriplan.planners.boolean.relax` solves).  :func:`extract_plan` reads an optimum back as
markings and firing counts, and :func:`completion` completes an LP point whose firing counts
are integral into a full MILP solution.  The row blocks (:func:`place_columns`,
:func:`clause_rows`, :func:`stack_rows`, :func:`close_forbidden`) are shared with the stage MILP
of :mod:`petriplan.planners.boolean.hard`.  Choosing the horizon k is
:mod:`petriplan.planners.boolean.planner`'s job.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InternalError
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.options import BooleanOptions, Formulation, check_formulation
from petriplan.solve import MilpProblem
from petriplan.spec.boolean import Count, Final, Formula, Visit, evaluate_with
from petriplan.spec.clauses import ClauseForm

__all__ = [
    "BooleanLayout",
    "Rows",
    "atom_region",
    "build_boolean_milp",
    "clause_columns",
    "clause_rows",
    "close_forbidden",
    "completion",
    "count_atoms",
    "count_rows",
    "count_values",
    "extract_plan",
    "markings_hold",
    "mission_holds",
    "place_columns",
    "stack_rows",
    "symmetric_costs",
]

#: a block of rows: (matrix, lower bounds, upper bounds)
Rows = tuple[sp.csr_matrix, np.ndarray, np.ndarray]


@dataclass(frozen=True)
class BooleanLayout:
    """Column offsets of the MILP blocks."""

    k: int
    n_places: int
    n_transitions: int
    n_regions: int
    n_aux: int
    n_counts: int = 0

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
    def counts(self) -> int:
        return self.aux + self.n_aux

    @property
    def n_vars(self) -> int:
        return self.counts + self.n_counts

    def blocks(self) -> dict[str, tuple[int, int]]:
        """The named column ranges of a problem with this layout."""
        return {
            "m": (self.m, self.sigma),
            "sigma": (self.sigma, self.x_traj),
            "x_traj": (self.x_traj, self.x_final),
            "x_final": (self.x_final, self.b),
            "b": (self.b, self.b + 1),
            "aux": (self.aux, self.counts),
            "counts": (self.counts, self.n_vars),
        }


def atom_region(atom: Formula) -> str:
    """The region of a :class:`Visit` or :class:`Final` atom (of a :class:`Count`, its
    atom's)."""
    if isinstance(atom, Count):
        return atom.atom.region
    if isinstance(atom, Visit | Final):
        return atom.region
    raise InternalError(f"{atom!r} is not an atom")


def count_atoms(cf: ClauseForm) -> list[Count]:
    """The mission's counts (``>=`` counts of final places), in the clause form's order: count
    ``j`` has the indicator column ``BooleanLayout.counts + j``."""
    return [a for a in cf.atoms if isinstance(a, Count)]


def clause_columns(model: TeamModel, cf: ClauseForm, layout: BooleanLayout) -> np.ndarray:
    """Column of every clause variable (index 1.. of ``cf``; entry 0 unused)."""
    cols = np.zeros(cf.n_vars + 1, dtype=np.int64)
    gidx = {g: i for i, g in enumerate(model.region_names)}
    n_count = 0
    for v, atom in enumerate(cf.atoms, start=1):
        if isinstance(atom, Count):
            cols[v] = layout.counts + n_count
            n_count += 1
            continue
        g = gidx[atom_region(atom)]
        cols[v] = (layout.x_traj if isinstance(atom, Visit) else layout.x_final) + g
    for a in range(cf.n_aux):
        cols[len(cf.atoms) + 1 + a] = layout.aux + a
    return cols


def symmetric_costs(model: TeamModel) -> bool:
    """Every transition has a reverse transition of the same cost."""
    P = int(model.n_places)
    src = np.asarray(model.src, dtype=np.int64)
    dst = np.asarray(model.dst, dtype=np.int64)
    w = np.asarray(model.w, dtype=float)
    if len(w) == 0:
        return True
    key = src * P + dst
    order = np.argsort(key, kind="stable")
    sk = key[order]
    if np.any(sk[1:] == sk[:-1]):
        return False  # parallel transitions: keep it simple, no bound
    back = dst * P + src
    pos = np.minimum(np.searchsorted(sk, back), len(sk) - 1)
    found = sk[pos] == back
    if not found.all():
        return False
    return bool(np.all(np.abs(w[order[pos]] - w) <= 1e-12 * np.maximum(1.0, np.abs(w))))


# --------------------------------------------------------------------------------------------
# Row blocks (shared with the stage MILP of hard.py)


def place_columns(blocks: Sequence[tuple[int, Any]], rows: int, n: int) -> sp.csr_matrix:
    """Place column blocks ``(offset, matrix)`` into a ``rows`` x ``n`` matrix."""
    parts = []
    for off, M in blocks:
        M = sp.coo_matrix(M)
        parts.append((M.row, M.col + off, M.data))
    r = np.concatenate([p[0] for p in parts])
    c = np.concatenate([p[1] for p in parts])
    d = np.concatenate([p[2] for p in parts])
    return sp.csr_matrix((d, (r, c)), shape=(rows, n))


def clause_rows(model: TeamModel, clauses: ClauseForm, L: BooleanLayout) -> Rows:
    """One row a clause: ``sum_pos x - sum_neg x >= 1 - #neg``."""
    cols = clause_columns(model, clauses, L)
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
    A = sp.csr_matrix((cd, (cr, cc)), shape=(nc, L.n_vars))
    return A, np.asarray(clo, dtype=float), np.full(nc, np.inf)


def count_rows(model: TeamModel, cf: ClauseForm, L: BooleanLayout) -> Rows:
    """Two rows a count ``count(final(key)) >= n`` with indicator ``z``: the robots in ``key``
    at the last marking, ``c = V_key m_k``, satisfy ``c - n z >= 0`` (z = 1 needs n of them)
    and ``c - (N - n + 1) z <= n - 1`` (n of them force z = 1)."""
    counts = count_atoms(cf)
    gidx = {g: i for i, g in enumerate(model.region_names)}
    N, n_vars = model.n_robots, L.n_vars
    if not counts:
        return sp.csr_matrix((0, n_vars)), np.zeros(0), np.zeros(0)
    rows = []
    for j, c in enumerate(counts):
        if c.op != ">=" or not isinstance(c.atom, Final):
            raise InternalError(f"the planner reads only counts of ends with >=, not {c!r}")
        row = model.V[gidx[c.atom.region]]
        rows.append((row, j, float(c.n)))
    last = L.m + (L.k - 1) * L.n_places
    blocks_lo, blocks_hi = [], []
    lo, hi = [], []
    for row, j, n in rows:
        z = sp.csr_matrix(([1.0], ([0], [j])), shape=(1, len(counts)))
        blocks_lo.append(place_columns([(last, row), (L.counts, -n * z)], 1, n_vars))
        blocks_hi.append(place_columns([(last, row), (L.counts, -(N - n + 1) * z)], 1, n_vars))
        lo.append(0.0)
        hi.append(n - 1)
    m = len(rows)
    A = sp.vstack([*blocks_lo, *blocks_hi], format="csr")
    row_lower = np.concatenate([np.asarray(lo), np.full(m, -np.inf)])
    row_upper = np.concatenate([np.full(m, np.inf), np.asarray(hi)])
    return A, row_lower, row_upper


def _count_holds(model: TeamModel, c: Count, final: np.ndarray) -> bool:
    """Whether the ``>=`` count ``c`` of final places holds at the final marking ``final``."""
    row = model.V[model.region_names.index(c.atom.region)]
    return float((row @ final).sum()) >= c.n - 0.5


def count_values(model: TeamModel, cf: ClauseForm, final: np.ndarray) -> list[bool]:
    """The truth of every count (:func:`count_atoms`) at the final marking ``final``."""
    return [_count_holds(model, c, final) for c in count_atoms(cf)]


def mission_holds(
    model: TeamModel, spec: Formula, visited: set[str], ended: set[str], final: np.ndarray
) -> bool:
    """Whether ``spec`` holds for a plan that visits ``visited``, ends in ``ended`` and whose
    final marking is ``final`` (which decides the counts)."""

    def value(a: Formula) -> bool:
        if isinstance(a, Count):
            return _count_holds(model, a, final)
        return atom_region(a) in (visited if isinstance(a, Visit) else ended)

    return evaluate_with(spec, value)


def markings_hold(model: TeamModel, spec: Formula, markings: np.ndarray) -> tuple[bool, set[str]]:
    """Whether a plan whose markings are ``markings`` ((k+1, P), the start first) satisfies
    ``spec``, and the regions it visits."""
    names, V = model.region_names, model.V
    visited = {names[g] for g in np.flatnonzero(V @ markings.sum(axis=0) > 0)}
    ended = {names[g] for g in np.flatnonzero(V @ markings[-1] > 0)}
    return mission_holds(model, spec, visited, ended, markings[-1]), visited


def stack_rows(rows: Sequence[Rows]) -> Rows:
    """The blocks of rows one under the other."""
    A = sp.vstack([r[0] for r in rows], format="csr")
    return A, np.concatenate([r[1] for r in rows]), np.concatenate([r[2] for r in rows])


def close_forbidden(
    col_upper: np.ndarray, model: TeamModel, L: BooleanLayout, forbidden: np.ndarray | None
) -> None:
    """Fix at 0, in ``col_upper``, the markings of ``forbidden`` places and the firings into
    them at every step."""
    if forbidden is None or not len(forbidden):
        return
    P, T = L.n_places, L.n_transitions
    fp = np.asarray(forbidden, dtype=np.int64)
    into = np.flatnonzero(np.isin(model.dst, fp))
    for i in range(L.k):
        col_upper[L.m + i * P + fp] = 0
        col_upper[L.sigma + i * T + into] = 0


# --------------------------------------------------------------------------------------------
# The k-step MILP


@dataclass(frozen=True)
class _Builder:
    """What every row block of one k-step MILP needs."""

    model: TeamModel
    L: BooleanLayout
    aggregate: bool

    def cols(self, blocks: Sequence[tuple[int, Any]], rows: int) -> sp.csr_matrix:
        return place_columns(blocks, rows, self.L.n_vars)

    def step_rows(self) -> list[Rows]:
        """(1) the state equation and (2) the enabling rows (not in the relaxation)."""
        model, L, k = self.model, self.L, self.L.k
        P = L.n_places
        Ik = sp.identity(k, format="csr")
        Sk = sp.eye(k, k, -1, format="csr")  # sub-diagonal: step i refers to m_{i-1}
        IP = sp.identity(P, format="csr")
        first_step = np.zeros(k * P)
        first_step[:P] = model.m0.astype(float)
        # (1) state equation: m_i - m_{i-1} - C sigma_i = [m0; 0; ...]
        A_eq = self.cols([(L.m, sp.kron(Ik - Sk, IP)), (L.sigma, -sp.kron(Ik, model.C))], k * P)
        rows: list[Rows] = [(A_eq, first_step, first_step)]
        # (2) enabling: Pre sigma_i - m_{i-1} <= [m0; 0; ...]
        if not self.aggregate:
            A_en = self.cols([(L.m, -sp.kron(Sk, IP)), (L.sigma, sp.kron(Ik, model.pre))], k * P)
            rows.append((A_en, np.full(k * P, -np.inf), first_step))
        return rows

    def final_rows(self) -> list[Rows]:
        """(4) final propositions: ``N xF - V m_k >= 0``, ``xF - V m_k <= 0``."""
        L, G, N = self.L, self.L.n_regions, self.model.n_robots
        IG = sp.identity(G, format="csr")
        last = (L.m + (L.k - 1) * L.n_places, -self.model.V)
        return [
            (self.cols([(L.x_final, N * IG), last], G), np.zeros(G), np.full(G, np.inf)),
            (self.cols([(L.x_final, IG), last], G), np.full(G, -np.inf), np.zeros(G)),
        ]

    def trajectory_rows(self, formulation: Formulation) -> list[Rows]:
        """(5) trajectory propositions: the lower row (not in the relaxation) and the upper
        row as ``formulation`` writes it."""
        model, L, k = self.model, self.L, self.L.k
        G, N = L.n_regions, model.n_robots
        pre, post, V = model.pre, model.post, model.V
        IG = sp.identity(G, format="csr")
        Vm0 = V @ model.m0.astype(float)
        Vsum = sp.kron(np.ones((1, k)), -V)
        rows: list[Rows] = []
        # N(k+1) xT - V sum_{i>=1} m_i >= V m0
        if not self.aggregate:
            A_tr_lo = self.cols([(L.x_traj, N * (k + 1) * IG), (L.m, Vsum)], G)
            rows.append((A_tr_lo, Vm0, np.full(G, np.inf)))
        if formulation == "seed" and not self.aggregate:  # xT - V sum m_i <= V m0
            A_tr_hi = self.cols([(L.x_traj, IG), (L.m, Vsum)], G)
        else:  # xT - V Post sum_i sigma_i <= V m0: count entries into the region, not presence
            if formulation == "crossings":  # only moves into a region from outside it count
                crossing = V @ post - V @ pre
                crossing.data = np.maximum(crossing.data, 0)
                crossing.eliminate_zeros()
                entries = sp.kron(np.ones((1, k)), -crossing)
            else:
                entries = sp.kron(np.ones((1, k)), -(V @ post))
            A_tr_hi = self.cols([(L.x_traj, IG), (L.sigma, entries)], G)
        rows.append((A_tr_hi, np.full(G, -np.inf), Vm0))
        return rows

    def congestion_rows(self) -> Rows:
        """(6) congestion: ``Post sum_i sigma_i - b <= 0``, one row per cell (a coloured net
        counts the entries of every class into the cell)."""
        L, post = self.L, self.model.cell_post
        n = post.shape[0]
        A_cg = self.cols([(L.sigma, sp.kron(np.ones((1, L.k)), post)), (L.b, -np.ones((n, 1)))], n)
        return A_cg, np.full(n, -np.inf), np.zeros(n)

    def col_upper(self, walk_bound: bool, forbidden: np.ndarray | None) -> np.ndarray:
        """The columns' upper bounds."""
        L, N = self.L, self.model.n_robots
        col_upper = np.empty(L.n_vars)
        col_upper[: L.sigma] = N
        # sigma <= N: in a step at most N tokens fire.  Horizon-free (aggregate), sigma counts
        # the firings of the whole plan, and N is still a valid bound: a robot that fires
        # u -> v twice walks P1 (u -> v) P2 (u -> v) P3 with P2 from v back to u;
        # P1 reverse(P2) P3 visits the same cells, ends in the same cell, enters no cell more
        # often and is 2 w(u, v) shorter (costs are symmetric), so in every optimal plan each
        # robot fires each transition at most once.  The bound keeps the relaxation a lower
        # bound, and finite bounds spare HiGHS's root reduced-cost fixing a walk over
        # unbounded integer domains (0.2 s on tiny models).
        bounded = not self.aggregate or (walk_bound and symmetric_costs(self.model))
        col_upper[L.sigma : L.x_traj] = N if bounded else np.inf
        col_upper[L.x_traj : L.b] = 1
        col_upper[L.b] = np.inf
        col_upper[L.aux :] = 1  # the auxiliaries and the counts' indicators
        close_forbidden(col_upper, self.model, L, forbidden)
        return col_upper


def build_boolean_milp(
    model: TeamModel,
    clauses: ClauseForm,
    k: int,
    *,
    lam: float = BooleanOptions.lam,
    mu: float = BooleanOptions.mu,
    forbidden_places: np.ndarray | None = None,
    formulation: str = BooleanOptions.formulation,
    aggregate: bool = False,
    walk_bound: bool = True,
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
    plan, whatever k: when a plan reaches it, no larger horizon can do better.  With
    ``walk_bound`` (and symmetric costs, every transition with a reverse of the same cost) its
    firing counts are bounded by N, which holds for every optimal plan of the seed's objective
    (see below) but not for plans under other rules (hard collisions: pass ``False``).

    Parameters
    ----------
    model : TeamModel
        The team net.
    clauses : ClauseForm
        The mission in clause form.
    k : int
        The horizon (1 with ``aggregate``).
    lam, mu : float
        Weights of distance and congestion (defaults: :class:`BooleanOptions`'s).
    forbidden_places : int array, optional
        Places no robot may enter (their markings and the firings into them are fixed at 0).
    formulation : {"crossings", "entries", "seed"}
        The upper trajectory rows.
    aggregate, walk_bound : bool
        The horizon-free relaxation, and its bound on firing counts.

    Returns
    -------
    (MilpProblem, BooleanLayout)
        The problem and its column offsets.

    Raises
    ------
    InputError
        When ``formulation`` is unknown.
    InternalError
        When ``aggregate`` comes with ``k != 1``.
    """
    if aggregate and k != 1:
        raise InternalError("the aggregate relaxation has one step")
    form = check_formulation(formulation)
    L = BooleanLayout(
        k,
        model.n_places,
        model.n_transitions,
        model.n_regions,
        clauses.n_aux,
        len(count_atoms(clauses)),
    )
    n = L.n_vars
    build = _Builder(model, L, aggregate)
    rows = [
        *build.step_rows(),
        clause_rows(model, clauses, L),  # (3)
        *build.final_rows(),
        *build.trajectory_rows(form),
        build.congestion_rows(),
        count_rows(model, clauses, L),
    ]
    A, row_lower, row_upper = stack_rows(rows)
    col_upper = build.col_upper(walk_bound, forbidden_places)
    integrality = np.zeros(n, dtype=bool)
    integrality[L.sigma :] = True
    integrality[L.b] = False
    c = np.zeros(n)
    c[L.sigma : L.x_traj] = lam * np.tile(model.w, k)
    c[L.b] = mu
    problem = MilpProblem(
        c, A, row_lower, row_upper, np.zeros(n), col_upper, integrality, L.blocks()
    )
    return problem, L


# --------------------------------------------------------------------------------------------
# Reading solutions back


def extract_plan(
    model: TeamModel, L: BooleanLayout, x: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``(markings, firings)`` of a MILP solution ``x``: (k+1, P) and (k, T) integer arrays.
    Raises :class:`InternalError` when the firing counts are fractional or the markings do not
    follow from them."""
    P, T, k = L.n_places, L.n_transitions, L.k
    sig = x[L.sigma : L.x_traj].reshape(k, T)
    s = np.rint(sig)
    if np.abs(sig - s).max(initial=0.0) > 1e-6:
        raise InternalError("the solver returned fractional firing counts")
    s = np.maximum(s, 0).astype(np.int64)
    markings = np.empty((k + 1, P), dtype=np.int64)
    markings[0] = model.m0
    C = model.C
    for i in range(k):
        markings[i + 1] = markings[i] + (C @ s[i]).astype(np.int64)
    m_solver = np.rint(x[L.m : L.sigma].reshape(k, P))
    if not np.array_equal(m_solver.astype(np.int64), markings[1:]):
        raise InternalError("the solver's markings disagree with its firing counts")
    return markings, s


def completion(
    model: TeamModel, cf: ClauseForm, L: BooleanLayout, *, hard: bool = False
) -> Callable[[np.ndarray], np.ndarray | None]:
    """Complete an LP point whose firing counts are integral: markings follow from them, and the
    indicator, congestion and auxiliary variables follow from the markings;
    :func:`~petriplan.solve.milp.solve` keeps it only if it is feasible.  ``hard``: the stage
    model of :mod:`~petriplan.planners.boolean.hard` (no congestion variable; a
    point where a robot enters a region it never stops in has no consistent indicator and is
    refused)."""
    P, T, k = L.n_places, L.n_transitions, L.k
    V = model.V
    cols = clause_columns(model, cf, L)

    def complete(x: np.ndarray) -> np.ndarray | None:
        sig = x[L.sigma : L.x_traj].reshape(k, T)
        s = np.rint(sig)
        if np.abs(sig - s).max(initial=0.0) > 1e-7:
            return None
        y = x.copy()
        y[L.sigma : L.x_traj] = s.ravel()
        m = model.m0.astype(float)
        total = V @ m
        entries = V @ m
        for i in range(k):
            m = m + model.C @ s[i]
            y[L.m + i * P : L.m + (i + 1) * P] = m
            total = total + V @ m
            if hard:
                entries = entries + V @ (model.post @ s[i])
        if hard and ((entries > 0.5) & (total < 0.5)).any():
            return None  # an entry without a stop: no consistent x^T
        final = V @ m
        y[L.x_traj : L.x_final] = total > 0.5
        y[L.x_final : L.b] = final > 0.5
        y[L.b] = 0.0 if hard else (model.cell_post @ s.sum(axis=0)).max(initial=0.0)
        y[L.counts : L.n_vars] = count_values(model, cf, m)
        if cf.n_aux:
            names = model.region_names
            visited = {names[g] for g in np.flatnonzero(total > 0.5)}
            ended = {names[g] for g in np.flatnonzero(final > 0.5)}
            for a, f in enumerate(cf.aux_formulas):
                y[cols[len(cf.atoms) + 1 + a]] = mission_holds(model, f, visited, ended, m)
        return y

    return complete
