"""Large teams with hard collision avoidance: anonymous goals and Boolean goal clauses.

The problem of arXiv 2506.04881 (Hustiu, Abolpour, Kloetzer, Mahulea): N identical robots on a
graph of unit-capacity cells (a MovingAI grid, or any :class:`~petriplan.petri.team.TeamModel`)
must end on a set of goals (any robot may take any goal), or so that every goal *clause* (a set
of cells) holds a robot at the end.  The planner follows the paper's two stages, and exploits
that both are network flows:

**Stage I (congestion).**  ``min 1'sigma + M s`` subject to ``m_f = m_0 + C sigma`` and
``Post sigma + m_0 <= s 1``: the fewest robots that must pass through one cell if all moved at
once.  With ``s`` fixed the matrix ``[C; Post]`` is totally unimodular (the paper's Theorem 3),
so the smallest integer ``s`` with a feasible (integral) flow is ``ceil(s*)``; it is found here by
maximum flows on the single-stage network with node capacity ``s`` (bisection), and it is a lower
bound on the number of stages.

**Stage II (stages).**  With ``s`` stages, ``m_i = m_{i-1} + C sigma_i`` and
``m_{i-1} + Post sigma_i <= 1`` (see :mod:`petriplan.planners.boolean.hard`) is a flow on the
*stage-expanded network*: per stage and cell a node pair ``in -> out`` of capacity 1 (the tokens
present at the stage start plus those entering), move arcs ``u_out -> v_in`` within a stage and
stop arcs ``v_out -> v_in`` of the next stage.  It is a network matrix (the paper's Theorem 4),
so its LP optimum is integral.  The number of stages starts at Stage I's bound and grows until
a maximum flow carries every robot (by the secant of the robots carried so far, at most doubling
the distance from the bound, each flow carried over into the next network; then bisection: the
fewest stages for which a plan exists), and the min-cost flow at that number is solved by
:func:`~petriplan.solve.mincost.min_cost_flow` (``solver="network"``) or as the Petri-net LP
by HiGHS (``solver="highs"``: the paper's formulation, integrality checked).  A move in stage
``i`` (0-based) costs ``4 w + floor(4 i / s)``: travelled distance first, then early stages.

**Goal clauses.**  Clauses with pairwise disjoint cell sets keep the network structure: every
clause becomes a node with one unit of capacity to the sink, the robots not needed by any clause
end on any cell (total unit-capacity ends), and a flow carrying every robot satisfies every
clause.  Overlapping clauses break total unimodularity; then the final cells are chosen first, by
``min w'sigma`` over ``m_f = m_0 + C sigma`` with the clause rows on ``m_f`` and ``m_f <= 1``
(HiGHS: the LP relaxation first, integer final markings only when the LP's are fractional; the
paper's Stage I adds the congestion term ``M s``, whose LP is fractional on these instances and
whose MILP took minutes on one warehouse draw), and Stage II routes the robots to them as
anonymous goals.  Should that MILP exceed its budget, a disjoint restriction of the clauses
(clauses containing another dropped, every remaining clause given cells of its own by a bipartite
matching) is solved as a network instead, and the plan is reported as feasible.

**Time-expanded alternative** (``method="time-expanded"``): one node pair per cell and unit
step, moves to neighbours and waits, goals at the horizon T; the smallest feasible T (maximum
flows, growing from the distance lower bound) gives a makespan-optimal plan (following allowed,
Yu & LaValle 2013), and the min-cost flow at T the fewest moves for it.  A swap costs two moves
where waiting costs none, so optimal flows have no swaps (any left by a non-optimal flow are
replaced by waits: robots are anonymous).  Exact, but its network is T/s times larger.

Every plan is retimed (:func:`~petriplan.planners.boolean.hard.retime`) unless asked not to,
and checked
by :func:`~petriplan.petri.conflicts.check_runs` before it is returned.

This module holds the planner: its options, the input checks, the final cells of overlapping
clauses, the searches over the number of stages and the horizon, the solvers and the checks of
the plan.  The networks themselves (and reading their flows back as moves) are built by
:mod:`petriplan.planners.teams.network`; its public names are re-exported here.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Literal, NamedTuple, get_args

import numpy as np
import scipy.sparse as sp

from petriplan.errors import InputError, InternalError
from petriplan.petri.conflicts import check_runs
from petriplan.petri.team import TeamModel
from petriplan.planners.boolean.hard import expand_stages, peak_memory_mb, retime
from petriplan.planners.result import NetSize, Plan, PlanMetrics, PlanStatus
from petriplan.planners.teams.network import (
    Goals,
    StageLayout,
    anonymous_goals,
    check_stage_rows,
    distance_bound,
    extend_flow,
    grouped_goals,
    stage_fired,
    stage_lp,
    stage_network,
    time_network,
    time_runs,
)
from petriplan.planners.teams.stats import (
    FinalCellsStats,
    FlowNetworkSize,
    HorizonSearchStats,
    HorizonStep,
    MinCostFlowStats,
    StageLpStats,
    StageOneStats,
    StageSearchStats,
    StageStep,
    TapfStats,
)
from petriplan.solve import MilpProblem, MilpResult, MilpStatus, SolveOptions, solve
from petriplan.solve.mincost import (
    FlowResult,
    Network,
    check_optimality,
    max_flow,
    max_flow_from,
    min_cost_flow,
)

__all__ = [
    "METHODS",
    "SOLVERS",
    "TapfMethod",
    "TapfOptions",
    "TapfSolver",
    "plan_tapf",
    "stage_lp",
    "stage_network",
]

#: how the plan is found: stage-expanded flows (fewest stages) or time-expanded flows (shortest
#: makespan); see the module docstring
TapfMethod = Literal["stages", "time-expanded"]
#: Stage II solver: min-cost flow on the network, or the Petri-net LP on HiGHS
TapfSolver = Literal["network", "highs"]
METHODS: tuple[TapfMethod, ...] = get_args(TapfMethod)
SOLVERS: tuple[TapfSolver, ...] = get_args(TapfSolver)


@dataclass(frozen=True)
class TapfOptions:
    """Options of :func:`plan_tapf`.

    Parameters
    ----------
    method
        ``"stages"`` (default: stage-expanded flows, fewest synchronisations) or
        ``"time-expanded"`` (shortest makespan, larger networks).
    solver
        Stage II solver: ``"network"`` (min-cost flow, default) or ``"highs"`` (the Petri-net
        LP on HiGHS).
    time_limit_s
        Wall-clock limit of the whole planner (s); on expiry the last feasible flow is used.
    max_stages
        Cap of the stage search (default N + 1) / of the horizon search (default 4 |P|).
    compress
        Retime the plan so that every move happens as early as the cell orders allow.
    following
        The retimed plan may move a robot into a cell in the step its occupant leaves it.
    highs
        HiGHS threads and options for the MILP of overlapping clauses / ``solver="highs"``.
    max_arcs
        Never build a network with more arcs than this (memory guard).
    stage_one_budget_s
        Time for choosing the final cells of overlapping clauses (the MILP when its LP is
        fractional); past it (or with 0) a disjoint restriction of the clauses is solved.

    Raises
    ------
    InputError
        For an unknown method or solver, a time limit that is not positive, or a stage cap
        that is not a whole number >= 1.
    """

    method: TapfMethod = "stages"
    solver: TapfSolver = "network"
    time_limit_s: float | None = None
    max_stages: int | None = None
    compress: bool = True
    following: bool = True
    highs: SolveOptions = field(default_factory=SolveOptions)
    max_arcs: int = 40_000_000
    stage_one_budget_s: float = 30.0

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise InputError(
                f"unknown method '{self.method}' (choose {' or '.join(METHODS)})", field="method"
            )
        if self.solver not in SOLVERS:
            raise InputError(
                f"unknown solver '{self.solver}' (choose {' or '.join(SOLVERS)})", field="solver"
            )
        if self.time_limit_s is not None and not self.time_limit_s > 0:
            raise InputError(
                f"the time limit must be positive, not {self.time_limit_s}", field="time_limit"
            )
        if self.max_stages is not None and (
            int(self.max_stages) != self.max_stages or self.max_stages < 1
        ):
            raise InputError(
                f"`max_stages` must be a whole number >= 1, not {self.max_stages}",
                field="max_stages",
            )


# --------------------------------------------------------------------------------------------
# Stage I for overlapping clauses: choose the final marking


def _final_cells_milp(
    model: TeamModel, clauses: Sequence[np.ndarray], options: TapfOptions, deadline: float | None
) -> tuple[MilpResult, MilpProblem]:
    """Choose the final cells for overlapping clauses: ``min w'sigma`` with
    ``m_f = m_0 + C sigma``, ``sum_{v in G_j} m_f[v] >= 1`` and ``m_f`` in {0, 1}; the LP
    relaxation first, integer ``m_f`` only if the LP's is fractional (within the Stage I
    budget).  Returns ``(result, problem)``."""
    P, T = model.n_places, model.n_transitions
    m0 = model.m0.astype(float)
    nc = len(clauses)
    rr = np.concatenate([np.full(len(c), j) for j, c in enumerate(clauses)])
    cc = np.concatenate([np.asarray(c, dtype=np.int64) for c in clauses])
    G = sp.csr_matrix((np.ones(len(rr)), (rr, cc)), shape=(nc, P))
    A = sp.vstack(
        [sp.hstack([-model.C, sp.identity(P)]), sp.hstack([sp.csr_matrix((nc, T)), G])],
        format="csr",
    )
    lo = np.concatenate([m0, np.ones(nc)])
    hi = np.concatenate([m0, np.full(nc, np.inf)])
    c = np.concatenate([model.w, np.zeros(P)])
    col_hi = np.concatenate([np.full(T, float(model.n_robots)), np.ones(P)])
    integrality = np.zeros(T + P, dtype=bool)
    integrality[T:] = True
    prob = MilpProblem(c, A, lo, hi, np.zeros(T + P), col_hi, integrality)
    budget = options.stage_one_budget_s
    if deadline is not None:
        budget = min(budget, max(deadline - time.perf_counter(), 1e-3))
    res = solve(prob, replace(options.highs, lp_first=True, time_limit_s=budget))
    return res, prob


def _disjoint_restriction(clauses: Sequence[np.ndarray], n_places: int) -> list[np.ndarray] | None:
    """Disjoint clauses that imply the given ones: drop clauses that contain another one, give
    every remaining clause a cell of its own (a maximum bipartite matching), and every other
    shared cell to one of its clauses.  ``None`` when some clauses share too few cells for a
    cell each."""
    from scipy.sparse.csgraph import maximum_bipartite_matching

    sets = [frozenset(int(v) for v in c) for c in clauses]
    order = sorted(range(len(sets)), key=lambda j: len(sets[j]))
    kept: list[frozenset[int]] = []
    for j in order:
        if not any(k <= sets[j] for k in kept):
            kept.append(sets[j])
    rows = np.concatenate([np.full(len(k), j) for j, k in enumerate(kept)])
    cols = np.concatenate([np.fromiter(k, dtype=np.int64) for k in kept])
    B = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(len(kept), n_places))
    match = maximum_bipartite_matching(B, perm_type="column")
    if (match < 0).any():
        return None
    owner = np.full(n_places, -1, dtype=np.int64)
    owner[match] = np.arange(len(kept))
    for j, k in enumerate(kept):
        for v in k:
            if owner[v] < 0:
                owner[v] = j
    return [np.flatnonzero(owner == j) for j in range(len(kept))]


# --------------------------------------------------------------------------------------------
# The planner


def _validate(
    model: TeamModel, goals: np.ndarray | None, clauses: Sequence[np.ndarray] | None
) -> None:
    P, N = model.n_places, model.n_robots
    if N == 0:
        raise InputError("the team has no robot", field="robots")
    if (model.m0 > 1).any():
        p = int(np.flatnonzero(model.m0 > 1)[0])
        who = np.flatnonzero(model.robot_places == p)[:2]
        raise InputError(
            f"robots {who[0]} and {who[1]} start in the same cell {p}: unit "
            "capacity needs one robot a cell",
            field="starts",
        )
    if (goals is None) == (clauses is None):
        raise InputError("give either anonymous goals or goal clauses", field="goals")
    if goals is not None:
        g = np.asarray(goals)
        if g.ndim != 1 or len(g) != N:
            raise InputError(
                f"{len(g)} goals for {N} robots: anonymous goals need one a robot", field="goals"
            )
        if not np.issubdtype(g.dtype, np.integer) or g.min() < 0 or g.max() >= P:
            raise InputError(f"goals must be cell numbers 0..{P - 1}", field="goals")
        u, cnt = np.unique(g, return_counts=True)
        if (cnt > 1).any():
            raise InputError(f"the cell {u[cnt > 1][0]} is given twice as a goal", field="goals")
    elif clauses is not None:
        if not len(clauses):
            raise InputError("no goal clause", field="clauses")
        for j, clause in enumerate(clauses):
            c = np.asarray(clause)
            if c.ndim != 1 or not len(c):
                raise InputError(f"goal clause {j} has no cell", field=f"clauses[{j}]")
            if not np.issubdtype(c.dtype, np.integer) or c.min() < 0 or c.max() >= P:
                raise InputError(
                    f"goal clause {j} names a cell outside 0..{P - 1}", field=f"clauses[{j}]"
                )


def _disjoint(clauses: Sequence[np.ndarray], n_places: int) -> bool:
    seen = np.zeros(n_places, dtype=np.int64)
    for c in clauses:
        seen[np.unique(np.asarray(c, dtype=np.int64))] += 1
    return bool(seen.max() <= 1)


def _max_flow_value(
    model: TeamModel,
    s: int,
    goals: Goals,
    node_capacity: int = 1,
    warm: tuple[np.ndarray, int] | None = None,
) -> tuple[int, np.ndarray, Network, StageLayout]:
    """Maximum flow through ``s`` stages; ``warm = (flow, s_old)`` with ``s_old < s`` starts
    from a smaller network's flow carried over (:func:`extend_flow`)."""
    net, lay = stage_network(model, s, goals, node_capacity=node_capacity, tie_break=False)
    if warm is None:
        value, flow = max_flow(net, lay.source, lay.sink)
    else:
        start = extend_flow(model, warm[0], warm[1], s, goals)
        value, flow = max_flow_from(net, lay.source, lay.sink, start, model.n_robots)
    return value, flow, net, lay


