"""The memory subsystem of one simulated Crazyflie (what the CRTP memory port, 4, serves).

Behaviour of the firmware's ``mem.c`` / ``crtp_mem.c`` and the handlers a default
Crazyflie 2.x build registers (read, not copied).  Memories are numbered in the order the
firmware registers them at boot:

=====  ====================  ======  ===========================================================
id     type                  size    what
=====  ====================  ======  ===========================================================
0      0x00 EEPROM (I2C)     8191    ``eeprom.c``: the config block at 0 (``configblockeeprom.c``)
1      0x12 trajectories     4096    ``crtp_commander_high_level.c``: ``trajectories_memory``
2      0x15 memory tester    4096    ``mem.c``: reads ``addr & 0xff``, counts bad writes
3..    0x01 1-wire           112     ``deck_backend_onewire.c``: one per attached deck
then   0x19 deck memory      5*2^28  ``deck_memory.c``: version 3, no deck memory simulated
then   0x20 deck-ctrl DFU    0x18000 ``deckctrl_dfu_memory.c``: no deck-ctrl deck attached
then   deck drivers'         ...     each attached deck's driver init, in deck order: the LED
                                     ring's 0x10 LED colours and 0x17 LED timings, the
                                     Lighthouse deck's 0x14 geometry/calibration
                                     (:mod:`petriplan.crtp.firmware.deck_memories`)
=====  ====================  ======  ===========================================================

A read or write outside a memory, or through the parts with nothing behind them, fails (the
port answers ``EIO``), as in the firmware.  The EEPROM lives in ``persistent["eeprom"]`` (it
survives a reboot); at every boot the config block is checked as ``configblockInit`` does:
a good version-1 block is kept, a good version-0 block is upgraded, anything else (a bad
magic, version or checksum) is replaced by the default block (channel 80, 2 Mbit/s, no trims,
address 0xE7E7E7E7E7).
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol, TypeVar

from petriplan.crtp.firmware.deck_memories import (
    LedRingMemory,
    LedTimingMemory,
    LighthouseState,
    deck_driver_memories,
)
from petriplan.crtp.firmware.high_level import TRAJECTORY_MEMORY_SIZE, HighLevelCommander

__all__ = [
    "MemoryHandler",
    "MemorySubsystem",
    "EepromMemory",
    "TrajectoryMemory",
    "MemoryTester",
    "OneWireMemory",
    "DeckMemory",
    "DeckCtrlDfuMemory",
    "MEM_TYPE_EEPROM",
    "MEM_TYPE_OW",
    "MEM_TYPE_TRAJ",
    "MEM_TYPE_TESTER",
    "MEM_TYPE_DECK_MEM",
    "MEM_TYPE_DECKCTRL_DFU",
    "EEPROM_SIZE",
    "CONFIG_BLOCK_MAGIC",
    "default_config_block",
    "DECK_IDS",
]

MEM_TYPE_EEPROM = 0x00
MEM_TYPE_OW = 0x01
MEM_TYPE_TRAJ = 0x12
MEM_TYPE_TESTER = 0x15
MEM_TYPE_DECK_MEM = 0x19
MEM_TYPE_DECKCTRL_DFU = 0x20

#: ``EEPROM_SIZE`` of ``eeprom.h`` (0x1FFF: one byte short of the 8 KiB chip, as the firmware)
EEPROM_SIZE = 0x1FFF
#: the config block's magic, ``"0xBC"`` in little-endian bytes
CONFIG_BLOCK_MAGIC = 0x43427830
_CB_V0 = struct.Struct("<IBBBff")  # magic, version, channel, speed, pitch trim, roll trim
_CB_V1 = struct.Struct("<IBBBffBI")  # ... radio address upper byte, lower 4 bytes
_CB_HEADER = 5  # magic + version
_RADIO_CHANNEL, _RADIO_DATARATE, _RADIO_ADDRESS = 80, 2, 0xE7E7E7E7E7

MEM_TESTER_SIZE = 0x1000
OW_MAX_SIZE = 112
_DECK_MEM_MAX_SIZE = 0x10000000
_DECK_MAX_COUNT = 4
_DECK_MEM_VERSION = 3
_DFU_MEM_OFFSET, _DFU_MEM_SIZE = 0x10000, 0x8000
_DFU_VERSION, _DFU_STATUS_CAN_ENABLE = 1, 2

#: vendor and product ids of the simulated decks' 1-wire memories (the deck drivers'
#: ``.vid``/``.pid``), by their ``deck.*`` parameter name
DECK_IDS: dict[str, tuple[int, int]] = {
    "bcLedRing": (0xBC, 0x01),
    "bcBuzzer": (0xBC, 0x04),
    "bcDWM1000": (0xBC, 0x06),
    "bcUSD": (0xBC, 0x08),
    "bcZRanger": (0xBC, 0x09),
    "bcFlow": (0xBC, 0x0A),
    "bcMultiranger": (0xBC, 0x0C),
    "bcZRanger2": (0xBC, 0x0E),
    "bcFlow2": (0xBC, 0x0F),
    "bcLighthouse4": (0xBC, 0x10),
    "bcActiveMarker": (0xBC, 0x11),
    "bcAI": (0xBC, 0x12),
}


def _checksum(data: bytes) -> int:
    """``calculate_cksum`` of ``configblockeeprom.c``: the byte sum modulo 256."""
    return sum(data) & 0xFF


def default_config_block() -> bytes:
    """The firmware's default version-1 config block (21 bytes, checksum last)."""
    body = _CB_V1.pack(
        CONFIG_BLOCK_MAGIC,
        1,
        _RADIO_CHANNEL,
        _RADIO_DATARATE,
        0.0,
        0.0,
        _RADIO_ADDRESS >> 32,
        _RADIO_ADDRESS & 0xFFFFFFFF,
    )
    return body + bytes((_checksum(body),))


