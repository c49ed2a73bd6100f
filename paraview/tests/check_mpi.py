# python3 check_mpi.py N PLUGIN DATA_DIR EXPECTED_JSONL OUT_DIR FILE... -- MPIEXEC_AND_PVBATCH_COMMAND...
# Runs pv_mpi_rank.py on N ranks, then checks that the partitions the ranks kept add up to the
# whole scene exactly once: every mesh on exactly one rank, the same names everywhere, the
# counts and bounds of data/expected.jsonl, and that the ranks read the file between them about
# once (each its own objects and the small chunks every rank reads), never each the whole of it.
import glob
import json
import os
import subprocess
import sys

from reference import close, expected


def fail(message):
    sys.exit("FAIL: " + message)


def main(argv):
    split = argv.index("--")
    ranks, plugin, data_dir, jsonl, out_dir = int(argv[1]), argv[2], argv[3], argv[4], argv[5]
    files, command = argv[6:split], argv[split + 1:]
    os.makedirs(out_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out_dir, "rank*.json")):
        os.remove(old)
    here = os.path.dirname(os.path.abspath(__file__))
    run = command + [os.path.join(here, "pv_mpi_rank.py"), plugin, out_dir] + files
    print(" ".join(run), flush=True)
    if subprocess.call(run) != 0:
        fail("the MPI run failed")
    reports = []
    for path in sorted(glob.glob(os.path.join(out_dir, "rank*.json"))):
        with open(path) as f:
            reports.append(json.load(f))
    if sorted(r["rank"] for r in reports) != list(range(ranks)) or any(r["ranks"] != ranks for r in reports):
        fail("expected reports from ranks 0..%d of %d, got %s"
             % (ranks - 1, ranks, [(r["rank"], r["ranks"]) for r in reports]))
    for path in files:
        want = expected(jsonl, data_dir, path)
        names = reports[0]["files"][path]["names"]
        if len(names) != want["meshes"] or not all(names):
            fail("%s: %d named meshes %s, expected %d" % (path, len(names), names, want["meshes"]))
        owner = {}
        total = {"points": 0, "cells": 0, "uvs": 0}
        bounds = None
        for report in reports:
            mine = report["files"][path]
            if mine["names"] != names:
                fail("%s: rank %d names %s differ from rank 0 %s" % (path, report["rank"], mine["names"], names))
            for part in mine["kept"]:
                i = part["index"]
                if i in owner:
                    fail("%s: mesh %d (%s) kept by ranks %d and %d" % (path, i, names[i], owner[i], report["rank"]))
                if part["name"] != names[i] or part["object_name"] != names[i]:
                    fail("%s: mesh %d is %s/%s, expected %s" % (path, i, part["name"], part["object_name"], names[i]))
                owner[i] = report["rank"]
                for key in total:
                    total[key] += part[key]
                b = part["bounds"]
                if b:
                    bounds = b if bounds is None else [min(bounds[k], b[k]) if k % 2 == 0 else max(bounds[k], b[k])
                                                       for k in range(6)]
        if sorted(owner) != list(range(len(names))):
            fail("%s: meshes %s kept by no rank" % (path, sorted(set(range(len(names))) - set(owner))))
        for key, field in (("points", "vertices"), ("cells", "faces"), ("uvs", "texcoords")):
            if total[key] != want[field]:
                fail("%s: the ranks hold %d %s together, expected %d" % (path, total[key], key, want[field]))
        if want["bbox"]:
            got = [bounds[0], bounds[2], bounds[4], bounds[1], bounds[3], bounds[5]]
            if not all(close(g, w) for g, w in zip(got, want["bbox"])):
                fail("%s: union bounds %s, expected %s" % (path, got, want["bbox"]))
        share = [sum(1 for r in owner.values() if r == k) for k in range(ranks)]
        size = os.path.getsize(path)
        read = [r["files"][path]["bytes_read"] for r in reports]
        held = [k for k in range(ranks) if share[k]]
        # Objects are read once over all ranks; what every rank reads besides
        # (header chunks, materials, the keyframer) is counted once per rank.
        if len(held) > 1 and (max(read) >= size or sum(read) > size + (ranks - 1) * (size - max(read))):
            fail("%s: the ranks read %s bytes of a %d-byte file" % (path, read, size))
        print("%s: %d meshes once each, per rank %s; %d vertices, %d faces, %d UVs; bytes read per rank %s of %d"
              % (path, len(names), share, total["points"], total["cells"], total["uvs"], read, size))
    print("OK %d files on %d ranks" % (len(files), ranks))


main(sys.argv)
