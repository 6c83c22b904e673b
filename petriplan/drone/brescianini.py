"""The firmware's Brescianini controller (``stabilizer.controller`` = 4), vectorised over drones.

Re-expressed from ``controller_brescianini.c`` of bitcraze/crazyflie-firmware at 2a18fc29
(read, not copied): the nonlinear quadrocopter attitude controller of Brescianini, Hehn and
D'Andrea (ETH 2013) under a second-order position loop.  Every 10th tick (100 Hz):

* desired acceleration ``a = e_p / tau^2 + 2 zeta / tau e_v + a_sp`` (+ g on z), each axis
  clipped to +-``coll_max`` (18 m/s^2); the collective ``a_z / R22`` and, beyond
  ``coll_max``, the fair reduction of the three axes (``coll_fairness``), then the
  collective clipped to ``coll_min`` .. ``coll_max`` (1 .. 18 m/s^2);
* the reduced attitude error (tilt from the current to the desired thrust direction) and
  the full one (tilt from vertical, then the setpoint's yaw, relative to the attitude),
  blended by ``mixing_factor`` (1: full, the default);
* body-rate commands ``2 / tau_rp`` times the error quaternion's vector part (+ the yaw-rate
  setpoint), the rotation heuristic (a rate command against a fast rotation becomes the
  maximal rate along it) and a common scaling to ``omega_rp_max`` / ``omega_yaw_max``.

Every tick: torques ``J (omega_cmd - omega) / tau_rate`` (the firmware's inertia matrix,
``tau_rp_rate`` 0.015 s, ``tau_yaw_rate`` 0.0075 s) and thrust ``collective * CF_MASS``
(z disabled: all zero).  The firmware outputs force and torque (``controlModeForceTorque``);
:func:`force_torque_to_legacy` gives the legacy-mode commands that make the legacy mixer
produce the motor values of ``powerDistributionForceTorque`` (the per-motor forces over
``THRUST_MAX`` times 65535), up to integer truncation.  The init does nothing (the commands
of a previous use are kept, as in the firmware).  The setpoint's yaw is its yaw in every
mode (the firmware reads ``attitude.yaw``, which cflib's full-state packets leave at 0).
"""

from __future__ import annotations

import math

import numpy as np

from petriplan.drone.model import jitable, select
from petriplan.drone.params import ParamSpec
from petriplan.drone.setpoints import (
    MODE_DISABLE,
    S_ACC_X,
    S_ACC_Y,
    S_ACC_Z,
    S_MODE_Z,
    S_POS_X,
    S_POS_Y,
    S_POS_Z,
    S_RATE_YAW,
    S_VEL_X,
    S_VEL_Y,
    S_VEL_Z,
    S_YAW,
)

__all__ = [
    "BRESCIANINI_SPECS",
    "BRESCIANINI_DEFAULTS",
    "N_BRESCIANINI_MEM",
    "brescianini_rates",
    "brescianini_outputs",
    "force_torque_to_legacy",
]

GRAVITY = 9.81
CF_MASS = 0.029
#: the firmware's inertia matrix [kg m^2] (row-major)
INERTIA = (16.6e-6, 0.83e-6, 0.72e-6, 0.83e-6, 16.6e-6, 1.8e-6, 0.72e-6, 1.8e-6, 29.3e-6)
TAU_RP_RATE = 0.015
TAU_YAW_RATE = 0.0075
COLL_MIN = 1.0
COLL_MAX = 18.0
OMEGA_RP_MAX = 30.0
OMEGA_YAW_MAX = 10.0
HEURISTIC_RP = 12.0
HEURISTIC_YAW = 5.0
ARCMINUTE = math.pi / 10800.0
#: power distribution constants of a CF 2.1 with 2.1+ propellers (platform_defaults_cf2.h)
ARM_LENGTH_M = 0.046
THRUST_MAX_N = 0.12
THRUST2TORQUE_M = 0.0069928948992470565

