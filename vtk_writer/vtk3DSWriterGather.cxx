// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSWriterGather.h"

#include "vtk3DSArrayNames.h" // vtk_common: the reader's array names
#include "vtk3DSWriterNames.h"

#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/names.hpp" // part_suffix_room: the scene layer's rule

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace vtk3dsw
{

namespace
{

std::string FieldString(vtkFieldData* fd, const char* name)
{
  auto* a = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

// Component c of tuple i of a numeric field array, or fallback where the
// array is missing or too short.
double FieldValue(vtkFieldData* fd, const char* name, vtkIdType i, int c, double fallback)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && i < a->GetNumberOfTuples() && c < a->GetNumberOfComponents() ? a->GetComponent(i, c)
                                                                          : fallback;
}

std::array<float, 3> FieldColour(vtkFieldData* fd, const char* name, vtkIdType i)
{
  return { { float(FieldValue(fd, name, i, 0, 0)), float(FieldValue(fd, name, i, 1, 0)),
    float(FieldValue(fd, name, i, 2, 0)) } };
}

uint16_t MapChunkId(const std::string& kind)
{
#define LIB3DSC_X_MAP_(name, label)                                                                \
  if (kind == label)                                                                               \
    return LIB3DSC_CHUNK_##name;
  LIB3DSC_MAP_LIST(LIB3DSC_X_MAP_)
#undef LIB3DSC_X_MAP_
  return 0;
}

// vtk3DSReader's material table (vtk3DSFieldData.cxx), or empty.
std::vector<OutMaterial> MaterialTable(vtkFieldData* fd)
{
  std::vector<OutMaterial> table;
  auto* names = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(vtk3ds::names::MaterialNames)) : nullptr;
  if (!names)
  {
    return table;
  }
  table.resize(size_t(names->GetNumberOfValues()));
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    OutMaterial& m = table[size_t(i)];
    m.name = names->GetValue(i);
    m.ambient = FieldColour(fd, vtk3ds::names::MaterialAmbient, i);
    m.diffuse = FieldColour(fd, vtk3ds::names::MaterialDiffuse, i);
    m.specular = FieldColour(fd, vtk3ds::names::MaterialSpecular, i);
    m.shininess = float(FieldValue(fd, vtk3ds::names::MaterialShininess, i, 0, 0));
    m.shininessStrength = float(FieldValue(fd, vtk3ds::names::MaterialShininessStrength, i, 0, 0));
    m.transparency = float(FieldValue(fd, vtk3ds::names::MaterialTransparency, i, 0, 0));
    m.selfIllum = float(FieldValue(fd, vtk3ds::names::MaterialSelfIllumination, i, 0, 0));
    m.twoSided = FieldValue(fd, vtk3ds::names::MaterialTwoSided, i, 0, 0) != 0;
    m.shading = uint16_t(FieldValue(fd, vtk3ds::names::MaterialShading, i, 0, 0));
  }
  auto* kinds = vtkStringArray::SafeDownCast(fd->GetAbstractArray(vtk3ds::names::MapKind));
  auto* files = vtkStringArray::SafeDownCast(fd->GetAbstractArray(vtk3ds::names::MapFileName));
  for (vtkIdType r = 0; kinds && files && r < kinds->GetNumberOfValues() && r < files->GetNumberOfValues(); ++r)
  {
    const double owner = FieldValue(fd, vtk3ds::names::MapMaterial, r, 0, -1);
    OutMap map;
    map.chunkId = MapChunkId(kinds->GetValue(r));
    if (owner < 0 || owner >= double(table.size()) || !map.chunkId)
    {
      continue;
    }
    map.fileName = files->GetValue(r);
    map.amount = float(FieldValue(fd, vtk3ds::names::MapAmount, r, 0, 1));
    map.uScale = float(FieldValue(fd, vtk3ds::names::MapUScale, r, 0, 1));
    map.vScale = float(FieldValue(fd, vtk3ds::names::MapVScale, r, 0, 1));
    map.uOffset = float(FieldValue(fd, vtk3ds::names::MapUOffset, r, 0, 0));
    map.vOffset = float(FieldValue(fd, vtk3ds::names::MapVOffset, r, 0, 0));
    map.rotation = float(FieldValue(fd, vtk3ds::names::MapRotation, r, 0, 0));
    map.tiling = uint16_t(FieldValue(fd, vtk3ds::names::MapTiling, r, 0, 0));
    table[size_t(owner)].maps.push_back(map);
  }
  return table;
}

