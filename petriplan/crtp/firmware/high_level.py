"""The high-level commander: take-off, landing, go-to and trajectories flown by the drone.

Behaviour of the firmware's ``crtp_commander_high_level.c`` (read, not copied).  At 100 Hz,
while the supervisor allows flight, :meth:`HighLevelCommander.setpoint` turns the planner's
reference into a :class:`~petriplan.drone.FullStateSetpoint` (absolute position and yaw, with
velocity and acceleration feed-forward), offered to the commander at the high-level priority;
when the planner is idle it offers the null setpoint (motors off), and while disabled nothing.
Whenever the planner is not flying, the "last setpoint" (position, velocity, yaw) follows the
state estimate, so the next manoeuvre starts where the drone is.

Commands return the firmware's codes: 0 done, 1 refused by the planner (take-off when not
idle, land while landing), ``EBUSY`` while blocked (the supervisor forbids flight),
``ENOEXEC`` for a trajectory id past the table (define) or a compressed trajectory with a
time scale or reversed (start); starting an undefined trajectory does nothing and answers 0.
Deviation: non-finite numbers or a duration that is not positive give ``EINVAL`` (the
firmware would plan with them).

Trajectories: cflib's ``TrajectoryMemory`` writes them into the 4 KiB trajectory memory
through the memory port (:mod:`petriplan.crtp.firmware.memory`; the server's
:meth:`HighLevelCommander.write_trajectory_memory` does the same directly);
``define_trajectory`` records a description (location 1 = trajectory memory, type 0 =
poly4d or 1 = compressed, byte offset, number of pieces) as the firmware does, and
``start_trajectory`` reads the memory then: poly4d pieces (:mod:`.planner`) or a compressed
trajectory (:mod:`.compressed`).  Deviation: the pieces are read once at the start (the
firmware reads the memory as it flies, so overwriting a trajectory in flight changes it).
"""

from __future__ import annotations

import errno
import math
from dataclasses import dataclass

import numpy as np

from petriplan.crtp.firmware.compressed import decode_compressed
from petriplan.crtp.firmware.planner import (
    POLY4D_STRUCT,
    PiecewiseTrajectory,
    Planner,
    PlannerState,
    TrajectoryEval,
    decode_poly4d,
    normalize_rad,
    shortest_angle_rad,
)
from petriplan.drone import FullStateSetpoint, Setpoint, StopSetpoint

__all__ = [
    "HighLevelCommander",
    "TrajectoryDescription",
    "TRAJECTORY_MEMORY_SIZE",
    "NUM_TRAJECTORY_DEFINITIONS",
]

TRAJECTORY_MEMORY_SIZE = 4096
NUM_TRAJECTORY_DEFINITIONS = 10
TRAJECTORY_LOCATION_MEM = 1
TRAJECTORY_TYPE_POLY4D = 0
TRAJECTORY_TYPE_POLY4D_COMPRESSED = 1


@dataclass(frozen=True)
class TrajectoryDescription:
    location: int
    trajectory_type: int
    offset_bytes: int
    n_pieces: int


def _finite(*values: float) -> bool:
    return all(math.isfinite(v) for v in values)


