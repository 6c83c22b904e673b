"""The firmware's Mellinger controller (``stabilizer.controller`` = 2), vectorised over drones.

Re-expressed from ``controller_mellinger.c`` of bitcraze/crazyflie-firmware at 2a18fc29 (read,
not copied): the geometric tracking controller of Mellinger & Kumar (ICRA 2011) with the
firmware's additions (position and attitude integrals, a D term on the roll/pitch rate
error), run at ``ATTITUDE_RATE`` (500 Hz, every 2nd tick; the outputs hold in between).

Per execution, with ``e_p = p_sp - p`` and ``e_v = v_sp - v`` [m, m/s] (world frame):

* position integrals ``i_p += e_p dt``, clipped to ``i_range_xy`` / ``i_range_z``;
* desired yaw: the measured yaw plus ``yaw_rate dt`` (yaw-rate modes), the setpoint's yaw
  (absolute yaw or attitude-quaternion modes), else 0;
* x absolute: ``F = m (a_sp + g e_z) + K_p e_p + K_d e_v + K_i i_p`` (xy and z gains);
  roll and pitch absolute with z disabled (manual flight): the desired frame is the
  setpoint's roll, pitch and the desired yaw; any other mode set: ``F`` has only its z
  part (hover at the setpoint's height, desired yaw = measured yaw);
* desired axes ``z_d = F/|F|``, ``y_d = z_d x x_c / |.|`` (``x_c`` the desired yaw's heading),
  ``x_d = y_d x z_d``; thrust ``F . z_B`` [N], times ``massThrust`` [PWM/N];
* attitude error ``e_R = vee(R_d^T R - R^T R_d)`` (no factor 1/2) with its y component
  negated, rate error ``e_w = w_sp - w`` [rad/s] from the gyro (pitch axes negated to the
  firmware's legacy pitch), its roll/pitch change since the previous execution over ``dt``
  (``prev_omega``), attitude integrals of ``-e_R`` clipped to ``i_range_m_xy`` /
  ``i_range_m_z``;
* ``M = -kR e_R + kw e_w + ki_m i_R (+ kd_omega_rp d e_w / dt on roll, pitch)``; outputs
  ``roll = M_x``, ``pitch = M_y``, ``yaw = -M_z`` clipped to +-32000 and truncated to int16;
  with z disabled the thrust is the setpoint's; a thrust <= 0 gives zero commands and resets
  the six integrals (``controllerMellingerReset``, also the controller's init).
"""

from __future__ import annotations

import numpy as np

