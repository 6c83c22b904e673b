"""Temporal missions (LTL, regular expressions, Büchi automata) on the team net.

* :func:`plan_ltl_petri` (:mod:`~petriplan.planners.temporal.petri`): the Petri-net planner:
  stage MILPs along accepting runs (:mod:`~petriplan.planners.temporal.stages`), the exact
  quotient check, and the net-times-automaton MILP (:mod:`~petriplan.planners.temporal.composed`);
* :func:`plan_product` (:mod:`~petriplan.planners.temporal.product`): the classical
  transition-system x Büchi product, the baseline;
* :mod:`~petriplan.planners.temporal.prepare` and :mod:`~petriplan.planners.temporal.common`:
  the automaton over the team's letters, plan words, suffix cycles, the quotient.
"""

from petriplan.planners.temporal.common import LtlPlan, TeamLetters, team_letters
from petriplan.planners.temporal.petri import LtlPetriOptions, plan_ltl_petri
from petriplan.planners.temporal.product import ProductOptions, plan_product

__all__ = [
    "LtlPetriOptions",
    "LtlPlan",
    "ProductOptions",
    "TeamLetters",
    "plan_ltl_petri",
    "plan_product",
    "team_letters",
]
