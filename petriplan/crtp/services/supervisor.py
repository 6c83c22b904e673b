"""Port 9, the supervisor.

=========  ==============================  ==================================================
channel    request                         reply
=========  ==============================  ==================================================
0 info     ``[0x0C]`` state bitfield        ``[0x8C, bits u16]`` (bits of ``supervisor.info``:
                                           0 can be armed, 1 armed, 2 auto-armed, 3 can fly,
                                           4 flying, 5 tumbled, 6 locked, 7 crashed, 8 high-
                                           level active, 9 trajectory finished, 10 high-level
                                           disabled)
           ``[n]``, n = 1..11: bit n-1      ``[0x80 | n, 0 or 1]``
1 command  ``[1, arm]`` arm / disarm        ``[0x81, success, is_armed]``
           ``[2]`` crash recovery           ``[0x82, success, recovered]``
           ``[3]`` emergency stop           none (the supervisor locks)
           ``[4]`` e-stop watchdog ping     none (after the first ping, a gap over 1 s is an
                                           emergency stop)
=========  ==============================  ==================================================

Other requests get no reply (as the firmware).
"""

from __future__ import annotations

import struct

from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["SupervisorService"]

CH_INFO, CH_COMMAND = 0, 1
CMD_ARM, CMD_RECOVER, CMD_ESTOP, CMD_ESTOP_WATCHDOG = 1, 2, 3, 4
CMD_GET_STATE_BITFIELD = 0x0C
RESPONSE = 0x80


class SupervisorService(Service):
    port = Port.SUPERVISOR

    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if not data:
            return
        cmd = data[0]
        v = self.vehicle
        sup = v.supervisor
        if packet.channel == CH_INFO:
            bits = v.info_bits()
            if cmd == CMD_GET_STATE_BITFIELD:
                self.send(packet.reply(struct.pack("<BH", RESPONSE | cmd, bits)))
            elif 1 <= cmd <= 11:
                self.send(packet.reply(bytes((RESPONSE | cmd, (bits >> (cmd - 1)) & 1))))
        elif packet.channel == CH_COMMAND:
            if cmd == CMD_ARM and len(data) >= 2:
                ok = sup.request_arming(bool(data[1]))
                self.send(packet.reply(bytes((RESPONSE | cmd, int(ok), int(sup.armed)))))
            elif cmd == CMD_RECOVER:
                ok = sup.request_crash_recovery()
                self.send(packet.reply(bytes((RESPONSE | cmd, int(ok), int(not sup.crashed)))))
            elif cmd == CMD_ESTOP:
                sup.emergency_stop_requested = True
            elif cmd == CMD_ESTOP_WATCHDOG:
                sup.notify_emergency_stop_watchdog(v.now_ms)
