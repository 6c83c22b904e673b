"""IMU noise (BMI088 densities, on by default): the logged gyro, accelerometer and attitude vary
at rest as on a real drone (cflib's sys_test test_logging expects it), the attitude the
controller gets is an estimate with the error the noise leaves, and 0 disables it."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from petriplan.drone import PositionSetpoint, Simulator
from petriplan.drone.kernel import ACCEL_NOISE_STD_G, GYRO_NOISE_STD_DPS

NAMES = ("stabilizer.roll", "stabilizer.pitch", "gyro.x", "gyro.y", "gyro.z", "acc.x", "acc.z")


def _samples(sim, n=400, every=5):
    out: dict[str, list[float]] = {name: [] for name in NAMES}
    for _ in range(n):
        sim.advance(every)
        log = sim.log_variables(0)
        for name in NAMES:
            out[name].append(log[name])
    return {k: np.array(v) for k, v in out.items()}


def test_at_rest_the_imu_logs_vary_with_the_bmi088_noise():
    s = _samples(Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], rng=7))
    for name in NAMES:
        assert np.std(s[name]) > 0.0, name  # no longer exactly constant
    for axis in ("x", "y", "z"):
        assert np.std(s[f"gyro.{axis}"]) == pytest.approx(GYRO_NOISE_STD_DPS, rel=0.15)
    assert np.std(s["acc.x"]) == pytest.approx(ACCEL_NOISE_STD_G, rel=0.15)
    assert np.mean(s["acc.z"]) == pytest.approx(1.0, abs=3 * ACCEL_NOISE_STD_G)
    # the attitude estimate wanders a little (gyro noise integrated, pulled back by gravity)
    assert 1e-4 < np.abs(s["stabilizer.roll"]).max() < 0.1


def test_zero_disables_the_imu_noise():
    quiet = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], gyro_noise_std_dps=0.0,
                      accel_noise_std_g=0.0)  # fmt: skip
    s = _samples(quiet, n=50)
    for name in NAMES:
        expected = 1.0 if name == "acc.z" else 0.0
        assert np.all(s[name] == expected), name


def test_the_noise_is_seeded_and_configurable():
    a, b, c = (_samples(Simulator(1, rng=seed), n=20) for seed in (3, 3, 4))
    np.testing.assert_array_equal(a["gyro.x"], b["gyro.x"])
    assert not np.array_equal(a["gyro.x"], c["gyro.x"])
    loud = _samples(Simulator(1, gyro_noise_std_dps=2.0, accel_noise_std_g=0.01), n=200)
    assert np.std(loud["gyro.y"]) == pytest.approx(2.0, rel=0.2)
    assert np.std(loud["acc.x"]) == pytest.approx(0.01, rel=0.2)


def test_the_controller_flies_on_the_noisy_attitude_estimate():
    off: dict[str, Any] = {"gyro_noise_std_dps": 0.0, "accel_noise_std_g": 0.0}
    sims = [Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], **kw) for kw in ({}, off)]
    for sim in sims:
        sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
        sim.step(12.0)
    noisy, quiet = sims
    assert np.linalg.norm(noisy.positions_m[0] - [0.0, 0.0, 1.0]) < 0.01  # still hovers
    assert quiet.positions_m[0, 1] == 0.0 and noisy.positions_m[0, 1] != 0.0
    log = noisy.log_variables(0)
    error = log["stabilizer.roll"] - math.degrees(noisy.state[0, 6])
    assert 0.0 < abs(error) < 0.1  # the estimate is not the truth, but close
    assert log["stateEstimate.roll"] == log["stabilizer.roll"]


def test_with_the_imu_noise_stepping_in_pieces_equals_stepping_at_once():
    runs = []
    for chunks in ((1.0,), (0.25, 0.5, 0.25)):
        sim = Simulator(2, rng=11)
        sim.set_setpoint(None, PositionSetpoint(0.0, 0.0, 1.0))
        for c in chunks:
            sim.step(c)
        runs.append(sim.state)
    np.testing.assert_array_equal(runs[0], runs[1])
