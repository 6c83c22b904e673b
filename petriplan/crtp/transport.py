"""Transports: how CRTP packets reach a simulated Crazyflie.

:class:`Transport` is the drone-side mirror of cflib's ``CRTPDriver`` (``send_packet``,
``receive_packet(wait)``, ``close``).  :class:`UdpTransport` is the one the server uses: one
IPv4 UDP socket per drone, bound to ``host:port`` (127.0.0.1 by default), speaking cflib
>= 0.1.32's ``udpdriver`` wire format::

    datagram = [header][payload 0..30 bytes]       (see petriplan.crtp.packet)

* The client address is learnt from the first non-null datagram (cflib sends no handshake:
  its socket is ``connect()``-ed and the first packet is the link-source request).  Replies go
  to that address, from the bound socket, so they match the client's connected socket.
* A non-null datagram from a *different* address is a new connection: the transport switches
  to it and reports ``new_connection=True`` so the services can reset (cflib opens a fresh
  socket, hence a fresh source port, for every ``open_link``).
* A lone ``0xFF`` byte (cflib's scan probe) is answered with ``0xFF`` to whoever sent it and
  changes nothing else; other null packets (``header & 0xF3 == 0xF3``) are dropped, except
  cflib's power-switch commands ``FF FE cmd ...`` (``cflib/utils/power_switch.py``: the
  Crazyradio's nRF answers them), delivered as port 15 channel 3 packets.
* Empty or over-long datagrams are dropped and counted.
* The socket's receive and send buffers are enlarged (``SO_RCVBUF`` / ``SO_SNDBUF``, default
  request 4 MiB: Linux doubles a request and caps it at ``net.core.rmem_max``, 4 MiB here, so
  the socket holds 8 MiB, about 10,000 small datagrams, against 212,992 bytes = 256 datagrams
  by default).  cflib's sys_test bandwidth test sends 1,000 echo requests before it reads a
  reply; a default-sized buffer dropped everything past the 256th while the server was busy.
  :attr:`UdpTransport.receive_buffer_bytes` is what the kernel reports (``getsockopt``).

This module never imports the services: it moves packets, nothing more.
"""

from __future__ import annotations

import errno
import logging
import select
import socket
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import NamedTuple

from petriplan.crtp.errors import PacketError, TransportError
from petriplan.crtp.packet import NULL_HEADER, CRTPPacket, is_null_header

__all__ = [
    "Transport",
    "UdpTransport",
    "Incoming",
    "TransportStats",
    "DEFAULT_SOCKET_BUFFER_BYTES",
    "POWER_SWITCH_MARK",
]

logger = logging.getLogger(__name__)

_RECV_BUFFER = 2048  # larger than any CRTP datagram, so over-long ones are seen whole
_MAX_SKIPPED = 64  # datagrams dropped or answered in place per receive_packet call
#: ``SO_RCVBUF`` / ``SO_SNDBUF`` requested for every drone's socket [bytes].
DEFAULT_SOCKET_BUFFER_BYTES = 4 << 20
#: Second byte of a null-header datagram that carries a power-switch command.
POWER_SWITCH_MARK = b"\xfe"


class Incoming(NamedTuple):
    """A received packet, and whether it opened a new connection (a new client address)."""

    packet: CRTPPacket
    new_connection: bool
    client: tuple[str, int]


@dataclass
class TransportStats:
    """Counters of one transport (mutable, owned by the transport's thread)."""

    received: int = 0
    sent: int = 0
    dropped: int = 0
    probes: int = 0
    connections: int = 0
    send_errors: int = 0
    #: the socket's receive buffer as the kernel reports it (0 before ``open``)
    receive_buffer_bytes: int = 0


class Transport(ABC):
    """Drone side of a CRTP link (the mirror of cflib's ``CRTPDriver``)."""

    @abstractmethod
    def send_packet(self, packet: CRTPPacket) -> bool:
        """Send ``packet`` to the current client; False if there is none or it failed."""

    @abstractmethod
    def receive_packet(self, wait_s: float = 0.0) -> Incoming | None:
        """The next packet for the drone, waiting at most ``wait_s`` seconds; None if none."""

    @abstractmethod
    def close(self) -> None:
        """Release the link (idempotent)."""


