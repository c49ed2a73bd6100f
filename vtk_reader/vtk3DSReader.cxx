// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataAssembly.h"
#include "vtkDoubleArray.h"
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
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <lib3dsc/placement.hpp>
#include <lib3dsc/scene.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <memory>
#include <map>
#include <string>
#include <sys/stat.h>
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

// One value per element.
template <class ArrayT, class T>
vtkSmartPointer<ArrayT> ValueColumn(const char* name, const std::vector<T>& values)
{
  auto a = NewArray<ArrayT>(name, 1, vtkIdType(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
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

// lights and cams: the scene's, or posed by the keyframer at a time.
void AddSceneArrays(vtkFieldData* fd, const lib3dsc::Scene& scene,
  const std::vector<lib3dsc::Light>& lights, const std::vector<lib3dsc::Camera>& cams)
{
  using L = lib3dsc::Light;
  using C = lib3dsc::Camera;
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

// The assembly: the keyframer's node tree, node i holding the partitions
// byNode[i]; partitions no node holds (and every partition of a file without
// a keyframer) get one node each under the root, labelled by labels[p].
void BuildAssembly(vtkDataAssembly* assembly, const lib3dsc::Scene& scene,
  const std::vector<std::string>& labels, const std::vector<std::vector<unsigned>>& byNode)
{
  assembly->Initialize();
  assembly->SetRootNodeName("Scene");
  const int root = vtkDataAssembly::GetRootNode();
  std::vector<bool> placed(labels.size(), false);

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
    if (i < byNode.size())
    {
      for (unsigned p : byNode[i])
      {
        assembly->AddDataSetIndex(id, p);
        placed[p] = true;
      }
    }
    made[i] = id;
    return id;
  };
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    make(i, make);
  }
  for (size_t i = 0; i < labels.size(); ++i)
  {
    if (!placed[i])
    {
      const std::string& label = labels[i].empty() ? std::string("mesh") : labels[i];
      const int id =
        assembly->AddNode(vtkDataAssembly::MakeValidNodeName(label.c_str()).c_str(), root);
      assembly->SetAttribute(id, "label", label.c_str());
      assembly->AddDataSetIndex(id, unsigned(i));
    }
  }
}

// As stored: each object node holds the meshes of its name.
std::vector<std::vector<unsigned>> MeshesByNode(
  const lib3dsc::Scene& scene, const std::vector<std::string>& meshNames)
{
  std::multimap<std::string, unsigned> meshesByName;
  for (size_t i = 0; i < meshNames.size(); ++i)
  {
    meshesByName.emplace(meshNames[i], unsigned(i));
  }
  std::vector<std::vector<unsigned>> byNode(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i)
  {
    if (scene.nodes[i].chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG)
    {
      auto range = meshesByName.equal_range(scene.nodes[i].name);
      for (auto m = range.first; m != range.second; ++m)
      {
        byNode[i].push_back(m->second);
      }
    }
  }
  return byNode;
}

// The lens (mm) of a field of view (degrees), and the FOV of a lens, as 3D
// Studio relates them: 2400 / x (lens 50 mm = 48 degrees; lib3ds 1.3 too).
// The data/ files from 3D Studio store FOV keys and lenses that agree so.
// 0 or less gives NaN.
float LensOrFov(double x)
{
  return x > 0 ? float(2400.0 / x) : std::numeric_limits<float>::quiet_NaN();
}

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
// tracks where those exist.
PosedCamerasAndLights PoseCamerasAndLights(
  const lib3dsc::Scene& scene, const std::vector<lib3dsc::NodePose>& poses)
{
  PosedCamerasAndLights out;
  out.lights = scene.lights;
  out.cams = scene.cameras;
  out.fovs.resize(out.cams.size());
  for (size_t c = 0; c < out.cams.size(); ++c)
    out.fovs[c] = LensOrFov(double(out.cams[c].lens));
  out.camHidden.assign(out.cams.size(), 0);
  out.lightHidden.assign(out.lights.size(), 0);
  auto at = [](const lib3dsc::NodePose& p) {
    return lib3dsc::Vec3{ { float(p.world[3]), float(p.world[7]), float(p.world[11]) } };
  };
  const auto& nodes = scene.keyframer.nodes;
  for (size_t i = 0; i < nodes.size() && i < poses.size(); ++i)
  {
    const lib3dsc::NodePose& pose = poses[i];
    const uint16_t kind = nodes[i].chunk_id;
    for (size_t c = 0; c < out.cams.size(); ++c)
    {
      lib3dsc::Camera& cam = out.cams[c];
      if (cam.name != nodes[i].name)
        continue;
      if (kind == LIB3DSC_CHUNK_CAMERA_NODE_TAG)
      {
        cam.position = at(pose);
        if (pose.roll)
          cam.roll = float(*pose.roll);
        if (pose.fov)
        {
          out.fovs[c] = float(*pose.fov);
          cam.lens = LensOrFov(*pose.fov);
        }
        out.camHidden[c] = pose.hidden ? 1 : 0;
      }
      else if (kind == LIB3DSC_CHUNK_TARGET_NODE_TAG)
        cam.target = at(pose);
    }
    for (size_t l = 0; l < out.lights.size(); ++l)
    {
      lib3dsc::Light& light = out.lights[l];
      if (light.name != nodes[i].name)
        continue;
      if (kind == LIB3DSC_CHUNK_LIGHT_NODE_TAG || kind == LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG)
      {
        light.position = at(pose);
        if (pose.color)
          light.color = { { float((*pose.color)[0]), float((*pose.color)[1]), float((*pose.color)[2]) } };
        if (pose.hotspot)
          light.hotspot = float(*pose.hotspot);
        if (pose.falloff)
          light.falloff = float(*pose.falloff);
        out.lightHidden[l] = pose.hidden ? 1 : 0;
      }
      else if (kind == LIB3DSC_CHUNK_L_TARGET_NODE_TAG)
        light.target = at(pose);
    }
  }
  return out;
}

std::string FieldStringOf(vtkPolyData* pd, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : std::string();
}

// A float array the placement may write: `held` when nothing but the cache
// holds it (the last output released) and it has `tuples` tuples, else a new
// one, uninitialized (every value is written before it is handed out).
vtkSmartPointer<vtkFloatArray> WritableArray(vtkFloatArray* held, const char* name, vtkIdType tuples)
{
  if (held && held->GetReferenceCount() == 1 && held->GetNumberOfTuples() == tuples)
  {
    return held;
  }
  return NewArray<vtkFloatArray>(name, 3, tuples);
}

// A run of x y z triples to place: points, or normals (inverse transpose).
struct PlaceSlice
{
  const float* from;
  float* to;
  size_t count;
  const lib3dsc::Mat4* transform;
  bool normals;
};

// Cuts count triples into slices of at most `grain`, for PlaceInParallel.
void AddSlices(std::vector<PlaceSlice>& slices, const float* from, float* to, size_t count,
  const lib3dsc::Mat4* transform, bool normals)
{
  const size_t grain = 32768;
  for (size_t b = 0; b < count; b += grain)
  {
    slices.push_back({ from + 3 * b, to + 3 * b, std::min(grain, count - b), transform, normals });
  }
}

// Every slice, spread over vtkSMPTools' threads (Debian's VTK: TBB); each
// slice writes its own run, so the result is the sequential one.
void PlaceInParallel(const std::vector<PlaceSlice>& slices)
{
  vtkSMPTools::For(0, vtkIdType(slices.size()), 1, [&slices](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const PlaceSlice& s = slices[size_t(i)];
      if (s.normals)
        lib3dsc::place_normals(s.from, s.count, *s.transform, s.to);
      else
        lib3dsc::place_points(s.from, s.count, *s.transform, s.to);
    }
  });
}

// Each triangle's corners in the other order (for mirroring transforms).
vtkSmartPointer<vtkCellArray> ReversedTriangles(vtkCellArray* polys)
{
  auto reversed = vtkSmartPointer<vtkCellArray>::New();
  reversed->DeepCopy(polys);
  auto* conn = vtkTypeInt32Array::SafeDownCast(reversed->GetConnectivityArray());
  if (conn)
  {
    int32_t* c = conn->GetPointer(0);
    for (vtkIdType k = 0; k + 2 < conn->GetNumberOfValues(); k += 3)
    {
      std::swap(c[k + 1], c[k + 2]);
    }
  }
  return reversed;
}

}  // namespace

