# SPDX-License-Identifier: BSD-3-Clause
"""Headless: blender -b --factory-startup --python-exit-code 1 --python import_data.py --
DATA PACKAGE_DIR ADDON_DIR [FILE...].

Imports every file of DATA/expected.jsonl through File > Import's operator and
checks it against lib3dsc itself: object, mesh, material, camera and light
counts; every drawing's evaluated world-space vertices (Blender's depsgraph)
at the segment start, middle and end against lib3dsc.read(frame=f) within
1e-5 of the placed scene's diagonal (or a float32 step at its largest
coordinate where that is more); hidden nodes hidden; instances sharing one
mesh datablock.  Then a damaged file imports with a warning, and a file that
is no 3DS file fails with lib3dsc's message, no traceback."""
import json
import os
import sys
import time
import warnings

argv = sys.argv[sys.argv.index("--") + 1:]
DATA, PACKAGE, ADDON = argv[:3]
sys.path[:0] = [PACKAGE, ADDON]

import bpy  # noqa: E402
import numpy as np  # noqa: E402

import io_scene_3ds_lib3dsc  # noqa: E402
import lib3dsc  # noqa: E402
from io_scene_3ds_lib3dsc import import_3ds  # noqa: E402

io_scene_3ds_lib3dsc.register()
warnings.simplefilter("ignore", lib3dsc.ParseWarning)   # the reports are checked, not the warnings
read = lib3dsc.read
failures = []
worst = {"ratio": 0.0, "file": None}
worst_diag = {"ratio": 0.0, "file": None}   # among files whose tolerance is 1e-5 of the diagonal


def check(cond, what):
    if not cond:
        failures.append(f"{current}: {what}")
        print("FAIL", current, what, flush=True)


def clear():
    for coll in (bpy.data.objects, bpy.data.meshes, bpy.data.materials, bpy.data.cameras, bpy.data.lights,
                 bpy.data.actions, bpy.data.images, bpy.data.shape_keys):
        bpy.data.batch_remove(list(coll))


def tolerance(placed):
    pts = [m.points for m in placed.meshes if len(m.points)]
    if not pts:
        return 1.0, 1.0
    p = np.concatenate(pts).astype(np.float64)
    diag = float(np.linalg.norm(p.max(axis=0) - p.min(axis=0))) or 1.0
    return max(1e-5 * diag, float(np.spacing(np.float32(np.abs(p).max())))), diag


def world_vertices(obj, depsgraph):
    ev = obj.evaluated_get(depsgraph)
    me = ev.to_mesh()
    co = np.empty(3 * len(me.vertices), dtype=np.float32)
    me.vertices.foreach_get("co", co)
    ev.to_mesh_clear()
    m = np.array(ev.matrix_world, dtype=np.float64)
    return co.reshape(-1, 3).astype(np.float64) @ m[:3, :3].T + m[:3, 3]


