"""cflib's ``PowerSwitch`` (the nRF51's power commands over the link) against the simulated
drone, with the real cflib over UDP on 127.0.0.1, as Bitcraze's sys_test ``test_power_switch``
and the swarm test rig's ``restart_devices`` use it.

Every wait is bounded; servers use system-picked ports and are stopped by the fixture.
"""

from __future__ import annotations

import threading
import time

import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402
from cflib.crtp.crtpstack import CRTPPacket, CRTPPort  # noqa: E402
from cflib.utils.power_switch import PowerSwitch  # noqa: E402

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402

pytestmark = pytest.mark.timeout(120)


@pytest.fixture(scope="module", autouse=True)
def drivers():
    cflib.crtp.init_drivers()


@pytest.fixture
def server():
    srv = CrazyflieServer(ServerConfig(base_port=0)).start()
    yield srv
    srv.stop()


def stm_answers(uri: str) -> bool:
    """sys_test's ``is_stm_connected``: does a link echo come back within 1 s?"""
    link = cflib.crtp.get_link_driver(uri)
    try:
        pk = CRTPPacket()
        pk.set_header(CRTPPort.LINKCTRL, 0)
        pk.data = b"test"
        link.send_packet(pk)
        for _ in range(10):
            ack = link.receive_packet(0.1)
            if ack is not None and ack.data == pk.data:
                return True
        return False
    finally:
        link.close()


def open_and_read(uri: str, name: str):
    box: dict = {}

    def run():
        with SyncCrazyflie(uri, cf=Crazyflie(rw_cache=None)) as scf:
            box["value"] = scf.cf.param.get_value(name)

    t = threading.Thread(target=run, daemon=True)
    t.start()
    t.join(15.0)
    if t.is_alive():
        pytest.fail("connecting after the power cycle did not finish")
    return box["value"]


def test_power_switch_cycles_the_stm32(server):
    uri = server.uris[0]
    assert stm_answers(uri)
    with SyncCrazyflie(uri, cf=Crazyflie(rw_cache=None)) as scf:
        scf.cf.param.set_value("pid_rate.roll_kp", 123.0)
    assert server.get_param(0, "pid_rate.roll_kp") == 123.0
    s = PowerSwitch(uri)
    s.stm_power_down()  # raises unless the nRF51's acknowledgement comes back
    s.close()
    assert not stm_answers(uri)
    assert server.status()[0].motor_pwm == (0, 0, 0, 0)
    s = PowerSwitch(uri)
    s.stm_power_up()
    s.close()
    time.sleep(0.5)
    assert stm_answers(uri)
    assert float(open_and_read(uri, "pid_rate.roll_kp")) == 250.0  # the default again
    assert server.status()[0].supervisor_state == "READY_TO_FLY"


def test_power_cycle_unlocks_a_locked_drone(server):
    uri = server.uris[0]
    with SyncCrazyflie(uri, cf=Crazyflie(rw_cache=None)) as scf:
        scf.cf.param.set_value("stabilizer.stop", 1)  # emergency stop: locked
        end = time.monotonic() + 5.0
        while server.status()[0].supervisor_state != "LOCKED" and time.monotonic() < end:
            time.sleep(0.05)
    assert server.status()[0].supervisor_state == "LOCKED"
    PowerSwitch(uri).stm_power_cycle()
    time.sleep(0.3)
    assert int(open_and_read(uri, "stabilizer.stop")) == 0
    assert server.status()[0].supervisor_state == "READY_TO_FLY"
