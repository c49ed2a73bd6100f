# SPDX-License-Identifier: BSD-3-Clause
"""tds_probe.mjs (three.js's TDSLoader) against `3dsc info --json` on every
well-formed .3ds in data/: the same meshes, vertices, triangles and
materials, and no error. This validates the probe that check_import.py uses
as its fourth 3DS reader.

    check_tds_probe.py --data DATA --dsc 3dsc --node NODE --probe tds_probe.mjs [--node-modules DIR]"""
import argparse
import json
import os
import subprocess
import sys
import time

from checking import Checks

def probe(node, script, paths, node_modules=None):
    """TDSLoader's record of each path (one node process for all), by path."""
    cmd = [node, script] + list(paths) + (["--node-modules", node_modules] if node_modules else [])
    out = subprocess.run(cmd, capture_output=True, text=True)
    records = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
    return {r["file"]: r for r in records}, out.stderr


def main():
    ap = argparse.ArgumentParser()
    for flag in ("--data", "--dsc", "--node", "--probe"):
        ap.add_argument(flag, required=True)
    ap.add_argument("--node-modules")
    args = ap.parse_args()
    check = Checks()
    files = []
    for root, _, names in os.walk(args.data):
        for n in names:
            rel = os.path.relpath(os.path.join(root, n), args.data).replace(os.sep, "/")
            if n.lower().endswith(".3ds") and not rel.startswith("invalid/"):
                files.append(rel)
    start = time.time()
    paths = [os.path.join(args.data, rel) for rel in sorted(files)]
    records, err = probe(args.node, args.probe, paths, args.node_modules)
    for rel, path in zip(sorted(files), paths):
        info = json.loads(subprocess.run([args.dsc, "info", "--json", path], capture_output=True, text=True).stdout)
        got = records.get(path)
        if not check(got is not None and not got["errors"], rel + ": TDSLoader reads it without error",
                     "%s %s" % (got and got["errors"], err.strip()[-300:])):
            continue
        want = {"meshes": info["meshes"], "vertices": info["vertices"], "triangles": info["faces"],
                "materials": info["materials"]}
        have = {k: got[k] for k in want}
        check(have == want, rel + ": TDSLoader and 3dsc info agree", "%s vs %s" % (have, want))
    print("TDSLoader on %d files in %.1f s" % (len(files), time.time() - start))
    return check.finish("gltf:tds_probe")


if __name__ == "__main__":
    sys.exit(main())
