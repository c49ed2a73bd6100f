// SPDX-License-Identifier: BSD-3-Clause
// vtk_common, what the VTK adapters share: memory for a read's large output arrays (internal,
// not installed).
//
// A 400 MB file makes about 700 MB of arrays of a megabyte or so each.
// Taken from malloc, each array is paged in 4 KiB at a time: 170 thousand
// page faults, a third of the read's time.  Here arrays are cut from 32 MiB
// slabs that ask for transparent huge pages (2 MiB), so the same output
// costs a few hundred faults.  A slab goes back to the system when its last
// array is freed.  Where huge pages are off, the slabs still work with small
// pages; where mmap is not available, Allocate returns nullptr and the caller
// uses VTK's own allocation.
#ifndef vtk3DSArrayMemory_h
#define vtk3DSArrayMemory_h

#include <cstddef>
#include <mutex>

namespace vtk3ds
{

class ArrayMemory
{
public:
  // Slabs are this big and aligned to it; requests below SmallestArray or
  // above a slab (less its header) are declined.
  static constexpr size_t SlabBytes = size_t(32) << 20;
  static constexpr size_t SmallestArray = size_t(64) << 10;

  ArrayMemory() = default;
  ~ArrayMemory(); // arrays already handed out stay valid
  ArrayMemory(const ArrayMemory&) = delete;
  ArrayMemory& operator=(const ArrayMemory&) = delete;

  // bytes of fresh memory (64-byte aligned) to be freed by Release, or
  // nullptr for a request too small to be worth it, larger than a slab, or
  // when no slab can be mapped.  Safe from several threads at once.
  void* Allocate(size_t bytes);

  // Frees what Allocate gave (nullptr is ignored): a vtkFreeingFunction,
  // for vtkAOSDataArrayTemplate::SetArrayFreeFunction.
  static void Release(void* p);

private:
  std::mutex Lock;
  unsigned char* Slab = nullptr; // the slab being cut; this holds one reference on it
};

} // namespace vtk3ds

#endif
