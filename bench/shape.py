#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The shape of .3ds files that decides what reading them costs.

    shape.py [--json OUT] [--markdown] [--check REF.json [--tolerance T]] PATH...

PATH: .3ds/.prj files or folders (searched recursively).  Read with the
lib3dsc Python package (PYTHONPATH=<build>/python), each mesh as stored.
Prints a JSON summary (also to --json OUT), with the same figures over the
meshes of at least LARGE vertices under "large"; --markdown prints the tables
of bench/README.md instead.  --check compares the CHECKED figures with
REF.json (a summary written by this script), prints the ones farther than
the tolerance (absolute for shares, relative for means) and exits 1 if any;
the mesh sizes are not compared (a generator scales them).

Definitions (per stored mesh with at least one face; per object node):
- faceted: every face has smoothing mask 0 (each face its own normal);
  vertices per face tells whether its faces also have private vertices;
- smoothing: each face's mask is 0, one bit or several bits; groups per mesh
  is the number of distinct non-zero masks;
- seams: in a mesh that is not faceted, the share of its vertices whose
  position repeats an earlier vertex exactly (split for UV or smoothing);
- materials per mesh: distinct face materials (none counts as one); runs:
  maximal stretches of consecutive faces with the same material;
- nodes: at the first key, a rotation by a non-zero angle, a scale whose
  components differ (non-uniform), exactly one of a negative scale product
  and a negative mesh matrix determinant (mirror), a non-zero pivot; keys per position, rotation and
  scale track; instances: object nodes with an instance name, meshes drawn
  by more than one node.
