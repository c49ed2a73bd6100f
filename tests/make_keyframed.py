#!/usr/bin/env python3
"""Makes the animated test files of data/keyframed/ from data files that
have meshes whose matrix (0x4160) has a negative determinant, but static
keyframer nodes: every object node's one-key position and rotation tracks
(0xB020, 0xB021) become several keys across the segment, so the drawings
move; the chosen nodes gain a hide track (0xB029, one key at frame 0) or a
morph track (0xB026: another mesh of the same vertex count from frame 0, its
own from two thirds of the segment on), and one node's scale (0xB022) turns
negative in x, so it draws its mesh mirrored (lib3ds's rule, keyframer.hpp:
a negative mesh matrix alone does not mirror the drawing).  The mesh section
and every other chunk are the original's bytes.

usage: make_keyframed.py IN OUT HIDE_NODE MORPH_NODE MORPH_TARGET MIRROR_NODE
       make_keyframed.py --check DATA_DIR   (the files of data/keyframed/
                                             are what this script makes)"""
import struct
import sys

sys.dont_write_bytecode = True   # no __pycache__ in the source tree
from chunks3ds import HEADER, ID, chunk, chunks, f32  # noqa: E402
from make_dialects import check_made  # noqa: E402

POS, ROT, SCL, MORPH, HIDE = (ID.POS_TRACK_TAG, ID.ROT_TRACK_TAG, ID.SCL_TRACK_TAG, ID.MORPH_TRACK_TAG,
                              ID.HIDE_TRACK_TAG)


def track(flags, keys):
    """A track chunk's body: keys are (frame, value bytes), no TCB values."""
    body = struct.pack("<HIII", flags, 0, 0, len(keys))
    for frame, value in keys:
        body += struct.pack("<IH", frame, 0) + value
    return body


def first_key(b, at):
    """The track's flags and its first key's value bytes (after any TCB floats)."""
    flags, _, _, count = struct.unpack_from("<HIII", b, at + 6)
    if count != 1:
        raise ValueError("track at %d has %d keys, one expected" % (at, count))
    key_flags = struct.unpack_from("<H", b, at + 24)[0]
    return flags, b[at + 26 + 4 * bin(key_flags & 0x1F).count("1"):at + struct.unpack_from("<I", b, at + 2)[0]]


def node(b, at, length, index, end, hide, morph, mirror):
    """One object node with its tracks animated (node index moves it its own way)."""
    out, name = b"", None
    for cid, sat, slen in chunks(b, at + 6, at + length):
        if cid == ID.NODE_HDR:
            name = b[sat + 6:b.index(0, sat + 6)].decode("latin-1")
        if cid == POS:
            flags, value = first_key(b, sat)
            x, y, z = struct.unpack("<3f", value)
            d = 10.0 + 5.0 * index
            out += chunk(POS, track(flags, [(0, value), (end // 2, f32(x, y, z + d)),
                                            (end, f32(x + d, y, z))]))
        elif cid == ROT:
            flags, value = first_key(b, sat)
            # Keys are relative: the second turns a further 0.3 + 0.05 * index rad about the vertical.
            out += chunk(ROT, track(flags, [(0, value), (end, f32(0.3 + 0.05 * index, 0, 0, 1))]))
        elif cid == SCL and name == mirror:
            flags, value = first_key(b, sat)
            x, y, z = struct.unpack("<3f", value)
            out += chunk(SCL, track(flags, [(0, f32(-x, y, z))]))
        else:
            out += b[sat:sat + slen]
    if name == hide:
        # One key: lib3ds 1.3 hides over every frame then (as the model from
        # the key on); with two keys or more its evaluation never hides.
        out += chunk(HIDE, track(0, [(0, b"")]))
    if morph and name == morph[0]:
        target = morph[1].encode("latin-1") + b"\0"
        out += chunk(MORPH, track(0, [(0, target), (2 * end // 3, name.encode("latin-1") + b"\0")]))
    return chunk(ID.OBJECT_NODE_TAG, out)


def rewrite(b, hide, morph, mirror):
    root, root_len = HEADER.unpack_from(b, 0)
    body, nodes = b"", 0
    for cid, at, length in chunks(b, 6, root_len):
        if cid != ID.KFDATA:
            body += b[at:at + length]
            continue
        kf, end = b"", None
        for sub, sat, slen in chunks(b, at + 6, at + length):
            if sub == ID.KFSEG:
                end = struct.unpack_from("<I", b, sat + 10)[0]
            if sub == ID.OBJECT_NODE_TAG:
                kf += node(b, sat, slen, nodes, end, hide, morph, mirror)
                nodes += 1
            else:
                kf += b[sat:sat + slen]
        body += chunk(ID.KFDATA, kf)
    return chunk(root, body)


# data/keyframed/ file: (origin in data/, hidden node, (morphing node, its target), mirroring node)
MADE = {
    "keyframed/PXLSHIP-animated.3DS": ("secondreality/3DS/PXLSHIP.3DS", "runko", ("Object", "Object01"), "siipi01"),
}


def check(data):
    return check_made(data, {made: (origin, lambda src, a=args: rewrite(src, *a))
                             for made, (origin, *args) in MADE.items()})


def main(argv):
    if len(argv) == 2 and argv[0] == "--check":
        sys.exit(check(argv[1]))
    if len(argv) != 6:
        sys.exit(__doc__)
    src = open(argv[0], "rb").read()
    with open(argv[1], "wb") as f:
        f.write(rewrite(src, argv[2], (argv[3], argv[4]), argv[5]))


if __name__ == "__main__":
    main(sys.argv[1:])
