/* SPDX-License-Identifier: BSD-3-Clause */
/* Files into the parser, problems into text.  Streams: memory does not
 * grow with the file. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "feed.h"

int parse_chunk_size(const char *text, size_t *size)
{
    char *end;
    unsigned long v;
    if (text[0] < '0' || text[0] > '9')
        return -1;
    v = strtoul(text, &end, 10);
    if (*end || v == 0)
        return -1;
    *size = v;
    return 0;
}

/* Keeps array batches large for speed; events do not depend on it. */
static float batch_buffer[16384];

/* Feeds what fread gives until the end, an error or a stop; each piece
 * goes to the tap once parsed.  Returns 0, -1 on a read error, -2 on the
 * tap's. */
static int feed_stream(const feed_options *opt, FILE *f, unsigned char *buf, lib3dsc_parser *p,
                       lib3dsc_status *status)
{
    for (;;) {
        size_t got = fread(buf, 1, opt->chunk_size, f), off = 0;
        if (got == 0)
            return ferror(f) ? -1 : 0;
        while (off < got && *status != LIB3DSC_E_STOPPED) {
            size_t used = 0;
            *status = lib3dsc_feed(p, buf + off, got - off, &used);
            off += used;
            if (*status < 0)
                return 0;
        }
        if (opt->tap && opt->tap(opt->tap_ctx, buf, got) != 0)
            return -2;
    }
}

int feed_path(const feed_options *opt, const char *path, lib3dsc_event_fn fn, void *user,
              lib3dsc_parser *p, lib3dsc_status *status)
{
    lib3dsc_options po;
    FILE *f;
    unsigned char *buf;
    int io_error;
    memset(&po, 0, sizeof po);
    po.flags = opt->strict ? LIB3DSC_STRICT : 0u;
    po.batch_buffer = batch_buffer;
    po.batch_buffer_size = sizeof batch_buffer;
    if (strcmp(path, "-") == 0) {
        f = stdin;
    } else if (!(f = fopen(path, "rb"))) {
        fprintf(stderr, "3dsc: %s: %s\n", path, strerror(errno));
        return EXIT_USAGE;
    }
    buf = (unsigned char *)malloc(opt->chunk_size);
    if (!buf) {
        fprintf(stderr, "3dsc: out of memory\n");
        if (f != stdin)
            fclose(f);
        return EXIT_USAGE;
    }
    lib3dsc_init(p, &po, fn, user);
    *status = LIB3DSC_NEED_MORE;
    io_error = feed_stream(opt, f, buf, p, status);
    if (io_error)
        fprintf(stderr, io_error == -1 ? "3dsc: %s: read error\n" : "3dsc: %s: write error\n", path);
    else if (*status >= 0)
        *status = lib3dsc_finish(p);
    free(buf);
    if (f != stdin)
        fclose(f);
    return io_error ? EXIT_USAGE : 0;
}

void problem_text(const lib3dsc_error *e, char line[PROBLEM_MAX])
{
    lib3dsc_format_error(e, line, PROBLEM_MAX);
}

void report_problem(const char *path, const lib3dsc_error *e)
{
    char line[PROBLEM_MAX];
    problem_text(e, line);
    fprintf(stderr, "3dsc: %s: %s\n", path, line);
}
