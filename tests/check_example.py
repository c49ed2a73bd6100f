#!/usr/bin/env python3
"""examples/write_scene writes a scene into a pipe; our strict parser, lib3ds
1.3 and assimp all read it back with the scene's counts, names, colours and
key counts.

usage: check_example.py WRITE_SCENE 3DSC PROBE_LIB3DS PROBE_ASSIMP WORK_DIR"""
import json
import os
import subprocess
import sys

from checking import Checks

check = Checks()


def peer(probe, path):
    # the peers' own leaks are not ours to report
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0")
    r = subprocess.run([probe, path], capture_output=True, env=env)
    check(r.returncode == 0, "%s cannot read the file: %s" % (probe, r.stderr.decode()))
    return json.loads(r.stdout) if r.returncode == 0 else None


def main():
    writer, tool, lib3ds, assimp, work = sys.argv[1:6]
    os.makedirs(work, exist_ok=True)
    path = os.path.join(work, "scene.3ds")
    # through a real pipe: the writer must not need to seek
    w = subprocess.Popen([writer], stdout=subprocess.PIPE)
    cat = subprocess.run(["cat"], stdin=w.stdout, capture_output=True)
    w.stdout.close()
    check(w.wait() == 0, "write_scene failed")
    with open(path, "wb") as f:
        f.write(cat.stdout)

    check(subprocess.run([tool, "validate", "--strict", path]).returncode == 0, "strict validation")
    info = json.loads(subprocess.run([tool, "info", "--json", path], capture_output=True).stdout)
    want = {"version": 3, "mesh_version": 3, "objects": 4, "meshes": 1, "vertices": 24, "faces": 12,
            "texcoords": 24, "materials": 2, "maps": 1, "cameras": 1, "lights": 2, "spotlights": 1,
            "kf_nodes": 3, "kf_keys": 11, "frames": [0, 100], "bbox": [-0.5, -0.5, -0.5, 0.5, 0.5, 0.5]}
    for k, v in want.items():
        check(info.get(k) == v, "3dsc info %s = %s, expected %s" % (k, info.get(k), v))

    brick, glass = [0.75, 0.25, 0.125], [0.5, 0.75, 0.875]
    d = peer(lib3ds, path)
    if d:
        check([(m["name"], m["vertices"], m["faces"], m["texcoords"], m["smoothing"], m["face0_material"])
               for m in d["meshes"]] == [("Box", 24, 12, 24, 63, "Brick")], "lib3ds meshes: %s" % d["meshes"])
        check([(m["name"], m["diffuse"], m["texture"], m["transparency"], m["two_sided"]) for m in d["materials"]]
              == [("Brick", brick, "brick.png", 0, 0), ("Glass", glass, "", 0.5, 1)],
              "lib3ds materials: %s" % d["materials"])
        check(d["cameras"] == [{"name": "Camera01", "position": [10, -12, 8]}], "lib3ds cameras: %s" % d["cameras"])
        check([(l["name"], l["spot"], l["color"]) for l in d["lights"]]
              == [("Omni01", 0, [1, 0.875, 0.75]), ("Spot01", 1, [1, 1, 1])], "lib3ds lights: %s" % d["lights"])
        check([(n["name"], n["id"], n["pos_keys"], n["rot_keys"]) for n in d["nodes"]]
              == [("Box", 0, 2, 2), ("Camera01", 1, 3, 0), ("Camera01", 2, 1, 0)], "lib3ds nodes: %s" % d["nodes"])
        check(d["frames"] == [0, 100], "lib3ds frames: %s" % d["frames"])
    d = peer(assimp, path)
    if d:
        # assimp splits by material and keeps three vertices per face
        check(sorted((m["faces"], m["vertices"], m["uvs"]) for m in d["meshes"]) == [(4, 12, 1), (8, 24, 1)],
              "assimp meshes: %s" % d["meshes"])
        check([(m["name"], m["diffuse"], m["texture"]) for m in d["materials"]]
              == [("Brick", brick, "brick.png"), ("Glass", glass, "")], "assimp materials: %s" % d["materials"])
        check([c["name"] for c in d["cameras"]] == ["Camera01"], "assimp cameras: %s" % d["cameras"])
        # aiLightSource_POINT = 2, aiLightSource_SPOT = 3
        check([(l["name"], l["type"], l["color"]) for l in d["lights"]]
              == [("Omni01", 2, [1, 0.875, 0.75]), ("Spot01", 3, [1, 1, 1])], "assimp lights: %s" % d["lights"])
        chans = {c["node"]: (c["pos_keys"], c["rot_keys"]) for c in d["channels"]}
        check(chans.get("Box") == (2, 2) and chans.get("Camera01", (0,))[0] == 3,
              "assimp animation channels: %s" % d["channels"])
    print("write_scene: %d bytes" % len(cat.stdout))
    return check.finish("write_scene")


if __name__ == "__main__":
    sys.exit(main())
