"""Services Bitcraze's cflib examples use, through the real cflib over UDP on 127.0.0.1:
the console (port 0), persistent parameters, the app channel (port 13 channel 2) and the
parameters a default firmware build has (LED ring, LED bitmask, CPU).

Every wait is bounded; servers use system-picked ports and are stopped by the fixture.
"""

from __future__ import annotations

import struct
import threading
import time
from contextlib import contextmanager

import pytest

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402

pytestmark = pytest.mark.timeout(120)


@pytest.fixture(scope="module", autouse=True)
def drivers():
    import cflib.crtp

    cflib.crtp.init_drivers()


@pytest.fixture
def server():
    srv = CrazyflieServer(ServerConfig(base_port=0)).start()
    yield srv
    srv.stop()


def bounded(fn, timeout_s: float, what: str):
    """Run ``fn`` in a helper thread; fail if it does not return in time."""
    box: dict = {}

    def target():
        try:
            box["value"] = fn()
        except BaseException as exc:  # handed to the test thread
            box["error"] = exc

    t = threading.Thread(target=target, daemon=True)
    t.start()
    t.join(timeout_s)
    if t.is_alive():
        pytest.fail(f"{what} did not return within {timeout_s} s")
    if "error" in box:
        raise box["error"]
    return box.get("value")


@contextmanager
def connected(uri: str, cf: Crazyflie | None = None):
    scf = SyncCrazyflie(uri, cf=cf or Crazyflie(rw_cache=None))
    bounded(scf.open_link, 10.0, "open_link")
    try:
        bounded(scf.wait_for_params, 10.0, "wait_for_params")
        yield scf
    finally:
        bounded(scf.close_link, 10.0, "close_link")


def wait_for(predicate, timeout_s: float, what: str) -> None:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.02)
    pytest.fail(f"timed out after {timeout_s} s waiting for {what}")


class Text:
    """Console text collected by cflib's ``Console.receivedChar`` callback."""

    def __init__(self) -> None:
        self.parts: list[str] = []
        self.lock = threading.Lock()

    def __call__(self, text: str) -> None:
        with self.lock:
            self.parts.append(text)

    @property
    def value(self) -> str:
        with self.lock:
            return "".join(self.parts)


def test_console_prints_the_boot_banner_and_controller_changes(server):
    cf = Crazyflie(rw_cache=None)
    text = Text()
    cf.console.receivedChar.add_callback(text)
    with connected(server.uris[0], cf) as scf:
        wait_for(lambda: "Free heap" in text.value, 5.0, "the end of the boot banner")
        lines = text.value.splitlines()
        assert lines[0] == "SYS: ----------------------------"
        assert lines[1].startswith("SYS: ") and lines[1].endswith(" is up and running!")
        assert "CONTROLLER: Using PID (1) controller" in lines
        scf.cf.param.set_value("stabilizer.controller", 2)
        wait_for(lambda: "Mellinger" in text.value, 5.0, "the controller message")
        assert "CONTROLLER: Using Mellinger (2) controller" in text.value.splitlines()
        # the same value again changes nothing: no second message
        scf.cf.param.set_value("stabilizer.controller", 2)
        scf.cf.param.set_value("stabilizer.controller", 1)
        wait_for(lambda: text.value.count("CONTROLLER:") == 3, 5.0, "the PID message")
        assert text.value.count("Mellinger") == 1
    # each console packet holds at most 30 bytes (cflib splits nothing itself)
    assert max(len(p.encode()) for p in text.parts) <= 30


def test_console_banner_again_after_a_reboot_only(server):
    uri = server.uris[0]
    with connected(uri):
        pass
    text = Text()
    cf = Crazyflie(rw_cache=None)
    cf.console.receivedChar.add_callback(text)
    with connected(uri, cf):
        time.sleep(0.5)
        assert "up and running" not in text.value  # printed once per boot, as the firmware
    server.reboot(0)
    text = Text()
    cf = Crazyflie(rw_cache=None)
    cf.console.receivedChar.add_callback(text)
    with connected(uri, cf):
        wait_for(lambda: "up and running" in text.value, 5.0, "the banner after a reboot")


