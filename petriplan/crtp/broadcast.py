"""Broadcast packets: one datagram to every drone of a server, no replies (Crazyswarm-style).

A Crazyradio can send a packet to a broadcast address that every Crazyflie on the channel
receives, unacknowledged; Crazyswarm uses it to start take-offs, trajectories and landings of a
whole swarm at once (the high-level commands' group masks select the drones).  The firmware
puts a broadcast into the same CRTP queue as a unicast packet (``src/hal/src/radiolink.c``,
``SYSLINK_RADIO_RAW_BROADCAST``: "no ack for broadcasts"), so a broadcast reaches the port's
task exactly like a unicast one.  cflib 0.1.34 has no broadcast for UDP, so this module defines
one:

* The server listens on one more UDP port, the **broadcast port** (default: the first drone's
  port minus one, 19849; ``ServerConfig.broadcast_port``; if that default is taken the system
  picks one, read it from :attr:`CrazyflieServer.broadcast_uri`).  A datagram there has the
  unicast format (``[header][payload]``, see :mod:`petriplan.crtp.packet`) and is dispatched to
  every drone's services, in drone order, with every reply suppressed (a broadcast has no
  return path; the firmware would queue the replies for the next unicast acknowledgement).
* Accepted ports and channels (:data:`BROADCAST_CHANNELS`): the commands that make sense
  without an answer, as Crazyswarm sends them: high-level commander (port 8; group masks
  select the drones), generic setpoints and notify-setpoint-stop (port 7), roll/pitch/yaw-rate
  setpoints (port 3), localization (port 6: external position, legacy emergency stop),
  supervisor commands (port 9 channel 1: arm, emergency stop) and parameter writes (port 2
  channels 2 and 3: every drone has the same TOC).  Anything else (TOC, log, memory, link,
  null packets, scan probes) is dropped and counted: it only makes sense with a reply.
* A broadcast counts as link activity: the server's simulation runs while broadcasts arrive,
  as a drone's radio counts them (``lastPacketTick``), even with no unicast client.

:class:`Broadcaster` is the sending side (plain UDP, no cflib)::

    from petriplan.crtp.broadcast import Broadcaster

    with Broadcaster(server.broadcast_uri) as bc:       # "udp://127.0.0.1:19849"
        bc.takeoff(1.0, 2.0)                            # every drone
        bc.start_trajectory(1, time_scale=1.0)          # trajectory 1 of every drone
        bc.land(0.0, 2.0, group_mask=0b10)              # the drones in group 2
"""

from __future__ import annotations

import errno
import logging
import math
import socket
import struct
import time
from dataclasses import dataclass
from urllib.parse import urlparse

from petriplan.crtp.errors import PacketError, TransportError
from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.transport import DEFAULT_SOCKET_BUFFER_BYTES
from petriplan.errors import InputError

__all__ = [
    "BROADCAST_CHANNELS",
    "accepts_broadcast",
    "BroadcastListener",
    "BroadcastStats",
    "Broadcaster",
    "broadcast_packet",
]

logger = logging.getLogger(__name__)

#: port -> the channels a broadcast may address (see the module docstring).
BROADCAST_CHANNELS: dict[int, frozenset[int]] = {
    int(Port.PARAM): frozenset({2, 3}),
    int(Port.COMMANDER): frozenset({0}),
    int(Port.LOCALIZATION): frozenset({0, 1}),
    int(Port.COMMANDER_GENERIC): frozenset({0, 1}),
    int(Port.SETPOINT_HL): frozenset({0}),
    int(Port.SUPERVISOR): frozenset({1}),
}

# high-level commander commands (crtp_commander_high_level.c, cflib high_level_commander.py)
_HL_STOP, _HL_TAKEOFF_2, _HL_LAND_2, _HL_GO_TO_2, _HL_START_TRAJECTORY_2 = 3, 7, 8, 12, 13
_GENERIC_META_CHANNEL, _META_NOTIFY_SETPOINT_STOP = 1, 0
_SUPERVISOR_COMMAND_CHANNEL, _SUP_ARM, _SUP_ESTOP = 1, 1, 3


def accepts_broadcast(packet: CRTPPacket) -> bool:
    """True if ``packet``'s port and channel may be broadcast (:data:`BROADCAST_CHANNELS`)."""
    channels = BROADCAST_CHANNELS.get(packet.port)
    return channels is not None and packet.channel in channels


@dataclass
class BroadcastStats:
    """Counters of the server's broadcast port."""

    received: int = 0
    dropped: int = 0
    receive_buffer_bytes: int = 0


