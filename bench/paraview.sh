#!/usr/bin/env bash
# ParaView from nothing to ready on one file, against the reader alone: pvbatch's
# OpenDataFile + UpdatePipeline + GetDataInformation(), and the GUI's time to first render
# (under a private Xvfb), each in a fresh process, against bench_vtk_reader's first update.
#
# Usage: bench/paraview.sh BUILD FILE OUT.md [RUNS]
#   BUILD: a build tree with -DLIB3DSC_BUILD_PARAVIEW=ON and -DLIB3DSC_BUILD_BENCH=ON;
#   FILE: a gen3ds file; RUNS (default 3) per measurement.
# Prints the markdown section and writes it to OUT.md (bench/run.sh appends it to RESULTS.md).
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
build=$(cd "$1" && pwd) file=$(cd "$(dirname "$2")" && pwd)/$(basename "$2") md=$3 runs=${4:-3}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -m 700 "$work/xdg"
export PV_PLUGIN_PATH=$build/lib/paraview-5.11/plugins/lib3dsc
export PYTHONPATH=$build/python3-paraview/root/usr/lib/python3/dist-packages
export HWLOC_COMPONENTS=-gl XDG_RUNTIME_DIR=$work/xdg LIB3DSC_PV_FILE=$file
for ((i = 1; i <= runs; i++)); do
  "$build/bench/bench_vtk_reader" --paraview --steps 1 "$file" >> "$work/reader.jsonl"
  LIB3DSC_PV_REPORT=$work/one.json pvbatch "$here/pv_ready.py" && cat "$work/one.json" >> "$work/pvbatch.jsonl"
  LIB3DSC_PV_REPORT=$work/one.json python3 "$here/../vtk_reader/paraview/tests/with_xvfb.py" \
    paraview "--script=$here/pv_ready.py" --exit && cat "$work/one.json" >> "$work/gui.jsonl"
done

python3 - "$work" "$file" "$runs" "$md" <<'PY'
import json, os, statistics, sys
work, path, runs, md = sys.argv[1:5]
rows = {k: [json.loads(l) for l in open(os.path.join(work, k + ".jsonl"))] for k in ("reader", "pvbatch", "gui")}
med = lambda k, f: statistics.median(r[f] for r in rows[k])
reader = med("reader", "first_ms") / 1e3
ou, info, ready = med("pvbatch", "open_update_s"), med("pvbatch", "info_s"), med("pvbatch", "ready_s")
g_open, g_render, g_first = med("gui", "open_update_s"), med("gui", "render_s"), med("gui", "first_render_since_start_s")
text = "\n".join([
    "## ParaView open to ready (%.0f MB file)" % (os.path.getsize(path) / 1e6), "",
    "`bench/paraview.sh`: medians of %s runs, each in a fresh process; the reader alone is "
    "`bench_vtk_reader --paraview`'s first update (Keyframer placement, normals, TCoords, material "
    "colours and texture lookup, as the ParaView plugin reads it).  The GUI runs under Xvfb with Mesa's software OpenGL." % runs, "",
    "| | time |", "|---|---:|",
    "| vtk3DSReader alone | %.3f s |" % reader,
    "| pvbatch OpenDataFile + UpdatePipeline | %.3f s |" % ou,
    "| pvbatch GetDataInformation() | %.3f s |" % info,
    "| pvbatch ready (the two above) | %.3f s |" % ready,
    "| GUI open + update | %.3f s |" % g_open,
    "| GUI Show + first Render | %.3f s |" % g_render,
    "| GUI process start to first render | %.3f s |" % g_first, "",
    "pvbatch ready / reader alone: **%.2fx** (target <= 2x)." % (ready / reader), ""])
open(md, "w").write(text)
sys.stdout.write(text)
PY
