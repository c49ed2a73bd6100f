// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSWriterGather.h"

#include "vtk3DSArrayNames.h" // vtk_common: the reader's array names
#include "vtk3DSWriterFields.h"
#include "vtk3DSWriterLights.h"

#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/names.hpp" // the write rules for names: the scene layer's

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

#include <algorithm>
#include <cctype>
#include <map>

namespace vtk3dsw
{

namespace
{

uint16_t MapChunkId(const std::string& kind)
{
#define LIB3DSC_X_MAP_(name, label)                                                                \
  if (kind == label)                                                                               \
    return LIB3DSC_CHUNK_##name;
  LIB3DSC_MAP_LIST(LIB3DSC_X_MAP_)
#undef LIB3DSC_X_MAP_
  return 0;
}

// 3D Studio's forms for a material's colours and percentages (COLOR_24, INT_PERCENTAGE),
// not write_scene's COLOR_F and FLOAT_PERCENTAGE for new values: what 3D Studio and lib3ds
// 1.3 read in a material.
lib3dsc::HolderForm Form(uint16_t chunkId)
{
  lib3dsc::HolderForm h;
  h.values.resize(1);
  h.values[0].chunk_id = chunkId;
  return h;
}

lib3dsc::Material NewMaterial(const std::string& name, const lib3dsc::Rgb& ambient, const lib3dsc::Rgb& diffuse)
{
  lib3dsc::Material m;
  m.name = name;
  m.defined = true;
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.stored.ambient = m.stored.diffuse = m.stored.specular = Form(LIB3DSC_CHUNK_COLOR_24);
  m.stored.shininess = m.stored.shininess_strength = m.stored.transparency = m.stored.self_illum =
    Form(LIB3DSC_CHUNK_INT_PERCENTAGE);
  return m;
}

// vtk3DSReader's material table (vtk3DSFieldData.cxx), or empty.
std::vector<lib3dsc::Material> MaterialTable(vtkFieldData* fd)
{
  std::vector<lib3dsc::Material> table;
  auto* names = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(vtk3ds::names::MaterialNames)) : nullptr;
  if (!names)
  {
    return table;
  }
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    lib3dsc::Material m = NewMaterial(names->GetValue(i), FieldTriple(fd, vtk3ds::names::MaterialAmbient, i),
      FieldTriple(fd, vtk3ds::names::MaterialDiffuse, i));
    m.specular = FieldTriple(fd, vtk3ds::names::MaterialSpecular, i);
    m.shininess = float(FieldValue(fd, vtk3ds::names::MaterialShininess, i, 0, 0));
    m.shininess_strength = float(FieldValue(fd, vtk3ds::names::MaterialShininessStrength, i, 0, 0));
    m.transparency = float(FieldValue(fd, vtk3ds::names::MaterialTransparency, i, 0, 0));
    m.self_illum = float(FieldValue(fd, vtk3ds::names::MaterialSelfIllumination, i, 0, 0));
    m.two_sided = FieldValue(fd, vtk3ds::names::MaterialTwoSided, i, 0, 0) != 0;
    m.shading = uint16_t(FieldValue(fd, vtk3ds::names::MaterialShading, i, 0, 0));
    table.push_back(std::move(m));
  }
  auto* kinds = vtkStringArray::SafeDownCast(fd->GetAbstractArray(vtk3ds::names::MapKind));
  auto* files = vtkStringArray::SafeDownCast(fd->GetAbstractArray(vtk3ds::names::MapFileName));
  for (vtkIdType r = 0; kinds && files && r < kinds->GetNumberOfValues() && r < files->GetNumberOfValues(); ++r)
  {
    const double owner = FieldValue(fd, vtk3ds::names::MapMaterial, r, 0, -1);
    lib3dsc::MapInfo map;
    map.chunk_id = MapChunkId(kinds->GetValue(r));
    if (owner < 0 || owner >= double(table.size()) || !map.chunk_id)
    {
      continue;
    }
    map.kind = kinds->GetValue(r);
    map.file_name = files->GetValue(r);
    map.amount = float(FieldValue(fd, vtk3ds::names::MapAmount, r, 0, 1));
    map.u_scale = float(FieldValue(fd, vtk3ds::names::MapUScale, r, 0, 1));
    map.v_scale = float(FieldValue(fd, vtk3ds::names::MapVScale, r, 0, 1));
    map.u_offset = float(FieldValue(fd, vtk3ds::names::MapUOffset, r, 0, 0));
    map.v_offset = float(FieldValue(fd, vtk3ds::names::MapVOffset, r, 0, 0));
    map.rotation = float(FieldValue(fd, vtk3ds::names::MapRotation, r, 0, 0));
    map.tiling = uint16_t(FieldValue(fd, vtk3ds::names::MapTiling, r, 0, 0));
    map.stored = Form(LIB3DSC_CHUNK_INT_PERCENTAGE);
    table[size_t(owner)].maps.push_back(std::move(map));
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
  explicit Materials(lib3dsc::Scene& out)
    : Out(out)
  {
  }

  int32_t Add(const lib3dsc::Material& m)
  {
    auto it = this->ByName.find(m.name);
    if (it != this->ByName.end())
    {
      return it->second;
    }
    if (this->Out.materials.size() >= LIB3DSC_NO_MATERIAL)
    {
      this->TooMany = true;
      return -1;
    }
    const int32_t index = int32_t(this->Out.materials.size());
    this->Out.materials.push_back(m);
    this->ByName.emplace(m.name, index);
    return index;
  }

  // One material per distinct colour, named by the scene layer's rule.
  int32_t Colour(const uint8_t rgb[3])
  {
    const lib3dsc::Rgb c{ { float(rgb[0]) / 255.0f, float(rgb[1]) / 255.0f, float(rgb[2]) / 255.0f } };
    return this->Add(NewMaterial(lib3dsc::color_material_name(c), c, c));
  }

  int32_t Default()
  {
    const lib3dsc::Rgb grey{ { 204 / 255.0f, 204 / 255.0f, 204 / 255.0f } };
    return this->Add(NewMaterial("default", grey, grey));
  }

  bool TooMany = false;

private:
  lib3dsc::Scene& Out;
  std::map<std::string, int32_t> ByName;
};

vtkUnsignedCharArray* ColourArray(vtkPolyData* pd, const std::string& name)
{
  vtkCellData* cd = pd->GetCellData();
  auto* a = vtkUnsignedCharArray::SafeDownCast(name.empty() ? cd->GetScalars() : cd->GetArray(name.c_str()));
  return a && (a->GetNumberOfComponents() == 3 || a->GetNumberOfComponents() == 4) ? a : nullptr;
}

// The input's own material table (its field data's, vtk3DSReader's collection), parsed once.
struct InputTable
{
  vtkFieldData* fd = nullptr; // null: the input has none
  std::vector<lib3dsc::Material> table;

