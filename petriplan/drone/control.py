"""Firmware-like cascaded PID control of the Crazyflie, vectorised over drones.

This re-expresses, in numpy, what the firmware's ``controller_pid`` does (files
``controller_pid.c``, ``position_controller_pid.c``, ``attitude_pid_controller.c``,
``pid.c``, ``filter.c`` and ``power_distribution_quadrotor.c`` of bitcraze/crazyflie-firmware,
read at commit 2a18fc2; no code is copied).  One firmware tick is 1 ms:

* every 10th tick (100 Hz) the position PID (m -> m/s, yaw-aligned body axes for x/y) and
  the velocity PID (m/s -> roll/pitch [deg] and thrust) run: ``pitch = -PID(vx_body)``,
  ``roll = -PID(vy_body)``, ``thrust = 1000 PID(vz) + thrustBase``, at least ``thrustMin``;
  roll/pitch are clipped to ``rLimit``/``pLimit``;
* every 2nd tick (500 Hz) the yaw setpoint is integrated (yaw-rate modes), the attitude PID
  (deg -> deg/s) and the rate PID (deg/s -> int16 actuator units, saturated to +-32767) run;
* every tick the legacy mixer turns thrust, roll, pitch, yaw into four PWM ratios
  (``m1 = T - r + p + y``, ``m2 = T - r - p - y``, ``m3 = T + r - p + y``,
  ``m4 = T + r + p - y`` with ``r = roll/2``, ``p = pitch/2``); if a motor exceeds 65535 all
  four are lowered by the excess, and none goes below 0.

Conventions are the firmware's: angles in degrees, the attitude fed to the controller has the
*legacy inverted pitch* (``pitch_legacy = -pitch_ENU``, positive = nose up), the rate loop
sees the gyro as ``(gx, -gy, gz)``, the yaw output is negated before mixing, and a
controller thrust of 0 turns the motors off and re-initialises every PID.  A change of the
setpoint's mode set also re-initialises the PIDs ("to prevent control bump").

Every tunable number is a per-drone run-time parameter keyed by its firmware name (see
:data:`PARAMETERS`); the kernels read them from an array of shape ``(n_params, N)`` so the
step stays vectorised (the registry is :mod:`petriplan.drone.registry`).  The attitude and
rate PIDs' optional D-term low-passes (``attFiltEn``, ``rateFiltEn``; off by default) are
honoured as the firmware reads them, at boot.  The battery-voltage thrust compensation (on
by default) and ``motorPowerSet`` sit between :func:`mixer_uncapped` and the motors
(:mod:`petriplan.drone.battery`, :mod:`petriplan.drone.kernel`).  Not modelled: the
supervisor, the thrust lock and watchdogs of the commander (the CRTP layer's job).
"""

from __future__ import annotations

import numpy as np

from petriplan.drone import controllers
from petriplan.drone.model import any_true, jitable, select
from petriplan.drone.params import ATTITUDE_RATE_HZ, POSITION_RATE_HZ, PWM_MAX
from petriplan.drone.registry import (
    N_PARAM_ROWS,
    P_ATT,
    P_ATT_ILIM,
    P_CONTROLLER,
    P_FILT_COEF,
    P_FILT_ON,
    P_OTHER,
    P_P_LIMIT,
    P_POS,
    P_R_LIMIT,
    P_RATE,
    P_RATE_ILIM,
    P_RESET_ESTIMATION,
    P_THRUST_BASE,
    P_THRUST_MIN,
    P_VEL,
    P_X_VEL_MAX,
    P_Y_VEL_MAX,
    P_YAW_MAX_DELTA,
    P_Z_VEL_MAX,
    PARAM_INDEX,
    PARAMETERS,
    ParamSpec,
    ReadOnlyParamError,
    UnknownParamError,
    latch_boot_parameters,
    lowpass_coefficients,
    param_spec,
    param_table,
)
from petriplan.drone.setpoints import (
    MODE_ABS,
    MODE_DISABLE,
    MODE_VELOCITY,
    S_MODE_PITCH,
    S_MODE_QUAT,
    S_MODE_ROLL,
    S_MODE_X,
    S_MODE_Y,
    S_MODE_YAW,
    S_MODE_Z,
    S_PITCH,
    S_POS_X,
    S_POS_Y,
    S_POS_Z,
    S_RATE_PITCH,
    S_RATE_ROLL,
    S_RATE_YAW,
    S_ROLL,
    S_SIGNATURE,
    S_THRUST,
    S_VEL_BODY,
    S_VEL_X,
    S_VEL_Y,
    S_VEL_Z,
    S_YAW,
)

