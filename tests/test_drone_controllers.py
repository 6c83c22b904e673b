"""The controllers ``stabilizer.controller`` selects besides the PID: Mellinger (2), INDI (3),
and all of them together (Brescianini, 4, in test_drone_brescianini.py).

Each kernel is compared with a plain scalar re-derivation written here from the firmware's C
source (controller_mellinger.c, controller_indi.c, position_controller_indi.c at 2a18fc29),
independently of the kernels, on a handful of states; then flown closed loop in the
simulator with the firmware's default gains.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from controller_refs import fly, random_states, rotation_matrix

from petriplan.drone import (
    HAVE_NUMBA,
    PARAMETERS,
    AttitudeSetpoint,
    FullStateSetpoint,
    HoverSetpoint,
    PositionSetpoint,
    Simulator,
    StopSetpoint,
    controllers,
)
from petriplan.drone import control as ctl
from petriplan.drone.params import ControllerGains

BACKENDS = ["numpy"] + (["numba"] if HAVE_NUMBA else [])
MEL = 2


# -- a scalar Mellinger written from controller_mellinger.c --------------------------------
class RefMellinger:
    """One drone's ``controllerMellinger`` with the default gains, state kept here."""

    g = dict(
        kp_xy=0.4, kd_xy=0.2, ki_xy=0.05, i_range_xy=2.0, kp_z=1.25, kd_z=0.4, ki_z=0.05,
        i_range_z=0.4, mass=0.029, massThrust=132000.0, kR_xy=70000.0, kR_z=60000.0,
        kw_xy=20000.0, kw_z=12000.0, ki_m_xy=0.0, ki_m_z=500.0, kd_omega_rp=200.0,
        i_range_m_xy=1.0, i_range_m_z=1500.0,
    )  # fmt: skip

    def __init__(self):
        self.i_pos = np.zeros(3)
        self.i_att = np.zeros(3)
        self.prev_w = np.zeros(2)
        self.prev_sp_w = np.zeros(2)

    def step(self, pos, vel, rpy_deg, gyro_dps, sp):
        """``sp``: dict with modes ('x', 'z', 'roll', 'pitch', 'yaw') and values."""
        g, dt = self.g, 1.0 / 500.0
        roll, pitch_legacy, yaw = rpy_deg
        e_p = np.array(sp.get("pos", (0, 0, 0))) - pos
        e_v = np.array(sp.get("vel", (0, 0, 0))) - vel
        lim = np.array([g["i_range_xy"], g["i_range_xy"], g["i_range_z"]])
        self.i_pos = np.clip(self.i_pos + e_p * dt, -lim, lim)
        mode = sp["mode"]
        rates = np.radians(sp.get("rates", (0.0, 0.0, 0.0)))
        if mode["yaw"] == "velocity":
            yaw_des = yaw + math.degrees(rates[2]) * dt
        elif mode["yaw"] == "abs":
            yaw_des = sp["yaw"]
        else:
            yaw_des = 0.0
        rot = rotation_matrix(math.radians(roll), -math.radians(pitch_legacy), math.radians(yaw))
        z_b = rot[:, 2]
        kp = np.array([g["kp_xy"], g["kp_xy"], g["kp_z"]])
        kd = np.array([g["kd_xy"], g["kd_xy"], g["kd_z"]])
        ki = np.array([g["ki_xy"], g["ki_xy"], g["ki_z"]])
        thrust_n = 0.0
        if mode["x"] == "abs":
            acc = np.array(sp.get("acc", (0, 0, 0))) + np.array([0, 0, 9.81])
            f = g["mass"] * acc + kp * e_p + kd * e_v + ki * self.i_pos
        elif mode["roll"] == mode["pitch"] == "abs" and mode["z"] == "disable":
            f = None
        else:
            f = np.array([0.0, 0.0, g["mass"] * 9.81 + (kp * e_p + kd * e_v + ki * self.i_pos)[2]])
            yaw_des = yaw
        if f is None:
            r_des = rotation_matrix(
                math.radians(sp["roll"]), -math.radians(sp["pitch"]), math.radians(yaw_des)
            )
        else:
            thrust_n = float(f @ z_b)
            z_d = f / np.linalg.norm(f)
            heading = np.array(
                [math.cos(math.radians(yaw_des)), math.sin(math.radians(yaw_des)), 0]
            )
            y_d = np.cross(z_d, heading)
            y_d /= np.linalg.norm(y_d)
            r_des = np.column_stack([np.cross(y_d, z_d), y_d, z_d])
        e_mat = r_des.T @ rot - rot.T @ r_des
        e_r = np.array([e_mat[2, 1], -e_mat[0, 2], e_mat[1, 0]])
        w = np.radians([gyro_dps[0], -gyro_dps[1], gyro_dps[2]])
        w_sp = np.array([rates[0], -rates[1], rates[2]])
        e_w = w_sp - w
        d_rp = ((w_sp[:2] - self.prev_sp_w * [1, -1]) - (w[:2] - self.prev_w)) / dt
        self.prev_w = w[:2].copy()
        self.prev_sp_w = rates[:2].copy()
        lim_m = np.array([g["i_range_m_xy"], g["i_range_m_xy"], g["i_range_m_z"]])
        self.i_att = np.clip(self.i_att - e_r * dt, -lim_m, lim_m)
        k_r = np.array([g["kR_xy"], g["kR_xy"], g["kR_z"]])
        k_w = np.array([g["kw_xy"], g["kw_xy"], g["kw_z"]])
        k_i = np.array([g["ki_m_xy"], g["ki_m_xy"], g["ki_m_z"]])
        moment = -k_r * e_r + k_w * e_w + k_i * self.i_att
        moment[:2] += g["kd_omega_rp"] * d_rp
        thrust = sp["thrust"] if mode["z"] == "disable" else g["massThrust"] * thrust_n
        if thrust <= 0:
            self.i_pos[:] = 0.0
            self.i_att[:] = 0.0
            return thrust, 0, 0, 0
        cmd = np.clip([moment[0], moment[1], -moment[2]], -32000, 32000)
        return (thrust, *(int(c) for c in cmd))  # int16 conversion truncates


