# SPDX-License-Identifier: BSD-3-Clause
"""Blender data from a lib3dsc Scene.  Every 3D Studio fact (placement, pivots,
hierarchy, TCB/ease evaluation, morph and hide tracks, the FOV rule, the
camera frame, smoothing normals, texture lookup, UV transforms) comes from the
`lib3dsc` package; this module maps its answers onto Blender's data model.

Animation: every node is sampled by the scene layer at each integer frame of
the segment and keyed there (linear keys; CONSTANT for visibility and morph
shape keys), so Blender's evaluated transform equals lib3dsc's at every
integer frame; between frames Blender interpolates the keys linearly
(quaternions component-wise), not the TCB spline."""
import dataclasses
import math
import os
import warnings
from types import SimpleNamespace

import bpy
import numpy as np

import lib3dsc

LIGHT_WATTS = 1000.0          # Blender energy of a light of multiplier 1 (3DS lights have no physical unit)
MAX_REPORTED_WARNINGS = 20


class Reporter:
    """Collects (level, message) and forwards them to an operator's report()."""

    def __init__(self, report=None):
        self.items = []
        self._report = report

    def __call__(self, level, message):
        self.items.append((level, message))
        if self._report is not None:
            self._report({level}, message)
        else:
            print(f"{level}: {message}")


def read_scene(filepath, report):
    """lib3dsc.read as stored, lenient; a damaged file gives what was read, with a warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", lib3dsc.ParseWarning)
        try:
            scene = lib3dsc.read(filepath, placement="as_stored")
        except lib3dsc.Error as e:
            kept = e.scene
            if kept is None or not (kept.meshes or kept.cameras or kept.lights or kept.nodes):
                raise          # nothing to import: an error, not a warning
            report("WARNING", f"damaged file, imported what was read before: {e}")
            scene = e.scene
        except OSError as e:
            raise lib3dsc.Error(str(e)) from None
    for w in scene.warnings[:MAX_REPORTED_WARNINGS]:
        report("WARNING", w)
    if scene.warning_count > MAX_REPORTED_WARNINGS:
        report("WARNING", f"{scene.warning_count - MAX_REPORTED_WARNINGS} more warnings")
    return scene


# ---- materials

def _image_node(tree, path, report, non_color=False):
    try:
        img = bpy.data.images.load(path, check_existing=True)
    except RuntimeError as e:
        report("WARNING", f"texture '{path}' cannot be loaded: {e}")
        return None
    if non_color:
        img.colorspace_settings.name = "Non-Color"
    node = tree.nodes.new("ShaderNodeTexImage")
    node.image = img
    return node


def _mapping(tree, uv_node, mp):
    """UV -> Mapping node with the map's scale, rotation and offset (lib3dsc.uv_transform:
    T(offset) R(rotation) S(scale), which is the Mapping node's Point type)."""
    m = lib3dsc.uv_transform(mp)
    node = tree.nodes.new("ShaderNodeMapping")
    node.vector_type = "POINT"
    a = math.atan2(m[3], m[0])
    node.inputs["Location"].default_value = (m[2], m[5], 0.0)
    node.inputs["Rotation"].default_value = (0.0, 0.0, a)
    node.inputs["Scale"].default_value = (math.hypot(m[0], m[3]), math.cos(a) * m[4] - math.sin(a) * m[1], 1.0)
    tree.links.new(uv_node.outputs["UV"], node.inputs["Vector"])
    return node


