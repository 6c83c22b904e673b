"""Table-of-contents helpers shared by the parameter and log services.

Both TOCs answer the same two v2 commands on channel 0::

    info  request [0x03]            reply [0x03, count u16, crc u32, ...]
    item  request [0x02, id u16]    reply [0x02, id u16, type u8, group, 0, name, 0]
                                    (exactly one NUL after each string, no padding: cflib's
                                    log TOC parser takes the name as data[find(0)+1:-1])
          out of range              reply [0x02]

The CRC is only a cache key for cflib (``<rw_cache>/%08X.json``, shared by both TOCs), so it
is a CRC-32 of the TOC's own content prefixed with its kind: two different TOCs never share a
key and an unchanged TOC keeps its key from run to run.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Sequence

from petriplan.errors import InternalError

__all__ = [
    "CMD_TOC_ITEM_V2",
    "CMD_TOC_INFO_V2",
    "MAX_NAME_BYTES",
    "toc_crc",
    "item_reply",
    "item_answer",
]

CMD_TOC_ITEM_V2 = 2
CMD_TOC_INFO_V2 = 3
#: group + name + two NULs must fit in the 26 bytes left of an item reply.
MAX_NAME_BYTES = 26


def check_names(entries: Sequence[tuple[int, str, str]]) -> None:
    for _, group, name in entries:
        if len(group.encode()) + len(name.encode()) + 2 > MAX_NAME_BYTES:
            raise InternalError(f"TOC name '{group}.{name}' does not fit in a CRTP packet")


def toc_crc(kind: bytes, entries: Sequence[tuple[int, str, str]]) -> int:
    """CRC-32 of ``kind`` then every ``(type, group, name)`` entry, in order."""
    crc = zlib.crc32(kind)
    for type_byte, group, name in entries:
        crc = zlib.crc32(bytes((type_byte,)) + group.encode() + b"\0" + name.encode() + b"\0", crc)
    return crc & 0xFFFFFFFF


def item_reply(ident: int, type_byte: int, group: str, name: str) -> bytes:
    return (
        struct.pack("<BHB", CMD_TOC_ITEM_V2, ident, type_byte)
        + group.encode()
        + b"\0"
        + name.encode()
        + b"\0"
    )


def item_answer(data: bytes, entries: Sequence[tuple[int, str, str]]) -> bytes:
    """The reply payload to an item request ``data`` ([0x02, id u16]): the item, or [0x02] for
    an id out of range."""
    (ident,) = struct.unpack_from("<H", data, 1)
    if ident < len(entries):
        return item_reply(ident, *entries[ident])
    return bytes((CMD_TOC_ITEM_V2,))
