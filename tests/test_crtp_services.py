"""The CRTP services over raw UDP (no cflib): packet formats, errors, log blocks, setpoints,
thrust lock, watchdog, high-level commander and supervisor.

The servers here run with ``realtime=False``: the server thread answers packets, and the
tests advance the simulation explicitly (``server.advance``), so timings are exact.
"""

from __future__ import annotations

import errno
import math
import socket
import struct
import time

import numpy as np
import pytest

from petriplan.crtp import CrazyflieServer, CRTPPacket, InfoBit, Poly4D, ServerConfig
from petriplan.crtp.firmware.vehicle import PERSISTENT_PARAMS
from petriplan.crtp.services.param import PARAM_TYPES, TYPE_EXTENDED, TYPE_READ_ONLY
from petriplan.drone import PARAMETERS
from petriplan.errors import InputError

pytestmark = pytest.mark.timeout(60)

PARAM, COMMANDER, MEM, LOG, GENERIC, HL, SUPERVISOR, PLATFORM, LINK = 2, 3, 4, 5, 7, 8, 9, 13, 15


class RawClient:
    """A bare CRTP-over-UDP client: every wait has a timeout."""

    def __init__(self, uri: str) -> None:
        host, port = uri.removeprefix("udp://").split(":")
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.connect((host, int(port)))
        self.sock.settimeout(1.0)

    def close(self) -> None:
        self.sock.close()

    def send(self, port: int, channel: int, data: bytes = b"") -> None:
        self.sock.send(CRTPPacket(port, channel, data, reserved=3).encode())

    def recv(self, timeout_s: float = 1.0) -> CRTPPacket | None:
        self.sock.settimeout(timeout_s)
        try:
            return CRTPPacket.decode(self.sock.recv(64))
        except TimeoutError:
            return None

    def request(
        self, port: int, channel: int, data: bytes = b"", timeout_s: float = 1.0
    ) -> CRTPPacket:
        """Send, then return the next reply on the same port and channel (skipping log
        data); fails the test if none comes in time."""
        self.send(port, channel, data)
        end = time.monotonic() + timeout_s
        while time.monotonic() < end:
            p = self.recv(max(0.01, end - time.monotonic()))
            if p is not None and (p.port, p.channel) == (port, channel):
                return p
        raise AssertionError(f"no reply on {port}:{channel} to {data.hex()}")

    def sync(self) -> None:
        """Round-trip an echo: every packet sent before it has been handled."""
        token = struct.pack("<d", time.monotonic())
        self.send(LINK, 0, token)
        for _ in range(1000):
            p = self.recv(1.0)
            assert p is not None, "no echo"
            if p.port == LINK and p.channel == 0 and p.data == token:
                return

    def drain(self) -> list[CRTPPacket]:
        out = []
        for _ in range(100000):
            p = self.recv(0.05)
            if p is None:
                return out
            out.append(p)
        return out


@pytest.fixture
def server():
    srv = CrazyflieServer(
        ServerConfig(
            n_drones=2, base_port=0, realtime=False, initial_positions_m=((0, 0, 0), (1, 0, 0))
        )
    )
    srv.start()
    yield srv
    srv.stop()


@pytest.fixture
def client(server):
    c = RawClient(server.uris[0])
    yield c
    c.close()


def param_id(name: str) -> int:
    return [s.full_name for s in PARAMETERS].index(name)


# -- link, platform, memory -----------------------------------------------------------------
def test_scan_probe_is_answered_without_taking_the_link(server, client):
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.settimeout(1.0)
    try:
        probe.sendto(b"\xff", ("127.0.0.1", server.ports[1]))
        assert probe.recv(64) == b"\xff"
    finally:
        probe.close()
    assert server.status()[1].client is None


