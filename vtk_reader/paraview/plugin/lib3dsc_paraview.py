# SPDX-License-Identifier: BSD-3-Clause
"""Show a 3DS scene read by the lib3dsc ParaView plugin with its materials (pvpython, pvbatch).

Installed next to the plugin (lib3dsc.so); ParaView's Python comes with Debian's python3-paraview.

    import sys; sys.path.insert(0, "<the plugin's folder>")
    import lib3dsc_paraview
    from paraview import simple
    lib3dsc_paraview.load_plugin()
    scene = simple.OpenDataFile("model.3ds")
    lib3dsc_paraview.show_scene(scene, simple.GetActiveViewOrCreate("RenderView"))

show_scene colours every face by the reader's MaterialColor array (its diffuse colour) with Map
Scalars off, and shows the faces of a block's textured material (the reader's TextureFile and
TextureMaterial field data) with that texture instead.  The texture maps' U/V scale, offset and
rotation are not applied.
"""
import os

from paraview import servermanager, simple

COLOR_ARRAY = "MaterialColor"


def load_plugin(remote=False):
    """Loads the plugin installed beside this file."""
    simple.LoadPlugin(os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib3dsc.so"),
                      remote=remote)


def _collection(source):
    """The reader's whole output where this script runs: the local object in a serial builtin
    session, else fetched (all ranks' blocks gathered; it moves the data to this client)."""
    pm = servermanager.vtkProcessModule.GetProcessModule()
    if not servermanager.ActiveConnection.IsRemote() and pm.GetNumberOfLocalPartitions() == 1:
        return source.GetClientSideObject().GetOutputDataObject(0)
    return servermanager.Fetch(source)


def _selectors(collection):
    """ExtractBlock's selector (ParaView's "Hierarchy") of each partitioned dataset, by index."""
    from vtkmodules.vtkCommonDataModel import vtkDataAssembly, vtkDataAssemblyUtilities
    hierarchy = vtkDataAssembly()
    vtkDataAssemblyUtilities.GenerateHierarchy(collection, hierarchy)
    root = hierarchy.GetRootNode()
    return [hierarchy.GetNodePath(hierarchy.GetChild(root, i))
            for i in range(hierarchy.GetNumberOfChildren(root))]


def textured_blocks(source):
    """[(block index, texture path, material index, whether other materials share the block)]
    for each block with a texture file and texture coordinates."""
    collection = _collection(source)
    result = []
    for index in range(collection.GetNumberOfPartitionedDataSets()):
        pds = collection.GetPartitionedDataSet(index)
        for k in range(pds.GetNumberOfPartitions() if pds else 0):
            pd = pds.GetPartition(k)
            if pd is None:
                continue
            files = pd.GetFieldData().GetAbstractArray("TextureFile")
            owner = pd.GetFieldData().GetArray("TextureMaterial")
            if files is None or owner is None or not files.GetValue(0):
                continue
            if pd.GetPointData().GetTCoords() is None:
                continue
            material = int(owner.GetValue(0))
            low, high = pd.GetCellData().GetArray("MaterialIndex").GetRange()
            result.append((index, files.GetValue(0), material, (low, high) != (material, material)))
            break
    return result


def _look(rep, lit, textured=False):
    if textured:
        simple.ColorBy(rep, ("POINTS", None))
        rep.AmbientColor = rep.DiffuseColor = [1.0, 1.0, 1.0]
    else:
        simple.ColorBy(rep, ("CELLS", COLOR_ARRAY))
        rep.MapScalars = 0  # the array holds the colours themselves
    if not lit:  # the colours exactly as stored, no shading
        rep.Ambient, rep.Diffuse, rep.Specular = 1.0, 0.0, 0.0
    return rep


def show_scene(source, view=None, textures=True, lit=True):
    """Shows source (the lib3dsc reader, MaterialColors on; ResolveTextures on for textures) in
    view with material colours and, when textures, the textured faces textured; hides source's
    own representation.  lit False shows the colours unshaded (ambient 1, diffuse 0).  Returns
    the representations made."""
    view = view or simple.GetActiveViewOrCreate("RenderView")
    source.UpdatePipeline()
    blocks = textured_blocks(source) if textures else []
    selectors = _selectors(_collection(source)) if blocks else []
    shown = []
    made = {}  # one texture object per file

    def show(proxy, textured_with=None):
        rep = _look(simple.Show(proxy, view), lit, textured_with is not None)
        if textured_with is not None:
            if textured_with not in made:
                made[textured_with] = simple.CreateTexture(textured_with)
            rep.Texture = made[textured_with]
        shown.append(rep)

    textured = set(index for index, _, _, _ in blocks)
    rest = [s for i, s in enumerate(selectors) if i not in textured]
    if not blocks:
        show(source)
        return shown
    simple.Hide(source, view)
    if rest:
        show(simple.ExtractBlock(Input=source, Selectors=rest))
    for index, path, material, mixed in blocks:
        block = simple.ExtractBlock(Input=source, Selectors=[selectors[index]])
        if not mixed:
            show(block, path)
            continue
        show(material_faces(block, material), path)
        show(material_faces(block, material, invert=True))
    return shown


def material_faces(proxy, material, invert=False):
    """A Threshold of proxy's faces of one material (invert: all the others)."""
    faces = simple.Threshold(Input=proxy, Scalars=["CELLS", "MaterialIndex"])
    # set after creation: given to Threshold(), a bound equal to the default is reset to the range
    faces.ThresholdMethod = "Between"
    faces.LowerThreshold = faces.UpperThreshold = material
    faces.Invert = 1 if invert else 0
    return faces
