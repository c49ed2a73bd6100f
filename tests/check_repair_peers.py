#!/usr/bin/env python3
"""Repaired files every reader accepts.  Damaged files are made from data
files (truncations at chunk ends and inside chunks, flipped bytes, counts
set to 0xFFFF, face indices beyond the vertex count, unterminated strings,
faces whose mesh lost its point array).  Each one the lenient parser takes
is repaired with `3dsc repair`; the repaired file passes
`3dsc validate --strict` without a warning, and lib3ds 1.3 and assimp read
it (no crash, exit 0) with the counts `3dsc info --json` gives for it:
lib3ds its meshes, vertices and faces; assimp, which splits meshes by
material and keeps three vertices per face, its faces, 3 vertices a face,
and between one mesh per mesh with faces and that times the material count
plus one.  A damaged file the lenient parser refuses (every cut inside a
chunk) is refused by repair too (exit 1, a message with the offset, no
output).

usage: check_repair_peers.py 3DSC PROBE_LIB3DS PROBE_ASSIMP DATA_DIR WORK_DIR"""
import json
import os
import random
import struct
import subprocess
import sys

from checking import Checks

SOURCES = ("irrlicht/media/room.3ds", "assimp/models/3DS/test1.3ds",
           "misc-github/PlayeRom_OpenGLFramework-3dsLoader/shield.3DS", "secondreality/3DS/PXLSHIP.3DS",
           "dialects/room-lists-beside.3ds")
CONTAINERS = {0x4D4D, 0x3D3D, 0x4000, 0x4100, 0x4120, 0xAFFF, 0xB000}
UNKNOWN_ID = 0x7FFF  # in no chunk table

check = Checks()


def run(*args):
    # the peers' own leaks are not ours to report
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0")
    return subprocess.run(list(args), capture_output=True, env=env)


def walk(b, off, end, depth=0):
    """(id, offset, length, depth) of every chunk, depth first."""
    while off + 6 <= end:
        cid, length = struct.unpack_from("<HI", b, off)
        if length < 6 or off + length > end:
            return
        yield cid, off, length, depth
        if cid in CONTAINERS:
            start = off + 6
            if cid == 0x4000:
                start = b.index(0, start) + 1
            elif cid == 0x4120:
                start = off + 8 + 8 * struct.unpack_from("<H", b, off + 6)[0]
            yield from walk(b, start, off + length, depth + 1)
        off += length


def peer_json(out):
    """A probe's JSON; names are printed as stored (any byte, control
    characters too): taken as Latin-1, leniently."""
    return json.loads(out.decode("latin-1"), strict=False)


def first(chunks, cid):
    return next((c for c in chunks if c[0] == cid), None)


