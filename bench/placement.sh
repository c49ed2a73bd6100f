#!/usr/bin/env bash
# vtk3DSReader's keyframer placement: Keyframer against AsStored on one read, and the cost of a
# new time step against the first read, with peak memory against the output's size.
#
# Usage: bench/placement.sh READER FILE OUT.md [RUNS]
#   READER: bench_vtk_reader; FILE: a gen3ds file (every mesh drawn by an animated node, the
#   vertices stored where the nodes put them at frame 0); RUNS (default 5) per measurement.
# Prints the markdown section and writes it to OUT.md (bench/run.sh appends it to RESULTS.md).
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
reader=$1 file=$2 md=$3 runs=${4:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Each run: the reader's own JSON line (first update, median of 9 time steps, reads, peak RSS).
for ((i = 1; i <= runs; i++)); do
  "$reader" --as-stored --steps 1 "$file" >> "$work/stored.jsonl"
  "$reader" --steps 9 "$file" >> "$work/keyframer.jsonl"
done

python3 - "$work" "$file" "$runs" "$md" <<'EOF'
import json, os, statistics, sys
work, path, runs, md = sys.argv[1:5]
rows = {k: [json.loads(l) for l in open(os.path.join(work, k + ".jsonl"))] for k in ("stored", "keyframer")}
med = lambda k, f: statistics.median(r[f] for r in rows[k])
s_first, k_first = med("stored", "first_ms"), med("keyframer", "first_ms")
s_user, k_user = med("stored", "first_user_ms"), med("keyframer", "first_user_ms")
step, step_user = med("keyframer", "step_ms"), med("keyframer", "step_user_ms")
rss, data = med("keyframer", "peak_rss_kib"), med("keyframer", "data_kib")
reads = max(r["file_reads"] for r in rows["keyframer"])
mb = os.path.getsize(path) / 1e6
text = "\n".join([
    "## vtk3DSReader placement (%.0f MB file)" % mb, "",
    "`bench/placement.sh`: medians of %s runs each (wall, and user CPU in parentheses). "
    "Keyframer places every drawn instance (normals and TCoords on); a new time step is the "
    "median of 9 fractional frames across the segment, every vertex moved." % runs, "",
    "| | first update | new time step | file reads | peak RSS | output |",
    "|---|---|---|---|---|---|",
    "| AsStored | %.0f ms (%.0f) | | 1 | %.0f MB | %.0f MB |" % (
        s_first, s_user, med("stored", "peak_rss_kib") * 1024 / 1e6, med("stored", "data_kib") * 1024 / 1e6),
    "| Keyframer | %.0f ms (%.0f) | %.0f ms (%.0f) | %d | %.0f MB | %.0f MB |" % (
        k_first, k_user, step, step_user, reads, rss * 1024 / 1e6, data * 1024 / 1e6),
    "",
    "Keyframer / AsStored, first update: %.2fx (user %.2fx; target <= 1.2x).  "
    "New time step / first update: %.2f (user %.2f; target <= 0.25).  "
    "Peak RSS / output: %.2fx (target <= 1.6x)." % (
        k_first / s_first, k_user / s_user, step / k_first, step_user / k_user, rss / data), ""])
open(md, "w").write(text)
sys.stdout.write(text)
EOF
