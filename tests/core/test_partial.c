/* SPDX-License-Identifier: BSD-3-Clause */
/* Parses that need not see every byte: for each file, every chunk parsed on
 * its own from its offset (lib3dsc_start_inside) logs exactly what the whole
 * parse logged for it; a parse that skips chunks gives the same log fed
 * every byte or through lib3dsc_parse_seekable, which seeks over them and
 * reads less; and the starts that cannot be, refused with their errors. */
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

#define MAX_STARTS 4096

/* A chunk of the whole parse, and the part of its log that is its own. */
typedef struct start {
    lib3dsc_span path[LIB3DSC_MAX_DEPTH];
    unsigned depth;
    uint32_t offset;
    size_t log_from, log_to; /* log_to 0: still open when the parse ended */
} start;

typedef struct survey {
    tk_log log;
    size_t after_last;      /* log length after the last event that was not a warning */
    lib3dsc_span open[LIB3DSC_MAX_DEPTH + 1];
    int startable[LIB3DSC_MAX_DEPTH + 1]; /* a parse can start inside open[0..i] */
    size_t open_start[LIB3DSC_MAX_DEPTH + 1]; /* its start + 1, or 0 */
    start starts[MAX_STARTS];
    size_t nstarts;
} survey;

static int can_start_inside(const lib3dsc_chunk *c)
{
    /* a chunk the table places there whose payload may hold sub-chunks:
     * what lib3dsc_start_inside accepts as an ancestor */
    return c->info && lib3dsc_start_allowed_in(c->id, c->parent_id);
}

static lib3dsc_action survey_event(void *user, const lib3dsc_event *ev)
{
    survey *s = (survey *)user;
    const lib3dsc_chunk *c = ev->chunk;
    size_t before = s->log.len;
    lib3dsc_action a;
    if (ev->type == LIB3DSC_EV_BEGIN) {
        unsigned d = c->depth;
        s->open[d].id = c->id;
        s->open[d].offset = c->offset;
        s->open[d].length = c->length;
        s->open_start[d] = 0;
        s->startable[d] = can_start_inside(c) && (d == 0 || s->startable[d - 1]);
        if (d > 0 && s->startable[d - 1] && s->nstarts < MAX_STARTS) {
            start *st = &s->starts[s->nstarts++];
            memcpy(st->path, s->open, d * sizeof st->path[0]);
            st->depth = d;
            st->offset = c->offset;
            st->log_from = s->after_last; /* a warning about the chunk comes before its BEGIN */
            st->log_to = 0;
            s->open_start[d] = s->nstarts;
        }
    }
    a = tk_log_event(&s->log, ev);
    if (ev->type != LIB3DSC_EV_WARNING)
        s->after_last = s->log.len;
    if (ev->type == LIB3DSC_EV_END && s->open_start[c->depth])
        s->starts[s->open_start[c->depth] - 1].log_to = s->log.len;
    (void)before;
    return a;
}

/* Feed from offset in pieces of piece bytes until the parse is done. */
static lib3dsc_status feed_from(lib3dsc_parser *p, const uint8_t *data, size_t len, size_t offset,
                                size_t piece)
{
    lib3dsc_status st = LIB3DSC_NEED_MORE;
    size_t off = offset;
    while (off < len && st != LIB3DSC_DONE) {
        size_t n = len - off < piece ? len - off : piece, used = 0;
        st = lib3dsc_feed(p, data + off, n, &used);
        off += used;
        if (st < 0)
            return st;
    }
    return lib3dsc_finish(p);
}

