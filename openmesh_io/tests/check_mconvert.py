#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Debian's prebuilt OpenMesh-mconvert reads and writes .3ds with the module
preloaded.

check_mconvert.py MCONVERT MODULE.so 3DSC DATA_DIR WORKDIR

Reading, for each data file: without the module mconvert cannot read it;
with LD_PRELOAD=MODULE.so it writes an OFF whose counts and bounding box
equal data/expected.jsonl, and with -t -d the texture coordinates and face
colours.
Writing: an OFF of quads and a pentagon, and an OBJ with texture
coordinates (-t -n: with smoothing groups from the normals mconvert
computes), become .3ds files that pass `3dsc validate --strict` with the
input's vertices and triangles, and convert back to OFF with the same
counts and positions; a data file goes .3ds to .3ds with -t -d, keeping its
counts, texture coordinates and colours as materials.
"""
import json
import math
import os
import sys

from checking import Checks
from run_preloaded import run

READ_FILES = ["assimp/models/3DS/test1.3ds", "assimp/models/3DS/cubes_with_alpha.3DS"]
check = Checks()


def read_off(path):
    with open(path) as f:
        words = f.read().split("\n")
    header = words[0].strip()
    nv, nf, _ = (int(x) for x in words[1].split())
    verts = [[float(x) for x in line.split()] for line in words[2:2 + nv]]
    faces = [[int(x) for x in line.split()] for line in words[2 + nv:2 + nv + nf]]
    return header, verts, faces


def near(a, b):
    # OFF keeps 6 significant digits
    return all(abs(x - y) <= 1e-5 * max(1.0, abs(y)) for x, y in zip(a, b))


def info(tool, path):
    r = run([tool, "info", "--json", path])
    check(r.returncode == 0, "3dsc info %s: %s" % (path, r.stderr))
    return json.loads(r.stdout) if r.returncode == 0 else None


def check_reading(mconvert, module, data, work, expected):
    for name in READ_FILES:
        src = os.path.join(data, name)
        exp = expected[name]
        out = os.path.join(work, os.path.basename(name) + ".off")
        r = run([mconvert, src, out])
        check(r.returncode != 0 and "read failed" in r.stdout + r.stderr,
              "%s: mconvert read it without the module" % name)
        for flags, header in (([], "OFF"), (["-t", "-d"], "STCOFF")):
            r = run([mconvert] + flags + [src, out], module)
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
                check(near([lo, hi], [exp["bbox"][axis], exp["bbox"][axis + 3]]),
                      "%s: axis %d spans %g..%g, expected %g..%g" % (
                          name, axis, lo, hi, exp["bbox"][axis], exp["bbox"][axis + 3]))
            print("read %s %s: %s, %d vertices, %d faces" % (name, " ".join(flags) or "-", head, len(verts), len(faces)))


# A 5 x 4 grid of quads and a pentagon apart: 25 vertices, 12 * 2 + 3 triangles.
def grid():
    nx, ny = 5, 4
    verts = [(i * 0.5, j * 0.25, 0.1 * i * j) for j in range(ny) for i in range(nx)]
    faces = [[j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i]
             for j in range(ny - 1) for i in range(nx - 1)]
    base = len(verts)
    verts += [(5 + math.cos(2 * math.pi * k / 5), math.sin(2 * math.pi * k / 5), 0.0) for k in range(5)]
    faces.append(list(range(base, base + 5)))
    return verts, faces


def write_inputs(work):
    verts, faces = grid()
    off, obj = os.path.join(work, "grid.off"), os.path.join(work, "grid.obj")
    with open(off, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        f.writelines("%.6g %.6g %.6g\n" % v for v in verts)
        f.writelines("%d %s\n" % (len(q), " ".join(map(str, q))) for q in faces)
    with open(obj, "w") as f:
        f.writelines("v %.6g %.6g %.6g\n" % v for v in verts)
        f.writelines("vt %.6g %.6g\n" % (v[0] / 6, v[1]) for v in verts)
        f.writelines("f %s\n" % " ".join("%d/%d" % (i + 1, i + 1) for i in q) for q in faces)
    return verts, sum(len(q) - 2 for q in faces), off, obj


def dump_lines(tool, path, chunk):
    """The header lines of every `chunk` in `3dsc dump`, each with the
    element lines under it (the dump shows the first few and the last)."""
    lines = run([tool, "dump", path]).stdout.split("\n")
    found = []
    for i, line in enumerate(lines):
        if chunk in line:
            elements = []
            for e in lines[i + 1:]:
                if not e.strip().startswith(("[", "...")):
                    break
                elements.append(e.strip())
            found.append((line, elements))
    return found


def count_of(header):
    return int(header.split("count")[1].split()[0])


def check_writing(mconvert, module, tool, data, work, expected):
    verts, triangles, off, obj = write_inputs(work)
    for src, flags in ((off, []), (obj, ["-t", "-n"])):
        name = os.path.basename(src)
        out = os.path.join(work, name + ".3ds")
        r = run([mconvert] + flags + [src, out], module)
        if not check(r.returncode == 0, "%s %s -> .3ds: %s%s" % (name, flags, r.stdout, r.stderr)):
            continue
        r = run([tool, "validate", "--strict", out])
        check(r.returncode == 0, "%s: validate --strict: %s%s" % (out, r.stdout, r.stderr))
        got = info(tool, out)
        if got:
            check(got["vertices"] == len(verts) and got["faces"] == triangles,
                  "%s: %d vertices, %d faces; expected %d, %d" % (
                      out, got["vertices"], got["faces"], len(verts), triangles))
            check(got["texcoords"] == (len(verts) if flags else 0), "%s: %d texcoords" % (out, got["texcoords"]))
        # -n: one smooth surface (the grid's bends are under 45 degrees, the
        # pentagon is apart), so group 1 everywhere; without it, no groups
        groups = dump_lines(tool, out, "SMOOTH_GROUP")
        if flags:
            check(len(groups) == 1 and count_of(groups[0][0]) == triangles and
                  all(e.endswith("0x00000001") for e in groups[0][1] if e.startswith("[")),
                  "%s: smoothing %s" % (out, groups))
        else:
            check(groups == [], "%s: smoothing groups without -n" % out)
        back = os.path.join(work, name + ".back.off")
        r = run([mconvert, out, back], module)
        if check(r.returncode == 0, "%s -> .off: %s%s" % (out, r.stdout, r.stderr)):
            _, bv, bf = read_off(back)
            check(len(bv) == len(verts) and len(bf) == triangles,
                  "%s: %d vertices, %d faces" % (back, len(bv), len(bf)))
            check(all(near(a, b) for a, b in zip(bv, verts)), "%s: positions differ" % back)
        print("wrote %s %s: %d vertices, %d triangles" % (name, " ".join(flags) or "-", len(verts), triangles))

    name = READ_FILES[0]
    exp = expected[name]
    out = os.path.join(work, "copy.3ds")
    r = run([mconvert, "-t", "-d", os.path.join(data, name), out], module)
    if check(r.returncode == 0, "%s -> .3ds: %s%s" % (name, r.stdout, r.stderr)):
        got = info(tool, out)
        if got:
            check(got["vertices"] == exp["vertices"] and got["faces"] == exp["faces"] and
                  got["texcoords"] == exp["vertices"],
                  "%s: %d vertices, %d faces, %d texcoords" % (out, got["vertices"], got["faces"], got["texcoords"]))
            # -d has mconvert paint the faces itself (a gradient): one
            # material per distinct colour, every face in one list
            lists = dump_lines(tool, out, "MSH_MAT_GROUP")
            check(got["materials"] == len(lists) and 1 < len(lists) <= exp["faces"],
                  "%s: %d materials, %d face lists" % (out, got["materials"], len(lists)))
            check(sum(count_of(h) for h, _ in lists) == exp["faces"], "%s: faces without a material" % out)
            check(all('"color_' in h for h, _ in lists), "%s: material names" % out)
            check(near(got["bbox"], exp["bbox"]), "%s: bbox %s" % (out, got["bbox"]))
            print("wrote %s -t -d: %d vertices, %d faces, %d materials" % (
                name, got["vertices"], got["faces"], got["materials"]))


def preload_list(module):
    """LD_PRELOAD for the module.  A sanitizer build's module needs the ASan
    runtime loaded first, which the prebuilt mconvert does not do itself."""
    r = run(["ldd", module])
    for line in r.stdout.splitlines():
        parts = line.split()
        if parts and parts[0].startswith("libasan.so") and "=>" in parts:
            return parts[parts.index("=>") + 1] + " " + module
    return module


def main():
    if len(sys.argv) != 6:
        print(__doc__)
        return 2
    mconvert, module, tool, data, work = sys.argv[1:6]
    module = preload_list(module)
    with open(os.path.join(data, "expected.jsonl")) as f:
        expected = {e["file"]: e for e in map(json.loads, f)}
    os.makedirs(work, exist_ok=True)
    check_reading(mconvert, module, data, work, expected)
    check_writing(mconvert, module, tool, data, work, expected)
    return check.finish("mconvert")


if __name__ == "__main__":
    sys.exit(main())
