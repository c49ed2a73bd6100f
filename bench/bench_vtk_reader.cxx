// SPDX-License-Identifier: BSD-3-Clause
// bench_vtk_reader FILE: vtk3DSReader to a complete collection (smoothing-group
// normals and TCoords on), then prints counts, bounds and the output's size.
#include "vtk3DSReader.h"

#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cfloat>
#include <cstdio>

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: bench_vtk_reader FILE\n");
    return 2;
  }
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(argv[1]);
  reader->ComputeNormalsOn();
  reader->Update();
  if (reader->GetErrorCode() != 0)
    return 1;
  vtkPartitionedDataSetCollection* out = reader->GetOutput();
  unsigned long long points = 0, faces = 0, tcoords = 0, normals = 0;
  double lo[3] = { DBL_MAX, DBL_MAX, DBL_MAX }, hi[3] = { -DBL_MAX, -DBL_MAX, -DBL_MAX };
  for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
  {
    auto* pd = vtkPolyData::SafeDownCast(out->GetPartitionedDataSet(i)->GetPartition(0));
    if (!pd)
      continue;
    points += pd->GetNumberOfPoints();
    faces += pd->GetNumberOfCells();
    tcoords += pd->GetPointData()->GetTCoords() ? pd->GetNumberOfPoints() : 0;
    normals += pd->GetPointData()->GetNormals() ? pd->GetNumberOfPoints() : 0;
    double b[6];
    pd->GetBounds(b);
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], b[2 * k]);
      hi[k] = std::max(hi[k], b[2 * k + 1]);
    }
  }
  // GetActualMemorySize: KiB of every array of every partition, field data included.
  std::printf("{\"meshes\": %u, \"points\": %llu, \"faces\": %llu, \"tcoords\": %llu, \"normals\": %llu, "
              "\"data_kib\": %lu, \"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]}\n",
    out->GetNumberOfPartitionedDataSets(), points, faces, tcoords, normals, out->GetActualMemorySize(),
    lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  return 0;
}