static void check_starts(const char *path, const uint8_t *data, size_t len, uint32_t flags)
{
    static survey s;
    lib3dsc_options opt;
    lib3dsc_parser p;
    lib3dsc_status whole;
    lib3dsc_error whole_err;
    size_t i, compared = 0;
    memset(&s, 0, sizeof s);
    memset(&opt, 0, sizeof opt);
    opt.flags = flags;
    tk_log_init(&s.log);
    lib3dsc_init(&p, &opt, survey_event, &s);
    whole = tk_feed_all(&p, data, len, 0);
    whole_err = *lib3dsc_last_error(&p);
    for (i = 0; i < s.nstarts; i++) {
        const start *st = &s.starts[i];
        size_t piece;
        for (piece = 7; piece <= len; piece = piece == 7 ? len : len + 1) {
            tk_log got;
            lib3dsc_status r;
            size_t want_len = (st->log_to ? st->log_to : s.log.len) - st->log_from;
            tk_log_init(&got);
            lib3dsc_init(&p, &opt, tk_log_event, &got);
            CHECK_EQ_INT(lib3dsc_start_inside(&p, st->path, st->depth, st->offset), LIB3DSC_OK);
            r = feed_from(&p, data, len, st->offset, piece);
            if (got.len != want_len || (want_len && memcmp(got.text, s.log.text + st->log_from, want_len) != 0)) {
                fprintf(stderr, "%s: flags %u: the chunk at %lu parsed on its own logs other events than in "
                        "the whole parse (piece %lu)\n", path, (unsigned)flags, (unsigned long)st->offset,
                        (unsigned long)piece);
                tk_failures++;
            }
            if (st->log_to) {
                CHECK_EQ_INT(r, LIB3DSC_OK);
            } else { /* the whole parse failed inside it: so does this one, at the same byte */
                CHECK_EQ_INT(r, whole);
                CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, whole_err.offset);
            }
            tk_log_free(&got);
            compared++;
        }
    }
    /* every file has chunks inside its root, and a parse that fails inside
     * one leaves it open */
    CHECK(s.nstarts > 0 || whole < 0);
    if (whole == LIB3DSC_OK)
        for (i = 0; i < s.nstarts; i++)
            CHECK(s.starts[i].log_to != 0);
    tk_checks += compared;
    tk_log_free(&s.log);
}

/* ---- skipping: fed, or seeked over ---- */

typedef struct memsrc {
    const uint8_t *data;
    size_t len, pos;
    size_t read_bytes;
    unsigned long seeks;
    size_t piece; /* at most this much per read */
} memsrc;

static long mem_read(void *ctx, void *buf, size_t n)
{
    memsrc *m = (memsrc *)ctx;
    size_t k = m->len - m->pos;
    if (k > n)
        k = n;
    if (k > m->piece)
        k = m->piece;
    memcpy(buf, m->data + m->pos, k);
    m->pos += k;
    m->read_bytes += k;
    return (long)k;
}

static int mem_seek(void *ctx, uint32_t offset)
{
    memsrc *m = (memsrc *)ctx;
    if (offset > m->len)
        return 1;
    m->pos = offset;
    m->seeks++;
    return 0;
}

/* Logs, and skips every chunk whose payload a header pass does without:
 * arrays after their count, unknown chunks, materials. */
static lib3dsc_action skipping_event(void *user, const lib3dsc_event *ev)
{
    lib3dsc_action a = tk_log_event(user, ev);
    const lib3dsc_chunk *c = ev->chunk;
    if (a != LIB3DSC_CONTINUE || !c)
        return a;
    if (ev->type == LIB3DSC_EV_VALUE &&
        (c->id == LIB3DSC_CHUNK_POINT_ARRAY || c->id == LIB3DSC_CHUNK_FACE_ARRAY || c->id == LIB3DSC_CHUNK_TEX_VERTS))
        return LIB3DSC_SKIP;
    if (ev->type == LIB3DSC_EV_BEGIN && (!c->info || c->id == LIB3DSC_CHUNK_MAT_ENTRY))
        return LIB3DSC_SKIP;
    return LIB3DSC_CONTINUE;
}

