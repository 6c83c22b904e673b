"""The firmware's Brescianini controller (``stabilizer.controller`` = 4): its rate commands
and force/torque distribution against a matrix-based re-derivation written here from
controller_brescianini.c and power_distribution_quadrotor.c at 2a18fc29, then flown."""

from __future__ import annotations

import math

import numpy as np
import pytest
from controller_refs import fly, random_states, rotation_matrix

from petriplan.drone import FullStateSetpoint, PositionSetpoint, Simulator
from petriplan.drone import control as ctl
from petriplan.drone.params import ControllerGains

# -- a matrix-based Brescianini written from controller_brescianini.c -----------------------
BRES = 4


def _rodrigues(axis, angle):
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def ref_brescianini_rates(pos, vel, rpy, gyro, sp_pos, sp_vel, sp_acc, sp_yaw, sp_yaw_rate):
    """Commanded body rates [rad/s] and collective [m/s^2] of one 100 Hz execution (default
    ctrlAtt parameters, mixing 1): the error rotation is ``R_d R^T`` with ``R_d = Rz(yaw_sp)
    R_tilt`` (math3d's qqmul composes right-to-left), as a quaternion with w >= 0."""
    rot = rotation_matrix(math.radians(rpy[0]), -math.radians(rpy[1]), math.radians(rpy[2]))
    e_p = np.subtract(sp_pos, pos)
    e_v = np.subtract(sp_vel, vel)
    acc = e_p / 0.3**2 + 2 * 0.85 / 0.3 * e_v + np.array(sp_acc) + [0, 0, 9.81]
    acc = np.clip(acc, -18.0, 18.0)
    coll = acc[2] / rot[2, 2]
    if abs(coll) > 18.0:
        f, g = 0.25, 9.81
        x, y, z = acc[0], acc[1], acc[2] - g
        a = x * x + y * y + (z * f) ** 2
        b = 2 * z * f * ((1 - f) * z + g)
        c = max(18.0**2 - ((1 - f) * z + g) ** 2, 0.0)
        r = 0.0 if a < 1e-6 else min(max((-b + math.sqrt(b * b + 4 * a * c)) / (2 * a), 0), 1)
        acc = np.array([r * x, r * y, (r * f + 1 - f) * z + g])
    coll = min(max(acc[2] / rot[2, 2], 1.0), 18.0)
    z_d = acc / np.linalg.norm(acc)
    alpha = math.acos(min(max(z_d[2], -1.0), 1.0))
    n = np.cross([0, 0, 1.0], z_d)
    r_tilt = _rodrigues(n / np.linalg.norm(n), alpha)
    r_err = rotation_matrix(0, 0, math.radians(sp_yaw)) @ r_tilt @ rot.T
    w = math.sqrt(1 + np.trace(r_err)) / 2
    v = np.array([r_err[2, 1] - r_err[1, 2], r_err[0, 2] - r_err[2, 0], r_err[1, 0] - r_err[0, 1]])
    cmd = 8.0 * v / (4 * w)
    cmd[2] += math.radians(sp_yaw_rate)
    omega = np.radians(gyro)
    for i, (thr, top) in enumerate(((12, 30), (12, 30), (5, 10))):
        if cmd[i] * omega[i] < 0 and abs(omega[i]) > thr:
            cmd[i] = top if omega[i] >= 0 else -top
    scale = max(1.0, abs(cmd[0]) / 30, abs(cmd[1]) / 30, abs(cmd[2]) / 10)
    return cmd / scale, coll


def ref_force_torque_motors(cmd, coll, gyro):
    """Torques of the 1 kHz rate loop and ``powerDistributionForceTorque``: motor values."""
    inertia = np.array([[16.6e-6, 0.83e-6, 0.72e-6], [0.83e-6, 16.6e-6, 1.8e-6],
                        [0.72e-6, 1.8e-6, 29.3e-6]])  # fmt: skip
    torque = inertia @ ((cmd - np.radians(gyro)) / np.array([0.015, 0.015, 0.0075]))
    arm = 0.046 / math.sqrt(2)
    t, r, p = coll * 0.029 / 4, torque[0] / (4 * arm), torque[1] / (4 * arm)
    y = torque[2] / (4 * 0.0069928948992470565)
    forces = np.array([t - r - p - y, t - r + p + y, t + r + p - y, t + r - p + y])
    return np.maximum(forces, 0.0) / 0.12 * 65535


