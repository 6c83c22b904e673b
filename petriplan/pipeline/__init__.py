"""End-to-end runs, each checked by the verifier before it reports a success.

* :func:`plan_mission` (:mod:`~petriplan.pipeline.boolean`): a Boolean mission, scenario to
  verified paths;
* :func:`plan_temporal` (:mod:`~petriplan.pipeline.temporal`): LTL, regular expressions and
  Büchi automata, scenario to verified timed paths;
* :func:`fly_mission` (:mod:`~petriplan.pipeline.flight`): a 3D plan flown by simulated
  Crazyflie 2.0 drones;
* :func:`run_mission` (:mod:`~petriplan.pipeline.mission`): a plan flown through cflib over CRTP.
"""

from petriplan.pipeline.boolean import MissionResult, plan_mission, planning_scenario
from petriplan.pipeline.flight import FlightOptions, FlightResult, fly_mission
from petriplan.pipeline.mission import CrtpMission, run_mission
from petriplan.pipeline.temporal import LtlMissionResult, plan_temporal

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
