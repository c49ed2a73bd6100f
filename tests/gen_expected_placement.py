#!/usr/bin/env python3
"""Adds to data/expected.jsonl, for every file with keyframer nodes, what
lib3ds 1.3 draws at the segment start (tests/peers/probe_lib3ds_eval's
"scene" line): drawn_nodes (object nodes naming a mesh, not hidden),
drawn_vertices, drawn_faces (those nodes' meshes, instances counted, plus
every mesh no object node names, as stored) and drawn_bbox (their placed
vertices' bounds; null when nothing is drawn).  Rewrites the file in place.

    gen_expected_placement.py PROBE_LIB3DS_EVAL DATA_DIR"""
import json
import subprocess
import sys


def scene_line(probe, path, frame):
    out = subprocess.run([probe, path, repr(frame)], capture_output=True, text=True)
    if out.returncode != 0:
        return None
    for line in out.stdout.splitlines():
        if line.startswith("scene "):
            f = line.split()
            return int(f[2]), int(f[3]), int(f[4]), [float(x) for x in f[5:11]]
    return None


def main():
    probe, data = sys.argv[1], sys.argv[2]
    rows = [json.loads(line) for line in open(f"{data}/expected.jsonl")]
    added = 0
    for row in rows:
        for key in ("drawn_nodes", "drawn_vertices", "drawn_faces", "drawn_bbox"):
            row.pop(key, None)
        if not row.get("ok") or not row.get("kf_nodes"):
            continue
        start = row["frames"][0] if row.get("frames") else 0
        got = scene_line(probe, f"{data}/{row['file']}", start)
        if got is None:
            print(f"lib3ds cannot evaluate {row['file']}: left without drawn counts")
            continue
        nodes, vertices, faces, bbox = got
        row.update(drawn_nodes=nodes, drawn_vertices=vertices, drawn_faces=faces,
                   drawn_bbox=bbox if vertices else None)
        added += 1
    with open(f"{data}/expected.jsonl", "w") as out:
        for row in rows:
            out.write(json.dumps(row) + "\n")
    print(f"{added} files given drawn counts")
    return 0


if __name__ == "__main__":
    sys.exit(main())