class BroadcastListener:
    """The server side: one UDP socket bound to the broadcast port (non-blocking).

    ``open()`` raises :class:`~petriplan.crtp.errors.TransportError` if the port is taken.
    """

    def __init__(
        self, host: str, port: int, *, buffer_bytes: int = DEFAULT_SOCKET_BUFFER_BYTES
    ) -> None:
        self._host = host
        self._port = port
        self._buffer_bytes = buffer_bytes
        self._sock: socket.socket | None = None
        self._last_rx_s = -math.inf
        self.stats = BroadcastStats()

    def open(self) -> BroadcastListener:
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            sock.setblocking(False)
            sock.bind((self._host, self._port))
            if self._buffer_bytes > 0:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, self._buffer_bytes)
        except OSError as exc:
            sock.close()
            raise TransportError(
                exc.errno or errno.EIO,
                f"cannot bind UDP {self._host}:{self._port}: {exc.strerror or exc}",
            ) from exc
        self._sock = sock
        self._port = sock.getsockname()[1]
        self.stats.receive_buffer_bytes = sock.getsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF)
        return self

    def close(self) -> None:
        sock, self._sock = self._sock, None
        if sock is not None:
            sock.close()

    def fileno(self) -> int:
        if self._sock is None:
            raise TransportError("broadcast listener is not open")
        return self._sock.fileno()

    @property
    def port(self) -> int:
        return self._port

    @property
    def uri(self) -> str:
        """``udp://host:port`` of the broadcast port (what :class:`Broadcaster` takes)."""
        return f"udp://{self._host}:{self._port}"

    def seconds_since_rx(self, now_s: float) -> float:
        """Seconds since the last accepted broadcast (``time.monotonic`` clock)."""
        return now_s - self._last_rx_s

    def receive_batch(self, limit: int) -> list[CRTPPacket]:
        """The accepted packets waiting (at most ``limit`` datagrams read), without waiting."""
        sock = self._sock
        out: list[CRTPPacket] = []
        if sock is None:
            return out
        for _ in range(limit):
            try:
                datagram, _addr = sock.recvfrom(2048)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as exc:
                logger.debug("broadcast %s: receive error %s", self.uri, exc)
                break
            try:
                packet = CRTPPacket.decode(datagram)
            except PacketError:
                packet = None
            if packet is None or packet.is_null or not accepts_broadcast(packet):
                self.stats.dropped += 1
                continue
            self.stats.received += 1
            out.append(packet)
        if out:
            self._last_rx_s = time.monotonic()
        return out


def _parse_address(address: str | tuple[str, int]) -> tuple[str, int]:
    port: object
    if isinstance(address, tuple):
        host, port = address
    else:
        parsed = urlparse(address)
        if parsed.scheme != "udp" or not parsed.hostname:
            raise InputError(f"not a udp://HOST:PORT address: {address!r}", field="address")
        try:
            port = parsed.port
        except ValueError:
            port = None
        if port is None:
            raise InputError(f"no port in {address!r}", field="address")
        host = parsed.hostname
    if isinstance(port, bool) or not isinstance(port, int) or not 1 <= port <= 65535:
        raise InputError(f"must be a UDP port in 1..65535, got {port!r}", field="address")
    return str(host), int(port)


def _finite(**values: float) -> None:
    for name, v in values.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise InputError(f"must be a finite number, got {v!r}", field=name)


def _mask(group_mask: int) -> int:
    if isinstance(group_mask, bool) or not isinstance(group_mask, int):
        raise InputError(f"must be an integer 0..255, got {group_mask!r}", field="group_mask")
    if not 0 <= group_mask <= 255:
        raise InputError(f"must be in 0..255, got {group_mask}", field="group_mask")
    return group_mask


