// SPDX-License-Identifier: BSD-3-Clause
// The datasets of a writer's input in writing order, with the names their
// containers give them: what vtk3DSWriter gathers and what the ParaView
// plugin's parallel writer regroups before gathering (internal, not installed).
#ifndef vtk3DSLeaves_h
#define vtk3DSLeaves_h

#include <string>
#include <vector>

class vtkDataObject;

namespace vtk3dsw
{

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

// The input's datasets in writing order with their container names (polydata,
// partitioned dataset, collection or multiblock); false for an input of another type.
bool Leaves(vtkDataObject* input, std::vector<Leaf>& leaves);

} // namespace vtk3dsw

#endif
