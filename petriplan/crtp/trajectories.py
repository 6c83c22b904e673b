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
from dataclasses import dataclass
from typing import Any

import numpy as np

from petriplan.crtp.broadcast import Broadcaster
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
from petriplan.crtp.trajectory_codec import (
    MAX_POLY4D_PIECES,
    POLY4D_BYTES,
    TRAJECTORY_MEMORY_BYTES,
    encode_compressed,
    poly4d_bytes,
)
from petriplan.errors import InputError

__all__ = ["upload_trajectory", "fly_trajectories"]


def _checked_pieces(pieces, field: str) -> list[tuple[float, np.ndarray]]:
    checked = [(float(d), np.asarray(c, dtype=float)) for d, c in pieces]
    if not checked or any(
        c.shape != (4, 8) or not np.all(np.isfinite(c)) or not (math.isfinite(d) and d > 0)
        for d, c in checked
    ):
        raise InputError(
            "must be a non-empty list of (duration > 0, (4, 8) finite coefficients)", field=field
        )
    return checked


def _memory_image(
    pieces: list[tuple[float, np.ndarray]], who: str, field: str, room: int
) -> bytes | None:
    """None when the pieces fit ``room`` bytes as poly4d, else their compressed form (if
    that fits; InputError naming ``who`` and the limits otherwise)."""
    if poly4d_bytes(len(pieces)) <= room:
        return None
    data = encode_compressed(pieces)
    if len(data) > room:
        raise InputError(
            f"{who}: its trajectory of {len(pieces)} pieces fits the {room}-byte trajectory "
            f"memory neither as poly4d (at most {room // POLY4D_BYTES} pieces, "
            f"{MAX_POLY4D_PIECES} in all) nor compressed ({len(data)} bytes)",
            field=field,
        )
    return data


@dataclass(frozen=True)
class _Upload:
    """One drone's trajectory: its pieces and, when they only fit compressed, the bytes."""

    pieces: list[tuple[float, np.ndarray]]
    compressed: bytes | None


def _check_uploads(uris: Sequence[str], pieces_per_drone) -> list[_Upload]:
    if isinstance(uris, str) or len(uris) == 0 or len(set(uris)) != len(uris):
        raise InputError("give a non-empty list of distinct URIs", field="uris")
    if len(pieces_per_drone) != len(uris):
        raise InputError(
            f"{len(pieces_per_drone)} trajectories for {len(uris)} drones", field="pieces"
        )
    out = []
    for i, (uri, pieces) in enumerate(zip(uris, pieces_per_drone, strict=True)):
        field = f"pieces[{i}]"
        checked = _checked_pieces(pieces, field)
        if checked[0][1][2, 0] <= 0:
            raise InputError("a trajectory must start above the floor", field=field)
        image = _memory_image(checked, f"drone {i} ({uri})", field, TRAJECTORY_MEMORY_BYTES)
        out.append(_Upload(checked, image))
    return out


class _Packed:
    """A trajectory-memory element of cflib's ``TrajectoryMemory`` that packs to bytes
    encoded here (cflib's own ``CompressedSegment`` truncates millimetres and milliseconds
    instead of rounding them)."""

    def __init__(self, data: bytes) -> None:
        self._data = data

    def pack(self) -> bytes:
        return self._data