def make_material(mat, model_dir, search_path, report):
    """Principled BSDF: diffuse, specular, shininess, transparency, self-illumination,
    two-sided; texture1, opacity, bump, specular and self-illumination maps."""
    bm = bpy.data.materials.new(mat.name or "3ds material")
    bm.use_nodes = True
    tree = bm.node_tree
    bsdf = tree.nodes.get("Principled BSDF")
    diffuse = mat.diffuse if mat.defined else lib3dsc.shading.NO_MATERIAL_COLOR
    alpha = 1.0 - mat.transparency
    bsdf.inputs["Base Color"].default_value = (*diffuse, 1.0)
    bsdf.inputs["Specular"].default_value = mat.shininess_strength
    bsdf.inputs["Roughness"].default_value = 1.0 - mat.shininess
    bsdf.inputs["Alpha"].default_value = alpha
    bsdf.inputs["Emission"].default_value = (*diffuse, 1.0)
    bsdf.inputs["Emission Strength"].default_value = mat.self_illum
    bm.diffuse_color = (*diffuse, alpha)
    bm.specular_intensity = mat.shininess_strength
    bm.roughness = 1.0 - mat.shininess
    bm.use_backface_culling = not mat.two_sided
    if alpha < 1.0:
        bm.blend_method = "BLEND"
        bm.shadow_method = "HASHED"
    uv = None
    for mp in mat.maps:
        target = {"texture1": "Base Color", "opacity": "Alpha", "bump": "Normal", "specular": "Specular",
                  "self_illum": "Emission"}.get(mp.kind)
        if target is None or not mp.file_name or bsdf.inputs[target].is_linked:
            continue
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", lib3dsc.ParseWarning)
            path = lib3dsc.find_texture(model_dir, mp.file_name, search_path)
        if path is None:
            for w in caught:
                report("WARNING", f"material '{mat.name}': {w.message}")
            continue
        img = _image_node(tree, path, report, non_color=mp.kind in ("opacity", "bump", "specular"))
        if img is None:
            continue
        if uv is None:
            uv = tree.nodes.new("ShaderNodeTexCoord")
        tree.links.new(_mapping(tree, uv, mp).outputs["Vector"], img.inputs["Vector"])
        if mp.kind == "texture1" and mp.amount < 1.0:
            mix = tree.nodes.new("ShaderNodeMixRGB")
            mix.inputs["Fac"].default_value = mp.amount
            mix.inputs["Color1"].default_value = (*diffuse, 1.0)
            tree.links.new(img.outputs["Color"], mix.inputs["Color2"])
            tree.links.new(mix.outputs["Color"], bsdf.inputs[target])
        elif mp.kind == "bump":
            bump = tree.nodes.new("ShaderNodeBump")
            bump.inputs["Strength"].default_value = mp.amount
            tree.links.new(img.outputs["Color"], bump.inputs["Height"])
            tree.links.new(bump.outputs["Normal"], bsdf.inputs["Normal"])
        else:
            tree.links.new(img.outputs["Color"], bsdf.inputs[target])
    return bm


# ---- meshes

