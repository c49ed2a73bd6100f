// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSPoints.h"

#include "vtk3DSRangeCache.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtk3DSPoints);

void vtk3DSPoints::ComputeBounds()
{
  if (this->GetMTime() <= this->ComputeTime)
  {
    return;
  }
  vtkDataArray* data = this->GetData();
  if (data && data->GetNumberOfTuples() > 0 && data->GetNumberOfComponents() == 3 &&
    vtk3ds::RangeCachesCurrent(data))
  {
    double bounds[6];
    bool finite = true;
    for (int c = 0; c < 3; ++c)
    {
      double all[2], fin[2];
      data->GetRange(all, c); // from the caches: no pass over the values
      data->GetFiniteRange(fin, c);
      finite = finite && all[0] == fin[0] && all[1] == fin[1] && all[0] <= all[1];
      bounds[2 * c] = all[0];
      bounds[2 * c + 1] = all[1];
    }
    if (finite) // NaN is in neither range, as vtkPoints leaves it out of its bounds
    {
      std::copy(bounds, bounds + 6, this->Bounds);
      this->ComputeTime.Modified();
      return;
    }
  }
  this->Superclass::ComputeBounds();
}