def _cases():
    """(setpoint object, the same for the reference) pairs covering the three branches."""
    full = FullStateSetpoint(
        0.3, -0.2, 1.1, 0.4, -0.1, 0.2, 0.5, 0.2, -0.3, yaw_deg=30.0, roll_rate_dps=5.0,
        pitch_rate_dps=-8.0, yaw_rate_dps=12.0,
    )  # fmt: skip
    full_ref = {
        "mode": {"x": "abs", "z": "abs", "roll": "disable", "pitch": "disable", "yaw": "abs"},
        "pos": (0.3, -0.2, 1.1), "vel": (0.4, -0.1, 0.2), "acc": (0.5, 0.2, -0.3),
        "yaw": 30.0, "rates": (5.0, -8.0, 12.0),
    }  # fmt: skip
    hover = HoverSetpoint(0.3, 0.1, 20.0, 0.8)
    hover_ref = {
        "mode": {"x": "velocity", "z": "abs", "roll": "disable", "pitch": "disable",
                 "yaw": "velocity"},
        "pos": (0, 0, 0.8), "vel": (0.3, 0.1, 0.0), "rates": (0, 0, 20.0),
    }  # fmt: skip
    manual = AttitudeSetpoint(4.0, -6.0, -15.0, 41000)
    manual_ref = {
        "mode": {"x": "disable", "z": "disable", "roll": "abs", "pitch": "abs",
                 "yaw": "velocity"},
        "roll": 4.0, "pitch": -6.0, "rates": (0, 0, -15.0), "thrust": 41000.0,
    }  # fmt: skip
    return [(full, full_ref), (hover, hover_ref), (manual, manual_ref)]


