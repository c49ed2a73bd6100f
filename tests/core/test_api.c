/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The API contract of lib3dsc.h: init and options, the feed/finish state
 * machine, sticky errors, the callback's SKIP / STOP / SUSPEND, offsets and
 * user pointers, status strings, error and path formatting into small
 * buffers, caller batch buffers, and the parse_buffer / parse_reader
 * conveniences.
 */
#include <stdlib.h>
#include <string.h>

#include "testkit.h"



/* ---- a small valid file with every kind of event ------------------------- */

static void floats(tk_buf *b, unsigned n, float base)
{
    unsigned i;
    for (i = 0; i < n; i++)
        tk_f32(b, base + (float)i * 0.5f);
}

static void track(tk_buf *b, unsigned id, unsigned nkeys, unsigned nvalues)
{
    unsigned i;
    tk_begin(b, id);
    tk_u16(b, 0);
    tk_u32(b, 0);
    tk_u32(b, 0);
    tk_u32(b, nkeys);
    for (i = 0; i < nkeys; i++) {
        tk_u32(b, 10 * i);
        tk_u16(b, i % 2 ? LIB3DSC_KEY_TENSION | LIB3DSC_KEY_EASE_FROM : 0);
        if (i % 2)
            floats(b, 2, 0.25f);
        floats(b, nvalues, (float)i);
        if (id == 0xB026)
            tk_str(b, i % 2 ? "target_b" : "target_a");
    }
    tk_end(b);
}

/* nverts vertices, nfaces faces with a material list and smoothing groups,
 * a position track of nkeys keys, a morph track, and an unknown chunk with
 * raw_len bytes. */
static void build_file(tk_buf *b, unsigned nverts, unsigned nfaces, unsigned nkeys, unsigned raw_len)
{
    unsigned i;
    tk_init(b);
    tk_begin(b, 0x4D4D);
    tk_begin(b, 0x0002); tk_u32(b, 3); tk_end(b);
    tk_begin(b, 0x3D3D);
    tk_begin(b, 0x3D3E); tk_u32(b, 3); tk_end(b);
    tk_begin(b, 0x0100); tk_f32(b, 1.0f); tk_end(b);
    tk_begin(b, 0x4000);
    tk_str(b, "box");
    tk_begin(b, 0x4100);
    tk_begin(b, 0x4110);
    tk_u16(b, nverts);
    for (i = 0; i < nverts; i++) {
        tk_f32(b, (float)i);
        tk_f32(b, (float)i * 2.0f);
        tk_f32(b, -(float)i);
    }
    tk_end(b);
    tk_begin(b, 0x4140);
    tk_u16(b, nverts);
    for (i = 0; i < nverts; i++) {
        tk_f32(b, (float)i / 8.0f);
        tk_f32(b, 1.0f - (float)i / 8.0f);
    }
    tk_end(b);
    tk_begin(b, 0x4120);
    tk_u16(b, nfaces);
    for (i = 0; i < nfaces; i++) {
        tk_u16(b, i % nverts);
        tk_u16(b, (i + 1) % nverts);
        tk_u16(b, (i + 2) % nverts);
        tk_u16(b, 7);
    }
    tk_begin(b, 0x4130);
    tk_str(b, "mat");
    tk_u16(b, nfaces);
    for (i = 0; i < nfaces; i++)
        tk_u16(b, nfaces - 1 - i);
    tk_end(b);
    tk_begin(b, 0x4150);
    for (i = 0; i < nfaces; i++)
        tk_u32(b, 1u << (i % 32));
    tk_end(b);
    tk_end(b); /* 4120 */
    tk_end(b); /* 4100 */
    tk_flag(b, 0x4010);
    tk_end(b); /* 4000 */
    tk_begin(b, 0x4000);
    tk_str(b, "cam");
    tk_begin(b, 0x4700);
    floats(b, 8, 3.0f);
    tk_end(b);
    tk_end(b);
    tk_end(b); /* 3D3D */
    tk_begin(b, 0xB000);
    tk_begin(b, 0xB002);
    tk_node_hdr(b, "box", 0, 0, 0xFFFF);
    track(b, 0xB020, nkeys, 3);
    track(b, 0xB026, 3, 0);
    tk_end(b);
    tk_end(b);
    tk_begin(b, 0x0999);
    for (i = 0; i < raw_len; i++)
        tk_u8(b, i * 7);
    tk_end(b);
    tk_end(b);
}

static void build_small(tk_buf *b)
{
    build_file(b, 5, 4, 3, 1000);
}

/* ---- log helpers --------------------------------------------------------- */

static int same_log(const tk_log *a, const tk_log *b)
{
    return a->len == b->len && (a->len == 0 || memcmp(a->text, b->text, a->len) == 0);
}

/* Start of line k (0-based) of a log, or the end of the text. */
static size_t line_start(const tk_log *l, unsigned long k)
{
    size_t i = 0;
    while (k > 0 && i < l->len) {
        if (l->text[i++] == '\n')
            k--;
    }
    return i;
}

static size_t line_len(const tk_log *l, size_t at)
{
    size_t i = at;
    while (i < l->len && l->text[i] != '\n')
        i++;
    return i - at;
}

/* 1-based number of the first event whose line contains both a and b. */
static unsigned long find_event(const tk_log *l, const char *a, const char *b)
{
    unsigned long k;
    for (k = 0; k < l->events; k++) {
        size_t at = line_start(l, k), n = line_len(l, at);
        char line[2048];
        if (n >= sizeof line)
            n = sizeof line - 1;
        memcpy(line, l->text + at, n);
        line[n] = 0;
        if (strstr(line, a) && strstr(line, b))
            return k + 1;
    }
    return 0;
}

/* The log expected after SKIP on event k: the lines of ref up to k, then
 * from the END of the chunk event k belongs to. */
static void skipped_log(const tk_log *ref, unsigned long k, char **out, size_t *out_len)
{
    size_t at = line_start(ref, k - 1), n = line_len(ref, at), prefix, i;
    char head[128], want[160];
    /* the line starts "depth id@off+len<parent> TYPE" */
    for (prefix = 0; prefix < n && ref->text[at + prefix] != '>'; prefix++) {
    }
    prefix++;
    memcpy(head, ref->text + at, prefix);
    head[prefix] = 0;
    snprintf(want, sizeof want, "%s END\n", head);
    *out = NULL;
    *out_len = 0;
    for (i = at + n + 1; i < ref->len; i = i + line_len(ref, i) + 1) {
        if (strncmp(ref->text + i, want, strlen(want)) == 0) {
            size_t keep = at + n + 1, rest = ref->len - i;
            *out = (char *)malloc(keep + rest + 1);
            memcpy(*out, ref->text, keep);
            memcpy(*out + keep, ref->text + i, rest);
            *out_len = keep + rest;
            return;
        }
    }
}

