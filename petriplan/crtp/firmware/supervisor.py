"""The supervisor: the flight state machine, the setpoint watchdog and the info bitfield.

Behaviour follows the firmware's ``supervisor.c`` and ``supervisor_state_machine.c`` (read,
not copied).  Each update computes a set of :class:`Condition` flags, then takes the first
transition of the current state whose triggers hold and whose blockers do not:

================  ==========================================================================
state             leaves for (first match wins)
================  ==========================================================================
NOT_INITIALIZED   PRE_FLIGHT_CHECKS_NOT_PASSED always
PF_NOT_PASSED     EXCEPT_FREE_FALL on e-stop; PF_PASSED unless tumbled
PF_PASSED         EXCEPT_FREE_FALL on e-stop; PF_NOT_PASSED if tumbled; ARMING when armed
ARMING            EXCEPT_FREE_FALL on e-stop; PF_NOT_PASSED if tumbled, spin-up timeout or
                  disarmed; READY_TO_FLY (motor RPM check always passes here)
READY_TO_FLY      EXCEPT_FREE_FALL on e-stop; PF_NOT_PASSED if tumbled, pre-flight timeout
                  (30 s) or disarmed; FLYING when flying
FLYING            EXCEPT_FREE_FALL on watchdog timeout (2 s) or e-stop; CRASHED if tumbled;
                  RESET if disarmed; WARNING_LEVEL_OUT on watchdog warning (0.5 s); LANDED
                  when not flying
LANDED            RESET on landing timeout (3 s) or disarmed; FLYING when flying
RESET             PF_NOT_PASSED always
WARNING_LEVEL_OUT EXCEPT_FREE_FALL on watchdog timeout, tumble or e-stop; FLYING once the
                  setpoints are fresh again
EXCEPT_FREE_FALL  LOCKED always
LOCKED            never (a reboot is needed)
CRASHED           PF_NOT_PASSED when recovered and not tumbled; LOCKED on e-stop
================  ==========================================================================

Auto-arming is on (the firmware default without ``CONFIG_MOTORS_REQUIRE_ARMING``); leaving the
armed states disarms.  "Flying" means a motor above idle within the last 2 s.  "Tumbled"
means the static accelerometer z reading, estimated here as ``cos(roll) cos(pitch)`` (the
simulator has no accelerometer), below 0.5 for 1 s or below -0.2 for 0.1 s.

Deviations: the update runs at 100 Hz (firmware: 25 Hz); there is no crash detection by
acceleration (off by default in the firmware), no deck faults and no free-fall reset of the
tumble timer.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from enum import IntEnum, IntFlag

from petriplan.crtp.firmware.commander import level_out_setpoint
from petriplan.drone import Setpoint, StopSetpoint

__all__ = ["SupervisorState", "Condition", "Supervisor", "InfoBit", "WatchdogTimeouts"]


class SupervisorState(IntEnum):
    NOT_INITIALIZED = 0
    PRE_FLIGHT_CHECKS_NOT_PASSED = 1
    PRE_FLIGHT_CHECKS_PASSED = 2
    ARMING = 3
    READY_TO_FLY = 4
    FLYING = 5
    LANDED = 6
    RESET = 7
    WARNING_LEVEL_OUT = 8
    EXCEPT_FREE_FALL = 9
    LOCKED = 10
    CRASHED = 11


class Condition(IntFlag):
    NONE = 0
    ARMED = 1 << 0
    IS_FLYING = 1 << 1
    IS_TUMBLED = 1 << 2
    WATCHDOG_WARNING = 1 << 3
    WATCHDOG_TIMEOUT = 1 << 4
    EMERGENCY_STOP = 1 << 5
    CRASHED = 1 << 6
    PREFLIGHT_TIMEOUT = 1 << 7
    LANDING_TIMEOUT = 1 << 8
    RPM_AT_ARMING_VALID = 1 << 10
    SPINUP_TIMEOUT = 1 << 11


class InfoBit(IntFlag):
    """Bits of ``supervisor.info`` and of the supervisor port's state bitfield."""

    CAN_BE_ARMED = 1 << 0
    IS_ARMED = 1 << 1
    AUTO_ARMED = 1 << 2
    CAN_FLY = 1 << 3
    IS_FLYING = 1 << 4
    IS_TUMBLED = 1 << 5
    IS_LOCKED = 1 << 6
    IS_CRASHED = 1 << 7
    HL_ACTIVE = 1 << 8
    HL_TRAJECTORY_FINISHED = 1 << 9
    HL_DISABLED = 1 << 10


