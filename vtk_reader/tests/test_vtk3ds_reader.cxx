// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader against the reference counts and bounds of every data file,
// built cubes for the smoothing-group normals, a material library, pieces,
// the keyframer assembly; "--reject FILE" reads one damaged file.
#include "vtk3DSReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataAssembly.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkTypeUInt64Array.h"
#include "vtkUnsignedShortArray.h"

#include <lib3dsc/index.hpp>
#include <lib3dsc/placement.hpp>
#include <lib3dsc/scene.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <memory>
#include <sstream>

#include "placement_support.hpp"
#include "test_support.hpp"

namespace
{

vtkPolyData* Partition(vtkPartitionedDataSetCollection* c, unsigned i)
{
  vtkPartitionedDataSet* p = c->GetPartitionedDataSet(i);
  return p && p->GetNumberOfPartitions() ? vtkPolyData::SafeDownCast(p->GetPartition(0)) : nullptr;
}

std::string Name(vtkPartitionedDataSetCollection* c, unsigned i)
{
  vtkInformation* md = c->HasMetaData(i) ? c->GetMetaData(i) : nullptr;
  return md && md->Has(vtkCompositeDataSet::NAME()) ? md->Get(vtkCompositeDataSet::NAME()) : "";
}

std::string FieldString(vtkFieldData* fd, const char* array, vtkIdType i)
{
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(array));
  return a && i < a->GetNumberOfValues() ? a->GetValue(i) : std::string("<missing>");
}

double FieldNumber(vtkFieldData* fd, const char* array, vtkIdType tuple, int comp = 0)
{
  vtkDataArray* a = fd->GetArray(array);
  return a && tuple < a->GetNumberOfTuples() ? a->GetComponent(tuple, comp) : -1e300;
}

// Counts an object's warnings (which then go nowhere else).
struct WarningCount
{
  int count = 0;
  vtkNew<vtkCallbackCommand> callback;
  explicit WarningCount(vtkObject* o)
  {
    callback->SetClientData(&this->count);
    callback->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
    o->AddObserver(vtkCommand::WarningEvent, callback);
  }
};

void WriteFile(const std::string& path, const std::vector<uint8_t>& bytes)
{
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
    std::streamsize(bytes.size()));
}

// Every data file: partitions = meshes, names, triangles = faces, bounds =
// the file's vertex bounds, TCoords where the file has UVs, normals.
void CheckReference(const std::string& data)
{
  for (const t3::Expected& e : t3::read_expected(data))
  {
    const std::string name = e.file(), path = data + "/" + name;
    lib3dsc::Scene scene;
    t3::check(lib3dsc::read_path(path, scene).ok, name + ": scene layer reads");
    for (bool normals : { true, false })
    {
      const std::string what = name + (normals ? "" : " (no normals)");
      vtkNew<vtk3DSReader> reader;
      reader->SetFileName(path.c_str());
      reader->SetComputeNormals(normals);
      reader->SetPlacementToAsStored(); // the file's vertices (KeyframerReference: placed)
      reader->Update();
      vtkPartitionedDataSetCollection* out = reader->GetOutput();
      t3::check_eq(reader->GetErrorCode(), 0ul, what + " error code");
      t3::check_eq(long(out->GetNumberOfPartitionedDataSets()), e.num("meshes"), what + " partitions");
      long triangles = 0, points = 0, uvs = 0;
      double bb[6] = { DBL_MAX, DBL_MAX, DBL_MAX, -DBL_MAX, -DBL_MAX, -DBL_MAX };
      for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
      {
        vtkPolyData* pd = Partition(out, i);
        if (!t3::check(pd != nullptr, what + " partition " + std::to_string(i) + " is polydata"))
          continue;
        const lib3dsc::Mesh& m = scene.meshes[i];
        t3::check_eq(Name(out, i), m.name, what + " partition name");
        t3::check_eq(FieldString(pd->GetFieldData(), "ObjectName", 0), m.name, what + " ObjectName");
        t3::check_eq(long(pd->GetNumberOfPolys()), long(m.face_count()), what + " triangles of " + m.name);
        t3::check(pd->GetPolys()->IsHomogeneous() == 3 || m.face_count() == 0, what + " all triangles");
        triangles += pd->GetNumberOfPolys();
        points += pd->GetNumberOfPoints();
        if (m.vertex_count())
        {
          double b[6];
          pd->GetBounds(b);
          for (int k = 0; k < 3; ++k)
          {
            bb[k] = std::min(bb[k], b[2 * k]);
            bb[3 + k] = std::max(bb[3 + k], b[2 * k + 1]);
          }
        }
        vtkDataArray* tc = pd->GetPointData()->GetTCoords();
        if (m.uvs.empty())
          t3::check(tc == nullptr, what + " no TCoords without UVs");
        else if (t3::check(tc != nullptr, what + " TCoords present for " + m.name))
        {
          uvs += long(m.uvs.size() / 2);
          t3::check_eq(tc->GetNumberOfTuples(), pd->GetNumberOfPoints(), what + " a UV per point");
          t3::check_eq(std::string(tc->GetName()), std::string("TCoords"), what + " TCoords name");
          t3::check_near(tc->GetComponent(0, 1), m.uvs[1], 0.0, what + " first V");
        }
        vtkDataArray* n = pd->GetPointData()->GetNormals();
        t3::check((n != nullptr) == normals, what + " normals when asked");
        if (normals && n)
          t3::check(pd->GetNumberOfPoints() >= vtkIdType(m.vertex_count()), what + " splits only add points");
        else
          t3::check_eq(long(pd->GetNumberOfPoints()), long(m.vertex_count()), what + " points = vertices");
        vtkCellData* cd = pd->GetCellData();
        for (const char* a : { "MaterialIndex", "SmoothingGroups", "EdgeFlags" })
          t3::check(cd->GetArray(a) && cd->GetArray(a)->GetNumberOfTuples() == pd->GetNumberOfCells(),
            what + " cell array " + a);
        t3::check(vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("MaterialNames")) !=
            nullptr, what + " material table on the partition");
      }
      t3::check_eq(triangles, e.num("faces"), what + " triangles = faces");
      t3::check_eq(uvs, e.num("texcoords"), what + " UVs");
      if (!normals)
        t3::check_eq(points, e.num("vertices"), what + " points = vertices");
      auto want = e.list("bbox");
      for (size_t k = 0; k < want.size() && k < 6; ++k)
        t3::check_near(bb[k], want[k], 1e-5 * std::max(1.0, std::fabs(want[k])),
          what + " bounds[" + std::to_string(k) + "]");
      vtkFieldData* fd = out->GetFieldData();
      for (size_t c = 0; c < scene.cameras.size(); ++c)
        t3::check_near(FieldNumber(fd, "CameraLenses", vtkIdType(c)), scene.cameras[c].lens, 0.0, what + " lens");
      auto* lights = vtkStringArray::SafeDownCast(fd->GetAbstractArray("LightNames"));
      auto* cams = vtkStringArray::SafeDownCast(fd->GetAbstractArray("CameraNames"));
      t3::check(lights && lights->GetNumberOfValues() == e.num("lights"), what + " lights in field data");
      t3::check(cams && cams->GetNumberOfValues() == e.num("cameras"), what + " cameras in field data");
      if (e.is_null("frames"))
        t3::check(fd->GetArray("FrameRange") == nullptr, what + " no frame range");
      else
        t3::check(FieldNumber(fd, "FrameRange", 0, 1) == e.list("frames").at(1), what + " frame range");
      t3::check(out->GetDataAssembly() != nullptr, what + " assembly");
    }
  }
}

// The material table matches the file (values from `3dsc dump`).
void CheckMaterials(const std::string& data)
{
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName((data + "/assimp/models/3DS/cube_with_diffuse_texture.3DS").c_str());
  reader->SetPlacementToAsStored();
  reader->Update();
  vtkPolyData* pd = Partition(reader->GetOutput(), 0);
  if (!t3::check(pd != nullptr, "textured cube reads"))
    return;
  vtkFieldData* fd = pd->GetFieldData();
  t3::check_eq(FieldString(fd, "MaterialNames", 0), std::string("01 - Default"), "material name");
  t3::check_near(FieldNumber(fd, "MaterialAmbient", 0, 0), 150 / 255.0, 1e-6, "ambient");
  t3::check_near(FieldNumber(fd, "MaterialDiffuse", 0, 1), 150 / 255.0, 1e-6, "diffuse");
  t3::check_near(FieldNumber(fd, "MaterialSpecular", 0, 2), 229 / 255.0, 1e-6, "specular");
  t3::check_near(FieldNumber(fd, "MaterialShininess", 0), 0.10, 1e-6, "shininess");
  t3::check_near(FieldNumber(fd, "MaterialTransparency", 0), 0.0, 0.0, "transparency");
  t3::check_near(FieldNumber(fd, "MaterialTwoSided", 0), 0.0, 0.0, "one-sided");
  t3::check_eq(FieldString(fd, "MaterialTextureFile", 0), std::string("TEST.PNG"), "texture file");
  t3::check_eq(FieldString(fd, "MapKind", 0), std::string("texture1"), "map kind");
  t3::check_near(FieldNumber(fd, "MapUScale", 0), 1.0, 0.0, "map U scale");
  vtkDataArray* mat = pd->GetCellData()->GetArray("MaterialIndex");
  t3::check(mat && mat->GetRange()[0] == 0 && mat->GetRange()[1] == 0, "every face uses material 0");
  auto* sg = vtkUnsignedIntArray::SafeDownCast(pd->GetCellData()->GetArray("SmoothingGroups"));
  t3::check(sg && sg->GetValue(0) == 2 && sg->GetValue(11) == 0x40, "smoothing masks as stored");
  auto* ef = vtkUnsignedShortArray::SafeDownCast(pd->GetCellData()->GetArray("EdgeFlags"));
  t3::check(ef && ef->GetValue(0) == 6, "edge flags as stored");
  t3::check_eq(FieldString(reader->GetOutput()->GetFieldData(), "MaterialNames", 0),
    std::string("01 - Default"), "material table on the collection");

  vtkNew<vtk3DSReader> uv;
  uv->SetFileName(
    (data + "/assimp/history/UVTransformTest/UVTransform_OffsetU0.56V0.5_ScaleU10V2_Rotate45.3DS").c_str());
  uv->SetPlacementToAsStored();
  uv->Update();
  vtkFieldData* ufd = uv->GetOutput()->GetFieldData();
  t3::check_near(FieldNumber(ufd, "MapUScale", 0), 10.0, 1e-5, "U scale");
  t3::check_near(FieldNumber(ufd, "MapVScale", 0), 2.0, 1e-5, "V scale");
  t3::check_near(FieldNumber(ufd, "MapUOffset", 0), 0.56, 1e-6, "U offset");
  t3::check_near(FieldNumber(ufd, "MapVOffset", 0), -0.5, 1e-6, "V offset as stored");
  t3::check_near(FieldNumber(ufd, "MapRotation", 0), -45.0, 1e-5, "rotation");
  t3::check_eq(FieldString(ufd, "MapFileName", 0), std::string("UVTRANSF.PNG"), "map file");
}

