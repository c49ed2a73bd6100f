"""Shared fixtures: the data files, data/expected.jsonl, the reference tools.

Run from ctest (python:pytest), which sets LIB3DSC_DATA, LIB3DSC_TOOL (the 3dsc
CLI) and LIB3DSC_DIGEST (scene_digest.cpp) and puts the build tree's package on
PYTHONPATH."""
import json
import os
import subprocess

import numpy as np
import pytest

DATA = os.environ.get("LIB3DSC_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
EXPECTED = [json.loads(line) for line in open(os.path.join(DATA, "expected.jsonl"))]
INVALID = sorted(os.path.relpath(os.path.join(d, f), DATA)
                 for d, _, files in os.walk(os.path.join(DATA, "invalid")) for f in files)


def data_path(rel):
    return os.path.join(DATA, rel)


def tool(name):
    path = os.environ.get(name)
    if not path:
        raise RuntimeError(f"{name} is not set: run these tests through ctest (python:pytest)")
    return path


def checksum(a):
    """scene_digest.cpp's checksum: sum of value * (k + 1) mod 2^64, floats by their bits (-0 as 0)."""
    a = np.ascontiguousarray(a).reshape(-1)
    if a.dtype == np.float32:
        a = (a + np.float32(0)).view(np.uint32)
    elif a.dtype.kind == "i":
        a = a.view(np.dtype(f"u{a.dtype.itemsize}"))
    weights = np.arange(1, len(a) + 1, dtype=np.uint64)
    return int(np.sum(a.astype(np.uint64) * weights, dtype=np.uint64))


def digest(rel, placement):
    out = subprocess.run([tool("LIB3DSC_DIGEST"), data_path(rel), placement], check=True,
                         capture_output=True, text=True).stdout
    rows = [json.loads(line) for line in out.splitlines()]
    return rows[:-1], rows[-1]["lib3ds_comparable"]


def by_file():
    return pytest.mark.parametrize("row", EXPECTED, ids=[r["file"] for r in EXPECTED])
