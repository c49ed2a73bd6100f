#!/usr/bin/env python3
"""The 3dsc tool as a user runs it: exit codes, stdin, --chunk-size, and
the rejection of every damaged file with a located message."""
import json
import os
import re
import struct
import subprocess
import sys

from checking import Checks
from chunks3ds import ID, chunk

tool, data = sys.argv[1], sys.argv[2]


def run(args, stdin=None):
    return subprocess.run([tool] + args, capture_output=True, input=stdin)


check = Checks()


peili = f"{data}/secondreality/3DS/PEILI.PRJ"
test1 = f"{data}/assimp/models/3DS/test1.3ds"

# usage errors exit 2
check(run([]).returncode == 2, "no arguments exits 2")
check(run(["frobnicate", test1]).returncode == 2, "unknown command exits 2")
check(run(["info", "/nonexistent/x.3ds"]).returncode == 2, "missing file exits 2")
check(run(["--chunk-size", "0", "info", test1]).returncode == 2, "chunk size 0 exits 2")

# info --json: one JSON object with the documented keys
r = run(["info", "--json", peili])
j = json.loads(r.stdout)
for k in ["version", "mesh_version", "objects", "meshes", "vertices", "faces", "texcoords",
          "materials", "maps", "cameras", "lights", "spotlights", "kf_nodes", "kf_keys",
          "frames", "bbox", "chunks", "unknown_chunks", "warnings"]:
    check(k in j, f"info --json has {k}")
check(r.returncode == 0 and j["spotlights"] == 2 and j["lights"] == 2 and j["root"] == "prj",
      "PEILI.PRJ: 2 lights, both spots, prj root")
check(j["maps"] == 4 and j["kf_nodes"] == 10 and j["version"] is None,
      "PEILI.PRJ: 4 maps, 10 nodes, no 0002 version")

# stdin and chunk sizes give identical output
whole = run(["dump", test1]).stdout
check(run(["dump", "-"], stdin=open(test1, "rb").read()).stdout == whole, "dump - reads stdin")
for n in ["1", "5", "4096"]:
    check(run(["--chunk-size", n, "dump", test1]).stdout == whole, f"dump --chunk-size {n}")
    check(run(["info", "--json", "--chunk-size", n, peili]).stdout == r.stdout,
          f"info --chunk-size {n}")

# dump shows decoded values
check(b'4000 NAMED_OBJECT' in whole and b'A000 MAT_NAME' in whole, "dump names chunks")
d = run(["dump", peili]).stdout.decode()
check(re.search(r"4610 DL_SPOTLIGHT @\d+ len \d+: target ", d) is not None, "dump decodes spotlights")
check("4700 N_CAMERA" in d and " lens " in d, "dump decodes cameras")

# validate: good files exit 0 and print nothing
r = run(["validate", test1, peili])
check(r.returncode == 0 and r.stdout == b"", "validate accepts good files silently")
r = run(["validate", "--strict", test1])
check(r.returncode == 0, "validate --strict accepts test1.3ds")
# fels.3ds has a POINT_FLAG_ARRAY longer than its count: a warning, an error when strict
fels = f"{data}/assimp/models/3DS/fels.3ds"
r = run(["validate", fels])
check(r.returncode == 0 and b"(warning)" in r.stdout, "validate warns on fels.3ds")
r = run(["validate", "--strict", fels])
check(r.returncode == 1 and b"offset 4866 (0x1302): 4D4D/3D3D/4000/4100/4111: chunk longer than its layout" in r.stdout,
      "validate --strict rejects fels.3ds at the 4111 chunk")

# the exporter dialect (a smoothing list beside the face array): known to info,
# a warning that names it, refused by validate --strict at the list
shield = f"{data}/dialects/shield-smoothing-beside.3DS"
r = run(["info", shield])
check(r.returncode == 0 and b"chunks:      57 (0 unknown)" in r.stdout and
      b"offset 3858 (0xF12): 4D4D/3D3D/4000/4100/4150: face list beside its mesh's face array (exporter dialect)"
      in r.stdout, "info reads the dialect's smoothing list as known, with its warning")