def _congestion_bound(model: TeamModel, goals: Goals) -> tuple[int | None, int]:
    """Stage I: the smallest integer cell capacity ``c`` for which all robots reach the goals in
    one stage (``ceil(s*)``), or ``None`` when no capacity suffices; and the max-flow count."""
    N = model.n_robots
    hi = N
    value, *_ = _max_flow_value(model, 1, goals, hi)
    calls = 1
    if value < N:
        return None, calls
    lo = 0
    cap = 1
    while cap < hi:  # gallop from 1, then bisect
        value, *_ = _max_flow_value(model, 1, goals, cap)
        calls += 1
        if value == N:
            hi = cap
            break
        lo = cap
        cap *= 2
    while hi - lo > 1:
        mid = (lo + hi) // 2
        value, *_ = _max_flow_value(model, 1, goals, mid)
        calls += 1
        if value == N:
            hi = mid
        else:
            lo = mid
    return hi, calls


def _finish(
    model: TeamModel,
    runs: np.ndarray,
    goals: Goals,
    options: TapfOptions,
    stats: TapfStats,
    method: str,
    status: PlanStatus,
    message: str,
    t_start: float,
) -> Plan:
    """The plan of ``runs``: retimed (unless asked not to), checked, and its statistics
    completed with the moves, the makespan, the check and the planner's time and memory."""
    staged_makespan = int(runs.shape[1] - 1)
    if options.compress:
        runs = retime(runs, following=options.following)
    t0 = time.perf_counter()
    verdict = check_runs(
        runs,
        n_cells=model.n_places,
        src=model.src,
        dst=model.dst,
        starts=model.robot_places,
        goals=goals.cells if goals.anonymous else None,
        goal_clauses=None
        if goals.anonymous
        else [goals.cells[goals.group_of[goals.cells] == j] for j in range(len(goals.need))],
    )
    if not verdict.ok:
        raise InternalError(f"the plan has conflicts: {verdict.summary()}")
    moves = int((runs[:, 1:] != runs[:, :-1]).sum())
    makespan = int(runs.shape[1] - 1)
    stats = replace(
        stats,
        metrics=PlanMetrics(moves=moves, makespan=makespan),
        makespan_before_retiming=staged_makespan,
        retimed=options.compress,
        following=bool(options.compress and options.following),
        check_seconds=time.perf_counter() - t0,
        seconds=time.perf_counter() - t_start,
        peak_memory_mb=peak_memory_mb(),
        verified=True,
    )
    return Plan(
        status,
        message,
        method,
        k=makespan,
        runs=runs,
        objective=float(stats.cost if stats.cost is not None else moves),
        stats=stats,
    )


