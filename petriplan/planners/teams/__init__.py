"""Large teams: anonymous and Boolean goals with hard collision avoidance as min-cost flows.

:func:`plan_tapf` (:mod:`~petriplan.planners.teams.tapf`) over the stage-expanded and
time-expanded flow networks of :mod:`~petriplan.planners.teams.network`; its plans' statistics
are :class:`TapfStats` (:mod:`~petriplan.planners.teams.stats`).
"""

from petriplan.planners.teams.stats import (
    FinalCellsStats,
    FlowNetworkSize,
    HorizonSearchStats,
    HorizonStep,
    MinCostFlowStats,
    StageLpStats,
    StageOneStats,
    StageSearchStats,
    StageStep,
    TapfGoalKind,
    TapfStats,
)
from petriplan.planners.teams.tapf import METHODS, SOLVERS, TapfOptions, plan_tapf

__all__ = [
    "METHODS",
    "SOLVERS",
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
    "TapfOptions",
    "TapfStats",
    "plan_tapf",
]
