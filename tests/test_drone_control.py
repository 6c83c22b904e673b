"""The firmware-like cascaded PID controller, its setpoint modes and its parameter registry."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from petriplan.drone import (
    PARAMETERS,
    AttitudeSetpoint,
    ControllerGains,
    HoverSetpoint,
    PositionSetpoint,
    ReadOnlyParamError,
    Simulator,
    StopSetpoint,
    UnknownParamError,
    VelocityWorldSetpoint,
    ZDistanceSetpoint,
    motor_inputs,
    pwm_to_rpm,
)
from petriplan.drone import control as ctl
from petriplan.errors import InputError

#: no IMU noise: for the checks of exact, noise-free properties
QUIET: dict[str, Any] = {"gyro_noise_std_dps": 0.0, "accel_noise_std_g": 0.0}


def _hovering(n=1, height=1.0, settle_s=12.0, **kw) -> Simulator:
    sim = Simulator(n, initial_positions=np.zeros((n, 3)), record=True, **kw)
    sim.set_setpoint(None, PositionSetpoint(0.0, 0.0, height))
    sim.step(settle_s)
    return sim


def test_one_metre_step_settles_within_5_cm_and_stays():
    sim = _hovering()
    t_step = sim.time_s
    sim.set_setpoint(0, PositionSetpoint(1.0, 0.0, 1.0))
    sim.step(8.0)
    rec = sim.recording()
    after = rec.t_s >= t_step
    err = np.linalg.norm(rec.position_m[after, 0] - [1.0, 0.0, 1.0], axis=1)
    t = rec.t_s[after] - t_step
    assert err[0] > 0.9
    outside = np.nonzero(err > 0.05)[0]
    settle = t[outside[-1] + 1]
    assert settle < 4.0  # then stays inside for the rest of the window
    assert err[t > 4.0].max() < 0.05


def test_changing_a_gain_through_set_param_changes_the_response():
    sim = _hovering(2)
    assert sim.set_param(1, "posCtlPid.xKp", 0.5) == 0.5
    assert sim.get_param(1, "posCtlPid.xKp") == 0.5
    assert sim.get_param(0, "posCtlPid.xKp") == 2.0
    sim.set_setpoint(None, PositionSetpoint(1.0, 0.0, 1.0))
    sim.step(1.5)
    x = sim.state[:, 0]
    assert x[0] - x[1] > 0.1  # the softer position loop is measurably slower


def test_a_rate_gain_change_acts_on_the_live_controller():
    sim = _hovering(2, settle_s=3.0)
    sim.set_param(1, "pid_rate.roll_kp", 0.0)
    sim.set_param(1, "pid_rate.roll_ki", 0.0)
    sim.set_param(1, "pid_rate.roll_kd", 0.0)
    sim.set_setpoint(None, ZDistanceSetpoint(10.0, 0.0, 0.0, 1.0))
    sim.step(0.3)
    roll = np.degrees(sim.state[:, 6])
    assert roll[0] == pytest.approx(10.0, abs=2.0)
    assert abs(roll[1]) < 1.0  # no roll authority left


def test_registry_names_types_and_defaults():
    names = [s.full_name for s in PARAMETERS]
    assert len(names) == len(set(names))
    axes, terms = ("roll", "pitch", "yaw"), ("kp", "ki", "kd")
    required = [f"pid_attitude.{a}_{t}" for a in axes for t in terms]
    required += [f"pid_rate.{a}_{t}" for a in axes for t in terms]
    required += [f"posCtlPid.{a}{t}" for a in "xyz" for t in ("Kp", "Ki", "Kd")]
    required += [
        f"posCtlPid.{n}"
        for n in ("thrustBase", "thrustMin", "rLimit", "pLimit", "xVelMax", "yVelMax", "zVelMax")
    ]
    required += [f"velCtlPid.v{a}{t}" for a in "xyz" for t in ("Kp", "Ki", "Kd")]
    required += [
        "stabilizer.estimator",
        "stabilizer.controller",
        "kalman.resetEstimation",
        "commander.enHighLevel",
    ]
    assert set(required) <= set(names)
    for s in PARAMETERS:
        assert s.c_type in {"uint8", "uint16", "uint32", "int8", "int16", "int32", "float"}
        assert s.doc
    for n in (
        "stabilizer.estimator",
        "stabilizer.controller",
        "kalman.resetEstimation",
        "commander.enHighLevel",
    ):
        assert ctl.param_spec(n).c_type == "uint8"
    sim = Simulator(1)
    gains = ControllerGains()
    for n in required[:-4]:
        assert sim.get_param(0, n) == pytest.approx(gains.value(n), rel=1e-6)
    assert sim.get_param(0, "pid_rate.roll_kp") == 250.0
    assert sim.get_param(0, "velCtlPid.vzKi") == 15.0
    assert sim.get_param(0, "posCtlPid.thrustBase") == 36000
    assert isinstance(sim.get_param(0, "posCtlPid.thrustBase"), int)


def test_read_only_params_refuse_writes():
    sim = Simulator(1)
    ro = [s for s in PARAMETERS if s.read_only]
    assert len(ro) >= 2
    for s in ro:
        before = sim.get_param(0, s.full_name)
        with pytest.raises(ReadOnlyParamError):
            sim.set_param(0, s.full_name, 1)
        assert sim.get_param(0, s.full_name) == before


def test_unknown_names_raise_a_key_error_that_is_an_input_error():
    sim = Simulator(1)
    for name in ("pid_rate.nope", "nogroup.roll_kp", "pid_rate", ""):
        with pytest.raises(UnknownParamError) as info:
            sim.get_param(0, name)
        assert isinstance(info.value, KeyError) and isinstance(info.value, InputError)
        with pytest.raises(KeyError):
            sim.set_param(0, name, 1.0)


def test_values_are_coerced_to_the_c_type():
    sim = Simulator(1)
    assert sim.set_param(0, "pid_attitude.roll_kp", 0.1) == float(np.float32(0.1))
    with pytest.raises(InputError):
        sim.set_param(0, "posCtlPid.thrustBase", 36000.5)
    with pytest.raises(InputError):
        sim.set_param(0, "posCtlPid.thrustBase", 70000)
    with pytest.raises(InputError):
        sim.set_param(0, "stabilizer.controller", -1)
    with pytest.raises(InputError):
        sim.set_param(0, "pid_rate.yaw_kp", float("nan"))
    assert sim.set_param(0, "stabilizer.controller", 1) == 1


def test_reset_estimation_self_clears():
    sim = Simulator(1)
    sim.set_param(0, "kalman.resetEstimation", 1)
    assert sim.get_param(0, "kalman.resetEstimation") == 1
    sim.step(0.01)
    assert sim.get_param(0, "kalman.resetEstimation") == 0


def test_steady_hover_pwm_matches_the_analytic_hover_point():
    sim = _hovering(settle_s=25.0, **QUIET)
    pwm = sim.motor_pwm[0]
    assert np.ptp(pwm) <= 2  # level hover: equal motors up to the int16 rounding
    # the motors see the PWM at the battery's voltage (the fit holds at pwm_law_voltage_v)
    vbat = sim.log_variables(0)["pm.vbat"]
    effective = pwm.mean() * vbat / sim.params.pwm_law_voltage_v
    assert effective == pytest.approx(sim.params.hover_pwm(), abs=2.0)
    assert sim.log_variables(0)["stabilizer.thrust"] > sim.get_param(0, "posCtlPid.thrustBase")


@pytest.mark.parametrize(
    ("setpoint", "axis", "sign"),
    [
        (ZDistanceSetpoint(0.0, -5.0, 0.0, 1.0), 0, +1),  # legacy pitch < 0: nose down, +x
        (ZDistanceSetpoint(0.0, 5.0, 0.0, 1.0), 0, -1),
        (ZDistanceSetpoint(5.0, 0.0, 0.0, 1.0), 1, -1),  # right side down: towards -y
        (VelocityWorldSetpoint(0.0, 0.5, 0.0), 1, +1),
        (HoverSetpoint(0.4, 0.0, 0.0, 1.0), 0, +1),
    ],
)
def test_setpoint_modes_move_the_drone_the_documented_way(setpoint, axis, sign):
    sim = _hovering(settle_s=6.0)
    start = sim.state[0, axis]
    sim.set_setpoint(0, setpoint)
    sim.step(1.5)
    assert sign * (sim.state[0, axis] - start) > 0.1
    assert 0.7 < sim.state[0, 2] < 1.3


def test_velocity_world_and_yaw_rate_are_tracked():
    sim = _hovering(settle_s=6.0)
    sim.set_setpoint(0, VelocityWorldSetpoint(0.5, 0.0, 0.0, 30.0))
    sim.step(4.0)
    vel = sim.recording().velocity_mps[-1, 0]
    assert vel[0] == pytest.approx(0.5, abs=0.05)
    yaw0 = math.degrees(sim.state[0, 8])
    sim.step(1.0)
    assert math.degrees(sim.state[0, 8]) - yaw0 == pytest.approx(30.0, abs=3.0)  # CCW


def test_attitude_setpoint_thrust_limits_and_stop():
    assert AttitudeSetpoint(0, 0, 0, 999).commanded_thrust == 0.0
    assert AttitudeSetpoint(0, 0, 0, 65535).commanded_thrust == 60000.0
    with pytest.raises(InputError):
        AttitudeSetpoint(0, 0, 0, 70000)
    # without the battery compensation the PWM is the commanded thrust
    sim = Simulator(3, initial_positions=np.zeros((3, 3)), thrust_compensation=False, **QUIET)
    sim.set_setpoint(0, AttitudeSetpoint(0, 0, 0, 500))
    sim.set_setpoint(1, AttitudeSetpoint(0, 0, 0, 50000))
    sim.set_setpoint(2, StopSetpoint())
    sim.step(0.5)
    pwm = sim.motor_pwm
    assert np.all(pwm[0] == 0) and np.all(pwm[2] == 0)
    assert np.all(np.abs(pwm[1] - 50000) <= 400)
    assert sim.state[1, 2] > 0.2 and sim.state[0, 2] == 0.0


def _mem_with(thrust=0.0, roll=0.0, pitch=0.0, yaw=0.0):
    mem = ctl.initial_control_memory(1)
    mem[ctl.C_CTRL_THRUST] = thrust
    mem[ctl.C_OUT_ROLL] = roll
    mem[ctl.C_OUT_PITCH] = pitch
    mem[ctl.C_OUT_YAW] = yaw
    return mem


def test_mixer_signs_produce_the_commanded_torques():
    base = 40000.0
    for cmd, u_index, sign in (("roll", 1, +1), ("pitch", 2, -1), ("yaw", 3, -1)):
        pwm = np.array(ctl.mixer_kernel(_mem_with(base, **{cmd: 2000.0})))[:, 0]
        u = motor_inputs(pwm_to_rpm(pwm)[None, :])[0]
        # +roll command -> +roll torque; +pitch command (legacy) -> nose up = -pitch torque;
        # the mixer's yaw input is the negated rate-PID output, so +yaw input -> -yaw torque
        assert sign * u[u_index] > 0
        others = [i for i in (1, 2, 3) if i != u_index]
        assert np.allclose(u[others], 0.0, atol=1e-12)


def test_mixer_caps_by_lowering_all_motors_and_never_goes_negative():
    pwm = np.array(ctl.mixer_kernel(_mem_with(64000.0, roll=6000.0)))[:, 0]
    assert pwm.max() == 65535
    assert pwm[2] - pwm[0] == 6000  # the roll difference survives the cap
    low = np.array(ctl.mixer_kernel(_mem_with(1000.0, roll=-6000.0)))[:, 0]
    assert low.min() == 0.0


def test_rate_outputs_are_saturated_to_int16():
    sim = _hovering(settle_s=2.0)
    sim.set_param(0, "pid_rate.roll_kp", 1e6)
    sim.set_setpoint(0, ZDistanceSetpoint(20.0, 0.0, 0.0, 1.0))
    sim.step(0.004)
    cmd = sim.log_variables(0)["controller.cmd_roll"]
    assert abs(cmd) == 32767


def test_logged_pitch_uses_the_legacy_sign():
    sim = _hovering(settle_s=3.0)
    sim.set_setpoint(0, ZDistanceSetpoint(0.0, -8.0, 0.0, 1.0))
    sim.step(0.5)
    logs = sim.log_variables(0)
    # the logged attitude is the estimate: the truth plus the IMU noise's small error
    assert logs["stabilizer.pitch"] == pytest.approx(-math.degrees(sim.state[0, 7]), abs=0.05)
    assert logs["stabilizer.pitch"] == pytest.approx(-8.0, abs=1.0)
    assert math.degrees(sim.state[0, 7]) > 5.0  # ENU pitch positive: nose down


def test_setpoints_reject_non_finite_values():
    with pytest.raises(InputError):
        PositionSetpoint(0.0, float("nan"), 1.0)
    with pytest.raises(InputError):
        HoverSetpoint(0.0, 0.0, float("inf"), 1.0)


def test_full_state_feed_forward_is_ignored_like_the_firmware_pid():
    from petriplan.drone import FullStateSetpoint

    sim = _hovering(2, settle_s=4.0, **QUIET)
    sim.set_setpoint(0, FullStateSetpoint(1.0, 0.0, 1.0))
    sim.set_setpoint(1, FullStateSetpoint(1.0, 0.0, 1.0, vx_mps=1.0, ax_mps2=2.0))
    sim.step(2.0)
    np.testing.assert_array_equal(sim.state[0], sim.state[1])
    assert sim.state[0, 0] > 0.5


def _firmware_cap_angle(angle: float) -> float:
    """controller_pid.c's capAngle, loop for loop."""
    while angle > 180.0:
        angle -= 360.0
    while angle < -180.0:
        angle += 360.0
    return angle


