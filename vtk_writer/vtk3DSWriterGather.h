// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: the input's polydata as 3DS objects and materials,
// named by the rules of vtk3DSWriterNames (internal, not installed).
#ifndef vtk3DSWriterGather_h
#define vtk3DSWriterGather_h

#include "vtk3DSLeaves.h" // vtk_common: the input's datasets
#include "vtk3DSWriterScene.h"

#include <string>

class vtkDataObject;

namespace vtk3dsw
{

struct GatherOptions
{
  bool longNames = false;
  std::string colorArray; // empty: the active cell scalars
};

// Fills out from input (polydata, partitioned dataset, collection or
// multiblock), its Leaves in order.  false with error set when the input cannot be written.
bool Gather(vtkDataObject* input, const GatherOptions& options, OutScene& out, std::string& error);

} // namespace vtk3dsw

#endif