static void check_seekable(const char *path, const uint8_t *data, size_t len, uint32_t flags)
{
    static uint8_t buf[4096];
    static const size_t pieces[] = { 1, 13, 4096 };
    lib3dsc_options opt;
    lib3dsc_parser p;
    tk_log ref;
    lib3dsc_status ref_st;
    lib3dsc_error ref_err;
    size_t i;
    memset(&opt, 0, sizeof opt);
    opt.flags = flags;
    tk_log_init(&ref);
    lib3dsc_init(&p, &opt, skipping_event, &ref);
    ref_st = tk_feed_all(&p, data, len, 0);
    ref_err = *lib3dsc_last_error(&p);
    for (i = 0; i < sizeof pieces / sizeof pieces[0]; i++) {
        tk_log got;
        memsrc m;
        lib3dsc_status st;
        memset(&m, 0, sizeof m);
        m.data = data;
        m.len = len;
        m.piece = pieces[i];
        tk_log_init(&got);
        lib3dsc_init(&p, &opt, skipping_event, &got);
        st = lib3dsc_parse_seekable(&p, mem_read, mem_seek, &m, buf, sizeof buf);
        CHECK_EQ_INT(st, ref_st);
        if (ref_st < 0) {
            CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, ref_err.offset);
            CHECK_EQ_INT(lib3dsc_last_error(&p)->code, ref_err.code);
        }
        if (got.len != ref.len || (ref.len && memcmp(got.text, ref.text, ref.len) != 0)) {
            fprintf(stderr, "%s: flags %u: skipping by seek logs other events than feeding every byte "
                    "(reads of %lu)\n", path, (unsigned)flags, (unsigned long)pieces[i]);
            tk_failures++;
        }
        CHECK(m.read_bytes <= len);
        if (m.seeks)
            CHECK(m.read_bytes < len);
        tk_log_free(&got);
    }
    tk_log_free(&ref);
}

/* ---- the skip calls and the refused starts, on hand-made bytes ---- */

static lib3dsc_action skip_mesh_arrays(void *user, const lib3dsc_event *ev)
{
    lib3dsc_action a = tk_log_event(user, ev);
    if (ev->type == LIB3DSC_EV_VALUE && ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY) {
        tk_log *l = (tk_log *)user;
        l->suspend_every = 0;
        return LIB3DSC_SKIP;
    }
    return a;
}

static int failing_seek(void *ctx, uint32_t offset)
{
    (void)ctx;
    (void)offset;
    return -1;
}

static void build_file(tk_buf *b)
{
    int i;
    tk_open_object(b, "box");
    tk_begin(b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    tk_begin(b, LIB3DSC_CHUNK_POINT_ARRAY);
    tk_u16(b, 100);
    for (i = 0; i < 300; i++)
        tk_f32(b, (float)i);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_FACE_ARRAY);
    tk_u16(b, 1);
    tk_u16(b, 0); tk_u16(b, 1); tk_u16(b, 2); tk_u16(b, 7);
    tk_end(b);
    tk_end(b); /* 4100 */
    tk_end(b); /* 4000 */
    tk_begin(b, LIB3DSC_CHUNK_NAMED_OBJECT);
    tk_str(b, "second");
    tk_end(b);
    tk_end(b); /* 3D3D */
    tk_end(b); /* 4D4D */
}