def upload_trajectory(
    cf: Any,
    pieces: Sequence[tuple[float, Any]],
    *,
    trajectory_id: int = 1,
    offset_bytes: int = 0,
    timeout_s: float = 10.0,
    compressed: bool | None = None,
) -> float:
    """Write ``pieces`` into a Crazyflie's trajectory memory with cflib's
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
    compressed : bool, optional
        Upload in the firmware's compressed format
        (:func:`~petriplan.crtp.trajectory_codec.encode_compressed`: millimetres and
        milliseconds) or as poly4d pieces; default: poly4d when the pieces fit the memory
        from ``offset_bytes`` (31 pieces from 0), compressed otherwise.

    Returns
    -------
    float
        The trajectory's duration [s].

    Raises
    ------
    InputError
        For malformed pieces, or pieces that fit the memory in neither format.
    FlightError
        Without a trajectory memory, or if the upload fails or times out.
    """
    from cflib.crazyflie.high_level_commander import HighLevelCommander
    from cflib.crazyflie.mem import MemoryElement, Poly4D

    checked = _checked_pieces(pieces, "pieces")
    room = TRAJECTORY_MEMORY_BYTES - offset_bytes
    data = _memory_image(checked, "the Crazyflie", "pieces", room)
    if compressed is not None:
        data = encode_compressed(checked) if compressed else None
        size = poly4d_bytes(len(checked)) if data is None else len(data)
        if size > room:
            raise InputError(
                f"{size} bytes do not fit the trajectory memory from offset {offset_bytes}",
                field="pieces",
            )
    mems = cf.mem.get_mems(MemoryElement.TYPE_TRAJ)
    if not mems:
        raise FlightError("the Crazyflie lists no trajectory memory")
    mem = mems[0]
    if data is not None:
        mem.trajectory = [_Packed(data)]
    else:
        mem.trajectory = [
            Poly4D(d, *(Poly4D.Poly([float(v) for v in c[a]]) for a in range(4)))
            for d, c in checked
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
    kind = (
        HighLevelCommander.TRAJECTORY_TYPE_POLY4D
        if data is None
        else HighLevelCommander.TRAJECTORY_TYPE_POLY4D_COMPRESSED
    )
    cf.high_level_commander.define_trajectory(trajectory_id, offset_bytes, len(checked), kind)
    return float(sum(d for d, _ in checked))


def fly_trajectories(
    uris: Sequence[str],
    pieces_per_drone: Sequence[Sequence[tuple[float, Any]]],
    *,
    broadcast_uri: str | None = None,
    options: FlightOptions | None = None,
    **option_overrides: Any,
) -> FlightResult:
    """Upload one trajectory per drone, take off to its start, start all of them at once
    and log the flight through CRTP.

    Each drone's trajectory goes through cflib's memory API (:func:`upload_trajectory`, id
    1: poly4d pieces, or compressed when more pieces than the memory holds as poly4d); after
    the take-off straight up to each trajectory's start, all drones are started: with
    ``broadcast_uri``, by one broadcast ``start_trajectory(1)`` (every drone in the same
    control step), else by one ``start_trajectory(1)`` per link in a tight loop (group
    mask 0: all); then the drones fly on their own; after the longest trajectory (plus
    ``settle_s``) they land.

    Parameters
    ----------
    uris : sequence of str
        One distinct link URI per drone.
    pieces_per_drone : sequence
        Per drone, ``(duration_s, coeffs (4, 8))`` pieces in absolute world coordinates
        (that fit the 4 KiB memory as poly4d, at most 31, or compressed); the drone must
        start below the first piece's start.
    broadcast_uri : str, optional
        The broadcast port of the server of all the drones
        (``CrazyflieServer.broadcast_uri``, see :mod:`petriplan.crtp.broadcast`).
    options : FlightOptions, optional
        As for :func:`fly_waypoints` (``min_segment_s`` and ``synchronize`` unused).

    Returns
    -------
    FlightResult
        ``reached[i]``: one flag, drone i within ``tolerance_m`` of its end;
        ``segment_durations_s``: the longest trajectory's duration;
        ``started_by_broadcast``: whether one broadcast started them; ``compressed``: which
        trajectories were uploaded compressed.

    Raises
    ------
    InputError
        For bad arguments, a malformed ``broadcast_uri``, or a trajectory that fits the
        memory in neither format (naming the drone), before anything connects.
    LinkTimeoutError, FlightError, OptionalDependencyError
        As :func:`fly_waypoints`.
    """
    opts = flight_options(options, option_overrides)
    if broadcast_uri is not None:
        with Broadcaster(broadcast_uri):  # a malformed address fails before connecting
            pass
    uploads = _check_uploads(uris, pieces_per_drone)
    pieces = [u.pieces for u in uploads]
    duration_s = max(sum(d for d, _ in p) for p in pieces)

    def upload(scfs: list[BoundedLink]) -> None:
        for scf, u in zip(scfs, uploads, strict=True):
            upload_trajectory(scf.cf, u.pieces, compressed=u.compressed is not None)

    trajectories, (reached, final_error) = run_connected(
        list(uris),
        opts,
        lambda scfs, logs, lost, _: _fly_uploaded(
            scfs, logs, lost, pieces, duration_s, opts, broadcast_uri
        ),
        upload,
    )
    return FlightResult(
        trajectories,
        reached,
        final_error,
        (duration_s,),
        minimum_separation_m(trajectories),
        started_by_broadcast=broadcast_uri is not None,
        compressed=tuple(u.compressed is not None for u in uploads),
    )


def _fly_uploaded(
    scfs, logs, lost, pieces, duration_s: float, options: FlightOptions, broadcast_uri
):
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
    if broadcast_uri is not None:  # every drone starts in the same control step
        with Broadcaster(broadcast_uri) as bc:
            bc.start_trajectory(1, time_scale=1.0, relative_position=False)
    else:
        for scf in scfs:  # as close to one broadcast as unicast links get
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
