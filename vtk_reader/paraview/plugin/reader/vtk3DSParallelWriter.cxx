// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSParallelWriter.h"

#include "vtk3DSWriterGather.h"

#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkGroupDataSetsFilter.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <vector>

vtkStandardNewMacro(vtk3DSParallelWriter);

vtk3DSParallelWriter::vtk3DSParallelWriter()
{
  // Rank 0 receives partitioned datasets; their partitions, in rank order, become
  // one partitioned dataset again (vtk3DSWriter: one object per partition).
  vtkNew<vtkGroupDataSetsFilter> group;
  group->SetOutputTypeToPartitionedDataSet();
  this->SetPostGatherHelper(group);
}

namespace
{
// One partition per non-empty dataset of input, named in field data ObjectName (a
// copy of the field data: the input is left as it is).
vtkSmartPointer<vtkPartitionedDataSet> NamedPartitions(vtkDataObject* input)
{
  auto out = vtkSmartPointer<vtkPartitionedDataSet>::New();
  std::vector<vtk3dsw::Leaf> leaves;
  if (!input || !vtk3dsw::Leaves(input, leaves))
  {
    return nullptr;
  }
  for (const vtk3dsw::Leaf& leaf : leaves)
  {
    auto* ds = vtkDataSet::SafeDownCast(leaf.data);
    if (!ds || ds->GetNumberOfPoints() == 0)
    {
      continue;
    }
    vtkSmartPointer<vtkDataSet> copy;
    copy.TakeReference(ds->NewInstance());
    copy->ShallowCopy(ds);
    if (!leaf.name.empty())
    {
      vtkNew<vtkFieldData> fields;
      fields->ShallowCopy(ds->GetFieldData());
      vtkNew<vtkStringArray> name;
      name->SetName("ObjectName");
      name->InsertNextValue(leaf.name);
      fields->AddArray(name);
      copy->SetFieldData(fields);
    }
    out->SetPartition(out->GetNumberOfPartitions(), copy);
  }
  return out;
}
}

int vtk3DSParallelWriter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkSmartPointer<vtkPartitionedDataSet> named = NamedPartitions(input);
  if (!named)
  {
    vtkErrorMacro("cannot write a " << (input ? input->GetClassName() : "null input")
                                    << " as .3ds");
    return 0;
  }
  // The superclass reads only the data object of its input: hand it the regrouped one
  // through an information vector of our own, never touching the upstream output.
  vtkNew<vtkInformation> info;
  info->Set(vtkDataObject::DATA_OBJECT(), named);
  vtkNew<vtkInformationVector> regrouped;
  regrouped->Append(info);
  vtkInformationVector* inputs[1] = { regrouped };
  return this->Superclass::RequestData(request, inputs, outputVector);
}

void vtk3DSParallelWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
