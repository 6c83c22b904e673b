"""Trajectories uploaded from the real cflib and flown by the high-level commander.

cflib's own figure-8 (``autonomous_sequence_high_level.py``, the numbers in
tests/data/cflib_figure8.csv) and its compressed variant
(``autonomous_sequence_high_level_compressed.py``) are uploaded with ``TrajectoryMemory``,
defined and started with ``start_trajectory`` (time scale, relative position and yaw,
reversed).  The logged setpoint (``ctrltarget.*``) must be the polynomial, evaluated here
independently (numpy ``polyval`` and de Casteljau's Bézier), and the logged position must
follow it.  The server does not run in real time: the test advances the simulation in short
steps and waits (bounded) for cflib to receive each step's log samples.
"""

from __future__ import annotations

import errno
import math
import threading
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.high_level_commander import HighLevelCommander  # noqa: E402
from cflib.crazyflie.log import LogConfig  # noqa: E402
from cflib.crazyflie.mem import (  # noqa: E402
    CompressedSegment,
    CompressedStart,
    MemoryElement,
    Poly4D,
)
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402
from cflib_support import run_bounded  # noqa: E402

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402

pytestmark = pytest.mark.timeout(180)

FIGURE8 = np.loadtxt(
    Path(__file__).resolve().parent / "data" / "cflib_figure8.csv", delimiter=",", comments="#"
)
A, B, C = 0.9, 0.5, 0.5  # the compressed example's figure
COMPRESSED = [  # duration, x control points, y control points (z, yaw constant)
    (2.0, [0.0, 1.0, 1.0], [0.0, A, 0.0]),
    (2.0, [1.0, B, 0.0], [-A, -C, 0.0]),
    (2.0, [-B, -1.0, -1.0], [C, A, 0.0]),
    (2.0, [-1.0, 0.0, 0.0], [-A, 0.0, 0.0]),
]
NAMES = ("stateEstimate.x", "stateEstimate.y", "stateEstimate.z")
TARGETS = ("ctrltarget.x", "ctrltarget.y", "ctrltarget.z")


@pytest.fixture(scope="module", autouse=True)
def drivers():
    import cflib.crtp

    cflib.crtp.init_drivers()


class Flight:
    """A simulated drone (server not in real time) and a cflib link logging its position and
    setpoint every 10 ms."""

    def __init__(self, srv: CrazyflieServer, scf) -> None:
        self.srv, self.scf, self.cf = srv, scf, scf.cf
        self.rows: list[tuple[float, ...]] = []
        self._lock = threading.Lock()
        lc = LogConfig(name="traj", period_in_ms=10)
        for name in NAMES + TARGETS:
            lc.add_variable(name, "float")
        self.cf.log.add_config(lc)
        lc.data_received_cb.add_callback(self._add)
        lc.start()
        self.wait(lambda: lc.started, "the log block to start")
        self.fly(0.1)

    def _add(self, timestamp, data, _block) -> None:
        with self._lock:
            self.rows.append((timestamp / 1000.0, *(data[n] for n in NAMES + TARGETS)))

    def _last_t(self) -> float | None:
        with self._lock:
            return self.rows[-1][0] if self.rows else None

    def now_s(self) -> float:
        with self.srv.lock:
            return self.srv.vehicle(0).now_ms / 1000.0

    def wait(self, predicate, what: str, timeout_s: float = 5.0) -> None:
        end = time.monotonic() + timeout_s
        while not predicate():
            if time.monotonic() > end:
                pytest.fail(f"timed out waiting for {what}")
            time.sleep(0.002)

    def hl_state(self):
        with self.srv.lock:
            return self.srv.vehicle(0).high_level.planner.trajectory

    def command(self, send, changed) -> None:
        """Send a high-level command and wait until the drone took it."""
        before = self.hl_state()
        send()
        self.wait(lambda: changed(before, self.hl_state()), "the command to arrive")

    def fly(self, seconds: float) -> None:
        """Advance ``seconds`` in 50 ms steps, each until cflib has its log samples."""
        for _ in range(round(seconds / 0.05)):
            self.srv.advance(0.05)
            now = self.now_s()
            self.wait(lambda now=now: (self._last_t() or 0.0) >= now - 0.011, "log samples")

    def log(self, t0: float) -> np.ndarray:
        """Rows ``t - t0, x, y, z, target x, y, z`` from ``t0`` on."""
        with self._lock:
            a = np.array(self.rows)
        a = a[a[:, 0] >= t0]
        a[:, 0] -= t0
        return a


