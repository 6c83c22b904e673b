"""Temporal missions (LTL, regular expressions, Büchi automata) on the team net.

* :func:`plan_ltl_petri` (:mod:`~petriplan.planners.temporal.petri`): the Petri-net planner:
  stage MILPs along accepting runs (:mod:`~petriplan.planners.temporal.stages`), the exact
  quotient check, and the net-times-automaton MILP (:mod:`~petriplan.planners.temporal.composed`);
* :func:`plan_product` (:mod:`~petriplan.planners.temporal.product`): the classical
  transition-system x Büchi product, the baseline;
* :mod:`~petriplan.planners.temporal.prepare` and :mod:`~petriplan.planners.temporal.common`:
  the automaton over the team's letters, plan words, suffix cycles, the quotient;
* :mod:`~petriplan.planners.temporal.options`: the Petri-net planner's options and choices;
* :mod:`~petriplan.planners.temporal.stats`: the plans' statistics (:class:`PetriStats`,
  :class:`ProductStats`).
"""

from petriplan.planners.temporal.common import SUFFIXES, LtlPlan, Suffix, TeamLetters, team_letters
from petriplan.planners.temporal.options import (
    COLLISIONS,
    METHODS,
    Collisions,
    LtlPetriOptions,
    Method,
)
from petriplan.planners.temporal.petri import plan_ltl_petri
from petriplan.planners.temporal.product import (
    PRODUCT_COLLISIONS,
    ProductCollisions,
    ProductOptions,
    plan_product,
)
from petriplan.planners.temporal.stats import (
    PROOFS,
    AutomatonSize,
    Cycle,
    HorizonSearch,
    ObjectiveWeights,
    PetriStats,
    ProductSize,
    ProductStats,
    ProductTimes,
    Proof,
    QuotientSize,
    StageSearch,
    TemporalStats,
)

__all__ = [
    "COLLISIONS",
    "AutomatonSize",
    "Collisions",
    "Cycle",
    "HorizonSearch",
    "LtlPetriOptions",
    "LtlPlan",
    "METHODS",
    "Method",
    "ObjectiveWeights",
    "PROOFS",
    "PRODUCT_COLLISIONS",
    "PetriStats",
    "ProductCollisions",
    "ProductOptions",
    "ProductSize",
    "ProductStats",
    "ProductTimes",
    "Proof",
    "QuotientSize",
    "SUFFIXES",
    "StageSearch",
    "Suffix",
    "TeamLetters",
    "TemporalStats",
    "plan_ltl_petri",
    "plan_product",
    "team_letters",
]
