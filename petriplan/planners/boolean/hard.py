"""Hard collision avoidance for Boolean missions: at most one robot a cell, no swaps.

**Stages.**  A plan is a sequence of *stages* (RMTool's hard mode, arXiv 2506.04881's Stage II).
In stage ``i`` the firing vector ``sigma_i`` moves robots along paths, with::

    m_i = m_{i-1} + C sigma_i,      m_{i-1} + Post sigma_i <= 1

so a cell is entered at most once in a stage, and only if it was empty when the stage began.
Every cell is then touched by at most one robot in a stage: the stage's moves are vertex-disjoint
simple paths (plus, possibly, cycles through empty cells that no robot can make; they only cost,
and are dropped).  Within a stage the robots may move at any speed without meeting; they
synchronise between stages, so a plan of ``s`` stages needs ``s`` synchronisations.
:func:`expand_stages` turns stages into unit steps (every robot makes one move a step along its
path, then waits for the stage to end); :func:`retime` then lets every move happen as soon as the
robots before it in each cell have left (the action-dependency graph of Hoenig et al., 2016),
which keeps the plan conflict-free and shortens the makespan.

**Boolean missions** (:func:`plan_boolean_hard`).  On top of the stage rows, with binary
``x^T``/``x^F`` per region and the mission's clause rows (as in the seed)::

    x^F_g <= V_g m_s,  min(|g|, N) x^F_g >= V_g m_s                            final
    x^T_g <= sum_{i=0..s} V_g m_i,  (V_g m_0 + s|g|) x^T_g >= V_g m_0 + V_g Post sum_i sigma_i
                                                                              trajectory

A visit counts only when a robot stops in the region at a stage end (sound: it is a real robot
position), while *any* entry makes ``x^T_g = 1`` (exact: a forbidden region is never crossed).
The objective is the travelled distance, with a tie-break of ``1e-3`` per stage index that moves
robots as early as possible.  The number of stages is automatic: a horizon-free relaxation
(every hard plan satisfies it; final markings of at most one robot a cell) proves infeasibility
for every number of stages when it is infeasible; otherwise ``s = 1, 2, 3, 4, 6, 9, ...`` until the
MILP is feasible, then the stages between the last infeasible and the first feasible ``s`` are
tried so that the plan has the fewest synchronisations that this search proves necessary.
"""

from __future__ import annotations

import math
import resource
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InputError, InternalError
from petriplan.petri.colours import place_runs
from petriplan.petri.conflicts import check_runs
from petriplan.petri.runs import check_firings, firings_of_runs, markings_of_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.milp import (
    BooleanLayout,
    Rows,
    build_boolean_milp,
    clause_rows,
    close_forbidden,
    completion,
    count_atoms,
    count_rows,
    mission_holds,
    place_columns,
    stack_rows,
)
from petriplan.planners.boolean.options import AGGREGATE_BUDGET_S, MAX_VARIABLES, BooleanOptions
from petriplan.planners.boolean.prepare import (
    InfeasibleMission,
    PreparedMission,
    SearchEnd,
    prepare_mission,
)
from petriplan.planners.boolean.stats import HardSearch, HardStats
from petriplan.planners.result import (
    Attempt,
    AttemptKind,
    AttemptStatus,
    Plan,
    PlanMetrics,
    PlanStatus,
)
from petriplan.solve import MilpProblem, MilpResult, MilpStatus, SolveOptions, solve
from petriplan.spec.boolean import Formula
from petriplan.spec.clauses import ClauseForm

__all__ = [
    "HardOptions",
    "StageAttempt",
    "StageRuns",
    "StageSearch",
    "plan_boolean_hard",
    "build_hard_milp",
    "expand_stages",
    "retime",
    "peak_memory_mb",
]

METHOD = "boolean-hard-stages"
#: tie-break per stage index (a move in stage i costs w (1 + EARLY (i - 1)))
EARLY = 1e-3


