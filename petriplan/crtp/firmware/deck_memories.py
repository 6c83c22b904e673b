"""The memories deck drivers register at deck init: the LED ring's and the Lighthouse deck's.

Behaviour of the firmware at 2a18fc29 (read, not copied):

* ``src/deck/drivers/src/ledring12.c`` (``ledring12Init``): two memories, in this order,

  - ``MEM_TYPE_LED12`` (0x10), 24 bytes: one RGB565 colour per LED of the 12, high byte
    first (cflib's ``LEDDriverMemory`` writes them, the ``virtualMemEffect``, ``ring.effect``
    13, shows them); RAM, zeros (black) at every boot;
  - ``MEM_TYPE_LEDMEM`` (0x17, cflib ``TYPE_DRIVER_LEDTIMING``), size 44 (a 4-byte hash and
    ten 4-byte timings), of which the ten timings (40 bytes) can be read and written: per
    timing a duration in 1/25 s, an RGB565 colour, and a byte with the LED (4 bits, 0 all),
    fade (1 bit) and rotation speed (3 bits) (cflib's ``LEDTimingsDriverMemory``; effect 17).

* ``src/modules/src/lighthouse/lighthouse_position_est.c`` (registered by ``lighthouseCoreInit``
  from the Lighthouse deck's init, ``src/deck/drivers/src/lighthouse.c``): ``MEM_TYPE_LH``
  (0x14), size ``0x1000 + 4 x 61``: the geometry of base station ``n`` (origin and rotation,
  12 floats, a valid flag: 49 bytes) at page ``n`` (``n * 0x100``), its calibration (two
  sweeps of 7 floats, a uid, a valid flag: 61 bytes) at ``0x1000 + n * 0x100``, for the
  ``CONFIG_DECK_LIGHTHOUSE_MAX_N_BS`` = 4 base stations of a default build; anything else
  fails.  A write clears the block's valid flag before copying (the flag is the block's last
  byte, so a whole-block write sets it).  The blocks are RAM; ``lighthouse_storage.c`` stores
  them when asked (``LH_PERSIST_DATA``, localization port: :meth:`LighthouseState.persist`)
  under the keys ``lh/sys/0/geo/<n>`` / ``lh/sys/0/cal/<n>``, and at boot loads what is stored
  (here: ``persistent["lighthouse"]``, which survives a reboot).  The system type
  (``lighthouse.systemType``, 1 = LH1, 2 = LH2, default 2) is stored too; changing it clears
  the blocks in RAM (``lighthouseUpdateSystemType``).
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = [
    "MEM_TYPE_LED12",
    "MEM_TYPE_LH",
    "MEM_TYPE_LEDMEM",
    "LED_COUNT",
    "LED_TIMINGS",
    "LH_MAX_BS",
    "LH_GEOMETRY_SIZE",
    "LH_CALIBRATION_SIZE",
    "LH_CALIB_START",
    "LH_PAGE_SIZE",
    "LedTiming",
    "LedRingMemory",
    "LedTimingMemory",
    "LighthouseState",
    "LighthouseMemory",
    "rgb565_to_rgb888",
    "deck_driver_memories",
]

MEM_TYPE_LED12 = 0x10
MEM_TYPE_LH = 0x14
MEM_TYPE_LEDMEM = 0x17

#: ``CONFIG_DECK_LEDRING_NBR_LEDS`` of a default build
LED_COUNT = 12
#: ``LEDRING_TIME_MEM_SIZE``: timings in the LED timing memory
LED_TIMINGS = 10
_TIMING_SIZE = 4
_TIMING_HASH_SIZE = 4  # the ``hash`` word before the timings (counted in the size only)

#: ``CONFIG_DECK_LIGHTHOUSE_MAX_N_BS`` of a default build
LH_MAX_BS = 4
LH_PAGE_SIZE = 0x100
LH_CALIB_START = 0x1000
#: ``sizeof(baseStationGeometry_t)``: origin (3 floats), rotation (9 floats), valid
LH_GEOMETRY_SIZE = 12 * 4 + 1
#: ``sizeof(lighthouseCalibration_t)``: 2 sweeps x 7 floats, uid (uint32), valid
LH_CALIBRATION_SIZE = 2 * 7 * 4 + 4 + 1
LH_SYSTEM_V1, LH_SYSTEM_V2 = 1, 2
_LH_STORE = "lighthouse"  # this module's key in the drone's persistent store
_KEY_VERSION, _STORAGE_VERSION = "lh/ver", b"1\0"
_KEY_TYPE = "lh/sys/0/type"


def rgb565_to_rgb888(hi: int, lo: int) -> tuple[int, int, int]:
    """One RGB565 colour (high byte first) as the 8-bit RGB ``virtualMemEffect`` shows."""
    r5, g6, b5 = hi >> 3, ((hi & 0x07) << 3) | (lo >> 5), lo & 0x1F
    return (r5 * 527 + 23) >> 6, (g6 * 259 + 33) >> 6, (b5 * 527 + 23) >> 6


class _Buffer:
    """A RAM buffer read and written within ``limit`` bytes (``size`` is what is listed)."""

    mem_type = -1

    def __init__(self, size: int, limit: int) -> None:
        self.data = bytearray(size)
        self._size, self._limit = size, limit

    def size(self) -> int:
        return self._size

    def serial(self) -> bytes:
        return b""

    def read(self, addr: int, length: int) -> bytes | None:
        if addr + length > self._limit:
            return None
        return bytes(self.data[addr : addr + length])

    def write(self, addr: int, data: bytes) -> bool:
        if addr + len(data) > self._limit:
            return False
        self.data[addr : addr + len(data)] = data
        return True


class LedRingMemory(_Buffer):
    """``MEM_TYPE_LED12``: the LED ring's 12 RGB565 colours (24 bytes, black at boot)."""

    mem_type = MEM_TYPE_LED12

    def __init__(self) -> None:
        super().__init__(2 * LED_COUNT, 2 * LED_COUNT)

    def colors(self) -> list[tuple[int, int, int]]:
        """The 12 LEDs' colours as 8-bit RGB (as effect 13, the virtual memory, shows them)."""
        d = self.data
        return [rgb565_to_rgb888(d[2 * i], d[2 * i + 1]) for i in range(LED_COUNT)]


