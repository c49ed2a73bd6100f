# SPDX-License-Identifier: BSD-3-Clause
"""The glTF export of every data file the scene layer reads (leniently), as
.gltf and .glb, checked by three independent readers: Khronos' validator
reports no errors; assimp (its structure validation on) reads it back with
lib3dsc's drawn faces (3dsc info --json), placed bounds (test_gltf --facts,
turned Y up), material names and found texture file names; three.js's
GLTFLoader builds the nodes, meshes and primitives the scene layer says the
exporter writes (test_gltf --facts), draws the same faces within the same
bounds and asks for the found textures.  Files the scene layer refuses must
make 3dsc-gltf exit 1 (a bad input) with the core's message."""
import argparse
import collections
import json
import os
import pathlib
import struct
import subprocess
import sys
import urllib.parse

from checking import Checks


def run(args):
    return subprocess.run(args, capture_output=True, text=True)


def tolerance(bounds):
    """assimp composes node matrices in float32: a few ulps of the largest
    coordinate (ship.3ds sits 32800 units out), plus 1e-5 of the extent."""
    extent = max(hi - lo for lo, hi in zip(bounds[:3], bounds[3:]))
    return max(1e-5 * extent + 1e-6 * max(abs(x) for x in bounds), 1e-5)


def trs_matrix(node):
    """A glTF node's local matrix, row-major 4x4: its matrix (column-major in
    glTF), else T * R * S (glTF's defaults where absent)."""
    if "matrix" in node:
        m = node["matrix"]
        return [[m[col * 4 + row] for col in range(4)] for row in range(4)]
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    s = node.get("scale", [1, 1, 1])
    t = node.get("translation", [0, 0, 0])
    return [[r[i][0] * s[0], r[i][1] * s[1], r[i][2] * s[2], t[i]] for i in range(3)] + [[0, 0, 0, 1]]


