"""The statistics of Boolean plans (soft and hard collisions), as plan files write them.

Both planners start from the model's and the mission's sizes (:class:`MissionSize`, made by
:func:`~petriplan.planners.boolean.prepare.prepare_mission`) and add what their search did:
:class:`BooleanStats` for :func:`~petriplan.planners.boolean.plan_boolean` (a horizon search
with the horizon-free relaxation), :class:`HardStats` for
:func:`~petriplan.planners.boolean.plan_boolean_hard` (a search over numbers of stages).
:func:`petriplan.io.plan_json.stats_document` writes them as the plan file's ``stats``.
"""

from __future__ import annotations

from dataclasses import dataclass

from petriplan.planners.result import Attempt, PlanStats, flat, renamed
from petriplan.solve.problem import MilpSize

__all__ = ["BooleanSearch", "BooleanStats", "HardSearch", "HardStats", "MissionSize", "Weights"]


@dataclass(frozen=True)
class MissionSize:
    """The mission's clause form.

    Parameters
    ----------
    clauses : int
        Clauses of the mission's clause form.
    auxiliary_variables : int, optional
        Auxiliary Boolean variables of the clause form (soft collisions).
    cnf : bool, optional
        Whether the mission was in conjunctive normal form already (soft collisions).
    collisions : str, optional
        ``"hard"`` for the hard planner.
    """

    clauses: int
    auxiliary_variables: int | None = None
    cnf: bool | None = None
    collisions: str | None = None


@dataclass(frozen=True)
class Weights:
    """The objective's weights and the MILP's formulation (plan files write ``lambda``)."""

    lam: float = renamed("lambda")
    mu: float | None = None
    formulation: str | None = None


@dataclass(frozen=True)
class BooleanSearch:
    """The horizon search of :func:`~petriplan.planners.boolean.plan_boolean`.

    Parameters
    ----------
    k_lower, k_star : int
        The proven lower bound on the horizon, and the horizon that provably suffices.
    attempts : tuple of Attempt
        Every solve, in order.
    k_cap : int, optional
        The largest horizon the search may try (``k_star`` or ``k_max``).
    lower_bound : float, optional
        The relaxation's bound on every plan's objective.
    optimal_for_every_k : bool, optional
        Whether the plan meets that bound (no horizon does better).
    refinement_stopped_by_budget : bool, optional
        Whether the time budget stopped the search for a better horizon.
    total_seconds : float, optional
        The planner's time up to the plan.
    relaxation : MilpSize, optional
        The size of the horizon-free relaxation whose walks are the plan.
    """

    k_lower: int
    k_star: int
    attempts: tuple[Attempt, ...]
    k_cap: int | None = None
    lower_bound: float | None = None
    optimal_for_every_k: bool | None = None
    refinement_stopped_by_budget: bool | None = None
    total_seconds: float | None = None
    relaxation: MilpSize | None = None


@dataclass(frozen=True, kw_only=True)
class BooleanStats(PlanStats):
    """What :func:`~petriplan.planners.boolean.plan_boolean` reports (besides the
    :class:`~petriplan.planners.result.PlanStats` blocks).

    Parameters
    ----------
    mission : MissionSize
        The mission's clause form.
    mip_gap : float, optional
        The plan's relative gap to the best bound.
    nodes : int, optional
        Branch-and-bound nodes of the plan's solve.
    lp_seconds : float, optional
        Time in the LP relaxation of the plan's solve.
    weights : Weights, optional
        The objective's weights and the formulation.
    search : BooleanSearch, optional
        The horizon search.
    """

    mission: MissionSize | None = flat()
    mip_gap: float | None = None
    nodes: int | None = None
    lp_seconds: float | None = None
    weights: Weights | None = flat()
    search: BooleanSearch | None = None


@dataclass(frozen=True)
class HardSearch:
    """The stage search of :func:`~petriplan.planners.boolean.plan_boolean_hard`.

    Parameters
    ----------
    attempts : tuple of Attempt
        Every solve (the relaxation, then one per number of stages tried).
    stage_cap : int
        The most stages the search may try.
    relaxation_bound : float, optional
        The stage-free relaxation's bound on the objective.
    total_seconds : float
        The planner's time up to the end of the search.
    """

    attempts: tuple[Attempt, ...]
    stage_cap: int
    relaxation_bound: float | None
    total_seconds: float


@dataclass(frozen=True, kw_only=True)
class HardStats(PlanStats):
    """What :func:`~petriplan.planners.boolean.plan_boolean_hard` reports (besides the
    :class:`~petriplan.planners.result.PlanStats` blocks; ``metrics.makespan`` is the plan's
    unit steps).

    Parameters
    ----------
    mission : MissionSize
        The mission's clause form.
    stages : int, optional
        The plan's stages.
    synchronisations : int, optional
        Stages with a move (the synchronisations when executed stage by stage).
    stages_minimal : bool, optional
        Whether fewer stages were proven infeasible.
    makespan_by_stages : int, optional
        Unit steps of the stages before retiming.
    retimed, following : bool, optional
        Whether the runs were retimed, and with robots following each other in one step.
    dropped_firings : int, optional
        Firings that moved no robot and were dropped.
    mip_gap : float, optional
        The plan's relative gap to the best bound.
    search : HardSearch, optional
        The stage search.
    attempts : tuple of Attempt, optional
        The relaxation's solve, when it proved the mission infeasible (there is no search).
    stage_ends : tuple of int, optional
        The unit step at which every stage ends (plans not retimed).
    """

    mission: MissionSize | None = flat()
    stages: int | None = None
    synchronisations: int | None = None
    stages_minimal: bool | None = None
    makespan_by_stages: int | None = None
    retimed: bool | None = None
    following: bool | None = None
    dropped_firings: int | None = None
    mip_gap: float | None = None
    search: HardSearch | None = None
    attempts: tuple[Attempt, ...] | None = None
    stage_ends: tuple[int, ...] | None = None
