"""How robots move along their paths: time laws, and kinematic models that track the paths.

**Time laws** (:func:`time_law`).  Every robot moves at a constant speed (one speed for the team
or one per robot) along its polyline.

* ``synchronised``: the team waits for its slowest member at every marking of the plan.  Phase
  i (the waypoints of the plan's step i) starts when every robot has finished phase i - 1, so
  the robots' cells follow the plan's markings; this is the seed's execution model.
* ``unsynchronised``: nobody waits; each robot drives its whole path at its own speed.  Safe
  when the plan proves it: when no two robots' runs share a cell, no two robots are ever in
  one cell, whatever the timing (:func:`unsynchronised_safe`).  Boolean missions do not depend
  on timing (visits and final regions are properties of each path), so the mission holds too.
* ``auto``: unsynchronised where that proof holds, synchronised otherwise.

**Robot models** (:func:`track`), as in RMTool: a differential-drive robot (unicycle: speed and
turn rate, both bounded; it can turn on the spot) and a car-like robot (kinematic bicycle:
speed and a bounded steering angle, so a minimum turning radius).  Both follow the path with
pure pursuit: steer onto the arc through the point one look-ahead distance further along the
path.  The result holds the states, the inputs and the distance to the reference at every step.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from petriplan.errors import InputError
from petriplan.paths.trajectories import Trajectory

__all__ = [
    "TIME_LAWS",
    "TimeLaw",
    "time_law",
    "unsynchronised_safe",
    "shared_cells",
    "Unicycle",
    "CarLike",
    "PurePursuit",
    "TrackingStatus",
    "Tracking",
    "track",
    "ROBOT_MODELS",
]

TIME_LAWS = ("synchronised", "unsynchronised", "auto")


# --------------------------------------------------------------------------------------------
# Time laws


def shared_cells(runs: np.ndarray) -> list[tuple[int, int, int]]:
    """``(robot_a, robot_b, cell)`` for every pair of robots whose runs share a cell (one
    example cell per pair)."""
    runs = np.asarray(runs)
    sets = [set(map(int, r)) for r in runs]
    out = []
    for a in range(len(sets)):
        for b in range(a + 1, len(sets)):
            common = sets[a] & sets[b]
            if common:
                out.append((a, b, min(common)))
    return out


def unsynchronised_safe(runs: np.ndarray) -> bool:
    """True when no two robots' runs share a cell: then no timing brings two robots into one
    cell, so they may move without waiting for each other."""
    return not shared_cells(runs)


def _speeds(speed, n: int) -> np.ndarray:
    v = np.broadcast_to(np.asarray(speed, dtype=float), (n,)).copy()
    if v.shape != (n,) or not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise InputError(f"speeds must be positive numbers, not {speed}", field="speed")
    return v


@dataclass(frozen=True, eq=False)
class TimeLaw:
    """A time law: per robot the waypoint times and rows ``[t, x, y(, z)]`` (waits included),
    the phase start times of the synchronised law (``None`` unsynchronised), and the steps."""

    law: str
    timed: tuple[np.ndarray, ...]
    waypoint_times: tuple[np.ndarray, ...]
    steps: tuple[np.ndarray, ...]
    phase_ends: np.ndarray | None
    duration: float

    @property
    def n_robots(self) -> int:
        return len(self.timed)

    def positions(self, t) -> np.ndarray:
        """Positions (N, len(t), d) at times ``t`` (a robot that has arrived stays put)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        out = []
        for rows in self.timed:
            cols = [np.interp(t, rows[:, 0], rows[:, 1 + c]) for c in range(rows.shape[1] - 1)]
            out.append(np.stack(cols, axis=-1))
        return np.stack(out)

    def robot_steps(self, t: float) -> np.ndarray:
        """The plan step each robot is executing at time ``t`` (the step of the waypoint it is
        heading for; k + 1 on the final leg and after arrival)."""
        out = []
        for times, steps in zip(self.waypoint_times, self.steps, strict=True):
            j = int(np.searchsorted(times, t, side="right"))
            out.append(int(steps[min(j, len(steps) - 1)]))
        return np.array(out)

    def team_step(self, t: float) -> int:
        """The step of the plan the team is at: the synchronised phase, else the lowest step any
        robot is still executing."""
        if self.phase_ends is not None:
            # phase i runs from phase_ends[i - 1] to phase_ends[i]
            i = int(np.searchsorted(self.phase_ends, t, side="left"))
            return max(1, min(i, len(self.phase_ends) - 1))
        return int(self.robot_steps(t).min())


