// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter: built polydata (triangulation, TCoords, colours, names), every
// data file through reader -> writer -> reader (AsStored, no normals: the
// stored vertices), a 200k-vertex mesh split into parts, composite inputs,
// errors with no file left; each written file through `3dsc validate
// --strict` and the lib3ds / assimp probes (tests/peers) when given.
// test_vtk3ds_writer DATA WORK [--3dsc PATH] [--lib3ds PATH --assimp PATH]
#include "vtk3DSReader.h"
#include "vtk3DSWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataAssembly.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <sys/stat.h>
#include <sys/wait.h>

#include "peer_probe.hpp"
#include "test_support.hpp"

namespace
{

std::string tool3dsc, probeLib3ds, probeAssimp;

bool Exists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// Counts the errors and warnings a VTK object reports, keeping the last error's text.
struct Events
{
  int errors = 0, warnings = 0;
  std::string last;
  vtkNew<vtkCallbackCommand> cb;
  explicit Events(vtkObject* o)
  {
    cb->SetClientData(this);
    cb->SetCallback([](vtkObject*, unsigned long id, void* self, void* text) {
      auto* e = static_cast<Events*>(self);
      (id == vtkCommand::ErrorEvent ? e->errors : e->warnings) += 1;
      e->last = text ? static_cast<const char*>(text) : "";
    });
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

vtkSmartPointer<vtkPartitionedDataSetCollection> ReadBack(
  const std::string& path, bool strict = true, bool tableInPartitions = true)
{
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetPlacementToAsStored();
  reader->ComputeNormalsOff();
  reader->SetStrict(strict);
  reader->SetMaterialTableInPartitions(tableInPartitions);
  Events ev(reader);
  reader->Update();
  t3::check(ev.errors == 0, path + ": read back without errors (" + ev.last + ")");
  return reader->GetOutput();
}

// The polydata of each partitioned dataset, with its name.
std::vector<std::pair<std::string, vtkPolyData*>> Objects(vtkPartitionedDataSetCollection* c)
{
  std::vector<std::pair<std::string, vtkPolyData*>> out;
  for (unsigned i = 0; c && i < c->GetNumberOfPartitionedDataSets(); ++i)
  {
    vtkPartitionedDataSet* p = c->GetPartitionedDataSet(i);
    auto* pd = p && p->GetNumberOfPartitions() ? vtkPolyData::SafeDownCast(p->GetPartition(0)) : nullptr;
    std::string name = c->HasMetaData(i) && c->GetMetaData(i)->Has(vtkCompositeDataSet::NAME())
      ? c->GetMetaData(i)->Get(vtkCompositeDataSet::NAME())
      : "";
    out.emplace_back(name, pd);
  }
  return out;
}

std::vector<vtkIdType> Triangles(vtkPolyData* pd)
{
  std::vector<vtkIdType> ids;
  vtkIdType n;
  const vtkIdType* p;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, p);)
  {
    ids.insert(ids.end(), p, p + n);
  }
  return ids;
}

std::string MaterialOf(vtkPolyData* pd, vtkIdType face)
{
  vtkDataArray* idx = pd->GetCellData()->GetArray("MaterialIndex");
  auto* names = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("MaterialNames"));
  if (!idx || !names)
  {
    return "<none>";
  }
  const int m = int(idx->GetComponent(face, 0));
  return m >= 0 && m < names->GetNumberOfValues() ? names->GetValue(m) : "<none>";
}

bool Write(vtkDataObject* input, const std::string& path, int wantErrors = 0, vtk3DSWriter* configured = nullptr)
{
  vtkNew<vtk3DSWriter> own;
  vtk3DSWriter* writer = configured ? configured : own.Get();
  writer->SetFileName(path.c_str());
  writer->SetInputData(input);
  Events ev(writer);
  const int written = writer->Write();
  t3::check_eq(ev.errors, wantErrors, path + ": writer errors (" + ev.last + ")");
  t3::check_eq(written, wantErrors ? 0 : 1, path + ": Write()");
  return ev.errors == 0;
}

