// SPDX-License-Identifier: BSD-3-Clause
// The reader's slab memory for large arrays (vtk3DSArrayMemory.h): what it
// declines, arrays that are aligned, disjoint and keep their values, a slab
// unmapped (by /proc/self/maps) exactly when its last array and its
// allocator are gone, an array VTK grows out of its slab, and two threads
// cutting one allocator at once.
#include "vtk3DSArrayMemory.h"
#include "vtk3DSArrays.h"

#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace
{
using vtk3ds::ArrayMemory;

uintptr_t SlabOf(const void* p)
{
  return reinterpret_cast<uintptr_t>(p) & ~uintptr_t(ArrayMemory::SlabBytes - 1);
}

// Whether a mapping of the process (/proc/self/maps) holds the address.
bool Mapped(uintptr_t slab)
{
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
  {
    unsigned long long from = 0, to = 0;
    if (std::sscanf(line.c_str(), "%llx-%llx", &from, &to) == 2 && from <= slab && slab < to)
    {
      return true;
    }
  }
  return false;
}

// Fills a with a pattern of its own and says whether it still holds it.
void Fill(vtkFloatArray* a, float seed)
{
  float* v = a->GetPointer(0);
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    v[i] = seed + float(i % 1000);
  }
}
bool Holds(vtkFloatArray* a, float seed)
{
  const float* v = a->GetPointer(0);
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    if (v[i] != seed + float(i % 1000))
    {
      return false;
    }
  }
  return true;
}

void CheckDeclined()
{
  ArrayMemory memory;
  t3::check(memory.Allocate(ArrayMemory::SmallestArray - 1) == nullptr, "a small request goes to malloc");
  t3::check(memory.Allocate(ArrayMemory::SlabBytes) == nullptr, "a request of a whole slab is declined");
  void* p = memory.Allocate(ArrayMemory::SmallestArray);
  t3::check(p != nullptr, "a request of the smallest size is served");
  ArrayMemory::Release(p);
  ArrayMemory::Release(nullptr); // ignored
  // NewArray falls back to VTK's allocation for what the memory declines
  auto small = vtk3ds::NewArray<vtkFloatArray>("small", 3, 10, &memory);
  t3::check_eq(small->GetNumberOfTuples(), vtkIdType(10), "a declined array still has its tuples");
}

void CheckSlabs()
{
  const vtkIdType tuples = 100000; // 1.2 MB each: 27 to a slab
  std::vector<vtkSmartPointer<vtkFloatArray>> arrays;
  std::set<uintptr_t> slabs;
  auto memory = std::unique_ptr<ArrayMemory>(new ArrayMemory);
  for (int i = 0; i < 100; ++i)
  {
    arrays.push_back(vtk3ds::NewArray<vtkFloatArray>("Points", 3, tuples, memory.get()));
    Fill(arrays.back(), float(i) * 1000.0f);
    slabs.insert(SlabOf(arrays.back()->GetPointer(0)));
  }
  bool aligned = true, disjoint = true, intact = true;
  std::vector<std::pair<uintptr_t, uintptr_t>> spans;
  for (size_t i = 0; i < arrays.size(); ++i)
  {
    const uintptr_t at = reinterpret_cast<uintptr_t>(arrays[i]->GetPointer(0));
    aligned = aligned && at % 64 == 0;
    spans.emplace_back(at, at + uintptr_t(arrays[i]->GetNumberOfValues()) * sizeof(float));
    intact = intact && Holds(arrays[i], float(i) * 1000.0f);
  }
  std::sort(spans.begin(), spans.end());
  for (size_t i = 1; i < spans.size(); ++i)
  {
    disjoint = disjoint && spans[i - 1].second <= spans[i].first;
  }
  t3::check(aligned, "every array is 64-byte aligned");
  t3::check(disjoint, "no two arrays overlap");
  t3::check(intact, "every array keeps its values");
  t3::check_eq(slabs.size(), size_t(4), "100 arrays of 1.2 MB take 4 slabs of 32 MiB");
  for (uintptr_t s : slabs)
  {
    t3::check(Mapped(s), "a slab with arrays is mapped");
  }

  // The first array alone keeps its slab; the others go with theirs.
  vtkSmartPointer<vtkFloatArray> kept = arrays[0];
  const uintptr_t keptSlab = SlabOf(kept->GetPointer(0));
  const uintptr_t lastSlab = SlabOf(arrays.back()->GetPointer(0));
  arrays.clear();
  size_t unmapped = 0;
  for (uintptr_t s : slabs)
  {
    unmapped += Mapped(s) ? 0 : 1;
  }
  t3::check_eq(unmapped, size_t(2), "with its arrays gone a full slab is unmapped (two of four)");
  t3::check(Mapped(lastSlab), "the slab being cut stays while its allocator lives");
  memory.reset();
  t3::check(!Mapped(lastSlab), "and goes with the allocator");
  t3::check(Mapped(keptSlab) && Holds(kept, 0.0f), "a kept array keeps its slab and its values");

  // VTK grows the array out of the slab (malloc, values copied), then frees it to the slab.
  const vtkIdType values = kept->GetNumberOfValues();
  kept->InsertNextValue(-1.0f);
  t3::check(SlabOf(kept->GetPointer(0)) != keptSlab, "a grown array leaves its slab");
  kept->SetNumberOfValues(values);
  t3::check(Holds(kept, 0.0f), "a grown array keeps its values");
  t3::check(!Mapped(keptSlab), "its slab is unmapped once it has left");
}

void CheckThreads()
{
  ArrayMemory memory;
  std::vector<vtkSmartPointer<vtkIntArray>> made[2];
  auto cut = [&](int t) {
    for (int i = 0; i < 150; ++i)
    {
      auto a = vtk3ds::NewArray<vtkIntArray>("MaterialIndex", 1, 20000 + i, &memory);
      std::fill(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues(), t * 1000 + i);
      made[t].push_back(a);
    }
  };
  std::thread other(cut, 1);
  cut(0);
  other.join();
  bool intact = true;
  std::vector<std::pair<uintptr_t, uintptr_t>> spans;
  for (int t = 0; t < 2; ++t)
  {
    for (size_t i = 0; i < made[t].size(); ++i)
    {
      const int* v = made[t][i]->GetPointer(0);
      const vtkIdType n = made[t][i]->GetNumberOfValues();
      intact = intact && n == vtkIdType(20000 + i) &&
        std::all_of(v, v + n, [&](int x) { return x == t * 1000 + int(i); });
      spans.emplace_back(reinterpret_cast<uintptr_t>(v), reinterpret_cast<uintptr_t>(v + n));
    }
  }
  std::sort(spans.begin(), spans.end());
  bool disjoint = true;
  for (size_t i = 1; i < spans.size(); ++i)
  {
    disjoint = disjoint && spans[i - 1].second <= spans[i].first;
  }
  t3::check(intact, "two threads' 300 arrays keep their values");
  t3::check(disjoint, "two threads' arrays do not overlap");
}
} // namespace

int main()
{
  CheckDeclined();
  CheckSlabs();
  CheckThreads();
  return tk_finish("test_array_memory");
}
