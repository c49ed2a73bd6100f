# SPDX-License-Identifier: BSD-3-Clause
"""Headless: blender -b --factory-startup --python-exit-code 1 --python export_scene.py --
DATA PACKAGE_DIR ADDON_DIR PROBE_LIB3DS PROBE_ASSIMP OUT_DIR.

File > Export's operator on a scene built here (a hierarchy of animated meshes
and an empty, a mirrored mesh, a modifier, materials with a texture, an
animated camera, an omni and a spot light, a mesh over 65535 vertices, names
longer than 10 bytes and equal in their first 10), then:
- the file read by lib3dsc: every face corner drawn by its keyframer
  (Keyframer.drawn) at every frame where Blender's depsgraph draws it, within
  1e-5 of the scene's diagonal; names unique within 10 bytes; the big mesh in
  parts; cameras and lights posed (position, frame, FOV, colour, cone) where
  Blender has them;
- the file imported again through File > Import: the same drawn corners at
  every frame, the materials' values, texture and mapping, cameras and lights;
- lib3ds 1.3 and assimp read it with the counts written;
- import -> export -> import of data/ files with keyframers draws the same at
  every frame;
- Apply Master Scale on import multiplies by MASTER_SCALE;
- a file the writer refuses is an error report, no traceback."""
import json
import math
import os
import subprocess
import sys
import time
import warnings

argv = sys.argv[sys.argv.index("--") + 1:]
DATA, PACKAGE, ADDON, PROBE_LIB3DS, PROBE_ASSIMP, OUT = argv[:6]
sys.path[:0] = [PACKAGE, ADDON]

import bpy  # noqa: E402
import numpy as np  # noqa: E402

import io_scene_3ds_lib3dsc  # noqa: E402
import lib3dsc  # noqa: E402
from io_scene_3ds_lib3dsc import export_3ds  # noqa: E402

io_scene_3ds_lib3dsc.register()
warnings.simplefilter("ignore", lib3dsc.ParseWarning)
os.makedirs(OUT, exist_ok=True)
failures = []
current = "built"


def check(cond, what):
    if not cond:
        failures.append(f"{current}: {what}")
        print("FAIL", current, what, flush=True)
    return cond


def clear():
    for coll in (bpy.data.objects, bpy.data.meshes, bpy.data.materials, bpy.data.cameras, bpy.data.lights,
                 bpy.data.actions, bpy.data.images, bpy.data.shape_keys):
        bpy.data.batch_remove(list(coll))


def corners(obj, depsgraph, src=None):
    """Blender's drawn face corners in world space, (M, 3, 3): of the evaluated
    mesh's vertices src (from the export), else of its polygons (triangles)."""
    ev = obj.evaluated_get(depsgraph)
    me = ev.to_mesh()
    co = np.empty(3 * len(me.vertices), np.float32)
    me.vertices.foreach_get("co", co)
    if src is None:
        me.calc_loop_triangles()
        src = np.empty(3 * len(me.loop_triangles), np.int32)
        me.loop_triangles.foreach_get("vertices", src)
        src = src.reshape(-1, 3)
    ev.to_mesh_clear()
    m = np.array(ev.matrix_world)
    return (co.reshape(-1, 3).astype(np.float64) @ m[:3, :3].T + m[:3, 3])[src]


def parts_of(written, stored):
    """Written mesh index -> the stored meshes holding it (the writer's split parts, in order)."""
    out, k = [], 0
    for m in written.meshes:
        got, faces = [], 0
        while faces < len(m.faces) and k < len(stored.meshes):
            got.append(k)
            faces += len(stored.meshes[k].faces)
            k += 1
        out.append(got)
    check(k == len(stored.meshes), f"{len(stored.meshes)} meshes read for {k} written parts")
    return out


