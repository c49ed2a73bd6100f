// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: the input's polydata as 3DS objects and materials,
// named by the rules of vtk3DSWriterNames (internal, not installed).
#ifndef vtk3DSWriterGather_h
#define vtk3DSWriterGather_h

#include "vtk3DSWriterScene.h"

#include <string>
#include <vector>

class vtkDataObject;

namespace vtk3dsw
{

struct GatherOptions
{
  bool longNames = false;
  std::string colorArray; // empty: the active cell scalars
};

// A dataset to write and the name its container gives it (the assembly node's
// label, else the block's NAME; may be empty: then field data ObjectName).
struct Leaf
{
  vtkDataObject* data;
  std::string name;
  // Where it sits in the input: the collection's dataset (the multiblock's leaf, in
  // order) and its partition; the same on every rank of a distributed input.
  unsigned block = 0;
  unsigned partition = 0;
};

// The input's datasets in writing order with their container names; false
// for an input of another type.  Gather writes these; the ParaView plugin's
// parallel writer regroups them, named, before gathering them to one rank.
bool Leaves(vtkDataObject* input, std::vector<Leaf>& leaves);

// Fills out from input (polydata, partitioned dataset, collection or
// multiblock).  false with error set when the input cannot be written.
bool Gather(vtkDataObject* input, const GatherOptions& options, OutScene& out, std::string& error);

} // namespace vtk3dsw

#endif
