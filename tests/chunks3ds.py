# SPDX-License-Identifier: BSD-3-Clause
"""Hand-made .3ds chunks for the tests, with the ids of lib3dsc's chunks.h.

    from chunks3ds import ID, chunk, u16, u32, f32, strz
    chunk(ID.M3DMAGIC, chunk(ID.M3D_VERSION, u32(3)), ...)

ID has an attribute per row of LIB3DSC_CHUNK_LIST (ID.POINT_ARRAY == 0x4110),
read from the header, so the tests name chunks as the library does and never
restate an id.  chunks() walks a run of chunks.
"""
import os
import re
import struct
from types import SimpleNamespace

CHUNKS_H = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib3dsc", "include", "lib3dsc",
                        "chunks.h")


def _read_ids(path):
    """{name: id} of the rows X(NAME, 0xID, LAYOUT, PARENTS) of LIB3DSC_CHUNK_LIST."""
    with open(path) as f:
        rows = re.findall(r"^\s*X\((\w+),\s*0x([0-9A-Fa-f]{4}),\s*\w+,\s*\w+\)", f.read(), re.M)
    if not rows:
        raise RuntimeError("%s: no chunk rows" % path)
    return {name: int(hexid, 16) for name, hexid in rows}


ID = SimpleNamespace(**_read_ids(CHUNKS_H))

HEADER = struct.Struct("<HI")   # id, length (the header's 6 bytes included)


def chunk(cid, *parts):
    """A chunk: its header, then the parts (bytes) in order."""
    payload = b"".join(parts)
    return HEADER.pack(cid, HEADER.size + len(payload)) + payload


def u16(*v):
    return struct.pack("<%dH" % len(v), *v)


def u32(*v):
    return struct.pack("<%dI" % len(v), *v)


def f32(*v):
    return struct.pack("<%df" % len(v), *v)


def strz(s):
    """A NUL-ended string (str as latin-1, or bytes)."""
    return (s.encode("latin-1") if isinstance(s, str) else s) + b"\0"


def chunks(b, off, end):
    """(id, offset, length) of the chunks in b[off:end]; ValueError on one that does not fit."""
    while off + HEADER.size <= end:
        cid, length = HEADER.unpack_from(b, off)
        if length < HEADER.size or off + length > end:
            raise ValueError("bad chunk %04X at %d" % (cid, off))
        yield cid, off, length
        off += length