def check_file(path):
    stored = read(path, placement="as_stored")
    kf = lib3dsc.Keyframer(stored)
    clear()
    check(bpy.ops.import_scene.lib3dsc_3ds(filepath=path) == {"FINISHED"}, "operator did not finish")
    objs = list(bpy.data.objects)
    by = {}
    for o in objs:
        for k in ("node", "mesh", "camera", "light"):
            if "lib3dsc_" + k in o:
                by[(k, o["lib3dsc_" + k])] = o
    frames0 = [kf.frames[0]]
    drawn = kf.drawn(frames0) if stored.nodes else None
    n_mesh_objs = len(drawn.node) if drawn is not None else len(stored.meshes)
    check(sum(o.type == "MESH" for o in objs) == n_mesh_objs, "mesh object count")
    empties = sum(1 for i in range(len(stored.nodes)) if kf.object_nodes[i]
                  and (drawn is None or i not in set(drawn.node.tolist())))
    check(sum(o.type == "EMPTY" for o in objs) == empties, "empty count")
    check(sum(o.type == "CAMERA" for o in objs) == len(stored.cameras), "camera count")
    check(sum(o.type == "LIGHT" for o in objs) == len(stored.lights), "light count")
    morphs = 0
    if drawn is not None:
        full = kf.drawn(range(int(kf.frames[0]), int(kf.frames[1]) + 1))
        by_mesh = {}
        for d, n in enumerate(full.node):
            if n < 0:
                continue
            if len(set(full.mesh[:, d].tolist())) > 1:
                morphs += 1
                check(by[("node", int(n))].data.shape_keys is not None, "morph without shape keys")
            else:
                by_mesh.setdefault(int(full.node_mesh[d]), set()).add(by[("node", int(n))].data.name)
        for m, names in by_mesh.items():
            check(len(names) == 1, f"instances of mesh {m} do not share one datablock")
    check(len(bpy.data.meshes) == len(stored.meshes) + morphs, "mesh datablock count")
    no_material = any((m.face_material < 0).any() for m in stored.meshes)
    check(len(bpy.data.materials) == len(stored.materials) + no_material, "material count")
    # each stored mesh's datablock: its vertices, its faces less the degenerate ones
    node_mesh = dict(zip(drawn.node.tolist(), drawn.node_mesh.tolist())) if drawn is not None else {}
    for o in objs:
        if o.type != "MESH":
            continue
        m = o["lib3dsc_mesh"] if "lib3dsc_mesh" in o else node_mesh[o["lib3dsc_node"]]
        f = stored.meshes[m].faces
        kept = int(((f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])).sum())
        check(len(o.data.vertices) == len(stored.meshes[m].points), f"mesh {m} vertex count")
        check(len(o.data.polygons) == kept, f"mesh {m} face count")
    check_materials(path, stored)
    # placement at the segment start, middle and end
    a, b = kf.frames
    scene = bpy.context.scene
    for f in sorted({a, float(np.floor((a + b) / 2)), b}):
        scene.frame_set(int(f))
        dg = bpy.context.evaluated_depsgraph_get()
        placed = read(path, frame=f) if stored.nodes else stored
        tol, diag = tolerance(placed)
        for m in placed.meshes:
            o = by.get(("node", m.node)) if m.node >= 0 else by.get(("mesh", m.mesh_index))
            if o is None:
                check(False, f"no object for node {m.node} mesh {m.mesh_index}")
                continue
            check(not o.hide_viewport, f"{o.name} hidden at {f}")
            got = world_vertices(o, dg)
            dev = float(np.abs(got - m.points).max(initial=0.0))
            for w in (worst, worst_diag) if tol == 1e-5 * diag else (worst,):
                if dev / diag > w["ratio"]:
                    w.update(ratio=dev / diag, file=current, frame=f, object=o.name)
            check(dev <= tol, f"{o.name} at frame {f}: {dev:.3g} off (tolerance {tol:.3g})")
        if drawn is not None:
            at = kf.drawn(f)
            for d, n in enumerate(at.node):
                if n >= 0 and at.hidden[0, d]:
                    check(by[("node", int(n))].hide_viewport, f"node {n} not hidden at {f}")
        cams, lights = kf.views(f)
        for c in range(len(stored.cameras)):
            o = by[("camera", c)]
            mw = np.array(o.matrix_world)
            check(np.abs(mw[:3, 3] - cams.position[0, c]).max() <= tol, f"camera {c} position at {f}")
            check(np.abs(mw[:3, :3] - cams.frame[0, c, :3, :3]).max() <= 1e-5, f"camera {c} orientation at {f}")
            check(o.data.sensor_fit == "HORIZONTAL" and abs(np.degrees(o.data.angle) - cams.fov[0, c]) < 1e-3,
                  f"camera {c} field of view at {f}: {np.degrees(o.data.angle)} for {cams.fov[0, c]}")
        for li, light in enumerate(stored.lights):
            o = by[("light", li)]
            mw = np.array(o.matrix_world)
            check(np.abs(mw[:3, 3] - lights.position[0, li]).max() <= tol, f"light {li} position at {f}")
            check(o.data.type == ("SPOT" if light.spot else "POINT"), f"light {li} type")
            check(np.allclose(o.data.color, lights.color[0, li], atol=1e-6), f"light {li} colour at {f}")
            if light.spot:
                check(abs(o.data.spot_size - np.radians(np.clip(lights.falloff[0, li], 1, 180))) < 1e-5,
                      f"light {li} spot size at {f}")
                check(np.abs(mw[:3, :3] - lights.frame[0, li, :3, :3]).max() <= 1e-5, f"spot {li} direction at {f}")
    if os.path.relpath(path, DATA) in EVERY_FRAME:
        check_every_frame(path, stored, kf, by)
    return len(objs)


