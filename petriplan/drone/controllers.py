"""The controllers besides the PID that ``stabilizer.controller`` selects (firmware
``controller.c``: 1 PID, 2 Mellinger, 3 INDI, 4 Brescianini, 5 Lee).

:mod:`petriplan.drone.control` runs its PID every tick and then calls
:func:`other_controllers`, which says, per drone, whether another controller is selected and,
if so, its outputs (thrust [PWM] and the roll, pitch, yaw commands in int16 units, the legacy
control mode the mixer takes).  The registry of run-time parameters includes
:data:`PARAM_SPECS` (their defaults in :data:`DEFAULTS`); this module's kernels read them at
rows ``pbase + i`` of the parameter table, in the order of :data:`PARAM_SPECS`, and keep their
state in rows ``cbase .. cbase + N_MEM - 1`` of the controller memory.

Not yet implemented: every value other than 0 and 1 runs the PID.
"""

from __future__ import annotations

from petriplan.drone.model import jitable
from petriplan.drone.params import ParamSpec

__all__ = ["PARAM_SPECS", "DEFAULTS", "N_MEM", "other_controllers", "reset_controllers"]

#: Run-time parameters of these controllers, in the order the kernels read them.
PARAM_SPECS: tuple[ParamSpec, ...] = ()
#: Their boot values, by full name.
DEFAULTS: dict[str, float] = {}
#: Rows of controller memory reserved for these controllers.
N_MEM = 64


@jitable
def reset_controllers(mask, mem, cbase, roll, pitch, yaw):
    """Re-initialise the state of every controller here where ``mask`` holds (the firmware
    calls the selected controller's init when ``stabilizer.controller`` changes)."""
    return None


@jitable
def other_controllers(
    tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp, ctrl, pbase, cbase
):
    """``(selected, thrust, roll_cmd, pitch_cmd, yaw_cmd)`` for controller number ``ctrl``.

    Arguments are :func:`petriplan.drone.control.controller_kernel`'s; ``selected`` is False
    (the PID's outputs stand) where ``ctrl`` is not a controller of this module.
    """
    selected = ctrl < 0.0
    zero = px * 0.0
    return selected, zero, zero, zero, zero