def drawn_corners(stored, drawn, k, parts):
    """The file's drawn face corners of the parts at the k-th frame, concatenated."""
    out = []
    for m in parts:
        d = int(np.flatnonzero(drawn.node_mesh == m)[0])
        t = drawn.transform[k, d]
        p = stored.meshes[m].points.astype(np.float64) @ t[:3, :3].T + t[:3, 3]
        f = stored.meshes[m].faces
        out.append(p[f])   # corners as stored (a mirroring drawing rewinds them: positions are compared)
    return np.concatenate(out)


def diagonal(arrays):
    """The diagonal of the bounding box of corner arrays (Blender's, the reference)."""
    p = np.concatenate([a.reshape(-1, 3) for a in arrays])
    return max(float(np.linalg.norm(p.max(axis=0) - p.min(axis=0))), 1e-30)


# ---- the built scene

def key(obj, path, frames_values):
    for f, v in frames_values:
        setattr(obj, path, v)
        obj.keyframe_insert(path, frame=f)


def build_scene():
    clear()
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 0, 12
    img = bpy.data.images.new("brick", 4, 4)
    img.pixels = np.tile([0.8, 0.3, 0.2, 1.0], 16).tolist()
    img.filepath_raw = os.path.join(OUT, "brick.png")
    img.file_format = "PNG"
    img.save()
    brick = bpy.data.materials.new("BrickMaterialWithALongName")
    brick.use_nodes = True
    tree = brick.node_tree
    bsdf = tree.nodes["Principled BSDF"]
    tex = tree.nodes.new("ShaderNodeTexImage")
    tex.image = img
    mapping = tree.nodes.new("ShaderNodeMapping")
    mapping.inputs["Location"].default_value = (0.25, 0.5, 0.0)
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(30.0))
    mapping.inputs["Scale"].default_value = (2.0, 3.0, 1.0)
    uvnode = tree.nodes.new("ShaderNodeTexCoord")
    tree.links.new(uvnode.outputs["UV"], mapping.inputs["Vector"])
    tree.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    red = bpy.data.materials.new("Red")
    red.use_nodes = True
    b = red.node_tree.nodes["Principled BSDF"]
    b.inputs["Base Color"].default_value = (1.0, 0.0, 0.0, 1.0)
    b.inputs["Specular"].default_value = 0.75
    b.inputs["Roughness"].default_value = 0.25
    b.inputs["Alpha"].default_value = 0.5
    red.use_backface_culling = True

    bpy.ops.mesh.primitive_cube_add(size=2.0)
    parent = bpy.context.object
    parent.name = "ParentObjectLongName"
    parent.data.materials.append(brick)
    parent.data.materials.append(red)
    parent.data.polygons[0].material_index = 1
    key(parent, "location", [(0, (0, 0, 0)), (12, (4, -2, 1))])
    key(parent, "rotation_euler", [(0, (0, 0, 0)), (12, (0.3, 0.2, 2.5))])
    key(parent, "scale", [(0, (1, 1, 1)), (12, (1.5, 1.5, 1.5))])
    bpy.ops.mesh.primitive_uv_sphere_add(segments=16, ring_count=8, radius=0.7, location=(3, 0, 0))
    child = bpy.context.object
    child.name = "ParentObjectLongName2"     # the parent's first 10 bytes too
    bpy.ops.object.shade_smooth()
    child.data.materials.append(red)
    child.parent = parent
    key(child, "rotation_euler", [(0, (0, 0, 0)), (6, (0, 0, 4.0)), (12, (1.0, 0, 7.0))])
    bpy.ops.object.empty_add(location=(-3, 1, 0))
    empty = bpy.context.object
    empty.name = "Empty Pivot"
    key(empty, "rotation_euler", [(0, (0, 0, 0)), (12, (0, 1.2, 0))])
    bpy.ops.mesh.primitive_cylinder_add(vertices=10, radius=0.5, depth=1.0, location=(-3, 1, 2))
    cyl = bpy.context.object
    cyl.name = "Cylinder"
    cyl.modifiers.new("bevel", "BEVEL").width = 0.1
    cyl.parent = empty
    cyl.matrix_parent_inverse = np.linalg.inv(np.array(empty.matrix_world)).T.tolist()
    bpy.ops.mesh.primitive_monkey_add(size=1.0, location=(0, 4, 0))
    mirror = bpy.context.object
    mirror.name = "Mirrored"
    mirror.scale = (-1.0, 1.0, 1.0)
    mirror.data.materials.append(red)
    mirror.hide_set(True)    # OBJ_HIDDEN: drawn all the same
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=259, y_subdivisions=259, size=8.0, location=(0, 0, -3))
    grid = bpy.context.object
    grid.name = "BigGrid"
    grid.data.materials.append(brick)
    bpy.ops.object.camera_add(location=(0, -12, 3), rotation=(1.3, 0.0, 0.0))
    cam = bpy.context.object
    cam.name = "Camera Long Name"
    key(cam, "location", [(0, (0, -12, 3)), (12, (6, -10, 5))])
    key(cam, "rotation_euler", [(0, (1.3, 0.0, 0.0)), (12, (1.1, 0.3, 0.6))])
    key(cam.data, "lens", [(0, 35.0), (12, 50.0)])
    bpy.ops.object.light_add(type="POINT", location=(4, 4, 6))
    omni = bpy.context.object
    omni.name = "Omni"
    omni.data.energy = 500.0
    key(omni.data, "color", [(0, (1.0, 0.5, 0.25)), (12, (0.2, 0.4, 1.0))])
    bpy.ops.object.light_add(type="SPOT", location=(-4, -4, 6), rotation=(0.6, 0.0, -0.8))
    spot = bpy.context.object
    spot.name = "Spot"
    spot.data.spot_blend = 0.2
    key(spot.data, "spot_size", [(0, math.radians(40.0)), (12, math.radians(70.0))])
    key(spot, "location", [(0, (-4, -4, 6)), (12, (-2, -5, 7))])
    scene.frame_set(0)
    return [parent, child, cyl, mirror, grid], empty, cam, [omni, spot]


