"""Port 7, generic setpoints (channel 0) and meta commands (channel 1).  No replies.

Channel 0: byte 0 is the type, then the packed little-endian payload.

====  ====================  ===========================================  =====================
type  name                  payload                                      drone setpoint
====  ====================  ===========================================  =====================
0     stop                  (none)                                       ``StopSetpoint``
1     velocity world (old)  ``<ffff`` vx, vy, vz [m/s], yaw rate          velocity world, yaw
                            [deg/s]                                      rate negated
2     z distance (old)      ``<ffff`` roll, pitch [deg], yaw rate, z [m]  z distance, yaw rate
                                                                         negated
5     hover (old)           ``<ffff`` vx, vy [m/s body], yaw rate, z [m]  hover, yaw rate
                                                                         negated
6     full state            ``<hhhhhhhhhIhhh`` x, y, z [mm], vx.. [mm/s],  ``FullStateSetpoint``
                            ax.. [mm/s^2], quaternion (compressed),       (yaw from the
                            roll/pitch/yaw rate [mrad/s]                  quaternion)
7     position              ``<ffff`` x, y, z [m], yaw [deg]              ``PositionSetpoint``
8     velocity world        ``<ffff`` vx, vy, vz [m/s], yaw rate [deg/s]  ``VelocityWorld...``
9     z distance            ``<ffff`` roll, pitch [deg], yaw rate, z [m]  ``ZDistanceSetpoint``
10    hover                 ``<ffff`` vx, vy [m/s body], yaw rate, z [m]  ``HoverSetpoint``
11    manual                ``<fffHB`` roll, pitch [deg or deg/s], yaw    ``AttitudeSetpoint``
                            rate, thrust, rate flag                      (no thrust lock)
====  ====================  ===========================================  =====================

Pitch values arrive already in the firmware's legacy frame (cflib negates the pitch of
``send_setpoint_manual``; z-distance pitch is sent as given, as the firmware reads it).
Every accepted setpoint enters the commander with the CRTP priority.  Types 3 (CPPM
emulation) and 4 (altitude hold) are not implemented; they, unknown types, short payloads
and non-finite numbers are dropped.

Channel 1: ``[0, remain_valid_ms u32]`` is notify-setpoint-stop: the commander's priority
relaxes to the lowest so the high-level commander can take over again.
"""

from __future__ import annotations

import logging
import math
import struct

from petriplan.crtp.firmware import Priority
from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service
from petriplan.drone import (
    AttitudeSetpoint,
    FullStateSetpoint,
    HoverSetpoint,
    PositionSetpoint,
    StopSetpoint,
    VelocityWorldSetpoint,
    ZDistanceSetpoint,
)
from petriplan.errors import InputError

__all__ = ["GenericCommanderService", "decompress_quaternion", "quaternion_yaw_deg"]

logger = logging.getLogger(__name__)

TYPE_STOP, TYPE_VELOCITY_WORLD_LEGACY, TYPE_ZDISTANCE_LEGACY = 0, 1, 2
TYPE_HOVER_LEGACY, TYPE_FULL_STATE, TYPE_POSITION = 5, 6, 7
TYPE_VELOCITY_WORLD, TYPE_ZDISTANCE, TYPE_HOVER, TYPE_MANUAL = 8, 9, 10, 11
META_NOTIFY_SETPOINT_STOP = 0
CH_SETPOINT, CH_META = 0, 1

_FLOAT4 = struct.Struct("<ffff")
_FULL_STATE = struct.Struct("<hhhhhhhhhIhhh")
_MANUAL = struct.Struct("<fffHB")