def test_connect_sequence_replies(client):
    src = client.request(LINK, 1, b"\0")
    assert src.data == b"Bitcraze Crazyflie".ljust(30, b"\0")
    ver = client.request(PLATFORM, 1, b"\0")
    assert ver.data[0] == 0 and struct.unpack_from("<i", ver.data, 1)[0] == 12
    assert client.request(PLATFORM, 1, b"\x01").data[1:].startswith(b"2026.08")
    assert client.request(PLATFORM, 1, b"\x02").data[1:] == b"Crazyflie 2.0 (sim)"
    echo = client.request(LINK, 0, b"\x00ping")
    assert echo.data == b"\x00ping"
    count = client.request(MEM, 0, b"\x01").data
    assert len(count) == 2 and count[0] == 1  # [1, number of memories] (memory.py's business)
    reset = client.request(LOG, 1, b"\x05")
    assert reset.data == b"\x05\x00\x00"


def test_platform_commands(server, client):
    assert client.request(PLATFORM, 0, b"\x00\x01").data == b"\x00\x01"  # continuous wave
    assert client.request(PLATFORM, 0, b"\x01\x01").data == b"\x01\x01\x01"  # armed already
    assert client.request(PLATFORM, 0, b"\x02").data == b"\x02\x01\x01"
    assert client.request(PLATFORM, 0, b"\x03\x01").data == b""


# -- parameters -----------------------------------------------------------------------------
def test_param_toc_lists_the_drone_registry(server, client):
    info = client.request(PARAM, 0, b"\x03")
    assert len(info.data) == 7
    count, crc = struct.unpack_from("<HI", info.data, 1)
    specs = server.vehicle(0).param_specs
    assert count == len(specs) > len(PARAMETERS)
    names = []
    for i in range(count):
        item = client.request(PARAM, 0, struct.pack("<BH", 2, i))
        ident, type_byte = struct.unpack_from("<HB", item.data, 1)
        group, name, rest = item.data[4:].split(b"\0")
        assert ident == i and rest == b""
        names.append(f"{group.decode()}.{name.decode()}")
        spec = specs[i]
        flags = (TYPE_READ_ONLY if spec.read_only else 0) | (
            TYPE_EXTENDED if spec.full_name in PERSISTENT_PARAMS else 0
        )
        assert type_byte == PARAM_TYPES[spec.c_type][0] | flags
    for needed in (
        "pid_attitude.roll_kp",
        "pid_rate.yaw_kp",
        "posCtlPid.zKi",
        "velCtlPid.vzKp",
        "stabilizer.estimator",
        "stabilizer.controller",
        "kalman.resetEstimation",
        "commander.enHighLevel",
        "hlCommander.vtoff",
    ):
        assert needed in names
    assert client.request(PARAM, 0, struct.pack("<BH", 2, count)).data == b"\x02"
    log_crc = struct.unpack_from("<I", client.request(LOG, 0, b"\x03").data, 3)[0]
    assert crc != log_crc


def test_param_read_write_changes_the_controller(server, client):
    i = param_id("pid_attitude.roll_kp")
    read = client.request(PARAM, 1, struct.pack("<H", i))
    assert read.data[:3] == struct.pack("<HB", i, 0)
    assert struct.unpack("<f", read.data[3:])[0] == 6.0
    req = struct.pack("<Hf", i, 7.5)
    assert client.request(PARAM, 2, req).data == req  # echo, no status byte
    assert server.get_param(0, "pid_attitude.roll_kp") == 7.5
    assert server.get_param(1, "pid_attitude.roll_kp") == 6.0  # per drone
    j = param_id("posCtlPid.thrustBase")
    assert client.request(PARAM, 2, struct.pack("<HH", j, 37000)).data == struct.pack(
        "<HH", j, 37000
    )
    assert server.get_param(0, "posCtlPid.thrustBase") == 37000


