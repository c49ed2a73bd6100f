// SPDX-License-Identifier: BSD-3-Clause
// bench_vtk_importer FILE: VTK's own vtk3DSImporter (normals on, as the
// reader's are), Read() and then every actor's mapper updated: the pipeline
// that runs before a first render.  Prints counts, bounds and the data's size.
#include "vtk3DSImporter.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cfloat>
#include <cstdio>

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: bench_vtk_importer FILE\n");
    return 2;
  }
  vtkNew<vtk3DSImporter> importer;
  importer->SetFileName(argv[1]);
  importer->ComputeNormalsOn();
  importer->Read();
  vtkRenderer* renderer = importer->GetRenderer();
  if (!renderer)
    return 1;
  vtkActorCollection* actors = renderer->GetActors();
  unsigned long long meshes = 0, points = 0, cells = 0, tcoords = 0, normals = 0, kib = 0;
  double lo[3] = { DBL_MAX, DBL_MAX, DBL_MAX }, hi[3] = { -DBL_MAX, -DBL_MAX, -DBL_MAX };
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    vtkMapper* mapper = actor->GetMapper();
    if (!mapper)
      continue;
    mapper->Update();
    auto* pd = vtkPolyData::SafeDownCast(mapper->GetInput());
    if (!pd)
      continue;
    ++meshes;
    points += pd->GetNumberOfPoints();
    cells += pd->GetNumberOfCells();
    tcoords += pd->GetPointData()->GetTCoords() ? pd->GetNumberOfPoints() : 0;
    normals += pd->GetPointData()->GetNormals() ? pd->GetNumberOfPoints() : 0;
    kib += pd->GetActualMemorySize();
    double b[6];
    pd->GetBounds(b);
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], b[2 * k]);
      hi[k] = std::max(hi[k], b[2 * k + 1]);
    }
  }
  // The mapper input is the importer's stripper output: cells are triangle strips.
  std::printf("{\"meshes\": %llu, \"points\": %llu, \"cells\": %llu, \"tcoords\": %llu, \"normals\": %llu, "
              "\"data_kib\": %llu, \"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]}\n",
    meshes, points, cells, tcoords, normals, kib, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  return 0;
}