_PARAMS = (
    ("tau_xy", "time constant of the x/y position loop [s]", 0.3),
    ("zeta_xy", "damping of the x/y position loop", 0.85),
    ("tau_z", "time constant of the z position loop [s]", 0.3),
    ("zeta_z", "damping of the z position loop", 0.85),
    ("tau_rp", "time constant of the thrust-direction control [s]", 0.25),
    ("mixing_factor", "yaw control share, 0 (none, reduced attitude) .. 1 (full)", 1.0),
    ("coll_fairness", "thrust reduction fairness over x, y, z when saturated, 0 .. 1", 0.25),
)
#: ``ctrlAtt`` parameters in the firmware's TOC order.
BRESCIANINI_SPECS: tuple[ParamSpec, ...] = tuple(
    ParamSpec("ctrlAtt", n, "float", False, f"Brescianini {d}") for n, d, _ in _PARAMS
)
#: Their boot values.
BRESCIANINI_DEFAULTS: dict[str, float] = {f"ctrlAtt.{n}": v for n, _, v in _PARAMS}
P_TAU_XY, P_ZETA_XY, P_TAU_Z, P_ZETA_Z, P_TAU_RP, P_MIXING, P_FAIRNESS = range(7)

#: Memory: the commanded body rates [rad/s] and the collective [m/s^2].
M_OMEGA, M_COLL = 0, 3
N_BRESCIANINI_MEM = 4


@jitable
def _clip(x, lo, hi):
    return np.minimum(np.maximum(x, lo), hi)


@jitable
def _qmul(q, p):
    """math3d's ``qqmul(q, p)`` (which is the Hamilton product ``p q``), (x, y, z, w)."""
    return (
        p[3] * q[0] + p[0] * q[3] + p[1] * q[2] - p[2] * q[1],
        p[3] * q[1] - p[0] * q[2] + p[1] * q[3] + p[2] * q[0],
        p[3] * q[2] + p[0] * q[1] - p[1] * q[0] + p[2] * q[3],
        p[3] * q[3] - p[0] * q[0] - p[1] * q[1] - p[2] * q[2],
    )


@jitable
def _qnorm(q):
    s = 1.0 / np.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return q[0] * s, q[1] * s, q[2] * s, q[3] * s


@jitable
def _attitude_quat(roll, pitch, yaw):
    """ZYX quaternion (x, y, z, w) of ENU angles [rad] (math3d ``rpy2quat``)."""
    cr, sr = np.cos(roll / 2.0), np.sin(roll / 2.0)
    cp, sp = np.cos(pitch / 2.0), np.sin(pitch / 2.0)
    cy, sy = np.cos(yaw / 2.0), np.sin(yaw / 2.0)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


@jitable
def _desired_acceleration(px, py, pz, vx, vy, vz, r22, prm, pb, sp):
    """The linear control and thrust limiting: ``(ax, ay, az, collective)``."""
    kp_xy = 1.0 / prm[pb + P_TAU_XY] / prm[pb + P_TAU_XY]
    kd_xy = 2.0 * prm[pb + P_ZETA_XY] / prm[pb + P_TAU_XY]
    kp_z = 1.0 / prm[pb + P_TAU_Z] / prm[pb + P_TAU_Z]
    kd_z = 2.0 * prm[pb + P_ZETA_Z] / prm[pb + P_TAU_Z]
    ax = kp_xy * (sp[S_POS_X] - px) + kd_xy * (sp[S_VEL_X] - vx) + sp[S_ACC_X]
    ay = kp_xy * (sp[S_POS_Y] - py) + kd_xy * (sp[S_VEL_Y] - vy) + sp[S_ACC_Y]
    az = GRAVITY + kp_z * (sp[S_POS_Z] - pz) + kd_z * (sp[S_VEL_Z] - vz) + sp[S_ACC_Z]
    ax = _clip(ax, -COLL_MAX, COLL_MAX)
    ay = _clip(ay, -COLL_MAX, COLL_MAX)
    az = _clip(az, -COLL_MAX, COLL_MAX)
    over = np.abs(az / r22) > COLL_MAX
    # fair reduction: coll_max^2 = (r x)^2 + (r y)^2 + (r f z + (1 - f) z + g)^2
    f = _clip(prm[pb + P_FAIRNESS], 0.0, 1.0)
    z = az - GRAVITY
    a = np.maximum(ax * ax + ay * ay + (z * f) * (z * f), 0.0)
    b = 2.0 * z * f * ((1.0 - f) * z + GRAVITY)
    c = np.maximum(COLL_MAX * COLL_MAX - ((1.0 - f) * z + GRAVITY) ** 2, 0.0)
    tiny = np.abs(a) < 1e-6
    r = _clip((-b + np.sqrt(b * b + 4.0 * a * c)) / (2.0 * select(tiny, 1.0, a)), 0.0, 1.0)
    r = select(tiny, 0.0 * r, r)
    ax = select(over, r * ax, ax)
    ay = select(over, r * ay, ay)
    az = select(over, (r * f + (1.0 - f)) * z + GRAVITY, az)
    return ax, ay, az, _clip(az / r22, COLL_MIN, COLL_MAX)


