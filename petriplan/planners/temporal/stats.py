"""The statistics of temporal plans (LTL, regular expressions, Büchi automata), as plan files
write them.

Both planners report the team net (:class:`~petriplan.planners.result.NetSize`), the mission's
automaton (:class:`AutomatonSize`), how collisions are treated and, for a plan ending in a
suffix cycle, the cycle (:class:`Cycle`): the blocks of :class:`TemporalStats`.
:class:`PetriStats` adds what :func:`~petriplan.planners.temporal.plan_ltl_petri` did (the stage
search, the quotient, the horizon search, the proof of infeasibility, every attempt);
:class:`ProductStats` what :func:`~petriplan.planners.temporal.plan_product` built (the team
system and the product, their times, the memory they took).
:func:`petriplan.io.plan_json.stats_document` writes them as the plan file's ``stats``: every
block here is written in its parent's place, under the keys named in its docstring.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal, get_args

from petriplan.errors import InternalError
from petriplan.planners.result import FLATTEN, KEY, Attempt, Plan, PlanStats, flat, renamed

__all__ = [
    "product_stats",
    "PROOFS",
    "AutomatonSize",
    "Cycle",
    "HorizonSearch",
    "ObjectiveWeights",
    "PetriStats",
    "ProductSize",
    "ProductStats",
    "ProductTimes",
    "Proof",
    "QuotientSize",
    "StageSearch",
    "TemporalStats",
]

#: why the Petri-net planner found no plan: "structural" (no accepting run over the letters the
#: team can show), "quotient" (the exact quotient check), "horizon" (none within the largest
#: horizon tried: not a proof), "none" (the stage method alone found none: not a proof)
Proof = Literal["structural", "quotient", "horizon", "none"]
PROOFS: tuple[Proof, ...] = get_args(Proof)


def _key(name: str) -> Any:
    """A required field that plan files write under ``name``."""
    return field(metadata={KEY: name})


def _block() -> Any:
    """A required block whose fields plan files write in its parent's place."""
    return field(metadata={FLATTEN: True})


@dataclass(frozen=True)
class AutomatonSize:
    """The mission's Büchi automaton.

    Parameters
    ----------
    states, edges : int
        Its states and edges as translated (``automaton_states``, ``automaton_edges``).
    states_used, edge_cubes : int, optional
        The Petri-net planner's: the states of the automaton pruned to what the team can show,
        and the cubes (conjunctions of literals) of its edges' guards
        (``automaton_states_used``, ``automaton_edge_cubes``).
    """

    states: int = _key("automaton_states")
    edges: int = _key("automaton_edges")
    states_used: int | None = renamed("automaton_states_used")
    edge_cubes: int | None = renamed("automaton_edge_cubes")


@dataclass(frozen=True)
class Cycle:
    """The suffix cycle of a plan that does not stop (its prefix's steps and distance are the
    plan's ``k`` and ``metrics.distance``).

    Parameters
    ----------
    steps : int
        Steps of one period (``cycle_steps``).
    distance : float
        Summed weights of the transitions fired in one period (``cycle_distance``).
    """

    steps: int = _key("cycle_steps")
    distance: float = _key("cycle_distance")


@dataclass(frozen=True)
class StageSearch:
    """The stage plan of the Petri-net planner (stage MILPs along an automaton path).

    Parameters
    ----------
    stages : int
        Stages of the plan: edges of its automaton path (``stages``).
    path : tuple of (int, int)
        The automaton path, ``(source state, target state)`` a stage (``stage_path``).
    candidates_tried : int
        Stage MILPs solved over the paths tried (``candidates_tried``).
    """

    stages: int
    path: tuple[tuple[int, int], ...] = _key("stage_path")
    candidates_tried: int = _key("candidates_tried")


@dataclass(frozen=True)
class QuotientSize:
    """The quotient net whose product plan was walked out in the full net.

    Parameters
    ----------
    places : int
        Places of the quotient (connected sets of cells of one letter; ``quotient_places``).
    product_states : int, optional
        States of its product with the automaton (``quotient_product_states``).
    """

    places: int = _key("quotient_places")
    product_states: int | None = renamed("quotient_product_states")


