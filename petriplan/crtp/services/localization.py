"""Port 6, localization: external position and pose, and the legacy emergency stop.

As crtp_localization_service.c (read, not copied):

=========  ===========================================  ====================================
channel    request                                      effect (no reply)
=========  ===========================================  ====================================
0          ``<fff`` x, y, z [m] (cflib ``send_extpos``)  fused into the estimate with std
                                                        ``locSrv.extPosStdDev``
1 generic  ``[8] <fffffff`` x, y, z, qx, qy, qz, qw      position and the quaternion's yaw
           (cflib ``send_extpose``)                     (std ``locSrv.extQuatStdDev``)
1 generic  ``[3]`` emergency stop, ``[4]`` e-stop        what cflib's ``supervisor`` sends to
           watchdog ping                                firmware older than protocol 12
1 generic  ``[11] <HH`` Lighthouse persist: geometry,   the blocks stored (they survive a
           calibration base-station masks               reboot); **reply** ``[11, ok]``
=========  ===========================================  ====================================

The measurement goes to :meth:`petriplan.drone.Simulator.set_external_position` as it
arrives, so a late position makes the estimate lag as on the drone.  Non-finite values are
dropped.  Not simulated: packed external positions and poses (channel 2 and generic type 9,
addressed by the radio address's last byte, which a UDP drone has not), range streams,
Lighthouse and LPP packets.
"""

from __future__ import annotations

import math
import struct

from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["LocalizationService"]

CH_POSITION, CH_GENERIC = 0, 1
EMERGENCY_STOP, EMERGENCY_STOP_WATCHDOG, EXT_POSE, LH_PERSIST_DATA = 3, 4, 8, 11
_MASKS = struct.Struct("<HH")
_POSITION = struct.Struct("<fff")
_POSE = struct.Struct("<7f")


class LocalizationService(Service):
    port = Port.LOCALIZATION

    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        v = self.vehicle
        if packet.channel == CH_POSITION and len(data) >= _POSITION.size:
            xyz = _POSITION.unpack_from(data)
            if all(math.isfinite(c) for c in xyz):
                v.sim.set_external_position(v.index, xyz)
            return
        if packet.channel != CH_GENERIC or not data:
            return
        if data[0] == EMERGENCY_STOP:
            v.supervisor.emergency_stop_requested = True
        elif data[0] == EMERGENCY_STOP_WATCHDOG:
            v.supervisor.notify_emergency_stop_watchdog(v.now_ms)
        elif data[0] == EXT_POSE and len(data) >= 1 + _POSE.size:
            pose = _POSE.unpack_from(data, 1)
            if all(math.isfinite(c) for c in pose) and any(pose[3:]):
                v.sim.set_external_position(v.index, pose[:3], quaternion=pose[3:])
        elif data[0] == LH_PERSIST_DATA and len(data) >= 1 + _MASKS.size:
            # lhPersistDataWorker: store the blocks named by the masks, answer whether all were
            geo, calib = _MASKS.unpack_from(data, 1)
            ok = v.memory.lighthouse.persist(geo, calib)
            self.send(CRTPPacket(Port.LOCALIZATION, CH_GENERIC, bytes((LH_PERSIST_DATA, int(ok)))))
