#!/usr/bin/env python3
"""The 3dsc tool as a user runs it: exit codes, stdin, --chunk-size, and
the rejection of every damaged file with a located message."""
import json
import os
import re
import subprocess
import sys

tool, data = sys.argv[1], sys.argv[2]
failures = passed = 0


def run(args, stdin=None):
    return subprocess.run([tool] + args, capture_output=True, input=stdin)


def check(cond, what):
    global failures, passed
    if cond:
        passed += 1
    else:
        failures += 1
        print("FAIL", what)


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

print(f"{passed} passed, {failures} failed")
sys.exit(1 if failures else 0)
