"""Firmware behaviour of a simulated Crazyflie, around the drone package's controller.

Modules: :mod:`~petriplan.crtp.firmware.commander` (setpoint priorities, level-out),
:mod:`~petriplan.crtp.firmware.supervisor` (state machine, watchdog, info bits),
:mod:`~petriplan.crtp.firmware.planner` (smooth polynomial references),
:mod:`~petriplan.crtp.firmware.high_level` (high-level commander),
:mod:`~petriplan.crtp.firmware.vehicle` (:class:`VirtualCrazyflie`, one drone's firmware and
its parameter and log tables).  Nothing here knows of packets or sockets.
"""

from petriplan.crtp.firmware.commander import Commander, Priority, level_out_setpoint
from petriplan.crtp.firmware.high_level import HighLevelCommander
from petriplan.crtp.firmware.planner import Planner, PlannerState, Poly4D, encode_poly4d
from petriplan.crtp.firmware.supervisor import (
    InfoBit,
    Supervisor,
    SupervisorState,
    WatchdogTimeouts,
)
from petriplan.crtp.firmware.vehicle import CONTROL_STEP_MS, DECKS, LogEntry, VirtualCrazyflie

__all__ = [
    "Commander",
    "Priority",
    "level_out_setpoint",
    "HighLevelCommander",
    "Planner",
    "PlannerState",
    "Poly4D",
    "encode_poly4d",
    "Supervisor",
    "SupervisorState",
    "InfoBit",
    "WatchdogTimeouts",
    "VirtualCrazyflie",
    "LogEntry",
    "CONTROL_STEP_MS",
    "DECKS",
]