static lib3dsc_action ignore_event(void *user, const lib3dsc_event *ev)
{
    (void)user;
    (void)ev;
    return LIB3DSC_CONTINUE;
}

/* ---- init and options ----------------------------------------------------- */

static void test_init(void)
{
    lib3dsc_parser p;
    lib3dsc_options o;
    tk_buf b;
    int user = 42;
    size_t used = 7;
    CASE_BEGIN;
    build_small(&b);
    CHECK_EQ_INT(lib3dsc_init(NULL, NULL, ignore_event, NULL), LIB3DSC_E_ARG);
    /* NULL options: defaults */
    CHECK_EQ_INT(lib3dsc_init(&p, NULL, ignore_event, &user), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_OK);
    CHECK(lib3dsc_last_error(&p)->message != NULL);
    CHECK_EQ_INT(lib3dsc_offset(&p), 0);
    CHECK(lib3dsc_user(&p) == &user);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
    /* zeroed options are the defaults too, and options are taken */
    memset(&o, 0, sizeof o);
    CHECK_EQ_INT(lib3dsc_init(&p, &o, ignore_event, NULL), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
    o.flags = LIB3DSC_STRICT;
    o.max_depth = 2; /* 4D4D/3D3D: the 3D3E inside is too deep */
    CHECK_EQ_INT(lib3dsc_init(&p, &o, ignore_event, NULL), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_E_DEPTH);
    o.max_depth = LIB3DSC_MAX_DEPTH;
    CHECK_EQ_INT(lib3dsc_init(&p, &o, ignore_event, NULL), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
    /* a NULL callback: E_ARG, and the parser refuses to run */
    CHECK_EQ_INT(lib3dsc_init(&p, NULL, NULL, NULL), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len, &used), LIB3DSC_E_ARG);
    CHECK_EQ_INT(used, 0);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_ARG);
    /* max_depth above LIB3DSC_MAX_DEPTH: E_ARG; like a NULL callback, the
     * parser must not then run with options other than those asked for */
    o.max_depth = LIB3DSC_MAX_DEPTH + 1;
    CHECK_EQ_INT(lib3dsc_init(&p, &o, ignore_event, NULL), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len, &used), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_ARG);
    o.max_depth = 0xFFFFFFFFu;
    CHECK_EQ_INT(lib3dsc_init(&p, &o, ignore_event, NULL), LIB3DSC_E_ARG);
    /* init again resets a failed parser */
    CHECK_EQ_INT(lib3dsc_init(&p, NULL, ignore_event, NULL), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
    /* NULL parser everywhere */
    CHECK_EQ_INT(lib3dsc_feed(NULL, b.data, b.len, &used), LIB3DSC_E_ARG);
    CHECK_EQ_INT(used, 0);
    CHECK_EQ_INT(lib3dsc_finish(NULL), LIB3DSC_E_ARG);
    CHECK(lib3dsc_last_error(NULL) == NULL);
    CHECK_EQ_INT(lib3dsc_offset(NULL), 0);
    CHECK(lib3dsc_user(NULL) == NULL);
    CHECK_EQ_INT(lib3dsc_parse_buffer(NULL, b.data, b.len), LIB3DSC_E_ARG);
    tk_free(&b);
    CASE_END("init and options");
}

/* ---- the feed / finish state machine --------------------------------------- */

static void test_states(void)
{
    lib3dsc_parser p;
    tk_buf b;
    size_t used = 0, off;
    lib3dsc_status st;
    CASE_BEGIN;
    build_small(&b);
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    /* empty feeds are fine */
    CHECK_EQ_INT(lib3dsc_feed(&p, NULL, 0, &used), LIB3DSC_NEED_MORE);
    CHECK_EQ_INT(used, 0);
    /* NULL data with a length: E_ARG, nothing consumed, and sticky like
     * every error until init */
    CHECK_EQ_INT(lib3dsc_feed(&p, NULL, 3, &used), LIB3DSC_E_ARG);
    CHECK_EQ_INT(used, 0);
    CHECK_EQ_INT(lib3dsc_offset(&p), 0);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len, &used), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_ARG);
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    /* NEED_MORE until the root is complete, then DONE */
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len - 1, &used), LIB3DSC_NEED_MORE);
    CHECK_EQ_INT(used, b.len - 1);
    CHECK_EQ_INT(lib3dsc_offset(&p), b.len - 1);
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data + b.len - 1, 1, &used), LIB3DSC_DONE);
    CHECK_EQ_INT(used, 1);
    CHECK_EQ_INT(lib3dsc_offset(&p), b.len);
    CHECK_EQ_INT(lib3dsc_feed(&p, NULL, 0, NULL), LIB3DSC_DONE);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
    /* after finish: feed is out of order, and stays so */
    st = lib3dsc_feed(&p, b.data, 1, &used);
    CHECK_EQ_INT(st, LIB3DSC_E_STATE);
    CHECK_EQ_INT(used, 0);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_E_STATE);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_STATE);
    CHECK_EQ_INT(lib3dsc_feed(&p, NULL, 0, NULL), LIB3DSC_E_STATE);
    /* finish twice */
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len, NULL), LIB3DSC_DONE);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_STATE);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_E_STATE);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_STATE);
    /* byte by byte: NEED_MORE for every byte but the last */
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    for (off = 0; off < b.len; off++) {
        st = lib3dsc_feed(&p, b.data + off, 1, NULL);
        if (st != (off + 1 == b.len ? LIB3DSC_DONE : LIB3DSC_NEED_MORE))
            break;
    }
    CHECK_EQ_INT(off, b.len);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
    tk_free(&b);
    CASE_END("feed and finish states");
}

static void expect_sticky(lib3dsc_parser *p, const tk_buf *b, lib3dsc_status code, uint32_t offset)
{
    size_t used = 99;
    CHECK_EQ_INT(lib3dsc_last_error(p)->code, code);
    CHECK_EQ_INT(lib3dsc_feed(p, b->data, b->len, &used), code);
    CHECK_EQ_INT(used, 0);
    CHECK_EQ_INT(lib3dsc_feed(p, NULL, 0, NULL), code);
    CHECK_EQ_INT(lib3dsc_finish(p), code);
    CHECK_EQ_INT(lib3dsc_finish(p), code);
    CHECK_EQ_INT(lib3dsc_last_error(p)->code, code);
    CHECK_EQ_INT(lib3dsc_last_error(p)->offset, offset);
}