class UdpTransport(Transport):
    """One UDP socket for one simulated drone (see the module docstring for the protocol).

    ``open()`` binds (raising :class:`~petriplan.crtp.errors.TransportError` if the address is
    taken or invalid); ``port=0`` lets the system pick a free port (read :attr:`port` after
    ``open()``).  The socket is non-blocking: ``receive_packet`` waits with ``select`` and a
    timeout, never indefinitely.  ``buffer_bytes`` is the ``SO_RCVBUF`` / ``SO_SNDBUF``
    request (0: the system's defaults).
    """

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 19850,
        *,
        buffer_bytes: int = DEFAULT_SOCKET_BUFFER_BYTES,
    ) -> None:
        if isinstance(port, bool) or not isinstance(port, int) or not 0 <= port <= 65535:
            raise TransportError(f"UDP port must be in 0..65535, got {port!r}")
        self._host = host
        self._port = port
        self._buffer_bytes = int(buffer_bytes)
        self._sock: socket.socket | None = None
        self._client: tuple[str, int] | None = None
        self._last_rx_s = -float("inf")
        self.stats = TransportStats()

    # -- life cycle -------------------------------------------------------------------
    def open(self) -> UdpTransport:
        if self._sock is not None:
            return self
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.setblocking(False)
            sock.bind((self._host, self._port))
        except OSError as exc:
            sock.close()
            raise TransportError(
                exc.errno or errno.EIO,
                f"cannot bind UDP {self._host}:{self._port}: {exc.strerror or exc}",
            ) from exc
        self._sock = sock
        self._port = sock.getsockname()[1]
        self._enlarge_buffers(sock)
        return self

    def _enlarge_buffers(self, sock: socket.socket) -> None:
        if self._buffer_bytes > 0:
            for option in (socket.SO_RCVBUF, socket.SO_SNDBUF):
                try:
                    sock.setsockopt(socket.SOL_SOCKET, option, self._buffer_bytes)
                except OSError as exc:  # a system that refuses: keep its default
                    logger.debug("UDP %s: cannot set buffer option %d: %s", self.uri, option, exc)
        self.stats.receive_buffer_bytes = sock.getsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF)

    @property
    def receive_buffer_bytes(self) -> int:
        """``SO_RCVBUF`` as the kernel reports it (Linux: twice the granted request)."""
        return self.stats.receive_buffer_bytes

    def close(self) -> None:
        sock, self._sock = self._sock, None
        if sock is not None:
            sock.close()
        self._client = None

    def fileno(self) -> int:
        if self._sock is None:
            raise TransportError("transport is not open")
        return self._sock.fileno()

    # -- properties -------------------------------------------------------------------
    @property
    def host(self) -> str:
        return self._host

    @property
    def port(self) -> int:
        return self._port

    @property
    def uri(self) -> str:
        """The cflib URI of this drone, ``udp://host:port``."""
        return f"udp://{self._host}:{self._port}"

    @property
    def client(self) -> tuple[str, int] | None:
        """The current client's address, or None before the first packet."""
        return self._client

    def seconds_since_rx(self, now_s: float | None = None) -> float:
        """Seconds since the current client's last datagram (``time.monotonic`` clock)."""
        return (time.monotonic() if now_s is None else now_s) - self._last_rx_s

    def forget_client(self) -> None:
        """Drop the current client (the next datagram, from anyone, opens a connection)."""
        self._client = None

    # -- data -------------------------------------------------------------------------
    def receive_packet(self, wait_s: float = 0.0) -> Incoming | None:
        """The next packet for the drone (waiting at most ``wait_s``), or None; scan probes
        are answered and junk dropped on the way (at most 64 of them per call)."""
        sock = self._sock
        if sock is None:
            return None
        if wait_s > 0.0:
            ready, _, _ = select.select([sock], [], [], wait_s)
            if not ready:
                return None
        for _ in range(_MAX_SKIPPED):  # skip probes and junk, but not forever
            try:
                datagram, addr = sock.recvfrom(_RECV_BUFFER)
            except (BlockingIOError, InterruptedError):
                return None
            except OSError as exc:  # e.g. an ICMP error reported on the socket
                logger.debug("UDP %s: receive error %s", self.uri, exc)
                return None
            incoming = self._accept(datagram, addr)
            if incoming is not None:
                return incoming
        return None

    def receive_batch(self, limit: int) -> list[Incoming]:
        """Every packet waiting in the socket, at most ``limit`` datagrams read (probes and
        junk count), without waiting."""
        sock = self._sock
        out: list[Incoming] = []
        if sock is None:
            return out
        recv = sock.recvfrom
        for _ in range(limit):
            try:
                datagram, addr = recv(_RECV_BUFFER)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as exc:  # e.g. an ICMP error reported on the socket
                logger.debug("UDP %s: receive error %s", self.uri, exc)
                break
            incoming = self._accept(datagram, addr)
            if incoming is not None:
                out.append(incoming)
        return out

    def _accept(self, datagram: bytes, addr: tuple[str, int]) -> Incoming | None:
        if datagram == bytes((NULL_HEADER,)):
            self.stats.probes += 1
            self._send_raw(datagram, addr)
            return None
        if not datagram or (is_null_header(datagram[0]) and datagram[1:2] != POWER_SWITCH_MARK):
            self.stats.dropped += 1
            return None
        try:
            packet = CRTPPacket.decode(datagram)
        except PacketError:
            self.stats.dropped += 1
            return None
        new = addr != self._client
        if new:
            if self._client is not None:
                logger.info(
                    "UDP %s: new client %s:%d replaces %s:%d", self.uri, *addr, *self._client
                )
            self._client = addr
            self.stats.connections += 1
        self._last_rx_s = time.monotonic()
        self.stats.received += 1
        return Incoming(packet, new, addr)

    def send_packet(self, packet: CRTPPacket) -> bool:
        if self._client is None:
            return False
        return self._send_raw(packet.encode(), self._client)

    def _send_raw(self, data: bytes, addr: tuple[str, int]) -> bool:
        sock = self._sock
        if sock is None:
            return False
        try:
            sock.sendto(data, addr)
        except OSError as exc:  # buffer full, or the peer's port closed
            self.stats.send_errors += 1
            logger.debug("UDP %s: send to %s failed: %s", self.uri, addr, exc)
            return False
        self.stats.sent += 1
        return True
