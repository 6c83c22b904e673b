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

**cflib's closing setpoint.**  ``Crazyflie.close_link`` sends ``send_setpoint(0, 0, 0, 0)`` and
closes the link at once.  Over the Crazyradio that packet practically never leaves the PC: the
radio thread takes it from its queue, then sees the stop flag ``close`` has just set and quits
(cflib/crtp/radiodriver.py ``_RadioDriverThread.run``; ``close`` also empties the queue).
Over UDP it would arrive, take the priority back from the high-level commander (which
``notify_setpoint_stop`` had handed it, as ``MotionCommander.land`` does) and, with the
supervisor still "flying" for 2 s after the motors stopped, let the setpoint watchdog lock
the drone (supervisor_state_machine.c: level-out, then locked), so the next session could
not fly.  To behave like the radio, a zero RPYT packet that would take the priority from the
high-level commander is held until two more packets of the same connection have arrived
(cflib's link pings every 0.1 s while it is open; after ``close_link`` at most one ping still
gets out, while the UDP driver's receive thread waits for a reply to stop): then it is
applied; a new connection drops it.  Zero packets while the commander is disabled (cflib's
thrust-unlock idiom) or while RPYT setpoints already have the priority are applied at once.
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

        #: a closing-looking zero packet and the vehicle's packet count when it came
        self._held: tuple[CRTPPacket, int] | None = None

    def on_new_connection(self) -> None:
        self._held = None  # the old link is gone: its last packet never "arrived"

    def on_step(self) -> None:
        if self._held is not None and self.vehicle.packets_seen > self._held[1] + 1:
            packet, self._held = self._held[0], None
            self._apply(packet)

    def handle(self, packet: CRTPPacket) -> None:
        if packet.channel != 0 or len(packet.data) < RPYT.size:
            return
        if self._held is not None:  # a later packet: the held one was not a closing one
            held, self._held = self._held[0], None
            self._apply(held)
        priority = self.vehicle.commander.priority
        if RPYT.unpack_from(packet.data) == (0, 0, 0, 0) and Priority.DISABLE < priority < (
            Priority.CRTP
        ):
            self._held = (packet, self.vehicle.packets_seen)
            return
        self._apply(packet)

    def _apply(self, packet: CRTPPacket) -> None:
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