def recorded_law(timed: Sequence[np.ndarray], steps: Sequence[np.ndarray], dt: float) -> TimeLaw:
    """The time law a plan carries itself (a MITL plan's clock): every robot's rows
    ``[t, x, y(, z)]`` as they are, its waypoints at ``steps`` x ``dt`` seconds."""
    rows = tuple(np.asarray(r, dtype=float) for r in timed)
    st = tuple(np.asarray(s, dtype=np.int64) for s in steps)
    if not rows:
        raise InputError("no trajectories", field="trajectories")
    times = tuple(s.astype(float) * dt for s in st)
    duration = max(float(r[-1, 0]) for r in rows)
    last = max(int(s.max(initial=0)) for s in st)
    # the grid's instants as the phases: the team is at the grid step of the clock
    return TimeLaw("recorded", rows, times, st, np.arange(last + 1) * dt, duration)


def time_law(
    trajectories: Sequence[Trajectory],
    speed=1.0,
    law: str = "synchronised",
    runs: np.ndarray | None = None,
) -> TimeLaw:
    """The time law ``law`` (see the module's docstring) at constant ``speed`` (one number, or
    one per robot).  ``unsynchronised`` needs ``runs`` (N, k+1) proving it safe; ``auto`` uses
    it when they do.  Raises :class:`~petriplan.errors.InputError` for an unknown law, bad
    speeds or an unsynchronised law the runs do not prove safe."""
    if law not in TIME_LAWS:
        raise InputError(
            f"unknown time law '{law}' (choose one of {', '.join(TIME_LAWS)})", field="law"
        )
    n = len(trajectories)
    if n == 0:
        raise InputError("no trajectories", field="trajectories")
    v = _speeds(speed, n)
    if law == "auto":
        law = (
            "unsynchronised"
            if n == 1 or (runs is not None and unsynchronised_safe(runs))
            else "synchronised"
        )
    elif law == "unsynchronised" and n > 1:
        if runs is None:
            raise InputError(
                "the unsynchronised law needs the plan's runs to prove it safe", field="law"
            )
        clash = shared_cells(runs)
        if clash:
            a, b, c = clash[0]
            raise InputError(
                f"robots {a} and {b} both pass through cell {c}: the plan does not prove "
                "unsynchronised motion safe (use the synchronised law)",
                field="law",
            )
    segs = [np.linalg.norm(np.diff(t.points, axis=0), axis=1) for t in trajectories]
    if law == "unsynchronised":
        times = [np.r_[0.0, np.cumsum(s) / vr] for s, vr in zip(segs, v, strict=True)]
        end = max(float(tt[-1]) for tt in times)
        timed = []
        for t, tt in zip(trajectories, times, strict=True):
            rows = np.c_[tt, t.points]
            if end > tt[-1]:
                rows = np.vstack([rows, np.r_[end, t.points[-1]]])
            timed.append(rows)
        return TimeLaw(
            law, tuple(timed), tuple(times), tuple(t.steps for t in trajectories), None, end
        )
    n_phases = max(int(t.steps.max()) for t in trajectories)
    dur = np.zeros(n_phases + 1)
    for t, s, vr in zip(trajectories, segs, v, strict=True):
        dur = np.maximum(dur, np.bincount(t.steps[1:], weights=s, minlength=n_phases + 1) / vr)
    bounds = np.r_[0.0, np.cumsum(dur[1:])]
    timed, times = [], []
    for t, s, vr in zip(trajectories, segs, v, strict=True):
        tt = np.zeros(len(t.points))
        rows = [[0.0, *t.points[0]]]
        clock = 0.0
        for j in range(1, len(t.points)):
            depart = max(clock, bounds[int(t.steps[j]) - 1])  # wait for the team
            if depart > rows[-1][0] + 1e-12:
                rows.append([depart, *t.points[j - 1]])
            clock = depart + s[j - 1] / vr
            tt[j] = clock
            rows.append([clock, *t.points[j]])
        if bounds[-1] > rows[-1][0] + 1e-12:
            rows.append([float(bounds[-1]), *t.points[-1]])
        timed.append(np.array(rows))
        times.append(tt)
    return TimeLaw(
        law,
        tuple(timed),
        tuple(times),
        tuple(t.steps for t in trajectories),
        bounds,
        float(bounds[-1]),
    )


# --------------------------------------------------------------------------------------------
# Robot models and pure pursuit


