"""Fly planned waypoints on Crazyflies (simulated or real) through the unmodified cflib.

:func:`fly_waypoints` is the mission executor (split from ``client.py``, which re-exports
it)::

    from petriplan.crtp.client import fly_waypoints

    result = fly_waypoints(["udp://127.0.0.1:19850", "udp://127.0.0.1:19851"],
                           [[(0, 0, 0.8), (1, 0, 0.8)], [(0.5, 0, 0.8), (0.5, 1, 0.8)]],
                           speed_mps=0.5)
    result.trajectories[0].position_m      # (T, 3) logged through CRTP logging

Sequence: connect all drones in parallel (cflib ``Swarm`` with a bounded factory, optional
TOC cache), start a log block of ``stateEstimate.x/y/z`` per drone, send
notify-setpoint-stop (so the high-level commander is in charge even after low-level
setpoints), take off straight up to the first waypoint's height, then fly the waypoints
with the high-level commander's ``go_to``: waypoint k of every drone is segment k, and with
``synchronize=True`` all drones of a segment share its duration (the longest distance over
``speed_mps``), so time-synchronised plans stay synchronised; after each segment wait until
every drone is within ``tolerance_m`` (bounded by ``settle_timeout_s``), then land and stop.

The pieces every flight shares (:class:`FlightOptions`, :class:`FlightResult`, the position
log, the bounded waits, :func:`run_connected`) live here too; uploaded trajectories are
flown by :mod:`petriplan.crtp.trajectories`.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np

from petriplan.crtp.cflib_link import (
    CLOSE_S,
    INTERRUPT_CLOSE_S,
    BoundedLink,
    check_unlocked,
    close_all,
    connect_all,
    import_cflib,
)
from petriplan.crtp.errors import FlightError
from petriplan.errors import InputError

__all__ = [
    "FlightOptions",
    "DroneTrajectory",
    "FlightResult",
    "PositionLog",
    "fly_waypoints",
    "flight_options",
    "land_all",
    "land_after_failure",
    "minimum_separation_m",
    "run_connected",
    "sleep_bounded",
    "start_logs",
    "stop_logs",
    "wait_landed",
    "wait_reached",
    "LOG_VARIABLES",
]

LOG_VARIABLES = ("stateEstimate.x", "stateEstimate.y", "stateEstimate.z")

T = TypeVar("T")


@dataclass(frozen=True)
class FlightOptions:
    """How :func:`fly_waypoints` flies.

    ``takeoff_height_m``: None takes off to each drone's first waypoint height.
    ``min_segment_s``: shortest go-to.  ``settle_s``: pause after take-off and after each
    segment.  ``tolerance_m``: a waypoint counts as reached within this distance.
    ``settle_timeout_s``: longest wait for the drones to reach a waypoint after its segment
    time.  ``land_duration_s``: landing time; ``landed_timeout_s``: longest wait, after it,
    for the supervisors to stop reporting "flying" before the links close.
    ``log_period_ms``: position log period (10..2540, a multiple of 10).  The two timeouts
    bound the connection and the parameter download.  ``land_on_interrupt``: on Ctrl-C
    (``KeyboardInterrupt``) in flight, land the drones (``land_duration_s``) before the links
    close; False closes them at once (closing stops the motors: for simulated drones that the
    caller shuts down anyway).
    """

    takeoff_height_m: float | None = None
    takeoff_speed_mps: float = 0.4
    min_segment_s: float = 1.0
    settle_s: float = 0.5
    tolerance_m: float = 0.1
    settle_timeout_s: float = 4.0
    synchronize: bool = True
    land: bool = True
    land_duration_s: float = 2.0
    landed_timeout_s: float = 5.0
    log_period_ms: int = 20
    connect_timeout_s: float = 10.0
    params_timeout_s: float = 10.0
    cache_dir: str | None = None
    land_on_interrupt: bool = True

    def __post_init__(self) -> None:
        for name in (
            "takeoff_speed_mps",
            "min_segment_s",
            "tolerance_m",
            "land_duration_s",
            "connect_timeout_s",
            "params_timeout_s",
        ):
            v = getattr(self, name)
            if (
                isinstance(v, bool)
                or not isinstance(v, (int, float))
                or not (math.isfinite(v) and v > 0)
            ):
                raise InputError(f"must be a positive number, got {v!r}", field=name)
        for name in ("settle_s", "settle_timeout_s", "landed_timeout_s"):
            v = getattr(self, name)
            if (
                isinstance(v, bool)
                or not isinstance(v, (int, float))
                or not (math.isfinite(v) and v >= 0)
            ):
                raise InputError(f"must be a number >= 0, got {v!r}", field=name)
        h = self.takeoff_height_m
        if h is not None and (
            isinstance(h, bool)
            or not isinstance(h, (int, float))
            or not (math.isfinite(h) and h > 0)
        ):
            raise InputError(f"must be a positive height, got {h!r}", field="takeoff_height_m")
        p = self.log_period_ms
        if isinstance(p, bool) or not isinstance(p, int) or not (10 <= p <= 2540 and p % 10 == 0):
            raise InputError(
                f"must be a multiple of 10 in 10..2540, got {p!r}", field="log_period_ms"
            )


@dataclass(frozen=True)
class DroneTrajectory:
    """What one drone's log block recorded: ``t_s (T,)`` firmware time [s] (ms ticks),
    ``host_t_s (T,)`` the receiving host's ``time.monotonic``, ``position_m (T, 3)``."""

    uri: str
    t_s: np.ndarray
    host_t_s: np.ndarray
    position_m: np.ndarray


