#!/usr/bin/env bash
# Benchmark `3dsc info --json`, the VTK readers, lib3ds 1.3 and assimp against
# the read floor (dd into a 64 KiB buffer) on generated files, then OpenMesh,
# placement, write_scene against `3dsc copy`, ParaView and Python; writes the
# markdown of RESULTS.md, prints it.
#
# Usage: bench/run.sh [--quick] [--sizes "40 400"] [--profiles "tiles real"] [--rounds N] [--runs N]
#                     [--fast-turns N] [--output FILE]
#   default: 40 MB and 400 MB files of both gen3ds profiles, results in bench/RESULTS.md
#   --quick: one 20 MB file of each profile, results in bench/out/RESULTS-quick.md
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit "${1:-2}"; }

sizes=(40 400)
profiles=(tiles real)
rounds=""
runs=""
turns=5
output=bench/RESULTS.md
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) sizes=(20); output=bench/out/RESULTS-quick.md ;;
    --sizes) [ $# -ge 2 ] || usage; read -r -a sizes <<< "$2"; shift ;;
    --profiles) [ $# -ge 2 ] || usage; read -r -a profiles <<< "$2"; shift ;;
    --rounds) [ $# -ge 2 ] || usage; rounds=$2; shift ;;
    --runs) [ $# -ge 2 ] || usage; runs=$2; shift ;;
    --fast-turns) [ $# -ge 2 ] || usage; turns=$2; shift ;;
    --output) [ $# -ge 2 ] || usage; output=$2; shift ;;
    -h|--help) usage 0 ;;
    *) echo "run.sh: unknown argument $1" >&2; usage ;;
  esac
  shift
done

scripts/deps.sh core bench
scripts/deps.sh openmesh   # OpenMesh: bench_openmesh (3DS through lib3dsc::openmesh, PLY, OM)
scripts/deps.sh vtk        # VTK: bench_vtk_reader (vtk3DSReader), bench_vtk_importer (vtk3DSImporter)
scripts/deps.sh paraview   # ParaView: pvbatch and the GUI opening the file (bench/paraview.sh)
scripts/deps.sh python     # Python: lib3dsc.read against the C++ scene layer (bench/bench_python.py)
[ -x build/venv/bin/python ] || /usr/bin/python3 -m venv build/venv
build/venv/bin/pip install -q -r python/requirements-test.txt

build=build/bench
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIB3DSC_BUILD_BENCH=ON \
  -DLIB3DSC_BUILD_OPENMESH=ON -DLIB3DSC_BUILD_VTK=ON -DLIB3DSC_BUILD_PARAVIEW=ON -DLIB3DSC_BUILD_PYTHON=ON >/dev/null
# only what is measured: the rest of the tree need not build for a benchmark
cmake --build "$build" --target 3dsc gen3ds bench_readsum bench_lib3ds bench_assimp bench_openmesh \
  bench_vtk_reader bench_vtk_importer bench_placement bench_write_scene lib3dsc_python lib3dsc \
  touch_floor bench_normals 3dsc-gltf bench_assimp_export

tool=$PWD/$build/bin/3dsc
gen=$PWD/$build/bench/gen3ds
readsum=$PWD/$build/bench/bench_readsum
lib3ds=$PWD/$build/bench/bench_lib3ds
assimp=$PWD/$build/bench/bench_assimp
om=$PWD/$build/bench/bench_openmesh
vtkreader=$PWD/$build/bench/bench_vtk_reader
vtkimporter=$PWD/$build/bench/bench_vtk_importer
touchfloor=$PWD/$build/bench/touch_floor
normals=$PWD/$build/bench/bench_normals
out=$PWD/bench/out
mkdir -p "$out"

pkgver() { dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo unknown; }
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD 2>/dev/null || commit="$commit (with uncommitted changes)"
python3 - "$out/env.json" <<EOF
import json, sys
cpu = "unknown CPU"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"):
        cpu = line.split(":", 1)[1].strip()
        break
mem = "unknown memory"
for line in open("/proc/meminfo"):
    if line.startswith("MemTotal"):
        mem = "%.0f GB RAM" % (int(line.split()[1]) * 1024 / 1e9)
json.dump({"date": "$(date -u '+%Y-%m-%d %H:%M UTC')", "commit": "$commit", "cpu": cpu,
           "cores": "$(nproc)", "mem": mem, "kernel": "$(uname -r)",
           "cc": "$(cc --version | head -1)", "lib3ds": "$(pkgver lib3ds-dev)",
           "assimp": "$(pkgver libassimp-dev)", "hyperfine": "$(hyperfine --version)",
           "vtk": "$(pkgver libvtk9-dev)",
           "load": "$(cut -d' ' -f1-3 /proc/loadavg)"},
          open(sys.argv[1], "w"))
EOF

