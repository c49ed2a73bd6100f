# SPDX-License-Identifier: BSD-3-Clause
"""Frame-by-frame drawn geometry, compared order-independently.

An evaluation ("frames" record) is the JSON that blender/make_scenes.py writes
and gltf_frames.mjs prints: {"frames": [k...], "meshes": {name: {"triangles":
T, "frames": [[x, y, z, ...] per frame]}}, "views": {...}}, Z up.

Two point sets are compared by nearest neighbour both ways (the symmetric
Hausdorff distance): the two writers split vertices differently (Blender keeps
one vertex per position, glTF one per position, normal and UV; a 3DS file one
per position and UV), so neither order nor count is shared, but every point of
each set must lie on a point of the other. The tolerance is relative to the
diagonal of the reference's bounding box over all frames and meshes."""
import json
import subprocess

import numpy as np

TOLERANCE = 1e-5  # of the diagonal: issue #23's bound


def load(path):
    with open(path) as f:
        return json.load(f)


def run_three(node, script, paths, node_modules=None, extra=()):
    """gltf_frames.mjs's evaluation of each glTF file (one node process), as a
    list in the order of paths; a path given as a str gives its record alone."""
    one = isinstance(paths, str)
    cmd = [node, script] + ([paths] if one else list(paths)) + list(extra)
    if node_modules:
        cmd += ["--node-modules", node_modules]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError("gltf_frames.mjs failed: " + out.stderr[-500:])
    records = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
    return records[0] if one else records


def points(record, mesh, i):
    return np.asarray(record["meshes"][mesh]["frames"][i], dtype=np.float64).reshape(-1, 3)


def scene_points(record, i):
    """Every mesh's points at frame index i, one array."""
    parts = [points(record, m, i) for m in record["meshes"]]
    return np.concatenate(parts) if parts else np.zeros((0, 3))


def diagonal(record):
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for entry in record["meshes"].values():
        for frame in entry["frames"]:
            p = np.asarray(frame, dtype=np.float64).reshape(-1, 3)
            if len(p):
                lo, hi = np.minimum(lo, p.min(0)), np.maximum(hi, p.max(0))
    return float(np.linalg.norm(hi - lo)) if np.all(hi >= lo) else 0.0


def nearest(a, b, cell, index=False):
    """For each point of a, the distance to the nearest point of b (and, with
    index, that point's index in b). Exact: a grid of `cell` finds neighbours
    within one cell; the rest (points farther than a cell from all of b) are
    searched against all of b."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if len(b) == 0 or len(a) == 0:
        d = np.full(len(a), np.inf)
        return (d, np.zeros(len(a), np.int64)) if index else d
    cell = max(cell, 1e-12)
    origin = np.minimum(a.min(0), b.min(0)) - 2 * cell
    ka = np.floor((a - origin) / cell).astype(np.int64)
    kb = np.floor((b - origin) / cell).astype(np.int64)
    dims = np.maximum(ka.max(0), kb.max(0)) + 3

    def pack(k):
        return (k[:, 0] * dims[1] + k[:, 1]) * dims[2] + k[:, 2]

    order = np.argsort(pack(kb), kind="stable")
    keys = pack(kb)[order]
    best = np.full(len(a), np.inf)
    which = np.zeros(len(a), np.int64)
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                q = pack(ka + np.array([dx, dy, dz]))
                lo = np.searchsorted(keys, q, "left")
                count = np.searchsorted(keys, q, "right") - lo
                for j in range(int(count.max())):
                    m = np.nonzero(count > j)[0]
                    cand = order[lo[m] + j]
                    d = np.linalg.norm(a[m] - b[cand], axis=1)
                    closer = d < best[m]
                    best[m[closer]], which[m[closer]] = d[closer], cand[closer]
    far = np.nonzero(best > cell)[0]
    for s in range(0, len(far), 256):
        rows = far[s:s + 256]
        d = np.linalg.norm(a[rows, None, :] - b[None, :, :], axis=2)
        best[rows], which[rows] = d.min(1), d.argmin(1)
    return (best, which) if index else best


def distance(a, b, cell):
    """The symmetric nearest-neighbour (Hausdorff) distance of two point sets."""
    if len(a) == 0 and len(b) == 0:
        return 0.0
    return float(max(nearest(a, b, cell).max(initial=0.0), nearest(b, a, cell).max(initial=0.0)))


def compare(reference, other, per_mesh=True, meshes=None):
    """The worst distance over the reference's frames, relative to its
    diagonal: per mesh name (both records must name the same meshes) or the
    whole scene's points (per_mesh=False: names differ, as in a 3DS file).
    `other` is a record, or a function frame -> (N, 3) points of the whole
    scene. Returns (worst relative distance, frame index, mesh or None)."""
    diag = diagonal(reference)
    cell = TOLERANCE * diag if diag > 0 else TOLERANCE
    worst = (-1.0, 0, None)  # below any distance: the first frame and mesh are named
    for i, _ in enumerate(reference["frames"]):
        if per_mesh:
            for name in (meshes or reference["meshes"]):
                d = distance(points(reference, name, i), points(other, name, i), cell)
                worst = max(worst, (d / (diag or 1.0), i, name), key=lambda w: w[0])
        else:
            theirs = other(reference["frames"][i]) if callable(other) else scene_points(other, i)
            d = distance(scene_points(reference, i), theirs, cell)
            worst = max(worst, (d / (diag or 1.0), i, None), key=lambda w: w[0])
    return (max(worst[0], 0.0),) + worst[1:]


def views_difference(reference, other):
    """The worst position (relative to the reference's diagonal) and direction
    (radians) difference of the cameras and lights both records name."""
    diag = diagonal(reference) or 1.0
    pos = ang = 0.0
    for name, entry in reference["views"].items():
        theirs = other["views"].get(name)
        if theirs is None:
            return float("inf"), float("inf")
        for mine, yours in zip(entry["frames"], theirs["frames"]):
            pos = max(pos, float(np.linalg.norm(np.subtract(mine[:3], yours[:3]))) / diag)
            u, v = (np.asarray(d, np.float64) / np.linalg.norm(d) for d in (mine[3:], yours[3:]))
            # the chord's angle: arccos of a dot product near 1 loses half the digits
            ang = max(ang, 2.0 * float(np.arcsin(min(1.0, np.linalg.norm(u - v) / 2.0))))
    return pos, ang
