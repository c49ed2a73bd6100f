# SPDX-License-Identifier: BSD-3-Clause
# Run by Blender (headless, factory settings) for obj:blender: builds a scene,
# exports it with Blender's own OBJ exporter (Y up, smooth groups, materials,
# the texture copied), and writes what Blender itself says of that scene, in
# its own Z-up world coordinates, for test_obj to compare the import with:
#   object NAME TRIANGLES XMIN YMIN ZMIN XMAX YMAX ZMAX
#   edge NAME X0 Y0 Z0 X1 Y1 Z1 SMOOTH       (every edge between two faces)
#   material NAME R G B TEXTURE              (TEXTURE "-" for none)
import os
import sys

import bpy

out = sys.argv[sys.argv.index("--") + 1]
os.makedirs(out, exist_ok=True)
bpy.ops.wm.read_factory_settings(use_empty=True)

# A smooth ball whose equator is a sharp edge: two smooth groups, a hard seam.
bpy.ops.mesh.primitive_uv_sphere_add(segments=16, ring_count=8, radius=1.5, location=(3, 1, 2))
ball = bpy.context.active_object
ball.name = "Ball"
bpy.ops.object.shade_smooth()
for e in ball.data.edges:
    a, b = (ball.data.vertices[i].co for i in e.vertices)
    if abs(a.z) < 1e-6 and abs(b.z) < 1e-6:
        e.use_edge_sharp = True
# A flat, turned crate with two materials on alternate sides and a long name.
bpy.ops.mesh.primitive_cube_add(size=2, location=(-2, 0, 1), rotation=(0.3, 0, 0.5))
crate = bpy.context.active_object
crate.name = "CrateWithLongName"
wood = bpy.data.materials.new("Wood")
wood.diffuse_color = (0.8, 0.5, 0.2, 1)
metal = bpy.data.materials.new("Metal")
metal.diffuse_color = (0.3, 0.3, 0.35, 1)
crate.data.materials.append(wood)
crate.data.materials.append(metal)
for p in crate.data.polygons:
    p.material_index = p.index % 2
# The ball textured with an image file Blender writes.
image = bpy.data.images.new("checker", 8, 8)
image.generated_type = "UV_GRID"
image.filepath_raw = os.path.join(out, "checker_texture.png")
image.file_format = "PNG"
image.save()
painted = bpy.data.materials.new("Painted")
painted.use_nodes = True
nodes = painted.node_tree.nodes
tex = nodes.new("ShaderNodeTexImage")
tex.image = image
painted.node_tree.links.new(tex.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
ball.data.materials.append(painted)

obj_path = os.path.join(out, "scene.obj")
bpy.ops.wm.obj_export(filepath=obj_path, export_smooth_groups=True, export_materials=True,
                      path_mode="RELATIVE")

lines = []
for ob in (ball, crate):
    mesh = ob.data
    world = [ob.matrix_world @ v.co for v in mesh.vertices]
    triangles = sum(len(p.vertices) - 2 for p in mesh.polygons)
    lo = [min(w[k] for w in world) for k in range(3)]
    hi = [max(w[k] for w in world) for k in range(3)]
    lines.append("object %s %d %s" % (ob.name, triangles, " ".join("%.6f" % x for x in lo + hi)))
    faces_of = {}
    for p in mesh.polygons:
        for key in p.edge_keys:
            faces_of.setdefault(key, []).append(p)
    for e in mesh.edges:
        faces = faces_of.get(e.key, [])
        if len(faces) != 2:
            continue
        smooth = faces[0].use_smooth and faces[1].use_smooth and not e.use_edge_sharp
        a, b = (world[i] for i in e.vertices)
        lines.append("edge %s %s %d" % (ob.name, " ".join("%.6f" % x for x in list(a) + list(b)), smooth))
for m in (wood, metal):
    lines.append("material %s %.6f %.6f %.6f -" % (m.name, *m.diffuse_color[:3]))
lines.append("material Painted - - - checker_texture.png")
with open(os.path.join(out, "expect.txt"), "w") as f:
    f.write("\n".join(lines) + "\n")