def plan_tapf(
    model: TeamModel,
    goals: np.ndarray | None = None,
    *,
    clauses: Sequence[np.ndarray] | None = None,
    options: TapfOptions | None = None,
) -> Plan:
    """Plan the team of ``model`` to anonymous goals, or to goal clauses, with hard collision
    avoidance (at most one robot a cell, no swaps).

    Parameters
    ----------
    model
        The team's Petri net (unit-capacity cells; one robot a start cell).
    goals
        Anonymous goals: one distinct cell a robot (any robot may take any goal).
    clauses
        Instead of ``goals``: cell sets, every one of which must hold a robot at the end.
    options
        The method, the solver and the limits (:class:`TapfOptions`).

    Returns
    -------
    Plan
        ``runs`` (N, k+1) are synchronised unit steps (``markings`` and ``firings`` are left
        out: at thousands of robots they would be large and dense); ``method`` says what
        produced it and ``stats`` (a :class:`~petriplan.planners.teams.stats.TapfStats`) give
        the stages, the stage search, the solver, the moves, the makespan, the timings and the
        peak memory.

    Raises
    ------
    InputError
        For bad input (shared starts or goals, wrong counts, both or neither of ``goals`` and
        ``clauses``).
    """
    options = options or TapfOptions()
    t_start = time.perf_counter()
    deadline = None if options.time_limit_s is None else t_start + options.time_limit_s
    _validate(model, goals, clauses)
    net = NetSize(places=model.n_places, transitions=model.n_transitions, robots=model.n_robots)
    if goals is not None:
        stats = TapfStats(net=net, collisions="hard", goals="anonymous")
        side: _GoalSide | Plan = _GoalSide(anonymous_goals(goals), True, stats)
    elif clauses is not None:
        stats = TapfStats(net=net, collisions="hard", goals="clauses", clauses=len(clauses))
        side = _clause_goals(model, clauses, options, deadline, stats)
    else:  # pragma: no cover - refused by _validate
        raise InternalError("neither goals nor goal clauses passed the input checks")
    if isinstance(side, Plan):
        return side
    if options.method == "time-expanded":
        plan = _plan_time_expanded(model, side.goals, options, side.stats, t_start, deadline)
    else:
        plan = _plan_stages(model, side.goals, options, side.stats, t_start, deadline)
    if not side.exact and plan.status == PlanStatus.OPTIMAL:
        plan = replace(
            plan,
            status=PlanStatus.FEASIBLE,
            message=plan.message + "; the final cells are not proven the best choice",
        )
    if clauses is not None and plan.has_plan and plan.runs is not None:
        # the goal side used may be a restriction
        ends = np.zeros(model.n_places, dtype=bool)
        ends[plan.runs[:, -1]] = True
        if not all(ends[np.asarray(c, dtype=np.int64)].any() for c in clauses):
            raise InternalError("a goal clause holds no robot at the end")
    return plan


