#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""ctest bench:gen_real: `gen3ds --profile real` is deterministic, readable,
counts what it writes, and has the shape measured over real files.

    check_gen_real.py --gen3ds GEN --3dsc TOOL --workdir DIR

Run with the lib3dsc Python package on PYTHONPATH (bench/shape.py reads
with it) and tests/support (checking.py).  For two seeds: the same seed
twice gives the same bytes, another seed other bytes; `3dsc validate
--strict` accepts the file; `3dsc info --json` finds the counts gen3ds
printed; bench/shape.py finds the shape of bench/shape-corpus.json within
its tolerance.  Also: --size-mb lands near its target, and `--profile tiles`
writes what gen3ds writes without the option.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys

from checking import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
import shape  # noqa: E402 (bench/, beside this script)

COUNTS = ("objects", "meshes", "vertices", "faces", "texcoords", "materials", "maps", "kf_nodes", "kf_keys",
          "frames", "bbox", "chunks", "drawn_faces")


def gen(args, out, *opts):
    r = subprocess.run([args.gen3ds, *opts, out], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("gen3ds %s: exit %d: %s" % (" ".join(opts), r.returncode, r.stderr))
    with open(out, "rb") as f:
        return json.loads(r.stdout), hashlib.sha256(f.read()).hexdigest()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gen3ds", required=True)
    ap.add_argument("--3dsc", dest="tool", required=True)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--objects", type=int, default=60)
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    check = Checks()
    with open(os.path.join(HERE, "shape-corpus.json")) as f:
        ref = json.load(f)

    digests = {}
    for seed in ("7", "8"):
        path = os.path.join(args.workdir, "real-%s.3ds" % seed)
        expected, digest = gen(args, path, "--profile", "real", "--objects", str(args.objects), "--seed", seed)
        _, again = gen(args, path + ".again", "--profile", "real", "--objects", str(args.objects), "--seed", seed)
        check(digest == again, "seed %s: the same bytes twice" % seed)
        digests[seed] = digest
        check(expected["bytes"] == os.path.getsize(path), "seed %s: bytes as printed" % seed)
        v = subprocess.run([args.tool, "validate", "--strict", path], capture_output=True, text=True)
        check(v.returncode == 0, "seed %s: 3dsc validate --strict" % seed, v.stdout + v.stderr)
        info = json.loads(subprocess.run([args.tool, "info", "--json", path], capture_output=True,
                                         text=True, check=True).stdout)
        for k in COUNTS:
            check(info[k] == expected[k], "seed %s: %s" % (seed, k), "3dsc %r, gen3ds %r" % (info[k], expected[k]))
        check(info["warning_count"] == 0, "seed %s: no warnings" % seed, repr(info["warnings"]))
        # the keyframer draws every node: instances are drawn twice
        check(info["drawn_nodes"] == expected["drawn_meshes"] == expected["kf_nodes"], "seed %s: every node drawn" % seed)
        got = shape.summarize([shape.file_shape(path)])
        bad, n = shape.check(got, ref, 0.1)
        check(n > 30 and not bad, "seed %s: the shape of real files (%d figures)" % (seed, n), "; ".join(bad))
        check(got["vertices"]["max"] <= 65535 and got["faces"]["max"] <= 65535, "seed %s: 16-bit meshes" % seed)
    check(digests["7"] != digests["8"], "two seeds, two files")

    path = os.path.join(args.workdir, "real-size.3ds")
    expected, _ = gen(args, path, "--profile", "real", "--size-mb", "6")
    check(abs(expected["bytes"] - 6e6) < 0.6e6, "--size-mb 6 within 10%", "%d bytes" % expected["bytes"])

    _, tiles = gen(args, os.path.join(args.workdir, "tiles.3ds"), "--objects", "2", "--strips", "9")
    _, named = gen(args, os.path.join(args.workdir, "tiles-named.3ds"), "--profile", "tiles", "--objects", "2",
                   "--strips", "9")
    check(tiles == named, "--profile tiles is the default")
    return check.finish("bench:gen_real")


if __name__ == "__main__":
    sys.exit(main())
