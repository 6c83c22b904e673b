"""External positions (mocap / cflib's send_extpos) fused by the simulator's estimator:
hovering and following them, the lag of a slow delayed source (the seed's Kinect finding),
kalman.resetEstimation with kalman.initialX/Y/Z, and the locSrv / kalman parameters."""

from __future__ import annotations

import math

import numpy as np
import pytest

from petriplan.drone import HAVE_NUMBA, PositionSetpoint, Simulator
from petriplan.errors import InputError

STEP_TICKS = 10  # the CRTP server's control step


def _fly_with_mocap(sim, seconds, rate_hz, delay_s, offset=(0.0, 0.0, 0.0), history=None):
    """Step ``sim`` in 10 ms pieces, feeding drone 0 the true position of ``delay_s`` ago
    (plus ``offset``) every ``1 / rate_hz`` s; returns the ``(steps, N, 3)`` true positions."""
    history = [] if history is None else history
    period = 1.0 / rate_hz
    next_t = sim.time_s
    delay_steps = round(delay_s / (STEP_TICKS / 1000))
    out = []
    for _ in range(round(seconds * 100)):
        history.append(sim.positions_m[0])
        if sim.time_s + 1e-9 >= next_t:
            seen = history[max(len(history) - 1 - delay_steps, 0)]
            sim.set_external_position(0, seen + np.asarray(offset))
            next_t += period
        sim.advance(STEP_TICKS)
        out.append(sim.positions_m)
    return np.array(out)


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
def test_the_estimator_gives_the_same_flight_on_both_backends():
    runs = []
    for backend in ("numpy", "numba"):
        sim = Simulator(2, initial_positions=[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], backend=backend)
        sim.set_setpoint(None, PositionSetpoint(0.0, 0.0, 0.5))
        _fly_with_mocap(sim, 1.5, 30.0, 0.05)
        runs.append((sim.state, sim.log_variables(0)))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    assert runs[0][1] == runs[1][1]


def test_a_drone_on_external_positions_hovers_and_follows_them():
    # drone 0 flies on mocap, drone 1 (1 m away) on the simulator's true-state estimate
    sim = Simulator(2, initial_positions=[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 0.5))
    sim.set_setpoint(1, PositionSetpoint(1.0, 0.0, 0.5))
    flown = _fly_with_mocap(sim, 6.0, 100.0, 0.0)
    assert list(sim.external_position_active) == [True, False]
    assert np.linalg.norm(sim.positions_m[0] - [0.0, 0.0, 0.5]) < 0.05
    gap = flown[:, 0] - flown[:, 1] + [1.0, 0.0, 0.0]
    assert np.abs(gap).max() < 0.015  # the same climb as on a perfect estimate
    assert flown[:, 0, 2].max() > 0.5  # the firmware's climb, overshoot included
    log = sim.log_variables(0)
    assert log["kalman.varPX"] < 1e-3
    # the estimate, not the truth, is what the controller uses: a mocap frame shifted by
    # +0.3 m in x makes the drone hold 0.3 m short of the setpoint in the true frame
    _fly_with_mocap(sim, 6.0, 100.0, 0.0, offset=(0.3, 0.0, 0.0))
    assert sim.positions_m[0] == pytest.approx([-0.3, 0.0, 0.5], abs=0.02)
    assert sim.log_variables(0)["stateEstimate.x"] == pytest.approx(0.0, abs=0.02)


def _step_rms(rate_hz, delay_s):
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    history: list[np.ndarray] = []
    _fly_with_mocap(sim, 6.0, 100.0, 0.0, history=history)  # take off on a good source
    sim.set_setpoint(0, PositionSetpoint(0.5, 0.0, 1.0))
    flown = _fly_with_mocap(sim, 8.0, rate_hz, delay_s, history=history)
    err = flown[:, 0] - [0.5, 0.0, 1.0]
    return math.sqrt(float(np.mean(np.sum(err[300:] ** 2, axis=1))))


def test_a_30_hz_source_delayed_by_150_ms_tracks_worse_than_100_hz_undelayed():
    fast = _step_rms(100.0, 0.0)
    kinect = _step_rms(30.0, 0.15)
    assert fast < 0.03  # settled within 3 s of the step
    assert kinect > 3.0 * fast


