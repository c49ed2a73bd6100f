#!/usr/bin/env bash
# write_scene from memory against `3dsc copy` on the same file, in one run: each round runs
# `3dsc copy FILE` (parse and write, timed from outside, wall and CPU) and then
# bench_write_scene (reads FILE into a Scene untimed, then times write_scene to a file, to a
# discarding sink with a seek, and to one without: planned lengths), in turn.  Memory: the
# peak RSS of each write over the RSS of the loaded scene (VmHWM reset before it).
#
# Usage: bench/write_scene.sh BUILD FILE OUT.md [ROUNDS]
#   BUILD: the build directory (bin/3dsc, bench/bench_write_scene); ROUNDS default 5.
# Prints the markdown section and writes it to OUT.md (bench/run.sh appends it to RESULTS.md).
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
build=$1 file=$2 md=$3 rounds=${4:-5}
work=$(mktemp -d "$(dirname "$md")/write_scene.XXXXXX")
trap 'rm -rf "$work"' EXIT

python3 - "$build/bin/3dsc" "$build/bench/bench_write_scene" "$file" "$work" "$rounds" "$md" \
  "$(cut -d' ' -f1-3 /proc/loadavg)" <<'EOF'
import json, os, resource, statistics, subprocess, sys, time
tool, bench, path, work, rounds, md, load = sys.argv[1:8]
rounds = int(rounds)

def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE).stdout
    wall = (time.perf_counter() - t) * 1e3
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = ((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)) * 1e3
    return wall, cpu, out

copy, runs = [], []
for _ in range(rounds):
    wall, cpu, _ = timed([tool, "copy", path, os.path.join(work, "copy.3ds")])
    copy.append({"ms": wall, "cpu_ms": cpu})
    _, _, out = timed([bench, path, os.path.join(work, "written.3ds")])
    runs.append(json.loads(out))
size = os.path.getsize(path)
same = open(path, "rb").read() == open(os.path.join(work, "written.3ds"), "rb").read()

med = lambda xs: statistics.median(xs)
copy_ms, copy_cpu = med(r["ms"] for r in copy), med(r["cpu_ms"] for r in copy)
def sink(name):
    rs = [r[name] for r in runs]
    return {"ms": med(r["ms"] for r in rs), "cpu_ms": med(r["user_ms"] + r["sys_ms"] for r in rs),
            "extra_mib": max(r["extra_kib"] for r in rs) / 1024.0}
file, discard, planned = sink("file"), sink("discard"), sink("planned")
scene_mib = med(r["scene_rss_kib"] for r in runs) / 1024.0
ratio, cpu_ratio = file["ms"] / copy_ms, file["cpu_ms"] / copy_cpu
extra = max(file["extra_mib"], discard["extra_mib"], planned["extra_mib"])

lines = ["## write_scene from memory against `3dsc copy`", "",
         "`bench/write_scene.sh` on %s (%.0f MB), %d rounds, load average %s at the start: each round "
         "`3dsc copy` (parse and write; wall and CPU timed from outside), then `bench_write_scene` "
         "(the file read into a Scene, not timed; then `write_scene` timed on its own, from memory). "
         "Medians over the rounds; memory: the largest peak RSS of a write over the RSS of the "
         "loaded scene (%.0f MiB), from /proc/self/status (VmHWM reset to VmRSS before each write)."
         % (os.path.basename(path), size / 1e6, rounds, load, scene_mib), "",
         "| what | wall ms | CPU ms (user + sys) | peak RSS over the scene |",
         "|---|---:|---:|---:|",
         "| `3dsc copy` (parse + write) | %.0f | %.0f | |" % (copy_ms, copy_cpu),
         "| `write_path` (a file, patched lengths) | %.0f | %.0f | %.1f MiB |" % (file["ms"], file["cpu_ms"], file["extra_mib"]),
         "| `write_scene`, a discarding sink with seek | %.0f | %.0f | %.1f MiB |" % (discard["ms"], discard["cpu_ms"], discard["extra_mib"]),
         "| `write_scene`, a discarding sink without seek (planned) | %.0f | %.0f | %.1f MiB |" % (planned["ms"], planned["cpu_ms"], planned["extra_mib"]),
         "",
         "write_scene to a file / 3dsc copy: %.2fx wall, %.2fx CPU (target <= 1.0x: %s); "
         "peak RSS over the scene: %.1f MiB at most (target <= 16 MiB: %s); written file "
         "byte-identical to the input: %s."
         % (ratio, cpu_ratio, "met" if ratio <= 1.0 else "missed", extra,
            "met" if extra <= 16 else "missed", "yes" if same else "NO")]
open(md, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
