"""Planners: from a team model and a specification to a :class:`~petriplan.planners.result.Plan`.

* :mod:`~petriplan.planners.boolean`: Boolean missions (soft and hard collisions);
* :mod:`~petriplan.planners.temporal`: LTL, regular expressions, Büchi automata;
* :mod:`~petriplan.planners.teams`: large teams as min-cost flows;
* :mod:`~petriplan.planners.result`: the result types they all return.
"""

from petriplan.planners.result import (
    Attempt,
    AttemptKind,
    AttemptStatus,
    NetSize,
    Plan,
    PlanMetrics,
    PlanStats,
    PlanStatus,
)

__all__ = [
    "Attempt",
    "AttemptKind",
    "AttemptStatus",
    "NetSize",
    "Plan",
    "PlanMetrics",
    "PlanStats",
    "PlanStatus",
]
