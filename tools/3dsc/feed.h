/* SPDX-License-Identifier: BSD-3-Clause */
/* The bottom of the 3dsc tool, under every command: files into the parser,
 * problems into text, and the options all commands share. */
#ifndef LIB3DSC_TOOL_FEED_H
#define LIB3DSC_TOOL_FEED_H

#include <stddef.h>

#include "lib3dsc/lib3dsc.h"

#define EXIT_INVALID 1
#define EXIT_USAGE 2

/* Room for any text lib3dsc_format_error makes (offsets, a full chunk
 * path and the longest message take under 200 bytes). */
#define PROBLEM_MAX 256

typedef struct feed_options {
    size_t chunk_size;          /* bytes per piece fed to the parser */
    int strict;                 /* LIB3DSC_STRICT */
    /* NULL, or called with each piece of the input once the parser has
     * taken it without failing (3dsc copy's output); nonzero: a write
     * error, which ends the feed */
    int (*tap)(void *ctx, const void *data, size_t n);
    void *tap_ctx;
} feed_options;

#define FEED_DEFAULT_CHUNK_SIZE 65536

/* The value of --chunk-size: a decimal number from 1 up.  Returns 0 and
 * sets *size, or -1 for anything else. */
int parse_chunk_size(const char *text, size_t *size);

/* Parse path ("-" for stdin) in pieces of opt->chunk_size through fn with
 * user, in p, leaving the parse status in *status.  Returns 0, or
 * EXIT_USAGE after saying on stderr why the file could not be read (or
 * the tap could not write). */
int feed_path(const feed_options *opt, const char *path, lib3dsc_event_fn fn, void *user,
              lib3dsc_parser *p, lib3dsc_status *status);

/* realloc and free as a lib3dsc_grow_fn (ctx unused): the memory of the
 * records that keep some (info, the repair survey). */
void *grow_memory(void *ctx, void *p, size_t size);

/* e as one line of text. */
void problem_text(const lib3dsc_error *e, char line[PROBLEM_MAX]);

/* "3dsc: PATH: problem" on stderr. */
void report_problem(const char *path, const lib3dsc_error *e);

#endif
