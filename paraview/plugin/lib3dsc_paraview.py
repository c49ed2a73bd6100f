# SPDX-License-Identifier: BSD-3-Clause
"""Show a 3DS scene read by the lib3dsc ParaView plugin with its materials (pvpython, pvbatch).

Installed in python/ below the plugin's folder (lib3dsc.so); ParaView's Python comes with Debian's python3-paraview.

    import sys; sys.path.insert(0, "<the plugin's folder>/python")
    import lib3dsc_paraview
    from paraview import simple
    lib3dsc_paraview.load_plugin()
    scene = simple.OpenDataFile("model.3ds")
    lib3dsc_paraview.show_scene(scene, simple.GetActiveViewOrCreate("RenderView"))

show_scene colours every face by the reader's MaterialColor array (its diffuse colour) with Map
Scalars off, and draws the faces of each material with a texture file (the reader's
MaterialTextureFiles) with that texture instead.  The pipeline splits the faces where the data
is and the client learns only the texture file names (tested in builtin and MPI pvbatch).  The texture maps' U/V scale, offset and rotation are not applied.
"""
import os

from paraview import simple

COLOR_ARRAY = "MaterialColor"


def load_plugin(remote=False):
    """Loads the plugin installed beside this file."""
    simple.LoadPlugin(os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "lib3dsc.so"),
                      remote=remote)


def texture_files(source):
    """{material index: texture file} the reader found in its last update (ResolveTextures)."""
    source.UpdatePropertyInformation()
    return {m: path for m, path in enumerate(source.GetProperty("MaterialTextureFiles")) if path}


def material_faces(proxy, material, invert=False):
    """A Threshold of proxy's faces of one material (invert: all the others)."""
    faces = simple.Threshold(Input=proxy, Scalars=["CELLS", "MaterialIndex"])
    # set after creation: given to Threshold(), a bound equal to the default is reset to the range
    faces.ThresholdMethod = "Between"
    faces.LowerThreshold = faces.UpperThreshold = material
    faces.Invert = 1 if invert else 0
    return faces


def _look(rep, lit, texture):
    if texture is not None:
        simple.ColorBy(rep, ("POINTS", None))
        rep.AmbientColor = rep.DiffuseColor = [1.0, 1.0, 1.0]  # the texels as they are
        rep.Texture = texture
    else:
        simple.ColorBy(rep, ("CELLS", COLOR_ARRAY))
        rep.MapScalars = 0  # the array holds the colours themselves
    if not lit:  # the colours exactly as stored, no shading
        rep.Ambient, rep.Diffuse, rep.Specular = 1.0, 0.0, 0.0
    return rep


def show_scene(source, view=None, textures=True, lit=True):
    """Shows source (the lib3dsc reader, MaterialColors on, and ResolveTextures on for textures)
    in view: each textured material's faces textured (a Threshold of MaterialIndex each), the
    other faces in their material's colour; source's own representation is hidden when textures
    split it.  lit False draws the colours and texels unshaded (ambient 1, diffuse 0).  Returns
    the representations made.  A mesh without texture coordinates cannot place a texture on its
    faces of a textured material."""
    view = view or simple.GetActiveViewOrCreate("RenderView")
    source.UpdatePipeline()
    files = texture_files(source) if textures else {}
    if not files:
        return [_look(simple.Show(source, view), lit, None)]
    shown, rest = [], source
    for material, path in sorted(files.items()):
        texture = simple.CreateTexture(path)
        shown.append(_look(simple.Show(material_faces(source, material), view), lit, texture))
        rest = material_faces(rest, material, invert=True)
    shown.append(_look(simple.Show(rest, view), lit, None))
    simple.Hide(source, view)
    return shown