@jitable
def _tilt_quat(cx, cy, cz, dx, dy, dz):
    """Quaternion (x, y, z, w) turning unit vector c into unit vector d about their normal
    (axis (1, 1, 0) below an arc minute, as the firmware)."""
    alpha = np.arccos(_clip(cx * dx + cy * dy + cz * dz, -1.0, 1.0))
    nx = cy * dz - cz * dy
    ny = cz * dx - cx * dz
    nz = cx * dy - cy * dx
    n = np.sqrt(nx * nx + ny * ny + nz * nz)
    big = np.abs(alpha) > ARCMINUTE
    n = select(big, n, 1.0)
    nx = select(big, nx / n, 1.0)
    ny = select(big, ny / n, 1.0)
    nz = select(big, nz / n, 0.0)
    s = np.sin(alpha / 2.0)
    return s * nx, s * ny, s * nz, np.cos(alpha / 2.0)


@jitable
def _attitude_error(q, r02, r12, r22, ax, ay, az, yaw_sp_deg, mixing):
    """The blended attitude error quaternion of the reduced and the full controller."""
    n = np.sqrt(ax * ax + ay * ay + az * az)
    dx, dy, dz = ax / n, ay / n, az / n
    m = np.sqrt(r02 * r02 + r12 * r12 + r22 * r22)
    reduced = _qnorm(_tilt_quat(r02 / m, r12 / m, r22 / m, dx, dy, dz))
    tilt = _tilt_quat(0.0 * dx, 0.0 * dx, 1.0 + 0.0 * dx, dx, dy, dz)
    half = np.radians(yaw_sp_deg) / 2.0
    yaw_q = (0.0 * half, 0.0 * half, np.sin(half), np.cos(half))
    desired = _qmul(tilt, yaw_q)
    full = _qmul((-q[0], -q[1], -q[2], q[3]), desired)
    flip = select(full[3] < 0.0, -1.0, 1.0)
    full = _qnorm((full[0] * flip, full[1] * flip, full[2] * flip, full[3] * flip))
    # blend: rotate the reduced error towards the full one about z by a share of the angle
    between = _qnorm(_qmul((-reduced[0], -reduced[1], -reduced[2], reduced[3]), full))
    angle = 2.0 * np.arccos(_clip(between[3], -1.0, 1.0))
    sgn = select(between[2] < 0.0, -1.0, 1.0)
    turn = (
        0.0 * angle,
        0.0 * angle,
        np.sin(angle * mixing / 2.0) * sgn,
        np.cos(angle * mixing / 2.0),
    )
    blended = _qnorm(_qmul(reduced, turn))
    low = mixing <= 0.0
    high = mixing >= 1.0
    return (
        select(low, reduced[0], select(high, full[0], blended[0])),
        select(low, reduced[1], select(high, full[1], blended[1])),
        select(low, reduced[2], select(high, full[2], blended[2])),
    )


@jitable
def _heuristic(cmd, omega, threshold, max_rate):
    """A command against a rotation faster than ``threshold`` becomes ``max_rate`` along it."""
    against = (cmd * omega < 0.0) & (np.abs(omega) > threshold)
    return select(against, max_rate * select(omega < 0.0, -1.0, 1.0), cmd)


