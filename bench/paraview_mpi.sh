#!/usr/bin/env bash
# ParaView reading one file on several ranks: mpiexec -np 1 and -np 2 pvbatch, and a
# pvpython client of a 2-rank pvserver (on the loopback address).  For each: open + update,
# GetDataInformation(), bytes read per rank (the reader's BytesRead), and the balance
# (largest rank's vertices + faces, and bytes, over the ideal 1/N).
#
# Usage: bench/paraview_mpi.sh BUILD FILE OUT.md [RUNS]
#   BUILD: a build tree with -DLIB3DSC_BUILD_PARAVIEW=ON; FILE: a gen3ds file; RUNS (default 3).
# Prints the markdown section and writes it to OUT.md (bench/run.sh appends it to RESULTS.md).
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
build=$(cd "$1" && pwd) file=$(cd "$(dirname "$2")" && pwd)/$(basename "$2") md=$3 runs=${4:-3}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
server=
trap '[ -z "$server" ] || kill "$server" 2>/dev/null || true; rm -rf "$work"' EXIT
export PV_PLUGIN_PATH=$build/lib/paraview-5.11/plugins/lib3dsc
export PYTHONPATH=$build/python3-paraview/root/usr/lib/python3/dist-packages
export HWLOC_COMPONENTS=-gl LIB3DSC_PV_FILE=$file
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=(mpiexec --oversubscribe -x PYTHONPATH -x PV_PLUGIN_PATH -x HWLOC_COMPONENTS -x LIB3DSC_PV_FILE -x LIB3DSC_PV_OUT)

# one KIND RUN COMMAND...: a run whose reports land in $work/KIND/RUN
one() {
  local kind=$1 run=$2
  shift 2
  export LIB3DSC_PV_OUT=$work/$kind/$run
  mkdir -p "$LIB3DSC_PV_OUT"
  "$@" > "$LIB3DSC_PV_OUT/log" 2>&1 || { cat "$LIB3DSC_PV_OUT/log" >&2; exit 1; }
}

for ((i = 1; i <= runs; i++)); do
  one np1 "$i" "${mpi[@]}" -np 1 pvbatch "$here/pv_mpi_ready.py"
  one np2 "$i" "${mpi[@]}" -np 2 pvbatch "$here/pv_mpi_ready.py"
  # a fresh 2-rank server per run, on a port the kernel picks free
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export LIB3DSC_PV_OUT=$work/server/$i
  mkdir -p "$LIB3DSC_PV_OUT"
  "${mpi[@]}" -np 2 pvserver --hostname=127.0.0.1 --server-port="$port" --timeout=10 \
    > "$LIB3DSC_PV_OUT/server.log" 2>&1 &
  server=$!
  for _ in $(seq 100); do grep -q "Accepting connection" "$LIB3DSC_PV_OUT/server.log" && break; sleep 0.2; done
  # pvpython comes with python3-paraview, which the plugin build unpacks (not installable here)
  one server "$i" "$build/python3-paraview/root/usr/bin/pvpython" "$here/pv_mpi_ready.py" --connect "127.0.0.1:$port"
  wait "$server" || true
  server=
done

python3 - "$work" "$file" "$runs" "$md" <<'PY'
import glob, json, os, statistics, sys
work, path, runs, md = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
size = os.path.getsize(path)
rows = []
for kind, label, ranks in (("np1", "mpiexec -np 1 pvbatch", 1), ("np2", "mpiexec -np 2 pvbatch", 2),
                           ("server", "pvserver (2 ranks) + pvpython", 2)):
    times, ranks_seen = [], None
    for run in range(1, runs + 1):
        d = os.path.join(work, kind, str(run))
        times.append(json.load(open(os.path.join(d, "time.json"))))
        per = sorted((json.load(open(p)) for p in glob.glob(os.path.join(d, "rank*.json"))), key=lambda r: r["rank"])
        assert [r["rank"] for r in per] == list(range(ranks)), (kind, run, per)
        ranks_seen = per
    med = lambda k: statistics.median(t[k] for t in times)
    work_of = [r["points"] + r["cells"] for r in ranks_seen]
    read = [r["bytes_read"] for r in ranks_seen]
    rows.append((label, med("open_update_s"), med("info_s"), med("ready_s"),
                 ", ".join("%.1f MB (%.0f%%)" % (b / 1e6, 100.0 * b / size) for b in read),
                 max(work_of) / (sum(work_of) / ranks), max(read) / (sum(read) / ranks)))
text = ["## ParaView on several ranks (%.0f MB file, %s)" % (size / 1e6, os.path.basename(path)), "",
        "`bench/paraview_mpi.sh`: medians of %d runs, each in fresh processes, on 2 cores; the "
        "client/server run talks over the loopback address.  Balance: the largest rank's share "
        "over the ideal 1/N, by vertices + faces held and by bytes read." % runs, "",
        "| run | open + update | GetDataInformation | ready | bytes read per rank | balance (work) | balance (bytes) |",
        "|---|---:|---:|---:|---|---:|---:|"]
text += ["| %s | %.3f s | %.3f s | %.3f s | %s | %.3f | %.3f |" % r for r in rows]
text += [""]
open(md, "w").write("\n".join(text))
sys.stdout.write("\n".join(text))
PY