@dataclass(frozen=True)
class WatchdogTimeouts:
    """Supervisor time limits [ms] (firmware defaults)."""

    level_out_ms: int = 500
    shutdown_ms: int = 2000
    flying_hysteresis_ms: int = 2000
    preflight_ms: int = 30000
    landing_ms: int = 3000
    spinup_ms: int = 2000
    emergency_stop_watchdog_ms: int = 1000
    tilt_ms: int = 1000
    upside_down_ms: int = 100


_ANY, _ALL, _ALWAYS, _NEVER = "any", "all", "always", "never"
S, C = SupervisorState, Condition


@dataclass(frozen=True)
class _Rule:
    target: SupervisorState
    triggers: Condition = C.NONE
    negated: Condition = C.NONE  # conditions that must be *absent* (all) / any absent (any)
    combine: str = _ALL
    blockers: Condition = C.NONE
    block_combine: str = _NEVER

    @staticmethod
    def _met(conds: Condition, req: Condition, neg: Condition, how: str) -> bool:
        if how == _ALWAYS:
            return True
        if how == _NEVER:
            return False
        if how == _ALL:
            return (conds & req) == req and not (conds & neg)
        return bool(conds & req) or (conds & neg) != neg

    def fires(self, conds: Condition) -> bool:
        return self._met(conds, self.triggers, self.negated, self.combine) and not self._met(
            conds, self.blockers, C.NONE, self.block_combine
        )


_ESTOP = _Rule(S.EXCEPT_FREE_FALL, C.EMERGENCY_STOP, combine=_ANY)
_RULES: dict[SupervisorState, tuple[_Rule, ...]] = {
    S.NOT_INITIALIZED: (_Rule(S.PRE_FLIGHT_CHECKS_NOT_PASSED, combine=_ALWAYS),),
    S.PRE_FLIGHT_CHECKS_NOT_PASSED: (
        _ESTOP,
        _Rule(
            S.PRE_FLIGHT_CHECKS_PASSED, combine=_ALWAYS, blockers=C.IS_TUMBLED, block_combine=_ANY
        ),
    ),
    S.PRE_FLIGHT_CHECKS_PASSED: (
        _ESTOP,
        _Rule(S.PRE_FLIGHT_CHECKS_NOT_PASSED, C.IS_TUMBLED, combine=_ANY),
        _Rule(S.ARMING, C.ARMED, blockers=C.IS_TUMBLED, block_combine=_ANY),
    ),
    S.ARMING: (
        _ESTOP,
        _Rule(
            S.PRE_FLIGHT_CHECKS_NOT_PASSED, C.IS_TUMBLED | C.SPINUP_TIMEOUT, C.ARMED, combine=_ANY
        ),
        _Rule(S.READY_TO_FLY, C.RPM_AT_ARMING_VALID),
    ),
    S.READY_TO_FLY: (
        _ESTOP,
        _Rule(
            S.PRE_FLIGHT_CHECKS_NOT_PASSED,
            C.IS_TUMBLED | C.PREFLIGHT_TIMEOUT,
            C.ARMED,
            combine=_ANY,
        ),
        _Rule(S.FLYING, C.IS_FLYING),
    ),
    S.FLYING: (
        _Rule(S.EXCEPT_FREE_FALL, C.WATCHDOG_TIMEOUT | C.EMERGENCY_STOP, combine=_ANY),
        _Rule(S.CRASHED, C.IS_TUMBLED, combine=_ANY),
        _Rule(S.RESET, C.NONE, C.ARMED),
        _Rule(S.WARNING_LEVEL_OUT, C.WATCHDOG_WARNING),
        _Rule(S.LANDED, C.NONE, C.IS_FLYING),
    ),
    S.LANDED: (
        _Rule(S.RESET, C.LANDING_TIMEOUT, C.ARMED, combine=_ANY),
        _Rule(S.FLYING, C.IS_FLYING),
    ),
    S.RESET: (_Rule(S.PRE_FLIGHT_CHECKS_NOT_PASSED, combine=_ALWAYS),),
    S.WARNING_LEVEL_OUT: (
        _Rule(
            S.EXCEPT_FREE_FALL, C.WATCHDOG_TIMEOUT | C.IS_TUMBLED | C.EMERGENCY_STOP, combine=_ANY
        ),
        _Rule(S.FLYING, C.NONE, C.WATCHDOG_WARNING | C.WATCHDOG_TIMEOUT),
    ),
    S.EXCEPT_FREE_FALL: (_Rule(S.LOCKED, combine=_ALWAYS),),
    S.LOCKED: (),
    S.CRASHED: (
        _Rule(S.PRE_FLIGHT_CHECKS_NOT_PASSED, C.NONE, C.CRASHED | C.IS_TUMBLED),
        _Rule(S.LOCKED, C.EMERGENCY_STOP),
    ),
}

