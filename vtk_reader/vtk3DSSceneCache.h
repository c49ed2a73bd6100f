// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: reading a file, and the file as read for Keyframer
// placement, kept across time steps (internal, not installed).
#ifndef vtk3DSSceneCache_h
#define vtk3DSSceneCache_h

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <lib3dsc/placement.hpp>
#include <lib3dsc/scene.hpp>

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace vtk3ds
{

// path through read_path (an exception is a failed read), with progress
// events on self (from 0 to 1).
lib3dsc::ReadResult ReadWithProgress(
  vtkAlgorithm* self, const char* path, lib3dsc::Scene& scene, lib3dsc::ReadOptions opt);

// What keys a read: a changed file (mtime, size), Strict or ComputeNormals reads again.
struct ReadKey
{
  std::string fileName;
  int64_t mtimeNs = 0, size = -1; // size -1: the file could not be stat'ed
  bool strict = false, withNormals = true;
  bool operator==(const ReadKey& o) const
  {
    return fileName == o.fileName && mtimeNs == o.mtimeNs && size == o.size && strict == o.strict &&
      withNormals == o.withNormals;
  }
};
ReadKey KeyOf(const char* path, bool strict, bool withNormals);

// The file as read for Keyframer placement: every mesh as stored polydata
// (normals as ComputeNormals says), the keyframer made ready to place.
struct SceneCache
{
  ReadKey key;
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
  // since shares those arrays again; a moved one is placed into them when
  // nothing else holds them (vtk3DSPlacement).
  struct Placed
  {
    lib3dsc::Mat4 transform;
    uint32_t mesh = 0;
    vtkSmartPointer<vtkPoints> points;
    vtkSmartPointer<vtkFloatArray> normals;
  };
  std::vector<Placed> placed;

  // Reads key's file into this (new) cache, progress events on self; true
  // when the read succeeded.
  bool Read(const ReadKey& readKey, vtkAlgorithm* self);
};

} // namespace vtk3ds

#endif
