"""Crazyflie 2.0 physical constants and firmware controller defaults, each with its source.

Two frozen objects hold every number the vehicle package uses:

* :class:`CrazyflieParams` -- the airframe, rotors, motors and battery (SI units, the unit is
  in every field name).
* :class:`ControllerGains` -- the firmware's cascaded-PID defaults, grouped exactly as the
  firmware's parameter groups (``pid_attitude``, ``pid_rate``, ``posCtlPid``, ``velCtlPid``),
  with the firmware's own field names so that ``gains.posCtlPid.xKp`` is the parameter
  ``posCtlPid.xKp``.  Gains are in firmware units (degrees, deg/s, raw PWM thrust).

Sources (``/work/shared/reference/crazyflie-crtp.md`` section 7 and the firmware tree
``bitcraze/crazyflie-firmware`` at commit 2a18fc2, read, not copied):

* "gym" -- gym-pybullet-drones ``assets/cf2x.urdf`` and ``control/DSLPIDControl.py``, which
  cite Luis & Le Ny, *Design of a trajectory tracking controller for a nanoquadcopter*,
  arXiv:1608.05786 (2016), and Forster's ETH thesis (2015).
* "firmware" -- ``src/platform/interface/platform_defaults_cf2.h`` (gains, ``ARM_LENGTH``,
  ``CF_MASS``), ``src/platform/interface/platform_defaults.h`` (filters, ``THRUST2TORQUE``),
  ``src/modules/src/controller/controller_lee.c`` (inertia, citing Julian Forster, ETHZ),
  ``src/utils/interface/physicalConstants.h`` (``GRAVITY_MAGNITUDE``).
* "CrazySim" -- CrazySim ``model.sdf.jinja`` (motor time constants).
* "seed" -- the seed paper's eq. 5, the affine PWM-to-RPM fit (also in gym ``DSLPIDControl``).

Where sources disagree the choice and the alternatives are written in the field's docstring.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from petriplan.errors import InputError, InternalError

__all__ = [
    "ParamSpec",
    "CrazyflieParams",
    "AttitudePidGains",
    "RatePidGains",
    "PositionPidGains",
    "VelocityPidGains",
    "ControllerGains",
    "UnknownParamError",
    "MAIN_LOOP_RATE_HZ",
    "ATTITUDE_RATE_HZ",
    "POSITION_RATE_HZ",
    "COMMANDER_MIN_THRUST",
    "COMMANDER_MAX_THRUST",
    "PWM_MAX",
]

#: Firmware stabilizer loop rate (``stabilizer_types.h`` ``RATE_MAIN_LOOP``).
MAIN_LOOP_RATE_HZ = 1000
#: Attitude and rate PID rate (``ATTITUDE_RATE``).
ATTITUDE_RATE_HZ = 500
#: Position and velocity PID rate (``POSITION_RATE``).
POSITION_RATE_HZ = 100
#: Commander thrust input range: below MIN the motors are off, above MAX it is capped
#: (``crtp_commander_rpyt.c`` ``MIN_THRUST`` / ``MAX_THRUST``).
COMMANDER_MIN_THRUST = 1000
COMMANDER_MAX_THRUST = 60000
#: Motor PWM ratio range (uint16).
PWM_MAX = 65535


@dataclass(frozen=True)
class CrazyflieParams:
    """Physical parameters of one Crazyflie 2.0 (SI units; the unit ends every name).

    The defaults are the gym / Luis & Le Ny set with the firmware's arm length and Forster's
    inertia, as used by the seed paper's model.  :meth:`firmware_mass` gives the firmware's
    29 g instead of the 27 g of the bare airframe.

    Raises
    ------
    InputError
        For a field that is not a finite number, or not positive.
    """

    mass_kg: float = 0.027
    """Take-off mass.  0.027 kg: gym ``cf2x.urdf`` / Luis & Le Ny 2016.  Others: firmware
    ``CF_MASS`` 0.029 kg (0.0325 kg with the thrust kit), rotorpy 0.030 kg, CrazySim
    0.0282 kg."""

    arm_length_m: float = 0.046
    """Centre to motor axis.  0.046 m: firmware ``ARM_LENGTH``.  Others: gym 0.0397 m,
    rotorpy 0.043 m, CrazySim 0.0438 m.  The moment arm about roll/pitch in the "X"
    configuration is ``arm_length_m / sqrt(2)``."""

    ixx_kg_m2: float = 16.571710e-6
    """Roll inertia (Forster, ETHZ 2015, as in firmware ``controller_lee.c``).  Luis & Le Ny /
    gym: 1.4e-5; rotorpy 1.43e-5.  Off-diagonal terms (about 1e-6) are neglected."""

    iyy_kg_m2: float = 16.655602e-6
    """Pitch inertia (Forster 2015 via ``controller_lee.c``).  gym: 1.4e-5."""

    izz_kg_m2: float = 29.261652e-6
    """Yaw inertia (Forster 2015 via ``controller_lee.c``).  gym: 2.17e-5; rotorpy 2.89e-5."""

    thrust_coeff_n_per_rpm2: float = 3.16e-10
    """C_T in F = C_T * RPM^2 per rotor (Luis & Le Ny 2016 via gym ``kf``; third-party code
    quotes 3.1582e-10).  rotorpy / CrazySim use rad/s based constants (2.3e-8, 1.7965e-8
    N/(rad/s)^2)."""

    torque_coeff_nm_per_rpm2: float = 7.94e-12
    """C_D in Q = C_D * RPM^2 per rotor (Luis & Le Ny 2016 via gym ``km``).  Its ratio to C_T
    is 0.0251 m, about four times the firmware's ``THRUST2TORQUE`` 0.005964552 m
    (0.0069929 m for CF2.1+ propellers), which the firmware only uses in its force/torque
    mixer, not in the legacy mixer modelled here."""

    pwm_to_rpm_slope_rpm: float = 0.2685
    """Slope a of RPM = a * PWM + b (seed paper eq. 5; gym ``DSLPIDControl.PWM2RPM_SCALE``).
    Forster's alternative: omega[rad/s] = 0.04076521 * PWM + 380.8359 (CrazySim)."""

    pwm_to_rpm_offset_rpm: float = 4070.3
    """Offset b of the same fit (seed eq. 5; gym ``PWM2RPM_CONST``).  The fit is valid over
    PWM 20000..65535; a PWM of 0 means motor off (0 RPM) here."""

    motor_tau_up_s: float = 0.0125
    """First-order motor time constant while speeding up (CrazySim ``timeConstantUp``).
    rotorpy uses a single 0.072 s."""

    motor_tau_down_s: float = 0.025
    """First-order motor time constant while slowing down (CrazySim ``timeConstantDown``)."""

    gravity_mps2: float = 9.81
    """Gravitational acceleration (firmware ``GRAVITY_MAGNITUDE``)."""

    pwm_law_voltage_v: float = 3.897
    """Supply voltage at which the PWM->RPM fit above holds: a motor at PWM ``P`` on a battery
    at ``V`` turns as the fit's ``P V / pwm_law_voltage_v``.  3.897 V makes the fit and the
    firmware's 2.1+ thrust curve (``VMOTOR2THRUST*``, ``platform_defaults_cf2.h``) give the
    same motor voltage (2.304 V) for the hover thrust of 66.2 mN; the seed's fit does not say
    at which voltage it was measured."""

    battery_capacity_mah: float = 250.0
    """The Crazyflie 2.x's 1-cell LiPo (Bitcraze: 250 mAh)."""

    battery_r0_ohm: float = 0.12
    """Ohmic internal resistance (cell and connector) of the simulated battery: the
    immediate sag with current.  An assumed, typical value for a 250 mAh cell."""

    battery_r1_ohm: float = 0.06
    """Polarisation resistance of the simulated battery's RC branch (slow sag, recovery)."""

    battery_tau1_s: float = 10.0
    """Time constant of that RC branch."""

    battery_idle_current_a: float = 0.06
    """Current of the electronics with the motors off (assumed)."""

    motor_power_w_per_n15: float = 108.8
    """Electrical power of one motor per thrust^1.5 [W / N^1.5]: 108.8 draws 1.95 A from a
    3.8 V battery for a 27 g hover, about 7 minutes on 250 mAh (Bitcraze quotes 7 min)."""

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if not (isinstance(value, (int, float)) and math.isfinite(value)):
                raise InputError(
                    f"must be a finite number, got {value!r}", field=f"CrazyflieParams.{f.name}"
                )
            if value <= 0:
                raise InputError(
                    f"must be positive, got {value}", field=f"CrazyflieParams.{f.name}"
                )

    @classmethod
    def firmware_mass(cls, **overrides: float) -> CrazyflieParams:
        """The default set with the firmware's ``CF_MASS`` of 0.029 kg (battery and deck
        headers included), other fields as given."""
        return cls(**{"mass_kg": 0.029, **overrides})

    @property
    def moment_arm_m(self) -> float:
        """Lever arm of one rotor about the roll or pitch axis, ``arm_length_m / sqrt(2)``."""
        return self.arm_length_m / math.sqrt(2.0)

    @property
    def weight_n(self) -> float:
        return self.mass_kg * self.gravity_mps2

    def pwm_to_rpm(self, pwm: float) -> float:
        """Steady-state rotor speed for a PWM ratio (0 stays 0: motor off)."""
        if pwm <= 0:
            return 0.0
        return self.pwm_to_rpm_slope_rpm * pwm + self.pwm_to_rpm_offset_rpm

    def rpm_to_pwm(self, rpm: float) -> float:
        """Inverse of :meth:`pwm_to_rpm` on the affine part (not clipped)."""
        return (rpm - self.pwm_to_rpm_offset_rpm) / self.pwm_to_rpm_slope_rpm

    def hover_rpm(self) -> float:
        """Rotor speed at which four equal rotors carry the weight: sqrt(m g / (4 C_T))."""
        return math.sqrt(self.weight_n / (4.0 * self.thrust_coeff_n_per_rpm2))

    def hover_pwm(self) -> float:
        """PWM ratio that gives :meth:`hover_rpm` (not rounded)."""
        return self.rpm_to_pwm(self.hover_rpm())


