// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSArrayMemory.h"

#include <atomic>
#include <cstdint>
#include <new>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/mman.h>
#define VTK3DS_HAVE_MMAP 1
#endif

namespace vtk3ds
{

namespace
{
// Slabs are aligned to their size, so an array's slab is its address with
// the low bits cleared: Release needs no table.  Small arrays would gain
// nothing and stay with malloc.
constexpr size_t SlabBytes = ArrayMemory::SlabBytes;
constexpr size_t SmallestArray = ArrayMemory::SmallestArray;
constexpr size_t Alignment = 64;

struct SlabHeader
{
  std::atomic<size_t> refs; // the arrays cut from it, and the allocator while it cuts
  size_t used;              // bytes handed out, the header included (the allocator's lock)
};
constexpr size_t HeaderBytes = (sizeof(SlabHeader) + Alignment - 1) / Alignment * Alignment;

SlabHeader* HeaderOf(void* p)
{
  return static_cast<SlabHeader*>(
    reinterpret_cast<void*>(reinterpret_cast<uintptr_t>(p) & ~uintptr_t(SlabBytes - 1)));
}

void Unref(unsigned char* slab)
{
#ifdef VTK3DS_HAVE_MMAP
  SlabHeader* h = reinterpret_cast<SlabHeader*>(slab);
  if (h->refs.fetch_sub(1, std::memory_order_acq_rel) == 1)
  {
    h->~SlabHeader();
    munmap(slab, SlabBytes);
  }
#else
  (void)slab;
#endif
}

// A fresh slab with one reference (its allocator's), or nullptr.
unsigned char* MapSlab()
{
#ifdef VTK3DS_HAVE_MMAP
  // Twice the size, then the unaligned ends go back.
  void* p = mmap(nullptr, 2 * SlabBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED)
  {
    return nullptr;
  }
  unsigned char* raw = static_cast<unsigned char*>(p);
  const uintptr_t at = (reinterpret_cast<uintptr_t>(raw) + SlabBytes - 1) & ~uintptr_t(SlabBytes - 1);
  unsigned char* slab = raw + (at - reinterpret_cast<uintptr_t>(raw));
  if (slab > raw)
  {
    munmap(raw, size_t(slab - raw));
  }
  if (raw + 2 * SlabBytes > slab + SlabBytes)
  {
    munmap(slab + SlabBytes, size_t(raw + 2 * SlabBytes - (slab + SlabBytes)));
  }
#ifdef MADV_HUGEPAGE
  madvise(slab, SlabBytes, MADV_HUGEPAGE); // a hint: without it, small pages
#endif
  SlabHeader* h = new (slab) SlabHeader;
  h->refs.store(1, std::memory_order_relaxed);
  h->used = HeaderBytes;
  return slab;
#else
  return nullptr;
#endif
}
} // namespace

ArrayMemory::~ArrayMemory()
{
  if (this->Slab)
  {
    Unref(this->Slab);
  }
}

void* ArrayMemory::Allocate(size_t bytes)
{
  if (bytes < SmallestArray || bytes > SlabBytes - HeaderBytes)
  {
    return nullptr;
  }
  bytes = (bytes + Alignment - 1) / Alignment * Alignment;
  std::lock_guard<std::mutex> hold(this->Lock);
  SlabHeader* h = reinterpret_cast<SlabHeader*>(this->Slab);
  if (!h || h->used + bytes > SlabBytes)
  {
    unsigned char* next = MapSlab();
    if (!next)
    {
      return nullptr;
    }
    if (this->Slab)
    {
      Unref(this->Slab);
    }
    this->Slab = next;
    h = reinterpret_cast<SlabHeader*>(next);
  }
  void* p = this->Slab + h->used;
  h->used += bytes;
  h->refs.fetch_add(1, std::memory_order_relaxed);
  return p;
}

void ArrayMemory::Release(void* p)
{
  if (p)
  {
    Unref(reinterpret_cast<unsigned char*>(HeaderOf(p)));
  }
}

} // namespace vtk3ds
