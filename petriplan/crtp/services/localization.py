"""Port 6, localization: only the legacy emergency-stop messages of the generic channel.

Channel 1 ``[3]`` is an emergency stop and ``[4]`` an emergency-stop watchdog ping (what
cflib's ``supervisor`` sends to firmware older than protocol 12); no replies.  External
position and pose (channel 0, generic types 2, 8, 9...) are dropped: the simulated estimate
is the simulator's own.
"""

from __future__ import annotations

from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["LocalizationService"]

CH_GENERIC = 1
EMERGENCY_STOP, EMERGENCY_STOP_WATCHDOG = 3, 4


class LocalizationService(Service):
    port = Port.LOCALIZATION

    def handle(self, packet: CRTPPacket) -> None:
        if packet.channel != CH_GENERIC or not packet.data:
            return
        if packet.data[0] == EMERGENCY_STOP:
            self.vehicle.supervisor.emergency_stop_requested = True
        elif packet.data[0] == EMERGENCY_STOP_WATCHDOG:
            self.vehicle.supervisor.notify_emergency_stop_watchdog(self.vehicle.now_ms)
