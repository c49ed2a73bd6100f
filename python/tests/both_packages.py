"""python:with-vtk: the pip package (python/) and the VTK build's lib3dsc.vtk
imported together, whichever tree comes first on sys.path (PYTHONPATH).

    both_packages.py DATA PIP_TREE VTK_TREE     (run by Debian's python3: vtkmodules)
"""
import os
import sys

data, pip_tree, vtk_tree = sys.argv[1:4]

import lib3dsc  # noqa: E402
import lib3dsc.vtk  # noqa: E402
from lib3dsc.vtk import vtk3DSReader  # noqa: E402

path = os.path.join(data, "irrlicht/media/room.3ds")
assert os.path.dirname(lib3dsc.__file__) == os.path.join(pip_tree, "lib3dsc"), lib3dsc.__file__
assert os.path.dirname(lib3dsc.vtk.__file__) == os.path.join(vtk_tree, "lib3dsc"), lib3dsc.vtk.__file__
scene = lib3dsc.read(path)
reader = vtk3DSReader()
reader.SetFileName(path)
reader.Update()
out = reader.GetOutput()
blocks = out.GetNumberOfPartitionedDataSets()
faces = sum(out.GetPartition(i, 0).GetNumberOfCells() for i in range(blocks))
points = sum(len(m.points) for m in scene.meshes)
assert blocks == len(scene.meshes) == 4, (blocks, len(scene.meshes))
assert faces == sum(len(m.faces) for m in scene.meshes) == 156, faces
assert points == 116, points
print(f"both packages: lib3dsc.read {len(scene.meshes)} meshes, {points} points; vtk3DSReader {blocks} blocks, {faces} faces")