def check_built():
    meshes, empty, cam, lights = build_scene()
    scene = bpy.context.scene
    frames = list(range(scene.frame_start, scene.frame_end + 1))
    grid = next(o for o in meshes if o.name == "BigGrid")
    check(len(grid.data.vertices) > 65535, f"the grid has {len(grid.data.vertices)} vertices")
    path = os.path.join(OUT, "built.3ds")
    t = time.time()
    written, info = export_3ds.save(bpy.context, path)   # the operator's function (the data files use the operator)
    print(f"exported {os.path.getsize(path)} bytes in {time.time() - t:.2f} s", flush=True)
    stored = lib3dsc.read(path, placement="as_stored")
    kf = lib3dsc.Keyframer(stored)
    parts = parts_of(written, stored)
    names = [m.name.encode() for m in stored.meshes]
    check(all(len(n) <= 10 for n in names) and len(set(names)) == len(names), f"mesh names {names}")
    check(len(parts[[i.object for i in info].index("BigGrid")]) >= 2, "the grid is not split")
    check(len(stored.materials) == 2 and len(stored.cameras) == 1 and len(stored.lights) == 2, "counts")
    check(tuple(stored.frames) == (0, 12), f"segment {stored.frames}")
    check([m.hidden for m in stored.meshes] == [m.name == "Mirrored" for m in stored.meshes], "OBJ_HIDDEN")
    # the hierarchy as written, by node id (a split mesh's node is written once
    # per part: the first part keeps the id; names are the writer's)
    ids = {n.instance or n.name: n.id for n in written.nodes}
    stored_parent = {r.id: r.parent for r in stored.nodes}
    parent_of = {w.instance or w.name: stored_parent.get(w.id) for w in written.nodes}
    check(parent_of.get("ParentObjectLongName2") == ids["ParentObjectLongName"] and
          parent_of.get("Cylinder") == ids["Empty Pivot"] and parent_of.get("ParentObjectLongName") == -1,
          f"hierarchy: {parent_of}")
    drawn = kf.drawn(frames)
    cams, lts = kf.views(frames)
    want, views = sample_blender(info, frames)
    worst = 0.0
    for k, f in enumerate(frames):
        tol = 1e-5 * diagonal(want[f].values())
        for i, p in zip(info, parts):
            dev = float(np.abs(drawn_corners(stored, drawn, k, p) - want[f][i.object]).max())
            worst = max(worst, dev / tol * 1e-5)
            check(dev <= tol, f"{i.object} at frame {f}: {dev:.3g} off (tolerance {tol:.3g})")
        mw, (angle_x,) = views[f][cam.name]
        check(np.abs(cams.position[k, 0] - mw[:3, 3]).max() <= tol, f"camera position at {f}")
        check(np.abs(cams.frame[k, 0, :3, :3] - mw[:3, :3]).max() <= 1e-5, f"camera frame at {f}")
        check(abs(cams.fov[k, 0] - math.degrees(angle_x)) <= 1e-4, f"camera FOV at {f}")
        for li, lo in enumerate(lights):
            mw, (r, g, b, energy, size, blend) = views[f][lo.name]
            check(np.abs(lts.position[k, li] - mw[:3, 3]).max() <= tol, f"{lo.name} position at {f}")
            check(np.abs(lts.color[k, li] - (r, g, b)).max() <= 1e-6, f"{lo.name} colour at {f}")
            if lo.data.type == "SPOT":
                check(np.abs(lts.frame[k, li, :3, 2] - mw[:3, 2]).max() <= 1e-5, f"spot direction at {f}")
                check(abs(lts.falloff[k, li] - math.degrees(size)) <= 1e-4, f"spot falloff at {f}")
                check(abs(lts.hotspot[k, li] - math.degrees(size) * (1 - blend)) <= 1e-4, f"spot hotspot at {f}")
    print(f"built scene: {len(frames)} frames, {len(stored.meshes)} meshes read, worst {worst:.3g} of the diagonal",
          flush=True)
    check_peers(path, stored)
    check_reimport(path, stored, written, info, parts, frames, materials_of(), want, views)