__all__ = [
    # re-exported from petriplan.drone.registry (the parameter registry)
    "ParamSpec",
    "PARAMETERS",
    "PARAM_INDEX",
    "N_PARAM_ROWS",
    "P_CONTROLLER",
    "P_RESET_ESTIMATION",
    "param_spec",
    "param_table",
    "latch_boot_parameters",
    "lowpass_coefficients",
    "UnknownParamError",
    "ReadOnlyParamError",
    # the kernels
    "controller_kernel",
    "mixer_kernel",
    "mixer_uncapped",
    "power_cap",
    "cap_angle",
    "initial_control_memory",
]


# ---------------------------------------------------------------------------------------
# Controller memory: one column per drone.  Position-stage PIDs (x, y, z, vx, vy, vz) keep
# integral, previous measurement and two low-pass delay elements; attitude and rate PIDs
# keep integral and previous measurement.

C_POSPID = 0  # 6 PIDs x 4
C_ATTPID = 24  # 3 PIDs x 2
C_RATEPID = 30  # 3 PIDs x 2
C_ATT_DES_ROLL, C_ATT_DES_PITCH, C_ATT_DES_YAW = 36, 37, 38
C_RATE_DES_ROLL, C_RATE_DES_PITCH, C_RATE_DES_YAW = 39, 40, 41
C_ACT_THRUST = 42
C_OUT_ROLL, C_OUT_PITCH, C_OUT_YAW = 43, 44, 45
C_CTRL_THRUST = 46
C_PREV_SIGNATURE = 47
C_EST = 48  # last estimate fed to the position stage: x, y, z, vx, vy, vz (for logging)
C_PREV_CONTROLLER = 54  # stabilizer.controller at the previous tick
C_OTHER = 55  # first row of the other controllers' state (petriplan.drone.controllers)
C_ATT_FILT = C_OTHER + controllers.N_MEM  # 2 low-pass delays for each attitude/rate PID
N_CONTROL = C_ATT_FILT + 12

