"""The firmware log variables of a simulated drone (:data:`LOG_VARIABLES`, :func:`drone_log`).

Names and types are the firmware's log TOC entries; the CRTP layer serves them as they are.
:func:`swarm_log` computes the same values for every drone at once (one numpy pass per
variable, only the variables asked for): a server streaming log blocks from many drones
takes each drone's column instead of building each drone's dictionary.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import numpy as np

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

__all__ = [
    "LOG_VARIABLES",
    "LOG_NAMES",
    "drone_log",
    "swarm_log",
    "BARO_TEMPERATURE_C",
    "SEA_LEVEL_MBAR",
]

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
#: the names of :data:`LOG_VARIABLES`
LOG_NAMES: frozenset[str] = frozenset(name for name, _ in LOG_VARIABLES)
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


class _Swarm:
    """The simulator's arrays (``(K, N)``, one column per drone) and the attitude every
    angle and quaternion variable derives from, computed on first use."""

    def __init__(self, x, m, est, bat, pwm, sp, sigma_pos_m: float) -> None:
        self.x, self.m, self.est, self.bat, self.pwm, self.sp = x, m, est, bat, pwm, sp
        self.sigma_pos_m = sigma_pos_m
        self._att: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._quat: tuple[np.ndarray, ...] | None = None

    def attitude(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Roll, legacy pitch and capped yaw [deg], as :func:`drone_log` computes them."""
        if self._att is None:
            err = self.est[est_mod.E_ATT : est_mod.E_ATT + 3]
            roll = np.degrees(self.x[6]) + err[0]
            pitch = -np.degrees(self.x[7]) + err[1]
            yaw = np.asarray(cap_angle(np.degrees(self.x[8]) + err[2]), float)
            self._att = (roll, pitch, yaw)
        return self._att

    def quaternion(self) -> tuple[np.ndarray, ...]:
        """``qx, qy, qz, qw`` from :meth:`attitude` (the same operations as drone_log)."""
        if self._quat is None:
            roll, pitch, yaw = self.attitude()
            r2, p2, y2 = np.radians(roll) / 2, -np.radians(pitch) / 2, np.radians(yaw) / 2
            cr, sr = np.cos(r2), np.sin(r2)
            cq, sq = np.cos(p2), np.sin(p2)
            cy, sy = np.cos(y2), np.sin(y2)
            self._quat = (
                sr * cq * cy - cr * sq * sy,
                cr * sq * cy + sr * cq * sy,
                cr * cq * sy - sr * sq * cy,
                cr * cq * cy + sr * sq * sy,
            )
        return self._quat

    def varp(self, axis: int) -> np.ndarray:
        var = self.sigma_pos_m**2 + 1e-6
        active = self.est[est_mod.E_ACTIVE] != 0.0
        return np.where(active, self.est[est_mod.E_PPP + axis], var)

    def pressure(self) -> np.ndarray:
        return SEA_LEVEL_MBAR * (1.0 - 2.25577e-5 * self.x[2]) ** 5.25588


_Column = Callable[[_Swarm], np.ndarray]


def _row(array: str, index: int) -> _Column:
    return lambda s: getattr(s, array)[index]


def _part(method: str, index: int) -> _Column:
    """Element ``index`` of what :class:`_Swarm` method ``method`` returns."""

    def column(s: _Swarm) -> np.ndarray:
        return getattr(s, method)()[index]

    return column


def _count(array: str, index: int) -> _Column:
    """Row ``index`` of ``array`` as integers (truncated, as ``int()`` does)."""

    def column(s: _Swarm) -> np.ndarray:
        return getattr(s, array)[index].astype(np.int64)

    return column


def _varp(axis: int) -> _Column:
    return lambda s: s.varp(axis)


def _columns() -> dict[str, _Column]:
    """How :func:`swarm_log` computes each variable of :data:`LOG_VARIABLES`."""
    cols: dict[str, _Column] = {}
    for j, n in enumerate(("x", "y", "z", "vx", "vy", "vz")):
        cols[f"stateEstimate.{n}"] = _row("m", C_EST + j)
    for group in ("stateEstimate", "stabilizer"):
        for j, n in enumerate(("roll", "pitch", "yaw")):
            cols[f"{group}.{n}"] = _part("attitude", j)
    for j, n in enumerate(("qx", "qy", "qz", "qw")):
        cols[f"stateEstimate.{n}"] = _part("quaternion", j)
    cols["stabilizer.thrust"] = _row("m", C_CTRL_THRUST)
    controller = (
        ("roll", ctl.C_ATT_DES_ROLL),
        ("pitch", ctl.C_ATT_DES_PITCH),
        ("yaw", ctl.C_ATT_DES_YAW),
        ("rollRate", ctl.C_RATE_DES_ROLL),
        ("pitchRate", ctl.C_RATE_DES_PITCH),
        ("yawRate", ctl.C_RATE_DES_YAW),
        ("actuatorThrust", ctl.C_ACT_THRUST),
        ("cmd_thrust", C_CTRL_THRUST),
        ("cmd_roll", C_OUT_ROLL),
        ("cmd_pitch", C_OUT_PITCH),
        ("cmd_yaw", C_OUT_YAW),
    )
    for n, idx in controller:
        cols[f"controller.{n}"] = _row("m", idx)
    for j in range(4):
        cols[f"motor.m{j + 1}"] = _count("pwm", j)
    cols["pm.vbat"] = _row("bat", bat_mod.B_VBAT)
    cols["pm.state"] = _count("bat", bat_mod.B_STATE)
    cols["pm.batteryLevel"] = _count("bat", bat_mod.B_LEVEL)
    for j, a in enumerate(("X", "Y", "Z")):
        cols[f"kalman.varP{a}"] = _varp(j)
        cols[f"kalman.state{a}"] = _row("m", C_EST + j)
    for name, idx in _CTRLTARGET:
        cols[f"ctrltarget.{name}"] = _row("sp", idx)
    for j, a in enumerate(("x", "y", "z")):
        cols[f"acc.{a}"] = _row("est", est_mod.E_ACCM + j)
        cols[f"gyro.{a}"] = _row("est", est_mod.E_GYRO + j)
    cols["baro.asl"] = _row("x", 2)
    cols["baro.temp"] = lambda s: np.full(s.x.shape[1], BARO_TEMPERATURE_C)
    cols["baro.pressure"] = _Swarm.pressure
    return cols


_COLUMNS = _columns()


def swarm_log(
    x, m, est, bat, pwm, sp, sigma_pos_m: float, names: Iterable[str] | None = None
) -> dict[str, np.ndarray]:
    """Firmware log variables of every drone: ``name -> (N,)`` array, drone ``i``'s value
    at ``[i]`` equal to ``drone_log(...)[name]`` of its columns (integer variables as
    ``int64``, the others ``float64``).

    The arguments are the simulator's whole ``(K, N)`` arrays (as :func:`drone_log` takes
    one column of each); ``names`` limits the work to those variables (default: all of
    :data:`LOG_VARIABLES`); a name not among them raises ``KeyError``.
    """
    swarm = _Swarm(x, m, est, bat, pwm, sp, sigma_pos_m)
    wanted = LOG_NAMES if names is None else names
    return {name: np.array(_COLUMNS[name](swarm), dtype=_dtype(name)) for name in wanted}


_INTEGER = frozenset(name for name, c_type in LOG_VARIABLES if c_type != "float")


def _dtype(name: str) -> type:
    return np.int64 if name in _INTEGER else np.float64