@dataclass(frozen=True)
class AttitudePidGains:
    """``pid_attitude`` group: attitude-angle PID, degrees in, deg/s out, run at 500 Hz.

    Firmware defaults from ``platform_defaults_cf2.h`` (``PID_ROLL_KP`` ...).  The
    ``*_ilimit`` fields are the firmware's integration limits (``PID_*_INTEGRATION_LIMIT``),
    fixed at build time there and therefore not run-time parameters here either.
    """

    roll_kp: float = 6.0
    roll_ki: float = 3.0
    roll_kd: float = 0.0
    roll_kff: float = 0.0
    pitch_kp: float = 6.0
    pitch_ki: float = 3.0
    pitch_kd: float = 0.0
    pitch_kff: float = 0.0
    yaw_kp: float = 6.0
    yaw_ki: float = 1.0
    yaw_kd: float = 0.35
    yaw_kff: float = 0.0
    yawMaxDelta: float = 0.0
    """Keep a yaw-rate setpoint's integrated yaw within this many degrees of the measured yaw
    (0 disables; firmware ``YAW_MAX_DELTA``)."""
    roll_ilimit: float = 20.0
    pitch_ilimit: float = 20.0
    yaw_ilimit: float = 360.0


@dataclass(frozen=True)
class RatePidGains:
    """``pid_rate`` group: body-rate PID, deg/s in, int16 actuator units out, at 500 Hz.

    Defaults from ``platform_defaults_cf2.h`` (``PID_ROLL_RATE_KP`` ...).
    """

    roll_kp: float = 250.0
    roll_ki: float = 500.0
    roll_kd: float = 2.5
    roll_kff: float = 0.0
    pitch_kp: float = 250.0
    pitch_ki: float = 500.0
    pitch_kd: float = 2.5
    pitch_kff: float = 0.0
    yaw_kp: float = 120.0
    yaw_ki: float = 16.7
    yaw_kd: float = 0.0
    yaw_kff: float = 0.0
    roll_ilimit: float = 33.3
    pitch_ilimit: float = 33.3
    yaw_ilimit: float = 166.7