def _legacy_motors(out):
    """The legacy mixer's four uncapped motor values for (thrust, roll, pitch, yaw)."""
    t, r, p, y = out[:, 0], np.trunc(out[:, 1] / 2), np.trunc(out[:, 2] / 2), out[:, 3]
    return np.stack([t - r + p + y, t - r - p - y, t + r - p + y, t + r + p - y], axis=1)


@pytest.mark.parametrize("sp_yaw", [0.0, 30.0])
def test_brescianini_motor_values_match_the_firmware_formulas(sp_yaw):
    """Brescianini's 100 Hz rate commands (limits, heuristic, scaling, the quaternion order)
    and 1 kHz torques, distributed as the firmware's force/torque mode: the legacy commands
    given to the mixer yield the same motor values within 2 counts, on states with ordinary
    and with fast rotations (the heuristic) and with a saturating collective.  With a yaw
    setpoint of 30 deg (and yaws of +-20 deg) only the rate commands are compared: its yaw
    torque saturates the motors."""
    from petriplan.drone import controllers

    n = 6
    rng = np.random.default_rng(3)
    sp_pos, sp_vel, sp_acc, sp_rate = (0.3, -0.2, 1.2), (0.2, 0.1, 0), (1, 0, 0), 10
    setpoint = FullStateSetpoint(*sp_pos, *sp_vel, *sp_acc, yaw_deg=sp_yaw, yaw_rate_dps=sp_rate)
    mem = ctl.initial_control_memory(n)
    prm = ctl.param_table(ControllerGains(), n)
    prm[ctl.P_CONTROLLER] = BRES
    sp = np.repeat(setpoint.encode()[:, None], n, axis=1)
    fc = ctl.lowpass_coefficients()
    yaw_scale = 0.01 if sp_yaw == 0.0 else 0.12
    rows = [(p, v, a * [1, 1, yaw_scale], g * 0.3) for p, v, a, g in random_states(rng, n)]
    rows[0] = (rows[0][0], rows[0][1], rows[0][2], np.array([900.0, -800.0, 400.0]))
    rows[1] = (rows[1][0] - [0, 0, 2.0], rows[1][1], rows[1][2], rows[1][3])  # 2 m low
    for tick, gyro_step in ((0, False), (1, True)):
        if gyro_step:  # the torque loop runs every tick with the new gyro
            rows = [(p, v, a, g + rng.uniform(-30, 30, 3)) for p, v, a, g in rows]
        cols = [np.array([r[k][j] for r in rows]) for k in range(4) for j in range(3)]
        ctl.controller_kernel(tick, *cols, mem, prm, sp, fc)
        got = _legacy_motors(
            np.stack(
                [
                    mem[ctl.C_CTRL_THRUST],
                    mem[ctl.C_OUT_ROLL],
                    mem[ctl.C_OUT_PITCH],
                    mem[ctl.C_OUT_YAW],
                ],
                axis=1,
            )  # fmt: skip
        )
        if tick == 0:
            refs = [
                ref_brescianini_rates(p, v, a, g, sp_pos, sp_vel, sp_acc, sp_yaw, sp_rate)
                for p, v, a, g in rows
            ]
            base = ctl.C_OTHER + controllers.M_BRES
            np.testing.assert_allclose(mem[base : base + 3].T, [c for c, _ in refs], atol=1e-6)
            np.testing.assert_allclose(mem[base + 3], [k for _, k in refs], rtol=1e-6)
        want = np.array(
            [ref_force_torque_motors(c, k, r[3]) for (c, k), r in zip(refs, rows, strict=True)]
        )
        if sp_yaw == 0.0:
            ok = want.min(axis=1) > 0  # the firmware clips a negative motor before the cap
            assert ok.sum() >= 3
            np.testing.assert_allclose(got[ok], want[ok], atol=2.0)


def test_brescianini_flies_a_position_step():
    t, pos, _ = fly(lambda s: PositionSetpoint(0.2, 0.0, 1.0), 4.0, controller=BRES)
    assert pos[:, 0, 0].max() < 0.26 and abs(pos[-1, 0, 0] - 0.2) < 0.02
    # no integral: P-D on the position with the firmware's CF_MASS (0.029 kg) over a 0.027 kg
    # airframe holds the height a few centimetres high
    assert np.abs(pos[t > 2.0, 0, 2] - 1.0).max() < 0.1
    sim = Simulator(1)
    assert sim.get_param(0, "ctrlAtt.tau_xy") == pytest.approx(0.3)
    assert sim.get_param(0, "ctrlAtt.coll_fairness") == pytest.approx(0.25)
