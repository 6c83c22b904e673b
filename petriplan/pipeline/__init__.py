"""End-to-end runs, each checked by the verifier before it reports a success.

* :func:`plan_mission` (:mod:`~petriplan.pipeline.boolean`): a Boolean mission, scenario to
  verified paths;
* :func:`plan_temporal` (:mod:`~petriplan.pipeline.temporal`): LTL, regular expressions and
  Büchi automata, scenario to verified timed paths;
* :func:`fly_mission` (:mod:`~petriplan.pipeline.flight`): a 3D plan flown by simulated
  Crazyflie 2.0 drones;
* :func:`run_mission` (:mod:`~petriplan.pipeline.mission`): a plan flown through cflib over CRTP.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

#: public name -> the module that defines it (loaded on first use: a Boolean plan does not
#: import the temporal, flight and CRTP runs)
_EXPORTS = {
    "CrtpMission": "petriplan.pipeline.mission",
    "FlightOptions": "petriplan.pipeline.flight",
    "FlightResult": "petriplan.pipeline.flight",
    "LtlMissionResult": "petriplan.pipeline.temporal",
    "MissionResult": "petriplan.pipeline.boolean",
    "fly_mission": "petriplan.pipeline.flight",
    "plan_mission": "petriplan.pipeline.boolean",
    "plan_temporal": "petriplan.pipeline.temporal",
    "planning_scenario": "petriplan.pipeline.boolean",
    "run_mission": "petriplan.pipeline.mission",
}

__all__ = [
    "CrtpMission",
    "FlightOptions",
    "FlightResult",
    "LtlMissionResult",
    "MissionResult",
    "fly_mission",
    "plan_mission",
    "plan_temporal",
    "planning_scenario",
    "run_mission",
]

if TYPE_CHECKING:
    from petriplan.pipeline.boolean import MissionResult, plan_mission, planning_scenario
    from petriplan.pipeline.flight import FlightOptions, FlightResult, fly_mission
    from petriplan.pipeline.mission import CrtpMission, run_mission
    from petriplan.pipeline.temporal import LtlMissionResult, plan_temporal


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'petriplan.pipeline' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
