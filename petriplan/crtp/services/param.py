"""Port 2, parameters: the drone's live registry (writing a gain changes the simulated
controller at the next 1 ms tick).

Ids are uint16 little-endian (TOC v2); values are packed little-endian in their C type.

=========  ===================================  ============================================
channel    request                              reply
=========  ===================================  ============================================
0 TOC      ``[3]`` info                          ``[3, count u16, crc u32]`` (7 bytes)
           ``[2, id u16]`` item                  ``[2, id u16, type, group\\0, name\\0]``;
                                                 out of range ``[2]``
1 read     ``[id u16]``                          ``[id u16, 0, value]``; unknown id
                                                 ``[id u16, ENOENT]``
2 write    ``[id u16, value]``                   the request echoed (no status byte);
                                                 unknown id ``[id u16, ENOENT]``; read-only
                                                 ``[id u16, EACCES]``; a value the type
                                                 cannot hold or a short value
                                                 ``[id u16, EINVAL]``
3 misc     ``[0, group\\0, name\\0, type, value]``  ``[0, group\\0, name\\0, errno]`` (0,
           set by name                           ENOENT, EINVAL type mismatch, EACCES)
           ``[7, id u16]`` extended type v2       ``[7, id u16, 0, 1]`` (persistent ones), else
                                                 ``[7, id u16, ENOENT]``
           ``[8, id u16]`` default value v2       ``[8, id u16, 0, value]``
           ``[2, id]``, ``[6, id]`` (v1 forms)    ``[2, id, 0]``, ``[6, id, value]``
           ``[3, id]`` / ``[5, id]`` store / clear ``[cmd, id u16, 0]`` (not persistent: ENOENT)
           ``[4, id]`` persistent state          ``[4, id u16, stored, default, stored value]``
=========  ===================================  ============================================

Type byte: bits 0-1 size (1, 2, 4, 8 bytes), 0x04 float, 0x08 unsigned, 0x40 read-only, 0x10
extended: set on the parameters the firmware marks persistent
(:data:`~petriplan.crtp.firmware.vehicle.PERSISTENT_PARAMS`), whose extended type is 1;
cflib asks for it after each TOC download.  Stored values live in the vehicle's
``persistent`` store and replace the defaults at the next boot.  Unknown ids and the
errors above always get exactly one reply.  Deviation: the firmware does not answer a write
to a read-only parameter at all (cflib refuses those client-side); here it answers
``EACCES`` so that a raw client never waits forever.  Unknown TOC or misc commands, and
requests too short to hold an id, get no reply (as the firmware).
"""

from __future__ import annotations

import errno
import math
import struct

from petriplan.crtp.packet import CRTPPacket, Port
from petriplan.crtp.services.base import Service
from petriplan.crtp.services.toc import (
    CMD_TOC_INFO_V2,
    CMD_TOC_ITEM_V2,
    check_names,
    item_answer,
    toc_crc,
)
from petriplan.drone import ParamSpec
from petriplan.errors import InputError

__all__ = ["ParamService", "PARAM_TYPES", "param_type_byte", "TYPE_READ_ONLY"]

CH_TOC, CH_READ, CH_WRITE, CH_MISC = 0, 1, 2, 3
MISC_SET_BY_NAME, MISC_GET_EXTENDED_TYPE, MISC_PERSISTENT_STORE = 0, 2, 3
MISC_PERSISTENT_GET_STATE, MISC_PERSISTENT_CLEAR, MISC_GET_DEFAULT = 4, 5, 6
MISC_GET_EXTENDED_TYPE_V2, MISC_GET_DEFAULT_V2 = 7, 8
TYPE_READ_ONLY = 0x40
TYPE_EXTENDED = 0x10
EXTENDED_PERSISTENT = 1
PERSISTENT_NOT_STORED, PERSISTENT_STORED = 0, 1

#: C type -> (type byte without flags, struct format).
PARAM_TYPES: dict[str, tuple[int, str]] = {
    "int8": (0x00, "<b"),
    "int16": (0x01, "<h"),
    "int32": (0x02, "<i"),
    "float": (0x06, "<f"),
    "uint8": (0x08, "<B"),
    "uint16": (0x09, "<H"),
    "uint32": (0x0A, "<I"),
}
_FORMAT_BY_TYPE = {code: fmt for code, fmt in PARAM_TYPES.values()}


def param_type_byte(spec: ParamSpec) -> int:
    return PARAM_TYPES[spec.c_type][0] | (TYPE_READ_ONLY if spec.read_only else 0)


