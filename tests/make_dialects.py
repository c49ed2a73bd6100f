#!/usr/bin/env python3
"""Makes the exporter-dialect test files of data/dialects/ from data files:
each mesh's smoothing list (4150), and with --materials its face-material
lists (4130) too, moved out of the face array (4120) to stand right after
it, directly under the mesh (4100), as some exporters write them.  Only the
face array's length changes; every other byte is the original's.

usage: make_dialects.py [--materials] IN OUT
       make_dialects.py --check DATA_DIR   (the files of data/dialects/ are
                                            what this script makes)"""
import struct
import sys

sys.dont_write_bytecode = True   # no __pycache__ in the source tree
from chunks3ds import ID, chunk, chunks  # noqa: E402

CONTAINERS = {ID.M3DMAGIC, ID.MDATA, ID.CMAGIC, ID.N_TRI_OBJECT}
MOVED = {ID.SMOOTH_GROUP}


def rewrite(b, off, end):
    """The bytes of b[off:end] with the moved lists taken out of each face array."""
    out = bytearray()
    for cid, at, length in chunks(b, off, end):
        if cid == ID.NAMED_OBJECT:
            name_end = b.index(0, at + 6) + 1
            body = b[at + 6:name_end] + rewrite(b, name_end, at + length)
        elif cid in CONTAINERS:
            body = rewrite(b, at + 6, at + length)
        elif cid == ID.FACE_ARRAY:
            count = struct.unpack_from("<H", b, at + 6)[0]
            data_end = at + 8 + 8 * count
            kept, moved = bytearray(), bytearray()
            for sub, sat, slen in chunks(b, data_end, at + length):
                (moved if sub in MOVED else kept).extend(b[sat:sat + slen])
            face = b[at + 6:data_end] + kept
            out += chunk(cid, face) + moved
            continue
        else:
            out += b[at:at + length]
            continue
        out += chunk(cid, body)
    return bytes(out)


# data/dialects/ file: (origin in data/, lists moved)
MADE = {
    "dialects/shield-smoothing-beside.3DS": ("misc-github/PlayeRom_OpenGLFramework-3dsLoader/shield.3DS",
                                             {ID.SMOOTH_GROUP}),
    "dialects/room-lists-beside.3ds": ("irrlicht/media/room.3ds", {ID.SMOOTH_GROUP, ID.MSH_MAT_GROUP}),
}


def check_made(data, made):
    """made: {file in data/: (its origin in data/, the function making it from
    the origin's bytes)}.  Prints ok or FAIL per file; 1 if any differs."""
    bad = 0
    for name, (origin, make) in sorted(made.items()):
        src = open("%s/%s" % (data, origin), "rb").read()
        ok = make(src) == open("%s/%s" % (data, name), "rb").read()
        print("%s %s" % ("ok  " if ok else "FAIL", name))
        bad += not ok
    return 1 if bad else 0


def moving(lists):
    """The rewrite that moves those lists."""
    def make(src):
        MOVED.clear()
        MOVED.update(lists)
        return rewrite(src, 0, len(src))
    return make


def check(data):
    return check_made(data, {made: (origin, moving(lists)) for made, (origin, lists) in MADE.items()})


def main(argv):
    if len(argv) == 2 and argv[0] == "--check":
        sys.exit(check(argv[1]))
    if argv and argv[0] == "--materials":
        MOVED.add(ID.MSH_MAT_GROUP)
        argv = argv[1:]
    if len(argv) != 2:
        sys.exit(__doc__)
    src = open(argv[0], "rb").read()
    out = rewrite(src, 0, len(src))
    if len(out) != len(src) or out == src:
        sys.exit("%s: nothing moved, or the size changed" % argv[0])
    with open(argv[1], "wb") as f:
        f.write(out)


if __name__ == "__main__":
    main(sys.argv[1:])
