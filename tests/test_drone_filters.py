"""The attitude/rate PIDs' D-term low-pass filters (attitude_pid_controller.c: pid_attitude.
attFiltEn/attFiltCut, pid_rate.rateFiltEn/omx/omy/omzFiltCut, read at boot by pidInit) and the
stabilizer loop's first step (stabilizerStep starts at 1: the first attitude update is at the
second tick, the first position update at the tenth)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import butter, lfilter

from petriplan.drone import (
    PARAMETERS,
    AttitudeSetpoint,
    PositionSetpoint,
    Simulator,
)

DT = 1.0 / 500.0  # the attitude and rate PIDs' period


def test_filter_parameters_are_registered_with_the_firmware_defaults():
    specs = {s.full_name: s for s in PARAMETERS}
    sim = Simulator(1)
    expected = {
        "pid_attitude.attFiltEn": ("int8", 0),
        "pid_attitude.attFiltCut": ("float", 15.0),
        "pid_rate.rateFiltEn": ("int8", 0),
        "pid_rate.omxFiltCut": ("float", 30.0),
        "pid_rate.omyFiltCut": ("float", 30.0),
        "pid_rate.omzFiltCut": ("float", 30.0),
        "pid_attitude.yawMaxDelta": ("float", 0.0),
    }
    for name, (c_type, value) in expected.items():
        assert specs[name].c_type == c_type and sim.get_param(0, name) == value


def _spinning(**params) -> Simulator:
    """A drone in the air at 30000 thrust with a yaw and a roll rate to damp, its yaw
    attitude PID and roll rate PID reduced to their D terms, params set, then rebooted."""
    sim = Simulator(  # no IMU noise: the test reads what was fed from the logs of a tick before
        1, initial_positions=[[0.0, 0.0, 5.0]], gyro_noise_std_dps=0.0, accel_noise_std_g=0.0
    )
    for name, value in {
        "pid_attitude.yaw_kp": 0.0,
        "pid_attitude.yaw_ki": 0.0,
        "pid_rate.roll_kp": 0.0,
        "pid_rate.roll_ki": 0.0,
        "pid_rate.roll_kd": 2.5,
        **params,
    }.items():
        sim.set_param(0, name, value)
    sim.reboot(0)
    state = np.zeros(12)
    state[2], state[9], state[11] = 5.0, 0.6, 1.5  # z, roll rate p, yaw rate r [rad/s]
    sim.set_state(0, state)
    sim.set_setpoint(0, AttitudeSetpoint(0.0, 0.0, 0.0, 30000.0))
    return sim


def _run(sim, ticks=120):
    """Per attitude tick: the yaw and roll rate fed in, and the yaw-rate setpoint and roll
    command that came out; plus the yaw fed at the step before the first (the thrust-0 reset
    at step 1 set the attitude PIDs' previous measurement to it, the rate PIDs' to 0)."""
    fed_yaw, fed_p, yaw_rate, cmd_roll = [], [], [], []
    yaw_before_first = None
    for _ in range(ticks):
        before = sim.log_variables(0)
        sim_state_p = sim.state[0, 9]  # the roll rate the gyro reads in the coming tick
        sim.advance(1)
        if sim.tick == 1:
            yaw_before_first = before["stabilizer.yaw"]
        if sim.tick % 2 == 0:  # stabilizerStep = tick + 1 even: an attitude update
            after = sim.log_variables(0)
            fed_yaw.append(before["stabilizer.yaw"])
            fed_p.append(math.degrees(float(sim_state_p)))
            yaw_rate.append(after["controller.yawRate"])
            cmd_roll.append(after["controller.cmd_roll"])
    yaw = np.array([yaw_before_first, *fed_yaw])
    return yaw, np.array([0.0, *fed_p]), np.array(yaw_rate), np.array(cmd_roll)


def _d_terms(measured, kd, cutoff_hz=None):
    """kd times the (optionally Butterworth-filtered) derivative ``-(m[k] - m[k-1]) / dt`` of
    the measurements ``m[1:]`` (``m[0]`` the previous measurement of the first update)."""
    raw = -np.diff(measured) / DT
    if cutoff_hz is not None:
        b, a = butter(2, cutoff_hz, fs=500.0)
        raw = lfilter(b, a, raw)
    return kd * raw


def _int16(x):
    """The rate PID's output as ``saturateSignedInt16`` stores it."""
    return np.trunc(np.clip(x, -32767.0, 32767.0))


def test_without_the_filters_the_d_terms_are_raw_derivatives():
    yaw, p, yaw_rate, cmd_roll = _run(_spinning())
    assert np.abs(yaw_rate).max() > 10.0  # the drone does spin
    np.testing.assert_allclose(yaw_rate, _d_terms(yaw, 0.35), atol=1e-4)
    np.testing.assert_allclose(cmd_roll, _int16(_d_terms(p, 2.5)), atol=1.0)


def test_the_attitude_filter_low_passes_the_attitude_d_term():
    yaw, _, yaw_rate, _ = _run(
        _spinning(**{"pid_attitude.attFiltEn": 1, "pid_attitude.attFiltCut": 20.0})
    )
    np.testing.assert_allclose(yaw_rate, _d_terms(yaw, 0.35, 20.0), atol=1e-4)
    assert np.abs(yaw_rate - _d_terms(yaw, 0.35)).max() > 1.0  # and that differs


def test_the_rate_filter_low_passes_the_rate_d_term():
    _, p, _, cmd_roll = _run(_spinning(**{"pid_rate.rateFiltEn": 1, "pid_rate.omxFiltCut": 25.0}))
    np.testing.assert_allclose(cmd_roll, _int16(_d_terms(p, 2.5, 25.0)), atol=1.0)
    assert np.abs(cmd_roll - _int16(_d_terms(p, 2.5))).max() > 20.0


def test_the_filter_switches_take_effect_at_boot_only():
    sim = _spinning()
    sim.set_param(0, "pid_rate.rateFiltEn", 1)  # no reboot: pidInit has run already
    sim.set_param(0, "pid_attitude.attFiltEn", 1)
    yaw, p, yaw_rate, cmd_roll = _run(sim)
    np.testing.assert_allclose(yaw_rate, _d_terms(yaw, 0.35), atol=1e-4)
    np.testing.assert_allclose(cmd_roll, _int16(_d_terms(p, 2.5)), atol=1.0)


def test_the_first_attitude_update_is_at_step_2_and_the_first_position_update_at_step_10():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    sim.set_setpoint(0, AttitudeSetpoint(10.0, 0.0, 0.0, 20000.0))
    sim.advance(1)  # stabilizerStep 1: no attitude update yet
    assert sim.log_variables(0)["controller.rollRate"] == 0.0
    assert np.all(sim.motor_pwm == 0)  # thrust is taken from the setpoint at attitude rate
    sim.advance(1)  # step 2
    assert sim.log_variables(0)["controller.rollRate"] == pytest.approx(6.0 * 10.0, rel=0.01)
    pos = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    pos.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    pos.advance(9)  # steps 1..9: the position loop has not run, thrust still 0
    assert pos.log_variables(0)["stabilizer.thrust"] == 0.0
    pos.advance(1)  # step 10
    assert pos.log_variables(0)["stabilizer.thrust"] > 30000.0
    assert math.isfinite(pos.log_variables(0)["controller.cmd_thrust"])
