// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSMesh.h"

#include "vtk3DSArrayNames.h"
#include "vtk3DSArrays.h"
#include "vtk3DSPoints.h"
#include "vtk3DSRangeCache.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <cstring>

namespace vtk3ds
{

vtkSmartPointer<vtkPolyData> MeshToPolyData(
  const lib3dsc::Mesh& mesh, bool withNormals, lib3dsc::SmoothNormals& sn, ArrayMemory* memory)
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
  auto xyz = NewArray<vtkFloatArray>("Points", 3, np, memory);
  float* p = xyz->GetPointer(0);
  std::copy(mesh.points.begin(), mesh.points.end(), p);
  for (vtkIdType i = nv; i < np; ++i)
  {
    std::memcpy(p + 3 * i, &mesh.points[3 * size_t(sn.point_source[size_t(i)])], 3 * sizeof(float));
  }
  vtkNew<vtk3DSPoints> points; // bounds from the range caches
  points->SetData(xyz);
  poly->SetPoints(points);

  if (hasUV)
  {
    auto uv = NewArray<vtkFloatArray>(vtk3ds::names::TCoords, 2, np, memory);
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
    auto n = NewArray<vtkFloatArray>("Normals", 3, np, memory);
    std::copy(sn.normals.begin(), sn.normals.end(), n->GetPointer(0));
    poly->GetPointData()->SetNormals(n);
  }

  // Indices stay far below 2^31 (65535 vertices, at most three copies each).
  auto offsets = NewArray<vtkTypeInt32Array>("offsets", 1, nf + 1, memory);
  auto conn = NewArray<vtkTypeInt32Array>("connectivity", 1, 3 * nf, memory);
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

  auto material = NewArray<vtkIntArray>(vtk3ds::names::MaterialIndex, 1, nf, memory);
  std::copy(mesh.face_material.begin(), mesh.face_material.end(), material->GetPointer(0));
  auto smoothing = NewArray<vtkUnsignedIntArray>(vtk3ds::names::SmoothingGroups, 1, nf, memory);
  std::copy(mesh.smoothing.begin(), mesh.smoothing.end(), smoothing->GetPointer(0));
  auto flags = NewArray<vtkUnsignedShortArray>(vtk3ds::names::EdgeFlags, 1, nf, memory);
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
  auto name = NewStrings(vtk3ds::names::ObjectName, 1);
  name->SetValue(0, lib3dsc::to_utf8(mesh.name));
  fd->AddArray(name);
  auto matrix = NewArray<vtkFloatArray>(vtk3ds::names::MeshMatrix, 12, 1);
  std::copy(mesh.matrix.begin(), mesh.matrix.end(), matrix->GetPointer(0));
  fd->AddArray(matrix);
  return poly;
}

vtkSmartPointer<vtkPolyData> MeshCollector::Convert(const lib3dsc::Mesh& m, bool rangeCaches)
{
  static thread_local lib3dsc::SmoothNormals scratch;
  vtkSmartPointer<vtkPolyData> pd = MeshToPolyData(m, this->WithNormals, scratch, &this->Memory);
  if (rangeCaches)
  {
    FillRangeCaches(pd, false); // serial: the caller is one of the read's threads
  }
  return pd;
}

void MeshCollector::Store(uint32_t index, vtkSmartPointer<vtkPolyData> pd)
{
  std::lock_guard<std::mutex> hold(this->Lock);
  if (this->Collected.size() <= index)
  {
    this->Collected.resize(size_t(index) + 1);
  }
  this->Collected[index] = std::move(pd);
}

} // namespace vtk3ds