int Run(const std::string& command)
{
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Values of "key": "..." / "key": N in a probe's JSON, in order.
std::vector<std::string> JsonValues(const std::string& json, const std::string& key)
{
  std::vector<std::string> values;
  const std::string tag = "\"" + key + "\": ";
  for (size_t at = json.find(tag); at != std::string::npos; at = json.find(tag, at + 1))
  {
    size_t start = at + tag.size(), end;
    if (json[start] == '"')
      end = json.find('"', ++start);
    else
      end = json.find_first_of(",}", start);
    values.push_back(json.substr(start, end - start));
  }
  return values;
}

// `3dsc validate --strict`, lib3ds and assimp on a written file: names and counts as read back.
void CheckPeers(const std::string& path, vtkPartitionedDataSetCollection* back)
{
  if (!tool3dsc.empty())
    t3::check_eq(Run("'" + tool3dsc + "' validate --strict '" + path + "' > /dev/null"), 0,
      path + ": 3dsc validate --strict exit status");
  if (probeLib3ds.empty())
    return;
  std::vector<std::string> names;
  size_t vertices = 0, faces = 0;
  for (auto& o : Objects(back))
  {
    names.push_back(o.first);
    vertices += size_t(o.second->GetNumberOfPoints());
    faces += size_t(o.second->GetNumberOfCells());
  }
  const std::string lib3ds = t3::run_probe(probeLib3ds, path);
  const std::string meshes = lib3ds.substr(0, lib3ds.find("\"materials\""));
  // lib3ds 1.3 keeps its meshes in a list it prepends to: compared as sets.
  std::vector<std::string> peerNames = JsonValues(meshes, "name");
  std::sort(peerNames.begin(), peerNames.end());
  std::sort(names.begin(), names.end());
  t3::check(peerNames == names, path + ": lib3ds reads the object names");
  size_t v = 0, f = 0;
  for (const std::string& s : JsonValues(meshes, "vertices"))
    v += std::stoul(s);
  for (const std::string& s : JsonValues(meshes, "faces"))
    f += std::stoul(s);
  t3::check_eq(v, vertices, path + ": lib3ds vertices");
  t3::check_eq(f, faces, path + ": lib3ds faces");
  // The materials as read back, against lib3ds's (the same set) and assimp's (which adds its
  // default for faces without one).
  std::vector<std::string> materials;
  if (auto* table = vtkStringArray::SafeDownCast(back->GetFieldData()->GetAbstractArray("MaterialNames")))
    for (vtkIdType m = 0; m < table->GetNumberOfValues(); ++m)
      materials.push_back(table->GetValue(m));
  std::sort(materials.begin(), materials.end());
  std::vector<std::string> lib3dsMaterials =
    JsonValues(lib3ds.substr(lib3ds.find("\"materials\""), lib3ds.find("\"cameras\"") - lib3ds.find("\"materials\"")), "name");
  std::sort(lib3dsMaterials.begin(), lib3dsMaterials.end());
  t3::check(lib3dsMaterials == materials, path + ": lib3ds reads the material names");
  // assimp splits meshes by material and unshares vertices: its faces add up. Without a
  // keyframer it names its nodes 3DSMesh_N, so the object names are lib3ds's check only.
  const std::string assimp = t3::run_probe(probeAssimp, path);
  size_t af = 0;
  for (const std::string& s : JsonValues(assimp.substr(0, assimp.find("\"materials\"")), "faces"))
    af += std::stoul(s);
  t3::check_eq(af, faces, path + ": assimp faces");
  const size_t from = assimp.find("\"materials\""), to = assimp.find("\"cameras\"");
  std::vector<std::string> assimpMaterials = JsonValues(assimp.substr(from, to - from), "name");
  bool all = true;
  for (const std::string& m : materials)
    all = all && std::find(assimpMaterials.begin(), assimpMaterials.end(), m) != assimpMaterials.end();
  t3::check(all, path + ": assimp reads every material name");
  // Each material's diffuse colour as lib3ds and assimp read it: the colour read back.
  vtkFieldData* bfd = back->GetFieldData();
  auto* table = vtkStringArray::SafeDownCast(bfd->GetAbstractArray("MaterialNames"));
  bool colours = true;
  for (vtkIdType m = 0; table && m < table->GetNumberOfValues(); ++m)
  {
    const std::vector<double> x = t3::diffuse_of(lib3ds, table->GetValue(m));
    const std::vector<double> y = t3::diffuse_of(assimp, table->GetValue(m));
    bool ok = x.size() == 3 && y.size() == 3;
    for (int c = 0; ok && c < 3; ++c)
    {
      const double want = bfd->GetArray("MaterialDiffuse")->GetComponent(m, c);
      ok = std::fabs(x[size_t(c)] - want) <= 1e-6 && std::fabs(y[size_t(c)] - want) <= 1e-6;
    }
    if (!ok)
      std::fprintf(stderr, "%s: material %s: peers' diffuse differs\n", path.c_str(), table->GetValue(m).c_str());
    colours = colours && ok;
  }
  t3::check(colours, path + ": lib3ds and assimp read every material's diffuse colour");
  // The lights and cameras written, as many as read back.
  auto count = [bfd](const char* names) {
    auto* a = vtkStringArray::SafeDownCast(bfd->GetAbstractArray(names));
    return long(a ? a->GetNumberOfValues() : 0);
  };
  t3::check_eq(t3::count_items(lib3ds, "lights"), count("LightNames"), path + ": lib3ds lights");
  t3::check_eq(t3::count_items(lib3ds, "cameras"), count("CameraNames"), path + ": lib3ds cameras");
  t3::check_eq(t3::count_items(assimp, "lights"), count("LightNames"), path + ": assimp lights");
  t3::check_eq(t3::count_items(assimp, "cameras"), count("CameraNames"), path + ": assimp cameras");
}

// The lights and cameras of the collection's field data, read back the same (names by the
// one rule, values bit for bit: floats both ways).
void CheckCamerasAndLights(const std::string& what, vtkFieldData* x, vtkFieldData* y)
{
  for (const char* names : { "LightNames", "CameraNames" })
  {
    auto* a = vtkStringArray::SafeDownCast(x->GetAbstractArray(names));
    auto* b = vtkStringArray::SafeDownCast(y->GetAbstractArray(names));
    const vtkIdType n = a ? a->GetNumberOfValues() : 0;
    if (!t3::check_eq(b ? b->GetNumberOfValues() : 0, n, what + ": " + names))
      continue;
    for (vtkIdType i = 0; i < n; ++i)
      if (a->GetValue(i).size() <= 10)
        t3::check_eq(b->GetValue(i), a->GetValue(i), what + ": " + names + " " + std::to_string(i));
  }
  for (const char* values : { "LightPositions", "LightColors", "LightMultipliers", "LightOff", "LightSpot",
         "CameraPositions", "CameraTargets", "CameraRolls", "CameraLenses", "CameraRanges" })
  {
    vtkDataArray* a = x->GetArray(values);
    vtkDataArray* b = y->GetArray(values);
    bool same = (a == nullptr) == (b == nullptr);
    for (vtkIdType k = 0; same && a && k < a->GetNumberOfValues(); ++k)
      same = a->GetNumberOfValues() == b->GetNumberOfValues() &&
        a->GetComponent(k / a->GetNumberOfComponents(), int(k % a->GetNumberOfComponents())) ==
          b->GetComponent(k / b->GetNumberOfComponents(), int(k % b->GetNumberOfComponents()));
    t3::check(same, what + ": " + values);
  }
}

// A quad, a 5-point strip, a vertex cell and a line; TCoords; two cell colours.
vtkSmartPointer<vtkPolyData> Built()
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  const double xyz[][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { 0, 2, 1 } };
  for (auto& p : xyz)
    pts->InsertNextPoint(p);
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  const vtkIdType v[] = { 0 }, l[] = { 0, 4 }, q[] = { 0, 1, 2, 3 }, s[] = { 4, 5, 6, 7, 8 };
  verts->InsertNextCell(1, v);
  lines->InsertNextCell(2, l);
  polys->InsertNextCell(4, q);
  strips->InsertNextCell(5, s);
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->SetPolys(polys);
  pd->SetStrips(strips);
  vtkNew<vtkFloatArray> tc;
  tc->SetName("TCoords");
  tc->SetNumberOfComponents(2);
  for (vtkIdType i = 0; i < 9; ++i)
    tc->InsertNextTuple2(0.125 * double(i), 1.0 - 0.0625 * double(i));
  pd->GetPointData()->SetTCoords(tc);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("Colors");
  rgb->SetNumberOfComponents(3);
  rgb->InsertNextTuple3(0, 0, 0);     // vertex cell
  rgb->InsertNextTuple3(0, 0, 0);     // line
  rgb->InsertNextTuple3(255, 0, 0);   // quad
  rgb->InsertNextTuple3(0, 128, 255); // strip
  pd->GetCellData()->SetScalars(rgb);
  return pd;
}