def _kernel_run(setpoint, states, ticks):
    """Run ``controller_kernel`` (numpy path) with Mellinger selected on ``states`` (list of
    (pos, vel, rpy_deg, gyro_dps)), one list per tick; returns outputs per tick."""
    n = len(states[0])
    mem = ctl.initial_control_memory(n)
    prm = ctl.param_table(ControllerGains(), n)
    prm[ctl.P_CONTROLLER] = MEL
    sp = np.repeat(setpoint.encode()[:, None], n, axis=1)
    fc = ctl.lowpass_coefficients()
    outs = []
    for tick, rows in zip(ticks, states, strict=True):
        cols = [np.array([r[k][j] for r in rows]) for k in range(4) for j in range(3)]
        ctl.controller_kernel(tick, *cols, mem, prm, sp, fc)
        outs.append(
            np.stack(
                [
                    mem[ctl.C_CTRL_THRUST],
                    mem[ctl.C_OUT_ROLL],
                    mem[ctl.C_OUT_PITCH],
                    mem[ctl.C_OUT_YAW],
                ],
                axis=1,
            )
        )
    return outs


@pytest.mark.parametrize("case", range(3))
def test_mellinger_outputs_match_the_firmware_formulas(case):
    """Thrust and commands of three consecutive 500 Hz executions (integrals, the
    ``prev_omega`` D term) equal the scalar re-derivation within float rounding."""
    setpoint, ref_sp = _cases()[case]
    rng = np.random.default_rng(case)
    states = [random_states(rng, 6) for _ in range(3)]
    outs = _kernel_run(setpoint, states, ticks=[0, 2, 4])
    refs = [RefMellinger() for _ in range(6)]
    for step, rows in enumerate(states):
        want = np.array([ref.step(*row, ref_sp) for ref, row in zip(refs, rows, strict=True)])
        got = outs[step]
        np.testing.assert_allclose(got[:, 0], want[:, 0], rtol=1e-6, atol=0.01)
        assert np.all(np.abs(got[:, 1:] - want[:, 1:]) <= 1.0), (step, got, want)
        assert np.any(got[:, 1:] != 0)


def test_mellinger_holds_its_outputs_between_executions_and_resets_at_zero_thrust():
    setpoint = PositionSetpoint(0.0, 0.0, 1.0)
    rng = np.random.default_rng(5)
    states = [random_states(rng, 2) for _ in range(2)]
    outs = _kernel_run(setpoint, states, ticks=[0, 1])
    np.testing.assert_array_equal(outs[0], outs[1])  # tick 1: not an ATTITUDE_RATE tick
    outs = _kernel_run(AttitudeSetpoint(0, 0, 0, 0), states, ticks=[0, 2])
    np.testing.assert_array_equal(outs[1], np.zeros((2, 4)))


def test_mellinger_parameters_have_the_firmware_defaults():
    sim = Simulator(1)
    names = [s.full_name for s in PARAMETERS if s.group == "ctrlMel"]
    assert len(names) == 19 and names[0] == "ctrlMel.kp_xy" and names[-1] == "ctrlMel.i_range_m_z"
    for name, value in RefMellinger.g.items():
        assert sim.get_param(0, f"ctrlMel.{name}") == pytest.approx(value, rel=1e-7)


# -- closed loop --------------------------------------------------------------------------
def _takeoff_heights(controller: int) -> np.ndarray:
    """``takeoff(1.0 m, 2 s)`` of the high-level commander through the crtp layer's firmware
    objects (the supervisor, the commander's priorities), heights at 100 Hz for 6 s."""
    from petriplan.crtp.firmware.vehicle import VirtualCrazyflie

    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]])
    sim.set_param(0, "stabilizer.controller", controller)
    vehicle = VirtualCrazyflie(sim, 0)
    vehicle.boot()
    heights = []
    for k in range(600):
        if k == 10:
            assert vehicle.high_level.takeoff(0, 1.0, 0.0, False, 2.0, vehicle.now_ms / 1e3) == 0
        vehicle.control_step(sim.state[0], sim.motor_pwm[0])
        sim.advance(10)
        heights.append((sim.time_s, sim.state[0, 2]))
    return np.array(heights)


def test_high_level_takeoff_meets_five_centimetres_under_mellinger():
    """The issue's point: under the PID (default gains) the take-off overshoots to ~1.08 m;
    under Mellinger, with its default gains, it stays within +-5 cm of 1.0 m from the end of
    the 2 s manoeuvre (t = 2.1 s) on."""
    h = _takeoff_heights(MEL)
    assert h[:, 1].max() < 1.05
    late = h[h[:, 0] >= 2.2, 1]
    assert np.all(np.abs(late - 1.0) <= 0.05), late.min()
    pid = _takeoff_heights(1)
    assert pid[:, 1].max() > 1.05  # the PID's overshoot this fixes