// MaterialTableInPartitions off: the material table in the collection's field data only, for
// each read (AsStored, Keyframer read once, Keyframer through the time-step cache); on again,
// every partition has the collection's very arrays; off again, none (a kept mesh loses it).
void CheckTableInPartitions(const std::string& data)
{
  const char* const table[] = { "MaterialNames", "MaterialDiffuse", "MaterialTextureFile", "MapKind",
    "MapFileName" };
  const std::string file = data + "/secondreality/VISU/C/CITY.3DS"; // 5 materials, animated
  for (int mode = 0; mode < 3; ++mode)
  {
    const std::string what = std::string(mode == 0 ? "AsStored" : mode == 1 ? "Keyframer, once" : "Keyframer, cached") +
      ": material table";
    vtkNew<vtk3DSReader> reader;
    reader->SetFileName(file.c_str());
    if (mode == 0)
      reader->SetPlacementToAsStored();
    auto update = [&](bool inPartitions) {
      reader->SetMaterialTableInPartitions(inPartitions);
      if (mode == 2)
        reader->UpdateTimeStep(inPartitions ? 20 : 10);
      else
        reader->Update();
    };
    for (bool inPartitions : { false, true, false })
    {
      update(inPartitions);
      vtkPartitionedDataSetCollection* out = reader->GetOutput();
      vtkAbstractArray* names = out->GetFieldData()->GetAbstractArray("MaterialNames");
      if (!t3::check(names && names->GetNumberOfValues() > 0, what + " in the collection"))
        continue;
      int parts = 0, right = 0;
      for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
      {
        vtkPolyData* pd = Partition(out, i);
        if (!pd || !pd->GetNumberOfPoints())
          continue;
        ++parts;
        bool ok = true;
        for (const char* name : table)
        {
          vtkAbstractArray* a = pd->GetFieldData()->GetAbstractArray(name);
          ok = ok && (inPartitions ? a == out->GetFieldData()->GetAbstractArray(name) : a == nullptr);
        }
        right += ok;
      }
      t3::check(parts > 0 && right == parts,
        what + (inPartitions ? ": every partition shares the collection's" : ": no partition has it") + " (" +
          std::to_string(right) + " of " + std::to_string(parts) + ")");
    }
    t3::check_eq(reader->GetNumberOfFileReads(), mode == 2 ? 1 : 3, what + ": file reads");
  }
}

// MaterialColors and ResolveTextures: each face's diffuse colour as the file
// stores it (3dsc dump of cubes_with_alpha.3DS: COLOR_24 under MAT_DIFFUSE),
// 150 grey without a material, the texture file found next to the model or
// on the search path, nothing of either by default.
void CheckAppearance(const std::string& data, const std::string& work)
{
  const std::map<std::string, std::array<int, 3>> diffuse = { { "04 - Default", { { 192, 0, 220 } } },
    { "01 - Default", { { 109, 0, 5 } } }, { "05 - Default", { { 47, 62, 0 } } },
    { "03 - Default", { { 201, 123, 0 } } }, { "Transparent", { { 178, 8, 0 } } } };
  for (int placement : { vtk3DSReader::PLACEMENT_AS_STORED, vtk3DSReader::PLACEMENT_KEYFRAMER })
  {
    vtkNew<vtk3DSReader> reader;
    reader->SetFileName((data + "/assimp/models/3DS/cubes_with_alpha.3DS").c_str());
    reader->SetPlacement(placement);
    reader->MaterialColorsOn();
    reader->Update();
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    vtkFieldData* table = out->GetFieldData();
    int right = 0, faces = 0;
    std::set<std::string> seen;
    for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
    {
      vtkPolyData* pd = Partition(out, i);
      auto* rgb = pd ? vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("MaterialColor")) : nullptr;
      vtkDataArray* index = pd ? pd->GetCellData()->GetArray("MaterialIndex") : nullptr;
      if (!t3::check(rgb && index && rgb->GetNumberOfComponents() == 3 &&
            rgb->GetNumberOfTuples() == pd->GetNumberOfCells(),
            "cubes_with_alpha: partition " + std::to_string(i) + " has MaterialColor, 3 x uchar per face"))
        continue;
      t3::check(rgb->HasInformation() && rgb->GetInformation()->Has(vtkDataArray::L2_NORM_RANGE()),
        "MaterialColor's range caches filled");
      t3::check(pd->GetFieldData()->GetAbstractArray("TextureFile") == nullptr, "no TextureFile unless asked");
      for (vtkIdType f = 0; f < rgb->GetNumberOfTuples(); ++f, ++faces)
      {
        const std::string name = FieldString(table, "MaterialNames", vtkIdType(index->GetComponent(f, 0)));
        seen.insert(name);
        const auto it = diffuse.find(name);
        right += it != diffuse.end() && rgb->GetValue(3 * f) == it->second[0] &&
          rgb->GetValue(3 * f + 1) == it->second[1] && rgb->GetValue(3 * f + 2) == it->second[2];
      }
    }
    t3::check_eq(faces, 60, "cubes_with_alpha: 60 faces coloured");
    t3::check_eq(right, 60, "cubes_with_alpha: every face has its material's diffuse colour");
    t3::check_eq(seen.size(), size_t(5), "cubes_with_alpha: 5 materials on the faces");
  }

  // Default off: the output is what it was.
  vtkNew<vtk3DSReader> plain;
  plain->SetFileName((data + "/assimp/models/3DS/cube_with_diffuse_texture.3DS").c_str());
  plain->Update();
  vtkPolyData* bare = Partition(plain->GetOutput(), 0);
  t3::check(bare && !bare->GetCellData()->GetArray("MaterialColor") &&
      !bare->GetFieldData()->GetAbstractArray("TextureFile"),
    "MaterialColors and ResolveTextures off by default");

  // The built cube: faces 0 and 1 "Red" (255, 0, 0), the other ten without a material: 150 grey.
  const uint32_t masks[6] = { 1, 1, 1, 1, 1, 1 };
  const std::string cube = work + "/cube_colors.3ds";
  WriteFile(cube, t3::cube_3ds(masks));
  vtkNew<vtk3DSReader> grey;
  grey->SetFileName(cube.c_str());
  grey->MaterialColorsOn();
  grey->Update();
  vtkPolyData* gpd = Partition(grey->GetOutput(), 0);
  auto* g = gpd ? vtkUnsignedCharArray::SafeDownCast(gpd->GetCellData()->GetArray("MaterialColor")) : nullptr;
  int greyFaces = 0, redFaces = 0;
  for (vtkIdType f = 0; g && f < g->GetNumberOfTuples(); ++f)
  {
    const int r = g->GetValue(3 * f), gr = g->GetValue(3 * f + 1), b = g->GetValue(3 * f + 2);
    redFaces += f < 2 && r == 255 && gr == 0 && b == 0;
    greyFaces += f >= 2 && r == 150 && gr == 150 && b == 150;
  }
  t3::check(g && g->GetNumberOfTuples() == 12 && redFaces == 2 && greyFaces == 10,
    "built cube: 2 red faces, 10 without a material (150, 150, 150)");

  // Instances share one colour array (CITY.3DS: 57 partitions of 36 meshes).
  vtkNew<vtk3DSReader> city;
  city->SetFileName((data + "/secondreality/VISU/C/CITY.3DS").c_str());
  city->MaterialColorsOn();
  city->Update();
  std::map<vtkDataArray*, std::set<vtkDataArray*>> colorsOf;
  for (unsigned i = 0; i < city->GetOutput()->GetNumberOfPartitionedDataSets(); ++i)
    if (vtkPolyData* pd = Partition(city->GetOutput(), i))
      colorsOf[pd->GetCellData()->GetArray("MaterialIndex")].insert(pd->GetCellData()->GetArray("MaterialColor"));
  bool oneEach = colorsOf.size() == 36;
  for (const auto& c : colorsOf)
    oneEach = oneEach && c.second.size() == 1 && *c.second.begin() != nullptr;
  t3::check(oneEach, "CITY.3DS: one MaterialColor array per mesh, shared by its instances");

  // Texture files: next to the model (any case), else on the search path, else none and a warning.
  const std::string model = data + "/assimp/models/3DS/cube_with_diffuse_texture.3DS";
  vtkNew<vtk3DSReader> textured;
  textured->SetFileName(model.c_str());
  textured->ResolveTexturesOn();
  textured->Update();
  vtkPolyData* tpd = Partition(textured->GetOutput(), 0);
  t3::check_eq(tpd ? FieldString(tpd->GetFieldData(), "TextureFile", 0) : std::string(),
    data + "/assimp/models/3DS/test.png", "TEST.PNG found as test.png next to the model");
  t3::check_near(tpd ? FieldNumber(tpd->GetFieldData(), "TextureMaterial", 0) : 0, 0.0, 0.0, "its material");
  vtkStringArray* perMaterial = textured->GetMaterialTextureFiles();
  t3::check(perMaterial->GetNumberOfValues() == 1 && perMaterial->GetValue(0) == data + "/assimp/models/3DS/test.png",
    "GetMaterialTextureFiles: the one material's texture file");
  plain->Update();
  t3::check(plain->GetMaterialTextureFiles()->GetNumberOfValues() == 1 &&
      plain->GetMaterialTextureFiles()->GetValue(0).empty(),
    "GetMaterialTextureFiles: empty entries with ResolveTextures off");
  const std::string alone = work + "/texture-model", folder = work + "/texture-folder";
  std::filesystem::create_directories(alone);
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(model, alone + "/cube.3ds", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(data + "/assimp/models/3DS/test.png", folder + "/Test.Png",
    std::filesystem::copy_options::overwrite_existing);
  vtkNew<vtk3DSReader> searched;
  searched->SetFileName((alone + "/cube.3ds").c_str());
  searched->ResolveTexturesOn();
  WarningCount warnings(searched);
  searched->Update();
  vtkPolyData* spd = Partition(searched->GetOutput(), 0);
  t3::check(spd && FieldString(spd->GetFieldData(), "TextureFile", 0).empty() &&
      FieldNumber(spd->GetFieldData(), "TextureMaterial", 0) == -1 && warnings.count == 1,
    "TEST.PNG not next to the copy: no texture, one warning");
  searched->AddTextureSearchPath((work + "/nowhere").c_str());
  searched->AddTextureSearchPath(folder.c_str());
  t3::check_eq(searched->GetNumberOfTextureSearchPaths(), 2, "two search folders");
  searched->Update();
  spd = Partition(searched->GetOutput(), 0);
  t3::check_eq(spd ? FieldString(spd->GetFieldData(), "TextureFile", 0) : std::string(), folder + "/Test.Png",
    "TEST.PNG found on the search path");
  searched->ClearTextureSearchPaths();
  searched->Update();
  spd = Partition(searched->GetOutput(), 0);
  t3::check(spd && FieldString(spd->GetFieldData(), "TextureFile", 0).empty() && warnings.count == 2,
    "search path cleared: not found again, warned again");
}

