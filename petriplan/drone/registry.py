"""The registry of the simulated Crazyflie's run-time parameters (a firmware param-TOC subset).

:data:`PARAMETERS` lists every parameter as a :class:`ParamSpec` keyed by its firmware name;
:func:`param_table` builds the per-drone ``(N_PARAM_ROWS, N)`` array the kernels read, with
the firmware defaults (the controller gains from :class:`ControllerGains`, the others from
the firmware sources named beside each).  After the registry's rows come hidden ones: the
build-time integration limits and the values the firmware reads only at boot
(:func:`latch_boot_parameters`).  The ``P_*`` constants are the rows the kernels use.
"""

from __future__ import annotations

import math

import numpy as np

from petriplan.drone import controllers
from petriplan.drone.params import (
    ATTITUDE_RATE_HZ,
    POSITION_RATE_HZ,
    ControllerGains,
    ParamSpec,
    UnknownParamError,
)
from petriplan.errors import InputError

__all__ = [
    "ParamSpec",
    "PARAMETERS",
    "PARAM_INDEX",
    "N_PARAM_ROWS",
    "param_spec",
    "param_table",
    "latch_boot_parameters",
    "lowpass_coefficients",
    "UnknownParamError",
    "ReadOnlyParamError",
]


def lowpass_coefficients(
    sample_hz: float = POSITION_RATE_HZ, cutoff_hz: float = 20.0
) -> np.ndarray:
    """Second-order Butterworth low-pass ``[b0, b1, b2, a1, a2]`` as ``filter.c`` builds it
    (the position and velocity PIDs filter their D term at 20 Hz by default)."""
    ohm = math.tan(math.pi * cutoff_hz / sample_hz)
    c = 1.0 + 2.0 * math.cos(math.pi / 4.0) * ohm + ohm * ohm
    b0 = ohm * ohm / c
    return np.array(
        [
            b0,
            2.0 * b0,
            b0,
            2.0 * (ohm * ohm - 1.0) / c,
            (1.0 - 2.0 * math.cos(math.pi / 4.0) * ohm + ohm * ohm) / c,
        ]
    )


class ReadOnlyParamError(InputError):
    """A write to a read-only parameter."""


def _attitude_specs() -> list[ParamSpec]:
    specs: list[ParamSpec] = []
    for axis in ("roll", "pitch", "yaw"):
        for term, what in (
            ("kp", "proportional"),
            ("ki", "integral"),
            ("kd", "derivative"),
            ("kff", "feed-forward"),
        ):
            specs.append(
                ParamSpec(
                    "pid_attitude",
                    f"{axis}_{term}",
                    "float",
                    False,
                    f"{what} gain of the {axis} attitude PID (deg -> deg/s)",
                )
            )
    specs.append(
        ParamSpec(
            "pid_attitude",
            "yawMaxDelta",
            "float",
            False,
            "max lead of the yaw setpoint over the measured yaw in yaw-rate modes [deg], 0 = off",
        )
    )
    specs += [
        ParamSpec(
            "pid_attitude",
            "attFiltEn",
            "int8",
            False,
            "low-pass the attitude PIDs' D term (read at boot, as the firmware's pidInit)",
        ),
        ParamSpec("pid_attitude", "attFiltCut", "float", False, "its cut-off [Hz] (read at boot)"),
    ]
    return specs


def _rate_specs() -> list[ParamSpec]:
    specs: list[ParamSpec] = []
    for axis in ("roll", "pitch", "yaw"):
        for term, what in (
            ("kp", "proportional"),
            ("ki", "integral"),
            ("kd", "derivative"),
            ("kff", "feed-forward"),
        ):
            specs.append(
                ParamSpec(
                    "pid_rate",
                    f"{axis}_{term}",
                    "float",
                    False,
                    f"{what} gain of the {axis} rate PID (deg/s -> int16 units)",
                )
            )
    specs.append(
        ParamSpec(
            "pid_rate",
            "rateFiltEn",
            "int8",
            False,
            "low-pass the rate PIDs' D term (read at boot, as the firmware's pidInit)",
        )
    )
    for axis in ("x", "y", "z"):
        specs.append(
            ParamSpec(
                "pid_rate", f"om{axis}FiltCut", "float", False, f"its {axis} cut-off [Hz] (boot)"
            )
        )
    return specs