// Triangles of a polydata's polygons and strips, with the cell each came from.
struct Triangles
{
  std::vector<uint32_t> corners;
  std::vector<vtkIdType> cells;
  vtkIdType degenerate = 0; // strip triangles dropped
};

void Triangulate(vtkPolyData* pd, Triangles& t)
{
  const vtkIdType first = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  vtkIdType cell = first;
  vtkIdType n;
  const vtkIdType* ids;
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> local;
  auto add = [&t](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType from) {
    t.corners.insert(t.corners.end(), { uint32_t(a), uint32_t(b), uint32_t(c) });
    t.cells.push_back(from);
  };
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++cell)
  {
    if (n == 3)
    {
      add(ids[0], ids[1], ids[2], cell);
      continue;
    }
    if (n < 3)
    {
      continue;
    }
    polygon->Initialize(int(n), ids, pd->GetPoints());
    if (polygon->Triangulate(local) && local->GetNumberOfIds() == 3 * (n - 2))
    {
      for (vtkIdType k = 0; k < local->GetNumberOfIds(); k += 3)
      {
        add(ids[local->GetId(k)], ids[local->GetId(k + 1)], ids[local->GetId(k + 2)], cell);
      }
    }
    else
    {
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        add(ids[0], ids[k], ids[k + 1], cell);
      }
    }
  }
  vtkCellArray* strips = pd->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(n, ids); ++cell)
  {
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      // Every other triangle of a strip turns the other way.
      const vtkIdType a = ids[k + (k & 1)], b = ids[k + 1 - (k & 1)], c = ids[k + 2];
      if (a == b || b == c || a == c)
      {
        ++t.degenerate;
        continue;
      }
      add(a, b, c, cell);
    }
  }
}

// The scene's materials, shared by every object and kept by name.
class Materials
{
public:
  explicit Materials(OutScene& out)
    : Out(out)
  {
  }

  uint16_t Add(const OutMaterial& m)
  {
    auto it = this->ByName.find(m.name);
    if (it != this->ByName.end())
    {
      return it->second;
    }
    if (this->Out.materials.size() >= LIB3DSC_NO_MATERIAL)
    {
      this->TooMany = true;
      return LIB3DSC_NO_MATERIAL;
    }
    const uint16_t index = uint16_t(this->Out.materials.size());
    this->Out.materials.push_back(m);
    this->ByName.emplace(m.name, index);
    return index;
  }

  uint16_t Colour(const uint8_t rgb[3])
  {
    OutMaterial m;
    char name[16];
    std::snprintf(name, sizeof name, "color_%02X%02X%02X", rgb[0], rgb[1], rgb[2]);
    m.name = name;
    for (int c = 0; c < 3; ++c)
    {
      m.diffuse[size_t(c)] = m.ambient[size_t(c)] = float(rgb[c]) / 255.0f;
    }
    return this->Add(m);
  }

  uint16_t Default()
  {
    const uint8_t grey[3] = { 204, 204, 204 };
    OutMaterial m;
    m.name = "default";
    for (int c = 0; c < 3; ++c)
    {
      m.diffuse[size_t(c)] = m.ambient[size_t(c)] = float(grey[c]) / 255.0f;
    }
    return this->Add(m);
  }

  bool TooMany = false;

private:
  OutScene& Out;
  std::map<std::string, uint16_t> ByName;
};

