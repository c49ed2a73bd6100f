// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSLeaves.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataAssembly.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <map>

namespace vtk3dsw
{

namespace
{

std::string MetaName(vtkInformation* meta)
{
  return meta && meta->Has(vtkCompositeDataSet::NAME()) ? meta->Get(vtkCompositeDataSet::NAME())
                                                        : std::string();
}

// Dataset index -> the label of the assembly node that holds it (vtk3DSReader's
// "label" attribute, else the node's name).
std::map<unsigned, std::string> AssemblyNames(vtkDataAssembly* assembly)
{
  std::map<unsigned, std::string> names;
  if (!assembly)
  {
    return names;
  }
  for (int node : assembly->GetChildNodes(vtkDataAssembly::GetRootNode(), true))
  {
    const char* label = assembly->GetAttributeOrDefault(node, "label", nullptr);
    const std::string name = label ? label : assembly->GetNodeName(node);
    for (unsigned index : assembly->GetDataSetIndices(node, false))
    {
      names.emplace(index, name);
    }
  }
  return names;
}

void AddPartitions(
  vtkPartitionedDataSet* pds, const std::string& name, unsigned block, std::vector<Leaf>& leaves)
{
  for (unsigned j = 0; pds && j < pds->GetNumberOfPartitions(); ++j)
  {
    if (vtkDataObject* part = pds->GetPartitionAsDataObject(j))
    {
      const std::string own = pds->HasMetaData(j) ? MetaName(pds->GetMetaData(j)) : std::string();
      leaves.push_back({ part, name.empty() ? own : name, block, j });
    }
  }
}

} // namespace

bool Leaves(vtkDataObject* input, std::vector<Leaf>& leaves)
{
  if (vtkPolyData::SafeDownCast(input))
  {
    leaves.push_back({ input, std::string() });
  }
  else if (auto* pdc = vtkPartitionedDataSetCollection::SafeDownCast(input))
  {
    const std::map<unsigned, std::string> fromAssembly = AssemblyNames(pdc->GetDataAssembly());
    for (unsigned i = 0; i < pdc->GetNumberOfPartitionedDataSets(); ++i)
    {
      auto it = fromAssembly.find(i);
      std::string name = it != fromAssembly.end() ? it->second : std::string();
      if (name.empty() && pdc->HasMetaData(i))
      {
        name = MetaName(pdc->GetMetaData(i));
      }
      AddPartitions(pdc->GetPartitionedDataSet(i), name, i, leaves);
    }
  }
  else if (auto* pds = vtkPartitionedDataSet::SafeDownCast(input))
  {
    AddPartitions(pds, std::string(), 0, leaves);
  }
  else if (auto* mb = vtkMultiBlockDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(mb->NewTreeIterator());
    it->VisitOnlyLeavesOn();
    it->TraverseSubTreeOn();
    unsigned block = 0;
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      leaves.push_back({ it->GetCurrentDataObject(),
        it->HasCurrentMetaData() ? MetaName(it->GetCurrentMetaData()) : std::string(), block++,
        0 });
    }
  }
  else
  {
    return false;
  }
  return true;
}

} // namespace vtk3dsw
