// SPDX-License-Identifier: BSD-3-Clause
// What the two VTK harnesses report about their meshes, summed the same way.
#ifndef BENCH_VTK_TOTALS_HPP
#define BENCH_VTK_TOTALS_HPP

#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cfloat>
#include <cstdio>

struct BenchTotals
{
  unsigned long long meshes = 0, points = 0, cells = 0, tcoords = 0, normals = 0, kib = 0;
  double lo[3] = { DBL_MAX, DBL_MAX, DBL_MAX }, hi[3] = { -DBL_MAX, -DBL_MAX, -DBL_MAX };

  void Add(vtkPolyData* pd)
  {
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

  // One JSON object; cells_key names what a cell is ("faces", or "cells" for strips).
  void Print(const char* cells_key, unsigned long long data_kib) const
  {
    std::printf("{\"meshes\": %llu, \"points\": %llu, \"%s\": %llu, \"tcoords\": %llu, \"normals\": %llu, "
                "\"data_kib\": %llu, \"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]}\n",
      meshes, points, cells_key, cells, tcoords, normals, data_kib, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  }
};

// The usual "usage: NAME FILE" check; false when the arguments are wrong.
inline bool BenchArgs(int argc, const char* name)
{
  if (argc == 2)
    return true;
  std::fprintf(stderr, "usage: %s FILE\n", name);
  return false;
}

#endif