def persistent_state(cf, name: str):
    box: dict = {}
    done = threading.Event()

    def cb(complete_name, state):
        box["state"] = state
        done.set()

    cf.param.persistent_get_state(name, cb)
    if not done.wait(5.0):
        pytest.fail("no persistent state answer")
    return box["state"]


def persistent_call(method, name: str) -> bool:
    box: dict = {}
    done = threading.Event()

    def cb(complete_name, success):
        box["ok"] = success
        done.set()

    method(name, callback=cb)
    if not done.wait(5.0):
        pytest.fail("no persistent store/clear answer")
    return box["ok"]


def test_persistent_parameters_survive_a_reboot(server):
    uri = server.uris[0]
    with connected(uri) as scf:
        cf = scf.cf
        toc = cf.param.toc.toc
        persistent = {
            f"{g}.{n}" for g, ps in toc.items() for n, e in ps.items() if e.is_persistent()
        }
        assert {"ring.effect", "pid_rate.roll_kp", "posCtlPid.zKi"} <= persistent
        assert "stabilizer.controller" not in persistent
        state = persistent_state(cf, "ring.effect")
        assert (state.is_stored, state.default_value, state.stored_value) == (False, 6, None)
        cf.param.set_value("ring.effect", 10)
        cf.param.set_value("pid_rate.roll_kp", 300.0)
        assert persistent_call(cf.param.persistent_store, "ring.effect")
        assert persistent_call(cf.param.persistent_store, "pid_rate.roll_kp")
        state = persistent_state(cf, "ring.effect")
        assert (state.is_stored, state.default_value, state.stored_value) == (True, 6, 10)
        with pytest.raises(AttributeError):  # cflib refuses: not persistent in the TOC
            cf.param.persistent_store("stabilizer.controller")
    server.reboot(0)
    with connected(uri) as scf:
        assert int(scf.cf.param.get_value("ring.effect")) == 10
        assert float(scf.cf.param.get_value("pid_rate.roll_kp")) == 300.0
        assert server.get_param(0, "pid_rate.roll_kp") == 300.0  # the controller uses it
        assert persistent_call(scf.cf.param.persistent_clear, "ring.effect")
        assert not persistent_state(scf.cf, "ring.effect").is_stored
    server.reboot(0)
    with connected(uri) as scf:
        assert int(scf.cf.param.get_value("ring.effect")) == 6
        assert float(scf.cf.param.get_value("pid_rate.roll_kp")) == 300.0


def test_app_channel_answers_like_the_firmware_example(server):
    got: list[bytes] = []
    with connected(server.uris[0]) as scf:
        scf.cf.appchannel.packet_received.add_callback(got.append)
        for x, y, z in ((1.0, 2.0, 3.5), (0.1, 0.2, 0.3), (-4.0, 4.0, 1e-3)):
            got.clear()
            scf.cf.appchannel.send_packet(struct.pack("<fff", x, y, z))
            wait_for(lambda: len(got) == 1, 5.0, "the app-channel answer")
            (total,) = struct.unpack("<f", got[0])
            f32 = [struct.unpack("<f", struct.pack("<f", v))[0] for v in (x, y, z)]
            expected = struct.unpack("<f", struct.pack("<f", f32[0] + f32[1]))[0]
            expected = struct.unpack("<f", struct.pack("<f", expected + f32[2]))[0]
            assert total == expected


def test_default_build_parameters_are_in_the_toc(server):
    with connected(server.uris[0]) as scf:
        p = scf.cf.param
        assert int(p.get_value("cpu.flash")) == 1024
        assert int(p.get_value("ring.effect")) == 6
        assert int(p.get_value("led.bitmask")) == 0
        assert abs(float(p.get_value("ring.fadeTime")) - 0.5) < 1e-7
        with pytest.raises(AttributeError):  # read-only in the TOC: cflib refuses
            p.set_value("cpu.flash", 2048)
        p.set_value("ring.fadeColor", 0xFF8000)
        p.set_value("ring.fadeTime", 2.0)
        p.set_value("led.bitmask", 0x81)
        wait_for(lambda: int(p.get_value("ring.fadeColor")) == 0xFF8000, 5.0, "the write")
        assert int(p.get_value("led.bitmask")) == 0x81
        assert float(p.get_value("ring.fadeTime")) == 2.0


