#!/usr/bin/env bash
# ParaView from nothing to ready on one file, against the reader alone: pvbatch's
# OpenDataFile + UpdatePipeline + GetDataInformation(), and the GUI's time to first render
# (under a private Xvfb), each in a fresh process, against bench_vtk_reader's first update.
#
# Usage: bench/paraview.sh BUILD FILE OUT.md [RUNS]
#   BUILD: a build tree with -DLIB3DSC_BUILD_PARAVIEW=ON and -DLIB3DSC_BUILD_BENCH=ON;
#   FILE: a gen3ds file; RUNS (default 7) of the reader and pvbatch, the first 3 of them
#   (LIB3DSC_BENCH_GUI_RUNS) with the GUI too.
# Prints the markdown section and writes it to OUT.md (bench/run.sh appends it to RESULTS.md).
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
build=$(cd "$1" && pwd) file=$(cd "$(dirname "$2")" && pwd)/$(basename "$2") md=$3 runs=${4:-7}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -m 700 "$work/xdg"
export PV_PLUGIN_PATH=$build/lib/paraview-5.11/plugins/lib3dsc
export PYTHONPATH=$build/python3-paraview/root/usr/lib/python3/dist-packages
export HWLOC_COMPONENTS=-gl XDG_RUNTIME_DIR=$work/xdg LIB3DSC_PV_FILE=$file
# Every timed process starts after the same pause.  A VM that reports freed memory to its
# host (virtio-balloon free page reporting) hands a process that allocates a few seconds
# after another process freed its memory fresh host pages, whose first touch costs
# several times a recycled page's: pvbatch allocates 2 s after its start, a bare reader
# within 0.1 s.  After a 10 s pause both get fresh pages; the reader is also timed at once
# after another process ("hot"), to show what the pause costs it.
settle=${LIB3DSC_BENCH_SETTLE_S:-10} gui_runs=${LIB3DSC_BENCH_GUI_RUNS:-3}
for ((i = 1; i <= runs; i++)); do
  sleep "$settle"
  "$build/bench/bench_vtk_reader" --paraview --steps 1 "$file" >> "$work/reader.jsonl"
  "$build/bench/bench_vtk_reader" --paraview --steps 1 "$file" >> "$work/reader_hot.jsonl"
  sleep "$settle"
  LIB3DSC_PV_REPORT=$work/one.json pvbatch "$here/pv_ready.py" && cat "$work/one.json" >> "$work/pvbatch.jsonl"
  ((i <= gui_runs)) || continue
  sleep "$settle"
  LIB3DSC_PV_REPORT=$work/one.json python3 "$here/../paraview/tests/with_xvfb.py" \
    paraview "--script=$here/pv_ready.py" --exit && cat "$work/one.json" >> "$work/gui.jsonl"
done

python3 - "$work" "$file" "$runs" "$md" "$settle" "$gui_runs" <<'PY'
import json, os, statistics, sys
work, path, runs, md, settle, gui_runs = sys.argv[1:7]
lines = lambda k: open(os.path.join(work, k + ".jsonl")) if os.path.exists(os.path.join(work, k + ".jsonl")) else []
rows = {k: [json.loads(l) for l in lines(k)] for k in ("reader", "reader_hot", "pvbatch", "gui")}
med = lambda k, f: statistics.median(r[f] for r in rows[k]) if rows[k] else float("nan")
reader, reader_hot = med("reader", "first_ms") / 1e3, med("reader_hot", "first_ms") / 1e3
ou, info, ready = med("pvbatch", "open_update_s"), med("pvbatch", "info_s"), med("pvbatch", "ready_s")
g_open, g_render, g_first = med("gui", "open_update_s"), med("gui", "render_s"), med("gui", "first_render_since_start_s")
text = "\n".join([
    "## ParaView open to ready (%.0f MB file, %s)" % (os.path.getsize(path) / 1e6, os.path.basename(path)), "",
    "`bench/paraview.sh`: medians of %s runs (the GUI: %s), each in a fresh process; the reader alone is "
    "`bench_vtk_reader --paraview`'s first update (Keyframer placement, normals, TCoords, material "
    "colours and texture lookup, as the ParaView plugin reads it).  Each timed process starts after "
    "a %s s pause, so that each gets the same memory: this VM hands freed memory back to its "
    "host within seconds, and pvbatch allocates 2 s after it starts (bench/README.md); the "
    "reader is also timed at once after another process (hot).  The GUI runs under Xvfb with "
    "Mesa's software OpenGL." % (runs, min(int(gui_runs), int(runs)), settle), "",
    "| | time |", "|---|---:|",
    "| vtk3DSReader alone | %.3f s |" % reader,
    "| vtk3DSReader alone, hot | %.3f s |" % reader_hot,
    "| pvbatch OpenDataFile + UpdatePipeline | %.3f s |" % ou,
    "| pvbatch GetDataInformation() | %.3f s |" % info,
    "| pvbatch ready (the two above) | %.3f s |" % ready,
    "| GUI open + update | %.3f s |" % g_open,
    "| GUI Show + first Render | %.3f s |" % g_render,
    "| GUI process start to first render | %.3f s |" % g_first, "",
    "pvbatch ready / reader alone: **%.2fx** (target <= 1.5x; per run %s); against the hot reader %.2fx." % (
        ready / reader, ", ".join("%.2f" % (p["ready_s"] * 1e3 / r["first_ms"])
                                  for r, p in zip(rows["reader"], rows["pvbatch"])), ready / reader_hot), ""])
open(md, "w").write(text)
sys.stdout.write(text)
PY
