"""Port 5, logging: TOC v2, log blocks and their periodic data.

Channel 0, TOC (same commands as the parameter TOC; see :mod:`.toc`)::

    [3]            -> [3, count u16, crc u32, max_blocks=16, max_ops=128]   (9 bytes)
    [2, id u16]    -> [2, id u16, type, group\\0, name\\0]   or [2] when out of range

Log types (TOC and fetch nibble): 1 uint8, 2 uint16, 3 uint32, 4 int8, 5 int16, 6 int32,
7 float, 8 FP16.

Channel 1, block control; every request is answered ``[cmd, block_id, errno]`` (3 bytes)::

    2 DELETE    [2, id]                          ENOENT if no such block
    3 START     [3, id, period]                  period in 10 ms units; 0 = one sample now
    4 STOP      [4, id]                          ENOENT if no such block
    5 RESET     [5]                              deletes every block
    6 CREATE_V2 [6, id, (fetch u8, var u16)...]  EEXIST, ENOMEM (16 blocks / 128 variables),
                                                 then as APPEND
    7 APPEND_V2 [7, id, (fetch u8, var u16)...]  ENOENT (block or variable), E2BIG (over 26
                                                 data bytes), ENOMEM, EINVAL (bad fetch type)
    8 START_V2  [8, id, period_ms u16]
    other                                        ENOEXEC

The fetch byte is ``fetch_type | stored_type << 4`` (cflib); the low nibble is the type sent.
As in the firmware, a create whose variables fail half-way keeps the block and the variables
added before the failure.

Channel 2, data (sent while a block is started, every period)::

    [block_id, t0, t1, t2, values...]    t = 24-bit little-endian firmware tick [ms]

Values are converted like the firmware: float to an integer type truncates and wraps; FP16
saturates.  A block's payload is packed with one precompiled ``struct`` format; only when that
fails (a value an integer type or FP16 must convert) is it packed value by value.  The values
come from the vehicle's :meth:`~petriplan.crtp.firmware.vehicle.VirtualCrazyflie.log_row`:
periodic samples from the tick's columns shared by all drones, a one-shot sample (period 0)
from the drone as it is at that moment.  Periods
are served at the 10 ms control-step resolution.  A new client (address) resets all blocks.
Deviation: raw-memory variables (id 0xFFFF) are refused with ENOENT.
"""

from __future__ import annotations

import errno
import math
import struct
from dataclasses import dataclass, field

from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service
from petriplan.crtp.services.toc import (
    CMD_TOC_INFO_V2,
    CMD_TOC_ITEM_V2,
    check_names,
    item_answer,
    toc_crc,
)

__all__ = ["LogService", "LOG_TYPES", "MAX_BLOCKS", "MAX_OPS", "MAX_BLOCK_BYTES"]

CH_TOC, CH_CONTROL, CH_DATA = 0, 1, 2
CMD_DELETE, CMD_START, CMD_STOP, CMD_RESET = 2, 3, 4, 5
CMD_CREATE_V2, CMD_APPEND_V2, CMD_START_V2 = 6, 7, 8
MAX_BLOCKS = 16
MAX_OPS = 128
MAX_BLOCK_BYTES = 26
MEMORY_VARIABLE = 0xFFFF

#: log type code -> (C type name, struct format).
LOG_TYPES: dict[int, tuple[str, str]] = {
    1: ("uint8", "<B"),
    2: ("uint16", "<H"),
    3: ("uint32", "<I"),
    4: ("int8", "<b"),
    5: ("int16", "<h"),
    6: ("int32", "<i"),
    7: ("float", "<f"),
    8: ("FP16", "<e"),
}
_CODE_BY_CTYPE = {name: code for code, (name, _) in LOG_TYPES.items()}
_SIZES = {code: struct.calcsize(fmt) for code, (_, fmt) in LOG_TYPES.items()}
_FP16_MAX = 65504.0
_FLOAT32_MAX = 3.4028234663852886e38


def _pack(value: float | int, code: int) -> bytes:
    """``value`` in log type ``code``, converted as the firmware's C code converts it."""
    if code == 7:
        v = float(value)
        if math.isfinite(v) and abs(v) > _FLOAT32_MAX:
            v = math.copysign(math.inf, v)  # out of float32 range
        return struct.pack("<f", v)
    if code == 8:
        v = float(value)
        if math.isfinite(v):
            v = min(max(v, -_FP16_MAX), _FP16_MAX)
        return struct.pack("<e", v)
    if isinstance(value, float):
        value = int(value) if math.isfinite(value) else 0
        value = min(max(value, -(2**31)), 2**31 - 1)
    size = _SIZES[code]
    return (int(value) & ((1 << (8 * size)) - 1)).to_bytes(size, "little")


@dataclass
class _Block:
    ops: list[tuple[int, int]] = field(default_factory=list)  # (variable id, fetch type)
    period_ms: int = 0
    started: bool = False
    next_due_ms: int = 0
    #: the data packet's format and the variables' full names, cached (None: recompute)
    layout: tuple[struct.Struct, tuple[str, ...]] | None = None

    def length(self) -> int:
        return sum(_SIZES[code] for _, code in self.ops)


