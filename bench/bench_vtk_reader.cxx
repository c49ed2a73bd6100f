// SPDX-License-Identifier: BSD-3-Clause
// bench_vtk_reader [--as-stored] [--paraview] [--threads N] [--steps N] FILE: vtk3DSReader to a
// complete collection (smoothing-group normals and TCoords on), then prints counts,
// bounds and the output's size.  --as-stored reads the file's vertices (as
// VTK's importer does); the default places by the keyframer.  --steps N makes the
// first update ask for the segment start, as ParaView's does (a time step: the reader
// keeps the file), then asks for N new time steps (fractional frames across the segment) and adds
// the first update's and the median step's wall and user time, and how often
// the file was read.  --paraview also turns on what the ParaView plugin turns on
// (MaterialColors, ResolveTextures) and off what it turns off (MaterialTableInPartitions):
// the reader as ParaView runs it.
#include "vtk3DSReader.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "bench_vtk_totals.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/resource.h>
#include <vector>

namespace
{

struct Clock
{
  double wall_ms = 0, user_ms = 0;
  static Clock Now()
  {
    rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    Clock c;
    c.wall_ms = std::chrono::duration<double, std::milli>(
      std::chrono::steady_clock::now().time_since_epoch()).count();
    c.user_ms = double(ru.ru_utime.tv_sec) * 1e3 + double(ru.ru_utime.tv_usec) / 1e3;
    return c;
  }
  Clock operator-(const Clock& o) const { return { wall_ms - o.wall_ms, user_ms - o.user_ms }; }
};

double Median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

} // namespace

int main(int argc, char** argv)
{
  bool asStored = false, paraview = false;
  int steps = 0, threads = 0; // threads: NumberOfThreads (0: the reader's default)
  const char* file = nullptr;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--as-stored") == 0)
      asStored = true;
    else if (std::strcmp(argv[i], "--paraview") == 0)
      paraview = true;
    else if (std::strcmp(argv[i], "--steps") == 0 && i + 1 < argc)
      steps = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!file && argv[i][0] != '-')
      file = argv[i];
    else
      file = nullptr, i = argc;
  }
  if (!file || steps < 0)
  {
    std::fprintf(stderr, "usage: bench_vtk_reader [--as-stored] [--paraview] [--threads N] [--steps N] FILE\n");
    return 2;
  }
  vtkNew<vtk3DSReader> reader;
  reader->SetFileName(file);
  reader->ComputeNormalsOn();
  reader->SetNumberOfThreads(threads);
  if (asStored)
    reader->SetPlacementToAsStored();
  if (paraview)
  {
    reader->MaterialColorsOn();
    reader->ResolveTexturesOn();
    reader->MaterialTableInPartitionsOff();
  }
  // With --steps the first update asks for the segment start, as ParaView's
  // does, so the reader keeps the file for the steps; without, a script's
  // Update(), which keeps nothing.
  const Clock start = Clock::Now();
  if (steps > 0)
  {
    reader->UpdateInformation();
    const double* range = reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    reader->UpdateTimeStep(range ? range[0] : 0.0);
  }
  else
  {
    reader->Update();
  }
  const Clock first = Clock::Now() - start;
  if (reader->GetErrorCode() != 0)
    return 1;

  std::vector<double> stepWall, stepUser;
  if (steps > 0)
  {
    vtkInformation* info = reader->GetOutputInformation(0);
    const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    const double t0 = range ? range[0] : 0, t1 = range ? range[1] : 0;
    for (int s = 1; s <= steps; ++s)
    {
      const Clock before = Clock::Now();
      reader->UpdateTimeStep(t0 + (t1 - t0) * (s - 0.5) / steps);
      const Clock took = Clock::Now() - before;
      stepWall.push_back(took.wall_ms);
      stepUser.push_back(took.user_ms);
    }
  }

  vtkPartitionedDataSetCollection* out = reader->GetOutput();
  BenchTotals t;
  for (unsigned i = 0; i < out->GetNumberOfPartitionedDataSets(); ++i)
    if (auto* pd = vtkPolyData::SafeDownCast(out->GetPartitionedDataSet(i)->GetPartition(0)))
      t.Add(pd);
  if (steps > 0)
  {
    rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    std::printf("{\"placement\": \"%s\", \"first_ms\": %.1f, \"first_user_ms\": %.1f, \"steps\": %d, "
                "\"step_ms\": %.1f, \"step_user_ms\": %.1f, \"file_reads\": %d, \"peak_rss_kib\": %ld, "
                "\"data_kib\": %llu}\n",
      asStored ? "as-stored" : "keyframer", first.wall_ms, first.user_ms, steps, Median(stepWall),
      Median(stepUser), reader->GetNumberOfFileReads(), long(ru.ru_maxrss),
      static_cast<unsigned long long>(out->GetActualMemorySize()));
    return 0;
  }
  // The collection's size: every partition's arrays and the field data.
  t.Print("faces", out->GetActualMemorySize());
  return 0;
}