@dataclass(frozen=True)
class HorizonSearch:
    """The horizon search of the composed MILP.

    Parameters
    ----------
    k_lower : int
        The first horizon tried: the bound from hop distances to the regions the automaton
        must see (``k_lower``).
    k_cap : int
        The largest horizon the search may try (``k``, ``k_max`` or the automatic cap;
        ``k_cap``).
    """

    k_lower: int
    k_cap: int


@dataclass(frozen=True)
class ObjectiveWeights:
    """The objective's weights: ``lam`` x distance + ``mu`` x congestion (``lam``, ``mu``)."""

    lam: float
    mu: float


@dataclass(frozen=True, kw_only=True)
class TemporalStats(PlanStats):
    """What both temporal planners report (besides the
    :class:`~petriplan.planners.result.PlanStats` blocks; ``metrics.distance`` and ``k`` are the
    prefix's, the cycle is apart).

    Parameters
    ----------
    automaton : AutomatonSize
        The mission's automaton.
    collisions : str
        How robots may share cells: "soft" or "hard" (the Petri-net planner), "ignore" or
        "avoid" (the product).
    cycle : Cycle, optional
        The plan's suffix cycle, when it ends in one.
    """

    automaton: AutomatonSize = _block()
    collisions: str
    cycle: Cycle | None = flat()


@dataclass(frozen=True, kw_only=True)
class PetriStats(TemporalStats):
    """What :func:`~petriplan.planners.temporal.plan_ltl_petri` reports.

    Parameters
    ----------
    exact_reading : bool
        Whether the automaton is not stutter-invariant, so that every repetition of a letter
        is skipped (the plans read it exactly).
    stage_search : StageSearch, optional
        The stage plan's automaton path and the search for it.
    quotient : QuotientSize, optional
        The quotient whose plan was walked out in the full net.
    horizon : HorizonSearch, optional
        The composed MILP's horizon search.
    mip_gap : float, optional
        The composed plan's relative gap to the best bound.
    weights : ObjectiveWeights, optional
        The objective's weights of a stage or composed plan.
    proof : Proof, optional
        Why there is no plan (see :data:`Proof`).
    attempts : tuple of Attempt
        Every solve, in order (the stage search, the quotient check, the composed MILPs).
    """

    exact_reading: bool
    stage_search: StageSearch | None = flat()
    quotient: QuotientSize | None = flat()
    horizon: HorizonSearch | None = flat()
    mip_gap: float | None = None
    weights: ObjectiveWeights | None = flat()
    proof: Proof | None = None
    attempts: tuple[Attempt, ...] = ()


@dataclass(frozen=True)
class ProductSize:
    """The product the baseline built, as far as it got.

    Parameters
    ----------
    team_states, team_moves : int
        Reachable team states (multisets of cells when symmetric) and team moves
        (``team_states``, ``team_moves``).
    product_states, product_edges : int, optional
        States (team states x automaton states) and edges of the product with the automaton,
        once built (``product_states``, ``product_edges``).
    """

    team_states: int
    team_moves: int
    product_states: int | None = None
    product_edges: int | None = None


@dataclass(frozen=True)
class ProductTimes:
    """Where the baseline's time went: building the team system, its product with the
    automaton, and the search for the cheapest accepting run (``team_seconds``,
    ``product_seconds``, ``search_seconds``)."""

    team_seconds: float
    product_seconds: float
    search_seconds: float


@dataclass(frozen=True, kw_only=True)
class ProductStats(TemporalStats):
    """What :func:`~petriplan.planners.temporal.plan_product` reports.

    Parameters
    ----------
    symmetric : bool
        Whether team states are multisets of cells (identical robots).
    size : ProductSize, optional
        The team system and the product, when the team system was built.
    times : ProductTimes, optional
        Their times, when the search ran to its end.
    memory_mb_estimated : float
        The most memory the search's arrays took (estimated, and at least the growth of the
        process's resident memory).
    lasso_search : str, optional
        Why the search for a cheaper suffix cycle stopped, when a cap stopped it.
    """

    symmetric: bool
    size: ProductSize | None = flat()
    times: ProductTimes | None = flat()
    memory_mb_estimated: float
    lasso_search: str | None = None


def product_stats(plan: Plan) -> ProductStats:
    """The statistics of a plan of :func:`~petriplan.planners.temporal.product.plan_product`.

    Raises
    ------
    InternalError
        When the plan is another planner's.
    """
    if not isinstance(plan.stats, ProductStats):
        raise InternalError(f"a product plan with {type(plan.stats).__name__}")
    return plan.stats
