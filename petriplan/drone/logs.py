"""The firmware log variables of a simulated drone (:data:`LOG_VARIABLES`, :func:`drone_log`).

Names and types are the firmware's log TOC entries; the CRTP layer serves them as they are.
"""

from __future__ import annotations

import math

from petriplan.drone import battery as bat_mod
from petriplan.drone import control as ctl
from petriplan.drone import estimator as est_mod
from petriplan.drone.control import (
    C_CTRL_THRUST,
    C_EST,
    C_OUT_PITCH,
    C_OUT_ROLL,
    C_OUT_YAW,
    cap_angle,
)
from petriplan.drone.setpoints import (
    S_ACC_X,
    S_ACC_Y,
    S_ACC_Z,
    S_PITCH,
    S_POS_X,
    S_POS_Y,
    S_POS_Z,
    S_RATE_YAW,
    S_ROLL,
    S_VEL_X,
    S_VEL_Y,
    S_VEL_Z,
)

__all__ = ["LOG_VARIABLES", "drone_log", "BARO_TEMPERATURE_C", "SEA_LEVEL_MBAR"]

#: Log variables of :meth:`Simulator.log_variables`, with the firmware's log types.
LOG_VARIABLES: tuple[tuple[str, str], ...] = (
    *(
        (f"stateEstimate.{n}", "float")
        for n in ("x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "qx", "qy", "qz", "qw")
    ),
    *((f"stabilizer.{n}", "float") for n in ("roll", "pitch", "yaw", "thrust")),
    *(
        (f"controller.{n}", "float")
        for n in (
            "roll",
            "pitch",
            "yaw",
            "rollRate",
            "pitchRate",
            "yawRate",
            "actuatorThrust",
            "cmd_thrust",
            "cmd_roll",
            "cmd_pitch",
            "cmd_yaw",
        )
    ),
    *((f"motor.m{i}", "uint16") for i in range(1, 5)),
    ("pm.vbat", "float"),
    ("pm.state", "int8"),
    ("pm.batteryLevel", "uint8"),
    *((f"kalman.varP{a}", "float") for a in ("X", "Y", "Z")),
    *((f"kalman.state{a}", "float") for a in ("X", "Y", "Z")),
    *(
        (f"ctrltarget.{n}", "float")
        for n in ("x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "roll", "pitch", "yaw")
    ),
    *((f"acc.{a}", "float") for a in ("x", "y", "z")),
    *((f"gyro.{a}", "float") for a in ("x", "y", "z")),
    *((f"baro.{n}", "float") for n in ("asl", "temp", "pressure")),
)
#: the setpoint fields the firmware's ``ctrltarget`` log group shows (stabilizer.c: position,
#: velocity, acceleration, attitude roll and pitch, and the yaw *rate* as ``yaw``)
_CTRLTARGET = (
    ("x", S_POS_X),
    ("y", S_POS_Y),
    ("z", S_POS_Z),
    ("vx", S_VEL_X),
    ("vy", S_VEL_Y),
    ("vz", S_VEL_Z),
    ("ax", S_ACC_X),
    ("ay", S_ACC_Y),
    ("az", S_ACC_Z),
    ("roll", S_ROLL),
    ("pitch", S_PITCH),
    ("yaw", S_RATE_YAW),
)
#: the simulated barometer's temperature [deg C] and the standard atmosphere's sea level [mbar]
BARO_TEMPERATURE_C = 25.0
SEA_LEVEL_MBAR = 1013.25


def drone_log(x, m, est, bat, pwm, sp, sigma_pos_m: float) -> dict[str, float]:
    """Firmware log variables of one drone (names in :data:`LOG_VARIABLES`) from its columns
    of the simulator's arrays (state, controller memory, estimator, battery, PWM, setpoint).

    Angles in degrees with the firmware's legacy pitch (positive = nose up);
    ``stateEstimate`` position/velocity are the (delayed, noisy) estimate the controller
    last used; ``pm.vbat``, ``pm.state`` and ``pm.batteryLevel`` come from the battery of
    :mod:`petriplan.drone.battery`;
    ``kalman.varP*`` is the estimator's position variance for a drone on external positions,
    else the position-noise variance plus 1e-6 m^2; ``kalman.state*`` the
    estimated position; ``ctrltarget.*`` the setpoint as the firmware's log group shows it
    (``yaw`` is the yaw *rate*); ``acc``, ``gyro``, ``baro`` as :func:`_sensors` says.
    """
    err = est[est_mod.E_ATT : est_mod.E_ATT + 3]
    roll, pitch = math.degrees(x[6]) + err[0], -math.degrees(x[7]) + err[1]
    yaw = float(cap_angle(math.degrees(x[8]) + err[2]))
    r2, p2, y2 = math.radians(roll) / 2, -math.radians(pitch) / 2, math.radians(yaw) / 2
    cr, sr = math.cos(r2), math.sin(r2)
    cq, sq = math.cos(p2), math.sin(p2)
    cy, sy = math.cos(y2), math.sin(y2)
    out = {
        "stateEstimate.x": m[C_EST],
        "stateEstimate.y": m[C_EST + 1],
        "stateEstimate.z": m[C_EST + 2],
        "stateEstimate.vx": m[C_EST + 3],
        "stateEstimate.vy": m[C_EST + 4],
        "stateEstimate.vz": m[C_EST + 5],
        "stateEstimate.roll": roll,
        "stateEstimate.pitch": pitch,
        "stateEstimate.yaw": yaw,
        "stateEstimate.qx": sr * cq * cy - cr * sq * sy,
        "stateEstimate.qy": cr * sq * cy + sr * cq * sy,
        "stateEstimate.qz": cr * cq * sy - sr * sq * cy,
        "stateEstimate.qw": cr * cq * cy + sr * sq * sy,
        "stabilizer.roll": roll,
        "stabilizer.pitch": pitch,
        "stabilizer.yaw": yaw,
        "stabilizer.thrust": m[C_CTRL_THRUST],
        "controller.roll": m[ctl.C_ATT_DES_ROLL],
        "controller.pitch": m[ctl.C_ATT_DES_PITCH],
        "controller.yaw": m[ctl.C_ATT_DES_YAW],
        "controller.rollRate": m[ctl.C_RATE_DES_ROLL],
        "controller.pitchRate": m[ctl.C_RATE_DES_PITCH],
        "controller.yawRate": m[ctl.C_RATE_DES_YAW],
        "controller.actuatorThrust": m[ctl.C_ACT_THRUST],
        "controller.cmd_thrust": m[C_CTRL_THRUST],
        "controller.cmd_roll": m[C_OUT_ROLL],
        "controller.cmd_pitch": m[C_OUT_PITCH],
        "controller.cmd_yaw": m[C_OUT_YAW],
    }
    for j in range(4):
        out[f"motor.m{j + 1}"] = int(pwm[j])
    b = bat
    out["pm.vbat"] = b[bat_mod.B_VBAT]
    out["pm.state"] = int(b[bat_mod.B_STATE])
    out["pm.batteryLevel"] = int(b[bat_mod.B_LEVEL])
    var = sigma_pos_m**2 + 1e-6
    active = est[est_mod.E_ACTIVE] != 0.0
    for j, a in enumerate(("X", "Y", "Z")):
        out[f"kalman.varP{a}"] = est[est_mod.E_PPP + j] if active else var
    for j, a in enumerate(("X", "Y", "Z")):
        out[f"kalman.state{a}"] = m[C_EST + j]
    for name, idx in _CTRLTARGET:
        out[f"ctrltarget.{name}"] = sp[idx]
    out.update(_sensors(x, est))
    return {key: (v if isinstance(v, int) else float(v)) for key, v in out.items()}


def _sensors(x, est) -> dict[str, float]:
    """The IMU and barometer of a drone as the firmware logs them: ``acc`` the last
    accelerometer sample in the body frame [g] (noise included; along z the thrust over
    the weight in flight, at least 1 g on the floor, which carries the rest), ``gyro``
    the last gyro sample [deg/s], ``baro`` the height above the floor as ``asl`` [m], a
    constant temperature and the standard atmosphere's pressure there [mbar]."""
    e = est
    z = float(x[2])
    return {
        "acc.x": e[est_mod.E_ACCM],
        "acc.y": e[est_mod.E_ACCM + 1],
        "acc.z": e[est_mod.E_ACCM + 2],
        "gyro.x": e[est_mod.E_GYRO],
        "gyro.y": e[est_mod.E_GYRO + 1],
        "gyro.z": e[est_mod.E_GYRO + 2],
        "baro.asl": z,
        "baro.temp": BARO_TEMPERATURE_C,
        "baro.pressure": SEA_LEVEL_MBAR * (1.0 - 2.25577e-5 * z) ** 5.25588,
    }
