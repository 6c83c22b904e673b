"""``stabilizer.controller`` through real cflib over UDP on 127.0.0.1: a user's script selects
Mellinger with ``param.set_value`` and the high-level take-off then meets +-5 cm of 1.0 m
(under the default PID it overshoots to about 1.08 m)."""

from __future__ import annotations

import threading
import time

import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402


def _bounded(fn, timeout_s: float, what: str):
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


def _wait(predicate, timeout_s: float, what: str) -> None:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.02)
    pytest.fail(f"timed out after {timeout_s} s waiting for {what}")


@pytest.mark.slow
def test_cflib_selects_mellinger_and_the_takeoff_meets_five_centimetres():
    import cflib.crtp

    cflib.crtp.init_drivers()
    srv = CrazyflieServer(ServerConfig(base_port=0)).start()
    try:
        scf = SyncCrazyflie(srv.uris[0], cf=Crazyflie())
        _bounded(scf.open_link, 10.0, "open_link")
        try:
            _bounded(scf.wait_for_params, 10.0, "wait_for_params")
            cf = scf.cf
            cf.param.set_value("stabilizer.controller", 2)
            _wait(lambda: srv.get_param(0, "stabilizer.controller") == 2, 3.0, "controller set")
            assert srv.get_param(0, "ctrlMel.kR_xy") == 70000.0  # in the TOC, default gain
            sim = srv.simulator
            t0 = sim.time_s  # simulated time: the check does not depend on the host's speed
            cf.high_level_commander.takeoff(1.0, 2.0)
            heights = []
            deadline = time.monotonic() + 20.0
            while sim.time_s - t0 < 4.5 and time.monotonic() < deadline:
                heights.append((sim.time_s - t0, srv.status()[0].position_m[2]))
                time.sleep(0.02)
            assert heights[-1][0] >= 4.0, "the server fell far behind real time"
            late = [z for t, z in heights if t > 2.6]
            assert late and all(abs(z - 1.0) <= 0.05 for z in late), min(late)
            assert max(z for _, z in heights) < 1.05
            cf.high_level_commander.land(0.0, 1.5)
            _wait(lambda: srv.status()[0].position_m[2] == 0.0, 5.0, "landing")
            cf.high_level_commander.stop()
        finally:
            _bounded(scf.close_link, 10.0, "close_link")
    finally:
        srv.stop()
