# SPDX-License-Identifier: BSD-3-Clause
"""glTF -> 3DS on files an independent writer made (issue #23's measurement):
each glTF file of the data folders goes through the importer, and the .3ds
it writes is read by four 3DS readers and drawn frame by frame.

    check_import.py --importer 3dsc-gltf [--data DIR]... [--input FILE]... --work DIR
                    --node NODE --frames gltf_frames.mjs --tds-probe tds_probe.mjs
                    --probe-lib3ds PROBE --probe-assimp PROBE [--node-modules DIR]
                    [--only NAME,...]

Per IN (every .glb and .gltf): `IMPORTER IN OUT.3ds` exits 0; then
- our reader (python lib3dsc, strict), lib3ds 1.3, assimp and three.js's
  TDSLoader read OUT without error, each with the glTF's stored triangle count
  (every glTF mesh once: a mesh several nodes draw is one 3DS mesh and
  instance nodes); our keyframer-placed read has the drawn count (every node);
- our reader's drawing at every integer frame k of the glTF's animation
  (frame k of OUT, time k / 30 s in the glTF) equals three.js's evaluation
  (gltf_frames.mjs) within 1e-5 of the diagonal: all meshes' world vertices
  together, by nearest neighbour both ways (mesh names change under the
  10-byte rule, and the vertex splits differ);
- the cameras and lights three.js places (matched by name) are where OUT's
  keyframer puts them: position within 1e-5 of the diagonal (not for
  directional lights, which 3DS holds as a spot far along the direction),
  direction (towards the target) within 1e-5 radians (not for point lights);
- every map OUT's materials name is a file beside OUT with an 8.3 name, as
  many maps as glTF materials with a base-colour texture;
- OUT's smoothing groups: the share of triangle corners whose re-read normal
  (the scene layer's smoothing-group normals) is within 1 degree of the
  glTF's, reported; 100 % required where the glTF is flat shaded.
Skins and morph targets are not 3DS's: for those files (REST) the importer must
warn, and the drawing is compared with the glTF's geometry as stored, placed
by its nodes (gltf_frames.mjs --rest)."""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import time

import numpy as np

import frames
import lib3dsc
from checking import Checks

# Files whose skins or morph targets the importer drops, with the words its warnings must use.
REST = {"deform": ("skin", "morph")}

check = Checks()


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def peer_faces(exe, path, tag, who):
    r = run([exe, path])
    if not check(r.returncode == 0, "%s: %s reads OUT" % (tag, who), r.stderr[-300:]):
        return None
    return sum(m["faces"] for m in json.loads(r.stdout)["meshes"])


def our_points(out, frame):
    scene = lib3dsc.read(out, strict=True, frame=frame)
    pts = [m.points.astype(np.float64) for m in scene.meshes if len(m.points)]
    return (np.concatenate(pts) if pts else np.zeros((0, 3))), scene


def check_views(tag, three, out, diag):
    """Cameras and lights, by name, at every frame."""
    scene = lib3dsc.read(out, strict=True, placement="as_stored")
    kf = lib3dsc.Keyframer(scene)
    cams, lights = kf.views([float(k) for k in three["frames"]])
    ours = {c.name: ("camera", i) for i, c in enumerate(scene.cameras)}
    ours.update({l.name: ("light", i) for i, l in enumerate(scene.lights)})
    pos_worst = ang_worst = 0.0
    for name, entry in three["views"].items():
        if not check(name in ours, "%s: %s %s is in OUT" % (tag, entry["kind"], name), str(sorted(ours))):
            continue
        kind, i = ours[name]
        samples = cams if kind == "camera" else lights
        light = scene.lights[i] if kind == "light" else None
        directional = entry.get("type") == "directional"
        point = light is not None and not light.spot
        for f, want in enumerate(entry["frames"]):
            p, t = samples.position[f, i], samples.target[f, i]
            if not directional:
                pos_worst = max(pos_worst, float(np.linalg.norm(p - want[:3])) / diag)
            if not point:
                d = (t - p) / (np.linalg.norm(t - p) or 1.0)
                ang_worst = max(ang_worst, 2.0 * float(np.arcsin(min(1.0, np.linalg.norm(d - want[3:]) / 2.0))))
    check(pos_worst <= frames.TOLERANCE, tag + ": cameras and lights where the glTF puts them",
          "%.3g of the diagonal" % pos_worst)
    check(ang_worst <= 1e-5, tag + ": cameras and spots aimed as in the glTF", "%.3g rad" % ang_worst)
    return pos_worst, ang_worst


def unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def angle_deg(u, v):
    """Between unit vectors (the chord's angle: exact near 0)."""
    return np.degrees(2.0 * np.arcsin(np.clip(np.linalg.norm(u - v, axis=-1) / 2.0, 0.0, 1.0)))


def check_smoothing(tag, three, out, diag):
    """OUT re-read with its smoothing groups (the scene layer's normals) against
    the glTF's normals, corner by corner at the first frame: the share within
    1 degree. Corners are matched through their triangles (nearest centroid),
    then by position. 100 % is required where the glTF is flat shaded (each
    corner's normal its face's, within 0.01 degree), the case the scene layer's rule reproduces
    exactly; otherwise the share is reported."""
    corners = np.concatenate([np.asarray(m["corners"], np.float64).reshape(-1, 6)
                              for m in three["meshes"].values()] or [np.zeros((0, 6))])
    gp, gn = corners[:, :3].reshape(-1, 3, 3), corners[:, 3:].reshape(-1, 3, 3)
    scene = lib3dsc.read(out, strict=True, frame=three["frames"][0])
    parts = []
    for m in scene.meshes:
        if len(m.faces):
            sn = lib3dsc.smooth_normals(m)
            parts.append((m.points.astype(np.float64)[m.faces], sn.normals.astype(np.float64)[sn.corners]))
    if not parts or not len(gp):
        return None
    op = np.concatenate([p for p, _ in parts])
    on = unit(np.concatenate([n for _, n in parts]))
    _, j = frames.nearest(op.mean(1), gp.mean(1), frames.TOLERANCE * diag, index=True)
    d = np.linalg.norm(op[:, :, None, :] - gp[j][:, None, :, :], axis=3)  # (faces, ours, theirs)
    theirs = np.take_along_axis(gn[j], d.argmin(2)[:, :, None], axis=1)
    off = angle_deg(on, unit(theirs))
    share = float(np.mean(off <= 1.0))
    face = unit(np.cross(gp[:, 1] - gp[:, 0], gp[:, 2] - gp[:, 0]))[:, None, :]
    # flat: every stored normal is its face's (to float precision, not to 1 degree)
    flat = bool(np.all(np.minimum(angle_deg(unit(gn), face), angle_deg(unit(gn), -face)) <= 0.01))
    if flat:
        check(share == 1.0, tag + ": flat-shaded glTF: every corner's normal within 1 degree after the re-read",
              "%.4f" % share)
    return share, flat, float(off.max())


def check_textures(tag, three, out):
    scene = lib3dsc.read(out, strict=True, placement="as_stored")
    names = sorted({m.file_name for mat in scene.materials for m in mat.maps if m.file_name})
    beside = {n.lower() for n in os.listdir(os.path.dirname(out))}
    missing = [n for n in names if n.lower() not in beside]
    check(not missing, tag + ": every map's file is beside OUT", str(missing))
    bad = [n for n in names if not re.fullmatch(r"[^.\\/]{1,8}(\.[^.\\/]{1,3})?", n)]
    check(not bad, tag + ": map file names are 8.3", str(bad))
    textured = sum(1 for m in three["materials"] if m["base_color_texture"])
    maps = sum(1 for mat in scene.materials for m in mat.maps if m.file_name and m.kind == "texture1")
    check(maps >= textured, tag + ": a texture map per textured glTF material", "%d maps, %d textured" % (maps, textured))
    return len(names)