vtkSmartPointer<vtkPolyData> ReadCube(const std::string& work, const char* tag, const uint32_t masks[6])
{
  const std::string path = work + "/cube_" + tag + ".3ds";
  WriteFile(path, t3::cube_3ds(masks));
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetPlacementToAsStored(); // no keyframer: the same either way
  reader->Update();
  vtkSmartPointer<vtkPolyData> pd = Partition(reader->GetOutput(), 0);
  t3::check(pd != nullptr, std::string("cube ") + tag + " reads");
  return pd;
}

// Each triangle's corner normals against the triangle's own normal.
int FacetedCorners(vtkPolyData* pd)
{
  int matching = 0;
  vtkDataArray* n = pd->GetPointData()->GetNormals();
  vtkIdType np;
  const vtkIdType* ids;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(np, ids);
    double a[3], b[3], c[3], e1[3], e2[3], fn[3];
    pd->GetPoint(ids[0], a);
    pd->GetPoint(ids[1], b);
    pd->GetPoint(ids[2], c);
    vtkMath::Subtract(b, a, e1);
    vtkMath::Subtract(c, a, e2);
    vtkMath::Cross(e1, e2, fn);
    vtkMath::Normalize(fn);
    for (int k = 0; k < 3; ++k)
    {
      double v[3];
      n->GetTuple(ids[k], v);
      matching += vtkMath::Distance2BetweenPoints(v, fn) < 1e-12;
    }
  }
  return matching;
}

void CheckNormals(const std::string& data, const std::string& work)
{
  const uint32_t six[6] = { 1, 2, 4, 8, 16, 32 }, none[6] = { 0, 0, 0, 0, 0, 0 };
  vtkSmartPointer<vtkPolyData> pd = ReadCube(work, "six", six);
  if (pd)
  {
    t3::check_eq(long(pd->GetNumberOfPoints()), 24L, "six groups: 24 points");
    t3::check_eq(long(pd->GetNumberOfCells()), 12L, "six groups: 12 triangles");
    vtkDataArray* n = pd->GetPointData()->GetNormals();
    int aligned = 0;
    for (vtkIdType i = 0; n && i < n->GetNumberOfTuples(); ++i)
    {
      double v[3];
      n->GetTuple(i, v);
      int ones = 0, zeros = 0;
      for (double x : v)
      {
        ones += std::fabs(std::fabs(x) - 1.0) < 1e-6;
        zeros += std::fabs(x) < 1e-6;
      }
      aligned += ones == 1 && zeros == 2;
    }
    t3::check_eq(aligned, 24, "six groups: axis-aligned normals");
    t3::check_eq(FacetedCorners(pd), 36, "six groups: each side flat");
    double b[6];
    pd->GetBounds(b);
    t3::check(b[0] == 0 && b[1] == 1 && b[2] == 0 && b[3] == 1 && b[4] == 0 && b[5] == 1, "cube bounds");
    vtkDataArray* mat = pd->GetCellData()->GetArray("MaterialIndex");
    t3::check(mat && mat->GetComponent(0, 0) == 0 && mat->GetComponent(2, 0) == -1, "face materials");
  }
  pd = ReadCube(work, "flat", none);
  if (pd)
  {
    t3::check_eq(long(pd->GetNumberOfPoints()), 36L, "group 0: a point per corner");
    t3::check_eq(FacetedCorners(pd), 36, "group 0: faceted normals");
  }

  // A real file without smoothing groups (all group 0).
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName((data + "/misc-github/PlayeRom_OpenGLFramework-3dsLoader/cube.3ds").c_str());
  reader->SetPlacementToAsStored();
  reader->Update();
  vtkPolyData* flat = Partition(reader->GetOutput(), 0);
  if (t3::check(flat != nullptr, "cube.3ds reads"))
  {
    t3::check_eq(long(flat->GetNumberOfPoints()), 36L, "cube.3ds: 8 vertices split to 36");
    t3::check_eq(FacetedCorners(flat), 36, "cube.3ds: faceted normals");
  }
}

// The exporter dialect of data/dialects/ (smoothing lists beside the face
// array): every block's points and normals equal the original file's.
void CheckDialects(const std::string& data)
{
  const char* pairs[][2] = {
    { "misc-github/PlayeRom_OpenGLFramework-3dsLoader/shield.3DS", "dialects/shield-smoothing-beside.3DS" },
    { "irrlicht/media/room.3ds", "dialects/room-lists-beside.3ds" },
  };
  for (const auto& p : pairs)
  {
    const std::string name = p[1];
    vtkNew<vtk3DSReader> original, dialect;
    original->SetFileName((data + "/" + p[0]).c_str());
    dialect->SetFileName((data + "/" + p[1]).c_str());
    original->Update();
    dialect->Update();
    unsigned blocks = original->GetOutput()->GetNumberOfPartitionedDataSets();
    if (!t3::check_eq(dialect->GetOutput()->GetNumberOfPartitionedDataSets(), blocks, name + ": blocks"))
      continue;
    long smooth = 0;
    for (unsigned b = 0; b < blocks; ++b)
    {
      vtkPolyData* want = Partition(original->GetOutput(), b);
      vtkPolyData* got = Partition(dialect->GetOutput(), b);
      if (!t3::check(want && got, name + ": block " + std::to_string(b)))
        continue;
      t3::check_eq(got->GetNumberOfPoints(), want->GetNumberOfPoints(), name + ": points (the split by groups)");
      vtkDataArray* nw = want->GetPointData()->GetNormals();
      vtkDataArray* ng = got->GetPointData()->GetNormals();
      if (!t3::check(nw && ng && nw->GetNumberOfTuples() == ng->GetNumberOfTuples(), name + ": normals"))
        continue;
      long same = 0;
      for (vtkIdType i = 0; i < nw->GetNumberOfTuples(); ++i)
      {
        double a[3], c[3];
        nw->GetTuple(i, a);
        ng->GetTuple(i, c);
        same += a[0] == c[0] && a[1] == c[1] && a[2] == c[2];
      }
      t3::check_eq(same, long(nw->GetNumberOfTuples()), name + ": normals equal the original's");
      smooth += long(3 * want->GetNumberOfCells()) - FacetedCorners(want);
    }
    t3::check(smooth > 0, name + ": the original has smooth-shaded corners");
  }
}

// A material library: no meshes, the material table.
void CheckLibrary(const std::string& work)
{
  tk_buf b;
  tk_init(&b);
  tk_begin(&b, LIB3DSC_CHUNK_MLIBMAGIC);
  for (const char* name : { "Brass", "Glass" })
  {
    tk_begin(&b, LIB3DSC_CHUNK_MAT_ENTRY);
    tk_begin(&b, LIB3DSC_CHUNK_MAT_NAME);
    tk_str(&b, name);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_MAT_SPECULAR);
    tk_begin(&b, LIB3DSC_CHUNK_COLOR_F);
    for (float c : { 0.25f, 0.5f, 1.0f })
      tk_f32(&b, c);
    tk_end(&b);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_MAT_TRANSPARENCY);
    tk_begin(&b, LIB3DSC_CHUNK_INT_PERCENTAGE);
    tk_u16(&b, 40);
    tk_end(&b);
    tk_end(&b);
    tk_flag(&b, LIB3DSC_CHUNK_MAT_TWO_SIDE);
    tk_end(&b); // MAT_ENTRY
  }
  tk_end(&b); // MLIBMAGIC
  const std::string path = work + "/library.mli";
  WriteFile(path, t3::take_bytes(b));
  t3::check(vtk3DSReader::CanReadFile(path.c_str()) == 1, "CanReadFile accepts a .mli");
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPartitionedDataSetCollection* out = reader->GetOutput();
  t3::check_eq(out->GetNumberOfPartitionedDataSets(), 0u, ".mli: empty collection");
  vtkFieldData* fd = out->GetFieldData();
  t3::check_eq(FieldString(fd, "MaterialNames", 1), std::string("Glass"), ".mli: second material");
  t3::check_near(FieldNumber(fd, "MaterialSpecular", 1, 1), 0.5, 0.0, ".mli: specular");
  t3::check_near(FieldNumber(fd, "MaterialTransparency", 0), 0.4, 1e-6, ".mli: transparency 40%");
  t3::check_near(FieldNumber(fd, "MaterialTwoSided", 0), 1.0, 0.0, ".mli: two-sided");
}

