"""Setpoints the simulated controller accepts, one frozen value object per firmware mode.

Each mirrors a decoder of the firmware's commander (``crtp_commander_generic.c``,
``crtp_commander_rpyt.c``) and keeps its units and conventions: positions [m] and velocities
[m/s] in the world ENU frame unless said otherwise, angles [deg], yaw rates [deg/s] with
counter-clockwise positive, roll/pitch in the firmware's legacy frame (positive pitch = nose
up), raw thrust in PWM units.  :meth:`encode` gives the float vector the controller kernel
reads: the axis modes (``modeDisable`` 0, ``modeAbs`` 1, ``modeVelocity`` 2), the values,
and a signature of the mode set (a change of it re-initialises the PIDs, as the firmware's
``setpointModeChanged``, which compares ``setpoint_t.mode`` only: a change of
``velocity_body`` alone resets nothing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from petriplan.drone.params import COMMANDER_MAX_THRUST, COMMANDER_MIN_THRUST, PWM_MAX
from petriplan.errors import InputError

__all__ = [
    "MODE_DISABLE",
    "MODE_ABS",
    "MODE_VELOCITY",
    "PositionSetpoint",
    "FullStateSetpoint",
    "VelocityWorldSetpoint",
    "HoverSetpoint",
    "ZDistanceSetpoint",
    "AttitudeSetpoint",
    "StopSetpoint",
    "Setpoint",
]

# Setpoint axis modes (stabilizer_types.h: modeDisable = 0, modeAbs, modeVelocity).
MODE_DISABLE = 0
MODE_ABS = 1
MODE_VELOCITY = 2

# ---------------------------------------------------------------------------------------
# Setpoints: small frozen value objects, encoded to one float vector per drone.

(
    S_MODE_X,
    S_MODE_Y,
    S_MODE_Z,
    S_MODE_ROLL,
    S_MODE_PITCH,
    S_MODE_YAW,
    S_MODE_QUAT,
    S_POS_X,
    S_POS_Y,
    S_POS_Z,
    S_VEL_X,
    S_VEL_Y,
    S_VEL_Z,
    S_ACC_X,
    S_ACC_Y,
    S_ACC_Z,
    S_ROLL,
    S_PITCH,
    S_YAW,
    S_RATE_ROLL,
    S_RATE_PITCH,
    S_RATE_YAW,
    S_THRUST,
    S_VEL_BODY,
    S_SIGNATURE,
) = range(25)
N_SETPOINT = 25


def _finite(cls_name: str, **values: float) -> None:
    for name, value in values.items():
        if not isinstance(value, (int, float)) or not math.isfinite(value):
            raise InputError(f"must be a finite number, got {value!r}", field=f"{cls_name}.{name}")


def _encode(modes: dict[int, int], values: dict[int, float]) -> np.ndarray:
    vec = np.zeros(N_SETPOINT)
    for idx, mode in modes.items():
        vec[idx] = mode
    for idx, value in values.items():
        vec[idx] = value
    sig = 0.0
    for i, idx in enumerate(range(S_MODE_X, S_MODE_QUAT + 1)):
        sig += vec[idx] * 3.0**i
    vec[S_SIGNATURE] = sig  # the axis modes only: velocity_body is not in setpoint_t.mode
    return vec


@dataclass(frozen=True)
class PositionSetpoint:
    """Absolute position [m, world ENU] and absolute yaw [deg, counter-clockwise positive].

    The CRTP generic setpoint type 7 (``send_position_setpoint``).
    """

    x_m: float
    y_m: float
    z_m: float
    yaw_deg: float = 0.0

    def __post_init__(self) -> None:
        _finite("PositionSetpoint", x_m=self.x_m, y_m=self.y_m, z_m=self.z_m, yaw_deg=self.yaw_deg)

    def encode(self) -> np.ndarray:
        return _encode(
            {S_MODE_X: MODE_ABS, S_MODE_Y: MODE_ABS, S_MODE_Z: MODE_ABS, S_MODE_YAW: MODE_ABS},
            {S_POS_X: self.x_m, S_POS_Y: self.y_m, S_POS_Z: self.z_m, S_YAW: self.yaw_deg},
        )


@dataclass(frozen=True)
class FullStateSetpoint:
    """Position with velocity/acceleration feed-forward (CRTP type 6, ``send_full_state``).

    ``yaw_deg`` is the yaw of the setpoint's attitude quaternion (the CRTP layer decodes the
    compressed quaternion).  The feed-forward terms are stored (and logged) but, exactly as in
    the firmware's ``controller_pid``, the position PID overwrites the velocity setpoint, so
    they do not change the flight; the rates are unused because roll/pitch modes are disabled.
    """

    x_m: float
    y_m: float
    z_m: float
    vx_mps: float = 0.0
    vy_mps: float = 0.0
    vz_mps: float = 0.0
    ax_mps2: float = 0.0
    ay_mps2: float = 0.0
    az_mps2: float = 0.0
    yaw_deg: float = 0.0
    roll_rate_dps: float = 0.0
    pitch_rate_dps: float = 0.0
    yaw_rate_dps: float = 0.0

    def __post_init__(self) -> None:
        _finite("FullStateSetpoint", **{k: getattr(self, k) for k in self.__dataclass_fields__})

    def encode(self) -> np.ndarray:
        return _encode(
            {S_MODE_X: MODE_ABS, S_MODE_Y: MODE_ABS, S_MODE_Z: MODE_ABS, S_MODE_QUAT: MODE_ABS},
            {
                S_POS_X: self.x_m,
                S_POS_Y: self.y_m,
                S_POS_Z: self.z_m,
                S_VEL_X: self.vx_mps,
                S_VEL_Y: self.vy_mps,
                S_VEL_Z: self.vz_mps,
                S_ACC_X: self.ax_mps2,
                S_ACC_Y: self.ay_mps2,
                S_ACC_Z: self.az_mps2,
                S_YAW: self.yaw_deg,
                S_RATE_ROLL: self.roll_rate_dps,
                S_RATE_PITCH: self.pitch_rate_dps,
                S_RATE_YAW: self.yaw_rate_dps,
            },
        )


@dataclass(frozen=True)
class VelocityWorldSetpoint:
    """World-frame velocity [m/s] and yaw rate [deg/s, CCW positive] (CRTP type 8)."""

    vx_mps: float
    vy_mps: float
    vz_mps: float
    yawrate_dps: float = 0.0

    def __post_init__(self) -> None:
        _finite(
            "VelocityWorldSetpoint",
            vx_mps=self.vx_mps,
            vy_mps=self.vy_mps,
            vz_mps=self.vz_mps,
            yawrate_dps=self.yawrate_dps,
        )

    def encode(self) -> np.ndarray:
        return _encode(
            {
                S_MODE_X: MODE_VELOCITY,
                S_MODE_Y: MODE_VELOCITY,
                S_MODE_Z: MODE_VELOCITY,
                S_MODE_YAW: MODE_VELOCITY,
            },
            {
                S_VEL_X: self.vx_mps,
                S_VEL_Y: self.vy_mps,
                S_VEL_Z: self.vz_mps,
                S_RATE_YAW: self.yawrate_dps,
            },
        )


@dataclass(frozen=True)
class HoverSetpoint:
    """Body-frame (yaw-aligned) velocity [m/s], yaw rate [deg/s] and absolute height [m]
    (CRTP type 10, used by cflib's MotionCommander)."""

    vx_mps: float
    vy_mps: float
    yawrate_dps: float
    z_m: float

    def __post_init__(self) -> None:
        _finite(
            "HoverSetpoint",
            vx_mps=self.vx_mps,
            vy_mps=self.vy_mps,
            yawrate_dps=self.yawrate_dps,
            z_m=self.z_m,
        )

    def encode(self) -> np.ndarray:
        return _encode(
            {
                S_MODE_X: MODE_VELOCITY,
                S_MODE_Y: MODE_VELOCITY,
                S_MODE_Z: MODE_ABS,
                S_MODE_YAW: MODE_VELOCITY,
            },
            {
                S_VEL_X: self.vx_mps,
                S_VEL_Y: self.vy_mps,
                S_POS_Z: self.z_m,
                S_RATE_YAW: self.yawrate_dps,
                S_VEL_BODY: 1.0,
            },
        )


@dataclass(frozen=True)
class ZDistanceSetpoint:
    """Roll and pitch [deg, firmware legacy frame: positive pitch = nose up], yaw rate
    [deg/s] and absolute height [m] (CRTP type 9)."""

    roll_deg: float
    pitch_deg: float
    yawrate_dps: float
    z_m: float

    def __post_init__(self) -> None:
        _finite(
            "ZDistanceSetpoint",
            roll_deg=self.roll_deg,
            pitch_deg=self.pitch_deg,
            yawrate_dps=self.yawrate_dps,
            z_m=self.z_m,
        )

    def encode(self) -> np.ndarray:
        return _encode(
            {
                S_MODE_Z: MODE_ABS,
                S_MODE_ROLL: MODE_ABS,
                S_MODE_PITCH: MODE_ABS,
                S_MODE_YAW: MODE_VELOCITY,
            },
            {
                S_ROLL: self.roll_deg,
                S_PITCH: self.pitch_deg,
                S_RATE_YAW: self.yawrate_dps,
                S_POS_Z: self.z_m,
            },
        )


@dataclass(frozen=True)
class AttitudeSetpoint:
    """Roll, pitch [deg], yaw rate [deg/s] and raw thrust 0..65535 (RPYT / manual).

    Values are as the firmware's setpoint holds them: pitch in the legacy frame (positive =
    nose up; cflib's ``send_setpoint`` negates the user's pitch before sending, so the CRTP
    layer passes the received value through) and yaw rate CCW-positive (the RPYT decoder
    negates the received yaw, which the CRTP layer must do).  Thrust below 1000 means motors
    off and is capped at 60000, as ``crtp_commander_rpyt.c`` does.  ``rate_mode=True`` makes
    roll and pitch body-rate setpoints [deg/s] (manual setpoint with ``rate`` set).
    """

    roll_deg: float
    pitch_deg: float
    yawrate_dps: float
    thrust: float
    rate_mode: bool = False

    def __post_init__(self) -> None:
        _finite(
            "AttitudeSetpoint",
            roll_deg=self.roll_deg,
            pitch_deg=self.pitch_deg,
            yawrate_dps=self.yawrate_dps,
            thrust=self.thrust,
        )
        if not 0 <= self.thrust <= PWM_MAX:
            raise InputError(
                f"must be in 0..{PWM_MAX}, got {self.thrust}", field="AttitudeSetpoint.thrust"
            )

    @property
    def commanded_thrust(self) -> float:
        """Thrust after the commander's limits (0 below 1000, at most 60000)."""
        if self.thrust < COMMANDER_MIN_THRUST:
            return 0.0
        return float(min(self.thrust, COMMANDER_MAX_THRUST))

    def encode(self) -> np.ndarray:
        rp_mode = MODE_VELOCITY if self.rate_mode else MODE_ABS
        values = {S_RATE_YAW: self.yawrate_dps, S_THRUST: self.commanded_thrust}
        if self.rate_mode:
            values.update({S_RATE_ROLL: self.roll_deg, S_RATE_PITCH: self.pitch_deg})
        else:
            values.update({S_ROLL: self.roll_deg, S_PITCH: self.pitch_deg})
        return _encode(
            {S_MODE_ROLL: rp_mode, S_MODE_PITCH: rp_mode, S_MODE_YAW: MODE_VELOCITY}, values
        )


@dataclass(frozen=True)
class StopSetpoint:
    """Motors off (CRTP generic type 0): every mode disabled, thrust 0."""

    def encode(self) -> np.ndarray:
        return _encode({}, {})


Setpoint = (
    PositionSetpoint
    | FullStateSetpoint
    | VelocityWorldSetpoint
    | HoverSetpoint
    | ZDistanceSetpoint
    | AttitudeSetpoint
    | StopSetpoint
)
