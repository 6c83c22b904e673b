"""The commander: which setpoint source is in charge, and since when.

Re-expresses the firmware's ``commander.c`` (no code copied): one setpoint slot and one
priority.  A source may replace the setpoint only with a priority at least the current one;
the accepted setpoint is stamped with the time (ms) so the supervisor can measure its age.
A setpoint with a priority above the high-level commander's (a CRTP setpoint) stops the
high-level planner; ``notify-setpoint-stop`` relaxes the priority to the lowest so that the
high-level commander can take over again.  At boot the priority is ``DISABLE`` and the
setpoint is the null setpoint (motors off).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from enum import IntEnum

from petriplan.drone import (
    AttitudeSetpoint,
    FullStateSetpoint,
    HoverSetpoint,
    PositionSetpoint,
    Setpoint,
    StopSetpoint,
    VelocityWorldSetpoint,
    ZDistanceSetpoint,
)
from petriplan.errors import InternalError

__all__ = ["Priority", "Commander", "level_out_setpoint", "StampedSetpoint"]


class Priority(IntEnum):
    """Setpoint source priorities (``COMMANDER_PRIORITY_*``)."""

    DISABLE = 0
    LOWEST = 1
    HIGHLEVEL = 1
    CRTP = 2
    EXTRX = 3


@dataclass(frozen=True)
class StampedSetpoint:
    """The active setpoint, its source priority and the time it was accepted [ms]."""

    setpoint: Setpoint
    priority: int
    timestamp_ms: int


class Commander:
    """Setpoint arbitration for one drone.

    ``on_preempt`` is called when a setpoint above the high-level priority is accepted
    (the firmware stops the high-level planner then); ``on_relax`` before the priority is
    relaxed (the firmware tells the high-level commander the current state).
    """

    def __init__(
        self,
        *,
        on_preempt: Callable[[], None] | None = None,
        on_relax: Callable[[], None] | None = None,
    ) -> None:
        self._on_preempt = on_preempt
        self._on_relax = on_relax
        self._priority = int(Priority.DISABLE)
        self._active = StampedSetpoint(StopSetpoint(), int(Priority.DISABLE), 0)

    @property
    def priority(self) -> int:
        """The active priority (``commanderGetActivePriority``)."""
        return self._priority

    @property
    def active(self) -> StampedSetpoint:
        return self._active

    def set_setpoint(self, setpoint: Setpoint, priority: int, now_ms: int) -> bool:
        """Offer ``setpoint``; True if accepted (priority at least the current one)."""
        if priority < self._priority:
            return False
        self._active = StampedSetpoint(setpoint, int(priority), int(now_ms))
        self._priority = int(priority)
        if priority > Priority.HIGHLEVEL and self._on_preempt is not None:
            self._on_preempt()
        return True

    def relax_priority(self) -> None:
        """``notify-setpoint-stop``: any source may now replace the setpoint."""
        if self._on_relax is not None:
            self._on_relax()
        self._priority = int(Priority.LOWEST)

    def age_ms(self, now_ms: int) -> int:
        """Milliseconds since the active setpoint was accepted."""
        return int(now_ms) - self._active.timestamp_ms


def level_out_setpoint(setpoint: Setpoint, current_z_m: float) -> Setpoint:
    """The supervisor's *level-out* version of ``setpoint``: x/y control off, roll and pitch
    0, yaw rate 0, the vertical axis "kept as it is".

    The simulated controller takes whole setpoint modes, so the vertical axis is carried as:
    an absolute height stays that height (:class:`ZDistanceSetpoint`), a raw thrust stays that
    thrust (:class:`AttitudeSetpoint`), and a vertical *velocity* (velocity-world setpoints,
    which the drone package cannot combine with absolute attitude) becomes a hold of the
    current height ``current_z_m``.
    """
    if isinstance(setpoint, StopSetpoint):
        return setpoint
    if isinstance(setpoint, AttitudeSetpoint):
        return AttitudeSetpoint(0.0, 0.0, 0.0, setpoint.thrust)
    if isinstance(
        setpoint, (PositionSetpoint, FullStateSetpoint, HoverSetpoint, ZDistanceSetpoint)
    ):
        return ZDistanceSetpoint(0.0, 0.0, 0.0, setpoint.z_m)
    if isinstance(setpoint, VelocityWorldSetpoint):
        if not math.isfinite(current_z_m):
            return StopSetpoint()
        return ZDistanceSetpoint(0.0, 0.0, 0.0, float(current_z_m))
    raise InternalError(f"not a setpoint: {setpoint!r}")  # pragma: no cover