// Pieces: partition i on piece i % n, the assembly identical everywhere.
// Bytes the piece's read took, from the collection's field data.
uint64_t BytesRead(vtkPartitionedDataSetCollection* out)
{
  auto* a = vtkTypeUInt64Array::SafeDownCast(out->GetFieldData()->GetArray("BytesRead"));
  return a && a->GetNumberOfTuples() == 1 ? a->GetValue(0) : 0;
}

// Pieces: each reads only its share (lib3dsc::assign_ranks of the index):
// every partition on exactly one piece, names and assembly on all, and a
// piece's bytes those of its objects and the chunks every piece shares.
void CheckPieces(const std::string& data)
{
  const std::string path = data + "/misc-github/kjetilos_3ds-parser/frigate.3ds";
  lib3dsc::FileIndex index;
  t3::check(bool(lib3dsc::index_path(path, index)), "frigate indexes");
  const lib3dsc::RankPlan plan = lib3dsc::assign_ranks(index, 3);
  uint64_t shared = 12; // the root's and MDATA's headers
  for (const lib3dsc::SharedChunk& c : index.shared)
    shared += c.length;
  std::string xml0;
  unsigned total = 0;
  std::vector<int> holders(64, 0);
  for (int piece = 0; piece < 3; ++piece)
  {
    vtkNew<vtk3DSReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetPlacementToAsStored(); // a partition per mesh
    reader->MaterialColorsOn();
    reader->UpdatePiece(piece, 3, 0);
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    total = out->GetNumberOfPartitionedDataSets();
    for (unsigned i = 0; i < total && i < holders.size(); ++i)
    {
      vtkPolyData* pd = Partition(out, i);
      holders[i] += pd != nullptr;
      vtkDataArray* rgb = pd ? pd->GetCellData()->GetArray("MaterialColor") : nullptr;
      t3::check(!pd || (rgb && rgb->GetNumberOfTuples() == pd->GetNumberOfCells()),
        "piece " + std::to_string(piece) + ": MaterialColor on its partition " + std::to_string(i));
      t3::check(!Name(out, i).empty(), "names on every piece");
    }
    const std::string xml = out->GetDataAssembly()->SerializeToXML(vtkIndent());
    if (piece == 0)
      xml0 = xml;
    else
      t3::check(xml == xml0, "same assembly on piece " + std::to_string(piece));
    uint64_t own = 0;
    for (uint32_t o : plan.objects_of(unsigned(piece)))
      own += index.objects[o].length;
    const uint64_t read = BytesRead(out);
    t3::check(read >= own && read <= own + shared,
      "piece " + std::to_string(piece) + " reads its objects (" + std::to_string(own) + " B) and the shared chunks (" +
        std::to_string(shared) + " B): " + std::to_string(read) + " B of " + std::to_string(index.file_size));
  }
  t3::check_eq(total, 38u, "frigate: 38 partitions on every piece");
  t3::check(std::count(holders.begin(), holders.begin() + total, 1) == 38, "each partition on exactly one piece");

  // Keyframer: a drawn instance on its mesh's piece (CITY.3DS: 57, instances included).
  unsigned drawn = 0;
  std::map<std::string, std::set<int>> piecesOfMesh;
  for (int piece = 0; piece < 3; ++piece)
  {
    vtkNew<vtk3DSReader> reader;
    reader->SetFileName((data + "/secondreality/VISU/C/CITY.3DS").c_str());
    reader->UpdatePiece(piece, 3, 0);
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    t3::check_eq(out->GetNumberOfPartitionedDataSets(), 57u, "keyframer: 57 partitions on every piece");
    for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
      if (vtkPolyData* pd = Partition(out, i))
      {
        auto* mesh = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("ObjectName"));
        piecesOfMesh[mesh ? mesh->GetValue(0) : std::string()].insert(piece);
        ++drawn;
      }
  }
  t3::check_eq(drawn, 57u, "keyframer: CITY.3DS's 57 drawn partitions once over 3 pieces");
  bool together = piecesOfMesh.size() == 36;
  for (const auto& m : piecesOfMesh)
    together = together && m.second.size() == 1;
  t3::check(together, "keyframer: the 36 meshes each on one piece with all its drawings");
}

// Every value of two arrays, bit for bit (strings as strings).
bool SameArray(vtkAbstractArray* a, vtkAbstractArray* b)
{
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() || a->GetDataType() != b->GetDataType())
    return a == b;
  if (auto* sa = vtkStringArray::SafeDownCast(a))
  {
    auto* sb = vtkStringArray::SafeDownCast(b);
    for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
      if (sa->GetValue(i) != sb->GetValue(i))
        return false;
    return true;
  }
  const size_t bytes = size_t(a->GetNumberOfValues()) * size_t(a->GetDataTypeSize());
  return bytes == 0 || std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0), bytes) == 0;
}

bool SameFields(vtkFieldData* a, vtkFieldData* b)
{
  if (a->GetNumberOfArrays() != b->GetNumberOfArrays())
    return false;
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetAbstractArray(i);
    const char* name = x->GetName();
    if (name && std::string(name) == "BytesRead")
      continue; // the threaded read reads the shared chunks once per thread
    if (!SameArray(x, name ? b->GetAbstractArray(name) : b->GetAbstractArray(i)))
      return false;
  }
  return true;
}

// Two outputs, bit for bit: partitions, their names, arrays and cells, the
// field data and the assembly.
bool SameOutput(vtkPartitionedDataSetCollection* a, vtkPartitionedDataSetCollection* b)
{
  bool same = a->GetNumberOfPartitionedDataSets() == b->GetNumberOfPartitionedDataSets() &&
    SameFields(a->GetFieldData(), b->GetFieldData()) &&
    a->GetDataAssembly()->SerializeToXML(vtkIndent()) == b->GetDataAssembly()->SerializeToXML(vtkIndent());
  for (unsigned i = 0; same && i < a->GetNumberOfPartitionedDataSets(); ++i)
  {
    vtkPolyData* x = Partition(a, i);
    vtkPolyData* y = Partition(b, i);
    same = Name(a, i) == Name(b, i) && (x == nullptr) == (y == nullptr);
    if (!same || !x)
      continue;
    same = x->GetNumberOfPoints() == y->GetNumberOfPoints() &&
      SameArray(x->GetPoints()->GetData(), y->GetPoints()->GetData()) &&
      SameArray(x->GetPolys()->GetConnectivityArray(), y->GetPolys()->GetConnectivityArray()) &&
      SameArray(x->GetPolys()->GetOffsetsArray(), y->GetPolys()->GetOffsetsArray()) &&
      SameFields(x->GetPointData(), y->GetPointData()) && SameFields(x->GetCellData(), y->GetCellData()) &&
      SameFields(x->GetFieldData(), y->GetFieldData());
  }
  return same;
}

// A read over threads gives what one thread gives, bit for bit, on every data
// file and both placements; on a clean file it did run on the threads (its
// shared chunks read once per thread: more bytes than the file).
void CheckThreads(const std::string& data)
{
  int files = 0, threaded = 0;
  for (const t3::Expected& e : t3::read_expected(data))
  {
    if (e.raw("ok") != "true")
      continue;
    const std::string path = data + "/" + e.file();
    for (int placement : { vtk3DSReader::PLACEMENT_AS_STORED, vtk3DSReader::PLACEMENT_KEYFRAMER })
    {
      vtkNew<vtk3DSReader> one, three;
      for (vtk3DSReader* r : { one.Get(), three.Get() })
      {
        r->SetFileName(path.c_str());
        r->SetPlacement(placement);
        r->MaterialColorsOn(); // the appearance arrays too, as ParaView reads
        r->ResolveTexturesOn();
      }
      one->SetNumberOfThreads(1);
      three->SetNumberOfThreads(3);
      one->Update();
      three->Update();
      const bool same = SameOutput(one->GetOutput(), three->GetOutput());
      t3::check(same, e.file() + ": 3 threads give what 1 gives (" +
          (placement == vtk3DSReader::PLACEMENT_AS_STORED ? "AsStored" : "Keyframer") + ")");
      if (placement == vtk3DSReader::PLACEMENT_AS_STORED && e.num("warning_count") == 0)
        threaded += BytesRead(three->GetOutput()) > BytesRead(one->GetOutput());
    }
    ++files;
  }
  std::printf("threads: %d files read the same over 3 threads and 1, %d of them on the threads\n", files, threaded);
  t3::check(files >= 40 && threaded >= 25, "threaded reads compared on 40 files, 25 of them threaded");
}

// Keyframer placement read once (an update without a time step: placed
// while the file streams, nothing kept) gives what the cache of a time-step
// update gives at the segment start, bit for bit, on every data file and the
// sheared ones and a hand-made one; the streamed read keeps no cache (a time step reads again).
void CheckOneShot(const std::string& data, const std::string& work)
{
  std::vector<std::string> files;
  for (const t3::Expected& e : t3::read_expected(data))
    if (e.raw("ok") == "true")
      files.push_back(data + "/" + e.file());
  for (const char* f : { "sheared/test1-sheared.3ds", "sheared/CITY-sheared.3DS" })
    files.push_back(data + "/" + f);
  files.push_back(work + "/hand_keyframer.3ds"); // CheckKeyframerHand's: two drawings of A at the identity
  int compared = 0, instanced = 0;
  for (const std::string& path : files)
  {
    for (int normals : { 1, 0 })
    {
      vtkNew<vtk3DSReader> once, cached;
      for (vtk3DSReader* r : { once.Get(), cached.Get() })
      {
        r->SetFileName(path.c_str());
        r->SetComputeNormals(normals);
        r->MaterialColorsOn();
        r->ResolveTexturesOn();
      }
      once->Update();
      cached->UpdateInformation();
      const double* range = cached->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
      cached->UpdateTimeStep(range ? range[0] : 0.0);
      t3::check(SameOutput(once->GetOutput(), cached->GetOutput()),
        path + ": read once gives what the cache gives" + (normals ? "" : " (no normals)"));
      ++compared;
      std::set<std::string> meshes;
      vtkPartitionedDataSetCollection* out = once->GetOutput();
      for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
        if (vtkPolyData* pd = Partition(out, i))
          instanced += !meshes.insert(FieldString(pd->GetFieldData(), "ObjectName", 0)).second;
      if (range)
      {
        once->UpdateTimeStep(range[1]);
        t3::check_eq(once->GetNumberOfFileReads(), 2, path + ": a time step after a read once reads again");
      }
    }
  }
  std::printf("read once: %d reads the same as the cache's, %d drawings of a mesh drawn before\n", compared,
    instanced);
  t3::check(compared >= 80 && instanced >= 10, "read once compared on 40 files, 10 drawings of a mesh drawn before");
}

