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

#include <lib3dsc/index.hpp>
#include <lib3dsc/placement.hpp>
#include <lib3dsc/posing.hpp>
#include <lib3dsc/scene.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vtk3ds
{

// path through read_path (an exception is a failed read), with progress
// events on self (from 0 to 1).
lib3dsc::ReadResult ReadWithProgress(
  vtkAlgorithm* self, const char* path, lib3dsc::Scene& scene, lib3dsc::ReadOptions opt);

// What one piece of `pieces` holds and what reading it took.  With several
// pieces, an index pass (chunk headers only) finds the objects and
// lib3dsc::assign_ranks gives them to the pieces by size (a mesh with the
// nodes that draw it on one piece, the same plan on every piece); each piece
// then reads only its objects and the chunks every piece shares.  A file the
// plan cannot split (morph tracks: a node may draw another piece's mesh) is
// read whole by every piece, its meshes going to piece (index % pieces).
struct Share
{
  bool whole = true;                     // every mesh was read
  std::vector<int32_t> meshPiece;        // per mesh (whole-file index): its piece
  std::vector<lib3dsc::MeshRef> refs;    // per mesh (its name too); from the index where not read
  uint64_t bytesRead = 0;                // by the read, over all its threads (the index pass not counted)
};

// Reads piece's share of path into scene, progress events on self.  A whole
// read of a large clean file runs on every core (the objects split over
// threads as over pieces, the scenes merged): opt.on_mesh may then run on
// several threads at once, in no set order (Mesh::index says which mesh);
// if that attempt fails, restart (may be empty) is called and the file is
// read again in one thread, on_mesh getting every mesh again.
// threads: vtk3DSReader::NumberOfThreads.  known: the file's index when the
// caller has made it (else this makes it where it needs one).
lib3dsc::ReadResult ReadShare(vtkAlgorithm* self, const char* path, int piece, int pieces, int threads,
  lib3dsc::Scene& scene, lib3dsc::ReadOptions opt, Share& share, const std::function<void()>& restart,
  const lib3dsc::FileIndex* known = nullptr);

// Per mesh (whole-file index): its name and vertex count, as the index found them.
std::vector<lib3dsc::MeshRef> RefsOf(const lib3dsc::FileIndex& index);

// An index pass (chunk headers, each mesh's matrix, the keyframer section);
// false when the file cannot be indexed.
bool IndexFile(const char* path, bool strict, lib3dsc::FileIndex& index);

// The keyframer's frames, from an index; false when the file does not animate.
bool AnimatedFrames(const lib3dsc::FileIndex& index, lib3dsc::FrameRange& frames);

// What keys a read: a changed file (mtime, size), Strict or ComputeNormals reads again.
struct ReadKey
{
  std::string fileName;
  int64_t mtimeNs = 0, size = -1; // size -1: the file could not be stat'ed
  bool strict = false, withNormals = true;
  int piece = 0, pieces = 1, threads = 0;
  bool operator==(const ReadKey& o) const
  {
    return fileName == o.fileName && mtimeNs == o.mtimeNs && size == o.size && strict == o.strict &&
      withNormals == o.withNormals && piece == o.piece && pieces == o.pieces && threads == o.threads;
  }
};
ReadKey KeyOf(const char* path, bool strict, bool withNormals, int piece, int pieces, int threads);

// The file as read for Keyframer placement: every mesh as stored polydata
// (normals as ComputeNormals says), the keyframer made ready to place.
struct SceneCache
{
  ReadKey key;
  lib3dsc::ReadResult result;
  lib3dsc::Scene scene; // its meshes streamed into `meshes`, not kept
  Share share;          // which meshes this piece holds
  std::vector<vtkSmartPointer<vtkPolyData>> meshes; // per mesh; null where another piece's
  std::vector<vtkSmartPointer<vtkCellArray>> reversed; // per mesh, made when a mirror needs it
  vtkSmartPointer<vtkFieldData> materials; // the material table
  std::unique_ptr<lib3dsc::Placer> placer;
  std::unique_ptr<lib3dsc::KeyframerTree> tree;
  lib3dsc::CameraLightNodes cameraLightNodes; // which nodes move the cameras and lights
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
