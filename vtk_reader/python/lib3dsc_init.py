"""lib3dsc: Autodesk 3D Studio files for Python.  See lib3dsc.vtk."""