class _GoalSide(NamedTuple):
    """The goal side of the flows, whether it is the best one for the goal clauses (False
    when the final cells were not proven optimal or a restriction of the clauses is used), and
    the plan's statistics so far (with how the clauses were planned)."""

    goals: Goals
    exact: bool
    stats: TapfStats


def _clause_goals(
    model: TeamModel,
    clauses: Sequence[np.ndarray],
    options: TapfOptions,
    deadline: float | None,
    stats: TapfStats,
) -> _GoalSide | Plan:
    """The goal side for goal clauses: a network of disjoint clauses as they are; for
    overlapping ones, the final cells chosen first (or a disjoint restriction); a
    :class:`Plan` without runs when no plan can exist or the choice stopped."""
    P, N = model.n_places, model.n_robots
    if _disjoint(clauses, P):
        if len(clauses) > N:
            return Plan(
                PlanStatus.INFEASIBLE,
                f"{len(clauses)} disjoint goal clauses need {len(clauses)} robots, "
                f"the team has {N}",
                "tapf",
                stats=stats,
            )
        stats = replace(stats, clause_structure="disjoint (network, totally unimodular)")
        return _GoalSide(grouped_goals(clauses, P, N), True, stats)
    final = _final_marking(model, clauses, options, deadline)
    structure = "overlapping (final cells chosen first)"
    stats = replace(stats, clause_structure=structure, stage_one_milp=final.milp)
    if final.infeasible:
        return Plan(
            PlanStatus.INFEASIBLE,
            "no final marking with one robot a cell satisfies every goal clause",
            "tapf",
            stats=stats,
        )
    if final.marking is not None:
        marked = anonymous_goals(np.flatnonzero(final.marking > 0))
        return _GoalSide(marked, final.optimal, stats)
    # the MILP ran out of its budget: solve a disjoint restriction instead
    parts = _disjoint_restriction(clauses, P)
    if parts is None or len(parts) > N:
        return Plan(
            PlanStatus.LIMIT,
            f"choosing the final cells stopped ({final.why}) "
            "and the clauses have no disjoint restriction that the team "
            "can cover",
            "tapf",
            stats=stats,
        )
    structure += f"; MILP stopped ({final.why}): disjoint restriction"
    stats = replace(stats, clause_structure=structure)
    return _GoalSide(grouped_goals(parts, P, N), False, stats)