// The keyframer hierarchy as the assembly.
void CheckAssembly(const std::string& data)
{
  lib3dsc::Scene scene;
  const std::string path = data + "/assimp/models/3DS/CameraRollAnimWithChildObject.3ds";
  lib3dsc::read_path(path, scene);
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetPlacementToAsStored(); // nodes hold the meshes of their names
  reader->Update();
  vtkDataAssembly* a = reader->GetOutput()->GetDataAssembly();
  int nested = 0;
  for (const lib3dsc::Node& n : scene.nodes)
  {
    if (n.parent < 0 || n.chunk_id != 0xB002)
      continue;
    auto parent = std::find_if(scene.nodes.begin(), scene.nodes.end(),
      [&](const lib3dsc::Node& p) { return p.id == n.parent; });
    if (parent == scene.nodes.end())
      continue;
    std::vector<int> found = a->SelectNodes(
      { "//" + vtkDataAssembly::MakeValidNodeName(parent->name.c_str()) + "/" +
        vtkDataAssembly::MakeValidNodeName(n.name.c_str()) });
    t3::check_eq(found.size(), 1u, "child " + n.name + " under " + parent->name);
    if (!found.empty())
      nested += int(a->GetDataSetIndices(found[0], false).size());
  }
  t3::check(nested >= 1, "a nested node holds its mesh");
  // Every partition is somewhere in the assembly.
  std::vector<unsigned> all = a->GetDataSetIndices(vtkDataAssembly::GetRootNode());
  t3::check_eq(all.size(), size_t(reader->GetOutput()->GetNumberOfPartitionedDataSets()),
    "every partition in the assembly");
  // Flat without a keyframer.
  vtkNew<vtk3DSReader> flat;
  flat->SetFileName((data + "/vtk-data/iflamigm.3ds").c_str());
  flat->SetPlacementToAsStored();
  flat->Update();
  vtkDataAssembly* fa = flat->GetOutput()->GetDataAssembly();
  t3::check_eq(fa->GetNumberOfChildren(vtkDataAssembly::GetRootNode()), 33, "flat: a node per mesh");
}

void CheckApi(const std::string& data, const std::string& work)
{
  t3::check(vtk3DSReader::CanReadFile((data + "/assimp/models/3DS/test1.3ds").c_str()) == 1, "CanReadFile .3ds");
  t3::check(vtk3DSReader::CanReadFile((data + "/secondreality/3DS/PEILI.PRJ").c_str()) == 1, "CanReadFile .prj");
  t3::check(vtk3DSReader::CanReadFile((data + "/invalid/not-3ds/PAM.PRJ").c_str()) == 0, "CanReadFile not 3DS");
  t3::check(vtk3DSReader::CanReadFile((data + "/invalid/assimp/empty.3ds").c_str()) == 0, "CanReadFile empty");
  t3::check(vtk3DSReader::CanReadFile((work + "/missing.3ds").c_str()) == 0, "CanReadFile missing");
  t3::check(vtk3DSReader::CanReadFile(nullptr) == 0, "CanReadFile null");

  vtkNew<vtk3DSReader> reader;
  t3::check(reader->GetComputeNormals() && !reader->GetStrict(), "defaults: normals on, lenient");
  t3::check_eq(reader->GetPlacement(), int(vtk3DSReader::PLACEMENT_KEYFRAMER), "default placement: Keyframer");
  reader->SetFileName((data + "/irrlicht/media/sphere.3ds").c_str());
  reader->SetPlacementToAsStored(); // progress of the streamed read (Keyframer reads in RequestInformation)
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&progress);
  cb->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    static_cast<std::vector<double>*>(client)->push_back(static_cast<vtkAlgorithm*>(caller)->GetProgress());
  });
  reader->AddObserver(vtkCommand::ProgressEvent, cb);
  reader->Update();
  t3::check(progress.size() >= 3 && progress.back() == 1.0, "progress events end at 1");
  t3::check(std::is_sorted(progress.begin(), progress.end()), "progress never goes back");
  std::ostringstream print;
  reader->Print(print);
  t3::check(print.str().find("sphere.3ds") != std::string::npos &&
      print.str().find("ComputeNormals: On") != std::string::npos &&
      print.str().find("Placement: AsStored") != std::string::npos, "PrintSelf shows the settings");

  // Strict mode rejects what lenient mode survives (fels.3ds warns).
  vtkNew<vtk3DSReader> strict;
  strict->SetFileName((data + "/assimp/models/3DS/fels.3ds").c_str());
  strict->StrictOn(); // placement: the default (Keyframer)
  strict->Update();
  t3::check(strict->GetErrorCode() != 0 && strict->GetOutput()->GetNumberOfPartitionedDataSets() == 0,
    "strict: fels.3ds fails, no output");
}

// Keyframer placement (the default) on every data file with drawn counts in
// data/expected.jsonl (lib3ds 1.3 at the segment start): one partition per
// drawn instance, the shown ones holding lib3ds's drawn nodes, vertices and
// faces, bounds within 1e-5 of the drawn diagonal (left out where lib3ds 1.3
// is no reference, as in cxx:placement), NodeMatrix the Placer's transform.
void CheckKeyframerReference(const std::string& data)
{
  int files = 0, compared = 0;
  for (const t3::Expected& e : t3::read_expected(data))
  {
    if (e.raw("drawn_nodes").empty())
      continue;
    const std::string name = e.file(), path = data + "/" + name;
    lib3dsc::Scene scene;
    if (!t3::check(bool(lib3dsc::read_path(path, scene)), name + ": scene layer reads"))
      continue;
    ++files;
    const lib3dsc::Placement at = lib3dsc::Placer(scene).place();
    vtkNew<vtk3DSReader> reader;
    reader->SetFileName(path.c_str());
    reader->ComputeNormalsOff(); // points = the file's vertices
    reader->Update();
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    t3::check_eq(size_t(out->GetNumberOfPartitionedDataSets()), at.drawn.size(), name + ": a partition per drawn instance");
    long nodes = 0, vertices = 0, faces = 0;
    double bb[6] = { DBL_MAX, DBL_MAX, DBL_MAX, -DBL_MAX, -DBL_MAX, -DBL_MAX };
    for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets() && i < at.drawn.size(); ++i)
    {
      const lib3dsc::DrawnInstance& d = at.drawn[i];
      vtkPolyData* pd = Partition(out, i);
      if (!t3::check((pd == nullptr) == d.hidden, name + ": partition " + std::to_string(i) + " empty exactly when hidden") || !pd)
        continue;
      nodes += d.node >= 0;
      vertices += pd->GetNumberOfPoints();
      faces += pd->GetNumberOfPolys();
      vtkFieldData* fd = pd->GetFieldData();
      t3::check_eq(FieldNumber(fd, "NodeIndex", 0), double(d.node), name + ": NodeIndex");
      t3::check_eq(FieldString(fd, "ObjectName", 0), scene.meshes[d.mesh].name, name + ": ObjectName is the mesh drawn");
      t3::check_eq(FieldString(fd, "NodeInstance", 0), d.instance, name + ": NodeInstance");
      for (int k : { 0, 3, 5, 11 })
        t3::check_near(FieldNumber(fd, "NodeMatrix", 0, k), d.transform[size_t(k)], 0.0, name + ": NodeMatrix");
      if (pd->GetNumberOfPoints())
      {
        double b[6];
        pd->GetBounds(b);
        for (int k = 0; k < 3; ++k)
        {
          bb[k] = std::min(bb[k], b[2 * k]);
          bb[3 + k] = std::max(bb[3 + k], b[2 * k + 1]);
        }
      }
    }
    t3::check_eq(nodes, e.num("drawn_nodes"), name + ": drawn nodes (keyframer)");
    t3::check_eq(vertices, e.num("drawn_vertices"), name + ": drawn vertices (keyframer)");
    t3::check_eq(faces, e.num("drawn_faces"), name + ": drawn faces (keyframer)");
    std::vector<double> box = e.list("drawn_bbox");
    if (box.size() != 6 || t3::lib3ds_holds_last_key(scene.keyframer))
      continue;
    ++compared;
    const double diag = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) +
      (box[4] - box[1]) * (box[4] - box[1]) + (box[5] - box[2]) * (box[5] - box[2]));
    for (int k = 0; k < 6; ++k)
      t3::check_near(bb[k], box[size_t(k)], 1e-5 * std::max(diag, 1e-6), name + ": drawn bounds[" + std::to_string(k) + "] (keyframer)");
  }
  std::printf("keyframer placement vs lib3ds 1.3: %d files, bounds compared on %d\n", files, compared);
  t3::check(files >= 30 && compared >= 25, "drawn counts on at least 30 files, bounds on 25");

  // CITY.3DS: 36 meshes, 57 drawing nodes (21 instances), each node holding its partition.
  vtkNew<vtk3DSReader> city;
  city->SetFileName((data + "/secondreality/VISU/C/CITY.3DS").c_str());
  city->Update();
  vtkPartitionedDataSetCollection* out = city->GetOutput();
  unsigned shown = 0;
  for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
    shown += Partition(out, i) != nullptr;
  t3::check_eq(shown, 57u, "CITY.3DS: 57 drawn partitions");
  vtkDataAssembly* a = out->GetDataAssembly();
  t3::check_eq(a->GetDataSetIndices(vtkDataAssembly::GetRootNode()).size(), size_t(57),
    "CITY.3DS: every partition in the assembly");
}

