// SPDX-License-Identifier: BSD-3-Clause
// vtk_common, what the VTK adapters share: its vtkSMPTools loops on every core (internal, not
// installed).
//
// The reader's loops (placing points and normals, filling range caches,
// material colours) go through vtkSMPTools.  Debian's VTK 9.1 runs them on
// TBB; Debian's ParaView 5.11 builds its VTK with the Sequential backend as
// the default, so in ParaView they would run on one core while the reader's
// own read threads use them all.  Within an update the reader runs them
// under STDThread instead, with as many threads as NumberOfThreads allows: a
// local scope (vtkSMPTools::LocalScope) on the pipeline's thread, restored
// when the update ends.  Other backends are left as they are.
#ifndef vtk3DSParallel_h
#define vtk3DSParallel_h

#include "vtkSMP.h"
#include "vtkSMPTools.h"

#include <cstddef>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace vtk3ds
{

// Calls update() (on the pipeline's thread; not from several threads at
// once).  threads: vtk3DSReader::NumberOfThreads (0: one per core).
template <class F>
void OnEveryCore(int threads, F&& update)
{
#if VTK_SMP_ENABLE_STDTHREAD
  const char* backend = vtkSMPTools::GetBackend();
  if (backend && std::strcmp(backend, "Sequential") == 0 && threads != 1)
  {
    const int n = threads > 0 ? threads : int(std::thread::hardware_concurrency());
    vtkSMPTools::LocalScope(vtkSMPTools::Config(n > 0 ? n : 1, std::string("STDThread"), false), update);
    return;
  }
#endif
  (void)threads;
  update();
}

// Items of very different sizes (an output's arrays, its meshes): one of
// BigItem values or more runs alone, big(i) splitting it over the threads;
// the others go whole, whole(i), an item per task in one vtkSMPTools loop,
// because on ParaView's STDThread backend starting a loop costs more than a
// small item's work.  parallel false: every item by whole(i), in order.
constexpr vtkIdType BigItem = vtkIdType(1) << 20;

template <class Size, class Big, class Whole>
void ForEachBySize(size_t count, bool parallel, Size size, Big big, Whole whole)
{
  std::vector<size_t> small;
  for (size_t i = 0; i < count; ++i)
  {
    if (parallel && size(i) >= BigItem)
    {
      big(i);
    }
    else
    {
      small.push_back(i);
    }
  }
  auto run = [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType k = first; k < last; ++k)
    {
      whole(small[size_t(k)]);
    }
  };
  if (parallel && small.size() > 1)
  {
    vtkSMPTools::For(0, vtkIdType(small.size()), 1, run);
  }
  else
  {
    run(0, vtkIdType(small.size()));
  }
}

} // namespace vtk3ds

#endif
