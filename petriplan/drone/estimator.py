"""A Kalman-like position/velocity estimator fed by external positions (mocap, ``send_extpos``).

Without external positions the simulator hands the controller the true state (delayed and
noised as configured: it stands in for a positioning deck).  Once a drone has received an
external position, the position and velocity its controller sees come from this estimator,
re-expressed from the firmware's error-state Kalman filter (``kalman_core.c``,
``mm_position.c``, ``estimator_kalman.c`` at commit 2a18fc2; read, not copied) reduced to
the translational states, one independent ``[position, velocity]`` filter per world axis:

* **prediction** every 10 ms (the firmware's ``PREDICT_RATE`` of 100 Hz) with the mean of the
  accelerometer samples since the last one, rotated to the world frame with the estimated
  attitude, gravity removed: ``p += v dt + a dt^2 / 2``, ``v += a dt``;
* **process noise** every 1 ms tick, as ``kalmanCoreAddProcessNoise``: the position variance
  grows by ``(pNAcc dt^2)^2`` and the velocity variance by ``(pNAcc dt)^2`` (``kalman.pNAcc_xy``
  0.5, ``kalman.pNAcc_z`` 1.0 m/s^2);
* **update** with each external position as it arrives (``mm_position.c``: one scalar update
  per axis with the measurement's standard deviation, by default ``locSrv.extPosStdDev``
  0.01 m): gain ``K = P H^T / (H P H^T + std^2)``;
* **reset** (``kalman.resetEstimation``, and the first external position) restarts at
  ``kalman.initialX/Y/Z`` (and, on ``resetEstimation``, the yaw at ``kalman.initialYaw``) with
  zero velocity and the initial standard deviations of
  ``kalmanCoreInit`` (100 m in x/y, 1 m in z, 0.01 m/s);
* variances are kept within the firmware's ``MIN_COVARIANCE`` 1e-6 and ``MAX_COVARIANCE`` 100.

A measurement that arrives late (the client's delay) pulls the estimate towards where the drone
*was*, so the controller acts on a lagging estimate exactly as on the drone.

An optional quaternion measurement (``send_extpose``) corrects the yaw of the attitude
estimate (std ``locSrv.extQuatStdDev``); the attitude estimate itself is the simulator's
(true attitude plus the error the IMU noise leaves, see :mod:`petriplan.drone.sim`).

The state lives in an array of shape ``(N_EST, N)``, rows named by the ``E_*`` constants.
"""

from __future__ import annotations

import math

import numpy as np

from petriplan.drone.model import any_true, jitable
from petriplan.drone.params import MAIN_LOOP_RATE_HZ
from petriplan.drone.registry import (
    P_EXT_POS_STD,
    P_EXT_QUAT_STD,
    P_INITIAL_X,
    P_INITIAL_YAW,
    P_PN_ACC_XY,
    P_PN_ACC_Z,
)
from petriplan.errors import InputError

__all__ = [
    "N_EST",
    "initial_estimator_state",
    "estimator_tick",
    "reset_estimator",
    "reset_yaw",
    "update_position",
    "update_yaw",
]

E_ACTIVE = 0  # 1 once the drone has received an external position
E_POS = 1  # x, y, z [m]
E_VEL = 4  # vx, vy, vz [m/s], world frame
E_PPP = 7  # position variances per axis [m^2]
E_PPV = 10  # position-velocity covariances
E_PVV = 13  # velocity variances
E_ACC = 16  # sum of world accelerations since the last prediction [m/s^2]
E_NACC = 19  # number of samples in that sum
E_ATT = 20  # attitude estimate error: roll, pitch, yaw [deg] (estimate minus truth)
E_PYAW = 23  # yaw error variance [deg^2]
E_GYRO = 24  # the last gyro sample x, y, z [deg/s] (noise included)
E_ACCM = 27  # the last accelerometer sample x, y, z [g] (noise included)
N_EST = 30