void TestBuilt(const std::string& work)
{
  const std::string path = work + "/built.3ds";
  vtkSmartPointer<vtkPolyData> pd = Built();
  vtkNew<vtk3DSWriter> writer;
  Events ev(writer);
  Write(pd, path, 0, writer);
  t3::check_eq(ev.warnings, 1, "built: one warning (the vertex and line cells dropped)");
  t3::check(ev.last.find("1 vertex cell and 1 line cell dropped") != std::string::npos, "built: warning text: " + ev.last);
  auto back = ReadBack(path);
  auto objs = Objects(back);
  if (!t3::check_eq(objs.size(), 1u, "built: objects") || !objs[0].second)
    return;
  vtkPolyData* out = objs[0].second;
  t3::check_eq(objs[0].first, "object1", "built: name");
  t3::check_eq(out->GetNumberOfPoints(), 9, "built: points");
  for (vtkIdType i = 0; i < 9; ++i)
  {
    double a[3], b[3];
    pd->GetPoint(i, a);
    out->GetPoint(i, b);
    t3::check(a[0] == b[0] && a[1] == b[1] && a[2] == b[2], "built: point " + std::to_string(i));
    vtkDataArray* tc = out->GetPointData()->GetTCoords();
    t3::check(tc && tc->GetComponent(i, 0) == 0.125 * double(i) && tc->GetComponent(i, 1) == 1.0 - 0.0625 * double(i),
      "built: TCoords " + std::to_string(i));
  }
  // The convex quad as two triangles covering it (area 2, every corner used), the strip
  // as (4 5 6) (6 5 7) (6 7 8): every other triangle turned.
  std::vector<vtkIdType> tri = Triangles(out);
  if (!t3::check_eq(tri.size(), 15u, "built: 5 triangles"))
    return;
  double area = 0;
  std::set<vtkIdType> corners;
  for (int k = 0; k < 2; ++k)
  {
    double p[3][3];
    for (int c = 0; c < 3; ++c)
    {
      out->GetPoint(tri[size_t(3 * k + c)], p[c]);
      corners.insert(tri[size_t(3 * k + c)]);
    }
    area += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
  }
  t3::check_near(area, 2.0, 1e-12, "built: the quad's triangles cover it, wound as it is");
  t3::check_eq(corners.size(), 4u, "built: the quad's corners");
  const std::vector<vtkIdType> strip(tri.begin() + 6, tri.end());
  t3::check(strip == std::vector<vtkIdType>{ 4, 5, 6, 6, 5, 7, 6, 7, 8 }, "built: strip triangles");
  t3::check_eq(MaterialOf(out, 0), "color_FF0000", "built: quad material");
  t3::check_eq(MaterialOf(out, 1), "color_FF0000", "built: quad material (2nd triangle)");
  t3::check_eq(MaterialOf(out, 2), "color_0080FF", "built: strip material");
  vtkDataArray* diffuse = out->GetFieldData()->GetArray("MaterialDiffuse");
  int m = int(out->GetCellData()->GetArray("MaterialIndex")->GetComponent(2, 0));
  t3::check(diffuse && diffuse->GetComponent(m, 0) == 0.0 && std::fabs(diffuse->GetComponent(m, 1) - 128 / 255.0) < 1e-6 &&
      diffuse->GetComponent(m, 2) == 1.0, "built: strip material's diffuse colour");
  CheckPeers(path, back);
}