class HighLevelCommander:
    """High-level commander state of one drone (times in simulation seconds)."""

    def __init__(self) -> None:
        self.planner = Planner()
        self.group_mask = 0
        self.blocked = False
        self.default_takeoff_velocity_mps = 0.5
        self.default_landing_velocity_mps = 0.5
        self._pos = np.zeros(3)
        self._vel = np.zeros(3)
        self._yaw = 0.0
        self.descriptions: dict[int, TrajectoryDescription] = {}
        self.memory = bytearray(TRAJECTORY_MEMORY_SIZE)

    # -- state ------------------------------------------------------------------------
    def tell_state(self, position_m: np.ndarray, velocity_mps: np.ndarray, yaw_rad: float) -> None:
        self._pos = np.array(position_m, float)
        self._vel = np.array(velocity_mps, float)
        self._yaw = float(yaw_rad)

    def in_group(self, mask: int) -> bool:
        return mask == 0 or (mask & self.group_mask) != 0

    def block(self, do_block: bool) -> None:
        """``crtpCommanderBlock``: while the supervisor forbids flight, stop and refuse."""
        if (
            do_block
            and not self.blocked
            and not (self.planner.is_disabled or self.planner.is_stopped)
        ):
            self.planner.stop()
        self.blocked = do_block

    @property
    def active(self) -> bool:
        return (int(self.planner.state) & int(PlannerState.FLYING)) == int(PlannerState.FLYING)

    def setpoint(
        self, t_s: float, position_m: np.ndarray, velocity_mps: np.ndarray, yaw_rad: float
    ) -> Setpoint | None:
        """The 100 Hz high-level setpoint for the current estimate, or None (no offer)."""
        goal = self.planner.current_goal(t_s)
        if self.planner.is_disabled or self.planner.is_stopped:
            self.tell_state(position_m, velocity_mps, yaw_rad)
            return StopSetpoint() if self.planner.is_stopped else None
        if goal is None:  # pragma: no cover - flying states always evaluate
            self.planner.disable()
            return None
        p, v, a = goal.position_m, goal.velocity_mps, goal.acceleration_mps2
        if not (
            np.all(np.isfinite(p))
            and np.all(np.isfinite(v))
            and np.all(np.isfinite(a))
            and math.isfinite(goal.yaw_rad)
            and math.isfinite(goal.yaw_rate_radps)
        ):
            self.planner.disable()  # the firmware's reaction to an invalid evaluation
            return None
        self._pos, self._vel, self._yaw = p, v, goal.yaw_rad
        return FullStateSetpoint(
            float(p[0]),
            float(p[1]),
            float(p[2]),
            float(v[0]),
            float(v[1]),
            float(v[2]),
            float(a[0]),
            float(a[1]),
            float(a[2]),
            yaw_deg=math.degrees(goal.yaw_rad),
            yaw_rate_dps=math.degrees(goal.yaw_rate_radps),
        )

    # -- commands ---------------------------------------------------------------------
    def stop(self, group_mask: int) -> int:
        if self.in_group(group_mask):
            self.planner.stop()
        return 0

    def takeoff(
        self,
        group_mask: int,
        height_m: float,
        yaw_rad: float,
        use_current_yaw: bool,
        duration_s: float,
        t_s: float,
    ) -> int:
        return self._vertical(
            self.planner.takeoff, group_mask, height_m, yaw_rad, use_current_yaw, duration_s, t_s
        )

    def land(
        self,
        group_mask: int,
        height_m: float,
        yaw_rad: float,
        use_current_yaw: bool,
        duration_s: float,
        t_s: float,
    ) -> int:
        return self._vertical(
            self.planner.land, group_mask, height_m, yaw_rad, use_current_yaw, duration_s, t_s
        )

    def _vertical(
        self,
        plan,
        group_mask: int,
        height_m: float,
        yaw_rad: float,
        use_current_yaw: bool,
        duration_s: float,
        t_s: float,
    ) -> int:
        """Take-off and landing: the same checks, then the planner's ``plan``."""
        if self.blocked:
            return errno.EBUSY
        if not _finite(height_m, yaw_rad, duration_s) or duration_s <= 0.0:
            return errno.EINVAL
        if not self.in_group(group_mask):
            return 0
        hover_yaw = self._yaw if use_current_yaw else yaw_rad
        return plan(self._pos, self._yaw, height_m, hover_yaw, duration_s, t_s)

    def takeoff_with_velocity(
        self,
        group_mask: int,
        height_m: float,
        relative: bool,
        yaw_rad: float,
        use_current_yaw: bool,
        velocity_mps: float,
        t_s: float,
    ) -> int:
        if not _finite(height_m, velocity_mps):
            return errno.EINVAL
        target = height_m + (self._pos[2] if relative else 0.0)
        v = velocity_mps if velocity_mps > 0 else self.default_takeoff_velocity_mps
        duration = max(abs(target - self._pos[2]) / v, 1e-3)
        return self.takeoff(group_mask, target, yaw_rad, use_current_yaw, duration, t_s)

    def land_with_velocity(
        self,
        group_mask: int,
        height_m: float,
        relative: bool,
        yaw_rad: float,
        use_current_yaw: bool,
        velocity_mps: float,
        t_s: float,
    ) -> int:
        if not _finite(height_m, velocity_mps):
            return errno.EINVAL
        target = self._pos[2] - height_m if relative else height_m
        v = velocity_mps if velocity_mps > 0 else self.default_landing_velocity_mps
        duration = max(abs(target - self._pos[2]) / v, 1e-3)
        return self.land(group_mask, target, yaw_rad, use_current_yaw, duration, t_s)

    def go_to(
        self,
        group_mask: int,
        relative: bool,
        linear: bool,
        x_m: float,
        y_m: float,
        z_m: float,
        yaw_rad: float,
        duration_s: float,
        t_s: float,
    ) -> int:
        if self.blocked:
            return errno.EBUSY
        if not _finite(x_m, y_m, z_m, yaw_rad, duration_s) or duration_s <= 0.0:
            return errno.EINVAL
        if not self.in_group(group_mask):
            return 0
        goal = np.array([x_m, y_m, z_m])
        if self.planner.is_disabled or self.planner.is_stopped:
            start = TrajectoryEval(self._pos, self._vel, np.zeros(3), self._yaw)
            return self.planner.go_to_from(start, relative, linear, goal, yaw_rad, duration_s, t_s)
        return self.planner.go_to(relative, linear, goal, yaw_rad, duration_s, t_s)

    def define_trajectory(
        self,
        trajectory_id: int,
        location: int,
        trajectory_type: int,
        offset_bytes: int,
        n_pieces: int,
    ) -> int:
        if trajectory_id >= NUM_TRAJECTORY_DEFINITIONS:
            return errno.ENOEXEC
        self.descriptions[trajectory_id] = TrajectoryDescription(
            location, trajectory_type, offset_bytes, n_pieces
        )
        return 0

    def write_trajectory_memory(self, offset_bytes: int, data: bytes) -> bool:
        """Write ``data`` into the 4 KiB trajectory memory; False if it does not fit."""
        if offset_bytes < 0 or offset_bytes + len(data) > TRAJECTORY_MEMORY_SIZE:
            return False
        self.memory[offset_bytes : offset_bytes + len(data)] = data
        return True

    def start_trajectory(
        self,
        group_mask: int,
        relative_position: bool,
        relative_yaw: bool,
        reversed_: bool,
        trajectory_id: int,
        timescale: float,
        t_s: float,
    ) -> int:
        """``start_trajectory2``: fly trajectory ``trajectory_id`` from now.

        As the firmware: an undefined id (or one not in memory) starts nothing and answers 0;
        a compressed trajectory refuses a time scale other than 1 and reversed (``ENOEXEC``)
        and ignores ``relative_yaw``; relative position shifts the trajectory so that it
        starts at the last setpoint, relative yaw (with relative position) rotates it about the
        world z axis by the shortest angle from its start yaw to the current yaw.
        """
        if self.blocked:
            return errno.EBUSY
        if not self.in_group(group_mask):
            return 0
        desc = self.descriptions.get(trajectory_id)
        if desc is None or desc.location != TRAJECTORY_LOCATION_MEM:
            return 0
        if desc.trajectory_type == TRAJECTORY_TYPE_POLY4D:
            pieces = self._poly4d_pieces(desc, timescale)
        elif desc.trajectory_type == TRAJECTORY_TYPE_POLY4D_COMPRESSED:
            if timescale != 1.0 or reversed_:
                return errno.ENOEXEC
            decoded = decode_compressed(bytes(self.memory), desc.offset_bytes)
            pieces = errno.EINVAL if decoded is None else decoded.flyable_pieces()
            relative_yaw = False
        else:
            return 0
        if isinstance(pieces, int):
            return pieces
        shift, shift_yaw = np.zeros(3), 0.0
        if relative_position:
            start = PiecewiseTrajectory(pieces, t_s, timescale, reversed_).evaluate(t_s)
            shift = self._pos - start.position_m
            if relative_yaw:
                traj_yaw = normalize_rad(start.yaw_rad)
                shift_yaw = shortest_angle_rad(traj_yaw, normalize_rad(self._yaw))
        traj = PiecewiseTrajectory(pieces, t_s, timescale, reversed_, shift, shift_yaw)
        return self.planner.start_trajectory(traj)

    def _poly4d_pieces(self, desc: TrajectoryDescription, timescale: float) -> tuple | int:
        """The pieces ``desc`` names in memory, or ``EINVAL`` (deviation: the firmware would
        fly whatever the memory holds) for none, pieces past the memory's end, non-finite
        numbers, a duration or a time scale that is not positive."""
        end = desc.offset_bytes + desc.n_pieces * POLY4D_STRUCT.size
        if (
            desc.n_pieces < 1
            or end > TRAJECTORY_MEMORY_SIZE
            or not _finite(timescale)
            or timescale <= 0.0
        ):
            return errno.EINVAL
        pieces = tuple(decode_poly4d(bytes(self.memory[desc.offset_bytes : end]), desc.n_pieces))
        if not all(np.all(np.isfinite(p.coeffs)) and p.duration_s > 0 for p in pieces):
            return errno.EINVAL
        return pieces