def peak_memory_mb() -> float:
    """Peak resident memory of this process (MiB): Linux's ``VmHWM`` (which a benchmark may
    reset between instances through ``/proc/self/clear_refs``), else ``getrusage``."""
    try:
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:  # pragma: no cover - not Linux
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # pragma: no cover


@dataclass(frozen=True)
class HardOptions:
    """Options of :func:`plan_boolean_hard`.

    Parameters
    ----------
    stages : int, optional
        Fixed number of stages; ``None`` chooses it automatically (see the module docstring).
    max_stages : int, optional
        Cap for the automatic choice (default: N + 1, the bound up to which arXiv 2506.04881
        states its stage search complete; it is not used as a proof here).
    solver : SolveOptions
        How every MILP is solved; its time limit bounds the whole search.
    compress : bool
        Retime the stage plan so that moves happen as early as the cell orders allow.
    following : bool
        Let the retimed plan move a robot into a cell in the step its occupant leaves it.
    max_variables : int
        Never build a stage MILP larger than this (memory guard).
    relaxation_budget_s : float
        Time for the horizon-free relaxation, seconds.

    Raises
    ------
    InputError
        When ``stages`` or ``max_stages`` is not a whole number >= 1.
    """

    stages: int | None = None
    max_stages: int | None = None
    solver: SolveOptions = field(default_factory=SolveOptions)
    compress: bool = True
    following: bool = True
    max_variables: int = MAX_VARIABLES
    relaxation_budget_s: float = AGGREGATE_BUDGET_S

    def __post_init__(self) -> None:
        for name in ("stages", "max_stages"):
            v = getattr(self, name)
            if v is not None and (int(v) != v or v < 1):
                raise InputError(f"`{name}` must be a whole number >= 1, not {v}", field=name)


# --------------------------------------------------------------------------------------------
# From stages to synchronised unit steps


@dataclass(frozen=True, eq=False)
class StageRuns:
    """The unit-step runs of a stage plan (:func:`expand_stages`)."""

    #: (N, k+1) the cell of every robot at every unit step
    runs: np.ndarray
    #: the unit step at which every stage ends (``stage_ends[-1] == k``)
    stage_ends: tuple[int, ...]
    #: moves (firings made by robots) in every stage
    stage_moves: tuple[int, ...]
    #: firings on cycles through empty cells, which no robot can make (dropped)
    dropped_firings: int


def expand_stages(
    src: np.ndarray,
    dst: np.ndarray,
    n_places: int,
    robot_places: np.ndarray,
    stage_fired: Sequence[np.ndarray],
) -> StageRuns:
    """Unit-step runs of a stage plan: ``stage_fired[i]`` are the transitions fired (once each)
    in stage ``i``.  Every robot follows the fired transitions out of its cell, one a step, until
    it reaches a cell with none; the stage lasts as long as its longest path.  Raises
    :class:`InternalError` when a cell has two fired exits in a stage (the stage rows forbid it).
    """
    src = np.asarray(src, dtype=np.int64)
    dst = np.asarray(dst, dtype=np.int64)
    cur = np.asarray(robot_places, dtype=np.int64).copy()
    columns = [cur.copy()]
    ends: list[int] = []
    moves: list[int] = []
    dropped = 0
    succ = np.full(n_places, -1, dtype=np.int64)
    for i, fired in enumerate(stage_fired):
        fired = np.asarray(fired, dtype=np.int64)
        if len(fired):
            exits = src[fired]
            if len(np.unique(exits)) != len(exits):
                raise InternalError(f"stage {i + 1} fires two transitions out of one cell")
            succ[exits] = dst[fired]
        made = 0
        for _ in range(n_places + 1):
            nxt = succ[cur]
            moving = nxt >= 0
            if not moving.any():
                break
            succ[cur[moving]] = -1  # every exit is taken once
            cur = np.where(moving, nxt, cur)
            made += int(moving.sum())
            columns.append(cur.copy())
        else:  # pragma: no cover - a path longer than the number of cells
            raise InternalError(f"stage {i + 1} does not end")
        if len(fired):
            dropped += len(fired) - made
            succ[src[fired]] = -1
        ends.append(len(columns) - 1)
        moves.append(made)
    runs = np.stack(columns, axis=1)
    return StageRuns(runs, tuple(ends), tuple(moves), dropped)