def test_reset_estimation_restarts_the_estimate_at_initial_xyz():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 0.5))
    _fly_with_mocap(sim, 4.0, 100.0, 0.0)
    for name, value in (("X", 1.5), ("Y", -0.5), ("Z", 0.25)):
        assert sim.set_param(0, f"kalman.initial{name}", value) == value
    sim.set_param(0, "kalman.resetEstimation", 1)
    sim.advance(1)
    log = sim.log_variables(0)
    assert sim.get_param(0, "kalman.resetEstimation") == 0
    assert (log["stateEstimate.x"], log["stateEstimate.y"]) == pytest.approx((1.5, -0.5), abs=1e-3)
    assert log["stateEstimate.z"] == pytest.approx(0.25, abs=1e-3)
    assert log["kalman.varPX"] == pytest.approx(100.0)  # kalmanCoreInit's 100 m, bounded
    assert log["kalman.varPZ"] == pytest.approx(1.0, rel=1e-3)
    # the next measurements pull it back (cflib's reset_estimator waits for this)
    _fly_with_mocap(sim, 0.2, 100.0, 0.0)
    log = sim.log_variables(0)
    assert log["kalman.varPX"] < 1e-3
    assert log["stateEstimate.x"] == pytest.approx(sim.positions_m[0, 0], abs=0.02)


def test_reset_estimation_restarts_the_yaw_estimate_at_initial_yaw():
    """cflib's initial_position.py: ``kalman.initialYaw`` [rad] then ``resetEstimation``; the
    estimated yaw restarts there (the body does not turn), and a mocap quaternion pulls it
    back to the truth."""
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], gyro_noise_std_dps=0.0)
    sim.set_external_position(0, [0.0, 0.0, 0.0])
    sim.advance(10)
    assert sim.log_variables(0)["stateEstimate.yaw"] == pytest.approx(0.0, abs=0.1)
    assert sim.set_param(0, "kalman.initialYaw", math.radians(90.0)) == pytest.approx(
        math.radians(90.0)
    )
    sim.set_param(0, "kalman.resetEstimation", 1)
    sim.advance(1)
    assert sim.log_variables(0)["stateEstimate.yaw"] == pytest.approx(90.0, abs=0.1)
    assert math.degrees(sim.state[0, 8]) == pytest.approx(0.0, abs=1e-6)
    for _ in range(50):
        sim.set_external_position(0, [0.0, 0.0, 0.0], quaternion=[0.0, 0.0, 0.0, 1.0])
        sim.advance(10)
    assert sim.log_variables(0)["stateEstimate.yaw"] == pytest.approx(0.0, abs=1.0)


def test_the_measurement_std_sets_the_gain():
    sims = [Simulator(1, initial_positions=[[0.0, 0.0, 0.0]]) for _ in range(2)]
    sims[1].set_param(0, "locSrv.extPosStdDev", 0.5)
    for sim in sims:
        sim.set_external_position(0, [0.0, 0.0, 0.0], std_m=0.01)  # variance now ~1e-4
        sim.advance(10)
        sim.set_external_position(0, [0.1, 0.0, 0.0])  # with each drone's extPosStdDev
        sim.advance(1)
    tight, loose = (s.log_variables(0)["stateEstimate.x"] for s in sims)
    assert tight == pytest.approx(0.05, abs=0.005)  # equal variances: half-way
    assert 0.0 < loose < 0.001  # the same jump, trusted much less
    sims[0].set_external_position(0, [0.2, 0.0, 0.0], std_m=10.0)
    sims[0].advance(1)
    assert sims[0].log_variables(0)["stateEstimate.x"] == pytest.approx(tight, abs=1e-3)


def test_an_external_quaternion_corrects_the_yaw_estimate():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    half = math.radians(30.0) / 2  # a mocap frame turned by 30 deg about z
    for _ in range(50):
        sim.set_external_position(
            0, [0.0, 0.0, 0.0], quaternion=[0, 0, math.sin(half), math.cos(half)]
        )
        sim.advance(10)
    assert sim.log_variables(0)["stateEstimate.yaw"] == pytest.approx(30.0, abs=1.0)


def test_bad_external_positions_are_input_errors():
    sim = Simulator(2)
    with pytest.raises(InputError):
        sim.set_external_position(0, [0.0, float("nan"), 0.0])
    with pytest.raises(InputError):
        sim.set_external_position(None, [[0.0, 0.0]])
    with pytest.raises(InputError):
        sim.set_external_position([0, 0], [0.0, 0.0, 0.0])
    with pytest.raises(InputError):
        sim.set_external_position(0, [0.0, 0.0, 0.0], std_m=0.0)
    with pytest.raises(InputError):
        sim.set_external_position(0, [0.0, 0.0, 0.0], quaternion=[0, 0, 0, 0])
    assert not sim.external_position_active.any()
    sim.set_external_position(1, [0.5, 0.0, 0.0])
    assert list(sim.external_position_active) == [False, True]
    sim.clear_external_position(1)
    assert not sim.external_position_active.any()
