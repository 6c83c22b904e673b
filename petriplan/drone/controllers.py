"""The controllers besides the PID that ``stabilizer.controller`` selects (firmware
``controller.c``: 1 PID, 2 Mellinger, 3 INDI, 4 Brescianini, 5 Lee).

:mod:`petriplan.drone.control` runs its PID every tick and then calls
:func:`other_controllers`, which says, per drone, whether another controller is selected and,
if so, its outputs (thrust [PWM] and the roll, pitch, yaw commands in int16 units, the legacy
control mode the mixer takes).  The registry of run-time parameters includes
:data:`PARAM_SPECS` (their defaults in :data:`DEFAULTS`); this module's kernels read them at
rows ``pbase + i`` of the parameter table, in the order of :data:`PARAM_SPECS`, and keep their
state in rows ``cbase .. cbase + N_MEM - 1`` of the controller memory.

Simulated: 2 Mellinger (:mod:`petriplan.drone.mellinger`), 3 INDI (:mod:`petriplan.drone.indi`),
4 Brescianini (:mod:`petriplan.drone.brescianini`, its force/torque output expressed in the
legacy mode).  Every other value (0 auto, 1 PID, and the not simulated 5 Lee) runs the PID.

INDI's outer loop reads the accelerometer: the tick kernel writes it (body axes [g], as the
firmware's ``sensors->acc``) into rows ``M_ACC`` with ``M_ACC_VALID`` = 1; where it does not,
the specific force is derived from the velocity estimate's change over the 2 ms step.

Like the firmware, which keeps the last ``control_t`` between executions, a newly selected
controller's outputs take over at its first execution (the next 500 Hz tick); until then
the PID's held outputs stand.
"""

from __future__ import annotations

import numpy as np

from petriplan.drone import indi as indi_mod
from petriplan.drone import mellinger as mel_mod
from petriplan.drone.brescianini import (
    BRESCIANINI_DEFAULTS,
    BRESCIANINI_SPECS,
    N_BRESCIANINI_MEM,
    brescianini_outputs,
    brescianini_rates,
    force_torque_to_legacy,
)
from petriplan.drone.indi import (
    INDI_DEFAULTS,
    INDI_SPECS,
    M_PID_POS,
    M_PID_POS_VALID,
    M_PREV_V,
    N_INDI_MEM,
    indi_outputs,
    indi_reset,
    indi_step,
)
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
    "M_PID_ROWS",
    "M_PID_ROWS_VALID",
    "CONTROLLER_MELLINGER",
    "CONTROLLER_INDI",
    "CONTROLLER_BRESCIANINI",
    "LOG_VARIABLES",
    "log_values",
    "other_controllers",
    "reset_controllers",
]

CONTROLLER_MELLINGER = 2
CONTROLLER_INDI = 3
CONTROLLER_BRESCIANINI = 4
GRAVITY = 9.81
ATT_DT_S = 0.002  # 1 / ATTITUDE_RATE

#: Run-time parameters of these controllers, in the order the kernels read them.
PARAM_SPECS: tuple[ParamSpec, ...] = (*MELLINGER_SPECS, *INDI_SPECS, *BRESCIANINI_SPECS)
#: Their boot values, by full name.
DEFAULTS: dict[str, float] = {**MELLINGER_DEFAULTS, **INDI_DEFAULTS, **BRESCIANINI_DEFAULTS}

#: First parameter row (offset from ``pbase``) of each controller.
P_MEL = 0
P_INDI = len(MELLINGER_SPECS)
P_BRES = P_INDI + len(INDI_SPECS)

#: Memory rows (offsets from ``cbase``): the accelerometer [g] body axes, written by the
#: tick kernel when it has one (with ``M_ACC_VALID`` set to 1), then per-controller blocks.
M_ACC = 0
M_ACC_VALID = 3
#: 1 once the selected controller has executed since it was selected.
M_STARTED = 4
M_MEL = 8
M_INDI = M_MEL + N_MELLINGER_MEM
#: Rows where the tick kernel may put the PID's position-stage outputs (roll [deg], pitch
#: [deg], thrust [PWM]) for INDI with ``ctrlINDI.outerLoopActive`` = 0, and their flag.
M_PID_ROWS = M_INDI + M_PID_POS
M_PID_ROWS_VALID = M_INDI + M_PID_POS_VALID
M_BRES = M_INDI + N_INDI_MEM
#: Rows of controller memory reserved for these controllers.
N_MEM = 120

if M_BRES + N_BRESCIANINI_MEM > N_MEM:  # pragma: no cover - layout check at import
    raise ImportError("controllers.N_MEM is too small for the controllers' state")