// Expected names: 10 bytes, unique; only checked where the source's name already obeys.
void TestRoundTrip(const std::string& data, const std::string& work)
{
  int files = 0, collectionTables = 0;
  for (const t3::Expected& row : t3::read_expected(data))
  {
    const std::string file = row.file();
    if (row.raw("ok") != "true" || (file.find(".3ds") == std::string::npos && file.find(".3DS") == std::string::npos))
      continue;
    auto first = ReadBack(data + "/" + file, false);
    std::string flat = file;
    for (char& c : flat)
      if (c == '/')
        c = '_';
    const std::string path = work + "/rt_" + flat;
    if (!Write(first, path))
      continue;
    ++files;
    // The reader's table in the collection only (ParaView's default): the writer finds it
    // there, and writes the same file.
    const std::string collectionPath = work + "/rt_collection_" + flat;
    if (Write(ReadBack(data + "/" + file, false, false), collectionPath))
    {
      collectionTables += t3::check(t3::file_bytes(collectionPath) == t3::file_bytes(path),
        file + ": written from the collection's material table: the same bytes");
    }
    auto second = ReadBack(path);
    auto a = Objects(first), b = Objects(second);
    std::map<std::string, int> seen;
    std::vector<std::pair<std::string, vtkPolyData*>> kept;
    for (auto& o : a)
    {
      seen[o.first] += 1;
      if (o.second && o.second->GetNumberOfPoints())
        kept.push_back(o);
    }
    if (!t3::check_eq(b.size(), kept.size(), file + ": objects"))
      continue;
    for (size_t i = 0; i < kept.size(); ++i)
    {
      vtkPolyData* x = kept[i].second;
      vtkPolyData* y = b[i].second;
      const std::string what = file + "/" + kept[i].first;
      t3::check(b[i].first.size() <= 10, what + ": name within 10 bytes: " + b[i].first);
      bool plain = kept[i].first.size() <= 10 && seen[kept[i].first] == 1;
      for (char c : kept[i].first)
        plain = plain && static_cast<unsigned char>(c) >= 0x20 && c != '~';
      if (plain)
        t3::check_eq(b[i].first, kept[i].first, what + ": name");
      if (!t3::check_eq(y->GetNumberOfPoints(), x->GetNumberOfPoints(), what + ": points"))
        continue;
      bool same = true;
      for (vtkIdType p = 0; p < x->GetNumberOfPoints(); ++p)
      {
        double u[3], v[3];
        x->GetPoint(p, u);
        y->GetPoint(p, v);
        same = same && std::memcmp(u, v, sizeof u) == 0;
      }
      t3::check(same, what + ": points bit for bit");
      t3::check(Triangles(x) == Triangles(y), what + ": triangles");
      vtkDataArray* tx = x->GetPointData()->GetTCoords();
      vtkDataArray* ty = y->GetPointData()->GetTCoords();
      bool uv = (tx == nullptr) == (ty == nullptr);
      for (vtkIdType p = 0; uv && tx && p < tx->GetNumberOfTuples(); ++p)
        uv = tx->GetComponent(p, 0) == ty->GetComponent(p, 0) && tx->GetComponent(p, 1) == ty->GetComponent(p, 1);
      t3::check(uv, what + ": TCoords");
      bool mats = true;
      for (vtkIdType f = 0; f < x->GetNumberOfCells(); ++f)
      {
        if (mats && MaterialOf(x, f).substr(0, 16) != MaterialOf(y, f).substr(0, 16))
          std::fprintf(stderr, "face %d: %s / %s\n", int(f), MaterialOf(x, f).c_str(), MaterialOf(y, f).c_str());
        mats = mats && MaterialOf(x, f).substr(0, 16) == MaterialOf(y, f).substr(0, 16);
      }
      t3::check(mats, what + ": face materials by name");
      // Each face's material as written: diffuse colour within COLOR_24's rounding, texture file.
      bool colours = true, textures = true;
      for (vtkIdType f = 0; f < x->GetNumberOfCells() && x->GetCellData()->GetArray("MaterialIndex"); ++f)
      {
        const int mx = int(x->GetCellData()->GetArray("MaterialIndex")->GetComponent(f, 0));
        const int my = int(y->GetCellData()->GetArray("MaterialIndex")->GetComponent(f, 0));
        if (mx < 0 || my < 0)
          continue;
        for (int c = 0; c < 3; ++c)
          colours = colours && std::fabs(x->GetFieldData()->GetArray("MaterialDiffuse")->GetComponent(mx, c) -
                                 y->GetFieldData()->GetArray("MaterialDiffuse")->GetComponent(my, c)) <= 0.5 / 255 + 1e-6;
        auto* tx = vtkStringArray::SafeDownCast(x->GetFieldData()->GetAbstractArray("MaterialTextureFile"));
        auto* ty = vtkStringArray::SafeDownCast(y->GetFieldData()->GetAbstractArray("MaterialTextureFile"));
        textures = textures && tx && ty && tx->GetValue(mx) == ty->GetValue(my);
      }
      t3::check(colours, what + ": face materials' diffuse colours");
      t3::check(textures, what + ": face materials' texture files");
      vtkDataArray* sx = x->GetCellData()->GetArray("SmoothingGroups");
      vtkDataArray* sy = y->GetCellData()->GetArray("SmoothingGroups");
      bool smooth = sx && sy;
      for (vtkIdType f = 0; smooth && f < x->GetNumberOfCells(); ++f)
        smooth = sx->GetComponent(f, 0) == sy->GetComponent(f, 0);
      t3::check(smooth, what + ": smoothing groups");
    }
    CheckCamerasAndLights(file, first->GetFieldData(), second->GetFieldData());
    CheckPeers(path, second);
  }
  t3::check(files >= 30, "round trip: " + std::to_string(files) + " data files");
  t3::check_eq(collectionTables, files, "round trip: files written the same from the collection's table");
}

