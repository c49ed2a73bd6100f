# SPDX-License-Identifier: BSD-3-Clause
"""Run by Blender headless (gltf:import:blender): a scene built by script (a
hierarchy, a smooth sphere, a linked duplicate with rotation and non-uniform
scale, a mirrored linked duplicate), exported by Blender's own glTF exporter
(io_scene_gltf2), and Blender's world-space triangles (Z up, as 3DS; each wound as its front face) as JSON,
the oracle the import's drawing is checked against.
Usage: blender -b --factory-startup --python blender_scene.py -- OUT.glb OUT.json"""
import json
import sys

import bpy

out_glb, out_json = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
bpy.ops.mesh.primitive_cube_add(size=2, location=(1, 2, 3))
base = bpy.context.object
base.name = "Base"
bpy.ops.mesh.primitive_uv_sphere_add(segments=16, ring_count=8, radius=1, location=(0, 0, 4))
ball = bpy.context.object
ball.name = "Ball"
ball.parent = base
bpy.ops.object.shade_smooth()
twin = ball.copy()                     # linked duplicate: one mesh, two objects
twin.name = "Ball2"
twin.location = (3, 0, 0)
twin.rotation_euler = (0.3, 0.2, 0.1)
twin.scale = (1, 2, 1)
scene.collection.objects.link(twin)
mirror = bpy.data.objects.new("Mirror", base.data)
mirror.location = (-4, 0, 0)
mirror.scale = (-1, 1, 1)
scene.collection.objects.link(mirror)
# a textured material on the sphere: an 8 x 8 image Blender embeds in the .glb
image = bpy.data.images.new("Checker", 8, 8)
image.pixels = [float((x + y) % 2) if c < 3 else 1.0 for y in range(8) for x in range(8) for c in range(4)]
image.file_format = 'PNG'
image.pack()
mat = bpy.data.materials.new("Checkered")
mat.use_nodes = True
tex = mat.node_tree.nodes.new("ShaderNodeTexImage")
tex.image = image
bsdf = mat.node_tree.nodes["Principled BSDF"]
mat.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
bsdf.inputs["Roughness"].default_value = 0.25
ball.data.materials.append(mat)
bpy.context.view_layer.update()
triangles = []
depsgraph = bpy.context.evaluated_depsgraph_get()
for ob in scene.objects:
    if ob.type != 'MESH':
        continue
    me = ob.evaluated_get(depsgraph).to_mesh()
    me.calc_loop_triangles()
    w = ob.matrix_world
    for t in me.loop_triangles:
        corners = [list(w @ me.vertices[v].co) for v in t.vertices]
        if w.determinant() < 0:        # a mirrored object's front faces wind the other way in world space
            corners.reverse()
        triangles.append(corners)
with open(out_json, "w") as f:
    json.dump({"triangles": triangles, "meshes": len(bpy.data.meshes)}, f)
bpy.ops.export_scene.gltf(filepath=out_glb, export_format='GLB')
