"""The firmware's INDI controller (``stabilizer.controller`` = 3), vectorised over drones.

Re-expressed from ``controller_indi.c`` and ``position_controller_indi.c`` of
bitcraze/crazyflie-firmware at 2a18fc29 (read, not copied): incremental nonlinear dynamic
inversion of the attitude (Smeur et al., JGCD 2016) with the cascaded INDI position loop
(Smeur et al., CEP 2018) as its outer loop, which is **on** by default there
(``outerLoopActive = true``).  The controller works in NED body axes: roll as the estimate's,
pitch = the legacy pitch (nose up positive), yaw and yaw rate negated.

Every 2nd tick (``ATTITUDE_RATE``, 500 Hz):

* desired yaw: absolute modes ``-radians(capAngle(yaw_sp))``; yaw-rate modes add
  ``yaw_rate dt`` to the stored desired yaw (kept in radians) and convert it to radians again
  -- a firmware quirk reproduced as is: the desired yaw then stays near 0, so INDI holds
  ENU yaw 0 under rate setpoints (except right after motors-off, when it is ``-yaw`` [deg]);
* outer loop (``outerLoopActive``): velocity reference ``K_xi (p_sp - p)`` on absolute axes
  (else the setpoint's velocity), acceleration reference ``K_dxi (v_ref - v)``, the
  accelerometer filtered (2nd-order Butterworth, 8 Hz) and rotated to NED by the filtered
  attitude, plus g; the acceleration error mapped by the inverse of the control-effectiveness
  matrix ``G`` to roll/pitch increments and a thrust increment ``/ K_thr``; the thrust is
  incremental on a filtered, actuator-modelled copy of the previous command, clipped to
  0..60000, roll/pitch to ``+-pq_clamping`` deg;
* thrust: the setpoint's where z is disabled, else the outer loop's; roll/pitch targets: the
  setpoint's (radians of the legacy angles) where x/y are disabled, else the outer loop's;
* rate references ``ref_err (att_des - att)``, or the setpoint's rates in roll/pitch-rate
  modes; angular acceleration references ``ref_rate (rate_ref - gyro)``;
* the gyro and the previous actuator state are filtered (Butterworth, ``filt_cutoff``,
  ``filt_cutoff_r`` for yaw; coefficients fixed at init as in the firmware), the filtered
  gyro's finite difference is the measured angular acceleration;
* ``du = (acc_ref - acc) / g1`` (yaw: ``(acc_ref - acc + g2 du_prev) / (g1_r + g2)``),
  ``u = u_filtered + du`` clipped to ``+-bound_ctrl_input``; the first-order actuator model
  ``u_act += act_dyn (u - u_act)``.

Every tick: thrust below ``thrust_threshold`` zeroes ``u``, ``u_act`` and the acceleration
reference; outputs thrust, roll = ``u_p``, pitch = ``u_q``, yaw = ``u_r`` (truncated to
int16).  ``outerLoopActive = 0`` (the PID's ``positionController`` feeding INDI) needs the
PID's position-stage outputs in :data:`M_PID_POS` rows, which the tick kernel does not write
yet; until it does (``M_PID_POS_VALID``), the outer INDI loop keeps running.
"""

from __future__ import annotations

import math

import numpy as np

from petriplan.drone.model import any_true, jitable, select
from petriplan.drone.params import ATTITUDE_RATE_HZ, ParamSpec
from petriplan.drone.setpoints import (
    MODE_ABS,
    MODE_DISABLE,
    MODE_VELOCITY,
    S_MODE_PITCH,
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
    S_THRUST,
    S_VEL_X,
    S_VEL_Y,
    S_VEL_Z,
    S_YAW,
)

__all__ = ["INDI_SPECS", "INDI_DEFAULTS", "N_INDI_MEM", "indi_reset", "indi_step", "indi_outputs"]

DT_S = 1.0 / ATTITUDE_RATE_HZ
G_INDI = 9.81
#: thrust mapping of the outer loop [m/s^2 per PWM] (position_controller_indi.c K_thr)
K_THR = 0.00024730
#: the outer loop's actuator model (STABILIZATION_INDI_ACT_DYN_P) and filter cut-off [Hz]
OUTER_ACT_DYN = 0.03149
OUTER_CUTOFF_HZ = 8.0
OUTER_MAX_THRUST = 60000.0

