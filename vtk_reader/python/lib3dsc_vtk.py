"""vtk3DSReader, lib3dsc's VTK reader: from lib3dsc.vtk import vtk3DSReader."""
# The base classes' Python types must be loaded before the wrapped module.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .lib3dscVTK import vtk3DSReader

__all__ = ["vtk3DSReader"]