# animated files checked at every integer frame of the segment, not only three
EVERY_FRAME = {"keyframed/PXLSHIP-animated.3DS", "secondreality/3DS/PASKA2.3DS", "secondreality/3DS/UUSALKU.3DS"}


def check_every_frame(path, stored, kf, by):
    a, b = int(kf.frames[0]), int(kf.frames[1])
    frames = list(range(a, b + 1))
    drawn = kf.drawn(frames)
    tol, diag = tolerance(read(path))
    scene = bpy.context.scene
    worst_here = 0.0
    for k, f in enumerate(frames):
        scene.frame_set(f)
        dg = bpy.context.evaluated_depsgraph_get()
        for d, n in enumerate(drawn.node):
            o = by[("node", int(n))] if n >= 0 else by[("mesh", int(drawn.mesh[k, d]))]
            check(bool(o.hide_viewport) == bool(drawn.hidden[k, d]), f"{o.name} visibility at {f}")
            if drawn.hidden[k, d]:
                continue
            p = stored.meshes[int(drawn.mesh[k, d])].points.astype(np.float64)
            t = drawn.transform[k, d]
            dev = float(np.abs(world_vertices(o, dg) - (p @ t[:3, :3].T + t[:3, 3])).max(initial=0.0))
            worst_here = max(worst_here, dev / diag)
            check(dev <= tol, f"{o.name} at frame {f}: {dev:.3g} off (tolerance {tol:.3g})")
    print(f"{os.path.relpath(path, DATA)}: every frame {a}..{b}, worst {worst_here:.3g} of the diagonal", flush=True)


def check_materials(path, stored):
    """Principled values as the materials say; maps found by the texture rule, their
    Mapping node the map's uv_transform."""
    for bm in bpy.data.materials:
        if "lib3dsc_material" not in bm:
            continue
        mat = stored.materials[bm["lib3dsc_material"]]
        bsdf = bm.node_tree.nodes["Principled BSDF"]
        want = mat.diffuse if mat.defined else lib3dsc.shading.NO_MATERIAL_COLOR
        if not bsdf.inputs["Base Color"].is_linked:
            check(np.allclose(bsdf.inputs["Base Color"].default_value[:3], want, atol=1e-6), f"{mat.name}: colour")
        check(abs(bsdf.inputs["Roughness"].default_value - (1 - mat.shininess)) < 1e-6, f"{mat.name}: roughness")
        if not bsdf.inputs["Alpha"].is_linked:
            check(abs(bsdf.inputs["Alpha"].default_value - (1 - mat.transparency)) < 1e-6, f"{mat.name}: alpha")
        check(abs(bsdf.inputs["Emission Strength"].default_value - mat.self_illum) < 1e-6, f"{mat.name}: emission")
        check(bm.use_backface_culling == (not mat.two_sided), f"{mat.name}: two-sided")
        images = {os.path.realpath(bpy.path.abspath(n.image.filepath)) for n in bm.node_tree.nodes
                  if n.type == "TEX_IMAGE"}
        mappings = [n for n in bm.node_tree.nodes if n.type == "MAPPING"]
        for mp in mat.maps:
            if mp.kind != "texture1" or not mp.file_name:
                continue
            found = lib3dsc.find_texture(os.path.dirname(path), mp.file_name)
            found = found and os.path.realpath(found)
            check((found in images) == (found is not None), f"{mat.name}: texture {mp.file_name} ({found}, {images})")
            if found is None:
                continue
            want_uv = np.array(lib3dsc.uv_transform(mp))
            ok = False
            for n in mappings:
                a = n.inputs["Rotation"].default_value[2]
                sx, sy = n.inputs["Scale"].default_value[:2]
                lx, ly = n.inputs["Location"].default_value[:2]
                got = np.array([np.cos(a) * sx, -np.sin(a) * sy, lx, np.sin(a) * sx, np.cos(a) * sy, ly])
                ok = ok or np.abs(got - want_uv).max() < 1e-5
            check(ok, f"{mat.name}: no Mapping node gives {want_uv}")


