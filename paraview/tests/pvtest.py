# Shared by the pvbatch test scripts: plugin loading, opening through the reader factory and
# the reader's local output.
from checking import Checks
from paraview import servermanager, simple
from paraview.simple import LoadPlugin, OpenDataFile

READER_XML_NAME = "lib3dscReader"

# A failed check ends the script: what follows uses what it checked.
checks = Checks()
check = checks.require


def load_plugin(arg):
    """Loads the plugin .so, or relies on PV_PLUGIN_PATH autoloading when arg is '-'."""
    if arg != "-":
        LoadPlugin(arg, remote=False)  # adds the constructors to paraview.simple itself
    check(hasattr(simple, "Autodesk3DSReader"), "paraview.simple has no Autodesk3DSReader")
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    factory.UpdateAvailableReaders()  # filled lazily; an autoloaded plugin is not in it yet
    types = factory.GetSupportedFileTypes(servermanager.ActiveConnection.Session)
    check("3D Studio files (*.3ds *.prj *.mli)" in types,
          "File > Open does not list '3D Studio files (*.3ds *.prj *.mli)': " + types)


def starts_like_3ds(path):
    """Root chunk id 4D4D, C23D or 3DAA with a length of at least 6, as vtk3DSReader::CanReadFile."""
    with open(path, "rb") as f:
        head = f.read(6)
    return (len(head) == 6 and head[:2] in (b"\x4d\x4d", b"\x3d\xc2", b"\xaa\x3d")
            and int.from_bytes(head[2:], "little") >= 6)


def open_3ds(path, **properties):
    """OpenDataFile, asserting the reader factory chose our reader."""
    reader = OpenDataFile(path)
    check(reader is not None, "OpenDataFile(%s) found no reader" % path)
    name = reader.GetXMLName()
    check(name == READER_XML_NAME, "OpenDataFile(%s) chose %s, not %s" % (path, name, READER_XML_NAME))
    for key, value in properties.items():
        setattr(reader, key, value)
    reader.UpdatePipeline()
    return reader


def local_output(reader):
    """The vtkPartitionedDataSetCollection this process's reader produced."""
    return reader.GetClientSideObject().GetOutputDataObject(0)


def partitions(pdc):
    """(index, name, [polydata...]) per partitioned dataset."""
    result = []
    for i in range(pdc.GetNumberOfPartitionedDataSets()):
        meta = pdc.GetMetaData(i) if pdc.HasMetaData(i) else None
        name = meta.Get(pdc.NAME()) if meta is not None and meta.Has(pdc.NAME()) else None
        pds = pdc.GetPartitionedDataSet(i)
        parts = [pds.GetPartition(k) for k in range(pds.GetNumberOfPartitions())]
        result.append((i, name, [p for p in parts if p is not None]))
    return result


def face_materials(pdc, pd):
    """Each face's material name (None: no material) by MaterialIndex, in the partition's own
    material table, else the collection's (the plugin's default); None without either."""
    index = pd.GetCellData().GetArray("MaterialIndex")
    names = pd.GetFieldData().GetAbstractArray("MaterialNames") or pdc.GetFieldData().GetAbstractArray("MaterialNames")
    if index is None or names is None:
        return None
    return [names.GetValue(int(index.GetValue(k))) if index.GetValue(k) >= 0 else None
            for k in range(index.GetNumberOfTuples())]


def pixels(png):
    """The PNG's pixels as (r, g, b), row by row from the bottom (VTK's image order)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    step = scalars.GetNumberOfComponents()
    data = bytes(memoryview(scalars))
    return [tuple(data[k:k + 3]) for k in range(0, len(data), step)]


def image_size(png):
    """(width, height) of a PNG, from its header."""
    with open(png, "rb") as f:
        head = f.read(24)
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