static void test_skip_calls(void)
{
    CASE_BEGIN;
    tk_buf b;
    tk_log ref, got;
    lib3dsc_parser p;
    size_t used = 0;
    lib3dsc_status st;
    uint32_t pending, point_array_end;
    tk_init(&b);
    build_file(&b);
    tk_log_init(&ref);
    lib3dsc_init(&p, NULL, skip_mesh_arrays, &ref);
    CHECK_EQ_INT(tk_feed_all(&p, b.data, b.len, 0), LIB3DSC_OK);

    /* feed up to the point array's count: the SKIP leaves 1200 bytes pending */
    tk_log_init(&got);
    lib3dsc_init(&p, NULL, skip_mesh_arrays, &got);
    CHECK_EQ_INT(lib3dsc_skip_pending(&p), 0);
    CHECK_EQ_INT(lib3dsc_skip(&p, 1), LIB3DSC_E_ARG);
    /* 4D4D 3D3D 4000 "box\0" 4100 4110 count */
    st = lib3dsc_feed(&p, b.data, 6 + 6 + 6 + 4 + 6 + 6 + 2, &used);
    CHECK_EQ_INT(st, LIB3DSC_NEED_MORE);
    pending = lib3dsc_skip_pending(&p);
    CHECK_EQ_INT(pending, 1200);
    point_array_end = lib3dsc_offset(&p) + pending;
    CHECK_EQ_INT(lib3dsc_skip(&p, pending + 1), LIB3DSC_E_ARG); /* not sticky */
    CHECK_EQ_INT(lib3dsc_skip(&p, 200), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_skip_pending(&p), 1000);
    CHECK_EQ_INT(lib3dsc_skip(&p, 1000), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_offset(&p), point_array_end);
    CHECK_EQ_INT(lib3dsc_skip_pending(&p), 0);
    CHECK_EQ_INT(tk_feed_all(&p, b.data + point_array_end, b.len - point_array_end, 0), LIB3DSC_OK);
    CHECK(got.len == ref.len && (ref.len == 0 || memcmp(got.text, ref.text, ref.len) == 0));
    CHECK_EQ_INT(lib3dsc_skip_pending(NULL), 0);
    CHECK_EQ_INT(lib3dsc_skip(NULL, 0), LIB3DSC_E_ARG);
    {
        /* a seek that fails is an I/O error; missing callbacks are refused */
        static uint8_t buf[64];
        memsrc m;
        memset(&m, 0, sizeof m);
        m.data = b.data;
        m.len = b.len;
        m.piece = 64;
        lib3dsc_init(&p, NULL, skip_mesh_arrays, &got);
        CHECK_EQ_INT(lib3dsc_parse_seekable(&p, mem_read, failing_seek, &m, buf, sizeof buf), LIB3DSC_E_IO);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_E_IO);
        lib3dsc_init(&p, NULL, skip_mesh_arrays, &got);
        CHECK_EQ_INT(lib3dsc_parse_seekable(&p, mem_read, NULL, &m, buf, sizeof buf), LIB3DSC_E_ARG);
        CHECK_EQ_INT(lib3dsc_parse_seekable(&p, NULL, mem_seek, &m, buf, sizeof buf), LIB3DSC_E_ARG);
        CHECK_EQ_INT(lib3dsc_parse_seekable(NULL, mem_read, mem_seek, &m, buf, sizeof buf), LIB3DSC_E_ARG);
        CHECK_EQ_INT(lib3dsc_parse_seekable(&p, mem_read, mem_seek, &m, buf, 0), LIB3DSC_E_ARG);
    }
    tk_log_free(&got);
    tk_log_free(&ref);
    tk_free(&b);
    CASE_END("skip_pending and skip");
}

static lib3dsc_action count_event(void *user, const lib3dsc_event *ev)
{
    (void)ev;
    ++*(unsigned long *)user;
    return LIB3DSC_CONTINUE;
}

/* lib3dsc_start_inside with these ancestors and offset fails with code,
 * naming want_id last in the path. */
static void refused(const char *what, const lib3dsc_span *path, unsigned n, uint32_t offset,
                    lib3dsc_status code, uint16_t want_id)
{
    CASE_BEGIN;
    lib3dsc_parser p;
    unsigned long events = 0;
    lib3dsc_init(&p, NULL, count_event, &events);
    CHECK_EQ_INT(lib3dsc_start_inside(&p, path, n, offset), code);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->code, code);
    CHECK_EQ_INT(lib3dsc_last_error(&p)->chunk_id, want_id);
    CHECK_EQ_INT(lib3dsc_feed(&p, "x", 1, NULL), code); /* sticky */
    CHECK_EQ_INT(events, 0);
    CASE_END(what);
}