static void test_sticky(void)
{
    lib3dsc_parser p;
    lib3dsc_options o;
    tk_buf b, bad;
    tk_log log;
    size_t used = 0;
    CASE_BEGIN;
    build_small(&b);
    /* not a 3DS file: fails after the first header */
    tk_init(&bad);
    tk_begin(&bad, 0x4D4E);
    tk_end(&bad);
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    CHECK_EQ_INT(lib3dsc_feed(&p, bad.data, bad.len, &used), LIB3DSC_E_NOT_3DS);
    CHECK_EQ_INT(used, 6);
    expect_sticky(&p, &b, LIB3DSC_E_NOT_3DS, 0);
    /* truncated: finish fails, then everything does */
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, 20, NULL), LIB3DSC_NEED_MORE);
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_TRUNCATED);
    expect_sticky(&p, &b, LIB3DSC_E_TRUNCATED, 20);
    /* a strict-mode error in the middle */
    memset(&o, 0, sizeof o);
    o.flags = LIB3DSC_STRICT;
    lib3dsc_init(&p, &o, ignore_event, NULL);
    {
        tk_buf t;
        tk_init(&t);
        tk_bytes(&t, b.data, b.len);
        tk_u8(&t, 0);
        CHECK_EQ_INT(lib3dsc_feed(&p, t.data, t.len, &used), LIB3DSC_E_TRAILING);
        CHECK_EQ_INT(used, b.len);
        tk_free(&t);
    }
    expect_sticky(&p, &b, LIB3DSC_E_TRAILING, (uint32_t)b.len);
    /* stopped */
    tk_log_init(&log);
    log.stop_at = 3;
    lib3dsc_init(&p, NULL, tk_log_event, &log);
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len, &used), LIB3DSC_E_STOPPED);
    expect_sticky(&p, &b, LIB3DSC_E_STOPPED, lib3dsc_offset(&p));
    CHECK_EQ_INT(log.events, 3);
    tk_log_free(&log);
    /* init clears it */
    CHECK_EQ_INT(lib3dsc_init(&p, NULL, ignore_event, NULL), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
    tk_free(&bad);
    tk_free(&b);
    CASE_END("sticky errors");
}

/* ---- SKIP ------------------------------------------------------------------ */

/* SKIP on event k gives the reference log without what the skipped chunk
 * would still have produced before its END. */
static void expect_skip(const tk_buf *b, const tk_log *ref, unsigned long k, int ignored, const char *what)
{
    tk_log got;
    lib3dsc_parser p;
    char *want = NULL;
    size_t want_len = 0;
    int fails = tk_failures;
    CHECK(k > 0);
    if (k == 0)
        return;
    tk_log_init(&got);
    got.skip_at = k;
    CHECK_EQ_INT(tk_parse(b->data, b->len, 0, 0, &got, &p), LIB3DSC_OK);
    if (ignored) {
        CHECK(same_log(&got, ref));
    } else {
        skipped_log(ref, k, &want, &want_len);
        CHECK(want != NULL);
        CHECK(want && got.len == want_len && memcmp(got.text, want, want_len) == 0);
        CHECK(got.events < ref->events);
        free(want);
    }
    /* the same whatever the piece size */
    {
        tk_log bytewise;
        tk_log_init(&bytewise);
        bytewise.skip_at = k;
        CHECK_EQ_INT(tk_parse(b->data, b->len, 1, 0, &bytewise, &p), LIB3DSC_OK);
        CHECK(same_log(&bytewise, &got));
        tk_log_free(&bytewise);
    }
    if (tk_failures != fails)
        fprintf(stderr, "  ^ SKIP on event %lu: %s\n", k, what);
    tk_log_free(&got);
}

static void test_skip(void)
{
    tk_buf b, w;
    tk_log ref, wref;
    lib3dsc_parser p;
    unsigned long k;
    CASE_BEGIN;
    build_file(&b, 100, 60, 20, 1000);
    tk_log_init(&ref);
    CHECK_EQ_INT(tk_parse(b.data, b.len, 0, 0, &ref, &p), LIB3DSC_OK);
    /* BEGIN of the object "box": its name, mesh and flag are skipped */
    k = find_event(&ref, "4000@", "> BEGIN");
    expect_skip(&b, &ref, k, 0, "BEGIN 4000");
    {
        tk_log got;
        tk_log_init(&got);
        got.skip_at = k;
        tk_parse(b.data, b.len, 0, 0, &got, &p);
        CHECK_EQ_INT(find_event(&got, "4110@", "> BEGIN"), 0);
        CHECK(find_event(&got, "str=\"cam\"", "> VALUE") > 0); /* the next object still comes */
        /* the event right after the BEGIN is its END */
        CHECK(find_event(&got, "4000@", "> END") == k + 1);
        tk_log_free(&got);
    }
    /* VALUE of the 4110: no vertex batches */
    k = find_event(&ref, "4110@", "> VALUE");
    expect_skip(&b, &ref, k, 0, "VALUE 4110");
    {
        tk_log got;
        tk_log_init(&got);
        got.skip_at = k;
        tk_parse(b.data, b.len, 0, 0, &got, &p);
        CHECK_EQ_INT(find_event(&got, "4110@", "> ARRAY"), 0);
        CHECK(find_event(&got, "4140@", "> ARRAY") > 0);
        tk_log_free(&got);
    }
    /* first ARRAY batch of the 4110: the other batches are skipped */
    expect_skip(&b, &ref, find_event(&ref, "4110@", "> ARRAY"), 0, "ARRAY 4110");
    /* the first RAW piece of the unknown chunk (1000 bytes: 3 pieces) */
    expect_skip(&b, &ref, find_event(&ref, "0999@", "> RAW"), 0, "RAW 0999");
    /* a track's VALUE: its keys are skipped */
    expect_skip(&b, &ref, find_event(&ref, "B020@", "> VALUE"), 0, "VALUE B020");
    /* the root's BEGIN: the rest of the file */
    expect_skip(&b, &ref, 1, 0, "BEGIN 4D4D");
    {
        tk_log got;
        tk_log_init(&got);
        got.skip_at = 1;
        CHECK_EQ_INT(tk_parse(b.data, b.len, 0, 0, &got, &p), LIB3DSC_OK);
        CHECK_EQ_INT(got.events, 2);
        tk_log_free(&got);
    }
    /* ignored on END */
    expect_skip(&b, &ref, find_event(&ref, "4110@", "> END"), 1, "END 4110");
    expect_skip(&b, &ref, find_event(&ref, "4000@", "> END"), 1, "END 4000");
    /* ignored on WARNING: a flag chunk with two excess bytes still gives
     * its RAW piece */
    tk_open_object(&w, "a");
    tk_begin(&w, 0x4010);
    tk_u16(&w, 0x0102);
    tk_end(&w);
    tk_end(&w);
    tk_end(&w);
    tk_end(&w);
    tk_log_init(&wref);
    CHECK_EQ_INT(tk_parse(w.data, w.len, 0, 0, &wref, &p), LIB3DSC_OK);
    k = find_event(&wref, "4010@", "> WARNING");
    expect_skip(&w, &wref, k, 1, "> WARNING");
    CHECK(find_event(&wref, "4010@", "RAW kind=2") == k + 1);
    tk_log_free(&wref);
    tk_free(&w);
    tk_log_free(&ref);
    tk_free(&b);
    CASE_END("SKIP");
}