@dataclass(frozen=True)
class Unicycle:
    """Differential drive: ``x' = v cos th, y' = v sin th, th' = w`` with ``0 <= v <= v_max``
    and ``|w| <= w_max``; it may turn on the spot."""

    max_speed_mps: float = 1.0
    max_turn_rate_radps: float = 2.0
    name: ClassVar[str] = "unicycle"

    def __post_init__(self) -> None:
        _positive(self.max_speed_mps, "max_speed_mps")
        _positive(self.max_turn_rate_radps, "max_turn_rate_radps")


@dataclass(frozen=True)
class CarLike:
    """Kinematic bicycle: ``x' = v cos th, y' = v sin th, th' = v tan(delta) / L`` with
    ``0 <= v <= v_max`` and ``|delta| <= delta_max``: a minimum turning radius
    ``L / tan(delta_max)``."""

    wheelbase_m: float = 0.3
    max_steer_rad: float = 0.6
    max_speed_mps: float = 1.0
    name: ClassVar[str] = "car"

    def __post_init__(self) -> None:
        _positive(self.wheelbase_m, "wheelbase_m")
        _positive(self.max_speed_mps, "max_speed_mps")
        if not (0 < self.max_steer_rad < math.pi / 2):
            raise InputError(
                f"max_steer_rad must be in (0, pi/2), not {self.max_steer_rad}",
                field="max_steer_rad",
            )

    @property
    def min_turning_radius_m(self) -> float:
        return self.wheelbase_m / math.tan(self.max_steer_rad)


ROBOT_MODELS = {"unicycle": Unicycle, "car": CarLike}


@dataclass(frozen=True)
class PurePursuit:
    """Pure pursuit: aim at the path point ``lookahead_m`` ahead (by arc length) of the closest
    point, along the arc through it (curvature ``2 sin(alpha) / distance``)."""

    lookahead_m: float = 0.5
    goal_tolerance_m: float = 0.05
    dt_s: float = 0.02
    #: default: 3 x (path length / top speed) + 20 s
    max_time_s: float | None = None

    def __post_init__(self) -> None:
        _positive(self.lookahead_m, "lookahead_m")
        _positive(self.goal_tolerance_m, "goal_tolerance_m")
        _positive(self.dt_s, "dt_s")
        if self.max_time_s is not None:
            _positive(self.max_time_s, "max_time_s")


def _positive(v: float, name: str) -> None:
    if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
        raise InputError(f"{name} must be a positive number, not {v}", field=name)


class TrackingStatus(enum.Enum):
    REACHED = "reached"  # within the goal tolerance of the path's end
    TIMEOUT = "timeout"  # max_time_s ran out first


@dataclass(frozen=True, eq=False)
class Tracking:
    """A robot's motion: ``t_s`` (T,), ``state`` (T, 3) as x, y, heading (rad), ``inputs``
    (T, 2) as speed (m/s) and turn rate (rad/s, unicycle) or steering angle (rad, car) applied
    from each sample to the next, and ``deviation_m`` (T,): the distance to the reference."""

    status: TrackingStatus
    model: Unicycle | CarLike
    t_s: np.ndarray
    state: np.ndarray
    inputs: np.ndarray
    reference: np.ndarray
    deviation_m: np.ndarray

    @property
    def reached(self) -> bool:
        return self.status == TrackingStatus.REACHED

    @property
    def max_deviation_m(self) -> float:
        return float(self.deviation_m.max())

    @property
    def final_error_m(self) -> float:
        return float(np.linalg.norm(self.state[-1, :2] - self.reference[-1]))


def _wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


class _Polyline:
    def __init__(self, points: np.ndarray):
        p = np.asarray(points, dtype=float)
        keep = np.r_[True, np.linalg.norm(np.diff(p, axis=0), axis=1) > 1e-12]
        self.p = p[keep]
        self.seg = np.diff(self.p, axis=0)
        self.len = np.linalg.norm(self.seg, axis=1)
        self.cum = np.r_[0.0, np.cumsum(self.len)]
        self.total = float(self.cum[-1])

    def at(self, s: float) -> np.ndarray:
        if len(self.len) == 0:
            return self.p[0]
        s = min(max(s, 0.0), self.total)
        i = min(int(np.searchsorted(self.cum, s, side="right")) - 1, len(self.len) - 1)
        return self.p[i] + (s - self.cum[i]) / self.len[i] * self.seg[i]

    def project(self, q: np.ndarray, s_lo: float, s_hi: float) -> float:
        """Arc length of the point of the path between ``s_lo`` and ``s_hi`` closest to q."""
        if len(self.len) == 0:
            return 0.0
        # s_lo at (or past) the end lies on the last segment, not after it
        i0 = min(max(int(np.searchsorted(self.cum, s_lo, side="right")) - 1, 0), len(self.len) - 1)
        i1 = min(int(np.searchsorted(self.cum, s_hi, side="right")), len(self.len))
        idx = np.arange(i0, max(i1, i0 + 1))
        a, d, ln = self.p[idx], self.seg[idx], self.len[idx]
        u = np.clip(np.einsum("ij,ij->i", q - a, d) / (ln * ln), 0.0, 1.0)
        s = self.cum[idx] + u * ln
        s = np.clip(s, s_lo, s_hi)
        pts = np.array([self.at(v) for v in s])
        return float(s[np.argmin(np.linalg.norm(pts - q, axis=1))])

    def distance(self, pts: np.ndarray) -> np.ndarray:
        import shapely

        if len(self.len) == 0:
            return np.linalg.norm(pts - self.p[0], axis=1)
        line = shapely.LineString(self.p)
        return shapely.distance(line, shapely.points(pts))