class LogService(Service):
    port = Port.LOGGING

    def __init__(self, vehicle, send) -> None:
        super().__init__(vehicle, send)
        self._vars = vehicle.log_entries
        entries = [(_CODE_BY_CTYPE[v.c_type], v.group, v.name) for v in self._vars]
        check_names(entries)
        self._entries = entries
        self.crc = toc_crc(b"petriplan-log-toc-v2\0", entries)
        self._blocks: dict[int, _Block] = {}
        #: TOC item requests answered (the cache test counts them).
        self.item_requests = 0

    @property
    def blocks(self) -> dict[int, _Block]:
        return self._blocks

    def on_new_connection(self) -> None:
        self._blocks.clear()

    # -- dispatch ---------------------------------------------------------------------
    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if not data:
            return
        if packet.channel == CH_TOC:
            if data[0] == CMD_TOC_INFO_V2:
                self.send(
                    packet.reply(
                        struct.pack(
                            "<BHIBB",
                            CMD_TOC_INFO_V2,
                            len(self._vars),
                            self.crc,
                            MAX_BLOCKS,
                            MAX_OPS,
                        )
                    )
                )
            elif data[0] == CMD_TOC_ITEM_V2 and len(data) >= 3:
                self.item_requests += 1
                self.send(packet.reply(item_answer(data, self._entries)))
        elif packet.channel == CH_CONTROL:
            cmd = data[0]
            block_id = data[1] if len(data) > 1 else 0
            err = self._control(cmd, block_id, data)
            self.send(packet.reply(bytes((cmd, block_id, err))))

    def _control(self, cmd: int, block_id: int, data: bytes) -> int:
        if cmd == CMD_RESET:
            self._blocks.clear()
            return 0
        if len(data) < 2:
            return errno.EINVAL
        if cmd == CMD_CREATE_V2:
            if block_id in self._blocks:
                return errno.EEXIST
            if len(self._blocks) >= MAX_BLOCKS:
                return errno.ENOMEM
            self._blocks[block_id] = _Block()
            return self._append(block_id, data[2:])
        if cmd == CMD_APPEND_V2:
            return self._append(block_id, data[2:])
        block = self._blocks.get(block_id)
        if cmd not in (CMD_DELETE, CMD_START, CMD_STOP, CMD_START_V2):
            return errno.ENOEXEC
        if block is None:
            return errno.ENOENT
        if cmd == CMD_DELETE:
            del self._blocks[block_id]
        elif cmd == CMD_STOP:
            block.started = False
        else:
            if cmd == CMD_START:
                period = 10 * (data[2] if len(data) > 2 else 0)
            elif len(data) >= 4:
                (period,) = struct.unpack_from("<H", data, 2)
            else:
                return errno.EINVAL
            if period == 0:
                self._emit(block_id, block, fresh=True)
            else:
                block.period_ms = period
                block.started = True
                block.next_due_ms = self.vehicle.now_ms + period
        return 0

    def _append(self, block_id: int, settings: bytes) -> int:
        block = self._blocks.get(block_id)
        if block is None:
            return errno.ENOENT
        used = sum(len(b.ops) for b in self._blocks.values())
        for k in range(0, len(settings) - 2, 3):
            fetch, var_id = settings[k], struct.unpack_from("<H", settings, k + 1)[0]
            code = fetch & 0x0F
            if code not in LOG_TYPES:
                return errno.EINVAL
            if block.length() + _SIZES[code] > MAX_BLOCK_BYTES:
                return errno.E2BIG
            if used >= MAX_OPS:
                return errno.ENOMEM
            if var_id == MEMORY_VARIABLE or var_id >= len(self._vars):
                return errno.ENOENT
            block.ops.append((var_id, code))
            block.layout = None
            used += 1
        return 0

    # -- data -------------------------------------------------------------------------
    def _layout(self, block: _Block) -> tuple[struct.Struct, tuple[str, ...]]:
        if block.layout is None:
            fmt = "<BHB" + "".join(LOG_TYPES[code][1][1:] for _, code in block.ops)
            names = tuple(self._vars[var_id].full_name for var_id, _ in block.ops)
            block.layout = (struct.Struct(fmt), names)
        return block.layout

    def _emit(self, block_id: int, block: _Block, *, fresh: bool = False) -> None:
        ts = self.vehicle.now_ms & 0xFFFFFF
        packer, names = self._layout(block)
        row = self.vehicle.log_row(names, fresh=fresh)
        try:  # the usual case: floats to float, integers in range
            payload = packer.pack(block_id, ts & 0xFFFF, ts >> 16, *row)
        except (struct.error, OverflowError):  # convert value by value, as the firmware does
            payload = bytes((block_id, ts & 0xFF, (ts >> 8) & 0xFF, ts >> 16)) + b"".join(
                _pack(v, code) for v, (_, code) in zip(row, block.ops, strict=True)
            )
        self.send(CRTPPacket.unchecked(Port.LOGGING, CH_DATA, payload))

    def on_step(self) -> None:
        now = self.vehicle.now_ms
        for block_id, block in self._blocks.items():
            if block.started and now >= block.next_due_ms:
                self._emit(block_id, block)
                block.next_due_ms += block.period_ms
                if block.next_due_ms <= now:  # after a stall: no burst of stale samples
                    block.next_due_ms = now + block.period_ms