def test_param_errors_get_one_reply(server, client):
    bad = 0xFFF0
    assert client.request(PARAM, 1, struct.pack("<H", bad)).data == struct.pack(
        "<HB", bad, errno.ENOENT
    )
    assert client.request(PARAM, 2, struct.pack("<Hf", bad, 1.0)).data == struct.pack(
        "<HB", bad, errno.ENOENT
    )
    ro = param_id("firmware.revision0")
    before = server.get_param(0, "firmware.revision0")
    assert client.request(PARAM, 2, struct.pack("<HI", ro, 1)).data == struct.pack(
        "<HB", ro, errno.EACCES
    )
    assert server.get_param(0, "firmware.revision0") == before
    kp = param_id("pid_rate.roll_kp")
    assert client.request(PARAM, 2, struct.pack("<Hf", kp, math.nan)).data == struct.pack(
        "<HB", kp, errno.EINVAL
    )
    assert client.request(PARAM, 2, struct.pack("<HB", kp, 1)).data == struct.pack(
        "<HB", kp, errno.EINVAL
    )  # value too short for a float
    assert server.get_param(0, "pid_rate.roll_kp") == 250.0
    assert client.recv(0.1) is None  # nothing more


def test_param_misc_channel(server, client):
    def by_name(group, name, type_byte, value: bytes):
        body = b"\0" + group + b"\0" + name + b"\0" + bytes((type_byte,)) + value
        reply = client.request(PARAM, 3, body)
        assert reply.data[:-1] == b"\0" + group + b"\0" + name + b"\0"
        return reply.data[-1]

    assert by_name(b"velCtlPid", b"vxKp", 0x06, struct.pack("<f", 12.0)) == 0
    assert server.get_param(0, "velCtlPid.vxKp") == 12.0
    assert by_name(b"velCtlPid", b"nope", 0x06, struct.pack("<f", 1.0)) == errno.ENOENT
    assert by_name(b"velCtlPid", b"vxKp", 0x08, b"\x01") == errno.EINVAL
    assert by_name(b"firmware", b"modified", 0x08, b"\x00") == errno.EACCES
    i = param_id("pid_attitude.yaw_kd")
    assert client.request(PARAM, 3, struct.pack("<BH", 7, i)).data == struct.pack(
        "<BHBB", 7, i, 0, 1
    )  # persistent (the firmware's PARAM_PERSISTENT)
    j = param_id("stabilizer.controller")
    assert client.request(PARAM, 3, struct.pack("<BH", 7, j)).data == struct.pack(
        "<BHB", 7, j, errno.ENOENT
    )  # no extended type
    default = client.request(PARAM, 3, struct.pack("<BH", 8, i)).data
    assert default[:4] == struct.pack("<BHB", 8, i, 0)
    assert struct.unpack("<f", default[4:])[0] == pytest.approx(0.35)


# -- logging --------------------------------------------------------------------------------
def log_var_id(server, name: str) -> int:
    return [e.full_name for e in server.vehicle(0).log_entries].index(name)


def create_xyz_block(server, client, block_id=1):
    body = bytes((6, block_id))
    for name in ("stateEstimate.x", "stateEstimate.y", "stateEstimate.z"):
        body += struct.pack("<BH", 7 | (7 << 4), log_var_id(server, name))
    return client.request(LOG, 1, body).data


def test_log_toc(server, client):
    info = client.request(LOG, 0, b"\x03").data
    assert len(info) == 9 and info[7:] == bytes((16, 128))
    (count,) = struct.unpack_from("<H", info, 1)
    names = {}
    for i in range(count):
        item = client.request(LOG, 0, struct.pack("<BH", 2, i)).data
        naming = item[4:]
        group = naming[: naming.find(b"\0")].decode()
        name = naming[naming.find(b"\0") + 1 : -1].decode()
        names[f"{group}.{name}"] = item[3]
    needed = [
        f"stateEstimate.{a}" for a in ("x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw")
    ]
    needed += [f"stabilizer.{a}" for a in ("roll", "pitch", "yaw", "thrust")]
    needed += [f"motor.m{i}" for i in range(1, 5)] + [
        "pm.vbat",
        "kalman.varPX",
        "kalman.varPY",
        "kalman.varPZ",
    ]
    for n in needed:
        assert names[n] in (2, 7), n
    assert names["supervisor.info"] == 2  # uint16