class Broadcaster:
    """Sends packets to every drone of a server through its broadcast port (no replies).

    Parameters
    ----------
    address : str or (host, port)
        The server's broadcast port: ``CrazyflieServer.broadcast_uri``
        (``"udp://127.0.0.1:19849"`` for a server on the default ports) or ``(host, port)``.

    The high-level methods take the arguments of cflib's ``HighLevelCommander`` methods (and
    send the same bytes); ``group_mask`` 0 addresses every drone.  Use it as a context manager
    or call :meth:`close`.

    Raises
    ------
    InputError
        For a malformed address or argument.
    """

    def __init__(self, address: str | tuple[str, int]) -> None:
        self.address = _parse_address(address)
        self._sock: socket.socket | None = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        #: packets sent
        self.sent = 0

    def __enter__(self) -> Broadcaster:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Close the socket (idempotent)."""
        sock, self._sock = self._sock, None
        if sock is not None:
            sock.close()

    def send(self, packet: CRTPPacket) -> None:
        """Broadcast ``packet`` (refused with InputError unless :func:`accepts_broadcast`).

        Raises
        ------
        InputError
            For a port/channel the drones do not accept as a broadcast.
        TransportError
            If the socket is closed or the datagram cannot be sent.
        """
        if not accepts_broadcast(packet):
            raise InputError(
                f"port {packet.port} channel {packet.channel} is not accepted as a broadcast",
                field="packet",
            )
        if self._sock is None:
            raise TransportError("the broadcaster is closed")
        try:
            self._sock.sendto(packet.encode(), self.address)
        except OSError as exc:
            raise TransportError(exc.errno or errno.EIO, f"broadcast failed: {exc}") from exc
        self.sent += 1

    def send_packet(self, port: int, channel: int, data: bytes) -> None:
        """Broadcast the packet ``port``/``channel``/``data``."""
        self.send(CRTPPacket(port, channel, data))

    # -- high-level commander (port 8) -----------------------------------------------------
    def _hl(self, data: bytes) -> None:
        self.send(CRTPPacket(Port.SETPOINT_HL, 0, data))

    def takeoff(
        self,
        absolute_height_m: float,
        duration_s: float,
        *,
        group_mask: int = 0,
        yaw: float | None = 0.0,
    ) -> None:
        """Take off to ``absolute_height_m`` in ``duration_s`` (yaw None: keep the current)."""
        _finite(absolute_height_m=absolute_height_m, duration_s=duration_s, yaw=yaw or 0.0)
        data = struct.pack(
            "<BBff?f",
            _HL_TAKEOFF_2,
            _mask(group_mask),
            absolute_height_m,
            yaw or 0.0,
            yaw is None,
            duration_s,
        )
        self._hl(data)

    def land(
        self,
        absolute_height_m: float,
        duration_s: float,
        *,
        group_mask: int = 0,
        yaw: float | None = 0.0,
    ) -> None:
        """Land to ``absolute_height_m`` in ``duration_s`` (yaw None: keep the current)."""
        _finite(absolute_height_m=absolute_height_m, duration_s=duration_s, yaw=yaw or 0.0)
        data = struct.pack(
            "<BBff?f",
            _HL_LAND_2,
            _mask(group_mask),
            absolute_height_m,
            yaw or 0.0,
            yaw is None,
            duration_s,
        )
        self._hl(data)

    def go_to(
        self,
        x: float,
        y: float,
        z: float,
        yaw: float,
        duration_s: float,
        *,
        relative: bool = False,
        linear: bool = False,
        group_mask: int = 0,
    ) -> None:
        """Fly to ``(x, y, z, yaw)`` (``relative``: to each drone's position plus it)."""
        _finite(x=x, y=y, z=z, yaw=yaw, duration_s=duration_s)
        self._hl(
            struct.pack(
                "<BBBBfffff",
                _HL_GO_TO_2,
                _mask(group_mask),
                bool(relative),
                bool(linear),
                x,
                y,
                z,
                yaw,
                duration_s,
            )
        )

    def start_trajectory(
        self,
        trajectory_id: int,
        *,
        time_scale: float = 1.0,
        relative_position: bool = False,
        relative_yaw: bool = False,
        reversed: bool = False,
        group_mask: int = 0,
    ) -> None:
        """Start trajectory ``trajectory_id`` (each drone its own, as uploaded to it)."""
        _finite(time_scale=time_scale)
        if isinstance(trajectory_id, bool) or not isinstance(trajectory_id, int):
            raise InputError(f"must be an integer, got {trajectory_id!r}", field="trajectory_id")
        if not 0 <= trajectory_id <= 255:
            raise InputError(f"must be in 0..255, got {trajectory_id}", field="trajectory_id")
        self._hl(
            struct.pack(
                "<BBBBBBf",
                _HL_START_TRAJECTORY_2,
                _mask(group_mask),
                bool(relative_position),
                bool(relative_yaw),
                bool(reversed),
                trajectory_id,
                time_scale,
            )
        )

    def stop(self, *, group_mask: int = 0) -> None:
        """Stop the high-level commander (motors off) of the drones in ``group_mask``."""
        self._hl(struct.pack("<BB", _HL_STOP, _mask(group_mask)))

    # -- other commands ------------------------------------------------------------------
    def notify_setpoint_stop(self, remain_valid_ms: int = 0) -> None:
        """Hand priority back from streamed setpoints to the high-level commander (port 7)."""
        if isinstance(remain_valid_ms, bool) or not isinstance(remain_valid_ms, int):
            raise InputError(
                f"must be an integer, got {remain_valid_ms!r}", field="remain_valid_ms"
            )
        if not 0 <= remain_valid_ms < 2**32:
            raise InputError(
                f"must be in 0..2**32-1, got {remain_valid_ms}", field="remain_valid_ms"
            )
        data = struct.pack("<BI", _META_NOTIFY_SETPOINT_STOP, remain_valid_ms)
        self.send(CRTPPacket(Port.COMMANDER_GENERIC, _GENERIC_META_CHANNEL, data))

    def emergency_stop(self) -> None:
        """Every drone: motors off and locked (supervisor command, port 9)."""
        self.send(CRTPPacket(Port.SUPERVISOR, _SUPERVISOR_COMMAND_CHANNEL, bytes((_SUP_ESTOP,))))

    def arm(self, do_arm: bool = True) -> None:
        """Arm (or disarm) every drone (supervisor command, port 9)."""
        data = bytes((_SUP_ARM, int(bool(do_arm))))
        self.send(CRTPPacket(Port.SUPERVISOR, _SUPERVISOR_COMMAND_CHANNEL, data))


def broadcast_packet(address: str | tuple[str, int], packet: CRTPPacket) -> None:
    """Send one ``packet`` to every drone behind the broadcast ``address`` (see
    :class:`Broadcaster`)."""
    with Broadcaster(address) as bc:
        bc.send(packet)