@pytest.mark.parametrize(
    "backend", [pytest.param(b, marks=[pytest.mark.slow] if b == "numpy" else []) for b in BACKENDS]
)
def test_mellinger_hovers_and_steps_in_x(backend):
    t, pos, _ = fly(lambda s: PositionSetpoint(0.0, 0.0, 1.0), 3.0, backend)
    assert np.abs(pos[t > 1.0] - [0.0, 0.0, 1.0]).max() < 0.03
    t, pos, _ = fly(lambda s: PositionSetpoint(1.0, 0.0, 1.0), 5.0, backend)
    x = pos[:, 0, 0]
    assert x.max() < 1.15  # a modest overshoot
    assert np.abs(x[t > 4.0] - 1.0).max() < 0.05
    assert np.abs(pos[:, 0, 2] - 1.0).max() < 0.1


def test_mellinger_turns_to_yaw_90():
    t, pos, yaw = fly(lambda s: PositionSetpoint(0.0, 0.0, 1.0, yaw_deg=90.0), 4.0)
    assert np.abs(yaw[t > 2.0, 0] - 90.0).max() < 2.0
    assert yaw[:, 0].max() < 100.0
    assert np.abs(pos[:, 0] - [0.0, 0.0, 1.0]).max() < 0.05


def _figure8(t):
    """A 1.0 x 0.5 m figure-8 of period 8 s at 1 m height, with velocity and acceleration."""
    w = 2 * math.pi / 8.0
    x, vx, ax = 0.5 * math.sin(w * t), 0.5 * w * math.cos(w * t), -0.5 * w * w * math.sin(w * t)
    y = 0.25 * math.sin(2 * w * t)
    vy = 0.5 * w * math.cos(2 * w * t)
    ay = -w * w * math.sin(2 * w * t)
    return FullStateSetpoint(x, y, 1.0, vx, vy, 0.0, ax, ay, 0.0)


def test_mellinger_tracks_a_figure_8_with_its_feed_forward():
    """Two laps of a figure-8 given as full-state setpoints: Mellinger uses the velocity and
    acceleration feed-forward the PID ignores, so it tracks several times closer."""
    errs = {}
    for controller in (MEL, 1):
        t, pos, _ = fly(_figure8, 16.0, controller=controller)
        want = np.array([[_figure8(s).x_m, _figure8(s).y_m, 1.0] for s in t - 0.01])
        errs[controller] = np.sqrt(np.mean(np.sum((pos[t > 2.0, 0] - want[t > 2.0]) ** 2, axis=1)))
    print("figure-8 RMS error [m]", errs)
    assert errs[MEL] < 0.03, errs
    assert errs[MEL] < errs[1] / 5, errs


def test_backends_agree_with_mixed_controllers():
    """Drone 0 flies Mellinger, drone 1 the PID, in one simulator; numba and numpy give the
    same flight, and switching drone 0 back to the PID mid-flight keeps it flying."""
    if not HAVE_NUMBA:
        pytest.skip("numba not installed")
    runs = []
    for backend in ("numpy", "numba"):
        sim = Simulator(2, initial_positions=[[0, 0, 0], [1, 0, 0]], backend=backend)
        sim.set_param(0, "stabilizer.controller", MEL)
        sim.set_setpoint(0, PositionSetpoint(0.2, 0.1, 1.0, yaw_deg=45.0))
        sim.set_setpoint(1, PositionSetpoint(1.2, 0.0, 1.0))
        sim.step(2.5)
        sim.set_param(0, "stabilizer.controller", 1)
        sim.step(1.0)
        runs.append(sim.state)
    np.testing.assert_allclose(runs[0], runs[1], atol=1e-9)
    assert abs(runs[0][0, 2] - 1.0) < 0.1 and abs(runs[0][1, 2] - 1.0) < 0.15