class _FinalMarking(NamedTuple):
    """Stage I of overlapping clauses: the final marking (None when it was not found), whether
    it is proven optimal, why it was not found, the MILP's statistics (None when it was not
    solved) and whether it proved that no final marking exists."""

    marking: np.ndarray | None
    optimal: bool
    why: str
    milp: FinalCellsStats | None = None
    infeasible: bool = False


def _final_marking(
    model: TeamModel,
    clauses: Sequence[np.ndarray],
    options: TapfOptions,
    deadline: float | None,
) -> _FinalMarking:
    if not options.stage_one_budget_s > 0:
        return _FinalMarking(None, False, "no time was given to it")
    res, prob = _final_cells_milp(model, clauses, options, deadline)
    milp = FinalCellsStats(
        status=res.status,
        seconds=res.solve_seconds,
        settled_by="LP relaxation (integral final marking)"
        if res.method == "lp"
        else "MILP (integer final marking)",
        size=prob.size(),
    )
    if res.status == MilpStatus.INFEASIBLE:
        return _FinalMarking(None, False, res.message, milp, infeasible=True)
    if res.status.has_solution and res.x is not None:
        x = res.x[model.n_transitions :]
        if np.abs(x - np.rint(x)).max(initial=0.0) <= 1e-6:
            marking = np.rint(x).astype(np.int64)
            return _FinalMarking(marking, res.status == MilpStatus.OPTIMAL, res.message, milp)
    return _FinalMarking(None, False, res.message, milp)