def _position_specs() -> list[ParamSpec]:
    specs: list[ParamSpec] = []
    for axis in ("x", "y", "z"):
        for term, what in (
            ("Kp", "proportional"),
            ("Ki", "integral"),
            ("Kd", "derivative"),
            ("Kff", "feed-forward"),
        ):
            specs.append(
                ParamSpec(
                    "posCtlPid",
                    f"{axis}{term}",
                    "float",
                    False,
                    f"{what} gain of the {axis} position PID (m -> m/s)",
                )
            )
    specs += [
        ParamSpec("posCtlPid", "thrustBase", "uint16", False, "approximate hover thrust [PWM]"),
        ParamSpec("posCtlPid", "thrustMin", "uint16", False, "minimum thrust output [PWM]"),
        ParamSpec("posCtlPid", "rLimit", "float", False, "roll limit of the velocity PID [deg]"),
        ParamSpec("posCtlPid", "pLimit", "float", False, "pitch limit of the velocity PID [deg]"),
        ParamSpec("posCtlPid", "xVelMax", "float", False, "max body-x velocity setpoint [m/s]"),
        ParamSpec("posCtlPid", "yVelMax", "float", False, "max body-y velocity setpoint [m/s]"),
        ParamSpec("posCtlPid", "zVelMax", "float", False, "max z velocity setpoint [m/s]"),
    ]
    for axis in ("x", "y", "z"):
        for term, what in (
            ("Kp", "proportional"),
            ("Ki", "integral"),
            ("Kd", "derivative"),
            ("KFF", "feed-forward"),
        ):
            out = "deg" if axis != "z" else "thrust/1000"
            specs.append(
                ParamSpec(
                    "velCtlPid",
                    f"v{axis}{term}",
                    "float",
                    False,
                    f"{what} gain of the v{axis} velocity PID (m/s -> {out})",
                )
            )
    return specs


def _gain_specs() -> list[ParamSpec]:
    return [*_attitude_specs(), *_rate_specs(), *_position_specs()]


#: Other parameters: the estimator's and controller's selectors (stored; the controller is
#: read by :mod:`petriplan.drone.controllers`), the external-position estimator's
#: (:mod:`petriplan.drone.estimator`; ``kalman.resetEstimation`` reads back 0 after the next
#: step, like the firmware's flag) and the firmware's identification.
_OTHER_SPECS = [
    ParamSpec(
        "stabilizer",
        "estimator",
        "uint8",
        False,
        "estimator: 0 auto, 1 complementary, 2 kalman (no effect: the sim's estimate is "
        "the true state, delayed and noised)",
    ),
    ParamSpec(
        "stabilizer",
        "controller",
        "uint8",
        False,
        "controller: 0 auto (PID), 1 PID, 2 Mellinger, 3 INDI, 4 Brescianini; 5 Lee is "
        "accepted but runs the PID (not simulated)",
    ),
    ParamSpec(
        "kalman",
        "resetEstimation",
        "uint8",
        False,
        "write 1 to reset the estimator (the external-position estimate restarts at "
        "initialX/Y/Z); self-clears",
    ),
    ParamSpec(
        "commander", "enHighLevel", "uint8", False, "legacy switch, no effect (as in the firmware)"
    ),
    ParamSpec("kalman", "initialX", "float", False, "x the estimate restarts at on a reset [m]"),
    ParamSpec("kalman", "initialY", "float", False, "y the estimate restarts at on a reset [m]"),
    ParamSpec("kalman", "initialZ", "float", False, "z the estimate restarts at on a reset [m]"),
    ParamSpec(
        "kalman",
        "initialYaw",
        "float",
        False,
        "yaw the estimate of a drone on external positions restarts at on a reset [rad]",
    ),
    ParamSpec(
        "kalman", "pNAcc_xy", "float", False, "process noise of the x/y acceleration [m/s^2]"
    ),
    ParamSpec("kalman", "pNAcc_z", "float", False, "process noise of the z acceleration [m/s^2]"),
    ParamSpec(
        "locSrv", "extPosStdDev", "float", False, "std dev of external positions (extpos) [m]"
    ),
    ParamSpec(
        "locSrv", "extQuatStdDev", "float", False, "std dev of external quaternions (extpose)"
    ),
    ParamSpec(
        "motorPowerSet",
        "enable",
        "uint8",
        False,
        "override the controller: 1 each motor its mN, 2 all m1, 3 m1 battery-compensated",
    ),
    *(
        ParamSpec("motorPowerSet", f"m{i}", "uint16", False, f"motor power for m{i} [PWM]")
        for i in range(1, 5)
    ),
    ParamSpec("pm", "lowVoltage", "float", False, "battery low below this for 5 s [V]"),
    ParamSpec(
        "pm", "criticalLowVoltage", "float", False, "shut down below this for 5 s when low [V]"
    ),
    ParamSpec("firmware", "revision0", "uint32", True, "bytes 0-7 of the firmware revision"),
    ParamSpec("firmware", "revision1", "uint16", True, "bytes 8-11 of the firmware revision"),
    ParamSpec("firmware", "modified", "uint8", True, "nonzero: firmware has local changes"),
]

