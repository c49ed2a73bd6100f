#!/usr/bin/env bash
# glTF into .3ds: `3dsc-gltf IN.glb OUT.3ds` against assimp's importer and 3DS exporter
# (bench_assimp_export, what `assimp export IN.glb OUT.3ds` does) on the same generated
# .glb, in one run, taking turns.  The .glb is bench/gen3ds's scene (tiles or the profile
# given) exported by 3dsc-gltf, so it has what real glTF files have: a node per object
# with its transform, one primitive per material, NORMAL, TEXCOORD_0, an animation.
# Reports the medians of wall and CPU time, each one's peak RSS (/usr/bin/time -v) and
# its ratio to the input's size (#23's target: at most 2x for 3dsc-gltf).
#
# Usage: bench/gltf_import.sh BUILD SIZE_MB OUT.md [ROUNDS] [GEN3DS-ARGS...]
#   BUILD: the build directory (bin/3dsc-gltf, bench/gen3ds, bench/bench_assimp_export)
#   SIZE_MB: gen3ds's .3ds of about this many MB (10^6 bytes), before its export as .glb (its
#   size is reported: about 1.1x for tiles, 1.5x for --profile real); ROUNDS default 3.
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
build=$1 size=$2 md=$3 rounds=${4:-3}
shift $(( $# >= 4 ? 4 : 3 ))
work=$(mktemp -d "$(dirname "$md")/gltf_import.XXXXXX")
trap 'rm -rf "$work"' EXIT

"$build/bench/gen3ds" --size-mb "$size" "$@" "$work/scene.3ds" >/dev/null
"$build/bin/3dsc-gltf" "$work/scene.3ds" "$work/scene.glb" 2>/dev/null
rm "$work/scene.3ds"

python3 - "$build" "$work" "$rounds" "$md" "$(cut -d' ' -f1-3 /proc/loadavg)" <<'PY'
import os, re, statistics, subprocess, sys
build, work, rounds, md, load = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
glb = os.path.join(work, "scene.glb")
size = os.path.getsize(glb)
tools = {
    "3dsc-gltf": [os.path.join(build, "bin/3dsc-gltf"), glb, os.path.join(work, "ours.3ds")],
    "assimp": [os.path.join(build, "bench/bench_assimp_export"), glb, os.path.join(work, "assimp.3ds")],
}

def run(cmd):
    # /usr/bin/time -v: wall clock, user, system, maximum resident set size
    out = subprocess.run(["/usr/bin/time", "-v"] + cmd, check=True, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True).stderr
    field = lambda name: re.search(re.escape(name) + r": (.*)", out).group(1).strip()
    h, m, s = ([0, 0] + [float(x) for x in field("Elapsed (wall clock) time (h:mm:ss or m:ss)").split(":")])[-3:]
    return {"s": h * 3600 + m * 60 + s, "cpu_s": float(field("User time (seconds)")) + float(field("System time (seconds)")),
            "rss": int(field("Maximum resident set size (kbytes)")) * 1024}

got = {name: [] for name in tools}
for _ in range(rounds):
    for name, cmd in tools.items():
        got[name].append(run(cmd))
med = {name: {k: statistics.median(r[k] for r in rs) for k in ("s", "cpu_s")} | {"rss": max(r["rss"] for r in rs)}
       for name, rs in got.items()}
ours, peer = med["3dsc-gltf"], med["assimp"]
lines = [
    "## glTF into .3ds: 3dsc-gltf against assimp's 3DS exporter",
    "",
    f"One {size / 1e6:.0f} MB .glb (bench/gltf_import.sh, {rounds} rounds taking turns, medians; "
    f"load average {load} at the start).",
    "",
    "| program | wall s | CPU s | peak RSS MB | RSS / input |",
    "|---|---:|---:|---:|---:|",
]
for name, r in med.items():
    lines.append(f"| {name} | {r['s']:.2f} | {r['cpu_s']:.2f} | {r['rss'] / 1e6:.0f} | {r['rss'] / size:.2f}x |")
lines += ["", f"3dsc-gltf takes {ours['s'] / peer['s']:.2f}x assimp's wall time "
              f"({ours['cpu_s'] / peer['cpu_s']:.2f}x its CPU time).", ""]
text = "\n".join(lines)
open(md, "w").write(text)
print(text)
PY
