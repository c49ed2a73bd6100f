# SPDX-License-Identifier: BSD-3-Clause
"""The committed glTF inputs (data/gltf) are what blender/make_scenes.py
makes: Blender re-makes every scene into WORK and each committed file must be
byte for byte the new one (the files come from this script, not from hand
edits). The big mesh (over 65535 vertices, 3.7 MB, not committed) is made
here only, and its two evaluations (Blender's, three.js's) are compared as
check_oracles.py compares the committed ones.

    check_blender_inputs.py --blender BLENDER --data DATA/gltf --work WORK
                            --python PYTHON --node NODE --script gltf_frames.mjs [--node-modules DIR]"""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import time

from checking import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
GENERATED_ONLY = ("bigmesh.",)  # made at test time, not committed


def main():
    ap = argparse.ArgumentParser()
    for flag in ("--blender", "--data", "--work", "--python", "--node", "--script"):
        ap.add_argument(flag, required=True)
    ap.add_argument("--node-modules")
    args = ap.parse_args()
    check = Checks()
    shutil.rmtree(args.work, ignore_errors=True)
    start = time.time()
    r = subprocess.run([args.blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                        os.path.join(HERE, "blender", "make_scenes.py"), "--", args.work],
                       capture_output=True, text=True)
    check.require(r.returncode == 0, "Blender makes the scenes", (r.stdout + r.stderr)[-800:])
    print("Blender made the scenes in %.1f s" % (time.time() - start))
    made = sorted(os.listdir(args.work))
    committed = sorted(os.listdir(args.data))
    expected = [n for n in made if not n.startswith(GENERATED_ONLY)]
    check(committed == expected, "data/gltf holds exactly the files the script makes (but the big mesh)",
          "only committed: %s; only made: %s" % (sorted(set(committed) - set(expected)),
                                                 sorted(set(expected) - set(committed))))
    for name in sorted(set(committed) & set(expected)):
        check(filecmp.cmp(os.path.join(args.data, name), os.path.join(args.work, name), shallow=False),
              name + ": the committed file is the one Blender makes")
    big = [n for n in made if n.startswith(GENERATED_ONLY)]
    check(sorted(big) == ["bigmesh.blender.json", "bigmesh.glb"], "the big mesh made, and its oracle", str(big))
    cmd = [args.python, os.path.join(HERE, "check_oracles.py"), "--dir", args.work, "--only", "bigmesh",
           "--node", args.node, "--script", args.script] + (["--node-modules", args.node_modules] if args.node_modules else [])
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stdout.strip())
    check(r.returncode == 0, "the big mesh's two evaluations agree", r.stderr[-500:])
    return check.finish("gltf:blender_inputs")


if __name__ == "__main__":
    sys.exit(main())