@jitable
def brescianini_rates(
    active, px, py, pz, vx, vy, vz, roll, pitch, yaw, gx, gy, gz, mem, bb, prm, pb, sp
):
    """The 100 Hz part where ``active``: commanded body rates and collective into memory
    (inputs as :func:`petriplan.drone.control.controller_kernel`'s, pitch legacy)."""
    q = _attitude_quat(np.radians(roll), -np.radians(pitch), np.radians(yaw))
    r02 = 2.0 * q[0] * q[2] + 2.0 * q[3] * q[1]
    r12 = 2.0 * q[1] * q[2] - 2.0 * q[3] * q[0]
    r22 = q[3] * q[3] - q[0] * q[0] - q[1] * q[1] + q[2] * q[2]
    ax, ay, az, coll = _desired_acceleration(px, py, pz, vx, vy, vz, r22, prm, pb, sp)
    ex, ey, ez = _attitude_error(q, r02, r12, r22, ax, ay, az, sp[S_YAW], prm[pb + P_MIXING])
    k = 2.0 / prm[pb + P_TAU_RP]
    wx = _heuristic(k * ex, np.radians(gx), HEURISTIC_RP, OMEGA_RP_MAX)
    wy = _heuristic(k * ey, np.radians(gy), HEURISTIC_RP, OMEGA_RP_MAX)
    wz = _heuristic(
        k * ez + np.radians(sp[S_RATE_YAW]), np.radians(gz), HEURISTIC_YAW, OMEGA_YAW_MAX
    )
    scale = np.maximum(np.maximum(1.0, np.abs(wx) / OMEGA_RP_MAX), np.abs(wy) / OMEGA_RP_MAX)
    scale = np.maximum(scale, np.abs(wz) / OMEGA_YAW_MAX)
    mem[bb + M_OMEGA] = select(active, wx / scale, mem[bb + M_OMEGA])
    mem[bb + M_OMEGA + 1] = select(active, wy / scale, mem[bb + M_OMEGA + 1])
    mem[bb + M_OMEGA + 2] = select(active, wz / scale, mem[bb + M_OMEGA + 2])
    mem[bb + M_COLL] = select(active, coll, mem[bb + M_COLL])


@jitable
def brescianini_outputs(gx, gy, gz, mem, bb, sp):
    """The every-tick body-rate control: ``(thrust [N], torque x, y, z [N m])``."""
    ox = (mem[bb + M_OMEGA] - np.radians(gx)) / TAU_RP_RATE
    oy = (mem[bb + M_OMEGA + 1] - np.radians(gy)) / TAU_RP_RATE
    oz = (mem[bb + M_OMEGA + 2] - np.radians(gz)) / TAU_YAW_RATE
    j = INERTIA
    tx = j[0] * ox + j[1] * oy + j[2] * oz
    ty = j[3] * ox + j[4] * oy + j[5] * oz
    tz = j[6] * ox + j[7] * oy + j[8] * oz
    off = sp[S_MODE_Z] == MODE_DISABLE
    zero = 0.0 * tx
    thrust = select(off, zero, mem[bb + M_COLL] * CF_MASS)
    return thrust, select(off, zero, tx), select(off, zero, ty), select(off, zero, tz)


@jitable
def force_torque_to_legacy(thrust_n, tx, ty, tz):
    """``powerDistributionForceTorque`` as legacy commands ``(thrust, roll, pitch, yaw)``:
    per-motor parts ``t, R, P, Y`` [PWM units] give m1 = t - R - P - Y, m2 = t - R + P + Y,
    m3 = t + R + P - Y, m4 = t + R - P + Y, i.e. legacy roll = 2 R, pitch = -2 P, yaw = -Y
    (a negative motor force is clipped after the cap here, before it in the firmware)."""
    scale = 65535.0 / THRUST_MAX_N
    arm = 0.707106781 * ARM_LENGTH_M
    t = 0.25 * thrust_n * scale
    r = 0.25 / arm * tx * scale
    p = 0.25 / arm * ty * scale
    y = 0.25 * tz / THRUST2TORQUE_M * scale
    return t, 2.0 * r, -2.0 * p, -y