/* ---- STOP ------------------------------------------------------------------ */

static void test_stop(void)
{
    tk_buf b;
    tk_log ref;
    lib3dsc_parser p;
    unsigned long k, bad = 0;
    CASE_BEGIN;
    build_small(&b);
    tk_log_init(&ref);
    CHECK_EQ_INT(tk_parse(b.data, b.len, 0, 0, &ref, &p), LIB3DSC_OK);
    /* STOP on every event in turn: E_STOPPED, exactly the events up to it */
    for (k = 1; k <= ref.events; k++) {
        tk_log got;
        size_t used = 0;
        lib3dsc_status st;
        tk_log_init(&got);
        got.stop_at = k;
        lib3dsc_init(&p, NULL, tk_log_event, &got);
        st = lib3dsc_feed(&p, b.data, b.len, &used);
        if (st != LIB3DSC_E_STOPPED || got.events != k || got.len != line_start(&ref, k) ||
            memcmp(got.text, ref.text, got.len) != 0 || lib3dsc_last_error(&p)->code != LIB3DSC_E_STOPPED ||
            lib3dsc_last_error(&p)->offset != used || lib3dsc_feed(&p, b.data + used, b.len - used, NULL) != st ||
            lib3dsc_finish(&p) != st || got.events != k) {
            if (bad++ == 0)
                fprintf(stderr, "STOP on event %lu: status %d, %lu events\n", k, (int)st, got.events);
        }
        tk_checks++;
        tk_log_free(&got);
    }
    CHECK_EQ_INT(bad, 0);
    /* STOP on the warning finish() gives for a file cut between chunks:
     * the root and its version chunk only (16 bytes) */
    {
        tk_log got;
        tk_log_init(&got);
        lib3dsc_init(&p, NULL, tk_log_event, &got);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data, 16, NULL), LIB3DSC_NEED_MORE);
        CHECK_EQ_INT(got.events, 4); /* BEGIN 4D4D, BEGIN, VALUE, END 0002 */
        got.stop_at = 5;
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_STOPPED);
        CHECK_EQ_INT(got.events, 5); /* the warning, and no END after it */
        CHECK_EQ_INT(find_event(&got, "WARNING", ""), 5);
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_STOPPED);
        tk_log_free(&got);
    }
    tk_log_free(&ref);
    tk_free(&b);
    CASE_END("STOP");
}

/* ---- SUSPEND ---------------------------------------------------------------- */

typedef struct susp {
    tk_log log;               /* every event, as tk_log_event writes it */
    const lib3dsc_parser *p;
    unsigned long every;      /* SUSPEND on every n-th event */
    uint32_t at;              /* lib3dsc_offset() during the last event */
    uint32_t want;            /* where the parser should stand after it */
} susp;

static lib3dsc_action susp_event(void *user, const lib3dsc_event *ev)
{
    susp *s = (susp *)user;
    tk_log_event(&s->log, ev);
    s->at = lib3dsc_offset(s->p);
    if (ev->type == LIB3DSC_EV_BEGIN)
        s->want = ev->chunk->offset + 6u; /* right after the header */
    else if (ev->type == LIB3DSC_EV_RAW)
        s->want = ev->u.raw.offset + ev->u.raw.size;
    else
        s->want = s->at;
    return s->log.events % s->every == 0 ? LIB3DSC_SUSPEND : LIB3DSC_CONTINUE;
}

/* Feed in pieces of `piece` bytes (0: everything left) with a suspension on
 * every `every`-th event; each suspension must stop feed right after that
 * event with *consumed exact, and the final log must equal ref. */
static void suspend_run(const tk_buf *b, uint32_t flags, unsigned long every, size_t piece, const tk_log *ref,
                        lib3dsc_status ref_st)
{
    susp s;
    lib3dsc_parser p;
    lib3dsc_options o;
    size_t off = 0;
    unsigned long suspensions = 0, bad = 0;
    lib3dsc_status st = LIB3DSC_NEED_MORE;
    memset(&s, 0, sizeof s);
    memset(&o, 0, sizeof o);
    tk_log_init(&s.log);
    s.p = &p;
    s.every = every;
    o.flags = flags;
    lib3dsc_init(&p, &o, susp_event, &s);
    for (;;) {
        size_t n = b->len - off, used = 0;
        uint32_t before = lib3dsc_offset(&p);
        unsigned long events = s.log.events;
        if (piece && n > piece)
            n = piece;
        st = lib3dsc_feed(&p, b->data + off, n, &used);
        off += used;
        if (st == LIB3DSC_SUSPENDED) {
            suspensions++;
            /* one event only (the one that suspended), nothing consumed
             * after it, consumed = what the offset moved */
            if (s.log.events - events < 1 || s.log.events % every != 0 || lib3dsc_offset(&p) != s.at ||
                s.at != s.want || used != (size_t)(lib3dsc_offset(&p) - before) || used > n) {
                if (bad++ == 0)
                    fprintf(stderr, "suspend every %lu, piece %lu: event %lu: offset %lu, at event %lu, "
                            "expected %lu, consumed %lu\n", every, (unsigned long)piece, s.log.events,
                            (unsigned long)lib3dsc_offset(&p), (unsigned long)s.at, (unsigned long)s.want,
                            (unsigned long)used);
            }
            continue;
        }
        if (st < 0 || off == b->len)
            break;
    }
    if (st >= 0)
        st = lib3dsc_finish(&p);
    CHECK_EQ_INT(st, ref_st);
    CHECK_EQ_INT(bad, 0);
    CHECK(suspensions >= (every == 1 ? ref->events - 1 : ref->events / every - 1));
    CHECK(same_log(&s.log, ref));
    tk_log_free(&s.log);
}

