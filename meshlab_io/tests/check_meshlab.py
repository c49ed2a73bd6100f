# python3 check_meshlab.py MODE --server meshlabserver --plugin libio_0_3dsc.so --tool 3dsc
#                          --data DIR --work DIR [--probe-lib3ds P --probe-assimp P]
# Runs Debian's meshlabserver (under with_xvfb.py: it needs an X server) from
# private plugin trees in WORK, never from the system's plugin folder.
# MODE:
#   convert    every good data file to PLY; vertex and face counts equal the drawn ones of
#              3dsc info (placed by the keyframer; test_ml_plugin checks the bounds)
#   room       room.3ds (4 objects) converts within a few seconds, counts equal
#   stock      sphere.3ds: the output equals the stock plugin's, except the texture
#              coordinates the stock plugin drops (see README.md)
#   roundtrip  PLY -> .3ds: 3dsc validate --strict passes, lib3ds and assimp read the counts
#   invalid    every file in data/invalid/ fails with the parser's message, no hang
#   damaged    a file lenient mode reads to the end with a warning opens, the warnings reported
import argparse
import json
import os
import shutil
import struct
import subprocess
import sys
import time

TIMEOUT = 60        # seconds for one meshlabserver run; a hang fails the test
ROOM_SECONDS = 5.0  # "a file with several meshes converts in a few seconds"
MESHLAB_LIB = "/usr/lib/x86_64-linux-gnu/meshlab"

failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def make_tree(args, name, plugins):
    """bin/meshlabserver (a copy: MeshLab finds plugins beside its real binary)
    and lib/x86_64-linux-gnu/meshlab/plugins/ holding only the given plugins."""
    root = os.path.join(args.work, name)
    shutil.rmtree(root, ignore_errors=True)
    lib = os.path.join(root, "lib", "x86_64-linux-gnu", "meshlab")
    os.makedirs(os.path.join(root, "bin"))
    os.makedirs(os.path.join(lib, "plugins"))
    shutil.copy2(args.server, os.path.join(root, "bin", "meshlabserver"))
    os.symlink(os.path.join(MESHLAB_LIB, "libmeshlab-common.so"), os.path.join(lib, "libmeshlab-common.so"))
    for plugin in plugins:
        os.symlink(plugin, os.path.join(lib, "plugins", os.path.basename(plugin)))
    return os.path.join(root, "bin", "meshlabserver")


def stock_plugin(name):
    return os.path.join(MESHLAB_LIB, "plugins", name)


def run_server(server, inp, out, mask=()):
    cmd = [server, "-i", inp, "-o", out]
    if mask:
        cmd += ["-m"] + list(mask)
    if os.path.exists(out):
        os.remove(out)
    start = time.monotonic()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return None, "hung (killed after %d s)" % TIMEOUT, TIMEOUT
    return p.returncode, p.stdout.decode(errors="replace"), time.monotonic() - start


def ply_counts(path):
    counts = {}
    with open(path, "rb") as f:
        for raw in f:
            line = raw.decode("ascii", errors="replace").split()
            if line[:1] == ["element"]:
                counts[line[1]] = int(line[2])
            if line[:1] == ["end_header"]:
                break
    return counts.get("vertex"), counts.get("face")


