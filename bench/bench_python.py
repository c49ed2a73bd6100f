#!/usr/bin/env python3
"""The Python package on a 10-million-vertex generated file, next to the C++
scene layer building the same meshes (bench_placement placed: read with the
meshes kept, Placer, every drawn mesh placed once).

    bench/bench_python.py --build build/bench-py [--file F | --objects 153] [--runs 5] [--json OUT]

--file reads F (bench/run.sh: its largest --profile real file); without it a tiles file of
--objects meshes is generated.

Needs a tree configured with -DLIB3DSC_BUILD_BENCH=ON -DLIB3DSC_BUILD_PYTHON=ON and
run with the venv's python (build/venv/bin/python).  Each measurement is its own
process (peak RSS from getrusage); prints a Markdown table for bench/RESULTS.md,
and with --json writes the figures (bench/run.sh hands them to report.py).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

CHILD = r"""
import resource, sys, time
sys.path.insert(0, sys.argv[1])
import lib3dsc
path, placement = sys.argv[2], sys.argv[3]
if placement == "none":   # the interpreter, numpy and the module alone
    print(json.dumps(dict(peak_mib=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)))
    sys.exit(0)
t = time.perf_counter()
s = lib3dsc.read(path, placement=placement)
ms = (time.perf_counter() - t) * 1e3
v = sum(len(m.points) for m in s.meshes)
f = sum(len(m.faces) for m in s.meshes)
nbytes = sum(a.nbytes for m in s.meshes for a in (m.points, m.faces, m.uv, m.face_material, m.smoothing, m.edge_flags)
             if a is not None)
print(json.dumps(dict(ms=ms, vertices=v, faces=f, meshes=len(s.meshes), array_mib=nbytes / 2**20,
                      peak_mib=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)))
""".replace("import resource", "import json, resource")


def python_run(build, path, placement):
    out = subprocess.run([sys.executable, "-c", CHILD, os.path.join(build, "python"), path, placement],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def cxx_run(build, path):
    out = subprocess.run([os.path.join(build, "bench", "bench_placement"), "placed", path], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--file", help="the .3ds to read (default: a generated tiles file)")
    ap.add_argument("--objects", type=int, default=153)   # 153 x 65532 = 10.03 M vertices
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--json", help="write the medians and ratios here")
    a = ap.parse_args()
    os.makedirs("bench/out", exist_ok=True)
    path = a.file or f"bench/out/python-{a.objects}.3ds"
    if not a.file and not os.path.exists(path):
        subprocess.run([os.path.join(a.build, "bench", "gen3ds"), "--objects", str(a.objects), path],
                       check=True, stdout=subprocess.DEVNULL)
    python_run(a.build, path, "keyframer")   # warm the page cache
    rows = {"cxx": [], "keyframer": [], "as_stored": []}
    for _ in range(a.runs):   # interleaved: drift hits every reader alike
        rows["cxx"].append(cxx_run(a.build, path))
        rows["keyframer"].append(python_run(a.build, path, "keyframer"))
        rows["as_stored"].append(python_run(a.build, path, "as_stored"))
    base = python_run(a.build, path, "none")["peak_mib"]
    print(json.dumps(rows["cxx"][0]))
    cxx_ms = statistics.median(r["read_ms"] + r["placer_ms"] + r["first_place_ms"] for r in rows["cxx"])
    cxx_peak = max(r["peak_mib"] for r in rows["cxx"])
    print(f"file: {path}, {os.path.getsize(path) / 1e6:.0f} MB, {rows['keyframer'][0]['vertices']} vertices, "
          f"{rows['keyframer'][0]['faces']} faces, {rows['keyframer'][0]['meshes']} meshes; median of {a.runs}\n")
    print("| reader | time | / C++ | peak RSS | numpy arrays | peak - arrays - import |")
    print("|---|---:|---:|---:|---:|---:|")
    print(f"| C++ scene layer: read (meshes kept) + Placer + place all | {cxx_ms:.0f} ms | 1.00 | {cxx_peak:.0f} MiB | | |")
    for key in ("keyframer", "as_stored"):
        ms = statistics.median(r["ms"] for r in rows[key])
        peak = max(r["peak_mib"] for r in rows[key])
        print(f"| lib3dsc.read(placement=\"{key}\") | {ms:.0f} ms | {ms / cxx_ms:.2f} | {peak:.0f} MiB | "
              f"{rows[key][0]['array_mib']:.0f} MiB | {peak - rows[key][0]['array_mib'] - base:.0f} MiB |")
    print(f"\n(import lib3dsc alone: {base:.0f} MiB peak RSS)")
    if a.json:
        summary = {"file": path, "bytes": os.path.getsize(path), "runs": a.runs,
                   "vertices": rows["keyframer"][0]["vertices"], "faces": rows["keyframer"][0]["faces"],
                   "meshes": rows["keyframer"][0]["meshes"], "cxx_ms": cxx_ms, "cxx_peak_mib": cxx_peak,
                   "import_peak_mib": base}
        for key in ("keyframer", "as_stored"):
            ms = statistics.median(r["ms"] for r in rows[key])
            summary[key] = {"ms": ms, "ratio": ms / cxx_ms, "peak_mib": max(r["peak_mib"] for r in rows[key]),
                            "array_mib": rows[key][0]["array_mib"]}
        with open(a.json, "w") as f:
            json.dump(summary, f)


if __name__ == "__main__":
    main()