run_files=()
for profile in "${profiles[@]}"; do
for mb in "${sizes[@]}"; do
  # tiles keeps its old file names (the READMEs' figures come from bench-*mb)
  if [ "$profile" = tiles ]; then name=bench-${mb}mb; else name=$profile-${mb}mb; fi
  file=$out/$name.3ds
  echo "==== $name: generating (--profile $profile)"
  "$gen" --profile "$profile" --size-mb "$mb" "$file" > "$out/$name.json"
  cat "$out/$name.json"
  # The reader's floor is dd plus touching as many fresh bytes as its output (touch_floor):
  # that size first, from one run of the reader.
  out_bytes=$("$vtkreader" "$file" | python3 -c 'import json, sys; print(json.load(sys.stdin)["data_kib"] * 1024)')

  echo "==== $name: differential check (3dsc, lib3ds, assimp against gen3ds)"
  diff_ok=true
  if ! PYTHONPATH="$PWD/tests/support" python3 bench/check_counts.py --file "$file" --expected "$out/$name.json" \
       --3dsc "$tool" --lib3ds "$lib3ds" --assimp "$assimp" --readsum "$readsum"; then
    diff_ok=false
    echo "WARNING: $name: a reader disagrees with gen3ds (see FAIL lines above)" >&2
  fi

  # Slow peers on big files: fewer runs per round, same session for all.
  if [ "$mb" -ge 100 ]; then r=${rounds:-6}; k=${runs:-2}; else r=${rounds:-6}; k=${runs:-5}; fi
  # The floor, 3dsc and readsum take 50-100 ms on 400 MB, the peers seconds: the three
  # fast ones go $turns times in turn per round, for as many runs as their noise needs.
  cmds=()
  for ((i = 1; i <= r; i++)); do
    for ((j = 1; j <= turns; j++)); do
      cmds+=(-n "floor#$i" "dd if=$file of=/dev/null bs=64k status=none"
             -n "3dsc#$i" "$tool info --json $file"
             -n "readsum#$i" "$readsum $file")
    done
    cmds+=(-n "lib3ds#$i" "$lib3ds $file"
           -n "assimp#$i" "$assimp $file"
           -n "vtkreader#$i" "$vtkreader $file"
           -n "touch#$i" "$touchfloor $out_bytes"
           -n "vtkimporter#$i" "$vtkimporter $file")
  done
  echo "==== $name: hyperfine, $r rounds x $k runs per reader ($turns x for dd, 3dsc, readsum)"
  hyperfine -N --warmup 1 --runs "$k" --style basic \
    --export-json "$out/$name.hyperfine.json" "${cmds[@]}"

  echo "==== $name: peak RSS"
  declare -A rss=()
  declare -A faults=()
  for reader in floor 3dsc readsum lib3ds assimp vtkreader vtkimporter touch; do
    sink=/dev/null
    case $reader in
      floor) cmd=(dd "if=$file" of=/dev/null bs=64k status=none) ;;
      3dsc) cmd=("$tool" info --json "$file") ;;
      readsum) cmd=("$readsum" "$file") ;;
      lib3ds) cmd=("$lib3ds" "$file") ;;
      assimp) cmd=("$assimp" "$file") ;;
      vtkreader) cmd=("$vtkreader" "$file"); sink=$out/$name.$reader.json ;;
      vtkimporter) cmd=("$vtkimporter" "$file"); sink=$out/$name.$reader.json ;;
      touch) cmd=("$touchfloor" "$out_bytes") ;;
    esac
    /usr/bin/time -v -o "$out/$name.$reader.time" "${cmd[@]}" > "$sink"
    rss[$reader]=$(sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): //p' "$out/$name.$reader.time")
    faults[$reader]=$(sed -n 's/^[[:space:]]*Minor (reclaiming a frame) page faults: //p' "$out/$name.$reader.time")
    echo "$reader: ${rss[$reader]} KiB, ${faults[$reader]} minor page faults"
  done
  python3 - "$out/$name.run.json" <<EOF
import json, sys
json.dump({"name": "$name", "profile": "$profile", "expected": json.load(open("$out/$name.json")),
           "hyperfine": "$out/$name.hyperfine.json", "rounds": $r, "runs": $k, "fast_turns": $turns,
           "diff_ok": $( $diff_ok && echo True || echo False ),
           "rss_kib": {"floor": ${rss[floor]}, "3dsc": ${rss[3dsc]}, "readsum": ${rss[readsum]},
                       "lib3ds": ${rss[lib3ds]}, "assimp": ${rss[assimp]},
                       "vtkreader": ${rss[vtkreader]}, "vtkimporter": ${rss[vtkimporter]},
                       "touch": ${rss[touch]}},
           "minflt": {k: int(v) for k, v in zip("${!faults[*]}".split(), "${faults[*]}".split())},
           "touch_bytes": $out_bytes,
           "vtk": {"reader": json.load(open("$out/$name.vtkreader.json")),
                   "importer": json.load(open("$out/$name.vtkimporter.json"))}},
          open(sys.argv[1], "w"))