static void test_refused_starts(void)
{
    tk_buf b;
    lib3dsc_span good[2], bad[3];
    lib3dsc_parser p;
    tk_log got;
    lib3dsc_options strict;
    uint32_t object = 12, second;
    tk_init(&b);
    build_file(&b);
    second = (uint32_t)b.len - 6u - 7u; /* the last 4000: header, "second\0" */
    good[0].id = LIB3DSC_CHUNK_M3DMAGIC; good[0].offset = 0; good[0].length = (uint32_t)b.len;
    good[1].id = LIB3DSC_CHUNK_MDATA; good[1].offset = 6; good[1].length = (uint32_t)b.len - 6u;

    /* the good start, from the second object: its events only, then done */
    {
        CASE_BEGIN;
        size_t used = 0;
        tk_log_init(&got);
        lib3dsc_init(&p, NULL, tk_log_event, &got);
        CHECK_EQ_INT(lib3dsc_start_inside(&p, good, 2, second), LIB3DSC_OK);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data + second, b.len - second, &used), LIB3DSC_DONE);
        CHECK_EQ_INT(used, 6 + 7); /* the ENDs of 3D3D and 4D4D are not this parse's */
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
        CHECK_EQ_INT(got.events, 3);
        CHECK(strstr(got.text, "2 4000@") == got.text);
        tk_log_free(&got);
        CASE_END("start at the second object");
    }
    /* pulled, from the first object: the parse ends at its END and reads no further */
    {
        CASE_BEGIN;
        static uint8_t buf[16];
        memsrc m;
        unsigned pass;
        for (pass = 0; pass < 2; pass++) {
            memset(&m, 0, sizeof m);
            m.data = b.data;
            m.len = b.len;
            m.pos = object;
            m.piece = 16;
            tk_log_init(&got);
            lib3dsc_init(&p, NULL, tk_log_event, &got);
            lib3dsc_start_inside(&p, good, 2, object);
            CHECK_EQ_INT(pass ? lib3dsc_parse_seekable(&p, mem_read, mem_seek, &m, buf, sizeof buf)
                              : lib3dsc_parse_reader(&p, mem_read, &m, buf, sizeof buf),
                         LIB3DSC_OK);
            CHECK_EQ_INT(lib3dsc_offset(&p), second); /* the first object ends where the second begins */
            CHECK(m.pos < second + sizeof buf);
            CHECK(strstr(got.text, "4000@") != NULL && strstr(got.text, "4110@") != NULL);
            tk_log_free(&got);
        }
        CASE_END("pulled start");
    }
    /* input that ends inside the object or its header */
    {
        CASE_BEGIN;
        tk_log_init(&got);
        lib3dsc_init(&p, NULL, tk_log_event, &got);
        lib3dsc_start_inside(&p, good, 2, object);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data + object, 3, NULL), LIB3DSC_NEED_MORE);
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_TRUNCATED);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, object + 3);
        lib3dsc_init(&p, NULL, tk_log_event, &got);
        lib3dsc_start_inside(&p, good, 2, object);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data + object, 100, NULL), LIB3DSC_NEED_MORE);
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_TRUNCATED);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->code, LIB3DSC_E_TRUNCATED);
        tk_log_free(&got);
        CASE_END("input ends inside the started chunk");
    }
    /* a header at the start that does not fit the parent: no chunk to skip to, lenient or not */
    {
        CASE_BEGIN;
        lib3dsc_span small[2];
        memcpy(small, good, sizeof small);
        small[1].length = 40; /* 3D3D ends inside the first object */
        small[0].length = 46;
        tk_log_init(&got);
        lib3dsc_init(&p, NULL, tk_log_event, &got);
        CHECK_EQ_INT(lib3dsc_start_inside(&p, small, 2, object), LIB3DSC_OK);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data + object, b.len - object, NULL), LIB3DSC_E_BOUNDS);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->chunk_id, LIB3DSC_CHUNK_NAMED_OBJECT);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, object);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->depth, 3);
        CHECK_EQ_INT(got.events, 0);
        memset(&strict, 0, sizeof strict);
        strict.flags = LIB3DSC_STRICT;
        lib3dsc_init(&p, &strict, tk_log_event, &got);
        CHECK_EQ_INT(lib3dsc_start_inside(&p, good, 2, object + 1), LIB3DSC_OK); /* not a header */
        CHECK(lib3dsc_feed(&p, b.data + object + 1, b.len - object - 1, NULL) < 0);
        tk_log_free(&got);
        CASE_END("a start whose header does not fit");
    }
    memcpy(bad, good, sizeof good);
    refused("NULL ancestors", NULL, 2, object, LIB3DSC_E_ARG, 0);
    refused("no ancestors", good, 0, object, LIB3DSC_E_ARG, 0);
    bad[0].id = LIB3DSC_CHUNK_MDATA;
    refused("no root first", bad, 2, object, LIB3DSC_E_NOT_3DS, LIB3DSC_CHUNK_MDATA);
    bad[0] = good[0];
    bad[0].offset = 6;
    refused("root not at 0", bad, 2, object, LIB3DSC_E_NOT_3DS, LIB3DSC_CHUNK_M3DMAGIC);
    bad[0] = good[0];
    bad[1].length = 5;
    refused("ancestor length under 6", bad, 2, object, LIB3DSC_E_HEADER, LIB3DSC_CHUNK_MDATA);
    bad[1] = good[1];
    bad[1].length = (uint32_t)b.len; /* runs past the root's end */
    refused("ancestor past its parent's end", bad, 2, object, LIB3DSC_E_BOUNDS, LIB3DSC_CHUNK_MDATA);
    bad[1] = good[1];
    bad[1].offset = 3; /* inside the root's header */
    bad[1].length = 10;
    refused("ancestor inside its parent's header", bad, 2, object, LIB3DSC_E_BOUNDS, LIB3DSC_CHUNK_MDATA);
    bad[1] = good[1];
    bad[1].offset = 0xFFFFFFF0u;
    refused("ancestor extent wraps", bad, 2, object, LIB3DSC_E_BOUNDS, LIB3DSC_CHUNK_MDATA);
    bad[1] = good[1];
    bad[1].id = LIB3DSC_CHUNK_N_TRI_OBJECT; /* not in a root */
    refused("ancestor the table does not place there", bad, 2, object, LIB3DSC_E_PARENT,
            LIB3DSC_CHUNK_N_TRI_OBJECT);
    bad[1] = good[1];
    bad[2].id = LIB3DSC_CHUNK_MASTER_SCALE; /* placed in 3D3D, but a leaf */
    bad[2].offset = object;
    bad[2].length = 10;
    refused("ancestor without sub-chunks", bad, 3, object + 6, LIB3DSC_E_PARENT, LIB3DSC_CHUNK_MASTER_SCALE);
    bad[2].id = 0x7777; /* unknown */
    refused("unknown ancestor", bad, 3, object + 6, LIB3DSC_E_PARENT, 0x7777);
    refused("offset beyond the last ancestor", good, 2, (uint32_t)b.len + 10u, LIB3DSC_E_BOUNDS, LIB3DSC_CHUNK_MDATA);
    refused("offset leaving no room for a header", good, 2, (uint32_t)b.len - 3u, LIB3DSC_E_BOUNDS,
            LIB3DSC_CHUNK_MDATA);
    refused("offset inside the parent's header", good, 2, 8, LIB3DSC_E_BOUNDS, LIB3DSC_CHUNK_MDATA);
    {
        CASE_BEGIN;
        lib3dsc_span deep[LIB3DSC_MAX_DEPTH];
        lib3dsc_options o;
        unsigned long events = 0;
        memset(&o, 0, sizeof o);
        o.max_depth = 2;
        memset(deep, 0, sizeof deep);
        lib3dsc_init(&p, &o, count_event, &events);
        CHECK_EQ_INT(lib3dsc_start_inside(&p, good, 2, object), LIB3DSC_E_DEPTH);
        lib3dsc_init(&p, NULL, count_event, &events);
        lib3dsc_feed(&p, b.data, 1, NULL);
        CHECK_EQ_INT(lib3dsc_start_inside(&p, good, 2, object), LIB3DSC_E_STATE);
        CHECK_EQ_INT(lib3dsc_start_inside(NULL, good, 2, object), LIB3DSC_E_ARG);
        CASE_END("depth and state");
    }
    tk_free(&b);
}

int main(int argc, char **argv)
{
    int i;
    test_skip_calls();
    test_refused_starts();
    for (i = 1; i < argc; i++) {
        size_t len;
        uint8_t *data = tk_read_file(argv[i], &len);
        if (!data) {
            fprintf(stderr, "%s: cannot read\n", argv[i]);
            tk_failures++;
            continue;
        }
        check_starts(argv[i], data, len, 0);
        check_starts(argv[i], data, len, LIB3DSC_STRICT);
        check_seekable(argv[i], data, len, 0);
        check_seekable(argv[i], data, len, LIB3DSC_STRICT);
        free(data);
    }
    return tk_finish("test_partial");
}