class ParamService(Service):
    port = Port.PARAM

    def __init__(self, vehicle, send) -> None:
        super().__init__(vehicle, send)
        self._specs = vehicle.param_specs
        self._persistent = [vehicle.is_persistent(i) for i in range(len(self._specs))]
        entries = [
            (param_type_byte(s) | (TYPE_EXTENDED if p else 0), s.group, s.name)
            for s, p in zip(self._specs, self._persistent, strict=True)
        ]
        check_names(entries)
        self._entries = entries
        self._by_name = {(s.group, s.name): i for i, s in enumerate(self._specs)}
        self.crc = toc_crc(b"petriplan-param-toc-v2\0", entries)
        #: TOC item requests answered (the cache test counts them).
        self.item_requests = 0

    # -- helpers ----------------------------------------------------------------------
    def _format(self, ident: int) -> struct.Struct:
        return struct.Struct(PARAM_TYPES[self._specs[ident].c_type][1])

    def _value_bytes(self, ident: int) -> bytes:
        return self._format(ident).pack(self.vehicle.get_param(ident))

    def _set(self, ident: int, raw: bytes) -> int:
        """Store ``raw`` (packed value) in ``ident``; returns an errno (0 = done)."""
        spec = self._specs[ident]
        if spec.read_only:
            return errno.EACCES
        fmt = self._format(ident)
        if len(raw) < fmt.size:
            return errno.EINVAL
        (value,) = fmt.unpack_from(raw)
        if isinstance(value, float) and not math.isfinite(value):
            return errno.EINVAL
        try:
            self.vehicle.set_param(ident, value)
        except InputError:
            return errno.EINVAL
        return 0

    # -- dispatch ---------------------------------------------------------------------
    def handle(self, packet: CRTPPacket) -> None:
        data = packet.data
        if not data:
            return
        ch = packet.channel
        if ch == CH_TOC:
            self._toc(packet)
        elif ch in (CH_READ, CH_WRITE):
            if len(data) < 2:
                return
            (ident,) = struct.unpack_from("<H", data)
            id_bytes = data[:2]
            if ident >= len(self._specs):
                self.send(packet.reply(id_bytes + bytes((errno.ENOENT,))))
            elif ch == CH_READ:
                self.send(packet.reply(id_bytes + b"\0" + self._value_bytes(ident)))
            else:
                err = self._set(ident, data[2:])
                self.send(packet.reply(data if err == 0 else id_bytes + bytes((err,))))
        else:
            self._misc(packet)

    def _toc(self, packet: CRTPPacket) -> None:
        data = packet.data
        if data[0] == CMD_TOC_INFO_V2:
            self.send(
                packet.reply(struct.pack("<BHI", CMD_TOC_INFO_V2, len(self._specs), self.crc))
            )
        elif data[0] == CMD_TOC_ITEM_V2 and len(data) >= 3:
            self.item_requests += 1
            self.send(packet.reply(item_answer(data, self._entries)))

    def _misc(self, packet: CRTPPacket) -> None:
        data = packet.data
        cmd = data[0]
        if cmd == MISC_SET_BY_NAME:
            self._set_by_name(packet)
            return
        if len(data) < 3:
            return
        (ident,) = struct.unpack_from("<H", data, 1)
        head = data[:3]
        known = ident < len(self._specs)
        extended = known and self._persistent[ident]
        if cmd == MISC_GET_EXTENDED_TYPE_V2:
            # param_logic.c paramGetExtendedTypeV2: only parameters with the extended flag
            reply = bytes((0, EXTENDED_PERSISTENT)) if extended else bytes((errno.ENOENT,))
            self.send(packet.reply(head + reply))
        elif cmd == MISC_GET_EXTENDED_TYPE:
            reply = bytes((EXTENDED_PERSISTENT if extended else errno.ENOENT,))
            self.send(packet.reply(head + reply))
        elif cmd == MISC_GET_DEFAULT_V2:
            if known:
                value = self._format(ident).pack(self.vehicle.default_param(ident))
                self.send(packet.reply(head + b"\0" + value))
            else:
                self.send(packet.reply(head + bytes((errno.ENOENT,))))
        elif cmd == MISC_GET_DEFAULT:
            if known:
                value = self._format(ident).pack(self.vehicle.default_param(ident))
                self.send(packet.reply(head + value))
            else:
                self.send(packet.reply(head + bytes((errno.ENOENT,))))
        elif cmd in (MISC_PERSISTENT_STORE, MISC_PERSISTENT_GET_STATE, MISC_PERSISTENT_CLEAR):
            self._persistence(packet, cmd, ident if known else None)

    def _persistence(self, packet: CRTPPacket, cmd: int, ident: int | None) -> None:
        """param_logic.c ``paramPersistentStore`` / ``GetState`` / ``Clear``."""
        head = packet.data[:3]
        if ident is None:
            self.send(packet.reply(head + bytes((errno.ENOENT,))))
            return
        v = self.vehicle
        if cmd in (MISC_PERSISTENT_STORE, MISC_PERSISTENT_CLEAR):
            done = (
                v.persistent_store(ident)
                if cmd == MISC_PERSISTENT_STORE
                else v.persistent_clear(ident)
            )
            self.send(packet.reply(head + bytes((0 if done else errno.ENOENT,))))
        else:  # [cmd, id, state, default value, stored value if stored]
            fmt = self._format(ident)
            stored = v.persistent_state(ident)
            state = PERSISTENT_NOT_STORED if stored is None else PERSISTENT_STORED
            body = head + bytes((state,)) + fmt.pack(v.default_param(ident))
            if stored is not None:
                body += fmt.pack(stored)
            self.send(packet.reply(body))

    def _set_by_name(self, packet: CRTPPacket) -> None:
        data = packet.data
        parts = data[1:].split(b"\0", 2)
        if len(parts) < 3 or not parts[2]:
            return  # no room for two names and a type: the firmware does not answer either
        group_b, name_b, rest = parts
        type_byte = rest[0]
        prefix = data[: 1 + len(group_b) + 1 + len(name_b) + 1]
        ident = self._by_name.get((group_b.decode("latin-1"), name_b.decode("latin-1")))
        if ident is None:
            err = errno.ENOENT
        elif type_byte != PARAM_TYPES[self._specs[ident].c_type][0]:
            err = errno.EINVAL
        else:
            err = self._set(ident, rest[1:])
        self.send(packet.reply(prefix + bytes((err,))))