_MEL_LOG = (
    ("cmd_thrust", mel_mod.M_OUT_THRUST),
    ("cmd_roll", mel_mod.M_OUT_ROLL),
    ("cmd_pitch", mel_mod.M_OUT_PITCH),
    ("cmd_yaw", mel_mod.M_OUT_YAW),
    ("r_roll", mel_mod.M_PREV_W_ROLL),
    ("r_pitch", mel_mod.M_PREV_W_PITCH),
    ("r_yaw", mel_mod.M_R_YAW),
    ("accelz", None),
    ("zdx", mel_mod.M_ZD),
    ("zdy", mel_mod.M_ZD + 1),
    ("zdz", mel_mod.M_ZD + 2),
    ("i_err_x", mel_mod.M_IX),
    ("i_err_y", mel_mod.M_IY),
    ("i_err_z", mel_mod.M_IZ),
)
_INDI_LOG = (
    ("cmd_thrust", indi_mod.M_THRUST),
    ("cmd_roll", indi_mod.M_U_IN),
    ("cmd_pitch", indi_mod.M_U_IN + 1),
    ("cmd_yaw", indi_mod.M_U_IN + 2),
    # the firmware logs body_rates.p under all three names
    ("r_roll", indi_mod.M_RATE_F),
    ("r_pitch", indi_mod.M_RATE_F),
    ("r_yaw", indi_mod.M_RATE_F),
    *((f"u_act_dyn_{a}", indi_mod.M_U_ACT + j) for j, a in enumerate("pqr")),
    *((f"du_{a}", indi_mod.M_DU_LOG + j) for j, a in enumerate("pqr")),
    *((f"ang_accel_ref_{a}", indi_mod.M_ACC_REF + j) for j, a in enumerate("pqr")),
    *((f"rate_d[{j}]", indi_mod.M_RATE_D + j) for j in range(3)),
    *((f"uf_{a}", indi_mod.M_U_F + 4 * j + 2) for j, a in enumerate("pqr")),
    *((f"Omega_f_{a}", indi_mod.M_RATE_F + 4 * j + 2) for j, a in enumerate("pqr")),
    ("n_p", indi_mod.M_ATT_ROLL),
    ("n_q", indi_mod.M_ATT_PITCH),
    ("n_r", indi_mod.M_ATT_YAW),
)
#: The ``ctrlMel`` and ``ctrlINDI`` log groups of the firmware (all float), in TOC order.
LOG_VARIABLES: tuple[tuple[str, str], ...] = (
    *((f"ctrlMel.{name}", "float") for name, _ in _MEL_LOG),
    *((f"ctrlINDI.{name}", "float") for name, _ in _INDI_LOG),
)


def log_values(column, cbase: int) -> dict[str, float]:
    """The :data:`LOG_VARIABLES` of one drone from its controller memory ``column`` (1-D,
    this module's rows from ``cbase``).  Like the firmware's statics they keep the values of
    the controller's last execution (0 before its first); ``ctrlMel.accelz`` is the
    accelerometer's z [g] where the tick kernel provides it, else 0."""
    out: dict[str, float] = {}
    for name, row in _MEL_LOG:
        if row is None:
            valid = column[cbase + M_ACC_VALID] != 0.0
            out[f"ctrlMel.{name}"] = float(column[cbase + M_ACC + 2]) if valid else 0.0
        else:
            out[f"ctrlMel.{name}"] = float(column[cbase + M_MEL + row])
    for name, row in _INDI_LOG:
        out[f"ctrlINDI.{name}"] = float(column[cbase + M_INDI + row])
    return out


@jitable
def reset_controllers(mask, mem, cbase, roll, pitch, yaw):
    """Re-initialise the state of every controller here where ``mask`` holds (the firmware
    calls the selected controller's init when ``stabilizer.controller`` changes).  INDI's
    init, which reads its filter cut-off parameters, runs at its first execution."""
    mellinger_reset(mask, mem, cbase + M_MEL)
    mem[cbase + M_STARTED] = select(mask, 0.0, mem[cbase + M_STARTED])


