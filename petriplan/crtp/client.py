"""Fly planned waypoints on Crazyflies (simulated or real) through the unmodified cflib.

This is the only module of :mod:`petriplan.crtp` that uses cflib, and it imports it lazily,
inside the functions: the server side never needs it.  Every wait is bounded: cflib's
``SyncCrazyflie.open_link`` waits forever for a silent peer, so :func:`sync_crazyflie`
returns a ``SyncCrazyflie`` subclass whose ``open_link``, ``wait_for_params`` and
``close_link`` give up after a timeout with
:class:`~petriplan.crtp.errors.LinkTimeoutError`.

:func:`fly_waypoints` is the mission executor::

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
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import math
import sys
import threading
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from petriplan.crtp.errors import FlightError, LinkTimeoutError
from petriplan.errors import InputError, OptionalDependencyError

__all__ = [
    "FlightOptions",
    "DroneTrajectory",
    "FlightResult",
    "fly_waypoints",
    "fly_trajectories",
    "upload_trajectory",
    "sync_crazyflie",
    "minimum_separation_m",
    "cflib_output_captured",
]

_LOG_VARIABLES = ("stateEstimate.x", "stateEstimate.y", "stateEstimate.z")


def _import_cflib():
    try:
        import cflib.crtp
        from cflib.crazyflie import Crazyflie
        from cflib.crazyflie.log import LogConfig
        from cflib.crazyflie.swarm import Swarm
        from cflib.crazyflie.syncCrazyflie import SyncCrazyflie
    except ImportError as exc:
        raise OptionalDependencyError(
            "cflib", "flying Crazyflies through CRTP", extra="crazyflie"
        ) from exc
    return cflib.crtp, Crazyflie, LogConfig, Swarm, SyncCrazyflie


def link_failure_reason(message: str) -> str:
    """The one line that says why in a cflib link-error message (cflib appends the receive
    thread's whole traceback): ``"[Errno 111] Connection refused"``."""
    lines = [ln.strip() for ln in str(message).splitlines() if ln.strip()]
    for ln in lines:
        if ln.startswith("Exception:"):
            return ln[len("Exception:") :].strip() or lines[0]
    return lines[0] if lines else "unknown error"


@contextlib.contextmanager
def cflib_output_captured() -> Iterator[list[str]]:
    """Keep cflib's own output off the terminal for the duration, and yield the list that
    collects it instead (one string per message).

    cflib reports a refused or lost link as a ``logging`` warning carrying the receive
    thread's traceback, which Python's last-resort handler prints to stderr; petriplan turns
    the same event into one :class:`~petriplan.crtp.errors.FlightError`.  Inside this block
    the ``cflib`` logger does not propagate (its records are collected), and exceptions that
    escape a thread (``threading.excepthook``) are collected rather than printed.  Both are
    restored on exit.  Meant for a command-line run, which owns the process.
    """
    captured: list[str] = []

    class _Collect(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            with contextlib.suppress(Exception):
                captured.append(f"{record.name}: {record.levelname}: {record.getMessage()}")

    def _thread_hook(hook_args) -> None:
        name = getattr(hook_args.thread, "name", "?")
        captured.append(f"thread {name}: {hook_args.exc_type.__name__}: {hook_args.exc_value}")

    cflib_logger = logging.getLogger("cflib")
    handler = _Collect()
    old_propagate = cflib_logger.propagate
    old_hook = threading.excepthook
    cflib_logger.addHandler(handler)
    cflib_logger.propagate = False
    threading.excepthook = _thread_hook
    try:
        yield captured
    finally:
        threading.excepthook = old_hook
        cflib_logger.propagate = old_propagate
        cflib_logger.removeHandler(handler)


class BoundedLink:
    """The bounded waits of a ``SyncCrazyflie`` (own events and callbacks on ``cf``), mixed
    in before cflib's class by :func:`_bounded_class`; it relies on the base class only for
    ``cf``, so ``SyncLogger``, ``MotionCommander`` and ``Swarm`` accept the result."""

    cf: Any  # cflib's Crazyflie, set by SyncCrazyflie.__init__

    def _bound(
        self,
        link_uri: str,
        cf: Any,
        connect_timeout_s: float,
        params_timeout_s: float,
        close_timeout_s: float,
    ) -> None:
        self._uri = link_uri
        self._connect_timeout_s = connect_timeout_s
        self._params_timeout_s = params_timeout_s
        self._close_timeout_s = close_timeout_s
        self._connected_ev = threading.Event()
        self._failed_ev = threading.Event()
        self._params_ev = threading.Event()
        self._closed_ev = threading.Event()
        self._open = False
        self._failure = ""
        self._cancelled = False
        self.lost = threading.Event()
        cf.connected.add_callback(self._on_connected)
        cf.connection_failed.add_callback(self._on_failed)
        cf.fully_connected.add_callback(self._on_params)
        cf.disconnected.add_callback(self._on_disconnected)
        cf.connection_lost.add_callback(self._on_lost)

    def _on_connected(self, uri: str) -> None:
        self._open = True
        self._connected_ev.set()

    def _on_failed(self, uri: str, msg: str) -> None:
        self._failure = link_failure_reason(msg)
        self._failed_ev.set()
        self._connected_ev.set()

    def _on_params(self, uri: str) -> None:
        self._params_ev.set()

    def _on_disconnected(self, uri: str) -> None:
        self._open = False
        self._closed_ev.set()

    def _on_lost(self, uri: str, msg: str) -> None:
        self._failure = link_failure_reason(msg)
        self.lost.set()

    def cancel(self) -> None:
        """Wake a waiting :meth:`open_link` or :meth:`wait_for_params` in another thread
        (Ctrl-C in the main thread): it closes the link and raises at once."""
        self._cancelled = True
        self._connected_ev.set()
        self._params_ev.set()

    def open_link(self) -> None:
        """Connect; :class:`LinkTimeoutError` or :class:`FlightError` instead of hanging."""
        if self._open:
            raise FlightError(f"{self._uri}: link already open")
        for ev in (
            self._connected_ev,
            self._failed_ev,
            self._params_ev,
            self._closed_ev,
            self.lost,
        ):
            ev.clear()
        self._cancelled = False
        self.cf.open_link(self._uri)
        if not self._connected_ev.wait(self._connect_timeout_s):
            self.cf.close_link()
            raise LinkTimeoutError(
                f"{self._uri}: no connection within "
                f"{self._connect_timeout_s:g} s (is a drone served "
                "there?)"
            )
        if self._cancelled:  # close in the background: cflib's close waits up to 1 s
            self._open = False
            threading.Thread(
                target=self.cf.close_link, daemon=True, name="petriplan-cancel-link"
            ).start()
            raise FlightError(f"{self._uri}: connection cancelled")
        if self._failed_ev.is_set() and not self._open:
            self.cf.close_link()
            raise FlightError(
                f"{self._uri}: connection failed: {self._failure} (is a drone served there?)"
            )

    def wait_for_params(self, timeout_s: float | None = None) -> None:
        """Wait for the parameter values (at most ``timeout_s``, default the bound's)."""
        t = self._params_timeout_s if timeout_s is None else timeout_s
        if not self._params_ev.wait(t):
            raise LinkTimeoutError(f"{self._uri}: parameter values not received within {t:g} s")
        if self._cancelled:
            raise FlightError(f"{self._uri}: cancelled")

    def is_link_open(self) -> bool:
        return self._open

    def is_params_updated(self) -> bool:
        return self._params_ev.is_set()

    def close_link(self) -> None:
        if self._open:
            self._closed_ev.clear()
            self.cf.close_link()
            self._closed_ev.wait(self._close_timeout_s)
        self._open = False


def _bounded_class(sync_crazyflie: Any) -> Any:
    """cflib's ``SyncCrazyflie`` class with the waits of :class:`BoundedLink`."""

    class BoundedSyncCrazyflie(BoundedLink, sync_crazyflie):
        def __init__(
            self,
            link_uri: str,
            cf: Any,
            *,
            connect_timeout_s: float,
            params_timeout_s: float,
            close_timeout_s: float = 5.0,
        ) -> None:
            sync_crazyflie.__init__(self, link_uri, cf=cf)
            self._bound(link_uri, cf, connect_timeout_s, params_timeout_s, close_timeout_s)

    return BoundedSyncCrazyflie


def sync_crazyflie(
    uri: str,
    *,
    cache_dir: str | None = None,
    connect_timeout_s: float = 10.0,
    params_timeout_s: float = 10.0,
) -> Any:
    """A cflib ``SyncCrazyflie`` for ``uri`` whose waits are bounded.

    Use it as a context manager; ``open_link`` raises instead of hanging.

    Parameters
    ----------
    uri : str
        The link URI.
    cache_dir : str, optional
        Where to cache the TOCs (cflib's ``rw_cache``).
    connect_timeout_s, params_timeout_s : float
        Longest waits for the connection and for the parameter values.

    Returns
    -------
    SyncCrazyflie
        A subclass of cflib's, with the waits of :class:`BoundedLink`.

    Raises
    ------
    OptionalDependencyError
        Without cflib.
    """
    crtp, Crazyflie, _, _, SyncCrazyflie = _import_cflib()
    crtp.init_drivers()
    cls = _bounded_class(SyncCrazyflie)
    return cls(
        uri,
        Crazyflie(rw_cache=cache_dir),
        connect_timeout_s=connect_timeout_s,
        params_timeout_s=params_timeout_s,
    )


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
    flight (host clock, 50 ms grid; ``inf`` for one drone)."""

    trajectories: tuple[DroneTrajectory, ...]
    reached: tuple[tuple[bool, ...], ...]
    final_error_m: tuple[float, ...]
    segment_durations_s: tuple[float, ...]
    min_separation_m: float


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


class _PositionLog:
    """Thread-safe accumulator of one drone's log samples."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._rows: list[tuple[float, float, float, float, float]] = []

    def add(self, timestamp_ms, data, _block) -> None:
        row = (
            timestamp_ms / 1000.0,
            time.monotonic(),
            data[_LOG_VARIABLES[0]],
            data[_LOG_VARIABLES[1]],
            data[_LOG_VARIABLES[2]],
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


def _sleep_bounded(duration_s: float, lost: Sequence[threading.Event]) -> None:
    """Sleep ``duration_s``, waking early (and raising) if a link is lost."""
    end = time.monotonic() + duration_s
    while True:
        if any(ev.is_set() for ev in lost):
            raise FlightError("a Crazyflie link was lost during the flight")
        left = end - time.monotonic()
        if left <= 0:
            return
        time.sleep(min(left, 0.05))


def _wait_reached(logs, targets, tolerance_m, timeout_s, lost) -> list[bool]:
    end = time.monotonic() + timeout_s
    while True:
        ok = []
        for log, target in zip(logs, targets, strict=True):
            p = log.latest()
            ok.append(p is not None and float(np.linalg.norm(p - target)) <= tolerance_m)
        if all(ok) or time.monotonic() >= end:
            return ok
        _sleep_bounded(min(0.05, max(0.0, end - time.monotonic())), lost)


def _wait_landed(scfs, lost, timeout_s: float) -> None:
    """Wait until no supervisor reports "flying" (motors idle for its 2 s hysteresis).

    Closing a cflib link sends a zero setpoint at the low-level priority, after which no
    setpoint arrives; a supervisor that still counts the drone as flying would then level out
    and, 2 s later, lock the drone (as the firmware does).  Waiting here avoids that."""
    end = time.monotonic() + timeout_s
    for scf in scfs:
        supervisor = getattr(scf.cf, "supervisor", None)
        while time.monotonic() < end:
            if supervisor is None:
                _sleep_bounded(max(0.0, min(2.5, end - time.monotonic())), lost)
                break
            if not (supervisor.read_bitfield() >> 4) & 1:
                break
            _sleep_bounded(0.1, lost)


#: How long an interrupted run waits for the links to close (cflib's UDP receive threads stop
#: within their 1 s socket timeout; they are daemon threads, so the process need not wait).
_INTERRUPT_CLOSE_S = 0.3
_CLOSE_S = 6.0  # otherwise: each link's own close timeout (5 s), all links at once


def _close_all(scfs, timeout_s: float) -> None:
    """Close every link at once and wait at most ``timeout_s`` in all.  cflib's
    ``Swarm.close_links`` closes one link after the other, each waiting up to a second for
    its receive thread."""

    def close(scf) -> None:
        with contextlib.suppress(Exception):  # a link that is already gone
            scf.close_link()

    threads = [
        threading.Thread(target=close, args=(scf,), daemon=True, name=f"petriplan-close-{i}")
        for i, scf in enumerate(scfs)
    ]
    for t in threads:
        t.start()
    end = time.monotonic() + timeout_s
    for t in threads:
        t.join(max(0.0, end - time.monotonic()))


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
    opts = _flight_options(options, option_overrides)
    if (
        isinstance(speed_mps, bool)
        or not isinstance(speed_mps, (int, float))
        or not (math.isfinite(speed_mps) and speed_mps > 0)
    ):
        raise InputError(f"must be a positive speed, got {speed_mps!r}", field="speed_mps")
    waypoints = _check_waypoints(uris, waypoints_per_drone)
    uris = list(uris)
    LogConfig = _import_cflib()[2]
    scfs = _connect(uris, opts)
    logs = [_PositionLog() for _ in uris]
    lost = [scf.lost for scf in scfs]
    configs: list[Any] = []
    try:
        for scf in scfs:
            scf.wait_for_params()
        _check_unlocked(uris, scfs)
        _start_logs(scfs, logs, LogConfig, opts.log_period_ms, configs)
        reached, final_error, durations = _fly(scfs, logs, lost, waypoints, float(speed_mps), opts)
    except BaseException as exc:
        _land_after_failure(scfs, opts, interrupted=isinstance(exc, KeyboardInterrupt))
        raise
    finally:
        interrupted = isinstance(sys.exc_info()[1], KeyboardInterrupt)
        _stop_logs(configs)
        _close_all(scfs, _INTERRUPT_CLOSE_S if interrupted else _CLOSE_S)
    trajectories = tuple(log.trajectory(u) for log, u in zip(logs, uris, strict=True))
    return FlightResult(
        trajectories, reached, final_error, durations, minimum_separation_m(trajectories)
    )


def _flight_options(options: FlightOptions | None, overrides: dict[str, Any]) -> FlightOptions:
    if options is None:
        return FlightOptions(**overrides)
    return dataclasses.replace(options, **overrides) if overrides else options


def _connect(uris: list[str], options: FlightOptions) -> list[BoundedLink]:
    """Open every link in parallel (cflib ``Swarm`` with a bounded factory)."""
    crtp, Crazyflie, _, Swarm, SyncCrazyflie = _import_cflib()
    crtp.init_drivers()
    bounded = _bounded_class(SyncCrazyflie)
    made: dict[str, BoundedLink] = {}

    class _Factory:
        def construct(self, uri: str) -> BoundedLink:
            made[uri] = scf = bounded(
                uri,
                Crazyflie(rw_cache=options.cache_dir),
                connect_timeout_s=options.connect_timeout_s,
                params_timeout_s=options.params_timeout_s,
            )
            return scf

    swarm = Swarm(uris, factory=_Factory())
    scfs = [made[u] for u in uris]
    try:
        swarm.open_links()
    except Exception as exc:  # Swarm wraps the first thread's error in a bare Exception
        cause = exc.__cause__ or exc
        if isinstance(cause, (LinkTimeoutError, FlightError)):
            raise cause from None
        raise FlightError(f"could not connect: {cause}") from exc
    except BaseException:  # Ctrl-C while connecting: wake the connecting threads, close
        for scf in scfs:
            scf.cancel()
        _close_all(scfs, _INTERRUPT_CLOSE_S)
        raise
    return scfs


def _check_unlocked(uris: list[str], scfs: list[BoundedLink]) -> None:
    for uri, scf in zip(uris, scfs, strict=True):
        supervisor = getattr(scf.cf, "supervisor", None)
        if supervisor is not None and supervisor.is_locked:
            raise FlightError(f"{uri} is locked by its supervisor (it needs a reboot)")


def _start_logs(
    scfs: list[BoundedLink],
    logs: list[_PositionLog],
    LogConfig: Any,
    period_ms: int,
    configs: list[Any],
) -> None:
    """Start one position log block per drone, each appended to ``configs`` once started
    (cflib ``LogConfig`` objects, for :func:`_stop_logs`)."""
    for scf, log in zip(scfs, logs, strict=True):
        lc = LogConfig(name="petriplan-position", period_in_ms=period_ms)
        for name in _LOG_VARIABLES:
            lc.add_variable(name, "float")
        scf.cf.log.add_config(lc)
        lc.data_received_cb.add_callback(log.add)
        lc.start()
        configs.append(lc)


def _land_after_failure(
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


def _stop_logs(configs: list[Any]) -> None:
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
        _sleep_bounded(0.02, lost)
    _sleep_bounded(0.1, lost)  # the high-level commander takes over at its next step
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
    _sleep_bounded(takeoff_s + options.settle_s, lost)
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
        _sleep_bounded(max(per) + options.settle_s, lost)
        ok = _wait_reached(logs, targets, options.tolerance_m, options.settle_timeout_s, lost)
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
        for scf in scfs:
            scf.cf.high_level_commander.land(0.0, options.land_duration_s)
        _sleep_bounded(options.land_duration_s + options.settle_s, lost)
        for scf in scfs:
            scf.cf.high_level_commander.stop()
        _wait_landed(scfs, lost, options.landed_timeout_s)
    return (tuple(tuple(r) for r in reached), tuple(final_error), tuple(seg_durations))


# -- uploaded trajectories ----------------------------------------------------------------
#: bytes of one poly4d piece in the trajectory memory, and that memory's size
_POLY4D_BYTES, _TRAJECTORY_MEMORY_BYTES = 132, 4096


def _check_pieces(uris: Sequence[str], pieces_per_drone) -> list[list[tuple[float, np.ndarray]]]:
    if isinstance(uris, str) or len(uris) == 0 or len(set(uris)) != len(uris):
        raise InputError("give a non-empty list of distinct URIs", field="uris")
    if len(pieces_per_drone) != len(uris):
        raise InputError(
            f"{len(pieces_per_drone)} trajectories for {len(uris)} drones", field="pieces"
        )
    out = []
    for i, pieces in enumerate(pieces_per_drone):
        checked = [(float(d), np.asarray(c, dtype=float)) for d, c in pieces]
        if not checked or any(
            c.shape != (4, 8) or not np.all(np.isfinite(c)) or not (math.isfinite(d) and d > 0)
            for d, c in checked
        ):
            raise InputError(
                "must be a non-empty list of (duration > 0, (4, 8) finite coefficients)",
                field=f"pieces[{i}]",
            )
        if len(checked) * _POLY4D_BYTES > _TRAJECTORY_MEMORY_BYTES:
            raise InputError(
                f"{len(checked)} pieces do not fit the 4 KiB trajectory memory (at most "
                f"{_TRAJECTORY_MEMORY_BYTES // _POLY4D_BYTES})",
                field=f"pieces[{i}]",
            )
        if checked[0][1][2, 0] <= 0:
            raise InputError("a trajectory must start above the floor", field=f"pieces[{i}]")
        out.append(checked)
    return out


def upload_trajectory(
    cf: Any,
    pieces: Sequence[tuple[float, Any]],
    *,
    trajectory_id: int = 1,
    offset_bytes: int = 0,
    timeout_s: float = 10.0,
) -> float:
    """Write poly4d ``pieces`` into a Crazyflie's trajectory memory with cflib's
    ``TrajectoryMemory`` and define ``trajectory_id`` on them (as cflib's
    ``autonomous_sequence_high_level.py`` does).

    Parameters
    ----------
    cf : cflib Crazyflie
        A connected Crazyflie (``scf.cf``).
    pieces : sequence of (float, array_like)
        ``(duration_s, coeffs)`` with ``coeffs (4, 8)``: x, y, z, yaw polynomials in ascending
        powers of t [s].
    trajectory_id, offset_bytes : int
        Where the trajectory goes.
    timeout_s : float
        Longest wait for the upload.

    Returns
    -------
    float
        The trajectory's duration [s].

    Raises
    ------
    FlightError
        Without a trajectory memory, or if the upload fails or times out.
    """
    from cflib.crazyflie.mem import MemoryElement, Poly4D

    mems = cf.mem.get_mems(MemoryElement.TYPE_TRAJ)
    if not mems:
        raise FlightError("the Crazyflie lists no trajectory memory")
    mem = mems[0]
    mem.trajectory = [
        Poly4D(float(d), *(Poly4D.Poly([float(v) for v in np.asarray(c)[a]]) for a in range(4)))
        for d, c in pieces
    ]
    done = threading.Event()
    result: list[bool] = []

    def finished(ok: bool) -> None:
        result.append(ok)
        done.set()

    mem.write_data(
        lambda *_: finished(True),
        write_failed_cb=lambda *_: finished(False),
        start_addr=offset_bytes,
    )
    if not done.wait(timeout_s) or not result[0]:
        raise FlightError(f"trajectory upload failed ({'timed out' if not result else 'refused'})")
    cf.high_level_commander.define_trajectory(trajectory_id, offset_bytes, len(pieces))
    return float(sum(float(d) for d, _ in pieces))


def fly_trajectories(
    uris: Sequence[str],
    pieces_per_drone: Sequence[Sequence[tuple[float, Any]]],
    *,
    options: FlightOptions | None = None,
    **option_overrides: Any,
) -> FlightResult:
    """Upload one poly4d trajectory per drone, take off to its start, start all of them at
    once and log the flight through CRTP.

    Each drone's trajectory goes through cflib's memory API (:func:`upload_trajectory`, id
    1); after the take-off straight up to each trajectory's start, every drone gets
    ``start_trajectory(1)`` (group mask 0: all) in one tight loop, then the drones fly on
    their own; after the longest trajectory (plus ``settle_s``) they land.

    Parameters
    ----------
    uris : sequence of str
        One distinct link URI per drone.
    pieces_per_drone : sequence
        Per drone, ``(duration_s, coeffs (4, 8))`` pieces in absolute world coordinates
        (at most 31: the 4 KiB memory); the drone must start below the first piece's start.
    options : FlightOptions, optional
        As for :func:`fly_waypoints` (``min_segment_s`` and ``synchronize`` unused).

    Returns
    -------
    FlightResult
        ``reached[i]``: one flag, drone i within ``tolerance_m`` of its end;
        ``segment_durations_s``: the longest trajectory's duration.

    Raises
    ------
    InputError, LinkTimeoutError, FlightError, OptionalDependencyError
        As :func:`fly_waypoints`.
    """
    opts = _flight_options(options, option_overrides)
    pieces = _check_pieces(uris, pieces_per_drone)
    uris = list(uris)
    LogConfig = _import_cflib()[2]
    scfs = _connect(uris, opts)
    logs = [_PositionLog() for _ in uris]
    lost = [scf.lost for scf in scfs]
    configs: list[Any] = []
    try:
        for scf in scfs:
            scf.wait_for_params()
        _check_unlocked(uris, scfs)
        durations = [upload_trajectory(scf.cf, p) for scf, p in zip(scfs, pieces, strict=True)]
        _start_logs(scfs, logs, LogConfig, opts.log_period_ms, configs)
        reached, final_error = _fly_uploaded(scfs, logs, lost, pieces, max(durations), opts)
    except BaseException as exc:
        _land_after_failure(scfs, opts, interrupted=isinstance(exc, KeyboardInterrupt))
        raise
    finally:
        interrupted = isinstance(sys.exc_info()[1], KeyboardInterrupt)
        _stop_logs(configs)
        _close_all(scfs, _INTERRUPT_CLOSE_S if interrupted else _CLOSE_S)
    trajectories = tuple(log.trajectory(u) for log, u in zip(logs, uris, strict=True))
    return FlightResult(
        trajectories, reached, final_error, (max(durations),), minimum_separation_m(trajectories)
    )


def _fly_uploaded(scfs, logs, lost, pieces, duration_s: float, options: FlightOptions):
    for scf in scfs:
        scf.cf.commander.send_notify_setpoint_stop()
    end = time.monotonic() + options.params_timeout_s
    while any(log.latest() is None for log in logs):
        if time.monotonic() > end:
            raise FlightError("no position received from a drone's log block in time")
        _sleep_bounded(0.02, lost)
    _sleep_bounded(0.1, lost)
    starts = [p[0][1][:3, 0] for p in pieces]
    ends = [_piece_end(p[-1]) for p in pieces]
    floor = [log.latest() for log in logs]
    takeoff_s = max(
        max(1.0, (s[2] - f[2]) / options.takeoff_speed_mps)
        for s, f in zip(starts, floor, strict=True)
    )
    for scf, s in zip(scfs, starts, strict=True):
        scf.cf.high_level_commander.takeoff(float(s[2]), takeoff_s)
    _sleep_bounded(takeoff_s + options.settle_s, lost)
    started = [log.latest_time_s() for log in logs]
    for scf in scfs:  # as close to one broadcast as a unicast link gets
        scf.cf.high_level_commander.start_trajectory(1, 1.0, relative_position=False)
    _sleep_bounded(duration_s, lost)
    # a loaded simulation may trail the wall clock: wait for the drones' own time
    end = time.monotonic() + duration_s + options.settle_timeout_s
    while time.monotonic() < end and any(
        log.latest_time_s() < t0 + duration_s for log, t0 in zip(logs, started, strict=True)
    ):
        _sleep_bounded(0.05, lost)
    _sleep_bounded(options.settle_s, lost)
    ok = _wait_reached(logs, ends, options.tolerance_m, options.settle_timeout_s, lost)
    final_error = []
    for log, e in zip(logs, ends, strict=True):
        p = log.latest()
        final_error.append(math.nan if p is None else float(np.linalg.norm(p - e)))
    if options.land:
        for scf in scfs:
            scf.cf.high_level_commander.land(0.0, options.land_duration_s)
        _sleep_bounded(options.land_duration_s + options.settle_s, lost)
        for scf in scfs:
            scf.cf.high_level_commander.stop()
        _wait_landed(scfs, lost, options.landed_timeout_s)
    return tuple((r,) for r in ok), tuple(final_error)


def _piece_end(piece: tuple[float, np.ndarray]) -> np.ndarray:
    duration, coeffs = piece
    return coeffs[:3] @ (duration ** np.arange(8))