def damaged(src):
    """name -> bytes: the damage done to src."""
    chunks = list(walk(src, 0, len(src)))
    out = {}
    # truncations: at chunk ends (the parser closes what is open) and inside chunks
    ends = sorted({off + length for _, off, length, depth in chunks if depth >= 2 and off + length < len(src)})
    for k in (1, 3, 5, 7):
        at = ends[len(ends) * k // 8]
        out["cut-at-chunk-end-%d" % at] = src[:at]
    for k in (1, 2, 4, 6):
        at = len(src) * k // 7 + 3
        out["cut-inside-%d" % at] = src[:at]
    # flipped bytes
    rnd = random.Random(13)
    for _ in range(8):
        at = rnd.randrange(6, len(src))
        b = bytearray(src)
        b[at] ^= 0xFF
        out["flip-%d" % at] = bytes(b)
    # counts set to 0xFFFF
    for cid, what in ((0x4110, "vertex"), (0x4140, "uv"), (0x4120, "face")):
        c = first(chunks, cid)
        if c:
            b = bytearray(src)
            b[c[1] + 6:c[1] + 8] = b"\xff\xff"
            out["%s-count-ffff" % what] = bytes(b)
    # face indices beyond the vertex count: the first mesh's first and last face
    points, faces = first(chunks, 0x4110), first(chunks, 0x4120)
    vertices = struct.unpack_from("<H", src, points[1] + 6)[0]
    nfaces = struct.unpack_from("<H", src, faces[1] + 6)[0]
    b = bytearray(src)
    struct.pack_into("<H", b, faces[1] + 8 + 2, vertices + 3)
    struct.pack_into("<H", b, faces[1] + 8 + 8 * (nfaces - 1), 0xFFFE)
    out["index-beyond-vertices"] = bytes(b)
    # unterminated strings: a material name, an object name
    for cid, what in ((0xA000, "material-name"), (0x4000, "object-name")):
        c = first(chunks, cid)
        if c:
            b = bytearray(src)
            nul = b.index(0, c[1] + 6)
            b[nul:c[1] + c[2] if cid == 0xA000 else nul + 1] = b"X" * ((c[1] + c[2] - nul) if cid == 0xA000 else 1)
            out["unterminated-%s" % what] = bytes(b)
    # faces without vertices: the first mesh's point array becomes an unknown chunk
    b = bytearray(src)
    struct.pack_into("<H", b, points[1], UNKNOWN_ID)
    out["faces-without-vertices"] = bytes(b)
    return out


def check_peers(tool, lib3ds, assimp, name, path, info):
    p = run(lib3ds, path)
    if check(p.returncode == 0, "%s: lib3ds cannot read the repaired file (exit %d): %s"
             % (name, p.returncode, p.stderr.decode(errors="replace"))):
        meshes = peer_json(p.stdout)["meshes"]
        got = (len(meshes), sum(m["vertices"] for m in meshes), sum(m["faces"] for m in meshes))
        check(got == (info["meshes"], info["vertices"], info["faces"]),
              "%s: lib3ds meshes, vertices, faces %s, 3dsc info %s"
              % (name, got, (info["meshes"], info["vertices"], info["faces"])))
        with_faces = sum(1 for m in meshes if m["faces"])
    else:
        with_faces = None
    a = run(assimp, path)
    if info["faces"] == 0:
        # nothing to import: assimp may refuse the file, but not crash
        check(a.returncode in (0, 1), "%s: assimp crashed (exit %d)" % (name, a.returncode))
        return
    if check(a.returncode == 0, "%s: assimp cannot read the repaired file (exit %d): %s"
             % (name, a.returncode, a.stderr.decode(errors="replace"))):
        meshes = peer_json(a.stdout)["meshes"]
        faces, verts = sum(m["faces"] for m in meshes), sum(m["vertices"] for m in meshes)
        check(faces == info["faces"] and verts == 3 * faces,
              "%s: assimp faces %d, vertices %d; 3dsc info faces %d" % (name, faces, verts, info["faces"]))
        if with_faces is not None:
            check(with_faces <= len(meshes) <= with_faces * (info["materials"] + 1),
                  "%s: assimp meshes %d, %d meshes with faces, %d materials"
                  % (name, len(meshes), with_faces, info["materials"]))


def main():
    tool, lib3ds, assimp, data, work = sys.argv[1:6]
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "repaired.3ds")
    repaired, refused = {}, {}
    for rel in SOURCES:
        src = open(os.path.join(data, rel), "rb").read()
        for kind, blob in sorted(damaged(src).items()):
            name = "%s:%s" % (rel, kind)
            path = os.path.join(work, "damaged.3ds")
            with open(path, "wb") as f:
                f.write(blob)
            if os.path.exists(out):
                os.remove(out)
            category = kind.rstrip("-0123456789")
            lenient = run(tool, "validate", path)
            check(lenient.returncode in (0, 1), "%s: validate exit %d" % (name, lenient.returncode))
            r = run(tool, "repair", path, out)
            if lenient.returncode != 0:
                check(r.returncode == 1 and b"offset" in r.stderr and not os.path.exists(out),
                      "%s: refused by the parser, but repair exit %d: %s" % (name, r.returncode, r.stderr.decode()))
                refused[category] = refused.get(category, 0) + 1
                continue
            if not check(r.returncode == 0, "%s: repair exit %d: %s" % (name, r.returncode, r.stderr.decode())):
                continue
            repaired[category] = repaired.get(category, 0) + 1
            v = run(tool, "validate", "--strict", out)
            check(v.returncode == 0, "%s: repaired file fails strict validation: %s" % (name, v.stdout.decode()))
            info = json.loads(run(tool, "info", "--json", out).stdout)
            check(info["warning_count"] == 0, "%s: repaired file warns" % name)
            check_peers(tool, lib3ds, assimp, name, out, info)
    # every kind of damage was repaired at least once: none of these passes by refusal alone;
    # input that ends inside a chunk is refused by the lenient parser too
    check(refused.get("cut-inside", 0) == 4 * len(SOURCES) and "cut-inside" not in repaired,
          "cut-inside: every file cut inside a chunk is refused")
    for category in ("cut-at-chunk-end", "flip", "vertex-count-ffff", "uv-count-ffff",
                     "face-count-ffff", "index-beyond-vertices", "unterminated-material-name",
                     "unterminated-object-name", "faces-without-vertices"):
        check(repaired.get(category, 0) > 0, "%s: no damaged file of this kind was repaired" % category)
    print("repaired and read by both peers: %s" % ", ".join("%s %d" % kv for kv in sorted(repaired.items())))
    print("refused by the parser (and by repair): %s" % ", ".join("%s %d" % kv for kv in sorted(refused.items())))
    print("%d repaired, %d refused, %d checks, %d failed"
          % (sum(repaired.values()), sum(refused.values()), check.count, check.failures))
    return check.finish("repair peers")


if __name__ == "__main__":
    sys.exit(main())
