"""Scenarios: the workspace, its obstacles, the named regions and the team's starts.

2D scenarios (:class:`Scenario`, :mod:`~petriplan.scenario.planar`) and 3D ones
(:class:`Scenario3D`, prisms of :mod:`~petriplan.scenario.shapes3d`,
:mod:`~petriplan.scenario.spatial`) share :mod:`~petriplan.scenario.common` and the team's
names and types (:mod:`~petriplan.scenario.team`) and are read by one
:func:`load_scenario` (:mod:`~petriplan.scenario.load`), validated field by field;
:func:`random_scenario` draws random 2D ones for tests and benchmarks.
"""

from petriplan.scenario.common import (
    DECOMPOSITION_METHODS,
    MAX_COORDINATE,
    START_EDGE_BAND,
    DecompositionMethod,
    DecompositionOptions,
    RobotType,
    ScenarioBase,
)
from petriplan.scenario.generate import random_free_points, random_scenario
from petriplan.scenario.load import AnyScenario, load_scenario, scenario_from_dict
from petriplan.scenario.planar import Scenario
from petriplan.scenario.shapes3d import Prism, prism_box
from petriplan.scenario.spatial import CRAZYFLIE_RADIUS_M, DEFAULT_MARGIN_M, Scenario3D
from petriplan.scenario.team import DEFAULT_TYPE, ZONE_PREFIX, LowObstacle

__all__ = [
    "CRAZYFLIE_RADIUS_M",
    "DECOMPOSITION_METHODS",
    "DEFAULT_MARGIN_M",
    "DEFAULT_TYPE",
    "MAX_COORDINATE",
    "START_EDGE_BAND",
    "ZONE_PREFIX",
    "AnyScenario",
    "DecompositionMethod",
    "DecompositionOptions",
    "LowObstacle",
    "Prism",
    "RobotType",
    "Scenario",
    "Scenario3D",
    "ScenarioBase",
    "load_scenario",
    "prism_box",
    "random_free_points",
    "random_scenario",
    "scenario_from_dict",
]
