/* SPDX-License-Identifier: BSD-3-Clause */
/* A file's type from its first bytes, for readers that guess formats; kept
 * out of the decoder's objects (the parser checks the root itself). */
#include "internal.h"

int lib3dsc_is_root_header(const void *head, size_t size)
{
    const uint8_t *b = (const uint8_t *)head;
    uint32_t length;
    if (!b || size < 6)
        return 0;
    length = (uint32_t)b[2] | (uint32_t)b[3] << 8 | (uint32_t)b[4] << 16 | (uint32_t)b[5] << 24;
    return lib3dsc_is_root_id((uint16_t)(b[0] | b[1] << 8)) && length >= 6;
}