def test_stop_under_mellinger_turns_the_motors_off():
    sim = Simulator(1, initial_positions=[[0, 0, 0]])
    sim.set_param(0, "stabilizer.controller", MEL)
    sim.set_setpoint(0, PositionSetpoint(0, 0, 0.5))
    sim.step(2.0)
    assert sim.state[0, 2] > 0.4
    sim.set_setpoint(0, StopSetpoint())
    sim.step(0.01)
    assert np.all(sim.motor_pwm == 0)


# -- a scalar INDI written from controller_indi.c and position_controller_indi.c ------------
INDI = 3


class _Lpf2:
    """filter.h's second-order low-pass (Q 0.7071), initial value 0."""

    def __init__(self, cutoff_hz, fs=500.0):
        k = math.tan((1.0 / fs) / (2.0 / (2 * math.pi * cutoff_hz)))
        poly = k * k + k / 0.7071 + 1.0
        self.a = (2 * (k * k - 1) / poly, (k * k - k / 0.7071 + 1) / poly)
        self.b = (k * k / poly, 2 * k * k / poly)
        self.i = [0.0, 0.0]
        self.o = [0.0, 0.0]

    def __call__(self, v):
        out = self.b[0] * v + self.b[1] * self.i[0] + self.b[0] * self.i[1]
        out -= self.a[0] * self.o[0] + self.a[1] * self.o[1]
        self.i = [v, self.i[0]]
        self.o = [out, self.o[0]]
        return out


class RefINDI:
    g1 = np.array([0.0066146, 0.0052125, 0.001497])
    g2 = 0.000043475

    def __init__(self):
        self.rate_f = [_Lpf2(8.0) for _ in range(3)]
        self.u_f = [_Lpf2(8.0) for _ in range(3)]
        self.acc_f = [_Lpf2(8.0) for _ in range(3)]
        self.ang_f = [_Lpf2(8.0) for _ in range(3)]
        self.thr_f = _Lpf2(8.0)
        self.u_act = np.zeros(3)
        self.u_in = np.zeros(3)
        self.du_r = 0.0
        self.t_inner = 0.0
        self.t_incr = 0.0

    def outer(self, pos, vel, rpy, acc, sp_pos):
        """Position setpoint (all axes absolute); returns roll, pitch [rad], thrust."""
        p_ned = np.array([pos[0], -pos[1], -pos[2]])
        v_ned = np.array([vel[0], -vel[1], -vel[2]])
        ref_ned = np.array([sp_pos[0], -sp_pos[1], -sp_pos[2]])
        a_ref = 5.0 * (1.0 * (ref_ned - p_ned) - v_ned)
        a_s = np.array([acc[0], -acc[1], -acc[2]]) * 9.81
        a_f = np.array([f(v) for f, v in zip(self.acc_f, a_s, strict=True)])
        att_s = [math.radians(rpy[0]), math.radians(rpy[1]), -math.radians(rpy[2])]
        phi, theta, psi = (f(v) for f, v in zip(self.ang_f, att_s, strict=True))
        a_ft = rotation_matrix(phi, theta, psi) @ a_f + [0, 0, 9.81]
        err = a_ref - a_ft
        cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                                  math.cos(psi), math.sin(psi))  # fmt: skip
        g = np.array([
            [(cf * sp - sf * st * cp) * -9.81, cf * ct * cp * -9.81, sf * sp + cf * st * cp],
            [(-cf * cp - sf * st * sp) * -9.81, cf * ct * sp * -9.81, -sf * cp + cf * st * sp],
            [-sf * ct * -9.81, -cf * st * -9.81, cf * ct],
        ])  # fmt: skip
        inc = np.linalg.pinv(g) @ err
        t_f = self.thr_f(self.t_incr)
        self.t_inner += 0.03149 * (t_f - self.t_inner)
        self.t_incr = min(max(-inc[2] / 0.00024730 + self.t_inner, 0.0), 60000.0)
        lim = math.radians(10.0)
        return (min(max(phi + inc[0], -lim), lim), min(max(theta + inc[1], -lim), lim),
                self.t_incr)  # fmt: skip

    def step(self, pos, vel, rpy, gyro, acc, sp_pos, sp_yaw, pid_ref=None):
        """``pid_ref``: (roll, pitch, thrust) of the PID's position controller, used in place
        of the outer loop (outerLoopActive = 0; its degrees are taken as radians)."""
        if pid_ref is None:
            roll_c, pitch_c, thrust = self.outer(pos, vel, rpy, acc, sp_pos)
        else:
            roll_c, pitch_c, thrust = pid_ref
        yaw_c = -math.radians(sp_yaw)
        att = np.array([roll_c, pitch_c, yaw_c])
        meas = np.array([math.radians(rpy[0]), math.radians(rpy[1]), -math.radians(rpy[2])])
        rate_ref = 5.0 * (att - meas)
        body = np.radians([gyro[0], -gyro[1], -gyro[2]])
        for j in range(3):
            self.rate_f[j](body[j])
        rate_d = np.array([(f.o[0] - f.o[1]) * 500.0 for f in self.rate_f])
        u_f = np.array([f(u) for f, u in zip(self.u_f, self.u_act, strict=True)])
        acc_ref = 24.0 * (rate_ref - body)
        du = (acc_ref - rate_d) / self.g1
        du[2] = (acc_ref[2] - rate_d[2] + self.g2 * self.du_r) / (self.g1[2] + self.g2)
        self.du_r = du[2]
        self.u_in = np.clip(u_f + du, -32000, 32000)
        self.u_act += 0.03149 * (self.u_in - self.u_act)
        if thrust < 300:
            self.u_in[:] = 0.0
            self.u_act[:] = 0.0
        return (thrust, *(int(u) for u in self.u_in))


