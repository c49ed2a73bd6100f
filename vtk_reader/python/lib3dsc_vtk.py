"""lib3dsc's VTK classes: from lib3dsc.vtk import vtk3DSReader, vtk3DSSceneImporter, vtk3DSWriter.

vtk3DSReader (vtk_reader/) reads a file as a vtkPartitionedDataSetCollection;
vtk3DSSceneImporter (vtk_importer/) imports its scene into a renderer;
vtk3DSWriter (vtk_writer/) writes polydata and composite datasets as a .3ds file.
"""
# The base classes' Python types must be loaded before the wrapped modules.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401
import vtkmodules.vtkIOImport  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401

from .lib3dscVTK import vtk3DSReader
from .lib3dscVTKImporter import vtk3DSSceneImporter
from .lib3dscVTKWriter import vtk3DSWriter

__all__ = ["vtk3DSReader", "vtk3DSSceneImporter", "vtk3DSWriter"]