"""
import argparse
import hashlib
import json
import os
import sys
import warnings

import numpy as np

import lib3dsc

def files_of(paths):
    """The files under paths, each content once (data/ holds copies of corpus files)."""
    out, seen = [], set()
    for p in paths:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                if os.sep + "invalid" in root + os.sep:
                    continue
                out += [os.path.join(root, n) for n in names if n.lower().endswith((".3ds", ".prj"))]
        else:
            out.append(p)
    unique = []
    for f in sorted(out):
        with open(f, "rb") as fh:
            digest = hashlib.sha256(fh.read()).digest()
        if digest not in seen:
            seen.add(digest)
            unique.append(f)
    return unique


def mesh_shape(m):
    faces = m.faces
    nf, nv = len(faces), len(m.points)
    used = np.bincount(faces.reshape(-1), minlength=nv) > 0
    masks = m.smoothing.astype(np.uint32)
    bits = np.zeros(nf, np.uint32)
    x = masks.copy()
    while np.any(x):
        bits += x & 1
        x >>= 1
    nonzero = masks[masks != 0]
    faceted = nonzero.size == 0
    seam = None
    if not faceted and nv:
        pts = np.ascontiguousarray(m.points[used])
        uniq = np.unique(pts.view(np.dtype((np.void, 12))).reshape(-1)).size
        seam = 1.0 - uniq / max(1, len(pts))
    mats = m.face_material
    runs = 1 + int(np.count_nonzero(mats[1:] != mats[:-1])) if nf else 0
    mm = m.matrix
    return {
        "vertices": nv, "faces": nf, "faceted": faceted,
        "faces_mask0": int(np.count_nonzero(bits == 0)), "faces_one_bit": int(np.count_nonzero(bits == 1)),
        "faces_bits": int(np.count_nonzero(bits > 1)),
        "groups": int(np.unique(nonzero).size), "seam": seam, "uv": m.uv is not None,
        "materials": int(np.unique(mats).size), "runs": runs,
        "matrix_identity": bool(np.allclose(mm, np.eye(4), atol=1e-6)),
        "matrix_mirror": bool(np.linalg.det(mm[:3, :3]) < 0),
    }


def first_key(node, chunk_id):
    for t in node.tracks:
        if t.chunk_id == chunk_id and len(t.frames):
            return t.values[0], len(t.frames)
    return None, 0


def node_shape(n, mirror_matrix):
    rot, nrot = first_key(n, lib3dsc.ROTATION_TRACK)
    scl, nscl = first_key(n, lib3dsc.SCALE_TRACK)
    _, npos = first_key(n, lib3dsc.POSITION_TRACK)
    s = scl[:3] if scl is not None else np.ones(3)
    return {
        "rotated": bool(rot is not None and abs(float(rot[0])) > 1e-6),
        "nonuniform": bool(np.ptp(np.abs(s)) > 1e-4 * max(1e-30, float(np.max(np.abs(s))))),
        "mirror": bool(np.prod(s) < 0) != bool(mirror_matrix),
        "pivot": bool(np.any(np.abs(np.asarray(n.pivot)) > 1e-6)),
        "keys": {"position": npos, "rotation": nrot, "scale": nscl},
        "instance": bool(n.instance),
        "parented": n.parent >= 0,
    }


def file_shape(path):
    s = lib3dsc.read(path, placement="as_stored")
    meshes = [mesh_shape(m) for m in s.meshes if len(m.faces)]
    by_name = {m.name: m for m in s.meshes}
    nodes, drawn = [], {}
    for n in s.nodes:
        if n.chunk_id != lib3dsc.OBJECT_NODE or n.name == "$$$DUMMY":
            continue
        m = by_name.get(n.name)
        mirror = m is not None and np.linalg.det(m.matrix[:3, :3]) < 0
        nodes.append(node_shape(n, mirror))
        drawn[n.name] = drawn.get(n.name, 0) + 1
    shared = sum(1 for c in drawn.values() if c > 1)
    return {"meshes": meshes, "nodes": nodes, "shared_meshes": shared, "materials": len(s.materials)}


def share(xs):
    return float(np.mean(xs)) if len(xs) else 0.0


def quantiles(xs):
    if not len(xs):
        return {}
    q = np.percentile(np.asarray(xs, float), [10, 50, 90])
    return {"p10": float(q[0]), "median": float(q[1]), "p90": float(q[2]), "max": float(np.max(xs)),
            "mean": float(np.mean(xs))}


SIZE_BUCKETS = [(1, 100), (100, 1000), (1000, 10000), (10000, 65536)]
KEY_BUCKETS = [(0, 1), (1, 2), (2, 3), (3, 11), (11, 101), (101, 1 << 31)]


def histogram(xs, buckets):
    xs = np.asarray(xs)
    return [float(np.count_nonzero((xs >= lo) & (xs < hi))) / max(1, len(xs)) for lo, hi in buckets]


LARGE = 1000   # vertices: the meshes whose shape a generator scales up


def summarize(per_file, large=True):
    """The figures over every mesh and node; under "large" the same over the
    meshes of at least LARGE vertices."""
    meshes = [m for f in per_file for m in f["meshes"]]
    nodes = [n for f in per_file for n in f["nodes"]]
    smooth = [m for m in meshes if not m["faceted"]]
    faces = sum(m["faces"] for m in meshes)
    seams = [m["seam"] for m in smooth if m["seam"] is not None]
    uv_seams = [m["seam"] for m in smooth if m["seam"] is not None and m["uv"]]
    out = {
        "files": len(per_file), "meshes": len(meshes), "object_nodes": len(nodes),
        "vertices": quantiles([m["vertices"] for m in meshes]),
        "faces": quantiles([m["faces"] for m in meshes]),
        "vertices_buckets": histogram([m["vertices"] for m in meshes], SIZE_BUCKETS),
        "shares": {
            "faceted_meshes": share([m["faceted"] for m in meshes]),
            "faceted_faces": sum(m["faces"] for m in meshes if m["faceted"]) / max(1, faces),
            "faces_mask0": sum(m["faces_mask0"] for m in meshes) / max(1, faces),
            "faces_one_bit": sum(m["faces_one_bit"] for m in meshes) / max(1, faces),
            "faces_bits": sum(m["faces_bits"] for m in meshes) / max(1, faces),
            "smooth_faces_mask0": (sum(m["faces_mask0"] for m in smooth) /
                                   max(1, sum(m["faces"] for m in smooth))),
            "uv_meshes": share([m["uv"] for m in meshes]),
            "single_material_meshes": share([m["materials"] == 1 for m in meshes]),
            "matrix_not_identity": share([not m["matrix_identity"] for m in meshes]),
            "nodes_rotated": share([n["rotated"] for n in nodes]),
            "nodes_nonuniform": share([n["nonuniform"] for n in nodes]),
            "nodes_mirror": share([n["mirror"] for n in nodes]),
            "nodes_pivot": share([n["pivot"] for n in nodes]),
            "nodes_parented": share([n["parented"] for n in nodes]),
            "nodes_instance": share([n["instance"] for n in nodes]),
        },
        "means": {
            "vertices_per_face_smooth": (sum(m["vertices"] for m in smooth) /
                                         max(1, sum(m["faces"] for m in smooth))),
            "vertices_per_face_faceted": (sum(m["vertices"] for m in meshes if m["faceted"]) /
                                          max(1, sum(m["faces"] for m in meshes if m["faceted"]))),
            "groups_per_smooth_mesh": share([m["groups"] for m in smooth]),
            "seam_share": share(seams),
            "uv_seam_share": share(uv_seams),
            "materials_per_mesh": share([m["materials"] for m in meshes]),
            "runs_per_material": share([m["runs"] / m["materials"] for m in meshes]),
            "position_keys": share([n["keys"]["position"] for n in nodes]),
            "rotation_keys": share([n["keys"]["rotation"] for n in nodes]),
            "scale_keys": share([n["keys"]["scale"] for n in nodes]),
        },
        "groups_per_smooth_mesh": quantiles([m["groups"] for m in smooth]),
        "seam_share": quantiles(seams),
        "materials_per_mesh": quantiles([m["materials"] for m in meshes]),
        "runs_per_material": quantiles([m["runs"] / m["materials"] for m in meshes]),
        "keys_buckets": {k: histogram([n["keys"][k] for n in nodes], KEY_BUCKETS)
                         for k in ("position", "rotation", "scale")},
        "shared_meshes": sum(f["shared_meshes"] for f in per_file),
    }
    if large:
        out["large"] = summarize([{"meshes": [m for m in meshes if m["vertices"] >= LARGE], "nodes": [],
                                   "shared_meshes": 0}], large=False)
        out["large"]["files"] = len(per_file)
    return out


def pct(x):
    return "%.0f%%" % (100 * x) if x >= 0.01 or x == 0 else "%.1f%%" % (100 * x)


def markdown(s):
    q = lambda d: "%g / %g / %g / %g" % (d["p10"], d["median"], d["p90"], d["max"])
    sh, me = s["shares"], s["means"]
    lines = ["%d files, %d meshes with faces, %d object nodes (not $$$DUMMY)." %
             (s["files"], s["meshes"], s["object_nodes"]),
             "", "| per mesh | p10 / median / p90 / max | mean |", "|---|---|---|"]
    for key, label in (("vertices", "vertices"), ("faces", "faces"),
                       ("groups_per_smooth_mesh", "smoothing groups (distinct masks), smooth meshes"),
                       ("seam_share", "duplicated positions (seams), smooth meshes"),
                       ("materials_per_mesh", "materials"), ("runs_per_material", "face-material runs per material")):
        d = s[key]
        lines.append("| %s | %s | %.3g |" % (label, q(d), d["mean"]))
    lines += ["", "| vertices per mesh | " + " | ".join("%d-%d" % (lo, hi - 1) for lo, hi in SIZE_BUCKETS) + " |",
              "|---" * (1 + len(SIZE_BUCKETS)) + "|",
              "| meshes | " + " | ".join(pct(x) for x in s["vertices_buckets"]) + " |"]
    lines += ["", "| share | value |", "|---|---|"]
    labels = {
        "faceted_meshes": "faceted meshes (every face mask 0)", "faceted_faces": "faces in faceted meshes",
        "faces_mask0": "faces with smoothing mask 0", "faces_one_bit": "faces with one smoothing bit",
        "faces_bits": "faces with several bits", "smooth_faces_mask0": "mask-0 faces in smooth meshes",
        "uv_meshes": "meshes with UVs",
        "single_material_meshes": "meshes of one material", "matrix_not_identity": "mesh matrix not the identity",
        "nodes_rotated": "nodes rotated at the first key", "nodes_nonuniform": "nodes scaled non-uniformly",
        "nodes_mirror": "nodes mirrored (scale or matrix)", "nodes_pivot": "nodes with a non-zero pivot",
        "nodes_parented": "nodes with a parent", "nodes_instance": "nodes with an instance name",
    }
    nodes = s["object_nodes"] > 0   # the large meshes' summary has none
    lines += ["| %s | %s |" % (labels[k], pct(v)) for k, v in sh.items() if nodes or not k.startswith("nodes_")]
    if nodes:
        lines.append("| meshes drawn by several nodes | %d |" % s["shared_meshes"])
    lines += ["| vertices per face, smooth meshes | %.2f |" % me["vertices_per_face_smooth"],
              "| vertices per face, faceted meshes | %.2f |" % me["vertices_per_face_faceted"],
              "| duplicated positions, smooth meshes with UVs (mean) | %s |" % pct(me["uv_seam_share"])]
    if not nodes:
        return "\n".join(lines)
    lines += ["", "| keys per track | " + " | ".join(
        ("%d" % lo if hi == lo + 1 else "%d-%d" % (lo, hi - 1)) if hi < (1 << 31) else ">%d" % (lo - 1)
        for lo, hi in KEY_BUCKETS) + " | mean |", "|---" * (2 + len(KEY_BUCKETS)) + "|"]
    for k in ("position", "rotation", "scale"):
        lines.append("| %s | %s | %.3g |" % (k, " | ".join(pct(x) for x in s["keys_buckets"][k]), me[k + "_keys"]))
    return "\n".join(lines)


# What a generated file must reproduce, and from which part of the reference:
# the meshes' shape from the large meshes (a generator scales sizes up), the
# materials and nodes from all (the large meshes have no nodes of their own).
CHECKED = {
    ("large", "shares"): ["faceted_meshes", "faceted_faces", "faces_mask0", "faces_one_bit", "faces_bits",
                          "smooth_faces_mask0", "uv_meshes"],
    ("large", "means"): ["groups_per_smooth_mesh", "seam_share", "vertices_per_face_smooth",
                         "vertices_per_face_faceted"],
    ("all", "shares"): ["single_material_meshes", "matrix_not_identity", "nodes_rotated", "nodes_nonuniform",
                        "nodes_mirror", "nodes_pivot", "nodes_instance"],
    ("all", "means"): ["materials_per_mesh", "runs_per_material"],
}


def check(s, ref, tol):
    """Lines for each checked figure of summary s farther from ref's than tol
    (absolute for shares and key-count shares, relative for means)."""
    bad, n = [], 0
    for (part, kind), keys in CHECKED.items():
        r = ref["large"] if part == "large" else ref
        for k in keys:
            got, want = s[kind][k], r[kind][k]
            n += 1
            lim = tol if kind == "shares" else tol * abs(want)
            if abs(got - want) > lim:
                bad.append("%s %s: %.3f, reference (%s) %.3f, tolerance %.3f" % (kind, k, got, part, want, lim))
    for k, shares in ref["keys_buckets"].items():
        for i, want in enumerate(shares):
            n += 1
            if abs(s["keys_buckets"][k][i] - want) > tol:
                bad.append("%s keys bucket %d: %.3f, reference %.3f" % (k, i, s["keys_buckets"][k][i], want))
    return bad, n


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="+")
    ap.add_argument("--json")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--check")
    ap.add_argument("--tolerance", type=float, default=0.1)
    a = ap.parse_args()
    warnings.simplefilter("ignore", lib3dsc.ParseWarning)   # dialects read leniently: shape only
    per_file, failed = [], []
    for f in files_of(a.paths):
        try:
            per_file.append(file_shape(f))
        except lib3dsc.Error as e:
            failed.append((f, str(e)))
    s = summarize(per_file)
    s["unreadable"] = len(failed)
    if a.json:
        with open(a.json, "w") as out:
            json.dump(s, out, indent=1, sort_keys=True)
            out.write("\n")
    if a.markdown:
        print(markdown(s))
        print("\nMeshes of at least %d vertices:\n" % LARGE)
        print(markdown(s["large"]))
    elif not a.check:
        print(json.dumps(s, sort_keys=True))
    if a.check:
        with open(a.check) as f:
            bad, n = check(s, json.load(f), a.tolerance)
        for b in bad:
            print("FAIL " + b)
        print("%d of %d compared figures outside the tolerance" % (len(bad), n))
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
