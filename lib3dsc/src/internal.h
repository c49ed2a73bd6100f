/* SPDX-License-Identifier: BSD-3-Clause */
/* Declarations shared by the core's own files; not installed. */
#ifndef LIB3DSC_INTERNAL_H
#define LIB3DSC_INTERNAL_H

#define LIB3DSC_BUILDING 1
#include "lib3dsc/lib3dsc.h"

#define LIB3DSC_NO_INFO 0xFFFFu

uint16_t lib3dsc__lookup_index(uint16_t id);
const lib3dsc_chunk_info *lib3dsc__info_at(uint16_t index);
int lib3dsc__parent_ok(unsigned set, uint16_t parent);

#endif