def test_log_block_life_cycle(server, client):
    assert create_xyz_block(server, client) == b"\x06\x01\x00"
    assert create_xyz_block(server, client) == bytes((6, 1, errno.EEXIST))
    assert client.request(LOG, 1, b"\x03\x01\x01").data == b"\x03\x01\x00"  # start, 10 ms
    server.advance(0.1)
    data = [p for p in client.drain() if p.port == LOG and p.channel == 2]
    assert len(data) == 10
    stamps = [int.from_bytes(p.data[1:4], "little") for p in data]
    assert np.all(np.diff(stamps) == 10)
    x, y, z = struct.unpack("<fff", data[-1].data[4:])
    assert (x, y, z) == (0.0, 0.0, 0.0)
    assert client.request(LOG, 1, b"\x04\x01").data == b"\x04\x01\x00"  # stop
    server.advance(0.05)
    assert not [p for p in client.drain() if p.channel == 2]
    assert client.request(LOG, 1, b"\x02\x01").data == b"\x02\x01\x00"  # delete
    assert client.request(LOG, 1, b"\x02\x01").data == bytes((2, 1, errno.ENOENT))
    assert client.request(LOG, 1, b"\x03\x01\x01").data == bytes((3, 1, errno.ENOENT))


def test_log_start_v2_and_single_shot(server, client):
    create_xyz_block(server, client, 4)
    assert client.request(LOG, 1, b"\x08\x04" + struct.pack("<H", 50)).data == b"\x08\x04\x00"
    server.advance(0.2)
    assert len([p for p in client.drain() if p.channel == 2]) == 4
    client.request(LOG, 1, b"\x04\x04")
    client.drain()
    client.send(LOG, 1, b"\x03\x04\x00")  # period 0: one sample now
    got = [client.recv(1.0), client.recv(1.0)]
    assert sorted((p.channel, p.data[:1]) for p in got) == [(1, b"\x03"), (2, b"\x04")]


def test_log_limits(server, client):
    x = log_var_id(server, "stateEstimate.x")
    seven = bytes((6, 9)) + b"".join(struct.pack("<BH", 7, x) for _ in range(7))  # 28 bytes
    assert client.request(LOG, 1, seven).data == bytes((6, 9, errno.E2BIG))
    assert client.request(LOG, 1, bytes((6, 10)) + struct.pack("<BH", 7, 999)).data == bytes(
        (6, 10, errno.ENOENT)
    )
    assert client.request(LOG, 1, b"\x05").data[2] == 0  # reset
    for b in range(16):
        assert client.request(LOG, 1, bytes((6, b)) + struct.pack("<BH", 1, x)).data[2] == 0
    assert client.request(LOG, 1, bytes((6, 16)) + struct.pack("<BH", 1, x)).data == bytes(
        (6, 16, errno.ENOMEM)
    )
    client.request(LOG, 1, b"\x05")
    for b in range(16):  # 16 blocks x 8 uint8 = 128 variables, then the 129th fails
        body = bytes((6, b)) + b"".join(struct.pack("<BH", 1, x) for _ in range(8))
        assert client.request(LOG, 1, body).data[2] == 0
    assert client.request(LOG, 1, bytes((7, 0)) + struct.pack("<BH", 1, x)).data == bytes(
        (7, 0, errno.ENOMEM)
    )
    assert client.request(LOG, 1, b"\x63\x01").data == bytes((0x63, 1, errno.ENOEXEC))


def test_new_client_address_resets_log_blocks(server, client):
    create_xyz_block(server, client)
    client.request(LOG, 1, b"\x03\x01\x01")
    other = RawClient(server.uris[0])
    try:
        other.sync()  # a different source port: a new connection
        assert server.status()[0].client.endswith(str(other.sock.getsockname()[1]))
        server.advance(0.1)
        assert not [p for p in other.drain() if p.channel == 2]
        assert other.request(LOG, 1, b"\x04\x01").data == bytes((4, 1, errno.ENOENT))
    finally:
        other.close()