def materials_of():
    out = {}
    for bm in bpy.data.materials:
        b = bm.node_tree.nodes["Principled BSDF"]
        mapping = next((n for n in bm.node_tree.nodes if n.type == "MAPPING"), None)
        image = next((n.image for n in bm.node_tree.nodes if n.type == "TEX_IMAGE"), None)
        out[bm.name] = dict(
            base=tuple(b.inputs["Base Color"].default_value[:3]) if not b.inputs["Base Color"].is_linked else None,
            specular=b.inputs["Specular"].default_value, roughness=b.inputs["Roughness"].default_value,
            alpha=b.inputs["Alpha"].default_value, culling=bm.use_backface_culling,
            image=os.path.basename(image.filepath) if image else None,
            mapping=None if mapping is None else [tuple(mapping.inputs[k].default_value)
                                                  for k in ("Location", "Rotation", "Scale")])
    return out


def check_peers(path, stored):
    a = json.loads(subprocess.run([PROBE_LIB3DS, path], check=True, capture_output=True, text=True).stdout)
    b = json.loads(subprocess.run([PROBE_ASSIMP, path], check=True, capture_output=True, text=True).stdout)
    check(sorted((m["name"], m["vertices"], m["faces"]) for m in a["meshes"]) ==
          sorted((m.name, len(m.points), len(m.faces)) for m in stored.meshes), "lib3ds meshes")
    check(len(a["materials"]) == len(stored.materials), "lib3ds materials")
    check(len(a["cameras"]) == len(stored.cameras) and len(a["lights"]) == len(stored.lights), "lib3ds views")
    check(len(a["nodes"]) == len(stored.nodes), f"lib3ds nodes {len(a['nodes'])} of {len(stored.nodes)}")
    keys = {n.id: {t.chunk_id: len(t.frames) for t in n.tracks} for n in stored.nodes}
    for n in a["nodes"]:
        k = keys.get(n["id"], {})
        if n["type"] == 2:   # LIB3DS_OBJECT_NODE
            check((n["pos_keys"], n["rot_keys"]) == (k.get(lib3dsc.POSITION_TRACK), k.get(lib3dsc.ROTATION_TRACK)),
                  f"lib3ds keys of {n['name']}")
        elif n["type"] in (3, 4):   # camera, target
            check(n["pos_keys"] == k.get(lib3dsc.POSITION_TRACK), f"lib3ds keys of camera {n['name']}")
    check(sum(m["faces"] for m in b["meshes"]) == sum(len(m.faces) for m in stored.meshes), "assimp faces")
    check(len(b["materials"]) >= len(stored.materials), "assimp materials")
    check(len(b["cameras"]) == len(stored.cameras) and len(b["lights"]) == len(stored.lights), "assimp views")
    channels = {c["node"]: (c["pos_keys"], c["rot_keys"], c["scl_keys"]) for c in b["channels"]}
    for n in stored.nodes:
        counts = tuple(len(t.frames) for t in sorted(n.tracks, key=lambda t: t.chunk_id) if t.chunk_id in
                       (lib3dsc.POSITION_TRACK, lib3dsc.ROTATION_TRACK, lib3dsc.SCALE_TRACK))
        if n.chunk_id == lib3dsc.OBJECT_NODE and max(counts) > 1:   # assimp animates the nodes that move
            name = n.instance if n.name == "$$$DUMMY" else n.name
            check(channels.get(name) == counts, f"assimp keys of {name}: {channels.get(name)} for {counts}")
    print(f"peers: lib3ds {len(a['meshes'])} meshes, {len(a['nodes'])} nodes; assimp {len(b['meshes'])} meshes, "
          f"{len(b['channels'])} channels", flush=True)


