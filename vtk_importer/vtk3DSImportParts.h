// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSSceneImporter's parts: a mesh's polydata split by material, and a
// part wound the other way for mirroring instances (internal, not installed).
#ifndef vtk3DSImportParts_h
#define vtk3DSImportParts_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <utility>
#include <vector>

namespace vtk3ds
{

// The faces of each material of poly's "MaterialIndex" (ascending, -1 first),
// each part sharing poly's points and point data; one material: poly itself.
std::vector<std::pair<int, vtkSmartPointer<vtkPolyData>>> SplitByMaterial(vtkPolyData* poly);

// poly with every triangle wound the other way (points and data shared).
vtkSmartPointer<vtkPolyData> Rewound(vtkPolyData* poly);

} // namespace vtk3ds

#endif
