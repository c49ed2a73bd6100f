#!/usr/bin/env python3
"""The firmware example, fed one byte at a time, gives the reference counts
and bounding box of every file in data/expected.jsonl (lib3ds's reading)
and, when the 3dsc tool is given, the same objects, chunks and warnings as
`3dsc info --json` on every data file.

Usage: check_firmware.py FIRMWARE_HOST DATA_DIR [3DSC]"""
import json
import os
import subprocess
import sys


def close(a, b):
    return abs(a - b) <= 1e-6 * max(1.0, abs(b))


def run(exe, path):
    out = subprocess.run([exe, path], capture_output=True, text=True)
    return json.loads(out.stdout), out.returncode


def main():
    if len(sys.argv) not in (3, 4):
        print(__doc__)
        return 2
    exe, data = sys.argv[1], sys.argv[2]
    tool = sys.argv[3] if len(sys.argv) == 4 else None
    failures = checked = 0

    def fail(name, what):
        nonlocal failures
        failures += 1
        print(f"FAIL {name}: {what}")

    for line in open(os.path.join(data, "expected.jsonl")):
        exp = json.loads(line)
        got, code = run(exe, os.path.join(data, exp["file"]))
        checked += 1
        bad = [f"{k}: {got[k]!r} != {exp[k]!r}" for k in ("ok", "meshes", "vertices", "faces") if got[k] != exp[k]]
        gb, eb = got["bbox"], exp.get("bbox")
        if (gb is None) != (eb is None) or (gb and not all(close(a, b) for a, b in zip(gb, eb))):
            bad.append(f"bbox: {gb} != {eb}")
        if code != (0 if exp["ok"] else 1):
            bad.append(f"exit code {code}")
        if bad:
            fail(exp["file"], "; ".join(bad))
    if tool:
        for root, _, files in sorted(os.walk(data)):
            for name in sorted(files):
                if not name.lower().endswith((".3ds", ".prj")):
                    continue
                path = os.path.join(root, name)
                got, _ = run(exe, path)
                ref = json.loads(subprocess.run([tool, "info", "--json", path], capture_output=True,
                                                text=True).stdout)
                checked += 1
                keys = ["ok", "objects", "meshes", "vertices", "faces", "chunks", "warning_count"]
                bad = [f"{k}: {got[k]!r} != {ref[k]!r}" for k in keys if got[k] != ref[k]]
                if got["bbox"] != ref["bbox"] and not (got["bbox"] and ref["bbox"] and all(
                        close(a, b) for a, b in zip(got["bbox"], ref["bbox"]))):
                    bad.append(f"bbox: {got['bbox']} != {ref['bbox']}")
                if not got["ok"] and f"offset {got['error_offset']} " not in ref.get("error", ""):
                    bad.append(f"error: {got['error']!r} != {ref.get('error')!r}")
                if bad:
                    fail(os.path.relpath(path, data), "; ".join(bad))
    print(f"{checked - failures} passed, {failures} failed")
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
