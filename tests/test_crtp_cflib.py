"""The real, unmodified cflib (>= 0.1.32) against the simulated Crazyflies on loopback.

Every server is stopped by its fixture; every wait is bounded (cflib's own
``SyncCrazyflie.open_link`` has no timeout, so it runs in a helper thread joined with one).
Servers use system-picked ports, except the scan test, which must use 19850-19859 (the only
ports cflib's UDP scan probes) and picks free ones there.
"""

from __future__ import annotations

import contextlib
import math
import socket
import struct
import threading
import time
from contextlib import contextmanager
from importlib import metadata

import numpy as np
import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.log import LogConfig  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402
from cflib_support import run_bounded  # noqa: E402

from petriplan.crtp import CrazyflieServer, InfoBit  # noqa: E402
from petriplan.crtp.client import fly_waypoints, sync_crazyflie  # noqa: E402

pytestmark = pytest.mark.timeout(120)

CFLIB_VERSION = tuple(int(p) for p in metadata.version("cflib").split(".")[:3])


def test_cflib_is_recent_enough():
    assert CFLIB_VERSION >= (0, 1, 32), "cflib < 0.1.32 cannot speak plain CRTP over UDP"


@pytest.fixture(scope="module", autouse=True)
def drivers():
    import cflib.crtp

    cflib.crtp.init_drivers()


@contextmanager
def connected(uri: str, cache_dir: str | None = None, params_timeout_s: float = 10.0):
    """The real cflib SyncCrazyflie, opened and closed with bounded waits."""
    scf = SyncCrazyflie(uri, cf=Crazyflie(rw_cache=cache_dir))
    run_bounded(scf.open_link, 10.0, "open_link")
    try:
        run_bounded(scf.wait_for_params, params_timeout_s, "wait_for_params")
        yield scf
    finally:
        run_bounded(scf.close_link, 10.0, "close_link")


def wait_until(predicate, timeout_s: float, what: str, poll_s: float = 0.02):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(poll_s)
    pytest.fail(f"timed out after {timeout_s} s waiting for {what}")


class Samples:
    """Log-block samples collected by a cflib callback."""

    def __init__(self):
        self.rows: list[tuple[int, dict]] = []
        self._lock = threading.Lock()

    def __call__(self, timestamp, data, _block):
        with self._lock:
            self.rows.append((timestamp, dict(data)))

    def last(self, name):
        with self._lock:
            return self.rows[-1][1][name] if self.rows else None

    def __len__(self):
        with self._lock:
            return len(self.rows)


def start_log(cf, names, period_ms=10, types=None):
    lc = LogConfig(name="test", period_in_ms=period_ms)
    for name in names:
        lc.add_variable(name, (types or {}).get(name, "float"))
    samples = Samples()
    cf.log.add_config(lc)
    lc.data_received_cb.add_callback(samples)
    lc.start()
    wait_until(lambda: len(samples) > 0, 3.0, "first log sample")
    return lc, samples


def keep_sending(send, seconds: float, period_s: float = 0.05):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        send()
        time.sleep(period_s)


# -- connecting -----------------------------------------------------------------------------
def _serve_in_scan_range(servers, count: int) -> CrazyflieServer:
    """A server of ``count`` drones on consecutive free ports of cflib's scan range."""
    from petriplan.crtp import TransportError

    for base in range(19850, 19860 - count + 1):
        try:
            return servers(n_drones=count, base_port=base)
        except TransportError:  # taken (another run or program): try the next ports
            continue
    pytest.fail("no free UDP ports in 19850-19859 for the scan test")


def test_scan_connect_and_cached_reconnect(servers, tmp_path):
    import cflib.crtp

    srv = _serve_in_scan_range(servers, 2)
    found = [uri for uri, _ in run_bounded(cflib.crtp.scan_interfaces, 20.0, "scan")]
    assert set(srv.uris) <= set(found)

    # wait_for_params() must return within 2 s (the bound makes the test fail otherwise);
    # how fast connecting is, is measured by bench/crtp.py, not here
    with connected(srv.uris[0], cache_dir=str(tmp_path), params_timeout_s=2.0) as scf:
        assert scf.cf.param.get_value("pid_attitude.roll_kp") == "6.0"
    n_param, n_log = srv.toc_item_requests(0)
    assert n_param == len(srv.vehicle(0).param_specs)
    assert n_log == len(srv.vehicle(0).log_entries)
    assert len(list(tmp_path.glob("*.json"))) == 2  # log and parameter TOCs, distinct CRCs

    with connected(srv.uris[0], cache_dir=str(tmp_path), params_timeout_s=2.0) as scf:
        assert "stateEstimate.z" in [
            f"{g}.{n}" for g in scf.cf.log.toc.toc for n in scf.cf.log.toc.toc[g]
        ]
        assert scf.cf.param.get_value("posCtlPid.thrustBase") == "36000"
    assert srv.toc_item_requests(0) == (n_param, n_log)  # nothing fetched the second time