class MemoryHandler(Protocol):
    """One registered memory (``MemoryHandlerDef_t``): a type, a size, an optional serial
    number, and read/write that fail (None / False) where the firmware's handler does."""

    mem_type: int

    def size(self) -> int: ...

    def serial(self) -> bytes: ...

    def read(self, addr: int, length: int) -> bytes | None: ...

    def write(self, addr: int, data: bytes) -> bool: ...


class EepromMemory:
    """The I2C EEPROM (``eeprom.c``), stored in ``persistent["eeprom"]``."""

    mem_type = MEM_TYPE_EEPROM

    def __init__(self, persistent: dict[str, object]) -> None:
        stored = persistent.get("eeprom")
        if not isinstance(stored, bytearray) or len(stored) != EEPROM_SIZE:
            stored = bytearray(b"\xff" * EEPROM_SIZE)  # a blank chip
            persistent["eeprom"] = stored
        self.data = stored
        self.config_block_ok = self._check_config_block()

    def _check_config_block(self) -> bool:
        """``configblockInit``: keep a good v1 block, upgrade a good v0 one, else write the
        default.  True when the stored block was kept or upgraded."""
        raw = bytes(self.data[: _CB_V1.size + 1])
        magic, version = struct.unpack_from("<IB", raw)
        if magic == CONFIG_BLOCK_MAGIC:
            if version == 1 and raw[-1] == _checksum(raw[:-1]):
                return True
            v0 = raw[: _CB_V0.size + 1]
            if version == 0 and v0[-1] == _checksum(v0[:-1]):
                default = bytearray(default_config_block())
                default[_CB_HEADER : _CB_V0.size] = v0[_CB_HEADER : _CB_V0.size]
                default[-1] = _checksum(bytes(default[:-1]))
                self.data[: len(default)] = default
                return True
        block = default_config_block()
        self.data[: len(block)] = block
        return False

    def size(self) -> int:
        return EEPROM_SIZE

    def serial(self) -> bytes:
        return b""

    def read(self, addr: int, length: int) -> bytes | None:
        if addr + length > EEPROM_SIZE:
            return None
        return bytes(self.data[addr : addr + length])

    def write(self, addr: int, data: bytes) -> bool:
        if addr + len(data) > EEPROM_SIZE:
            return False
        self.data[addr : addr + len(data)] = data
        return True


