// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: field data of the material table, the cameras and
// the lights (vtk3DSReader.h lists the arrays; internal, not installed).
#ifndef vtk3DSFieldData_h
#define vtk3DSFieldData_h

#include "vtkFieldData.h"
#include "vtkSmartPointer.h"

#include <lib3dsc/keyframer.hpp>
#include <lib3dsc/scene.hpp>

#include <vector>

namespace vtk3ds
{

// The material table: one tuple per material, one per map.
vtkSmartPointer<vtkFieldData> MaterialTable(const std::vector<lib3dsc::Material>& mats);

// The lights, cameras, frame range and warnings: lights and cams are the
// scene's, or posed by the keyframer at a time (PoseCamerasAndLights).
void AddSceneArrays(vtkFieldData* fd, const lib3dsc::Scene& scene,
  const std::vector<lib3dsc::Light>& lights, const std::vector<lib3dsc::Camera>& cams);

// The cameras and lights where their keyframer nodes are at a time, with
// what their tracks say then.
struct PosedCamerasAndLights
{
  std::vector<lib3dsc::Light> lights;
  std::vector<lib3dsc::Camera> cams;
  std::vector<float> fovs; // per camera, degrees: its FOV track's, else of its lens
  std::vector<unsigned char> camHidden, lightHidden; // by the node's hide track
};

// A camera or light node (and its target node) of the object's name moves
// it; roll, FOV (and so the lens), colour, cones and hide come from its
// tracks where those exist.  poses: KeyframerTree::evaluate at the time.
PosedCamerasAndLights PoseCamerasAndLights(
  const lib3dsc::Scene& scene, const std::vector<lib3dsc::NodePose>& poses);

// AddSceneArrays of the posed cameras and lights, and CameraFOVs,
// CameraHidden, LightHidden.
void AddPosedArrays(vtkFieldData* fd, const lib3dsc::Scene& scene, const PosedCamerasAndLights& posed);

} // namespace vtk3ds

#endif