# --------------------------------------------------------------------------------------------
# Stage-expanded flows


class _Found(NamedTuple):
    """A maximum flow carrying every robot, and its network."""

    flow: np.ndarray
    net: Network
    layout: StageLayout


class _StageSearch(NamedTuple):
    """The search over the number of stages: its steps, the cap, the largest number proven
    infeasible (``lo``), the fewest found feasible (``hi``, None if none) and its flow."""

    steps: list[StageStep]
    cap: int
    lo: int
    hi: int | None
    found: _Found | None


class _StageTwo(NamedTuple):
    """Stage II's firings per stage, the plan's status, the method that produced them, the
    network's size, the solve's statistics and, when the solver gave the cheapest flow, its
    cost and the LP's integrality."""

    fired: list[np.ndarray]
    status: PlanStatus
    method: str
    network: FlowNetworkSize
    solve: MinCostFlowStats | StageLpStats
    cost: float | None = None
    lp_integral: bool | None = None


def _plan_stages(
    model: TeamModel,
    g: Goals,
    options: TapfOptions,
    stats: TapfStats,
    t_start: float,
    deadline: float | None,
) -> Plan:
    P, N = model.n_places, model.n_robots
    t0 = time.perf_counter()
    bound, calls = _congestion_bound(model, g)
    stage_one = StageOneStats(
        congestion_bound=bound, max_flows=calls, seconds=time.perf_counter() - t0
    )
    stats = replace(stats, stage_one=stage_one)
    if bound is None:
        return Plan(
            PlanStatus.INFEASIBLE,
            "no plan at any number of stages: even moving all "
            "robots at once with unlimited cell capacity cannot reach the goals "
            "(a part of the graph holds more robots than goals)",
            "tapf-stages",
            stats=stats,
        )
    t0 = time.perf_counter()
    search = _search_stages(model, g, bound, options, deadline)
    proven = search.hi is not None and search.hi - search.lo == 1
    stage_search = StageSearchStats(
        steps=tuple(search.steps),
        seconds=time.perf_counter() - t0,
        cap=search.cap,
        fewest_stages_proven=proven,
    )
    stats = replace(stats, stage_search=stage_search)
    if search.found is None or search.hi is None:
        why = (
            "the time limit"
            if deadline is not None and time.perf_counter() > deadline
            else f"the cap of {search.cap} stages"
        )
        last = search.steps[-1]
        return Plan(
            PlanStatus.LIMIT,
            f"no plan found before {why} "
            f"({last.robots_through} of {N} robots through at {last.stages} stages)",
            "tapf-stages",
            stats=stats,
        )
    s = search.hi
    two = _stage_two(model, s, g, search.found, options, deadline)
    check_stage_rows(model, two.fired, g)
    staged = expand_stages(model.src, model.dst, P, model.robot_places, two.fired)
    stats = replace(
        stats,
        stages=s,
        network=two.network,
        stage_two=two.solve,
        cost=two.cost,
        lp_integral=two.lp_integral,
        synchronisations=int(sum(1 for m in staged.stage_moves if m)),
        dropped_firings=int(staged.dropped_firings),
        solve_seconds=time.perf_counter() - t_start,
        stage_ends=None if options.compress else tuple(int(e) for e in staged.stage_ends),
    )
    how = "cheapest" if two.status == PlanStatus.OPTIMAL else "feasible (not proven cheapest)"
    msg = (
        f"{how} collision-free plan for {N} robots in {s} stage(s)"
        f"{' (the fewest possible)' if proven else ''}"
    )
    return _finish(model, staged.runs, g, options, stats, two.method, two.status, msg, t_start)