#: ``PREDICT_RATE`` 100 Hz: a prediction every 10 ticks
PREDICT_EVERY = MAIN_LOOP_RATE_HZ // 100
_TICK = 1.0 / MAIN_LOOP_RATE_HZ
#: ``kalmanCoreInit``'s initial standard deviations (kalman_core_params_defaults.h)
STD_INITIAL_POS_XY_M = 100.0
STD_INITIAL_POS_Z_M = 1.0
STD_INITIAL_VEL_MPS = 0.01
STD_INITIAL_YAW_DEG = math.degrees(0.01)
#: ``measNoiseGyro_yaw`` 0.1 rad/s: the yaw variance's growth
GYRO_YAW_NOISE_DPS = math.degrees(0.1)
#: kalman_core.c's covariance bounds
MIN_COVARIANCE = 1e-6
MAX_COVARIANCE = 100.0


def initial_estimator_state(n_drones: int) -> np.ndarray:
    """The estimator state of ``n_drones`` drones that have received no external position."""
    est = np.zeros((N_EST, n_drones))
    est[E_PYAW] = STD_INITIAL_YAW_DEG**2
    est[E_ACCM + 2] = 1.0  # at rest: 1 g
    return est


def reset_estimator(est: np.ndarray, idx: np.ndarray, prm: np.ndarray) -> None:
    """``kalmanCoreInit`` for the drones ``idx``: the estimate restarts at
    ``kalman.initialX/Y/Z`` at rest, with the initial (bounded) variances."""
    for j in range(3):
        est[E_POS + j, idx] = prm[P_INITIAL_X + j, idx]
        est[E_VEL + j, idx] = 0.0
        std = STD_INITIAL_POS_XY_M if j < 2 else STD_INITIAL_POS_Z_M
        est[E_PPP + j, idx] = min(std**2, MAX_COVARIANCE)
        est[E_PPV + j, idx] = 0.0
        est[E_PVV + j, idx] = STD_INITIAL_VEL_MPS**2
        est[E_ACC + j, idx] = 0.0
    est[E_NACC, idx] = 0.0


def reset_yaw(est: np.ndarray, idx: np.ndarray, true_yaw_deg: np.ndarray, prm) -> None:
    """``kalmanCoreInit``'s attitude for the drones ``idx``: the yaw estimate restarts at
    ``kalman.initialYaw`` [rad] (its error against the true yaw kept in degrees), with the
    initial yaw variance; roll and pitch keep their (gravity-referenced) estimate."""
    yaw = np.degrees(prm[P_INITIAL_YAW, idx])
    est[E_ATT + 2, idx] = (yaw - true_yaw_deg + 180.0) % 360.0 - 180.0
    est[E_PYAW, idx] = STD_INITIAL_YAW_DEG**2


def update_position(
    est: np.ndarray, idx: np.ndarray, position_m: np.ndarray, std_m: np.ndarray, prm: np.ndarray
) -> None:
    """Fuse one external position per drone of ``idx`` (``(len(idx), 3)`` metres, ``std_m``
    ``(len(idx),)`` metres or NaN for the drone's ``locSrv.extPosStdDev``); a drone's first
    one activates its estimator (starting from the reset state)."""
    new = idx[est[E_ACTIVE, idx] == 0.0]
    if len(new):
        reset_estimator(est, new, prm)
        est[E_ACTIVE, new] = 1.0
    std = np.where(np.isnan(std_m), prm[P_EXT_POS_STD, idx], std_m)
    r2 = std * std
    for j in range(3):
        ppp, ppv, pvv = est[E_PPP + j, idx], est[E_PPV + j, idx], est[E_PVV + j, idx]
        s = ppp + r2
        k0, k1 = ppp / s, ppv / s
        innovation = position_m[:, j] - est[E_POS + j, idx]
        est[E_POS + j, idx] += k0 * innovation
        est[E_VEL + j, idx] += k1 * innovation
        est[E_PPP + j, idx] = np.clip((1.0 - k0) * ppp, MIN_COVARIANCE, MAX_COVARIANCE)
        est[E_PPV + j, idx] = (1.0 - k0) * ppv
        est[E_PVV + j, idx] = np.clip(pvv - k1 * ppv, MIN_COVARIANCE, MAX_COVARIANCE)