_INDI = (
    ("thrust_threshold", "float", "thrust below which u, u_act are zeroed [PWM]", 300.0),
    ("bound_ctrl_input", "float", "bound of the roll/pitch/yaw command [int16 units]", 32000.0),
    ("g1_p", "float", "control effectiveness G1, roll", 0.0066146),
    ("g1_q", "float", "control effectiveness G1, pitch", 0.0052125),
    ("g1_r", "float", "control effectiveness G1, yaw", 0.001497),
    ("g2", "float", "control effectiveness G2 (yaw, rotor inertia)", 0.000043475),
    ("ref_err_p", "float", "attitude error gain, roll [1/s]", 5.0),
    ("ref_err_q", "float", "attitude error gain, pitch [1/s]", 5.0),
    ("ref_err_r", "float", "attitude error gain, yaw [1/s]", 5.0),
    ("ref_rate_p", "float", "rate error gain, roll [1/s]", 24.0),
    ("ref_rate_q", "float", "rate error gain, pitch [1/s]", 24.0),
    ("ref_rate_r", "float", "rate error gain, yaw [1/s]", 24.0),
    ("act_dyn_p", "float", "actuator model coefficient, roll", 0.03149),
    ("act_dyn_q", "float", "actuator model coefficient, pitch", 0.03149),
    ("act_dyn_r", "float", "actuator model coefficient, yaw", 0.03149),
    ("filt_cutoff", "float", "gyro/actuator filter cut-off, roll and pitch [Hz] (at init)", 8.0),
    ("filt_cutoff_r", "float", "gyro/actuator filter cut-off, yaw [Hz] (at init)", 8.0),
    ("outerLoopActive", "uint8", "1: the INDI position loop drives the attitude INDI", 1),
)
_POS = (
    ("K_xi_x", "position gain x [1/s]", 1.0),
    ("K_xi_y", "position gain y [1/s]", 1.0),
    ("K_xi_z", "position gain z [1/s]", 1.0),
    ("K_dxi_x", "velocity gain x [1/s]", 5.0),
    ("K_dxi_y", "velocity gain y [1/s]", 5.0),
    ("K_dxi_z", "velocity gain z [1/s]", 5.0),
    ("pq_clamping", "clamp of the roll/pitch command to the inner loop [deg]", 10.0),
)

#: ``ctrlINDI`` then ``posCtrlIndi`` parameters in the firmware's TOC order.
INDI_SPECS: tuple[ParamSpec, ...] = (
    *(ParamSpec("ctrlINDI", n, t, False, f"INDI {doc}") for n, t, doc, _ in _INDI),
    *(ParamSpec("posCtrlIndi", n, "float", False, f"INDI outer loop {d}") for n, d, _ in _POS),
)
#: Their boot values (controller_indi.h / position_controller_indi.c).
INDI_DEFAULTS: dict[str, float] = {
    **{f"ctrlINDI.{n}": v for n, _, _, v in _INDI},
    **{f"posCtrlIndi.{n}": v for n, _, v in _POS},
}

# Parameter offsets.
P_THR_THRESHOLD, P_BOUND, P_G1, P_G2 = 0, 1, 2, 5  # g1 p, q, r
P_REF_ERR, P_REF_RATE, P_ACT_DYN = 6, 9, 12  # p, q, r each
P_CUTOFF, P_CUTOFF_R, P_OUTER = 15, 16, 17
P_K_XI, P_K_DXI, P_PQ_CLAMP = 18, 21, 24  # x, y, z each

