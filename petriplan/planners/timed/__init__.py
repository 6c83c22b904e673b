"""The MITL planner: time-bounded missions on a time-expanded network of the team's cells.

:func:`~petriplan.planners.timed.planner.plan_timed` plans a MITL formula
(:mod:`petriplan.spec.mitl`) as one MILP on a grid of step ``dt``: the robots' moves through
the cells' centroids and shared-edge midpoints (:mod:`~petriplan.planners.timed.model`), the
formula's rows (:mod:`~petriplan.planners.timed.encode`), and the flows split into timed
moves (:mod:`~petriplan.planners.timed.motion`).  Exact on its grid and sound in continuous
time (docs/mitl.md).
"""

from petriplan.planners.timed.model import TimedTeam, timed_team
from petriplan.planners.timed.options import (
    DEFAULT_MAX_STEPS,
    DEFAULT_MAX_VARIABLES,
    TimedMove,
    TimedOptions,
    TimedPlan,
    TimedStats,
)
from petriplan.planners.timed.planner import default_dt, finite_horizon, plan_timed

__all__ = [
    "DEFAULT_MAX_STEPS",
    "DEFAULT_MAX_VARIABLES",
    "TimedMove",
    "TimedOptions",
    "TimedPlan",
    "TimedStats",
    "TimedTeam",
    "default_dt",
    "finite_horizon",
    "plan_timed",
    "timed_team",
]
