#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Debian's prebuilt OpenMesh-mconvert reads .3ds with the module preloaded.

check_mconvert.py MCONVERT MODULE.so DATA_DIR WORKDIR

For each file: without the module mconvert cannot read it; with
LD_PRELOAD=MODULE.so it writes an OFF whose counts and bounding box equal
data/expected.jsonl, and with -t -d the texture coordinates and face colours.
"""
import json
import os
import subprocess
import sys

FILES = ["assimp/models/3DS/test1.3ds", "assimp/models/3DS/cubes_with_alpha.3DS"]


def run(mconvert, args, preload):
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    if preload:
        env["LD_PRELOAD"] = preload
    return subprocess.run([mconvert] + args, env=env, capture_output=True, text=True, errors="replace")  # mconvert prints a latin-1 "µs"


def read_off(path):
    with open(path) as f:
        words = f.read().split("\n")
    header = words[0].strip()
    nv, nf, _ = (int(x) for x in words[1].split())
    verts = [[float(x) for x in line.split()] for line in words[2:2 + nv]]
    faces = [[int(x) for x in line.split()] for line in words[2 + nv:2 + nv + nf]]
    return header, verts, faces


def main():
    mconvert, module, data, work = sys.argv[1:5]
    with open(os.path.join(data, "expected.jsonl")) as f:
        expected = {e["file"]: e for e in map(json.loads, f)}
    os.makedirs(work, exist_ok=True)
    failures = checks = 0

    def check(cond, what):
        nonlocal failures, checks
        checks += 1
        if not cond:
            failures += 1
            print("FAIL:", what)

    for name in FILES:
        src = os.path.join(data, name)
        exp = expected[name]
        out = os.path.join(work, os.path.basename(name) + ".off")
        r = run(mconvert, [src, out], None)
        check(r.returncode != 0 and "read failed" in r.stdout + r.stderr,
              "%s: mconvert read it without the module" % name)
        for flags, header in (([], "OFF"), (["-t", "-d"], "STCOFF")):
            r = run(mconvert, flags + [src, out], module)
            check(r.returncode == 0, "%s %s: mconvert failed: %s%s" % (name, flags, r.stdout, r.stderr))
            if r.returncode:
                continue
            head, verts, faces = read_off(out)
            check(head == header, "%s %s: header %s, expected %s" % (name, flags, head, header))
            check(len(verts) == exp["vertices"], "%s: %d vertices, expected %d" % (name, len(verts), exp["vertices"]))
            check(len(faces) == exp["faces"], "%s: %d faces, expected %d" % (name, len(faces), exp["faces"]))
            width = 5 if flags else 3
            check(all(len(v) == width for v in verts), "%s %s: vertex lines of %d numbers" % (name, flags, width))
            check(all(len(f) == (7 if flags else 4) and f[0] == 3 for f in faces),
                  "%s %s: triangle lines" % (name, flags))
            for axis in range(3):
                lo = min(v[axis] for v in verts)
                hi = max(v[axis] for v in verts)
                # OFF keeps 6 significant digits
                tol = 1e-5 * max(1.0, abs(exp["bbox"][axis]), abs(exp["bbox"][axis + 3]))
                check(abs(lo - exp["bbox"][axis]) <= tol and abs(hi - exp["bbox"][axis + 3]) <= tol,
                      "%s: axis %d spans %g..%g, expected %g..%g" % (
                          name, axis, lo, hi, exp["bbox"][axis], exp["bbox"][axis + 3]))
            print("%s %s: %s, %d vertices, %d faces" % (name, " ".join(flags) or "-", head, len(verts), len(faces)))
    if failures:
        print("mconvert: %d of %d checks failed" % (failures, checks))
        return 1
    print("mconvert: all %d checks passed" % checks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
