"""The controllers besides the PID that ``stabilizer.controller`` selects (firmware
``controller.c``: 1 PID, 2 Mellinger, 3 INDI, 4 Brescianini, 5 Lee).

:mod:`petriplan.drone.control` runs its PID every tick and then calls
:func:`other_controllers`, which says, per drone, whether another controller is selected and,
if so, its outputs (thrust [PWM] and the roll, pitch, yaw commands in int16 units, the legacy
control mode the mixer takes).  The registry of run-time parameters includes
:data:`PARAM_SPECS` (their defaults in :data:`DEFAULTS`); this module's kernels read them at
rows ``pbase + i`` of the parameter table, in the order of :data:`PARAM_SPECS`, and keep their
state in rows ``cbase .. cbase + N_MEM - 1`` of the controller memory.

Simulated: 2 Mellinger (:mod:`petriplan.drone.mellinger`).  Every other value (0 auto, 1
PID, and the not simulated 4 Brescianini and 5 Lee) runs the PID.

Like the firmware, which keeps the last ``control_t`` between executions, a newly selected
controller's outputs take over at its first execution (the next 500 Hz tick); until then
the PID's held outputs stand.
"""

from __future__ import annotations

from petriplan.drone.mellinger import (
    M_OUT_PITCH,
    M_OUT_ROLL,
    M_OUT_THRUST,
    M_OUT_YAW,
    MELLINGER_DEFAULTS,
    MELLINGER_SPECS,
    N_MELLINGER_MEM,
    mellinger_reset,
    mellinger_step,
)
from petriplan.drone.model import any_true, jitable, select
from petriplan.drone.params import ParamSpec

__all__ = [
    "PARAM_SPECS",
    "DEFAULTS",
    "N_MEM",
    "M_ACC",
    "M_ACC_VALID",
    "CONTROLLER_MELLINGER",
    "other_controllers",
    "reset_controllers",
]

CONTROLLER_MELLINGER = 2

#: Run-time parameters of these controllers, in the order the kernels read them.
PARAM_SPECS: tuple[ParamSpec, ...] = (*MELLINGER_SPECS,)
#: Their boot values, by full name.
DEFAULTS: dict[str, float] = {**MELLINGER_DEFAULTS}

#: First parameter row (offset from ``pbase``) of each controller.
P_MEL = 0

#: Memory rows (offsets from ``cbase``): the accelerometer [g] body axes, written by the
#: tick kernel when it has one (with ``M_ACC_VALID`` set to 1), then per-controller blocks.
M_ACC = 0
M_ACC_VALID = 3
#: 1 once the selected controller has executed since it was selected.
M_STARTED = 4
M_MEL = 8
#: Rows of controller memory reserved for these controllers.
N_MEM = 64

if M_MEL + N_MELLINGER_MEM > N_MEM:  # pragma: no cover - layout check at import
    raise ImportError("controllers.N_MEM is too small for the controllers' state")


@jitable
def reset_controllers(mask, mem, cbase, roll, pitch, yaw):
    """Re-initialise the state of every controller here where ``mask`` holds (the firmware
    calls the selected controller's init when ``stabilizer.controller`` changes)."""
    mellinger_reset(mask, mem, cbase + M_MEL)
    mem[cbase + M_STARTED] = select(mask, 0.0, mem[cbase + M_STARTED])


@jitable
def other_controllers(
    tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp, ctrl, pbase, cbase
):
    """``(selected, thrust, roll_cmd, pitch_cmd, yaw_cmd)`` for controller number ``ctrl``.

    Arguments are :func:`petriplan.drone.control.controller_kernel`'s; ``selected`` is False
    (the PID's outputs stand) where ``ctrl`` is not a controller of this module or it has
    not executed yet since it was selected.
    """
    att_tick = tick % 2 == 0
    mel = ctrl == CONTROLLER_MELLINGER
    if att_tick and any_true(mel):
        mellinger_step(
            mel,
            px,
            py,
            pz,
            vx,
            vy,
            vz,
            roll,
            pitch,
            yaw,
            gx,
            gy,
            gz,
            mem,
            cbase + M_MEL,
            prm,
            pbase + P_MEL,
            sp,
        )
        mem[cbase + M_STARTED] = select(mel, 1.0, mem[cbase + M_STARTED])
    mb = cbase + M_MEL
    selected = mel & (mem[cbase + M_STARTED] != 0.0)
    thrust = select(mel, mem[mb + M_OUT_THRUST], 0.0 * px)
    roll_cmd = select(mel, mem[mb + M_OUT_ROLL], 0.0 * px)
    pitch_cmd = select(mel, mem[mb + M_OUT_PITCH], 0.0 * px)
    yaw_cmd = select(mel, mem[mb + M_OUT_YAW], 0.0 * px)
    return selected, thrust, roll_cmd, pitch_cmd, yaw_cmd