class TrajectoryMemory:
    """The high-level commander's 4 KiB trajectory memory (of the commander ``high_level``
    returns now: it is replaced at every reboot, and the memory with it)."""

    mem_type = MEM_TYPE_TRAJ

    def __init__(self, high_level: Callable[[], HighLevelCommander]) -> None:
        self._high_level = high_level

    def size(self) -> int:
        return TRAJECTORY_MEMORY_SIZE

    def serial(self) -> bytes:
        return b""

    def read(self, addr: int, length: int) -> bytes | None:
        if addr + length > TRAJECTORY_MEMORY_SIZE:
            return None
        return bytes(self._high_level().memory[addr : addr + length])

    def write(self, addr: int, data: bytes) -> bool:
        return self._high_level().write_trajectory_memory(addr, data)


class MemoryTester:
    """``mem.c``'s memory tester: a read returns ``addr & 0xff`` at every address; a write
    checks the same pattern and counts the writes that broke it (``memTst.errCntW``; setting
    ``memTst.resetW`` clears the count at the next write)."""

    mem_type = MEM_TYPE_TESTER

    def __init__(self) -> None:
        self.write_error_count = 0
        self.write_reset = 0

    def size(self) -> int:
        return MEM_TESTER_SIZE

    def serial(self) -> bytes:
        return b""

    def read(self, addr: int, length: int) -> bytes | None:
        return bytes((addr + i) & 0xFF for i in range(length))

    def write(self, addr: int, data: bytes) -> bool:
        if self.write_reset:
            self.write_reset = 0
            self.write_error_count = 0
        if any(b != (addr + i) & 0xFF for i, b in enumerate(data)):
            self.write_error_count += 1
        return True


def one_wire_image(name: str, vid: int, pid: int, revision: str = "A") -> bytes:
    """A deck's 1-wire memory contents in the deck-info format cflib's ``OWElement`` reads:
    header ``0xEB``, used pins, vid, pid, CRC; then the elements (board name, revision) with
    their version, length and CRC; the rest of the 112 bytes erased (0xFF)."""
    header = struct.pack("<BIBB", 0xEB, 0, vid, pid)
    header += bytes((zlib.crc32(header) & 0xFF,))
    elements = b""
    for eid, text in ((1, name), (2, revision)):
        raw = text.encode("latin-1")
        elements += bytes((eid, len(raw))) + raw
    body = bytes((0, len(elements))) + elements
    body += bytes((zlib.crc32(body) & 0xFF,))
    image = header + body
    return image + b"\xff" * (OW_MAX_SIZE - len(image))


@dataclass
class OneWireMemory:
    """The 1-wire memory of an attached deck (``deck_backend_onewire.c``): 112 bytes, read
    and written within bounds; its contents live in ``persistent`` (they are an EEPROM)."""

    deck: str
    index: int
    persistent: dict[str, object] = field(repr=False)
    mem_type: int = MEM_TYPE_OW

    def __post_init__(self) -> None:
        key = f"onewire:{self.deck}"
        stored = self.persistent.get(key)
        if not isinstance(stored, bytearray):
            vid, pid = DECK_IDS.get(self.deck, (0xBC, 0xFF))
            stored = bytearray(one_wire_image(self.deck, vid, pid))
            self.persistent[key] = stored
        self.data = stored

    def size(self) -> int:
        return OW_MAX_SIZE

    def serial(self) -> bytes:
        # a DS28E05 ROM id: family 0x0D, six id bytes (the deck's position), a CRC byte
        rom = bytes((0x0D, self.index + 1, 0, 0, 0, 0, 0xBC))
        return rom + bytes((zlib.crc32(rom) & 0xFF,))

    def read(self, addr: int, length: int) -> bytes | None:
        if addr + length > OW_MAX_SIZE:
            return None
        return bytes(self.data[addr : addr + length])

    def write(self, addr: int, data: bytes) -> bool:
        if addr + len(data) > OW_MAX_SIZE:
            return False
        self.data[addr : addr + len(data)] = data
        return True


