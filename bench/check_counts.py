#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Differential check: every reader reports what gen3ds says it wrote.

Generate mode (the ctest smoke test):
  check_counts.py --gen3ds G --3dsc T [--lib3ds L] [--assimp A] [--readsum R]
                  --workdir DIR [--objects N]
Existing-file mode (bench/run.sh):
  check_counts.py --file F --expected F.json --3dsc T [--lib3ds L] ...

Counts must match exactly, the bounding box within float tolerance.
assimp is held to its own terms: its 3DS loader stores three vertices per
face and splits each mesh by material.  Exits 1 on any failure, or when no
check ran (tests/support/checking.py on PYTHONPATH).
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys

from checking import Checks

TIMEOUT = 1800


class Checker(Checks):
    """The shared tally, with comparisons that show both sides."""

    def equal(self, what, got, want):
        return self(got == want, what, "got %r, want %r" % (got, want))

    def bbox(self, what, got, want):
        if got is None or want is None or len(got) != 6 or len(want) != 6:
            return self(got == want, what, "got %r, want %r" % (got, want))
        bad = [i for i in range(6) if abs(got[i] - want[i]) > 1e-5 * max(1.0, abs(want[i]))]
        return self(not bad, what, "got %r, want %r" % (got, want))


def run_json(cmd, chk, what):
    """Run cmd, parse its stdout as one JSON object; None on failure."""
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=TIMEOUT)
    except (OSError, subprocess.TimeoutExpired) as e:
        chk(False, what, "could not run %s: %s" % (cmd[0], e))
        return None
    if not chk(p.returncode == 0, what + " exit status",
                     "%d, stderr: %s" % (p.returncode, p.stderr.decode(errors="replace").strip())):
        return None
    try:
        return json.loads(p.stdout.decode())
    except ValueError as e:
        chk(False, what + " output", "not JSON (%s): %r" % (e, p.stdout[:200]))
        return None


def file_digest(path):
    h = hashlib.sha256()
    total = 0
    with open(path, "rb") as f:
        while True:
            b = f.read(1 << 20)
            if not b:
                break
            total += sum(b)
            h.update(b)
    return h.hexdigest(), total


def check_file(args, chk, path, exp, name):
    size = os.path.getsize(path)
    chk.equal("%s: file size = gen3ds bytes" % name, size, exp["bytes"])

    exact_3dsc = ["version", "mesh_version", "objects", "meshes", "vertices", "faces",
                  "texcoords", "materials", "maps", "kf_nodes", "kf_keys", "frames", "chunks"]
    for extra in ([], ["--chunk-size", "4093"]):
        tag = "%s: 3dsc info%s" % (name, " " + " ".join(extra) if extra else "")
        got = run_json([args.tool] + extra + ["info", "--json", path], chk, tag)
        if got is None:
            continue
        chk.equal(tag + " ok", got.get("ok"), True)
        chk.equal(tag + " root", got.get("root"), "3ds")
        for k in exact_3dsc:
            chk.equal("%s %s" % (tag, k), got.get(k), exp[k])
        chk.equal(tag + " unknown_chunks", got.get("unknown_chunks"), 0)
        chk.equal(tag + " warning_count", got.get("warning_count"), 0)
        chk.bbox(tag + " bbox", got.get("bbox"), exp["bbox"])
    p = subprocess.run([args.tool, "validate", "--strict", path], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=TIMEOUT)
    chk(p.returncode == 0, "%s: 3dsc validate --strict" % name,
              p.stdout.decode(errors="replace").strip())

    if args.lib3ds:
        tag = "%s: lib3ds" % name
        got = run_json([args.lib3ds, path], chk, tag)
        if got is not None:
            for k in ["meshes", "vertices", "faces", "texcoords", "materials", "kf_nodes", "frames"]:
                chk.equal("%s %s" % (tag, k), got.get(k), exp[k])
            chk.bbox(tag + " bbox", got.get("bbox"), exp["bbox"])

    if args.assimp:
        tag = "%s: assimp" % name
        got = run_json([args.assimp, path], chk, tag)
        if got is not None:
            chk.equal(tag + " faces", got.get("faces"), exp["faces"])
            chk.equal(tag + " vertices (3 per face)", got.get("vertices"), 3 * exp["faces"])
            # (the real profile leaves UVs out of some meshes: uv_faces)
            chk.equal(tag + " texcoords (3 per face)", got.get("texcoords"), 3 * exp.get("uv_faces", exp["faces"]))
            chk.equal(tag + " meshes (one per material group)", got.get("meshes"),
                      exp["material_groups"])
            chk.equal(tag + " materials", got.get("materials"), exp["materials"])
            chk.equal(tag + " kf_nodes", got.get("kf_nodes"), exp["kf_nodes"])
            # assimp moves vertices by the inverse mesh matrix: only tiles' are the identity
            if exp.get("profile", "tiles") == "tiles":
                chk.bbox(tag + " bbox", got.get("bbox"), exp["bbox"])

    if args.readsum:
        tag = "%s: readsum" % name
        got = run_json([args.readsum, path], chk, tag)
        if got is not None:
            chk.equal(tag + " bytes", got.get("bytes"), size)
            if size <= 64 << 20:  # summing in Python is slow beyond that
                chk.equal(tag + " sum", got.get("sum"), file_digest(path)[1])


