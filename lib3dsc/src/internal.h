/* SPDX-License-Identifier: BSD-3-Clause */
/* Declarations shared by the core's own files; not installed. */
#ifndef LIB3DSC_INTERNAL_H
#define LIB3DSC_INTERNAL_H

#define LIB3DSC_BUILDING 1
#include "lib3dsc/lib3dsc.h"

#define LIB3DSC_NO_INFO 0xFFFFu

/* -ffreestanding turns memcpy into a real call; the builtin keeps the
 * 4-byte float copies inline. */
#if defined(__GNUC__) || defined(__clang__)
#define LIB3DSC_MEMCPY(d, s, n) __builtin_memcpy((d), (s), (n))
#else
#include <string.h>
#define LIB3DSC_MEMCPY(d, s, n) memcpy((d), (s), (n))
#endif

uint16_t lib3dsc__lookup_index(uint16_t id);
const lib3dsc_chunk_info *lib3dsc__info_at(uint16_t index);
int lib3dsc__parent_ok(unsigned set, uint16_t parent);
/* Records LIB3DSC_E_IO as the parser's sticky error. */
void lib3dsc__fail_io(lib3dsc_parser *p);

#endif