@dataclass(frozen=True)
class PositionPidGains:
    """``posCtlPid`` group: position PID (m in, m/s out) and the limits of the velocity stage.

    Defaults from ``platform_defaults_cf2.h`` (``PID_POS_*``, ``PID_VEL_THRUST_BASE``,
    ``PID_VEL_THRUST_MIN``, ``PID_VEL_ROLL_MAX``/``PITCH_MAX``, ``PID_POS_VEL_*_MAX``).
    ``thrustBase`` is the firmware's hover-thrust guess (raw PWM units); the velocity-z
    integrator makes up the difference to the true hover PWM.
    """

    xKp: float = 2.0
    xKi: float = 0.0
    xKd: float = 0.0
    xKff: float = 0.0
    yKp: float = 2.0
    yKi: float = 0.0
    yKd: float = 0.0
    yKff: float = 0.0
    zKp: float = 2.0
    zKi: float = 0.5
    zKd: float = 0.0
    zKff: float = 0.0
    thrustBase: int = 36000
    thrustMin: int = 20000
    rLimit: float = 20.0
    pLimit: float = 20.0
    xVelMax: float = 1.0
    yVelMax: float = 1.0
    zVelMax: float = 1.0


@dataclass(frozen=True)
class VelocityPidGains:
    """``velCtlPid`` group: velocity PID, m/s in, degrees (x, y) or thrust/1000 (z) out.

    Defaults from ``platform_defaults_cf2.h`` (``PID_VEL_*``).  The ``*KFF`` spelling with a
    capital FF is the firmware's.
    """

    vxKp: float = 25.0
    vxKi: float = 1.0
    vxKd: float = 0.0
    vxKFF: float = 0.0
    vyKp: float = 25.0
    vyKi: float = 1.0
    vyKd: float = 0.0
    vyKFF: float = 0.0
    vzKp: float = 25.0
    vzKi: float = 15.0
    vzKd: float = 0.0
    vzKFF: float = 0.0