def reimported_meshes(d0):
    """Stored mesh index -> the imported object drawing it (by node, or as stored)."""
    out = {int(o["lib3dsc_mesh"]): o for o in bpy.data.objects if "lib3dsc_mesh" in o}
    out.update({int(d0.node_mesh[d]): o for o in bpy.data.objects if "lib3dsc_node" in o and o.type == "MESH"
                for d in np.flatnonzero(d0.node == o["lib3dsc_node"])})
    return out


def reimport(path, stored, written, info, parts, frames, want, views):
    """File > Import of the exported file: the same drawn corners (want), cameras and
    lights (views) at every frame.  Returns the worst deviation / diagonal."""
    clear()
    check(bpy.ops.import_scene.lib3dsc_3ds(filepath=path) == {"FINISHED"}, "re-import did not finish")
    scene = bpy.context.scene
    kf = lib3dsc.Keyframer(stored)
    d0 = kf.drawn(frames[0])
    by_mesh = reimported_meshes(d0)
    check(scene.frame_start == frames[0] and scene.frame_end == frames[-1], "re-imported segment")
    # by index: the written names are the writer's (10 bytes)
    again = {written.cameras[o["lib3dsc_camera"]].name: o for o in bpy.data.objects if "lib3dsc_camera" in o}
    again.update({written.lights[o["lib3dsc_light"]].name: o for o in bpy.data.objects if "lib3dsc_light" in o})
    worst = 0.0
    for f in frames:
        scene.frame_set(f)
        dg = bpy.context.evaluated_depsgraph_get()
        tol = 1e-5 * diagonal(want[f].values())
        for i, p in zip(info, parts):
            got = np.concatenate([corners(by_mesh[m], dg) for m in p])
            dev = float(np.abs(got - want[f][i.object]).max()) if got.shape == want[f][i.object].shape else math.inf
            worst = max(worst, dev / tol * 1e-5)
            check(dev <= tol, f"re-imported {i.object} at frame {f}: {dev:.3g} off")
        now = view_state(dg)
        for name, (m, extra) in views[f].items():
            o = again.get(name)
            if not check(o is not None, f"no re-imported {name}"):
                continue
            mw, got_extra = now[o.name]
            axes = slice(0, 3) if o.type == "CAMERA" else slice(2, 3)   # a 3DS spot has no roll: its direction
            check(np.abs(mw[:3, 3] - m[:3, 3]).max() <= tol and np.abs(mw[:3, axes] - m[:3, axes]).max() <= 1e-5,
                  f"re-imported {name} at frame {f}")
            check(np.abs(got_extra - extra).max() <= 1e-5, f"re-imported {name}'s field of view, colour or cone "
                  f"at frame {f}: {got_extra} for {extra}")
    return worst


