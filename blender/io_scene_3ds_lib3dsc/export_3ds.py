# SPDX-License-Identifier: BSD-3-Clause
"""A lib3dsc Scene from Blender data, written by the package's scene writer
(which splits meshes over 65535 and makes names unique within 10 bytes).
The 3D Studio rules this needs (mesh_local's mirror, the FOV rule, the camera
frame before roll) are asked of the package's Keyframer; this module only
reads Blender's evaluated data.

Placement: each mesh is stored at the first frame written, in world space
(MESH_MATRIX the object's world matrix there); every exported object gets a
keyframer node whose world matrix, times the scene layer's mesh_local, takes
the stored vertices to Blender's evaluated world vertices at each frame.

Animation: sampled, one key per integer frame for every track that changes
(position, rotation, scale; a camera's FOV and roll, a light's colour,
hotspot and falloff), default TCB and no ease, so the spline passes through
each sampled value at its frame.  Rotation keys are deltas from the previous
key as the reader rebuilds it, so float32 rounding does not accumulate."""
import math
import os
from types import SimpleNamespace

import bpy
import numpy as np

import lib3dsc

from .import_3ds import LIGHT_WATTS, decompose

POS, ROT, SCL, FOV, ROLL, COLOR, HOT, FALL = (lib3dsc.POSITION_TRACK, lib3dsc.ROTATION_TRACK, lib3dsc.SCALE_TRACK,
                                              lib3dsc.FOV_TRACK, lib3dsc.ROLL_TRACK, lib3dsc.COLOR_TRACK,
                                              lib3dsc.HOTSPOT_TRACK, lib3dsc.FALLOFF_TRACK)
OBJECT_NODE, CAMERA_NODE, CAMERA_TARGET, OMNI_NODE, SPOT_NODE, SPOT_TARGET = (
    lib3dsc.OBJECT_NODE, lib3dsc.CAMERA_NODE, lib3dsc.CAMERA_TARGET_NODE, lib3dsc.LIGHT_NODE,
    lib3dsc.SPOTLIGHT_NODE, lib3dsc.LIGHT_TARGET_NODE)
VIEW_DISTANCE = 10.0    # Blender units to the target written for a spot (a camera: its focus distance)
GEOMETRY = {"MESH", "CURVE", "SURFACE", "FONT", "META"}


# ---- the package's classes (their defaults: default TCB, no ease, pivot 0)

def _track(chunk_id, frames, values):
    return lib3dsc.Track(chunk_id=chunk_id, frames=np.asarray(frames, np.uint32),
                         values=np.asarray(values, np.float32).reshape(len(frames), -1))


def _node(chunk_id, node_id, name, parent=-1, instance="", tracks=()):
    return lib3dsc.Node(chunk_id=chunk_id, id=node_id, parent=parent, name=name, instance=instance,
                        tracks=list(tracks))


def _scene(meshes=(), materials=(), cameras=(), lights=(), nodes=(), frames=(0, 0)):
    return lib3dsc.Scene(meshes=list(meshes), materials=list(materials), cameras=list(cameras), lights=list(lights),
                         nodes=list(nodes), frames=tuple(frames))


def _steps(frames, values):
    """One key when every sample is the same, else one per frame."""
    values = np.asarray(values, dtype=np.float32)
    flat = values.reshape(len(values), -1)
    if np.all(flat == flat[0]):
        return frames[:1], values[:1]
    return frames, values


