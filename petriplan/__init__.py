"""petriplan: mission planning for robot teams on Petri-net models.

The road, one subpackage a stage (``docs/architecture.md``)::

    scenario --decompose()--> cells --team_model()--> TeamModel
    --plan_boolean() / plan_ltl_petri()--> Plan --paths--> trajectories --verify--> Verdict

The most used names are importable from here; they are loaded on first use, so that
``import petriplan`` stays cheap::

    >>> import petriplan
    >>> scenario = petriplan.load_scenario("examples/seed.yaml")  # doctest: +SKIP
    >>> result = petriplan.plan_mission(scenario)                 # doctest: +SKIP
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

#: public name -> the subpackage that defines it
_EXPORTS = {
    "load_scenario": "petriplan.scenario",
    "scenario_from_dict": "petriplan.scenario",
    "Scenario": "petriplan.scenario",
    "Scenario3D": "petriplan.scenario",
    "decompose": "petriplan.geometry",
    "team_model": "petriplan.petri",
    "TeamModel": "petriplan.petri",
    "parse": "petriplan.spec",
    "Plan": "petriplan.planners",
    "PlanStatus": "petriplan.planners",
    "plan_mission": "petriplan.pipeline",
    "plan_temporal": "petriplan.pipeline",
    "fly_mission": "petriplan.pipeline",
    "verify_paths": "petriplan.verify",
    "verify_timed": "petriplan.verify",
}

__all__ = [
    "__version__",
    "Plan",
    "PlanStatus",
    "Scenario",
    "Scenario3D",
    "TeamModel",
    "decompose",
    "fly_mission",
    "load_scenario",
    "parse",
    "plan_mission",
    "plan_temporal",
    "scenario_from_dict",
    "team_model",
    "verify_paths",
    "verify_timed",
]

if TYPE_CHECKING:
    from petriplan.geometry import decompose
    from petriplan.petri import TeamModel, team_model
    from petriplan.pipeline import fly_mission, plan_mission, plan_temporal
    from petriplan.planners import Plan, PlanStatus
    from petriplan.scenario import Scenario, Scenario3D, load_scenario, scenario_from_dict
    from petriplan.spec import parse
    from petriplan.verify import verify_paths, verify_timed


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'petriplan' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