@jitable
def _accelerometer(roll, pitch, yaw, vx, vy, vz, mem, cbase, active):
    """The accelerometer [g] body axes: the tick kernel's where it wrote one, else the
    specific force from the change of the velocity estimate since the last execution."""
    pv = cbase + M_INDI + M_PREV_V
    awx = (vx - mem[pv]) / ATT_DT_S
    awy = (vy - mem[pv + 1]) / ATT_DT_S
    awz = (vz - mem[pv + 2]) / ATT_DT_S + GRAVITY
    mem[pv] = select(active, vx, mem[pv])
    mem[pv + 1] = select(active, vy, mem[pv + 1])
    mem[pv + 2] = select(active, vz, mem[pv + 2])
    cr, sr = np.cos(np.radians(roll)), np.sin(np.radians(roll))
    cp, sp = np.cos(np.radians(-pitch)), np.sin(np.radians(-pitch))
    cy, sy = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
    # R^T a for R = Rz(yaw) Ry(pitch) Rx(roll)
    bx = cy * cp * awx + sy * cp * awy - sp * awz
    by = (cy * sp * sr - sy * cr) * awx + (sy * sp * sr + cy * cr) * awy + cp * sr * awz
    bz = (cy * sp * cr + sy * sr) * awx + (sy * sp * cr - cy * sr) * awy + cp * cr * awz
    valid = mem[cbase + M_ACC_VALID] != 0.0
    return (
        select(valid, mem[cbase + M_ACC], bx / GRAVITY),
        select(valid, mem[cbase + M_ACC + 1], by / GRAVITY),
        select(valid, mem[cbase + M_ACC + 2], bz / GRAVITY),
    )


@jitable
def _run_indi(
    tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp, pb, cbase, on
):
    """INDI where ``on``: its init at its first execution, the 500 Hz step, then the
    every-tick tail; returns its outputs ``(thrust, roll, pitch, yaw)``."""
    ib = cbase + M_INDI
    if tick % 2 == 0 and any_true(on):
        indi_reset(on & (mem[cbase + M_STARTED] == 0.0), mem, ib, prm, pb)
        acc = _accelerometer(roll, pitch, yaw, vx, vy, vz, mem, cbase, on)
        indi_step(
            on, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, acc, mem, ib, prm, pb, sp
        )
        mem[cbase + M_STARTED] = select(on, 1.0, mem[cbase + M_STARTED])
    return indi_outputs(on, yaw, mem, ib, prm, pb)


@jitable
def _run_brescianini(
    tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp, pb, bb, on
):
    """Brescianini where ``on``: the 100 Hz rate commands, then the every-tick torques as
    legacy-mode commands (its init does nothing, so it takes over at once)."""
    if tick % 10 == 0:
        brescianini_rates(
            on, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, bb, prm, pb, sp
        )
    thrust_n, tx, ty, tz = brescianini_outputs(gx, gy, gz, mem, bb, sp)
    return force_torque_to_legacy(thrust_n, tx, ty, tz)


@jitable
def other_controllers(
    tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp, ctrl, pbase, cbase
):
    """``(selected, thrust, roll_cmd, pitch_cmd, yaw_cmd)`` for controller number ``ctrl``.

    Arguments are :func:`petriplan.drone.control.controller_kernel`'s; ``selected`` is False
    (the PID's outputs stand) where ``ctrl`` is not a controller of this module or it has
    not executed yet since it was selected.
    """
    mel = ctrl == CONTROLLER_MELLINGER
    indi = ctrl == CONTROLLER_INDI
    mb = cbase + M_MEL
    if tick % 2 == 0 and any_true(mel):
        mellinger_step(
            mel, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, mb, prm, pbase, sp
        )
        mem[cbase + M_STARTED] = select(mel, 1.0, mem[cbase + M_STARTED])
    zero = 0.0 * px
    thrust = select(mel, mem[mb + M_OUT_THRUST], zero)
    roll_cmd = select(mel, mem[mb + M_OUT_ROLL], zero)
    pitch_cmd = select(mel, mem[mb + M_OUT_PITCH], zero)
    yaw_cmd = select(mel, mem[mb + M_OUT_YAW], zero)
    if any_true(indi):
        out = _run_indi(
            tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp,
            pbase + P_INDI, cbase, indi,
        )  # fmt: skip
        thrust = select(indi, out[0], thrust)
        roll_cmd = select(indi, out[1], roll_cmd)
        pitch_cmd = select(indi, out[2], pitch_cmd)
        yaw_cmd = select(indi, out[3], yaw_cmd)
    bres = ctrl == CONTROLLER_BRESCIANINI
    if any_true(bres):
        out = _run_brescianini(
            tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp,
            pbase + P_BRES, cbase + M_BRES, bres,
        )  # fmt: skip
        thrust = select(bres, out[0], thrust)
        roll_cmd = select(bres, out[1], roll_cmd)
        pitch_cmd = select(bres, out[2], pitch_cmd)
        yaw_cmd = select(bres, out[3], yaw_cmd)
    selected = ((mel | indi) & (mem[cbase + M_STARTED] != 0.0)) | bres
    return selected, thrust, roll_cmd, pitch_cmd, yaw_cmd