static void test_suspend(void)
{
    static const unsigned long every[] = { 1, 2, 7 };
    static const size_t pieces[] = { 0, 1, 5, 64 };
    tk_buf b;
    tk_log ref;
    lib3dsc_parser p;
    size_t i, j;
    CASE_BEGIN;
    build_file(&b, 100, 60, 20, 1000);
    tk_log_init(&ref);
    CHECK_EQ_INT(tk_parse(b.data, b.len, 0, 0, &ref, &p), LIB3DSC_OK);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++)
            suspend_run(&b, 0, every[i], pieces[j], &ref, LIB3DSC_OK);
    /* the same with the testkit's driver, in strict mode too */
    {
        tk_log got;
        tk_log_init(&got);
        got.suspend_every = 1;
        CHECK_EQ_INT(tk_parse(b.data, b.len, 3, LIB3DSC_STRICT, &got, &p), LIB3DSC_OK);
        CHECK(same_log(&got, &ref));
        tk_log_free(&got);
    }
    /* a file with warnings: a suspension on a WARNING also holds */
    {
        tk_buf w;
        tk_log wref;
        tk_init(&w);
        tk_bytes(&w, b.data, b.len);
        /* the face list names vertex 100 of 100 in face 0 */
        {
            size_t at = (size_t)(find_event(&ref, "4120@", "> BEGIN"));
            const char *line = ref.text + line_start(&ref, at - 1);
            unsigned long off = strtoul(strchr(line, '@') + 1, NULL, 10);
            w.data[off + 8] = 100;
        }
        tk_u8(&w, 0); /* and a trailing byte */
        tk_log_init(&wref);
        CHECK_EQ_INT(tk_parse(w.data, w.len, 0, 0, &wref, &p), LIB3DSC_OK);
        CHECK(find_event(&wref, "WARNING -10", "") > 0);
        CHECK(find_event(&wref, "WARNING -11", "") > 0);
        for (i = 0; i < 3; i++)
            suspend_run(&w, 0, every[i], 0, &wref, LIB3DSC_OK);
        suspend_run(&w, 0, 1, 1, &wref, LIB3DSC_OK);
        tk_log_free(&wref);
        tk_free(&w);
    }
    /* a suspension on the root's END: the feed that consumed the last byte
     * returns SUSPENDED, an empty feed then DONE */
    {
        susp s;
        memset(&s, 0, sizeof s);
        tk_log_init(&s.log);
        s.p = &p;
        s.every = ref.events;
        lib3dsc_init(&p, NULL, susp_event, &s);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len, NULL), LIB3DSC_SUSPENDED);
        CHECK_EQ_INT(lib3dsc_offset(&p), b.len);
        CHECK_EQ_INT(lib3dsc_feed(&p, NULL, 0, NULL), LIB3DSC_DONE);
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
        CHECK(same_log(&s.log, &ref));
        tk_log_free(&s.log);
    }
    tk_log_free(&ref);
    tk_free(&b);
    CASE_END("SUSPEND");
}

/* ---- offset and user ------------------------------------------------------- */

static lib3dsc_action user_event(void *user, const lib3dsc_event *ev)
{
    int *calls = (int *)user;
    (void)ev;
    ++*calls;
    return LIB3DSC_CONTINUE;
}

static void test_offset_user(void)
{
    lib3dsc_parser p;
    tk_buf b;
    int calls = 0;
    size_t off;
    CASE_BEGIN;
    build_small(&b);
    lib3dsc_init(&p, NULL, user_event, &calls);
    CHECK(lib3dsc_user(&p) == &calls);
    for (off = 0; off < b.len; off += 13) {
        size_t n = b.len - off < 13 ? b.len - off : 13;
        lib3dsc_feed(&p, b.data + off, n, NULL);
        CHECK_EQ_INT(lib3dsc_offset(&p), off + n);
    }
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_offset(&p), b.len);
    CHECK(calls > 10); /* the user pointer reached the callback */
    CHECK(lib3dsc_user(&p) == &calls);
    lib3dsc_init(&p, NULL, user_event, NULL);
    CHECK(lib3dsc_user(&p) == NULL);
    CHECK_EQ_INT(lib3dsc_offset(&p), 0);
    /* after an error the offset stays where the error stopped the parser */
    {
        static const uint8_t text[] = "Turbo C Project File";
        lib3dsc_init(&p, NULL, ignore_event, NULL);
        CHECK_EQ_INT(lib3dsc_feed(&p, text, sizeof text, NULL), LIB3DSC_E_NOT_3DS);
        CHECK_EQ_INT(lib3dsc_offset(&p), 6);
    }
    tk_free(&b);
    CASE_END("offset and user");
}

/* ---- strings and formatting -------------------------------------------------- */

static void test_strerror(void)
{
    const char *s[20];
    int code, i, j, n = 0;
    CASE_BEGIN;
    if (!TK_NAMES) { /* no texts: "" for every code */
        for (code = -99; code <= 99; code++)
            CHECK_EQ_STR(lib3dsc_strerror((lib3dsc_status)code), "");
        CASE_END("lib3dsc_strerror");
        return;
    }
    for (code = LIB3DSC_E_IO; code <= LIB3DSC_DONE; code++) {
        s[n] = lib3dsc_strerror((lib3dsc_status)code);
        CHECK(s[n] != NULL && s[n][0] != 0);
        n++;
    }
    CHECK_EQ_INT(n, 19);
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            CHECK(strcmp(s[i], s[j]) != 0);
    /* an unknown code still gets a text, not one of the others */
    {
        const char *u = lib3dsc_strerror((lib3dsc_status)-99);
        CHECK(u != NULL && u[0] != 0);
        for (i = 0; i < n; i++)
            CHECK(strcmp(u, s[i]) != 0);
        CHECK(lib3dsc_strerror((lib3dsc_status)99)[0] != 0);
    }
    CASE_END("lib3dsc_strerror");
}

/* Every buffer size from 0 to full+2: the return is the full length, the
 * text a NUL-terminated prefix, nothing written past n. */
static void check_bounded(const char *full, size_t (*fmt)(const void *arg, char *buf, size_t n), const void *arg)
{
    size_t len = strlen(full), n, bad = 0;
    char buf[300];
    for (n = 0; n <= len + 2 && n + 8 < sizeof buf; n++) {
        size_t r, want = n ? (n - 1 < len ? n - 1 : len) : 0;
        memset(buf, '#', sizeof buf);
        r = fmt(arg, buf, n);
        if (r != len)
            bad++;
        else if (n == 0 && buf[0] != '#')
            bad++;
        else if (n > 0 && (strncmp(buf, full, want) != 0 || buf[want] != 0))
            bad++;
        else if (buf[n] != '#' || buf[n + 1] != '#')
            bad++;
        tk_checks++;
    }
    CHECK_EQ_INT(bad, 0);
    /* and with no buffer at all */
    CHECK_EQ_INT(fmt(arg, NULL, 0), len);
    CHECK_EQ_INT(fmt(arg, NULL, 10), len);
}

typedef struct path_arg {
    const uint16_t *ids;
    size_t count;
} path_arg;

static size_t fmt_path(const void *arg, char *buf, size_t n)
{
    const path_arg *a = (const path_arg *)arg;
    return lib3dsc_format_path(a->ids, a->count, buf, n);
}

static size_t fmt_error(const void *arg, char *buf, size_t n)
{
    return lib3dsc_format_error((const lib3dsc_error *)arg, buf, n);
}