def update_yaw(
    est: np.ndarray, idx: np.ndarray, yaw_meas_deg: np.ndarray, true_yaw_deg: np.ndarray, prm
) -> None:
    """Fuse a measured yaw (from an external quaternion) into the yaw estimate error, with
    the drone's ``locSrv.extQuatStdDev`` (a quaternion std, about half the angle's)."""
    std_deg = np.degrees(2.0 * prm[P_EXT_QUAT_STD, idx])
    estimate = true_yaw_deg + est[E_ATT + 2, idx]
    innovation = (yaw_meas_deg - estimate + 180.0) % 360.0 - 180.0
    p = est[E_PYAW, idx]
    k = p / (p + std_deg * std_deg)
    est[E_ATT + 2, idx] += k * innovation
    est[E_PYAW, idx] = np.maximum((1.0 - k) * p, MIN_COVARIANCE)


def check_positions(position_m, n: int) -> np.ndarray:
    """``position_m`` as a finite ``(n, 3)`` array (one row broadcast to all)."""
    try:
        pos = np.broadcast_to(np.asarray(position_m, dtype=float), (n, 3))
    except (TypeError, ValueError):
        raise InputError(f"must be (3,) or ({n}, 3) metres", field="position_m") from None
    if not np.all(np.isfinite(pos)):
        raise InputError("must be finite", field="position_m")
    return pos


@jitable
def estimator_tick(tick, est, ax, ay, az, prm):
    """Accumulate one world-acceleration sample, add the process noise and, every 10 ticks,
    predict (drones without external positions are computed too and ignored)."""
    if not any_true(est[E_ACTIVE] != 0.0):
        return
    est[E_ACC] += ax
    est[E_ACC + 1] += ay
    est[E_ACC + 2] += az
    est[E_NACC] += 1.0
    est[E_PYAW] += (GYRO_YAW_NOISE_DPS * _TICK) ** 2
    for j in range(3):
        q = prm[P_PN_ACC_XY] if j < 2 else prm[P_PN_ACC_Z]
        est[E_PPP + j] += (q * _TICK * _TICK) ** 2
        est[E_PVV + j] += (q * _TICK) ** 2
    if tick % PREDICT_EVERY == 0:
        n = np.maximum(est[E_NACC], 1.0)
        dt = est[E_NACC] * _TICK
        for j in range(3):
            a = est[E_ACC + j] / n
            v = est[E_VEL + j]
            est[E_POS + j] += v * dt + 0.5 * a * dt * dt
            est[E_VEL + j] = v + a * dt
            ppp, ppv, pvv = est[E_PPP + j], est[E_PPV + j], est[E_PVV + j]
            est[E_PPP + j] = np.minimum(ppp + 2.0 * dt * ppv + dt * dt * pvv, MAX_COVARIANCE)
            est[E_PPV + j] = ppv + dt * pvv
            est[E_PVV + j] = np.minimum(pvv, MAX_COVARIANCE)
            est[E_ACC + j] = 0.0 * a
        est[E_NACC] = 0.0 * n


def quaternion_yaw_deg(quaternion, n: int) -> np.ndarray:
    """The ZYX yaw [deg] of ``(4,)`` or ``(n, 4)`` quaternions ``(qx, qy, qz, qw)``."""
    try:
        q = np.broadcast_to(np.asarray(quaternion, dtype=float), (n, 4))
    except (TypeError, ValueError):
        raise InputError(f"must be (4,) or ({n}, 4): qx, qy, qz, qw", field="quaternion") from None
    norm = np.linalg.norm(q, axis=1)
    if not np.all(np.isfinite(q)) or np.any(norm == 0.0):
        raise InputError("must be finite and nonzero", field="quaternion")
    qx, qy, qz, qw = (q / norm[:, None]).T
    return np.degrees(np.arctan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)))