rows = [json.loads(line) for line in open(os.path.join(DATA, "expected.jsonl"))]
files = argv[3:] or [os.path.join(DATA, r["file"]) for r in rows]
t0 = time.perf_counter()
total = 0
for current in files:
    total += check_file(current)

# Options: scale and axes on every vertex, animation off, placement as stored
current = "keyframed/PXLSHIP-animated.3DS"
path = os.path.join(DATA, current)
stored = read(path, placement="as_stored")
from bpy_extras.io_utils import axis_conversion  # noqa: E402
conv = np.array(axis_conversion(from_forward="-Z", from_up="Y").to_4x4()) @ np.diag([2.5, 2.5, 2.5, 1])
clear()
import_3ds.load(bpy.context, path, global_scale=2.5, axis_forward="-Z", axis_up="Y", use_animation=False)
check(not bpy.data.actions or all(not a.fcurves or all(len(fc.keyframe_points) <= 1 for fc in a.fcurves)
                                  for a in bpy.data.actions), "keys with animation off")
dg = bpy.context.evaluated_depsgraph_get()
placed = read(path)
tol, diag = tolerance(placed)
for m in placed.meshes:
    o = next(o for o in bpy.data.objects if o.get("lib3dsc_node") == m.node)
    want = m.points.astype(np.float64) @ conv[:3, :3].T
    check(np.abs(world_vertices(o, dg) - want).max() <= 2.5 * tol, f"{o.name}: scaled and turned")
clear()
import_3ds.load(bpy.context, path, placement="AS_STORED")
got = sorted((o["lib3dsc_mesh"], o) for o in bpy.data.objects if o.type == "MESH")
check([m for m, _ in got] == list(range(len(stored.meshes))) and not bpy.data.actions, "as stored: a mesh each")
dg = bpy.context.evaluated_depsgraph_get()
for m, o in got:
    check(np.abs(world_vertices(o, dg) - stored.meshes[m].points).max() <= tol, f"{o.name}: as stored")
# as stored, cameras are where the file stores them (TargetCameraAnim.3ds's node has moved it at frame 0)
current = "assimp/models/3DS/TargetCameraAnim.3ds"
path = os.path.join(DATA, current)
clear()
import_3ds.load(bpy.context, path, placement="AS_STORED")
bpy.context.view_layer.update()   # load() itself leaves matrix_world to the depsgraph, as operators do
cams = [o for o in bpy.data.objects if "lib3dsc_camera" in o]
check(len(cams) == 1 and np.allclose(cams[0].matrix_world.translation, read(path).cameras[0].position, atol=1e-4),
      "camera as stored")

# Image Search Paths: the model alone in a folder finds its texture in the folder given
current = "image search paths"
import shutil  # noqa: E402
import tempfile  # noqa: E402
with tempfile.TemporaryDirectory() as alone:
    model = shutil.copy(os.path.join(DATA, "assimp/models/3DS/cube_with_diffuse_texture.3DS"), alone)
    for search, found in (("", False), (os.path.join(DATA, "assimp/models/3DS"), True)):
        clear()
        rep = import_3ds.Reporter()
        import_3ds.load(bpy.context, model, image_search_paths=search, report=rep)
        images = [img for img in bpy.data.images if img.filepath]
        check(bool(images) == found, f"search path {search!r}: images {[i.filepath for i in images]}")
        check(found or any("TEST.PNG" in msg for _, msg in rep.items), f"no warning for the missing texture: {rep.items}")