def check_reimport(path, stored, written, info, parts, frames, snapshot, want, views):
    """reimport, and the same materials (snapshot)."""
    worst = reimport(path, stored, written, info, parts, frames, want, views)
    print(f"re-imported: worst {worst:.3g} of the diagonal", flush=True)
    got = materials_of()
    # the file's material names are the writer's (names.hpp: 16 bytes, "~2" where taken)
    as_written = {w.name: s.name for w, s in zip(written.materials, stored.materials)}
    check(all(len(s.name.encode()) <= 16 for s in stored.materials), "material names within 16 bytes")
    for name, w in snapshot.items():
        g = got.get(as_written.get(name, name))
        if not check(g is not None, f"no re-imported material {name} in {sorted(got)}"):
            continue
        for k, v in w.items():
            ok = g[k] == v if not isinstance(v, (float, tuple, list)) else np.allclose(
                np.asarray(g[k], float), np.asarray(v, float), atol=2e-3)
            check(ok, f"material {name} {k}: {g[k]} for {v}")


# ---- data files: import, export, import

def sample_blender(info, frames):
    """At each frame: the exported meshes' corners (by the export's src) and view_state."""
    scene, want, views = bpy.context.scene, {}, {}
    for f in frames:
        scene.frame_set(f)
        dg = bpy.context.evaluated_depsgraph_get()
        want[f] = {i.object: corners(bpy.data.objects[i.object], dg, i.src) for i in info}
        views[f] = view_state(dg)
    return want, views


def view_state(dg):
    """Cameras' and lights' world matrices (axes unit), field of view, colour, energy and cone."""
    out = {}
    for o in bpy.data.objects:
        if o.type in ("CAMERA", "LIGHT"):
            ev = o.evaluated_get(dg)
            m = np.array(ev.matrix_world)
            m[:3, :3] /= np.linalg.norm(m[:3, :3], axis=0)
            d = ev.data
            extra = [d.angle_x] if o.type == "CAMERA" else list(d.color) + [d.energy, getattr(d, "spot_size", 0.0),
                                                                           getattr(d, "spot_blend", 0.0)]
            out[o.name] = (m, np.array(extra))
    return out


def check_data_file(rel):
    global current
    current = rel
    clear()
    src = os.path.join(DATA, rel)
    check(bpy.ops.import_scene.lib3dsc_3ds(filepath=src) == {"FINISHED"}, "import did not finish")
    scene = bpy.context.scene
    frames = list(range(scene.frame_start, scene.frame_end + 1))
    path = os.path.join(OUT, os.path.basename(rel))
    check(bpy.ops.export_scene.lib3dsc_3ds(filepath=path) == {"FINISHED"}, "export did not finish")
    written, info = export_3ds.build(bpy.context)
    want, views = sample_blender(info, frames)
    stored = lib3dsc.read(path, placement="as_stored")
    parts = parts_of(written, stored)
    worst = reimport(path, stored, written, info, parts, frames, want, views)
    print(f"{rel}: {len(frames)} frames, {len(info)} meshes, worst {worst:.3g} of the diagonal", flush=True)


