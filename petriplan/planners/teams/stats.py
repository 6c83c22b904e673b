"""The statistics of large-team plans (:func:`~petriplan.planners.teams.plan_tapf`), as plan
files write them.

:class:`TapfStats` extends :class:`~petriplan.planners.result.PlanStats` (the net's size, the
solve time, the moves and the makespan, the planner's time and memory) with one block a phase
of the planner: the final cells of overlapping goal clauses (:class:`FinalCellsStats`), Stage I
(:class:`StageOneStats`), the search over the number of stages (:class:`StageSearchStats`) or
over the horizon (:class:`HorizonSearchStats`), the size of the flow network solved
(:class:`FlowNetworkSize`) and its solve (:class:`MinCostFlowStats`, or :class:`StageLpStats`
for the Petri-net LP on HiGHS).  :func:`petriplan.io.plan_json.stats_document` writes them as
the plan file's ``stats``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from petriplan.planners.result import Collisions, PlanStats, flat
from petriplan.solve.problem import MilpSize, MilpStatus

__all__ = [
    "FinalCellsStats",
    "FlowNetworkSize",
    "HorizonSearchStats",
    "HorizonStep",
    "MinCostFlowStats",
    "StageLpStats",
    "StageOneStats",
    "StageSearchStats",
    "StageStep",
    "TapfGoalKind",
    "TapfStats",
]

#: how the goals were given: one distinct cell a robot, or goal clauses (cell sets)
TapfGoalKind = Literal["anonymous", "clauses"]

#: the solver named by :class:`MinCostFlowStats`
MIN_COST_FLOW = "min-cost flow (primal-dual, network)"
#: the solver named by :class:`StageLpStats`
STAGE_LP = "HiGHS LP (Petri-net form)"


@dataclass(frozen=True, kw_only=True)
class FinalCellsStats:
    """The MILP choosing the final cells of overlapping goal clauses (``stage_one_milp``).

    Parameters
    ----------
    status : MilpStatus
        How its solve ended.
    seconds : float
        Its solve time (the LP relaxation included).
    settled_by : str
        ``"LP relaxation (integral final marking)"`` when the relaxation's final marking was
        integral, else ``"MILP (integer final marking)"``.
    size : MilpSize
        Its size (written in the block's place: ``variables``, ...).
    """

    status: MilpStatus
    seconds: float
    settled_by: str
    size: MilpSize | None = flat()


@dataclass(frozen=True, kw_only=True)
class StageOneStats:
    """Stage I (``stage_one``): the congestion bound found by maximum flows.

    Parameters
    ----------
    congestion_bound : int, optional
        The smallest cell capacity with which every robot reaches the goals in one stage (a
        lower bound on the number of stages); None when no capacity suffices (no plan).
    max_flows : int
        The maximum flows solved to find it.
    seconds : float
        Their time.
    """

    congestion_bound: int | None
    max_flows: int
    seconds: float


@dataclass(frozen=True, kw_only=True)
class StageStep:
    """One maximum flow of the stage search: the number of stages and the robots it carried
    to the goals."""

    stages: int
    robots_through: int


@dataclass(frozen=True, kw_only=True)
class StageSearchStats:
    """The search over the number of stages (``stage_search``).

    Parameters
    ----------
    steps : tuple of StageStep
        Every maximum flow, in order.
    seconds : float
        The search's time.
    cap : int
        The most stages it could try (``max_stages``, or the memory guard).
    fewest_stages_proven : bool
        Whether one stage fewer was shown to carry too few robots (the plan has the fewest
        stages possible).
    """

    steps: tuple[StageStep, ...]
    seconds: float
    cap: int
    fewest_stages_proven: bool


@dataclass(frozen=True, kw_only=True)
class HorizonStep:
    """One maximum flow of the horizon search: the horizon (unit steps) and the robots it
    carried to the goals."""

    horizon: int
    robots_through: int


@dataclass(frozen=True, kw_only=True)
class HorizonSearchStats:
    """The search over the horizon of the time-expanded network (``horizon_search``).

    Parameters
    ----------
    distance_bound : int
        The lower bound it started from (the farthest robot's distance to the goals).
    steps : tuple of HorizonStep
        Every maximum flow, in order.
    cap : int
        The largest horizon it could try (``max_stages``, or the memory guard).
    seconds : float
        The search's time.
    makespan_optimal : bool
        Whether one step fewer was shown to carry too few robots (the plan's horizon is the
        shortest possible).
    """

    distance_bound: int
    steps: tuple[HorizonStep, ...]
    cap: int
    seconds: float
    makespan_optimal: bool


@dataclass(frozen=True, kw_only=True)
class FlowNetworkSize:
    """The flow network of the plan's last solve (``network``): its nodes and arcs."""

    nodes: int
    arcs: int


@dataclass(frozen=True, kw_only=True)
class MinCostFlowStats:
    """A min-cost flow solve (``stage_two``, or ``flow`` for the time-expanded network).

    Parameters
    ----------
    solver : str
        ``"min-cost flow (primal-dual, network)"``.
    phases : int
        The primal-dual phases (shortest-path rounds) it took.
    seconds : float
        Its time.
    complete : bool
        Whether it finished (met the demand, or proved no more flow reaches the sink) before
        the time limit.
    optimality_certified : bool
        Whether the flow was checked optimal against its dual certificate (reduced costs).
    """

    solver: str = MIN_COST_FLOW
    phases: int
    seconds: float
    complete: bool
    optimality_certified: bool


@dataclass(frozen=True, kw_only=True)
class StageLpStats:
    """Stage II as the Petri-net LP on HiGHS (``stage_two`` with ``solver="highs"``).

    Parameters
    ----------
    solver : str
        ``"HiGHS LP (Petri-net form)"``.
    status : MilpStatus
        How the LP's solve ended.
    seconds : float
        The time of Stage II (building the network and the LP, and the solve).
    size : MilpSize
        The LP's size (written in the block's place: ``variables``, ...).
    max_fractionality : float, optional
        The largest distance of a firing count from an integer at the LP's optimum (0 by total
        unimodularity); only when the LP was solved to optimality.
    """

    solver: str = STAGE_LP
    status: MilpStatus
    seconds: float
    size: MilpSize | None = flat()
    max_fractionality: float | None = None


@dataclass(frozen=True, kw_only=True)
class TapfStats(PlanStats):
    """The statistics of :func:`~petriplan.planners.teams.plan_tapf`.

    The base blocks: ``net`` (places, transitions, robots), ``solve_seconds`` (the planner's
    time up to the plan's runs, before retiming and checking), ``metrics`` (``moves``: robots'
    moves between cells; ``makespan``: unit steps of the returned plan), ``seconds`` (the whole
    planner) and ``peak_memory_mb``.  Each block below is there when its phase ran.

    Parameters
    ----------
    collisions : str
        ``"hard"``: at most one robot a cell, no swaps.
    goals : {"anonymous", "clauses"}
        How the goals were given.
    clauses : int, optional
        The number of goal clauses.
    clause_structure : str, optional
        How the clauses were planned: disjoint (a network), or overlapping (the final cells
        chosen first; a disjoint restriction when that choice stopped).
    stage_one_milp : FinalCellsStats, optional
        The choice of the final cells of overlapping clauses.
    stage_one : StageOneStats, optional
        Stage I (``method="stages"``).
    stage_search : StageSearchStats, optional
        The search over the number of stages.
    stages : int, optional
        The plan's number of stages.
    horizon_search : HorizonSearchStats, optional
        The search over the horizon (``method="time-expanded"``).
    network : FlowNetworkSize, optional
        The network of the plan's min-cost flow.
    stage_two : MinCostFlowStats or StageLpStats, optional
        Stage II's solve.
    flow : MinCostFlowStats, optional
        The min-cost flow on the time-expanded network.
    horizon : int, optional
        The time-expanded plan's horizon (unit steps, before retiming).
    cost : float, optional
        The cheapest flow's cost (the plan's objective), when the solver finished.
    lp_integral : bool, optional
        Whether Stage II's LP optimum was integral (always, by total unimodularity).
    synchronisations : int, optional
        The stages with a move (synchronisations when executed stage by stage).
    dropped_firings : int, optional
        Firings of a stage that moved no robot (cancelling flows), dropped from the runs.
    stage_ends : tuple of int, optional
        The step at which every stage ends, when the plan is not retimed.
    makespan_before_retiming : int, optional
        The makespan of the stage-by-stage (or time-expanded) schedule.
    retimed : bool, optional
        Whether every move was retimed as early as the cell orders allow.
    following : bool, optional
        Whether the retimed plan lets a robot enter a cell in the step its occupant leaves.
    check_seconds : float, optional
        The time of the conflict check of the runs.
    verified : bool, optional
        Whether the runs passed that check (always, for a returned plan).
    """

    collisions: Collisions = "hard"
    goals: TapfGoalKind
    clauses: int | None = None
    clause_structure: str | None = None
    stage_one_milp: FinalCellsStats | None = None
    stage_one: StageOneStats | None = None
    stage_search: StageSearchStats | None = None
    stages: int | None = None
    horizon_search: HorizonSearchStats | None = None
    network: FlowNetworkSize | None = None
    stage_two: MinCostFlowStats | StageLpStats | None = None
    flow: MinCostFlowStats | None = None
    horizon: int | None = None
    cost: float | None = None
    lp_integral: bool | None = None
    synchronisations: int | None = None
    dropped_firings: int | None = None
    stage_ends: tuple[int, ...] | None = None
    makespan_before_retiming: int | None = None
    retimed: bool | None = None
    following: bool | None = None
    check_seconds: float | None = None
    verified: bool | None = None