  // Whether a part's field data holds this very table (the reader's parts share its arrays).
  bool SharedBy(vtkFieldData* part) const
  {
    for (const char* name : vtk3ds::names::MaterialTableArrays)
    {
      if (!fd || part->GetAbstractArray(name) != fd->GetAbstractArray(name))
      {
        return false;
      }
    }
    return true;
  }
};

// MaterialIndex indexes the partition's table, else (vtk3DSReader with
// MaterialTableInPartitions off) the input's.
void FaceMaterials(vtkPolyData* pd, const Triangles& t, const GatherOptions& options, const InputTable& input,
  Materials& materials, lib3dsc::Mesh& o)
{
  vtkFieldData* fd = pd->GetFieldData();
  vtkDataArray* index = pd->GetCellData()->GetArray(vtk3ds::names::MaterialIndex);
  const bool own = fd->GetAbstractArray(vtk3ds::names::MaterialNames) && !input.SharedBy(fd);
  o.face_material.assign(t.cells.size(), -1);
  // The reader's faces without a material (-1) stay without one, even where no table has rows.
  if (index && (own || input.fd))
  {
    const std::vector<lib3dsc::Material> parsed = own ? MaterialTable(fd) : std::vector<lib3dsc::Material>();
    const std::vector<lib3dsc::Material>& table = own ? parsed : input.table;
    std::vector<int32_t> global(table.size(), -1);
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
      o.face_material[f] = global[k];
    }
    return;
  }
  if (vtkUnsignedCharArray* colours = ColourArray(pd, options.colorArray))
  {
    const int nc = colours->GetNumberOfComponents();
    for (size_t f = 0; f < t.cells.size(); ++f)
    {
      o.face_material[f] = materials.Colour(colours->GetPointer(t.cells[f] * nc));
    }
    return;
  }
  if (!t.cells.empty())
  {
    o.face_material.assign(t.cells.size(), materials.Default());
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

// The triangles as the mesh's faces.  Its corners go in as 32-bit indices (wide_corners)
// whatever the mesh's size: write_scene hands such a mesh to the core's lib3dsc_write_mesh,
// which checks every index against the vertices and splits a mesh over 65535 vertices or
// faces into parts.  Edge flags: the reader's, else every edge visible (7).
void Faces(const Triangles& t, const std::vector<uint16_t>& edgeFlags, lib3dsc::Mesh& o)
{
  const size_t n = t.cells.size();
  const bool narrow = o.vertex_count() <= 0xFFFF;
  o.faces.resize(n);
  for (size_t f = 0; f < n; ++f)
  {
    const uint32_t* abc = &t.corners[3 * f];
    o.faces[f].a = narrow ? uint16_t(abc[0]) : 0;
    o.faces[f].b = narrow ? uint16_t(abc[1]) : 0;
    o.faces[f].c = narrow ? uint16_t(abc[2]) : 0;
    o.faces[f].flags = edgeFlags.empty() ? uint16_t(7) : edgeFlags[f];
  }
  o.wide_corners = t.corners;
}

bool Convert(vtkPolyData* pd, const GatherOptions& options, const InputTable& input, Materials& materials,
  lib3dsc::Mesh& o,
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
  if (pd->GetNumberOfVerts() || pd->GetNumberOfLines())
  {
    warnings.push_back(o.name + ": " + Count(pd->GetNumberOfVerts(), "vertex cell") + " and " +
      Count(pd->GetNumberOfLines(), "line cell") + " dropped (3DS meshes hold triangles only)");
  }
  if (t.degenerate)
  {
    warnings.push_back(o.name + ": " + Count(t.degenerate, "degenerate strip triangle") + " dropped");
  }
  Faces(t, PerTriangle<uint16_t>(pd, vtk3ds::names::EdgeFlags, t), o);
  FaceMaterials(pd, t, options, input, materials, o);
  o.smoothing = PerTriangle<uint32_t>(pd, vtk3ds::names::SmoothingGroups, t);
  o.has_smoothing = !o.smoothing.empty();
  o.smoothing.resize(o.faces.size(), 0);
  // The stored frame (AsStored output); a placed partition's points are no longer in it
  // (written without one: the core's writer gives it the identity).
  vtkFieldData* fd = pd->GetFieldData();
  vtkDataArray* matrix = fd->GetArray(vtk3ds::names::MeshMatrix);
  if (matrix && matrix->GetNumberOfValues() == 12 && !fd->GetArray(vtk3ds::names::NodeMatrix))
  {
    o.has_matrix = true;
    for (vtkIdType k = 0; k < 12; ++k)
    {
      o.matrix[size_t(k)] = float(matrix->GetComponent(k / matrix->GetNumberOfComponents(),
        int(k % matrix->GetNumberOfComponents())));
    }
  }
  return true;
}

// Names last, when every one is known, by the scene layer's rules (names.hpp): materials,
// then the objects in file order (meshes leaving room for their part suffixes, lights,
// cameras), unique within the file.
void Name(const GatherOptions& options, lib3dsc::Scene& out, std::vector<std::string>& warnings)
{
  lib3dsc::ObjectNames materialNames, objectNames;
  const size_t materialLimit = options.longNames ? LongNameLimit : lib3dsc::material_name_max;
  const size_t objectLimit = options.longNames ? LongNameLimit : lib3dsc::object_name_max;
  for (lib3dsc::Material& m : out.materials)
  {
    m.name = materialNames.take(m.name, materialLimit);
    for (const lib3dsc::MapInfo& map : m.maps)
    {
      // DOS folds case: a lower-case 8.3 name opens as well.
      std::string upper = map.file_name;
      std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return char(std::toupper(c)); });
      if (!options.longNames && !options.dosTextureNames && !map.file_name.empty() &&
        !lib3dsc::is_dos_file_name(upper))
      {
        warnings.push_back("material " + m.name + ": map file name '" + map.file_name +
          "' is not a DOS 8.3 name (3D Studio opens only those); written as it is (DosTextureNames writes '" +
          lib3dsc::dos_file_name(map.file_name) + "')");
      }
    }
  }
  for (lib3dsc::Mesh& o : out.meshes)
  {
    o.name = objectNames.take(o.name, objectLimit - lib3dsc::part_suffix_room(o.vertex_count(), o.face_count()));
  }
  for (lib3dsc::Light& l : out.lights)
  {
    l.name = objectNames.take(l.name, objectLimit);
  }
  for (lib3dsc::Camera& c : out.cameras)
  {
    c.name = objectNames.take(c.name, objectLimit);
  }
}

