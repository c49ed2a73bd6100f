// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: the partitions of Keyframer placement, placed from
// the cached meshes (internal, not installed).
#ifndef vtk3DSPlacement_h
#define vtk3DSPlacement_h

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

} // namespace vtk3ds

#endif
