"""Port 13, platform services.

Channel 0, platform commands (the reply is the request, modified as listed):

====  ========================  ===========================================================
cmd   request                   reply
====  ========================  ===========================================================
0     continuous wave ``[0, on]``  unchanged (no radio to drive)
1     arm ``[1, arm]`` (deprecated) ``[1, success, is_armed]``
2     crash recovery ``[2]``    ``[2, success, recovered]``
3     user notification         empty payload
else  anything                  unchanged
====  ========================  ===========================================================

Channel 1, versions: ``[0]`` gives ``[0, version int32 LE]`` (CRTP protocol version 12, as
the firmware 2026.04 and 2026.08); ``[1]`` gives ``[1] + b"2026.08+sim"``; ``[2]`` gives
``[2] + b"Crazyflie 2.0 (sim)"``; other commands get no reply (as the firmware).
Channel 2, the app channel: the simulated drone runs the firmware's app-channel example
(examples/app_appchannel_test, ``appchannel_test.c``): a packet is read as three float32
``x, y, z`` (bytes beyond 12 ignored, missing ones zero) and answered on channel 2 with their
sum as one float32; the console prints ``HELLOWORLD: App channel received x: ...``.
"""

from __future__ import annotations

import struct

from petriplan.crtp.firmware.vehicle import DEVICE_TYPE, FIRMWARE_VERSION
from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["PlatformService", "PROTOCOL_VERSION", "FIRMWARE_VERSION", "DEVICE_TYPE"]

PROTOCOL_VERSION = 12
CH_COMMAND, CH_VERSION, CH_APP = 0, 1, 2
CMD_CONT_WAVE, CMD_ARM, CMD_RECOVER, CMD_NOTIFY = 0, 1, 2, 3
VER_PROTOCOL, VER_FIRMWARE, VER_DEVICE = 0, 1, 2


class PlatformService(Service):
    port = Port.PLATFORM

    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if packet.channel == CH_COMMAND:
            self.send(packet.reply(self._command(data)))
        elif packet.channel == CH_VERSION and data:
            cmd = data[0]
            if cmd == VER_PROTOCOL:
                self.send(packet.reply(struct.pack("<Bi", VER_PROTOCOL, PROTOCOL_VERSION)))
            elif cmd == VER_FIRMWARE:
                self.send(packet.reply(bytes((VER_FIRMWARE,)) + FIRMWARE_VERSION))
            elif cmd == VER_DEVICE:
                self.send(packet.reply(bytes((VER_DEVICE,)) + DEVICE_TYPE))
        elif packet.channel == CH_APP:
            x, y, z = struct.unpack("<fff", data[:12].ljust(12, b"\0"))
            self.vehicle.debug_print(
                "HELLOWORLD", f"App channel received x: {x:f}, y: {y:f}, z: {z:f}\n"
            )
            total = struct.unpack("<f", struct.pack("<f", x))[0]  # float32 sums, as in C
            for v in (y, z):
                total = struct.unpack("<f", struct.pack("<f", total + v))[0]
            self.send(packet.reply(struct.pack("<f", total)))

    def _command(self, data: bytes) -> bytes:
        if not data:
            return data
        sup = self.vehicle.supervisor
        cmd = data[0]
        if cmd == CMD_ARM:
            ok = sup.request_arming(bool(data[1])) if len(data) >= 2 else False
            return bytes((CMD_ARM, int(ok), int(sup.armed)))
        if cmd == CMD_RECOVER:
            ok = sup.request_crash_recovery()
            return bytes((CMD_RECOVER, int(ok), int(not sup.crashed)))
        if cmd == CMD_NOTIFY:
            return b""
        return data