class LedTiming(NamedTuple):
    """One decoded timing: duration [1/25 s], RGB888 colour, LED (0 all), fade, rotation."""

    duration: int
    rgb: tuple[int, int, int]
    leds: int
    fade: bool
    rotate: int


class LedTimingMemory(_Buffer):
    """``MEM_TYPE_LEDMEM``: the LED ring's timing sequence (size 44; the 40 bytes of timings
    are readable and writable, the hash word is not)."""

    mem_type = MEM_TYPE_LEDMEM

    def __init__(self) -> None:
        n = LED_TIMINGS * _TIMING_SIZE
        super().__init__(_TIMING_HASH_SIZE + n, n)

    def timings(self) -> list[LedTiming]:
        """The stored timings up to the end mark (duration and colour 0: ``isTimeMemDone``),
        as effect 17 plays them."""
        out: list[LedTiming] = []
        for i in range(LED_TIMINGS):
            raw = self.data[i * _TIMING_SIZE : (i + 1) * _TIMING_SIZE]
            if not any(raw[:3]):
                break
            bits = raw[3]
            rgb = rgb565_to_rgb888(raw[1], raw[2])
            out.append(LedTiming(raw[0], rgb, bits & 0x0F, bool(bits & 0x10), bits >> 5))
        return out


class LighthouseState:
    """The Lighthouse blocks in RAM (``lighthouseCoreState``: geometry and calibration per
    base station) and their storage (``lighthouse_storage.c``) in ``persistent``.

    Parameters
    ----------
    persistent
        The drone's store that survives a reboot; this class keeps its entries, by the
        firmware's storage keys, in ``persistent["lighthouse"]``.
    """

    def __init__(self, persistent: dict[str, object]) -> None:
        stored = persistent.get(_LH_STORE)
        if not isinstance(stored, dict):
            stored = persistent[_LH_STORE] = {}
        self.storage: dict[str, bytes] = stored
        self.geometry = [bytearray(LH_GEOMETRY_SIZE) for _ in range(LH_MAX_BS)]
        self.calibration = [bytearray(LH_CALIBRATION_SIZE) for _ in range(LH_MAX_BS)]
        self.system_type = LH_SYSTEM_V2
        self._boot()

    def _boot(self) -> None:
        """``lighthouseCoreInit`` and the start of ``lighthouseCoreTask``: the stored system
        type, the storage version (written when missing), then the stored blocks."""
        stored_type = self.storage.get(_KEY_TYPE)
        if stored_type is not None and len(stored_type) == 1:
            self.system_type = stored_type[0]
        self.storage.setdefault(_KEY_VERSION, _STORAGE_VERSION)
        for bs in range(LH_MAX_BS):
            for blocks, kind in ((self.geometry, "geo"), (self.calibration, "cal")):
                raw = self.storage.get(_key(kind, bs))
                if raw is not None and len(raw) == len(blocks[bs]):
                    blocks[bs][:] = raw

    def geometry_valid(self, bs: int) -> bool:
        """The valid flag of base station ``bs``'s geometry."""
        return bool(self.geometry[bs][-1])

    def calibration_valid(self, bs: int) -> bool:
        """The valid flag of base station ``bs``'s calibration."""
        return bool(self.calibration[bs][-1])

    def persist(self, geo_mask: int, calib_mask: int) -> bool:
        """``LH_PERSIST_DATA``: store the blocks of the base stations whose bits are set (of
        the first :data:`LH_MAX_BS`; higher bits are ignored).  True: stored."""
        for bs in range(LH_MAX_BS):
            if geo_mask >> bs & 1:
                self.storage[_key("geo", bs)] = bytes(self.geometry[bs])
            if calib_mask >> bs & 1:
                self.storage[_key("cal", bs)] = bytes(self.calibration[bs])
        return True

    def set_system_type(self, value: int) -> None:
        """``lighthouse.systemType``: a change to LH1 or LH2 clears the blocks in RAM and is
        stored; the same type changes nothing; another value is kept and changes nothing."""
        previous, self.system_type = self.system_type, int(value)
        if self.system_type not in (LH_SYSTEM_V1, LH_SYSTEM_V2) or self.system_type == previous:
            return
        for block in (*self.geometry, *self.calibration):
            block[:] = bytes(len(block))
        self.storage[_KEY_TYPE] = bytes((self.system_type,))


