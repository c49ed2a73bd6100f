# SPDX-License-Identifier: BSD-3-Clause
"""Render an import with Workbench (under Xvfb: Workbench needs an OpenGL
context) from the view vtk_importer's render test takes of the same file
(vtk_importer/tests/test_importer_render.py: eye 2.2 diagonals out along
(0.8, -1.1, 0.7), 30 degrees vertical, 240 x 240, background 0.1 0.2 0.3),
and check the picture: the model where its bounding box projects, the
background in the corners.
blender -b --factory-startup --python-exit-code 1 --python render.py -- PACKAGE ADDON MODEL OUT.png"""
import math
import sys

package, addon, model, out = sys.argv[sys.argv.index("--") + 1:][:4]
sys.path[:0] = [package, addon]

import bpy  # noqa: E402
import numpy as np  # noqa: E402
from mathutils import Vector  # noqa: E402

import io_scene_3ds_lib3dsc  # noqa: E402

io_scene_3ds_lib3dsc.register()
bpy.data.batch_remove(list(bpy.data.objects))
assert bpy.ops.import_scene.lib3dsc_3ds(filepath=model) == {"FINISHED"}
dg = bpy.context.evaluated_depsgraph_get()
pts = []
for o in bpy.data.objects:
    if o.type == "MESH":
        pts += [o.matrix_world @ v.co for v in o.evaluated_get(dg).data.vertices]
lo = Vector([min(p[k] for p in pts) for k in range(3)])
hi = Vector([max(p[k] for p in pts) for k in range(3)])
centre, size = (lo + hi) / 2, (hi - lo).length
eye = centre + 2.2 * size * Vector((0.8, -1.1, 0.7)).normalized()
cam = bpy.data.objects.new("view", bpy.data.cameras.new("view"))
bpy.context.scene.collection.objects.link(cam)
cam.location = eye
cam.rotation_mode = "QUATERNION"
cam.rotation_quaternion = (centre - eye).to_track_quat("-Z", "Y")
cam.data.sensor_fit = "VERTICAL"
cam.data.angle = math.radians(30)
cam.data.clip_end = 10 * size
scene = bpy.context.scene
scene.camera = cam
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "TEXTURE"
scene.world = scene.world or bpy.data.worlds.new("World")
# VTK's background is display values: Blender's world colour is linear (sRGB view)
scene.world.color = [((c + 0.055) / 1.055) ** 2.4 for c in (0.1, 0.2, 0.3)]
scene.view_settings.view_transform = "Standard"
scene.render.resolution_x = scene.render.resolution_y = 240
scene.render.resolution_percentage = 100
scene.render.film_transparent = False
scene.render.filepath = out
bpy.ops.render.render(write_still=True)

img = bpy.data.images.load(out)
px = np.array(img.pixels[:]).reshape(240, 240, 4)[:, :, :3]
bg = np.array([0.1, 0.2, 0.3])
corners = [px[2, 2], px[2, -3], px[-3, 2], px[-3, -3]]
assert all(np.abs(c - bg).max() < 2 / 255 for c in corners), corners
centre_px = px[118:122, 118:122].reshape(-1, 3)
assert all(np.abs(c - bg).max() > 0.1 for c in centre_px), centre_px
print(f"rendered {out}: model at the centre, background in the corners")