# -- setpoints, thrust lock, watchdog -------------------------------------------------------
def rpyt(roll=0.0, pitch=0.0, yawrate=0.0, thrust=0):
    return struct.pack("<fffH", roll, pitch, yawrate, thrust)


def state(server, drone=0):
    with server.lock:
        return server.simulator.state[drone], server.simulator.motor_pwm[drone]


def hold(server, client, port, channel, data, seconds):
    """Send a setpoint every 50 ms of simulated time for ``seconds``."""
    for _ in range(round(seconds / 0.05)):
        client.send(port, channel, data)
        client.sync()
        server.advance(0.05)


def test_thrust_lock_needs_a_zero_thrust_packet(server, client):
    hold(server, client, COMMANDER, 0, rpyt(thrust=45000), 0.5)
    x, pwm = state(server)
    assert np.all(pwm == 0) and x[2] == 0.0
    hold(server, client, COMMANDER, 0, rpyt(thrust=0), 0.05)
    hold(server, client, COMMANDER, 0, rpyt(thrust=45000), 1.0)
    x, pwm = state(server)
    assert np.all(pwm > 40000) and x[2] > 0.2
    hold(server, client, COMMANDER, 0, rpyt(thrust=62000), 0.05)
    assert np.all(state(server)[1] <= 60000 + 400)  # thrust capped at 60000 (plus mixing)


def test_rpyt_yaw_rate_is_inverted_and_generic_is_not(server, client):
    hold(server, client, COMMANDER, 0, rpyt(), 0.05)
    hold(server, client, COMMANDER, 0, rpyt(yawrate=60.0, thrust=40000), 1.0)
    assert state(server)[0][11] < -0.3  # clockwise: negative ENU yaw rate
    hover = struct.pack("<Bffff", 10, 0.0, 0.0, 60.0, 0.4)
    hold(server, client, GENERIC, 0, hover, 1.0)
    assert state(server)[0][11] > 0.3
    legacy_hover = struct.pack("<Bffff", 5, 0.0, 0.0, 60.0, 0.4)
    hold(server, client, GENERIC, 0, legacy_hover, 1.0)
    assert state(server)[0][11] < -0.3


def test_positive_rpyt_pitch_from_cflib_moves_forward(server, client):
    # cflib sends -pitch: send_setpoint(0, +5, 0, T) arrives as pitch -5 (nose down, +x)
    hold(server, client, COMMANDER, 0, rpyt(), 0.05)
    hold(server, client, COMMANDER, 0, rpyt(thrust=39500), 0.5)
    hold(server, client, COMMANDER, 0, rpyt(pitch=-5.0, thrust=40500), 0.8)
    assert state(server)[0][0] > 0.05


def test_watchdog_levels_out_then_locks(server, client):
    hold(server, client, GENERIC, 0, struct.pack("<Bffff", 9, 0.0, 0.0, 0.0, 0.5), 3.0)
    hold(server, client, GENERIC, 0, struct.pack("<Bffff", 9, 10.0, 0.0, 0.0, 0.5), 0.3)
    assert math.degrees(state(server)[0][6]) > 5
    server.advance(0.55)
    assert server.status()[0].supervisor_state == "WARNING_LEVEL_OUT"
    server.advance(0.6)
    x, pwm = state(server)
    assert abs(math.degrees(x[6])) < 2 and abs(x[2] - 0.5) < 0.1 and np.all(pwm > 0)
    assert server.status()[0].supervisor_state == "WARNING_LEVEL_OUT"
    server.advance(1.0)  # 2.15 s without setpoints
    x, pwm = state(server)
    assert np.all(pwm == 0) and server.status()[0].supervisor_state == "LOCKED"
    bits = struct.unpack("<H", client.request(SUPERVISOR, 0, b"\x0c").data[1:])[0]
    assert bits & InfoBit.IS_LOCKED and not bits & InfoBit.CAN_FLY
    assert client.request(SUPERVISOR, 0, b"\x07").data == b"\x87\x01"
    hold(server, client, GENERIC, 0, struct.pack("<Bffff", 9, 0.0, 0.0, 0.0, 0.5), 0.5)
    assert np.all(state(server)[1] == 0)  # locked has no way out
    server.reboot(0)
    assert server.status()[0].supervisor_state == "READY_TO_FLY"


