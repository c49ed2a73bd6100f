// SPDX-License-Identifier: BSD-3-Clause
// bench_vtk_reader FILE: vtk3DSReader to a complete collection (smoothing-group
// normals and TCoords on), then prints counts, bounds and the output's size.
#include "vtk3DSReader.h"

#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"

#include "bench_vtk_totals.hpp"

int main(int argc, char** argv)
{
  if (!BenchArgs(argc, "bench_vtk_reader"))
    return 2;
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(argv[1]);
  reader->ComputeNormalsOn();
  reader->Update();
  if (reader->GetErrorCode() != 0)
    return 1;
  vtkPartitionedDataSetCollection* out = reader->GetOutput();
  BenchTotals t;
  for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
    if (auto* pd = vtkPolyData::SafeDownCast(out->GetPartitionedDataSet(i)->GetPartition(0)))
      t.Add(pd);
  // The collection's size: every partition's arrays and the field data.
  t.Print("faces", out->GetActualMemorySize());
  return 0;
}