def _search_stages(
    model: TeamModel, g: Goals, bound: int, options: TapfOptions, deadline: float | None
) -> _StageSearch:
    """The fewest stages through which a maximum flow carries every robot: grow from
    ``bound`` (secant on the robots carried, at most doubling the distance), then bisect."""
    N = model.n_robots
    per_stage = 2 * model.n_places + model.n_transitions
    cap = options.max_stages or N + 1
    cap = max(1, min(cap, options.max_arcs // per_stage))
    search: list[StageStep] = []
    lo, hi = bound - 1, None  # lo: proven infeasible
    found = None
    s = min(bound, cap)
    warm = None  # the flow at lo, carried into larger networks
    while hi is None:  # grow: secant on the robots carried, at most doubling the distance
        value, flow, net, lay = _max_flow_value(model, s, g, warm=warm)
        search.append(StageStep(stages=s, robots_through=value))
        if value == N:
            hi, found = s, _Found(flow, net, lay)
            break
        lo, warm = s, (flow, s)
        if s >= cap or (deadline is not None and time.perf_counter() > deadline):
            break
        step = 1
        if len(search) >= 2:
            before = search[-2]
            gain = (value - before.robots_through) / (s - before.stages)
            if gain > 0:
                step = int(np.ceil((N - value) / gain))
        step = max(1, min(step, 2 * (s - bound + 1)))
        s = min(cap, s + step)
    while hi is not None and hi - lo > 1:
        if deadline is not None and time.perf_counter() > deadline:
            break
        mid = (lo + hi) // 2
        value, flow, net, lay = _max_flow_value(model, mid, g, warm=warm)
        search.append(StageStep(stages=mid, robots_through=value))
        if value == N:
            hi, found = mid, _Found(flow, net, lay)
        else:
            lo, warm = mid, (flow, mid)
    return _StageSearch(search, cap, lo, hi, found)


def _flow_stats(net: Network, res: FlowResult) -> MinCostFlowStats:
    """The statistics of a min-cost flow solve on ``net``."""
    return MinCostFlowStats(
        phases=int(res.phases),
        seconds=float(res.seconds),
        complete=bool(res.finished),
        optimality_certified=bool(res.finished and check_optimality(net, res)),
    )


def _stage_two(
    model: TeamModel,
    s: int,
    g: Goals,
    found: _Found,
    options: TapfOptions,
    deadline: float | None,
) -> _StageTwo:
    """The cheapest flow through ``s`` stages (or, when the solver stops, the maximum flow
    ``found``), as firings per stage."""
    t0 = time.perf_counter()
    net, lay = stage_network(model, s, g)
    size = FlowNetworkSize(nodes=net.n_nodes, arcs=net.n_arcs)
    solve_stats: MinCostFlowStats | StageLpStats
    if options.solver == "highs":
        solve_stats, solved = _stage_two_highs(model, s, g, options, deadline, t0)
        if solved is not None:  # an integral optimum (else _stage_two_highs raises)
            fired, cost = solved
            method = "tapf-stages/highs-lp"
            return _StageTwo(fired, PlanStatus.OPTIMAL, method, size, solve_stats, cost, True)
    else:
        res = min_cost_flow(net, lay.source, lay.sink, model.n_robots, deadline=deadline)
        solve_stats = _flow_stats(net, res)
        if res.finished and res.value == model.n_robots:
            # an integral flow meeting the LP's certificate: lp_integral
            fired = stage_fired(model, res.flow, lay)
            method = "tapf-stages/min-cost-flow"
            cost = float(res.cost)
            return _StageTwo(fired, PlanStatus.OPTIMAL, method, size, solve_stats, cost, True)
    # the solver stopped: the maximum flow is a plan, not a cheapest one
    fired = stage_fired(model, found.flow, lay)
    return _StageTwo(fired, PlanStatus.FEASIBLE, "tapf-stages/max-flow", size, solve_stats)


class _LpFirings(NamedTuple):
    """The firings per stage of the Stage II LP's (integral) optimum, and its cost."""

    fired: list[np.ndarray]
    cost: float


def _stage_two_highs(
    model: TeamModel,
    s: int,
    g: Goals,
    options: TapfOptions,
    deadline: float | None,
    t0: float,
) -> tuple[StageLpStats, _LpFirings | None]:
    """Stage II as the Petri-net LP on HiGHS: its statistics, and the firings per stage of its
    (integral) optimum, None when HiGHS stopped before it."""
    prob, off = stage_lp(model, s, g)
    opts = options.highs
    if deadline is not None:
        opts = replace(opts, time_limit_s=max(deadline - time.perf_counter(), 1e-3))
    res = solve(prob, opts)
    lp = StageLpStats(status=res.status, seconds=time.perf_counter() - t0, size=prob.size())
    if res.status != MilpStatus.OPTIMAL or res.x is None:
        return lp, None
    sig = res.x[off:].reshape(s, model.n_transitions)
    frac = float(np.abs(sig - np.rint(sig)).max(initial=0.0))
    if frac > 1e-7:  # pragma: no cover - excluded by total unimodularity
        raise InternalError(f"the Stage II LP optimum is fractional ({frac:.3g})")
    fired = [np.flatnonzero(np.rint(sig[i]) > 0) for i in range(s)]
    cost = float(res.objective if res.objective is not None else 0.0)
    return replace(lp, max_fractionality=frac), _LpFirings(fired, cost)


# --------------------------------------------------------------------------------------------
# Time-expanded flows


class _HorizonSearch(NamedTuple):
    """The search over the horizon: its statistics, the shortest horizon found feasible (None
    if none) and its maximum flow."""

    stats: HorizonSearchStats
    hi: int | None
    found: np.ndarray | None


def _search_horizon(
    model: TeamModel, g: Goals, options: TapfOptions, deadline: float | None
) -> _HorizonSearch:
    """The shortest horizon at which a maximum flow on the time-expanded network carries every
    robot: grow from the distance bound by a quarter, then bisect."""
    P, T, N = model.n_places, model.n_transitions, model.n_robots
    t0 = time.perf_counter()
    low = distance_bound(model, g)
    per_step = 2 * P + T
    cap = options.max_stages or 4 * P
    cap = max(low, min(cap, options.max_arcs // per_step - 1))
    search: list[HorizonStep] = []
    lo, hi, found = low - 1, None, None
    h = low
    while hi is None:
        net, src, snk = time_network(model, h, g)
        value, flow = max_flow(net, src, snk)
        search.append(HorizonStep(horizon=h, robots_through=value))
        if value == N:
            hi, found = h, flow
            break
        lo = h
        if h >= cap or (deadline is not None and time.perf_counter() > deadline):
            break
        h = min(cap, max(h + 1, int(np.ceil(1.25 * h))))
    while hi is not None and hi - lo > 1:
        if deadline is not None and time.perf_counter() > deadline:
            break
        mid = (lo + hi) // 2
        net, src, snk = time_network(model, mid, g)
        value, flow = max_flow(net, src, snk)
        search.append(HorizonStep(horizon=mid, robots_through=value))
        if value == N:
            hi, found = mid, flow
        else:
            lo = mid
    stats = HorizonSearchStats(
        distance_bound=low,
        steps=tuple(search),
        cap=cap,
        seconds=time.perf_counter() - t0,
        makespan_optimal=hi is not None and hi - lo == 1,
    )
    return _HorizonSearch(stats, hi, found)


def _plan_time_expanded(
    model: TeamModel,
    g: Goals,
    options: TapfOptions,
    stats: TapfStats,
    t_start: float,
    deadline: float | None,
) -> Plan:
    N = model.n_robots
    search = _search_horizon(model, g, options, deadline)
    stats = replace(stats, horizon_search=search.stats)
    hi, found = search.hi, search.found
    if found is None or hi is None:
        return Plan(
            PlanStatus.LIMIT,
            f"no plan within a horizon of {search.stats.steps[-1].horizon} steps before the limit",
            "tapf-time-expanded",
            stats=stats,
        )
    net, src, snk = time_network(model, hi, g)
    res = min_cost_flow(net, src, snk, N, deadline=deadline)
    cost = None
    if res.finished and res.value == N:
        flow, status, method = res.flow, PlanStatus.OPTIMAL, "tapf-time-expanded/min-cost-flow"
        cost = float(res.cost)
    else:
        flow, status, method = found, PlanStatus.FEASIBLE, "tapf-time-expanded/max-flow"
    runs = time_runs(model, flow, hi)
    stats = replace(
        stats,
        network=FlowNetworkSize(nodes=net.n_nodes, arcs=net.n_arcs),
        flow=_flow_stats(net, res),
        horizon=hi,
        cost=cost,
        solve_seconds=time.perf_counter() - t_start,
    )
    opt = search.stats.makespan_optimal
    msg = (
        f"{'cheapest ' if status == PlanStatus.OPTIMAL else ''}collision-free plan for {N} "
        f"robots in {hi} steps{' (the shortest possible)' if opt else ''}"
    )
    return _finish(model, runs, g, options, stats, method, status, msg, t_start)