def retime(runs: np.ndarray, *, following: bool = True) -> np.ndarray:
    """Move every step as early as the order of robots in each cell allows.

    Keeps each robot's sequence of cells and, in every cell, the order in which robots occupy
    it; a robot enters a cell no earlier than the step its previous occupant leaves it (one
    step later without ``following``).  A conflict-free plan stays conflict-free (a swap or a
    shared cell would need two robots to pass each other in some cell's order) and no step gets
    later, so the makespan can only shrink.  Raises :class:`InternalError` on a plan whose cell
    orders are cyclic (a rotation without ``following``).
    """
    runs = np.asarray(runs, dtype=np.int64)
    n, k1 = runs.shape
    if k1 == 1:
        return runs.copy()
    gap = 0 if following else 1
    last = np.zeros(n, dtype=np.int64)
    n_cells = int(runs.max()) + 1
    left_at = np.full(n_cells, -(1 << 40), dtype=np.int64)  # retimed step of the last exit
    ev_r, ev_t, ev_c = [], [], []
    for t in range(1, k1):
        movers = np.flatnonzero(runs[:, t] != runs[:, t - 1])
        if not len(movers):
            continue
        u, v = runs[movers, t - 1], runs[movers, t]
        new = np.maximum(last[movers] + 1, left_at[v] + gap)
        # a robot entering a cell that another robot leaves in this very step waits for it
        leaving = np.full(n_cells, -1, dtype=np.int64)
        leaving[u] = np.arange(len(movers))
        dep = leaving[v]
        chained = dep >= 0
        for _ in range(len(movers) + 1):
            if not chained.any():
                break
            want = np.where(chained, np.maximum(new, new[np.maximum(dep, 0)] + gap), new)
            if np.array_equal(want, new):
                break
            new = want
        else:
            raise InternalError("the plan's cell orders are cyclic (a rotation): cannot retime")
        last[movers] = new
        left_at[u] = new
        ev_r.append(movers)
        ev_t.append(new)
        ev_c.append(v)
    if not ev_r:
        return runs[:, :1].copy()
    er, et, ec = np.concatenate(ev_r), np.concatenate(ev_t), np.concatenate(ev_c)
    k = int(et.max())
    order = np.lexsort((et, er))
    er, et, ec = er[order], et[order], ec[order]
    prev = runs[er, 0].copy()
    same = np.r_[False, er[1:] == er[:-1]]
    prev[same] = ec[np.flatnonzero(same) - 1]
    delta = np.zeros((n, k + 2), dtype=np.int64)
    np.add.at(delta, (er, et), ec - prev)
    return runs[:, :1] + np.cumsum(delta[:, : k + 1], axis=1)


# --------------------------------------------------------------------------------------------
# The stage MILP of a Boolean mission


def _stage_rows(model: TeamModel, L: BooleanLayout) -> list[Rows]:
    """The state equation ``m_i - m_{i-1} - C sigma_i = [m0; 0...]`` and the unit capacity
    ``m_{i-1} + Post sigma_i <= 1`` of every stage."""
    s, P, n = L.k, L.n_places, L.n_vars
    m0 = model.m0.astype(float)
    Is = sp.identity(s, format="csr")
    Ss = sp.eye(s, s, -1, format="csr")
    IP = sp.identity(P, format="csr")
    first = np.zeros(s * P)
    first[:P] = m0
    state = place_columns([(L.m, sp.kron(Is - Ss, IP)), (L.sigma, -sp.kron(Is, model.C))], s * P, n)
    # one robot a cell, whatever its class: the cells' sums of the places' markings
    cells, cell_map = model.cells, model.cell_map
    cap = np.ones(s * cells)
    cap[:cells] -= cell_map @ m0
    capacity = place_columns(
        [(L.m, sp.kron(Ss, cell_map)), (L.sigma, sp.kron(Is, model.cell_post))], s * cells, n
    )
    return [(state, first, first), (capacity, np.full(s * cells, -np.inf), cap)]