# Memory offsets.
M_ATT_ROLL, M_ATT_PITCH, M_ATT_YAW, M_THRUST = 0, 1, 2, 3
M_U_ACT, M_U_IN, M_DU_R = 4, 7, 10  # p, q, r each
M_COEF, M_COEF_R = 11, 15  # a0, a1, b0, b1 of the roll/pitch and of the yaw filters
M_RATE_F, M_U_F = 19, 31  # 3 filters x (i0, i1, o0, o1)
M_ACC_F, M_ANG_F, M_THR_F = 43, 55, 67  # outer loop filters (3, 3, 1 of 4 rows)
M_T_INNER, M_T_INCR = 71, 72
M_PREV_V = 73  # fallback accelerometer: the previous velocity estimate (3)
#: Rows of the PID's position-stage outputs (roll [deg], pitch [deg], thrust) and their flag.
M_PID_POS, M_PID_POS_VALID = 76, 79
#: For the ``ctrlINDI`` log group: du (p, q, r), the angular acceleration reference and the
#: measured angular acceleration (``rate_d``), 3 each.
M_DU_LOG, M_ACC_REF, M_RATE_D = 80, 83, 86
#: Rows of controller memory INDI uses.
N_INDI_MEM = 89


def butterworth2(cutoff_hz: float, sample_hz: float = ATTITUDE_RATE_HZ) -> tuple[float, ...]:
    """``(a0, a1, b0, b1)`` of the firmware's ``init_butterworth_2_low_pass`` (filter.h:
    the bilinear second-order low-pass with Q = 0.7071, ``tau = 1 / (2 pi fc)``)."""
    tau = 1.0 / (2.0 * math.pi * cutoff_hz)
    k = math.tan(1.0 / sample_hz / (2.0 * tau))
    poly = k * k + k / 0.7071 + 1.0
    b0 = k * k / poly
    return 2.0 * (k * k - 1.0) / poly, (k * k - k / 0.7071 + 1.0) / poly, b0, 2.0 * b0


_OUTER_COEF = butterworth2(OUTER_CUTOFF_HZ)
OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1 = _OUTER_COEF


@jitable
def _coefs(cutoff, dt):
    """:func:`butterworth2` inside the kernels (the cut-off is a per-drone parameter)."""
    tau = 1.0 / (2.0 * np.pi * cutoff)
    k = np.tan(dt / (2.0 * tau))
    poly = k * k + k / 0.7071 + 1.0
    b0 = k * k / poly
    return 2.0 * (k * k - 1.0) / poly, (k * k - k / 0.7071 + 1.0) / poly, b0, 2.0 * b0


@jitable
def _filter(mem, f, a0, a1, b0, b1, value, active):
    """One ``update_second_order_low_pass`` of the filter at rows ``f .. f+3`` (inputs i0,
    i1, outputs o0, o1), where ``active``; returns the new output."""
    out = b0 * value + b1 * mem[f] + b0 * mem[f + 1] - a0 * mem[f + 2] - a1 * mem[f + 3]
    mem[f + 1] = select(active, mem[f], mem[f + 1])
    mem[f] = select(active, value, mem[f])
    mem[f + 3] = select(active, mem[f + 2], mem[f + 3])
    mem[f + 2] = select(active, out, mem[f + 2])
    return out


@jitable
def _upd(active, mem, row, value):
    mem[row] = select(active, value, mem[row])


@jitable
def _cap_angle(a):
    """``capAngle`` of controller_indi.c (into [-180, 180], the bounds kept)."""
    over = a - 360.0 * np.ceil((a - 180.0) / 360.0)
    under = a + 360.0 * np.ceil((-180.0 - a) / 360.0)
    return select(a > 180.0, over, select(a < -180.0, under, a))


@jitable
def indi_reset(mask, mem, ib, prm, pb):
    """``controllerINDIInit`` where ``mask``: u, u_act (and the acceleration reference, not
    stored) to 0, every filter re-initialised at 0 with the current cut-off parameters."""
    if not any_true(mask):
        return
    for j in range(3):
        mem[ib + M_U_ACT + j] = select(mask, 0.0, mem[ib + M_U_ACT + j])
        mem[ib + M_U_IN + j] = select(mask, 0.0, mem[ib + M_U_IN + j])
    for j in range(M_RATE_F, M_THR_F + 4):
        mem[ib + j] = select(mask, 0.0, mem[ib + j])
    c = _coefs(prm[pb + P_CUTOFF], DT_S)
    cr = _coefs(prm[pb + P_CUTOFF_R], DT_S)
    for j in range(4):
        mem[ib + M_COEF + j] = select(mask, c[j], mem[ib + M_COEF + j])
        mem[ib + M_COEF_R + j] = select(mask, cr[j], mem[ib + M_COEF_R + j])


