#!/usr/bin/env python3
"""3dsc info --json on every file of data/expected.jsonl must give its counts
exactly and its bounding box (of the vertices as stored) to float precision.  Its drawn counts (at the
segment start) must be lib3ds's (drawn_nodes, drawn_vertices, drawn_faces,
for files with keyframer nodes) or, in a file without keyframer nodes,
every mesh as stored (0 nodes, the stored vertices and faces)."""
import json
import subprocess
import sys

KEYS = ["meshes", "vertices", "faces", "texcoords", "materials", "cameras", "lights",
        "spotlights", "kf_nodes", "frames", "ok"]
DRAWN = ["drawn_nodes", "drawn_vertices", "drawn_faces"]


def close(a, b):
    return abs(a - b) <= 1e-6 * max(1.0, abs(b))


def main():
    tool, data = sys.argv[1], sys.argv[2]
    failures = checked = drawn_checked = 0
    for line in open(f"{data}/expected.jsonl"):
        exp = json.loads(line)
        path = f"{data}/{exp['file']}"
        out = subprocess.run([tool, "info", "--json", path], capture_output=True, text=True)
        try:
            got = json.loads(out.stdout)
        except ValueError:
            print(f"FAIL {exp['file']}: no JSON (exit {out.returncode}): {out.stderr}")
            failures += 1
            continue
        bad = [f"{k}: {got.get(k)!r} != {exp.get(k)!r}" for k in KEYS if got.get(k) != exp.get(k)]
        if "drawn_nodes" in exp:
            drawn = {k: exp[k] for k in DRAWN}
        elif exp["ok"] and not exp.get("kf_nodes"):
            drawn = {"drawn_nodes": 0, "drawn_vertices": exp["vertices"], "drawn_faces": exp["faces"]}
        else:
            drawn = {}
        bad += [f"{k}: {got.get(k)!r} != {v!r}" for k, v in drawn.items() if got.get(k) != v]
        drawn_checked += bool(drawn)
        gb, eb = got.get("bbox"), exp.get("bbox")
        if (gb is None) != (eb is None) or (gb and not all(close(a, b) for a, b in zip(gb, eb))):
            bad.append(f"bbox: {gb} != {eb}")
        if exp.get("frames") is None:
            # the reference's [0, 100] is lib3ds's default: prove the file has no KFSEG
            dump = subprocess.run([tool, "dump", path], capture_output=True, text=True).stdout
            if " B008 KFSEG" in dump or "B008 KFSEG" in dump.splitlines()[0:1]:
                bad.append("frames: file has a KFSEG chunk")
        if out.returncode != (0 if exp["ok"] else 1):
            bad.append(f"exit code {out.returncode}")
        checked += 1
        if bad:
            failures += 1
            print(f"FAIL {exp['file']}: " + "; ".join(bad))
    print(f"{checked - failures} passed, {failures} failed; drawn counts checked on {drawn_checked}")
    return 1 if failures or checked == 0 or drawn_checked < 35 else 0


if __name__ == "__main__":
    sys.exit(main())