@contextmanager
def flight():
    srv = CrazyflieServer(ServerConfig(base_port=0, realtime=False)).start()
    scf = SyncCrazyflie(srv.uris[0], cf=Crazyflie(rw_cache=None))
    try:
        run_bounded(scf.open_link, 10.0, "open_link")
        run_bounded(scf.wait_for_params, 10.0, "wait_for_params")
        scf.cf.param.set_value("posCtlPid.zKi", 0.0)  # no take-off overshoot (docs/crtp.md)
        fl = Flight(srv, scf)
        yield fl
    finally:
        run_bounded(scf.close_link, 10.0, "close_link")
        srv.stop()


def take_off(fl: Flight, yaw: float = 0.0) -> None:
    hl = fl.cf.high_level_commander
    fl.command(lambda: hl.takeoff(1.0, 2.0, yaw=yaw), lambda a, b: b is not a)
    fl.fly(3.0)


def upload_figure8(cf) -> float:
    mem = cf.mem.get_mems(MemoryElement.TYPE_TRAJ)[0]
    mem.trajectory = [
        Poly4D(r[0], *(Poly4D.Poly(list(r[1 + 8 * k : 9 + 8 * k])) for k in range(4)))
        for r in FIGURE8
    ]
    assert run_bounded(mem.write_data_sync, 10.0, "upload")
    cf.high_level_commander.define_trajectory(1, 0, len(mem.trajectory))
    return float(FIGURE8[:, 0].sum())


def figure8(t: np.ndarray) -> np.ndarray:
    """(T, 3) the figure-8 at trajectory times ``t`` (held at its ends)."""
    ends = np.concatenate([[0.0], np.cumsum(FIGURE8[:, 0])])
    out = np.zeros((len(t), 3))
    for i, tt in enumerate(np.clip(t, 0.0, ends[-1])):
        k = min(int(np.searchsorted(ends, tt, side="right")) - 1, len(FIGURE8) - 1)
        u = tt - ends[k]
        for axis in range(3):
            coeffs = FIGURE8[k, 1 + 8 * axis : 9 + 8 * axis]
            out[i, axis] = np.polyval(coeffs[::-1], u)
    return out


def bezier(points, s: float) -> float:
    """de Casteljau."""
    p = list(points)
    while len(p) > 1:
        p = [(1 - s) * a + s * b for a, b in zip(p[:-1], p[1:], strict=True)]
    return p[0]