// The file as read for Keyframer placement: every mesh as stored polydata
// (normals as ComputeNormals says), the keyframer made ready to place, and
// what keys the read (a changed file, Strict or ComputeNormals reads again).
struct vtk3DSReader::Cache
{
  std::string fileName;
  int64_t mtimeNs = 0, size = -1;
  bool strict = false, withNormals = true;

  lib3dsc::ReadResult result;
  lib3dsc::Scene scene; // its meshes streamed into `meshes`, not kept
  std::vector<vtkSmartPointer<vtkPolyData>> meshes;
  std::vector<vtkSmartPointer<vtkCellArray>> reversed; // per mesh, made when a mirror needs it
  // Per mesh, the polydata's normals (a deque: its elements never move, the
  // polydata's arrays point into them).
  std::deque<std::vector<float>> normals;
  vtkSmartPointer<vtkFieldData> materials; // the material table, on every mesh too
  std::unique_ptr<lib3dsc::Placer> placer;
  std::unique_ptr<lib3dsc::KeyframerTree> tree;
  // Per drawn instance, what the last update placed: a node that has not moved
  // since shares those arrays again (never written once handed out).
  struct Placed
  {
    lib3dsc::Mat4 transform;
    uint32_t mesh = 0;
    vtkSmartPointer<vtkPoints> points;
    vtkSmartPointer<vtkFloatArray> normals;
  };
  std::vector<Placed> placed;
};