@dataclass(frozen=True)
class ControllerGains:
    """The firmware's ``controller_pid`` defaults, one sub-object per parameter group.

    ``gains.with_param("posCtlPid.xKp", 1.0)`` returns a copy with one value changed; the
    simulator copies these into per-drone arrays, after which ``Simulator.set_param`` changes
    them at run time.
    """

    pid_attitude: AttitudePidGains = field(default_factory=AttitudePidGains)
    pid_rate: RatePidGains = field(default_factory=RatePidGains)
    posCtlPid: PositionPidGains = field(default_factory=PositionPidGains)
    velCtlPid: VelocityPidGains = field(default_factory=VelocityPidGains)

    def value(self, full_name: str) -> float:
        """The value of ``"group.name"``; :class:`UnknownParamError` (a ``KeyError``) for an
        unknown name."""
        group, name = _split(full_name)
        return getattr(getattr(self, group), name)

    def with_param(self, full_name: str, value: float) -> ControllerGains:
        """A copy with ``"group.name"`` set to ``value``."""
        group, name = _split(full_name)
        sub = dataclasses.replace(getattr(self, group), **{name: value})
        return dataclasses.replace(self, **{group: sub})

    def scaled(self, factors: dict[str, float]) -> ControllerGains:
        """A copy with each ``"group.name"`` in ``factors`` multiplied by its factor."""
        out = self
        for full_name, factor in factors.items():
            out = out.with_param(full_name, out.value(full_name) * factor)
        return out


_GROUPS = ("pid_attitude", "pid_rate", "posCtlPid", "velCtlPid")


class UnknownParamError(InputError, KeyError):
    """A parameter name that is not in the registry (:data:`petriplan.drone.PARAMETERS`)."""


def _split(full_name: str) -> tuple[str, str]:
    group, _, name = str(full_name).partition(".")
    if group not in _GROUPS or not name:
        raise UnknownParamError(f"unknown parameter {full_name!r}", field=str(full_name))
    sub = {
        "pid_attitude": AttitudePidGains,
        "pid_rate": RatePidGains,
        "posCtlPid": PositionPidGains,
        "velCtlPid": VelocityPidGains,
    }[group]
    if name not in {f.name for f in dataclasses.fields(sub)}:
        raise UnknownParamError(f"unknown parameter {full_name!r}", field=str(full_name))
    return group, name


_C_TYPE_RANGES = {
    "uint8": (0, 2**8 - 1),
    "uint16": (0, 2**16 - 1),
    "uint32": (0, 2**32 - 1),
    "int8": (-(2**7), 2**7 - 1),
    "int16": (-(2**15), 2**15 - 1),
    "int32": (-(2**31), 2**31 - 1),
}


@dataclass(frozen=True)
class ParamSpec:
    """One run-time parameter: firmware group and name, C storage type, access, meaning."""

    group: str
    name: str
    c_type: str
    read_only: bool
    doc: str

    def __post_init__(self) -> None:
        if self.c_type not in (*_C_TYPE_RANGES, "float"):
            raise InternalError(f"parameter {self.full_name}: unknown c_type {self.c_type!r}")

    @property
    def full_name(self) -> str:
        return f"{self.group}.{self.name}"

    def coerce(self, value: float) -> float:
        """``value`` as the firmware would store it (float32 or an in-range integer).

        Raises :class:`InputError` (field = the full name) if it does not fit the type.
        """
        if isinstance(value, (bool, np.bool_)):
            value = int(value)
        if not isinstance(value, (int, float, np.integer, np.floating)) or not math.isfinite(value):
            raise InputError(f"must be a finite number, got {value!r}", field=self.full_name)
        if self.c_type == "float":
            return float(np.float32(value))
        lo, hi = _C_TYPE_RANGES[self.c_type]
        if value != int(value) or not lo <= value <= hi:
            raise InputError(
                f"must be an integer in {lo}..{hi} ({self.c_type}), got {value!r}",
                field=self.full_name,
            )
        return float(int(value))
