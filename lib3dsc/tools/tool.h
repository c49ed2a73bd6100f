/* SPDX-License-Identifier: BSD-3-Clause */
/* Shared by the 3dsc commands. */
#ifndef LIB3DSC_TOOL_H
#define LIB3DSC_TOOL_H

#include <stddef.h>

#include "lib3dsc/lib3dsc.h"

#define EXIT_INVALID 1
#define EXIT_USAGE 2

typedef struct run {
    size_t chunk_size;
    int strict;
    lib3dsc_event_fn fn;
    void *user;
    lib3dsc_parser parser;
    lib3dsc_status status;
} run;

/* Parse path ("-" for stdin) in pieces of r->chunk_size through r->fn.
 * Returns 0 (the parse status is in r->status) or EXIT_USAGE on I/O error. */
int feed_path(run *r, const char *path);

int cmd_copy(size_t chunk_size, int strict, int patch, const char *in, const char *out);

#endif