vtkUnsignedCharArray* ColourArray(vtkPolyData* pd, const std::string& name)
{
  vtkCellData* cd = pd->GetCellData();
  auto* a = vtkUnsignedCharArray::SafeDownCast(name.empty() ? cd->GetScalars() : cd->GetArray(name.c_str()));
  return a && (a->GetNumberOfComponents() == 3 || a->GetNumberOfComponents() == 4) ? a : nullptr;
}

void FaceMaterials(vtkPolyData* pd, const Triangles& t, const GatherOptions& options,
  Materials& materials, OutObject& o)
{
  vtkFieldData* fd = pd->GetFieldData();
  vtkDataArray* index = pd->GetCellData()->GetArray(vtk3ds::names::MaterialIndex);
  const std::vector<OutMaterial> table = MaterialTable(fd);
  o.faceMaterials.resize(t.cells.size(), LIB3DSC_NO_MATERIAL);
  // The reader's faces without a material (-1) stay without one, even where no table has rows.
  if (index && fd->GetAbstractArray(vtk3ds::names::MaterialNames))
  {
    std::vector<uint16_t> global(table.size(), LIB3DSC_NO_MATERIAL);
    std::vector<bool> added(table.size(), false);
    for (size_t f = 0; f < t.cells.size(); ++f)
    {
      const double m = index->GetComponent(t.cells[f], 0);
      if (m < 0 || m >= double(table.size()))
      {
        continue;
      }
      const size_t k = size_t(m);
      if (!added[k])
      {
        global[k] = materials.Add(table[k]);
        added[k] = true;
      }
      o.faceMaterials[f] = global[k];
    }
    return;
  }
  if (vtkUnsignedCharArray* colours = ColourArray(pd, options.colorArray))
  {
    const int nc = colours->GetNumberOfComponents();
    for (size_t f = 0; f < t.cells.size(); ++f)
    {
      const unsigned char* rgb = colours->GetPointer(t.cells[f] * nc);
      o.faceMaterials[f] = materials.Colour(rgb);
    }
    return;
  }
  if (!t.cells.empty())
  {
    o.faceMaterials.assign(t.cells.size(), materials.Default());
  }
}

// Per-triangle values of a cell array of the reader's, or empty.
template <class T>
std::vector<T> PerTriangle(vtkPolyData* pd, const char* name, const Triangles& t)
{
  std::vector<T> out;
  vtkDataArray* a = pd->GetCellData()->GetArray(name);
  if (a && a->GetNumberOfComponents() == 1)
  {
    out.reserve(t.cells.size());
    for (vtkIdType cell : t.cells)
    {
      out.push_back(T(a->GetComponent(cell, 0)));
    }
  }
  return out;
}