def _region_rows(model: TeamModel, L: BooleanLayout) -> list[Rows]:
    """The final and trajectory rows of the module docstring."""
    s, P, G, N, n = L.k, L.n_places, L.n_regions, model.n_robots, L.n_vars
    V, inf = model.V, np.inf
    IG = sp.identity(G, format="csr")
    size = np.asarray(V.sum(axis=1)).ravel()
    # final: xF - V m_s <= 0 ; min(|g|, N) xF - V m_s >= 0
    last = (L.m + (s - 1) * P, -V)
    final_hi = place_columns([(L.x_final, IG), last], G, n)
    final_lo = place_columns([(L.x_final, sp.diags(np.minimum(size, N))), last], G, n)
    # trajectory: xT - V sum_i m_i <= V m0 ; (V m0 + s|g|) xT - V Post sum_i sigma_i >= V m0
    Vm0 = V @ model.m0.astype(float)
    traj_hi = place_columns([(L.x_traj, IG), (L.m, sp.kron(np.ones((1, s)), -V))], G, n)
    big = sp.diags(Vm0 + s * size)
    entries = sp.kron(np.ones((1, s)), -(V @ model.post))
    traj_lo = place_columns([(L.x_traj, big), (L.sigma, entries)], G, n)
    return [
        (final_hi, np.full(G, -inf), np.zeros(G)),
        (final_lo, np.zeros(G), np.full(G, inf)),
        (traj_hi, np.full(G, -inf), Vm0),
        (traj_lo, Vm0, np.full(G, inf)),
    ]


def build_hard_milp(
    model: TeamModel,
    clauses: ClauseForm,
    s: int,
    *,
    lam: float = BooleanOptions.lam,
    forbidden_places: np.ndarray | None = None,
) -> tuple[MilpProblem, BooleanLayout]:
    """The ``s``-stage MILP of the module docstring.

    Columns follow :class:`~petriplan.planners.boolean.milp.BooleanLayout` with ``k = s``:
    ``m_1..m_s``, ``sigma_1..sigma_s``, ``x^T``, ``x^F``, an unused column (the soft planner's
    ``b``, fixed at 0) and the Tseitin auxiliaries.

    Parameters
    ----------
    model : TeamModel
        The team net (one robot a cell at the start).
    clauses : ClauseForm
        The mission in clause form.
    s : int
        The number of stages.
    lam : float
        The weight of the distance (default: :class:`BooleanOptions`'s).
    forbidden_places : int array, optional
        Places no robot may enter.

    Returns
    -------
    (MilpProblem, BooleanLayout)
        The problem and its column offsets.
    """
    n_counts = len(count_atoms(clauses))
    L = BooleanLayout(
        s, model.n_places, model.n_transitions, model.n_regions, clauses.n_aux, n_counts
    )
    n = L.n_vars
    rows = [
        *_stage_rows(model, L),
        clause_rows(model, clauses, L),
        *_region_rows(model, L),
        count_rows(model, clauses, L),
    ]
    A, row_lower, row_upper = stack_rows(rows)
    col_upper = np.ones(n)
    col_upper[L.b] = 0
    close_forbidden(col_upper, model, L, forbidden_places)
    integrality = np.ones(n, dtype=bool)
    integrality[L.m : L.sigma] = False  # integral once sigma is
    integrality[L.b] = False
    c = np.zeros(n)
    c[L.sigma : L.x_traj] = lam * np.concatenate([model.w * (1.0 + EARLY * i) for i in range(s)])
    blocks = {name: cols for name, cols in L.blocks().items() if name != "b"}
    problem = MilpProblem(c, A, row_lower, row_upper, np.zeros(n), col_upper, integrality, blocks)
    return problem, L


def _schedule(first: int, cap: int) -> list[int]:
    out = []
    s = first
    while s < cap:
        out.append(s)
        s = s + 1 if s < 4 else max(s + 1, math.ceil(1.5 * s))
    out.append(cap)
    return sorted(set(out))


