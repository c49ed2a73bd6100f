// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: one mesh of the scene layer as vtkPolyData
// (internal, not installed).
#ifndef vtk3DSMesh_h
#define vtk3DSMesh_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <lib3dsc/scene.hpp>

namespace vtk3ds
{

// One mesh as polydata (vtk3DSReader.h lists its arrays).  With normals
// (smoothing groups, computed into sn), points past the file's vertices are
// copies made by the smoothing-group split.
vtkSmartPointer<vtkPolyData> MeshToPolyData(
  const lib3dsc::Mesh& mesh, bool withNormals, lib3dsc::SmoothNormals& sn);

} // namespace vtk3ds

#endif
