"""The server's link under load: back-to-back bursts (cflib's sys_test ``test_bandwidth_usb_s4``
sends 1,000 echo requests before reading any reply) and broadcast packets.

Real sockets on 127.0.0.1, the real server; cflib's own link driver runs in a child process
(as a user's script would), so it does not share the server's interpreter lock.  Every wait is
bounded; nothing is timed.
"""

from __future__ import annotations

import json
import math
import socket
import struct
import subprocess
import sys
import time

import numpy as np
import pytest

from petriplan.crtp import CrazyflieServer, ServerConfig

pytestmark = pytest.mark.timeout(120)

ECHO_HEADER = 0xF0 | 0b1100  # port 15 channel 0, cflib's reserved bits
BURST = 1000


@pytest.fixture
def server():
    srv = CrazyflieServer(ServerConfig(base_port=0)).start()
    yield srv
    srv.stop()


def _client_socket(port: int) -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    # the client's own buffer must hold the whole answer: this test reads only after sending
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
    sock.connect(("127.0.0.1", port))
    sock.settimeout(2.0)
    return sock


def _read_echoes(sock: socket.socket, n: int) -> list[int]:
    got: list[int] = []
    try:
        while len(got) < n:
            data = sock.recv(64)
            if data[0] & 0xF3 == 0xF0:
                got.append(struct.unpack_from("<I", data, 1)[0])
    except TimeoutError:
        pass
    return got


def test_server_socket_buffer_is_enlarged(server):
    """SO_RCVBUF as Linux reports it (it doubles the request and caps it at rmem_max)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    default = sock.getsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF)
    sock.close()
    with server.lock:
        got = server.link_stats()[0].receive_buffer_bytes
    assert got > default


def test_burst_of_1000_echoes_while_the_server_is_busy(server):
    """1,000 echo requests arrive while the server thread cannot read (it is busy: here it
    waits for its lock); every one is answered, in order, once it reads again."""
    sock = _client_socket(server.ports[0])
    with server.lock:  # the serving thread blocks on it: the burst must wait in the kernel
        for i in range(BURST):
            sock.send(bytes((ECHO_HEADER,)) + struct.pack("<I", i))
    got = _read_echoes(sock, BURST)
    sock.close()
    assert got == list(range(BURST))
    stats = server.link_stats()[0]
    assert stats.received == BURST and stats.dropped == 0


_CFLIB_BURST = """
import json, socket, struct, sys
import cflib.crtp
from cflib.crtp.crtpstack import CRTPPacket, CRTPPort
uri, n, size, rcvbuf = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
cflib.crtp.init_drivers()
link = cflib.crtp.get_link_driver(uri)
if rcvbuf:  # udpdriver.py opens its socket with the system's default buffer
    link.socket.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
