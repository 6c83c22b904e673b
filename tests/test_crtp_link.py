"""The server's link under load: back-to-back bursts (cflib's sys_test ``test_bandwidth_usb_s4``
sends 1,000 echo requests before reading any reply) and broadcast packets.

Real sockets on 127.0.0.1, the real server; cflib's own link driver runs in a child process
(as a user's script would), so it does not share the server's interpreter lock.  Every wait is
bounded; nothing is timed.
"""

from __future__ import annotations

import json
import socket
import struct
import subprocess
import sys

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
    assert got == sorted(set(got)) and got[:256] == list(range(256))


def test_cflib_link_burst_with_a_large_client_buffer(server):
    """With a client socket that can hold the answer, cflib gets all 1,000 echoes in order."""
    pytest.importorskip("cflib")
    assert _cflib_burst(server.uris[0], 4, 4 << 20) == list(range(BURST))
