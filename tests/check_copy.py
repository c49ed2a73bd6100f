#!/usr/bin/env python3
"""3dsc copy: byte-identical output for every file the lenient parser
accepts (to a file, into a pipe, from a pipe), data files and damaged ones
alike.  3dsc repair: byte-identical output for every well-formed data file
(to a file, with --patch, and into a pipe); repaired output for damaged
files that the lenient parser accepts (strict validation passes, the counts
are kept or reduced by exactly what the repair dropped, and lib3ds 1.3
reads the counts 3dsc reports); clear failures otherwise.

usage: check_copy.py 3DSC DATA_DIR WORK_DIR [PROBE_LIB3DS]"""
import json
import os
import struct
import subprocess
import sys

from checking import Checks
from chunks3ds import ID, chunk, f32, strz, u16, u32

check = Checks()


def run(*args, **kw):
    return subprocess.run(list(args), capture_output=True, **kw)


def info(tool, path):
    r = run(tool, "info", "--json", path)
    return json.loads(r.stdout)


COUNTS = ("objects", "meshes", "vertices", "faces", "texcoords", "materials", "cameras", "lights",
          "kf_nodes", "kf_keys")


# ---- hand-made damaged files -------------------------------------------------

def scene(points=None, faces=None, groups=None, smooth=None, extra_mdata=b"", extra_mesh=b"",
          point_excess=b"", counts=(None, None, None), vertices=True):
    """A quad (4 vertices, 2 faces) with UVs, a material list and smoothing.
    counts: the vertex, UV and face counts to store instead of the true ones
    (a stored face count leaves the face array without its lists).
    vertices=False: no point array and no UVs, the faces kept."""
    points = points if points is not None else [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    faces = faces if faces is not None else [(0, 1, 2, 7), (0, 2, 3, 7)]
    groups = groups if groups is not None else [0, 1]
    smooth = smooth if smooth is not None else [1, 1]
    npoints, nuvs = (len(points) if c is None else c for c in counts[:2])
    nfaces = counts[2]
    pts = chunk(ID.POINT_ARRAY, u16(npoints), *[f32(*p) for p in points], point_excess)
    uvs = chunk(ID.TEX_VERTS, u16(nuvs), *[f32(p[0], p[1]) for p in points])
    matlist = chunk(ID.MSH_MAT_GROUP, strz("red"), u16(len(groups)), u16(*groups) if groups else b"")
    sm = chunk(ID.SMOOTH_GROUP, u32(*smooth) if smooth else b"")
    if nfaces is None:
        fcs = chunk(ID.FACE_ARRAY, u16(len(faces)), *[u16(*f) for f in faces], matlist, sm)
    else:
        fcs = chunk(ID.FACE_ARRAY, u16(nfaces), *[u16(*f) for f in faces])
    mesh = chunk(ID.N_TRI_OBJECT, pts, uvs, fcs, extra_mesh) if vertices else chunk(ID.N_TRI_OBJECT, fcs, extra_mesh)
    obj = chunk(ID.NAMED_OBJECT, strz("quad"), mesh)
    mat = chunk(ID.MAT_ENTRY, chunk(ID.MAT_NAME, strz("red")), chunk(ID.MAT_DIFFUSE, chunk(ID.COLOR_F, f32(1, 0, 0))))
    mdata = chunk(ID.MDATA, chunk(ID.MESH_VERSION, u32(3)), mat, extra_mdata, obj)
    return chunk(ID.M3DMAGIC, chunk(ID.M3D_VERSION, u32(3)), mdata)


def damaged_files():
    """name -> (bytes, expected changes of the info counts after repair)"""
    base = scene()
    truncated = bytearray(base)
    truncated[2:6] = struct.pack("<I", len(base) + 40)  # root claims more than there is
    return {
        "smooth-short": (scene(smooth=[1]), {}),
        "smooth-long": (scene(smooth=[1, 2, 4]), {}),
        "bad-face": (scene(faces=[(0, 1, 9, 7), (0, 2, 3, 7)]), {"faces": -1}),
        "bad-material-entry": (scene(groups=[0, 5]), {}),
        "excess-bytes": (scene(point_excess=b"\1\2\3"), {}),
        "short-chunk": (scene(extra_mdata=chunk(ID.MASTER_SCALE, b"\0\0")), {"chunks": -1}),
        "misplaced-chunk": (scene(extra_mdata=chunk(ID.POINT_ARRAY, u16(0))), {"chunks": -1}),
        "truncated-root": (bytes(truncated), {}),
        "trailing-bytes": (base + b"\0\0\0\0\0\0\0", {}),
        # counts overwritten by 0xFFFF: recovered from the length, nothing lost
        "vertex-count-ffff": (scene(counts=(0xFFFF, None, None)), {}),
        "uv-count-ffff": (scene(counts=(None, 0xFFFF, None)), {}),
        "face-count-ffff": (scene(counts=(None, None, 0xFFFF)), {}),
        # faces and no vertices: dropped with their material and smoothing lists
        "faces-without-vertices": (scene(vertices=False), {"faces": -2, "chunks": -3}),
    }


# what the repair of a damaged file keeps: (vertices, texcoords, faces)
RECOVERED = {"vertex-count-ffff": (4, 4, 2), "uv-count-ffff": (4, 4, 2), "face-count-ffff": (4, 4, 2)}


def check_copied(tool, path, rel, src, out):
    """copy: byte for byte into a file, a pipe, and from a pipe."""
    r = run(tool, "copy", path, out)
    check(r.returncode == 0 and open(out, "rb").read() == src,
          "%s: copy is not byte-identical (%s)" % (rel, r.stderr.decode()))
    r = subprocess.run([tool, "copy", path, "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    check(r.returncode == 0 and r.stdout == src, "%s: copy into a pipe is not byte-identical" % rel)
    r = subprocess.run([tool, "copy", "-", "-"], input=src, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    check(r.returncode == 0 and r.stdout == src, "%s: copy from a pipe is not byte-identical" % rel)


def check_repaired(tool, probe, src, out, name, delta):
    r = run(tool, "repair", src, out)
    check(r.returncode == 0, "%s: repair exit %d: %s" % (name, r.returncode, r.stderr.decode()))
    check(b"repaired" in r.stderr, "%s: repair says what it repaired" % name)
    if r.returncode != 0:
        return
    v = run(tool, "validate", "--strict", out)
    check(v.returncode == 0, "%s: repaired file fails strict validation: %s" % (name, v.stdout.decode()))
    before, after = info(tool, src), info(tool, out)
    for k in COUNTS + ("chunks",):
        if k == "chunks" and "chunks" not in delta:
            continue
        check(after[k] == before[k] + delta.get(k, 0),
              "%s: %s %s after repair, %s before (change expected %d)" % (name, k, after[k], before[k], delta.get(k, 0)))
    check(after["warning_count"] == 0, "%s: repaired file has warnings" % name)
    if probe:
        p = run(probe, out)
        check(p.returncode == 0, "%s: lib3ds cannot read the repaired file" % name)
        if p.returncode == 0:
            got = json.loads(p.stdout)
            check(len(got["meshes"]) == after["meshes"], "%s: lib3ds meshes" % name)
            check(sum(m["vertices"] for m in got["meshes"]) == after["vertices"], "%s: lib3ds vertices" % name)
            check(sum(m["faces"] for m in got["meshes"]) == after["faces"], "%s: lib3ds faces" % name)
            check(sum(m["texcoords"] for m in got["meshes"]) == after["texcoords"], "%s: lib3ds texcoords" % name)
            check(len(got["materials"]) == after["materials"], "%s: lib3ds materials" % name)


def main():
    tool, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
    probe = sys.argv[4] if len(sys.argv) > 4 else None
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "out.3ds")
    exact = repaired = copied = 0
    for root, _, files in sorted(os.walk(data)):
        for fn in sorted(files):
            path = os.path.join(root, fn)
            rel = os.path.relpath(path, data)
            if not fn.lower().endswith((".3ds", ".prj", ".mli")) or rel.startswith("invalid"):
                continue
            src = open(path, "rb").read()
            check_copied(tool, path, rel, src, out)
            copied += 1
            if run(tool, "validate", "--strict", path).returncode == 0:
                for cmd in (["repair"], ["repair", "--patch"], ["copy", "--repair"]):
                    r = run(tool, *cmd, path, out)
                    check(r.returncode == 0 and open(out, "rb").read() == src,
                          "%s: %s is not byte-identical (%s)" % (rel, cmd, r.stderr.decode()))
                r = subprocess.run([tool, "repair", path, "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
                check(r.returncode == 0 and r.stdout == src, "%s: repair into a pipe is not byte-identical" % rel)
                exact += 1
            else:
                check_repaired(tool, probe, path, out, rel, {})
                repaired += 1
    # damaged files made here
    for name, (blob, delta) in sorted(damaged_files().items()):
        src = os.path.join(work, name + ".3ds")
        with open(src, "wb") as f:
            f.write(blob)
        v = run(tool, "validate", src)
        check(v.returncode == 0 and b"(warning)" in v.stdout, "%s: lenient validation warns" % name)
        check(run(tool, "validate", "--strict", src).returncode == 1, "%s: strict validation fails" % name)
        check_copied(tool, src, name, blob, out)
        copied += 1
        check_repaired(tool, probe, src, out, name, delta)
        if name in RECOVERED and os.path.exists(out):
            got = info(tool, out)
            check((got["vertices"], got["texcoords"], got["faces"]) == RECOVERED[name],
                  "%s: the repaired file has every vertex, UV and face" % name)
        if os.path.exists(out):
            os.remove(out)
        r = run(tool, "copy", "--strict", src, out)
        check(r.returncode == 1 and b"offset" in r.stderr and not os.path.exists(out),
              "%s: copy --strict refuses with an offset and leaves no output" % name)
        r = subprocess.run([tool, "repair", src, "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        check(r.returncode == 2 and b"seekable" in r.stderr, "%s: repairing into a pipe is refused" % name)
        repaired += 1
    # what the lenient parser rejects is not copied
    for rel in ("invalid/assimp-history/pyramob@a8a1ca98.3DS", "invalid/utf8-mangled/portalgun.3ds",
                "invalid/not-3ds/countries.prj"):
        for cmd in ("copy", "repair"):
            if os.path.exists(out):
                os.remove(out)
            r = run(tool, cmd, os.path.join(data, rel), out)
            check(r.returncode == 1 and b"offset" in r.stderr and not os.path.exists(out),
                  "%s: %s fails with the parser's message and leaves no output" % (rel, cmd))
    # a smoothing list beside its face array (the exporter dialect) is moved into it:
    # the dialect file made from shield.3DS repairs into shield.3DS itself
    r = run(tool, "repair", os.path.join(data, "dialects/shield-smoothing-beside.3DS"), out)
    check(r.returncode == 0 and b"1 list(s) beside their face array moved" in r.stderr and
          open(out, "rb").read() == open(os.path.join(data, "misc-github/PlayeRom_OpenGLFramework-3dsLoader/shield.3DS"),
                                         "rb").read(),
          "dialect: repair moves the smoothing list back into its face array, byte for byte")
    # and the one made from room.3ds, whose face-material lists stand beside too, into room.3ds
    r = run(tool, "repair", os.path.join(data, "dialects/room-lists-beside.3ds"), out)
    check(r.returncode == 0 and b"dropped 0 chunk(s)" in r.stderr and b"8 list(s) beside" in r.stderr and
          open(out, "rb").read() == open(os.path.join(data, "irrlicht/media/room.3ds"), "rb").read(),
          "dialect: repair moves room's four face-material and four smoothing lists back, byte for byte")
    # the bad-face repair renumbered the face-material list
    run(tool, "repair", os.path.join(work, "bad-face.3ds"), out)
    d = run(tool, "dump", out).stdout.decode()
    check("MSH_MAT_GROUP" in d and "count 1" in d, "bad-face: repaired material list has the one kept face")
    # 0032 is never written: a well-formed file holding one gets 0031
    mat = chunk(ID.MAT_ENTRY, chunk(ID.MAT_NAME, strz("m")),
                chunk(ID.MAT_SHININESS, chunk(ID.DOUBLE_PERCENTAGE, struct.pack("<d", 0.25))))
    blob = chunk(ID.M3DMAGIC, chunk(ID.M3D_VERSION, u32(3)), chunk(ID.MDATA, chunk(ID.MESH_VERSION, u32(3)), mat))
    src = os.path.join(work, "double-percent.3ds")
    with open(src, "wb") as f:
        f.write(blob)
    check(run(tool, "validate", "--strict", src).returncode == 0, "double-percent: strict-valid input")
    r = run(tool, "repair", src, out)
    check(r.returncode == 0 and b"0031" in r.stderr, "double-percent: repair says it converted 0032")
    got = open(out, "rb").read() if r.returncode == 0 else b""
    want = chunk(ID.M3DMAGIC, chunk(ID.M3D_VERSION, u32(3)), chunk(ID.MDATA, chunk(ID.MESH_VERSION, u32(3)),
                 chunk(ID.MAT_ENTRY, chunk(ID.MAT_NAME, strz("m")),
                       chunk(ID.MAT_SHININESS, chunk(ID.FLOAT_PERCENTAGE, f32(0.25))))))
    check(got == want, "double-percent: 0032 became 0031 with the same value and every length fits")
    check(run(tool, "copy", "--patch", src, out).returncode == 2, "copy --patch is a usage error (repair --patch)")
    check(run(tool, "repair", "--strict", src, out).returncode == 2, "repair --strict is a usage error")
    print("%d byte-identical copies, %d byte-identical repairs, %d repairs, %d checks, %d failed"
          % (copied, exact, repaired, check.count, check.failures))
    check(copied > 0 and exact > 0, "some files copied and some repaired byte for byte")
    return check.finish("3dsc copy and repair")


if __name__ == "__main__":
    sys.exit(main())