def track(
    path,
    model: Unicycle | CarLike | None = None,
    controller: PurePursuit | None = None,
    *,
    initial_heading: float | None = None,
) -> Tracking:
    """Drive ``model`` (default: a :class:`Unicycle`) along the 2D polyline ``path`` from its
    first point with pure pursuit; stops within the goal tolerance of the end or at the time
    limit.  ``initial_heading`` defaults to the direction of the first segment."""
    model = model or Unicycle()
    ctl = controller or PurePursuit()
    line = _Polyline(np.asarray(path, dtype=float).reshape(-1, 2))
    if initial_heading is None:
        initial_heading = math.atan2(line.seg[0, 1], line.seg[0, 0]) if len(line.len) else 0.0
    vmax = model.max_speed_mps
    limit = ctl.max_time_s or 3.0 * line.total / vmax + 20.0
    dt, ld = ctl.dt_s, ctl.lookahead_m
    x, y, th = float(line.p[0, 0]), float(line.p[0, 1]), float(initial_heading)
    s_prog = 0.0
    goal = line.p[-1]
    ts, states, inputs = [0.0], [(x, y, th)], []
    status = TrackingStatus.TIMEOUT
    t = 0.0
    steps = int(math.ceil(limit / dt))
    for _ in range(steps):
        q = np.array([x, y])
        to_goal = float(np.linalg.norm(goal - q))
        if to_goal <= ctl.goal_tolerance_m and s_prog >= line.total - ld:
            status = TrackingStatus.REACHED
            break
        s_prog = max(s_prog, line.project(q, s_prog, s_prog + 2 * ld + vmax * dt))
        target = line.at(s_prog + ld)
        dx, dy = target - q
        dist = math.hypot(dx, dy)
        alpha = float(_wrap(math.atan2(dy, dx) - th)) if dist > 1e-12 else 0.0
        kappa = 2.0 * math.sin(alpha) / max(dist, 1e-9)
        v = vmax * min(1.0, max(to_goal / ld, 0.1))
        if isinstance(model, CarLike):
            delta = float(
                np.clip(
                    math.atan(kappa * model.wheelbase_m), -model.max_steer_rad, model.max_steer_rad
                )
            )
            omega = v * math.tan(delta) / model.wheelbase_m
            u2 = delta
        else:
            wmax = model.max_turn_rate_radps
            if abs(alpha) > math.pi / 2:  # the target is behind: turn on the spot
                v, omega = 0.0, math.copysign(wmax, alpha)
            else:
                if abs(kappa) * v > wmax:  # slow down to keep the arc within the turn rate
                    v = wmax / abs(kappa)
                omega = float(np.clip(v * kappa, -wmax, wmax))
            u2 = omega
        inputs.append((v, u2))
        # exact integration of constant (v, omega) over dt
        if abs(omega) < 1e-9:
            x += v * math.cos(th) * dt
            y += v * math.sin(th) * dt
        else:
            x += v / omega * (math.sin(th + omega * dt) - math.sin(th))
            y -= v / omega * (math.cos(th + omega * dt) - math.cos(th))
        th = float(_wrap(th + omega * dt))
        t += dt
        ts.append(t)
        states.append((x, y, th))
    inputs.append(inputs[-1] if inputs else (0.0, 0.0))
    state = np.array(states)
    return Tracking(
        status=status,
        model=model,
        t_s=np.array(ts),
        state=state,
        inputs=np.array(inputs),
        reference=line.p,
        deviation_m=line.distance(state[:, :2]),
    )