def make_mesh(name, mesh, local, materials, default_material, smoothing="NORMALS"):
    """A mesh datablock: the stored vertices through `local` (4x4), triangles with
    two or three equal corners left out (Blender polygons need distinct
    vertices), UVs, material slots and the smoothing groups.  Faces in no group
    (mask 0) are flat, as 3D Studio shades them: Blender's flat shading gives
    their face normal, so a mesh of flat faces alone takes no custom normals.
    The smoothed faces take custom split normals ("NORMALS": the 3D Studio
    normals exactly) or sharp edges ("SHARP_EDGES": Blender's own angle-weighted
    normals between them, faster on large meshes).  Returns (datablock, faces kept)."""
    pts = mesh.points.astype(np.float64) @ local[:3, :3].T + local[:3, 3]
    faces = mesh.faces
    keep = (faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])
    whole = bool(keep.all())
    # uint32: Blender 3.4's foreach_set copies these indices in one piece, int32 item by item
    f = np.ascontiguousarray(faces if whole else faces[keep], dtype=np.uint32)
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(pts))
    me.vertices.foreach_set("co", pts.astype(np.float32).ravel())
    nf = len(f)
    me.loops.add(3 * nf)
    me.loops.foreach_set("vertex_index", f.ravel())
    me.polygons.add(nf)
    me.polygons.foreach_set("loop_start", np.arange(0, 3 * nf, 3, dtype=np.uint32))
    me.polygons.foreach_set("loop_total", np.full(nf, 3, dtype=np.uint32))
    if mesh.uv is not None and nf:
        layer = me.uv_layers.new(name="UVMap")
        layer.data.foreach_set("uv", mesh.uv[f].astype(np.float32, copy=False).ravel())
    fm = mesh.face_material if whole else mesh.face_material[keep]
    used = sorted(set(fm.tolist()))
    for m in used:
        me.materials.append(materials[m] if m >= 0 else default_material())
    if len(used) > 1:
        slot = np.searchsorted(np.asarray(used), fm).astype(np.uint32)
        me.polygons.foreach_set("material_index", slot)
    me.update(calc_edges=True)
    # flat faces shade with their winding's normal, the 3D Studio face normal through the
    # inverse transpose: mesh_local's determinant is positive (keyframer.hpp)
    smooth = (mesh.smoothing if whole else mesh.smoothing[keep]) != 0
    if smoothing == "SHARP_EDGES" and nf:
        sharp = lib3dsc.shading.sharp_face_edges(mesh)
        sharp = sharp if whole else sharp[keep]
        if sharp.any():
            loop_edge = np.empty(3 * nf, dtype=np.uint32)
            me.loops.foreach_get("edge_index", loop_edge)
            flags = np.zeros(len(me.edges), dtype=bool)
            flags[loop_edge] = sharp.ravel()
            me.edges.foreach_set("use_edge_sharp", flags)
    if not smooth.any():
        return me, nf      # polygons are flat as added
    me.polygons.foreach_set("use_smooth", smooth)
    me.use_auto_smooth = True
    me.auto_smooth_angle = math.pi
    if smoothing != "SHARP_EDGES":
        set_custom_normals(me, mesh, local, f, keep if not whole else None, smooth)
    return me, nf


def set_custom_normals(me, mesh, local, f, keep, smooth):
    """The smoothing-group normals (lib3dsc.smooth_normals, through the inverse
    transpose of `local`) as me's custom split normals; flat faces' corners zero,
    which keeps Blender's own normal there: the face normal, as smooth_normals has it."""
    sn = lib3dsc.smooth_normals(mesh)
    normals = sn.normals
    m3 = local[:3, :3]
    if not np.array_equal(m3, np.eye(3)):
        normals = normals @ np.linalg.inv(m3).astype(np.float32)   # inverse transpose, row vectors
        length = np.linalg.norm(normals, axis=1)
        normals[length > 0] /= length[length > 0, None]
    corners = sn.corners if keep is None else sn.corners[keep]
    if smooth.all():
        # one normal per vertex when no vertex takes two: Blender takes those at about half the cost
        point = np.zeros(len(me.vertices), dtype=np.int64)
        point[f.ravel()] = corners.ravel()
        if np.array_equal(point[f], corners):
            me.normals_split_custom_set_from_vertices(normals[point])
            return
    # (from vertices, a zero normal would be the vertex's, not a flat face's own)
    loop_n = normals[corners]
    loop_n[~smooth] = 0.0
    me.normals_split_custom_set(loop_n.reshape(-1, 3))


# ---- animation

