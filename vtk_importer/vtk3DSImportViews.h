// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSSceneImporter's parts: a 3DS camera as vtkCamera, a light as
// vtkLight (internal, not installed).
#ifndef vtk3DSImportViews_h
#define vtk3DSImportViews_h

#include "vtkCamera.h"
#include "vtkLight.h"

#include <lib3dsc/scene.hpp>

namespace vtk3ds
{

// Sets cam to look from the camera's position at its target, Z up, rolled by
// its roll (as lib3ds rolls: the up vector towards the left), with a horizontal view angle (UseHorizontalViewAngle) of
// viewAngle degrees.
void SetCamera(vtkCamera* cam, const lib3dsc::Camera& c, double viewAngle);

// The spot exponent whose cos^e profile best matches (least squares) 3D
// Studio's cone: full light inside the hotspot, falling linearly to none at
// the falloff (both full angles, degrees), within vtkLight's 0..128.
double SpotExponent(double hotspot, double falloff);

// Sets light as a scene light: omni a point light, spot a cone of half the
// falloff towards its target; colour with the multiplier as intensity; off
// when the file says so or hidden.
void SetLight(vtkLight* light, const lib3dsc::Light& l, bool hidden);

} // namespace vtk3ds

#endif
