# vtk3DSReader: placeholder until the reader class lands.
