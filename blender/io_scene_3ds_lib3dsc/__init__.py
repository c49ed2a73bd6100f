# SPDX-License-Identifier: BSD-3-Clause
"""File > Import > 3D Studio (.3ds, .prj) and File > Export > 3D Studio (.3ds)
on lib3dsc (the Python package `lib3dsc`, which holds every format rule; this
add-on only maps between it and Blender data)."""

bl_info = {
    "name": "3D Studio (.3ds) via lib3dsc",
    "author": "the lib3dsc developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > 3D Studio (.3ds, .prj), File > Export > 3D Studio (.3ds)",
    "description": "Import and export 3D Studio scenes with the keyframer's animation, through lib3dsc",
    "category": "Import-Export",
}

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper, orientation_helper


def _options(op):
    """The operator's options as keywords of the load or save function."""
    return op.as_keywords(ignore=("filepath", "filter_glob", "check_existing"))


def _draw(op, context):
    layout = op.layout
    layout.use_property_split = True
    for prop in op.shown:
        layout.prop(op, prop)


@orientation_helper(axis_forward="Y", axis_up="Z")
class ImportLib3dsc(bpy.types.Operator, ImportHelper):
    """Import a 3D Studio .3ds or .prj file (lib3dsc)"""
    bl_idname = "import_scene.lib3dsc_3ds"
    bl_label = "Import 3D Studio"
    bl_options = {"REGISTER", "UNDO", "PRESET"}

    filename_ext = ".3ds"
    filter_glob: StringProperty(default="*.3ds;*.3DS;*.prj;*.PRJ", options={"HIDDEN"})

    global_scale: FloatProperty(name="Scale", description="Scale the whole scene by this", default=1.0,
                                min=1e-6, max=1e6, soft_min=0.001, soft_max=1000.0)
    use_master_scale: BoolProperty(
        name="Apply Master Scale",
        description="Multiply by the file's MASTER_SCALE (the length of one 3D Studio unit)", default=False)
    placement: EnumProperty(
        name="Placement",
        items=(("KEYFRAMER", "Keyframer", "Objects, hierarchy and animation as 3D Studio's keyframer plays them"),
               ("AS_STORED", "As Stored", "Each mesh once, where the file stores it; no hierarchy, no animation")),
        default="KEYFRAMER")
    use_animation: BoolProperty(name="Animation",
                                description="Key every node over the segment (else the segment start only)",
                                default=True)
    smoothing: EnumProperty(
        name="Smoothing",
        items=(("NORMALS", "Custom Normals", "Smoothing groups as custom split normals: 3D Studio's normals exactly"),
               ("SHARP_EDGES", "Sharp Edges", "Edges between faces sharing no smoothing group sharp, Blender's "
                "normals between (faster on large meshes)")),
        default="NORMALS")
    image_search_paths: StringProperty(
        name="Image Search Paths",
        description="Folders to look for texture files in after the model's own, separated by ';'", default="")

    shown = ("global_scale", "use_master_scale", "axis_forward", "axis_up", "placement", "use_animation",
             "smoothing", "image_search_paths")

    def execute(self, context):
        from . import import_3ds
        return import_3ds.load_operator(self, context, self.filepath, **_options(self))

    draw = _draw


@orientation_helper(axis_forward="Y", axis_up="Z")
class ExportLib3dsc(bpy.types.Operator, ExportHelper):
    """Export the scene (or the selection) to a 3D Studio .3ds file (lib3dsc)"""
    bl_idname = "export_scene.lib3dsc_3ds"
    bl_label = "Export 3D Studio"
    bl_options = {"PRESET"}

    filename_ext = ".3ds"
    filter_glob: StringProperty(default="*.3ds;*.3DS", options={"HIDDEN"})

    use_selection: BoolProperty(name="Selection Only", description="Export the selected objects only",
                                default=False)
    global_scale: FloatProperty(name="Scale", description="Scale the whole scene by this", default=1.0,
                                min=1e-6, max=1e6, soft_min=0.001, soft_max=1000.0)
    use_mesh_modifiers: BoolProperty(name="Apply Modifiers", description="Write meshes with their modifiers",
                                     default=True)
    use_animation: BoolProperty(
        name="Animation", description="Key every moving object, camera and light at each frame of the scene's "
        "range (else the current frame only)", default=True)

    shown = ("use_selection", "global_scale", "axis_forward", "axis_up", "use_mesh_modifiers", "use_animation")

    def execute(self, context):
        from . import export_3ds
        return export_3ds.save_operator(self, context, self.filepath, **_options(self))

    draw = _draw


def menu_import(self, context):
    self.layout.operator(ImportLib3dsc.bl_idname, text="3D Studio (.3ds, .prj)")


def menu_export(self, context):
    self.layout.operator(ExportLib3dsc.bl_idname, text="3D Studio (.3ds)")


OPERATORS = (ImportLib3dsc, ExportLib3dsc)
MENUS = ((bpy.types.TOPBAR_MT_file_import, menu_import), (bpy.types.TOPBAR_MT_file_export, menu_export))


def register():
    for cls in OPERATORS:
        bpy.utils.register_class(cls)
    for menu, func in MENUS:
        menu.append(func)


def unregister():
    for menu, func in MENUS:
        menu.remove(func)
    for cls in reversed(OPERATORS):
        bpy.utils.unregister_class(cls)