#: supervisor.c ``postTransitionActions`` prints these on entering the state
_MESSAGES = {
    S.EXCEPT_FREE_FALL: "free falling!\n",
    S.LOCKED: "Locked, reboot required\n",
    S.CRASHED: "Crashed, recovery required\n",
}

_ARMED_STATES = frozenset((S.ARMING, S.READY_TO_FLY, S.FLYING, S.WARNING_LEVEL_OUT, S.LANDED))
_CAN_FLY_STATES = frozenset((S.READY_TO_FLY, S.FLYING, S.WARNING_LEVEL_OUT, S.LANDED))


_RPM_VALID, _ARMED, _FLYING = int(C.RPM_AT_ARMING_VALID), int(C.ARMED), int(C.IS_FLYING)
_TUMBLED, _WD_WARNING, _WD_TIMEOUT = (
    int(C.IS_TUMBLED),
    int(C.WATCHDOG_WARNING),
    int(C.WATCHDOG_TIMEOUT),
)
_ESTOP_BIT, _CRASHED, _SPINUP_TIMEOUT = int(C.EMERGENCY_STOP), int(C.CRASHED), int(C.SPINUP_TIMEOUT)
_PREFLIGHT_TIMEOUT, _LANDING_TIMEOUT = int(C.PREFLIGHT_TIMEOUT), int(C.LANDING_TIMEOUT)
#: (state, condition bits) -> (the conditions as flags, the state to enter or None): the
#: rules are fixed, so each combination is worked out once
_STEPS: dict[tuple[SupervisorState, int], tuple[Condition, SupervisorState | None]] = {}


def _transition(
    state: SupervisorState, conds: Condition
) -> tuple[Condition, SupervisorState | None]:
    """The first rule of ``state`` that fires on ``conds``: its target, None if none fires or
    it keeps the state."""
    for rule in _RULES[state]:
        if rule.fires(conds):
            return conds, (rule.target if rule.target != state else None)
    return conds, None


