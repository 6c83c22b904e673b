"""Time laws: when each robot is where along its trajectory, on one clock shared by the team.

:func:`synchronised_times` moves every robot at constant speed (one for the team, or one a
robot: a type's ``speed``) and synchronises the team at
every marking of the plan: phase i (the points a robot reaches during the plan's step i) starts
when the slowest robot has finished phase i - 1; a robot that is done early waits at its last
point.  The last phase takes every robot from its last crossed edge to the centroid of its final
cell.  The result is, per robot, a non-decreasing time for every waypoint; the motion between
two waypoints is linear, and a robot that has arrived stays at its last point.

:func:`sample` evaluates such piecewise-linear timed trajectories at given times.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from petriplan.errors import InputError
from petriplan.paths.trajectories import Trajectory

__all__ = [
    "Speeds",
    "phase_boundaries",
    "robot_speeds",
    "sample",
    "synchronised_times",
    "timed_waypoints",
]


#: one speed for the team, or one a robot (a heterogeneous team's types move at their own)
Speeds = float | Sequence[float] | np.ndarray


def _check_speed(speed: float) -> float:
    if not (np.isfinite(speed) and speed > 0):
        raise InputError(f"the speed must be a positive number, not {speed}", field="speed")
    return float(speed)


def robot_speeds(speed: Speeds, n: int) -> np.ndarray:
    """(n,) every robot's speed: ``speed`` for all, or one a robot (each checked)."""
    if np.ndim(speed) == 0:
        return np.full(n, _check_speed(float(speed)))  # type: ignore[arg-type]  # a scalar
    speeds = [_check_speed(float(v)) for v in speed]  # type: ignore[union-attr]  # a sequence
    if len(speeds) != n:
        raise InputError(f"{len(speeds)} speeds for {n} robots", field="speed")
    return np.asarray(speeds)


def phase_boundaries(trajectories: Sequence[Trajectory], speed: Speeds) -> np.ndarray:
    """Start times T_0 = 0 <= T_1 <= ... of the phases (one per plan step, plus the last)."""
    speeds = robot_speeds(speed, len(trajectories))
    n_phases = max((int(t.steps.max()) for t in trajectories), default=0)
    dur = np.zeros(n_phases + 1)
    for t, v in zip(trajectories, speeds, strict=True):
        seg = np.linalg.norm(np.diff(t.points, axis=0), axis=1)
        phase = t.steps[1:]
        per = np.bincount(phase, weights=seg, minlength=n_phases + 1)
        dur = np.maximum(dur, per / v)
    return np.concatenate([[0.0], np.cumsum(dur[1:])])


def synchronised_times(trajectories: Sequence[Trajectory], speed: Speeds) -> list[np.ndarray]:
    """Arrival time of every waypoint of every robot (the time law described above)."""
    bounds = phase_boundaries(trajectories, speed)
    speeds = robot_speeds(speed, len(trajectories))
    out = []
    for t, v in zip(trajectories, speeds, strict=True):
        times = np.zeros(len(t.points))
        seg = np.linalg.norm(np.diff(t.points, axis=0), axis=1)
        clock = 0.0
        for j in range(1, len(t.points)):
            phase = int(t.steps[j])
            clock = max(clock, bounds[phase - 1])  # wait for the team before a new phase
            clock += seg[j - 1] / v
            times[j] = clock
        out.append(times)
    return out


def timed_waypoints(trajectories: Sequence[Trajectory], speed: Speeds) -> list[np.ndarray]:
    """The team's timed trajectories under the synchronised time law (see the module).

    Parameters
    ----------
    trajectories
        One per robot, 2D or 3D.
    speed
        Every robot's constant speed (> 0), or one speed a robot.

    Returns
    -------
    list of numpy.ndarray
        Per robot rows ``[t, x, y(, z)]``: its waypoints with their times, plus, for a robot
        that waits before a phase, the point where it waits at the time it leaves.

    Raises
    ------
    InputError
        For a speed that is not a positive number.
    """
    times = synchronised_times(trajectories, speed)
    bounds = phase_boundaries(trajectories, speed)
    speeds = robot_speeds(speed, len(trajectories))
    rows_all = []
    for t, tt, v in zip(trajectories, times, speeds, strict=True):
        rows: list[list[float]] = [[0.0, *t.points[0]]]
        for j in range(1, len(t.points)):
            depart = tt[j] - np.linalg.norm(t.points[j] - t.points[j - 1]) / v
            if depart > rows[-1][0] + 1e-12:  # waited at the previous point
                rows.append([depart, *t.points[j - 1]])
            rows.append([tt[j], *t.points[j]])
        end = float(bounds[-1])
        if end > rows[-1][0] + 1e-12:
            rows.append([end, *t.points[-1]])
        rows_all.append(np.array(rows))
    return rows_all


def sample(timed: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Positions (len(t), d) of one timed trajectory ``[[t, x, y(, z)], ...]`` at times ``t``
    (held at the first/last point outside its time span)."""
    timed = np.asarray(timed, dtype=float)
    ts = timed[:, 0]
    t = np.asarray(t, dtype=float)
    cols = [np.interp(t, ts, timed[:, 1 + c]) for c in range(timed.shape[1] - 1)]
    return np.stack(cols, axis=-1)
