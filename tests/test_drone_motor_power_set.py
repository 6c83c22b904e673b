"""motorPowerSet.enable / m1..m4 (motors.c motorsSetRatio): the PWMs set directly, overriding
the controller, with a real effect on the motors."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.drone import PARAMETERS, PositionSetpoint, Simulator
from petriplan.drone import battery as bm


def test_motor_power_set_parameters_are_registered():
    specs = {s.full_name: s for s in PARAMETERS}
    sim = Simulator(1)
    assert specs["motorPowerSet.enable"].c_type == "uint8"
    for i in range(1, 5):
        assert specs[f"motorPowerSet.m{i}"].c_type == "uint16"
        assert sim.get_param(0, f"motorPowerSet.m{i}") == 0
    assert sim.get_param(0, "motorPowerSet.enable") == 0


def test_enable_1_sets_each_motor_and_spins_the_rotors_without_a_setpoint():
    sim = Simulator(2, initial_positions=np.zeros((2, 3)))
    for i, value in enumerate((10000, 20000, 30000, 40000), start=1):
        sim.set_param(0, f"motorPowerSet.m{i}", value)
    sim.step(0.5)
    assert np.all(sim.motor_pwm == 0)  # stored, but not enabled: the stop setpoint holds
    sim.set_param(0, "motorPowerSet.enable", 1)
    sim.step(0.5)
    np.testing.assert_array_equal(sim.motor_pwm[0], [10000, 20000, 30000, 40000])
    assert np.all(sim.motor_pwm[1] == 0)  # per drone
    rpm = sim.motor_rpm[0]
    assert np.all(np.diff(rpm) > 0) and rpm[0] > 0  # the rotors follow
    assert sim.log_variables(0)["motor.m3"] == 30000
    assert sim.state[0, 2] == 0.0  # under the weight: it stays on the floor (tilting torque)


def test_enable_2_drives_all_motors_with_m1_and_overrides_the_controller():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    sim.step(4.0)
    assert sim.state[0, 2] > 0.5  # flying on the controller
    sim.set_param(0, "motorPowerSet.m1", 0)
    sim.set_param(0, "motorPowerSet.enable", 2)
    sim.step(2.0)
    assert np.all(sim.motor_pwm == 0) and sim.state[0, 2] == 0.0  # overridden: it fell
    sim.set_param(0, "motorPowerSet.m1", 60000)
    sim.step(1.0)
    assert np.all(sim.motor_pwm == 60000)
    assert sim.state[0, 2] > 1.0  # full power, no controller: it climbs away
    sim.set_param(0, "motorPowerSet.enable", 0)
    sim.step(0.01)
    assert np.any(sim.motor_pwm != 60000)  # the controller is back


def test_enable_3_compensates_m1_for_the_battery():
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    sim.set_param(0, "motorPowerSet.m1", 30000)
    sim.set_param(0, "motorPowerSet.enable", 3)
    sim.advance(1)
    supply = bm.SUPPLY_START_V  # the filter's value at the first tick
    bk = bm.battery_constants(sim.params, True)
    want = float(bm.compensate_kernel(np.array(30000.0), np.array(supply), bk))
    assert np.all(sim.motor_pwm == want) and want != 30000
    assert want == pytest.approx(30000, rel=0.2)
