# SPDX-License-Identifier: BSD-3-Clause
"""After blender/install.sh, in a Blender started with the user preferences
(no --factory-startup): the add-on is enabled, its entries are in File > Import
and File > Export, and it imports a file with the package install.sh put beside it.
blender -b --python-exit-code 1 --python installed.py -- MODEL SCRIPTS"""
import os
import sys

import bpy

model, scripts = sys.argv[sys.argv.index("--") + 1:][:2]
import lib3dsc  # noqa: E402  (from the user modules folder, not a build tree)

assert os.path.realpath(lib3dsc.__file__).startswith(os.path.realpath(scripts)), lib3dsc.__file__
assert "io_scene_3ds_lib3dsc" in bpy.context.preferences.addons, "add-on not enabled"
assert any(getattr(f, "__module__", "").startswith("io_scene_3ds_lib3dsc")
           for f in bpy.types.TOPBAR_MT_file_import._dyn_ui_initialize()), "no File > Import entry"
assert any(getattr(f, "__module__", "").startswith("io_scene_3ds_lib3dsc")
           for f in bpy.types.TOPBAR_MT_file_export._dyn_ui_initialize()), "no File > Export entry"
bpy.data.batch_remove(list(bpy.data.objects))
assert bpy.ops.import_scene.lib3dsc_3ds(filepath=model) == {"FINISHED"}
want = lib3dsc.read(model)
got = [o for o in bpy.data.objects if o.type == "MESH"]
assert len(got) == len(want.meshes), (len(got), len(want.meshes))
print(f"installed add-on imported {len(got)} meshes from {os.path.basename(model)}")
