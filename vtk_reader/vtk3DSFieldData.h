// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: field data of the material table, the cameras and
// the lights (vtk3DSReader.h lists the arrays; internal, not installed).
#ifndef vtk3DSFieldData_h
#define vtk3DSFieldData_h

#include "vtkFieldData.h"
#include "vtkSmartPointer.h"

#include <lib3dsc/keyframer.hpp>
#include <lib3dsc/posing.hpp>
#include <lib3dsc/scene.hpp>

#include <vector>

namespace vtk3ds
{

// The material table: one tuple per material, one per map.
vtkSmartPointer<vtkFieldData> MaterialTable(const std::vector<lib3dsc::Material>& mats);

// table's arrays (MaterialTable's, shared, not copied) added to a part's field data.
void AddMaterialTable(vtkFieldData* fd, vtkFieldData* table);

// The arrays of table's names taken out of a part's field data.
void RemoveMaterialTable(vtkFieldData* fd, vtkFieldData* table);

// The lights, cameras, frame range and warnings: lights and cams are the
// scene's, or posed by the keyframer at a time (lib3dsc/posing.hpp).
void AddSceneArrays(vtkFieldData* fd, const lib3dsc::Scene& scene,
  const std::vector<lib3dsc::Light>& lights, const std::vector<lib3dsc::Camera>& cams);

// AddSceneArrays of the posed cameras and lights, and CameraFOVs,
// CameraHidden, LightHidden.
void AddPosedArrays(vtkFieldData* fd, const lib3dsc::Scene& scene, const lib3dsc::PosedCamerasAndLights& posed);

} // namespace vtk3ds

#endif
