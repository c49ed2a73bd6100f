// SPDX-License-Identifier: BSD-3-Clause
// The names of vtk3DSReader's output arrays that other parts read back (the
// writer takes a file's materials, meshes, matrices, lights and cameras from them, the
// importer its face materials): one definition, for the reader that makes
// them and the readers of its output.  vtk3DSReader.h documents every array.
// Header only.
#ifndef vtk3DSArrayNames_h
#define vtk3DSArrayNames_h

namespace vtk3ds
{
namespace names
{
// per face (cell data), per point and per mesh (field data)
constexpr const char* MaterialIndex = "MaterialIndex";
constexpr const char* SmoothingGroups = "SmoothingGroups";
constexpr const char* EdgeFlags = "EdgeFlags";
constexpr const char* TCoords = "TCoords";
constexpr const char* ObjectName = "ObjectName";
constexpr const char* MeshMatrix = "MeshMatrix";
constexpr const char* NodeMatrix = "NodeMatrix";
// the material table (field data): one tuple per material
constexpr const char* MaterialNames = "MaterialNames";
constexpr const char* MaterialAmbient = "MaterialAmbient";
constexpr const char* MaterialDiffuse = "MaterialDiffuse";
constexpr const char* MaterialSpecular = "MaterialSpecular";
constexpr const char* MaterialShininess = "MaterialShininess";
constexpr const char* MaterialShininessStrength = "MaterialShininessStrength";
constexpr const char* MaterialTransparency = "MaterialTransparency";
constexpr const char* MaterialSelfIllumination = "MaterialSelfIllumination";
constexpr const char* MaterialTwoSided = "MaterialTwoSided";
constexpr const char* MaterialShading = "MaterialShading";
// its maps: one tuple per map
constexpr const char* MapMaterial = "MapMaterial";
constexpr const char* MapKind = "MapKind";
constexpr const char* MapFileName = "MapFileName";
constexpr const char* MapAmount = "MapAmount";
constexpr const char* MapUScale = "MapUScale";
constexpr const char* MapVScale = "MapVScale";
constexpr const char* MapUOffset = "MapUOffset";
constexpr const char* MapVOffset = "MapVOffset";
constexpr const char* MapRotation = "MapRotation";
constexpr const char* MapTiling = "MapTiling";
// the table's arrays that vtk3DSWriter reads back (all but MaterialTextureFile)
constexpr const char* const MaterialTableArrays[] = { MaterialNames, MaterialAmbient, MaterialDiffuse,
  MaterialSpecular, MaterialShininess, MaterialShininessStrength, MaterialTransparency,
  MaterialSelfIllumination, MaterialTwoSided, MaterialShading, MapMaterial, MapKind, MapFileName,
  MapAmount, MapUScale, MapVScale, MapUOffset, MapVOffset, MapRotation, MapTiling };
// the collection's lights and cameras: one tuple per light or camera
constexpr const char* LightNames = "LightNames";
constexpr const char* LightPositions = "LightPositions";
constexpr const char* LightColors = "LightColors";
constexpr const char* LightMultipliers = "LightMultipliers";
constexpr const char* LightTargets = "LightTargets";
constexpr const char* LightHotspots = "LightHotspots";
constexpr const char* LightFalloffs = "LightFalloffs";
constexpr const char* LightOff = "LightOff";
constexpr const char* LightSpot = "LightSpot";
constexpr const char* CameraNames = "CameraNames";
constexpr const char* CameraPositions = "CameraPositions";
constexpr const char* CameraTargets = "CameraTargets";
constexpr const char* CameraRolls = "CameraRolls";
constexpr const char* CameraLenses = "CameraLenses";
constexpr const char* CameraRanges = "CameraRanges";
// all of them, for what carries a collection's lights and cameras along (ParaView's parallel save)
constexpr const char* const CameraAndLightArrays[] = { LightNames, LightPositions, LightColors,
  LightMultipliers, LightTargets, LightHotspots, LightFalloffs, LightOff, LightSpot, CameraNames,
  CameraPositions, CameraTargets, CameraRolls, CameraLenses, CameraRanges };
} // namespace names
} // namespace vtk3ds

#endif