def convert(args, path, three):
    name = os.path.basename(path)
    stem = name.split(".")[0]
    tag = name
    start = time.time()
    work = os.path.join(args.work, name.replace(".", "_"))
    os.makedirs(work, exist_ok=True)
    for old in glob.glob(os.path.join(work, "*")):
        os.remove(old)
    out = os.path.join(work, stem + ".3ds")
    r = run([args.importer, path, out])
    if not check(r.returncode == 0 and os.path.exists(out), tag + ": the importer writes OUT",
                 "exit %d: %s" % (r.returncode, r.stderr[-500:])):
        return
    for word in REST.get(stem, ()):
        check(word in r.stderr.lower(), tag + ": the importer warns of the %s" % word, r.stderr[-300:])
    stored, drawn = three["stored_triangles"], sum(m["triangles"] for m in three["meshes"].values())

    as_stored = lib3dsc.read(out, strict=True, placement="as_stored")
    check(not as_stored.warnings, tag + ": our reader reads OUT without warnings", str(as_stored.warnings[:3]))
    check(sum(len(m.faces) for m in as_stored.meshes) == stored, tag + ": our reader: the glTF's triangles",
          "%d vs %d" % (sum(len(m.faces) for m in as_stored.meshes), stored))
    for exe, who in ((args.probe_lib3ds, "lib3ds 1.3"), (args.probe_assimp, "assimp")):
        faces = peer_faces(exe, out, tag, who)
        check(faces == stored, "%s: %s: the glTF's triangles" % (tag, who), "%s vs %d" % (faces, stored))
    tds = run([args.node, args.tds_probe, out] + (["--node-modules", args.node_modules] if args.node_modules else []))
    rec = json.loads(tds.stdout) if tds.stdout.strip() else {"errors": [tds.stderr[-300:]], "triangles": None}
    check(tds.returncode == 0 and not rec["errors"], tag + ": TDSLoader reads OUT", str(rec["errors"]))
    check(rec["triangles"] == stored, tag + ": TDSLoader: the glTF's triangles", "%s vs %d" % (rec["triangles"], stored))

    scenes = {}

    def ours(frame):
        pts, scene = our_points(out, frame)
        scenes[frame] = scene
        return pts

    worst, index, _ = frames.compare(three, ours, per_mesh=False)
    check(worst <= frames.TOLERANCE, tag + ": our reader draws what three.js draws",
          "%.3g of the diagonal at frame %s" % (worst, three["frames"][index]))
    counts = {f: sum(len(m.faces) for m in s.meshes) for f, s in scenes.items()}
    check(all(c == drawn for c in counts.values()), tag + ": every frame draws the glTF's drawn triangles",
          "%s vs %d" % (sorted(set(counts.values())), drawn))
    pos, ang = check_views(tag, three, out, frames.diagonal(three) or 1.0)
    maps = check_textures(tag, three, out)
    smooth = check_smoothing(tag, three, out, frames.diagonal(three) or 1.0)
    smooth = "n/a" if smooth is None else "%.2f %% (worst %.2f deg%s)" % (100 * smooth[0], smooth[2],
                                                                         ", flat" if smooth[1] else "")
    print("%-24s triangles %6d stored / %6d drawn  frames %3d  worst %.2e of the diagonal  views %.1e / %.1e rad  "
          "maps %d  normals within 1 deg %s  %.2f s" % (tag, stored, drawn, len(three["frames"]), worst, pos, ang,
                                                        maps, smooth, time.time() - start), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--importer", required=True)
    ap.add_argument("--data", action="append", help="a folder: its .glb and .gltf files")
    ap.add_argument("--input", action="append", help="one glTF file more")
    ap.add_argument("--work", required=True)
    ap.add_argument("--node", required=True)
    ap.add_argument("--frames", required=True)
    ap.add_argument("--tds-probe", required=True)
    ap.add_argument("--probe-lib3ds", required=True)
    ap.add_argument("--probe-assimp", required=True)
    ap.add_argument("--node-modules")
    ap.add_argument("--only")
    args = ap.parse_args()
    inputs = sorted(p for d in args.data or () for ext in ("*.glb", "*.gltf") for p in glob.glob(os.path.join(d, ext)))
    inputs += args.input or []
    if args.only:
        inputs = [p for p in inputs if os.path.basename(p).split(".")[0] in args.only.split(",")]
    check.require(bool(inputs), "glTF inputs found", " ".join((args.data or []) + (args.input or [])))
    # three.js's evaluations first, in two runs (as stored, and --rest for REST)
    rest = [p for p in inputs if os.path.basename(p).split(".")[0] in REST]
    plain = [p for p in inputs if p not in rest]
    start = time.time()
    evaluated = {}
    for group, extra in ((plain, ["--corners"]), (rest, ["--rest", "--corners"])):
        if group:
            evaluated.update(zip(group, frames.run_three(args.node, args.frames, group, args.node_modules, extra)))
    print("three.js evaluated %d files in %.2f s" % (len(inputs), time.time() - start))
    for path in inputs:
        try:
            convert(args, path, evaluated[path])
        except Exception as e:  # a reader refusing OUT: a failure of this file, the others still run
            check(False, os.path.basename(path) + ": OUT read through", "%s: %s" % (type(e).__name__, e))
    return check.finish("gltf:import")


if __name__ == "__main__":
    sys.exit(main())
