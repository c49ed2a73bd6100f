// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataAssembly.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <lib3dsc/scene.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtk3DSReader);

namespace
{

template <class ArrayT>
vtkSmartPointer<ArrayT> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

vtkSmartPointer<vtkStringArray> NewStrings(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkStringArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

// Float tuples from a member of each element, e.g. every material's diffuse colour.
template <class T, class Get>
vtkSmartPointer<vtkFloatArray> FloatColumn(
  const char* name, int components, const std::vector<T>& rows, Get get)
{
  auto a = NewArray<vtkFloatArray>(name, components, vtkIdType(rows.size()));
  float* out = a->GetPointer(0);
  for (const T& row : rows)
  {
    const float* v = get(row);
    out = std::copy(v, v + components, out);
  }
  return a;
}

template <class T, class Get>
vtkSmartPointer<vtkStringArray> StringColumn(const char* name, const std::vector<T>& rows, Get get)
{
  auto a = NewStrings(name, vtkIdType(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i)
  {
    a->SetValue(vtkIdType(i), get(rows[i]));
  }
  return a;
}

// The material table: one tuple per material, one per map.
vtkSmartPointer<vtkFieldData> MaterialTable(const std::vector<lib3dsc::Material>& mats)
{
  auto fd = vtkSmartPointer<vtkFieldData>::New();
  using M = lib3dsc::Material;
  fd->AddArray(StringColumn("MaterialNames", mats, [](const M& m) { return m.name; }));
  fd->AddArray(FloatColumn("MaterialAmbient", 3, mats, [](const M& m) { return m.ambient.data(); }));
  fd->AddArray(FloatColumn("MaterialDiffuse", 3, mats, [](const M& m) { return m.diffuse.data(); }));
  fd->AddArray(FloatColumn("MaterialSpecular", 3, mats, [](const M& m) { return m.specular.data(); }));
  fd->AddArray(FloatColumn("MaterialShininess", 1, mats, [](const M& m) { return &m.shininess; }));
  fd->AddArray(FloatColumn(
    "MaterialShininessStrength", 1, mats, [](const M& m) { return &m.shininess_strength; }));
  fd->AddArray(
    FloatColumn("MaterialTransparency", 1, mats, [](const M& m) { return &m.transparency; }));
  fd->AddArray(
    FloatColumn("MaterialSelfIllumination", 1, mats, [](const M& m) { return &m.self_illum; }));
  auto twoSided = NewArray<vtkUnsignedCharArray>("MaterialTwoSided", 1, vtkIdType(mats.size()));
  auto shading = NewArray<vtkIntArray>("MaterialShading", 1, vtkIdType(mats.size()));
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
  auto owner = NewArray<vtkIntArray>("MapMaterial", 1, vtkIdType(maps.size()));
  auto tiling = NewArray<vtkIntArray>("MapTiling", 1, vtkIdType(maps.size()));
  for (size_t i = 0; i < maps.size(); ++i)
  {
    owner->SetValue(vtkIdType(i), maps[i].material);
    tiling->SetValue(vtkIdType(i), maps[i].map->tiling);
  }
  fd->AddArray(owner);
  fd->AddArray(StringColumn("MapKind", maps, [](const MapRow& r) { return r.map->kind; }));
  fd->AddArray(StringColumn("MapFileName", maps, [](const MapRow& r) { return r.map->file_name; }));
  fd->AddArray(FloatColumn("MapAmount", 1, maps, [](const MapRow& r) { return &r.map->amount; }));
  fd->AddArray(FloatColumn("MapUScale", 1, maps, [](const MapRow& r) { return &r.map->u_scale; }));
  fd->AddArray(FloatColumn("MapVScale", 1, maps, [](const MapRow& r) { return &r.map->v_scale; }));
  fd->AddArray(FloatColumn("MapUOffset", 1, maps, [](const MapRow& r) { return &r.map->u_offset; }));
  fd->AddArray(FloatColumn("MapVOffset", 1, maps, [](const MapRow& r) { return &r.map->v_offset; }));
  fd->AddArray(FloatColumn("MapRotation", 1, maps, [](const MapRow& r) { return &r.map->rotation; }));
  fd->AddArray(tiling);
  return fd;
}

void AddSceneArrays(vtkFieldData* fd, const lib3dsc::Scene& scene)
{
  using L = lib3dsc::Light;
  using C = lib3dsc::Camera;
  const auto& lights = scene.lights;
  const auto& cams = scene.cameras;
  fd->AddArray(StringColumn("LightNames", lights, [](const L& l) { return l.name; }));
  fd->AddArray(FloatColumn("LightPositions", 3, lights, [](const L& l) { return l.position.data(); }));
  fd->AddArray(FloatColumn("LightColors", 3, lights, [](const L& l) { return l.color.data(); }));
  fd->AddArray(FloatColumn("LightMultipliers", 1, lights, [](const L& l) { return &l.multiplier; }));
  fd->AddArray(FloatColumn("LightTargets", 3, lights, [](const L& l) { return l.target.data(); }));
  fd->AddArray(FloatColumn("LightHotspots", 1, lights, [](const L& l) { return &l.hotspot; }));
  fd->AddArray(FloatColumn("LightFalloffs", 1, lights, [](const L& l) { return &l.falloff; }));
  auto off = NewArray<vtkUnsignedCharArray>("LightOff", 1, vtkIdType(lights.size()));
  auto spot = NewArray<vtkUnsignedCharArray>("LightSpot", 1, vtkIdType(lights.size()));
  for (size_t i = 0; i < lights.size(); ++i)
  {
    off->SetValue(vtkIdType(i), lights[i].off ? 1 : 0);
    spot->SetValue(vtkIdType(i), lights[i].spot ? 1 : 0);
  }
  fd->AddArray(off);
  fd->AddArray(spot);

  fd->AddArray(StringColumn("CameraNames", cams, [](const C& c) { return c.name; }));
  fd->AddArray(FloatColumn("CameraPositions", 3, cams, [](const C& c) { return c.position.data(); }));
  fd->AddArray(FloatColumn("CameraTargets", 3, cams, [](const C& c) { return c.target.data(); }));
  fd->AddArray(FloatColumn("CameraRolls", 1, cams, [](const C& c) { return &c.roll; }));
  fd->AddArray(FloatColumn("CameraLenses", 1, cams, [](const C& c) { return &c.lens; }));
  fd->AddArray(FloatColumn("CameraRanges", 2, cams, [](const C& c) { return &c.near_range; }));

  if (scene.has_frames)
  {
    auto frames = NewArray<vtkIntArray>("FrameRange", 2, 1);
    frames->SetValue(0, int(scene.frame_start));
    frames->SetValue(1, int(scene.frame_end));
    fd->AddArray(frames);
  }
  fd->AddArray(StringColumn("Warnings", scene.warnings, [](const std::string& w) { return w; }));
}

// One mesh as polydata.  With normals, points past the file's vertices are
// copies made by the smoothing-group split.
vtkSmartPointer<vtkPolyData> MeshToPolyData(
  const lib3dsc::Mesh& mesh, bool withNormals, lib3dsc::SmoothNormals& sn)
{
  const vtkIdType nv = vtkIdType(mesh.vertex_count());
  const vtkIdType nf = vtkIdType(mesh.face_count());
  const bool hasUV = !mesh.uvs.empty();
  if (withNormals)
  {
    lib3dsc::smooth_normals(mesh, sn);
  }
  const vtkIdType np = withNormals ? vtkIdType(sn.point_source.size()) : nv;

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  auto xyz = NewArray<vtkFloatArray>("Points", 3, np);
  float* p = xyz->GetPointer(0);
  std::copy(mesh.points.begin(), mesh.points.end(), p);
  for (vtkIdType i = nv; i < np; ++i)
  {
    std::memcpy(p + 3 * i, &mesh.points[3 * size_t(sn.point_source[size_t(i)])], 3 * sizeof(float));
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  poly->SetPoints(points);

  if (hasUV)
  {
    auto uv = NewArray<vtkFloatArray>("TCoords", 2, np);
    float* t = uv->GetPointer(0);
    std::copy(mesh.uvs.begin(), mesh.uvs.end(), t);
    for (vtkIdType i = nv; i < np; ++i)
    {
      std::memcpy(t + 2 * i, &mesh.uvs[2 * size_t(sn.point_source[size_t(i)])], 2 * sizeof(float));
    }
    poly->GetPointData()->SetTCoords(uv);
  }
  if (withNormals)
  {
    auto n = NewArray<vtkFloatArray>("Normals", 3, np);
    std::copy(sn.normals.begin(), sn.normals.end(), n->GetPointer(0));
    poly->GetPointData()->SetNormals(n);
  }

  // Indices stay far below 2^31 (65535 vertices, at most three copies each).
  auto offsets = NewArray<vtkTypeInt32Array>("offsets", 1, nf + 1);
  auto conn = NewArray<vtkTypeInt32Array>("connectivity", 1, 3 * nf);
  int32_t* o = offsets->GetPointer(0);
  int32_t* c = conn->GetPointer(0);
  for (vtkIdType f = 0; f <= nf; ++f)
  {
    o[f] = int32_t(3 * f);
  }
  if (withNormals)
  {
    std::copy(sn.corners.begin(), sn.corners.end(), c);
  }
  else
  {
    for (vtkIdType f = 0; f < nf; ++f)
    {
      const lib3dsc::Face& face = mesh.faces[size_t(f)];
      c[3 * f + 0] = face.a;
      c[3 * f + 1] = face.b;
      c[3 * f + 2] = face.c;
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, conn);
  poly->SetPolys(polys);

  auto material = NewArray<vtkIntArray>("MaterialIndex", 1, nf);
  std::copy(mesh.face_material.begin(), mesh.face_material.end(), material->GetPointer(0));
  auto smoothing = NewArray<vtkUnsignedIntArray>("SmoothingGroups", 1, nf);
  std::copy(mesh.smoothing.begin(), mesh.smoothing.end(), smoothing->GetPointer(0));
  auto flags = NewArray<vtkUnsignedShortArray>("EdgeFlags", 1, nf);
  unsigned short* fl = flags->GetPointer(0);
  for (vtkIdType f = 0; f < nf; ++f)
  {
    fl[f] = mesh.faces[size_t(f)].flags;
  }
  vtkCellData* cd = poly->GetCellData();
  cd->AddArray(material);
  cd->AddArray(smoothing);
  cd->AddArray(flags);

  vtkFieldData* fd = poly->GetFieldData();
  auto name = NewStrings("ObjectName", 1);
  name->SetValue(0, mesh.name);
  fd->AddArray(name);
  auto matrix = NewArray<vtkFloatArray>("MeshMatrix", 12, 1);
  std::copy(mesh.matrix.begin(), mesh.matrix.end(), matrix->GetPointer(0));
  fd->AddArray(matrix);
  return poly;
}

// The assembly: the keyframer's node tree, each object node holding the
// meshes of its name; meshes no node names, and files without a keyframer,
// get one node each under the root.
void BuildAssembly(vtkDataAssembly* assembly, const lib3dsc::Scene& scene,
  const std::vector<std::string>& meshNames)
{
  assembly->Initialize();
  assembly->SetRootNodeName("Scene");
  const int root = vtkDataAssembly::GetRootNode();
  std::multimap<std::string, unsigned int> meshesByName;
  for (size_t i = 0; i < meshNames.size(); ++i)
  {
    meshesByName.emplace(meshNames[i], unsigned(i));
  }
  std::vector<bool> placed(meshNames.size(), false);

  const auto& nodes = scene.nodes;
  std::map<int32_t, size_t> byId;
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    if (nodes[i].id >= 0)
    {
      byId.emplace(nodes[i].id, i);
    }
  }
  // Parents first; a node whose parent is missing (or a cycle) goes under the root.
  std::vector<int> made(nodes.size(), -1);
  std::vector<bool> visiting(nodes.size(), false);
  auto make = [&](size_t i, auto& self) -> int {
    if (made[i] >= 0)
    {
      return made[i];
    }
    int parent = root;
    visiting[i] = true;
    auto it = byId.find(nodes[i].parent);
    if (nodes[i].parent >= 0 && it != byId.end() && !visiting[it->second])
    {
      parent = self(it->second, self);
    }
    visiting[i] = false;
    const lib3dsc::Node& n = nodes[i];
    std::string label = n.name == "$$$DUMMY" && !n.instance.empty() ? n.instance : n.name;
    if (label.empty())
    {
      label = "node";
    }
    const int id = assembly->AddNode(vtkDataAssembly::MakeValidNodeName(label.c_str()).c_str(), parent);
    assembly->SetAttribute(id, "label", label.c_str());
    assembly->SetAttribute(id, "node_id", n.id);
    assembly->SetAttribute(id, "chunk", int(n.chunk_id));
    if (!n.instance.empty())
    {
      assembly->SetAttribute(id, "instance", n.instance.c_str());
    }
    if (n.chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG)
    {
      auto range = meshesByName.equal_range(n.name);
      for (auto m = range.first; m != range.second; ++m)
      {
        assembly->AddDataSetIndex(id, m->second);
        placed[m->second] = true;
      }
    }
    made[i] = id;
    return id;
  };
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    make(i, make);
  }
  for (size_t i = 0; i < meshNames.size(); ++i)
  {
    if (!placed[i])
    {
      const std::string& label = meshNames[i].empty() ? std::string("mesh") : meshNames[i];
      const int id =
        assembly->AddNode(vtkDataAssembly::MakeValidNodeName(label.c_str()).c_str(), root);
      assembly->SetAttribute(id, "label", label.c_str());
      assembly->AddDataSetIndex(id, unsigned(i));
    }
  }
}

}  // namespace

vtk3DSReader::vtk3DSReader()
{
  this->SetNumberOfInputPorts(0);
}

vtk3DSReader::~vtk3DSReader()
{
  this->SetFileName(nullptr);
}

int vtk3DSReader::CanReadFile(const char* filename)
{
  if (!filename)
  {
    return 0;
  }
  FILE* f = std::fopen(filename, "rb");
  if (!f)
  {
    return 0;
  }
  unsigned char head[6];
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  return lib3dsc::can_read(head, n) ? 1 : 0;
}

int vtk3DSReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtk3DSReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPartitionedDataSetCollection* output = vtkPartitionedDataSetCollection::GetData(outInfo);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "A FileName must be specified.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  int piece = 0, pieces = 1;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    pieces = std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  }

  std::vector<vtkSmartPointer<vtkPolyData>> meshes;
  std::vector<std::string> names;
  lib3dsc::SmoothNormals scratch;
  lib3dsc::Scene scene;
  lib3dsc::ReadOptions opt;
  opt.strict = this->Strict;
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    names.push_back(m.name);
    const bool mine = int(m.index % unsigned(pieces)) == piece;
    meshes.push_back(mine ? MeshToPolyData(m, this->ComputeNormals, scratch) : nullptr);
  };
  double reported = 0.0;
  opt.on_progress = [&](uint64_t done, uint64_t total) {
    const double f = total ? double(done) / double(total) : 0.0;
    if (f - reported >= 0.01 || (done == total && f > reported))
    {
      reported = f;
      this->UpdateProgress(f);
    }
  };