// 450 x 450 grid points (202500), 403202 triangles: split by lib3dsc_write_mesh.
void TestSplit(const std::string& work)
{
  const int n = 450;
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      pts->InsertNextPoint(i, j, 0.001 * ((i * 7 + j * 13) % 101));
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      const vtkIdType t1[] = { a, b, d }, t2[] = { a, d, c };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  vtkNew<vtkStringArray> name;
  name->SetName("ObjectName");
  name->InsertNextValue("TerrainGrid");
  pd->GetFieldData()->AddArray(name);
  const std::string path = work + "/split.3ds";
  if (!Write(pd, path))
    return;
  auto back = ReadBack(path);
  auto objs = Objects(back);
  t3::check(objs.size() >= 7, "split: " + std::to_string(objs.size()) + " parts (403202 faces / 65535 > 6)");
  const std::vector<vtkIdType> grid = Triangles(pd);
  size_t faces = 0, k = 0;
  bool inOrder = true, small = true, named = true;
  for (auto& o : objs)
  {
    ++k;
    named = named && o.first == "Terrain." + std::to_string(k);
    small = small && o.second->GetNumberOfPoints() <= 65535 && o.second->GetNumberOfCells() <= 65535;
    std::vector<vtkIdType> tri = Triangles(o.second);
    for (size_t c = 0; c < tri.size(); ++c)
    {
      // Faces in order: corner c of part face f is the grid's corner of face (faces + f).
      double p[3];
      o.second->GetPoint(tri[c], p);
      double q[3];
      pd->GetPoint(grid[3 * faces + c], q);
      inOrder = inOrder && p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    }
    faces += tri.size() / 3;
  }
  t3::check(named, "split: parts named Terrain.1, Terrain.2, ... (the name cut for the suffix)");
  t3::check(small, "split: every part within 65535 vertices and faces");
  t3::check_eq(faces, size_t((n - 1) * (n - 1) * 2), "split: faces");
  t3::check(inOrder, "split: every face's corners, in order");
  CheckPeers(path, back);
}