# --------------------------------------------------------------------------------------------
# Planning: relaxation, stage search, plan


@dataclass(frozen=True, eq=False)
class StageAttempt:
    """One stage MILP, solved."""

    stages: int
    problem: MilpProblem
    layout: BooleanLayout
    result: MilpResult


@dataclass(frozen=True, eq=False)
class StageSearch:
    """The outcome of the stage search."""

    end: SearchEnd
    #: the plan with the fewest stages found
    best: StageAttempt | None
    #: the last solve of the growing phase
    last: StageAttempt | None
    #: every number of stages up to this one is proven infeasible
    infeasible_below: int


@dataclass(frozen=True, eq=False)
class _HardRun:
    """What every phase of one call of :func:`plan_boolean_hard` reads (and the attempts)."""

    model: TeamModel
    mission: PreparedMission
    options: HardOptions
    attempts: list[Attempt]

    def solve_stages(self, s: int) -> StageAttempt:
        cf = self.mission.clauses
        problem, layout = build_hard_milp(
            self.model, cf, s, forbidden_places=self.mission.bounds.forbidden
        )
        solver = replace(self.options.solver, label=f"{s} stage(s)")
        left = self.mission.left()
        if left is not None:
            solver = replace(solver, time_limit_s=max(left, 1e-3))
        res = solve(problem, solver, completion(self.model, cf, layout, hard=True))
        self.attempts.append(
            Attempt(s, AttemptStatus.of(res.status), res.solve_seconds, res.objective)
        )
        return StageAttempt(s, problem, layout, res)


def _hard_relaxation(run: _HardRun) -> MilpResult:
    """The horizon-free relaxation with a unit-capacity final marking: infeasible => no hard
    plan at any number of stages; its optimum bounds the distance of every hard plan."""
    options = run.options
    problem, _ = build_boolean_milp(
        run.model,
        run.mission.clauses,
        1,
        lam=1.0,
        mu=0.0,
        forbidden_places=run.mission.bounds.forbidden,
        aggregate=True,
        walk_bound=False,  # a hard plan may fire a transition twice (to make way)
    )
    upper = problem.col_upper.copy()
    lo, hi = problem.blocks["m"]
    upper[lo:hi] = np.minimum(upper[lo:hi], 1.0)
    problem = replace(problem, col_upper=upper)
    budget = options.relaxation_budget_s
    if options.solver.time_limit_s is not None:
        budget = min(budget, options.solver.time_limit_s)
    res = solve(problem, replace(options.solver, time_limit_s=budget))
    run.attempts.append(
        Attempt(
            0,
            AttemptStatus.of(res.status),
            res.solve_seconds,
            res.objective,
            AttemptKind.RELAXATION,
        )
    )
    return res


