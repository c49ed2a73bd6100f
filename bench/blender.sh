#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Blender add-on's import against Blender's own OBJ importer (wm.obj_import,
# C++) on the same geometry: a gen3ds file, and its drawn meshes written as OBJ
# (v, vt, f; and again with the smoothing normals as vn).  Each import in a fresh `blender -b --factory-startup`, timed
# inside Blender around the operator; the kinds alternate, RUNS rounds, medians.
#   bench/blender.sh BUILD [SIZE_MB] [RUNS]
# BUILD: a tree configured with -DLIB3DSC_BUILD_PYTHON=ON (the package in BUILD/python).
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1 size=${2:-100} runs=${3:-3}
out=bench/out/blender
mkdir -p "$out"
# the files are kept between runs (gen3ds is deterministic; writing the OBJ takes minutes)
if [ ! -s "$out/scene-$size.3ds" ]; then
  cc -O2 -o "$out/gen3ds" bench/gen3ds.c tools/3dsc/json.c -Itools/3dsc -lm
  "$out/gen3ds" --size-mb "$size" "$out/scene-$size.3ds" >"$out/scene-$size.json"
fi
[ -s "$out/scene-$size.obj" ] && [ "$out/scene-$size.obj" -nt "$out/scene-$size.3ds" ] ||
  /usr/bin/python3 bench/bench_blender.py obj "$build/python" "$out/scene-$size.3ds" "$out/scene-$size.obj"
# the same with each corner's smoothing normal (vn), which Blender's OBJ importer sets as custom normals
[ -s "$out/scene-$size-normals.obj" ] && [ "$out/scene-$size-normals.obj" -nt "$out/scene-$size.3ds" ] ||
  /usr/bin/python3 bench/bench_blender.py obj "$build/python" "$out/scene-$size.3ds" "$out/scene-$size-normals.obj" normals
: >"$out/times.txt"
for _ in $(seq "$runs"); do
  for spec in "scene-$size.3ds NORMALS" "scene-$size.3ds SHARP_EDGES" "scene-$size.obj" "scene-$size-normals.obj"; do
    # shellcheck disable=SC2086
    set -- $spec
    blender -b --factory-startup --python bench/bench_blender.py -- time "$build/python" blender "$out/$1" ${2:-} 2>&1 |
      grep '^SECONDS' | tee -a "$out/times.txt"
  done
done
python3 - "$out/times.txt" "$size" <<'PY'
import statistics, sys
times = {}
for line in open(sys.argv[1]):
    _, kind, s = line.split()[:3]
    times.setdefault(kind, []).append(float(s))
med = {k: statistics.median(v) for k, v in times.items()}
print(f"{sys.argv[2]} MB: " + ", ".join(f"{k} {v:.2f} s" for k, v in med.items()))
for k in med:
    if not k.startswith("obj"):
        print(f"{k} / obj = {med[k] / med['obj']:.2f}, / obj-normals = {med[k] / med['obj-normals']:.2f}")
PY
