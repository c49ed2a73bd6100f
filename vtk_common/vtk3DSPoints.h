// SPDX-License-Identifier: BSD-3-Clause
// vtk_common, what the VTK adapters share: the points of its output (internal, not installed).
//
// vtkPoints computes its bounds in a pass of its own, one point at a time:
// on a 400 MB file 0.64 s, almost all of what ParaView's GetDataInformation()
// then costs.  The reader has already filled the point array's range caches
// (vtk3DSRangeCache.h), which hold the same numbers; these points take their
// bounds from them.  Where the caches are not current (the values changed
// since) or hold infinities, the bounds are vtkPoints' own.
#ifndef vtk3DSPoints_h
#define vtk3DSPoints_h

#include "vtkPoints.h"

class vtk3DSPoints : public vtkPoints
{
public:
  static vtk3DSPoints* New();
  vtkTypeMacro(vtk3DSPoints, vtkPoints);
  void ComputeBounds() override;

protected:
  vtk3DSPoints() = default;
  ~vtk3DSPoints() override = default;

private:
  vtk3DSPoints(const vtk3DSPoints&) = delete;
  void operator=(const vtk3DSPoints&) = delete;
};

#endif
