"""The CRTP packet: a small immutable value and its datagram codec.

Wire format (one UDP datagram = one packet, no framing or checksum, as cflib >= 0.1.32's
``udpdriver`` sends and expects)::

    byte 0      header = port << 4 | reserved << 2 | channel
                  bits 7-4  port (0-15)
                  bits 3-2  reserved (cflib always sets both, "for legacy support of the
                            bootloader"; the firmware's CRTP_HEADER leaves them 0; both
                            sides ignore them when decoding)
                  bits 1-0  channel (0-3)
    bytes 1..N  payload, 0 to 30 bytes (CRTP_MAX_DATA_SIZE)

A *null packet* has port 15 and channel 3 (``header & 0xF3 == 0xF3``: ``0xF3`` and ``0xFF``);
both ends ignore it.  cflib's scan sends a lone ``0xFF`` and waits for any reply.

This module knows nothing of sockets or services.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

from petriplan.crtp.errors import PacketError

__all__ = [
    "Port",
    "CRTPPacket",
    "MAX_DATA_SIZE",
    "MAX_DATAGRAM_SIZE",
    "NULL_HEADER",
    "CFLIB_RESERVED_BITS",
    "is_null_header",
]

#: Largest payload of one packet (``CRTP_MAX_DATA_SIZE`` in the firmware, cflib's
#: ``CRTPPacket.MAX_DATA_SIZE``).
MAX_DATA_SIZE = 30
#: Largest datagram: header plus payload.
MAX_DATAGRAM_SIZE = MAX_DATA_SIZE + 1
#: The null packet cflib's scan sends (port 15, channel 3, reserved bits set).
NULL_HEADER = 0xFF
#: The reserved bits cflib sets in every header it sends.
CFLIB_RESERVED_BITS = 0b11


class Port(IntEnum):
    """CRTP ports (firmware ``CRTPPort`` names in comments)."""

    CONSOLE = 0
    PARAM = 2
    COMMANDER = 3  # SETPOINT (roll, pitch, yaw rate, thrust)
    MEM = 4
    LOGGING = 5
    LOCALIZATION = 6
    COMMANDER_GENERIC = 7  # SETPOINT_GENERIC
    SETPOINT_HL = 8
    SUPERVISOR = 9
    PLATFORM = 13
    LINK = 15  # LINKCTRL


def is_null_header(header: int) -> bool:
    """True for a null packet's header (port 15, channel 3, any reserved bits)."""
    return (header & 0xF3) == 0xF3


@dataclass(frozen=True)
class CRTPPacket:
    """One CRTP packet: ``port`` (0-15), ``channel`` (0-3), ``data`` (0-30 bytes) and the two
    ``reserved`` header bits (0-3; kept so that a decoded packet re-encodes to the same bytes).

    Raises :class:`~petriplan.crtp.errors.PacketError` for out-of-range fields.
    """

    port: int
    channel: int = 0
    data: bytes = b""
    reserved: int = 0

    def __post_init__(self) -> None:
        for name, value, top in (
            ("port", self.port, 15),
            ("channel", self.channel, 3),
            ("reserved", self.reserved, 3),
        ):
            if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= top:
                raise PacketError(f"must be an integer in 0..{top}, got {value!r}", field=name)
        if not isinstance(self.data, (bytes, bytearray, memoryview)):
            raise PacketError(f"must be bytes, got {type(self.data).__name__}", field="data")
        data = bytes(self.data)
        if len(data) > MAX_DATA_SIZE:
            raise PacketError(
                f"payload of {len(data)} bytes exceeds the CRTP limit of {MAX_DATA_SIZE}",
                field="data",
            )
        object.__setattr__(self, "data", data)

    @property
    def header(self) -> int:
        """The header byte ``port << 4 | reserved << 2 | channel``."""
        return (self.port << 4) | (self.reserved << 2) | self.channel

    @property
    def is_null(self) -> bool:
        """True for a null packet (port 15, channel 3), which both ends ignore."""
        return self.port == Port.LINK and self.channel == 3

    def encode(self) -> bytes:
        """The datagram: header byte then payload."""
        return bytes((self.header,)) + self.data

    @classmethod
    def decode(cls, datagram: bytes) -> CRTPPacket:
        """Parse a datagram; :class:`PacketError` if it is empty or longer than 31 bytes."""
        if len(datagram) == 0:
            raise PacketError("empty datagram (no CRTP header)", field="datagram")
        if len(datagram) > MAX_DATAGRAM_SIZE:
            raise PacketError(
                f"datagram of {len(datagram)} bytes exceeds the CRTP limit of {MAX_DATAGRAM_SIZE}",
                field="datagram",
            )
        h = datagram[0]
        return _trusted(cls, (h >> 4) & 0x0F, h & 0x03, bytes(datagram[1:]), (h >> 2) & 0x03)

    @classmethod
    def unchecked(cls, port: int, channel: int, data: bytes, reserved: int = 0) -> CRTPPacket:
        """A packet built without validation, for hot paths whose fields are valid by
        construction (``port`` 0-15, ``channel`` 0-3, ``data`` bytes of at most 30)."""
        return _trusted(cls, int(port), channel, data, reserved)

    def reply(self, data: bytes | bytearray = b"", *, channel: int | None = None) -> CRTPPacket:
        """A packet to the same port (and channel unless given), header reserved bits as the
        firmware's ``CRTP_HEADER`` sets them (0)."""
        if channel is not None or not isinstance(data, (bytes, bytearray)):
            return CRTPPacket(self.port, self.channel if channel is None else channel, bytes(data))
        if len(data) > MAX_DATA_SIZE:
            raise PacketError(
                f"payload of {len(data)} bytes exceeds the CRTP limit of {MAX_DATA_SIZE}",
                field="data",
            )
        # port and channel are this packet's, already checked: skip the field validation
        # (the server builds one reply per request; this is its hot path)
        return _trusted(CRTPPacket, self.port, self.channel, bytes(data), 0)

    def __repr__(self) -> str:
        return f"CRTPPacket(port={self.port}, channel={self.channel}, data={self.data.hex(' ')!r})"


def _trusted(cls: type[CRTPPacket], port: int, channel: int, data: bytes, reserved: int):
    """A packet from fields known to be valid (no ``__post_init__`` checks)."""
    packet = object.__new__(cls)
    object.__setattr__(packet, "port", port)
    object.__setattr__(packet, "channel", channel)
    object.__setattr__(packet, "data", data)
    object.__setattr__(packet, "reserved", reserved)
    return packet
