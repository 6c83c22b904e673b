"""Invariants of the Crazyflie 12-state Newton-Euler model (petriplan.drone.model)."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from petriplan.drone import (
    CrazyflieParams,
    hover_state,
    linearize_hover,
    motor_inputs,
    pwm_to_rpm,
    rk4_step,
    rotation_body_to_world,
    rpm_to_pwm,
    state_derivative,
    world_velocity,
)

P = CrazyflieParams()


def _hover_rpm_from_first_principles(p: CrazyflieParams) -> float:
    # four rotors each carrying a quarter of the weight: C_T w^2 = m g / 4
    return math.sqrt(p.mass_kg * p.gravity_mps2 / 4.0 / p.thrust_coeff_n_per_rpm2)


@pytest.mark.parametrize("params", [P, CrazyflieParams.firmware_mass()])
def test_equal_motor_speeds_at_hover_rpm_give_zero_acceleration(params):
    w = _hover_rpm_from_first_principles(params)
    assert params.hover_rpm() == pytest.approx(w, rel=1e-12)
    d = state_derivative(hover_state((0.3, -0.2, 1.0)), np.full(4, w), params)[0]
    assert np.all(np.abs(d) < 1e-12)
    # 1 % more speed on every rotor: pure vertical acceleration 2 % of g, nothing else
    d_up = state_derivative(hover_state(), np.full(4, 1.01 * w), params)[0]
    assert d_up[5] == pytest.approx((1.01**2 - 1.0) * params.gravity_mps2, rel=1e-9)
    assert np.all(np.abs(np.delete(d_up, 5)) < 1e-12)


def test_firmware_mass_preset_needs_more_thrust():
    light, heavy = CrazyflieParams(), CrazyflieParams.firmware_mass()
    assert heavy.mass_kg == 0.029
    d = state_derivative(hover_state(), np.full(4, light.hover_rpm()), heavy)[0]
    assert d[5] < 0.0


def test_hover_pwm_follows_the_affine_fit_and_lies_in_the_motor_range():
    w = _hover_rpm_from_first_principles(P)
    pwm = (w - P.pwm_to_rpm_offset_rpm) / P.pwm_to_rpm_slope_rpm
    assert P.hover_pwm() == pytest.approx(pwm)
    assert float(rpm_to_pwm(w)) == pytest.approx(pwm)
    assert float(pwm_to_rpm(pwm)) == pytest.approx(w)
    assert 20000 < pwm < 65535
    assert float(pwm_to_rpm(0.0)) == 0.0  # PWM 0 is motor off, not the fit's offset


def _mirror_y(s):
    """Reflect states through the x-z plane: y, v, roll, yaw, p, r change sign."""
    m = np.array(s, dtype=float)
    m[..., [1, 4, 6, 8, 9, 11]] *= -1.0
    return m


def _mirror_x(s):
    """Reflect through the y-z plane: x, u, pitch, yaw, q, r change sign."""
    m = np.array(s, dtype=float)
    m[..., [0, 3, 7, 8, 10, 11]] *= -1.0
    return m


@pytest.mark.parametrize(
    ("mirror", "motor_perm"),
    [(_mirror_y, [3, 2, 1, 0]), (_mirror_x, [1, 0, 3, 2])],
    ids=["left-right", "front-back"],
)
def test_mirrored_inputs_give_mirrored_response(mirror, motor_perm):
    # The left-right mirror swaps M1<->M4 and M2<->M3 (and with them the spin direction),
    # the front-back mirror M1<->M2 and M3<->M4.
    w0 = P.hover_rpm()
    rpm = np.array([[w0 * 0.98, w0 * 1.01, w0 * 1.03, w0 * 0.995]])
    s = hover_state((0.1, 0.2, 1.0))[None, :]
    s[0, 3:6] = (0.2, -0.1, 0.05)
    m = mirror(s)
    for _ in range(200):
        s = rk4_step(s, rpm, P, 0.001)
        m = rk4_step(m, rpm[:, motor_perm], P, 0.001)
    assert np.abs(s).max() > 0.1  # it did move
    np.testing.assert_allclose(m, mirror(s), atol=1e-12, rtol=1e-10)


def test_roll_torque_input_mirrored_gives_opposite_roll():
    w0 = P.hover_rpm()
    plus = np.array([[w0 - 50, w0 - 50, w0 + 50, w0 + 50]])  # left rotors faster: +roll
    minus = plus[:, [3, 2, 1, 0]]
    dp = state_derivative(hover_state(), plus, P)[0]
    dm = state_derivative(hover_state(), minus, P)[0]
    assert dp[9] > 0 and dm[9] == pytest.approx(-dp[9])
    np.testing.assert_allclose(np.delete(dp, 9), np.delete(dm, 9), atol=1e-12)


def test_yaw_torque_sign_comes_from_the_torque_coefficient():
    # M2/M4 spin clockwise, so speeding them up turns the body counter-clockwise (+r).
    w0 = P.hover_rpm()
    dw = 100.0
    a = math.sqrt(w0**2 + dw**2)  # keeps sum of squares: no net thrust change ...
    b = math.sqrt(w0**2 - dw**2)
    rpm = np.array([[b, a, b, a]])
    u = motor_inputs(rpm, P)[0]
    assert u[0] == pytest.approx(4 * P.thrust_coeff_n_per_rpm2 * w0**2)
    assert abs(u[1]) < 1e-15 and abs(u[2]) < 1e-15
    assert u[3] == pytest.approx(P.torque_coeff_nm_per_rpm2 * 4 * dw**2)
    d = state_derivative(hover_state(), rpm, P)[0]
    assert d[11] == pytest.approx(u[3] / P.izz_kg_m2)
    assert d[11] > 0
    assert abs(d[9]) < 1e-9 and abs(d[10]) < 1e-9


def _fd_jacobian(f, x0, eps):
    f0 = f(x0)
    jac = np.empty((f0.size, x0.size))
    for j in range(x0.size):
        dx = np.zeros_like(x0)
        dx[j] = eps
        jac[:, j] = (f(x0 + dx) - f(x0 - dx)) / (2 * eps)
    return jac


def test_small_angle_linearisation_matches_finite_differences():
    w0 = P.hover_rpm()
    rpm0 = np.full(4, w0)
    x0 = hover_state((0.5, -1.0, 2.0))
    a_fd = _fd_jacobian(lambda x: state_derivative(x, rpm0, P)[0], x0, 1e-6)
    b_rpm_fd = _fd_jacobian(lambda w: state_derivative(x0, w, P)[0], rpm0, 1e-2)
    du_drpm_fd = _fd_jacobian(lambda w: motor_inputs(w, P)[0], rpm0, 1e-2)
    a, b = linearize_hover(P)
    np.testing.assert_allclose(a_fd, a, atol=1e-6)
    np.testing.assert_allclose(b_rpm_fd, b @ du_drpm_fd, rtol=1e-6, atol=1e-9)
    # the known structure: gravity couples tilt into horizontal acceleration
    assert a_fd[3, 7] == pytest.approx(P.gravity_mps2)
    assert a_fd[4, 6] == pytest.approx(-P.gravity_mps2)
    # dU/dw at hover: thrust 2 C_T w for each rotor, roll/pitch arms, yaw signs -,+,-,+
    ct, arm = P.thrust_coeff_n_per_rpm2, P.moment_arm_m
    np.testing.assert_allclose(du_drpm_fd[0], 2 * ct * w0 * np.ones(4), rtol=1e-6)
    np.testing.assert_allclose(
        du_drpm_fd[1], 2 * ct * arm * w0 * np.array([-1, -1, 1, 1]), rtol=1e-6
    )
    np.testing.assert_allclose(
        du_drpm_fd[2], 2 * ct * arm * w0 * np.array([-1, 1, 1, -1]), rtol=1e-6
    )
    np.testing.assert_allclose(
        du_drpm_fd[3], 2 * P.torque_coeff_nm_per_rpm2 * w0 * np.array([-1, 1, -1, 1]), rtol=1e-6
    )


def test_gyroscopic_coupling_uses_qr_for_roll():
    # The seed paper prints p q in the p' row; the rigid body has (Iyy - Izz) q r / Ixx.
    s = hover_state()
    s[10], s[11] = 2.0, 3.0  # q, r
    d = state_derivative(s, np.full(4, P.hover_rpm()), P)[0]
    assert d[9] == pytest.approx((P.iyy_kg_m2 - P.izz_kg_m2) * 6.0 / P.ixx_kg_m2)
    s2 = hover_state()
    s2[9], s2[10] = 2.0, 3.0  # p, q only: no roll acceleration from p q
    d2 = state_derivative(s2, np.full(4, P.hover_rpm()), P)[0]
    assert abs(d2[9]) < 1e-9


def test_vectorised_derivative_equals_row_by_row():
    rng = np.random.default_rng(3)
    n = 7
    states = rng.normal(size=(n, 12)) * [1, 1, 1, 1, 1, 1, 0.4, 0.4, 3, 2, 2, 2]
    rpm = P.hover_rpm() * (1 + 0.1 * rng.normal(size=(n, 4)))
    together = state_derivative(states, rpm, P)
    alone = np.vstack([state_derivative(states[i], rpm[i], P) for i in range(n)])
    np.testing.assert_array_equal(together, alone)
    stepped = rk4_step(states, rpm, P, 0.001)
    stepped_alone = np.vstack(
        [rk4_step(states[i : i + 1], rpm[i : i + 1], P, 0.001) for i in range(n)]
    )
    np.testing.assert_array_equal(stepped, stepped_alone)


def test_position_rate_is_rotated_body_velocity():
    rng = np.random.default_rng(5)
    s = rng.normal(size=(5, 12))
    r = rotation_body_to_world(s[:, 6], s[:, 7], s[:, 8])
    np.testing.assert_allclose(
        np.einsum("nij,nkj->nik", r, r), np.broadcast_to(np.eye(3), r.shape), atol=1e-12
    )
    np.testing.assert_allclose(np.linalg.det(r), 1.0)
    d = state_derivative(s, np.ones((5, 4)) * 1e4, P)
    np.testing.assert_allclose(d[:, 0:3], world_velocity(s), atol=1e-12)


def test_bad_shapes_and_params_are_rejected():
    with pytest.raises(ValueError):
        state_derivative(np.zeros((2, 11)), np.zeros((2, 4)))
    with pytest.raises(ValueError):
        state_derivative(np.zeros((2, 12)), np.zeros((3, 4)))
    with pytest.raises(ValueError):
        CrazyflieParams(mass_kg=-0.01)
    with pytest.raises(ValueError):
        CrazyflieParams(motor_tau_up_s=float("nan"))


def test_drone_package_imports_no_planning_or_crtp_code():
    code = (
        "import sys, petriplan.drone, petriplan.drone.experiments; "
        "print(' '.join(m for m in sys.modules if m.startswith('petriplan.')))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.split()
    forbidden = ("geometry", "petri", "spec", "solve", "planners", "paths", "crtp")
    bad = [m for m in out if m.split(".")[1] in forbidden]
    assert "petriplan.drone.sim" in out
    assert bad == []
