"""Port 3, channel 0: the legacy roll / pitch / yaw-rate / thrust setpoint.

Payload ``<fffH`` (14 bytes): ``roll [deg], pitch [deg], yaw rate [deg/s], thrust (uint16)``.
No reply.  Decoding follows the firmware's ``crtp_commander_rpyt.c`` in its default flight
modes (roll and pitch angle, yaw rate):

* roll and pitch are used as received: cflib's ``send_setpoint`` has already negated the
  pitch, so the value is in the firmware's legacy frame (positive = nose up), which is what
  :class:`~petriplan.drone.AttitudeSetpoint` takes;
* the yaw rate is negated ("legacy rate input is inverted"): a positive ``send_setpoint``
  yaw rate turns the drone clockwise;
* **thrust lock**: the decoder starts locked and re-locks whenever the commander's priority
  is ``DISABLE``; a packet with thrust 0 unlocks it.  While locked, or below 1000, the thrust
  is 0; it is capped at 60000;
* the setpoint enters the commander with the CRTP priority (which stops the high-level
  planner).

Malformed packets (shorter than 14 bytes, non-finite numbers) are dropped.
"""

from __future__ import annotations

import logging
import math
import struct

from petriplan.crtp.firmware import Priority
from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service
from petriplan.drone import AttitudeSetpoint
from petriplan.errors import InputError

__all__ = ["CommanderService", "RPYT"]

logger = logging.getLogger(__name__)

RPYT = struct.Struct("<fffH")


class CommanderService(Service):
    port = Port.COMMANDER

    def __init__(self, vehicle, send) -> None:
        super().__init__(vehicle, send)
        #: True until a zero-thrust packet arrives (``thrustLocked`` in the firmware).
        self.thrust_locked = True

    def handle(self, packet: CRTPPacket) -> None:
        if packet.channel != 0 or len(packet.data) < RPYT.size:
            return
        roll, pitch, yaw, thrust = RPYT.unpack_from(packet.data)
        commander = self.vehicle.commander
        if commander.priority == Priority.DISABLE:
            self.thrust_locked = True
        if thrust == 0:
            self.thrust_locked = False
        if self.thrust_locked:
            thrust = 0
        if not all(math.isfinite(v) for v in (roll, pitch, yaw)):
            logger.debug("RPYT setpoint with non-finite values dropped")
            return
        try:
            sp = AttitudeSetpoint(roll, pitch, -yaw, float(thrust))
        except InputError:  # pragma: no cover - finite values and uint16 thrust always fit
            return
        commander.set_setpoint(sp, Priority.CRTP, self.vehicle.now_ms)