def log_once(cf, names: list[str], seconds: float) -> list[dict]:
    from cflib.crazyflie.log import LogConfig

    rows: list[dict] = []
    lc = LogConfig(name="extpos", period_in_ms=20)
    for name in names:
        lc.add_variable(name, "float")
    cf.log.add_config(lc)
    lc.data_received_cb.add_callback(lambda ts, data, block: rows.append(dict(data)))
    lc.start()
    time.sleep(seconds)
    lc.stop()
    return rows


def test_send_extpos_and_extpose_feed_the_estimate(server):
    """cflib's send_extpos / send_extpose move the logged estimate (not the body)."""
    names = ["stateEstimate.x", "stateEstimate.y", "stateEstimate.yaw"]
    with connected(server.uris[0]) as scf:
        cf = scf.cf
        assert abs(log_once(cf, names, 0.3)[-1]["stateEstimate.x"]) < 0.01

        def stream(pos, quat=None, seconds=1.5):
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                if quat is None:
                    cf.extpos.send_extpos(*pos)
                else:
                    cf.extpos.send_extpose(*pos, *quat)
                time.sleep(1 / 30)

        t = threading.Thread(target=stream, args=((0.5, -0.25, 0.0),), daemon=True)
        t.start()
        rows = log_once(cf, names, 1.2)
        t.join(5.0)
        assert abs(rows[-1]["stateEstimate.x"] - 0.5) < 0.05
        assert abs(rows[-1]["stateEstimate.y"] + 0.25) < 0.05
        half = 0.5**0.5  # a 90 degree yaw about z: (qx, qy, qz, qw)
        t = threading.Thread(
            target=stream, args=((0.5, -0.25, 0.0), (0.0, 0.0, half, half)), daemon=True
        )
        t.start()
        rows = log_once(cf, names, 1.2)
        t.join(5.0)
        assert abs(rows[-1]["stateEstimate.yaw"] - 90.0) < 10.0
    x, y, _ = server.status()[0].position_m
    assert abs(x) < 0.01 and abs(y) < 0.01  # the body never moved (motors off)


def test_zrange_and_rssi_logged(server):
    """range.zrange follows the height with a Flow deck (0 without one); radio.rssi is set."""
    names = ["range.zrange", "radio.rssi"]
    with connected(server.uris[0]) as scf:
        row = log_once(scf.cf, names, 0.3)[-1]
        assert row["range.zrange"] == 0 and row["radio.rssi"] > 0
    flow = CrazyflieServer(ServerConfig(base_port=0, decks=("bcFlow2",))).start()
    try:
        with connected(flow.uris[0]) as scf:
            cf = scf.cf
            assert log_once(cf, names, 0.3)[-1]["range.zrange"] == 0  # on the floor
            cf.commander.send_notify_setpoint_stop()
            cf.high_level_commander.takeoff(0.5, 1.5)
            time.sleep(3.0)
            z_mm = flow.status()[0].position_m[2] * 1000.0
            row = log_once(cf, names, 0.3)[-1]
            assert z_mm > 300 and abs(row["range.zrange"] - z_mm) < 30
            cf.high_level_commander.land(0.0, 1.5)
            time.sleep(2.0)
    finally:
        flow.stop()


def test_color_led_deck_parameters_and_log():
    """What Bitcraze's color_led_deck examples use: deck flag, colour, temperature log."""
    srv = CrazyflieServer(ServerConfig(base_port=0, decks=("bcColorLedBot",))).start()
    try:
        with connected(srv.uris[0]) as scf:
            p = scf.cf.param
            assert int(p.get_value("deck.bcColorLedBot")) == 1
            assert int(p.get_value("deck.bcColorLedTop")) == 0
            p.set_value("colorLedBot.wrgb8888", 0x00FF0064)
            p.set_value("led_deck_ctrl.rgb888", 0x123456)
            wait_for(
                lambda: int(p.get_value("colorLedBot.wrgb8888")) == 0x00FF0064, 5.0, "the write"
            )
            assert int(p.get_value("led_deck_ctrl.rgb888")) == 0x123456
            row = log_once(scf.cf, ["colorLedBot.deckTemp", "colorLedBot.throttlePct"], 0.3)[-1]
            assert row["colorLedBot.throttlePct"] == 0 and 0 < row["colorLedBot.deckTemp"] < 60
    finally:
        srv.stop()
