# SPDX-License-Identifier: BSD-3-Clause
"""glTF files written by an independent writer (Blender's own glTF exporter,
io_scene_gltf2), and Blender's own evaluation of each scene as the oracle.

    blender -b --factory-startup --python make_scenes.py -- OUTDIR [--only NAME,...]

For each scene NAME this writes OUTDIR/NAME.glb, OUTDIR/NAME.gltf (with
NAME.bin and the images beside it; not for the big mesh), for the materials
also OUTDIR/NAME.embedded.gltf (buffers and images as data URIs), and
OUTDIR/NAME.blender.json: every mesh
object's evaluated world-space vertices (the depsgraph: modifiers, shape keys
and armatures applied) at every integer frame of the scene's range, and every
camera's and light's world position and -Z direction, in Blender's own Z-up
coordinates (3DS's). Frames start at 0 and the scene runs at 30 fps, so frame
k is glTF time k / 30 (the exporter writes frame / fps).

The scenes are built from code only (no startup file, no random numbers), so
a re-run gives the same files."""
import json
import math
import os
import sys
import tempfile

import bpy
import numpy as np
from mathutils import Euler, Matrix, Vector

FPS = 30


# --- scene building helpers -------------------------------------------------

def empty_scene(frame_end):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = FPS
    scene.render.fps_base = 1.0
    scene.frame_start = 0
    scene.frame_end = frame_end
    scene.render.resolution_x, scene.render.resolution_y = 640, 480
    return scene


def link(obj):
    bpy.context.scene.collection.objects.link(obj)
    return obj


def mesh_object(name, mesh, location=(0, 0, 0), rotation=(0, 0, 0), scale=(1, 1, 1), parent=None):
    obj = link(bpy.data.objects.new(name, mesh))
    obj.location, obj.rotation_euler, obj.scale = location, Euler(rotation), scale
    obj.parent = parent
    return obj


