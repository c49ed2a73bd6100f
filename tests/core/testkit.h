/* SPDX-License-Identifier: BSD-3-Clause */
/* Test helpers: a byte builder for hand-made chunks, an event log that
 * records every event as text, and check macros that fail the test. */
#ifndef LIB3DSC_TESTKIT_H
#define LIB3DSC_TESTKIT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "lib3dsc/lib3dsc.h"

/* C linkage, so that the C++ adapter tests share this kit (and its tally). */
#ifdef __cplusplus
extern "C" {
#endif

/* The build-time options of the core (config.h), for checks that depend on
 * them: names and message texts (TK_NAMES), every chunk decoded (TK_FULL,
 * not the geometry profile). */
#ifdef LIB3DSC_NO_NAMES
#define TK_NAMES 0
#else
#define TK_NAMES 1
#endif
#ifdef LIB3DSC_PROFILE_GEOMETRY
#define TK_FULL 0
#else
#define TK_FULL 1
#endif
/* A message or name as the core gives it: text, or (no names) the other. */
#define TK_TEXT(text, nameless) (TK_NAMES ? (text) : (nameless))

extern int tk_failures;
extern unsigned long tk_checks; /* every CHECK counts, so suites can report how many ran */

#define CHECK(cond) \
    do { \
        tk_checks++; \
        if (!(cond)) { \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
            tk_failures++; \
        } \
    } while (0)
#define CHECK_EQ_INT(a, b) \
    do { \
        tk_checks++; \
        long long tk_a = (long long)(a), tk_b = (long long)(b); \
        if (tk_a != tk_b) { \
            fprintf(stderr, "%s:%d: CHECK_EQ_INT failed: %s = %lld, expected %lld\n", __FILE__, \
                    __LINE__, #a, tk_a, tk_b); \
            tk_failures++; \
        } \
    } while (0)
#define CHECK_EQ_FLOAT(a, b) \
    do { \
        tk_checks++; \
        double tk_a = (double)(a), tk_b = (double)(b); \
        if (!(tk_a == tk_b)) { \
            fprintf(stderr, "%s:%d: CHECK_EQ_FLOAT failed: %s = %.9g, expected %.9g\n", __FILE__, \
                    __LINE__, #a, tk_a, tk_b); \
            tk_failures++; \
        } \
    } while (0)
#define CHECK_EQ_STR(a, b) \
    do { \
        tk_checks++; \
        const char *tk_a = (a), *tk_b = (b); \
        if (!tk_a || !tk_b || strcmp(tk_a, tk_b) != 0) { \
            fprintf(stderr, "%s:%d: CHECK_EQ_STR failed: %s = \"%s\", expected \"%s\"\n", \
                    __FILE__, __LINE__, #a, tk_a ? tk_a : "(null)", tk_b ? tk_b : "(null)"); \
            tk_failures++; \
        } \
    } while (0)

/* Names the case under the failures it caused. */
#define CASE_BEGIN int case_failures_ = tk_failures
#define CASE_END(name) \
    do { \
        if (tk_failures != case_failures_) \
            fprintf(stderr, "  ^ in case: %s\n", name); \
    } while (0)

/* Prints the tally and returns the process exit status: failure when a
 * check failed or when none ran. */
int tk_finish(const char *suite);

/* ---- byte builder: nested chunks with lengths patched on close ---- */
typedef struct tk_buf {
    uint8_t *data;
    size_t len, cap;
    size_t open[32];
    int depth;
} tk_buf;

void tk_init(tk_buf *b);
void tk_free(tk_buf *b);
void tk_u8(tk_buf *b, unsigned v);
void tk_u16(tk_buf *b, unsigned v);
void tk_u32(tk_buf *b, uint32_t v);
void tk_f32(tk_buf *b, float v);
void tk_f64(tk_buf *b, double v);
void tk_str(tk_buf *b, const char *s);       /* with its NUL */
void tk_bytes(tk_buf *b, const void *p, size_t n);
void tk_begin(tk_buf *b, unsigned id);       /* header, length patched by tk_end */
void tk_end(tk_buf *b);
void tk_flag(tk_buf *b, unsigned id);        /* a zero-length chunk */
void tk_patch_u32(tk_buf *b, size_t at, uint32_t v);
/* tk_init, then open 4D4D / 3D3D. */
void tk_open_mdata(tk_buf *b);
/* A whole 0xB010 node header. */
void tk_node_hdr(tk_buf *b, const char *name, unsigned flags1, unsigned flags2, unsigned parent);
/* tk_init, then open 4D4D / 3D3D / 4000 with the object's name: the start
 * of most hand-made test files. */
void tk_open_object(tk_buf *b, const char *name);

/* ---- event log: every event as one line of text ---- */
typedef struct tk_log {
    char *text;
    size_t len, cap;
    unsigned long events;
    /* optional behaviour for tests */
    unsigned long suspend_every;  /* SUSPEND on every n-th event (0: never) */
    unsigned long stop_at;        /* STOP on event n (1-based; 0: never) */
    unsigned long skip_at;        /* SKIP on event n */
} tk_log;

void tk_log_init(tk_log *l);
void tk_log_free(tk_log *l);
lib3dsc_action tk_log_event(void *user, const lib3dsc_event *ev);

/* Feed data to an initialised parser in pieces of `piece` bytes (0 = whole),
 * resume after suspensions, and finish.  Returns the final status. */
lib3dsc_status tk_feed_all(lib3dsc_parser *p, const void *data, size_t len, size_t piece);

/* Parse data with the log, feeding pieces of `piece` bytes (0 = whole) and
 * resuming after suspensions.  Returns the final status (finish's or the
 * error) and fills *log. */
lib3dsc_status tk_parse(const void *data, size_t len, size_t piece, uint32_t flags, tk_log *log,
                        lib3dsc_parser *p);

/* ---- writer helpers: a memory sink that can seek, and re-writing ---- */
typedef struct tk_sink {
    uint8_t *data;
    size_t len, cap, pos;
    unsigned long writes, seeks;
    long fail_after; /* fail the n-th write (1-based; 0 never) */
} tk_sink;

int tk_sink_write(void *ctx, const void *data, size_t n);
int tk_sink_seek(void *ctx, uint64_t offset);
int tk_discard(void *ctx, const void *data, size_t n);

/* How tk_rewrite gives the writer its lengths. */
enum { TK_STATED = 0, TK_PATCHED, TK_PLANNED };

/* Parse data and hand every event to a writer into out (zeroed first):
 * lengths stated from the input, patched through seeks, or recorded and
 * replayed into a sink without seek.  Returns the writer's error or the
 * parser's status. */
lib3dsc_status tk_rewrite(const void *data, size_t len, int how, tk_sink *out);

/* Read a whole file (tests only). Returns NULL on failure. */
uint8_t *tk_read_file(const char *path, size_t *len);

#ifdef __cplusplus
}
#endif

#endif
