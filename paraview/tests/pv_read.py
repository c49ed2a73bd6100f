# pvbatch pv_read.py PLUGIN|- DATA_DIR EXPECTED_JSONL FILE... [--invalid FILE...]
# Opens each FILE through ParaView's reader factory and checks what the plugin produced against
# data/expected.jsonl; each --invalid FILE must fail with the parser's message and no output.
import math
import sys

from paraview import servermanager, simple
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import pvtest
from pvtest import check
from reference import close, expected


def polydata_of(pdc):
    return [(name, pd) for _, name, parts in pvtest.partitions(pdc) for pd in parts]


def check_default(path, want):
    """Placement AsStored: the file's meshes, against the stored counts and bounds."""
    reader = pvtest.open_3ds(path, Placement="AsStored")
    pdc = pvtest.local_output(reader)
    check(pdc.IsA("vtkPartitionedDataSetCollection"), "%s: output is %s" % (path, pdc.GetClassName()))
    parts = pvtest.partitions(pdc)
    check(len(parts) == want["meshes"], "%s: %d partitioned datasets, expected %d meshes"
          % (path, len(parts), want["meshes"]))
    names = [name for _, name, _ in parts]
    check(all(names), "%s: unnamed partitioned dataset in %s" % (path, names))
    meshes = polydata_of(pdc)
    check(len(meshes) == want["meshes"], "%s: %d polydata" % (path, len(meshes)))
    cells = sum(pd.GetNumberOfCells() for _, pd in meshes)
    points = sum(pd.GetNumberOfPoints() for _, pd in meshes)
    check(cells == want["faces"], "%s: %d cells, expected %d faces" % (path, cells, want["faces"]))
    check(points >= want["vertices"], "%s: %d points < %d vertices" % (path, points, want["vertices"]))
    info = reader.GetDataInformation()
    check(info.GetNumberOfCells() == want["faces"], "%s: data information says %d cells"
          % (path, info.GetNumberOfCells()))
    if want["bbox"]:
        bounds = info.GetBounds()
        got = [bounds[0], bounds[2], bounds[4], bounds[1], bounds[3], bounds[5]]
        check(all(close(g, w) for g, w in zip(got, want["bbox"])),
              "%s: bounds %s, expected %s" % (path, got, want["bbox"]))
    uv_points = unit_normals = used_points = 0
    for name, pd in meshes:
        normals = pd.GetPointData().GetNormals()
        if pd.GetNumberOfCells():
            check(normals is not None and normals.GetNumberOfTuples() == pd.GetNumberOfPoints(),
                  "%s/%s: no normals per point" % (path, name))
            used = set()
            ids = pd.GetPolys().GetConnectivityArray()
            for k in range(ids.GetNumberOfValues()):
                used.add(ids.GetValue(k))
            for p in used:
                n = normals.GetTuple3(p)
                length = math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
                # zero only where every face at the point has no area
                check(abs(length - 1.0) < 1e-4 or length == 0.0,
                      "%s/%s: normal %d is %s" % (path, name, p, n))
                unit_normals += length > 0.0
                used_points += 1
        tcoords = pd.GetPointData().GetTCoords()
        if tcoords is not None:
            check(tcoords.GetNumberOfComponents() == 2 and
                  tcoords.GetNumberOfTuples() == pd.GetNumberOfPoints(),
                  "%s/%s: texture coordinates do not match the points" % (path, name))
            uv_points += pd.GetNumberOfPoints()
    check((uv_points > 0) == (want["texcoords"] > 0) and uv_points >= want["texcoords"],
          "%s: %d points with texture coordinates, the file has %d" % (path, uv_points, want["texcoords"]))
    check(unit_normals >= 0.9 * used_points, "%s: only %d of %d used points have a unit normal"
          % (path, unit_normals, used_points))
    materials = pdc.GetFieldData().GetAbstractArray("MaterialNames")
    count = materials.GetNumberOfValues() if materials is not None else 0
    check(count >= want["materials"], "%s: %d materials, expected %d" % (path, count, want["materials"]))
    check_table_in_partitions(reader, path, count)
    print("%s: %d meshes %s, %d points, %d cells, %d with UVs, %d/%d unit normals, %d materials"
          % (path, len(parts), names[:4] + (["..."] if len(names) > 4 else []), points, cells,
             uv_points, unit_normals, used_points, count), flush=True)


