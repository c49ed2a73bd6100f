"""lib3dsc's VTK classes: from lib3dsc.vtk import vtk3DSReader, vtk3DSWriter."""
# The base classes' Python types must be loaded before the wrapped modules.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401

from .lib3dscVTK import vtk3DSReader
from .lib3dscVTKWriter import vtk3DSWriter

__all__ = ["vtk3DSReader", "vtk3DSWriter"]