@pytest.mark.parametrize(
    "angle", [0.0, 179.9, 180.0, -180.0, 180.5, -180.5, 360.0, 540.0, 541.0, -541.0, 1e4, -725.0]
)
def test_cap_angle_is_the_firmwares(angle):
    assert ctl.cap_angle(angle) == pytest.approx(_firmware_cap_angle(angle), abs=1e-9)
    many = np.array([angle, -angle])
    assert ctl.cap_angle(many) == pytest.approx([_firmware_cap_angle(a) for a in many], abs=1e-9)


def test_a_yaw_setpoint_of_180_turns_the_positive_way():
    """capAngle leaves +180 as it is: from yaw 0 the attitude error is +180 and the drone turns
    counter-clockwise (positive yaw), as the firmware does; a wrap to -180 would turn it the
    other way."""
    sim = _hovering(settle_s=6.0, **QUIET)  # an exact 180 deg error: no noise to tip it
    assert abs(math.degrees(sim.state[0, 8])) < 0.5
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0, 180.0))
    sim.step(0.4)
    assert math.degrees(sim.state[0, 8]) > 5.0


def test_only_a_change_of_the_axis_modes_resets_the_pids():
    """setpointModeChanged compares setpoint_t.mode: velocity_body is not part of it."""
    from petriplan.drone import setpoints as sps

    modes = {sps.S_MODE_X: 2, sps.S_MODE_Y: 2, sps.S_MODE_Z: 1, sps.S_MODE_YAW: 2}
    body = sps._encode(modes, {sps.S_VEL_BODY: 1.0, sps.S_VEL_X: 0.2})
    world = sps._encode(modes, {sps.S_VEL_BODY: 0.0, sps.S_VEL_X: 0.2})
    assert body[sps.S_VEL_BODY] != world[sps.S_VEL_BODY]
    assert body[sps.S_SIGNATURE] == world[sps.S_SIGNATURE]
    assert HoverSetpoint(0.2, 0.0, 0.0, 1.0).encode()[sps.S_SIGNATURE] == body[sps.S_SIGNATURE]
    position = PositionSetpoint(0.0, 0.0, 1.0).encode()
    assert position[sps.S_SIGNATURE] != body[sps.S_SIGNATURE]