from petriplan.drone.model import any_true, jitable, select
from petriplan.drone.params import ATTITUDE_RATE_HZ, ParamSpec
from petriplan.drone.setpoints import (
    MODE_ABS,
    MODE_DISABLE,
    MODE_VELOCITY,
    S_ACC_X,
    S_ACC_Y,
    S_ACC_Z,
    S_MODE_PITCH,
    S_MODE_QUAT,
    S_MODE_ROLL,
    S_MODE_X,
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

__all__ = ["MELLINGER_SPECS", "MELLINGER_DEFAULTS", "N_MELLINGER_MEM", "mellinger_step"]

#: Gravity the firmware uses (``physicalConstants.h`` GRAVITY_MAGNITUDE).
GRAVITY = 9.81
DT_S = 1.0 / ATTITUDE_RATE_HZ
#: int16 command limit of the Mellinger outputs.
CMD_LIMIT = 32000.0

_DOCS = (
    ("kp_xy", "position P gain, x and y [N/m]", 0.4),
    ("kd_xy", "position D gain (velocity error), x and y [N s/m]", 0.2),
    ("ki_xy", "position I gain, x and y [N/(m s)]", 0.05),
    ("i_range_xy", "limit of the x and y position integrals [m s]", 2.0),
    ("kp_z", "position P gain, z [N/m]", 1.25),
    ("kd_z", "position D gain (velocity error), z [N s/m]", 0.4),
    ("ki_z", "position I gain, z [N/(m s)]", 0.05),
    ("i_range_z", "limit of the z position integral [m s]", 0.4),
    ("mass", "mass the controller assumes [kg] (firmware CF_MASS)", 0.029),
    ("massThrust", "force to PWM factor [PWM/N]", 132000.0),
    ("kR_xy", "attitude P gain, roll and pitch", 70000.0),
    ("kR_z", "attitude P gain, yaw", 60000.0),
    ("kw_xy", "attitude rate gain, roll and pitch", 20000.0),
    ("kw_z", "attitude rate gain, yaw", 12000.0),
    ("ki_m_xy", "attitude I gain, roll and pitch", 0.0),
    ("ki_m_z", "attitude I gain, yaw", 500.0),
    ("kd_omega_rp", "D gain on the change of the roll/pitch rate error", 200.0),
    ("i_range_m_xy", "limit of the roll and pitch attitude integrals", 1.0),
    ("i_range_m_z", "limit of the yaw attitude integral", 1500.0),
)

#: ``ctrlMel`` parameters in the firmware's TOC order (the kernel reads them in this order).
MELLINGER_SPECS: tuple[ParamSpec, ...] = tuple(
    ParamSpec("ctrlMel", name, "float", False, f"Mellinger {doc}") for name, doc, _ in _DOCS
)
#: Their boot values (``g_self`` in controller_mellinger.c; mass = CF_MASS of a CF2).
MELLINGER_DEFAULTS: dict[str, float] = {f"ctrlMel.{name}": v for name, _, v in _DOCS}

# Parameter offsets.
(
    KP_XY,
    KD_XY,
    KI_XY,
    I_RANGE_XY,
    KP_Z,
    KD_Z,
    KI_Z,
    I_RANGE_Z,
    MASS,
    MASS_THRUST,
    KR_XY,
    KR_Z,
    KW_XY,
    KW_Z,
    KI_M_XY,
    KI_M_Z,
    KD_OMEGA_RP,
    I_RANGE_M_XY,
    I_RANGE_M_Z,
) = range(19)

# Memory offsets: position integrals, attitude integrals, previous rates, held outputs.
M_IX, M_IY, M_IZ, M_IMX, M_IMY, M_IMZ = range(6)
M_PREV_W_ROLL, M_PREV_W_PITCH, M_PREV_SP_ROLL, M_PREV_SP_PITCH = range(6, 10)
M_OUT_THRUST, M_OUT_ROLL, M_OUT_PITCH, M_OUT_YAW = range(10, 14)
#: For the ``ctrlMel`` log group: the yaw rate [rad/s] and the desired z axis.
M_R_YAW, M_ZD = 14, 15
#: Rows of controller memory the Mellinger controller uses.
N_MELLINGER_MEM = 18


@jitable
def _clip(x, lim):
    return np.minimum(np.maximum(x, -lim), lim)


@jitable
def _rotation(roll, pitch, yaw):
    """ZYX body-to-world matrix (angles [rad], ENU pitch) as nine entries, row-major."""
    cr = np.cos(roll)
    sr = np.sin(roll)
    cp = np.cos(pitch)
    sp = np.sin(pitch)
    cy = np.cos(yaw)
    sy = np.sin(yaw)
    return (
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )


@jitable
def _desired_axes(fx, fy, fz, yaw_rad):
    """``x_d, y_d, z_d`` (nine numbers) for the force direction and the desired heading."""
    n = np.sqrt(fx * fx + fy * fy + fz * fz)
    zx = fx / n
    zy = fy / n
    zz = fz / n
    hx = np.cos(yaw_rad)
    hy = np.sin(yaw_rad)
    # y_d = z_d x (hx, hy, 0), normalised
    yx = -zz * hy
    yy = zz * hx
    yz = zx * hy - zy * hx
    m = np.sqrt(yx * yx + yy * yy + yz * yz)
    yx = yx / m
    yy = yy / m
    yz = yz / m
    # x_d = y_d x z_d
    xx = yy * zz - yz * zy
    xy = yz * zx - yx * zz
    xz = yx * zy - yy * zx
    return xx, xy, xz, yx, yy, yz, zx, zy, zz


@jitable
def _attitude_error(r, xx, xy, xz, yx, yy, yz, zx, zy, zz):
    """The firmware's ``eR``: the vee of ``R_d^T R - R^T R_d`` with its y part negated
    (``R_d`` has the columns x_d, y_d, z_d; ``r`` the measured matrix, row-major)."""
    # entries of A = R_d^T R: A[i][j] = d_i . R[:, j]
    a21 = zx * r[1] + zy * r[4] + zz * r[7]
    a12 = yx * r[2] + yy * r[5] + yz * r[8]
    a02 = xx * r[2] + xy * r[5] + xz * r[8]
    a20 = zx * r[0] + zy * r[3] + zz * r[6]
    a10 = yx * r[0] + yy * r[3] + yz * r[6]
    a01 = xx * r[1] + xy * r[4] + xz * r[7]
    # (A - A^T)[2][1], [0][2], [1][0]
    return a21 - a12, -(a02 - a20), a10 - a01


@jitable
def _upd(active, mem, row, value):
    mem[row] = select(active, value, mem[row])


@jitable
def _force_and_axes(px, py, pz, vx, vy, vz, roll_r, pitch_r, yaw, mem, mb, prm, pb, sp, active):
    """Integrals, desired frame and the force along the body z axis [N]."""
    ex = sp[S_POS_X] - px
    ey = sp[S_POS_Y] - py
    ez = sp[S_POS_Z] - pz
    evx = sp[S_VEL_X] - vx
    evy = sp[S_VEL_Y] - vy
    evz = sp[S_VEL_Z] - vz
    iz = _clip(mem[mb + M_IZ] + ez * DT_S, prm[pb + I_RANGE_Z])
    ix = _clip(mem[mb + M_IX] + ex * DT_S, prm[pb + I_RANGE_XY])
    iy = _clip(mem[mb + M_IY] + ey * DT_S, prm[pb + I_RANGE_XY])
    _upd(active, mem, mb + M_IX, ix)
    _upd(active, mem, mb + M_IY, iy)
    _upd(active, mem, mb + M_IZ, iz)
    yaw_vel = sp[S_MODE_YAW] == MODE_VELOCITY
    yaw_sp = (sp[S_MODE_YAW] == MODE_ABS) | (sp[S_MODE_QUAT] == MODE_ABS)
    yaw_des = select(yaw_vel, yaw + sp[S_RATE_YAW] * DT_S, select(yaw_sp, sp[S_YAW], 0.0 * yaw))
    x_abs = sp[S_MODE_X] == MODE_ABS
    manual = (
        (sp[S_MODE_PITCH] == MODE_ABS)
        & (sp[S_MODE_ROLL] == MODE_ABS)
        & (sp[S_MODE_Z] == MODE_DISABLE)
    )
    m = prm[pb + MASS]
    fx = select(x_abs, m * sp[S_ACC_X] + prm[pb + KP_XY] * ex, 0.0 * ex)
    fx = select(x_abs, fx + prm[pb + KD_XY] * evx + prm[pb + KI_XY] * ix, fx)
    fy = select(x_abs, m * sp[S_ACC_Y] + prm[pb + KP_XY] * ey, 0.0 * ey)
    fy = select(x_abs, fy + prm[pb + KD_XY] * evy + prm[pb + KI_XY] * iy, fy)
    acc_z = select(x_abs, sp[S_ACC_Z], 0.0 * ez)
    fz = m * (acc_z + GRAVITY) + prm[pb + KP_Z] * ez + prm[pb + KD_Z] * evz + prm[pb + KI_Z] * iz
    r = _rotation(roll_r, pitch_r, np.radians(yaw))
    force = fx * r[2] + fy * r[5] + fz * r[8]
    axes = _desired_axes(fx, fy, fz, np.radians(select(x_abs, yaw_des, yaw)))
    cmd = _rotation(np.radians(sp[S_ROLL]), -np.radians(sp[S_PITCH]), np.radians(yaw_des))
    use = manual & (sp[S_MODE_X] != MODE_ABS)
    xx = select(use, cmd[0], axes[0])
    xy = select(use, cmd[3], axes[1])
    xz = select(use, cmd[6], axes[2])
    yx = select(use, cmd[1], axes[3])
    yy = select(use, cmd[4], axes[4])
    yz = select(use, cmd[7], axes[5])
    zx = select(use, cmd[2], axes[6])
    zy = select(use, cmd[5], axes[7])
    zz = select(use, cmd[8], axes[8])
    force = select(use, 0.0 * force, force)
    _upd(active, mem, mb + M_ZD, zx)
    _upd(active, mem, mb + M_ZD + 1, zy)
    _upd(active, mem, mb + M_ZD + 2, zz)
    return force, r, xx, xy, xz, yx, yy, yz, zx, zy, zz


@jitable
def _moments(gx, gy, gz, e_r, mem, mb, prm, pb, sp, active):
    """``M`` from the attitude error, the rate error, its change and the integrals."""
    w_roll = np.radians(gx)
    w_pitch = -np.radians(gy)
    w_yaw = np.radians(gz)
    sp_roll = np.radians(sp[S_RATE_ROLL])
    sp_pitch = np.radians(sp[S_RATE_PITCH])
    ewx = sp_roll - w_roll
    ewy = -sp_pitch - w_pitch
    ewz = np.radians(sp[S_RATE_YAW]) - w_yaw
    d_roll = ((sp_roll - mem[mb + M_PREV_SP_ROLL]) - (w_roll - mem[mb + M_PREV_W_ROLL])) / DT_S
    d_pitch = (-(sp_pitch - mem[mb + M_PREV_SP_PITCH]) - (w_pitch - mem[mb + M_PREV_W_PITCH])) / (
        DT_S
    )
    _upd(active, mem, mb + M_PREV_W_ROLL, w_roll)
    _upd(active, mem, mb + M_PREV_W_PITCH, w_pitch)
    _upd(active, mem, mb + M_PREV_SP_ROLL, sp_roll)
    _upd(active, mem, mb + M_PREV_SP_PITCH, sp_pitch)
    _upd(active, mem, mb + M_R_YAW, w_yaw)
    imx = _clip(mem[mb + M_IMX] - e_r[0] * DT_S, prm[pb + I_RANGE_M_XY])
    imy = _clip(mem[mb + M_IMY] - e_r[1] * DT_S, prm[pb + I_RANGE_M_XY])
    imz = _clip(mem[mb + M_IMZ] - e_r[2] * DT_S, prm[pb + I_RANGE_M_Z])
    _upd(active, mem, mb + M_IMX, imx)
    _upd(active, mem, mb + M_IMY, imy)
    _upd(active, mem, mb + M_IMZ, imz)
    mx = -prm[pb + KR_XY] * e_r[0] + prm[pb + KW_XY] * ewx + prm[pb + KI_M_XY] * imx
    my = -prm[pb + KR_XY] * e_r[1] + prm[pb + KW_XY] * ewy + prm[pb + KI_M_XY] * imy
    mz = -prm[pb + KR_Z] * e_r[2] + prm[pb + KW_Z] * ewz + prm[pb + KI_M_Z] * imz
    return mx + prm[pb + KD_OMEGA_RP] * d_roll, my + prm[pb + KD_OMEGA_RP] * d_pitch, mz


@jitable
def mellinger_reset(mask, mem, mb):
    """``controllerMellingerReset`` where ``mask``: the six integrals to 0 (the previous
    rates are kept, as the firmware keeps them)."""
    for j in range(M_IX, M_IMZ + 1):
        mem[mb + j] = select(mask, 0.0, mem[mb + j])


@jitable
def mellinger_step(
    active, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, mb, prm, pb, sp
):
    """One 500 Hz execution of ``controllerMellinger`` where ``active``.

    Inputs as :func:`petriplan.drone.control.controller_kernel` (``pitch`` legacy, nose up
    positive); the state lives in ``mem[mb:mb + N_MELLINGER_MEM]``, the gains in
    ``prm[pb:pb + 19]`` (order of :data:`MELLINGER_SPECS`).  Where ``active`` holds, the
    outputs (thrust [PWM], roll, pitch, yaw [int16 units]) are stored in the held-output
    rows; elsewhere nothing changes.
    """
    if not any_true(active):
        return
    roll_r = np.radians(roll)
    pitch_r = -np.radians(pitch)
    out = _force_and_axes(
        px, py, pz, vx, vy, vz, roll_r, pitch_r, yaw, mem, mb, prm, pb, sp, active
    )
    force = out[0]
    e_r = _attitude_error(
        out[1], out[2], out[3], out[4], out[5], out[6], out[7], out[8], out[9], out[10]
    )
    mx, my, mz = _moments(gx, gy, gz, e_r, mem, mb, prm, pb, sp, active)
    thrust = select(sp[S_MODE_Z] == MODE_DISABLE, sp[S_THRUST], prm[pb + MASS_THRUST] * force)
    on = thrust > 0.0
    _upd(active, mem, mb + M_OUT_THRUST, thrust)
    _upd(active, mem, mb + M_OUT_ROLL, select(on, np.trunc(_clip(mx, CMD_LIMIT)), 0.0 * mx))
    _upd(active, mem, mb + M_OUT_PITCH, select(on, np.trunc(_clip(my, CMD_LIMIT)), 0.0 * my))
    _upd(active, mem, mb + M_OUT_YAW, select(on, np.trunc(_clip(-mz, CMD_LIMIT)), 0.0 * mz))
    mellinger_reset(active & (thrust <= 0.0), mem, mb)
