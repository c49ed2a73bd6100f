// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSPlacement.h"

#include "vtk3DSArrayNames.h"
#include "vtk3DSArrays.h"
#include "vtk3DSPoints.h"
#include "vtk3DSRangeCache.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkTypeInt32Array.h"

#include <algorithm>
#include <utility>

namespace vtk3ds
{

namespace
{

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
void ReverseTriangles(vtkCellArray* polys)
{
  auto* conn = vtkTypeInt32Array::SafeDownCast(polys->GetConnectivityArray());
  if (conn)
  {
    int32_t* c = conn->GetPointer(0);
    for (vtkIdType k = 0; k + 2 < conn->GetNumberOfValues(); k += 3)
    {
      std::swap(c[k + 1], c[k + 2]);
    }
    conn->Modified();
  }
}

// The same, on a copy.
vtkSmartPointer<vtkCellArray> ReversedTriangles(vtkCellArray* polys)
{
  auto reversed = vtkSmartPointer<vtkCellArray>::New();
  reversed->DeepCopy(polys);
  ReverseTriangles(reversed);
  return reversed;
}

// The partition's name: its node's (".instance" added), the mesh's where
// no node draws it or the file has no keyframer nodes.
std::string PartName(
  const lib3dsc::DrawnInstance& d, const lib3dsc::Scene& scene, const std::vector<lib3dsc::MeshRef>& refs)
{
  const std::string meshName = d.mesh < refs.size() ? refs[d.mesh].name : "";
  if (scene.keyframer.nodes.empty())
  {
    return lib3dsc::to_utf8(meshName);
  }
  std::string label = d.node >= 0 ? scene.keyframer.nodes[size_t(d.node)].name : meshName;
  if (!d.instance.empty())
  {
    label += "." + d.instance;
  }
  return lib3dsc::to_utf8(label);
}

// NodeName, NodeInstance, NodeIndex and NodeMatrix of a placed partition.
void AddNodeArrays(vtkFieldData* fd, const lib3dsc::DrawnInstance& d, const lib3dsc::Scene& scene)
{
  auto node = NewStrings("NodeName", 1);
  node->SetValue(0, lib3dsc::to_utf8(d.node >= 0 ? scene.keyframer.nodes[size_t(d.node)].name : std::string()));
  fd->AddArray(node);
  auto instance = NewStrings("NodeInstance", 1);
  instance->SetValue(0, lib3dsc::to_utf8(d.instance));
  fd->AddArray(instance);
  auto index = NewArray<vtkIntArray>("NodeIndex", 1, 1);
  index->SetValue(0, d.node);
  fd->AddArray(index);
  auto matrix = NewArray<vtkDoubleArray>(vtk3ds::names::NodeMatrix, 16, 1);
  std::copy(d.transform.begin(), d.transform.end(), matrix->GetPointer(0));
  fd->AddArray(matrix);
}

} // namespace

void PlacePartitions(SceneCache& c, const lib3dsc::Placement& at, int piece, int pieces, Partitions& out)
{
  const bool stored = c.scene.keyframer.nodes.empty();
  out.byNode.resize(c.scene.nodes.size());
  c.placed.resize(at.drawn.size());
  std::vector<PlaceSlice> slices;
  for (size_t k = 0; k < at.drawn.size(); ++k)
  {
    const lib3dsc::DrawnInstance& d = at.drawn[k];
    if (d.node >= 0 && size_t(d.node) < out.byNode.size())
    {
      out.byNode[size_t(d.node)].push_back(unsigned(k));
    }
    vtkPolyData* base = c.meshes[d.mesh]; // null: another piece's mesh
    out.names.push_back(PartName(d, c.scene, c.share.refs));
    // a drawing goes with its mesh: on the piece the share plan gave it
    const bool mine = pieces <= 1 || (d.mesh < c.share.meshPiece.size() && c.share.meshPiece[d.mesh] == piece);
    if (!mine || !base || d.hidden)
    {
      out.parts.push_back(nullptr);
      continue;
    }
    if (stored)
    {
      out.parts.push_back(base); // no keyframer: the file's meshes, as AsStored gives them
      continue;
    }
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->ShallowCopy(base);
    // An identity transform (a mesh no node draws, or a node that leaves the
    // stored vertices where they are) shares the stored points and normals.
    if (d.transform != lib3dsc::mat4_identity())
    {
      SceneCache::Placed& last = c.placed[k];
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
          last.points = vtkSmartPointer<vtk3DSPoints>::New();
          last.points->SetData(xyz);
        }
        last.transform = d.transform;
        last.mesh = d.mesh;
        AddSlices(slices, from->GetPointer(0), xyz->GetPointer(0), size_t(np), &last.transform, false);
        auto* normals = vtkFloatArray::SafeDownCast(base->GetPointData()->GetNormals());
        if (!normals)
        {
          last.normals = nullptr;
        }
        else
        {
          const vtkIdType nn = normals->GetNumberOfTuples();
          last.normals = WritableArray(last.normals, "Normals", nn);
          AddSlices(slices, normals->GetPointer(0), last.normals->GetPointer(0), size_t(nn), &last.transform, true);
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
    AddNodeArrays(pd->GetFieldData(), d, c.scene);
    out.parts.push_back(pd);
  }
  PlaceInParallel(slices);
}

} // namespace vtk3ds

namespace vtk3ds
{

StreamedPlacement::StreamedPlacement(const lib3dsc::Placement& at, bool withNormals, bool stored)
  : At(at)
  , Stored(stored)
  , Collect(withNormals)
  , Parts(at.drawn.size())
{
  for (size_t k = 0; k < at.drawn.size(); ++k)
  {
    const lib3dsc::DrawnInstance& d = at.drawn[k];
    if (!d.hidden)
    {
      if (this->DrawingsOf.size() <= d.mesh)
      {
        this->DrawingsOf.resize(size_t(d.mesh) + 1);
      }
      this->DrawingsOf[d.mesh].push_back(unsigned(k));
    }
  }
}

void StreamedPlacement::Restart()
{
  std::fill(this->Parts.begin(), this->Parts.end(), nullptr);
}

void StreamedPlacement::OnMesh(const lib3dsc::Mesh& m)
{
  const bool stored = this->Stored;
  if (m.index >= this->DrawingsOf.size() || this->DrawingsOf[m.index].empty())
  {
    return; // not drawn at this time
  }
  const std::vector<unsigned>& drawings = this->DrawingsOf[m.index];
  vtkSmartPointer<vtkPolyData> base = this->Collect.Convert(m, false);
  const lib3dsc::Mat4 identity = lib3dsc::mat4_identity();
  // One drawing owns base: the last that leaves it as stored, if one does
  // (the others that do share its points and normals), else the last, placed
  // in place.  The others are partitions of their own.
  unsigned owner = drawings.back();
  bool allMirror = true, anyMirror = false;
  for (unsigned k : drawings)
  {
    const lib3dsc::DrawnInstance& d = this->At.drawn[k];
    if (stored || d.transform == identity)
    {
      owner = k;
    }
    allMirror = allMirror && d.mirrors;
    anyMirror = anyMirror || d.mirrors;
  }
  const bool inPlace = !stored && this->At.drawn[owner].transform != identity;
  vtkSmartPointer<vtkCellArray> reversed;
  if (!stored && allMirror)
  {
    ReverseTriangles(base->GetPolys()); // every drawing mirrors: no copy needed
  }
  else if (!stored && anyMirror)
  {
    reversed = ReversedTriangles(base->GetPolys());
  }
  auto* fromPoints = vtkFloatArray::SafeDownCast(base->GetPoints()->GetData());
  auto* fromNormals = vtkFloatArray::SafeDownCast(base->GetPointData()->GetNormals());
  const vtkIdType np = fromPoints->GetNumberOfTuples();
  for (unsigned k : drawings)
  {
    const lib3dsc::DrawnInstance& d = this->At.drawn[k];
    if (k == owner)
    {
      continue;
    }
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->ShallowCopy(base);
    this->Parts[k] = pd;
    if (stored || d.transform == identity)
    {
      continue; // shares base's points and normals
    }
    auto xyz = NewArray<vtkFloatArray>("Points", 3, np, &this->Collect.Arrays());
    lib3dsc::place_points(fromPoints->GetPointer(0), size_t(np), d.transform, xyz->GetPointer(0));
    auto points = vtkSmartPointer<vtk3DSPoints>::New();
    points->SetData(xyz);
    pd->SetPoints(points);
    if (fromNormals)
    {
      const vtkIdType nn = fromNormals->GetNumberOfTuples();
      auto normals = NewArray<vtkFloatArray>("Normals", 3, nn, &this->Collect.Arrays());
      lib3dsc::place_normals(fromNormals->GetPointer(0), size_t(nn), d.transform, normals->GetPointer(0));
      pd->GetPointData()->SetNormals(normals);
    }
    if (d.mirrors && reversed)
    {
      pd->SetPolys(reversed);
    }
  }
  if (inPlace)
  {
    const lib3dsc::DrawnInstance& d = this->At.drawn[owner];
    lib3dsc::place_points(fromPoints->GetPointer(0), size_t(np), d.transform, fromPoints->GetPointer(0));
    fromPoints->Modified();
    base->GetPoints()->Modified();
    if (fromNormals)
    {
      const size_t nn = size_t(fromNormals->GetNumberOfTuples());
      lib3dsc::place_normals(fromNormals->GetPointer(0), nn, d.transform, fromNormals->GetPointer(0));
      fromNormals->Modified();
    }
    if (d.mirrors && reversed)
    {
      base->SetPolys(reversed);
    }
  }
  this->Parts[owner] = base; // as stored, or placed in place
  for (unsigned k : drawings)
  {
    FillRangeCaches(this->Parts[k], false); // serial: the caller is one of the read's threads
  }
}

void StreamedPlacement::Finish(
  const lib3dsc::Scene& scene, const std::vector<lib3dsc::MeshRef>& refs, Partitions& out)
{
  out.byNode.assign(scene.nodes.size(), {});
  for (size_t k = 0; k < this->At.drawn.size(); ++k)
  {
    const lib3dsc::DrawnInstance& d = this->At.drawn[k];
    if (d.node >= 0 && size_t(d.node) < out.byNode.size())
    {
      out.byNode[size_t(d.node)].push_back(unsigned(k));
    }
    out.names.push_back(PartName(d, scene, refs));
    vtkPolyData* pd = this->Parts[k];
    if (pd && !this->Stored)
    {
      AddNodeArrays(pd->GetFieldData(), d, scene);
    }
  }
  out.parts = std::move(this->Parts);
}

} // namespace vtk3ds