// Hand-made bytes: mesh A drawn by node 0, by node 1 mirrored (scale -1 1 1,
// instance "mirror"), by node 2 hidden over frames [5, 8); mesh B drawn by no
// node.  Partitions keep their number over time, the mirror is wound the other
// way, and a new time step neither reads the file again nor sees a new file
// of the same name until its mtime or size changes.
void CheckKeyframerHand(const std::string& work)
{
  tk_buf b;
  tk_init(&b);
  tk_begin(&b, LIB3DSC_CHUNK_M3DMAGIC);
  tk_begin(&b, LIB3DSC_CHUNK_MDATA);
  t3::put_mesh(b, "A", { 1, 0, 0, 2, 0, 0, 1, 1, 0 }, { 0, 1, 2 });
  t3::put_mesh(b, "B", { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 }, { 0, 1, 2, 1, 3, 2 });
  tk_end(&b);
  tk_begin(&b, LIB3DSC_CHUNK_KFDATA);
  tk_begin(&b, LIB3DSC_CHUNK_KFSEG);
  tk_u32(&b, 0);
  tk_u32(&b, 10);
  tk_end(&b);
  const std::vector<uint32_t> hide{ 5, 8 };
  const std::array<float, 3> mirror{ { -1, 1, 1 } };
  t3::put_node(b, 0, "A", nullptr, nullptr);
  t3::put_node(b, 1, "A", nullptr, "mirror", &mirror);
  t3::put_node(b, 2, "A", &hide, nullptr);
  tk_end(&b);
  tk_end(&b);
  const std::string path = work + "/hand_keyframer.3ds";
  const std::vector<uint8_t> bytes = t3::take_bytes(b);
  WriteFile(path, bytes);

  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(path.c_str());
  reader->ComputeNormalsOff();
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  t3::check_eq(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 11, "hand: frames 0..10 as time steps");
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  t3::check(range && range[0] == 0 && range[1] == 10, "hand: time range 0..10");
  const int expectShown[] = { 4, 3, 4 }; // at frames 0, 5, 8
  const double frames[] = { 0, 5, 8 };
  std::vector<vtkPoints*> mirrorPoints;
  for (int s = 0; s < 3; ++s)
  {
    reader->UpdateTimeStep(frames[s]);
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    t3::check_eq(out->GetNumberOfPartitionedDataSets(), 4u, "hand: 4 partitions at every time");
    mirrorPoints.push_back(Partition(out, 1) ? Partition(out, 1)->GetPoints() : nullptr);
    int shown = 0;
    for (unsigned i = 0; i < 4; ++i)
      shown += Partition(out, i) != nullptr;
    t3::check_eq(shown, expectShown[s], "hand: shown partitions at frame " + std::to_string(int(frames[s])));
  }
  t3::check_eq(reader->GetNumberOfFileReads(), 1, "hand: one read for three time steps");
  t3::check(mirrorPoints[0] && mirrorPoints[0] == mirrorPoints[1] && mirrorPoints[1] == mirrorPoints[2],
    "hand: a node that does not move keeps its placed points over time steps");
  vtkPartitionedDataSetCollection* out = reader->GetOutput();
  t3::check_eq(Name(out, 1), std::string("A.mirror"), "hand: the instance's partition name");
  t3::check_eq(Name(out, 3), std::string("B"), "hand: B, drawn by no node, as stored");
  vtkPolyData* plain = Partition(out, 0);
  vtkPolyData* mirrored = Partition(out, 1);
  if (t3::check(plain && mirrored, "hand: both drawn"))
  {
    double p[3], q[3];
    plain->GetPoint(1, p);
    mirrored->GetPoint(1, q);
    t3::check(p[0] == 2 && q[0] == -2 && q[1] == p[1], "hand: the mirror's x negated");
    vtkIdType n1, n2;
    const vtkIdType *c1, *c2;
    plain->GetPolys()->GetCellAtId(0, n1, c1);
    mirrored->GetPolys()->GetCellAtId(0, n2, c2);
    t3::check(n1 == 3 && n2 == 3 && c1[0] == c2[0] && c1[1] == c2[2] && c1[2] == c2[1], "hand: the mirror's winding reversed");
    t3::check(plain->GetCellData()->GetArray("MaterialIndex") == mirrored->GetCellData()->GetArray("MaterialIndex"),
      "hand: instances share the mesh's cell data");
  }
  vtkDataAssembly* a = out->GetDataAssembly();
  t3::check_eq(a->GetNumberOfChildren(vtkDataAssembly::GetRootNode()), 4, "hand: 3 nodes and B under the root");
  t3::check_eq(a->GetDataSetIndices(a->GetChild(vtkDataAssembly::GetRootNode(), 1), false).size(), size_t(1),
    "hand: node 1 holds its partition");

  // The same name, other bytes and size: read again.  AsStored: as today.
  tk_buf other;
  tk_init(&other);
  tk_begin(&other, LIB3DSC_CHUNK_M3DMAGIC);
  tk_begin(&other, LIB3DSC_CHUNK_MDATA);
  t3::put_mesh(other, "C", { 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2 });
  tk_end(&other);
  tk_end(&other);
  WriteFile(path, t3::take_bytes(other));
  reader->Modified(); // as ParaView's Reload Files: the pipeline asks for information again
  reader->UpdateTimeStep(2);
  t3::check_eq(reader->GetNumberOfFileReads(), 2, "hand: a changed file is read again");
  t3::check_eq(reader->GetOutput()->GetNumberOfPartitionedDataSets(), 1u, "hand: the new file's mesh");
  t3::check_eq(reader->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 0,
    "hand: a static file has no time steps");

  WriteFile(path, bytes);
  vtkNew<vtk3DSReader> stored;
  stored->SetFileName(path.c_str());
  stored->SetPlacementToAsStored();
  stored->Update();
  t3::check_eq(stored->GetOutput()->GetNumberOfPartitionedDataSets(), 2u, "hand, as stored: a partition per mesh");
  t3::check_eq(stored->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 0,
    "hand, as stored: no time steps");
}

// An animated data file: the time steps are the segment's frames; each step's
// drawn bounds and camera are the scene layer's at that frame (fractional
// too), and stepping reads the file once.
void CheckKeyframerTime(const std::string& data)
{
  const std::string path = data + "/assimp/models/3DS/CameraRollAnimWithChildObject.3ds";
  lib3dsc::Scene scene;
  lib3dsc::read_path(path, scene);
  const lib3dsc::Placer placer(scene);
  const lib3dsc::KeyframerTree tree(scene.keyframer);
  if (!t3::check(placer.is_animated(), "CameraRollAnimWithChildObject is animated"))
    return;
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(path.c_str());
  reader->ComputeNormalsOff();
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  const lib3dsc::FrameRange fr = placer.frames();
  t3::check_eq(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), int(fr.end - fr.start) + 1,
    "time steps: one per frame of the segment");
  const double mid = (fr.start + fr.end) / 2;
  for (double t : { fr.start, mid, mid + 0.25, fr.end })
  {
    reader->UpdateTimeStep(t);
    lib3dsc::PlaceOptions po;
    po.frame = t;
    const lib3dsc::Placement at = placer.place(po);
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    std::vector<float> xyz;
    for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets() && i < at.drawn.size(); ++i)
    {
      vtkPolyData* pd = Partition(out, i);
      if (!pd || at.drawn[i].hidden)
        continue;
      lib3dsc::place_points(scene.meshes[at.drawn[i].mesh], at.drawn[i].transform, xyz);
      double p[3];
      const vtkIdType last = pd->GetNumberOfPoints() - 1;
      pd->GetPoint(last, p);
      for (int k = 0; k < 3; ++k)
        t3::check_near(p[k], xyz[size_t(3 * last + k)], 0.0, "placed point at frame " + std::to_string(t));
    }
    const std::vector<lib3dsc::NodePose> poses = tree.evaluate(t);
    for (size_t n = 0; n < poses.size(); ++n)
    {
      if (scene.keyframer.nodes[n].chunk_id != LIB3DSC_CHUNK_CAMERA_NODE_TAG)
        continue;
      vtkFieldData* fd = out->GetFieldData();
      t3::check_near(FieldNumber(fd, "CameraPositions", 0, 0), float(poses[n].world[3]), 0.0, "camera x at the frame");
      t3::check_near(FieldNumber(fd, "CameraPositions", 0, 2), float(poses[n].world[11]), 0.0, "camera z at the frame");
      if (poses[n].roll)
        t3::check_near(FieldNumber(fd, "CameraRolls", 0), float(*poses[n].roll), 0.0, "camera roll at the frame");
    }
  }
  t3::check_eq(reader->GetNumberOfFileReads(), 1, "four time steps, one read");
}

// A file read three ways: the scene layer (meshes kept) with its Placer,
// vtk3DSReader AsStored (updated) and Keyframer (information only); normals on.
struct ThreeReads
{
  lib3dsc::Scene scene;
  bool ok;
  std::unique_ptr<lib3dsc::Placer> placer;
  vtkNew<vtk3DSReader> stored, reader;
  explicit ThreeReads(const std::string& path)
    : ok(bool(lib3dsc::read_path(path, scene)))
    , placer(new lib3dsc::Placer(scene))
  {
    stored->SetFileName(path.c_str());
    stored->SetPlacementToAsStored();
    stored->Update();
    reader->SetFileName(path.c_str());
    reader->UpdateInformation();
  }
  lib3dsc::Placement At(double t) const
  {
    lib3dsc::PlaceOptions po;
    po.frame = t;
    return placer->place(po);
  }
};