// 3D Studio's layout where write_scene's canonical one for a new scene differs: MASTER_SCALE
// written (after the materials), and each material's self-illumination even when 0.
void Layout(lib3dsc::Scene& out)
{
  lib3dsc::ChunkForm& mdata = out.stored.mdata;
  mdata.order.assign(1, LIB3DSC_CHUNK_MESH_VERSION);
  mdata.order.insert(mdata.order.end(), out.materials.size(), LIB3DSC_CHUNK_MAT_ENTRY);
  mdata.order.push_back(LIB3DSC_CHUNK_MASTER_SCALE);
  for (lib3dsc::Material& m : out.materials)
  {
    m.stored.entry.order = { LIB3DSC_CHUNK_MAT_NAME, LIB3DSC_CHUNK_MAT_AMBIENT, LIB3DSC_CHUNK_MAT_DIFFUSE,
      LIB3DSC_CHUNK_MAT_SPECULAR, LIB3DSC_CHUNK_MAT_SHININESS, LIB3DSC_CHUNK_MAT_SHIN2PCT,
      LIB3DSC_CHUNK_MAT_TRANSPARENCY, LIB3DSC_CHUNK_MAT_SELF_ILPCT, LIB3DSC_CHUNK_MAT_TWO_SIDE };
    if (m.shading)
    {
      m.stored.entry.order.push_back(LIB3DSC_CHUNK_MAT_SHADING);
    }
    for (const lib3dsc::MapInfo& map : m.maps)
    {
      m.stored.entry.order.push_back(map.chunk_id);
    }
  }
}

} // namespace

