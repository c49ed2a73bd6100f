/* SPDX-License-Identifier: BSD-3-Clause */
/* The writer round-trip fuzz target, callable outside libFuzzer too (the
 * replay driver runs every input through it and the reader target). */
#ifndef LIB3DSC_FUZZ_WRITER_H
#define LIB3DSC_FUZZ_WRITER_H

#include "fuzz_reader.h" /* FUZZ_TRAILER: both targets read the same trailer */

typedef struct fuzz_writer_outcome {
    int status;              /* the patched writer's: LIB3DSC_OK or its refusal */
    uint64_t digest;         /* of the patched writer's output bytes */
} fuzz_writer_outcome;

/* Parse, write three ways, parse the output; abort() with a message on
 * stderr if an invariant breaks (see fuzz_writer.c). */
void fuzz_writer_run(const uint8_t *data, size_t size, fuzz_writer_outcome *out);

#endif