EOF
  # OpenMesh: the same geometry as .3ds, binary PLY and OM, read into a
  # TriMesh with default options; its own interleaved hyperfine run.
  echo "==== $name: OpenMesh (3DS through lib3dsc::openmesh, binary PLY, OM)"
  "$om" --convert "$file" "$out/$name.ply" "$out/$name.om" > /dev/null
  om_counts=()
  for f in "$file" "$out/$name.ply" "$out/$name.om"; do
    om_counts+=("$("$om" "$f")")
    echo "$(basename "$f"): ${om_counts[-1]}"
  done
  om_same=False
  [ "${om_counts[0]}" = "${om_counts[1]}" ] && [ "${om_counts[0]}" = "${om_counts[2]}" ] && om_same=True
  [ "$om_same" = True ] || echo "WARNING: $name: OpenMesh counts differ between 3DS, PLY and OM" >&2
  if [ "$mb" -ge 100 ]; then r=${rounds:-3}; k=${runs:-2}; else r=${rounds:-6}; k=${runs:-3}; fi
  cmds=()
  for ((i = 1; i <= r; i++)); do
    cmds+=(-n "om3ds#$i" "$om $file" -n "omply#$i" "$om $out/$name.ply"
           -n "omom#$i" "$om $out/$name.om")
  done
  hyperfine -N --warmup 1 --runs "$k" --style basic \
    --export-json "$out/$name.openmesh.hyperfine.json" "${cmds[@]}"
  for f in "$file" "$out/$name.ply" "$out/$name.om"; do
    ext=${f##*.}
    /usr/bin/time -v -o "$out/$name.om-$ext.time" "$om" "$f" > /dev/null
    rss[om$ext]=$(sed -n 's/^[[:space:]]*Maximum resident set size (kbytes): //p' "$out/$name.om-$ext.time")
  done
  python3 - "$out/$name.run.json" <<EOF
import json, os, sys
run = json.load(open(sys.argv[1]))
run["openmesh"] = {"hyperfine": "$out/$name.openmesh.hyperfine.json", "rounds": $r, "runs": $k,
                   "counts": json.loads('${om_counts[0]}'), "same_counts": $om_same,
                   "bytes": {"3ds": os.path.getsize("$file"), "ply": os.path.getsize("$out/$name.ply"),
                             "om": os.path.getsize("$out/$name.om")},
                   "rss_kib": {"3ds": ${rss[om3ds]}, "ply": ${rss[omply]}, "om": ${rss[omom]}}}
json.dump(run, open(sys.argv[1], "w"))
EOF
  unset rss faults
  run_files+=("$out/$name.run.json")
done
done

echo "==== vtk3DSReader placement (bench/placement.sh, on the largest file)"
largest=${sizes[0]}
for mb in "${sizes[@]}"; do [ "$mb" -gt "$largest" ] && largest=$mb; done
# placement, write_scene and ParaView run on the real-shaped file (the tiles one without it)
scene_file=$out/bench-${largest}mb.3ds
for profile in "${profiles[@]}"; do [ "$profile" = real ] && scene_file=$out/real-${largest}mb.3ds; done
bench/placement.sh "$vtkreader" "$scene_file" "$out/placement.md"

echo "==== write_scene from memory against 3dsc copy (bench/write_scene.sh, on the largest file)"
bench/write_scene.sh "$PWD/$build" "$scene_file" "$out/write_scene.md"

echo "==== ParaView open to ready (bench/paraview.sh, on the largest file)"
bench/paraview.sh "$build" "$scene_file" "$out/paraview.md"

echo "==== ParaView on 1 and 2 ranks, and client/server (bench/paraview_mpi.sh, on the largest file)"
bench/paraview_mpi.sh "$build" "$scene_file" "$out/paraview_mpi.md"

echo "==== glTF into .3ds against assimp's 3DS exporter (bench/gltf_import.sh, --profile real, a glTF of about 1 GB)"
# 650 MB of --profile real is a .glb of about 1.16 GB (--quick: a tenth)
gltf_mb=650
[ "$output" = bench/out/RESULTS-quick.md ] && gltf_mb=65
bench/gltf_import.sh "$build" "$gltf_mb" "$out/gltf_import.md" 3 --profile real

echo "==== Python lib3dsc.read against the C++ scene layer (bench/bench_python.py)"
build/venv/bin/python bench/bench_python.py --build "$build" --file "$scene_file" --json "$out/python.json"

echo "==== smoothing-group normals alone (bench_normals: built-in meshes, then each largest file's meshes)"
"$normals" > "$out/normals.jsonl"
for profile in "${profiles[@]}"; do
  if [ "$profile" = tiles ]; then name=bench-${largest}mb; else name=$profile-${largest}mb; fi
  "$normals" --reps 5 "$out/$name.3ds" >> "$out/normals.jsonl"
done
cat "$out/normals.jsonl"

echo "==== results ($output)"
python3 bench/report.py --env "$out/env.json" --out "$output" --python "$out/python.json" \
  --normals "$out/normals.jsonl" "${run_files[@]}"
{ echo; cat "$out/placement.md"; echo; cat "$out/write_scene.md"; echo; cat "$out/paraview.md"; echo
  cat "$out/paraview_mpi.md"; echo; cat "$out/gltf_import.md"; } >> "$output"
# The READMEs quote the committed results: their figure blocks follow only bench/RESULTS.md.
if [ "$output" = bench/RESULTS.md ]; then
  python3 bench/report.py --readmes
fi
