// SPDX-License-Identifier: BSD-3-Clause
// bench_vtk_importer FILE: VTK's own vtk3DSImporter (normals on, as the
// reader's are), Read() and then every actor's mapper updated: the pipeline
// that runs before a first render.  Prints counts, bounds and the data's size.
#include "vtk3DSImporter.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkRenderer.h"

#include "bench_vtk_totals.hpp"

int main(int argc, char** argv)
{
  if (!BenchArgs(argc, "bench_vtk_importer"))
    return 2;
  vtkNew<vtk3DSImporter> importer;
  importer->SetFileName(argv[1]);
  importer->ComputeNormalsOn();
  importer->Read();
  vtkRenderer* renderer = importer->GetRenderer();
  if (!renderer)
    return 1;
  vtkActorCollection* actors = renderer->GetActors();
  BenchTotals t;
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    vtkMapper* mapper = actor->GetMapper();
    if (!mapper)
      continue;
    mapper->Update();
    if (auto* pd = vtkPolyData::SafeDownCast(mapper->GetInput()))
      t.Add(pd);
  }
  // The mapper input is the importer's stripper output: cells are triangle strips.
  t.Print("cells", t.kib);
  return 0;
}
