# SPDX-License-Identifier: BSD-3-Clause
"""The two independent evaluations of the Blender-written glTF files agree:
Blender's own (NAME.blender.json, written in the session that exported the
file) and three.js's (gltf_frames.mjs on NAME.glb and on NAME.gltf). Per mesh
and frame, within 1e-5 of the diagonal; the triangle counts equal; cameras'
and lights' positions and directions equal. Where Blender's glTF export does
not hold what Blender draws (APPROXIMATE, by mesh), the check is that they
differ, so a change in the exporter is noticed.

    check_oracles.py --dir DIR [--dir DIR2] --node NODE --script gltf_frames.mjs
                     [--node-modules DIR] [--only NAME,...]"""
import argparse
import glob
import os
import sys
import time

import frames
from checking import Checks

FORMS = (".glb", ".gltf", ".embedded.gltf")

# Meshes whose animation Blender's (non-sampled) export cannot reproduce, by
# scene: Blender -> glTF is expected above the tolerance for these (and within
# it for the scene's other meshes).
APPROXIMATE = {
    "animation_approx": {
        # the exporter writes quaternion keys with tangents from the Euler handles
        "BezierSpin": "a Bezier Euler rotation on two axes",
        # Blender interpolates the angles, glTF slerps the keys' quaternions
        "EulerLinear": "LINEAR keys on two Euler angles at once",
    },
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", action="append", required=True)
    ap.add_argument("--node", required=True)
    ap.add_argument("--script", required=True)
    ap.add_argument("--node-modules")
    ap.add_argument("--only")
    args = ap.parse_args()
    check = Checks()
    oracles = sorted(p for d in args.dir for p in glob.glob(os.path.join(d, "*.blender.json")))
    if args.only:
        oracles = [p for p in oracles if os.path.basename(p)[:-len(".blender.json")] in args.only.split(",")]
    check.require(bool(oracles), "Blender oracles found", " ".join(args.dir))
    inputs = [os.path.join(os.path.dirname(p), os.path.basename(p)[:-len(".blender.json")] + ext)
              for p in oracles for ext in FORMS]
    inputs = [p for p in inputs if os.path.exists(p)]  # the big mesh is .glb only, one scene .embedded.gltf
    check.require(bool(inputs), "glTF files found")
    start = time.time()
    evaluated = dict(zip(inputs, frames.run_three(args.node, args.script, inputs, args.node_modules)))
    print("three.js evaluated %d files in %.2f s" % (len(inputs), time.time() - start))
    for path in oracles:
        name = os.path.basename(path)[:-len(".blender.json")]
        blender = frames.load(path)
        for ext in FORMS:
            start = time.time()
            tag = name + ext
            three = evaluated.get(os.path.join(os.path.dirname(path), name + ext))
            if three is None:
                check(ext != ".glb", tag + ": the .glb of each oracle exists")
                continue
            check(three["frames"] == blender["frames"], tag + ": the same frames",
                  "%s vs %s" % (three["frames"][-1:], blender["frames"][-1:]))
            check(sorted(three["meshes"]) == sorted(blender["meshes"]), tag + ": the same meshes",
                  "%s vs %s" % (sorted(three["meshes"]), sorted(blender["meshes"])))
            common = [m for m in blender["meshes"] if m in three["meshes"]]
            tris = {m: (blender["meshes"][m]["triangles"], three["meshes"][m]["triangles"]) for m in common}
            check(all(a == b for a, b in tris.values()), tag + ": triangle counts", str(tris))
            if three["frames"] != blender["frames"]:
                continue
            approx = APPROXIMATE.get(name, {})
            exact = [m for m in common if m not in approx]
            worst, frame, mesh = frames.compare(three, blender, meshes=exact)
            pos, ang = frames.views_difference(blender, three)
            check(worst <= frames.TOLERANCE, tag + ": Blender and three.js draw the same",
                  "%.3g of the diagonal at frame %s, mesh %s" % (worst, frame, mesh))
            for m in sorted(approx):
                off = frames.compare(three, blender, meshes=[m])[0]
                check(off > frames.TOLERANCE, "%s: %s: Blender draws otherwise (%s)" % (tag, m, approx[m]), "%.3g" % off)
                print("%-24s %s: %s: %.2e of the diagonal, as documented" % (tag, m, approx[m], off))
            check(sorted(three["views"]) == sorted(blender["views"]), tag + ": the same cameras and lights",
                  "%s vs %s" % (sorted(three["views"]), sorted(blender["views"])))
            check(pos <= frames.TOLERANCE and ang <= 1e-5, tag + ": cameras and lights placed alike",
                  "position %.3g of the diagonal, direction %.3g rad" % (pos, ang))
            print("%-24s frames %3d meshes %2d triangles %6d  worst %.2e of the diagonal (frame %s, %s)  "
                  "views %.1e / %.1e rad  %.2f s" % (tag, len(blender["frames"]), len(common),
                                                      sum(a for a, _ in tris.values()), worst, frame, mesh,
                                                      pos, ang, time.time() - start), flush=True)
    return check.finish("gltf:oracles")


if __name__ == "__main__":
    sys.exit(main())