static void test_format(void)
{
    static const uint16_t ids[] = { 0x4D4D, 0x3D3D, 0x4000, 0x4100, 0x4120, 0x0002, 0xB00A };
    lib3dsc_error e;
    path_arg pa;
    char buf[300];
    CASE_BEGIN;
    pa.ids = ids;
    pa.count = 7;
    CHECK_EQ_INT(lib3dsc_format_path(ids, 7, buf, sizeof buf), 34);
    CHECK_EQ_STR(buf, "4D4D/3D3D/4000/4100/4120/0002/B00A");
    check_bounded("4D4D/3D3D/4000/4100/4120/0002/B00A", fmt_path, &pa);
    pa.count = 1;
    check_bounded("4D4D", fmt_path, &pa);
    pa.count = 0;
    buf[0] = 'x';
    CHECK_EQ_INT(lib3dsc_format_path(ids, 0, buf, sizeof buf), 0);
    CHECK_EQ_STR(buf, "");
    check_bounded("", fmt_path, &pa);

    memset(&e, 0, sizeof e);
    e.code = LIB3DSC_E_INDEX;
    e.offset = 52;
    e.depth = 5;
    memcpy(e.path, ids, 5 * sizeof ids[0]);
    e.message = "face index beyond the vertex count";
    CHECK_EQ_INT(lib3dsc_format_error(&e, buf, sizeof buf), 78);
    CHECK_EQ_STR(buf, "offset 52 (0x34): 4D4D/3D3D/4000/4100/4120: face index beyond the vertex count");
    check_bounded("offset 52 (0x34): 4D4D/3D3D/4000/4100/4120: face index beyond the vertex count", fmt_error,
                  &e);
    /* no path; the largest offset */
    e.depth = 0;
    e.offset = 0xFFFFFFFFu;
    e.message = "bytes after the root chunk";
    lib3dsc_format_error(&e, buf, sizeof buf);
    CHECK_EQ_STR(buf, "offset 4294967295 (0xFFFFFFFF): -: bytes after the root chunk");
    check_bounded("offset 4294967295 (0xFFFFFFFF): -: bytes after the root chunk", fmt_error, &e);
    /* no message: the status text */
    e.offset = 0;
    e.message = NULL;
    e.code = LIB3DSC_E_TRUNCATED;
    lib3dsc_format_error(&e, buf, sizeof buf);
    {
        char want[200];
        snprintf(want, sizeof want, "offset 0 (0x0): -: %s", TK_TEXT(lib3dsc_strerror(LIB3DSC_E_TRUNCATED), "error -6"));
        CHECK_EQ_STR(buf, want);
    }
    /* no error: an empty string */
    buf[0] = 'x';
    CHECK_EQ_INT(lib3dsc_format_error(NULL, buf, sizeof buf), 0);
    CHECK_EQ_STR(buf, "");
    /* a real one from the parser */
    {
        lib3dsc_parser p;
        static const uint8_t root0[] = { 0x4D, 0x4D, 0, 0, 0, 0 };
        lib3dsc_init(&p, NULL, ignore_event, NULL);
        CHECK_EQ_INT(lib3dsc_parse_buffer(&p, root0, sizeof root0), LIB3DSC_E_HEADER);
        lib3dsc_format_error(lib3dsc_last_error(&p), buf, sizeof buf);
        CHECK_EQ_STR(buf, TK_TEXT("offset 0 (0x0): 4D4D: chunk length under 6", "offset 0 (0x0): 4D4D: error -4"));
        check_bounded(TK_TEXT("offset 0 (0x0): 4D4D: chunk length under 6", "offset 0 (0x0): 4D4D: error -4"),
                      fmt_error, lib3dsc_last_error(&p));
    }
    CASE_END("format_error and format_path");
}

/* ---- batch_buffer ------------------------------------------------------------ */

enum { N_ARRAYS = 6 };
static const uint16_t array_ids[N_ARRAYS] = { 0x4110, 0x4140, 0x4120, 0x4130, 0x4150, 0xB020 };

/* Arrays flattened: their elements concatenated, whatever the batches. */
typedef struct flat {
    tk_log other;             /* every non-ARRAY event */
    tk_buf data[N_ARRAYS];    /* each array's elements, concatenated */
    unsigned long batches[N_ARRAYS];
    uint32_t max_count[N_ARRAYS];
    uint32_t next[N_ARRAYS];  /* index the next batch must start at */
    int bad;
} flat;

static void flat_init(flat *f)
{
    size_t i;
    memset(f, 0, sizeof *f);
    tk_log_init(&f->other);
    for (i = 0; i < N_ARRAYS; i++)
        tk_init(&f->data[i]);
}

static void flat_free(flat *f)
{
    size_t i;
    tk_log_free(&f->other);
    for (i = 0; i < N_ARRAYS; i++)
        tk_free(&f->data[i]);
}

static lib3dsc_action flat_event(void *user, const lib3dsc_event *ev)
{
    flat *f = (flat *)user;
    const lib3dsc_array *a = &ev->u.array;
    size_t k, i;
    if (ev->type != LIB3DSC_EV_ARRAY)
        return tk_log_event(&f->other, ev);
    for (k = 0; k < N_ARRAYS && array_ids[k] != ev->chunk->id; k++) {
    }
    if (k == N_ARRAYS)
        return LIB3DSC_CONTINUE;
    if (a->first == 0)
        f->next[k] = 0;
    if (a->first != f->next[k] || a->count == 0 || a->first + a->count > a->total)
        f->bad = 1;
    f->next[k] = a->first + a->count;
    f->batches[k]++;
    if (a->count > f->max_count[k])
        f->max_count[k] = a->count;
    switch (k) {
    case 0: tk_bytes(&f->data[k], a->data.f32, 12u * a->count); break;
    case 1: tk_bytes(&f->data[k], a->data.f32, 8u * a->count); break;
    case 2: tk_bytes(&f->data[k], a->data.u16, 8u * a->count); break;
    case 3: tk_bytes(&f->data[k], a->data.u16, 2u * a->count); break;
    case 4: tk_bytes(&f->data[k], a->data.u32, 4u * a->count); break;
    default:
        for (i = 0; i < a->count; i++) {
            const lib3dsc_key *key = &a->data.keys[i];
            tk_u32(&f->data[k], key->frame);
            tk_u16(&f->data[k], key->spline_flags);
            tk_bytes(&f->data[k], &key->tension, 5 * sizeof(float));
            tk_bytes(&f->data[k], key->value, sizeof key->value);
        }
        break;
    }
    return LIB3DSC_CONTINUE;
}

static lib3dsc_status flat_parse(flat *f, const tk_buf *b, void *buffer, size_t size, size_t piece)
{
    lib3dsc_parser p;
    lib3dsc_options o;
    size_t off = 0;
    lib3dsc_status st = LIB3DSC_NEED_MORE;
    memset(&o, 0, sizeof o);
    o.batch_buffer = buffer;
    o.batch_buffer_size = size;
    flat_init(f);
    if (lib3dsc_init(&p, &o, flat_event, f) != LIB3DSC_OK)
        return LIB3DSC_E_ARG;
    if (!piece)
        piece = b->len;
    while (off < b->len && st >= 0) {
        size_t n = b->len - off < piece ? b->len - off : piece;
        st = lib3dsc_feed(&p, b->data + off, n, NULL);
        off += n;
    }
    return st < 0 ? st : lib3dsc_finish(&p);
}