std::string Count(vtkIdType n, const char* what)
{
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

bool Convert(vtkPolyData* pd, const GatherOptions& options, Materials& materials, OutObject& o,
  std::vector<std::string>& warnings, std::string& error)
{
  const vtkIdType np = pd->GetNumberOfPoints();
  if (np > vtkIdType(UINT32_MAX) || pd->GetNumberOfCells() > vtkIdType(UINT32_MAX / 3))
  {
    error = o.name + ": " + Count(np, "point") + " and " + Count(pd->GetNumberOfCells(), "cell") +
      ": more than a 3DS writer's 32-bit indices hold";
    return false;
  }
  o.points.resize(size_t(np) * 3);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      o.points[size_t(3 * i + c)] = float(p[c]);
    }
  }
  vtkDataArray* tc = pd->GetPointData()->GetTCoords();
  if (!tc)
  {
    tc = pd->GetPointData()->GetArray(vtk3ds::names::TCoords);
  }
  if (tc && tc->GetNumberOfTuples() == np)
  {
    o.uvs.resize(size_t(np) * 2);
    for (vtkIdType i = 0; i < np; ++i)
    {
      o.uvs[size_t(2 * i)] = float(tc->GetComponent(i, 0));
      o.uvs[size_t(2 * i + 1)] = tc->GetNumberOfComponents() > 1 ? float(tc->GetComponent(i, 1)) : 0.0f;
    }
  }
  Triangles t;
  Triangulate(pd, t);
  o.triangles = std::move(t.corners);
  if (pd->GetNumberOfVerts() || pd->GetNumberOfLines())
  {
    warnings.push_back(o.name + ": " + Count(pd->GetNumberOfVerts(), "vertex cell") + " and " +
      Count(pd->GetNumberOfLines(), "line cell") + " dropped (3DS meshes hold triangles only)");
  }
  if (t.degenerate)
  {
    warnings.push_back(o.name + ": " + Count(t.degenerate, "degenerate strip triangle") + " dropped");
  }
  FaceMaterials(pd, t, options, materials, o);
  o.smoothing = PerTriangle<uint32_t>(pd, vtk3ds::names::SmoothingGroups, t);
  o.edgeFlags = PerTriangle<uint16_t>(pd, vtk3ds::names::EdgeFlags, t);
  // The stored frame (AsStored output); a placed partition's points are no longer in it.
  vtkFieldData* fd = pd->GetFieldData();
  vtkDataArray* matrix = fd->GetArray(vtk3ds::names::MeshMatrix);
  if (matrix && matrix->GetNumberOfValues() == 12 && !fd->GetArray(vtk3ds::names::NodeMatrix))
  {
    o.hasMatrix = true;
    for (vtkIdType k = 0; k < 12; ++k)
    {
      o.matrix[size_t(k)] = float(matrix->GetComponent(k / matrix->GetNumberOfComponents(),
        int(k % matrix->GetNumberOfComponents())));
    }
  }
  return true;
}

} // namespace

bool Gather(vtkDataObject* input, const GatherOptions& options, OutScene& out, std::string& error)
{
  std::vector<Leaf> leaves;
  if (!input || !Leaves(input, leaves))
  {
    error = std::string("cannot write a ") + (input ? input->GetClassName() : "null input") +
      " (vtkPolyData, vtkPartitionedDataSet, vtkPartitionedDataSetCollection or vtkMultiBlockDataSet)";
    return false;
  }
  Materials materials(out);
  for (const Leaf& leaf : leaves)
  {
    auto* pd = vtkPolyData::SafeDownCast(leaf.data);
    std::string name = leaf.name;
    if (name.empty() && leaf.data)
    {
      name = FieldString(leaf.data->GetFieldData(), vtk3ds::names::ObjectName);
    }
    if (name.empty())
    {
      name = "object" + std::to_string(out.objects.size() + 1);
    }
    if (!pd)
    {
      out.warnings.push_back(name + ": a " + leaf.data->GetClassName() + ", not polydata: skipped");
      continue;
    }
    if (pd->GetNumberOfPoints() == 0)
    {
      continue; // an empty partition (vtk3DSReader: a hidden node)
    }
    OutObject o;
    o.name = name;
    if (!Convert(pd, options, materials, o, out.warnings, error))
    {
      return false;
    }
    out.objects.push_back(std::move(o));
  }
  if (materials.TooMany)
  {
    error = "more than 65535 materials (names of material tables and distinct colours)";
    return false;
  }
  // Names last, when every one is known: materials, then objects (leaving room for part suffixes).
  UniqueNames materialNames, objectNames;
  for (OutMaterial& m : out.materials)
  {
    m.name = materialNames.Take(m.name, options.longNames ? LongNameLimit : MaterialNameLimit);
    for (const OutMap& map : m.maps)
    {
      if (!options.longNames && !map.fileName.empty() && !IsDos83(map.fileName))
      {
        out.warnings.push_back("material " + m.name + ": map file name '" + map.fileName +
          "' is not a DOS 8.3 name (3D Studio opens only those); written as it is");
      }
    }
  }
  for (OutObject& o : out.objects)
  {
    const size_t limit = options.longNames ? LongNameLimit : ObjectNameLimit;
    o.name = objectNames.Take(o.name, limit - lib3dsc::part_suffix_room(o.points.size() / 3, o.triangles.size() / 3));
  }
  return true;
}

} // namespace vtk3dsw
