# SPDX-License-Identifier: BSD-3-Clause
"""What lib3ds 1.3 and assimp read of files lib3dsc.write wrote (ctest
python:write_peers): a scene built from nothing (a mesh split past 65535
vertices, a textured and a plain material, a camera, an omni and a spot, an
animated hierarchy) and every keyframed data file read, edited and written.
The counts, names and colours the peers give must be what the file holds,
as lib3dsc reads it back.

Usage: write_peers.py DATA_DIR PROBE_LIB3DS PROBE_ASSIMP WORK_DIR
"""
import json
import os
import subprocess
import sys

import numpy as np

import lib3dsc
from checking import Checks

check = Checks()


def probe(exe, path, must=True):
    """The probe's JSON of path; None where it refuses the file and must is false."""
    r = subprocess.run([exe, path], capture_output=True, text=True)
    if not must and r.returncode != 0:
        return None
    check.require(r.returncode == 0, "%s reads %s" % (os.path.basename(exe), path), r.stderr[-300:])
    return json.loads(r.stdout)


def grid(n, z):
    """An n x n vertex grid at height z: points, faces, uv."""
    u, v = np.meshgrid(np.arange(n, dtype=np.float32), np.arange(n, dtype=np.float32))
    pts = np.stack([u.ravel(), v.ravel(), np.full(n * n, z, np.float32)], axis=1)
    i = np.arange(n * n, dtype=np.uint32).reshape(n, n)[:-1, :-1].ravel()
    faces = np.concatenate([np.stack([i, i + 1, i + n + 1], 1), np.stack([i, i + n + 1, i + n], 1)])
    return pts, faces, pts[:, :2] / (n - 1)


def built_scene():
    s = lib3dsc.Scene()
    s.materials.append(lib3dsc.Material(name="Red", diffuse=(1.0, 0.0, 0.0)))
    s.materials.append(lib3dsc.Material(name="Brick wall", diffuse=(0.2, 0.4, 0.6),
                                        maps=[lib3dsc.Map(kind="texture1", file_name="brick.png")]))
    pts, faces, uv = grid(300, 0.0)                     # 90,000 vertices: written as parts
    fm = (np.arange(len(faces)) % 2).astype(np.int32)
    s.meshes.append(lib3dsc.Mesh(name="Terrain of the valley", points=pts, faces=faces, uv=uv,
                                 face_material=fm, smoothing=np.ones(len(faces), np.uint32)))
    pts, faces, _ = grid(4, 5.0)
    s.meshes.append(lib3dsc.Mesh(name="Lid", points=pts, faces=faces,
                                 face_material=np.zeros(len(faces), np.int32)))
    s.cameras.append(lib3dsc.Camera(name="Cam", position=(0.0, -50.0, 20.0), target=(10.0, 10.0, 0.0), lens=35.0))
    s.lights.append(lib3dsc.Light(name="Sun", position=(5.0, 5.0, 50.0), color=(1.0, 0.9, 0.8)))
    s.lights.append(lib3dsc.Light(name="Spot", position=(0.0, 0.0, 30.0), spot=True, target=(1.0, 1.0, 0.0),
                                  hotspot=20.0, falloff=30.0))
    keys = np.array([0, 10, 20], np.uint32)
    pos = np.array([[0, 0, 0, 0], [1, 2, 3, 0], [4, 0, 1, 0]], np.float32)
    s.nodes.append(lib3dsc.Node(name="Terrain of the valley", id=0, tracks=[lib3dsc.Track(
        chunk_id=lib3dsc.POSITION_TRACK, frames=keys, values=pos)]))
    s.nodes.append(lib3dsc.Node(name="Lid", id=1, parent=0, pivot=(1.0, 1.0, 0.0), tracks=[lib3dsc.Track(
        chunk_id=lib3dsc.POSITION_TRACK, frames=keys[:2], values=pos[:2])]))
    s.frames = (0, 20)
    return s