static int same_flat(const flat *a, const flat *b)
{
    size_t i;
    if (!same_log(&a->other, &b->other))
        return 0;
    for (i = 0; i < N_ARRAYS; i++)
        if (a->data[i].len != b->data[i].len || memcmp(a->data[i].data, b->data[i].data, a->data[i].len) != 0)
            return 0;
    return 1;
}

static void test_batch_buffer(void)
{
    /* aligned for floats and pointers */
    static union { double d; void *p; uint8_t b[65536]; } big, small;
    static const unsigned totals[N_ARRAYS] = { 1000, 1000, 300, 300, 300, 100 };
    static const size_t out_size[N_ARRAYS] = { 12, 8, 8, 2, 4, sizeof(lib3dsc_key) };
    tk_buf b;
    flat def, large, bytewise, tiny;
    tk_log ref, same;
    lib3dsc_parser p;
    size_t k;
    CASE_BEGIN;
    build_file(&b, 1000, 300, 100, 10);
    CHECK_EQ_INT(flat_parse(&def, &b, NULL, 0, 0), LIB3DSC_OK);
    CHECK_EQ_INT(flat_parse(&large, &b, big.b, sizeof big.b, 0), LIB3DSC_OK);
    CHECK_EQ_INT(flat_parse(&bytewise, &b, big.b, sizeof big.b, 1), LIB3DSC_OK);
    CHECK_EQ_INT(def.bad, 0);
    CHECK_EQ_INT(large.bad, 0);
    /* the same elements and other events, in fewer, larger batches */
    CHECK(same_flat(&def, &large));
    CHECK(same_flat(&large, &bytewise));
    for (k = 0; k < N_ARRAYS; k++) {
        unsigned long cap = (unsigned long)(LIB3DSC_SCRATCH_SIZE / out_size[k]);
        CHECK_EQ_INT(def.data[k].len, totals[k] * (k == 5 ? 42u : out_size[k]));
        CHECK_EQ_INT(def.batches[k], (totals[k] + cap - 1) / cap);
        CHECK_EQ_INT(def.max_count[k], cap < totals[k] ? cap : totals[k]);
        CHECK_EQ_INT(large.batches[k], 1);
        CHECK_EQ_INT(large.max_count[k], totals[k]);
        CHECK_EQ_INT(bytewise.batches[k], 1);
    }
    printf("batches for %u vertices: %lu by default, %lu with a 64 KiB buffer\n", totals[0], def.batches[0],
           large.batches[0]);
    /* a buffer of 1 KiB: batches of what fits */
    CHECK_EQ_INT(flat_parse(&tiny, &b, small.b, 1024, 0), LIB3DSC_OK);
    CHECK(same_flat(&def, &tiny));
    CHECK_EQ_INT(tiny.max_count[0], 1024 / 12);
    CHECK_EQ_INT(tiny.batches[0], (1000 + 1024 / 12 - 1) / (1024 / 12));
    flat_free(&tiny);
    /* a buffer no larger than the parser's own, or NULL with a size: ignored,
     * the very same events */
    tk_log_init(&ref);
    CHECK_EQ_INT(tk_parse(b.data, b.len, 0, 0, &ref, &p), LIB3DSC_OK);
    {
        static const size_t sizes[] = { LIB3DSC_SCRATCH_SIZE, 100, 0 };
        for (k = 0; k < 4; k++) {
            lib3dsc_options o;
            memset(&o, 0, sizeof o);
            o.batch_buffer = k < 3 ? (void *)small.b : NULL;
            o.batch_buffer_size = k < 3 ? sizes[k] : 65536;
            tk_log_init(&same);
            CHECK_EQ_INT(lib3dsc_init(&p, &o, tk_log_event, &same), LIB3DSC_OK);
            CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
            CHECK(same_log(&same, &ref));
            tk_log_free(&same);
        }
    }
    tk_log_free(&ref);
    flat_free(&def);
    flat_free(&large);
    flat_free(&bytewise);
    tk_free(&b);
    CASE_END("batch_buffer");
}

/* ---- parse_buffer and parse_reader -------------------------------------------- */

#define NEVER ((size_t)-1)

typedef struct reader {
    const uint8_t *data;
    size_t len, off;
    size_t step;       /* at most this many bytes per call */
    size_t fail_at;    /* return an error once off reaches this (NEVER: never) */
    unsigned long calls;
} reader;

static long read_cb(void *ctx, void *buf, size_t n)
{
    reader *r = (reader *)ctx;
    size_t k = r->len - r->off;
    r->calls++;
    if (r->off >= r->fail_at)
        return -1;
    if (k > n)
        k = n;
    if (k > r->step)
        k = r->step;
    memcpy(buf, r->data + r->off, k);
    r->off += k;
    return (long)k;
}

static lib3dsc_status reader_parse(const tk_buf *b, size_t step, size_t fail_at, size_t bufsize, uint32_t flags,
                                   unsigned long suspend_every, tk_log *log, lib3dsc_parser *p)
{
    static uint8_t buf[8192];
    reader r;
    lib3dsc_options o;
    memset(&r, 0, sizeof r);
    memset(&o, 0, sizeof o);
    r.data = b->data;
    r.len = b->len;
    r.step = step;
    r.fail_at = fail_at;
    o.flags = flags;
    tk_log_init(log);
    log->suspend_every = suspend_every;
    lib3dsc_init(p, &o, tk_log_event, log);
    return lib3dsc_parse_reader(p, read_cb, &r, buf, bufsize);
}

static void test_parse_buffer(void)
{
    tk_buf b;
    tk_log ref, got;
    lib3dsc_parser p;
    CASE_BEGIN;
    build_small(&b);
    tk_log_init(&ref);
    CHECK_EQ_INT(tk_parse(b.data, b.len, 0, 0, &ref, &p), LIB3DSC_OK);
    tk_log_init(&got);
    lib3dsc_init(&p, NULL, tk_log_event, &got);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
    CHECK(same_log(&got, &ref));
    CHECK_EQ_INT(lib3dsc_feed(&p, b.data, 1, NULL), LIB3DSC_E_STATE); /* it finished */
    tk_log_free(&got);
    /* errors come back as they are */
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len - 1), LIB3DSC_E_TRUNCATED);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, b.len - 1);
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, NULL, 0), LIB3DSC_E_TRUNCATED);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, "x", 1), LIB3DSC_E_TRUNCATED);
    /* a suspension: SUSPENDED; the caller feeds the rest and finishes */
    tk_log_init(&got);
    got.suspend_every = 5;
    lib3dsc_init(&p, NULL, tk_log_event, &got);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_SUSPENDED);
    CHECK_EQ_INT(got.events, 5);
    {
        lib3dsc_status st;
        do {
            uint32_t off = lib3dsc_offset(&p);
            st = lib3dsc_feed(&p, b.data + off, b.len - off, NULL);
        } while (st == LIB3DSC_SUSPENDED);
        CHECK_EQ_INT(st, LIB3DSC_DONE);
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
    }
    CHECK(same_log(&got, &ref));
    tk_log_free(&got);
    tk_log_free(&ref);
    tk_free(&b);
    CASE_END("parse_buffer");
}

