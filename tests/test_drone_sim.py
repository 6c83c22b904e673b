"""The vectorised simulator: ground, determinism, noise, delay, vectorisation, backends, logs,
and the validation experiments' metrics."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from petriplan.drone import (
    HAVE_NUMBA,
    LOG_VARIABLES,
    HoverSetpoint,
    PositionSetpoint,
    Simulator,
    StopSetpoint,
    VelocityWorldSetpoint,
    ZDistanceSetpoint,
    experiments,
)
from petriplan.errors import InputError

#: no IMU noise: for the checks of exact, noise-free properties
QUIET: dict[str, Any] = {"gyro_noise_std_dps": 0.0, "accel_noise_std_g": 0.0}
BACKENDS = ["numpy"] + (["numba"] if HAVE_NUMBA else [])


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_drone_with_motors_off_rests_on_the_floor(backend):
    sim = Simulator(2, initial_positions=[[0, 0, 0], [1, 0, 1.0]], backend=backend, record=True)
    sim.step(1.0)
    rec = sim.recording()
    assert rec.position_m[:, :, 2].min() >= 0.0
    np.testing.assert_array_equal(sim.state[0], np.zeros(12))
    assert sim.state[1, 2] == 0.0  # fell 1 m (takes ~0.45 s) and stays down
    assert np.all(sim.state[1, 3:6] == 0.0)
    assert np.all(sim.motor_pwm == 0)


def test_a_grounded_drone_lifts_off_once_thrust_exceeds_weight():
    sim = Simulator(1, initial_positions=[[0, 0, 0]])
    sim.set_setpoint(0, PositionSetpoint(0, 0, 0.5))
    sim.step(3.0)
    assert sim.state[0, 2] > 0.4
    sim.set_setpoint(0, StopSetpoint())
    sim.step(2.0)
    assert sim.state[0, 2] == 0.0


def _noisy_run(seed, chunks=(1.0,), **kw):
    sim = Simulator(
        2,
        position_noise_std_m=0.01,
        velocity_noise_std_mps=0.02,
        gyro_noise_std_dps=1.0,
        rng=seed,
        **kw,
    )
    sim.set_setpoint(None, PositionSetpoint(0.0, 0.0, 1.0))
    for c in chunks:
        sim.step(c)
    return sim.state


def test_runs_are_deterministic_for_a_seed_and_depend_on_it():
    a = _noisy_run(11)
    b = _noisy_run(11)
    c = _noisy_run(12)
    np.testing.assert_array_equal(a, b)
    assert np.abs(a - c).max() > 1e-6
    g = _noisy_run(np.random.default_rng(11))
    np.testing.assert_array_equal(a, g)


@pytest.mark.parametrize("backend", BACKENDS)
def test_warm_up_changes_nothing(backend):
    """warm_up() compiles the kernel (servers call it before answering) and leaves the clock,
    the state and the noise stream as they were."""

    def run(warm):
        sim = Simulator(2, position_noise_std_m=0.01, rng=5, backend=backend)
        if warm:
            sim.warm_up()
            assert sim.time_s == 0.0
        sim.set_setpoint(None, PositionSetpoint(0.0, 0.0, 1.0))
        sim.step(0.2)
        return sim.state

    np.testing.assert_array_equal(run(True), run(False))


def test_stepping_in_pieces_equals_stepping_at_once():
    np.testing.assert_array_equal(_noisy_run(3, (1.0,)), _noisy_run(3, (0.25, 0.5, 0.25)))


def test_noise_changes_the_flight_and_the_reported_variance():
    quiet = Simulator(1, **QUIET)
    noisy = Simulator(1, position_noise_std_m=0.02, rng=1, **QUIET)
    for s in (quiet, noisy):
        s.set_setpoint(0, PositionSetpoint(0, 0, 1))
        s.step(3.0)
    assert np.abs(quiet.state[0, :3] - noisy.state[0, :3]).max() > 1e-4
    assert quiet.state[0, 1] == 0.0  # without noise nothing excites y
    assert noisy.log_variables(0)["kalman.varPX"] == pytest.approx(0.02**2 + 1e-6)


def test_the_position_estimate_is_the_true_position_delayed():
    delay_ticks = 50
    sim = Simulator(
        1,
        feedback_delay_s=delay_ticks / 1000,
        record=True,
        record_every_s=0.001,
        initial_positions=[[0, 0, 0]],
    )
    assert sim.feedback_delay_s == pytest.approx(0.05)
    sim.set_setpoint(0, PositionSetpoint(0, 0, 1))
    sim.step(1.0)
    rec = sim.recording()
    est_z = sim.log_variables(0)["stateEstimate.z"]
    # the estimate used in the last tick was sampled delay_ticks before that tick began
    assert est_z == rec.position_m[-1 - 1 - delay_ticks, 0, 2]
    assert abs(est_z - sim.state[0, 2]) > 0.01  # climbing, so the lag is visible


def test_longer_delay_degrades_the_step_response():
    out = []
    for delay in (0.0, 0.1):
        sim = Simulator(1, feedback_delay_s=delay, initial_positions=[[0, 0, 1.0]], record=True)
        sim.set_setpoint(0, ZDistanceSetpoint(0, 0, 0, 1.0))
        sim.step(1.0)
        sim.set_setpoint(0, PositionSetpoint(1.0, 0, 1.0))
        sim.step(5.0)
        out.append(sim.recording().position_m[:, 0, 0].max())
    assert out[1] > out[0] + 0.05  # more overshoot with the Kinect-like lag


@pytest.mark.parametrize("backend", BACKENDS)
def test_drones_stepped_together_equal_each_stepped_alone(backend):
    starts = np.array([[0, 0, 0], [1, 2, 0], [-1, 0.5, 0.3]])
    yaws = np.array([0.0, 45.0, -120.0])
    sps = [
        PositionSetpoint(0.5, 0.2, 1.0, 20),
        HoverSetpoint(0.3, -0.1, 15.0, 0.8),
        VelocityWorldSetpoint(0.2, 0.1, 0.3, -10.0),
    ]
    # noise-free: the noise of N drones is drawn together, so it differs from one drone's
    together = Simulator(
        3,
        initial_positions=starts,
        initial_yaw_deg=yaws,
        backend=backend,
        feedback_delay_s=0.02,
        **QUIET,
    )
    for i, sp in enumerate(sps):
        together.set_setpoint(i, sp)
    together.set_param(2, "velCtlPid.vxKp", 15.0)
    together.step(0.8)
    for i, sp in enumerate(sps):
        alone = Simulator(
            1,
            initial_positions=starts[i : i + 1],
            initial_yaw_deg=yaws[i : i + 1],
            backend=backend,
            feedback_delay_s=0.02,
            **QUIET,
        )
        alone.set_setpoint(0, sp)
        if i == 2:
            alone.set_param(0, "velCtlPid.vxKp", 15.0)
        alone.step(0.8)
        np.testing.assert_array_equal(together.state[i], alone.state[0])
        np.testing.assert_array_equal(together.motor_pwm[i], alone.motor_pwm[0])


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_numba_and_numpy_backends_agree():
    def run(backend):
        sim = Simulator(
            3,
            backend=backend,
            position_noise_std_m=0.003,
            gyro_noise_std_dps=0.5,
            feedback_delay_s=0.03,
            rng=5,
            dt_physics_s=0.0005,
        )
        sim.set_setpoint(0, PositionSetpoint(0.4, 0.0, 1.0, 30.0))
        sim.set_setpoint(1, HoverSetpoint(0.2, 0.1, 20.0, 0.7))
        sim.set_setpoint(2, ZDistanceSetpoint(3.0, -2.0, 5.0, 0.9))
        sim.step(0.6)
        return sim.state, sim.motor_pwm

    (sa, pa), (sb, pb) = run("numpy"), run("numba")
    assert Simulator(1, backend="numba").backend == "numba"
    np.testing.assert_allclose(sa, sb, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(pa, pb)


def test_finer_physics_step_gives_nearly_the_same_flight():
    out = []
    for dt in (0.001, 0.00025):
        sim = Simulator(1, dt_physics_s=dt)
        sim.set_setpoint(0, PositionSetpoint(0.5, 0, 1))
        sim.step(2.0)
        out.append(sim.state[0])
    assert np.abs(out[0][:3] - out[1][:3]).max() < 2e-3


def test_constructor_and_step_arguments_are_checked():
    for kwargs, field in [
        ({"dt_physics_s": 0.0003}, "dt_physics_s"),
        ({"dt_physics_s": -1.0}, "dt_physics_s"),
        ({"feedback_delay_s": -0.1}, "feedback_delay_s"),
        ({"position_noise_std_m": float("nan")}, "position_noise_std_m"),
        ({"initial_positions": np.zeros((2, 3))}, "initial_positions"),
        ({"backend": "cuda"}, "backend"),
        ({"rng": "seed"}, "rng"),
    ]:
        with pytest.raises(InputError) as info:
            Simulator(1, **kwargs)
        assert info.value.field == field
    with pytest.raises(InputError):
        Simulator(0)
    sim = Simulator(2)
    with pytest.raises(InputError):
        sim.step(-1.0)
    with pytest.raises(InputError):
        sim.set_setpoint(5, StopSetpoint())
    with pytest.raises(InputError):
        sim.set_setpoint(0, "hover")
    with pytest.raises(InputError):
        sim.recording()


def test_recording_and_log_variables():
    sim = Simulator(2, record=True, record_every_s=0.02)
    sim.set_setpoint(None, PositionSetpoint(0, 0, 1))
    sim.step(1.0)
    rec = sim.recording()
    assert rec.t_s.shape == (51,)
    assert rec.position_m.shape == (51, 2, 3) and rec.motor_pwm.shape == (51, 2, 4)
    assert np.all(np.diff(rec.t_s) > 0)
    logs = sim.log_variables(1)
    assert list(logs) == [name for name, _ in LOG_VARIABLES]
    assert all(isinstance(logs[f"motor.m{i}"], int) for i in range(1, 5))
    assert 3.0 < logs["pm.vbat"] < 4.2
    q = np.array([logs[f"stateEstimate.q{a}"] for a in "xyzw"])
    assert np.linalg.norm(q) == pytest.approx(1.0)
    assert logs["stateEstimate.z"] == pytest.approx(sim.state[1, 2], abs=0.02)


def test_step_metrics_of_a_first_order_response():
    tau = 0.5
    t = np.linspace(0.0, 10.0, 200001)
    y = 2.0 * (1.0 - np.exp(-t / tau))
    m = experiments.step_metrics(t, y, 0.0, 2.0)
    assert m.rise_time_s == pytest.approx(tau * math.log(9.0), abs=1e-4)
    assert m.overshoot_pct == 0.0
    assert m.settling_time_s == pytest.approx(tau * math.log(50.0), abs=1e-4)
    under = experiments.step_metrics(t[:1000], y[:1000], 0.0, 2.0)
    assert math.isnan(under.settling_time_s)
    osc = 1.0 - np.exp(-t) * np.cos(3 * t)
    assert experiments.step_metrics(t, osc, 0.0, 1.0).overshoot_pct > 10.0


def test_equal_motor_hold_and_hover_analysis():
    hold = experiments.equal_motor_hold(duration_s=1.0)
    assert hold.initial_acceleration_norm < 1e-12
    assert hold.max_position_drift_m < 1e-9
    h = experiments.hover_analysis()
    assert 4 * h.thrust_per_motor_n == pytest.approx(0.027 * 9.81)
    assert h.max_thrust_to_weight > 2.0


def test_climb_reaches_and_holds_the_height():
    res = experiments.climb(1.0, 20.0)
    m = res.metrics
    assert 0.3 < m.rise_time_s < 3.0
    assert math.isfinite(m.settling_time_s) and m.settling_time_s < 20.0
    assert abs(m.final_error) < 0.02
    # the mean of the last second: the PWM still rises as the battery drains (some 20-40 a
    # second), so the last sample is a little higher
    last = res.recording.motor_pwm[-1, 0].mean()
    assert last - 40 < res.hover_pwm_measured < last


def test_set_state_teleports_and_refills_the_delay_line():
    sim = Simulator(2, feedback_delay_s=0.05)
    s = np.zeros(12)
    s[0:3] = (1.0, -1.0, 2.0)
    s[3] = 0.5  # forward at 0.5 m/s
    sim.set_state(1, s)
    np.testing.assert_array_equal(sim.state[1], s)
    sim.advance(1)
    logs = sim.log_variables(1)
    assert (logs["stateEstimate.x"], logs["stateEstimate.z"]) == (1.0, 2.0)
    assert logs["stateEstimate.vx"] == 0.5
    assert sim.state[0, 2] == 0.0  # the other drone is untouched
    with pytest.raises(InputError):
        sim.set_state(0, np.full(12, np.nan))
