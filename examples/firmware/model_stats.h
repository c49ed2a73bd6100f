/* SPDX-License-Identifier: BSD-3-Clause */
/* Counts and bounding box of a 3DS file that arrives one byte at a time,
 * as from a UART.  One statically allocated parser; no malloc, no stdio. */
#ifndef MODEL_STATS_H
#define MODEL_STATS_H

#include <stdint.h>

typedef struct model_stats {
    uint32_t objects;    /* 0x4000 */
    uint32_t meshes;     /* 0x4100 */
    uint32_t vertices;   /* sum of the 0x4110 counts */
    uint32_t faces;      /* sum of the 0x4120 counts */
    uint32_t chunks;
    uint32_t warnings;
    float bbox[6];       /* min xyz, max xyz over every vertex; 0 without vertices */
    int32_t status;      /* lib3dsc_status: 0 for a complete file */
    uint32_t error_offset;
    char error[160];     /* the core's message, "" when status is 0 */
} model_stats;

/* Start a new file. */
void model_stats_begin(void);
/* One received byte.  Returns 0 while the file is acceptable so far, or the
 * (negative) error that ended it; later bytes are then ignored. */
int model_stats_byte(uint8_t byte);
/* The input has ended: finish the parse and return the results. */
const model_stats *model_stats_end(void);

#endif