def info(args, path):
    p = subprocess.run([args.tool, "info", "--json", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return json.loads(p.stdout)


def data_files(args, invalid):
    found = []
    for folder, _, names in os.walk(args.data):
        under_invalid = os.path.relpath(folder, args.data).split(os.sep)[0] == "invalid"
        for n in names:
            if n.lower().endswith((".3ds", ".prj")) and under_invalid == invalid:
                found.append(os.path.join(folder, n))
    return sorted(found)


def main_tree(args):
    # Ours beside the stock plugin: ours must win the .3ds extension by name order
    # (the stock plugin would hang on several meshes; room.3ds and others have them).
    return make_tree(args, "tree-both", [stock_plugin("libio_base.so"), stock_plugin("libio_3ds.so"), args.plugin])


def check_convert(args):
    server = main_tree(args)
    files = data_files(args, invalid=False)
    for path in files:
        expected = info(args, path)
        out = os.path.join(args.work, "convert.ply")
        rc, log, _ = run_server(server, path, out)
        if rc != 0 or not os.path.exists(out):
            fail("%s: meshlabserver exit %s:\n%s" % (path, rc, log))
            continue
        got = ply_counts(out)
        want = (expected["drawn_vertices"], expected["drawn_faces"])
        if got != want:
            fail("%s: PLY has %s vertices/faces, 3dsc info draws %s" % (path, got, want))
        if "Opening Problems" in log and expected["warning_count"] == 0:
            fail("%s: warnings for a clean file:\n%s" % (path, log))
    print("converted %d files, counts equal to the drawn ones of 3dsc info" % len(files))


def check_room(args):
    server = main_tree(args)
    path = os.path.join(args.data, "irrlicht", "media", "room.3ds")
    expected = info(args, path)
    if expected["meshes"] < 2:
        fail("room.3ds should have several meshes, has %d" % expected["meshes"])
    out = os.path.join(args.work, "room.ply")
    rc, log, seconds = run_server(server, path, out)
    if rc != 0:
        fail("room.3ds: exit %s:\n%s" % (rc, log))
        return
    if seconds > ROOM_SECONDS:
        fail("room.3ds took %.2f s (limit %.1f)" % (seconds, ROOM_SECONDS))
    got, want = ply_counts(out), (expected["vertices"], expected["faces"])
    if got != want:
        fail("room.3ds: PLY counts %s, 3dsc info %s" % (got, want))
    print("room.3ds: %d meshes, %s vertices/faces in %.2f s" % (expected["meshes"], got, seconds))


def find_chunk(data, wanted):
    """Offset of the first chunk wanted inside the mesh containers, or None."""
    def walk(start, end):
        while start + 6 <= end:
            cid, length = struct.unpack_from("<HI", data, start)
            if cid == wanted:
                return start
            body = start + 6
            if cid == 0x4000:  # NAMED_OBJECT: its name, then chunks
                body = data.index(b"\0", body) + 1
            if cid in (0x4D4D, 0x3D3D, 0x4000, 0x4100):
                found = walk(body, start + length)
                if found is not None:
                    return found
            start += length
        return None
    return walk(0, len(data))


def texture_vertices(path):
    """UVs of the first TEX_VERTS chunk (0x4140): all of a single-mesh file's."""
    with open(path, "rb") as f:
        data = f.read()
    at = find_chunk(data, 0x4140)
    n = struct.unpack_from("<H", data, at + 6)[0]
    return [struct.unpack_from("<2f", data, at + 8 + 8 * i) for i in range(n)]


def ply_ascii_faces(path):
    with open(path) as f:
        lines = f.read().splitlines()
    nv, _ = ply_counts(path)
    header_end = lines.index("end_header")
    return lines[:header_end + 1 + nv], lines[header_end + 1 + nv:]


def check_stock(args):
    ours = make_tree(args, "tree-ours", [stock_plugin("libio_base.so"), args.plugin])
    stock = make_tree(args, "tree-stock", [stock_plugin("libio_base.so"), stock_plugin("libio_3ds.so")])
    sphere = os.path.join(args.data, "irrlicht", "media", "sphere.3ds")
    # Positions, faces, vertex normals, face colours: byte for byte.
    for mask in ((), ("vn",), ("fc",), ("vn", "fc")):
        outputs = []
        for name, server in (("ours", ours), ("stock", stock)):
            out = os.path.join(args.work, "sphere-%s.ply" % name)
            rc, log, _ = run_server(server, sphere, out, mask)
            if rc != 0:
                fail("sphere.3ds with the %s plugin, mask %s: exit %s\n%s" % (name, mask, rc, log))
                return
            with open(out, "rb") as f:
                outputs.append(f.read())
        if outputs[0] != outputs[1]:
            fail("sphere.3ds, mask %s: our PLY differs from the stock plugin's" % (mask,))
        else:
            print("sphere.3ds, mask %s: identical to the stock plugin's (%d bytes)" % (" ".join(mask) or "default",
                                                                                   len(outputs[0])))
    # Wedge texture coordinates: the stock plugin keeps them only for faces whose
    # material has a texture map and leaves vcg's default (0.5, 0.5) elsewhere;
    # sphere.3ds has UVs and an untextured material.  Ours are the file's UVs.
    texels = texture_vertices(sphere)
    parts = {}
    for name, server in (("ours", ours), ("stock", stock)):
        out = os.path.join(args.work, "sphere-wt-%s.ply" % name)
        rc, log, _ = run_server(server, sphere, out, ("wt", "fc", "sa"))
        if rc != 0:
            fail("sphere.3ds (wt) with the %s plugin: exit %s\n%s" % (name, rc, log))
            return
        parts[name] = ply_ascii_faces(out)
    if parts["ours"][0] != parts["stock"][0]:
        fail("sphere.3ds (wt): header or vertices differ from the stock plugin's")
    ours_faces, stock_faces = parts["ours"][1], parts["stock"][1]
    if len(ours_faces) != len(stock_faces) or len(ours_faces) == 0:
        fail("sphere.3ds (wt): %d faces against the stock plugin's %d" % (len(ours_faces), len(stock_faces)))
        return
    for ours_line, stock_line in zip(ours_faces, stock_faces):
        o, s = ours_line.split(), stock_line.split()
        # 3 a b c 6 u0 v0 u1 v1 u2 v2 r g b a
        if o[:5] != s[:5] or o[11:] != s[11:]:
            fail("sphere.3ds (wt): a face differs beyond its texture coordinates:\n %s\n %s" % (ours_line, stock_line))
            return
        if s[5:11] != ["0.500000"] * 6:
            fail("sphere.3ds (wt): the stock plugin wrote UVs %s, not its (0.5, 0.5) placeholder" % s[5:11])
            return
        for k in range(3):
            u, v = texels[int(o[1 + k])]
            if abs(float(o[5 + 2 * k]) - u) > 1e-6 or abs(float(o[6 + 2 * k]) - v) > 1e-6:
                fail("sphere.3ds (wt): corner UV %s is not the file's %s" % (o[5 + 2 * k:7 + 2 * k], (u, v)))
                return
    print("sphere.3ds, mask wt fc: faces and colours identical; %d faces' UVs are the file's where the stock "
          "plugin writes (0.5, 0.5)" % len(ours_faces))


def write_grid_ply(path, n):
    """An n x n vertex grid, two triangles per cell, cells coloured in two colours."""
    with open(path, "w") as f:
        faces = 2 * (n - 1) * (n - 1)
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                "element face %d\nproperty list uchar int vertex_indices\nproperty uchar red\n"
                "property uchar green\nproperty uchar blue\nend_header\n" % (n * n, faces))
        for j in range(n):
            for i in range(n):
                f.write("%d %d %g\n" % (i, j, ((i * 7 + j * 3) % 11) / 10.0))
        for j in range(n - 1):
            for i in range(n - 1):
                a = j * n + i
                colour = "200 40 40" if (i + j) % 2 else "30 90 220"
                f.write("3 %d %d %d %s\n3 %d %d %d %s\n" % (a, a + 1, a + n + 1, colour, a, a + n + 1, a + n, colour))
    return n * n, faces


def check_roundtrip_file(args, server, ply, name, want_vertices, want_faces, mask, want_materials):
    out = os.path.join(args.work, name + ".3ds")
    rc, log, _ = run_server(server, ply, out, mask)
    if rc != 0 or not os.path.exists(out):
        fail("%s -> .3ds: exit %s\n%s" % (os.path.basename(ply), rc, log))
        return
    v = subprocess.run([args.tool, "validate", "--strict", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if v.returncode != 0:
        fail("%s: 3dsc validate --strict: %s" % (name, v.stdout.decode()))
    got = info(args, out)
    parts = -(-max(want_vertices, want_faces) // 65535)
    if got["faces"] != want_faces or got["vertices"] < want_vertices or got["meshes"] < parts:
        fail("%s: 3dsc info: %d meshes, %d vertices, %d faces; want %d faces, >= %d vertices, >= %d meshes" % (
            name, got["meshes"], got["vertices"], got["faces"], want_faces, want_vertices, parts))
    if got["materials"] != want_materials:
        fail("%s: %d materials, want %d" % (name, got["materials"], want_materials))
    for probe in (args.probe_lib3ds, args.probe_assimp):
        p = subprocess.run([probe, out], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if p.returncode != 0:
            fail("%s: %s failed: %s" % (name, os.path.basename(probe), p.stderr.decode()))
            continue
        peer = json.loads(p.stdout)
        faces = sum(m["faces"] for m in peer["meshes"])
        vertices = sum(m["vertices"] for m in peer["meshes"])
        # assimp splits vertices per face corner; lib3ds keeps the file's
        want_v = 3 * want_faces if "assimp" in probe else got["vertices"]
        if faces != want_faces or vertices != want_v or len(peer["materials"]) < want_materials:
            fail("%s: %s reads %d meshes, %d vertices, %d faces, %d materials; want %d, %d, %d" % (
                name, os.path.basename(probe), len(peer["meshes"]), vertices, faces, len(peer["materials"]),
                want_v, want_faces, want_materials))
    print("%s -> .3ds: %d objects, %d vertices, %d faces, %d materials; validate --strict, lib3ds and "
          "assimp agree" % (os.path.basename(ply), got["meshes"], got["vertices"], got["faces"], got["materials"]))


def check_roundtrip(args):
    server = main_tree(args)
    # Over 65535 vertices and faces: split into objects by lib3dsc_write_mesh.
    grid = os.path.join(args.work, "grid.ply")
    nv, nf = write_grid_ply(grid, 300)
    check_roundtrip_file(args, server, grid, "grid", nv, nf, ("fc",), 2)
    # A real file through .3ds -> PLY (wedge UVs, colours) -> .3ds.
    sphere_ply = os.path.join(args.work, "sphere-rt.ply")
    rc, log, _ = run_server(server, os.path.join(args.data, "irrlicht", "media", "sphere.3ds"), sphere_ply,
                            ("wt", "fc"))
    if rc != 0:
        fail("sphere.3ds -> PLY: exit %s\n%s" % (rc, log))
        return
    check_roundtrip_file(args, server, sphere_ply, "sphere", 10242, 20480, ("wt", "fc"), 1)
    # .3ds -> .3ds keeps the material names and texture maps (names as found on disk).
    test1 = os.path.join(args.data, "assimp", "models", "3DS", "test1.3ds")
    expected = info(args, test1)
    check_roundtrip_file(args, server, test1, "test1", expected["vertices"], expected["faces"], ("wt", "fc"),
                         expected["materials"])

    def materials(path):
        p = subprocess.run([args.probe_lib3ds, path], stdout=subprocess.PIPE)
        return sorted((m["name"], m["texture"].lower()) for m in json.loads(p.stdout)["materials"])
    original, written = materials(test1), materials(os.path.join(args.work, "test1.3ds"))
    if original != written or not original:
        fail("test1.3ds -> .3ds: materials %s, the original's %s" % (written, original))
    else:
        print("test1.3ds -> .3ds: material names and texture maps kept: %s" % written)


def check_invalid(args):
    server = main_tree(args)
    files = data_files(args, invalid=True)
    failed_before = len(failures)
    for path in files:
        expected = info(args, path)
        out = os.path.join(args.work, "invalid.ply")
        rc, log, _ = run_server(server, path, out)
        if rc is None:
            fail("%s: %s" % (path, log))
            continue
        if rc < 0:
            fail("%s: meshlabserver crashed (signal %d):\n%s" % (path, -rc, log))
            continue
        message = expected.get("error")
        if not message:
            fail("%s: 3dsc info reads it without an error; not an invalid file" % path)
        elif rc == 0 or "Failed loading" not in log or "lib3dsc: " + message not in log:
            fail("%s: no failure (exit %d) with the parser's message %r:\n%s" % (path, rc, message, log))
        if os.path.exists(out):
            fail("%s: an output was written" % path)
    if len(failures) == failed_before:
        print("%d invalid files: each failed with the parser's message" % len(files))


def add_tree_arguments(ap):
    """What make_tree and the runs need (shared with ../bench/bench_open.py)."""
    for name, what in (("--server", "meshlabserver to copy into the trees"), ("--plugin", "the built plugin"),
                       ("--tool", "3dsc"), ("--work", "scratch folder for the trees and outputs")):
        ap.add_argument(name, required=True, help=what)


def check_damaged(args):
    """room.3ds with its first face's first index out of range (0xFFFF)."""
    server = main_tree(args)
    with open(os.path.join(args.data, "irrlicht", "media", "room.3ds"), "rb") as f:
        data = bytearray(f.read())
    faces = find_chunk(data, 0x4120)
    struct.pack_into("<H", data, faces + 8, 0xFFFF)
    damaged = os.path.join(args.work, "room-damaged.3ds")
    with open(damaged, "wb") as f:
        f.write(data)
    expected = info(args, damaged)
    if not expected["ok"] or expected["warning_count"] != 1:
        fail("the damaged file should read with one warning: %s" % expected)
        return
    out = os.path.join(args.work, "damaged.ply")
    rc, log, _ = run_server(server, damaged, out)
    if rc != 0 or not os.path.exists(out):
        fail("damaged room.3ds did not open: exit %s\n%s" % (rc, log))
        return
    # the face naming a missing vertex is left out; everything else is there
    got, want = ply_counts(out), (expected["vertices"], expected["faces"] - 1)
    if got != want:
        fail("damaged room.3ds: PLY counts %s, want %s" % (got, want))
    if "lib3dsc: 2 warning(s)" not in log or expected["warnings"][0] not in log or "dropped" not in log:
        fail("damaged room.3ds: the warnings are not reported:\n%s" % log)
    else:
        print("damaged room.3ds: opened with %s vertices/faces, warnings reported: %s" % (got, expected["warnings"][0]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["convert", "room", "stock", "roundtrip", "invalid", "damaged"])
    add_tree_arguments(ap)
    ap.add_argument("--data", required=True)
    ap.add_argument("--probe-lib3ds")
    ap.add_argument("--probe-assimp")
    args = ap.parse_args()
    args.plugin = os.path.abspath(args.plugin)
    args.work = os.path.join(os.path.abspath(args.work), args.mode)
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    if args.mode == "roundtrip" and not (args.probe_lib3ds and args.probe_assimp):
        sys.exit("roundtrip needs --probe-lib3ds and --probe-assimp")
    globals()["check_" + args.mode](args)
    if failures:
        sys.exit("%d failure(s)" % len(failures))


if __name__ == "__main__":
    main()
