// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSParallelWriter.h"

#include "vtk3DSArrayNames.h" // vtk_common: the reader's light and camera arrays
#include "vtk3DSLeaves.h"     // vtk_common: the input's datasets in writing order

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace
{
// Field data of each regrouped partition: its place in the input (Leaf::block, ::partition),
// the same on every rank (a distributed reader's ranks hold the same blocks, most empty).
const char* const LeafPlaceArray = "lib3dscLeafPlace";

using Place = std::pair<vtkIdType, vtkIdType>;

Place LeafPlace(vtkDataObject* data)
{
  auto* a = vtkIdTypeArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(LeafPlaceArray));
  return a && a->GetNumberOfValues() == 2 ? Place(a->GetValue(0), a->GetValue(1)) : Place(-1, -1);
}

// The collection's lights and cameras (vtk3DSReader's field data arrays) from one field data
// to another (its own copies), appended to those it holds already.
void AppendCamerasAndLights(vtkFieldData* from, vtkFieldData* to)
{
  for (const char* name : vtk3ds::names::CameraAndLightArrays)
  {
    vtkAbstractArray* a = from ? from->GetAbstractArray(name) : nullptr;
    if (!a)
    {
      continue;
    }
    if (vtkAbstractArray* held = to->GetAbstractArray(name))
    {
      held->InsertTuples(held->GetNumberOfTuples(), a->GetNumberOfTuples(), 0, a);
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> copy;
    copy.TakeReference(a->NewInstance());
    copy->DeepCopy(a);
    to->AddArray(copy);
  }
}
}

// Rank 0's post-gather step: the gathered partitions (one input connection each) as one
// partitioned dataset in the input's order, so the file lists the objects as a serial save.
class vtk3DSLeafOrder : public vtkPartitionedDataSetAlgorithm
{
public:
  static vtk3DSLeafOrder* New();
  vtkTypeMacro(vtk3DSLeafOrder, vtkPartitionedDataSetAlgorithm);

protected:
  int FillInputPortInformation(int, vtkInformation* info) override
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    return 1;
  }

  int RequestData(vtkInformation*, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    std::vector<std::pair<Place, vtkDataObject*>> parts;
    for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
    {
      vtkDataObject* part = vtkDataObject::GetData(inputVector[0], i);
      parts.emplace_back(LeafPlace(part), part);
    }
    std::stable_sort(parts.begin(), parts.end(),
      [](const std::pair<Place, vtkDataObject*>& a, const std::pair<Place, vtkDataObject*>& b)
      { return a.first < b.first; });
    auto* output = vtkPartitionedDataSet::GetData(outputVector, 0);
    for (const char* name : vtk3ds::names::CameraAndLightArrays)
    {
      output->GetFieldData()->RemoveArray(name);
    }
    for (const auto& part : parts)
    {
      output->SetPartition(output->GetNumberOfPartitions(), part.second);
      // Each rank's first partition carries that rank's lights and cameras.
      AppendCamerasAndLights(part.second->GetFieldData(), output->GetFieldData());
    }
    return 1;
  }
};
vtkStandardNewMacro(vtk3DSLeafOrder);

vtkStandardNewMacro(vtk3DSParallelWriter);

vtk3DSParallelWriter::vtk3DSParallelWriter()
{
  vtkNew<vtk3DSLeafOrder> order;
  this->SetPostGatherHelper(order);
}

namespace
{
// One partition per non-empty dataset of input, named in field data ObjectName and
// placed in LeafPlaceArray (a copy of the field data: the input is left as it is).  The
// first also carries the input's lights and cameras (a parallel read's: this rank's share),
// which the gathering to rank 0 would lose on the input itself; each one without a material
// table of its own carries the input's (the reader's with MaterialTableInPartitions off).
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
    vtkNew<vtkFieldData> fields;
    fields->ShallowCopy(ds->GetFieldData());
    if (!leaf.name.empty())
    {
      vtkNew<vtkStringArray> name;
      name->SetName("ObjectName");
      name->InsertNextValue(leaf.name);
      fields->AddArray(name);
    }
    vtkFieldData* inputFields = input->GetFieldData();
    if (!fields->GetAbstractArray(vtk3ds::names::MaterialNames) && inputFields &&
      inputFields->GetAbstractArray(vtk3ds::names::MaterialNames))
    {
      for (const char* name : vtk3ds::names::MaterialTableArrays)
      {
        if (vtkAbstractArray* a = inputFields->GetAbstractArray(name))
        {
          fields->AddArray(a); // shared, never changed
        }
      }
    }
    vtkNew<vtkIdTypeArray> place;
    place->SetName(LeafPlaceArray);
    place->InsertNextValue(vtkIdType(leaf.block));
    place->InsertNextValue(vtkIdType(leaf.partition));
    fields->AddArray(place);
    for (const char* carried : vtk3ds::names::CameraAndLightArrays)
    {
      // the input's own (shared, never changed), on the first partition only
      fields->RemoveArray(carried);
      vtkAbstractArray* a = input->GetFieldData()->GetAbstractArray(carried);
      if (a && out->GetNumberOfPartitions() == 0)
      {
        fields->AddArray(a);
      }
    }
    copy->SetFieldData(fields);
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
