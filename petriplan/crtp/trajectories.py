"""Fly uploaded trajectories: one poly4d trajectory per drone through cflib's memory API.

:func:`upload_trajectory` writes ``(duration, coeffs (4, 8))`` pieces into a Crazyflie's
trajectory memory with cflib's ``TrajectoryMemory`` and defines a trajectory on them;
:func:`fly_trajectories` uploads one per drone, takes off to the starts, starts them all and
logs the flight (split from ``client.py``, which re-exports both).
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from petriplan.crtp.cflib_link import BoundedLink
from petriplan.crtp.errors import FlightError
from petriplan.crtp.flight import (
    FlightOptions,
    FlightResult,
    flight_options,
    land_all,
    minimum_separation_m,
    run_connected,
    sleep_bounded,
    wait_reached,
)
from petriplan.errors import InputError

__all__ = ["upload_trajectory", "fly_trajectories"]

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
    opts = flight_options(options, option_overrides)
    pieces = _check_pieces(uris, pieces_per_drone)
    duration_s = max(sum(d for d, _ in p) for p in pieces)

    def upload(scfs: list[BoundedLink]) -> None:
        for scf, p in zip(scfs, pieces, strict=True):
            upload_trajectory(scf.cf, p)

    trajectories, (reached, final_error) = run_connected(
        list(uris),
        opts,
        lambda scfs, logs, lost, _: _fly_uploaded(scfs, logs, lost, pieces, duration_s, opts),
        upload,
    )
    return FlightResult(
        trajectories, reached, final_error, (duration_s,), minimum_separation_m(trajectories)
    )


def _fly_uploaded(scfs, logs, lost, pieces, duration_s: float, options: FlightOptions):
    for scf in scfs:
        scf.cf.commander.send_notify_setpoint_stop()
    end = time.monotonic() + options.params_timeout_s
    while any(log.latest() is None for log in logs):
        if time.monotonic() > end:
            raise FlightError("no position received from a drone's log block in time")
        sleep_bounded(0.02, lost)
    sleep_bounded(0.1, lost)
    starts = [p[0][1][:3, 0] for p in pieces]
    ends = [_piece_end(p[-1]) for p in pieces]
    floor = [log.latest() for log in logs]
    takeoff_s = max(
        max(1.0, (s[2] - f[2]) / options.takeoff_speed_mps)
        for s, f in zip(starts, floor, strict=True)
    )
    for scf, s in zip(scfs, starts, strict=True):
        scf.cf.high_level_commander.takeoff(float(s[2]), takeoff_s)
    sleep_bounded(takeoff_s + options.settle_s, lost)
    started = [log.latest_time_s() for log in logs]
    for scf in scfs:  # as close to one broadcast as a unicast link gets
        scf.cf.high_level_commander.start_trajectory(1, 1.0, relative_position=False)
    sleep_bounded(duration_s, lost)
    # a loaded simulation may trail the wall clock: wait for the drones' own time
    end = time.monotonic() + duration_s + options.settle_timeout_s
    while time.monotonic() < end and any(
        log.latest_time_s() < t0 + duration_s for log, t0 in zip(logs, started, strict=True)
    ):
        sleep_bounded(0.05, lost)
    sleep_bounded(options.settle_s, lost)
    ok = wait_reached(logs, ends, options.tolerance_m, options.settle_timeout_s, lost)
    final_error = []
    for log, e in zip(logs, ends, strict=True):
        p = log.latest()
        final_error.append(math.nan if p is None else float(np.linalg.norm(p - e)))
    if options.land:
        land_all(scfs, lost, options)
    return tuple((r,) for r in ok), tuple(final_error)


def _piece_end(piece: tuple[float, np.ndarray]) -> np.ndarray:
    duration, coeffs = piece
    return coeffs[:3] @ (duration ** np.arange(8))
