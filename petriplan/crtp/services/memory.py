"""Port 4, memories: the memory subsystem of the drone (``crtp_mem.c``).

=======  =================================  ===================================================
channel  request                            reply
=======  =================================  ===================================================
0 info   ``[1]`` number of memories          ``[1, n]``
         ``[2, id]`` details                 ``[2, id, type, size u32, serial (8..12 bytes)]``;
                                             ``[2, id]`` for an id that is not registered
1 read   ``[id, addr u32, length]``          ``[id, addr u32, 0, data...]`` or
                                             ``[id, addr u32, EIO]``
2 write  ``[id, addr u32, data...]``         ``[id, addr u32, 0]`` or ``[id, addr u32, EIO]``
=======  =================================  ===================================================

The memories, their order and their read/write rules are those of
:mod:`petriplan.crtp.firmware.memory`.  Differences from the firmware, which asserts (reboots)
where these answer: an unknown memory id gets ``[2, id]`` on the info channel and ``EIO`` on
read and write; a read longer than 24 bytes (its reply would not fit a packet) and a
truncated request get ``EIO``.
"""

from __future__ import annotations

import errno
import struct

from petriplan.crtp.firmware.memory import MemorySubsystem
from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["MemoryService"]

CH_INFO, CH_READ, CH_WRITE = 0, 1, 2
CMD_INFO_NBR, CMD_INFO_DETAILS = 1, 2
MAX_READ = 24  # 30-byte payload minus the 6-byte reply header
SERIAL_MIN, SERIAL_MAX = 8, 12


class MemoryService(Service):
    port = Port.MEM

    @property
    def memory(self) -> MemorySubsystem:
        """The drone's memory subsystem (rebuilt with the firmware objects at every boot)."""
        return self.vehicle.memory

    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if packet.channel == CH_INFO and data:
            self._info(packet)
        elif packet.channel == CH_READ and len(data) >= 5:
            self.send(packet.reply(self._read(data)))
        elif packet.channel == CH_WRITE and len(data) >= 5:
            mem_id, addr = struct.unpack_from("<BI", data)
            ok = self.memory.write(mem_id, addr, bytes(data[5:]))
            self.send(packet.reply(data[:5] + bytes((0 if ok else errno.EIO,))))

    def _info(self, packet: CRTPPacket) -> None:
        data, mem = packet.data, self.memory
        if data[0] == CMD_INFO_NBR:
            self.send(packet.reply(bytes((CMD_INFO_NBR, len(mem)))))
        elif data[0] == CMD_INFO_DETAILS and len(data) >= 2:
            h = mem.handler(data[1])
            body = bytes((CMD_INFO_DETAILS, data[1]))
            if h is not None:
                serial = h.serial()[:SERIAL_MAX].ljust(SERIAL_MIN, b"\0")
                body += struct.pack("<BI", h.mem_type, h.size()) + serial
            self.send(packet.reply(body))

    def _read(self, data: bytes) -> bytes:
        mem_id, addr = struct.unpack_from("<BI", data)
        length = data[5] if len(data) >= 6 else -1
        out = None
        if 0 <= length <= MAX_READ:
            out = self.memory.read(mem_id, addr, length)
        if out is None:
            return data[:5] + bytes((errno.EIO,))
        return data[:5] + b"\0" + out
