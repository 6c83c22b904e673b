"""The issue's report: a world-velocity setpoint with vz = 0 after a position hold sagged 18 cm
over 8 s.  The firmware does the same thing for the same plant (position_controller_pid.c:
the mode change resets the PIDs, so the vz integrator must rebuild the difference between the
hover thrust and thrustBase, and its integral of the vz error is the height lost); the
difference was the plant: without the battery compensation the simulated drone needed 2750
more than thrustBase to hover, with it (the firmware's default) about 170."""

from __future__ import annotations

import numpy as np
import pytest

from petriplan.drone import PositionSetpoint, Simulator, VelocityWorldSetpoint


def _sag(**kw) -> tuple[float, float]:
    """Height lost in 8 s of vz = 0 after a 10 s position hold at 1 m, and the sag the
    firmware's velocity PID predicts: (hover thrust - thrustBase) / (1000 vzKi)."""
    sim = Simulator(1, initial_positions=[[0.0, 0.0, 0.0]], **kw)
    sim.set_setpoint(0, PositionSetpoint(0.0, 0.0, 1.0))
    sim.step(10.0)
    hover_thrust = sim.log_variables(0)["stabilizer.thrust"]
    z0 = sim.positions_m[0, 2]
    sim.set_setpoint(0, VelocityWorldSetpoint(0.0, 0.0, 0.0, 0.0))
    zs = []
    for _ in range(80):
        sim.step(0.1)
        zs.append(sim.positions_m[0, 2])
    base = sim.get_param(0, "posCtlPid.thrustBase")
    predicted = (hover_thrust - base) / (1000.0 * sim.get_param(0, "velCtlPid.vzKi"))
    return z0 - float(np.min(zs)), predicted


def test_velocity_hold_after_a_position_hold_keeps_the_height():
    sag, predicted = _sag()
    assert sag < 0.02  # was 0.18 m
    assert sag == pytest.approx(predicted, abs=0.005)


def test_the_sag_is_the_firmware_velocity_pid_rebuilding_its_integral():
    sag, predicted = _sag(thrust_compensation=False)  # the old plant: the 18 cm
    assert 0.15 < sag < 0.26
    assert sag == pytest.approx(predicted, rel=0.15)  # the battery still falls meanwhile
