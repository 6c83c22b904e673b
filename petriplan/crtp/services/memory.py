"""Port 4, memories: the simulated drone has none.

=======  =================================  ================================================
channel  request                            reply
=======  =================================  ================================================
0 info   ``[1]`` number of memories          ``[1, 0]``
         ``[2, id]`` details                 ``[2, id]`` (no such memory)
1 read   ``[id, addr u32, length]``          ``[id, addr u32, EIO]``
2 write  ``[id, addr u32, data...]``         ``[id, addr u32, EIO]``
=======  =================================  ================================================

cflib's connection sequence only asks for the number; zero ends the memory step.
"""

from __future__ import annotations

import errno

from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["MemoryService"]

CH_INFO, CH_READ, CH_WRITE = 0, 1, 2
CMD_INFO_NBR, CMD_INFO_DETAILS = 1, 2


class MemoryService(Service):
    port = Port.MEM

    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if packet.channel == CH_INFO and data:
            if data[0] == CMD_INFO_NBR:
                self.send(packet.reply(bytes((CMD_INFO_NBR, 0))))
            elif data[0] == CMD_INFO_DETAILS and len(data) >= 2:
                self.send(packet.reply(bytes((CMD_INFO_DETAILS, data[1]))))
        elif packet.channel in (CH_READ, CH_WRITE) and len(data) >= 5:
            self.send(packet.reply(data[:5] + bytes((errno.EIO,))))
