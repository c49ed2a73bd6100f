/* SPDX-License-Identifier: BSD-3-Clause */
/* What the fuzz targets share: the invariant check and the event digest
 * (FNV-1a over every field, numbers as little-endian bytes, so digests
 * match across hosts). */
#ifndef LIB3DSC_FUZZ_DIGEST_H
#define LIB3DSC_FUZZ_DIGEST_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "lib3dsc/lib3dsc.h"

#define REQUIRE(cond) \
    do { \
        if (!(cond)) { \
            fprintf(stderr, "fuzz: invariant broken: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
            abort(); \
        } \
    } while (0)

#define H_INIT 0xCBF29CE484222325ull

void h_bytes(uint64_t *h, const void *p, size_t n);
void h_u32(uint64_t *h, uint32_t v);
void h_str(uint64_t *h, const char *s);
void h_floats(uint64_t *h, const float *f, size_t n);
void h_u16s(uint64_t *h, const uint16_t *v, size_t n);
/* A VALUE event's fields / an ARRAY batch (first, count, total, elements),
 * for a chunk of the given layout. */
void h_value(uint64_t *h, unsigned layout, const lib3dsc_value *v);
void h_array(uint64_t *h, unsigned layout, const lib3dsc_array *a);

#endif