// A new time step writes the last step's point and normal arrays again when
// nothing but the reader holds them, and fresh ones when the caller still
// holds the last output; either way every point and normal is the scene
// layer's placement of the stored ones (normals as AsStored gives them) bit
// for bit, and a held output keeps its values.
void CheckKeyframerReuse(const std::string& data)
{
  ThreeReads file(data + "/assimp/models/3DS/CameraRollAnimWithChildObject.3ds");
  vtk3DSReader* stored = file.stored;
  vtk3DSReader* reader = file.reader;
  auto at = [&](double t) { return file.At(t).drawn; };
  // The partition followed: one that moves between every two frames checked.
  unsigned moving = 0;
  while (moving < at(0).size() && (at(20)[moving].transform == at(30.5)[moving].transform ||
                                    at(30.5)[moving].transform == at(40)[moving].transform))
    ++moving;
  t3::check(moving < at(0).size(), "a partition moves between the frames checked");
  // Every drawn partition matches the scene layer at t; returns the moving one's points array.
  auto check = [&](double t, const std::string& what) -> vtkDataArray* {
    reader->UpdateTimeStep(t);
    const lib3dsc::Placement at = file.At(t);
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    size_t wrong = 0, values = 0;
    std::vector<float> xyz, normals;
    for (unsigned i = 0; i < at.drawn.size(); ++i)
    {
      vtkPolyData* pd = Partition(out, i);
      vtkPolyData* base = Partition(stored->GetOutput(), at.drawn[i].mesh);
      if (!t3::check(pd && base, what + ": partition drawn"))
        continue;
      auto* sp = vtkFloatArray::SafeDownCast(base->GetPoints()->GetData());
      auto* sn = vtkFloatArray::SafeDownCast(base->GetPointData()->GetNormals());
      auto* pp = vtkFloatArray::SafeDownCast(pd->GetPoints()->GetData());
      auto* pn = vtkFloatArray::SafeDownCast(pd->GetPointData()->GetNormals());
      if (!t3::check(sp && sn && pp && pn && pp->GetNumberOfValues() == sp->GetNumberOfValues(), what + ": arrays"))
        continue;
      const size_t n = size_t(sp->GetNumberOfTuples());
      xyz.resize(3 * n);
      normals.resize(3 * n);
      lib3dsc::place_points(sp->GetPointer(0), n, at.drawn[i].transform, xyz.data());
      lib3dsc::place_normals(sn->GetPointer(0), n, at.drawn[i].transform, normals.data());
      for (size_t k = 0; k < 3 * n; ++k)
        wrong += (pp->GetValue(vtkIdType(k)) != xyz[k]) + (pn->GetValue(vtkIdType(k)) != normals[k]);
      values += 6 * n;
    }
    t3::check_eq(wrong, size_t(0), what + ": every placed point and normal (" + std::to_string(values) + " values)");
    return Partition(out, moving) ? Partition(out, moving)->GetPoints()->GetData() : nullptr;
  };
  check(10, "frame 10");
  vtkDataArray* first = check(20, "frame 20");
  vtkDataArray* again = check(30.5, "frame 30.5");
  t3::check(first && first == again, "a new time step writes the last step's arrays when only the reader holds them");
  vtkSmartPointer<vtkPolyData> held = Partition(reader->GetOutput(), moving);
  const std::vector<float> before(vtkFloatArray::SafeDownCast(again)->GetPointer(0),
    vtkFloatArray::SafeDownCast(again)->GetPointer(0) + again->GetNumberOfValues());
  vtkDataArray* fresh = check(40, "frame 40, the last output held");
  t3::check(fresh && fresh != again, "a held output's arrays are not written: the new step has its own");
  const float* kept = vtkFloatArray::SafeDownCast(held->GetPoints()->GetData())->GetPointer(0);
  t3::check(std::equal(before.begin(), before.end(), kept), "the held output keeps frame 30.5's points");
  t3::check_eq(reader->GetNumberOfFileReads(), 1, "five time steps, one read");
}

// The collection's cameras and lights at the time step: on CITY.3DS (a
// five-key FOV track) the scene layer's FOV and colour (lib3ds agrees:
// cxx:keyframer_lib3ds), the lens 2400 / FOV, and at key frames the keys'
// own values; on hand-made bytes (a camera and a spotlight whose FOV, roll,
// colour, hotspot and falloff go linearly between two keys, each node with
// a hide track) the values worked out by hand, and CameraHidden /
// LightHidden over the hidden spans.
void CheckCamerasAndLights(const std::string& data, const std::string& work)
{
  const std::string city = data + "/secondreality/VISU/C/CITY.3DS";
  lib3dsc::Scene scene;
  lib3dsc::read_path(city, scene);
  const lib3dsc::KeyframerTree tree(scene.keyframer);
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(city.c_str());
  reader->UpdateInformation();
  // FlyCam's FOV keys (`3dsc dump`: its FOV track, 0xB023).
  const std::vector<std::pair<double, double>> keys{ { 0, 48 }, { 1675, 46.75 }, { 1688, 40 }, { 1700, 45 } };
  int compared = 0;
  for (double t : { 0.0, 1675.0, 1681.5, 1688.0, 1700.0, 1706.25 })
  {
    reader->UpdateTimeStep(t);
    vtkFieldData* fd = reader->GetOutput()->GetFieldData();
    const std::vector<lib3dsc::NodePose> poses = tree.evaluate(t);
    const std::string at = "CITY.3DS at frame " + std::to_string(t);
    for (size_t n = 0; n < poses.size(); ++n)
    {
      const lib3dsc::KeyframerNode& node = scene.keyframer.nodes[n];
      for (size_t c = 0; c < scene.cameras.size(); ++c)
        if (node.chunk_id == LIB3DSC_CHUNK_CAMERA_NODE_TAG && scene.cameras[c].name == node.name &&
          t3::check(bool(poses[n].fov), at + ": the camera has a FOV track"))
        {
          const vtkIdType i = vtkIdType(c);
          t3::check_near(FieldNumber(fd, "CameraFOVs", i), float(*poses[n].fov), 0.0, at + ": CameraFOVs");
          t3::check_near(FieldNumber(fd, "CameraLenses", i), float(2400 / *poses[n].fov), 0.0, at + ": lens");
          t3::check_eq(FieldNumber(fd, "CameraHidden", i), 0.0, at + ": camera shown");
          for (const auto& key : keys)
            if (key.first == t)
            {
              t3::check_near(FieldNumber(fd, "CameraFOVs", i), key.second, 1e-5, at + ": the key's FOV");
              t3::check_near(FieldNumber(fd, "CameraLenses", i), 2400 / key.second, 1e-4, at + ": the key's lens");
            }
          ++compared;
        }
      for (size_t l = 0; l < scene.lights.size(); ++l)
        if (node.chunk_id == LIB3DSC_CHUNK_LIGHT_NODE_TAG && scene.lights[l].name == node.name && poses[n].color)
          for (int k = 0; k < 3; ++k)
            t3::check_near(FieldNumber(fd, "LightColors", vtkIdType(l), k), float((*poses[n].color)[size_t(k)]), 0.0,
              at + ": light colour");
    }
  }
  t3::check_eq(compared, 6, "CITY.3DS: the camera at six frames");
  t3::check_near(scene.cameras.at(0).lens, 50.0, 0.0, "CITY.3DS: stored lens 50 mm = 2400 / its first FOV key");

  tk_buf b;
  tk_init(&b);
  tk_begin(&b, LIB3DSC_CHUNK_M3DMAGIC);
  tk_begin(&b, LIB3DSC_CHUNK_MDATA);
  t3::put_mesh(b, "A", { 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2 });
  tk_begin(&b, LIB3DSC_CHUNK_NAMED_OBJECT);
  tk_str(&b, "Cam");
  t3::put_floats(b, LIB3DSC_CHUNK_N_CAMERA, { 0, -10, 0, 0, 0, 0, 0, 35 }); // position, target, roll, lens
  tk_end(&b);
  tk_begin(&b, LIB3DSC_CHUNK_NAMED_OBJECT);
  tk_str(&b, "Spot");
  tk_begin(&b, LIB3DSC_CHUNK_N_DIRECT_LIGHT);
  for (float v : { 0.f, 0.f, 10.f })
    tk_f32(&b, v);
  t3::put_floats(b, LIB3DSC_CHUNK_COLOR_F, { 1, 1, 1 });
  t3::put_floats(b, LIB3DSC_CHUNK_DL_SPOTLIGHT, { 0, 0, 0, 10, 15 }); // target, hotspot, falloff
  tk_end(&b);
  tk_end(&b);
  tk_end(&b);
  tk_begin(&b, LIB3DSC_CHUNK_KFDATA);
  t3::put_segment(b, 0, 10);
  t3::begin_node(b, LIB3DSC_CHUNK_CAMERA_NODE_TAG, 0, "Cam");
  t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, { 0, 10 }, { 0, -10, 0, 0, -20, 0 });
  t3::put_track(b, LIB3DSC_CHUNK_FOV_TRACK_TAG, { 0, 10 }, { 60, 40 });
  t3::put_track(b, LIB3DSC_CHUNK_ROLL_TRACK_TAG, { 0, 10 }, { 0, 20 });
  t3::put_track(b, LIB3DSC_CHUNK_HIDE_TRACK_TAG, { 3, 7 }, {});
  tk_end(&b);
  t3::begin_node(b, LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG, 1, "Spot");
  t3::put_track(b, LIB3DSC_CHUNK_COL_TRACK_TAG, { 0, 10 }, { 1, 0, 0, 0, 0, 1 });
  t3::put_track(b, LIB3DSC_CHUNK_HOT_TRACK_TAG, { 0, 10 }, { 20, 40 });
  t3::put_track(b, LIB3DSC_CHUNK_FALL_TRACK_TAG, { 0, 10 }, { 30, 50 });
  t3::put_track(b, LIB3DSC_CHUNK_HIDE_TRACK_TAG, { 2 }, {});
  tk_end(&b);
  tk_end(&b);
  tk_end(&b);
  const std::string path = work + "/hand_camera_light.3ds";
  WriteFile(path, t3::take_bytes(b));

  vtkNew<vtk3DSReader> hand;
  hand->SetFileName(path.c_str());
  hand->UpdateInformation();
  t3::check_eq(hand->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 11,
    "camera and light: animated, frames 0..10");
  struct Expect
  {
    double t, fov, roll, r, b, hotspot, falloff, y;
    int camHidden, lightHidden;
  };
  for (const Expect& e : { Expect{ 0, 60, 0, 1, 0, 20, 30, -10, 0, 0 }, Expect{ 5, 50, 10, 0.5, 0.5, 30, 40, -15, 1, 1 },
         Expect{ 7.5, 45, 15, 0.25, 0.75, 35, 45, -17.5, 0, 1 } })
  {
    hand->UpdateTimeStep(e.t);
    vtkFieldData* fd = hand->GetOutput()->GetFieldData();
    const std::string at = "camera and light at frame " + std::to_string(e.t);
    t3::check_near(FieldNumber(fd, "CameraFOVs", 0), e.fov, 1e-4, at + ": FOV");
    t3::check_near(FieldNumber(fd, "CameraLenses", 0), 2400 / e.fov, 1e-4, at + ": lens = 2400 / FOV");
    t3::check_near(FieldNumber(fd, "CameraRolls", 0), e.roll, 1e-4, at + ": roll");
    t3::check_near(FieldNumber(fd, "CameraPositions", 0, 1), e.y, 1e-4, at + ": camera y");
    t3::check_eq(FieldNumber(fd, "CameraHidden", 0), double(e.camHidden), at + ": CameraHidden");
    t3::check_near(FieldNumber(fd, "LightColors", 0, 0), e.r, 1e-5, at + ": red");
    t3::check_near(FieldNumber(fd, "LightColors", 0, 1), 0, 1e-5, at + ": green");
    t3::check_near(FieldNumber(fd, "LightColors", 0, 2), e.b, 1e-5, at + ": blue");
    t3::check_near(FieldNumber(fd, "LightHotspots", 0), e.hotspot, 1e-4, at + ": hotspot");
    t3::check_near(FieldNumber(fd, "LightFalloffs", 0), e.falloff, 1e-4, at + ": falloff");
    t3::check_eq(FieldNumber(fd, "LightHidden", 0), double(e.lightHidden), at + ": LightHidden");
  }
  vtkNew<vtk3DSReader> stored;
  stored->SetFileName(path.c_str());
  stored->SetPlacementToAsStored();
  stored->Update();
  vtkFieldData* fd = stored->GetOutput()->GetFieldData();
  t3::check(FieldNumber(fd, "CameraLenses", 0) == 35 && FieldNumber(fd, "LightHotspots", 0) == 10 &&
      fd->GetArray("CameraHidden") == nullptr,
    "camera and light, as stored: the file's values, no keyframer arrays");
}

