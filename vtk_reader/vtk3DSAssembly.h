// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: the vtkDataAssembly of the collection, mirroring
// the keyframer's node tree (internal, not installed).
#ifndef vtk3DSAssembly_h
#define vtk3DSAssembly_h

#include "vtkDataAssembly.h"

#include <lib3dsc/scene.hpp>

#include <string>
#include <vector>

namespace vtk3ds
{

// The assembly: the keyframer's node tree, node i holding the partitions
// byNode[i]; partitions no node holds (and every partition of a file without
// a keyframer) get one node each under the root, labelled by labels[p].
void BuildAssembly(vtkDataAssembly* assembly, const lib3dsc::Scene& scene,
  const std::vector<std::string>& labels, const std::vector<std::vector<unsigned>>& byNode);

// As stored: each object node holds the meshes of its name.
std::vector<std::vector<unsigned>> MeshesByNode(
  const lib3dsc::Scene& scene, const std::vector<std::string>& meshNames);

} // namespace vtk3ds

#endif
