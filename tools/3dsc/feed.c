/* SPDX-License-Identifier: BSD-3-Clause */
/* Files into the parser, problems into text.  Streams: memory does not
 * grow with the file. */
#define _POSIX_C_SOURCE 200809L /* fileno, read */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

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
 * -1 on a read error, -2 on the tap's. */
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

/* A regular file is read ahead by a second thread into a ring of slots
 * while the parser reads the slot before: the copy out of the page cache
 * (the floor's cost) and the parse overlap, and memory stays at the ring.
 * Mapping the file instead costs more than the copy on some hosts (page
 * table work per 4 KiB page), and a file cut short while mapped raises
 * SIGBUS; read() just ends early. */
#define RING_SLOTS 8
#define RING_SLOT ((size_t)128 << 10)
#define RING_SPINS 2000

typedef struct {
    pthread_mutex_t lock;
    pthread_cond_t changed;
    int fd;
    unsigned char *slots;        /* RING_SLOTS x RING_SLOT */
    size_t len[RING_SLOTS];
    unsigned long filled;        /* slots the reader has filled, in all */
    unsigned long released;      /* slots the parser is done with */
    int ended;                   /* no slot comes after `filled` */
    int read_error;
    int quit;
} ring;

static int ring_blocked(const ring *r, int reader, unsigned long next)
{
    return reader ? r->filled - r->released == RING_SLOTS && !r->quit : r->filled == next && !r->ended;
}

/* With r->lock held, until the reader (reader nonzero) has a free slot or
 * the parser a filled one past `next`.  Spins a while before sleeping:
 * the other side is usually a copy or a parse of one slot away, and a
 * sleep and wake per slot would cost more than the wait. */
static void ring_wait(ring *r, int reader, unsigned long next)
{
    int spins;
    for (spins = 0; spins < RING_SPINS && ring_blocked(r, reader, next); spins++) {
        pthread_mutex_unlock(&r->lock);
        pthread_mutex_lock(&r->lock);
    }
    while (ring_blocked(r, reader, next))
        pthread_cond_wait(&r->changed, &r->lock);
}

/* Fills slot after slot until the end of the file, an error or quit. */
static void *ring_reader(void *arg)
{
    ring *r = (ring *)arg;
    for (;;) {
        unsigned long slot;
        size_t have = 0;
        int error = 0;
        pthread_mutex_lock(&r->lock);
        ring_wait(r, 1, 0);
        slot = r->filled % RING_SLOTS;
        if (r->quit) {
            pthread_mutex_unlock(&r->lock);
            return NULL;
        }
        pthread_mutex_unlock(&r->lock);
        while (have < RING_SLOT) {
            ssize_t got = read(r->fd, r->slots + slot * RING_SLOT + have, RING_SLOT - have);
            if (got < 0 && errno == EINTR)
                continue;
            if (got <= 0) {
                error = got < 0;
                break;
            }
            have += (size_t)got;
        }
        pthread_mutex_lock(&r->lock);
        if (have > 0) {
            r->len[slot] = have;
            r->filled++;
        }
        if (have < RING_SLOT) {
            r->ended = 1;
            r->read_error = error;
        }
        pthread_cond_broadcast(&r->changed);
        pthread_mutex_unlock(&r->lock);
        if (have < RING_SLOT)
            return NULL;
    }
}

/* Returns 0, -1 on a read error, -2 on the tap's, or 1 when no thread
 * could be started (nothing read: the caller streams instead). */
static int feed_ring(const feed_options *opt, int fd, lib3dsc_parser *p, lib3dsc_status *status)
{
    ring r;
    pthread_t thread;
    unsigned long next = 0;
    int rc = 0;
    memset(&r, 0, sizeof r);
    r.fd = fd;
    if (!(r.slots = (unsigned char *)malloc(RING_SLOTS * RING_SLOT)))
        return 1;
    pthread_mutex_init(&r.lock, NULL);
    pthread_cond_init(&r.changed, NULL);
    if (pthread_create(&thread, NULL, ring_reader, &r) != 0) {
        pthread_cond_destroy(&r.changed);
        pthread_mutex_destroy(&r.lock);
        free(r.slots);
        return 1;
    }
    while (rc == 0 && !stopped(*status)) {
        const unsigned char *slot;
        size_t len, piece;
        pthread_mutex_lock(&r.lock);
        ring_wait(&r, 0, next);
        if (r.filled == next) {
            rc = r.read_error ? -1 : 0;
            pthread_mutex_unlock(&r.lock);
            break;
        }
        slot = r.slots + (next % RING_SLOTS) * RING_SLOT;
        len = r.len[next % RING_SLOTS];
        pthread_mutex_unlock(&r.lock);
        for (piece = 0; piece < len && rc == 0 && !stopped(*status); piece += opt->chunk_size)
            rc = feed_piece(opt, slot + piece, len - piece < opt->chunk_size ? len - piece : opt->chunk_size,
                            p, status);
        pthread_mutex_lock(&r.lock);
        r.released = ++next;
        pthread_cond_broadcast(&r.changed);
        pthread_mutex_unlock(&r.lock);
    }
    pthread_mutex_lock(&r.lock);
    r.quit = 1;
    pthread_cond_broadcast(&r.changed);
    pthread_mutex_unlock(&r.lock);
    pthread_join(thread, NULL);
    pthread_cond_destroy(&r.changed);
    pthread_mutex_destroy(&r.lock);
    free(r.slots);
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
    /* a small file is not worth a thread */
    if (f != stdin && fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && (size_t)st.st_size > RING_SLOT)
        io_error = feed_ring(opt, fileno(f), p, status);
    else
        io_error = 1;
    if (io_error == 1) {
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
                io_error == -1 ? "read error" : "write error");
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