class DeckMemory:
    """``deck_memory.c``: the info section (byte 0 the version, then 2 x 32 bytes per deck)
    and a section per deck memory.  No simulated deck has a deck memory (firmware, bitstream),
    so every deck's info is zeros (not valid), a deck section cannot be read or written, and
    command writes are accepted and do nothing."""

    mem_type = MEM_TYPE_DECK_MEM

    def __init__(self, n_decks: int) -> None:
        self.n_decks = n_decks

    def size(self) -> int:
        return _DECK_MEM_MAX_SIZE * (_DECK_MAX_COUNT + 1)

    def serial(self) -> bytes:
        return b""

    def read(self, addr: int, length: int) -> bytes | None:
        if addr // _DECK_MEM_MAX_SIZE != 0:
            return None  # a deck section: no deck has a readable memory
        out = bytearray(length)
        if addr == 0 and length:
            out[0] = _DECK_MEM_VERSION
        return bytes(out)

    def write(self, addr: int, data: bytes) -> bool:
        return addr // _DECK_MEM_MAX_SIZE == 0  # commands for decks that have none


class DeckCtrlDfuMemory:
    """``deckctrl_dfu_memory.c`` with no deck-ctrl deck: version 1, 0 deck-ctrl decks, status
    "can enable DFU"; the DFU window fails (no device answers)."""

    mem_type = MEM_TYPE_DECKCTRL_DFU

    def size(self) -> int:
        return _DFU_MEM_OFFSET + _DFU_MEM_SIZE

    def serial(self) -> bytes:
        return b""

    def read(self, addr: int, length: int) -> bytes | None:
        if addr >= _DFU_MEM_OFFSET:
            return None
        fixed = {0: _DFU_VERSION, 1: 0, 2: _DFU_STATUS_CAN_ENABLE}
        return bytes(fixed.get(addr + i, 0) for i in range(length))

    def write(self, addr: int, data: bytes) -> bool:
        if addr >= _DFU_MEM_OFFSET:
            return False
        # the command byte (3) may not ask for both "enter firmware" and "enter DFU"
        return all(not (addr + i == 3 and v & 0x03 == 0x03) for i, v in enumerate(data))


_H = TypeVar("_H")


class MemorySubsystem:
    """Every memory of one drone, in the firmware's registration order (see the module
    docstring).

    Parameters
    ----------
    high_level
        Returns the drone's current high-level commander (its trajectory memory).
    decks
        The attached decks (``deck.*`` parameter names): one 1-wire memory each.
    persistent
        The drone's store that survives a reboot (EEPROM, 1-wire contents, Lighthouse
        storage).

    Attributes
    ----------
    lighthouse
        The Lighthouse blocks and their storage (present whether or not the deck is: the
        firmware builds them in; only the deck lists the memory).
    led_ring, led_timing
        The LED ring's memories when ``bcLedRing`` is attached, else None.
    """

    def __init__(
        self,
        high_level: Callable[[], HighLevelCommander],
        decks: tuple[str, ...] = (),
        persistent: dict[str, object] | None = None,
    ) -> None:
        store: dict[str, object] = {} if persistent is None else persistent
        self.eeprom = EepromMemory(store)
        self.tester = MemoryTester()
        self.handlers: list[MemoryHandler] = [
            self.eeprom,
            TrajectoryMemory(high_level),
            self.tester,
        ]
        self.handlers += [OneWireMemory(d, i, store) for i, d in enumerate(decks)]
        self.handlers += [DeckMemory(len(decks)), DeckCtrlDfuMemory()]
        # deck.c deckInit: the drivers' init runs after deck memory and DFU registered theirs
        self.lighthouse = LighthouseState(store)
        for deck in decks:
            self.handlers += deck_driver_memories(deck, self.lighthouse)
        self.led_ring: LedRingMemory | None = self._first(LedRingMemory)
        self.led_timing: LedTimingMemory | None = self._first(LedTimingMemory)

    def _first(self, kind: type[_H]) -> _H | None:
        return next((h for h in self.handlers if isinstance(h, kind)), None)

    def __len__(self) -> int:
        return len(self.handlers)

    def handler(self, mem_id: int) -> MemoryHandler | None:
        return self.handlers[mem_id] if 0 <= mem_id < len(self.handlers) else None

    def read(self, mem_id: int, addr: int, length: int) -> bytes | None:
        """``memRead``: the bytes, or None where the firmware answers ``EIO``."""
        h = self.handler(mem_id)
        return None if h is None else h.read(addr, length)

    def write(self, mem_id: int, addr: int, data: bytes) -> bool:
        """``memWrite``: False where the firmware answers ``EIO``."""
        h = self.handler(mem_id)
        return False if h is None else h.write(addr, data)
