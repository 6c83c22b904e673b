"""Smooth reference trajectories for the high-level commander.

The firmware's planner (``planner.c``, after Hönig and Preiss) joins the current setpoint to
a goal with one 7th-order polynomial per axis (x, y, z, yaw) whose position, velocity,
acceleration and jerk match at both ends.  This module re-derives that idea (no code is
taken from it):

* :func:`plan_segment` solves the eight boundary conditions in closed form (normalised time,
  a constant 4 x 4 inverse) for all four axes at once;
* :class:`PolySegment` evaluates position, velocity and acceleration, holding the end point
  (with zero derivatives) after its duration;
* :class:`PiecewiseTrajectory` evaluates uploaded ``poly4d`` pieces (the firmware format:
  per piece ``float p[4][8]`` coefficients in seconds plus ``float duration``; compressed
  trajectories are decoded to the same pieces by :mod:`.compressed`) as ``pptraj.c`` does:
  time scale, reversed, shifted (relative position) and rotated (relative yaw);
* :class:`Planner` is the state machine (idle, flying, landing, disabled) of take-off, landing,
  go-to and trajectories.

Units: metres, seconds, radians (yaw); state vectors are ``(4,)`` arrays ``x, y, z, yaw``.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from petriplan.errors import InternalError

__all__ = [
    "TrajectoryEval",
    "PolySegment",
    "PiecewiseTrajectory",
    "PlannerState",
    "Planner",
    "plan_segment",
    "POLY4D_STRUCT",
    "decode_poly4d",
    "encode_poly4d",
    "shortest_angle_rad",
]

#: One ``poly4d`` piece as the firmware stores it in trajectory memory: 4 x 8 float32
#: coefficients (x, y, z, yaw; ascending powers of t [s]) then the duration [s]: 132 bytes.
POLY4D_STRUCT = struct.Struct("<33f")

# Rows: value, 1st, 2nd, 3rd derivative at tau = 1 of tau^4..tau^7.
_END_ROWS = np.array(
    [
        [1.0, 1.0, 1.0, 1.0],
        [4.0, 5.0, 6.0, 7.0],
        [12.0, 20.0, 30.0, 42.0],
        [24.0, 60.0, 120.0, 210.0],
    ]
)
_END_INV = np.linalg.inv(_END_ROWS)


def shortest_angle_rad(from_rad: float, to_rad: float) -> float:
    """Signed difference ``to - from`` wrapped to [-pi, pi)."""
    return (to_rad - from_rad + math.pi) % (2.0 * math.pi) - math.pi


def normalize_rad(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class TrajectoryEval:
    """A reference point: ``position_m (3,)``, ``velocity_mps (3,)``, ``acceleration_mps2 (3,)``,
    ``yaw_rad`` and ``yaw_rate_radps``."""

    position_m: np.ndarray
    velocity_mps: np.ndarray
    acceleration_mps2: np.ndarray
    yaw_rad: float
    yaw_rate_radps: float = 0.0


def _poly_eval(coeffs: np.ndarray, tau: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Value, first and second derivative (w.r.t. tau) of ``(4, 8)`` ascending coefficients."""
    powers = tau ** np.arange(8)
    k = np.arange(8)
    d1 = np.zeros(8)
    d1[1:] = k[1:] * tau ** (k[1:] - 1)
    d2 = np.zeros(8)
    d2[2:] = k[2:] * (k[2:] - 1) * tau ** (k[2:] - 2)
    return coeffs @ powers, coeffs @ d1, coeffs @ d2


@dataclass(frozen=True)
class PolySegment:
    """A 7th-order polynomial from ``t_begin_s`` lasting ``duration_s``; ``coeffs (4, 8)`` in
    normalised time ``tau = (t - t_begin) / duration``."""

    coeffs: np.ndarray
    duration_s: float
    t_begin_s: float

    def end_time_s(self) -> float:
        return self.t_begin_s + self.duration_s

    def evaluate(self, t_s: float) -> TrajectoryEval:
        T = self.duration_s
        tau = (t_s - self.t_begin_s) / T
        if tau >= 1.0:
            p, _, _ = _poly_eval(self.coeffs, 1.0)
            return TrajectoryEval(p[:3], np.zeros(3), np.zeros(3), float(p[3]), 0.0)
        p, d1, d2 = _poly_eval(self.coeffs, max(tau, 0.0))
        v, a = d1 / T, d2 / (T * T)
        return TrajectoryEval(p[:3], v[:3], a[:3], float(p[3]), float(v[3]))