namespace
{
// mtime (ns) and size, or false when the file cannot be stat'ed.
bool FileStamp(const char* path, int64_t& mtimeNs, int64_t& size)
{
  struct stat st;
  if (stat(path, &st) != 0)
  {
    return false;
  }
  mtimeNs = int64_t(st.st_mtim.tv_sec) * 1000000000 + int64_t(st.st_mtim.tv_nsec);
  size = int64_t(st.st_size);
  return true;
}

void ReportProgress(vtkAlgorithm* self, double& reported, uint64_t done, uint64_t total)
{
  const double f = total ? double(done) / double(total) : 0.0;
  if (f - reported >= 0.01 || (done == total && f > reported))
  {
    reported = f;
    self->UpdateProgress(f);
  }
}

lib3dsc::ReadResult ReadGuarded(const char* path, lib3dsc::Scene& scene, const lib3dsc::ReadOptions& opt)
{
  lib3dsc::ReadResult result;
  try
  {
    result = lib3dsc::read_path(path, scene, opt);
  }
  catch (const std::exception& e)
  {
    result.ok = false;
    result.message = e.what();
  }
  return result;
}
} // namespace

vtk3DSReader::vtk3DSReader()
{
  this->SetNumberOfInputPorts(0);
}

vtk3DSReader::~vtk3DSReader()
{
  this->SetFileName(nullptr);
  delete this->Cached;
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

// Reads the file into Cached unless Cached already holds it; true when it
// holds a successful read.
bool vtk3DSReader::UpdateCache()
{
  int64_t mtime = 0, size = -1;
  const bool stamped = FileStamp(this->FileName, mtime, size);
  Cache* c = this->Cached;
  if (c && stamped && c->fileName == this->FileName && c->mtimeNs == mtime && c->size == size &&
    c->strict == this->Strict && c->withNormals == this->ComputeNormals)
  {
    return bool(c->result);
  }
  delete this->Cached;
  c = this->Cached = new Cache;
  c->fileName = this->FileName;
  c->mtimeNs = mtime;
  c->size = stamped ? size : -1;
  c->strict = this->Strict;
  c->withNormals = this->ComputeNormals;

  std::vector<lib3dsc::MeshRef> refs;
  lib3dsc::SmoothNormals scratch;
  lib3dsc::ReadOptions opt;
  opt.strict = this->Strict;
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    refs.push_back(lib3dsc::MeshRef::of(m));
    vtkSmartPointer<vtkPolyData> pd = MeshToPolyData(m, this->ComputeNormals, scratch);
    // The polydata's normals and the vector place_normals reads are one copy.
    std::vector<float> n;
    if (auto* na = vtkFloatArray::SafeDownCast(pd->GetPointData()->GetNormals()))
    {
      n = std::move(scratch.normals);
      na->SetArray(n.data(), vtkIdType(n.size()), 1);
    }
    c->meshes.push_back(pd);
    c->normals.push_back(std::move(n));
  };
  double reported = 0.0;
  opt.on_progress = [&](uint64_t done, uint64_t total) { ReportProgress(this, reported, done, total); };
  ++this->NumberOfFileReads;
  this->UpdateProgress(0.0);
  c->result = ReadGuarded(this->FileName, c->scene, opt);
  if (!c->result)
  {
    c->meshes.clear();
    c->normals.clear();
    return false;
  }
  c->reversed.resize(c->meshes.size());
  c->materials = MaterialTable(c->scene.materials);
  for (vtkPolyData* pd : c->meshes)
  {
    for (int a = 0; a < c->materials->GetNumberOfArrays(); ++a)
    {
      pd->GetFieldData()->AddArray(c->materials->GetAbstractArray(a));
    }
  }
  c->placer.reset(new lib3dsc::Placer(c->scene.keyframer, std::move(refs)));
  c->tree.reset(new lib3dsc::KeyframerTree(c->scene.keyframer));
  return true;
}