POS_DT_S = 1.0 / POSITION_RATE_HZ
ATT_DT_S = 1.0 / ATTITUDE_RATE_HZ
_POS_PID_ILIMIT = 5000.0  # pid.h DEFAULT_PID_INTEGRATION_LIMIT
_RP_LIMIT_OVERHEAD = 1.10
_VEL_MAX_OVERHEAD = 1.10
_VZ_OUTPUT_LIMIT = (PWM_MAX // 2) / 1000.0


def initial_control_memory(n_drones: int) -> np.ndarray:
    mem = np.zeros((N_CONTROL, n_drones))
    mem[C_PREV_SIGNATURE] = -1.0  # forces a PID reset on the first tick
    mem[C_PREV_CONTROLLER] = -1.0  # and the other controllers' init
    return mem


@jitable
def cap_angle(a):
    """Wrap degrees into [-180, 180] as the firmware's ``capAngle`` does (its while loops:
    subtract 360 while above 180, add 360 while below -180), so +180 and -180 stay as they
    are: a yaw setpoint of exactly 180 deg turns the drone the positive way."""
    over = a - 360.0 * np.ceil((a - 180.0) / 360.0)
    under = a + 360.0 * np.ceil((-180.0 - a) / 360.0)
    return select(a > 180.0, over, select(a < -180.0, under, a))


@jitable
def _clip(x, lim):
    return np.minimum(np.maximum(x, -lim), lim)


@jitable
def _pid_pos(desired, measured, mem, base, prm, pbase, olimit, active, fc):
    """One ``pidUpdate`` of a position-stage PID with its D-term low-pass; the state in
    ``mem[base:base+4]`` only advances where ``active`` (the firmware skips the call)."""
    error = desired - measured
    raw = (mem[base + 1] - measured) / POS_DT_S
    d0 = raw - mem[base + 2] * fc[3] - mem[base + 3] * fc[4]
    deriv = d0 * fc[0] + mem[base + 2] * fc[1] + mem[base + 3] * fc[2]
    integ = _clip(mem[base] + error * POS_DT_S, _POS_PID_ILIMIT)
    out = prm[pbase] * error + prm[pbase + 2] * deriv + prm[pbase + 1] * integ
    out = out + prm[pbase + 3] * desired
    out = select(olimit != 0.0, _clip(out, olimit), out)
    mem[base + 3] = select(active, mem[base + 2], mem[base + 3])
    mem[base + 2] = select(active, d0, mem[base + 2])
    mem[base + 1] = select(active, measured, mem[base + 1])
    mem[base] = select(active, integ, mem[base])
    return out


@jitable
def _pid_att(desired, measured, mem, base, prm, pbase, ilimit, dt, is_yaw, fi):
    """One ``pidUpdate`` of an attitude (``fi`` 0-2) or rate (3-5) PID, without output limit;
    its D term passes the low-pass where the boot-time switch is on (the delays in
    ``mem[C_ATT_FILT + 2 fi ...]`` advance only then, and a PID reset keeps them)."""
    error = desired - measured
    delta = mem[base + 1] - measured
    if is_yaw:
        error = select(error > 180.0, error - 360.0, select(error < -180.0, error + 360.0, error))
        delta = select(delta > 180.0, delta - 360.0, select(delta < -180.0, delta + 360.0, delta))
    raw = delta / dt
    on = prm[P_FILT_ON + (0 if fi < 3 else 1)] != 0.0
    fb = C_ATT_FILT + 2 * fi
    if any_true(on):
        c = P_FILT_COEF + 5 * (0 if fi < 3 else fi - 2)
        d0 = raw - mem[fb] * prm[c + 3] - mem[fb + 1] * prm[c + 4]
        filtered = d0 * prm[c] + mem[fb] * prm[c + 1] + mem[fb + 1] * prm[c + 2]
        mem[fb + 1] = select(on, mem[fb], mem[fb + 1])
        mem[fb] = select(on, d0, mem[fb])
        raw = select(on, filtered, raw)
    integ = mem[base] + error * dt
    integ = select(ilimit != 0.0, _clip(integ, ilimit), integ)
    out = prm[pbase] * error + prm[pbase + 2] * raw + prm[pbase + 1] * integ
    out = out + prm[pbase + 3] * desired
    mem[base] = integ
    mem[base + 1] = measured
    return out


@jitable
def _saturate_int16(x):
    return np.trunc(np.minimum(np.maximum(x, -32767.0), 32767.0))


@jitable
def _reinitialize(mask, mem, px, py, pz, roll, pitch, yaw):
    """``controllerPidReinitialize`` where ``mask``: PIDs and filters reset, attitude
    setpoint roll/pitch set to the measured attitude."""
    if not any_true(mask):
        return
    for j in range(6):
        b = C_POSPID + 4 * j
        mem[b] = select(mask, 0.0, mem[b])
        mem[b + 2] = select(mask, 0.0, mem[b + 2])
        mem[b + 3] = select(mask, 0.0, mem[b + 3])
    mem[C_POSPID + 1] = select(mask, px, mem[C_POSPID + 1])
    mem[C_POSPID + 5] = select(mask, py, mem[C_POSPID + 5])
    mem[C_POSPID + 9] = select(mask, pz, mem[C_POSPID + 9])
    for j in range(3, 6):
        mem[C_POSPID + 4 * j + 1] = select(mask, 0.0, mem[C_POSPID + 4 * j + 1])
    for j in range(3):
        mem[C_ATTPID + 2 * j] = select(mask, 0.0, mem[C_ATTPID + 2 * j])
        mem[C_RATEPID + 2 * j] = select(mask, 0.0, mem[C_RATEPID + 2 * j])
        mem[C_RATEPID + 2 * j + 1] = select(mask, 0.0, mem[C_RATEPID + 2 * j + 1])
    mem[C_ATTPID + 1] = select(mask, roll, mem[C_ATTPID + 1])
    mem[C_ATTPID + 3] = select(mask, pitch, mem[C_ATTPID + 3])
    mem[C_ATTPID + 5] = select(mask, yaw, mem[C_ATTPID + 5])
    mem[C_ATT_DES_ROLL] = select(mask, roll, mem[C_ATT_DES_ROLL])
    mem[C_ATT_DES_PITCH] = select(mask, pitch, mem[C_ATT_DES_PITCH])


@jitable
def _yaw_setpoint(yaw, mem, prm, sp):
    """Integrate the yaw setpoint (yaw-rate modes, with the ``yawMaxDelta`` lead limit) or
    take it from the setpoint (absolute modes) into ``mem[C_ATT_DES_YAW]``."""
    yaw_vel = sp[S_MODE_YAW] == MODE_VELOCITY
    yaw_abs = (sp[S_MODE_YAW] == MODE_ABS) | (sp[S_MODE_QUAT] == MODE_ABS)
    yd = cap_angle(mem[C_ATT_DES_YAW] + sp[S_RATE_YAW] * ATT_DT_S)
    ymd = prm[P_YAW_MAX_DELTA]
    delta = cap_angle(yd - yaw)
    yd = select((ymd != 0.0) & (delta > ymd), yaw + ymd, yd)
    yd = select((ymd != 0.0) & (delta < -ymd), yaw - ymd, yd)
    yd = select(yaw_vel, yd, select(yaw_abs, sp[S_YAW], mem[C_ATT_DES_YAW]))
    mem[C_ATT_DES_YAW] = cap_angle(yd)


@jitable
def _velocity_setpoint(px, py, pz, cy, sy, mem, prm, sp, fc):
    """The position PIDs (yaw-aligned body x/y, world z) where the axis is absolute, else
    the setpoint's velocity; returns the velocity setpoint ``(body x, body y, z)``."""
    x_abs = sp[S_MODE_X] == MODE_ABS
    y_abs = sp[S_MODE_Y] == MODE_ABS
    z_abs = sp[S_MODE_Z] == MODE_ABS
    body = sp[S_VEL_BODY] != 0.0
    out_x = _pid_pos(
        sp[S_POS_X] * cy + sp[S_POS_Y] * sy,
        px * cy + py * sy,
        mem,
        C_POSPID,
        prm,
        P_POS,
        prm[P_X_VEL_MAX] * _VEL_MAX_OVERHEAD,
        x_abs,
        fc,
    )
    out_y = _pid_pos(
        -sp[S_POS_X] * sy + sp[S_POS_Y] * cy,
        -px * sy + py * cy,
        mem,
        C_POSPID + 4,
        prm,
        P_POS + 4,
        prm[P_Y_VEL_MAX] * _VEL_MAX_OVERHEAD,
        y_abs,
        fc,
    )
    out_z = _pid_pos(
        sp[S_POS_Z],
        pz,
        mem,
        C_POSPID + 8,
        prm,
        P_POS + 8,
        np.maximum(prm[P_Z_VEL_MAX], 0.5) * _VEL_MAX_OVERHEAD,
        z_abs,
        fc,
    )
    gvx = sp[S_VEL_X]
    gvy = sp[S_VEL_Y]
    svx = select(x_abs, out_x, select(body, gvx, gvx * cy + gvy * sy))
    svy = select(y_abs, out_y, select(body, gvy, gvy * cy - gvx * sy))
    svz = select(z_abs, out_z, sp[S_VEL_Z])
    return svx, svy, svz


@jitable
def _velocity_stage(svx, svy, svz, vx, vy, vz, cy, sy, mem, prm, fc):
    """The velocity PIDs: desired roll/pitch [deg] and the actuator thrust, into ``mem``."""
    pitch_des = -_pid_pos(
        svx,
        vx * cy + vy * sy,
        mem,
        C_POSPID + 12,
        prm,
        P_VEL,
        prm[P_P_LIMIT] * _RP_LIMIT_OVERHEAD,
        True,
        fc,
    )
    roll_des = -_pid_pos(
        svy,
        -vx * sy + vy * cy,
        mem,
        C_POSPID + 16,
        prm,
        P_VEL + 4,
        prm[P_R_LIMIT] * _RP_LIMIT_OVERHEAD,
        True,
        fc,
    )
    mem[C_ATT_DES_ROLL] = _clip(roll_des, prm[P_R_LIMIT])
    mem[C_ATT_DES_PITCH] = _clip(pitch_des, prm[P_P_LIMIT])
    raw = _pid_pos(svz, vz, mem, C_POSPID + 20, prm, P_VEL + 8, _VZ_OUTPUT_LIMIT, True, fc)
    thrust = np.maximum(raw * 1000.0 + prm[P_THRUST_BASE], prm[P_THRUST_MIN])
    mem[C_ACT_THRUST] = np.minimum(np.maximum(thrust, 0.0), float(PWM_MAX))


@jitable
def _position_stage(px, py, pz, vx, vy, vz, yaw, mem, prm, sp, fc):
    """The 100 Hz position and velocity loops."""
    cy = np.cos(np.radians(yaw))
    sy = np.sin(np.radians(yaw))
    svx, svy, svz = _velocity_setpoint(px, py, pz, cy, sy, mem, prm, sp, fc)
    _velocity_stage(svx, svy, svz, vx, vy, vz, cy, sy, mem, prm, fc)


@jitable
def _attitude_stage(roll, pitch, yaw, gx, gy, gz, mem, prm, sp):
    """The 500 Hz attitude and rate loops (manual thrust/roll/pitch where the setpoint
    disables an axis); the int16 rate outputs go to ``mem[C_OUT_*]``."""
    mem[C_ACT_THRUST] = select(sp[S_MODE_Z] == MODE_DISABLE, sp[S_THRUST], mem[C_ACT_THRUST])
    manual_xy = (sp[S_MODE_X] == MODE_DISABLE) | (sp[S_MODE_Y] == MODE_DISABLE)
    mem[C_ATT_DES_ROLL] = select(manual_xy, sp[S_ROLL], mem[C_ATT_DES_ROLL])
    mem[C_ATT_DES_PITCH] = select(manual_xy, sp[S_PITCH], mem[C_ATT_DES_PITCH])
    rr = _pid_att(
        mem[C_ATT_DES_ROLL], roll, mem, C_ATTPID, prm, P_ATT, prm[P_ATT_ILIM], ATT_DT_S, False, 0
    )
    pr = _pid_att(
        mem[C_ATT_DES_PITCH],
        pitch,
        mem,
        C_ATTPID + 2,
        prm,
        P_ATT + 4,
        prm[P_ATT_ILIM + 1],
        ATT_DT_S,
        False,
        1,
    )
    yr = _pid_att(
        mem[C_ATT_DES_YAW],
        yaw,
        mem,
        C_ATTPID + 4,
        prm,
        P_ATT + 8,
        prm[P_ATT_ILIM + 2],
        ATT_DT_S,
        True,
        2,
    )
    rr = select(sp[S_MODE_ROLL] == MODE_VELOCITY, sp[S_RATE_ROLL], rr)
    pr = select(sp[S_MODE_PITCH] == MODE_VELOCITY, sp[S_RATE_PITCH], pr)
    mem[C_RATE_DES_ROLL] = rr
    mem[C_RATE_DES_PITCH] = pr
    mem[C_RATE_DES_YAW] = yr
    mem[C_OUT_ROLL] = _saturate_int16(
        _pid_att(rr, gx, mem, C_RATEPID, prm, P_RATE, prm[P_RATE_ILIM], ATT_DT_S, False, 3)
    )
    mem[C_OUT_PITCH] = _saturate_int16(
        _pid_att(
            pr, -gy, mem, C_RATEPID + 2, prm, P_RATE + 4, prm[P_RATE_ILIM + 1], ATT_DT_S, False, 4
        )
    )
    mem[C_OUT_YAW] = -_saturate_int16(
        _pid_att(
            yr, gz, mem, C_RATEPID + 4, prm, P_RATE + 8, prm[P_RATE_ILIM + 2], ATT_DT_S, False, 5
        )
    )


@jitable
def _output_thrust(px, py, pz, roll, pitch, yaw, mem):
    """The controller's thrust; a thrust of 0 turns the motors off and resets every PID."""
    thrust = mem[C_ACT_THRUST]
    off = thrust == 0.0
    mem[C_CTRL_THRUST] = thrust
    mem[C_OUT_ROLL] = select(off, 0.0, mem[C_OUT_ROLL])
    mem[C_OUT_PITCH] = select(off, 0.0, mem[C_OUT_PITCH])
    mem[C_OUT_YAW] = select(off, 0.0, mem[C_OUT_YAW])
    _reinitialize(off, mem, px, py, pz, roll, pitch, yaw)
    mem[C_ATT_DES_YAW] = select(off, yaw, mem[C_ATT_DES_YAW])


@jitable
def controller_kernel(tick, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, prm, sp, fc):
    """One 1 kHz firmware tick of ``controllerPid`` for the estimate given.

    Position [m] and velocity [m/s] are world-frame estimates, ``roll``/``yaw`` [deg] ENU,
    ``pitch`` [deg] in the legacy frame (nose up positive), ``gx, gy, gz`` the gyro [deg/s]
    in body axes.  Updates ``mem`` (controller memory) in place.
    """
    sig = sp[S_SIGNATURE]
    ctrl = prm[P_CONTROLLER]
    switched = ctrl != mem[C_PREV_CONTROLLER]
    _reinitialize((sig != mem[C_PREV_SIGNATURE]) | switched, mem, px, py, pz, roll, pitch, yaw)
    if any_true(switched):
        controllers.reset_controllers(switched, mem, C_OTHER, roll, pitch, yaw)
    mem[C_PREV_SIGNATURE] = sig
    mem[C_PREV_CONTROLLER] = ctrl
    att_tick = tick % 2 == 0
    if att_tick:
        _yaw_setpoint(yaw, mem, prm, sp)
    if tick % 10 == 0:
        _position_stage(px, py, pz, vx, vy, vz, yaw, mem, prm, sp, fc)
        # the PID position controller's outputs, for INDI with its outer loop off
        mem[C_OTHER + controllers.M_PID_ROWS] = mem[C_ATT_DES_ROLL]
        mem[C_OTHER + controllers.M_PID_ROWS + 1] = mem[C_ATT_DES_PITCH]
        mem[C_OTHER + controllers.M_PID_ROWS + 2] = mem[C_ACT_THRUST]
        mem[C_OTHER + controllers.M_PID_ROWS_VALID] = 1.0
    if att_tick:
        _attitude_stage(roll, pitch, yaw, gx, gy, gz, mem, prm, sp)
    _output_thrust(px, py, pz, roll, pitch, yaw, mem)
    use, thrust, r, p, y = controllers.other_controllers(
        tick,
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
        prm,
        sp,
        ctrl,
        P_OTHER,
        C_OTHER,
    )
    if any_true(use):
        mem[C_CTRL_THRUST] = select(use, thrust, mem[C_CTRL_THRUST])
        mem[C_OUT_ROLL] = select(use, r, mem[C_OUT_ROLL])
        mem[C_OUT_PITCH] = select(use, p, mem[C_OUT_PITCH])
        mem[C_OUT_YAW] = select(use, y, mem[C_OUT_YAW])


@jitable
def mixer_uncapped(mem):
    """Legacy quadrotor mixer (``powerDistributionLegacy``): the four uncapped motor
    thrusts m1..m4, before battery compensation and the cap."""
    t = mem[C_CTRL_THRUST]
    r = np.trunc(mem[C_OUT_ROLL] / 2.0)
    p = np.trunc(mem[C_OUT_PITCH] / 2.0)
    y = mem[C_OUT_YAW]
    return (
        np.trunc(t - r + p + y),
        np.trunc(t - r - p - y),
        np.trunc(t + r - p + y),
        np.trunc(t + r + p - y),
    )


@jitable
def power_cap(m1, m2, m3, m4):
    """``powerDistributionCap``: if a motor exceeds 65535 all four are lowered by the
    excess; none goes below 0."""
    top = np.maximum(np.maximum(np.maximum(m1, m2), np.maximum(m3, m4)), 0.0)
    cut = np.maximum(top - PWM_MAX, 0.0)
    return (
        np.maximum(m1 - cut, 0.0),
        np.maximum(m2 - cut, 0.0),
        np.maximum(m3 - cut, 0.0),
        np.maximum(m4 - cut, 0.0),
    )


@jitable
def mixer_kernel(mem):
    """Legacy mixer and the PWM cap without battery compensation; the four PWM ratios."""
    m1, m2, m3, m4 = mixer_uncapped(mem)
    return power_cap(m1, m2, m3, m4)
