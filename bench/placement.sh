#!/usr/bin/env bash
# vtk3DSReader's keyframer placement: Keyframer against AsStored on one read (on FILE and on
# a static copy of it without its keyframer section), and the cost of a new time step
# against the first read, with peak memory against the output's size.
#
# Usage: bench/placement.sh READER FILE OUT.md [RUNS]
#   READER: bench_vtk_reader; FILE: a gen3ds file (every mesh drawn by an animated node; the
#   tiles profile stores the vertices where the nodes put them at frame 0, the real one does
#   not); RUNS (default 5) per measurement.
# Prints the markdown section and writes it to OUT.md (bench/run.sh appends it to RESULTS.md).
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
reader=$1 file=$2 md=$3 runs=${4:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The static copy: FILE's top-level chunks but the keyframer (0xB000), root length fixed.
python3 - "$file" "$work/static.3ds" <<'EOF'
import struct, sys
src, dst = open(sys.argv[1], "rb"), open(sys.argv[2], "wb")
root_id, root_len = struct.unpack("<HI", src.read(6))
kept, pos = [], 6
while pos < root_len:
    cid, clen = struct.unpack("<HI", src.read(6))
    if cid != 0xB000:
        kept.append((pos, clen))
    src.seek(pos + clen)
    pos += clen
dst.write(struct.pack("<HI", root_id, 6 + sum(n for _, n in kept)))
for at, n in kept:
    src.seek(at)
    while n:
        block = src.read(min(n, 1 << 24))
        dst.write(block)
        n -= len(block)
EOF

# Each run: the reader's own JSON line (first update, median of 9 time steps, reads, peak RSS).
for ((i = 1; i <= runs; i++)); do
  "$reader" --as-stored --steps 1 "$file" >> "$work/stored.jsonl"
  "$reader" --steps 9 "$file" >> "$work/keyframer.jsonl"
  "$reader" --as-stored --steps 1 "$work/static.3ds" >> "$work/static_stored.jsonl"
  "$reader" --steps 1 "$work/static.3ds" >> "$work/static_keyframer.jsonl"
done

python3 - "$work" "$file" "$runs" "$md" "$(uptime | sed 's/.*load average: //')" <<'EOF'
import json, os, statistics, sys
work, path, runs, md, load = sys.argv[1:6]
kinds = ("stored", "keyframer", "static_stored", "static_keyframer")
rows = {k: [json.loads(l) for l in open(os.path.join(work, k + ".jsonl"))] for k in kinds}
med = lambda k, f: statistics.median(r[f] for r in rows[k])
span = lambda k, f: "%.0f-%.0f" % (min(r[f] for r in rows[k]), max(r[f] for r in rows[k]))
mb = lambda kib: kib * 1024 / 1e6
s_first, k_first = med("stored", "first_ms"), med("keyframer", "first_ms")
s_user, k_user = med("stored", "first_user_ms"), med("keyframer", "first_user_ms")
step, step_user = med("keyframer", "step_ms"), med("keyframer", "step_user_ms")
rss, data = med("keyframer", "peak_rss_kib"), med("keyframer", "data_kib")
st_s, st_k = med("static_stored", "first_ms"), med("static_keyframer", "first_ms")
# Per run: step / first update of that run.
ratios = sorted(r["step_ms"] / r["first_ms"] for r in rows["keyframer"])
reads = max(r["file_reads"] for r in rows["keyframer"])
row = lambda label, k, steps: "| %s | %.0f ms (%s; user %.0f) | %s | %d | %.0f MB | %.0f MB |" % (
    label, med(k, "first_ms"), span(k, "first_ms"), med(k, "first_user_ms"),
    "%.0f ms (%s; user %.0f)" % (med(k, "step_ms"), span(k, "step_ms"), med(k, "step_user_ms")) if steps else "",
    max(r["file_reads"] for r in rows[k]), mb(med(k, "peak_rss_kib")), mb(med(k, "data_kib")))
text = "\n".join([
    "## vtk3DSReader placement (%.0f MB file, %s)" % (os.path.getsize(path) / 1e6, os.path.basename(path)), "",
    "`bench/placement.sh`: medians of %s runs each, min-max in parentheses (wall; user CPU is "
    "every thread's).  Keyframer places every drawn instance (normals and TCoords on); a new "
    "time step is the median of 9 fractional frames across the segment, every vertex moved.  "
    "Static: the same file without its keyframer section.  Load average at the end: %s." % (runs, load), "",
    "| | first update | new time step | file reads | peak RSS | output |",
    "|---|---|---|---|---|---|",
    row("AsStored", "stored", False), row("Keyframer", "keyframer", True),
    row("static, AsStored", "static_stored", False), row("static, Keyframer", "static_keyframer", False),
    "",
    "Keyframer / AsStored, first update: %.2fx (user %.2fx), static file %.2fx (target <= 1.2x).  "
    "New time step / first update: %.2f (user %.2f; per run %.2f-%.2f; target <= 0.25).  "
    "Peak RSS / output: %.2fx (target <= 1.6x)." % (
        k_first / s_first, k_user / s_user, st_k / st_s, step / k_first, step_user / k_user,
        ratios[0], ratios[-1], rss / data), ""])
open(md, "w").write(text)
sys.stdout.write(text)
EOF