def check_master_scale():
    """Apply Master Scale: every drawn vertex times the file's MASTER_SCALE, at the
    segment's start and end (a copy of a data file with its MASTER_SCALE set to
    2.5: no file of data/ has another than 1)."""
    global current
    current = MASTER_SCALE_FILE
    data = bytearray(open(os.path.join(DATA, MASTER_SCALE_FILE), "rb").read())
    chunk = next(c for c in lib3dsc.iter_chunks(bytes(data)) if c["name"] == "MASTER_SCALE")
    data[chunk["offset"] + 6:chunk["offset"] + 10] = np.float32(2.5).tobytes()   # after the 6-byte header
    path = os.path.join(OUT, "master_scale.3ds")
    open(path, "wb").write(bytes(data))
    check(lib3dsc.read(path, placement="as_stored").master_scale == 2.5, "MASTER_SCALE not 2.5 in the copy")
    got = []
    for use in (False, True):
        clear()
        check(bpy.ops.import_scene.lib3dsc_3ds(filepath=path, use_master_scale=use) == {"FINISHED"}, "import")
        scene, at = bpy.context.scene, []
        for f in (scene.frame_start, scene.frame_end):
            scene.frame_set(f)
            dg = bpy.context.evaluated_depsgraph_get()
            at += [corners(o, dg).reshape(-1, 3) for o in sorted(
                (o for o in bpy.data.objects if o.type == "MESH"), key=lambda o: o.name)]
        got.append(np.concatenate(at))
    dev = float(np.abs(got[1] - 2.5 * got[0]).max())
    check(len(got[0]) > 0 and dev <= 1e-5 * 2.5 * float(np.abs(got[0]).max()), f"master scale: {dev:.3g} off")
    print(f"{MASTER_SCALE_FILE} with MASTER_SCALE 2.5: applied within {dev:.3g}", flush=True)


def check_options():
    """Selection Only (a cylinder whose parent empty is left out, and the omni light),
    Scale 2 with -Z forward and Y up (Blender's (x, y, z) written as 2 (x, z, -y)),
    Apply Modifiers off (the cylinder without its bevel), Animation off (the current
    frame alone): where lib3dsc draws it."""
    global current
    current = "options"
    meshes, empty, cam, lights = build_scene()
    cyl, omni = bpy.data.objects["Cylinder"], bpy.data.objects["Omni"]
    for o in bpy.data.objects:
        o.select_set(o in (cyl, omni))
    scene = bpy.context.scene
    scene.frame_set(6)
    path = os.path.join(OUT, "options.3ds")
    written, info = export_3ds.save(bpy.context, path, use_selection=True, global_scale=2.0, axis_forward="-Z",
                                    axis_up="Y", use_mesh_modifiers=False, use_animation=False)
    stored = lib3dsc.read(path, placement="as_stored")
    check([m.name for m in stored.meshes] == ["Cylinder"] and len(stored.lights) == 1 and not stored.cameras,
          f"selection: {[m.name for m in stored.meshes]}, {len(stored.lights)} lights, {len(stored.cameras)} cameras")
    check(tuple(stored.frames) == (6, 6) and all(len(t.frames) == 1 for n in stored.nodes for t in n.tracks),
          f"animation off: segment {stored.frames}")
    cyl.data.calc_loop_triangles()
    check(len(stored.meshes[0].faces) == len(cyl.data.loop_triangles), "modifiers off: the cylinder's own faces")
    kf = lib3dsc.Keyframer(stored)
    drawn = kf.drawn(6)
    co = np.array([v.co for v in cyl.data.vertices]) @ np.array(cyl.matrix_world)[:3, :3].T + \
        np.array(cyl.matrix_world)[:3, 3]
    want = 2.0 * co[:, [0, 2, 1]] * (1, 1, -1)
    got = drawn_corners(stored, drawn, 0, [0])
    dev = float(np.abs(got - want[info[0].src]).max())
    check(dev <= 1e-5 * diagonal([want]), f"scale and axes: {dev:.3g} off")
    _, lts = kf.views(6)
    p = np.array(omni.matrix_world)[:3, 3]
    check(np.abs(lts.position[0, 0] - 2.0 * p[[0, 2, 1]] * (1, 1, -1)).max() <= 1e-5, "the light's position")
    print(f"options: {dev:.3g} off", flush=True)


