// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSWriterLights.h"

#include "vtk3DSArrayNames.h" // vtk_common: the reader's array names
#include "vtk3DSWriterFields.h"

namespace vtk3dsw
{

void CamerasAndLights(vtkFieldData* fd, lib3dsc::Scene& out)
{
  namespace n = vtk3ds::names;
  auto* lights = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(n::LightNames)) : nullptr;
  for (vtkIdType i = 0; lights && i < lights->GetNumberOfValues(); ++i)
  {
    lib3dsc::Light l;
    l.name = lights->GetValue(i);
    l.position = FieldTriple(fd, n::LightPositions, i);
    l.color = FieldTriple(fd, n::LightColors, i, 1);
    l.multiplier = float(FieldValue(fd, n::LightMultipliers, i, 0, 1));
    l.off = FieldValue(fd, n::LightOff, i, 0, 0) != 0;
    l.spot = FieldValue(fd, n::LightSpot, i, 0, 0) != 0;
    if (l.spot)
    {
      l.target = FieldTriple(fd, n::LightTargets, i);
      l.hotspot = float(FieldValue(fd, n::LightHotspots, i, 0, 0));
      l.falloff = float(FieldValue(fd, n::LightFalloffs, i, 0, 0));
    }
    out.lights.push_back(std::move(l));
  }
  auto* cameras = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(n::CameraNames)) : nullptr;
  for (vtkIdType i = 0; cameras && i < cameras->GetNumberOfValues(); ++i)
  {
    lib3dsc::Camera c;
    c.name = cameras->GetValue(i);
    c.position = FieldTriple(fd, n::CameraPositions, i);
    c.target = FieldTriple(fd, n::CameraTargets, i);
    c.roll = float(FieldValue(fd, n::CameraRolls, i, 0, 0));
    c.lens = float(FieldValue(fd, n::CameraLenses, i, 0, 0));
    c.near_range = float(FieldValue(fd, n::CameraRanges, i, 0, 0));
    c.far_range = float(FieldValue(fd, n::CameraRanges, i, 1, 0));
    c.has_ranges = c.near_range != 0 || c.far_range != 0;
    out.cameras.push_back(std::move(c));
  }
}

} // namespace vtk3dsw