# Custom Normals: each datablock's split normals are the package's smoothing normals
# within 0.02: Blender merges the custom normals of a fan that differ by less than
# acos(1 - 1e-4) = 0.014 rad (LNOR_SPACE_TRIGO_THRESHOLD); fels.3ds is faceted (every
# face in no smoothing group), room.3ds smooth without split vertices, FLY.3DS and
# SCENE.3DS have a faceted mesh and meshes mixing flat and smooth faces, U2E.PRJ all
# three (katdetai03's flat faces on vertices of their own).  Faces in no group are flat
# (use_smooth off): their loop normals are their face normals within float32 rounding,
# and a mesh of those alone takes no custom normals.
flat_seen = {"faceted": 0, "mixed": 0}
for current in ("assimp/models/3DS/fels.3ds", "irrlicht/media/room.3ds", "secondreality/VISU/C/FLY.3DS",
                "secondreality/VISU/C/SCENE.3DS", "secondreality/VISU/C/SCENE/U2E.PRJ"):
    clear()
    path = os.path.join(DATA, current)
    import_3ds.load(bpy.context, path)
    stored = read(path, placement="as_stored")
    kf = lib3dsc.Keyframer(stored)
    drawn = kf.drawn(kf.frames[0])
    node_mesh = dict(zip(drawn.node.tolist(), drawn.node_mesh.tolist()))
    for o in bpy.data.objects:
        if o.type != "MESH":
            continue
        m = o["lib3dsc_mesh"] if "lib3dsc_mesh" in o else node_mesh[o["lib3dsc_node"]]
        mesh = stored.meshes[m]
        local = kf.mesh_local(m) if "lib3dsc_node" in o else np.eye(4)
        sn = lib3dsc.smooth_normals(mesh)
        want = sn.normals[sn.corners].reshape(-1, 3).astype(np.float64) @ np.linalg.inv(local[:3, :3])
        want /= np.maximum(np.linalg.norm(want, axis=1), 1e-30)[:, None]
        o.data.calc_normals_split()
        got = np.empty(3 * len(o.data.loops), dtype=np.float32)
        o.data.loops.foreach_get("normal", got)
        f = mesh.faces
        smooth = mesh.smoothing[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])] != 0
        check(o.data.has_custom_normals == bool(smooth.any()) and len(got) == want.size, f"{o.name}: custom normals")
        if len(got) == want.size:
            check(np.abs(got.reshape(-1, 3) - want).max() < 0.02, f"{o.name}: normals off by "
                  f"{np.abs(got.reshape(-1, 3) - want).max():.3g}")
        use_smooth = np.empty(len(o.data.polygons), dtype=bool)
        o.data.polygons.foreach_get("use_smooth", use_smooth)
        check(np.array_equal(use_smooth, smooth),
              f"{o.name}: {int(use_smooth.sum())} smooth faces, want {int(smooth.sum())}")
        if not smooth.all() and len(got) == want.size:
            flat_loops = np.repeat(~smooth, 3)   # triangles: three loops each; want: a mask-0 face's normal
            dev = float(np.abs(got.reshape(-1, 3)[flat_loops] - want[flat_loops]).max())
            check(dev < 1e-5, f"{o.name}: flat faces' loop normals {dev:.3g} off their face normals")
            kind = "mixed" if smooth.any() else "faceted"
            flat_seen[kind] += 1
            if kind == "faceted":
                check(not o.data.use_auto_smooth, f"{o.name}: faceted with auto smooth")
    print(f"{current}: custom normals checked", flush=True)
current = "flat faces"
check(flat_seen == {"faceted": 21, "mixed": 11}, f"meshes with flat faces checked: {flat_seen}")
print(f"flat faces: {flat_seen['faceted']} faceted and {flat_seen['mixed']} mixed meshes checked", flush=True)