def decompress_quaternion(packed: int) -> tuple[float, float, float, float]:
    """The unit quaternion ``(x, y, z, w)`` of the firmware's 32-bit "smallest three" code.

    Bits 31-30 give the index of the largest component (reconstructed, non-negative); the
    other three follow from the lowest bits up, in decreasing index order, 10 bits each: 9
    magnitude bits (``value = magnitude / 511 / sqrt(2)``) then a sign bit.
    """
    largest = (packed >> 30) & 0x3
    q = [0.0, 0.0, 0.0, 0.0]
    bits = packed
    total = 0.0
    for i in (3, 2, 1, 0):
        if i == largest:
            continue
        magnitude = (bits & 0x1FF) / 511.0 / math.sqrt(2.0)
        q[i] = -magnitude if (bits >> 9) & 1 else magnitude
        total += q[i] * q[i]
        bits >>= 10
    q[largest] = math.sqrt(max(0.0, 1.0 - total))
    return q[0], q[1], q[2], q[3]


def quaternion_yaw_deg(x: float, y: float, z: float, w: float) -> float:
    """ZYX yaw [deg] of the quaternion ``(x, y, z, w)``."""
    return math.degrees(math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)))


class GenericCommanderService(Service):
    port = Port.COMMANDER_GENERIC

    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if not data:
            return
        if packet.channel == CH_META:
            if data[0] == META_NOTIFY_SETPOINT_STOP and len(data) >= 5:
                self.vehicle.commander.relax_priority()
            return
        if packet.channel != CH_SETPOINT:
            return
        try:
            sp = self._decode(data[0], data[1:])
        except (InputError, struct.error, ValueError):
            logger.debug("generic setpoint dropped: %r", packet)
            return
        if sp is not None:
            self.vehicle.commander.set_setpoint(sp, Priority.CRTP, self.vehicle.now_ms)

    @staticmethod
    def _decode(kind: int, body: bytes):
        if kind == TYPE_STOP:
            return StopSetpoint()
        if kind in (TYPE_VELOCITY_WORLD, TYPE_VELOCITY_WORLD_LEGACY):
            vx, vy, vz, rate = _FLOAT4.unpack_from(body)
            sign = -1.0 if kind == TYPE_VELOCITY_WORLD_LEGACY else 1.0
            return VelocityWorldSetpoint(vx, vy, vz, sign * rate)
        if kind in (TYPE_ZDISTANCE, TYPE_ZDISTANCE_LEGACY):
            roll, pitch, rate, z = _FLOAT4.unpack_from(body)
            sign = -1.0 if kind == TYPE_ZDISTANCE_LEGACY else 1.0
            return ZDistanceSetpoint(roll, pitch, sign * rate, z)
        if kind in (TYPE_HOVER, TYPE_HOVER_LEGACY):
            vx, vy, rate, z = _FLOAT4.unpack_from(body)
            sign = -1.0 if kind == TYPE_HOVER_LEGACY else 1.0
            return HoverSetpoint(vx, vy, sign * rate, z)
        if kind == TYPE_POSITION:
            x, y, z, yaw = _FLOAT4.unpack_from(body)
            return PositionSetpoint(x, y, z, yaw)
        if kind == TYPE_FULL_STATE:
            x, y, z, vx, vy, vz, ax, ay, az, quat, rr, pr, yr = _FULL_STATE.unpack_from(body)
            mrad = 180.0 / math.pi / 1000.0
            return FullStateSetpoint(
                x / 1000.0,
                y / 1000.0,
                z / 1000.0,
                vx / 1000.0,
                vy / 1000.0,
                vz / 1000.0,
                ax / 1000.0,
                ay / 1000.0,
                az / 1000.0,
                yaw_deg=quaternion_yaw_deg(*decompress_quaternion(quat)),
                roll_rate_dps=rr * mrad,
                pitch_rate_dps=pr * mrad,
                yaw_rate_dps=yr * mrad,
            )
        if kind == TYPE_MANUAL:
            roll, pitch, rate, thrust, rate_mode = _MANUAL.unpack_from(body)
            return AttitudeSetpoint(roll, pitch, rate, float(thrust), rate_mode=bool(rate_mode))
        return None