class Supervisor:
    """Supervisor of one drone; :meth:`update` once per control step."""

    def __init__(
        self,
        timeouts: WatchdogTimeouts | None = None,
        *,
        printer: Callable[[str, str], None] | None = None,
    ) -> None:
        self.timeouts = timeouts or WatchdogTimeouts()
        #: ``printer(module, text)`` gets the firmware's console messages
        self._print = printer
        self.state = SupervisorState.NOT_INITIALIZED
        self.conditions = Condition.NONE
        self.armed = False
        self.crashed = False
        self.emergency_stop_requested = False
        self.emergency_stop_param = 0
        self._estop_watchdog_ms: int | None = None
        self._last_thrust_ms: int | None = None
        self._tumble_since_ms: int | None = None
        self._arming_ms: int | None = None
        self._ready_ms = 0
        self._landed_ms: int | None = None

    # -- queries ----------------------------------------------------------------------
    @property
    def can_fly(self) -> bool:
        return self.state in _CAN_FLY_STATES

    @property
    def can_arm(self) -> bool:
        return self.state == S.PRE_FLIGHT_CHECKS_PASSED

    @property
    def is_flying(self) -> bool:
        return self.state in (S.FLYING, S.WARNING_LEVEL_OUT)

    @property
    def is_locked(self) -> bool:
        return self.state == S.LOCKED

    @property
    def motors_allowed(self) -> bool:
        return self.state in _ARMED_STATES

    def info_bits(
        self, *, hl_active: bool = False, hl_finished: bool = False, hl_disabled: bool = False
    ) -> int:
        """The ``supervisor.info`` bitfield."""
        bits = InfoBit.AUTO_ARMED
        for flag, on in (
            (InfoBit.CAN_BE_ARMED, self.can_arm),
            (InfoBit.IS_ARMED, self.armed),
            (InfoBit.CAN_FLY, self.can_fly),
            (InfoBit.IS_FLYING, self.is_flying),
            (InfoBit.IS_TUMBLED, bool(self.conditions & C.IS_TUMBLED)),
            (InfoBit.IS_LOCKED, self.is_locked),
            (InfoBit.IS_CRASHED, self.crashed),
            (InfoBit.HL_ACTIVE, hl_active),
            (InfoBit.HL_TRAJECTORY_FINISHED, hl_finished),
            (InfoBit.HL_DISABLED, hl_disabled),
        ):
            if on:
                bits |= flag
        return int(bits)

    # -- commands ---------------------------------------------------------------------
    def request_arming(self, arm: bool) -> bool:
        """Arm or disarm; False if arming is not possible now."""
        if arm == self.armed:
            return True
        if arm and not self.can_arm:
            return False
        self.armed = arm
        return True

    def request_crash_recovery(self) -> bool:
        if not self.crashed:
            return True
        if not (self.conditions & C.IS_TUMBLED):
            self.crashed = False
            return True
        return False

    def notify_emergency_stop_watchdog(self, now_ms: int) -> None:
        self._estop_watchdog_ms = int(now_ms)

    # -- update -----------------------------------------------------------------------
    def _tumbled(self, now_ms: int, roll_rad: float, pitch_rad: float) -> bool:
        acc_z = math.cos(roll_rad) * math.cos(pitch_rad)
        if acc_z >= 0.5:
            self._tumble_since_ms = None
            return False
        if self._tumble_since_ms is None:
            self._tumble_since_ms = now_ms
        held = now_ms - self._tumble_since_ms
        if acc_z < -0.2 and held > self.timeouts.upside_down_ms:
            return True
        return held > self.timeouts.tilt_ms

    def update(
        self,
        now_ms: int,
        *,
        setpoint_age_ms: int,
        motor_pwm_max: float,
        roll_rad: float,
        pitch_rad: float,
    ) -> SupervisorState:
        """Advance the state machine; returns the new state."""
        t = self.timeouts
        conds = _RPM_VALID  # plain int flags: the enum's operators cost more than the update
        if self.armed:
            conds |= _ARMED
        if motor_pwm_max > 0.0:
            self._last_thrust_ms = now_ms
        if (
            self._last_thrust_ms is not None
            and now_ms - self._last_thrust_ms < t.flying_hysteresis_ms
        ):
            conds |= _FLYING
        if self._tumbled(now_ms, roll_rad, pitch_rad):
            conds |= _TUMBLED
        if setpoint_age_ms > t.level_out_ms:
            conds |= _WD_WARNING
        if setpoint_age_ms > t.shutdown_ms:
            conds |= _WD_TIMEOUT
        if (
            self._estop_watchdog_ms is not None
            and now_ms >= self._estop_watchdog_ms + t.emergency_stop_watchdog_ms
        ):
            conds |= _ESTOP_BIT
        if self.emergency_stop_requested or self.emergency_stop_param:
            conds |= _ESTOP_BIT
        if self.crashed:
            conds |= _CRASHED
        if self.state == S.READY_TO_FLY and now_ms - self._ready_ms > t.preflight_ms:
            conds |= _PREFLIGHT_TIMEOUT
        if self._landed_ms is not None and now_ms - self._landed_ms > t.landing_ms:
            conds |= _LANDING_TIMEOUT
        if (
            self.state == S.ARMING
            and self._arming_ms is not None
            and now_ms - self._arming_ms > t.spinup_ms
        ):
            conds |= _SPINUP_TIMEOUT
        key = (self.state, conds)
        step = _STEPS.get(key)
        if step is None:
            step = _STEPS[key] = _transition(self.state, Condition(conds))
        self.conditions, target = step
        if target is not None:
            self._enter(target, now_ms)
        return self.state

    def _enter(self, new: SupervisorState, now_ms: int) -> None:
        self.state = new
        message = _MESSAGES.get(new)
        if message is not None and self._print is not None:
            self._print("SUP", message)
        self._arming_ms = now_ms if new == S.ARMING else None
        if new == S.READY_TO_FLY:
            self._ready_ms = now_ms
        if new == S.LANDED:
            self._landed_ms = now_ms
        elif new in (S.RESET, S.PRE_FLIGHT_CHECKS_NOT_PASSED):
            self._landed_ms = None
        if new == S.CRASHED:
            self.crashed = True
        if new not in _ARMED_STATES:
            self.armed = False
        if new == S.PRE_FLIGHT_CHECKS_PASSED:  # auto-arming
            self.request_arming(True)

    def override(self, setpoint: Setpoint, current_z_m: float) -> Setpoint:
        """The setpoint the controller gets (``supervisorOverrideSetpoint``)."""
        if self.state == S.WARNING_LEVEL_OUT:
            return level_out_setpoint(setpoint, current_z_m)
        if self.motors_allowed:
            return setpoint
        return StopSetpoint()
