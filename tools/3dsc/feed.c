/* SPDX-License-Identifier: BSD-3-Clause */
/* Files into the parser, problems into text.  Streams: memory does not
 * grow with the file. */
#define _POSIX_C_SOURCE 200809L /* fileno, mmap, sigsetjmp */
#define _DEFAULT_SOURCE         /* madvise, MADV_POPULATE_READ (Linux) */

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
 * and memory stays at two windows.  Mapping the pages is most of what is
 * left (kernel time): on Linux a second thread populates the next window's
 * page tables (MADV_POPULATE_READ, which fails rather than raising SIGBUS)
 * while the parser reads this one.  A file cut short while mapped raises
 * SIGBUS in the parser's thread: that ends the feed (-3). */
#define WINDOW ((size_t)2 << 20)

static sigjmp_buf *window_gone;

static void on_sigbus(int sig)
{
    (void)sig;
    siglongjmp(*window_gone, 1);
}

#if defined(__linux__) && defined(MADV_POPULATE_READ)
#include <pthread.h>
#define HAVE_PREFAULT 1

/* The populating thread's jobs: the newest window given, or quit.  The
 * parser does not wait for it: a window it reaches first it maps itself by
 * faulting, and the two share the work. */
typedef struct {
    pthread_mutex_t lock;
    pthread_cond_t changed;
    void *addr;          /* the window to populate next, NULL when none */
    size_t size;
    int busy;            /* populating a window taken */
    int quit;
} prefault;

static void *prefault_main(void *arg)
{
    prefault *pf = (prefault *)arg;
    pthread_mutex_lock(&pf->lock);
    for (;;) {
        while (!pf->addr && !pf->quit)
            pthread_cond_wait(&pf->changed, &pf->lock);
        if (pf->quit)
            break;
        {
            void *addr = pf->addr;
            size_t size = pf->size;
            pf->addr = NULL;
            pf->busy = 1;
            pthread_mutex_unlock(&pf->lock);
            /* A failure only costs speed; so does a window unmapped meanwhile
             * (ENOMEM), or the address mapped again to the next one. */
            (void)madvise(addr, size, MADV_POPULATE_READ);
            pthread_mutex_lock(&pf->lock);
            pf->busy = 0;
        }
        pthread_cond_broadcast(&pf->changed);
    }
    pthread_mutex_unlock(&pf->lock);
    return NULL;
}

/* Waits until the thread is idle. */
static void prefault_wait(prefault *pf)
{
    pthread_mutex_lock(&pf->lock);
    pf->addr = NULL;
    while (pf->busy)
        pthread_cond_wait(&pf->changed, &pf->lock);
    pthread_mutex_unlock(&pf->lock);
}

static void prefault_give(prefault *pf, void *addr, size_t size)
{
    pthread_mutex_lock(&pf->lock);
    pf->addr = addr;
    pf->size = size;
    pthread_cond_broadcast(&pf->changed);
    pthread_mutex_unlock(&pf->lock);
}
#endif

/* The window at `at`, or NULL (errno set). */
static unsigned char *map_window(int fd, off_t size, off_t at, size_t *n)
{
    void *w;
    *n = (size_t)(size - at) < WINDOW ? (size_t)(size - at) : WINDOW;
    w = mmap(NULL, *n, PROT_READ, MAP_PRIVATE, fd, at);
    if (w == MAP_FAILED)
        return NULL;
    posix_madvise(w, *n, POSIX_MADV_SEQUENTIAL);
    return (unsigned char *)w;
}

static int feed_mapped(const feed_options *opt, int fd, off_t size, lib3dsc_parser *p, lib3dsc_status *status)
{
    sigjmp_buf jump;
    struct sigaction bus, old_bus;
    /* this window and the next, kept for the unmapping after a SIGBUS */
    unsigned char *volatile window = NULL, *volatile next = NULL;
    volatile size_t mapped = 0, next_mapped = 0;
    volatile off_t at = 0;
    volatile int rc = 0;
#ifdef HAVE_PREFAULT
    prefault pf;
    pthread_t thread;
    int threaded;
    memset(&pf, 0, sizeof pf);
    pthread_mutex_init(&pf.lock, NULL);
    pthread_cond_init(&pf.changed, NULL);
    threaded = size > (off_t)WINDOW && pthread_create(&thread, NULL, prefault_main, &pf) == 0;
#endif
    memset(&bus, 0, sizeof bus);
    bus.sa_handler = on_sigbus;
    sigemptyset(&bus.sa_mask);
    if (sigaction(SIGBUS, &bus, &old_bus) != 0)
        return -1;
    window_gone = &jump;
    if (sigsetjmp(jump, 1) != 0) {
        rc = -3;
    } else {
        size_t n;
        window = map_window(fd, size, 0, &n);
        mapped = n;
        if (!window)
            rc = -1;
        while (window && rc == 0 && !stopped(*status)) {
            size_t piece;
            if (at + (off_t)mapped < size) {
                next = map_window(fd, size, at + (off_t)mapped, &n);
                next_mapped = n;
                if (!next)
                    rc = -1;
#ifdef HAVE_PREFAULT
                else if (threaded)
                    prefault_give(&pf, next, n);
#endif
            }
            for (piece = 0; piece < mapped && rc == 0 && !stopped(*status); piece += opt->chunk_size)
                rc = feed_piece(opt, window + piece,
                                mapped - piece < opt->chunk_size ? mapped - piece : opt->chunk_size, p, status);
            munmap(window, mapped);
            at += (off_t)mapped;
            window = next;
            mapped = next_mapped;
            next = NULL;
        }
    }
#ifdef HAVE_PREFAULT
    if (threaded) {
        prefault_wait(&pf);
        pthread_mutex_lock(&pf.lock);
        pf.quit = 1;
        pthread_cond_broadcast(&pf.changed);
        pthread_mutex_unlock(&pf.lock);
        pthread_join(thread, NULL);
    }
    pthread_cond_destroy(&pf.changed);
    pthread_mutex_destroy(&pf.lock);
#endif
    if (window)
        munmap(window, mapped);
    if (next)
        munmap(next, next_mapped);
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

void *grow_memory(void *ctx, void *p, size_t size)
{
    (void)ctx;
    if (size == 0) {
        free(p);
        return NULL;
    }
    return realloc(p, size);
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