@pytest.mark.parametrize("outer", [True, False])
def test_indi_outputs_match_the_firmware_formulas(outer):
    """Four executions of INDI with the accelerometer given in the memory rows the tick
    kernel fills: thrust and commands equal the scalar re-derivation (filters, increments,
    actuator model) within float rounding.  Outer INDI position loop on (the default), or
    off with the PID position controller's outputs in their rows."""
    from petriplan.drone import controllers

    n = 5
    rng = np.random.default_rng(11)
    sp_pos, sp_yaw = (0.2, -0.1, 1.0), 25.0
    setpoint = PositionSetpoint(*sp_pos, yaw_deg=sp_yaw)
    mem = ctl.initial_control_memory(n)
    prm = ctl.param_table(ControllerGains(), n)
    prm[ctl.P_CONTROLLER] = INDI
    prm[ctl.PARAM_INDEX["ctrlINDI.outerLoopActive"]] = float(outer)
    sp = np.repeat(setpoint.encode()[:, None], n, axis=1)
    fc = ctl.lowpass_coefficients()
    refs = [RefINDI() for _ in range(n)]
    base = ctl.C_OTHER + controllers.M_ACC
    pid_rows = ctl.C_OTHER + controllers.M_PID_ROWS
    # attitude ticks between the PID's 100 Hz position ticks: the kernel itself copies the
    # PID's position-stage outputs into the rows on position ticks (tested below)
    for tick in (2, 4, 6, 8):
        rows = random_states(rng, n)
        acc = rng.normal([0, 0, 1.0], 0.1, (n, 3))
        mem[base : base + 3] = acc.T
        mem[ctl.C_OTHER + controllers.M_ACC_VALID] = 1.0
        pid = np.column_stack([rng.uniform(-0.2, 0.2, (n, 2)), rng.uniform(30000, 45000, n)])
        if not outer:
            mem[pid_rows : pid_rows + 3] = pid.T
            mem[ctl.C_OTHER + controllers.M_PID_ROWS_VALID] = 1.0
        cols = [np.array([r[k][j] for r in rows]) for k in range(4) for j in range(3)]
        ctl.controller_kernel(tick, *cols, mem, prm, sp, fc)
        got = np.stack(
            [mem[ctl.C_CTRL_THRUST], mem[ctl.C_OUT_ROLL], mem[ctl.C_OUT_PITCH], mem[ctl.C_OUT_YAW]],
            axis=1,
        )
        want = np.array(
            [
                ref.step(*row, a, sp_pos, sp_yaw, None if outer else tuple(r))
                for ref, row, a, r in zip(refs, rows, acc, pid, strict=True)
            ]
        )
        np.testing.assert_allclose(got[:, 0], want[:, 0], rtol=1e-6, atol=0.01)
        assert np.all(np.abs(got[:, 1:] - want[:, 1:]) <= 1.0), (tick, got, want)
        assert np.any(got[:, 1:] != 0)


