"""vtk3DSReader and vtk3DSWriter through the Python wrapping: from lib3dsc.vtk import ...

usage: test_python.py DATA_DIR   (run with Debian's /usr/bin/python3; PYTHONPATH
holds the package, from the build or the install tree)
"""
import json
import math
import os
import sys
import tempfile

from checking import Checks
from lib3dsc.vtk import vtk3DSReader, vtk3DSWriter
from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

check = Checks()


def read(path, **options):
    reader = vtk3DSReader()
    reader.SetFileName(path)
    for name, value in options.items():
        getattr(reader, "Set" + name)(value)
    errors = []
    reader.AddObserver(vtkCommand.ErrorEvent, lambda obj, event, *rest: errors.append(obj))
    reader.Update()
    return reader, reader.GetOutput()


def main(data):
    vtkOutputWindow.GetInstance().SetDisplayModeToNever()
    rows = [json.loads(line) for line in open(os.path.join(data, "expected.jsonl"))]
    check(len(rows) >= 40, "reference rows")
    for row in rows:
        path = os.path.join(data, row["file"])
        check(vtk3DSReader.CanReadFile(path) == 1, row["file"] + ": CanReadFile")
        reader, out = read(path, Placement=vtk3DSReader.PLACEMENT_AS_STORED)  # the stored counts and bounds
        check(reader.GetErrorCode() == 0, row["file"] + ": reads")
        n = out.GetNumberOfPartitionedDataSets()
        check(n == row["meshes"], "%s: %d partitions, want %d" % (row["file"], n, row["meshes"]))
        faces = uvs = 0
        lo, hi = [math.inf] * 3, [-math.inf] * 3
        for i in range(n):
            pd = out.GetPartition(i, 0)
            check(pd.GetClassName() == "vtkPolyData", row["file"] + ": polydata")
            name = out.GetMetaData(i).Get(vtkCompositeDataSet.NAME())
            check(name == pd.GetFieldData().GetAbstractArray("ObjectName").GetValue(0), "name " + str(name))
            faces += pd.GetNumberOfCells()
            tc = pd.GetPointData().GetTCoords()
            if tc is not None:
                uvs += 1
            check(pd.GetPointData().GetNormals() is not None, row["file"] + ": normals")
            if pd.GetNumberOfPoints():
                b = pd.GetBounds()
                lo = [min(lo[k], b[2 * k]) for k in range(3)]
                hi = [max(hi[k], b[2 * k + 1]) for k in range(3)]
        check(faces == row["faces"], "%s: %d triangles, want %d" % (row["file"], faces, row["faces"]))
        check((uvs > 0) == (row["texcoords"] > 0), row["file"] + ": TCoords when the file has UVs")
        if row["bbox"]:
            got = lo + hi
            check(all(abs(g - w) <= 1e-5 * max(1.0, abs(w)) for g, w in zip(got, row["bbox"])),
                  "%s: bounds %s, want %s" % (row["file"], got, row["bbox"]))
        fd = out.GetFieldData()
        check(fd.GetAbstractArray("CameraNames").GetNumberOfValues() == row["cameras"], row["file"] + ": cameras")
        check(fd.GetAbstractArray("LightNames").GetNumberOfValues() == row["lights"], row["file"] + ": lights")

    # Keyframer placement (the default): lib3ds's drawn nodes and faces at the segment start.
    drawn = [row for row in rows if "drawn_nodes" in row]
    check(len(drawn) >= 30, "rows with drawn counts")
    for row in drawn:
        reader, out = read(os.path.join(data, row["file"]))
        nodes = faces = 0
        for i in range(out.GetNumberOfPartitionedDataSets()):
            pds = out.GetPartitionedDataSet(i)
            if pds.GetNumberOfPartitions() == 0:
                continue  # hidden at the segment start
            pd = pds.GetPartition(0)
            nodes += pd.GetFieldData().GetArray("NodeIndex").GetValue(0) >= 0
            faces += pd.GetNumberOfCells()
        check(nodes == row["drawn_nodes"], "%s: %d drawn nodes, want %d" % (row["file"], nodes, row["drawn_nodes"]))
        check(faces == row["drawn_faces"], "%s: %d drawn faces, want %d" % (row["file"], faces, row["drawn_faces"]))
    # An animated file: its frames as time steps; a new one places without reading again.
    reader = vtk3DSReader()
    reader.SetFileName(os.path.join(data, "assimp/models/3DS/CameraRollAnimWithChildObject.3ds"))
    reader.UpdateInformation()
    steps = reader.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    check(steps is not None and len(steps) > 1 and steps[1] - steps[0] == 1.0, "time steps: whole frames")
    if steps:
        reader.UpdateTimeStep(steps[-1])
        reader.UpdateTimeStep(steps[0])
    check(reader.GetNumberOfFileReads() == 1, "two time steps, one read")

    # Materials as stored, through the wrapped arrays.
    _, out = read(os.path.join(data, "assimp/models/3DS/cube_with_diffuse_texture.3DS"))
    fd = out.GetFieldData()
    check(fd.GetAbstractArray("MaterialNames").GetValue(0) == "01 - Default", "material name")
    check(abs(fd.GetArray("MaterialSpecular").GetTuple3(0)[0] - 229 / 255) < 1e-6, "specular")
    check(fd.GetAbstractArray("MaterialTextureFile").GetValue(0) == "TEST.PNG", "texture file")
    check(out.GetDataAssembly().GetRootNodeName() == "Scene", "assembly root")
    check(out.GetDataAssembly().SelectNodes(["//Quader01"]) != (), "assembly node of the mesh")

    # Normals off: the file's vertices only.
    _, out = read(os.path.join(data, "misc-github/PlayeRom_OpenGLFramework-3dsLoader/cube.3ds"), ComputeNormals=False)
    pd = out.GetPartition(0, 0)
    check(pd.GetNumberOfPoints() == 8 and pd.GetPointData().GetNormals() is None, "normals off: 8 points")
    _, out = read(os.path.join(data, "misc-github/PlayeRom_OpenGLFramework-3dsLoader/cube.3ds"))
    check(out.GetPartition(0, 0).GetNumberOfPoints() == 36, "group 0 cube: 36 points")

    # A damaged file: an error, no output.
    reader, out = read(os.path.join(data, "invalid/assimp-history/pyramob@a8a1ca98.3DS"))
    check(reader.GetErrorCode() != 0 and out.GetNumberOfPartitionedDataSets() == 0, "damaged file rejected")
    check(vtk3DSReader.CanReadFile(os.path.join(data, "invalid/not-3ds/PAM.PRJ")) == 0, "CanReadFile: not 3DS")

    # vtk3DSWriter: a file read as stored, written, read again: the same names, points and faces.
    _, first = read(os.path.join(data, "assimp/models/3DS/test1.3ds"), Placement=vtk3DSReader.PLACEMENT_AS_STORED,
                    ComputeNormals=False)
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "test1.3ds")
        writer = vtk3DSWriter()
        writer.SetFileName(path)
        writer.SetInputData(first)
        writer.DosTextureNamesOn()
        check(writer.GetDosTextureNames() == 1 and writer.GetLongNames() == 0, "writer: DosTextureNames, LongNames wrapped")
        check(writer.Write() == 1 and os.path.exists(path), "writer: written")
        _, again = read(path, Placement=vtk3DSReader.PLACEMENT_AS_STORED, ComputeNormals=False)
    n = first.GetNumberOfPartitionedDataSets()
    check(again.GetNumberOfPartitionedDataSets() == n, "writer: %d objects back" % again.GetNumberOfPartitionedDataSets())
    for i in range(min(n, again.GetNumberOfPartitionedDataSets())):
        a, b = first.GetPartition(i, 0), again.GetPartition(i, 0)
        name = first.GetMetaData(i).Get(vtkCompositeDataSet.NAME())
        check(again.GetMetaData(i).Get(vtkCompositeDataSet.NAME()) == name, "writer: name " + name)
        check(a.GetNumberOfPoints() == b.GetNumberOfPoints() and a.GetNumberOfCells() == b.GetNumberOfCells()
              and all(a.GetPoint(k) == b.GetPoint(k) for k in range(a.GetNumberOfPoints())),
              "writer: %s points and faces" % name)

    return check.finish("test_python (%s)" % vtk3DSReader.__module__)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
