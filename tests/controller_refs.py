"""Helpers shared by the controller tests: a rotation matrix, random estimator states and a
100 Hz closed-loop flight (written independently of the kernels under test)."""

from __future__ import annotations

import math

import numpy as np

from petriplan.drone import Simulator

__all__ = ["rotation_matrix", "random_states", "fly"]


def rotation_matrix(roll, pitch, yaw):
    """ZYX body-to-world matrix; angles [rad], pitch positive nose down (ENU)."""
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (math.cos, math.sin))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def random_states(rng, n):
    return [
        (
            rng.uniform(-0.5, 0.5, 3) + [0, 0, 1.0],
            rng.uniform(-0.5, 0.5, 3),
            rng.uniform(-20, 20, 3) + [0, 0, rng.uniform(-170, 170)],
            rng.uniform(-60, 60, 3),
        )
        for _ in range(n)
    ]


def fly(setpoint_at, seconds, backend="auto", n=1, controller=2, start=(0.0, 0.0, 1.0)):
    """Fly ``n`` drones from a hover at ``start`` with setpoints ``setpoint_at(t)`` at
    100 Hz; returns times and (T, n, 3) positions and yaws (T, n) [deg]."""
    sim = Simulator(n, initial_positions=[start] * n, backend=backend)
    sim.set_param(None, "stabilizer.controller", controller)
    t, pos, yaw = [], [], []
    for k in range(round(seconds * 100)):
        sim.set_setpoint(None, setpoint_at(k / 100.0))
        sim.advance(10)
        t.append(sim.time_s)
        pos.append(sim.positions_m)
        yaw.append(np.degrees(sim.state[:, 8]))
    return np.array(t), np.array(pos), np.array(yaw)
