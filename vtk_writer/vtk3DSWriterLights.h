// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: the lights and cameras a dataset's field data carries
// (vtk3DSReader's arrays, vtk3DSReader.h) as the scene's (internal).
#ifndef vtk3DSWriterLights_h
#define vtk3DSWriterLights_h

#include "lib3dsc/scene.hpp"

class vtkFieldData;

namespace vtk3dsw
{

// Appends to out one Light per value of LightNames and one Camera per value of
// CameraNames (positions, colours, targets, cones, rolls, lenses, ranges as the arrays
// hold them; what they do not hold keeps the model's defaults).  Nothing without them.
void CamerasAndLights(vtkFieldData* fd, lib3dsc::Scene& out);

} // namespace vtk3dsw

#endif
