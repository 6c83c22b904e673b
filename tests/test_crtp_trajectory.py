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


def run_bounded(fn, timeout_s: float, what: str):
    box: dict = {}

    def target():
        try:
            box["value"] = fn()
        except BaseException as exc:  # handed to the test thread
            box["error"] = exc

    t = threading.Thread(target=target, daemon=True, name=f"bounded-{what}")
    t.start()
    t.join(timeout_s)
    if t.is_alive():
        pytest.fail(f"{what} did not return within {timeout_s} s")
    if "error" in box:
        raise box["error"]
    return box.get("value")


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
