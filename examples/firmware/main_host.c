/* SPDX-License-Identifier: BSD-3-Clause */
/* The firmware example on a host: read each file with stdio, hand it to the
 * parser one byte at a time as a UART would, print the results as JSON. */
#include <stdio.h>

#include "model_stats.h"

static int report(const char *path)
{
    FILE *f = fopen(path, "rb");
    const model_stats *s;
    int c;
    if (!f) {
        fprintf(stderr, "firmware_host: cannot open %s\n", path);
        return 2;
    }
    model_stats_begin();
    while ((c = getc(f)) != EOF)
        model_stats_byte((uint8_t)c);
    fclose(f);
    s = model_stats_end();
    printf("{\"file\": \"%s\", \"ok\": %s, \"objects\": %lu, \"meshes\": %lu, \"vertices\": %lu, "
           "\"faces\": %lu, \"chunks\": %lu, \"warning_count\": %lu, ",
           path, s->status == 0 ? "true" : "false", (unsigned long)s->objects, (unsigned long)s->meshes,
           (unsigned long)s->vertices, (unsigned long)s->faces, (unsigned long)s->chunks,
           (unsigned long)s->warnings);
    if (s->vertices)
        printf("\"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]", s->bbox[0], s->bbox[1], s->bbox[2],
               s->bbox[3], s->bbox[4], s->bbox[5]);
    else
        printf("\"bbox\": null");
    if (s->status != 0)
        printf(", \"status\": %ld, \"error_offset\": %lu, \"error\": \"%s\"", (long)s->status,
               (unsigned long)s->error_offset, s->error);
    printf("}\n");
    return s->status == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    int i, worst = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: firmware_host FILE...\n");
        return 2;
    }
    for (i = 1; i < argc; i++) {
        int r = report(argv[i]);
        worst = r > worst ? r : worst;
    }
    return worst;
}
