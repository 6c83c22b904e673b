"""Two cflib sessions in a row on one simulated drone, as a user runs an example twice
(Bitcraze's ``motion_commander_demo.py``): the real cflib ``MotionCommander`` over UDP on
127.0.0.1.  cflib's ``close_link`` ends with a zero RPYT setpoint that the Crazyradio never
delivers; the simulated drone must not let it lock the drone (see services/commander.py).

Every wait is bounded; the server uses system-picked ports and is stopped by the fixture.
"""

from __future__ import annotations

import threading
import time

import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402
from cflib.positioning.motion_commander import MotionCommander  # noqa: E402

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402

pytestmark = [pytest.mark.timeout(180), pytest.mark.slow]


@pytest.fixture(scope="module", autouse=True)
def drivers():
    cflib.crtp.init_drivers()


@pytest.fixture
def server():
    srv = CrazyflieServer(ServerConfig(base_port=0)).start()
    yield srv
    srv.stop()


def fly_session(server: CrazyflieServer) -> float:
    """One session as motion_commander_demo.py: take off, hover, land, close; the highest z."""
    box: dict = {"best": 0.0}

    def run():
        cf = Crazyflie(rw_cache=None)
        with SyncCrazyflie(server.uris[0], cf=cf) as scf, MotionCommander(scf, default_height=0.4):
            end = time.monotonic() + 2.0
            while time.monotonic() < end:
                box["best"] = max(box["best"], server.status()[0].position_m[2])
                time.sleep(0.05)

    t = threading.Thread(target=run, daemon=True)
    t.start()
    t.join(60.0)
    if t.is_alive():
        pytest.fail("the cflib session did not finish")
    return box["best"]


def test_two_sessions_in_a_row_both_fly(server):
    first = fly_session(server)
    assert first > 0.3
    time.sleep(1.5)  # the server pauses while no client is there
    assert server.status()[0].supervisor_state != "LOCKED"
    second = fly_session(server)
    assert second > 0.3
    assert server.status()[0].supervisor_state != "LOCKED"


def test_a_zero_setpoint_on_an_open_link_still_cuts_the_high_level_commander(server):
    """Held, not dropped: with the link open (cflib pings), the zero packet takes effect."""
    with SyncCrazyflie(server.uris[0], cf=Crazyflie(rw_cache=None)) as scf:
        cf = scf.cf
        cf.commander.send_notify_setpoint_stop()
        cf.high_level_commander.takeoff(0.5, 1.0)
        time.sleep(2.0)
        assert server.status()[0].position_m[2] > 0.3
        cf.commander.send_setpoint(0, 0, 0, 0)  # motors off: the drone drops
        end = time.monotonic() + 3.0
        while server.status()[0].position_m[2] > 0.02 and time.monotonic() < end:
            time.sleep(0.05)
        assert server.status()[0].position_m[2] <= 0.02
        assert server.status()[0].motor_pwm == (0, 0, 0, 0)
