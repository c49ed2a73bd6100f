// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: the partitions of Keyframer placement, placed from
// the cached meshes or while the file streams (internal, not installed).
#ifndef vtk3DSPlacement_h
#define vtk3DSPlacement_h

#include "vtk3DSMesh.h"
#include "vtk3DSSceneCache.h"

#include <string>
#include <vector>

namespace vtk3ds
{

// One partition per drawn instance (null where hidden or kept on another
// piece), its name, and each keyframer node's partitions.
struct Partitions
{
  std::vector<vtkSmartPointer<vtkPolyData>> parts;
  std::vector<std::string> names;
  std::vector<std::vector<unsigned>> byNode;
};

// The partitions of `at` (c.placer's placement), each drawing on the piece
// that holds its mesh (c.share).  Points and normals of a moved instance are placed in
// parallel, into the last update's arrays when nothing but c holds them (so
// the caller releases its last output first); instances share their mesh's
// cells and cell data.  A file without keyframer nodes gives its meshes as
// stored.
void PlacePartitions(SceneCache& c, const lib3dsc::Placement& at, int piece, int pieces, Partitions& out);

// The partitions of `at` placed while the file streams, for a read that
// keeps nothing for later time steps: each mesh is converted and placed for
// its drawings as it comes (OnMesh, from ReadOptions::on_mesh), the last
// drawing that moves it placed into the mesh's own arrays, so that placed
// geometry is written once and no stored copy outlives its mesh.  The
// partitions are those PlacePartitions gives from a cache of the same read,
// value for value.  stored: the file has no keyframer nodes (its meshes as
// stored, as AsStored gives them).
class StreamedPlacement
{
public:
  StreamedPlacement(const lib3dsc::Placement& at, bool withNormals, bool stored);
  // m's partitions.  Safe from several threads at once for different meshes.
  void OnMesh(const lib3dsc::Mesh& m);
  // Forgets every partition: the read delivers every mesh again.
  void Restart();
  // The partitions, names and each node's partitions, from the finished
  // read's scene (nodes, mesh names in refs).
  void Finish(const lib3dsc::Scene& scene, const std::vector<lib3dsc::MeshRef>& refs, Partitions& out);

private:
  const lib3dsc::Placement& At;
  const bool Stored;
  MeshCollector Collect;
  std::vector<std::vector<unsigned>> DrawingsOf; // per mesh: its shown drawings
  std::vector<vtkSmartPointer<vtkPolyData>> Parts; // per drawing, null until placed
};

} // namespace vtk3ds

#endif
