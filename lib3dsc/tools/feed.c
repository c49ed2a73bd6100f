/* SPDX-License-Identifier: BSD-3-Clause */
/* Files into the parser, problems into text.  Streams: memory does not
 * grow with the file. */
#define _POSIX_C_SOURCE 200809L /* fileno, mmap, sigsetjmp */

#include <errno.h>
#include <setjmp.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/mman.h>
#include <sys/stat.h>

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

/* One piece into the parser, then to the tap.  Returns 0, or -2 on the
 * tap's write error. */
static int feed_piece(const feed_options *opt, const unsigned char *buf, size_t got, lib3dsc_parser *p,
                      lib3dsc_status *status)
{
    size_t off = 0;
    while (off < got && *status != LIB3DSC_E_STOPPED) {
        size_t used = 0;
        *status = lib3dsc_feed(p, buf + off, got - off, &used);
        off += used;
        if (*status < 0)
            return 0;
    }
    return opt->tap && opt->tap(opt->tap_ctx, buf, got) != 0 ? -2 : 0;
}

static int stopped(lib3dsc_status status)
{
    return status < 0 || status == LIB3DSC_E_STOPPED;
}

/* Feeds what fread gives until the end, an error or a stop.  Returns 0,
 * -1 on a read error, -2 on the tap's (feed_mapped: -3 as well). */
static int feed_stream(const feed_options *opt, FILE *f, unsigned char *buf, lib3dsc_parser *p,
                       lib3dsc_status *status)
{
    for (;;) {
        size_t got = fread(buf, 1, opt->chunk_size, f);
        int rc;
        if (got == 0)
            return ferror(f) ? -1 : 0;
        if ((rc = feed_piece(opt, buf, got, p, status)) != 0 || stopped(*status))
            return rc;
    }
}

/* A regular file is read through windows mapped in turn: the parser reads
 * the page cache itself, without read()'s copy, in about the floor's time,
 * and memory stays at one window.  A file cut short while mapped would
 * raise SIGBUS: that ends the feed (-3). */
#define WINDOW ((size_t)4 << 20)

static sigjmp_buf *window_gone;

static void on_sigbus(int sig)
{
    (void)sig;
    siglongjmp(*window_gone, 1);
}

static int feed_mapped(const feed_options *opt, int fd, off_t size, lib3dsc_parser *p, lib3dsc_status *status)
{
    sigjmp_buf jump;
    struct sigaction bus, old_bus;
    unsigned char *volatile window = NULL;
    volatile size_t mapped = 0;
    volatile off_t at = 0;
    volatile int rc = 0;
    memset(&bus, 0, sizeof bus);
    bus.sa_handler = on_sigbus;
    sigemptyset(&bus.sa_mask);
    if (sigaction(SIGBUS, &bus, &old_bus) != 0)
        return -1;
    window_gone = &jump;
    if (sigsetjmp(jump, 1) != 0) {
        rc = -3;
    } else {
        for (; at < size && rc == 0 && !stopped(*status); at += (off_t)mapped) {
            size_t n = (size_t)(size - at) < WINDOW ? (size_t)(size - at) : WINDOW, piece;
            void *w = mmap(NULL, n, PROT_READ, MAP_PRIVATE, fd, at);
            if (w == MAP_FAILED) {
                rc = -1;
                break;
            }
            window = (unsigned char *)w;
            mapped = n;
            posix_madvise(w, n, POSIX_MADV_SEQUENTIAL);
            for (piece = 0; piece < n && rc == 0 && !stopped(*status); piece += opt->chunk_size)
                rc = feed_piece(opt, window + piece, n - piece < opt->chunk_size ? n - piece : opt->chunk_size,
                                p, status);
            munmap(w, n);
            window = NULL;
        }
    }
    if (window)
        munmap(window, mapped);
    sigaction(SIGBUS, &old_bus, NULL);
    window_gone = NULL;
    return rc;
}

int feed_path(const feed_options *opt, const char *path, lib3dsc_event_fn fn, void *user,
              lib3dsc_parser *p, lib3dsc_status *status)
{
    lib3dsc_options po;
    FILE *f;
    struct stat st;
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
    lib3dsc_init(p, &po, fn, user);
    *status = LIB3DSC_NEED_MORE;
    if (f != stdin && fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
        io_error = feed_mapped(opt, fileno(f), st.st_size, p, status);
    } else {
        buf = (unsigned char *)malloc(opt->chunk_size);
        if (!buf) {
            fprintf(stderr, "3dsc: out of memory\n");
            if (f != stdin)
                fclose(f);
            return EXIT_USAGE;
        }
        io_error = feed_stream(opt, f, buf, p, status);
        free(buf);
    }
    if (io_error)
        fprintf(stderr, "3dsc: %s: %s\n", path,
                io_error == -1 ? "read error" : io_error == -2 ? "write error" : "file cut short while it was read");
    else if (*status >= 0)
        *status = lib3dsc_finish(p);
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
