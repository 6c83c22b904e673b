"""Boolean missions on the team net.

* :func:`plan_boolean` (:mod:`~petriplan.planners.boolean.planner`): the seed's MILP
  (:mod:`~petriplan.planners.boolean.milp`) over a horizon search, with the LP relaxation's
  walks (:mod:`~petriplan.planners.boolean.relax`) and greedy walks
  (:mod:`~petriplan.planners.boolean.greedy`) as incumbents;
* :func:`plan_boolean_hard` (:mod:`~petriplan.planners.boolean.hard`): plans of stages with
  hard collision avoidance (at most one robot a cell, no swaps).
"""

from petriplan.planners.boolean.hard import HardOptions, StageRuns, plan_boolean_hard
from petriplan.planners.boolean.milp import FORMULATIONS, BooleanLayout, build_boolean_milp
from petriplan.planners.boolean.planner import BooleanOptions, horizon_bounds, plan_boolean

__all__ = [
    "FORMULATIONS",
    "BooleanLayout",
    "BooleanOptions",
    "HardOptions",
    "StageRuns",
    "build_boolean_milp",
    "horizon_bounds",
    "plan_boolean",
    "plan_boolean_hard",
]