# Smoothing: Sharp Edges: each mesh's sharp edges are the package's
current = "assimp/models/3DS/fels.3ds"
clear()
import_3ds.load(bpy.context, os.path.join(DATA, current), smoothing="SHARP_EDGES")
for m in read(os.path.join(DATA, current), placement="as_stored").meshes:
    me = bpy.data.meshes[m.name]
    flags = np.zeros(len(me.edges), dtype=bool)
    me.edges.foreach_get("use_edge_sharp", flags)
    edges, sharp, _ = lib3dsc.shading.sharp_edges(m)
    check(len(me.edges) == len(edges) and int(flags.sum()) == int(sharp.sum()) > 0,
          f"{m.name}: {int(flags.sum())} sharp edges of {len(me.edges)}, want {int(sharp.sum())} of {len(edges)}")
    check(not me.has_custom_normals, f"{m.name}: custom normals with sharp edges")

# decompose: T R S matrices with a mirror, a zero scale, half and whole turns rebuild in Blender
current = "decompose"
from mathutils import Matrix, Quaternion, Vector  # noqa: E402
mats = []
for axis, angle, sc in (((0, 0, 1), 0.3, (1, 2, 3)), ((1, 1, 0), np.pi, (-1, 2, 0.5)), ((0, 1, 0), 2 * np.pi, (0, 1, 1)),
                        ((1, 2, 3), -2.0, (2, 2, 2))):
    m = Matrix.LocRotScale((1, -2, 3), Quaternion(Vector(axis).normalized(), angle), sc)
    mats.append(np.array(m))
loc, quat, scale = import_3ds.decompose(np.array(mats))
for k, m in enumerate(mats):
    back = np.array(Matrix.LocRotScale(loc[k], Quaternion(quat[k]), scale[k]))
    check(np.abs(back - m).max() < 1e-6, f"matrix {k} rebuilt {np.abs(back - m).max():.3g} off")

# a damaged file: what lenient reading keeps, with a warning naming the offset
current = "invalid/assimp-history/pyramob@a8a1ca98.3DS"
clear()
rep = import_3ds.Reporter()
objs = import_3ds.load(bpy.context, os.path.join(DATA, current), report=rep)
meshes = [o for o in objs if o.type == "MESH"]
check(len(meshes) == 1 and len(meshes[0].data.vertices) == 18876, "damaged file's mesh")
check(any(level == "WARNING" and "offset 693758" in msg for level, msg in rep.items), "damaged file's warning")

# not a 3DS file: the operator cancels with lib3dsc's message in the report list, no traceback
current = "invalid/not-3ds/countries.prj"
clear()


class FakeOperator:
    def __init__(self):
        self.reports = []

    def report(self, levels, message):
        self.reports.append((levels, message))


op = FakeOperator()
check(import_3ds.load_operator(op, bpy.context, os.path.join(DATA, current)) == {"CANCELLED"}, "not cancelled")
check(len(op.reports) == 1 and op.reports[0][0] == {"ERROR"} and "offset 0 (0x0)" in op.reports[0][1],
      f"error report: {op.reports}")
try:   # from a script, bpy.ops turns an operator's error report into a RuntimeError
    bpy.ops.import_scene.lib3dsc_3ds(filepath=os.path.join(DATA, current))
    check(False, "the operator reported no error")
except RuntimeError as e:
    check(str(e).startswith("Error: countries.prj: offset 0 (0x0): 4547:"), f"operator error: {e}")
check(not bpy.data.objects, "objects made from a file that is no 3DS file")

print(f"blender import: {len(files)} files, {total} objects, worst deviation {worst['ratio']:.3g} of the diagonal "
      f"({worst.get('file')} frame {worst.get('frame')} {worst.get('object')}); where 1e-5 of the diagonal is above "
      f"float32's step: {worst_diag['ratio']:.3g} ({worst_diag.get('file')}); {time.perf_counter() - t0:.1f} s")
if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