@jitable
def _effectiveness_inverse(phi, theta, psi):
    """The inverse of the outer loop's 3x3 control-effectiveness matrix ``G`` (the firmware
    takes its Moore-Penrose inverse, the same for a regular matrix), rows as 9 numbers."""
    sf, cf = np.sin(phi), np.cos(phi)
    st, ct = np.sin(theta), np.cos(theta)
    sp, cp = np.sin(psi), np.cos(psi)
    g = -G_INDI
    # columns: d(acc)/d(roll), d(acc)/d(pitch), d(acc)/d(thrust)
    g11, g21, g31 = (cf * sp - sf * st * cp) * g, (-cf * cp - sf * st * sp) * g, -sf * ct * g
    g12, g22, g32 = cf * ct * cp * g, cf * ct * sp * g, -cf * st * g
    g13, g23, g33 = sf * sp + cf * st * cp, -sf * cp + cf * st * sp, cf * ct
    c11 = g22 * g33 - g23 * g32
    c12 = g23 * g31 - g21 * g33
    c13 = g21 * g32 - g22 * g31
    det = g11 * c11 + g12 * c12 + g13 * c13
    return (
        c11 / det,
        (g13 * g32 - g12 * g33) / det,
        (g12 * g23 - g13 * g22) / det,
        c12 / det,
        (g11 * g33 - g13 * g31) / det,
        (g13 * g21 - g11 * g23) / det,
        c13 / det,
        (g12 * g31 - g11 * g32) / det,
        (g11 * g22 - g12 * g21) / det,
    )


@jitable
def _outer_loop(px, py, pz, vx, vy, vz, roll, pitch, yaw, acc, mem, ib, prm, pb, sp, active):
    """``positionControllerINDI``: ``(roll [rad], pitch [rad], thrust [PWM])`` commands for the
    inner loop; ``acc`` the accelerometer [g] body axes (x forward, y left, z up)."""
    x_abs = sp[S_MODE_X] == MODE_ABS
    y_abs = sp[S_MODE_Y] == MODE_ABS
    z_abs = sp[S_MODE_Z] == MODE_ABS
    # NED: y and z negated
    vrx = select(x_abs, prm[pb + P_K_XI] * (sp[S_POS_X] - px), sp[S_VEL_X])
    vry = select(y_abs, prm[pb + P_K_XI + 1] * (py - sp[S_POS_Y]), -sp[S_VEL_Y])
    vrz = select(z_abs, prm[pb + P_K_XI + 2] * (pz - sp[S_POS_Z]), -sp[S_VEL_Z])
    arx = prm[pb + P_K_DXI] * (vrx - vx)
    ary = prm[pb + P_K_DXI + 1] * (vry + vy)
    arz = prm[pb + P_K_DXI + 2] * (vrz + vz)
    f = ib + M_ACC_F
    fx = _filter(mem, f, OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1, acc[0] * G_INDI, active)
    fy = _filter(mem, f + 4, OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1, -acc[1] * G_INDI, active)
    fz = _filter(mem, f + 8, OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1, -acc[2] * G_INDI, active)
    f = ib + M_ANG_F
    phi = _filter(mem, f, OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1, np.radians(roll), active)
    theta = _filter(mem, f + 4, OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1, np.radians(pitch), active)
    psi = _filter(mem, f + 8, OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1, -np.radians(yaw), active)
    sf, cf = np.sin(phi), np.cos(phi)
    st, ct = np.sin(theta), np.cos(theta)
    sp_, cp = np.sin(psi), np.cos(psi)
    # body -> NED (ZYX) times the filtered specific force, plus gravity on z
    ax = ct * cp * fx + (sf * st * cp - cf * sp_) * fy + (cf * st * cp + sf * sp_) * fz
    ay = ct * sp_ * fx + (sf * st * sp_ + cf * cp) * fy + (cf * st * sp_ - sf * cp) * fz
    az = -st * fx + sf * ct * fy + cf * ct * fz + G_INDI
    ex, ey, ez = arx - ax, ary - ay, arz - az
    gi = _effectiveness_inverse(phi, theta, psi)
    d_phi = gi[0] * ex + gi[1] * ey + gi[2] * ez
    d_theta = gi[3] * ex + gi[4] * ey + gi[5] * ez
    d_thrust = -(gi[6] * ex + gi[7] * ey + gi[8] * ez) / K_THR
    t_f = _filter(
        mem, ib + M_THR_F, OUTER_A0, OUTER_A1, OUTER_B0, OUTER_B1, mem[ib + M_T_INCR], active
    )
    t_inner = mem[ib + M_T_INNER] + OUTER_ACT_DYN * (t_f - mem[ib + M_T_INNER])
    t_incr = np.minimum(np.maximum(d_thrust + t_inner, 0.0), OUTER_MAX_THRUST)
    _upd(active, mem, ib + M_T_INNER, t_inner)
    _upd(active, mem, ib + M_T_INCR, t_incr)
    lim = np.radians(prm[pb + P_PQ_CLAMP])
    roll_c = np.minimum(np.maximum(phi + d_phi, -lim), lim)
    pitch_c = np.minimum(np.maximum(theta + d_theta, -lim), lim)
    return roll_c, pitch_c, t_incr