for i in range(n):  # as sys_test/single_cf_grounded/test_link.py bandwidth(): send all first
    pk = CRTPPacket()
    pk.set_header(CRTPPort.LINKCTRL, 0)
    pk.data = struct.pack("<" + "I" * (size // 4), *[i] * (size // 4))
    link.send_packet(pk)
got = []
while len(got) < n:
    pk = link.receive_packet(2.0)
    if pk is None:
        break
    if pk.port == CRTPPort.LINKCTRL and pk.channel == 0:
        got.append(struct.unpack("<I", pk.data[0:4])[0])
link.close()
print(json.dumps(got))
"""


def _cflib_burst(uri: str, size: int, rcvbuf: int) -> list[int]:
    out = subprocess.run(
        [sys.executable, "-c", _CFLIB_BURST, uri, str(BURST), str(size), str(rcvbuf)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("size", [4, 28])
def test_cflib_link_bandwidth_burst(server, size):
    """cflib's unchanged link driver (child process) sends 1,000 echoes back to back, then
    reads: the server receives and answers every one, in order.  (cflib's own socket keeps
    the default 256-datagram buffer; on a loaded machine its receive thread, starved by the
    sending thread, may drop some replies there: the order is still kept.)"""
    pytest.importorskip("cflib")
    got = _cflib_burst(server.uris[0], size, 0)
    stats = server.link_stats()[0]
    assert (stats.received, stats.dropped, stats.send_errors) == (BURST, 0, 0)
    assert stats.sent >= BURST  # the echoes, and whatever the drone says unasked (console)
    assert got == list(range(BURST))  # echoes at a link's rate: cflib's thread keeps up


def test_echoes_are_answered_at_a_link_rate_in_order():
    """A burst of echo requests is answered 25 per 10 ms control step (2,500 a second, a USB
    link's rate), in order, none lost (an unpaced burst overflowed cflib's own socket)."""
    from petriplan.crtp.firmware import VirtualCrazyflie
    from petriplan.crtp.packet import CRTPPacket, Port
    from petriplan.crtp.services.link import ECHOES_PER_STEP, LinkService
    from petriplan.drone import Simulator

    sent: list[CRTPPacket] = []
    service = LinkService(VirtualCrazyflie(Simulator(1), 0), sent.append)
    for i in range(100):
        service.handle(CRTPPacket(Port.LINK, 0, struct.pack("<I", i)))
    assert len(sent) == ECHOES_PER_STEP
    steps = 0
    while len(sent) < 100:
        service.on_step()
        steps += 1
        assert steps < 10
    assert steps == -(-(100 - ECHOES_PER_STEP) // ECHOES_PER_STEP)
    assert [struct.unpack("<I", p.data)[0] for p in sent] == list(range(100))


def test_cflib_link_burst_with_a_large_client_buffer(server):
    """With a client socket that can hold the answer, cflib gets all 1,000 echoes in order."""
    pytest.importorskip("cflib")
    assert _cflib_burst(server.uris[0], 4, 4 << 20) == list(range(BURST))


# -- broadcast ------------------------------------------------------------------------------
HL, SUPERVISOR, LOGGING = 8, 9, 5


@pytest.fixture
def swarm():
    """Three drones, stepped by the test (``advance``), 1 m apart."""
    cfg = ServerConfig(
        n_drones=3,
        base_port=0,
        realtime=False,
        initial_positions_m=((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (2.0, 0.0, 0.0)),
    )
    srv = CrazyflieServer(cfg).start()
    # one control step first: before it the high-level commander knows no position and
    # would take off from (0, 0, 0) (reported; firmware/vehicle.py is not this file's)
    srv.advance(0.01)
    yield srv
    srv.stop()


def _wait_broadcasts(server, received: int, dropped: int = 0) -> None:
    """Until the server has read that many broadcast datagrams (bounded; no timing)."""
    for _ in range(400):
        st = server.broadcast_stats()
        if (st.received, st.dropped) == (received, dropped):
            return
        time.sleep(0.005)
    pytest.fail(f"broadcast counters {server.broadcast_stats()} != {received}, {dropped}")


def _z(server) -> list[float]:
    return [st.position_m[2] for st in server.status()]


def test_broadcast_takeoff_reaches_every_drone_and_is_not_answered(swarm):
    from petriplan.crtp.broadcast import Broadcaster

    assert swarm.broadcast_uri is not None and swarm.broadcast_port not in swarm.ports
    sock = _client_socket(swarm.ports[0])  # a unicast client of drone 0 sees no reply
    with Broadcaster(swarm.broadcast_uri) as bc:
        bc.takeoff(1.0, 2.0)
    _wait_broadcasts(swarm, 1)
    sock.send(bytes((ECHO_HEADER,)) + struct.pack("<I", 77))
    # the next thing drone 0 says on a port other than the console is the echo, not a
    # take-off reply
    first = next(d for d in iter(lambda: sock.recv(64), b"") if d[0] >> 4 != 0)
    sock.close()
    assert first[0] & 0xF3 == 0xF0 and struct.unpack_from("<I", first, 1)[0] == 77
    swarm.advance(6.0)
    assert all(abs(z - 1.0) < 0.05 for z in _z(swarm))
    assert [st.supervisor_state for st in swarm.status()] == ["FLYING"] * 3


def test_broadcast_group_mask_selects_drones(swarm):
    from petriplan.crtp.broadcast import Broadcaster

    sock = _client_socket(swarm.ports[1])
    sock.send(bytes((0x80,)) + struct.pack("<BB", 0, 0b10))  # drone 1: set group mask (unicast)
    assert _recv_on(sock, 8, 0) == b"\x00\x02\x00\x00"
    sock.close()
    with Broadcaster(swarm.broadcast_uri) as bc:
        bc.takeoff(0.8, 1.5, group_mask=0b10)
        bc.takeoff(0.5, 1.5, group_mask=0b01)  # nobody is in group 1
    _wait_broadcasts(swarm, 2)
    swarm.advance(5.0)
    z = _z(swarm)
    assert z[0] == 0.0 and z[2] == 0.0 and abs(z[1] - 0.8) < 0.05


def test_broadcast_start_trajectory_flies_each_drones_own_upload(swarm):
    from petriplan.crtp import Poly4D
    from petriplan.crtp.broadcast import Broadcaster

    T = 3.0
    for i in range(3):  # drone i: dy = 0.2 (i + 1) m along y, zero end velocities
        coeffs = np.zeros((4, 8))
        d = 0.2 * (i + 1)
        coeffs[1, 2], coeffs[1, 3] = 3 * d / T**2, -2 * d / T**3
        swarm.upload_trajectory(i, [Poly4D(coeffs, T)], trajectory_id=1)
    with Broadcaster(swarm.broadcast_uri) as bc:
        bc.takeoff(0.6, 1.5)
        _wait_broadcasts(swarm, 1)
        swarm.advance(3.0)
        bc.start_trajectory(1, relative_position=True)
        _wait_broadcasts(swarm, 2)
    swarm.advance(T + 2.0)
    for i, st in enumerate(swarm.status()):
        np.testing.assert_allclose(st.position_m, (float(i), 0.2 * (i + 1), 0.6), atol=0.06)


def test_broadcast_emergency_stop_locks_every_drone(swarm):
    from petriplan.crtp.broadcast import Broadcaster

    with Broadcaster(swarm.broadcast_uri) as bc:
        bc.takeoff(0.5, 1.0)
        _wait_broadcasts(swarm, 1)
        swarm.advance(2.0)
        bc.emergency_stop()
        _wait_broadcasts(swarm, 2)
    swarm.advance(0.05)
    assert [st.supervisor_state for st in swarm.status()] == ["LOCKED"] * 3
    assert all(max(st.motor_pwm) == 0 for st in swarm.status())


def test_broadcast_refuses_what_needs_an_answer(swarm):
    from petriplan.crtp import CRTPPacket
    from petriplan.crtp.broadcast import Broadcaster, accepts_broadcast
    from petriplan.errors import InputError

    toc_info = CRTPPacket(LOGGING, 0, b"\x03")
    assert not accepts_broadcast(toc_info)
    with Broadcaster(swarm.broadcast_uri) as bc, pytest.raises(InputError):
        bc.send(toc_info)
    raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    raw.connect(("127.0.0.1", swarm.broadcast_port))
    raw.settimeout(0.3)
    for datagram in (toc_info.encode(), b"\xff", b"", bytes(40)):  # TOC, probe, junk
        raw.send(datagram)
    _wait_broadcasts(swarm, 0, 4)
    with pytest.raises(TimeoutError):  # the firmware answers no broadcast, not even a probe
        raw.recv(64)
    raw.close()
    assert [link.received for link in swarm.link_stats()] == [0, 0, 0]


def test_broadcasts_keep_the_simulation_running_without_unicast_clients():
    from petriplan.crtp.broadcast import Broadcaster

    with CrazyflieServer(ServerConfig(n_drones=2, base_port=0)) as srv:
        assert not srv.simulating
        with Broadcaster(srv.broadcast_uri) as bc:
            for _ in range(400):  # bounded: until the loop has stepped with no unicast client
                bc.notify_setpoint_stop()
                if srv.simulating and srv.time_s > 0.05:
                    break
                time.sleep(0.01)
        assert srv.simulating and srv.time_s > 0.05
        assert [link.connections for link in srv.link_stats()] == [0, 0]


def test_broadcast_port_choice():
    from petriplan.errors import InputError

    with pytest.raises(InputError, match="outside"):
        ServerConfig(n_drones=3, base_port=20000, broadcast_port=20001)
    with CrazyflieServer(ServerConfig(base_port=0, realtime=False, broadcast=False)) as srv:
        assert srv.broadcast_uri is None and srv.broadcast_stats() is None
    taken = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    taken.bind(("127.0.0.1", 0))
    port = taken.getsockname()[1]
    try:
        free = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        free.bind(("127.0.0.1", port + 1))
        free.close()
    except (OSError, OverflowError):
        taken.close()
        pytest.skip("the port after a system-picked one is taken")
    try:
        # the default (base_port - 1) is taken: the server falls back to a system-picked one
        with CrazyflieServer(ServerConfig(base_port=port + 1, realtime=False)) as srv:
            assert srv.broadcast_port not in (None, port)
        # an explicit broadcast port that is taken is an error
        from petriplan.crtp import TransportError

        with pytest.raises(TransportError, match="cannot bind"):
            CrazyflieServer(ServerConfig(base_port=0, broadcast_port=port)).start()
    finally:
        taken.close()


def test_power_switch_datagrams_reach_the_link_port():
    """cflib's PowerSwitch sends ``FF FE cmd``: delivered as port 15 channel 3 (other null
    packets stay dropped, the lone probe is answered)."""
    from petriplan.crtp.transport import UdpTransport

    t = UdpTransport("127.0.0.1", 0).open()
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.connect(("127.0.0.1", t.port))
    try:
        for datagram in (b"\xf3\x00", b"\xff\x00", b"\xff\xfe\x02", b"\xff"):
            sock.send(datagram)
        got = t.receive_packet(2.0)
        assert got is not None
        assert (got.packet.port, got.packet.channel, got.packet.data) == (15, 3, b"\xfe\x02")
        assert t.receive_packet(2.0) is None and t.stats.probes == 1  # the probe, answered
        assert t.stats.dropped == 2
    finally:
        sock.close()
        t.close()


# -- log packets (the precompiled fast path and the per-value conversions) -------------------
def _recv_on(sock: socket.socket, port: int, channel: int) -> bytes:
    """The payload of the next packet on ``port``/``channel`` (others, e.g. the console's
    boot messages, are skipped; bounded)."""
    for _ in range(64):
        data = sock.recv(64)
        if data[0] & 0xF3 == (port << 4 | channel):
            return data[1:]
    pytest.fail(f"no packet on port {port} channel {channel}")


def _log_sample(sock: socket.socket, block_id: int) -> bytes:
    sock.send(bytes((0x51, 3, block_id, 0)))  # start with period 0: one sample now
    return _recv_on(sock, 5, 2)


def _firmware_conversion(x: float | int, code: int) -> float | int:
    """What the firmware's log sends for value ``x`` fetched as log type ``code``."""
    import math

    if code == 7:
        return struct.unpack("<f", struct.pack("<f", x))[0]
    if code == 8:
        return struct.unpack("<e", struct.pack("<e", max(min(x, 65504.0), -65504.0)))[0]
    fmt = {1: "<B", 2: "<H", 4: "<b", 5: "<h"}[code]
    size = struct.calcsize(fmt)
    raw = (math.trunc(x) & ((1 << (8 * size)) - 1)).to_bytes(size, "little")
    return struct.unpack(fmt, raw)[0]


def test_log_data_packets_convert_like_the_firmware():
    """One block packed whole (floats), one that needs conversions (float to int16 wraps,
    float to uint8 truncates, uint16 to int8 wraps, FP16): both as the firmware sends them."""
    with CrazyflieServer(ServerConfig(base_port=0, realtime=False)) as srv:
        srv.advance(0.01)
        with srv.lock:
            names = [e.full_name for e in srv.vehicle(0).log_entries]
        sock = _client_socket(srv.ports[0])
        sock.send(bytes((0x80,)) + struct.pack("<BBff?f", 7, 0, 1.0, 0.0, False, 1.0))
        _recv_on(sock, 8, 0)
        srv.advance(1.5)  # flying: motors and thrust near 38,000
        blocks = {
            1: [("stateEstimate.z", 7), ("stabilizer.roll", 7), ("pm.vbat", 7)],
            2: [("stabilizer.thrust", 5), ("pm.vbat", 1), ("motor.m1", 4), ("motor.m2", 8)],
            3: [("stabilizer.thrust", 4), ("stabilizer.roll", 5)],
        }
        for bid, ops in blocks.items():
            body = b"".join(struct.pack("<BH", code, names.index(n)) for n, code in ops)
            sock.send(bytes((0x51, 6, bid)) + body)
            assert _recv_on(sock, 5, 1) == bytes((6, bid, 0))
        with srv.lock:
            values = dict(srv.vehicle(0).log_values())
            now = srv.vehicle(0).now_ms
        for bid, ops in blocks.items():
            payload = _log_sample(sock, bid)
            assert payload[0] == bid and int.from_bytes(payload[1:4], "little") == now
            fmt = "<" + "".join({7: "f", 5: "h", 1: "B", 4: "b", 8: "e"}[c] for _, c in ops)
            got = struct.unpack(fmt, payload[4:])
            assert list(got) == [_firmware_conversion(values[n], c) for n, c in ops]
        sock.close()
    assert values["stabilizer.thrust"] > 127 and values["motor.m1"] > 127  # they do wrap


# -- real-time accounting -------------------------------------------------------------------
def test_realtime_meter_factors_from_its_totals():
    from petriplan.crtp.realtime import RealtimeMeter

    meter = RealtimeMeter()
    for k in range(1, 41):  # 10 s of loop time, 0.25 s apart: the sim ran at 0.5x, busy 20 %
        meter.add(k * 0.25, wall_s=0.25, sim_s=0.125 if k > 20 else 0.25, busy_s=0.05)
    st = meter.stats(10.0, running=True, lag_s=0.0, window_s=2.0)
    assert st.factor == pytest.approx(0.5) and st.window_s == pytest.approx(2.0)
    assert st.overall_factor == pytest.approx(7.5 / 10.0) and st.load == pytest.approx(0.2)
    assert math.isnan(RealtimeMeter().stats(0.0, running=False, lag_s=0, window_s=1).factor)


def test_server_reports_its_realtime_factor_and_the_cli_prints_it(capsys):
    import argparse

    from petriplan.cli import crazyflie

    with CrazyflieServer(ServerConfig(base_port=0)) as srv:
        idle = srv.realtime_stats()
        assert not idle.running and math.isnan(idle.factor) and idle.steps == 0
    with CrazyflieServer(ServerConfig(base_port=0, run_when_idle=True)) as srv:
        for _ in range(400):  # bounded: until the clock has driven some steps
            if srv.steps > 20 and srv.realtime_stats().window_s > 0.2:
                break
            time.sleep(0.01)
        st = srv.realtime_stats()
        assert st.running and st.factor > 0 and st.steps > 20 and 0 <= st.load <= 1
        assert srv.realtime_factor() > 0
    parser = argparse.ArgumentParser(prog="petriplan")
    crazyflie.add_parser(parser.add_subparsers(dest="command"))
    argv = ["crazyflie", "serve", "--port", "0", "--duration", "0.35", "--status-period", "0.1"]
    args = parser.parse_args(argv)
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert "broadcast to every drone: udp://127.0.0.1:" in out
    assert "paused (no client) slips 0" in out
