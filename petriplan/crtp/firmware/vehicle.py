"""One simulated Crazyflie's firmware: commander, supervisor, high-level commander, and the
parameter and log tables the CRTP services expose.

:class:`VirtualCrazyflie` drives drone ``index`` of a shared
:class:`~petriplan.drone.Simulator`.  Once per 10 ms control step, before the simulator runs
the next ten 1 ms ticks, :meth:`VirtualCrazyflie.control_step` does what the firmware's
stabilizer loop does around the controller: the high-level commander offers its setpoint,
the commander picks the active one, the supervisor updates its state (watchdog included) and
overrides the setpoint if needed, and the result goes to the simulator.

Parameters: the drone package's registry (:data:`petriplan.drone.PARAMETERS`: writing a gain
changes the simulated controller at the next tick), then a few of the CRTP layer's own
(``hlCommander.vtoff``, ``vland``, ``groupmask``, ``stabilizer.stop``).  Log variables: the
simulator's (:data:`petriplan.drone.LOG_VARIABLES`), then ``supervisor.info`` and
``sys.canfly``, ``sys.isFlying``, ``sys.isTumbled``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from petriplan.crtp.firmware.commander import Commander, Priority
from petriplan.crtp.firmware.high_level import HighLevelCommander
from petriplan.crtp.firmware.supervisor import (
    Condition,
    Supervisor,
    SupervisorState,
    WatchdogTimeouts,
)
from petriplan.drone import (
    LOG_VARIABLES,
    PARAMETERS,
    ParamSpec,
    ReadOnlyParamError,
    Setpoint,
    Simulator,
    StopSetpoint,
)

__all__ = ["VirtualCrazyflie", "LogEntry", "CONTROL_STEP_MS", "DECKS"]

#: Length of one control step (the high-level commander's and logging's 100 Hz) [ms].
CONTROL_STEP_MS = 10

#: The decks a default firmware build has drivers for, as their ``deck.<name>`` parameters
#: name them (read-only, 1 when the deck is attached); ``ServerConfig.decks`` picks some.
DECKS: tuple[str, ...] = (
    "bcAI",
    "bcActiveMarker",
    "bcBuzzer",
    "bcDWM1000",
    "bcFlow",
    "bcFlow2",
    "bcLedRing",
    "bcLighthouse4",
    "bcMultiranger",
    "bcUSD",
    "bcZRanger",
    "bcZRanger2",
)


@dataclass(frozen=True)
class LogEntry:
    """One log variable: firmware group and name, C type (``"float"``, ``"uint16"``...)."""

    group: str
    name: str
    c_type: str

    @property
    def full_name(self) -> str:
        return f"{self.group}.{self.name}"


@dataclass(frozen=True)
class _LocalParam:
    spec: ParamSpec
    get: Callable[[], float]
    set: Callable[[float], None]


def _world_velocity(state_row: np.ndarray) -> np.ndarray:
    roll, pitch, yaw = state_row[6], state_row[7], state_row[8]
    sf, cf = math.sin(roll), math.cos(roll)
    st, ct = math.sin(pitch), math.cos(pitch)
    sp, cp = math.sin(yaw), math.cos(yaw)
    u, v, w = state_row[3], state_row[4], state_row[5]
    return np.array(
        [
            cp * ct * u + (cp * st * sf - sp * cf) * v + (cp * st * cf + sp * sf) * w,
            sp * ct * u + (sp * st * sf + cp * cf) * v + (sp * st * cf - cp * sf) * w,
            -st * u + ct * sf * v + ct * cf * w,
        ]
    )


def _log_entry(full_name: str, c_type: str) -> LogEntry:
    group, _, name = full_name.partition(".")
    return LogEntry(group, name, c_type)


class VirtualCrazyflie:
    """The firmware state of drone ``index`` of ``sim`` (not thread-safe: one owner)."""

    def __init__(
        self,
        sim: Simulator,
        index: int,
        *,
        timeouts: WatchdogTimeouts | None = None,
        decks: tuple[str, ...] = (),
    ) -> None:
        self.sim = sim
        self.index = int(index)
        self._timeouts = timeouts
        #: the decks attached (names of :data:`DECKS`)
        self.decks = tuple(decks)
        #: state that survives :meth:`reset` (a power cycle): EEPROM, persistent parameters;
        #: each user keeps its own key
        self.persistent: dict[str, object] = {}
        self._defaults = {s.full_name: sim.get_param(self.index, s.full_name) for s in PARAMETERS}
        self.log_entries: tuple[LogEntry, ...] = (
            *(_log_entry(name, c_type) for name, c_type in LOG_VARIABLES),
            LogEntry("supervisor", "info", "uint16"),
            LogEntry("sys", "canfly", "uint8"),
            LogEntry("sys", "isFlying", "uint8"),
            LogEntry("sys", "isTumbled", "uint8"),
        )
        self._log_cache: tuple[int, dict[str, float | int]] | None = None
        self.reset()

    # -- life cycle -------------------------------------------------------------------
    def reset(self) -> None:
        """Power-on state of the firmware objects (the simulated body is not touched)."""
        self.high_level = HighLevelCommander()
        self.supervisor = Supervisor(self._timeouts)
        self.commander = Commander(on_preempt=self._stop_high_level, on_relax=self._tell_high_level)
        self._applied: Setpoint | None = None
        self._last = (np.zeros(3), np.zeros(3), 0.0)
        self._log_cache = None
        hl, sup = self.high_level, self.supervisor
        self._local: tuple[_LocalParam, ...] = (
            _LocalParam(
                ParamSpec(
                    "hlCommander", "vtoff", "float", False, "default take-off velocity [m/s]"
                ),
                lambda: hl.default_takeoff_velocity_mps,
                lambda v: setattr(hl, "default_takeoff_velocity_mps", v),
            ),
            _LocalParam(
                ParamSpec("hlCommander", "vland", "float", False, "default landing velocity [m/s]"),
                lambda: hl.default_landing_velocity_mps,
                lambda v: setattr(hl, "default_landing_velocity_mps", v),
            ),
            _LocalParam(
                ParamSpec(
                    "hlCommander",
                    "groupmask",
                    "uint8",
                    False,
                    "groups of this drone for high-level commands (0: none)",
                ),
                lambda: hl.group_mask,
                lambda v: setattr(hl, "group_mask", int(v)),
            ),
            _LocalParam(
                ParamSpec(
                    "stabilizer",
                    "stop",
                    "uint8",
                    False,
                    "nonzero: emergency stop (the supervisor locks)",
                ),
                lambda: sup.emergency_stop_param,
                lambda v: setattr(sup, "emergency_stop_param", int(v)),
            ),
        )
        self._local += tuple(self._deck_param(name) for name in DECKS)
        self._local_defaults = tuple(p.get() for p in self._local)

    def _deck_param(self, name: str) -> _LocalParam:
        attached = int(name in self.decks)
        return _LocalParam(
            ParamSpec("deck", name, "uint8", True, f"1: the {name[2:]} deck is attached"),
            lambda: attached,
            lambda v: None,
        )

    def restore_default_params(self) -> None:
        """Put every writable simulator parameter of this drone back to its boot value."""
        for spec in PARAMETERS:
            if not spec.read_only:
                self.sim.set_param(self.index, spec.full_name, self._defaults[spec.full_name])

    # -- time -------------------------------------------------------------------------
    @property
    def now_ms(self) -> int:
        """Firmware tick count [ms] (the simulator's)."""
        return self.sim.tick

    # -- parameters -------------------------------------------------------------------
    @property
    def param_specs(self) -> tuple[ParamSpec, ...]:
        return PARAMETERS + tuple(p.spec for p in self._local)

    def get_param(self, param_id: int) -> float | int:
        """Value of parameter ``param_id`` (an index into :attr:`param_specs`)."""
        n = len(PARAMETERS)
        if param_id < n:
            return self.sim.get_param(self.index, PARAMETERS[param_id].full_name)
        p = self._local[param_id - n]
        value = p.get()
        return float(value) if p.spec.c_type == "float" else int(value)

    def set_param(self, param_id: int, value: float) -> float | int:
        """Set parameter ``param_id``; raises ``ReadOnlyParamError`` or ``InputError``."""
        n = len(PARAMETERS)
        if param_id < n:
            return self.sim.set_param(self.index, PARAMETERS[param_id].full_name, value)
        p = self._local[param_id - n]
        if p.spec.read_only:  # pragma: no cover - all local parameters are writable
            raise ReadOnlyParamError("parameter is read-only", field=p.spec.full_name)
        stored = p.spec.coerce(value)
        p.set(stored)
        return stored if p.spec.c_type == "float" else int(stored)

    def default_param(self, param_id: int) -> float | int:
        n = len(PARAMETERS)
        if param_id < n:
            return self._defaults[PARAMETERS[param_id].full_name]
        return self._local_defaults[param_id - n]

    # -- logging ----------------------------------------------------------------------
    def log_values(self) -> dict[str, float | int]:
        """Every log variable now (computed once per tick)."""
        now = self.now_ms
        if self._log_cache is not None and self._log_cache[0] == now:
            return self._log_cache[1]
        values: dict[str, float | int] = dict(self.sim.log_variables(self.index))
        values["supervisor.info"] = self.info_bits()
        values["sys.canfly"] = int(self.supervisor.can_fly)
        values["sys.isFlying"] = int(self.supervisor.is_flying)
        values["sys.isTumbled"] = int(bool(self.supervisor.conditions & Condition.IS_TUMBLED))
        self._log_cache = (now, values)
        return values

    def info_bits(self) -> int:
        t = self.now_ms / 1000.0
        hl = self.high_level
        return self.supervisor.info_bits(
            hl_active=hl.active,
            hl_finished=hl.planner.is_finished(t),
            hl_disabled=hl.planner.is_disabled,
        )

    @property
    def supervisor_state(self) -> SupervisorState:
        return self.supervisor.state

    # -- control ----------------------------------------------------------------------
    def _stop_high_level(self) -> None:
        self.high_level.stop(0)

    def _tell_high_level(self) -> None:
        self.high_level.tell_state(*self._last)

    def control_step(self, state_row: np.ndarray, pwm_row: np.ndarray) -> Setpoint:
        """One 100 Hz step before the physics runs; returns the setpoint given to the drone.

        ``state_row`` is the drone's ``(12,)`` state and ``pwm_row`` its ``(4,)`` motor PWM.
        """
        now = self.now_ms
        pos = np.array(state_row[0:3], float)
        vel = _world_velocity(state_row)
        yaw = float(state_row[8])
        self._last = (pos, vel, yaw)
        sup = self.supervisor
        self.high_level.block(not sup.can_fly)
        if sup.can_fly:
            hl_sp = self.high_level.setpoint(now / 1000.0, pos, vel, yaw)
            if hl_sp is not None:
                self.commander.set_setpoint(hl_sp, Priority.HIGHLEVEL, now)
        active = self.commander.active
        sup.update(
            now,
            setpoint_age_ms=now - active.timestamp_ms,
            motor_pwm_max=float(np.max(pwm_row)),
            roll_rad=float(state_row[6]),
            pitch_rad=float(state_row[7]),
        )
        final = sup.override(active.setpoint, float(pos[2]))
        if final != self._applied:
            self.sim.set_setpoint(self.index, final)
            self._applied = final
        return final

    def boot(self, steps: int = 5) -> None:
        """Run the supervisor through its start-up states (no time passes)."""
        state = self.sim.state[self.index]
        for _ in range(steps):
            self.supervisor.update(
                self.now_ms,
                setpoint_age_ms=0,
                motor_pwm_max=0.0,
                roll_rad=float(state[6]),
                pitch_rad=float(state[7]),
            )
        self.sim.set_setpoint(self.index, StopSetpoint())
        self._applied = StopSetpoint()
