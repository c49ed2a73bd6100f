// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSFieldData.h"

#include "vtk3DSArrayNames.h"
#include "vtk3DSArrays.h"

#include "vtkIntArray.h"
#include "vtkUnsignedCharArray.h"

#include <string>

namespace vtk3ds
{

void AddMaterialTable(vtkFieldData* fd, vtkFieldData* table)
{
  for (int a = 0; a < table->GetNumberOfArrays(); ++a)
  {
    fd->AddArray(table->GetAbstractArray(a));
  }
}

void RemoveMaterialTable(vtkFieldData* fd, vtkFieldData* table)
{
  for (int a = 0; a < table->GetNumberOfArrays(); ++a)
  {
    fd->RemoveArray(table->GetArrayName(a));
  }
}

vtkSmartPointer<vtkFieldData> MaterialTable(const std::vector<lib3dsc::Material>& mats)
{
  auto fd = vtkSmartPointer<vtkFieldData>::New();
  using M = lib3dsc::Material;
  fd->AddArray(StringColumn(vtk3ds::names::MaterialNames, mats, [](const M& m) { return m.name; }));
  fd->AddArray(FloatColumn(vtk3ds::names::MaterialAmbient, 3, mats, [](const M& m) { return m.ambient.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::MaterialDiffuse, 3, mats, [](const M& m) { return m.diffuse.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::MaterialSpecular, 3, mats, [](const M& m) { return m.specular.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::MaterialShininess, 1, mats, [](const M& m) { return &m.shininess; }));
  fd->AddArray(FloatColumn(
    vtk3ds::names::MaterialShininessStrength, 1, mats, [](const M& m) { return &m.shininess_strength; }));
  fd->AddArray(
    FloatColumn(vtk3ds::names::MaterialTransparency, 1, mats, [](const M& m) { return &m.transparency; }));
  fd->AddArray(
    FloatColumn(vtk3ds::names::MaterialSelfIllumination, 1, mats, [](const M& m) { return &m.self_illum; }));
  auto twoSided = NewArray<vtkUnsignedCharArray>(vtk3ds::names::MaterialTwoSided, 1, vtkIdType(mats.size()));
  auto shading = NewArray<vtkIntArray>(vtk3ds::names::MaterialShading, 1, vtkIdType(mats.size()));
  for (size_t i = 0; i < mats.size(); ++i)
  {
    twoSided->SetValue(vtkIdType(i), mats[i].two_sided ? 1 : 0);
    shading->SetValue(vtkIdType(i), mats[i].shading);
  }
  fd->AddArray(twoSided);
  fd->AddArray(shading);
  fd->AddArray(StringColumn("MaterialTextureFile", mats, [](const M& m) {
    const lib3dsc::MapInfo* tex = m.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
    return tex ? tex->file_name : std::string();
  }));

  struct MapRow
  {
    int material;
    const lib3dsc::MapInfo* map;
  };
  std::vector<MapRow> maps;
  for (size_t i = 0; i < mats.size(); ++i)
  {
    for (const lib3dsc::MapInfo& m : mats[i].maps)
    {
      maps.push_back({ int(i), &m });
    }
  }
  auto owner = NewArray<vtkIntArray>(vtk3ds::names::MapMaterial, 1, vtkIdType(maps.size()));
  auto tiling = NewArray<vtkIntArray>(vtk3ds::names::MapTiling, 1, vtkIdType(maps.size()));
  for (size_t i = 0; i < maps.size(); ++i)
  {
    owner->SetValue(vtkIdType(i), maps[i].material);
    tiling->SetValue(vtkIdType(i), maps[i].map->tiling);
  }
  fd->AddArray(owner);
  fd->AddArray(StringColumn(vtk3ds::names::MapKind, maps, [](const MapRow& r) { return r.map->kind; }));
  fd->AddArray(StringColumn(vtk3ds::names::MapFileName, maps, [](const MapRow& r) { return r.map->file_name; }));
  fd->AddArray(FloatColumn(vtk3ds::names::MapAmount, 1, maps, [](const MapRow& r) { return &r.map->amount; }));
  fd->AddArray(FloatColumn(vtk3ds::names::MapUScale, 1, maps, [](const MapRow& r) { return &r.map->u_scale; }));
  fd->AddArray(FloatColumn(vtk3ds::names::MapVScale, 1, maps, [](const MapRow& r) { return &r.map->v_scale; }));
  fd->AddArray(FloatColumn(vtk3ds::names::MapUOffset, 1, maps, [](const MapRow& r) { return &r.map->u_offset; }));
  fd->AddArray(FloatColumn(vtk3ds::names::MapVOffset, 1, maps, [](const MapRow& r) { return &r.map->v_offset; }));
  fd->AddArray(FloatColumn(vtk3ds::names::MapRotation, 1, maps, [](const MapRow& r) { return &r.map->rotation; }));
  fd->AddArray(tiling);
  return fd;
}

void AddSceneArrays(vtkFieldData* fd, const lib3dsc::Scene& scene,
  const std::vector<lib3dsc::Light>& lights, const std::vector<lib3dsc::Camera>& cams)
{
  using L = lib3dsc::Light;
  using C = lib3dsc::Camera;
  fd->AddArray(StringColumn(vtk3ds::names::LightNames, lights, [](const L& l) { return l.name; }));
  fd->AddArray(FloatColumn(vtk3ds::names::LightPositions, 3, lights, [](const L& l) { return l.position.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::LightColors, 3, lights, [](const L& l) { return l.color.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::LightMultipliers, 1, lights, [](const L& l) { return &l.multiplier; }));
  fd->AddArray(FloatColumn(vtk3ds::names::LightTargets, 3, lights, [](const L& l) { return l.target.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::LightHotspots, 1, lights, [](const L& l) { return &l.hotspot; }));
  fd->AddArray(FloatColumn(vtk3ds::names::LightFalloffs, 1, lights, [](const L& l) { return &l.falloff; }));
  auto off = NewArray<vtkUnsignedCharArray>(vtk3ds::names::LightOff, 1, vtkIdType(lights.size()));
  auto spot = NewArray<vtkUnsignedCharArray>(vtk3ds::names::LightSpot, 1, vtkIdType(lights.size()));
  for (size_t i = 0; i < lights.size(); ++i)
  {
    off->SetValue(vtkIdType(i), lights[i].off ? 1 : 0);
    spot->SetValue(vtkIdType(i), lights[i].spot ? 1 : 0);
  }
  fd->AddArray(off);
  fd->AddArray(spot);

  fd->AddArray(StringColumn(vtk3ds::names::CameraNames, cams, [](const C& c) { return c.name; }));
  fd->AddArray(FloatColumn(vtk3ds::names::CameraPositions, 3, cams, [](const C& c) { return c.position.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::CameraTargets, 3, cams, [](const C& c) { return c.target.data(); }));
  fd->AddArray(FloatColumn(vtk3ds::names::CameraRolls, 1, cams, [](const C& c) { return &c.roll; }));
  fd->AddArray(FloatColumn(vtk3ds::names::CameraLenses, 1, cams, [](const C& c) { return &c.lens; }));
  fd->AddArray(FloatColumn(vtk3ds::names::CameraRanges, 2, cams, [](const C& c) { return &c.near_range; }));

  if (scene.has_frames)
  {
    auto frames = NewArray<vtkIntArray>("FrameRange", 2, 1);
    frames->SetValue(0, int(scene.frame_start));
    frames->SetValue(1, int(scene.frame_end));
    fd->AddArray(frames);
  }
  fd->AddArray(StringColumn("Warnings", scene.warnings, [](const std::string& w) { return w; }));
}

void AddPosedArrays(vtkFieldData* fd, const lib3dsc::Scene& scene, const lib3dsc::PosedCamerasAndLights& posed)
{
  AddSceneArrays(fd, scene, posed.lights, posed.cameras);
  fd->AddArray(ValueColumn<vtkFloatArray>("CameraFOVs", posed.camera_fov));
  fd->AddArray(ValueColumn<vtkUnsignedCharArray>("CameraHidden", posed.camera_hidden));
  fd->AddArray(ValueColumn<vtkUnsignedCharArray>("LightHidden", posed.light_hidden));
}

} // namespace vtk3ds