def multiply(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def instance_bounds(path):
    """Each mesh node's world bounds of its POSITION, in node order (the
    exporter writes them in placement's drawn order), None where its world
    matrix is singular (hidden).  Our own reading of a .gltf and its .bin."""
    g = json.loads(path.read_text())
    blob = (path.parent / urllib.parse.unquote(g["buffers"][0]["uri"])).read_bytes()
    parent = {c: i for i, n in enumerate(g["nodes"]) for c in n.get("children", [])}
    worlds = {}

    def world(i):
        if i not in worlds:
            m = trs_matrix(g["nodes"][i])
            worlds[i] = multiply(world(parent[i]), m) if i in parent else m
        return worlds[i]

    out = []
    for i, node in enumerate(g["nodes"]):
        if "mesh" not in node:
            continue
        w = world(i)
        det = (w[0][0] * (w[1][1] * w[2][2] - w[1][2] * w[2][1]) - w[0][1] * (w[1][0] * w[2][2] - w[1][2] * w[2][0]) +
               w[0][2] * (w[1][0] * w[2][1] - w[1][1] * w[2][0]))
        if det == 0:
            out.append(None)
            continue
        acc = g["accessors"][g["meshes"][node["mesh"]]["primitives"][0]["attributes"]["POSITION"]]
        view = g["bufferViews"][acc["bufferView"]]
        p = struct.unpack_from("<%df" % (3 * acc["count"]), blob, view.get("byteOffset", 0) + acc.get("byteOffset", 0))
        lo, hi = [1e300] * 3, [-1e300] * 3
        for v in range(acc["count"]):
            x, y, z = p[3 * v:3 * v + 3]
            for k in range(3):
                c = w[k][0] * x + w[k][1] * y + w[k][2] * z + w[k][3]
                lo[k], hi[k] = min(lo[k], c), max(hi[k], c)
        out.append(lo + hi)
    return out


def check_instances(check, out, name, want):
    """Each drawn instance where placement draws it: its bounds, one by one."""
    got = instance_bounds(out)
    if not check(len(got) == len(want["instances"]),
                 "%s: %d mesh nodes = placement's %d drawn instances" % (name, len(got), len(want["instances"]))):
        return
    bad = [(i, g, w) for i, (g, w) in enumerate(zip(got, want["instances"]))
           if (g is None) != (w is None) or (w is not None and any(abs(x - y) > tolerance(w) for x, y in zip(g, w)))]
    check(not bad, "%s: every instance's bounds = placement's (first that differ: %s)" % (name, bad[:2]))


def node_run(check, a, script, what, files):
    """One node run of script over every export (a process per file costs more
    than the file): its JSON lines, one per file, in order ([] if it failed)."""
    r = run([a.node, script, a.node_modules] + [str(f) for f, _, _ in files])
    if not check(r.returncode == 0, "%s ran (%s)" % (what, r.stderr.strip()[-500:])):
        return []
    lines = [json.loads(line) for line in r.stdout.splitlines()]
    check(len(lines) == len(files), "%s read %d of %d files" % (what, len(lines), len(files)))
    return lines


def check_validator(check, a, files, issue_kinds):
    """Khronos' validator on every export: no errors."""
    for report, (_, name, _) in zip(node_run(check, a, a.validate, "validator", files), files):
        errors = [m for m in report["messages"] if m["severity"] == 0]
        check(report["errors"] == 0, "%s: validator errors %s" % (name, errors[:5]))
        for m in report["messages"]:
            issue_kinds[(("error", "warning", "info", "hint")[m["severity"]], m["code"])] += 1


def check_three(check, a, files):
    """three.js's GLTFLoader on every export: the node, mesh and primitive
    counts, drawn faces and bounds, and the textures asked for."""
    for got, (_, name, want) in zip(node_run(check, a, a.three, "three.js probe", files), files):
        if not check("error" not in got, "%s: three.js reads it (%s)" % (name, got.get("error"))):
            continue
        for key in ("nodes", "meshes", "primitives"):
            check(got[key] == want["gltf_" + key],
                  "%s: three.js's %s %d = the scene layer's %d" % (name, key, got[key], want["gltf_" + key]))
        check(got["drawn_faces"] == want["drawn_faces"],
              "%s: three.js's drawn faces %d = lib3dsc's %d" % (name, got["drawn_faces"], want["drawn_faces"]))
        if want["drawn_faces"]:
            tol = tolerance(want["bounds"])
            check(len(got["bounds"]) == 6 and all(abs(g - w) <= tol for g, w in zip(got["bounds"], want["bounds"])),
                  "%s: three.js's bounds %s = lib3dsc's placed %s" % (name, got["bounds"], want["bounds"]))
        check(sorted(set(os.path.basename(t) for t in got["images"])) == sorted(set(want["textures"])),
              "%s: three.js's textures %s = found %s" % (name, got["images"], want["textures"]))


def main():
    ap = argparse.ArgumentParser()
    for name in ("data", "work", "gltf", "dsc", "facts", "probe", "three", "node", "validate", "node-modules"):
        ap.add_argument("--" + name, required=True)
    a = ap.parse_args()
    check = Checks()
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    check(os.path.isdir(os.path.join(a.node_modules, "gltf-validator")),
          "gltf-validator installed in %s (scripts/test.sh: npm ci into build/npm)" % a.node_modules)
    check(os.path.isdir(os.path.join(a.node_modules, "three")),
          "three installed in %s (scripts/test.sh: npm ci into build/npm)" % a.node_modules)
    exports = []   # (file, its label, what the scene layer says of it): validator and three.js at the end
    data = pathlib.Path(a.data)
    files = sorted(p for p in data.rglob("*") if p.suffix.lower() in (".3ds", ".prj"))
    issue_kinds = collections.Counter()
    exported = refused = animated = 0
    for src in files:
        rel = src.relative_to(data).as_posix()
        stem = rel.replace("/", "_")
        facts = run([a.facts, "--facts", str(src)])
        if facts.returncode != 0:
            # the scene layer refuses it: so must the tool, with the core's message
            refused += 1
            r = run([a.gltf, str(src), str(work / (stem + ".glb"))])
            check(r.returncode == 1 and facts.stderr.strip() in r.stderr,
                  "%s: refused with exit 1 and the core's message (%d: %s)" % (rel, r.returncode, r.stderr.strip()))
            continue
        want = json.loads(facts.stdout)
        info = json.loads(run([a.dsc, "info", "--json", str(src)]).stdout)
        # 3dsc info counts a node's own mesh, placement its morph target there
        if not want["morphed"]:
            check(info["drawn_faces"] == want["drawn_faces"],
                  "%s: 3dsc info drawn faces %s = the placement's %s" % (rel, info["drawn_faces"], want["drawn_faces"]))
        exported += 1
        for ext in (".gltf", ".glb"):
            out = work / (stem + ext)
            r = run([a.gltf, str(src), str(out)])
            if not check(r.returncode == 0, "%s%s: 3dsc-gltf exits 0 (%s)" % (rel, ext, r.stderr.strip())):
                continue
            exports.append((out, rel + ext, want))
            if ext == ".gltf":
                check_instances(check, out, rel + ext, want)
            p = run([a.probe, str(out)])
            if not check(p.returncode == 0, "%s%s: assimp reads it (%s)" % (rel, ext, p.stderr.strip())):
                continue
            got = json.loads(p.stdout)
            check(got["drawn_faces"] == want["drawn_faces"],
                  "%s%s: assimp's drawn faces %d = lib3dsc's %d" % (rel, ext, got["drawn_faces"], want["drawn_faces"]))
            if want["drawn_faces"]:
                tol = tolerance(want["bounds"])
                check(all(abs(g - w) <= tol for g, w in zip(got["bounds"], want["bounds"])),
                      "%s%s: bounds %s = lib3dsc's placed %s (Y up)" % (rel, ext, got["bounds"], want["bounds"]))
            # assimp keeps the materials primitives use, plus an unnamed default
            # for primitives without one
            check(set(got["materials"]) - {""} == set(want["materials"]) - {""},
                  "%s%s: material names %s = %s" % (rel, ext, got["materials"], want["materials"]))
            check(sorted(os.path.basename(t) for t in got["textures"]) == sorted(want["textures"]),
                  "%s%s: texture files %s = found %s" % (rel, ext, got["textures"], want["textures"]))
        if want["animated"]:
            # the static pose at another frame: placement's faces and bounds there
            animated += 1
            frame = "%g" % ((want["segment"][0] + want["segment"][1]) / 2.0 + 0.25)
            at = json.loads(run([a.facts, "--facts", str(src), frame]).stdout)
            out = work / (stem + "-frame.glb")
            r = run([a.gltf, str(src), str(out), "--frame", frame])
            p = run([a.probe, str(out)]) if r.returncode == 0 else None
            got = json.loads(p.stdout) if p and p.returncode == 0 else {"drawn_faces": -1, "bounds": []}
            exports.append((out, "%s at frame %s" % (rel, frame), at))
            check(got["drawn_faces"] == at["drawn_faces"],
                  "%s at frame %s: assimp's drawn faces %d = lib3dsc's %d" % (rel, frame, got["drawn_faces"], at["drawn_faces"]))
            if at["drawn_faces"]:
                tol = tolerance(at["bounds"])
                check(len(got["bounds"]) == 6 and all(abs(g - w) <= tol for g, w in zip(got["bounds"], at["bounds"])),
                      "%s at frame %s: bounds %s = lib3dsc's placed %s" % (rel, frame, got["bounds"], at["bounds"]))
    check_validator(check, a, exports, issue_kinds)
    check_three(check, a, exports)
    # 3dsc convert runs 3dsc-gltf for .gltf/.glb (any case): the same bytes
    src = data / "assimp/models/3DS/test1.3ds"
    direct = work / "convert-direct.glb"
    run([a.gltf, str(src), str(direct), "--frame", "0"])
    for name in ("convert-via.glb", "convert-via.GLB"):
        via = work / name
        r = run([a.dsc, "convert", "--frame", "0", str(src), str(via)])
        check(r.returncode == 0 and via.read_bytes() == direct.read_bytes(),
              "3dsc convert IN %s writes what 3dsc-gltf does (%s)" % (name, r.stderr.strip()))
    r = run([a.dsc, "convert", "--frame", str(src), str(work / "convert-bad.glb")])
    check(r.returncode == 2 and "3dsc-gltf: --frame needs a number" in r.stderr,
          "3dsc convert --frame IN OUT.glb: 3dsc-gltf says the frame is missing (%s)" % r.stderr.strip())
    r = run([a.dsc, "convert", str(src), str(work / "convert-via.gltf")])
    check(r.returncode == 0 and (work / "convert-via.bin").is_file(), "3dsc convert IN OUT.gltf writes OUT.bin too")
    # lenient by default (warnings on stderr), --strict refuses with the core's message
    dialect = data / "dialects/room-lists-beside.3ds"
    r = run([a.gltf, str(dialect), str(work / "lenient.glb")])
    check(r.returncode == 0 and "warning: offset 788 (0x314): 4D4D/3D3D/4000/4100/4130" in r.stderr,
          "a damaged file is exported leniently with its warning (%d: %s)" % (r.returncode, r.stderr.strip()))
    r = run([a.gltf, "--strict", str(dialect), str(work / "strict.glb")])
    check(r.returncode == 1 and "offset 788 (0x314): 4D4D/3D3D/4000/4100/4130" in r.stderr and
          not (work / "strict.glb").exists(), "--strict refuses it with exit 1 (%d: %s)" % (r.returncode, r.stderr.strip()))
    # a texture found through --texture-path: its uri is the file relative to OUT
    lonely = work / "texture-path" / "cube.3DS"
    lonely.parent.mkdir(exist_ok=True)
    lonely.write_bytes((data / "assimp/models/3DS/cube_with_diffuse_texture.3DS").read_bytes())
    out = work / "texture-path" / "out" / "cube.gltf"
    out.parent.mkdir(exist_ok=True)
    r = run([a.gltf, str(lonely), str(out)])
    check(r.returncode == 0 and "TEST.PNG" in r.stderr and "images" not in json.loads(out.read_text()),
          "a texture not found: a warning and no image (%s)" % r.stderr.strip())
    r = run([a.gltf, str(lonely), str(out), "--texture-path", str(data / "assimp/models/3DS")])
    images = json.loads(out.read_text()).get("images", [])
    check(r.returncode == 0 and len(images) == 1 and
          os.path.samefile(out.parent / images[0]["uri"], data / "assimp/models/3DS/test.png"),
          "--texture-path: the image's uri leads to test.png from OUT's folder (%s)" % images)
    check(exported >= 40 and refused >= 1 and animated >= 5,
          "%d files exported, %d refused, %d posed at a second frame" % (exported, refused, animated))
    print("validator issue kinds (not errors):", dict(sorted(issue_kinds.items())) or "none")
    return check.finish("gltf:export")


if __name__ == "__main__":
    sys.exit(main())