def compare(path, tag, assimp=True):
    """The peers' view of the file against lib3dsc's own read of it; assimp
    False: it refused the input, so it must refuse this file too."""
    back = lib3dsc.read(path, placement="as_stored")
    a, b = probe(PROBE_LIB3DS, path), probe(PROBE_ASSIMP, path, assimp)
    if b is None or not assimp:
        check(b is None, tag + ": assimp refuses the file as it refused the input")
        b = None
    ours = {m.name: (len(m.points), len(m.faces)) for m in back.meshes}
    theirs = {m["name"]: (m["vertices"], m["faces"]) for m in a["meshes"]}
    check(theirs == ours, tag + ": lib3ds reads every mesh with its vertex and face counts",
          "%s vs %s" % (sorted(theirs.items())[:4], sorted(ours.items())[:4]))
    faces = sum(len(m.faces) for m in back.meshes)
    check(b is None or sum(m["faces"] for m in b["meshes"]) == faces, tag + ": assimp reads every face", str(faces))
    defined = [m for m in back.materials if m.defined]
    check(len(a["materials"]) == len(defined), tag + ": lib3ds materials")
    for peer, got in (("lib3ds", a), ("assimp", b)):
        if got is None:
            continue
        by_name = {m["name"]: m for m in got["materials"]}
        for m in defined:
            d = by_name.get(m.name, {}).get("diffuse")
            check(d is not None and np.allclose(d, m.diffuse, atol=0.5 / 255),
                  "%s: %s's diffuse of %r" % (tag, peer, m.name), "%s vs %s" % (d, m.diffuse))
        check(len(got["cameras"]) == len(back.cameras), tag + ": %s cameras" % peer)
        check(len(got["lights"]) == len(back.lights), tag + ": %s lights" % peer)
    check(sorted(c["name"] for c in a["cameras"]) == sorted(c.name for c in back.cameras), tag + ": camera names")
    check(sorted(x["name"] for x in a["lights"]) == sorted(x.name for x in back.lights), tag + ": light names")
    check(len(a.get("nodes", [])) == len(back.nodes), tag + ": lib3ds keyframer nodes",
          "%d vs %d" % (len(a.get("nodes", [])), len(back.nodes)))
    return back, a, b


def main():
    global PROBE_LIB3DS, PROBE_ASSIMP
    data, PROBE_LIB3DS, PROBE_ASSIMP, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)

    path = os.path.join(work, "built.3ds")
    lib3dsc.write(path, built_scene())
    back, a, b = compare(path, "built scene")
    parts = [m for m in back.meshes if m.name.startswith("Terrain.")]
    check([m.name for m in parts] == ["Terrain.%d" % k for k in range(1, len(parts) + 1)] and len(parts) >= 2,
          "the 90,000-vertex mesh in parts, names within 10 bytes", str([m.name for m in back.meshes]))
    check(sum(len(m.points) for m in parts) >= 90000, "the parts keep every vertex")
    tex = {m["name"]: m.get("texture", "") for m in b["materials"]}
    check(tex.get("Brick wall", "").endswith("brick.png"), "assimp finds the texture map", str(tex))
    spots = sorted(x["spot"] for x in a["lights"])
    check(spots == [0, 1], "lib3ds reads an omni and a spot", str(spots))
    keys = {n["name"]: n["pos_keys"] for n in a["nodes"]}
    want = dict({m.name: 3 for m in parts}, Lid=2)
    check(keys == want, "lib3ds reads the nodes' position keys, a node per part", str(keys))

    # every keyframed data file: read as the keyframer draws it, one material and
    # one light edited, written (stored meshes and the keyframer), read by the peers
    with open(os.path.join(data, "expected.jsonl")) as f:
        rows = [json.loads(line) for line in f]
    done = 0
    for row in rows:
        if not row.get("ok") or not row.get("kf_nodes") or row["file"].startswith("invalid/"):
            continue
        scene = lib3dsc.read(os.path.join(data, row["file"]))
        for m in scene.materials[:1]:
            m.diffuse = (0.25, 0.5, 0.75)
        for x in scene.lights[:1]:
            x.color = (0.5, 0.5, 0.5)
        out = os.path.join(work, "kf%02d.3ds" % done)
        lib3dsc.write(out, scene)
        assimp = probe(PROBE_ASSIMP, os.path.join(data, row["file"]), False) is not None
        back = compare(out, row["file"], assimp)[0]
        check(len(back.nodes) == row["kf_nodes"], row["file"] + ": every keyframer node written")
        done += 1
    check(done >= 10, "keyframed data files written", str(done))
    print("written and read by lib3ds and assimp: the built scene and %d keyframed files" % done)
    return check.finish("python:write_peers")


if __name__ == "__main__":
    sys.exit(main())