@dataclass(frozen=True)
class FlightResult:
    """``trajectories`` per drone; ``reached[i][k]``: drone i was within the tolerance of
    waypoint k after segment k; ``final_error_m[i]``: distance from drone i's last logged
    position (before landing) to its last waypoint; ``segment_durations_s``: the go-to
    durations; ``min_separation_m``: the smallest distance between two drones over the
    flight (host clock, 50 ms grid; ``inf`` for one drone); ``started_by_broadcast``: the
    uploaded trajectories were started by one broadcast packet (not one per link);
    ``compressed[i]``: drone i's trajectory was uploaded in the compressed format (empty for
    go-tos)."""

    trajectories: tuple[DroneTrajectory, ...]
    reached: tuple[tuple[bool, ...], ...]
    final_error_m: tuple[float, ...]
    segment_durations_s: tuple[float, ...]
    min_separation_m: float
    started_by_broadcast: bool = False
    compressed: tuple[bool, ...] = ()


def minimum_separation_m(trajectories: Sequence[DroneTrajectory], step_s: float = 0.05) -> float:
    """Smallest pairwise distance of the drones' positions, interpolated on a common grid of
    the host clock over the interval all of them logged."""
    if len(trajectories) < 2:
        return math.inf
    if any(len(t.host_t_s) < 2 for t in trajectories):
        return math.nan
    t0 = max(float(t.host_t_s[0]) for t in trajectories)
    t1 = min(float(t.host_t_s[-1]) for t in trajectories)
    if t1 <= t0:
        return math.nan
    grid = np.arange(t0, t1, step_s)
    pos = np.stack(
        [
            np.stack([np.interp(grid, t.host_t_s, t.position_m[:, k]) for k in range(3)], axis=1)
            for t in trajectories
        ]
    )  # (N, G, 3)
    best = math.inf
    for i in range(len(trajectories)):
        for j in range(i + 1, len(trajectories)):
            best = min(best, float(np.min(np.linalg.norm(pos[i] - pos[j], axis=1))))
    return best