// data/keyframed/PXLSHIP-animated.3DS (tests/make_keyframed.py): real
// meshes drawn by moving nodes, three of them with a mesh matrix of negative
// determinant (which alone does not mirror the drawing: keyframer.hpp), one
// node scaled by -1 in x (which does), one hidden, one morphing onto another
// mesh.  At each frame, every drawn partition's normals are the stored ones
// (AsStored) through the inverse transpose of its NodeMatrix (vtkMatrix4x4's
// inverse, renormalized), its triangles are the stored ones wound the other
// way exactly where NodeMatrix's determinant is negative, and so every face
// keeps the side its normals are on: sign((b - a) x (c - a) . (na + nb + nc))
// is the stored face's.
void CheckMirroredFile(const std::string& data)
{
  ThreeReads file(data + "/keyframed/PXLSHIP-animated.3DS");
  if (!t3::check(file.ok, "PXLSHIP-animated reads"))
    return;
  const lib3dsc::Scene& scene = file.scene;
  vtk3DSReader* stored = file.stored;
  vtk3DSReader* reader = file.reader;
  int mirroredShown = 0, negativeMesh = 0, hiddenSeen = 0, morphed = 0;
  size_t faces = 0, badWinding = 0, badNormals = 0;
  for (double t : { 0.0, 11.375, 30.0 })
  {
    reader->UpdateTimeStep(t);
    const lib3dsc::Placement at = file.At(t);
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    for (unsigned i = 0; i < at.drawn.size(); ++i)
    {
      const lib3dsc::DrawnInstance& d = at.drawn[i];
      vtkPolyData* pd = Partition(out, i);
      vtkPolyData* base = Partition(stored->GetOutput(), d.mesh);
      hiddenSeen += d.hidden && !pd;
      if (d.hidden || !t3::check(pd && base, "PXLSHIP-animated: partition drawn"))
        continue;
      morphed += d.mesh != d.node_mesh;
      const std::array<float, 12>& mm = scene.meshes[d.mesh].matrix; // X, Y, Z axes, origin
      negativeMesh += mm[0] * (mm[4] * mm[8] - mm[5] * mm[7]) - mm[1] * (mm[3] * mm[8] - mm[5] * mm[6]) +
          mm[2] * (mm[3] * mm[7] - mm[4] * mm[6]) < 0;
      vtkNew<vtkMatrix4x4> m;
      for (int k = 0; k < 16; ++k)
        m->SetElement(k / 4, k % 4, FieldNumber(pd->GetFieldData(), "NodeMatrix", 0, k));
      const bool mirrors = m->Determinant() < 0;
      t3::check_eq(d.mirrors, mirrors, "PXLSHIP-animated: mirrors exactly where NodeMatrix does");
      mirroredShown += mirrors;
      m->Invert();
      m->Transpose();
      vtkDataArray* sn = base->GetPointData()->GetNormals();
      vtkDataArray* pn = pd->GetPointData()->GetNormals();
      for (vtkIdType p = 0; p < pd->GetNumberOfPoints(); ++p)
      {
        double n[4] = { 0, 0, 0, 0 }, q[4];
        sn->GetTuple(p, n);
        m->MultiplyPoint(n, q);
        const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        for (int k = 0; k < 3; ++k)
          badNormals += std::fabs(pn->GetComponent(p, k) - q[k] / len) > 1e-6;
      }
      // The side of a face its normals are on: the sign of its winding's normal . their sum.
      auto side = [](vtkPolyData* poly, const vtkIdType* c) {
        double a[3], b[3], e[3], s[3] = { 0, 0, 0 }, x[3];
        poly->GetPoint(c[0], a);
        poly->GetPoint(c[1], b);
        poly->GetPoint(c[2], e);
        for (int k = 0; k < 3; ++k)
        {
          b[k] -= a[k];
          e[k] -= a[k];
          for (int v = 0; v < 3; ++v)
            s[k] += poly->GetPointData()->GetNormals()->GetComponent(c[v], k);
        }
        vtkMath::Cross(b, e, x);
        const double dot = vtkMath::Dot(x, s);
        return dot > 1e-9 ? 1 : dot < -1e-9 ? -1 : 0;
      };
      for (vtkIdType f = 0; f < pd->GetNumberOfPolys(); ++f)
      {
        vtkIdType n1, n2;
        const vtkIdType *placed, *orig;
        pd->GetPolys()->GetCellAtId(f, n1, placed);
        base->GetPolys()->GetCellAtId(f, n2, orig);
        const bool reversed = placed[0] == orig[0] && placed[1] == orig[2] && placed[2] == orig[1];
        const bool same = placed[0] == orig[0] && placed[1] == orig[1] && placed[2] == orig[2];
        badWinding += n1 != 3 || n2 != 3 || !(mirrors ? reversed : same) || side(pd, placed) != side(base, orig);
        ++faces;
      }
    }
  }
  std::printf("PXLSHIP-animated: %zu placed faces, %d mirrored drawings, %d of a negative mesh matrix, %d hidden, "
              "%d morphed\n", faces, mirroredShown, negativeMesh, hiddenSeen, morphed);
  t3::check_eq(badWinding, size_t(0), "PXLSHIP-animated: each face wound as its mesh matrix says, on its normals' side");
  t3::check_eq(badNormals, size_t(0), "PXLSHIP-animated: normals through the inverse transpose");
  t3::check(mirroredShown == 3 && negativeMesh >= 4 && hiddenSeen == 3 && morphed == 2,
    "PXLSHIP-animated: siipi01 mirrored at three frames, negative mesh matrices, runko hidden, Object morphed twice");
}

// One damaged file, with either placement: the core's message, no output, no crash.
int Reject(const char* path)
{
  bool rejected = true;
  for (int placement : { vtk3DSReader::PLACEMENT_KEYFRAMER, vtk3DSReader::PLACEMENT_AS_STORED })
  {
    vtkNew<vtk3DSReader> reader;
    reader->SetFileName(path);
    reader->SetPlacement(placement);
    reader->Update();
    vtkPartitionedDataSetCollection* out = reader->GetOutput();
    rejected = rejected && reader->GetErrorCode() != 0 && out->GetNumberOfPartitionedDataSets() == 0 &&
      out->GetFieldData()->GetNumberOfArrays() == 0;
  }
  std::printf(rejected ? "rejected with no output\n" : "NOT rejected\n");
  return rejected ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc == 3 && std::string(argv[1]) == "--reject")
    return Reject(argv[2]);
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: test_vtk3ds_reader DATA_DIR WORK_DIR | --reject FILE\n");
    return 2;
  }
  const std::string data = argv[1], work = argv[2];
  CheckReference(data);
  CheckMaterials(data);
  CheckTableInPartitions(data);
  CheckAppearance(data, work);
  CheckNormals(data, work);
  CheckDialects(data);
  CheckLibrary(work);
  CheckPieces(data);
  CheckThreads(data);
  CheckAssembly(data);
  CheckApi(data, work);
  CheckKeyframerReference(data);
  CheckKeyframerHand(work);
  CheckOneShot(data, work);
  CheckKeyframerTime(data);
  CheckKeyframerReuse(data);
  CheckCamerasAndLights(data, work);
  CheckMirroredFile(data);
  return tk_finish("test_vtk3ds_reader");
}
