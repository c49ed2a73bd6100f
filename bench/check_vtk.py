#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Smoke test of the VTK harnesses: both report what gen3ds wrote.

check_vtk.py --gen3ds G --reader R --importer I --workdir DIR [--objects N]

bench_vtk_reader must give every mesh with all its faces, a point per vertex
at least (splits add points), TCoords and normals on every point, the exact
bounding box and its output size.  bench_vtk_importer (VTK's vtk3DSImporter)
is held to what it does: one actor per mesh, normals, no texture coordinates,
the same bounding box.  Exits 1 on any failure, or when no check ran
(tests/support/checking.py on PYTHONPATH).
"""
import argparse
import json
import os
import subprocess
import sys

from checking import Checks

check = Checks()


def run_json(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
    check(p.returncode == 0, " ".join(os.path.basename(c) for c in cmd[:1]) + " exit status",
          p.stderr.decode(errors="replace"))
    try:
        return json.loads(p.stdout.decode())
    except ValueError:
        check(False, cmd[0] + " output is JSON", repr(p.stdout[:200]))
        return {}


def same_box(got, want):
    return got is not None and len(got) == 6 and all(
        abs(g - w) <= 1e-5 * max(1.0, abs(w)) for g, w in zip(got, want))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen3ds", required=True)
    ap.add_argument("--reader", required=True)
    ap.add_argument("--importer", required=True)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--objects", type=int, default=2)
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    path = os.path.join(args.workdir, "vtk-smoke.3ds")
    exp = run_json([args.gen3ds, "--objects", str(args.objects), path])
    if not exp:
        return 1

    got = run_json([args.reader, path])
    check(got.get("meshes") == exp["meshes"], "reader meshes", "%r vs %r" % (got.get("meshes"), exp["meshes"]))
    check(got.get("faces") == exp["faces"], "reader faces = file faces", "%r vs %r" % (got.get("faces"), exp["faces"]))
    check(got.get("points", 0) >= exp["vertices"], "reader points >= file vertices")
    check(got.get("tcoords") == got.get("points") and got.get("normals") == got.get("points"),
          "reader: TCoords and normals on every point", repr(got))
    check(same_box(got.get("bbox"), exp["bbox"]), "reader bbox", "%r vs %r" % (got.get("bbox"), exp["bbox"]))
    # points 12 B + normals 12 B + TCoords 8 B, and a triangle's 16 B of 32-bit cells
    floor_kib = (got.get("points", 0) * 32 + exp["faces"] * 16) // 1024
    check(got.get("data_kib", 0) >= floor_kib, "reader data size covers its arrays",
          "%r KiB, at least %d" % (got.get("data_kib"), floor_kib))

    imp = run_json([args.importer, path])
    check(imp.get("meshes") == exp["meshes"], "importer: an actor per mesh", repr(imp))
    check(imp.get("normals") == imp.get("points") and imp.get("points", 0) > 0, "importer normals")
    check(imp.get("tcoords") == 0, "importer drops texture coordinates (as documented)")
    check(same_box(imp.get("bbox"), exp["bbox"]), "importer bbox", "%r vs %r" % (imp.get("bbox"), exp["bbox"]))
    return check.finish("check_vtk")


if __name__ == "__main__":
    sys.exit(main())