def _key(kind: str, bs: int) -> str:
    """``generateStorageKey``: ``lh/sys/0/geo/<n>`` or ``lh/sys/0/cal/<n>``."""
    return f"lh/sys/0/{kind}/{bs}"


class LighthouseMemory:
    """``MEM_TYPE_LH`` over a :class:`LighthouseState` (see the module docstring)."""

    mem_type = MEM_TYPE_LH

    def __init__(self, state: LighthouseState) -> None:
        self.state = state

    def size(self) -> int:
        return LH_CALIB_START + LH_MAX_BS * LH_CALIBRATION_SIZE

    def serial(self) -> bytes:
        return b""

    def _block(self, addr: int, length: int) -> tuple[bytearray, int] | None:
        """The block ``addr`` falls in and the offset in it, None outside every block."""
        calib = addr >= LH_CALIB_START
        index, offset = divmod(addr - LH_CALIB_START if calib else addr, LH_PAGE_SIZE)
        blocks = self.state.calibration if calib else self.state.geometry
        if index >= LH_MAX_BS or offset + length > len(blocks[index]):
            return None
        return blocks[index], offset

    def read(self, addr: int, length: int) -> bytes | None:
        found = self._block(addr, length)
        if found is None:
            return None
        block, offset = found
        return bytes(block[offset : offset + length])

    def write(self, addr: int, data: bytes) -> bool:
        found = self._block(addr, len(data))
        if found is None:
            return False
        block, offset = found
        block[-1] = 0  # invalid until the write that carries the valid flag
        block[offset : offset + len(data)] = data
        return True


def deck_driver_memories(
    deck: str, lighthouse: LighthouseState
) -> list[LedRingMemory | LedTimingMemory | LighthouseMemory]:
    """The memories deck ``deck``'s driver registers at its init, in the driver's order."""
    if deck == "bcLedRing":
        return [LedRingMemory(), LedTimingMemory()]
    if deck == "bcLighthouse4":
        return [LighthouseMemory(lighthouse)]
    return []