def compressed(t: np.ndarray) -> np.ndarray:
    out = np.zeros((len(t), 3))
    for i, tt in enumerate(np.clip(t, 0.0, 8.0)):
        k = min(int(tt // 2.0), 3)
        s = (tt - 2.0 * k) / 2.0
        x0 = 0.0 if k == 0 else COMPRESSED[k - 1][1][-1]
        y0 = 0.0 if k == 0 else COMPRESSED[k - 1][2][-1]
        out[i] = bezier([x0, *COMPRESSED[k][1]], s), bezier([y0, *COMPRESSED[k][2]], s), 0.0
    return out


def check_tracking(fl: Flight, t0: float, reference, duration: float, bound_m: float) -> None:
    """The logged setpoint is ``reference(t)`` (to one 10 ms step), and the logged position
    follows it: within an RMS of ``bound_m`` of the reference delayed by the best lag of at
    most 1 s (the firmware's PID position controller ignores the velocity feed-forward, so
    the drone trails its setpoint by about speed / ``posCtlPid.xKp``)."""
    a = fl.log(t0)
    a = a[a[:, 0] <= duration + 1.0]
    assert len(a) > 0.9 * (duration + 1.0) / 0.01
    step = [np.abs(a[:, 4:7] - reference(a[:, 0] - d)).max() for d in (0.0, 0.01, 0.02)]
    assert min(step) < 1e-3, step  # the firmware's evaluation, within float32
    rms = {}
    for lag in np.arange(0.0, 1.01, 0.02):
        ref = reference(a[:, 0] - lag)
        rms[float(lag)] = float(np.sqrt(np.mean(np.sum((a[:, 1:4] - ref) ** 2, axis=1))))
    best = min(rms, key=rms.__getitem__)
    print(f"RMS {rms[0.0]:.3f} m without lag, {rms[best]:.3f} m behind by {best:.2f} s")
    assert rms[best] < bound_m and best < 0.8, (best, rms[best])
    ref = reference(a[:, 0])
    moved = float(np.ptp(ref[:, 0]) + np.ptp(ref[:, 1]))
    assert moved > 1.0  # a figure was flown, not a hover


def start(fl: Flight, **kwargs) -> float:
    hl = fl.cf.high_level_commander
    t0 = fl.now_s()
    fl.command(lambda: hl.start_trajectory(1, **kwargs), lambda a, b: b is not a)
    return t0


@pytest.mark.parametrize("time_scale", [1.0, 2.0])
def test_figure8_uploaded_by_cflib_is_flown_relative(time_scale):
    with flight() as fl:
        duration = upload_figure8(fl.cf)
        take_off(fl)
        t0 = start(fl, time_scale=time_scale, relative_position=True)
        fl.fly(duration * time_scale + 1.0)
        origin = np.array([0.0, 0.0, 1.0])  # the take-off setpoint
        check_tracking(
            fl, t0, lambda t: origin + figure8(t / time_scale), duration * time_scale, 0.05
        )


def test_figure8_reversed_and_rotated_by_relative_yaw():
    with flight() as fl:
        duration = upload_figure8(fl.cf)
        take_off(fl)
        t0 = start(fl, relative_position=True, reversed=True)
        fl.fly(duration + 1.0)
        shift = np.array([0.0, 0.0, 1.0]) - figure8(np.array([duration]))[0]
        check_tracking(fl, t0, lambda t: shift + figure8(duration - t), duration, 0.05)
        # turned by 90 degrees, relative yaw rotates the figure about z (it starts at x = y = 0)
        hl = fl.cf.high_level_commander
        fl.command(lambda: hl.go_to(0.0, 0.0, 1.0, math.pi / 2, 2.0), lambda a, b: b is not a)
        fl.fly(3.0)
        t1 = start(fl, relative_position=True, relative_yaw=True)
        fl.fly(duration + 1.0)
        rot = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        check_tracking(
            fl, t1, lambda t: np.array([0.0, 0.0, 1.0]) + figure8(t) @ rot.T, duration, 0.05
        )


def test_compressed_figure_uploaded_by_cflib_is_flown():
    with flight() as fl:
        mem = fl.cf.mem.get_mems(MemoryElement.TYPE_TRAJ)[0]
        mem.trajectory = [CompressedStart(0.0, 0.0, 0.0, 0.0)] + [
            CompressedSegment(d, xs, ys, [], []) for d, xs, ys in COMPRESSED
        ]
        assert run_bounded(mem.write_data_sync, 10.0, "upload")
        hl = fl.cf.high_level_commander
        hl.define_trajectory(
            1, 0, len(mem.trajectory), HighLevelCommander.TRAJECTORY_TYPE_POLY4D_COMPRESSED
        )
        take_off(fl)
        t0 = start(fl, time_scale=1.0, relative_position=True)
        fl.fly(9.0)
        check_tracking(fl, t0, lambda t: np.array([0.0, 0.0, 1.0]) + compressed(t), 8.0, 0.05)
        with fl.srv.lock:  # the firmware refuses a time scale or reversed for compressed ones
            commander = fl.srv.vehicle(0).high_level
            t = fl.srv.vehicle(0).now_ms / 1000.0
            assert commander.start_trajectory(0, False, False, False, 1, 2.0, t) == errno.ENOEXEC
            assert commander.start_trajectory(0, False, False, True, 1, 1.0, t) == errno.ENOEXEC


# -- fly_trajectories: every drone started by one broadcast ---------------------------------
class StartWatch:
    """Polls the served drones' high-level planners (under the server's lock) and records
    the start time of every uploaded trajectory each drone flies."""

    def __init__(self, srv: CrazyflieServer) -> None:
        from petriplan.crtp.firmware.planner import PiecewiseTrajectory

        self.srv, self.kind = srv, PiecewiseTrajectory
        self.starts: list[set[float]] = [set() for _ in srv.uris]
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name="start-watch")

    def _run(self) -> None:
        while not self._stop.wait(0.005):
            with self.srv.lock:
                for i, seen in enumerate(self.starts):
                    traj = self.srv.vehicle(i).high_level.planner.trajectory
                    if isinstance(traj, self.kind):
                        seen.add(traj.t_begin_s)

    def __enter__(self) -> StartWatch:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(5.0)


def square_pieces(floor: np.ndarray, side: float, height: float, step_s: float = 0.6) -> list:
    """Rest-to-rest pieces of a square flown at ``height`` from above ``floor``."""
    from petriplan.pipeline.mission import rest_to_rest_pieces

    corners = np.array([[0, 0], [side, 0], [side, side], [0, side], [0, 0]], dtype=float)
    rows = [[step_s * k, floor[0] + c[0], floor[1] + c[1], height] for k, c in enumerate(corners)]
    return rest_to_rest_pieces(np.array(rows))


def test_fly_trajectories_starts_every_drone_in_the_same_tick_with_one_broadcast(tmp_path):
    from petriplan.crtp.client import fly_trajectories

    floor = np.array([[0.0, 0, 0], [0.8, 0, 0], [0, 0.8, 0], [0.8, 0.8, 0], [1.6, 0, 0]])
    config = ServerConfig(
        n_drones=len(floor), base_port=0, initial_positions_m=tuple(map(tuple, floor))
    )
    srv = CrazyflieServer(config).start()
    try:
        pieces = [square_pieces(f, 0.3, 0.6) for f in floor]
        with StartWatch(srv) as watch:
            result = fly_trajectories(
                srv.uris,
                pieces,
                broadcast_uri=srv.broadcast_uri,
                cache_dir=str(tmp_path),
                land_on_interrupt=False,
                settle_s=0.2,
                land_duration_s=1.0,
            )
        stats = srv.broadcast_stats()
    finally:
        srv.stop()
    assert result.started_by_broadcast
    assert stats is not None and stats.received == 1  # the one start_trajectory
    assert all(len(s) == 1 for s in watch.starts), watch.starts  # each drone started once
    assert len(set.union(*watch.starts)) == 1, watch.starts  # ... in the same control step
    assert all(r == (True,) for r in result.reached), result.final_error_m


# -- more pieces than the memory holds as poly4d: uploaded compressed -----------------------
def staircase(start: np.ndarray, steps: int, step_m: float, move_s: float, hold_s: float):
    """Rows ``t, x, y, z``: ``steps`` rest-to-rest moves alternating +x / +y, a hold after
    each but the last (2 * steps - 1 pieces)."""
    rows, p, t = [[0.0, *start]], np.array(start, dtype=float), 0.0
    for k in range(steps):
        p = p + step_m * np.array([1.0, 0.0, 0.0] if k % 2 == 0 else [0.0, 1.0, 0.0])
        t += move_s
        rows.append([t, *p])
        if k < steps - 1:
            t += hold_s
            rows.append([t, *p])
    return np.array(rows)


def evaluate(pieces, t: float) -> np.ndarray:
    """(3,) position of ``(duration, coeffs (4, 8))`` pieces at ``t`` (held after the end)."""
    ends = np.cumsum([d for d, _ in pieces])
    k = min(int(np.searchsorted(ends, t, side="right")), len(pieces) - 1)
    u = min(t - (ends[k] - pieces[k][0]), pieces[k][0])
    return np.array([np.polyval(pieces[k][1][axis][::-1], u) for axis in range(3)])


def test_compressed_encoding_decodes_to_the_same_trajectory():
    from petriplan.crtp.firmware.compressed import decode_compressed
    from petriplan.crtp.trajectory_codec import encode_compressed
    from petriplan.pipeline.mission import rest_to_rest_pieces

    rng = np.random.default_rng(7)
    rows = [[0.0, 0.3, -0.2, 0.8]]
    for k in range(60):
        t, p = rows[-1][0], np.array(rows[-1][1:])
        if k % 5 == 4:
            rows.append([t + rng.uniform(0.1, 2.0), *p])  # a hold
        elif k % 5 == 2:
            rows.append([t + rng.uniform(1.0, 3.0), *(p + [0.0, 0.0, rng.uniform(-0.3, 0.3)])])
        else:
            step = rng.uniform(-1.0, 1.0, 3) * [1.0, 1.0, 0.2]
            rows.append([t + rng.uniform(1.0, 3.0), *(p + step)])
    rows.append([rows[-1][0] + 100.0, *rows[-1][1:]])  # longer than a uint16 of ms
    rows = np.array(rows)
    pieces = rest_to_rest_pieces(rows)
    assert len(pieces) == 61
    data = encode_compressed(pieces)
    moving_axes = [
        int(np.sum(np.abs(b[1:] - a[1:]) > 1e-9)) for a, b in zip(rows[:-1], rows[1:], strict=True)
    ]
    # start, headers (the 100 s hold split in two), 7 control points per moving axis, the end
    assert len(data) == 8 + 3 * 62 + sum(14 * n for n in moving_axes) + 3
    assert len(data) < 4096 < 132 * len(pieces)
    decoded = decode_compressed(data)
    assert decoded is not None and len(decoded.pieces) == 62
    assert math.isclose(decoded.duration_s, sum(d for d, _ in pieces), abs_tol=5e-4)
    flown = [(p.duration_s, p.coeffs) for p in decoded.pieces]
    v_max = max(2.19 * np.linalg.norm(c[:3, 1:] @ (d ** np.arange(1, 8))) / d for d, c in pieces)
    bound = 0.001 + v_max * 0.0005  # millimetres, and piece ends moved by < 0.5 ms
    for t in np.linspace(0.0, decoded.duration_s, 4001):
        assert np.linalg.norm(evaluate(flown, t) - evaluate(pieces, t)) < bound, t


def test_more_pieces_than_poly4d_holds_are_uploaded_compressed_and_flown(tmp_path):
    from petriplan.crtp.client import fly_trajectories
    from petriplan.crtp.firmware.high_level import TRAJECTORY_TYPE_POLY4D_COMPRESSED
    from petriplan.pipeline.mission import rest_to_rest_pieces

    rows = staircase(np.array([0.0, 0.0, 0.6]), 17, 0.12, 0.3, 0.05)
    pieces = rest_to_rest_pieces(rows)
    assert len(pieces) == 33 > 4096 // 132
    srv = CrazyflieServer(ServerConfig(base_port=0)).start()
    try:
        with StartWatch(srv) as watch:
            result = fly_trajectories(
                srv.uris,
                [pieces],
                cache_dir=str(tmp_path),
                land_on_interrupt=False,
                settle_s=0.2,
                land_duration_s=1.0,
            )
        with srv.lock:
            description = srv.vehicle(0).high_level.descriptions[1]
    finally:
        srv.stop()
    assert description.trajectory_type == TRAJECTORY_TYPE_POLY4D_COMPRESSED
    assert len(watch.starts[0]) == 1
    assert result.reached == ((True,),), result.final_error_m
    path = result.trajectories[0].position_m[:, :2]  # z still settles from the take-off
    for corner in rows[::4, 1:3]:  # it flew the staircase, not only to its end
        assert np.min(np.linalg.norm(path - corner, axis=1)) < 0.05, corner


def test_a_trajectory_that_fits_in_no_format_is_refused_naming_the_drone():
    from petriplan.crtp.client import fly_trajectories
    from petriplan.errors import InputError
    from petriplan.pipeline.mission import rest_to_rest_pieces

    small = rest_to_rest_pieces(np.array([[0.0, 0, 0, 0.5], [1.0, 0.5, 0, 0.5]]))
    rows = np.c_[np.arange(121.0), np.cos(np.arange(121.0)), np.sin(np.arange(121.0))]
    big = rest_to_rest_pieces(np.c_[rows, 1.0 + 0.1 * np.cos(np.arange(121.0))])
    uris = ["udp://127.0.0.1:9", "udp://127.0.0.1:10"]  # nothing connects: refused before
    with pytest.raises(InputError) as err:
        fly_trajectories(uris, [small, big])
    message = str(err.value)
    assert "drone 1 (udp://127.0.0.1:10)" in message and "120 pieces" in message
    assert "4096" in message and "31" in message and "compressed" in message
    assert err.value.field == "pieces[1]"
