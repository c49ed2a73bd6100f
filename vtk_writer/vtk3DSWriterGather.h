// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: the input's polydata, materials, lights and cameras
// gathered into a lib3dsc::Scene for the scene layer's write_scene, named by
// the scene layer's rules (lib3dsc/names.hpp) (internal, not installed).
#ifndef vtk3DSWriterGather_h
#define vtk3DSWriterGather_h

#include "vtk3DSLeaves.h" // vtk_common: the input's datasets

#include "lib3dsc/scene.hpp"

#include <cstddef>
#include <string>
#include <vector>

class vtkDataObject;

namespace vtk3dsw
{

// LongNames: the longest name lib3ds 1.3 keeps (64-byte buffers), past 3D Studio's limits.
constexpr size_t LongNameLimit = 63;

struct GatherOptions
{
  bool longNames = false;
  bool dosTextureNames = false; // map names written in 8.3 form: no warning about them
  std::string colorArray;       // empty: the active cell scalars
};

// Fills out (reset first) from input (polydata, partitioned dataset, collection or
// multiblock), its Leaves in order, and the input's field data lights and cameras;
// what the write should report in warnings.  false with error set when the input
// cannot be written.
bool Gather(vtkDataObject* input, const GatherOptions& options, lib3dsc::Scene& out,
  std::vector<std::string>& warnings, std::string& error);

} // namespace vtk3dsw

#endif