def _trs(pos, quat, scale):
    w, x, y, z = quat
    r = np.array(((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
                  (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
                  (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y))))
    m = np.eye(4)
    m[:3, :3] = r * np.asarray(scale, np.float64)[None, :]
    m[:3, 3] = pos
    return m


def object_tracks(frames, local):
    """(F, 4, 4) local matrices -> position, rotation and scale tracks, and the
    (F, 4, 4) local matrices those tracks give at the frames (float32 values)."""
    loc, quat, scale = decompose(local)
    fp, vp = _steps(frames, loc)
    fs, vs = _steps(frames, scale)
    qf = quat.astype(np.float32)
    fr = frames[:1] if np.all(qf == qf[0]) else frames
    vr, rq = lib3dsc.rotation_keys(quat[:len(fr)])   # the scene layer's conversion
    tracks = [_track(POS, fp, vp), _track(ROT, fr, vr), _track(SCL, fs, vs)]
    pick = (lambda v: np.broadcast_to(v, (len(frames),) + v.shape[1:]) if len(v) == 1 else v)
    p, r, s = pick(vp.astype(np.float64)), pick(rq), pick(vs.astype(np.float64))
    made = np.array([_trs(p[k], r[k], s[k]) for k in range(len(frames))])
    return tracks, made


# ---- meshes

def mesh_arrays(me, obj, material_index):
    """Triangles of an (evaluated) Blender mesh as 3DS arrays in its object space:
    a vertex per distinct (vertex, UV, split normal of a smooth face) corner, so
    shading splits where Blender's does; smooth faces in smoothing group 1, flat
    ones in none.  Returns the arrays and each corner's Blender vertex (M, 3)."""
    me.calc_loop_triangles()
    nt = len(me.loop_triangles)
    if nt == 0:
        return None
    split = me.has_custom_normals or me.use_auto_smooth   # else smooth faces smooth across every edge
    if split:
        me.calc_normals_split()
    tri_loops = np.empty(3 * nt, np.int32)
    me.loop_triangles.foreach_get("loops", tri_loops)
    tri_poly = np.empty(nt, np.int32)
    me.loop_triangles.foreach_get("polygon_index", tri_poly)
    loop_vert = np.empty(len(me.loops), np.int32)
    me.loops.foreach_get("vertex_index", loop_vert)
    co = np.empty(3 * len(me.vertices), np.float32)
    me.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    smooth = np.empty(len(me.polygons), bool)
    me.polygons.foreach_get("use_smooth", smooth)
    mat_idx = np.empty(len(me.polygons), np.int32)
    me.polygons.foreach_get("material_index", mat_idx)
    corner_vert = loop_vert[tri_loops]
    columns = [corner_vert.astype(np.float64)[:, None]]
    uv = None
    if me.uv_layers.active is not None:
        luv = np.empty(2 * len(me.loops), np.float32)
        me.uv_layers.active.data.foreach_get("uv", luv)
        uv = luv.reshape(-1, 2)[tri_loops]
        columns.append(uv.astype(np.float64))
    if split:
        lnor = np.empty(3 * len(me.loops), np.float32)
        me.loops.foreach_get("normal", lnor)
        nor = np.round(lnor.reshape(-1, 3)[tri_loops].astype(np.float64), 4)
        nor[~np.repeat(smooth[tri_poly], 3)] = 0.0   # flat faces: group 0, their normals are the face's
        columns.append(nor)
    key = np.ascontiguousarray(np.hstack(columns))
    _, first, inverse = np.unique(key.view(np.dtype((np.void, key.dtype.itemsize * key.shape[1]))).ravel(),
                                  return_index=True, return_inverse=True)
    faces = inverse.reshape(-1, 3).astype(np.uint32)
    src = corner_vert.reshape(-1, 3)
    slots = obj.material_slots
    slot_mat = [material_index(slots[i].material) if i < len(slots) else -1 for i in range(max(len(slots), 1))]
    fm = np.array([slot_mat[i] if i < len(slot_mat) else -1 for i in range(mat_idx.max(initial=0) + 1)],
                  np.int32)[mat_idx[tri_poly]]
    return SimpleNamespace(points=co[corner_vert[first]].astype(np.float64), faces=faces,
                           uv=None if uv is None else np.ascontiguousarray(uv[first], np.float32),
                           face_material=fm, smoothing=smooth[tri_poly].astype(np.uint32), src=src)


# ---- materials

def _linked(socket):
    return socket.links[0].from_node if socket.is_linked else None


def _texture_map(bsdf_input):
    """texture1 map from an Image Texture node feeding Base Color (or a Mix
    node's second colour: its factor the amount), with a Mapping node's
    offset, rotation and scale (3DS's T(offset) R(rotation) S(scale) is the
    Mapping node's Point type)."""
    node, amount = _linked(bsdf_input), 1.0
    if node is not None and node.type == "MIX_RGB":
        amount = float(node.inputs["Fac"].default_value)
        node = _linked(node.inputs["Color2"])
    if node is None or node.type != "TEX_IMAGE" or node.image is None:
        return None
    path = node.image.filepath_raw or node.image.filepath or node.image.name
    u_off = v_off = rot = 0.0
    u_sc = v_sc = 1.0
    mapping = _linked(node.inputs["Vector"])
    if mapping is not None and mapping.type == "MAPPING":
        loc, r, sc = (mapping.inputs[k].default_value for k in ("Location", "Rotation", "Scale"))
        u_off, v_off, rot, u_sc, v_sc = loc[0], loc[1], math.degrees(r[2]), sc[0], sc[1]
    return lib3dsc.Map(kind="texture1", file_name=os.path.basename(bpy.path.abspath(path)), amount=amount,
                       u_scale=u_sc, v_scale=v_sc, u_offset=u_off, v_offset=v_off, rotation=rot)


def make_material(bm):
    """Principled BSDF (or the viewport values without nodes) as a 3DS material:
    Base Color as diffuse (and ambient), Specular as shininess strength,
    1 - Roughness as shininess, 1 - Alpha as transparency, Emission Strength as
    self-illumination, backface culling off as two-sided."""
    diffuse, alpha, tex = tuple(bm.diffuse_color[:3]), bm.diffuse_color[3], None
    spec, rough, emit = bm.specular_intensity, bm.roughness, 0.0
    bsdf = next((n for n in bm.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None) if bm.use_nodes else None
    if bsdf is not None:
        base = bsdf.inputs["Base Color"]
        tex, feed = _texture_map(base), _linked(base)
        if feed is None:
            diffuse = tuple(base.default_value[:3])
        elif feed.type == "MIX_RGB":
            diffuse = tuple(feed.inputs["Color1"].default_value[:3])
        spec, rough = bsdf.inputs["Specular"].default_value, bsdf.inputs["Roughness"].default_value
        alpha, emit = bsdf.inputs["Alpha"].default_value, bsdf.inputs["Emission Strength"].default_value
    clamp = (lambda x: min(max(float(x), 0.0), 1.0))
    return lib3dsc.Material(name=bm.name, ambient=diffuse, diffuse=diffuse, specular=(1.0, 1.0, 1.0),
                            shininess=clamp(1.0 - rough), shininess_strength=clamp(spec),
                            transparency=clamp(1.0 - alpha), self_illum=clamp(emit),
                            two_sided=not bm.use_backface_culling, maps=[tex] if tex else [])


# ---- the scene

def global_matrix(global_scale, axis_forward, axis_up):
    from bpy_extras.io_utils import axis_conversion
    conv = axis_conversion(to_forward=axis_forward, to_up=axis_up).to_4x4()
    return np.array(conv, dtype=np.float64) @ np.diag([global_scale, global_scale, global_scale, 1.0])


def _unit_frames(mats):
    out = mats.copy()
    out[:, :3, :3] /= np.linalg.norm(out[:, :3, :3], axis=1)[:, None, :]
    return out


def _depth(obj):
    d, p = 0, obj.parent
    while p is not None:
        d, p = d + 1, p.parent
    return d


def _object_parent(obj, kept):
    p = obj.parent
    while p is not None and p not in kept:
        p = p.parent
    return p


def build(context, *, use_selection=False, global_scale=1.0, axis_forward="Y", axis_up="Z",
          use_mesh_modifiers=True, use_animation=True, report=None):
    """The Scene to write and, per mesh written, `src` (each face corner's Blender
    vertex) and `object` (its Blender object's name).  report(level, message)."""
    report = report or (lambda level, msg: print(f"{level}: {msg}"))
    bscene = context.scene
    objects = [o for o in context.view_layer.objects if not use_selection or o.select_get()]
    frames = list(range(bscene.frame_start, bscene.frame_end + 1)) if use_animation else [bscene.frame_current]
    if frames[0] < 0:
        raise lib3dsc.Error(f"frame {frames[0]}: 3D Studio frames start at 0")
    C = global_matrix(global_scale, axis_forward, axis_up)
    depsgraph = context.evaluated_depsgraph_get()
    frame_was = bscene.frame_current

    # Every object's world matrix, and cameras' and lights' animated data, at each frame.
    world = {o.name: np.empty((len(frames), 4, 4)) for o in objects}
    lens = {o.name: np.empty(len(frames)) for o in objects if o.type == "CAMERA"}
    light_data = {o.name: np.empty((len(frames), 5)) for o in objects if o.type == "LIGHT"}
    for k, f in enumerate(frames):
        bscene.frame_set(f)
        for o in objects:
            ev = o.evaluated_get(depsgraph)
            world[o.name][k] = C @ np.array(ev.matrix_world)
            if o.name in lens:
                lens[o.name][k] = ev.data.angle_x
            elif o.name in light_data:
                d = ev.data
                light_data[o.name][k] = (*d.color, getattr(d, "spot_size", 0.0), getattr(d, "spot_blend", 0.0))
    bscene.frame_set(frames[0])   # the meshes as at the first frame written

    materials, mat_index = [], {}

    def material_index(bm):
        if bm is None:
            return -1
        if bm.name not in mat_index:
            mat_index[bm.name] = len(materials)
            materials.append(make_material(bm))
        return mat_index[bm.name]

    meshes, mesh_info, drawn = [], [], {}    # drawn: object name -> (mesh index, its object-space points)
    for o in objects:
        if o.type not in GEOMETRY:
            continue
        ev = o.evaluated_get(depsgraph) if use_mesh_modifiers else o
        try:
            me = ev.to_mesh()
        except RuntimeError:
            me = None
        if me is None:
            continue
        try:
            arrays = mesh_arrays(me, o, material_index)
        finally:
            ev.to_mesh_clear()
        if arrays is None:
            continue
        w0 = world[o.name][0]
        if abs(np.linalg.det(w0[:3, :3])) < 1e-30:
            report("WARNING", f"'{o.name}' has no volume at frame {frames[0]} (zero scale): not written")
            continue
        matrix = w0.astype(np.float32).astype(np.float64)   # MESH_MATRIX as stored
        faces = arrays.faces if np.linalg.det(w0[:3, :3]) > 0 else arrays.faces[:, ::-1]   # outward in world
        src = arrays.src if np.linalg.det(w0[:3, :3]) > 0 else arrays.src[:, ::-1]
        drawn[o.name] = len(meshes)
        meshes.append(lib3dsc.Mesh(name=o.name, points=np.zeros((len(arrays.points), 3), np.float32),
                                   faces=np.ascontiguousarray(faces), uv=arrays.uv,
                                   face_material=arrays.face_material, smoothing=arrays.smoothing, matrix=matrix,
                                   hidden=o.hide_get()))   # OBJ_HIDDEN: hidden in the viewport
        mesh_info.append(SimpleNamespace(object=o.name, src=np.ascontiguousarray(src), local=arrays.points, w0=w0))

    # The scene layer's mesh_local for each mesh matrix (the mirror rule is its).
    kf0 = lib3dsc.Keyframer(_scene(meshes=meshes, frames=(frames[0], frames[-1])))
    for m, info in enumerate(mesh_info):
        L = kf0.mesh_local(m)
        # stored = world at the first frame; the node then needs world(t) inv(L w0)
        pts = info.local @ info.w0[:3, :3].T + info.w0[:3, 3]
        meshes[m].points = np.ascontiguousarray(pts, np.float32)
        info.node_world = world[info.object] @ np.linalg.inv(L @ info.w0)[None]

    # Object nodes: meshes and empties, parents first.
    kept = [o for o in objects if o.name in drawn or o.type == "EMPTY"]
    kept_set = set(kept)
    order = sorted(kept, key=_depth)   # stable: parents before their children
    nodes, realised, node_of = [], {}, {}
    for o in order:
        parent = _object_parent(o, kept_set)
        target = mesh_info[drawn[o.name]].node_world if o.name in drawn else world[o.name]
        # a parent scaled to nothing at some frame cannot carry its child: world keys then
        if parent is not None and np.any(np.abs(np.linalg.det(realised[parent.name][:, :3, :3])) < 1e-30):
            report("WARNING", f"'{o.name}': its parent '{parent.name}' scales to zero, keyed in world space")
            parent = None
        local = target if parent is None else np.linalg.inv(realised[parent.name]) @ target
        tracks, made = object_tracks(frames, local)
        realised[o.name] = made if parent is None else realised[parent.name] @ made
        node_of[o.name] = len(nodes)
        pid = node_of[parent.name] if parent is not None else -1
        if o.name in drawn:
            nodes.append(_node(OBJECT_NODE, len(nodes), o.name, pid, tracks=tracks))
        else:
            nodes.append(_node(OBJECT_NODE, len(nodes), "$$$DUMMY", pid, instance=o.name, tracks=tracks))

    # Cameras and lights: position (and target) tracks in world space.
    cameras, lights, view_nodes = [], [], []
    for o in objects:
        if o.type not in ("CAMERA", "LIGHT"):
            continue
        fr = _unit_frames(world[o.name])
        pos = fr[:, :3, 3]
        dist = VIEW_DISTANCE * global_scale
        if o.type == "CAMERA" and o.data.dof.focus_distance > 0:
            dist = o.data.dof.focus_distance * global_scale
        tgt = pos - fr[:, :3, 2] * dist
        if o.type == "CAMERA":
            fov = np.degrees(lens[o.name])
            cameras.append(lib3dsc.Camera(name=o.name, position=tuple(pos[0]), target=tuple(tgt[0]), roll=0.0,
                                          lens=0.0, near_range=o.data.clip_start * global_scale,
                                          far_range=o.data.clip_end * global_scale))
            view_nodes.append((o, CAMERA_NODE, CAMERA_TARGET, pos, tgt, fr, fov))
        else:
            ld = light_data[o.name]
            spot = o.data.type == "SPOT"
            if o.data.type not in ("POINT", "SPOT"):
                report("WARNING", f"'{o.name}': a {o.data.type.lower()} light is written as an omni light")
            fall = np.degrees(ld[:, 3])
            hot = fall * (1.0 - ld[:, 4])
            lights.append(lib3dsc.Light(name=o.name, position=tuple(pos[0]), color=tuple(ld[0, :3]),
                                        multiplier=float(o.data.energy) / LIGHT_WATTS, off=bool(o.hide_render),
                                        spot=spot, target=tuple(tgt[0]) if spot else (0.0, 0.0, 0.0),
                                        hotspot=float(hot[0]) if spot else 0.0,
                                        falloff=float(fall[0]) if spot else 0.0))
            view_nodes.append((o, SPOT_NODE if spot else OMNI_NODE, SPOT_TARGET if spot else None, pos, tgt, fr,
                               (ld, hot, fall)))

    def view_tracks(kind, pos, extra):
        fp, vp = _steps(frames, pos)
        tracks = [_track(POS, fp, vp)]
        if kind == CAMERA_NODE:
            tracks.append(_track(FOV, *_steps(frames, extra)))
        elif kind in (OMNI_NODE, SPOT_NODE):
            ld, hot, fall = extra
            tracks.append(_track(COLOR, *_steps(frames, ld[:, :3])))
            if kind == SPOT_NODE:
                tracks += [_track(HOT, *_steps(frames, hot)), _track(FALL, *_steps(frames, fall))]
        return tracks

    first_view = len(nodes)
    for o, kind, target_kind, pos, tgt, fr, extra in view_nodes:
        nodes.append(_node(kind, len(nodes), o.name, tracks=view_tracks(kind, pos, extra)))
        if target_kind is not None:
            nodes.append(_node(target_kind, len(nodes), o.name, tracks=[_track(POS, *_steps(frames, tgt))]))

    scene = _scene(meshes, materials, cameras, lights, nodes, (frames[0], frames[-1]))
    if cameras:   # the lens by the FOV rule, and roll against the scene layer's frame before roll
        cams, _ = lib3dsc.Keyframer(scene).views(frames)
        c = 0
        for o, kind, _t, _p, _g, fr, _e in view_nodes:
            if kind != CAMERA_NODE:
                continue
            cameras[c].lens = float(cams.lens[0, c])
            f0 = cams.frame[:, c]                # roll 0: up goes towards -right as roll grows
            up = fr[:, :3, 1]
            roll = np.degrees(np.unwrap(np.arctan2(-np.einsum("fi,fi->f", up, f0[:, :3, 0]),
                                                   np.einsum("fi,fi->f", up, f0[:, :3, 1]))))
            cameras[c].roll = float(roll[0])
            node = next(n for n in nodes[first_view:] if n.chunk_id == CAMERA_NODE and n.name == o.name)
            node.tracks.append(_track(ROLL, *_steps(frames, roll)))
            c += 1
    bscene.frame_set(frame_was)
    return scene, mesh_info


def save(context, filepath, report=None, **options):
    """Write the scene (or the selection) to filepath.  Returns what build returns.
    Raises lib3dsc.Error when the writer refuses."""
    scene, info = build(context, report=report, **options)
    try:
        lib3dsc.write(filepath, scene)
    except OSError as e:
        raise lib3dsc.Error(str(e)) from None
    return scene, info


def save_operator(op, context, filepath, **options):
    """The operator's execute: errors into Blender's report list."""
    try:
        scene, _ = save(context, filepath, report=lambda level, msg: op.report({level}, msg), **options)
    except lib3dsc.Error as e:
        op.report({"ERROR"}, f"{os.path.basename(filepath)}: {e}")
        return {"CANCELLED"}
    op.report({"INFO"}, f"{os.path.basename(filepath)}: {len(scene.meshes)} meshes, {len(scene.materials)} "
                        f"materials, {len(scene.cameras)} cameras, {len(scene.lights)} lights, "
                        f"{len(scene.nodes)} nodes")
    return {"FINISHED"}