def plan_segment(
    t_begin_s: float,
    duration_s: float,
    start: np.ndarray,
    start_vel: np.ndarray,
    start_acc: np.ndarray,
    goal: np.ndarray,
    goal_vel: np.ndarray | None = None,
    goal_acc: np.ndarray | None = None,
) -> PolySegment:
    """The 7th-order segment from ``start`` (``(4,)``: x, y, z, yaw) with the given velocity
    and acceleration to ``goal`` with ``goal_vel``/``goal_acc`` (default zero); zero jerk at
    both ends.  ``duration_s`` must be positive."""
    T = float(duration_s)
    p0 = np.asarray(start, float)
    b = np.zeros((4, 8))
    b[:, 0] = p0
    b[:, 1] = np.asarray(start_vel, float) * T
    b[:, 2] = np.asarray(start_acc, float) * T * T / 2.0
    gv = np.zeros(4) if goal_vel is None else np.asarray(goal_vel, float)
    ga = np.zeros(4) if goal_acc is None else np.asarray(goal_acc, float)
    rhs = np.stack(
        [
            np.asarray(goal, float) - (b[:, 0] + b[:, 1] + b[:, 2]),
            gv * T - (b[:, 1] + 2.0 * b[:, 2]),
            ga * T * T - 2.0 * b[:, 2],
            np.zeros(4),
        ]
    )  # (4 conditions, 4 axes)
    b[:, 4:] = (_END_INV @ rhs).T
    return PolySegment(b, T, float(t_begin_s))


@dataclass(frozen=True)
class Poly4D:
    """One uploaded piece: ``coeffs (4, 8)`` ascending powers of t [s], ``duration_s``."""

    coeffs: np.ndarray
    duration_s: float


def decode_poly4d(data: bytes, n_pieces: int) -> list[Poly4D]:
    """``n_pieces`` pieces from trajectory-memory bytes (:data:`POLY4D_STRUCT` each)."""
    pieces = []
    for i in range(n_pieces):
        values = POLY4D_STRUCT.unpack_from(data, i * POLY4D_STRUCT.size)
        pieces.append(Poly4D(np.array(values[:32]).reshape(4, 8), float(values[32])))
    return pieces


def encode_poly4d(pieces: list[Poly4D]) -> bytes:
    """The trajectory-memory bytes of ``pieces`` (inverse of :func:`decode_poly4d`)."""
    return b"".join(
        POLY4D_STRUCT.pack(*np.asarray(p.coeffs, float).reshape(32), p.duration_s) for p in pieces
    )


_GRAVITY = 9.81


def _yaw_rate(acc: np.ndarray, dyaw: float) -> float:
    """``omega.z`` of ``poly4d_eval``: the yaw rate times the body z axis' vertical
    component (the thrust direction ``acc + g``)."""
    thrust = np.array([acc[0], acc[1], acc[2] + _GRAVITY])
    norm = float(np.linalg.norm(thrust))
    return float(thrust[2] / norm * dyaw) if norm > 0 else 0.0