  this->UpdateProgress(0.0);
  lib3dsc::ReadResult result;
  try
  {
    result = lib3dsc::read_path(this->FileName, scene, opt);
  }
  catch (const std::exception& e)
  {
    result.ok = false;
    result.message = e.what();
  }
  if (!result)
  {
    output->Initialize();
    vtkErrorMacro(<< "Cannot read " << this->FileName << ": " << result.message);
    this->SetErrorCode(result.error.code == LIB3DSC_E_IO ? vtkErrorCode::CannotOpenFileError
                                                         : vtkErrorCode::FileFormatError);
    return 0;
  }

  vtkSmartPointer<vtkFieldData> materials = MaterialTable(scene.materials);
  output->SetNumberOfPartitionedDataSets(unsigned(meshes.size()));
  for (size_t i = 0; i < meshes.size(); ++i)
  {
    vtkNew<vtkPartitionedDataSet> pds;
    if (meshes[i])
    {
      vtkFieldData* fd = meshes[i]->GetFieldData();
      for (int a = 0; a < materials->GetNumberOfArrays(); ++a)
      {
        fd->AddArray(materials->GetAbstractArray(a));
      }
      pds->SetPartition(0, meshes[i]);
    }
    output->SetPartitionedDataSet(unsigned(i), pds);
    output->GetMetaData(unsigned(i))->Set(vtkCompositeDataSet::NAME(), names[i].c_str());
  }
  vtkNew<vtkDataAssembly> assembly;
  BuildAssembly(assembly, scene, names);
  output->SetDataAssembly(assembly);

  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(materials);
  AddSceneArrays(fd, scene);
  output->SetFieldData(fd);

  if (scene.warning_count)
  {
    vtkWarningMacro(<< this->FileName << ": " << scene.warning_count << " warning(s), the first: "
                    << scene.warnings.front());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtk3DSReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "Strict: " << (this->Strict ? "On" : "Off") << "\n";
}