def decompose(mats):
    """(F, 4, 4) affine T R S matrices -> location (F, 3), quaternion w x y z (F, 4),
    scale (F, 3); quaternion signs made continuous so linear keys turn the short way."""
    loc = mats[:, :3, 3].copy()
    m3 = mats[:, :3, :3]
    scale = np.linalg.norm(m3, axis=1)
    neg = np.linalg.det(m3) < 0
    scale[neg] *= -1.0
    r = m3 / np.where(scale == 0, 1.0, scale)[:, None, :]   # a zero scale keeps 0: any rotation rebuilds it
    q = np.empty((len(mats), 4))
    tr = r[:, 0, 0] + r[:, 1, 1] + r[:, 2, 2]
    for k in range(len(mats)):
        m, t = r[k], tr[k]
        if t > 0:
            s = math.sqrt(t + 1.0) * 2
            q[k] = (0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s)
        elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
            s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
            q[k] = ((m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s)
        elif m[1, 1] > m[2, 2]:
            s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
            q[k] = ((m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s)
        else:
            s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
            q[k] = ((m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s)
        if k and np.dot(q[k], q[k - 1]) < 0:
            q[k] = -q[k]
    return loc, q, scale


def _fcurve(action, path, index, frames, values, interpolation, group):
    fc = action.fcurves.new(path, index=index, action_group=group)
    n = len(frames)
    fc.keyframe_points.add(n)
    co = np.empty(2 * n, dtype=np.float32)
    co[0::2] = frames
    co[1::2] = values
    fc.keyframe_points.foreach_set("co", co)
    fc.keyframe_points.foreach_set("interpolation", np.full(n, interpolation, dtype=np.int32))
    fc.update()
    return fc


LINEAR, CONSTANT = 1, 0   # Keyframe.interpolation: CONSTANT, LINEAR, BEZIER


def _action(id_block, name):
    if id_block.animation_data is None:
        id_block.animation_data_create()
    if id_block.animation_data.action is None:
        id_block.animation_data.action = bpy.data.actions.new(name)
    return id_block.animation_data.action


def _changes(frames, values):
    """The keys of a step function: the first frame and every frame where it changes."""
    idx = [0] + [k for k in range(1, len(values)) if values[k] != values[k - 1]]
    return np.asarray(frames)[idx], np.asarray(values, dtype=np.float64)[idx]


def key_transform(obj, frames, mats):
    """Static transform, or per-frame linear location/quaternion/scale keys."""
    obj.rotation_mode = "QUATERNION"
    loc, quat, scale = decompose(mats)
    if len(mats) == 1 or np.all(np.abs(mats - mats[0]) <= 1e-12 * max(1.0, np.abs(mats[0]).max())):
        obj.location, obj.rotation_quaternion, obj.scale = loc[0], quat[0], scale[0]
        return
    action = _action(obj, obj.name + "Action")
    for path, arr in (("location", loc), ("rotation_quaternion", quat), ("scale", scale)):
        for c in range(arr.shape[1]):
            _fcurve(action, path, c, frames, arr[:, c], LINEAR, "Object Transforms")


def key_hidden(obj, frames, hidden):
    hidden = np.asarray(hidden, dtype=bool)
    if not hidden.any():
        return
    if hidden.all():
        obj.hide_viewport = obj.hide_render = True
        return
    f, v = _changes(frames, hidden)
    action = _action(obj, obj.name + "Action")
    for path in ("hide_viewport", "hide_render"):
        _fcurve(action, path, 0, f, v, CONSTANT, "Visibility")


def key_values(id_block, path, frames, values, name):
    """One property (or its components) keyed per frame when it varies, else set."""
    values = np.asarray(values, dtype=np.float64)
    flat = values.reshape(len(values), -1)
    if np.all(flat == flat[0]):
        cur = getattr(id_block, path)
        if flat.shape[1] == 1:
            setattr(id_block, path, float(flat[0, 0]))
        else:
            cur[:flat.shape[1]] = flat[0]
        return
    action = _action(id_block, name)
    for c in range(flat.shape[1]):
        _fcurve(action, path, c if flat.shape[1] > 1 else 0, frames, flat[:, c], LINEAR, path)


# ---- the scene

def global_matrix(scene, global_scale, use_master_scale, axis_forward, axis_up):
    from bpy_extras.io_utils import axis_conversion
    s = global_scale * (scene.master_scale if use_master_scale and scene.master_scale > 0 else 1.0)
    conv = axis_conversion(from_forward=axis_forward, from_up=axis_up).to_4x4()
    return np.array(conv, dtype=np.float64) @ np.diag([s, s, s, 1.0]), s


def _unscaled(mats):
    """Frames through the global matrix with its scale taken out of the axes."""
    out = mats.copy()
    out[:, :3, :3] /= np.linalg.norm(out[:, :3, :3], axis=1)[:, None, :]
    return out


SAMPLE_CHUNK = 512   # frames per call to the scene layer: a long segment is never held in full detail


def sample(kf, frames):
    """The node and drawing samples the import uses, in pieces of SAMPLE_CHUNK
    frames, keeping only world, object and hidden (nodes) and the mesh drawn
    (drawings), so memory stays at about 260 bytes per node and frame."""
    keep_nodes, keep_drawn = {"world": [], "object": [], "hidden": []}, {"mesh": [], "hidden": []}
    drawn = None
    warnings_seen = []
    for k in range(0, len(frames), SAMPLE_CHUNK):
        part = frames[k:k + SAMPLE_CHUNK]
        n = kf.evaluate(part)
        for key, acc in keep_nodes.items():
            acc.append(getattr(n, key))
        drawn = kf.drawn(part)
        for key, acc in keep_drawn.items():
            acc.append(getattr(drawn, key))
        warnings_seen += drawn.warnings
    nodes = SimpleNamespace(**{key: np.concatenate(acc) for key, acc in keep_nodes.items()})
    drawn = SimpleNamespace(node=drawn.node, node_mesh=drawn.node_mesh, warnings=warnings_seen,
                            **{key: np.concatenate(acc) for key, acc in keep_drawn.items()})
    return nodes, drawn


def load(context, filepath, *, global_scale=1.0, use_master_scale=False, axis_forward="Y", axis_up="Z",
         placement="KEYFRAMER", use_animation=True, smoothing="NORMALS", image_search_paths="", report=None):
    """Import filepath into context.scene's collection.  report(level, message).
    Returns the objects made.  Raises lib3dsc.Error for a file nothing can be read from."""
    report = report or Reporter()
    wm = context.window_manager
    scene = read_scene(filepath, report)
    keyframer = placement == "KEYFRAMER" and bool(scene.nodes)
    C, s = global_matrix(scene, global_scale, use_master_scale, axis_forward, axis_up)
    collection = context.collection if context.collection is not None else context.scene.collection
    model_dir = os.path.dirname(os.path.abspath(filepath))
    search = [p for p in image_search_paths.split(";") if p.strip()]
    objects = []

    def link(obj, **props):
        collection.objects.link(obj)
        for k, v in props.items():
            obj["lib3dsc_" + k] = v
        objects.append(obj)
        return obj

    materials = [make_material(m, model_dir, search, report) for m in scene.materials]
    for i, bm in enumerate(materials):
        bm["lib3dsc_material"] = i
    default = []

    def default_material():
        if not default:   # the grey of faces without a material, as a placeholder's
            plain = dataclasses.replace(lib3dsc.Material.plain("3ds default"), defined=False)
            default.append(make_material(plain, model_dir, search, report))
        return default[0]

    kf = lib3dsc.Keyframer(scene) if keyframer else None
    if kf is not None:
        for w in kf.warnings:
            report("WARNING", w)
        start, end = int(kf.frames[0]), int(kf.frames[1])
        frames = list(range(start, max(end, start) + 1)) if use_animation else [start]
        nodes, drawn = sample(kf, frames)
        for w in sorted(set(drawn.warnings)):
            report("WARNING", w)
    total = len(scene.meshes) + len(scene.nodes) + len(scene.cameras) + len(scene.lights)
    wm.progress_begin(0, max(total, 1))
    workspace = context.workspace   # None in background mode
    step = 0

    def progress():
        nonlocal step
        step += 1
        wm.progress_update(step)
        if workspace is not None:
            workspace.status_text_set(f"Importing {os.path.basename(filepath)}: {step} of {total}")

    # Mesh datablocks: drawn meshes in their object space (shared by every node drawing them),
    # the rest as stored.
    stored_identity = np.eye(4)
    drawn_meshes = set(int(m) for m, n in zip(drawn.node_mesh, drawn.node) if n >= 0) if kf else set()
    datablocks = {}

    def datablock(m):
        if m not in datablocks:
            local = kf.mesh_local(m) if m in drawn_meshes else stored_identity
            datablocks[m] = make_mesh(scene.meshes[m].name, scene.meshes[m], local, materials, default_material,
                                      smoothing)[0]
            progress()
        return datablocks[m]

    if kf is None:
        for m, mesh in enumerate(scene.meshes):
            obj = link(bpy.data.objects.new(mesh.name, datablock(m)), mesh=m)
            key_transform(obj, [0], C[None])
            if mesh.hidden:
                obj.hide_set(True)
    else:
        blender = {}          # node index -> object
        matrices = {}         # node index -> (F, 4, 4) the object's world matrices
        by_node = {int(n): d for d, n in enumerate(drawn.node) if n >= 0}
        for i, node in enumerate(scene.nodes):
            progress()
            if not kf.object_nodes[i]:
                continue       # cameras, lights and their targets: below, from the posed views
            name = node.instance or node.name if kf.dummies[i] else (
                f"{node.name}.{node.instance}" if node.instance else node.name)
            d = by_node.get(i)
            if d is None:
                obj = link(bpy.data.objects.new(name, None), node=i)
                obj.empty_display_type = "PLAIN_AXES"
                matrices[i] = nodes.world[:, i]
            else:
                meshes_used = sorted(set(drawn.mesh[:, d].tolist()))
                own = int(drawn.node_mesh[d])
                if meshes_used == [own]:
                    data = datablock(own)
                else:          # a morph: this node's own copy, with a shape key per target
                    data = datablock(own).copy()
                obj = link(bpy.data.objects.new(name, data), node=i)
                if meshes_used != [own]:
                    add_morph(obj, scene, kf, own, meshes_used, frames, drawn.mesh[:, d])
                matrices[i] = nodes.object[:, i]
                if scene.meshes[own].hidden:
                    obj.hide_set(True)
            blender[i] = obj
            key_hidden(obj, frames, nodes.hidden[:, i])
        # parents first: the tree's order puts every parent before its children only
        # through the parents array, so resolve each object's matrix on its own
        for i, obj in blender.items():
            p = int(kf.parents[i])
            # a parent scaled to nothing at some frame cannot carry its child: world keys then
            if p >= 0 and p in blender and np.all(np.abs(np.linalg.det(matrices[p][:, :3, :3])) > 1e-300):
                obj.parent = blender[p]
                basis = np.linalg.inv(matrices[p]) @ matrices[i]
            else:
                if p >= 0 and p in blender:
                    report("WARNING", f"'{obj.name}': its parent '{blender[p].name}' scales to zero, not parented")
                basis = C[None] @ matrices[i]
            key_transform(obj, frames, basis)
        for m in range(len(scene.meshes)):
            if m not in drawn_meshes:
                obj = link(bpy.data.objects.new(scene.meshes[m].name, datablock(m)), mesh=m)
                key_transform(obj, [frames[0]], C[None])
                if scene.meshes[m].hidden:
                    obj.hide_set(True)

    # cameras and lights as posed; with placement as stored (or no keyframer) as stored
    views = kf if kf is not None else lib3dsc.Keyframer(dataclasses.replace(scene, nodes=[]))
    make_views(scene, views, frames if kf is not None else [0.0], C, s, link, progress)
    if kf is not None:
        context.scene.frame_start, context.scene.frame_end = frames[0], frames[-1]
        context.scene.frame_current = frames[0]   # no frame_set: Blender evaluates when it draws
    wm.progress_end()
    if workspace is not None:
        workspace.status_text_set(None)
    return objects


def add_morph(obj, scene, kf, own, meshes_used, frames, drawn_mesh):
    """Shape keys for a morph track: one per target (its vertices in its own object
    space, as placement draws them), stepped to 1 while it is drawn."""
    obj.shape_key_add(name="Basis", from_mix=False)
    for m in meshes_used:
        if m == own:
            continue
        key = obj.shape_key_add(name=scene.meshes[m].name, from_mix=False)
        local = kf.mesh_local(m)
        pts = scene.meshes[m].points.astype(np.float64) @ local[:3, :3].T + local[:3, 3]
        key.data.foreach_set("co", pts.astype(np.float32).ravel())
        f, v = _changes(frames, (np.asarray(drawn_mesh) == m).astype(np.float64))
        action = _action(obj.data.shape_keys, obj.name + "Morph")
        _fcurve(action, f'key_blocks["{key.name}"].value', 0, f, v, CONSTANT, "Morph")


def make_views(scene, kf, frames, C, s, link, progress):
    """Cameras and lights, posed by the scene layer at each frame: the camera frame
    (position, target, roll) baked into the rotation, not a constraint; unparented,
    as their nodes give them their world position only."""
    cams, lights = kf.views(frames)
    for c, cam in enumerate(scene.cameras):
        progress()
        data = bpy.data.cameras.new(cam.name)
        data.sensor_fit = "HORIZONTAL"
        obj = link(bpy.data.objects.new(cam.name, data), camera=c)
        frame, fov, hidden = cams.frame[:, c], cams.fov[:, c], cams.hidden[:, c]
        if cam.far_range > cam.near_range > 0:
            data.clip_start, data.clip_end = cam.near_range * s, cam.far_range * s
        else:
            data.clip_end = max(data.clip_end, 1e4 * s)
        ok = np.isfinite(fov) & (fov > 0)
        if ok.any():
            fov = np.where(ok, fov, fov[ok][0])
            lens = data.sensor_width / (2.0 * np.tan(np.radians(fov) / 2.0))
            key_values(data, "lens", frames, lens, cam.name + "Lens")
        key_transform(obj, frames, _unscaled(C[None] @ frame))
        key_hidden(obj, frames, hidden)
    for li, light in enumerate(scene.lights):
        progress()
        data = bpy.data.lights.new(light.name, "SPOT" if light.spot else "POINT")
        data.energy = light.multiplier * LIGHT_WATTS
        obj = link(bpy.data.objects.new(light.name, data), light=li)
        frame, color = lights.frame[:, li], lights.color[:, li]
        hot, fall, hidden = lights.hotspot[:, li], lights.falloff[:, li], lights.hidden[:, li]
        if not light.spot:
            frame = frame.copy()
            frame[:, :3, :3] = np.eye(3)
        key_values(data, "color", frames, color, light.name + "Color")
        if light.spot:
            key_values(data, "spot_size", frames, np.radians(np.clip(fall, 1.0, 180.0)), light.name + "Spot")
            blend = np.where(fall > 0, np.clip((fall - hot) / np.where(fall > 0, fall, 1.0), 0.0, 1.0), 0.0)
            key_values(data, "spot_blend", frames, blend, light.name + "Blend")
        key_transform(obj, frames, _unscaled(C[None] @ frame))
        key_hidden(obj, frames, hidden)
        if light.off:
            obj.hide_render = True


def load_operator(op, context, filepath, **options):
    """The operator's execute: errors and warnings into Blender's report list."""
    try:
        load(context, filepath, report=lambda level, msg: op.report({level}, msg), **options)
    except lib3dsc.Error as e:
        op.report({"ERROR"}, f"{os.path.basename(filepath)}: {e}")
        return {"CANCELLED"}
    finally:   # whatever stopped the import, the progress and status text go
        context.window_manager.progress_end()
        if context.workspace is not None:
            context.workspace.status_text_set(None)
    return {"FINISHED"}