def check_smoothing():
    """Shading splits where Blender's does: a cube with auto smooth at 30 degrees is
    24 vertices in smoothing group 1 whose normals (the scene layer's) are Blender's
    split normals; a flat cube is in no group, its vertices shared but at UV seams."""
    global current
    current = "smoothing"
    clear()
    bpy.ops.mesh.primitive_cube_add(size=2.0)
    smooth = bpy.context.object
    smooth.name = "Smooth"
    bpy.ops.object.shade_smooth()
    smooth.data.use_auto_smooth = True
    smooth.data.auto_smooth_angle = math.radians(30.0)
    bpy.ops.mesh.primitive_cube_add(size=2.0, location=(4, 0, 0))
    bpy.context.object.name = "Flat"
    path = os.path.join(OUT, "smoothing.3ds")
    written, info = export_3ds.save(bpy.context, path)
    stored = lib3dsc.read(path, placement="as_stored")
    by = {i.object: stored.meshes[k] for k, i in enumerate(info)}
    m = by["Smooth"]
    check(len(m.points) == 24 and (m.smoothing == 1).all(), f"smooth cube: {len(m.points)} vertices, "
          f"groups {sorted(set(m.smoothing.tolist()))}")
    sn = lib3dsc.smooth_normals(m)
    me = smooth.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh()
    me.calc_normals_split()
    me.calc_loop_triangles()
    blender = np.empty(9 * len(me.loop_triangles), np.float32)
    me.loop_triangles.foreach_get("split_normals", blender)
    smooth.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh_clear()
    dev = float(np.abs(sn.normals[sn.corners] - blender.reshape(-1, 3, 3)).max())
    check(dev <= 1e-5, f"smooth cube's normals {dev:.3g} off Blender's split normals")
    f = by["Flat"]
    check(len(f.points) == 14 and (f.smoothing == 0).all(), f"flat cube: {len(f.points)} vertices, "
          f"groups {sorted(set(f.smoothing.tolist()))}")
    print(f"smoothing: normals within {dev:.3g}", flush=True)


def check_refusal():
    """The current frame before 0 written alone (Blender's frame range cannot
    start there), and a folder that does not exist: a
    message in the report list, no traceback."""
    global current
    current = "refusal"
    clear()
    bpy.ops.mesh.primitive_cube_add()
    bpy.context.preferences.edit.use_negative_frames = True

    class Op:
        def __init__(self):
            self.reports = []

        def report(self, level, msg):
            self.reports.append((level, msg))
    for frame, path, words in ((-5, os.path.join(OUT, "refused.3ds"), "start at 0"),
                               (0, os.path.join(OUT, "no such folder", "x.3ds"), "No such file")):
        bpy.context.scene.frame_current = frame
        op = Op()
        r = export_3ds.save_operator(op, bpy.context, path, use_animation=False)
        check(r == {"CANCELLED"} and op.reports and op.reports[0][0] == {"ERROR"} and words in op.reports[0][1],
              f"refusal reports {op.reports}")


DATA_FILES = ("secondreality/3DS/UUSALKU.3DS", "secondreality/3DS/PASKA2.3DS")
MASTER_SCALE_FILE = "secondreality/3DS/PASKA2.3DS"

t0 = time.time()
for step in [check_built] + [lambda rel=rel: check_data_file(rel) for rel in DATA_FILES] + [
        check_master_scale, check_options, check_smoothing, check_refusal]:
    t = time.time()
    step()
    print(f"  ({time.time() - t:.1f} s)", flush=True)
print(f"export tests: {time.time() - t0:.1f} s, {len(failures)} failures", flush=True)
if failures:
    print("\n".join(failures))
    sys.exit(1)