def test_indi_parameters_have_the_firmware_defaults():
    sim = Simulator(1)
    assert sim.get_param(0, "ctrlINDI.outerLoopActive") == 1  # on in controller_indi.c
    assert sim.get_param(0, "ctrlINDI.g1_p") == pytest.approx(0.0066146, rel=1e-7)
    assert sim.get_param(0, "ctrlINDI.bound_ctrl_input") == 32000.0
    assert sim.get_param(0, "posCtrlIndi.K_dxi_z") == 5.0
    assert sim.get_param(0, "posCtrlIndi.pq_clamping") == 10.0
    assert len([s for s in PARAMETERS if s.group in ("ctrlINDI", "posCtrlIndi")]) == 25


@pytest.mark.parametrize(
    "backend", [pytest.param(b, marks=[pytest.mark.slow] if b == "numpy" else []) for b in BACKENDS]
)
def test_indi_takes_off_hovers_and_steps_in_x(backend):
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], backend=backend, record=True)
    sim.set_param(0, "stabilizer.controller", INDI)
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    sim.step(5.0)
    z = sim.recording().position_m[:, 0, 2]
    assert z.max() < 1.05 and abs(z[-1] - 1.0) < 0.03
    sim.set_setpoint(0, PositionSetpoint(1.0, 0.0, 1.0))
    sim.step(4.0)
    pos = sim.recording().position_m[500:, 0]
    assert pos[:, 0].max() < 1.1 and abs(pos[-1, 0] - 1.0) < 0.03
    assert np.abs(pos[:, 2] - 1.0).max() < 0.05 and np.abs(pos[:, 1]).max() < 0.01


def test_every_controller_flies_in_one_simulator_on_both_backends():
    """INDI, Mellinger, the PID and Brescianini on four drones of one simulator (the numpy
    path masks each controller's state updates to its own drones); numba and numpy agree."""
    if not HAVE_NUMBA:
        pytest.skip("numba not installed")
    runs = []
    for backend in ("numpy", "numba"):
        start = [[float(i), 0.0, 0.0] for i in range(4)]
        sim = Simulator(4, initial_positions=start, backend=backend)
        for i, controller in enumerate((3, 2, 1, 4)):
            sim.set_param(i, "stabilizer.controller", controller)
            sim.set_setpoint(i, PositionSetpoint(float(i), 0.3, 0.8))
        sim.step(3.0)
        runs.append(sim.state)
    np.testing.assert_allclose(runs[0], runs[1], atol=1e-9)
    np.testing.assert_allclose(runs[0][:, 2], 0.8, atol=0.1)


def test_mellinger_manual_mode_follows_roll_and_yaw_rate():
    """Roll/pitch absolute with z disabled is Mellinger's attitude-only mode: the setpoint's
    thrust, the commanded roll, and the yaw rate (integrated one step ahead plus the rate
    error term)."""
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 1.0]])
    sim.set_param(0, "stabilizer.controller", MEL)
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    sim.step(1.0)
    sim.set_setpoint(0, AttitudeSetpoint(5.0, 0.0, 60.0, 38000))
    sim.step(0.5)
    yaw0 = sim.state[0, 8]
    rolls = []
    for _ in range(30):
        sim.step(0.01)
        rolls.append(math.degrees(sim.state[0, 6]))
    assert abs(np.mean(rolls) - 5.0) < 1.0
    rate = math.degrees(sim.state[0, 8] - yaw0) / 0.3
    assert 45.0 < rate < 65.0, rate
    assert np.all(sim.motor_pwm > 30000)