@jitable
def _targets(px, py, pz, vx, vy, vz, roll, pitch, yaw, acc, mem, ib, prm, pb, sp, active):
    """Desired yaw, then thrust and roll/pitch targets into memory (outer loop or setpoint)."""
    yaw_vel = sp[S_MODE_YAW] == MODE_VELOCITY
    y_rate = np.radians(_cap_angle(mem[ib + M_ATT_YAW] + sp[S_RATE_YAW] * DT_S))
    y_abs = -np.radians(_cap_angle(sp[S_YAW]))
    _upd(active, mem, ib + M_ATT_YAW, select(yaw_vel, y_rate, y_abs))
    pid_pos = (prm[pb + P_OUTER] == 0.0) & (mem[ib + M_PID_POS_VALID] != 0.0)
    run_outer = active & ((prm[pb + P_OUTER] != 0.0) | (mem[ib + M_PID_POS_VALID] == 0.0))
    ref = _outer_loop(
        px, py, pz, vx, vy, vz, roll, pitch, yaw, acc, mem, ib, prm, pb, sp, run_outer
    )
    thrust = select(pid_pos, mem[ib + M_PID_POS + 2], ref[2])
    roll_t = select(pid_pos, mem[ib + M_PID_POS], ref[0])  # [deg] used as rad, as the firmware
    pitch_t = select(pid_pos, mem[ib + M_PID_POS + 1], ref[1])
    z_off = sp[S_MODE_Z] == MODE_DISABLE
    _upd(active, mem, ib + M_THRUST, select(z_off, sp[S_THRUST], thrust))
    roll_t = select(sp[S_MODE_X] == MODE_DISABLE, np.radians(sp[S_ROLL]), roll_t)
    pitch_t = select(sp[S_MODE_Y] == MODE_DISABLE, np.radians(sp[S_PITCH]), pitch_t)
    _upd(active, mem, ib + M_ATT_ROLL, roll_t)
    _upd(active, mem, ib + M_ATT_PITCH, pitch_t)


