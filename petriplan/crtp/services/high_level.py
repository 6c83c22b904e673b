"""Port 8, the high-level commander.

Every request ``[cmd, payload...]`` is answered once with ``[cmd, b1, b2, result]``: the first
three request bytes (zero-padded) and the result (0 done, 1 refused by the planner, EBUSY
while flight is not allowed, ENOEXEC unknown command or trajectory, EINVAL malformed or
non-finite values, duration not positive).  Payloads, little-endian (angles in radians,
durations in seconds, group mask 0 = all drones):

====  ==========================  =========================================================
cmd   name                        payload after the command byte
====  ==========================  =========================================================
0     set group mask (old)        ``<B`` mask
1     take-off v1 (old)           ``<Bff`` mask, height [m], duration
2     land v1 (old)               ``<Bff`` mask, height [m], duration
3     stop                        ``<B`` mask (motors off once idle)
4     go-to v1                    ``<BBfffff`` mask, relative, x, y, z [m], yaw, duration
5     start trajectory v1         ``<BBBBf`` mask, relative, reversed, id, time scale
6     define trajectory           ``<BBBIB`` id, location (1 = memory), type (0 = poly4d),
                                  byte offset, number of pieces
7     take-off v2                 ``<Bff?f`` mask, height [m], yaw, use current yaw, duration
8     land v2                     ``<Bff?f`` mask, height [m], yaw, use current yaw, duration
9     take-off with velocity      ``<Bf?f?f`` mask, height, relative, yaw, use current yaw,
                                  velocity [m/s] (0 = ``hlCommander.vtoff``)
10    land with velocity          same (0 = ``hlCommander.vland``)
12    go-to v2                    ``<BBBfffff`` mask, relative, linear, x, y, z, yaw, duration
13    start trajectory v2         ``<BBBBBf`` mask, relative position, relative yaw, reversed,
                                  id, time scale
====  ==========================  =========================================================

Not implemented: 11 (spiral), answered ENOEXEC.  Times are simulation seconds.
"""

from __future__ import annotations

import errno
import struct

from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service

__all__ = ["HighLevelService"]

_FORMATS = {
    0: struct.Struct("<B"),
    1: struct.Struct("<Bff"),
    2: struct.Struct("<Bff"),
    3: struct.Struct("<B"),
    4: struct.Struct("<BBfffff"),
    5: struct.Struct("<BBBBf"),
    6: struct.Struct("<BBBIB"),
    7: struct.Struct("<Bff?f"),
    8: struct.Struct("<Bff?f"),
    9: struct.Struct("<Bf?f?f"),
    10: struct.Struct("<Bf?f?f"),
    12: struct.Struct("<BBBfffff"),
    13: struct.Struct("<BBBBBf"),
}


class HighLevelService(Service):
    port = Port.SETPOINT_HL

    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if not data:
            return
        result = self._run(data[0], data[1:])
        self.send(packet.reply(data[:3].ljust(3, b"\0") + bytes((result,))))

    def _run(self, cmd: int, body: bytes) -> int:
        fmt = _FORMATS.get(cmd)
        if fmt is None:
            return errno.ENOEXEC
        if len(body) < fmt.size:
            return errno.EINVAL
        a = fmt.unpack_from(body)
        hl = self.vehicle.high_level
        t = self.vehicle.now_ms / 1000.0
        if cmd == 0:
            hl.group_mask = a[0]
            return 0
        if cmd == 1:
            return hl.takeoff(a[0], a[1], 0.0, False, a[2], t)
        if cmd == 2:
            return hl.land(a[0], a[1], 0.0, False, a[2], t)
        if cmd == 3:
            return hl.stop(a[0])
        if cmd == 4:
            return hl.go_to(a[0], bool(a[1]), False, a[2], a[3], a[4], a[5], a[6], t)
        if cmd == 5:
            return hl.start_trajectory(a[0], bool(a[1]), False, bool(a[2]), a[3], a[4], t)
        if cmd == 6:
            return hl.define_trajectory(*a)
        if cmd == 7:
            return hl.takeoff(a[0], a[1], a[2], a[3], a[4], t)
        if cmd == 8:
            return hl.land(a[0], a[1], a[2], a[3], a[4], t)
        if cmd == 9:
            return hl.takeoff_with_velocity(a[0], a[1], a[2], a[3], a[4], a[5], t)
        if cmd == 10:
            return hl.land_with_velocity(a[0], a[1], a[2], a[3], a[4], a[5], t)
        if cmd == 12:
            return hl.go_to(a[0], bool(a[1]), bool(a[2]), a[3], a[4], a[5], a[6], a[7], t)
        return hl.start_trajectory(a[0], bool(a[1]), bool(a[2]), bool(a[3]), a[4], a[5], t)