void TestComposites(const std::string& work)
{
  // A collection whose assembly names dataset 1, metadata naming dataset 0, a third
  // unnamed block with a long duplicate field-data name.
  vtkNew<vtkPartitionedDataSetCollection> pdc;
  const char* fieldNames[] = { "Alpha", "Beta", "averyveryverylongname" };
  for (unsigned i = 0; i < 4; ++i)
  {
    vtkSmartPointer<vtkPolyData> pd = Built();
    pd->SetVerts(nullptr);
    vtkNew<vtkCellArray> none;
    pd->SetVerts(none);
    pd->SetLines(none);
    pd->GetCellData()->Initialize();
    vtkNew<vtkStringArray> name;
    name->SetName("ObjectName");
    name->InsertNextValue(fieldNames[i < 2 ? i : 2]);
    pd->GetFieldData()->AddArray(name);
    pdc->SetPartition(i, 0, pd);
  }
  pdc->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "FromMeta");
  vtkNew<vtkDataAssembly> assembly;
  const int node = assembly->AddNode("node", 0);
  assembly->SetAttribute(node, "label", "Label One");
  assembly->AddDataSetIndex(node, 1);
  pdc->SetDataAssembly(assembly);
  // A light named as a mesh (names are unique over the file's objects) and a spot's cone; a camera.
  auto addStrings = [&pdc](const char* name, const char* value) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    pdc->GetFieldData()->AddArray(a);
  };
  auto addFloats = [&pdc](const char* name, std::vector<float> values) {
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(int(values.size()));
    a->InsertNextTuple(std::vector<double>(values.begin(), values.end()).data());
    pdc->GetFieldData()->AddArray(a);
  };
  addStrings("LightNames", "frommeta");
  addFloats("LightPositions", { 1.5f, -2.25f, 3 });
  addFloats("LightColors", { 1, 0.5f, 0.25f });
  addFloats("LightSpot", { 1 });
  addFloats("LightTargets", { 0, 0, 0.5f });
  addFloats("LightHotspots", { 20 });
  addFloats("LightFalloffs", { 40 });
  addStrings("CameraNames", "Camera01");
  addFloats("CameraPositions", { 10, 20, 30 });
  addFloats("CameraTargets", { 0, 1, 0 });
  addFloats("CameraLenses", { 35 });
  addFloats("CameraRolls", { 5 });
  const std::string path = work + "/collection.3ds";
  if (Write(pdc, path))
  {
    auto back = ReadBack(path);
    vtkFieldData* bfd = back->GetFieldData();
    auto* lights = vtkStringArray::SafeDownCast(bfd->GetAbstractArray("LightNames"));
    auto* cameras = vtkStringArray::SafeDownCast(bfd->GetAbstractArray("CameraNames"));
    t3::check(lights && lights->GetNumberOfValues() == 1 && lights->GetValue(0) == "frommeta~2",
      "collection: the light, its name unique among the objects ignoring case (frommeta~2)");
    t3::check(cameras && cameras->GetNumberOfValues() == 1 && cameras->GetValue(0) == "Camera01", "collection: the camera");
    auto tuple = [bfd](const char* name, int n) {
      std::vector<double> v;
      vtkDataArray* a = bfd->GetArray(name);
      for (int c = 0; a && c < n && a->GetNumberOfTuples() == 1; ++c)
        v.push_back(a->GetComponent(0, c));
      return v;
    };
    t3::check(tuple("LightPositions", 3) == std::vector<double>{ 1.5, -2.25, 3 }, "collection: light position");
    t3::check(tuple("LightColors", 3) == std::vector<double>{ 1, 0.5, 0.25 }, "collection: light colour");
    t3::check(tuple("LightSpot", 1) == std::vector<double>{ 1 } && tuple("LightHotspots", 1) == std::vector<double>{ 20 } &&
        tuple("LightFalloffs", 1) == std::vector<double>{ 40 } && tuple("LightTargets", 3) == std::vector<double>{ 0, 0, 0.5 },
      "collection: the spot's target and cone");
    t3::check(tuple("CameraPositions", 3) == std::vector<double>{ 10, 20, 30 } &&
        tuple("CameraTargets", 3) == std::vector<double>{ 0, 1, 0 } && tuple("CameraLenses", 1) == std::vector<double>{ 35 } &&
        tuple("CameraRolls", 1) == std::vector<double>{ 5 },
      "collection: camera position, target, lens, roll");
    auto objs = Objects(back);
    std::vector<std::string> names;
    for (auto& o : objs)
      names.push_back(o.first);
    t3::check(names == std::vector<std::string>{ "FromMeta", "Label One", "averyveryv", "averyver~2" },
      "collection: names from metadata, assembly, field data; cut and made unique");
    t3::check(objs.size() == 4 && MaterialOf(objs[0].second, 0) == "default", "collection: the default material");
    CheckPeers(path, back);
  }
  vtkNew<vtk3DSWriter> longNames;
  longNames->LongNamesOn();
  if (Write(pdc, work + "/collection-long.3ds", 0, longNames))
  {
    auto objs = Objects(ReadBack(work + "/collection-long.3ds"));
    t3::check(objs.size() == 4 && objs[2].first == "averyveryverylongname" && objs[3].first == "averyveryverylongname~2",
      "collection: LongNames keeps long names");
  }
  // Multiblock: a nested leaf named by its metadata; UTF-8 never cut inside a character.
  vtkNew<vtkMultiBlockDataSet> mb, inner;
  inner->SetBlock(0, Built());
  inner->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9");
  mb->SetBlock(0, inner);
  mb->SetBlock(1, Built());
  if (Write(mb, work + "/multiblock.3ds"))
  {
    auto objs = Objects(ReadBack(work + "/multiblock.3ds"));
    t3::check(objs.size() == 2 && objs[0].first == "\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9" && objs[1].first == "object2",
      "multiblock: names (5 two-byte characters in 10 bytes; object2)");
  }
  vtkNew<vtkPartitionedDataSet> pds;
  pds->SetPartition(0, Built());
  pds->SetPartition(1, Built());
  if (Write(pds, work + "/partitioned.3ds"))
  {
    auto objs = Objects(ReadBack(work + "/partitioned.3ds"));
    t3::check(objs.size() == 2 && objs[0].first == "object1" && objs[1].first == "object2",
      "partitioned dataset: one object per partition");
  }
}