#: Ordered registry of every run-time parameter (a firmware param-TOC subset).
PARAMETERS: tuple[ParamSpec, ...] = (*_gain_specs(), *_OTHER_SPECS, *controllers.PARAM_SPECS)
PARAM_INDEX: dict[str, int] = {s.full_name: i for i, s in enumerate(PARAMETERS)}

_OTHER_DEFAULTS = {
    "stabilizer.estimator": 0,
    "stabilizer.controller": 0,
    "kalman.resetEstimation": 0,
    "commander.enHighLevel": 0,
    # platform_defaults.h ATTITUDE_LPF_* / ATTITUDE_*_RATE_LPF_*
    "pid_attitude.attFiltEn": 0,
    "pid_attitude.attFiltCut": 15.0,
    "pid_rate.rateFiltEn": 0,
    "pid_rate.omxFiltCut": 30.0,
    "pid_rate.omyFiltCut": 30.0,
    "pid_rate.omzFiltCut": 30.0,
    "kalman.initialX": 0.0,
    "kalman.initialY": 0.0,
    "kalman.initialZ": 0.0,
    "kalman.initialYaw": 0.0,
    # kalman_core_params_defaults.h (the quadrotor build) and crtp_localization_service.c
    "kalman.pNAcc_xy": 0.5,
    "kalman.pNAcc_z": 1.0,
    "locSrv.extPosStdDev": 0.01,
    "locSrv.extQuatStdDev": 4.5e-3,
    # platform_defaults_cf2.h DEFAULT_BAT_LOW_VOLTAGE / DEFAULT_BAT_CRITICAL_LOW_VOLTAGE
    "motorPowerSet.enable": 0,
    **{f"motorPowerSet.m{i}": 0 for i in range(1, 5)},
    "pm.lowVoltage": 3.2,
    "pm.criticalLowVoltage": 3.0,
    # The revision of the firmware tree this controller was written from (2a18fc299d7b).
    "firmware.revision0": 0x2A18FC29,
    "firmware.revision1": 0x9D7B,
    "firmware.modified": 1,
    **controllers.DEFAULTS,
}

# Hidden per-drone columns after the registry: the build-time integration limits.
_HIDDEN = (
    "pid_attitude.roll_ilimit",
    "pid_attitude.pitch_ilimit",
    "pid_attitude.yaw_ilimit",
    "pid_rate.roll_ilimit",
    "pid_rate.pitch_ilimit",
    "pid_rate.yaw_ilimit",
)
#: Then the values the firmware reads once at boot (``attitudeControllerInit``): the two
#: filter switches and the four low-pass coefficient sets ``[b0, b1, b2, a1, a2]``
#: (attitude, rate x, rate y, rate z), written by :func:`latch_boot_parameters`.
N_BOOT = 2 + 4 * 5
N_PARAM_ROWS = len(PARAMETERS) + len(_HIDDEN) + N_BOOT


def param_spec(full_name: str) -> ParamSpec:
    """The :class:`ParamSpec` of ``"group.name"``.

    Raises
    ------
    UnknownParamError
        If no parameter has that name.
    """
    try:
        return PARAMETERS[PARAM_INDEX[full_name]]
    except (KeyError, TypeError):
        raise UnknownParamError(f"unknown parameter {full_name!r}", field=str(full_name)) from None


