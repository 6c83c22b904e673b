"""Port 15, link control.

=======  ==================  ===============================================================
channel  request             reply
=======  ==================  ===============================================================
0 echo   any payload         the same payload (cflib's link statistics ping ``[0x00, f64]``)
1 source any                 ``"Bitcraze Crazyflie"`` padded with NULs to 30 bytes (cflib
                             checks the first 18 bytes to enable protocol versioning)
2 sink   any                 none
3 null   (dropped by the transport / router)
=======  ==================  ===============================================================
"""

from __future__ import annotations

from petriplan.crtp.packet import MAX_DATA_SIZE, CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["LinkService", "SOURCE_STRING"]

SOURCE_STRING = b"Bitcraze Crazyflie"
CH_ECHO, CH_SOURCE, CH_SINK = 0, 1, 2


class LinkService(Service):
    port = Port.LINK

    def handle(self, packet: CRTPPacket) -> None:
        if packet.channel == CH_ECHO:
            self.send(packet.reply(packet.data))
        elif packet.channel == CH_SOURCE:
            self.send(packet.reply(SOURCE_STRING.ljust(MAX_DATA_SIZE, b"\0")))