# -- high-level commander -------------------------------------------------------------------
def takeoff(height, duration):
    return struct.pack("<BBff?f", 7, 0, height, 0.0, False, duration)


def test_high_level_takeoff_go_to_land_and_no_watchdog(server, client):
    assert client.request(HL, 0, takeoff(1.0, 2.0)).data == bytes((7, 0, 0, 0))
    assert client.request(HL, 0, takeoff(1.0, 2.0)).data[3] == 1  # not idle any more
    server.advance(8.0)  # no packets at all: the high-level commander feeds the watchdog
    x, _ = state(server)
    assert abs(x[2] - 1.0) < 0.05
    assert server.status()[0].supervisor_state == "FLYING"
    bits = struct.unpack("<H", client.request(SUPERVISOR, 0, b"\x0c").data[1:])[0]
    assert bits & InfoBit.HL_ACTIVE and bits & InfoBit.IS_FLYING
    go = struct.pack("<BBBBfffff", 12, 0, 0, 0, 0.5, 0.5, 1.0, 0.0, 2.0)
    assert client.request(HL, 0, go).data == bytes((12, 0, 0, 0))
    server.advance(4.0)
    np.testing.assert_allclose(state(server)[0][:3], [0.5, 0.5, 1.0], atol=0.06)
    go1 = struct.pack("<BBBfffff", 4, 0, 1, -0.5, 0.0, 0.0, 0.0, 1.5)  # v1, relative
    assert client.request(HL, 0, go1).data[3] == 0
    server.advance(3.5)
    np.testing.assert_allclose(state(server)[0][:2], [0.0, 0.5], atol=0.06)
    land = struct.pack("<BBff?f", 8, 0, 0.0, 0.0, True, 2.0)
    assert client.request(HL, 0, land).data[3] == 0
    server.advance(3.0)
    x, pwm = state(server)
    assert x[2] == 0.0 and np.all(pwm == 0)


def test_low_level_setpoint_preempts_high_level_until_notify_stop(server, client):
    client.request(HL, 0, takeoff(0.8, 1.5))
    server.advance(4.0)
    pos = struct.pack("<Bffff", 7, 0.0, 0.0, 0.4, 0.0)
    hold(server, client, GENERIC, 0, pos, 3.0)
    assert abs(state(server)[0][2] - 0.4) < 0.06
    go = struct.pack("<BBBBfffff", 12, 0, 0, 0, 0.0, 0.0, 1.2, 0.0, 1.0)
    assert client.request(HL, 0, go).data[3] == 0  # accepted, but its setpoints are outranked
    hold(server, client, GENERIC, 0, pos, 2.0)
    assert abs(state(server)[0][2] - 0.4) < 0.06
    client.send(GENERIC, 1, struct.pack("<BI", 0, 0))  # notify-setpoint-stop
    assert client.request(HL, 0, go).data[3] == 0
    server.advance(4.0)
    assert abs(state(server)[0][2] - 1.2) < 0.08
    assert server.status()[0].supervisor_state == "FLYING"


def test_high_level_errors(server, client):
    assert client.request(HL, 0, b"\x0b" + bytes(25)).data[3] == errno.ENOEXEC  # spiral
    assert client.request(HL, 0, b"\x07\x00").data == b"\x07\x00\x00" + bytes((errno.EINVAL,))
    assert client.request(HL, 0, takeoff(1.0, 0.0)).data[3] == errno.EINVAL
    assert client.request(HL, 0, takeoff(math.nan, 1.0)).data[3] == errno.EINVAL
    assert client.request(HL, 0, b"\x03\x00").data == b"\x03\x00\x00\x00"  # stop