static void test_parse_reader(void)
{
    static uint8_t buf[16];
    tk_buf b, cut;
    tk_log ref, got;
    lib3dsc_parser p;
    reader r;
    CASE_BEGIN;
    build_small(&b);
    tk_log_init(&ref);
    CHECK_EQ_INT(tk_parse(b.data, b.len, 0, 0, &ref, &p), LIB3DSC_OK);
    /* a reader that gives one byte a time, into buffers of several sizes */
    CHECK_EQ_INT(reader_parse(&b, 1, NEVER, 4096, 0, 0, &got, &p), LIB3DSC_OK);
    CHECK(same_log(&got, &ref));
    tk_log_free(&got);
    CHECK_EQ_INT(reader_parse(&b, 1000000, NEVER, 1, 0, 0, &got, &p), LIB3DSC_OK);
    CHECK(same_log(&got, &ref));
    tk_log_free(&got);
    CHECK_EQ_INT(reader_parse(&b, 7, NEVER, 4096, LIB3DSC_STRICT, 0, &got, &p), LIB3DSC_OK);
    CHECK(same_log(&got, &ref));
    tk_log_free(&got);
    CHECK_EQ_INT(reader_parse(&b, 1000000, NEVER, 8192, 0, 0, &got, &p), LIB3DSC_OK);
    CHECK(same_log(&got, &ref));
    tk_log_free(&got);
    /* read errors: E_IO, on the first call or in the middle */
    CHECK_EQ_INT(reader_parse(&b, 1, 0, 4096, 0, 0, &got, &p), LIB3DSC_E_IO);
    CHECK_EQ_INT(got.events, 0);
    tk_log_free(&got);
    CHECK_EQ_INT(reader_parse(&b, 64, 100, 4096, 0, 0, &got, &p), LIB3DSC_E_IO);
    CHECK(got.events > 0);
    /* recorded as the sticky error, at the offset reached */
    CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_E_IO);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, 128); /* two reads of 64 bytes got through */
    CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_IO);
    tk_log_free(&got);
    /* the parser's own errors come back */
    tk_init(&cut);
    tk_bytes(&cut, b.data, b.len - 3);
    CHECK_EQ_INT(reader_parse(&cut, 5, NEVER, 4096, 0, 0, &got, &p), LIB3DSC_E_TRUNCATED);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, b.len - 3);
    tk_log_free(&got);
    tk_free(&cut);
    tk_init(&cut);
    tk_bytes(&cut, "Turbo C Project File", 20);
    CHECK_EQ_INT(reader_parse(&cut, 3, NEVER, 4096, 0, 0, &got, &p), LIB3DSC_E_NOT_3DS);
    tk_log_free(&got);
    tk_free(&cut);
    /* bad arguments */
    lib3dsc_init(&p, NULL, ignore_event, NULL);
    memset(&r, 0, sizeof r);
    r.data = b.data;
    r.len = b.len;
    r.step = 1;
    CHECK_EQ_INT(lib3dsc_parse_reader(NULL, read_cb, &r, buf, sizeof buf), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_parse_reader(&p, NULL, &r, buf, sizeof buf), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_parse_reader(&p, read_cb, &r, NULL, sizeof buf), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_parse_reader(&p, read_cb, &r, buf, 0), LIB3DSC_E_ARG);
    CHECK_EQ_INT(r.calls, 0);
    /* "A suspension is resumed at once": a callback that suspends must not
     * change the result, however the reader splits the input */
    {
        static const unsigned long every[] = { 1, 3, 1000000 };
        static const size_t steps[] = { 1, 7, 1000000 };
        size_t i, j, bad = 0;
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                lib3dsc_status st = reader_parse(&b, steps[j], NEVER, 4096, 0, every[i], &got, &p);
                tk_checks++;
                if (st != LIB3DSC_OK || !same_log(&got, &ref)) {
                    bad++;
                    fprintf(stderr, "parse_reader, suspend every %lu, reads of %lu: status %d after %lu of %lu "
                            "events\n", every[i], (unsigned long)steps[j], (int)st, got.events, ref.events);
                }
                tk_log_free(&got);
            }
        CHECK_EQ_INT(bad, 0);
    }
    tk_log_free(&ref);
    tk_free(&b);
    CASE_END("parse_reader");
}

/* ---- the chunk table, briefly (test_chunks has the rest) ---------------------- */

static void test_table(void)
{
    size_t n = 0;
    const lib3dsc_chunk_info *t = lib3dsc_chunk_table(&n);
    CASE_BEGIN;
    CHECK(t != NULL && n > 200);
    CHECK_EQ_STR(lib3dsc_chunk_name(0x4110), TK_TEXT("POINT_ARRAY", "4110"));
    CHECK_EQ_STR(lib3dsc_chunk_name(0x0999), "UNKNOWN");
    CHECK(lib3dsc_chunk_lookup(0x0999) == NULL);
    CHECK(lib3dsc_chunk_lookup(0x4D4D) != NULL && lib3dsc_chunk_lookup(0x4D4D)->id == 0x4D4D);
    CHECK(lib3dsc_chunk_allowed_in(0x4D4D, 0));
    CHECK(lib3dsc_chunk_allowed_in(0x4110, 0x4100));
    CHECK(!lib3dsc_chunk_allowed_in(0x4110, 0x4000));
    CHECK(!lib3dsc_chunk_allowed_in(0x0999, 0x4D4D));
    CASE_END("chunk table");
}

/* The sizes of the public structs a caller allocates: exact on x86-64
 * (the figures the docs give), within the firmware budget anywhere else.
 * A change here changes the ABI. */
static void test_sizeof(void)
{
    CASE_BEGIN;
#if defined(__x86_64__) && defined(__LP64__)
    CHECK_EQ_INT(sizeof(lib3dsc_parser), 872);
    CHECK_EQ_INT(sizeof(lib3dsc_writer), 968);
    CHECK_EQ_INT(sizeof(lib3dsc_event), 104);
    CHECK_EQ_INT(sizeof(lib3dsc_key), 56);
#else
    CHECK(sizeof(lib3dsc_parser) <= 1024);
    CHECK(sizeof(lib3dsc_writer) <= 1024);
    CHECK(sizeof(lib3dsc_event) <= 104);
    CHECK(sizeof(lib3dsc_key) <= 56);
#endif
    CASE_END("sizeof");
}

int main(void)
{
    test_init();
    test_states();
    test_sticky();
    test_skip();
    test_stop();
    test_suspend();
    test_offset_user();
    test_strerror();
    test_format();
    test_batch_buffer();
    test_parse_buffer();
    test_parse_reader();
    test_table();
    test_sizeof();
    return tk_finish("test_api");
}