def generate(args, chk, name, gen_args):
    path = os.path.join(args.workdir, name + ".3ds")
    exp = run_json([args.gen3ds] + gen_args + [path], chk, "gen3ds " + " ".join(gen_args))
    return path, exp


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen3ds")
    ap.add_argument("--3dsc", dest="tool", required=True)
    ap.add_argument("--lib3ds")
    ap.add_argument("--assimp")
    ap.add_argument("--readsum")
    ap.add_argument("--workdir")
    ap.add_argument("--objects", type=int, default=3)
    ap.add_argument("--file")
    ap.add_argument("--expected")
    args = ap.parse_args()
    chk = Checker()

    if args.file:
        if not args.expected:
            ap.error("--file needs --expected")
        with open(args.expected) as f:
            exp = json.load(f)
        check_file(args, chk, args.file, exp, os.path.basename(args.file))
    else:
        if not args.gen3ds or not args.workdir:
            ap.error("generate mode needs --gen3ds and --workdir")
        os.makedirs(args.workdir, exist_ok=True)
        # objects at the 16-bit limits, two materials each
        path, exp = generate(args, chk, "smoke", ["--objects", str(args.objects)])
        if exp is not None:
            chk(exp["vertices"] == 65532 * args.objects and exp["faces"] == 65278 * args.objects,
                      "gen3ds: default objects hold 65532 vertices and 65278 faces", repr(exp))
            check_file(args, chk, path, exp, "smoke")
        # one band per tile: a single material group per mesh
        path, exp = generate(args, chk, "tiny", ["--objects", "5", "--strips", "1", "--columns", "4"])
        if exp is not None:
            chk.equal("tiny: material_groups", exp["material_groups"], 5)
            check_file(args, chk, path, exp, "tiny")
        # --size-mb picks the object count nearest the target, and the
        # output depends on the options only
        path, exp = generate(args, chk, "size5", ["--size-mb", "5"])
        if exp is not None:
            per_object = exp["bytes"] / exp["objects"]
            chk(abs(exp["bytes"] - 5e6) <= per_object / 2 + 1, "gen3ds --size-mb 5 near 5 MB",
                      "%d bytes, %d objects" % (exp["bytes"], exp["objects"]))
            again, exp2 = generate(args, chk, "size5-again", ["--objects", str(exp["objects"])])
            if exp2 is not None:
                chk.equal("gen3ds output is deterministic", file_digest(again)[0], file_digest(path)[0])

    return chk.finish("check_counts")


if __name__ == "__main__":
    sys.exit(main())