def test_start_trajectory_flies_uploaded_pieces(server, client):
    # one 4 s piece: x(t) = 0.5 (1 - cos(pi t / 4)) approximated by a cubic, z constant
    T = 4.0
    cx = np.zeros(8)
    cx[2], cx[3] = 3 * 0.6 / T**2, -2 * 0.6 / T**3  # 0 -> 0.6 m with zero end velocities
    coeffs = np.zeros((4, 8))
    coeffs[0], coeffs[2, 0] = cx, 0.7
    server.upload_trajectory(0, [Poly4D(coeffs, T)], trajectory_id=2)
    client.request(HL, 0, takeoff(0.7, 1.5))
    server.advance(4.0)
    start = struct.pack("<BBBBBBf", 13, 0, 1, 0, 0, 2, 1.0)  # relative position
    assert client.request(HL, 0, start).data[3] == 0
    server.advance(T + 2.0)
    np.testing.assert_allclose(state(server)[0][:3], [0.6, 0.0, 0.7], atol=0.06)
    with pytest.raises(InputError):
        server.upload_trajectory(0, [Poly4D(coeffs, T)] * 40)


# -- supervisor -----------------------------------------------------------------------------
def test_supervisor_arming_and_emergency_stop(server, client):
    bits = struct.unpack("<H", client.request(SUPERVISOR, 0, b"\x0c").data[1:])[0]
    assert bits & InfoBit.IS_ARMED and bits & InfoBit.AUTO_ARMED and bits & InfoBit.CAN_FLY
    assert client.request(SUPERVISOR, 1, b"\x01\x00").data == b"\x81\x01\x00"  # disarm
    server.advance(0.01)
    assert server.status()[0].supervisor_state == "PRE_FLIGHT_CHECKS_NOT_PASSED"
    assert (
        not struct.unpack("<H", client.request(SUPERVISOR, 0, b"\x0c").data[1:])[0]
        & InfoBit.IS_ARMED
    )
    server.advance(0.05)  # auto-arming arms again
    assert server.status()[0].supervisor_state == "READY_TO_FLY"
    assert client.request(SUPERVISOR, 0, b"\x02").data == b"\x82\x01"
    assert client.request(SUPERVISOR, 1, b"\x02").data == b"\x82\x01\x01"  # not crashed
    client.request(HL, 0, takeoff(0.5, 1.0))
    server.advance(2.0)
    client.send(SUPERVISOR, 1, b"\x03")  # emergency stop
    client.sync()
    server.advance(0.05)
    assert server.status()[0].supervisor_state == "LOCKED"
    assert np.all(state(server)[1] == 0)
    assert server.status()[1].supervisor_state == "READY_TO_FLY"  # only drone 0


def test_emergency_stop_watchdog(server, client):
    client.send(SUPERVISOR, 1, b"\x04")
    client.sync()
    server.advance(0.9)
    assert server.status()[0].supervisor_state == "READY_TO_FLY"
    server.advance(0.2)
    assert server.status()[0].supervisor_state == "LOCKED"


def test_garbage_never_stops_the_server(server, client):
    rng = np.random.default_rng(7)
    for _ in range(3000):
        n = int(rng.integers(0, 41))
        client.sock.send(bytes(rng.integers(0, 256, n, dtype=np.uint8)))
    server.advance(0.5)  # echoes are answered at the link's rate: the garbage's, by now
    client.drain()
    assert server.is_running
    assert client.request(LINK, 0, b"alive").data == b"alive"


def test_config_is_checked():
    for kwargs in (
        {"n_drones": 0},
        {"base_port": 70000},
        {"host": "localhost"},
        {"idle_timeout_s": 0},
        {"initial_positions_m": ((0, 0),)},
        {"n_drones": 2, "base_port": 65535},
    ):
        with pytest.raises(InputError):
            ServerConfig(**kwargs)