def test_param_round_trip_changes_the_controller(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        param = scf.cf.param
        assert param.get_value("pid_attitude.roll_kp") == "6.0"
        param.set_value("pid_attitude.roll_kp", 7.5)
        wait_until(lambda: param.get_value("pid_attitude.roll_kp") == "7.5", 3.0, "echo")
        assert srv.get_param(0, "pid_attitude.roll_kp") == 7.5
        param.set_value("posCtlPid.thrustBase", "37000")
        wait_until(lambda: srv.get_param(0, "posCtlPid.thrustBase") == 37000, 3.0, "write")
        with pytest.raises(AttributeError, match="read-only"):
            param.set_value("firmware.revision0", 1)
        with pytest.raises(KeyError):
            param.set_value("pid_attitude.nope", 1)
        got = {}
        param.add_update_callback(
            group="pid_rate", name="yaw_kp", cb=lambda name, value: got.setdefault(name, value)
        )
        param.request_param_update("pid_rate.yaw_kp")
        wait_until(lambda: "pid_rate.yaw_kp" in got, 3.0, "read")
        assert got["pid_rate.yaw_kp"] == "120.0"


def test_log_block_at_100_hz(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        cf = scf.cf
        big = LogConfig(name="too-big", period_in_ms=10)
        for name in ("x", "y", "z", "vx", "vy", "vz", "roll"):
            big.add_variable(f"stateEstimate.{name}", "float")
        with pytest.raises(AttributeError):
            cf.log.add_config(big)  # 28 bytes: refused client-side
        lc, samples = start_log(cf, ("stateEstimate.x", "stateEstimate.y", "stateEstimate.z"))
        n0 = len(samples)
        time.sleep(1.0)
        rate = len(samples) - n0
        assert 80 <= rate <= 110, rate
        stamps = [ts for ts, _ in samples.rows]
        assert np.all(np.diff(stamps) > 0)
        assert samples.last("stateEstimate.x") == 0.0
        lc.stop()
        wait_until(lambda: not lc.started, 2.0, "stop acknowledged")
        lc.delete()
        wait_until(lambda: not lc.added, 2.0, "delete acknowledged")
        n = len(samples)
        time.sleep(0.2)
        assert len(samples) <= n + 1


# -- flying ---------------------------------------------------------------------------------
def test_thrust_lock_then_climb(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        commander = scf.cf.commander
        keep_sending(lambda: commander.send_setpoint(0, 0, 0, 45000), 0.6)
        st = srv.status()[0]
        assert st.motor_pwm == (0, 0, 0, 0) and st.position_m[2] == 0.0
        commander.send_setpoint(0, 0, 0, 0)  # releases the thrust lock
        keep_sending(lambda: commander.send_setpoint(0, 0, 0, 45000), 1.0)
        st = srv.status()[0]
        assert min(st.motor_pwm) > 40000 and st.position_m[2] > 0.15
        keep_sending(lambda: commander.send_setpoint(0, 0, 0, 0), 0.3)


def test_high_level_takeoff_hovers_at_one_metre(servers):
    """``takeoff(1.0, 2.0)`` after tuning ``posCtlPid.zKi`` to 0 through cflib: with the
    firmware's default zKi (0.5) the PID controller, which ignores the trajectory's velocity
    feed-forward (as the firmware's does), lags the take-off, winds up the z integral and
    overshoots to about 1.08 m, inside +-5 cm only after about 6 s (see docs/crtp.md)."""
    srv = servers()
    with connected(srv.uris[0]) as scf:
        cf = scf.cf
        cf.param.set_value("posCtlPid.zKi", 0.0)
        wait_until(lambda: srv.get_param(0, "posCtlPid.zKi") == 0.0, 3.0, "zKi written")
        lc, samples = start_log(cf, ("stateEstimate.z",), period_ms=20)
        t0 = time.monotonic()
        cf.high_level_commander.takeoff(1.0, 2.0)
        heights = []
        while time.monotonic() - t0 < 5.0:
            heights.append((time.monotonic() - t0, samples.last("stateEstimate.z")))
            time.sleep(0.02)
        late = [z for t, z in heights if t > 4.0]
        assert late and all(abs(z - 1.0) <= 0.05 for z in late), late[:5]
        assert max(z for _, z in heights) < 1.05
        cf.high_level_commander.land(0.0, 1.5)
        wait_until(lambda: srv.status()[0].position_m[2] == 0.0, 4.0, "landing")
        cf.high_level_commander.stop()
        lc.stop()


def test_motion_commander_forward_moves_plus_x(servers):
    from cflib.positioning.motion_commander import MotionCommander

    srv = servers()
    with connected(srv.uris[0]) as scf:
        mc = MotionCommander(scf, default_height=0.4)
        run_bounded(lambda: mc.take_off(0.4, velocity=0.4), 10.0, "take_off")
        x0, y0, _ = srv.status()[0].position_m
        run_bounded(lambda: mc.forward(0.5, velocity=0.5), 5.0, "forward")
        time.sleep(0.6)
        x1, y1, z1 = srv.status()[0].position_m
        assert x1 - x0 > 0.4 and abs(y1 - y0) < 0.05 and z1 > 0.3
        run_bounded(lambda: mc.land(velocity=0.4), 10.0, "land")


def test_watchdog_levels_out_then_locks(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        cf = scf.cf
        lc, samples = start_log(
            cf,
            ("supervisor.info", "stabilizer.roll", "stateEstimate.z"),
            period_ms=20,
            types={"supervisor.info": "uint16_t"},
        )
        keep_sending(lambda: cf.commander.send_zdistance_setpoint(0, 0, 0, 0.5), 2.5)
        keep_sending(lambda: cf.commander.send_zdistance_setpoint(10, 0, 0, 0.5), 0.3)
        t_stop = time.monotonic()
        assert samples.last("stabilizer.roll") > 5
        time.sleep(1.2)  # level-out: roll back to 0, height kept, still flying
        assert abs(samples.last("stabilizer.roll")) < 2.0
        assert abs(samples.last("stateEstimate.z") - 0.5) < 0.1
        info = samples.last("supervisor.info")
        assert info & InfoBit.IS_FLYING and not info & InfoBit.IS_LOCKED
        assert srv.status()[0].supervisor_state == "WARNING_LEVEL_OUT"
        wait_until(lambda: samples.last("supervisor.info") & InfoBit.IS_LOCKED, 3.0, "lock")
        assert time.monotonic() - t_stop > 1.9
        assert srv.status()[0].motor_pwm == (0, 0, 0, 0)
        assert run_bounded(lambda: cf.supervisor.is_locked, 2.0, "supervisor query")
        lc.stop()


def test_swarm_flies_waypoints_without_collisions(servers):
    starts = ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    srv = servers(n_drones=3, initial_positions_m=starts)
    waypoints = [
        [(0.0, 0.0, 0.6), (0.0, 0.5, 0.6), (-0.5, 0.5, 0.6)],
        [(1.0, 0.0, 0.9), (1.5, 0.0, 0.9), (1.5, 0.5, 0.9)],
        [(0.0, 1.0, 0.7), (0.5, 1.5, 0.7)],
    ]
    result = run_bounded(
        lambda: fly_waypoints(srv.uris, waypoints, 0.8, log_period_ms=20, tolerance_m=0.1),
        90.0,
        "fly_waypoints",
    )
    assert all(all(r) for r in result.reached), result.reached
    assert max(result.final_error_m) < 0.1
    assert result.min_separation_m > 0.3
    for traj, wps in zip(result.trajectories, waypoints, strict=True):
        assert len(traj.t_s) > 100 and np.all(np.diff(traj.t_s) > 0)
        for wp in wps:  # every waypoint was passed close by
            assert np.min(np.linalg.norm(traj.position_m - np.array(wp), axis=1)) < 0.1
        assert traj.position_m[-1, 2] == pytest.approx(0.0, abs=0.02)  # landed
    for st in srv.status():  # landed (or already re-armed after the landing timeout)
        assert st.supervisor_state in (
            "LANDED",
            "RESET",
            "PRE_FLIGHT_CHECKS_NOT_PASSED",
            "PRE_FLIGHT_CHECKS_PASSED",
            "ARMING",
            "READY_TO_FLY",
        )
        assert st.motor_pwm == (0, 0, 0, 0)


# -- robustness -----------------------------------------------------------------------------
def _recv_until(sock: socket.socket, predicate, timeout_s: float) -> bytes | None:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        sock.settimeout(max(0.01, end - time.monotonic()))
        try:
            data = sock.recv(64)
        except TimeoutError:
            return None
        if predicate(data):
            return data
    return None


def test_random_datagrams_leave_the_server_serving(servers):
    srv = servers()
    addr = ("127.0.0.1", srv.ports[0])
    rng = np.random.default_rng(2024)
    lengths = rng.integers(0, 41, 100_000)
    payload = rng.integers(0, 256, int(lengths.sum()), dtype=np.uint8).tobytes()
    flood = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        flood.setblocking(False)
        offset = 0
        for k, n in enumerate(lengths):
            with contextlib.suppress(BlockingIOError):
                flood.sendto(payload[offset : offset + n], addr)
            offset += n
            if k % 100 == 99:
                time.sleep(0.001)  # let the server keep up (drops are fine, hangs are not)
                with contextlib.suppress(BlockingIOError):
                    while flood.recv(64):  # replies to whatever happened to be a request
                        pass
        flood.setblocking(True)
        flood.sendto(b"\xf0alive", addr)  # link echo
        assert _recv_until(flood, lambda d: d == b"\xf0alive", 10.0) is not None
        flood.sendto(struct.pack("<BH", 0x21, 0xFFF0), addr)  # param read, unknown id
        reply = _recv_until(flood, lambda d: d[:3] == struct.pack("<BH", 0x21, 0xFFF0), 5.0)
        assert reply == struct.pack("<BHB", 0x21, 0xFFF0, 2)  # [id, ENOENT]
    finally:
        flood.close()
    assert srv.is_running and srv.status()[0].packets_in > 50_000
    with connected(srv.uris[0]) as scf:
        assert "pid_attitude.roll_kp" in [
            f"{g}.{n}" for g in scf.cf.param.toc.toc for n in scf.cf.param.toc.toc[g]
        ]


def test_stopping_the_server_reports_the_lost_link(servers):
    srv = servers()
    lost = threading.Event()
    scf = sync_crazyflie(srv.uris[0], connect_timeout_s=5.0, params_timeout_s=5.0)
    scf.cf.connection_lost.add_callback(lambda uri, msg: lost.set())
    scf.open_link()
    try:
        scf.wait_for_params()
        t0 = time.monotonic()
        srv.stop()
        assert lost.wait(3.0), "cflib did not report the lost connection"
        assert time.monotonic() - t0 < 3.0
    finally:
        scf.close_link()


def test_connect_to_a_silent_port_times_out():
    from petriplan.crtp import LinkTimeoutError

    silent = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    silent.bind(("127.0.0.1", 0))
    try:
        uri = f"udp://127.0.0.1:{silent.getsockname()[1]}"
        scf = sync_crazyflie(uri, connect_timeout_s=0.5)
        t0 = time.monotonic()
        with pytest.raises(LinkTimeoutError):
            scf.open_link()
        assert time.monotonic() - t0 < 3.0
    finally:
        silent.close()


def test_yaw_and_pitch_conventions_through_cflib(servers):
    srv = servers()
    with connected(srv.uris[0]) as scf:
        c = scf.cf.commander
        c.send_setpoint(0, 0, 0, 0)
        keep_sending(lambda: c.send_setpoint(0, 0, 0, 39500), 0.5)
        keep_sending(lambda: c.send_setpoint(0, 4, 45, 40500), 0.8)  # +pitch, +yaw rate
        with srv.lock:
            x = srv.simulator.state[0]
        assert x[0] > 0.02  # positive send_setpoint pitch accelerates towards +x
        assert x[11] < -math.radians(10)  # positive send_setpoint yaw rate turns clockwise
        keep_sending(lambda: c.send_setpoint(0, 0, 0, 0), 0.2)