def check_table_in_partitions(reader, path, count):
    """The plugin's default keeps the material table in the collection only; every face's
    MaterialIndex is a row of it.  MaterialTableInPartitions=1 puts the same table on every
    partition, and 0 takes it off again."""
    def tables(pdc):
        return [pd.GetFieldData().GetAbstractArray("MaterialNames") for _, pd in polydata_of(pdc)]
    pdc = pvtest.local_output(reader)
    check(all(t is None for t in tables(pdc)), "%s: a partition has the material table by default" % path)
    for _, pd in polydata_of(pdc):
        index = pd.GetCellData().GetArray("MaterialIndex")
        top = index.GetRange()[1] if index is not None and index.GetNumberOfTuples() else -1
        check(top < count, "%s: MaterialIndex %d beyond the collection's %d materials" % (path, top, count))
    reader.MaterialTableInPartitions = 1
    reader.UpdatePipeline()
    pdc = pvtest.local_output(reader)
    names = [pdc.GetFieldData().GetAbstractArray("MaterialNames").GetValue(k) for k in range(count)]
    for t in tables(pdc):
        check(t is not None and [t.GetValue(k) for k in range(t.GetNumberOfValues())] == names,
              "%s: MaterialTableInPartitions=1 gives a partition another table" % path)
    reader.MaterialTableInPartitions = 0
    reader.UpdatePipeline()
    check(all(t is None for t in tables(pvtest.local_output(reader))),
          "%s: MaterialTableInPartitions=0 leaves a partition's table" % path)


def check_file_vertices(path, want):
    """ComputeNormals off, Placement AsStored: exactly the file's vertices and UVs."""
    reader = pvtest.open_3ds(path, ComputeNormals=0, Placement="AsStored")
    meshes = polydata_of(pvtest.local_output(reader))
    points = sum(pd.GetNumberOfPoints() for _, pd in meshes)
    uvs = sum(pd.GetPointData().GetTCoords().GetNumberOfTuples() for _, pd in meshes
              if pd.GetPointData().GetTCoords() is not None)
    check(points == want["vertices"], "%s: ComputeNormals=0 gives %d points, expected %d"
          % (path, points, want["vertices"]))
    check(uvs == want["texcoords"], "%s: ComputeNormals=0 gives %d UVs, expected %d"
          % (path, uvs, want["texcoords"]))
    check(all(pd.GetPointData().GetNormals() is None for _, pd in meshes),
          "%s: normals although ComputeNormals=0" % path)


def check_invalid(path):
    """The reader, created by hand, reports the parser's error; the factory does not claim
    files that do not start with a 3DS root."""
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    claimed = factory.CanReadFile(path, servermanager.ActiveConnection.Session)
    starts_3ds = pvtest.starts_like_3ds(path)
    check(bool(claimed) == starts_3ds, "%s: reader factory says CanReadFile=%s" % (path, claimed))
    messages = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(messages)
    try:
        reader = simple.Autodesk3DSReader(FileName=path)
        reader.UpdatePipeline()
    finally:
        vtkOutputWindow.SetInstance(previous)
    text = messages.GetOutput()
    check(reader.GetDataInformation().GetNumberOfPoints() == 0, "%s: output although invalid" % path)
    line = next((l for l in text.splitlines() if "vtk3DSReader (" in l and "offset " in l), None)
    check(line is not None, "%s: no parser message (offset, chunk path) in:\n%s" % (path, text))
    print("%s: %s by the factory, rejected by the reader: %s"
          % (path, "claimed" if claimed else "not claimed", line.split("): ", 1)[1]), flush=True)


def main(argv):
    plugin, data_dir, jsonl = argv[1:4]
    rest = argv[4:]
    split = rest.index("--invalid") if "--invalid" in rest else len(rest)
    good, bad = rest[:split], rest[split + 1:]
    check(good or bad, "no files given")
    pvtest.load_plugin(plugin)
    for path in good:
        want = expected(jsonl, data_dir, path)
        check_default(path, want)
        check_file_vertices(path, want)
    for path in bad:
        check_invalid(path)
    print("OK %d files, %d rejected" % (len(good), len(bad)), flush=True)


main(sys.argv)
