"""The simulated battery (pm.vbat sag, recovery, discharge; pm.state, pm.batteryLevel) and the
firmware's battery-voltage thrust compensation (motors.c motorsCompensateBatteryVoltage)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from petriplan.drone import (
    HAVE_NUMBA,
    LOG_VARIABLES,
    AttitudeSetpoint,
    PositionSetpoint,
    Simulator,
    StopSetpoint,
)
from petriplan.drone import battery as bm
from petriplan.errors import InputError

BACKENDS = ["numpy"] + (["numba"] if HAVE_NUMBA else [])


def _firmware_pwm(thrust_cmd: float, supply_v: float) -> float:
    """The compensated PWM by an independent route: the real root of the firmware's cubic
    thrust(v) = thrust_cmd / 65535 * THRUST_MAX (numpy.roots), times 65535 / supply."""
    c0, c1, c2, c3 = bm.VMOTOR2THRUST
    force = thrust_cmd / 65535.0 * bm.THRUST_MAX_N
    if force < bm.THRUST_MIN_N or supply_v < 2.0:
        return 0.0
    roots = np.roots([c3, c2, c1, c0 - force])
    volt = float(roots[np.argmin(np.abs(roots.imag))].real)
    return float(np.trunc(65535.0 * volt / supply_v))


def test_compensated_pwm_equals_the_firmware_formula():
    bk = bm.battery_constants(Simulator(1).params, True)
    for thrust in (0.0, 6000.0, 8000.0, 20000.0, 36000.0, 50000.0, 65535.0, 80000.0):
        for supply in (1.9, 3.0, 3.7, 4.2):
            got = float(bm.compensate_kernel(np.array(thrust), np.array(supply), bk))
            assert got == pytest.approx(_firmware_pwm(thrust, supply), abs=1.0)
    off = bm.battery_constants(Simulator(1).params, False)
    assert float(bm.compensate_kernel(np.array(36000.0), np.array(3.7), off)) == 36000.0


@pytest.mark.parametrize("backend", BACKENDS)
def test_the_motors_get_the_compensated_pwm(backend):
    quiet: dict[str, Any] = {"gyro_noise_std_dps": 0.0, "accel_noise_std_g": 0.0}  # equal
    sim = Simulator(2, initial_positions=np.zeros((2, 3)), backend=backend, **quiet)
    sim.set_setpoint(None, AttitudeSetpoint(0, 0, 0, 50000))
    sim.advance(1)  # step 1: motors still off; the supply filter takes one sample
    supply = bm.SUPPLY_START_V + 0.01 * (sim.log_variables(0)["pm.vbat"] - bm.SUPPLY_START_V)
    sim.advance(1)  # step 2 (the first attitude update), on the floor: 50000 to every motor
    assert np.all(sim.motor_pwm == _firmware_pwm(50000.0, supply))
    raw = Simulator(1, initial_positions=np.zeros((1, 3)), thrust_compensation=False, **quiet)
    raw.set_setpoint(0, AttitudeSetpoint(0, 0, 0, 50000))
    raw.advance(2)
    assert np.all(raw.motor_pwm == 50000)


def _hover(charge: float, seconds: float, **kw) -> Simulator:
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], battery_charge=charge, **kw)
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    sim.step(seconds)
    return sim


def test_a_falling_battery_raises_the_motor_pwm_for_the_same_thrust():
    full, low = _hover(1.0, 12.0), _hover(0.3, 12.0)
    lf, ll = full.log_variables(0), low.log_variables(0)
    assert ll["pm.vbat"] < lf["pm.vbat"] - 0.1
    # the controller asks for the same thrust (the compensation makes it battery-independent)
    assert ll["stabilizer.thrust"] == pytest.approx(lf["stabilizer.thrust"], abs=30)
    # and the motors get more PWM from the emptier battery, as on a real drone
    assert ll["motor.m1"] > lf["motor.m1"] + 1000
    assert abs(full.positions_m[0, 2] - 1.0) < 0.02 and abs(low.positions_m[0, 2] - 1.0) < 0.02


def test_vbat_sags_under_load_recovers_and_falls_over_a_long_hover():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    rest = sim.log_variables(0)["pm.vbat"]
    assert rest == pytest.approx(4.2, abs=0.02)  # a full battery at rest
    assert sim.log_variables(0)["pm.batteryLevel"] == 90  # pmBatteryChargeFromVoltage's top
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    sim.step(5.0)
    early = sim.log_variables(0)["pm.vbat"]
    assert early < rest - 0.2  # the load: some 2 A through the internal resistance
    sim.step(55.0)
    late = sim.log_variables(0)["pm.vbat"]
    assert late < early - 0.1  # charge used: 33 mAh of 250 in a minute
    assert sim.log_variables(0)["pm.state"] == bm.PM_BATTERY
    sim.set_setpoint(0, StopSetpoint())
    sim.step(0.05)
    unloaded = sim.log_variables(0)["pm.vbat"]
    assert unloaded > late + 0.15  # the ohmic drop goes with the current
    sim.step(30.0)
    assert sim.log_variables(0)["pm.vbat"] > unloaded + 0.03  # then the polarisation relaxes
    assert sim.log_variables(0)["pm.vbat"] < rest  # but the used charge stays used


def test_pm_state_goes_low_after_the_timeout_then_shuts_down():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], battery_charge=0.06)
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 0.5))
    below_low = low_at = shut_at = None
    for _ in range(6000):  # at most 60 s in 10 ms pieces
        sim.advance(10)
        log = sim.log_variables(0)
        if below_low is None and log["pm.vbat"] < 3.2:
            below_low = sim.time_s
        if below_low is not None and log["pm.vbat"] >= 3.2 and low_at is None:
            below_low = None  # the timer restarts when vbat comes back above
        if low_at is None and log["pm.state"] == bm.PM_LOW_POWER:
            low_at = sim.time_s
        if log["pm.state"] == bm.PM_SHUTDOWN:
            shut_at = sim.time_s
            break
    assert below_low is not None and low_at is not None and shut_at is not None
    # PM_BAT_LOW_TIMEOUT: more than 5 s below pm.lowVoltage, seen by the 10 Hz pm task
    assert 5.0 < low_at - below_low <= 5.25
    assert shut_at - low_at > 0.0
    sim.step(2.0)
    assert np.all(sim.motor_pwm == 0) and sim.positions_m[0, 2] == 0.0  # power off: it fell
    assert sim.log_variables(0)["pm.state"] == bm.PM_SHUTDOWN


def test_pm_low_voltage_is_a_parameter():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    sim.set_param(0, "pm.lowVoltage", 4.3)  # above a full battery: low after 5 s
    sim.step(5.05)
    assert sim.log_variables(0)["pm.state"] == bm.PM_BATTERY
    sim.step(0.2)
    assert sim.log_variables(0)["pm.state"] == bm.PM_LOW_POWER


def test_battery_log_variables_and_levels():
    names = dict(LOG_VARIABLES)
    assert names["pm.state"] == "int8" and names["pm.batteryLevel"] == "uint8"
    volts = np.array([2.9, 3.0, 3.5, 3.79, 3.9, 4.05, 4.2])
    np.testing.assert_array_equal(bm.charge_level_pct(volts), [0, 0, 10, 20, 50, 90, 90])
    levels = [Simulator(1, battery_charge=c).log_variables(0)["pm.batteryLevel"] for c in (0.5, 1)]
    assert levels[0] < levels[1]
    with pytest.raises(InputError):
        Simulator(1, battery_charge=0.0)
    with pytest.raises(InputError):
        Simulator(2, battery_charge=[1.0, 1.5])
