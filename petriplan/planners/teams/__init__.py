"""Large teams: anonymous and Boolean goals with hard collision avoidance as min-cost flows.

:func:`plan_tapf` (:mod:`~petriplan.planners.teams.tapf`) over the stage-expanded and
time-expanded flow networks of :mod:`~petriplan.planners.teams.network`.
"""

from petriplan.planners.teams.tapf import METHODS, SOLVERS, TapfOptions, plan_tapf

__all__ = ["METHODS", "SOLVERS", "TapfOptions", "plan_tapf"]
