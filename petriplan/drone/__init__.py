"""Crazyflie 2.0 vehicle: 12-state Newton-Euler model, firmware-like cascaded PID control
and a vectorised multi-drone simulator.

Modules: :mod:`~petriplan.drone.params` (constants with sources), :mod:`~petriplan.drone.model`
(equations of motion), :mod:`~petriplan.drone.setpoints` (commander setpoint modes),
:mod:`~petriplan.drone.registry` (the parameter registry), :mod:`~petriplan.drone.control`
(controller kernels), :mod:`~petriplan.drone.battery` (battery, power management, thrust
compensation), :mod:`~petriplan.drone.estimator` (external positions),
:mod:`~petriplan.drone.kernel` (the per-tick kernel), :mod:`~petriplan.drone.logs` (log
variables), :mod:`~petriplan.drone.sim` (:class:`Simulator`),
:mod:`~petriplan.drone.experiments` (validation runs).  This package knows nothing of planning
or of CRTP; a CRTP layer drives a :class:`Simulator` through setpoints,
:meth:`Simulator.set_param`, :meth:`Simulator.set_external_position`,
:meth:`Simulator.reboot` and :meth:`Simulator.log_variables`.

Minimal use::

    from petriplan.drone import PositionSetpoint, Simulator

    sim = Simulator(3, record=True)
    sim.set_setpoint(None, PositionSetpoint(0.0, 0.0, 1.0))
    sim.step(5.0)
    sim.state[:, 2]          # heights [m]
"""

from petriplan.drone.control import (
    PARAMETERS,
    ParamSpec,
    ReadOnlyParamError,
    UnknownParamError,
    param_spec,
)
from petriplan.drone.model import (
    HAVE_NUMBA,
    STATE_NAMES,
    hover_state,
    linearize_hover,
    motor_inputs,
    pwm_to_rpm,
    rotation_body_to_world,
    rpm_to_pwm,
    state_derivative,
    world_velocity,
)
from petriplan.drone.params import (
    AttitudePidGains,
    ControllerGains,
    CrazyflieParams,
    PositionPidGains,
    RatePidGains,
    VelocityPidGains,
)
from petriplan.drone.setpoints import (
    AttitudeSetpoint,
    FullStateSetpoint,
    HoverSetpoint,
    PositionSetpoint,
    Setpoint,
    StopSetpoint,
    VelocityWorldSetpoint,
    ZDistanceSetpoint,
)
from petriplan.drone.sim import LOG_VARIABLES, TICK_S, Recording, Simulator, rk4_step

__all__ = [
    "CrazyflieParams",
    "ControllerGains",
    "AttitudePidGains",
    "RatePidGains",
    "PositionPidGains",
    "VelocityPidGains",
    "STATE_NAMES",
    "HAVE_NUMBA",
    "state_derivative",
    "motor_inputs",
    "pwm_to_rpm",
    "rpm_to_pwm",
    "rotation_body_to_world",
    "world_velocity",
    "hover_state",
    "linearize_hover",
    "rk4_step",
    "PositionSetpoint",
    "FullStateSetpoint",
    "VelocityWorldSetpoint",
    "HoverSetpoint",
    "ZDistanceSetpoint",
    "AttitudeSetpoint",
    "StopSetpoint",
    "Setpoint",
    "ParamSpec",
    "PARAMETERS",
    "param_spec",
    "UnknownParamError",
    "ReadOnlyParamError",
    "Simulator",
    "Recording",
    "LOG_VARIABLES",
    "TICK_S",
]