@jitable
def _inner_loop(roll, pitch, yaw, gx, gy, gz, mem, ib, prm, pb, sp, active):
    """The attitude INDI: filters, increments, bounded commands, actuator model."""
    rate_p = prm[pb + P_REF_ERR] * (mem[ib + M_ATT_ROLL] - np.radians(roll))
    rate_q = prm[pb + P_REF_ERR + 1] * (mem[ib + M_ATT_PITCH] - np.radians(pitch))
    rate_r = prm[pb + P_REF_ERR + 2] * (mem[ib + M_ATT_YAW] + np.radians(yaw))
    rate_p = select(sp[S_MODE_ROLL] == MODE_VELOCITY, np.radians(sp[S_RATE_ROLL]), rate_p)
    rate_q = select(sp[S_MODE_PITCH] == MODE_VELOCITY, np.radians(sp[S_RATE_PITCH]), rate_q)
    body = (np.radians(gx), -np.radians(gy), -np.radians(gz))
    rate_ref = (rate_p, rate_q, rate_r)
    du_r_prev = mem[ib + M_DU_R]
    g2 = prm[pb + P_G2]
    for j in range(3):
        c = ib + (M_COEF if j < 2 else M_COEF_R)
        a0, a1, b0, b1 = mem[c], mem[c + 1], mem[c + 2], mem[c + 3]
        fr = ib + M_RATE_F + 4 * j
        _filter(mem, fr, a0, a1, b0, b1, body[j], active)
        acc_meas = (mem[fr + 2] - mem[fr + 3]) * ATTITUDE_RATE_HZ
        fu = ib + M_U_F + 4 * j
        u_f = _filter(mem, fu, a0, a1, b0, b1, mem[ib + M_U_ACT + j], active)
        acc_ref = prm[pb + P_REF_RATE + j] * (rate_ref[j] - body[j])
        _upd(active, mem, ib + M_ACC_REF + j, acc_ref)
        _upd(active, mem, ib + M_RATE_D + j, acc_meas)
        if j < 2:
            du = (acc_ref - acc_meas) / prm[pb + P_G1 + j]
        else:
            du = (acc_ref - acc_meas + g2 * du_r_prev) / (prm[pb + P_G1 + 2] + g2)
            _upd(active, mem, ib + M_DU_R, du)
        _upd(active, mem, ib + M_DU_LOG + j, du)
        bound = prm[pb + P_BOUND]
        u_in = np.minimum(np.maximum(u_f + du, -bound), bound)
        u_act = mem[ib + M_U_ACT + j]
        _upd(active, mem, ib + M_U_IN + j, u_in)
        _upd(active, mem, ib + M_U_ACT + j, u_act + prm[pb + P_ACT_DYN + j] * (u_in - u_act))


@jitable
def indi_step(
    active, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, acc, mem, ib, prm, pb, sp
):
    """One 500 Hz execution of ``controllerINDI`` where ``active`` (inputs as
    :func:`petriplan.drone.control.controller_kernel`'s, ``acc`` the accelerometer [g]);
    state in ``mem[ib:ib + N_INDI_MEM]``, parameters ``prm[pb:]`` in :data:`INDI_SPECS`
    order.  Call :func:`indi_outputs` every tick afterwards."""
    if not any_true(active):
        return
    _targets(px, py, pz, vx, vy, vz, roll, pitch, yaw, acc, mem, ib, prm, pb, sp, active)
    _inner_loop(roll, pitch, yaw, gx, gy, gz, mem, ib, prm, pb, sp, active)


@jitable
def indi_outputs(active, yaw, mem, ib, prm, pb):
    """The every-tick tail of ``controllerINDI`` where ``active``: below the thrust threshold
    the commands are zeroed (at thrust 0 the desired yaw becomes ``-yaw`` [deg], as the
    firmware writes it); returns ``(thrust, roll, pitch, yaw)`` commands."""
    thrust = mem[ib + M_THRUST]
    low = active & (thrust < prm[pb + P_THR_THRESHOLD])
    if any_true(low):
        for j in range(3):
            mem[ib + M_U_ACT + j] = select(low, 0.0, mem[ib + M_U_ACT + j])
            mem[ib + M_U_IN + j] = select(low, 0.0, mem[ib + M_U_IN + j])
            mem[ib + M_ACC_REF + j] = select(low, 0.0, mem[ib + M_ACC_REF + j])
        mem[ib + M_ATT_YAW] = select(low & (thrust == 0.0), -yaw, mem[ib + M_ATT_YAW])
    return (
        thrust,
        np.trunc(mem[ib + M_U_IN]),
        np.trunc(mem[ib + M_U_IN + 1]),
        np.trunc(mem[ib + M_U_IN + 2]),
    )