def param_table(gains: ControllerGains, n_drones: int) -> np.ndarray:
    """The ``(N_PARAM_ROWS, n_drones)`` per-drone parameter array for ``gains``."""
    col = np.empty(N_PARAM_ROWS)
    for i, spec in enumerate(PARAMETERS):
        default = _OTHER_DEFAULTS.get(spec.full_name)
        value = gains.value(spec.full_name) if default is None else default
        col[i] = spec.coerce(value)
    for j, name in enumerate(_HIDDEN):
        col[len(PARAMETERS) + j] = gains.value(name)
    prm = np.repeat(col[:, None], n_drones, axis=1)
    latch_boot_parameters(prm, np.arange(n_drones))
    return prm


def latch_boot_parameters(prm: np.ndarray, idx: np.ndarray) -> None:
    """Copy what the firmware reads at boot into the hidden rows of drones ``idx``: the
    attitude/rate filter switches and their low-pass coefficients (``pidInit`` /
    ``lpf2pInit`` at 500 Hz; a cut-off <= 0 leaves the coefficients 0, as ``lpf2pInit``)."""
    prm[P_FILT_ON, idx] = prm[_p("pid_attitude.attFiltEn"), idx] != 0
    prm[P_FILT_ON + 1, idx] = prm[_p("pid_rate.rateFiltEn"), idx] != 0
    cuts = ("pid_attitude.attFiltCut", "pid_rate.omxFiltCut", "pid_rate.omyFiltCut")
    for j, name in enumerate((*cuts, "pid_rate.omzFiltCut")):
        for i in np.atleast_1d(idx):
            cut = float(prm[_p(name), i])
            coef = lowpass_coefficients(ATTITUDE_RATE_HZ, cut) if cut > 0 else np.zeros(5)
            prm[P_FILT_COEF + 5 * j : P_FILT_COEF + 5 * j + 5, i] = coef


def _p(name: str) -> int:
    return PARAM_INDEX[name] if name in PARAM_INDEX else len(PARAMETERS) + _HIDDEN.index(name)


# Column indices the kernel uses (module constants are frozen into compiled code).
P_ATT = _p("pid_attitude.roll_kp")  # roll kp, ki, kd, kff, pitch ..., yaw ... (4 per axis)
P_YAW_MAX_DELTA = _p("pid_attitude.yawMaxDelta")
P_RATE = _p("pid_rate.roll_kp")
P_POS = _p("posCtlPid.xKp")  # xKp, xKi, xKd, xKff, y..., z...
P_THRUST_BASE = _p("posCtlPid.thrustBase")
P_THRUST_MIN = _p("posCtlPid.thrustMin")
P_R_LIMIT = _p("posCtlPid.rLimit")
P_P_LIMIT = _p("posCtlPid.pLimit")
P_X_VEL_MAX = _p("posCtlPid.xVelMax")
P_Y_VEL_MAX = _p("posCtlPid.yVelMax")
P_Z_VEL_MAX = _p("posCtlPid.zVelMax")
P_VEL = _p("velCtlPid.vxKp")
P_ATT_ILIM = _p("pid_attitude.roll_ilimit")
P_RATE_ILIM = _p("pid_rate.roll_ilimit")
P_FILT_ON = len(PARAMETERS) + len(_HIDDEN)  # attitude, rate (latched at boot)
P_FILT_COEF = P_FILT_ON + 2  # 4 sets of 5 low-pass coefficients
P_RESET_ESTIMATION = _p("kalman.resetEstimation")
P_CONTROLLER = _p("stabilizer.controller")
P_INITIAL_X = _p("kalman.initialX")  # then initialY, initialZ
P_INITIAL_YAW = _p("kalman.initialYaw")
P_PN_ACC_XY = _p("kalman.pNAcc_xy")
P_PN_ACC_Z = _p("kalman.pNAcc_z")
P_EXT_POS_STD = _p("locSrv.extPosStdDev")
P_EXT_QUAT_STD = _p("locSrv.extQuatStdDev")
P_MOTOR_SET_ENABLE = _p("motorPowerSet.enable")
P_MOTOR_SET = _p("motorPowerSet.m1")  # then m2, m3, m4
P_PM_LOW_V = _p("pm.lowVoltage")
P_PM_CRIT_V = _p("pm.criticalLowVoltage")
#: first row of :mod:`petriplan.drone.controllers`' parameters
P_OTHER = len(_gain_specs()) + len(_OTHER_SPECS)
