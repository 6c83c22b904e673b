"""Boolean missions on the team net.

* :func:`plan_boolean` (:mod:`~petriplan.planners.boolean.planner`): the seed's MILP
  (:mod:`~petriplan.planners.boolean.milp`) over a horizon search, with the LP relaxation's
  walks (:mod:`~petriplan.planners.boolean.relax`) and greedy walks
  (:mod:`~petriplan.planners.boolean.greedy`) as incumbents; its options
  (:class:`BooleanOptions`, the :data:`Formulation` of the MILP) are in
  :mod:`~petriplan.planners.boolean.options`;
* :func:`plan_boolean_hard` (:mod:`~petriplan.planners.boolean.hard`): plans of stages with
  hard collision avoidance (at most one robot a cell, no swaps);
* :mod:`~petriplan.planners.boolean.prepare`: what both do before their first solve (clause
  form, trivial cases, :func:`horizon_bounds`);
* :mod:`~petriplan.planners.boolean.stats`: their plans' statistics (:class:`BooleanStats`,
  :class:`HardStats`).
"""

from petriplan.planners.boolean.hard import HardOptions, StageRuns, plan_boolean_hard
from petriplan.planners.boolean.milp import BooleanLayout, build_boolean_milp
from petriplan.planners.boolean.options import FORMULATIONS, BooleanOptions, Formulation
from petriplan.planners.boolean.planner import plan_boolean
from petriplan.planners.boolean.prepare import HorizonBounds, horizon_bounds
from petriplan.planners.boolean.stats import (
    BooleanSearch,
    BooleanStats,
    HardSearch,
    HardStats,
    MissionSize,
    Weights,
)

__all__ = [
    "FORMULATIONS",
    "BooleanLayout",
    "BooleanOptions",
    "BooleanSearch",
    "BooleanStats",
    "Formulation",
    "HardOptions",
    "HardSearch",
    "HardStats",
    "HorizonBounds",
    "MissionSize",
    "StageRuns",
    "Weights",
    "build_boolean_milp",
    "horizon_bounds",
    "plan_boolean",
    "plan_boolean_hard",
]