r = run(["validate", "--strict", shield])
check(r.returncode == 1 and b"offset 3858 (0xF12): 4D4D/3D3D/4000/4100/4150: face list beside" in r.stdout,
      "validate --strict rejects the dialect at its list")

# every damaged file is rejected with a located message, in both modes
line = re.compile(rb"^(.*): offset \d+ \(0x[0-9A-F]+\): [-0-9A-F/]+: .+$", re.M)
bad_dir = f"{data}/invalid"
for root, _, files in os.walk(bad_dir):
    for f in sorted(files):
        path = os.path.join(root, f)
        for mode in ([], ["--strict"]):
            r = run(["validate"] + mode + [path])
            rel = os.path.relpath(path, data)
            check(r.returncode == 1 and line.search(r.stdout) is not None,
                  f"validate {' '.join(mode)} rejects {rel}: {r.stdout[-200:]!r}")
        r = run(["info", "--json", path])
        j = json.loads(r.stdout)
        check(r.returncode == 1 and j["ok"] is False and "error" in j, f"info rejects {rel}")

# drawn counts on hand-made bytes: mesh A (3 vertices, 1 face) drawn by three
# nodes, one hidden by a hide key at the segment start, one with two hide keys
# on that frame (the second replaces the first: still hidden); a $$$DUMMY; mesh
# B (4 vertices, 2 faces) no node names, drawn as stored; KFCURTIME in ticks.
def mesh(name, points, faces):
    pts = struct.pack("<H", len(points)) + b"".join(struct.pack("<3f", *p) for p in points)
    fcs = struct.pack("<H", len(faces)) + b"".join(struct.pack("<4H", *f, 7) for f in faces)
    mesh = chunk(ID.N_TRI_OBJECT, chunk(ID.POINT_ARRAY, pts), chunk(ID.FACE_ARRAY, fcs))
    return chunk(ID.NAMED_OBJECT, name + b"\0", mesh)


def node(ident, name, hide_frames=None, instance=None):
    body = chunk(ID.NODE_ID, struct.pack("<H", ident)) + \
        chunk(ID.NODE_HDR, name + b"\0" + struct.pack("<HHH", 0, 0, 0xFFFF))
    if instance:
        body += chunk(ID.INSTANCE_NAME, instance + b"\0")
    if hide_frames is not None:
        keys = b"".join(struct.pack("<IH", f, 0) for f in hide_frames)
        body += chunk(ID.HIDE_TRACK_TAG, struct.pack("<HIII", 0, 0, 0, len(hide_frames)) + keys)
    return chunk(ID.OBJECT_NODE_TAG, body)


scene = chunk(ID.M3DMAGIC,
              chunk(ID.MDATA, mesh(b"A", [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]),
                    mesh(b"B", [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)], [(0, 1, 2), (1, 3, 2)])),
              chunk(ID.KFDATA, chunk(ID.KFSEG, struct.pack("<II", 0, 100)),
                    chunk(ID.KFCURTIME, struct.pack("<I", 101 * 160)),
                    node(0, b"A"), node(1, b"A", [0], b"copy"), node(2, b"A", [0, 0]), node(3, b"$$$DUMMY"),
                    node(4, b"A", [5])))
r = run(["info", "--json", "-"], stdin=scene)
j = json.loads(r.stdout)
check(r.returncode == 0 and [j[k] for k in ["drawn_nodes", "drawn_vertices", "drawn_faces"]] == [2, 10, 4],
      f"info: hidden nodes, instances, an unnamed mesh: {r.stdout[:400]!r}")
check(j["current_frame"] == 101 and j["current_frame_raw"] == 16160 and j["current_frame_in_ticks"] is True,
      "info: KFCURTIME in ticks read as frame 101")
t = run(["info", "-"], stdin=scene).stdout.decode()
check("drawn:       2 nodes, 10 vertices, 4 faces (at the segment start)" in t and
      "current frame 101 (stored 16160, in ticks)" in t, f"info text: drawn and current frame: {t!r}")

sys.exit(check.finish("3dsc cli"))
