// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: one mesh of the scene layer as vtkPolyData
// (internal, not installed).
#ifndef vtk3DSMesh_h
#define vtk3DSMesh_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <lib3dsc/scene.hpp>

#include "vtk3DSArrayMemory.h"

namespace vtk3ds
{

// One mesh as polydata (vtk3DSReader.h lists its arrays).  With normals
// (smoothing groups, computed into sn), points past the file's vertices are
// copies made by the smoothing-group split.  Its large arrays come from
// memory when given.
vtkSmartPointer<vtkPolyData> MeshToPolyData(
  const lib3dsc::Mesh& mesh, bool withNormals, lib3dsc::SmoothNormals& sn, ArrayMemory* memory = nullptr);

} // namespace vtk3ds

#endif