def test_taken_port_is_reported():
    from petriplan.crtp import TransportError

    with CrazyflieServer(ServerConfig(base_port=0, realtime=False)) as a:
        b = CrazyflieServer(ServerConfig(base_port=a.ports[0], realtime=False))
        with pytest.raises(TransportError, match="cannot bind"):
            b.start()
        b.stop()


# -- command line ---------------------------------------------------------------------------
def _cli(argv):
    """Run ``petriplan crazyflie ...`` through the module's own parser."""
    import argparse

    from petriplan.cli import crazyflie

    parser = argparse.ArgumentParser(prog="petriplan")
    crazyflie.add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["crazyflie", *argv])
    return args.func(args)


def test_cli_serve_prints_a_status_line_per_drone(capsys):
    rc = _cli(
        [
            "serve",
            "--port",
            "0",
            "--start",
            "0,0,0",
            "--start",
            "1,0.5",
            "--duration",
            "0.5",
            "--status-period",
            "0.2",
        ]
    )
    assert rc == 0
    out = capsys.readouterr().out
    assert out.startswith("serving 2 simulated Crazyflie(s): udp://127.0.0.1:")
    lines = [ln for ln in out.splitlines() if "] cf" in ln]
    assert len(lines) >= 4 and {ln.split()[3] for ln in lines} == {"cf0", "cf1"}
    assert any("cf1" in ln and "x=+1.00 y=+0.50 z=+0.00" in ln for ln in lines)
    assert "no client" in lines[0] and "READY_TO_FLY" in lines[0]


def test_cli_serve_scenario_starts_and_ctrl_c(monkeypatch, capsys):
    from conftest import EXAMPLES

    from petriplan.cli import crazyflie
    from petriplan.scenario import load_scenario

    robots = np.asarray(load_scenario(EXAMPLES / "seed.yaml").robots)
    calls = []

    def interrupted(seconds):
        calls.append(seconds)
        raise KeyboardInterrupt

    monkeypatch.setattr(crazyflie.time, "sleep", interrupted)
    with pytest.raises(KeyboardInterrupt):  # the top-level main turns it into exit code 130
        _cli(["serve", "--port", "0", "--scenario", str(EXAMPLES / "seed.yaml")])
    out = capsys.readouterr().out
    assert f"serving {len(robots)} simulated" in out and out.rstrip().endswith("stopping")
    assert calls == [1.0]


@pytest.mark.parametrize(
    "argv, field",
    [
        (["--port", "70000"], "--port"),
        (["--drones", "0"], "--drones"),
        (["--drones", "3", "--start", "0,0,0"], "--drones"),
        (["--start", "a,b,c"], "--start"),
        (["--start", "0,0,-1"], "--start"),
        (["--start", "0,0,0", "--scenario", "x.yaml"], "--start"),
        (["--host", "localhost"], "--host"),
        (["--status-period", "0"], "--status-period"),
        (["--duration", "-1"], "--duration"),
    ],
)
def test_cli_bad_values_name_the_option(argv, field):
    with pytest.raises(InputError) as info:
        _cli(["serve", *argv])
    assert info.value.field == field


def test_cli_port_in_use_is_an_environment_fault():
    from petriplan.errors import EnvironmentFault

    taken = CrazyflieServer(ServerConfig(base_port=0, realtime=False)).start()
    try:
        with pytest.raises(EnvironmentFault, match=f"--port {taken.ports[0]}: cannot bind"):
            _cli(["serve", "--port", str(taken.ports[0]), "--duration", "0.1"])
    finally:
        taken.stop()


def test_cli_main_maps_bad_input_to_exit_code_2(capsys):
    """Through the top-level ``petriplan`` entry point (once ``petriplan.cli.crazyflie`` is in
    ``COMMAND_MODULES``)."""
    from petriplan.cli import main

    assert main(["crazyflie", "serve", "--port", "70000"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--port" in err and "Traceback" not in err