def _check_waypoints(uris: Sequence[str], waypoints_per_drone) -> list[np.ndarray]:
    if isinstance(uris, str) or len(uris) == 0:
        raise InputError("give a non-empty list of URIs", field="uris")
    if len(set(uris)) != len(uris):
        raise InputError("URIs must be distinct", field="uris")
    if len(waypoints_per_drone) != len(uris):
        raise InputError(
            f"{len(waypoints_per_drone)} waypoint lists for {len(uris)} drones",
            field="waypoints_per_drone",
        )
    out = []
    for i, wps in enumerate(waypoints_per_drone):
        a = np.asarray(wps, dtype=float)
        if a.ndim != 2 or a.shape[1] != 3 or len(a) == 0 or not np.all(np.isfinite(a)):
            raise InputError(
                "must be a non-empty list of finite (x, y, z) points",
                field=f"waypoints_per_drone[{i}]",
            )
        if np.any(a[:, 2] <= 0):
            raise InputError(
                "waypoint heights must be above the floor (z > 0)",
                field=f"waypoints_per_drone[{i}]",
            )
        out.append(a)
    return out


class PositionLog:
    """Thread-safe accumulator of one drone's log samples."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._rows: list[tuple[float, float, float, float, float]] = []

    def add(self, timestamp_ms, data, _block) -> None:
        row = (
            timestamp_ms / 1000.0,
            time.monotonic(),
            data[LOG_VARIABLES[0]],
            data[LOG_VARIABLES[1]],
            data[LOG_VARIABLES[2]],
        )
        with self._lock:
            self._rows.append(row)

    def latest(self) -> np.ndarray | None:
        with self._lock:
            return None if not self._rows else np.array(self._rows[-1][2:])

    def latest_time_s(self) -> float:
        """The firmware time of the latest sample (-inf before the first)."""
        with self._lock:
            return self._rows[-1][0] if self._rows else -math.inf

    def trajectory(self, uri: str) -> DroneTrajectory:
        with self._lock:
            a = np.array(self._rows, dtype=float).reshape(-1, 5)
        return DroneTrajectory(uri, a[:, 0], a[:, 1], a[:, 2:5])


def sleep_bounded(duration_s: float, lost: Sequence[threading.Event]) -> None:
    """Sleep ``duration_s``, waking early (and raising) if a link is lost."""
    end = time.monotonic() + duration_s
    while True:
        if any(ev.is_set() for ev in lost):
            raise FlightError("a Crazyflie link was lost during the flight")
        left = end - time.monotonic()
        if left <= 0:
            return
        time.sleep(min(left, 0.05))


def wait_reached(logs, targets, tolerance_m, timeout_s, lost) -> list[bool]:
    """Per drone, whether its latest position is within ``tolerance_m`` of its target,
    waiting up to ``timeout_s`` for all of them."""
    end = time.monotonic() + timeout_s
    while True:
        ok = []
        for log, target in zip(logs, targets, strict=True):
            p = log.latest()
            ok.append(p is not None and float(np.linalg.norm(p - target)) <= tolerance_m)
        if all(ok) or time.monotonic() >= end:
            return ok
        sleep_bounded(min(0.05, max(0.0, end - time.monotonic())), lost)


def wait_landed(scfs, lost, timeout_s: float) -> None:
    """Wait until no supervisor reports "flying" (motors idle for its 2 s hysteresis).

    Closing a cflib link sends a zero setpoint at the low-level priority, after which no
    setpoint arrives; a supervisor that still counts the drone as flying would then level out
    and, 2 s later, lock the drone (as the firmware does).  Waiting here avoids that."""
    end = time.monotonic() + timeout_s
    for scf in scfs:
        supervisor = getattr(scf.cf, "supervisor", None)
        while time.monotonic() < end:
            if supervisor is None:
                sleep_bounded(max(0.0, min(2.5, end - time.monotonic())), lost)
                break
            if not (supervisor.read_bitfield() >> 4) & 1:
                break
            sleep_bounded(0.1, lost)


def fly_waypoints(
    uris: Sequence[str],
    waypoints_per_drone: Sequence[Any],
    speed_mps: float = 0.5,
    *,
    options: FlightOptions | None = None,
    **option_overrides: Any,
) -> FlightResult:
    """Fly each drone through its waypoints with the high-level commander, logging positions
    through CRTP.

    Drones must start where the plan starts (take-off is straight up).

    Parameters
    ----------
    uris : sequence of str
        One distinct link URI per drone (``"udp://127.0.0.1:19850"``, ``"radio://..."``).
    waypoints_per_drone : sequence of array_like
        Per drone, ``(K_i, 3)`` waypoints [m] in the world frame, all above the floor.
    speed_mps : float
        About the speed of every go-to.
    options : FlightOptions, optional
        How to fly; its fields may also be given (or overridden) as keywords
        (``log_period_ms=...``).

    Returns
    -------
    FlightResult
        The logged trajectories, which waypoints were reached, final errors and separation.

    Raises
    ------
    InputError
        For bad arguments.
    LinkTimeoutError
        If a drone does not connect in time.
    FlightError
        If a link fails or is lost (the other drones are told to land first).
    OptionalDependencyError
        Without cflib.
    """
    opts = flight_options(options, option_overrides)
    if (
        isinstance(speed_mps, bool)
        or not isinstance(speed_mps, (int, float))
        or not (math.isfinite(speed_mps) and speed_mps > 0)
    ):
        raise InputError(f"must be a positive speed, got {speed_mps!r}", field="speed_mps")
    waypoints = _check_waypoints(uris, waypoints_per_drone)
    trajectories, (reached, final_error, durations) = run_connected(
        list(uris),
        opts,
        lambda scfs, logs, lost, _: _fly(scfs, logs, lost, waypoints, float(speed_mps), opts),
    )
    return FlightResult(
        trajectories, reached, final_error, durations, minimum_separation_m(trajectories)
    )


def flight_options(options: FlightOptions | None, overrides: dict[str, Any]) -> FlightOptions:
    """``options`` (default :class:`FlightOptions`) with the keyword ``overrides`` applied."""
    if options is None:
        return FlightOptions(**overrides)
    return dataclasses.replace(options, **overrides) if overrides else options


def start_logs(
    scfs: list[BoundedLink],
    logs: list[PositionLog],
    LogConfig: Any,
    period_ms: int,
    configs: list[Any],
) -> None:
    """Start one position log block per drone, each appended to ``configs`` once started
    (cflib ``LogConfig`` objects, for :func:`stop_logs`)."""
    for scf, log in zip(scfs, logs, strict=True):
        lc = LogConfig(name="petriplan-position", period_in_ms=period_ms)
        for name in LOG_VARIABLES:
            lc.add_variable(name, "float")
        scf.cf.log.add_config(lc)
        lc.data_received_cb.add_callback(log.add)
        lc.start()
        configs.append(lc)


def land_after_failure(
    scfs: list[BoundedLink], options: FlightOptions, *, interrupted: bool
) -> None:
    """Bring every reachable drone down after an error or Ctrl-C, before the links close."""
    if interrupted:
        for scf in scfs:
            scf.cancel()
    if options.land_on_interrupt or not interrupted:
        landing = [scf for scf in scfs if scf.is_link_open() and not scf.lost.is_set()]
        for scf in landing:  # best effort: bring every reachable drone down
            with contextlib.suppress(Exception):
                scf.cf.high_level_commander.land(0.0, options.land_duration_s)
        if landing:  # closing sends a zero setpoint (motors off): let them land first
            time.sleep(options.land_duration_s)


def stop_logs(configs: list[Any]) -> None:
    """Stop the started log blocks whose links are still there (errors ignored)."""
    for lc in configs:
        if lc.cf is not None and lc.cf.link is not None:
            with contextlib.suppress(Exception):
                lc.stop()


def _fly(scfs, logs, lost, waypoints, speed_mps, options: FlightOptions):
    n = len(scfs)
    for scf in scfs:
        scf.cf.commander.send_notify_setpoint_stop()
    end = time.monotonic() + options.params_timeout_s
    while any(log.latest() is None for log in logs):
        if time.monotonic() > end:
            raise FlightError(
                "no position received from a drone's log block within "
                f"{options.params_timeout_s:g} s"
            )
        sleep_bounded(0.02, lost)
    sleep_bounded(0.1, lost)  # the high-level commander takes over at its next step
    starts = [log.latest() for log in logs]
    heights = [
        options.takeoff_height_m if options.takeoff_height_m is not None else float(w[0, 2])
        for w in waypoints
    ]
    durations = [
        max(1.0, (h - s[2]) / options.takeoff_speed_mps)
        for h, s in zip(heights, starts, strict=True)
    ]
    takeoff_s = max(durations)
    for scf, h in zip(scfs, heights, strict=True):
        scf.cf.high_level_commander.takeoff(h, takeoff_s)
    sleep_bounded(takeoff_s + options.settle_s, lost)
    prev = [np.array([s[0], s[1], h]) for s, h in zip(starts, heights, strict=True)]
    k_max = max(len(w) for w in waypoints)
    reached: list[list[bool]] = [[] for _ in range(n)]
    seg_durations = []
    for k in range(k_max):
        targets = [w[min(k, len(w) - 1)] for w in waypoints]
        dist = [float(np.linalg.norm(t - p)) for t, p in zip(targets, prev, strict=True)]
        per = [max(options.min_segment_s, d / speed_mps) for d in dist]
        if options.synchronize:
            per = [max(per)] * n
        for scf, t, d in zip(scfs, targets, per, strict=True):
            scf.cf.high_level_commander.go_to(float(t[0]), float(t[1]), float(t[2]), 0.0, d)
        sleep_bounded(max(per) + options.settle_s, lost)
        ok = wait_reached(logs, targets, options.tolerance_m, options.settle_timeout_s, lost)
        for i in range(n):
            if k < len(waypoints[i]):
                reached[i].append(ok[i])
        seg_durations.append(max(per))
        prev = targets
    final_error = []
    for log, w in zip(logs, waypoints, strict=True):
        p = log.latest()
        final_error.append(math.nan if p is None else float(np.linalg.norm(p - w[-1])))
    if options.land:
        land_all(scfs, lost, options)
    return (tuple(tuple(r) for r in reached), tuple(final_error), tuple(seg_durations))


def land_all(scfs: list[BoundedLink], lost, options: FlightOptions) -> None:
    """Land every drone (``land_duration_s``), stop its high-level commander and wait until
    no supervisor reports "flying" (:func:`wait_landed`)."""
    for scf in scfs:
        scf.cf.high_level_commander.land(0.0, options.land_duration_s)
    sleep_bounded(options.land_duration_s + options.settle_s, lost)
    for scf in scfs:
        scf.cf.high_level_commander.stop()
    wait_landed(scfs, lost, options.landed_timeout_s)


def run_connected(
    uris: list[str],
    options: FlightOptions,
    fly: Callable[[list[BoundedLink], list[PositionLog], list[threading.Event], Any], T],
    prepare: Callable[[list[BoundedLink]], Any] | None = None,
) -> tuple[tuple[DroneTrajectory, ...], T]:
    """Connect every drone, wait for its parameters, check it is not locked, run
    ``prepare(links)`` (an upload, say), start the position logs and ``fly(links, logs,
    lost, prepared)``; on an error or Ctrl-C land the reachable drones; always stop the logs
    and close the links.

    Returns
    -------
    tuple
        The logged trajectories (in ``uris`` order) and what ``fly`` returned.
    """
    LogConfig = import_cflib()[2]
    scfs = connect_all(
        uris,
        cache_dir=options.cache_dir,
        connect_timeout_s=options.connect_timeout_s,
        params_timeout_s=options.params_timeout_s,
    )
    logs = [PositionLog() for _ in uris]
    lost = [scf.lost for scf in scfs]
    configs: list[Any] = []
    try:
        for scf in scfs:
            scf.wait_for_params()
        check_unlocked(uris, scfs)
        prepared = prepare(scfs) if prepare is not None else None
        start_logs(scfs, logs, LogConfig, options.log_period_ms, configs)
        out = fly(scfs, logs, lost, prepared)
    except BaseException as exc:
        land_after_failure(scfs, options, interrupted=isinstance(exc, KeyboardInterrupt))
        raise
    finally:
        interrupted = isinstance(sys.exc_info()[1], KeyboardInterrupt)
        stop_logs(configs)
        close_all(scfs, INTERRUPT_CLOSE_S if interrupted else CLOSE_S)
    return tuple(log.trajectory(u) for log, u in zip(logs, uris, strict=True)), out