int vtk3DSReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  // Time steps need the keyframer, at the file's end: Keyframer placement reads
  // the whole file here (RequestData then takes it from the cache).
  if (this->Placement != PLACEMENT_KEYFRAMER || !this->FileName || !*this->FileName ||
    !this->UpdateCache() || !this->Cached->placer->is_animated())
  {
    return 1;
  }
  const lib3dsc::FrameRange range = this->Cached->placer->frames();
  std::vector<double> steps;
  for (double f = range.start; f <= range.end; f += 1.0)
  {
    steps.push_back(f);
  }
  if (steps.empty())
  {
    steps.push_back(range.start);
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), int(steps.size()));
  const double timeRange[2] = { steps.front(), steps.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), timeRange, 2);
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
  // As stored: streamed, each mesh converted as it comes and not kept.
  std::vector<vtkSmartPointer<vtkPolyData>> parts;
  std::vector<std::string> names;
  std::vector<std::vector<unsigned>> byNode;
  lib3dsc::Scene streamed;
  const lib3dsc::Scene* scene = &streamed;
  lib3dsc::ReadResult result;
  PosedCamerasAndLights posed;
  bool isPosed = false;
  if (this->Placement == PLACEMENT_AS_STORED)
  {
    lib3dsc::SmoothNormals scratch;
    lib3dsc::ReadOptions opt;
    opt.strict = this->Strict;
    opt.on_mesh = [&](lib3dsc::Mesh& m) {
      names.push_back(m.name);
      const bool mine = int(m.index % unsigned(pieces)) == piece;
      parts.push_back(mine ? MeshToPolyData(m, this->ComputeNormals, scratch) : nullptr);
    };
    double reported = 0.0;
    opt.on_progress = [&](uint64_t done, uint64_t total) { ReportProgress(this, reported, done, total); };
    ++this->NumberOfFileReads;
    this->UpdateProgress(0.0);
    result = ReadGuarded(this->FileName, streamed, opt);
  }
  else
  {
    this->UpdateCache();
    result = this->Cached->result;
  }
  if (!result)
  {
    output->Initialize();
    vtkErrorMacro(<< "Cannot read " << this->FileName << ": " << result.message);
    this->SetErrorCode(result.error.code == LIB3DSC_E_IO ? vtkErrorCode::CannotOpenFileError
                                                         : vtkErrorCode::FileFormatError);
    return 0;
  }

  vtkSmartPointer<vtkFieldData> materials;
  if (this->Placement == PLACEMENT_AS_STORED)
  {
    materials = MaterialTable(scene->materials);
    byNode = MeshesByNode(*scene, names);
  }
  else
  {
    Cache& c = *this->Cached;
    scene = &c.scene;
    materials = c.materials;
    lib3dsc::PlaceOptions po;
    if (c.placer->is_animated() && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      po.frame = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
    const lib3dsc::Placement at = c.placer->place(po);
    const bool stored = scene->keyframer.nodes.empty();
    byNode.resize(scene->nodes.size());
    // The last output's partitions go first, so the arrays only the cache
    // still holds can be written again (WritableArray).
    output->Initialize();
    c.placed.resize(at.drawn.size());
    std::vector<PlaceSlice> slices;
    for (size_t k = 0; k < at.drawn.size(); ++k)
    {
      const lib3dsc::DrawnInstance& d = at.drawn[k];
      if (d.node >= 0 && size_t(d.node) < byNode.size())
      {
        byNode[size_t(d.node)].push_back(unsigned(k));
      }
      vtkPolyData* base = c.meshes[d.mesh];
      const std::string meshName = FieldStringOf(base, "ObjectName");
      std::string label = d.node >= 0 ? scene->keyframer.nodes[size_t(d.node)].name : meshName;
      if (!d.instance.empty())
      {
        label += "." + d.instance;
      }
      names.push_back(stored ? meshName : label);
      if (int(k % size_t(pieces)) != piece || d.hidden)
      {
        parts.push_back(nullptr);
        continue;
      }
      if (stored)
      {
        parts.push_back(base); // no keyframer: the file's meshes, as AsStored gives them
        continue;
      }
      auto pd = vtkSmartPointer<vtkPolyData>::New();
      pd->ShallowCopy(base);
      // An identity transform (a mesh no node draws, or a node that leaves the
      // stored vertices where they are) shares the stored points and normals.
      if (d.transform != lib3dsc::mat4_identity())
      {
        Cache::Placed& last = c.placed[k];
        if (!last.points || last.transform != d.transform || last.mesh != d.mesh)
        {
          // Placed into the last step's arrays when nothing else holds them.
          auto* from = vtkFloatArray::SafeDownCast(base->GetPoints()->GetData());
          const vtkIdType np = from->GetNumberOfTuples();
          const bool ownPoints = last.points && last.points->GetReferenceCount() == 1;
          vtkSmartPointer<vtkFloatArray> xyz = WritableArray(
            ownPoints ? vtkFloatArray::SafeDownCast(last.points->GetData()) : nullptr, "Points", np);
          if (!ownPoints || xyz != last.points->GetData())
          {
            last.points = vtkSmartPointer<vtkPoints>::New();
            last.points->SetData(xyz);
          }
          last.transform = d.transform;
          last.mesh = d.mesh;
          AddSlices(slices, from->GetPointer(0), xyz->GetPointer(0), size_t(np), &last.transform, false);
          const std::vector<float>& normals = c.normals[d.mesh];
          if (normals.empty())
          {
            last.normals = nullptr;
          }
          else
          {
            last.normals = WritableArray(last.normals, "Normals", vtkIdType(normals.size() / 3));
            AddSlices(slices, normals.data(), last.normals->GetPointer(0), normals.size() / 3,
              &last.transform, true);
          }
          xyz->Modified();
          last.points->Modified();
          if (last.normals)
          {
            last.normals->Modified();
          }
        }
        pd->SetPoints(last.points);
        if (last.normals)
        {
          pd->GetPointData()->SetNormals(last.normals);
        }
        if (d.mirrors)
        {
          if (!c.reversed[d.mesh])
          {
            c.reversed[d.mesh] = ReversedTriangles(base->GetPolys());
          }
          pd->SetPolys(c.reversed[d.mesh]);
        }
      }
      vtkFieldData* fd = pd->GetFieldData();
      auto node = NewStrings("NodeName", 1);
      node->SetValue(0, d.node >= 0 ? scene->keyframer.nodes[size_t(d.node)].name : std::string());
      fd->AddArray(node);
      auto instance = NewStrings("NodeInstance", 1);
      instance->SetValue(0, d.instance);
      fd->AddArray(instance);
      auto index = NewArray<vtkIntArray>("NodeIndex", 1, 1);
      index->SetValue(0, d.node);
      fd->AddArray(index);
      auto matrix = NewArray<vtkDoubleArray>("NodeMatrix", 16, 1);
      std::copy(d.transform.begin(), d.transform.end(), matrix->GetPointer(0));
      fd->AddArray(matrix);
      parts.push_back(pd);
    }
    PlaceInParallel(slices);
    if (!stored)
    {
      const double t = at.frame;
      posed = PoseCamerasAndLights(*scene, c.tree->evaluate(t));
      isPosed = true;
      for (const std::string& w : at.warnings)
      {
        vtkWarningMacro(<< this->FileName << ": " << w);
      }
    }
    else
    {
      byNode = MeshesByNode(*scene, names);
    }
  }

  output->SetNumberOfPartitionedDataSets(unsigned(parts.size()));
  for (size_t i = 0; i < parts.size(); ++i)
  {
    vtkNew<vtkPartitionedDataSet> pds;
    if (parts[i])
    {
      if (this->Placement == PLACEMENT_AS_STORED) // the cache's meshes have it already
      {
        vtkFieldData* fd = parts[i]->GetFieldData();
        for (int a = 0; a < materials->GetNumberOfArrays(); ++a)
        {
          fd->AddArray(materials->GetAbstractArray(a));
        }
      }
      pds->SetPartition(0, parts[i]);
    }
    output->SetPartitionedDataSet(unsigned(i), pds);
    output->GetMetaData(unsigned(i))->Set(vtkCompositeDataSet::NAME(), names[i].c_str());
  }
  vtkNew<vtkDataAssembly> assembly;
  BuildAssembly(assembly, *scene, names, byNode);
  output->SetDataAssembly(assembly);

  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(materials);
  if (isPosed)
  {
    AddSceneArrays(fd, *scene, posed.lights, posed.cams);
    fd->AddArray(ValueColumn<vtkFloatArray>("CameraFOVs", posed.fovs));
    fd->AddArray(ValueColumn<vtkUnsignedCharArray>("CameraHidden", posed.camHidden));
    fd->AddArray(ValueColumn<vtkUnsignedCharArray>("LightHidden", posed.lightHidden));
  }
  else
  {
    AddSceneArrays(fd, *scene, scene->lights, scene->cameras);
  }
  output->SetFieldData(fd);

  if (scene->warning_count)
  {
    vtkWarningMacro(<< this->FileName << ": " << scene->warning_count << " warning(s), the first: "
                    << scene->warnings.front());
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
  os << indent << "Placement: " << (this->Placement == PLACEMENT_AS_STORED ? "AsStored" : "Keyframer")
     << "\n";
}
