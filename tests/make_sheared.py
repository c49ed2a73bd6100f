#!/usr/bin/env python3
"""Makes the sheared test files of data/sheared/ from data files: every mesh
matrix (0x4160) gets its Y axis leaned by a quarter of its X axis and its Z
axis by an eighth of its Y axis, so that no rotation and scale can hold the
matrix's inverse (what glTF's TRS nodes can hold; a node `matrix` with a
shear is NODE_MATRIX_NON_TRS).  Only those 36 bytes per mesh change: the
chunk lengths, the vertices and the keyframer are the origin's, so every
instance node draws its sheared mesh.

usage: make_sheared.py IN OUT
       make_sheared.py --check DATA_DIR   (the files of data/sheared/ are
                                           what this script makes)"""
import struct
import sys

sys.dont_write_bytecode = True   # no __pycache__ in the source tree
from chunks3ds import HEADER, ID, chunks  # noqa: E402
from make_dialects import check_made  # noqa: E402


def matrices(b):
    """Offsets of the MESH_MATRIX payloads: M3DMAGIC / MDATA / NAMED_OBJECT / N_TRI_OBJECT."""
    _, root_len = HEADER.unpack_from(b, 0)
    for cid, at, length in chunks(b, 6, root_len):
        if cid != ID.MDATA:
            continue
        for obj, oat, olen in chunks(b, at + 6, at + length):
            if obj != ID.NAMED_OBJECT:
                continue
            start = b.index(0, oat + 6) + 1   # after the name
            for sub, sat, slen in chunks(b, start, oat + olen):
                if sub == ID.N_TRI_OBJECT:
                    for m, mat, _ in chunks(b, sat + 6, sat + slen):
                        if m == ID.MESH_MATRIX:
                            yield mat + 6


def current_frame_in_ticks(b):
    """The offset of KFCURTIME's frame when it is in ticks (keyframer.hpp's rule), else None."""
    _, root_len = HEADER.unpack_from(b, 0)
    for cid, at, length in chunks(b, 6, root_len):
        if cid != ID.KFDATA:
            continue
        found = {sub: sat + 6 for sub, sat, _ in chunks(b, at + 6, at + length)}
        if ID.KFCURTIME in found and ID.KFSEG in found:
            end = struct.unpack_from("<I", b, found[ID.KFSEG] + 4)[0]
            now = struct.unpack_from("<I", b, found[ID.KFCURTIME])[0]
            if now > end and now % 160 == 0:
                return found[ID.KFCURTIME]
    return None


def shear(src):
    b = bytearray(src)
    ticks = current_frame_in_ticks(src)
    if ticks is not None:
        struct.pack_into("<I", b, ticks, 0)
    for at in matrices(src):
        x = struct.unpack_from("<3f", b, at)
        y = struct.unpack_from("<3f", b, at + 12)
        z = struct.unpack_from("<3f", b, at + 24)
        y2 = [y[k] + 0.25 * x[k] for k in range(3)]
        z2 = [z[k] + 0.125 * y[k] for k in range(3)]
        struct.pack_into("<6f", b, at + 12, *y2, *z2)
    return bytes(b)


# data/sheared/ file: its origin in data/
MADE = {"sheared/CITY-sheared.3DS": "secondreality/VISU/C/CITY.3DS",
        "sheared/test1-sheared.3ds": "assimp/models/3DS/test1.3ds"}


def main(argv):
    if len(argv) == 2 and argv[0] == "--check":
        sys.exit(check_made(argv[1], {made: (origin, shear) for made, origin in MADE.items()}))
    if len(argv) != 2:
        sys.exit(__doc__)
    src = open(argv[0], "rb").read()
    with open(argv[1], "wb") as f:
        f.write(shear(src))


if __name__ == "__main__":
    main(sys.argv[1:])