def box_mesh(name, sx=1.0, sy=1.0, sz=1.0):
    """A box with one UV square per face (so every face is a UV island)."""
    corners = [(x * sx, y * sy, z * sz) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(corners, [], faces)
    uv = mesh.uv_layers.new(name="UVMap")
    for poly in mesh.polygons:
        for k, li in enumerate(poly.loop_indices):
            uv.data[li].uv = ((0, 0), (1, 0), (1, 1), (0, 1))[k]
    mesh.update()
    return mesh


def cone_mesh(name, segments=12, radius=1.0, height=2.0):
    verts = [(radius * math.cos(2 * math.pi * i / segments), radius * math.sin(2 * math.pi * i / segments), 0)
             for i in range(segments)] + [(0, 0, height)]
    faces = [(i, (i + 1) % segments, segments) for i in range(segments)] + [tuple(reversed(range(segments)))]
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(verts, [], faces)
    mesh.update()
    return mesh


def keys(obj, path, frames_values, interpolation, handles=None):
    """Keyframes on obj.<path> (every component) at the given (possibly
    fractional) frames. handles='third': Bezier handles a third of the way to
    the neighbouring key in time, with the slope of the chord through the
    neighbours, so Blender's Bezier in time is exactly glTF's cubic Hermite."""
    action = obj.animation_data.action if obj.animation_data and obj.animation_data.action else None
    if action is None:
        obj.animation_data_create()
        action = obj.animation_data.action = bpy.data.actions.new(obj.name + "Action")
    width = len(frames_values[0][1])
    for axis in range(width):
        curve = action.fcurves.new(path, index=axis)
        curve.keyframe_points.add(len(frames_values))
        for point, (frame, value) in zip(curve.keyframe_points, frames_values):
            point.co = (frame, value[axis])
            point.interpolation = interpolation
        if handles == "third":
            pts = [(f, v[axis]) for f, v in frames_values]
            for i, point in enumerate(curve.keyframe_points):
                lo, hi = pts[max(i - 1, 0)], pts[min(i + 1, len(pts) - 1)]
                slope = (hi[1] - lo[1]) / (hi[0] - lo[0])
                point.handle_left_type = point.handle_right_type = "FREE"
                f, v = pts[i]
                if i > 0:
                    dl = (f - pts[i - 1][0]) / 3.0
                    point.handle_left = (f - dl, v - slope * dl)
                if i + 1 < len(pts):
                    dr = (pts[i + 1][0] - f) / 3.0
                    point.handle_right = (f + dr, v + slope * dr)
        curve.update()
    return action


def deg(*angles):
    return tuple(math.radians(a) for a in angles)


# --- the scenes ---------------------------------------------------------------

def scene_hierarchy():
    """(a) three levels, non-uniform scales and rotations (the grandchild's world
    matrix has shear), one parent-inverse matrix, the middle level animated."""
    empty_scene(20)
    base = mesh_object("Base", box_mesh("BaseBox", 2, 1, 0.5), (1, 2, 0.5), deg(0, 0, 30), (1, 2, 0.5))
    arm = mesh_object("Arm", box_mesh("ArmBox", 0.3, 0.3, 1.5), (0.5, 0, 2), deg(20, 0, 45), (1.5, 0.5, 1), base)
    hand = mesh_object("Hand", cone_mesh("HandCone"), (0, 0.5, 1.5), deg(0, 35, 10), (0.5, 0.8, 1.2), arm)
    # Ctrl-P style parenting keeps a parent-inverse matrix: the exporter must fold it.
    hand.matrix_parent_inverse = Matrix.Translation((0.2, -0.1, 0.3)) @ Euler(deg(5, 0, -15)).to_matrix().to_4x4()
    keys(arm, "rotation_euler", [(0, deg(20, 0, 45)), (10, deg(20, 0, 135)), (20, deg(20, 0, 225))], "LINEAR")
    keys(base, "location", [(0, (1, 2, 0.5)), (20, (-1, 3, 1.5))], "LINEAR")
    return dict(sampled=False)


def scene_instances():
    """(b) one mesh datablock drawn by four objects, one mirrored (negative scale), one a child."""
    empty_scene(0)
    shared = cone_mesh("SharedCone", segments=8)
    a = mesh_object("ConeA", shared, (0, 0, 0))
    mesh_object("ConeB", shared, (3, 0, 0), deg(0, 0, 90), (1, 1, 2))
    mesh_object("ConeMirror", shared, (-3, 0, 0), deg(0, 0, 0), (-1, 1, 1))
    mesh_object("ConeChild", shared, (0, 0, 3), deg(180, 0, 0), (0.5, 0.5, 0.5), a)
    return dict(sampled=False)


def animated_objects():
    """(c) one object per interpolation kind, all keys exact in glTF."""
    # LINEAR: off-grid keys, a spin of 400 degrees in steps below 180 (a glTF
    # quaternion segment takes the short way, so each key is under 180 apart).
    lin = mesh_object("LinearSpin", box_mesh("LinBox", 1, 0.5, 0.25))
    keys(lin, "location", [(0, (0, 0, 0)), (7.5, (2, 1, 0)), (13.25, (2, 3, 1)), (30, (0, 4, 0))], "LINEAR")
    keys(lin, "rotation_euler", [(0, deg(0, 0, 0)), (7.5, deg(0, 0, 170)), (13.25, deg(0, 0, 340)),
                                 (30, deg(0, 0, 400))], "LINEAR")
    # STEP (Blender's CONSTANT): location and scale jump, off-grid and on-grid keys.
    step = mesh_object("StepBox", box_mesh("StepBoxMesh", 0.5, 0.5, 0.5), (5, 0, 0))
    keys(step, "location", [(0, (5, 0, 0)), (9.5, (5, 2, 0)), (20, (6, 2, 1)), (30, (6, 2, 1))], "CONSTANT")
    keys(step, "scale", [(0, (1, 1, 1)), (9.5, (2, 1, 0.5)), (20, (1, 3, 1)), (30, (1, 3, 1))], "CONSTANT")
    # CUBICSPLINE (Blender's BEZIER with handles a third of the way in time).
    cub = mesh_object("CubicBox", box_mesh("CubicBoxMesh", 0.4, 0.8, 0.4), (-4, 0, 0))
    keys(cub, "location", [(0, (-4, 0, 0)), (6.5, (-4, 3, 2)), (19.25, (-6, -1, 1)), (30, (-4, 0, 0))],
         "BEZIER", handles="third")
    keys(cub, "scale", [(0, (1, 1, 1)), (6.5, (1.5, 0.5, 1)), (19.25, (0.5, 1, 2)), (30, (1, 1, 1))],
         "BEZIER", handles="third")
    # A rotation about a tilted axis: the spin is under a rotated, animated parent.
    tilt = mesh_object("Tilt", box_mesh("TiltBox", 0.2, 0.2, 0.2), (0, -4, 0), deg(30, 40, 0))
    keys(tilt, "location", [(0, (0, -4, 0)), (30, (1, -5, 2))], "LINEAR")
    kid = mesh_object("TiltChild", cone_mesh("TiltCone", 6), (0, 0, 1), (0, 0, 0), (1, 0.5, 1), tilt)
    keys(kid, "rotation_euler", [(0, deg(0, 0, 0)), (11, deg(0, 0, 150)), (22, deg(0, 0, 300)), (30, deg(0, 0, 390))],
         "LINEAR")


def scene_animation():
    empty_scene(30)
    animated_objects()
    return dict(sampled=False)


def scene_animation_sampled():
    """(c) the same scene, baked by the exporter (a LINEAR key at every frame, STEP where all keys are CONSTANT)."""
    empty_scene(30)
    animated_objects()
    return dict(sampled=True)


def scene_animation_approx():
    """(c) Blender curves the exporter writes as keys glTF interpolates
    otherwise: a Bezier Euler rotation on two axes (the exporter writes the
    keys as quaternions, their tangents from the Euler handles) and LINEAR keys
    on two Euler angles at once (glTF slerps the keys' quaternions). Beside
    them a default auto-clamped Bezier, which the export does hold (Blender's
    handles lie a third of the way to the neighbouring keys in time)."""
    empty_scene(30)
    auto = mesh_object("AutoBezier", box_mesh("AutoBox", 0.5, 0.5, 0.5))
    keys(auto, "location", [(0, (0, 0, 0)), (4, (1, 2, 0)), (21, (3, 0, 2)), (30, (0, 0, 0))], "BEZIER")
    spin = mesh_object("BezierSpin", box_mesh("SpinBox", 1, 0.3, 0.3), (3, 0, 0))
    keys(spin, "rotation_euler", [(0, deg(0, 0, 0)), (15, deg(40, 0, 170)), (30, deg(0, 30, 340))],
         "BEZIER", handles="third")
    # LINEAR keys on two Euler angles at once: Blender interpolates the angles,
    # glTF slerps the quaternions of the keys.
    euler = mesh_object("EulerLinear", box_mesh("EulerBox", 1, 0.3, 0.3), (-3, 0, 0))
    keys(euler, "rotation_euler", [(0, deg(0, 0, 0)), (15, deg(80, 0, 120)), (30, deg(10, 60, 200))], "LINEAR")
    return dict(sampled=False)


def scene_camera_lights():
    """(d) a perspective camera (animated position and rotation), point, spot and sun lights, a floor."""
    empty_scene(24)
    floor = bpy.data.meshes.new("FloorMesh")
    floor.from_pydata([(-5, -5, 0), (5, -5, 0), (5, 5, 0), (-5, 5, 0)], [], [(0, 1, 2, 3)])
    mesh_object("Floor", floor)
    cam_data = bpy.data.cameras.new("CamData")
    cam_data.lens, cam_data.sensor_width, cam_data.sensor_fit = 35.0, 36.0, "HORIZONTAL"
    cam_data.clip_start, cam_data.clip_end = 0.5, 200.0
    cam = link(bpy.data.objects.new("Camera", cam_data))
    cam.location, cam.rotation_euler = (0, -10, 4), Euler(deg(70, 0, 0))
    keys(cam, "location", [(0, (0, -10, 4)), (12, (6, -8, 5)), (24, (8, 0, 6))], "LINEAR")
    # Only Z turns (about world Z): glTF's quaternion slerp is then Blender's Euler lerp.
    keys(cam, "rotation_euler", [(0, deg(70, 0, 0)), (12, deg(70, 0, 35)), (24, deg(70, 0, 90))], "LINEAR")
    for name, kind, loc, rot in (("PointLamp", "POINT", (2, 2, 3), (0, 0, 0)),
                                 ("SpotLamp", "SPOT", (-3, 3, 5), (30, 0, -140)),
                                 ("SunLamp", "SUN", (0, 0, 10), (40, 10, 30))):
        data = bpy.data.lights.new(name + "Data", kind)
        data.color, data.energy = (1.0, 0.9, 0.8), 500.0 if kind != "SUN" else 3.0
        if kind == "SPOT":
            data.spot_size, data.spot_blend = math.radians(50), 0.25
        lamp = link(bpy.data.objects.new(name, data))
        lamp.location, lamp.rotation_euler = loc, Euler(deg(*rot))
    return dict(sampled=False)


def checker_pixels(size, a, b):
    px = []
    for y in range(size):
        for x in range(size):
            px += a if (x // 2 + y // 2) % 2 == 0 else b
    return px


def image_material(name, image, mapping=None, double_sided=False):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    mat.use_backface_culling = not double_sided
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = nodes["Principled BSDF"]
    tex = nodes.new("ShaderNodeTexImage")
    tex.image = image
    links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    if mapping:
        coord = nodes.new("ShaderNodeTexCoord")
        mapn = nodes.new("ShaderNodeMapping")
        mapn.inputs["Location"].default_value = mapping["offset"]
        mapn.inputs["Rotation"].default_value = mapping["rotation"]
        mapn.inputs["Scale"].default_value = mapping["scale"]
        links.new(coord.outputs["UV"], mapn.inputs["Vector"])
        links.new(mapn.outputs["Vector"], tex.inputs["Vector"])
    return mat


def plain_material(name, color, emission=None, alpha=1.0, double_sided=False, roughness=0.5):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    mat.use_backface_culling = not double_sided
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = color + (1.0,)
    bsdf.inputs["Roughness"].default_value = roughness
    if emission:
        bsdf.inputs["Emission"].default_value = emission + (1.0,)
        bsdf.inputs["Emission Strength"].default_value = 1.0
    if alpha < 1.0:
        bsdf.inputs["Alpha"].default_value = alpha
        mat.blend_method = "BLEND"
    return mat


def scene_materials(workdir):
    """(e) a packed generated PNG with a UV mapping node (KHR_texture_transform), an
    image loaded from a PNG file, emissive, alpha-blended and double-sided materials,
    and a mesh with two materials (two primitives)."""
    empty_scene(0)
    packed = bpy.data.images.new("checker", 8, 8, alpha=False)
    packed.pixels = checker_pixels(8, [0.9, 0.1, 0.1, 1.0], [0.1, 0.1, 0.9, 1.0])
    packed.pack()
    # An image file on disk, loaded as a user would: the exporter copies it out.
    src = bpy.data.images.new("stripes_src", 4, 4, alpha=False)
    src.pixels = [c for y in range(4) for x in range(4) for c in ((0.2, 0.8, 0.2, 1.0) if x % 2 else (1, 1, 1, 1))]
    path = os.path.join(workdir, "stripes.png")
    src.filepath_raw, src.file_format = path, "PNG"
    src.save()
    external = bpy.data.images.load(path)
    external.name = "stripes"
    mats = {
        "CheckerMapped": image_material("CheckerMapped", packed, dict(offset=(0.25, 0.5, 0),
                                                                      rotation=(0, 0, math.radians(30)),
                                                                      scale=(2, 3, 1))),
        "Stripes": image_material("Stripes", external, double_sided=True),
        "Glow": plain_material("Glow", (0.2, 0.3, 0.4), emission=(1.0, 0.5, 0.0), roughness=0.2),
        "Glass": plain_material("Glass", (0.6, 0.8, 1.0), alpha=0.4),
        "TwoSided": plain_material("TwoSided", (0.8, 0.7, 0.1), double_sided=True, roughness=0.9),
    }
    for i, name in enumerate(("CheckerMapped", "Stripes", "Glow", "Glass")):
        mesh = box_mesh(name + "Box", 0.8, 0.8, 0.8)
        mesh.materials.append(mats[name])
        mesh_object(name + "Cube", mesh, (3 * i, 0, 0))
    # Two materials on one mesh: faces 0-2 one, 3-5 the other.
    mesh = box_mesh("TwoMatBox", 0.8, 0.8, 0.8)
    mesh.materials.append(mats["TwoSided"])
    mesh.materials.append(mats["CheckerMapped"])
    for poly in mesh.polygons:
        poly.material_index = 0 if poly.index < 3 else 1
    mesh_object("TwoMatCube", mesh, (0, 3, 0))
    return dict(sampled=False, embedded=True)


def scene_bigmesh():
    """(f) a wavy grid over 65535 vertices with a UV seam along x = 0 and a sharp
    ridge along x = 2 (auto smooth at 30 degrees): glTF splits its vertices there."""
    empty_scene(0)
    n = 257  # 257 x 257 = 66049 vertices before the splits
    xs = np.linspace(-4.0, 4.0, n)
    x, y = np.meshgrid(xs, xs)  # vertex j * n + i at (xs[i], xs[j])
    # Curved enough that a smooth normal is degrees from its faces' (about 6
    # degrees between neighbouring faces, under the 30 of auto smooth), and a
    # ridge of 77 degrees along x = 2, over it: across the rows, so across the
    # parts a 3DS writer splits the grid into (whose borders are hard anyway).
    z = 0.4 * np.sin(3.0 * x) * np.cos(2.0 * y) + 0.8 * np.abs(x - 2.0)
    co = np.stack([x.ravel(), y.ravel(), z.ravel()], 1)
    i = np.arange(n * n).reshape(n, n)[:-1, :-1].ravel()
    quads = np.stack([i, i + 1, i + n + 1, i + n], 1)
    mesh = bpy.data.meshes.new("BigGrid")
    mesh.vertices.add(len(co))
    mesh.vertices.foreach_set("co", co.astype(np.float32).ravel())
    mesh.loops.add(quads.size)
    mesh.loops.foreach_set("vertex_index", quads.astype(np.int32).ravel())
    mesh.polygons.add(len(quads))
    mesh.polygons.foreach_set("loop_start", np.arange(0, quads.size, 4, dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(len(quads), 4, dtype=np.int32))
    mesh.update(calc_edges=True)
    # The right half is its own UV island: a seam at x = 0.
    corner = co[quads.ravel()]
    right = np.repeat(co[quads].mean(1)[:, 0] > 0, 4)
    uvs = np.stack([(corner[:, 0] + 4) / 8 + np.where(right, 0.1, 0.0), (corner[:, 1] + 4) / 8], 1)
    mesh.uv_layers.new(name="UVMap").data.foreach_set("uv", uvs.astype(np.float32).ravel())
    mesh.polygons.foreach_set("use_smooth", np.ones(len(quads), dtype=bool))
    mesh.use_auto_smooth = True
    mesh.auto_smooth_angle = math.radians(30)
    mesh.update()
    mesh_object("BigGrid", mesh, (0, 0, 1), deg(0, 0, 15))
    return dict(sampled=False, gltf=False)  # .glb only: 3.7 MB, made at test time


def scene_deform():
    """(g) a shape-keyed mesh (morph target weight animated) and a mesh skinned
    to a two-bone armature (bone rotation animated): the 3DS importer warns."""
    empty_scene(20)
    blob = mesh_object("ShapeBox", box_mesh("ShapeBoxMesh", 1, 1, 1), (-3, 0, 0))
    blob.shape_key_add(name="Basis")
    up = blob.shape_key_add(name="Up")
    for i, p in enumerate(up.data):
        if p.co.z > 0:
            p.co = p.co + Vector((0.5, 0, 1.0))
    up.value = 0.0
    blob.data.shape_keys.use_relative = True
    kd = blob.data.shape_keys
    kd.animation_data_create()
    kd.animation_data.action = bpy.data.actions.new("ShapeAction")
    curve = kd.animation_data.action.fcurves.new('key_blocks["Up"].value')
    curve.keyframe_points.add(3)
    for point, (f, v) in zip(curve.keyframe_points, ((0, 0.0), (10, 1.0), (20, 0.25))):
        point.co, point.interpolation = (f, v), "LINEAR"
    # A column of 4 rings on two bones.
    arm_data = bpy.data.armatures.new("RigData")
    rig = link(bpy.data.objects.new("Rig", arm_data))
    rig.location = (3, 0, 0)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    b1 = arm_data.edit_bones.new("Lower")
    b1.head, b1.tail = (0, 0, 0), (0, 0, 1.5)
    b2 = arm_data.edit_bones.new("Upper")
    b2.head, b2.tail, b2.parent, b2.use_connect = (0, 0, 1.5), (0, 0, 3), b1, True
    bpy.ops.object.mode_set(mode="OBJECT")
    seg, rings = 8, 4
    verts = [(0.4 * math.cos(2 * math.pi * s / seg), 0.4 * math.sin(2 * math.pi * s / seg), 3.0 * r / (rings - 1))
             for r in range(rings) for s in range(seg)]
    faces = [(r * seg + s, r * seg + (s + 1) % seg, (r + 1) * seg + (s + 1) % seg, (r + 1) * seg + s)
             for r in range(rings - 1) for s in range(seg)]
    mesh = bpy.data.meshes.new("ColumnMesh")
    mesh.from_pydata(verts, [], faces)
    col = mesh_object("Column", mesh, (0, 0, 0), parent=rig)
    lower, upper = col.vertex_groups.new(name="Lower"), col.vertex_groups.new(name="Upper")
    for v in mesh.vertices:
        w = min(max(v.co.z / 3.0, 0.0), 1.0)
        lower.add([v.index], 1.0 - w, "REPLACE")
        upper.add([v.index], w, "REPLACE")
    mod = col.modifiers.new("Armature", "ARMATURE")
    mod.object = rig
    rig.animation_data_create()
    rig.animation_data.action = bpy.data.actions.new("RigAction")
    pb = rig.pose.bones["Upper"]
    pb.rotation_mode = "XYZ"
    for f, a in ((0, 0), (10, 60), (20, -30)):
        pb.rotation_euler = deg(a, 0, 0)
        pb.keyframe_insert("rotation_euler", frame=f)
    for c in rig.animation_data.action.fcurves:
        for p in c.keyframe_points:
            p.interpolation = "LINEAR"
    return dict(sampled=False)


SCENES = {
    "hierarchy": scene_hierarchy,
    "instances": scene_instances,
    "animation": scene_animation,
    "animation_sampled": scene_animation_sampled,
    "animation_approx": scene_animation_approx,
    "camera_lights": scene_camera_lights,
    "materials": scene_materials,
    "bigmesh": scene_bigmesh,
    "deform": scene_deform,
}


# --- export and oracle --------------------------------------------------------

def export(path, fmt, sampled):
    bpy.context.scene.frame_set(0)
    bpy.ops.export_scene.gltf(
        filepath=path, export_format=fmt, export_yup=True, export_apply=False,
        export_cameras=True, export_lights=True, export_texcoords=True, export_normals=True,
        export_materials="EXPORT", export_image_format="AUTO", export_extras=False,
        export_animations=True, export_frame_range=True, export_frame_step=1,
        export_force_sampling=sampled, export_nla_strips=False,
        export_nla_strips_merged_animation_name="Animation", export_optimize_animation_size=False,
        export_current_frame=False, export_skins=True, export_morph=True, export_morph_normal=True,
        use_selection=False, will_save_settings=False)


def world_points(obj, depsgraph):
    ev = obj.evaluated_get(depsgraph)
    mesh = ev.to_mesh()
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float64)
    mesh.vertices.foreach_get("co", co)
    mesh.calc_loop_triangles()
    tris = len(mesh.loop_triangles)
    m = np.array(ev.matrix_world, dtype=np.float64)
    pts = co.reshape(-1, 3) @ m[:3, :3].T + m[:3, 3]
    ev.to_mesh_clear()
    return pts, tris


def oracle(scene):
    out = {"source": "blender %s (depsgraph)" % bpy.app.version_string, "fps": FPS,
           "frames": list(range(scene.frame_start, scene.frame_end + 1)), "meshes": {}, "views": {}}
    for frame in out["frames"]:
        scene.frame_set(frame)
        dg = bpy.context.evaluated_depsgraph_get()
        for obj in sorted(scene.objects, key=lambda o: o.name):
            if obj.type == "MESH":
                pts, tris = world_points(obj, dg)
                entry = out["meshes"].setdefault(obj.name, {"triangles": tris, "frames": []})
                entry["frames"].append([round(float(c), 7) for c in pts.ravel()])
            elif obj.type in ("CAMERA", "LIGHT"):
                m = obj.evaluated_get(dg).matrix_world
                d = -(m.to_3x3() @ Vector((0, 0, 1))).normalized()
                kind = "camera" if obj.type == "CAMERA" else "light"
                entry = out["views"].setdefault(obj.name, {"kind": kind, "frames": []})
                entry["frames"].append([round(float(c), 7) for c in tuple(m.translation) + tuple(d)])
    return out


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    outdir = os.path.abspath(argv[0])
    only = argv[argv.index("--only") + 1].split(",") if "--only" in argv else list(SCENES)
    os.makedirs(outdir, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        for name in only:
            build = SCENES[name]
            settings = build(work) if name == "materials" else build()
            scene = bpy.context.scene
            export(os.path.join(outdir, name + ".glb"), "GLB", settings["sampled"])
            if settings.get("gltf", True):
                export(os.path.join(outdir, name + ".gltf"), "GLTF_SEPARATE", settings["sampled"])
            if settings.get("embedded"):  # buffers and images as data URIs
                export(os.path.join(outdir, name + ".embedded.gltf"), "GLTF_EMBEDDED", settings["sampled"])
            with open(os.path.join(outdir, name + ".blender.json"), "w") as f:
                json.dump(oracle(scene), f, separators=(",", ":"))
                f.write("\n")
            print("made", name, flush=True)


main()
