// SPDX-License-Identifier: BSD-3-Clause
// vtk_common, what the VTK adapters share: one mesh of the scene layer as vtkPolyData
// (internal, not installed).
#ifndef vtk3DSMesh_h
#define vtk3DSMesh_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <lib3dsc/scene.hpp>

#include <cstdint>
#include <mutex>
#include <vector>

#include "vtk3DSArrayMemory.h"

namespace vtk3ds
{

// One mesh as polydata (vtk3DSReader.h lists its arrays).  With normals
// (smoothing groups, computed into sn), points past the file's vertices are
// copies made by the smoothing-group split.  Its large arrays come from
// memory when given.
vtkSmartPointer<vtkPolyData> MeshToPolyData(
  const lib3dsc::Mesh& mesh, bool withNormals, lib3dsc::SmoothNormals& sn, ArrayMemory* memory = nullptr);

// One read's meshes as polydata, by mesh index, from ReadOptions::on_mesh,
// which may run on several threads at once (vtk3DSSceneCache.h, ReadShare).
class MeshCollector
{
public:
  explicit MeshCollector(bool withNormals)
    : WithNormals(withNormals)
  {
  }
  // m as polydata (MeshToPolyData with the calling thread's own scratch,
  // its large arrays from this read's memory), its range caches filled while
  // its arrays are still in the cache unless the caller changes them first
  // (rangeCaches false: then it fills them).  Safe from several threads at once.
  vtkSmartPointer<vtkPolyData> Convert(const lib3dsc::Mesh& m, bool rangeCaches = true);
  // This read's memory, for more arrays of the same read.
  ArrayMemory& Arrays() { return this->Memory; }
  // pd (null: a mesh this read does not keep) as mesh index's.
  void Store(uint32_t index, vtkSmartPointer<vtkPolyData> pd);
  // What was stored: per mesh index, null where nothing was.
  std::vector<vtkSmartPointer<vtkPolyData>>& Meshes() { return this->Collected; }

private:
  bool WithNormals;
  ArrayMemory Memory;
  std::mutex Lock;
  std::vector<vtkSmartPointer<vtkPolyData>> Collected;
};

} // namespace vtk3ds

#endif
