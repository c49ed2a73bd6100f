// SPDX-License-Identifier: BSD-3-Clause
// The run-time AVX2 check of lib3dsc/cpu.hpp.
#include "lib3dsc/cpu.hpp"

namespace lib3dsc {

bool cpu_has_avx2()
{
#ifdef LIB3DSC_X86_AVX2
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
#else
    return false;
#endif
}

}  // namespace lib3dsc
