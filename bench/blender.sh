#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Blender add-on's import against Blender's own OBJ importer (wm.obj_import,
# C++) on the same geometry: a gen3ds --profile real file (the shape issue 27 judges
# targets on), and its drawn meshes written as OBJ (v, vt, f; and again with the
# smoothing normals as vn).  Each import in a fresh `blender -b --factory-startup`,
# timed inside Blender around the operator; the kinds alternate, RUNS rounds, medians.
#   bench/blender.sh BUILD [SIZE_MB] [RUNS]
# BUILD: a tree configured with -DLIB3DSC_BUILD_PYTHON=ON (the package in BUILD/python).
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1 size=${2:-100} runs=${3:-3}
out=bench/out/blender
mkdir -p "$out"
# the files are kept between runs (gen3ds is deterministic; writing the OBJ takes minutes),
# named by profile: the tiles files of earlier runs are not taken for real ones
name=scene-real-$size
if [ ! -s "$out/$name.3ds" ]; then
  cc -std=c99 -O2 -Ilib3dsc/include -o "$out/gen3ds" bench/gen3ds.c lib3dsc/src/*.c -lm   # with the core's writer
  "$out/gen3ds" --profile real --size-mb "$size" "$out/$name.3ds" >"$out/$name.json"
fi
[ -s "$out/$name.obj" ] && [ "$out/$name.obj" -nt "$out/$name.3ds" ] ||
  /usr/bin/python3 bench/bench_blender.py obj "$build/python" "$out/$name.3ds" "$out/$name.obj"
# the same with each corner's smoothing normal (vn), which Blender's OBJ importer sets as custom normals
[ -s "$out/$name-normals.obj" ] && [ "$out/$name-normals.obj" -nt "$out/$name.3ds" ] ||
  /usr/bin/python3 bench/bench_blender.py obj "$build/python" "$out/$name.3ds" "$out/$name-normals.obj" normals
: >"$out/times.txt"
for _ in $(seq "$runs"); do
  for spec in "$name.3ds NORMALS" "$name.3ds SHARP_EDGES" "$name.obj" "$name-normals.obj"; do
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