// A material table as vtk3DSReader gives it: the material's name cut to 16 bytes, its texture
// map kept (a name not 8.3 written as it is, with a warning), two-sided, U scale.
void TestMaterialTable(const std::string& work)
{
  vtkSmartPointer<vtkPolyData> pd = Built();
  vtkNew<vtkCellArray> none;
  pd->SetVerts(none);
  pd->SetLines(none);
  pd->GetCellData()->Initialize();
  vtkNew<vtkIntArray> index;
  index->SetName("MaterialIndex");
  index->InsertNextValue(0);
  index->InsertNextValue(-1);
  pd->GetCellData()->AddArray(index);
  vtkFieldData* fd = pd->GetFieldData();
  auto strings = [fd](const char* name, const char* value) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  auto numbers = [fd](const char* name, std::vector<double> values) {
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(int(values.size()));
    a->InsertNextTuple(values.data());
    fd->AddArray(a);
  };
  strings("MaterialNames", "A Material Name Of 26 B");
  numbers("MaterialDiffuse", { 0.2, 0.4, 0.6 });
  numbers("MaterialTwoSided", { 1 });
  numbers("MapMaterial", { 0 });
  strings("MapKind", "texture1");
  strings("MapFileName", "a_long_texture_name.jpeg");
  numbers("MapUScale", { 2 });
  const std::string path = work + "/table.3ds";
  vtkNew<vtk3DSWriter> writer;
  Events ev(writer);
  if (!Write(pd, path, 0, writer))
    return;
  t3::check(ev.warnings == 1 && ev.last.find("'a_long_texture_name.jpeg' is not a DOS 8.3 name") != std::string::npos,
    "table: the map name's warning: " + ev.last);
  auto back = ReadBack(path);
  auto objs = Objects(back);
  if (!t3::check_eq(objs.size(), 1u, "table: objects"))
    return;
  vtkPolyData* out = objs[0].second;
  t3::check_eq(MaterialOf(out, 0), "A Material Name ", "table: quad's first triangle: the material, cut to 16 bytes");
  t3::check_eq(MaterialOf(out, 1), "A Material Name ", "table: quad's second triangle");
  t3::check_eq(MaterialOf(out, 2), "<none>", "table: the strip's faces: no material (index -1)");
  vtkFieldData* bfd = out->GetFieldData();
  auto* tex = vtkStringArray::SafeDownCast(bfd->GetAbstractArray("MaterialTextureFile"));
  t3::check(tex && tex->GetValue(0) == "a_long_texture_name.jpeg", "table: the texture file");
  t3::check(bfd->GetArray("MapUScale") && bfd->GetArray("MapUScale")->GetComponent(0, 0) == 2.0, "table: U scale");
  t3::check(bfd->GetArray("MaterialTwoSided") && bfd->GetArray("MaterialTwoSided")->GetComponent(0, 0) == 1,
    "table: two-sided");
  t3::check_near(bfd->GetArray("MaterialDiffuse")->GetComponent(0, 1), 102 / 255.0, 1e-6, "table: diffuse green");
  CheckPeers(path, back);
  // DosTextureNames: the map's 8.3 form (lib3dsc::dos_file_name), no warning.
  const std::string dosPath = work + "/table-dos.3ds";
  vtkNew<vtk3DSWriter> dos;
  dos->DosTextureNamesOn();
  Events evDos(dos);
  if (!Write(pd, dosPath, 0, dos))
    return;
  t3::check_eq(evDos.warnings, 0, "table, DosTextureNames: no warning");
  auto dosRead = ReadBack(dosPath);
  auto dosBack = Objects(dosRead);
  auto* dosTex = dosBack.size() == 1
    ? vtkStringArray::SafeDownCast(dosBack[0].second->GetFieldData()->GetAbstractArray("MaterialTextureFile"))
    : nullptr;
  t3::check(dosTex && dosTex->GetValue(0) == "A_LONG_T.JPE", "table, DosTextureNames: the texture file in 8.3 form");
}

