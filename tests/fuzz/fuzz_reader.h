/* SPDX-License-Identifier: BSD-3-Clause */
/* The reader fuzz target, callable outside libFuzzer too (the replay
 * driver uses it to assert each regression file's outcome). */
#ifndef LIB3DSC_FUZZ_READER_H
#define LIB3DSC_FUZZ_READER_H

#include <stddef.h>
#include <stdint.h>

/* The last FUZZ_TRAILER bytes of an input configure the run (see
 * fuzz_reader.c); the bytes before them are the file. */
#define FUZZ_TRAILER 5

typedef struct fuzz_outcome {
    int status;              /* lib3dsc_status of the configured run */
    uint32_t error_offset;   /* of the sticky error, 0 when none */
    unsigned long events;    /* events delivered */
    uint64_t digest;         /* of every event's content, in order */
} fuzz_outcome;

/* Run the configured parse and its whole-buffer reference; abort() with a
 * message on stderr if an invariant breaks. */
void fuzz_reader_run(const uint8_t *data, size_t size, fuzz_outcome *out);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