def test_ctrlmel_and_ctrlindi_log_groups():
    """The firmware's ``ctrlMel`` and ``ctrlINDI`` log groups from the controller memory:
    names in TOC order, the values of each controller's last execution."""
    from petriplan.drone import controllers

    names = [n for n, _ in controllers.LOG_VARIABLES]
    assert names[0] == "ctrlMel.cmd_thrust" and names[13] == "ctrlMel.i_err_z"
    assert names[14] == "ctrlINDI.cmd_thrust" and names[-1] == "ctrlINDI.n_r"
    assert len(names) == len(set(names)) == 14 + 28
    setpoint = PositionSetpoint(0.0, 0.0, 1.0)
    rng = np.random.default_rng(2)
    states = [random_states(rng, 1) for _ in range(2)]
    outs = _kernel_run(setpoint, states, ticks=[0, 2])
    # _kernel_run keeps its memory to itself: run the same two executions here
    mem = ctl.initial_control_memory(1)
    prm = ctl.param_table(ControllerGains(), 1)
    prm[ctl.P_CONTROLLER] = MEL
    sp = setpoint.encode()[:, None]
    for tick, rows in zip((0, 2), states, strict=True):
        cols = [np.array([r[k][j] for r in rows]) for k in range(4) for j in range(3)]
        ctl.controller_kernel(tick, *cols, mem, prm, sp, ctl.lowpass_coefficients())
    log = controllers.log_values(mem[:, 0], ctl.C_OTHER)
    assert log["ctrlMel.cmd_thrust"] == pytest.approx(outs[1][0, 0])
    assert log["ctrlMel.cmd_yaw"] == outs[1][0, 3]
    assert log["ctrlMel.r_pitch"] == pytest.approx(-math.radians(states[1][0][3][1]))
    zd = [log[f"ctrlMel.zd{a}"] for a in "xyz"]
    assert math.isclose(math.hypot(*zd), 1.0, rel_tol=1e-9)
    assert log["ctrlINDI.cmd_thrust"] == 0.0  # INDI never ran


def test_indi_yaw_absolute_and_the_firmware_yaw_rate_quirk():
    """INDI turns to an absolute yaw setpoint (ENU, counter-clockwise positive); under a
    yaw-rate setpoint it holds yaw near 0 instead of turning, because controller_indi.c
    converts its stored desired yaw to radians again at every execution (reproduced)."""
    sim = Simulator(2, initial_positions=[[0, 0, 0], [1, 0, 0]], initial_yaw_deg=[0.0, 40.0])
    sim.set_param(None, "stabilizer.controller", INDI)
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 0.5, yaw_deg=40.0))
    sim.set_setpoint(1, HoverSetpoint(0.0, 0.0, 30.0, 0.5))
    sim.step(4.0)
    yaw = np.degrees(sim.state[:, 8])
    assert abs(yaw[0] - 40.0) < 2.0, yaw
    assert abs(yaw[1]) < 2.0, yaw  # the PID would be at 40 + 30 * 4 = 160 deg
    assert np.all(np.abs(sim.state[:, 2] - 0.5) < 0.05)


def test_the_pid_position_outputs_reach_indi_rows_on_position_ticks():
    """With ``ctrlINDI.outerLoopActive`` = 0 INDI reads the PID position controller's roll,
    pitch and thrust: the kernel copies them at every 100 Hz position tick."""
    n = 3
    rng = np.random.default_rng(7)
    mem = ctl.initial_control_memory(n)
    prm = ctl.param_table(ControllerGains(), n)
    sp = np.repeat(PositionSetpoint(0.3, -0.2, 1.0).encode()[:, None], n, axis=1)
    rows = ctl.C_OTHER + controllers.M_PID_ROWS
    fc = ctl.lowpass_coefficients()
    for tick in (10, 20):
        cols = [rng.normal(0.0, 0.3, n) for _ in range(12)]
        ctl.controller_kernel(tick, *cols, mem, prm, sp, fc)
        assert np.all(mem[ctl.C_OTHER + controllers.M_PID_ROWS_VALID] == 1.0)
        np.testing.assert_array_equal(mem[rows], mem[ctl.C_ATT_DES_ROLL])
        np.testing.assert_array_equal(mem[rows + 1], mem[ctl.C_ATT_DES_PITCH])
        np.testing.assert_array_equal(mem[rows + 2], mem[ctl.C_ACT_THRUST])
        assert np.all(mem[rows + 2] > 0.0)