def test_sensor_and_target_log_variables():
    """acc, gyro, baro, kalman.state*, ctrltarget.* (names and meaning of the firmware's log
    groups) from the simulated drone: 1 g at rest and in a level hover, rates when it turns."""
    from petriplan.drone import LOG_VARIABLES

    names = {n for n, _ in LOG_VARIABLES}
    wanted = {f"acc.{a}" for a in "xyz"} | {f"gyro.{a}" for a in "xyz"}
    wanted |= {f"kalman.state{a}" for a in "XYZ"} | {"baro.asl", "baro.pressure", "baro.temp"}
    wanted |= {f"ctrltarget.{n}" for n in ("x", "y", "z", "vx", "vy", "vz", "roll", "yaw")}
    assert wanted <= names
    rest = Simulator(1, initial_positions=np.zeros((1, 3)))
    rest.step(0.1)
    on_floor = rest.log_variables(0)
    assert on_floor["acc.z"] == pytest.approx(1.0, abs=0.01) and on_floor["baro.asl"] == 0.0
    assert on_floor["baro.pressure"] == pytest.approx(1013.25)
    sim = _hovering(settle_s=6.0)
    hover = sim.log_variables(0)
    assert set(hover) == names
    assert hover["acc.z"] == pytest.approx(1.0, abs=0.03)
    assert abs(hover["gyro.z"]) < 1.0
    assert hover["baro.asl"] == pytest.approx(sim.state[0, 2]) and hover["baro.asl"] > 0.8
    assert hover["baro.pressure"] < on_floor["baro.pressure"]  # higher up, lower pressure
    assert hover["ctrltarget.z"] == 1.0 and hover["ctrltarget.yaw"] == 0.0
    assert hover["kalman.stateZ"] == pytest.approx(hover["stateEstimate.z"])
    sim.set_setpoint(0, VelocityWorldSetpoint(0.0, 0.0, 0.0, 45.0))
    sim.step(1.0)
    turning = sim.log_variables(0)
    assert turning["ctrltarget.yaw"] == 45.0  # the firmware logs the yaw rate as ctrltarget.yaw
    assert turning["gyro.z"] == pytest.approx(45.0, abs=8.0)
