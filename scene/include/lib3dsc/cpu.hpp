// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc cpu (C++17, scene layer): the one guard of the x86-64 AVX2 loops
// the scene layer and the VTK adapters carry beside their portable ones, and
// the run-time check that picks them.
//
//     #ifdef LIB3DSC_X86_AVX2
//     LIB3DSC_AVX2 size_t wide_loop(...);    // compiled for AVX2 only
//     #endif
//     if (lib3dsc::cpu_has_avx2()) k = wide_loop(...);
//
// LIB3DSC_X86_AVX2 is defined on x86-64 with GCC (not with clang, which
// defines __GNUC__ too); then <immintrin.h> is included and LIB3DSC_AVX2
// marks a function compiled for AVX2.  The wide loops use no FMA, so they give the portable code's
// results bit for bit.
//
// This header is a public, installed API, versioned with the project: it is
// extended, not broken.
#ifndef LIB3DSC_CPU_HPP
#define LIB3DSC_CPU_HPP

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define LIB3DSC_X86_AVX2 1
#define LIB3DSC_AVX2 __attribute__((target("avx2")))
#include <immintrin.h>
#endif

namespace lib3dsc {

// Whether this CPU runs LIB3DSC_AVX2 code; asked of the CPU once.  Always
// false where LIB3DSC_X86_AVX2 is not defined.
bool cpu_has_avx2();

#ifdef LIB3DSC_X86_AVX2
// Coordinate c (0 x, 1 y, 2 z) of 4 consecutive float triples at p, in xyz[c].
LIB3DSC_AVX2 inline void load_triples4(const float *p, __m128 xyz[3])
{
    xyz[0] = _mm_setr_ps(p[0], p[3], p[6], p[9]);
    xyz[1] = _mm_setr_ps(p[1], p[4], p[7], p[10]);
    xyz[2] = _mm_setr_ps(p[2], p[5], p[8], p[11]);
}
#endif

}  // namespace lib3dsc

#endif  // LIB3DSC_CPU_HPP