def _rot_z(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class PiecewiseTrajectory:
    """Uploaded ``poly4d`` pieces played from ``t_begin_s`` as the firmware's ``pptraj.c``:
    ``timescale`` stretches time (> 1 slower); forwards, the evaluated point is rotated about
    the world z axis by ``shift_yaw_rad`` and then translated by ``shift_m``
    (``traj_eval_transform``); ``reversed`` plays the pieces backwards, translated by
    ``shift_m`` only (the firmware applies no yaw shift in reverse).  After the end the
    drone holds the end point (the first piece's start when reversed)."""

    pieces: tuple[Poly4D, ...]
    t_begin_s: float
    timescale: float = 1.0
    reversed: bool = False
    shift_m: np.ndarray = field(default_factory=lambda: np.zeros(3))
    shift_yaw_rad: float = 0.0

    @property
    def duration_s(self) -> float:
        return sum(p.duration_s for p in self.pieces) * self.timescale

    def end_time_s(self) -> float:
        return self.t_begin_s + self.duration_s

    def evaluate(self, t_s: float) -> TrajectoryEval:
        t = t_s - self.t_begin_s
        return self._backward(t) if self.reversed else self._forward(t)

    def _forward(self, t: float) -> TrajectoryEval:
        ts = self.timescale
        rotation = normalize_rad(self.shift_yaw_rad)
        rot = _rot_z(rotation)
        for piece in self.pieces:
            if t <= piece.duration_s * ts:
                p, d1, d2 = _poly_eval(piece.coeffs, t / ts)
                v, a = d1 / ts, d2 / (ts * ts)
                return TrajectoryEval(
                    rot @ p[:3] + self.shift_m,
                    rot @ v[:3],
                    rot @ a[:3],
                    float(p[3] + rotation),
                    _yaw_rate(a[:3], float(v[3])),
                )
            t -= piece.duration_s * ts
        last = self.pieces[-1]
        p, _, _ = _poly_eval(last.coeffs, last.duration_s)
        return TrajectoryEval(
            rot @ p[:3] + self.shift_m, np.zeros(3), np.zeros(3), float(p[3] + rotation)
        )

    def _backward(self, t: float) -> TrajectoryEval:
        ts = self.timescale
        for piece in reversed(self.pieces):
            if t <= piece.duration_s * ts:
                # the reflected, stretched piece at t - duration: the piece at duration - t
                p, d1, d2 = _poly_eval(piece.coeffs, piece.duration_s - t / ts)
                v, a = -d1 / ts, d2 / (ts * ts)
                return TrajectoryEval(
                    p[:3] + self.shift_m, v[:3], a[:3], float(p[3]), _yaw_rate(a[:3], float(v[3]))
                )
            t -= piece.duration_s * ts
        p, _, _ = _poly_eval(self.pieces[0].coeffs, 0.0)
        return TrajectoryEval(p[:3] + self.shift_m, np.zeros(3), np.zeros(3), float(p[3]))


class PlannerState(IntEnum):
    """Planner states, numbered as the firmware's ``trajectory_state`` (bit 0 = producing
    setpoints)."""

    IDLE = 0
    FLYING = 1
    LANDING = 3
    DISABLED = 4


class Planner:
    """The high-level planner state machine.

    ``takeoff`` needs the idle state (returns 1 otherwise, as the firmware); ``land`` refuses
    only while already landing; a landing that has finished returns to idle; ``go_to``
    starts from the current reference when flying.  Times are simulation seconds.
    """

    def __init__(self) -> None:
        self.state = PlannerState.IDLE
        self.trajectory: PolySegment | PiecewiseTrajectory | None = None

    def stop(self) -> None:
        self.state = PlannerState.IDLE

    def disable(self) -> None:
        self.state = PlannerState.DISABLED

    @property
    def is_stopped(self) -> bool:
        return self.state == PlannerState.IDLE

    @property
    def is_disabled(self) -> bool:
        return self.state == PlannerState.DISABLED

    def is_finished(self, t_s: float) -> bool:
        return self.trajectory is None or t_s >= self.trajectory.end_time_s()

    def current_goal(self, t_s: float) -> TrajectoryEval | None:
        """The reference at ``t_s``, or None when idle or disabled."""
        if self.state == PlannerState.LANDING:
            if self.is_finished(t_s):
                self.state = PlannerState.IDLE
            return self._active_trajectory().evaluate(t_s)
        if self.state == PlannerState.FLYING:
            return self._active_trajectory().evaluate(t_s)
        return None

    def _active_trajectory(self) -> PolySegment | PiecewiseTrajectory:
        if self.trajectory is None:
            raise InternalError(f"planner {self.state.name} without a trajectory")
        return self.trajectory

    def _vertical(
        self,
        pos: np.ndarray,
        yaw: float,
        height_m: float,
        hover_yaw: float,
        duration_s: float,
        t_s: float,
    ) -> PolySegment:
        cur = normalize_rad(yaw)
        goal_yaw = cur + shortest_angle_rad(cur, normalize_rad(hover_yaw))
        start = np.array([pos[0], pos[1], pos[2], cur])
        goal = np.array([pos[0], pos[1], height_m, goal_yaw])
        return plan_segment(t_s, duration_s, start, np.zeros(4), np.zeros(4), goal)

    def takeoff(
        self,
        pos: np.ndarray,
        yaw: float,
        height_m: float,
        hover_yaw: float,
        duration_s: float,
        t_s: float,
    ) -> int:
        if self.state != PlannerState.IDLE:
            return 1
        self.trajectory = self._vertical(pos, yaw, height_m, hover_yaw, duration_s, t_s)
        self.state = PlannerState.FLYING
        return 0

    def land(
        self,
        pos: np.ndarray,
        yaw: float,
        height_m: float,
        hover_yaw: float,
        duration_s: float,
        t_s: float,
    ) -> int:
        if self.state == PlannerState.LANDING:
            return 1
        self.trajectory = self._vertical(pos, yaw, height_m, hover_yaw, duration_s, t_s)
        self.state = PlannerState.LANDING
        return 0

    def go_to_from(
        self,
        start: TrajectoryEval,
        relative: bool,
        linear: bool,
        goal_m: np.ndarray,
        goal_yaw: float,
        duration_s: float,
        t_s: float,
    ) -> int:
        goal_m = np.asarray(goal_m, float)
        if relative:
            goal_m = goal_m + start.position_m
            goal_yaw += start.yaw_rad
        cur = normalize_rad(start.yaw_rad)
        delta = shortest_angle_rad(cur, normalize_rad(goal_yaw))
        p0 = np.array([*start.position_m, cur])
        p1 = np.array([*goal_m, cur + delta])
        if linear:
            v = (p1 - p0) / duration_s
            seg = plan_segment(t_s, duration_s, p0, v, np.zeros(4), p1, v)
        else:
            v0 = np.array([*start.velocity_mps, start.yaw_rate_radps])
            a0 = np.array([*start.acceleration_mps2, 0.0])
            seg = plan_segment(t_s, duration_s, p0, v0, a0, p1)
        self.trajectory = seg
        self.state = PlannerState.FLYING
        return 0

    def go_to(
        self,
        relative: bool,
        linear: bool,
        goal_m: np.ndarray,
        goal_yaw: float,
        duration_s: float,
        t_s: float,
    ) -> int:
        current = self.current_goal(t_s)
        if current is None:  # pragma: no cover - callers use go_to_from when idle
            return 1
        return self.go_to_from(current, relative, linear, goal_m, goal_yaw, duration_s, t_s)

    def start_trajectory(self, trajectory: PiecewiseTrajectory) -> int:
        self.trajectory = trajectory
        self.state = PlannerState.FLYING
        return 0