void TestErrors(const std::string& work)
{
  const std::string missingDir = work + "/no-such-dir/x.3ds";
  Write(Built(), missingDir, 1);
  t3::check(!Exists(missingDir) && !Exists(missingDir + ".part"), "error: nothing written in a missing folder");
  // 70000 distinct colours: more than 65535 materials, refused before any file exists.
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  for (int f = 0; f < 70000; ++f)
  {
    const vtkIdType a = pts->InsertNextPoint(f, 0, 0), b = pts->InsertNextPoint(f, 1, 0),
                    c = pts->InsertNextPoint(f, 0, 1);
    const vtkIdType t[] = { a, b, c };
    polys->InsertNextCell(3, t);
    rgb->InsertNextTuple3(f & 255, (f >> 8) & 255, (f >> 16) & 255);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetCellData()->SetScalars(rgb);
  const std::string many = work + "/many-colours.3ds";
  std::remove(many.c_str());
  vtkNew<vtk3DSWriter> writer;
  Events ev(writer);
  Write(pd, many, 1, writer);
  t3::check(ev.last.find("more than 65535 materials") != std::string::npos, "error: message: " + ev.last);
  t3::check(!Exists(many) && !Exists(many + ".part"), "error: no file left for too many materials");
  // A face index past the points: lib3dsc's writer refuses it, with its offset and chunk path.
  vtkNew<vtkPolyData> bad;
  vtkNew<vtkPoints> three;
  three->InsertNextPoint(0, 0, 0);
  three->InsertNextPoint(1, 0, 0);
  three->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> badPolys;
  const vtkIdType past[] = { 0, 1, 5 };
  badPolys->InsertNextCell(3, past);
  bad->SetPoints(three);
  bad->SetPolys(badPolys);
  const std::string badPath = work + "/bad-index.3ds";
  vtkNew<vtk3DSWriter> badWriter;
  Events evBad(badWriter);
  Write(bad, badPath, 1, badWriter);
  t3::check(evBad.last.find("offset ") != std::string::npos && evBad.last.find("4D4D/3D3D") != std::string::npos,
    "error: the core writer's message with offset and chunk path: " + evBad.last);
  t3::check(!Exists(badPath) && !Exists(badPath + ".part"), "error: no file left for a bad face index");
  // Not a type the writer takes: the pipeline refuses it, nothing is written.
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 2);
  const std::string imagePath = work + "/image.3ds";
  std::remove(imagePath.c_str());
  vtkNew<vtk3DSWriter> wrongType;
  wrongType->SetFileName(imagePath.c_str());
  wrongType->SetInputData(image);
  wrongType->Write(); // the pipeline's error; vtkWriter::Write() still returns 1
  t3::check(!Exists(imagePath), "error: a vtkImageData input is refused, no file");
  vtkNew<vtk3DSWriter> unnamed;
  unnamed->SetInputData(Built());
  Events ev2(unnamed);
  t3::check_eq(unnamed->Write(), 0, "error: Write() without a file name");
  t3::check_eq(ev2.errors, 1, "error: no file name");
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: test_vtk3ds_writer DATA WORK [--3dsc P] [--lib3ds P --assimp P]\n");
    return 2;
  }
  for (int i = 3; i + 1 < argc; i += 2)
  {
    const std::string opt = argv[i];
    (opt == "--3dsc" ? tool3dsc : opt == "--lib3ds" ? probeLib3ds : probeAssimp) = argv[i + 1];
  }
  const std::string data = argv[1], work = argv[2];
  TestBuilt(work);
  TestComposites(work);
  TestMaterialTable(work);
  TestErrors(work);
  TestSplit(work);
  TestRoundTrip(data, work);
  return tk_finish("test_vtk3ds_writer");
}
