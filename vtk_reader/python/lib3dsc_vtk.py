"""lib3dsc's VTK classes: from lib3dsc.vtk import vtk3DSReader, vtk3DSSceneImporter.

vtk3DSReader (vtk_reader/) reads a file as a vtkPartitionedDataSetCollection;
vtk3DSSceneImporter (vtk_importer/) imports its scene into a renderer.
"""
# The base classes' Python types must be loaded before the wrapped modules.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkIOImport  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401

from .lib3dscVTK import vtk3DSReader
from .lib3dscVTKImporter import vtk3DSSceneImporter

__all__ = ["vtk3DSReader", "vtk3DSSceneImporter"]