def _stage_cap(model: TeamModel, options: HardOptions) -> tuple[int, list[int]]:
    """``(cap, schedule)``: the most stages the search tries and the numbers it grows by."""
    if options.stages is not None:
        return int(options.stages), [int(options.stages)]
    per_stage = model.n_places + model.n_transitions
    cap = options.max_stages or model.n_robots + 1
    cap = max(1, min(cap, options.max_variables // per_stage))
    return cap, _schedule(1, cap)


def _search_stages(run: _HardRun, schedule: list[int]) -> StageSearch:
    """Grow the stages along ``schedule`` until feasible, then (automatic stages) bisect down
    to the fewest stages this search proves necessary."""
    best: StageAttempt | None = None
    last: StageAttempt | None = None
    lo = 0  # every s <= lo is proven infeasible
    for s in schedule:  # grow until feasible
        if run.mission.out_of_time():
            break
        last = run.solve_stages(s)
        if last.result.status.has_solution:
            best = last
            break
        if last.result.status != MilpStatus.INFEASIBLE:
            break  # a limit or an error: stop searching
        lo = s
    # the fewest stages, unless the caller fixed them
    while (
        run.options.stages is None
        and best is not None
        and best.stages - lo > 1
        and not run.mission.out_of_time()
    ):
        mid = (lo + best.stages) // 2
        tried = run.solve_stages(mid)
        if tried.result.status.has_solution:
            best = tried
        elif tried.result.status == MilpStatus.INFEASIBLE:
            lo = mid
        else:
            break
    if best is not None:
        end = SearchEnd.FOUND
    elif last is None:
        end = SearchEnd.NO_TIME
    elif last.result.status == MilpStatus.INFEASIBLE:
        end = SearchEnd.INFEASIBLE
    else:
        end = SearchEnd.STOPPED
    return StageSearch(end, best, last, lo)


def _no_hard_plan(run: _HardRun, search: StageSearch, cap: int, stats: HardStats) -> Plan:
    attempts = tuple(run.attempts)
    if search.end == SearchEnd.INFEASIBLE and run.options.stages:
        msg = f"no collision-free plan within {run.options.stages} stages (try more `stages`)"
        return Plan(PlanStatus.INFEASIBLE, msg, METHOD, stats=stats, attempts=attempts)
    if search.end == SearchEnd.INFEASIBLE:
        msg = (
            f"no collision-free plan within {cap} stages (the cap of the stage search; "
            "raise `max_stages`)"
        )
    elif search.last is None:
        msg = "the time limit ran out before the first stage MILP"
    else:
        msg = (
            f"the solver stopped ({search.last.result.message}) at {attempts[-1].k} stages "
            "before finding a plan; raise `time_limit`"
        )
    return Plan(PlanStatus.LIMIT, msg, METHOD, stats=stats, attempts=attempts)


@dataclass(frozen=True, eq=False)
class _HardRuns:
    """A stage solution as checked unit-step runs."""

    staged: StageRuns
    runs: np.ndarray
    markings: np.ndarray
    firings: np.ndarray


def _realise(run: _HardRun, best: StageAttempt) -> _HardRuns:
    """The stages of ``best`` as unit steps, retimed when asked; raises :class:`InternalError`
    when they conflict or miss the mission."""
    model, options, res = run.model, run.options, best.result
    if res.x is None:
        raise InternalError("the solver reports a solution but returned no point")
    s, P, T = best.stages, model.n_places, model.n_transitions
    sig = np.rint(res.x[best.layout.sigma : best.layout.x_traj]).reshape(s, T)
    fired = [np.flatnonzero(sig[i] > 0.5) for i in range(s)]
    staged = expand_stages(model.src, model.dst, P, model.robot_places, fired)
    runs = staged.runs
    if options.compress:  # retimed cell by cell: robots of every class share the cells
        runs = place_runs(model, retime(model.cell_of(runs), following=options.following))
    markings = markings_of_runs(runs, P)
    firings = firings_of_runs(model, runs)
    check_firings(model, markings, firings)
    verdict = check_runs(
        model.cell_of(runs),
        n_cells=model.cells,
        src=model.cell_of(model.src),
        dst=model.cell_of(model.dst),
        starts=model.cell_of(model.robot_places),
    )
    if not verdict.ok:
        raise InternalError(f"the hard plan has conflicts: {verdict.summary()}")
    names = model.region_names
    touched = np.zeros(P, dtype=bool)
    touched[runs.ravel()] = True
    visited = {names[g] for g in np.flatnonzero(model.V @ touched > 0)}
    ended = {names[g] for g in np.flatnonzero(model.V @ markings[-1] > 0)}
    if not mission_holds(model, run.mission.spec, visited, ended, markings[-1]):
        raise InternalError("the hard plan's runs do not satisfy the mission")
    return _HardRuns(staged, runs, markings, firings)


def _hard_plan(run: _HardRun, search: StageSearch, trace: HardSearch) -> Plan:
    best = search.best
    if best is None:
        raise InternalError("a plan from a stage search that found none")
    model, options, res, s = run.model, run.options, best.result, best.stages
    made = _realise(run, best)
    total = made.firings.sum(axis=0)
    makespan = int(made.runs.shape[1] - 1)
    synchronisations = int(sum(1 for mv in made.staged.stage_moves if mv))
    stats = HardStats(
        net=run.mission.net,
        mission=run.mission.size,
        milp=best.problem.size(),
        stages=s,
        synchronisations=synchronisations,
        # proven only when s - 1 stages were shown infeasible (never with fixed stages > 1)
        stages_minimal=search.infeasible_below == s - 1,
        metrics=PlanMetrics(
            res.objective, float(model.w @ total), int(total.sum()), makespan=makespan
        ),
        makespan_by_stages=int(made.staged.runs.shape[1] - 1),
        retimed=options.compress,
        following=options.following if options.compress else False,
        dropped_firings=made.staged.dropped_firings,
        mip_gap=res.mip_gap,
        solve_seconds=sum(a.seconds for a in run.attempts),
        solved_by="LP relaxation (integral)" if res.method == "lp" else "MILP",
        search=trace,
        peak_memory_mb=peak_memory_mb(),
        stage_ends=None if options.compress else tuple(made.staged.stage_ends),
    )
    status = PlanStatus.OPTIMAL if res.status == MilpStatus.OPTIMAL else PlanStatus.FEASIBLE
    msg = (
        f"{status.value} collision-free plan for '{run.mission.spec_text}' in {s} stage(s) "
        f"({synchronisations} synchronisations), {makespan} steps"
    )
    if status == PlanStatus.FEASIBLE:
        msg += f"; a limit stopped the optimality proof (gap {res.mip_gap:.3g})"
    return Plan(
        status,
        msg,
        METHOD,
        k=int(made.runs.shape[1] - 1),
        markings=made.markings,
        firings=made.firings,
        runs=made.runs,
        objective=res.objective,
        stats=stats,
        attempts=tuple(run.attempts),
    )


def plan_boolean_hard(model: TeamModel, spec: Formula, options: HardOptions | None = None) -> Plan:
    """Plan a Boolean mission with hard collision avoidance (at most one robot a cell, no swaps).

    Parameters
    ----------
    model : TeamModel
        The team net; every robot must start in its own cell.
    spec : Formula
        The mission.
    options : HardOptions, optional
        Stages, retiming and solver options (defaults: :class:`HardOptions`).

    Returns
    -------
    Plan
        The same :class:`~petriplan.planners.result.Plan` as
        :func:`~petriplan.planners.boolean.plan_boolean`: ``runs`` (N, k+1) are synchronised
        unit steps (one move at most a step), ``markings`` and ``firings`` follow them.
        ``stats`` hold ``stages`` (synchronisations when executed stage by stage), ``makespan``
        (unit steps), ``moves``, ``distance``, ``stage_ends`` (when not retimed), the search
        attempts and ``peak_memory_mb``.

    Raises
    ------
    InputError
        When two robots start in one cell or the mission names unknown regions.
    """
    options = options or HardOptions()
    mission = prepare_mission(model, spec, options.solver.time_limit_s, hard=True)
    if isinstance(mission, InfeasibleMission):
        stats = HardStats(net=mission.net, mission=mission.size)
        return Plan(PlanStatus.INFEASIBLE, mission.message, METHOD, stats=stats)
    run = _HardRun(model, mission, options, [])
    relax = _hard_relaxation(run)
    if relax.status == MilpStatus.INFEASIBLE:
        return Plan(
            PlanStatus.INFEASIBLE,
            "no collision-free plan satisfies the mission with any number of stages: even the "
            "relaxation that ignores stages (final cells holding one robot each) is infeasible",
            METHOD,
            stats=HardStats(net=mission.net, mission=mission.size, attempts=tuple(run.attempts)),
            attempts=tuple(run.attempts),
        )
    cap, schedule = _stage_cap(model, options)
    search = _search_stages(run, schedule)
    trace = HardSearch(tuple(run.attempts), cap, relax.bound, time.perf_counter() - mission.t_start)
    if search.best is None:
        stats = HardStats(
            net=mission.net, mission=mission.size, search=trace, peak_memory_mb=peak_memory_mb()
        )
        return _no_hard_plan(run, search, cap, stats)
    return _hard_plan(run, search, trace)