bool Gather(vtkDataObject* input, const GatherOptions& options, lib3dsc::Scene& out,
  std::vector<std::string>& warnings, std::string& error)
{
  std::vector<Leaf> leaves;
  if (!input || !Leaves(input, leaves))
  {
    error = std::string("cannot write a ") + (input ? input->GetClassName() : "null input") +
      " (vtkPolyData, vtkPartitionedDataSet, vtkPartitionedDataSetCollection or vtkMultiBlockDataSet)";
    return false;
  }
  out = lib3dsc::Scene();
  out.root = lib3dsc::RootKind::model;
  out.version = 3;
  out.mesh_version = 3;
  Materials materials(out);
  InputTable table;
  vtkFieldData* inputFields = input->GetFieldData();
  if (inputFields && inputFields->GetAbstractArray(vtk3ds::names::MaterialNames))
  {
    table.fd = inputFields;
    table.table = MaterialTable(inputFields);
  }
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
      name = "object" + std::to_string(out.meshes.size() + 1);
    }
    if (!pd)
    {
      warnings.push_back(name + ": a " + leaf.data->GetClassName() + ", not polydata: skipped");
      continue;
    }
    if (pd->GetNumberOfPoints() == 0)
    {
      continue; // an empty partition (vtk3DSReader: a hidden node)
    }
    lib3dsc::Mesh o;
    o.name = name;
    o.index = uint32_t(out.meshes.size());
    if (!Convert(pd, options, table, materials, o, warnings, error))
    {
      return false;
    }
    out.meshes.push_back(std::move(o));
  }
  out.mesh_count = uint32_t(out.meshes.size());
  if (materials.TooMany)
  {
    error = "more than 65535 materials (names of material tables and distinct colours)";
    return false;
  }
  CamerasAndLights(input->GetFieldData(), out);
  Name(options, out, warnings);
  Layout(out);
  return true;
}

} // namespace vtk3dsw
