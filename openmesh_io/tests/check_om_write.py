#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Files the OpenMesh writer makes, read by 3dsc, lib3ds 1.3 and assimp.

check_om_write.py peers TEST_OM_WRITE 3DSC PROBE_LIB3DS PROBE_ASSIMP WORKDIR
    test_om_write writes its files and manifest.json; each must pass
    `3dsc validate --strict`, and 3dsc, lib3ds and assimp must find the
    manifest's objects, vertices, triangles, texture coordinates and
    material colours (assimp unshares vertices: only its face total counts).
check_om_write.py decimate OPENMESH_DECIMATE 3DSC PROBE_LIB3DS IN OUT TARGET
    the example decimates IN to at most TARGET faces; OUT is valid and lib3ds
    reads the counts 3dsc gives.
"""
import json
import os
import sys

from checking import Checks
from run_preloaded import run as run_list

check = Checks()


def run(*cmd):
    return run_list(list(cmd))


def run_json(*cmd):
    r = run(*cmd)
    if not check(r.returncode == 0, "%s failed: %s" % (" ".join(cmd), r.stderr)):
        return None
    return json.loads(r.stdout)


def validate(tool, path):
    r = run(tool, "validate", "--strict", path)
    check(r.returncode == 0 and not r.stdout.strip(),
          "%s: validate --strict: exit %d %s%s" % (path, r.returncode, r.stdout, r.stderr))


def close(a, b):
    return all(abs(x - y) <= 1e-6 for x, y in zip(a, b))


def peers(test_bin, tool, lib3ds, assimp, work):
    r = run(test_bin, "peers", work)
    check(r.returncode == 0, "test_om_write peers: %s%s" % (r.stdout, r.stderr))
    with open(os.path.join(work, "manifest.json")) as f:
        manifest = json.load(f)
    check(len(manifest) == 4, "manifest has %d files" % len(manifest))
    for e in manifest:
        path, tris, nv = e["file"], e["triangles"], e["file_vertices"]
        name = os.path.basename(path)
        validate(tool, path)
        info = run_json(tool, "info", "--json", path)
        if info:
            check(info["objects"] == e["objects"] and info["meshes"] == e["objects"],
                  "%s: 3dsc: %d objects, expected %d" % (name, info["objects"], e["objects"]))
            check(info["vertices"] == nv and info["faces"] == tris,
                  "%s: 3dsc: %d vertices, %d faces" % (name, info["vertices"], info["faces"]))
            check(info["texcoords"] == (nv if e["uvs"] else 0), "%s: 3dsc: %d texcoords" % (name, info["texcoords"]))
            check(info["materials"] == len(e["materials"]), "%s: 3dsc: %d materials" % (name, info["materials"]))
        if e["objects"] == 1:
            check(nv == e["mesh_vertices"], "%s: %d vertices written for %d" % (name, nv, e["mesh_vertices"]))
        else:
            check(e["objects"] >= 3 and nv > e["mesh_vertices"],
                  "%s: split into %d objects, %d vertices" % (name, e["objects"], nv))

        lib = run_json(lib3ds, path)
        if lib:
            meshes = lib["meshes"]
            check(len(meshes) == e["objects"], "%s: lib3ds: %d meshes" % (name, len(meshes)))
            check(sum(m["vertices"] for m in meshes) == nv, "%s: lib3ds vertices" % name)
            check(sum(m["faces"] for m in meshes) == tris, "%s: lib3ds faces" % name)
            check(sum(m["texcoords"] for m in meshes) == (nv if e["uvs"] else 0), "%s: lib3ds texcoords" % name)
            got = {m["name"]: m["diffuse"] for m in lib["materials"]}
            check(set(got) == set(e["materials"]), "%s: lib3ds materials %s" % (name, sorted(got)))
            check(all(close(got[k], v) for k, v in e["materials"].items() if k in got),
                  "%s: lib3ds diffuse colours" % name)
            print("%s: lib3ds: %d meshes, %d vertices, %d faces, %d materials" % (
                name, len(meshes), nv, tris, len(got)))

        ai = run_json(assimp, path)
        if ai:
            faces = sum(m["faces"] for m in ai["meshes"])
            check(faces == tris, "%s: assimp: %d faces, expected %d" % (name, faces, tris))
            check(all(m["uvs"] == e["uvs"] for m in ai["meshes"]), "%s: assimp uvs" % name)
            got = {m["name"]: m["diffuse"] for m in ai["materials"]}
            check(set(e["materials"]) <= set(got), "%s: assimp materials %s" % (name, sorted(got)))
            check(all(close(got[k], v) for k, v in e["materials"].items() if k in got),
                  "%s: assimp diffuse colours" % name)
            print("%s: assimp: %d meshes, %d faces" % (name, len(ai["meshes"]), faces))


def decimate(example, tool, lib3ds, src, out, target):
    target = int(target)
    before = run_json(tool, "info", "--json", src)
    if os.path.exists(out):
        os.remove(out)
    r = run(example, src, out, str(target))
    check(r.returncode == 0, "openmesh_decimate: %s%s" % (r.stdout, r.stderr))
    print(r.stdout.strip())
    if r.returncode:
        return
    validate(tool, out)
    info = run_json(tool, "info", "--json", out)
    lib = run_json(lib3ds, out)
    if not (before and info and lib):
        return
    check(before["faces"] > target, "%s has only %d faces" % (src, before["faces"]))
    check(0 < info["faces"] <= target, "%d faces after decimating to %d" % (info["faces"], target))
    check(info["faces"] >= target * 9 // 10, "%d faces: far below the target %d" % (info["faces"], target))
    check(sum(m["faces"] for m in lib["meshes"]) == info["faces"], "lib3ds faces")
    check(sum(m["vertices"] for m in lib["meshes"]) == info["vertices"], "lib3ds vertices")
    check(info["texcoords"] == info["vertices"], "texture coordinates kept")
    check(info["materials"] >= 1, "materials kept")
    # the shape survives: the bounding box within 2% of the original's size
    size = max(before["bbox"][k + 3] - before["bbox"][k] for k in range(3))
    check(all(abs(a - b) <= 0.02 * size for a, b in zip(before["bbox"], info["bbox"])),
          "bounding box %s, was %s" % (info["bbox"], before["bbox"]))
    print("%s: %d faces -> %d (lib3ds: %d)" % (os.path.basename(src), before["faces"], info["faces"],
                                             sum(m["faces"] for m in lib["meshes"])))


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else ""
    if mode == "peers" and len(sys.argv) == 7:
        peers(*sys.argv[2:])
    elif mode == "decimate" and len(sys.argv) == 8:
        decimate(*sys.argv[2:])
    else:
        print(__doc__)
        return 2
    return check.finish(mode)


if __name__ == "__main__":
    sys.exit(main())
