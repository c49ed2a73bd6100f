/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * One test per malformed input.  Each asserts, in strict mode, the exact
 * error code, byte offset and chunk path (through lib3dsc_format_error), and
 * in lenient mode the same problem as a WARNING event plus what lenient mode
 * recovers.  Then a deterministic smoke run of damaged copies of a valid
 * file, and the replay of every file under data/invalid/.
 *
 * Usage: test_malformed [DIR]   (DIR defaults to data/invalid next to this
 * source file, found through __FILE__)
 */
#define _POSIX_C_SOURCE 200809L /* opendir/stat for walking data/invalid */

#include <stdlib.h>
#include <string.h>

#include "testkit.h"

#if defined(__unix__) || defined(__APPLE__)
#include <dirent.h>
#include <sys/stat.h>
#define HAVE_DIRENT 1
#endif

/* ---- counted checks ----------------------------------------------------- */



/* ---- event recorder ----------------------------------------------------- */

typedef struct rev {
    int type;
    int has_chunk, known;
    uint16_t id, parent;
    uint32_t chunk_offset, chunk_length, depth;
    uint32_t pos;            /* lib3dsc_offset() while the event was delivered */
    char str[420];           /* VALUE string field / morph name */
    uint32_t u[4];           /* VALUE integer fields */
    float f[8];              /* VALUE float fields */
    uint32_t first, count, total; /* ARRAY */
    uint16_t u16[16];        /* ARRAY: first u16 elements (faces: 4 per face) */
    uint32_t raw_offset, raw_size, raw_kind;
    uint8_t raw[8];
    int code;                /* WARNING */
    uint32_t offset, detail;
    char text[300];          /* WARNING: lib3dsc_format_error */
    char path[100];          /* WARNING: lib3dsc_format_path */
} rev;

typedef struct rec {
    rev *ev;
    size_t n, cap;
    const lib3dsc_parser *p;
    unsigned long limit;     /* STOP after this many events: runaway guard */
    int runaway;
    int suspend;             /* SUSPEND on every event */
} rec;

static void copy_str(char *dst, size_t n, const char *s)
{
    size_t i = 0;
    if (s)
        for (; s[i] && i + 1 < n; i++)
            dst[i] = s[i];
    dst[i] = 0;
}

static lib3dsc_action on_event(void *user, const lib3dsc_event *e)
{
    rec *r = (rec *)user;
    rev *v;
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 256;
        r->ev = (rev *)realloc(r->ev, r->cap * sizeof *r->ev);
        if (!r->ev)
            abort();
    }
    v = &r->ev[r->n++];
    memset(v, 0, sizeof *v);
    v->type = (int)e->type;
    v->pos = lib3dsc_offset(r->p);
    if (e->chunk) {
        v->has_chunk = 1;
        v->known = e->chunk->info != NULL;
        v->id = e->chunk->id;
        v->parent = e->chunk->parent_id;
        v->chunk_offset = e->chunk->offset;
        v->chunk_length = e->chunk->length;
        v->depth = e->chunk->depth;
    }
    switch (e->type) {
    case LIB3DSC_EV_VALUE: {
        const lib3dsc_value *x = &e->u.value;
        unsigned i;
        switch (e->chunk->info->layout) {
        case LIB3DSC_LAYOUT_STRZ: case LIB3DSC_LAYOUT_NAMED:
            copy_str(v->str, sizeof v->str, x->str); break;
        case LIB3DSC_LAYOUT_MAT_GROUP:
            copy_str(v->str, sizeof v->str, x->mat_group.name); v->u[0] = x->mat_group.count; break;
        case LIB3DSC_LAYOUT_NODE_HDR:
            copy_str(v->str, sizeof v->str, x->node_hdr.name);
            v->u[0] = x->node_hdr.flags1; v->u[1] = x->node_hdr.flags2; v->u[2] = x->node_hdr.parent;
            break;
        case LIB3DSC_LAYOUT_KFHDR:
            copy_str(v->str, sizeof v->str, x->kfhdr.name);
            v->u[0] = x->kfhdr.revision; v->u[1] = x->kfhdr.anim_length;
            break;
        case LIB3DSC_LAYOUT_POINT_ARRAY: case LIB3DSC_LAYOUT_POINT_FLAGS: case LIB3DSC_LAYOUT_FACE_ARRAY:
        case LIB3DSC_LAYOUT_TEX_VERTS: case LIB3DSC_LAYOUT_SMOOTH_GROUP:
            v->u[0] = x->count; break;
        case LIB3DSC_LAYOUT_TRACK: v->u[0] = x->track.count; v->u[1] = x->track.flags; break;
        case LIB3DSC_LAYOUT_FLOAT: v->f[0] = x->f32; break;
        case LIB3DSC_LAYOUT_CAMERA:
            for (i = 0; i < 3; i++) { v->f[i] = x->camera.pos[i]; v->f[3 + i] = x->camera.target[i]; }
            v->f[6] = x->camera.roll; v->f[7] = x->camera.lens;
            break;
        default: break;
        }
        break;
    }
    case LIB3DSC_EV_ARRAY: {
        const lib3dsc_array *a = &e->u.array;
        unsigned layout = e->chunk->info->layout;
        uint32_t i, n = 0;
        v->first = a->first;
        v->count = a->count;
        v->total = a->total;
        if (layout == LIB3DSC_LAYOUT_FACE_ARRAY)
            n = 4u * a->count;
        else if (layout == LIB3DSC_LAYOUT_POINT_FLAGS || layout == LIB3DSC_LAYOUT_MAT_GROUP)
            n = a->count;
        for (i = 0; i < n && i < 16; i++)
            v->u16[i] = a->data.u16[i];
        for (i = 0; layout == LIB3DSC_LAYOUT_SMOOTH_GROUP && i < a->count && i < 4; i++)
            v->u[i] = a->data.u32[i];
        if (layout == LIB3DSC_LAYOUT_TRACK) {
            v->u[0] = a->data.keys[0].frame;
            v->u[1] = a->data.keys[0].spline_flags;
            if (a->data.keys[0].morph_name)
                copy_str(v->str, sizeof v->str, a->data.keys[0].morph_name);
        }
        break;
    }
    case LIB3DSC_EV_RAW: {
        uint32_t i;
        v->raw_offset = e->u.raw.offset;
        v->raw_size = e->u.raw.size;
        v->raw_kind = e->u.raw.kind;
        for (i = 0; i < e->u.raw.size && i < 8; i++)
            v->raw[i] = e->u.raw.bytes[i];
        break;
    }
    case LIB3DSC_EV_WARNING:
        v->code = (int)e->u.warning.code;
        v->offset = e->u.warning.offset;
        v->detail = e->u.warning.detail;
        lib3dsc_format_error(&e->u.warning, v->text, sizeof v->text);
        lib3dsc_format_path(e->u.warning.path, e->u.warning.depth, v->path, sizeof v->path);
        break;
    default:
        break;
    }
    if (r->limit && r->n > r->limit) {
        r->runaway = 1;
        return LIB3DSC_STOP;
    }
    return r->suspend ? LIB3DSC_SUSPEND : LIB3DSC_CONTINUE;
}

static void rec_free(rec *r)
{
    free(r->ev);
    memset(r, 0, sizeof *r);
}

/* Parse with the recorder, feeding pieces of `piece` bytes (0: all at once). */
static lib3dsc_status run_opt(rec *r, lib3dsc_parser *p, const void *data, size_t len,
                              uint32_t flags, uint32_t max_depth, size_t piece)
{
    lib3dsc_options o;
    lib3dsc_status st;
    memset(&o, 0, sizeof o);
    o.flags = flags;
    o.max_depth = max_depth;
    r->n = 0;
    r->runaway = 0;
    r->p = p;
    st = lib3dsc_init(p, &o, on_event, r);
    if (st != LIB3DSC_OK)
        return st;
    return tk_feed_all(p, data, len, piece);
}

static lib3dsc_status run(rec *r, lib3dsc_parser *p, const tk_buf *b, uint32_t flags)
{
    return run_opt(r, p, b->data, b->len, flags, 0, 0);
}

/* ---- queries on a recording --------------------------------------------- */

static size_t n_type(const rec *r, int type)
{
    size_t i, n = 0;
    for (i = 0; i < r->n; i++)
        n += r->ev[i].type == type;
    return n;
}

/* Events of a type for the chunk whose header is at chunk_offset. */
static size_t n_at(const rec *r, int type, uint32_t chunk_offset)
{
    size_t i, n = 0;
    for (i = 0; i < r->n; i++)
        n += r->ev[i].type == type && r->ev[i].has_chunk && r->ev[i].chunk_offset == chunk_offset;
    return n;
}

static size_t n_id(const rec *r, int type, uint16_t id)
{
    size_t i, n = 0;
    for (i = 0; i < r->n; i++)
        n += r->ev[i].type == type && r->ev[i].has_chunk && r->ev[i].id == id;
    return n;
}

static const rev *first_at(const rec *r, int type, uint32_t chunk_offset)
{
    size_t i;
    for (i = 0; i < r->n; i++)
        if (r->ev[i].type == type && r->ev[i].has_chunk && r->ev[i].chunk_offset == chunk_offset)
            return &r->ev[i];
    return NULL;
}

/* The VALUE event of a chunk with that id and string. */
static const rev *value_named(const rec *r, uint16_t id, const char *s)
{
    size_t i;
    for (i = 0; i < r->n; i++)
        if (r->ev[i].type == LIB3DSC_EV_VALUE && r->ev[i].id == id && strcmp(r->ev[i].str, s) == 0)
            return &r->ev[i];
    return NULL;
}

static const rev *warning_n(const rec *r, size_t k)
{
    size_t i;
    for (i = 0; i < r->n; i++)
        if (r->ev[i].type == LIB3DSC_EV_WARNING && k-- == 0)
            return &r->ev[i];
    return NULL;
}

/* Every END closes the most recent open BEGIN (same id and offset); with
 * all_closed, nothing may be left open. */
static int nesting_ok(const rec *r, int all_closed)
{
    uint32_t off[64];
    uint16_t id[64];
    size_t i, d = 0;
    for (i = 0; i < r->n; i++) {
        const rev *v = &r->ev[i];
        if (v->type == LIB3DSC_EV_BEGIN) {
            if (d == 64)
                return 0;
            off[d] = v->chunk_offset;
            id[d++] = v->id;
        } else if (v->type == LIB3DSC_EV_END) {
            if (d == 0 || off[d - 1] != v->chunk_offset || id[d - 1] != v->id)
                return 0;
            d--;
        }
    }
    return !all_closed || d == 0;
}

#define check_nesting(r, all_closed) CHECK(nesting_ok(r, all_closed))

/* Same events (type, chunk, offsets, code) in both recordings. */
static int same_events(const rec *a, const rec *b)
{
    size_t i;
    if (a->n != b->n)
        return 0;
    for (i = 0; i < a->n; i++) {
        const rev *x = &a->ev[i], *y = &b->ev[i];
        if (x->type != y->type || x->id != y->id || x->chunk_offset != y->chunk_offset ||
            x->raw_offset != y->raw_offset || x->raw_size != y->raw_size || x->offset != y->offset ||
            x->code != y->code || x->first != y->first || x->count != y->count || strcmp(x->str, y->str) != 0)
            return 0;
    }
    return 1;
}

/* Suspending on every event: each SUSPENDED return of feed must follow
 * exactly one event (feed "returns at once"), with nothing consumed after
 * it, and the events must be those of a parse without suspensions. */
static void check_suspend_each(const tk_buf *b, uint32_t flags)
{
    rec ref, r;
    lib3dsc_parser p;
    lib3dsc_options o;
    lib3dsc_status st, ref_st;
    size_t off = 0, extra = 0, moved = 0;
    memset(&ref, 0, sizeof ref);
    memset(&r, 0, sizeof r);
    ref_st = run_opt(&ref, &p, b->data, b->len, flags, 0, 0);
    memset(&o, 0, sizeof o);
    o.flags = flags;
    r.suspend = 1;
    r.p = &p;
    lib3dsc_init(&p, &o, on_event, &r);
    for (;;) {
        size_t before = r.n, used = 0;
        st = lib3dsc_feed(&p, b->data + off, b->len - off, &used);
        off += used;
        if (st != LIB3DSC_SUSPENDED)
            break;
        if (r.n - before != 1) {
            extra++;
            if (extra == 1)
                fprintf(stderr, "suspend: %lu events in one suspended feed, the first a type %d for %04X at %lu\n",
                        (unsigned long)(r.n - before), r.ev[before].type, r.ev[before].id,
                        (unsigned long)r.ev[before].chunk_offset);
        }
        if (r.n && r.ev[r.n - 1].pos != lib3dsc_offset(&p))
            moved++;
    }
    if (st >= 0)
        st = lib3dsc_finish(&p);
    CHECK_EQ_INT(st, ref_st);
    CHECK_EQ_INT(extra, 0);
    CHECK_EQ_INT(moved, 0);
    CHECK(same_events(&r, &ref));
    rec_free(&ref);
    rec_free(&r);
}

/* ---- expectations ------------------------------------------------------- */

/* Without names (LIB3DSC_NO_NAMES) the message is the code. */
static void want_text(char *buf, size_t n, uint32_t offset, const char *path, lib3dsc_status code,
                      const char *msg)
{
    char coded[32];
    snprintf(coded, sizeof coded, "error %d", (int)code);
    snprintf(buf, n, "offset %lu (0x%lX): %s: %s", (unsigned long)offset, (unsigned long)offset,
             path, TK_NAMES ? msg : coded);
}

/* The parse failed with code at offset; path as "4D4D/3D3D" ("-" for none). */
static void expect_error(const lib3dsc_parser *p, lib3dsc_status st, lib3dsc_status code,
                         uint32_t offset, const char *path, const char *msg)
{
    const lib3dsc_error *e = lib3dsc_last_error(p);
    char want[512], got[512];
    CHECK_EQ_INT(st, code);
    CHECK_EQ_INT(e->code, code);
    CHECK_EQ_INT(e->offset, offset);
    want_text(want, sizeof want, offset, path, code, msg);
    lib3dsc_format_error(e, got, sizeof got);
    CHECK_EQ_STR(got, want);
    lib3dsc_format_path(e->path, e->depth, got, sizeof got);
    CHECK_EQ_STR(got, strcmp(path, "-") == 0 ? "" : path);
    if (e->depth)
        CHECK_EQ_INT(e->chunk_id, e->path[e->depth - 1]);
}

static void expect_warning(const rev *w, lib3dsc_status code, uint32_t offset, const char *path,
                           const char *msg)
{
    char want[512];
    CHECK(w != NULL);
    if (!w)
        return;
    CHECK_EQ_INT(w->type, LIB3DSC_EV_WARNING);
    CHECK_EQ_INT(w->code, code);
    CHECK_EQ_INT(w->offset, offset);
    want_text(want, sizeof want, offset, path, code, msg);
    CHECK_EQ_STR(w->text, want);
    CHECK_EQ_STR(w->path, strcmp(path, "-") == 0 ? "" : path);
}

/* The usual pair: strict fails with the problem; lenient reports it as its
 * first of nwarn warnings and ends with lenient_st.  Both are repeated one
 * byte at a time, which must not move anything.  r keeps the lenient run. */
/* both_modes where strict mode's message differs from the warning's (the
 * warning says what lenient mode made of it). */
static void both_modes_msgs(rec *r, const tk_buf *b, lib3dsc_status code, uint32_t offset, const char *path,
                            const char *strict_msg, const char *msg, lib3dsc_status lenient_st, size_t nwarn)
{
    lib3dsc_parser p;
    lib3dsc_status st;
    size_t piece;
    for (piece = 1; piece != (size_t)-1; piece = piece ? 0 : (size_t)-1) {
        st = run_opt(r, &p, b->data, b->len, LIB3DSC_STRICT, 0, piece);
        expect_error(&p, st, code, offset, path, strict_msg);
        CHECK_EQ_INT(n_type(r, LIB3DSC_EV_WARNING), 0);
    }
    st = run_opt(r, &p, b->data, b->len, 0, 0, 1);
    CHECK_EQ_INT(st, lenient_st);
    expect_warning(warning_n(r, 0), code, offset, path, msg);
    st = run(r, &p, b, 0);
    CHECK_EQ_INT(st, lenient_st);
    CHECK_EQ_INT(n_type(r, LIB3DSC_EV_WARNING), nwarn);
    expect_warning(warning_n(r, 0), code, offset, path, msg);
    check_nesting(r, lenient_st == LIB3DSC_OK);
    check_suspend_each(b, 0);
    check_suspend_each(b, LIB3DSC_STRICT);
    /* leave r holding the plain lenient run */
    run(r, &p, b, 0);
}

static void both_modes(rec *r, const tk_buf *b, lib3dsc_status code, uint32_t offset,
                       const char *path, const char *msg, lib3dsc_status lenient_st, size_t nwarn)
{
    both_modes_msgs(r, b, code, offset, path, msg, msg, lenient_st, nwarn);
}

/* ---- builders ------------------------------------------------------------ */

static void put_points(tk_buf *b, unsigned n)
{
    unsigned i;
    tk_begin(b, 0x4110);
    tk_u16(b, n);
    for (i = 0; i < n; i++) {
        tk_f32(b, (float)i);
        tk_f32(b, (float)(2 * i));
        tk_f32(b, 0.5f);
    }
    tk_end(b);
}

/* An intact object: name, a mesh of nverts vertices and one face. */
static void put_object(tk_buf *b, const char *name, unsigned nverts)
{
    tk_begin(b, 0x4000);
    tk_str(b, name);
    tk_begin(b, 0x4100);
    put_points(b, nverts);
    tk_begin(b, 0x4120);
    tk_u16(b, 1);
    tk_u16(b, 0); tk_u16(b, 1); tk_u16(b, 2); tk_u16(b, 7);
    tk_end(b);
    tk_end(b);
    tk_end(b);
}

/* The start of most damaged files: an intact object "a", then an object
 * "bad" left open for the damage. */
static void open_bad_object(tk_buf *b)
{
    tk_open_mdata(b);
    put_object(b, "a", 3);
    tk_begin(b, 0x4000);
    tk_str(b, "bad");
}

static void close_all(tk_buf *b)
{
    while (b->depth)
        tk_end(b);
}

/* Recovery after a damaged object: the intact object "c" and its vertices. */
static void expect_object_c(const rec *r)
{
    const rev *c = value_named(r, 0x4000, "c");
    size_t i;
    int vertices = 0;
    CHECK(c != NULL);
    if (!c)
        return;
    for (i = (size_t)(c - r->ev); i < r->n; i++)
        if (r->ev[i].type == LIB3DSC_EV_ARRAY && r->ev[i].id == 0x4110 && r->ev[i].total == 3)
            vertices = 1;
    CHECK(vertices);
}

/* ---- the valid file: chunk spans kept independently of the parser -------- */

typedef struct span {
    uint32_t start, end;
    uint16_t id;
} span;

typedef struct model {
    tk_buf b;
    span s[128];
    int ns, stack[32], depth;
} model;

static void m_begin(model *m, unsigned id)
{
    m->stack[m->depth++] = m->ns;
    m->s[m->ns].start = (uint32_t)m->b.len;
    m->s[m->ns].id = (uint16_t)id;
    m->ns++;
    tk_begin(&m->b, id);
}

static void m_end(model *m)
{
    tk_end(&m->b);
    m->s[m->stack[--m->depth]].end = (uint32_t)m->b.len;
}

static void m_floats(model *m, unsigned n, float base)
{
    unsigned i;
    for (i = 0; i < n; i++)
        tk_f32(&m->b, base + (float)i * 0.25f);
}

static void build_valid(model *m)
{
    tk_buf *b = &m->b;
    memset(m, 0, sizeof *m);
    tk_init(b);
    m_begin(m, 0x4D4D);
    m_begin(m, 0x0002); tk_u32(b, 3); m_end(m);
    m_begin(m, 0x3D3D);
    m_begin(m, 0x3D3E); tk_u32(b, 3); m_end(m);
    m_begin(m, 0xAFFF);
    m_begin(m, 0xA000); tk_str(b, "red"); m_end(m);
    m_begin(m, 0xA020);
    m_begin(m, 0x0011); tk_u8(b, 255); tk_u8(b, 0); tk_u8(b, 0); m_end(m);
    m_end(m);
    m_end(m);
    m_begin(m, 0x0100); tk_f32(b, 1.0f); m_end(m);
    m_begin(m, 0x4000); tk_str(b, "box");
    m_begin(m, 0x4100);
    m_begin(m, 0x4110); tk_u16(b, 4); m_floats(m, 12, 1.0f); m_end(m);
    m_begin(m, 0x4111); tk_u16(b, 4); tk_u16(b, 0); tk_u16(b, 1); tk_u16(b, 0); tk_u16(b, 1); m_end(m);
    m_begin(m, 0x4140); tk_u16(b, 4); m_floats(m, 8, 0.0f); m_end(m);
    m_begin(m, 0x4120); tk_u16(b, 2);
    tk_u16(b, 0); tk_u16(b, 1); tk_u16(b, 2); tk_u16(b, 7);
    tk_u16(b, 0); tk_u16(b, 2); tk_u16(b, 3); tk_u16(b, 7);
    m_begin(m, 0x4130); tk_str(b, "red"); tk_u16(b, 2); tk_u16(b, 0); tk_u16(b, 1); m_end(m);
    m_begin(m, 0x4150); tk_u32(b, 1); tk_u32(b, 1); m_end(m);
    m_end(m);
    m_begin(m, 0x4160); m_floats(m, 12, 0.0f); m_end(m);
    m_end(m);
    m_begin(m, 0x4010); m_end(m);
    m_end(m);
    m_begin(m, 0x4000); tk_str(b, "cam");
    m_begin(m, 0x4700); m_floats(m, 8, 10.0f);
    m_begin(m, 0x4720); m_floats(m, 2, 1.0f); m_end(m);
    m_end(m);
    m_end(m);
    m_begin(m, 0x4000); tk_str(b, "lamp");
    m_begin(m, 0x4600); m_floats(m, 3, 5.0f);
    m_begin(m, 0x0010); m_floats(m, 3, 0.5f); m_end(m);
    m_begin(m, 0x4610); m_floats(m, 5, 1.0f); m_end(m);
    m_end(m);
    m_end(m);
    m_end(m); /* 3D3D */
    m_begin(m, 0xB000);
    m_begin(m, 0xB00A); tk_u16(b, 5); tk_str(b, "MAXSCENE"); tk_u32(b, 100); m_end(m);
    m_begin(m, 0xB008); tk_u32(b, 0); tk_u32(b, 100); m_end(m);
    m_begin(m, 0xB002);
    m_begin(m, 0xB030); tk_u16(b, 0); m_end(m);
    m_begin(m, 0xB010); tk_str(b, "box"); tk_u16(b, 0); tk_u16(b, 0); tk_u16(b, 0xFFFF); m_end(m);
    m_begin(m, 0xB013); m_floats(m, 3, 0.0f); m_end(m);
    m_begin(m, 0xB020); tk_u16(b, 0); tk_u32(b, 0); tk_u32(b, 0); tk_u32(b, 2);
    tk_u32(b, 0); tk_u16(b, 0); m_floats(m, 3, 0.0f);
    tk_u32(b, 10); tk_u16(b, LIB3DSC_KEY_TENSION); m_floats(m, 4, 1.0f);
    m_end(m);
    m_begin(m, 0xB021); tk_u16(b, 0); tk_u32(b, 0); tk_u32(b, 0); tk_u32(b, 1);
    tk_u32(b, 0); tk_u16(b, 0); m_floats(m, 4, 0.0f);
    m_end(m);
    m_end(m);
    m_end(m); /* B000 */
    m_begin(m, 0x0999); tk_bytes(b, "hello", 5); m_end(m); /* unknown: RAW */
    m_end(m);
}

/* ---- truncation ----------------------------------------------------------- */

static void test_valid_file(void)
{
    model m;
    rec r;
    lib3dsc_parser p;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    build_valid(&m);
    CHECK_EQ_INT(run(&r, &p, &m.b, LIB3DSC_STRICT), LIB3DSC_OK);
    CHECK_EQ_INT(run(&r, &p, &m.b, 0), LIB3DSC_OK);
    CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 0);
    CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_BEGIN), (size_t)m.ns);
    check_nesting(&r, 1);
    tk_free(&m.b);
    rec_free(&r);
    CASE_END("valid reference file");
}

static void test_truncation(void)
{
    model m;
    rec r;
    lib3dsc_parser p;
    uint32_t cut, len;
    unsigned long boundaries = 0;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    build_valid(&m);
    len = (uint32_t)m.b.len;
    for (cut = 1; cut < len; cut++) {
        /* From the builder: chunks the parser has open at the cut (header
         * complete, not ended), and whether the cut falls between chunks. */
        char path[200] = "";
        int i, open = 0, boundary = 0, fails = tk_failures;
        uint16_t open_ids[32];
        uint32_t open_end = 0;
        for (i = 0; i < m.ns; i++) {
            if (m.s[i].start + 6u <= cut && cut < m.s[i].end) {
                if (open)
                    strcat(path, "/");
                sprintf(path + strlen(path), "%04X", m.s[i].id);
                open_ids[open++] = m.s[i].id;
                open_end = m.s[i].end;
            }
            if (i > 0 && (m.s[i].start == cut || m.s[i].end == cut))
                boundary = 1;
        }
        if (open == 0)
            strcpy(path, "-");
        boundaries += (unsigned long)boundary;
        if (boundary) {
            size_t k, w;
            lib3dsc_status st = run_opt(&r, &p, m.b.data, cut, LIB3DSC_STRICT, 0, 0);
            expect_error(&p, st, LIB3DSC_E_TRUNCATED, cut, path, "input ends before the root chunk's stated end");
            CHECK_EQ_INT(lib3dsc_last_error(&p)->detail, open_end); /* the innermost open chunk's end */
            st = run_opt(&r, &p, m.b.data, cut, 0, 0, 0);
            CHECK_EQ_INT(st, LIB3DSC_OK);
            CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 1);
            expect_warning(warning_n(&r, 0), LIB3DSC_E_TRUNCATED, cut, path,
                           "input ends before the root chunk's stated end");
            /* after the warning: one END per open chunk, innermost first */
            for (w = 0; w < r.n && r.ev[w].type != LIB3DSC_EV_WARNING; w++) {
            }
            CHECK_EQ_INT(r.n - w - 1, (size_t)open);
            for (k = w + 1; k < r.n; k++) {
                CHECK_EQ_INT(r.ev[k].type, LIB3DSC_EV_END);
                CHECK_EQ_INT(r.ev[k].id, open_ids[open - 1 - (int)(k - w - 1)]);
            }
            check_nesting(&r, 1);
            /* the same, a byte at a time */
            st = run_opt(&r, &p, m.b.data, cut, 0, 0, 1);
            CHECK_EQ_INT(st, LIB3DSC_OK);
            CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 1);
        } else {
            const char *msg = cut < 6 ? "input ends inside the first chunk header" : "input ends inside a chunk";
            uint32_t flags;
            for (flags = 0; flags <= LIB3DSC_STRICT; flags++) {
                lib3dsc_status st = run_opt(&r, &p, m.b.data, cut, flags, 0, 0);
                expect_error(&p, st, LIB3DSC_E_TRUNCATED, cut, path, msg);
                CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 0);
                check_nesting(&r, 0);
                st = run_opt(&r, &p, m.b.data, cut, flags, 0, 7);
                expect_error(&p, st, LIB3DSC_E_TRUNCATED, cut, path, msg);
            }
        }
        if (tk_failures != fails)
            fprintf(stderr, "  ^ cut at %lu (%s)\n", (unsigned long)cut, boundary ? "boundary" : "inside");
    }
    /* every chunk start and end but the root's and the shared ones */
    printf("truncation: %lu cuts, %lu between chunks\n", (unsigned long)(len - 1), boundaries);
    CHECK(boundaries > 30);
    tk_free(&m.b);
    rec_free(&r);
    CASE_END("truncation at every byte");
}

static void test_empty_and_short(void)
{
    static const uint8_t root[6] = { 0x4D, 0x4D, 0x06, 0, 0, 0 };
    lib3dsc_parser p;
    rec r;
    uint32_t flags;
    size_t n;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    for (flags = 0; flags <= LIB3DSC_STRICT; flags++) {
        lib3dsc_options o;
        memset(&o, 0, sizeof o);
        o.flags = flags;
        /* finish with nothing fed, and after an empty feed */
        r.n = 0;
        r.p = &p;
        lib3dsc_init(&p, &o, on_event, &r);
        expect_error(&p, lib3dsc_finish(&p), LIB3DSC_E_TRUNCATED, 0, "-", "empty input");
        lib3dsc_init(&p, &o, on_event, &r);
        CHECK_EQ_INT(lib3dsc_feed(&p, NULL, 0, NULL), LIB3DSC_NEED_MORE);
        expect_error(&p, lib3dsc_finish(&p), LIB3DSC_E_TRUNCATED, 0, "-", "empty input");
        CHECK_EQ_INT(r.n, 0);
        /* 1..5 bytes: inside the root header */
        for (n = 1; n < 6; n++)
            expect_error(&p, run_opt(&r, &p, root, n, flags, 0, 0), LIB3DSC_E_TRUNCATED, (uint32_t)n, "-",
                         "input ends inside the first chunk header");
        /* 6 bytes: an empty root is a complete file */
        CHECK_EQ_INT(run_opt(&r, &p, root, 6, flags, 0, 0), LIB3DSC_OK);
        CHECK_EQ_INT(r.n, 2);
    }
    rec_free(&r);
    CASE_END("empty and short input");
}

/* ---- framing -------------------------------------------------------------- */

/* Most cases build a scene whose damaged object is followed by an intact
 * object "c", to see that lenient mode still delivers it. */
static void test_bounds(void)
{
    tk_buf b;
    rec r;
    size_t at, len, flag_at;
    lib3dsc_parser p;
    int extra;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    for (extra = 0; extra <= 1; extra++) {
        /* the 4110's length overruns its 4100 by `extra` (0: fits exactly) */
        open_bad_object(&b);
        tk_begin(&b, 0x4100);
        at = b.len;
        put_points(&b, 3);
        len = b.len - at;
        tk_begin(&b, 0x4140);
        tk_u16(&b, 0);
        tk_end(&b);
        tk_end(&b);
        flag_at = b.len;
        tk_flag(&b, 0x4010);
        tk_end(&b);
        put_object(&b, "c", 3);
        close_all(&b);
        /* the rest of the 4100 is the 4140 (8 bytes) */
        tk_patch_u32(&b, at + 2, (uint32_t)(len + 8 + (size_t)extra));
        if (!extra) {
            /* fits: not a bounds error, but 8 bytes more than 3 vertices */
            lib3dsc_status st = run(&r, &p, &b, LIB3DSC_STRICT);
            expect_error(&p, st, LIB3DSC_E_LAYOUT, (uint32_t)(at + len), "4D4D/3D3D/4000/4100/4110",
                         "chunk longer than its layout");
        } else {
            both_modes(&r, &b, LIB3DSC_E_BOUNDS, (uint32_t)at, "4D4D/3D3D/4000/4100/4110",
                       "chunk longer than what is left of its parent", LIB3DSC_OK, 1);
            CHECK_EQ_INT(warning_n(&r, 0)->detail, len + 9);
            /* lenient: the rest of the 4100 is skipped, the 4100 ends, its
             * next sibling (the 4010) and the next object still come */
            CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)at), 0);
            CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_BEGIN, 0x4140), 0);
            CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_END, 0x4100), 3);
            CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)flag_at), 1);
            CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)flag_at), 1);
            expect_object_c(&r);
        }
        tk_free(&b);
    }
    /* a child of the root that overruns the root */
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    tk_begin(&b, 0x0002);
    tk_u32(&b, 3);
    tk_end(&b);
    at = b.len;
    tk_begin(&b, 0x3D3D);
    tk_end(&b);
    close_all(&b);
    tk_patch_u32(&b, at + 2, 7);
    both_modes(&r, &b, LIB3DSC_E_BOUNDS, (uint32_t)at, "4D4D/3D3D",
               "chunk longer than what is left of its parent", LIB3DSC_OK, 1);
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_VALUE, 0x0002), 1);
    tk_free(&b);
    rec_free(&r);
    CASE_END("chunk longer than its parent");
}

static void test_header(void)
{
    static const uint32_t bad_len[] = { 0, 5 };
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    size_t at, flag_at, i;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    /* a child with length 0 or 5: the rest of its parent is skipped */
    for (i = 0; i < 2; i++) {
        open_bad_object(&b);
        tk_begin(&b, 0x4100);
        at = b.len;
        put_points(&b, 3);
        tk_end(&b);
        flag_at = b.len;
        tk_flag(&b, 0x4010);
        tk_end(&b);
        put_object(&b, "c", 3);
        close_all(&b);
        tk_patch_u32(&b, at + 2, bad_len[i]);
        both_modes(&r, &b, LIB3DSC_E_HEADER, (uint32_t)at, "4D4D/3D3D/4000/4100/4110",
                   "chunk length under 6", LIB3DSC_OK, 1);
        CHECK_EQ_INT(warning_n(&r, 0)->detail, bad_len[i]);
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)at), 0);
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)flag_at), 1);
        expect_object_c(&r);
        tk_free(&b);
    }
    /* the root with length 0 or 5 fails at once in both modes (no hang) */
    for (i = 0; i < 2; i++) {
        uint32_t flags;
        tk_init(&b);
        tk_u16(&b, 0x4D4D);
        tk_u32(&b, bad_len[i]);
        tk_begin(&b, 0x0002);
        tk_u32(&b, 3);
        tk_end(&b);
        for (flags = 0; flags <= LIB3DSC_STRICT; flags++) {
            size_t used = 99;
            lib3dsc_init(&p, NULL, on_event, &r);
            r.n = 0;
            r.p = &p;
            if (flags) {
                lib3dsc_options o;
                memset(&o, 0, sizeof o);
                o.flags = flags;
                lib3dsc_init(&p, &o, on_event, &r);
            }
            expect_error(&p, lib3dsc_feed(&p, b.data, b.len, &used), LIB3DSC_E_HEADER, 0, "4D4D",
                         "chunk length under 6");
            CHECK_EQ_INT(used, 6);
            CHECK_EQ_INT(lib3dsc_last_error(&p)->detail, bad_len[i]);
            CHECK_EQ_INT(r.n, 0);
            CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_HEADER);
        }
        tk_free(&b);
    }
    /* three bytes left in a 4100 after its last child: no room for a header */
    tk_open_object(&b, "bad");
    tk_begin(&b, 0x4100);
    put_points(&b, 3);
    at = b.len;
    tk_u8(&b, 1); tk_u8(&b, 2); tk_u8(&b, 3);
    tk_end(&b);
    flag_at = b.len;
    tk_flag(&b, 0x4010);
    tk_end(&b);
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_HEADER, (uint32_t)at, "4D4D/3D3D/4000/4100",
               "no room for a chunk header before the parent's end", LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 3);
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_ARRAY, 0x4110), 2); /* the bad mesh's vertices came */
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)flag_at), 1);
    expect_object_c(&r);
    tk_free(&b);
    rec_free(&r);
    CASE_END("chunk header");
}

/* ---- element counts ------------------------------------------------------- */

/* A mesh chunk with an impossible count: E_COUNT right after the count
 * field, before any VALUE.  announced elements (5, or 0xFFFF as written
 * over a count) where four are stored, and with odd one byte more (not a whole number of elements).  Lenient mode takes
 * the count from the length where that is a whole number of vertices, UVs
 * or faces, and reads the vertex flags there are (the odd byte is the
 * chunk's excess); it skips the chunk otherwise (a material list always). */
static void count_case(unsigned id, const char *path, int odd, unsigned announced)
{
    tk_buf b;
    rec r;
    size_t at, err_at, next_at;
    unsigned i;
    int recovered;
    const rev *v;
    char p5[64];
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    open_bad_object(&b);
    tk_begin(&b, 0x4100);
    if (id != 0x4110)
        put_points(&b, 3);
    at = b.len;
    if (id == 0x4130) {
        tk_begin(&b, 0x4120);
        tk_u16(&b, 1);
        tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 0);
        at = b.len;
        tk_begin(&b, 0x4130);
        tk_str(&b, "mat");
        err_at = b.len + 2;
        tk_u16(&b, 3); /* three entries announced, two stored */
        tk_u16(&b, 0); tk_u16(&b, 0);
        tk_end(&b);
        next_at = b.len;
        tk_begin(&b, 0x4130);
        tk_str(&b, "m2");
        tk_u16(&b, 1);
        tk_u16(&b, 0);
        tk_end(&b);
        tk_end(&b); /* 4120 */
    } else {
        static const unsigned elem[][2] = { { 0x4110, 12 }, { 0x4120, 8 }, { 0x4140, 8 }, { 0x4111, 2 } };
        unsigned size = 0;
        for (i = 0; i < 4; i++)
            if (elem[i][0] == id)
                size = elem[i][1];
        tk_begin(&b, id);
        err_at = b.len + 2;
        tk_u16(&b, announced); /* four stored */
        for (i = 0; i < 4 * size + (odd ? 1u : 0u); i++)
            tk_u8(&b, 0);
        tk_end(&b);
        next_at = b.len;
        tk_begin(&b, 0x4160);
        for (i = 0; i < 12; i++)
            tk_f32(&b, 0.0f);
        tk_end(&b);
    }
    tk_end(&b); /* 4100 */
    tk_end(&b); /* 4000 "bad" */
    put_object(&b, "c", 3);
    close_all(&b);
    recovered = id == 0x4111 || (id != 0x4130 && !odd);
    sprintf(p5, "%s/%04X", path, id);
    {
        both_modes_msgs(&r, &b, LIB3DSC_E_COUNT, (uint32_t)err_at, p5, "element count does not fit its chunk",
                        !recovered ? "element count does not fit its chunk"
                        : id == 0x4111 ? "element count does not fit its chunk; the vertex flags there read"
                                       : "element count does not fit its chunk; recovered from its length",
                        LIB3DSC_OK, odd && recovered ? 2 : 1);
    }
    CHECK_EQ_INT(warning_n(&r, 0)->detail, id == 0x4130 ? 3 : announced);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)at), 1);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)at), 1);
    if (recovered) {
        /* the four elements there, counted so */
        v = first_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at);
        CHECK(v && v->u[0] == 4 && v > warning_n(&r, 0));
        v = first_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at);
        CHECK(v && v->first == 0 && v->count == 4 && v->total == 4);
        if (odd) { /* the odd byte: excess, reported */
            expect_warning(warning_n(&r, 1), LIB3DSC_E_LAYOUT, (uint32_t)next_at - 1u, p5,
                           "chunk longer than its layout");
            v = first_at(&r, LIB3DSC_EV_RAW, (uint32_t)at);
            CHECK(v && v->raw_kind == LIB3DSC_RAW_EXCESS && v->raw_size == 1 && v->raw_offset == next_at - 1u);
        }
    } else {
        /* no VALUE carrying the count, no batches */
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at), 0);
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at), 0);
    }
    /* the next sibling and the next object still come */
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_VALUE, (uint32_t)next_at), 1);
    expect_object_c(&r);
    tk_free(&b);
    rec_free(&r);
    {
        char name[64];
        sprintf(name, "count %u of %04X%s", announced, id, odd ? ", odd length" : "");
        CASE_END(name);
    }
}

/* A track inside 4D4D/B000/B002 after its node header; the second track is intact. */
static void begin_node(tk_buf *b)
{
    tk_begin(b, 0x4D4D);
    tk_begin(b, 0xB000);
    tk_begin(b, 0xB002);
    tk_node_hdr(b, "box", 0, 0, 0xFFFF);
}

static void track_header(tk_buf *b, unsigned id, uint32_t count)
{
    tk_begin(b, id);
    tk_u16(b, 0);
    tk_u32(b, 0);
    tk_u32(b, 0);
    tk_u32(b, count);
}

static void put_rot_track(tk_buf *b)
{
    track_header(b, 0xB021, 1);
    tk_u32(b, 0); tk_u16(b, 0);
    tk_f32(b, 0.0f); tk_f32(b, 0.0f); tk_f32(b, 0.0f); tk_f32(b, 1.0f);
    tk_end(b);
}

static void test_count_track(void)
{
    tk_buf b;
    rec r;
    size_t at, next_at;
    int variant;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    /* a huge key count: reported before the VALUE that would carry it */
    tk_init(&b);
    begin_node(&b);
    at = b.len;
    track_header(&b, 0xB020, 0xFFFFFFFFu);
    tk_u32(&b, 0); tk_u16(&b, 0);
    tk_f32(&b, 1.0f); tk_f32(&b, 2.0f); tk_f32(&b, 3.0f);
    tk_end(&b);
    next_at = b.len;
    put_rot_track(&b);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_COUNT, (uint32_t)(at + 20), "4D4D/B000/B002/B020",
               "element count does not fit its chunk", LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 0xFFFFFFFFu);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at), 0);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at), 0);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)at), 1);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)next_at), 1);
    tk_free(&b);

    /* keys longer than the minimum because of their spline flags: the count
     * passes the first check, the keys then run past the chunk's end.
     * variant 0: the only key has all five spline floats;
     * variant 1: key 0 is plain, key 1 has tension and continuity. */
    for (variant = 0; variant <= 1; variant++) {
        size_t end;
        tk_init(&b);
        begin_node(&b);
        at = b.len;
        track_header(&b, 0xB020, (uint32_t)(variant + 1));
        if (variant) {
            tk_u32(&b, 0); tk_u16(&b, 0);
            tk_f32(&b, 1.0f); tk_f32(&b, 2.0f); tk_f32(&b, 3.0f);
        }
        /* 18 bytes, what a plain key needs; this key says it needs more */
        tk_u32(&b, 5);
        tk_u16(&b, variant ? 0x03u : 0x1Fu);
        tk_f32(&b, 1.0f); tk_f32(&b, 2.0f); tk_f32(&b, 3.0f);
        tk_end(&b);
        end = b.len;
        next_at = b.len;
        put_rot_track(&b);
        close_all(&b);
        both_modes(&r, &b, LIB3DSC_E_COUNT, (uint32_t)end, "4D4D/B000/B002/B020",
                   "track keys run past the end of their chunk", LIB3DSC_OK, 1);
        CHECK_EQ_INT(warning_n(&r, 0)->detail, (uint32_t)(variant + 1));
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at), 1);
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)at), 1);
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)next_at), 1);
        tk_free(&b);
    }
    rec_free(&r);
    CASE_END("track key count");
}

/* ---- indices ---------------------------------------------------------------- */

static void test_face_index(void)
{
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    size_t at, at2, i, k;
    const rev *batch = NULL;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    tk_open_object(&b, "bad");
    tk_begin(&b, 0x4100);
    put_points(&b, 3);
    at = b.len;
    tk_begin(&b, 0x4120);
    /* 60 faces: two batches of 48 by default; face 50 (second batch) and
     * face 55 are out of range, face 2 uses the highest valid index */
    tk_u16(&b, 60);
    for (i = 0; i < 60; i++) {
        unsigned c = i == 50 ? 3u : i == 55 ? 9u : 2u;
        tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, c); tk_u16(&b, 7);
    }
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    /* a second object with its own bad face: its own warning */
    tk_begin(&b, 0x4000);
    tk_str(&b, "c");
    tk_begin(&b, 0x4100);
    put_points(&b, 3);
    at2 = b.len;
    tk_begin(&b, 0x4120);
    tk_u16(&b, 1);
    tk_u16(&b, 4); tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, 0);
    tk_end(&b);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_INDEX, (uint32_t)(at + 8 + 50 * 8), "4D4D/3D3D/4000/4100/4120",
               "face index beyond the vertex count", LIB3DSC_OK, 2);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 3);
    expect_warning(warning_n(&r, 1), LIB3DSC_E_INDEX, (uint32_t)(at2 + 8), "4D4D/3D3D/4000/4100/4120",
                   "face index beyond the vertex count");
    CHECK_EQ_INT(warning_n(&r, 1)->detail, 4);
    /* the faces still arrive as stored, all 60 */
    k = 0;
    for (i = 0; i < r.n; i++)
        if (r.ev[i].type == LIB3DSC_EV_ARRAY && r.ev[i].chunk_offset == at) {
            k += r.ev[i].count;
            if (r.ev[i].first == 48)
                batch = &r.ev[i];
        }
    CHECK_EQ_INT(k, 60);
    CHECK(batch != NULL);
    if (batch) {
        CHECK_EQ_INT(batch->u16[8], 0); /* face 50 = batch element 2 */
        CHECK_EQ_INT(batch->u16[9], 1);
        CHECK_EQ_INT(batch->u16[10], 3);
        CHECK_EQ_INT(batch->u16[11], 7);
    }
    {
        const rev *f2 = first_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at2);
        CHECK(f2 && f2->u16[0] == 4);
    }
    /* the warning comes before the batch holding the bad face */
    for (i = 0; i < r.n && r.ev[i].type != LIB3DSC_EV_WARNING; i++) {
    }
    CHECK(i + 1 < r.n && r.ev[i + 1].type == LIB3DSC_EV_ARRAY && r.ev[i + 1].first == 48);
    /* a larger batch buffer: one batch, the same warning offset */
    {
        static double big[2048];
        lib3dsc_options o;
        lib3dsc_status st;
        memset(&o, 0, sizeof o);
        o.batch_buffer = big;
        o.batch_buffer_size = sizeof big;
        r.n = 0;
        r.p = &p;
        lib3dsc_init(&p, &o, on_event, &r);
        st = lib3dsc_parse_buffer(&p, b.data, b.len);
        CHECK_EQ_INT(st, LIB3DSC_OK);
        expect_warning(warning_n(&r, 0), LIB3DSC_E_INDEX, (uint32_t)(at + 8 + 50 * 8),
                       "4D4D/3D3D/4000/4100/4120", "face index beyond the vertex count");
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at), 1);
    }
    tk_free(&b);
    rec_free(&r);
    CASE_END("face index");
}

/* An object whose mesh has 3 vertices and 2 faces, left open inside the
 * face array (for its sub-chunks). */
static void open_two_faces(tk_buf *b, const char *name)
{
    tk_open_object(b, name);
    tk_begin(b, 0x4100);
    put_points(b, 3);
    tk_begin(b, 0x4120);
    tk_u16(b, 2);
    tk_u16(b, 0); tk_u16(b, 1); tk_u16(b, 2); tk_u16(b, 7);
    tk_u16(b, 2); tk_u16(b, 1); tk_u16(b, 0); tk_u16(b, 7);
}

/* The log of a lenient parse fed whole, and the same fed a byte at a time
 * with the callback suspending on every event, must be the same text; the
 * whole-feed log is returned for the caller's own checks. */
static void same_log_suspended(const tk_buf *b, tk_log *whole)
{
    lib3dsc_parser p;
    tk_log bytewise;
    tk_log_init(whole);
    tk_log_init(&bytewise);
    bytewise.suspend_every = 1;
    CHECK_EQ_INT(tk_parse(b->data, b->len, 0, 0, whole, &p), LIB3DSC_OK);
    CHECK_EQ_INT(tk_parse(b->data, b->len, 1, 0, &bytewise, &p), LIB3DSC_OK);
    CHECK_EQ_INT(bytewise.events, whole->events);
    CHECK(bytewise.len == whole->len && memcmp(bytewise.text, whole->text, whole->len) == 0);
    tk_log_free(&bytewise);
}

/* The text of the log line that follows the first line containing `after`
 * (empty if none). */
static void line_after(const tk_log *l, const char *after, char *out, size_t cap)
{
    const char *at = strstr(l->text, after), *start, *end;
    out[0] = 0;
    if (!at || !(start = strchr(at, '\n')))
        return;
    start++;
    end = strchr(start, '\n');
    if (!end)
        end = l->text + l->len;
    snprintf(out, cap, "%.*s", (int)(end - start), start);
}

/* A warning raised while a chunk's value waits to go out (it is decoded in
 * the event's union, where the warning is built too) leaves the value as it
 * was: the same events, values included, whether the input comes whole or a
 * byte at a time with a suspension on every event. */
static void test_warning_keeps_pending_value(void)
{
    tk_buf b;
    tk_log l;
    char line[512], name[400];
    CASE_BEGIN;
    /* three smoothing groups for two faces: E_COUNT between the 4150's
     * decoding and its VALUE, which must still say 3 */
    open_two_faces(&b, "smooth");
    tk_begin(&b, 0x4150);
    tk_u32(&b, 0x11); tk_u32(&b, 0x22); tk_u32(&b, 0x44);
    close_all(&b);
    same_log_suspended(&b, &l);
    line_after(&l, TK_TEXT("smoothing groups do not match the face count", "error -8"), line, sizeof line);
    CHECK(strstr(line, "4150@") != NULL && strstr(line, " VALUE bytes=count=3") != NULL);
    CHECK(strstr(l.text, "4150@") && strstr(strstr(l.text, "4150@"), "ARRAY first=0 count=3 total=3") != NULL);
    tk_log_free(&l);
    tk_free(&b);

    /* faces before their 4110 use vertex 5: E_INDEX between the 4110's
     * decoding and its VALUE (count 4) */
    tk_open_object(&b, "early");
    tk_begin(&b, 0x4100);
    tk_begin(&b, 0x4120);
    tk_u16(&b, 1);
    tk_u16(&b, 0); tk_u16(&b, 5); tk_u16(&b, 2); tk_u16(&b, 7);
    tk_end(&b);
    put_points(&b, 4);
    close_all(&b);
    same_log_suspended(&b, &l);
    line_after(&l, TK_TEXT("faces before this point array use vertices beyond its count", "error -10"), line,
               sizeof line);
    CHECK(strstr(line, "4110@") != NULL && strstr(line, " VALUE bytes=count=4") != NULL);
    CHECK(strstr(l.text, "ARRAY first=0 count=4 total=4") != NULL);
    tk_log_free(&l);
    tk_free(&b);

    /* a keyframer header whose name is cut (E_STRING) between its fields:
     * the revision before it and the length after it survive */
    memset(name, 'k', sizeof name - 1);
    name[sizeof name - 1] = 0;
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    tk_begin(&b, 0xB000);
    tk_begin(&b, 0xB00A);
    tk_u16(&b, 5);
    tk_str(&b, name);
    tk_u32(&b, 1234567u);
    close_all(&b);
    same_log_suspended(&b, &l);
    line_after(&l, TK_TEXT("string longer than the parser's buffer; cut", "error -9"), line, sizeof line);
    CHECK(strstr(line, "B00A@") != NULL && strstr(line, " VALUE rev=5 name=\"kkk") != NULL);
    CHECK(strstr(line, "\" len=1234567") != NULL);
    tk_log_free(&l);
    tk_free(&b);
    CASE_END("warning keeps the pending value");
}

/* faces before a 4110 of their mesh: checked when its count comes, as the
 * writer refuses them: faces before the first 4110 (found reading the
 * writer's coverage), and faces between two, the second of fewer vertices
 * (found by fuzz_writer's repair leg) */
static void check_faces_before_points(int points_first, const char *name)
{
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    size_t at;
    unsigned points;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    for (points = 3; points <= 4; points++) {
        tk_open_object(&b, "early");
        tk_begin(&b, 0x4100);
        if (points_first)
            put_points(&b, 4);
        tk_begin(&b, 0x4120);
        tk_u16(&b, 2);
        tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 7);
        tk_u16(&b, 3); tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 7);
        tk_end(&b);
        at = b.len;
        put_points(&b, points);
        close_all(&b);
        if (points == 3) {
            both_modes(&r, &b, LIB3DSC_E_INDEX, (uint32_t)(at + 8), "4D4D/3D3D/4000/4100/4110",
                       "faces before this point array use vertices beyond its count", LIB3DSC_OK, 1);
            CHECK_EQ_INT(warning_n(&r, 0)->detail, 3);
        } else {
            /* index 3 is in range of 4 vertices */
            CHECK_EQ_INT(run(&r, &p, &b, LIB3DSC_STRICT), LIB3DSC_OK);
            CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 0);
        }
        tk_free(&b);
    }
    rec_free(&r);
    CASE_END(name);
}

static void test_faces_before_points(void)
{
    check_faces_before_points(0, "faces before points");
    check_faces_before_points(1, "second point array shorter than the faces before it");
}

static void test_material_index(void)
{
    tk_buf b;
    rec r;
    size_t at, entries;
    const rev *a;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    open_two_faces(&b, "bad");
    at = b.len;
    tk_begin(&b, 0x4130);
    tk_str(&b, "m");
    tk_u16(&b, 3);
    entries = b.len;
    tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 5); /* 2 and 5 are out of range */
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_INDEX, (uint32_t)(entries + 2), "4D4D/3D3D/4000/4100/4120/4130",
               "face-material entry beyond the face count", LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 2);
    a = first_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at);
    CHECK(a != NULL);
    if (a) {
        CHECK_EQ_INT(a->count, 3);
        CHECK_EQ_INT(a->u16[0], 1);
        CHECK_EQ_INT(a->u16[1], 2);
        CHECK_EQ_INT(a->u16[2], 5);
    }
    expect_object_c(&r);
    tk_free(&b);
    rec_free(&r);
    CASE_END("face-material index");
}

/* ---- depth ---------------------------------------------------------------- */

static void test_depth(void)
{
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    size_t at, deep_at, i;
    lib3dsc_status st;
    char want[300];
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    /* max_depth 3: 4D4D/3D3D/4000 may be open, a 4100 inside is one too many */
    tk_open_object(&b, "a");
    at = b.len;
    tk_begin(&b, 0x4100);
    put_points(&b, 3);
    tk_end(&b);
    tk_end(&b);
    tk_begin(&b, 0x4000);
    tk_str(&b, "c");
    tk_end(&b);
    tk_begin(&b, 0x0100);
    tk_f32(&b, 2.0f);
    tk_end(&b);
    close_all(&b);
    st = run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 3, 0);
    expect_error(&p, st, LIB3DSC_E_DEPTH, (uint32_t)at, "4D4D/3D3D/4000/4100", "chunks nested deeper than the limit");
    CHECK_EQ_INT(lib3dsc_last_error(&p)->detail, 3);
    st = run_opt(&r, &p, b.data, b.len, 0, 3, 1);
    CHECK_EQ_INT(st, LIB3DSC_OK);
    CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 1);
    expect_warning(warning_n(&r, 0), LIB3DSC_E_DEPTH, (uint32_t)at, "4D4D/3D3D/4000/4100",
                   "chunks nested deeper than the limit");
    /* only the deep chunk is skipped: its siblings' successors still come */
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_BEGIN, 0x4100), 0);
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_BEGIN, 0x4110), 0);
    CHECK(value_named(&r, 0x4000, "c") != NULL);
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_VALUE, 0x0100), 1);
    check_nesting(&r, 1);
    /* default and max_depth 5 (4D4D/3D3D/4000/4100/4110) accept it */
    CHECK_EQ_INT(run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 0, 0), LIB3DSC_OK);
    CHECK_EQ_INT(run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 5, 0), LIB3DSC_OK);
    st = run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 4, 0);
    expect_error(&p, st, LIB3DSC_E_DEPTH, (uint32_t)at + 6, "4D4D/3D3D/4000/4100/4110",
                 "chunks nested deeper than the limit");
    /* max_depth 1: the root alone */
    st = run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 1, 0);
    expect_error(&p, st, LIB3DSC_E_DEPTH, 6, "4D4D/3D3D", "chunks nested deeper than the limit");
    tk_free(&b);

    /* The deepest nesting the chunk table allows, 4D4D/3D3D/4000/4100/4120/4130
     * (6 open chunks): fine with the default and with max_depth 6, one too
     * many for max_depth 5. */
    tk_open_object(&b, "a");
    tk_begin(&b, 0x4100);
    put_points(&b, 3);
    tk_begin(&b, 0x4120);
    tk_u16(&b, 1);
    tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 7);
    deep_at = b.len;
    tk_begin(&b, 0x4130);
    tk_str(&b, "m");
    tk_u16(&b, 1);
    tk_u16(&b, 0);
    close_all(&b);
    CHECK_EQ_INT(run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 0, 0), LIB3DSC_OK);
    CHECK_EQ_INT(run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 6, 0), LIB3DSC_OK);
    st = run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 5, 0);
    expect_error(&p, st, LIB3DSC_E_DEPTH, (uint32_t)deep_at, "4D4D/3D3D/4000/4100/4120/4130",
                 "chunks nested deeper than the limit");
    tk_free(&b);

    /* The default limit (LIB3DSC_MAX_DEPTH = 12) cannot be reached: no known
     * container may stand inside itself, and unknown or misplaced chunks are
     * read as bytes, not as sub-chunks.  A chain of 20 nested 3D3D chunks
     * is a placement error at the second one, not a depth error. */
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    for (i = 0; i < 20; i++)
        tk_begin(&b, 0x3D3D);
    close_all(&b);
    st = run_opt(&r, &p, b.data, b.len, LIB3DSC_STRICT, 0, 0);
    expect_error(&p, st, LIB3DSC_E_PARENT, 12, "4D4D/3D3D/3D3D",
                 "known chunk where it may not stand; kept as unknown");
    st = run_opt(&r, &p, b.data, b.len, 0, 0, 0);
    CHECK_EQ_INT(st, LIB3DSC_OK);
    CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 1);
    for (i = 0; i < r.n; i++)
        CHECK(r.ev[i].depth <= 2);
    /* with the limit at its maximum the same */
    CHECK_EQ_INT(run_opt(&r, &p, b.data, b.len, 0, LIB3DSC_MAX_DEPTH, 0), LIB3DSC_OK);
    want_text(want, sizeof want, 12, "4D4D/3D3D/3D3D", LIB3DSC_E_PARENT,
              "known chunk where it may not stand; kept as unknown");
    CHECK_EQ_STR(warning_n(&r, 0)->text, want);
    tk_free(&b);
    rec_free(&r);
    CASE_END("nesting depth");
}

/* ---- strings ------------------------------------------------------------- */

static void test_string_unterminated(void)
{
    tk_buf b;
    rec r;
    size_t at, end, next_at;
    unsigned which;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    for (which = 0; which < 4; which++) {
        const char *path = "";
        tk_init(&b);
        tk_begin(&b, 0x4D4D);
        if (which == 0) { /* 4000: the name runs to the chunk end */
            tk_begin(&b, 0x3D3D);
            put_object(&b, "a", 3);
            at = b.len;
            tk_begin(&b, 0x4000);
            tk_bytes(&b, "abc", 3);
            tk_end(&b);
            end = next_at = b.len;
            put_object(&b, "c", 3);
            path = "4D4D/3D3D/4000";
        } else if (which == 1) { /* A000 */
            tk_begin(&b, 0x3D3D);
            tk_begin(&b, 0xAFFF);
            at = b.len;
            tk_begin(&b, 0xA000);
            tk_bytes(&b, "red", 3);
            tk_end(&b);
            end = next_at = b.len;
            tk_begin(&b, 0xA020);
            tk_begin(&b, 0x0011);
            tk_u8(&b, 1); tk_u8(&b, 2); tk_u8(&b, 3);
            tk_end(&b);
            tk_end(&b);
            tk_end(&b);
            path = "4D4D/3D3D/AFFF/A000";
        } else if (which == 2) { /* B010: no NUL, so no flags either */
            tk_begin(&b, 0xB000);
            tk_begin(&b, 0xB002);
            at = b.len;
            tk_begin(&b, 0xB010);
            tk_bytes(&b, "box", 3);
            tk_end(&b);
            end = next_at = b.len;
            put_rot_track(&b);
            path = "4D4D/B000/B002/B010";
        } else { /* 4130 */
            tk_begin(&b, 0x3D3D);
            tk_begin(&b, 0x4000);
            tk_str(&b, "a");
            tk_begin(&b, 0x4100);
            put_points(&b, 3);
            tk_begin(&b, 0x4120);
            tk_u16(&b, 1);
            tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 7);
            at = b.len;
            tk_begin(&b, 0x4130);
            tk_bytes(&b, "mat\1\2", 5);
            tk_end(&b);
            end = next_at = b.len;
            tk_begin(&b, 0x4130);
            tk_str(&b, "m2");
            tk_u16(&b, 1);
            tk_u16(&b, 0);
            tk_end(&b);
            path = "4D4D/3D3D/4000/4100/4120/4130";
        }
        close_all(&b);
        both_modes(&r, &b, LIB3DSC_E_STRING, (uint32_t)end, path, "string not terminated inside its chunk",
                   LIB3DSC_OK, 1);
        /* lenient: the chunk ends with no value; its next sibling comes */
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at), 0);
        CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)at), 1);
        CHECK(first_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)next_at) != NULL);
        if (which == 0)
            expect_object_c(&r);
        tk_free(&b);
    }
    rec_free(&r);
    CASE_END("unterminated strings");
}

static void test_string_too_long(void)
{
    /* the parser keeps LIB3DSC_SCRATCH_SIZE - 17 = 367 characters */
    enum { KEEP = LIB3DSC_SCRATCH_SIZE - 17 };
    char name[420];
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    size_t at, nul_at;
    const rev *v;
    int len;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    for (len = KEEP; len <= 400; len += 400 - KEEP) {
        memset(name, 0, sizeof name);
        memset(name, 'n', (size_t)len);
        name[0] = 'A';
        name[KEEP - 1] = 'Z';
        tk_open_mdata(&b);
        at = b.len;
        tk_begin(&b, 0x4000);
        nul_at = b.len + (size_t)len;
        tk_str(&b, name);
        tk_begin(&b, 0x4100);
        put_points(&b, 3);
        tk_end(&b);
        tk_end(&b);
        put_object(&b, "c", 3);
        close_all(&b);
        if (len == KEEP) {
            CHECK_EQ_INT(run(&r, &p, &b, LIB3DSC_STRICT), LIB3DSC_OK);
            v = first_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at);
            CHECK(v && strcmp(v->str, name) == 0);
        } else {
            both_modes(&r, &b, LIB3DSC_E_STRING, (uint32_t)nul_at, "4D4D/3D3D/4000",
                       "string longer than the parser's buffer; cut", LIB3DSC_OK, 1);
            /* lenient: cut to what fits, NUL-terminated; the object's
             * sub-chunks still follow */
            v = first_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at);
            CHECK(v != NULL);
            if (v) {
                CHECK_EQ_INT(strlen(v->str), KEEP);
                CHECK(strncmp(v->str, name, KEEP) == 0);
                CHECK(v > warning_n(&r, 0)); /* the warning comes first */
            }
            CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_ARRAY, 0x4110), 2);
            expect_object_c(&r);
        }
        tk_free(&b);
    }

    /* in a node header: the name is cut, the fields after it stay right */
    memset(name, 'x', 400);
    name[400] = 0;
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    tk_begin(&b, 0xB000);
    tk_begin(&b, 0xB002);
    at = b.len;
    tk_begin(&b, 0xB010);
    nul_at = b.len + 400;
    tk_str(&b, name);
    tk_u16(&b, 0x4000); tk_u16(&b, 2); tk_u16(&b, 0xFFFF);
    tk_end(&b);
    put_rot_track(&b);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_STRING, (uint32_t)nul_at, "4D4D/B000/B002/B010",
               "string longer than the parser's buffer; cut", LIB3DSC_OK, 1);
    v = first_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at);
    CHECK(v != NULL);
    if (v) {
        CHECK(strlen(v->str) < 400 && strncmp(v->str, name, strlen(v->str)) == 0);
        CHECK_EQ_INT(v->u[0], 0x4000);
        CHECK_EQ_INT(v->u[1], 2);
        CHECK_EQ_INT(v->u[2], 0xFFFF);
    }
    tk_free(&b);

    /* A morph track key's target name is a string like the others: one longer
     * than the parser's buffer is reported as E_STRING (warning in lenient,
     * error in strict), and where it is cut must not depend on the batch
     * buffer, which only changes how arrays are batched. */
    tk_init(&b);
    begin_node(&b);
    at = b.len;
    track_header(&b, 0xB026, 1);
    tk_u32(&b, 0);
    tk_u16(&b, 0);
    nul_at = b.len + 400;
    tk_str(&b, name);
    tk_end(&b);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_STRING, (uint32_t)nul_at, "4D4D/B000/B002/B026",
               "string longer than the parser's buffer; cut", LIB3DSC_OK, 1);
    v = first_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at);
    CHECK(v != NULL);
    if (v) {
        static double big[512]; /* 4 KiB, aligned for floats and pointers */
        char cut[420];
        lib3dsc_options o;
        size_t keep = strlen(v->str);
        CHECK(keep > 0 && keep < 400 && strncmp(v->str, name, keep) == 0);
        strcpy(cut, v->str);
        memset(&o, 0, sizeof o);
        o.batch_buffer = big;
        o.batch_buffer_size = sizeof big;
        r.n = 0;
        r.p = &p;
        lib3dsc_init(&p, &o, on_event, &r);
        CHECK_EQ_INT(lib3dsc_parse_buffer(&p, b.data, b.len), LIB3DSC_OK);
        v = first_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at);
        CHECK(v != NULL);
        if (v && strcmp(v->str, cut) != 0)
            fprintf(stderr, "  morph name: %lu chars with the default buffer, %lu with a 4 KiB batch buffer\n",
                    (unsigned long)keep, (unsigned long)strlen(v->str));
        CHECK(v && strcmp(v->str, cut) == 0);
        CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 1);
    }
    tk_free(&b);
    rec_free(&r);
    CASE_END("strings longer than the buffer");
}

/* ---- roots and trailing bytes --------------------------------------------- */

static void test_not_3ds(void)
{
    static const char turbo[] = "Turbo C Project File \x1a";
    /* each root with a child that may stand in it */
    static const uint16_t roots[][2] = { { 0x4D4D, 0x3D3D }, { 0xC23D, 0x3D3D }, { 0x3DAA, 0xAFFF } };
    static const uint16_t not_roots[] = { 0x4D4E, 0x3D3D, 0x0000, 0xFFFF };
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    uint32_t flags;
    size_t i;
    char path[8];
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    for (flags = 0; flags <= LIB3DSC_STRICT; flags++) {
        for (i = 0; i < sizeof not_roots / sizeof not_roots[0]; i++) {
            tk_init(&b);
            tk_begin(&b, not_roots[i]);
            tk_u32(&b, 0);
            tk_end(&b);
            sprintf(path, "%04X", not_roots[i]);
            expect_error(&p, run(&r, &p, &b, flags), LIB3DSC_E_NOT_3DS, 0, path,
                         "first chunk is not a 3DS, .prj or .mli root");
            CHECK_EQ_INT(lib3dsc_last_error(&p)->detail, not_roots[i]);
            CHECK_EQ_INT(r.n, 0);
            tk_free(&b);
        }
        expect_error(&p, run_opt(&r, &p, turbo, sizeof turbo - 1, flags, 0, 0), LIB3DSC_E_NOT_3DS, 0, "7554",
                     "first chunk is not a 3DS, .prj or .mli root");
        expect_error(&p, run_opt(&r, &p, turbo, sizeof turbo - 1, flags, 0, 1), LIB3DSC_E_NOT_3DS, 0, "7554",
                     "first chunk is not a 3DS, .prj or .mli root");
        /* the three roots are accepted */
        for (i = 0; i < 3; i++) {
            tk_init(&b);
            tk_begin(&b, roots[i][0]);
            tk_flag(&b, roots[i][1]);
            close_all(&b);
            CHECK_EQ_INT(run(&r, &p, &b, flags), LIB3DSC_OK);
            tk_free(&b);
        }
    }
    rec_free(&r);
    CASE_END("not a 3DS root");
}

static void test_trailing(void)
{
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    size_t root_len, used = 0;
    lib3dsc_status st;
    const rev *w;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    tk_begin(&b, 0x0002);
    tk_u32(&b, 3);
    close_all(&b);
    root_len = b.len;
    tk_bytes(&b, "\0\0junk", 6);
    /* strict: an error at the first trailing byte, from feed itself */
    {
        lib3dsc_options o;
        memset(&o, 0, sizeof o);
        o.flags = LIB3DSC_STRICT;
        r.n = 0;
        r.p = &p;
        lib3dsc_init(&p, &o, on_event, &r);
        st = lib3dsc_feed(&p, b.data, b.len, &used);
        expect_error(&p, st, LIB3DSC_E_TRAILING, (uint32_t)root_len, "-", "bytes after the root chunk");
        CHECK_EQ_INT(used, root_len);
        CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_END, 0x4D4D), 1);
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_E_TRAILING);
        /* and when the trailing bytes come in a later feed */
        lib3dsc_init(&p, &o, on_event, &r);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data, root_len, NULL), LIB3DSC_DONE);
        st = lib3dsc_feed(&p, b.data + root_len, b.len - root_len, &used);
        expect_error(&p, st, LIB3DSC_E_TRAILING, (uint32_t)root_len, "-", "bytes after the root chunk");
        CHECK_EQ_INT(used, 0);
    }
    /* lenient: one warning (no chunk), DONE, OK; also a byte at a time */
    {
        size_t piece;
        for (piece = 0; piece <= 1; piece++) {
            st = run_opt(&r, &p, b.data, b.len, 0, 0, piece);
            CHECK_EQ_INT(st, LIB3DSC_OK);
            CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 1);
            w = warning_n(&r, 0);
            expect_warning(w, LIB3DSC_E_TRAILING, (uint32_t)root_len, "-", "bytes after the root chunk; ignored");
            CHECK(w && !w->has_chunk);
            CHECK(w == &r.ev[r.n - 1]); /* after the root's END */
            CHECK_EQ_INT(lib3dsc_offset(&p), b.len);
        }
        r.n = 0;
        lib3dsc_init(&p, NULL, on_event, &r);
        CHECK_EQ_INT(lib3dsc_feed(&p, b.data, b.len, NULL), LIB3DSC_DONE);
        CHECK_EQ_INT(lib3dsc_feed(&p, "more", 4, NULL), LIB3DSC_DONE);
        CHECK_EQ_INT(lib3dsc_finish(&p), LIB3DSC_OK);
        CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), 1);
    }
    tk_free(&b);
    rec_free(&r);
    CASE_END("trailing bytes");
}

/* ---- fixed layouts -------------------------------------------------------- */

static void test_layout(void)
{
    tk_buf b;
    rec r;
    lib3dsc_parser p;
    size_t at, end;
    const rev *raw;
    int i;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    /* a camera with 10 of its 32 bytes */
    tk_open_object(&b, "cam");
    at = b.len;
    tk_begin(&b, 0x4700);
    tk_f32(&b, 1.0f); tk_f32(&b, 2.0f); tk_u16(&b, 0);
    tk_end(&b);
    end = b.len;
    tk_end(&b);
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_LAYOUT, (uint32_t)end, "4D4D/3D3D/4000/4700", "chunk shorter than its layout",
               LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 16);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at), 0);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)at), 1);
    expect_object_c(&r);
    tk_free(&b);

    /* a camera with all 32 bytes is fine */
    tk_open_object(&b, "cam");
    at = b.len;
    tk_begin(&b, 0x4700);
    for (i = 0; i < 8; i++)
        tk_f32(&b, (float)i);
    close_all(&b);
    CHECK_EQ_INT(run(&r, &p, &b, LIB3DSC_STRICT), LIB3DSC_OK);
    raw = first_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at);
    CHECK(raw && raw->f[7] == 7.0f);
    tk_free(&b);

    /* master scale with two bytes more than its float */
    tk_open_mdata(&b);
    at = b.len;
    tk_begin(&b, 0x0100);
    tk_f32(&b, 1.5f);
    tk_u8(&b, 0xAA); tk_u8(&b, 0xBB);
    tk_end(&b);
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_LAYOUT, (uint32_t)(at + 10), "4D4D/3D3D/0100", "chunk longer than its layout",
               LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 2);
    raw = first_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at);
    CHECK(raw && raw->f[0] == 1.5f && raw < warning_n(&r, 0));
    raw = first_at(&r, LIB3DSC_EV_RAW, (uint32_t)at);
    CHECK(raw != NULL);
    if (raw) {
        CHECK_EQ_INT(raw->raw_kind, LIB3DSC_RAW_EXCESS);
        CHECK_EQ_INT(raw->raw_offset, at + 10);
        CHECK_EQ_INT(raw->raw_size, 2);
        CHECK_EQ_INT(raw->raw[0], 0xAA);
        CHECK_EQ_INT(raw->raw[1], 0xBB);
        CHECK(raw > warning_n(&r, 0));
    }
    expect_object_c(&r);
    tk_free(&b);

    /* a flag chunk with two payload bytes */
    tk_open_object(&b, "a");
    at = b.len;
    tk_begin(&b, 0x4010);
    tk_u16(&b, 0x0102);
    tk_end(&b);
    tk_end(&b);
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_LAYOUT, (uint32_t)(at + 6), "4D4D/3D3D/4000/4010", "chunk longer than its layout",
               LIB3DSC_OK, 1);
    raw = first_at(&r, LIB3DSC_EV_RAW, (uint32_t)at);
    CHECK(raw != NULL);
    if (raw) {
        CHECK_EQ_INT(raw->raw_kind, LIB3DSC_RAW_EXCESS);
        CHECK_EQ_INT(raw->raw_offset, at + 6);
        CHECK_EQ_INT(raw->raw_size, 2);
        CHECK_EQ_INT(raw->raw[0], 0x02);
    }
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)at), 1);
    expect_object_c(&r);
    tk_free(&b);
    rec_free(&r);
    CASE_END("fixed layouts");
}

/* ---- placement -------------------------------------------------------------- */

static void test_parent(void)
{
    tk_buf b;
    rec r;
    size_t at, mesh_at;
    const rev *v;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    /* a 4110 straight inside a 4000, before the object's real mesh */
    tk_open_object(&b, "a");
    at = b.len;
    put_points(&b, 3);
    mesh_at = b.len;
    tk_begin(&b, 0x4100);
    put_points(&b, 3);
    tk_end(&b);
    tk_end(&b);
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_PARENT, (uint32_t)at, "4D4D/3D3D/4000/4110",
               "known chunk where it may not stand; kept as unknown", LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 0x4000);
    /* lenient: kept as an unknown chunk, its payload as bytes */
    v = first_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)at);
    CHECK(v && !v->known && v->id == 0x4110 && v->parent == 0x4000 && v > warning_n(&r, 0));
    v = first_at(&r, LIB3DSC_EV_RAW, (uint32_t)at);
    CHECK(v && v->raw_kind == LIB3DSC_RAW_UNKNOWN && v->raw_offset == at + 6 && v->raw_size == 2 + 36);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_VALUE, (uint32_t)at), 0);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at), 0);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_END, (uint32_t)at), 1);
    /* the object's real mesh comes after it */
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)mesh_at), 1);
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_ARRAY, 0x4110), 2);
    expect_object_c(&r);
    tk_free(&b);

    /* a version chunk inside 3D3D instead of 4D4D */
    tk_open_mdata(&b);
    at = b.len;
    tk_begin(&b, 0x0002);
    tk_u32(&b, 3);
    tk_end(&b);
    tk_begin(&b, 0x3D3E);
    tk_u32(&b, 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_PARENT, (uint32_t)at, "4D4D/3D3D/0002",
               "known chunk where it may not stand; kept as unknown", LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 0x3D3D);
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_VALUE, 0x0002), 0);
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_VALUE, 0x3D3E), 1);
    tk_free(&b);
    rec_free(&r);
    CASE_END("chunk in the wrong place");
}

/* The exporter dialect: a smoothing list and a face-material list straight
 * under the mesh, after its face array.  The mesh has 3 vertices and two
 * faces; smoothing_masks masks follow the face array. */
static void put_lists_beside(tk_buf *b, unsigned smoothing_masks, size_t *smooth_at, size_t *mat_at)
{
    unsigned i;
    open_two_faces(b, "a");
    tk_end(b);
    *smooth_at = b->len;
    tk_begin(b, 0x4150);
    for (i = 0; i < smoothing_masks; i++)
        tk_u32(b, i ? 0x80000006u : 1u);
    tk_end(b);
    *mat_at = b->len;
    tk_begin(b, 0x4130);
    tk_str(b, "mat");
    tk_u16(b, 1);
    tk_u16(b, 1);
    tk_end(b);
    tk_end(b);
    tk_end(b);
    put_object(b, "c", 3);
    close_all(b);
}

static void test_lists_beside_faces(void)
{
    static const char dialect[] = "face list beside its mesh's face array (exporter dialect); read as the mesh's own";
    tk_buf b;
    rec r;
    size_t smooth_at, mat_at, at;
    const rev *v;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    put_lists_beside(&b, 2, &smooth_at, &mat_at);
    both_modes(&r, &b, LIB3DSC_E_PARENT, (uint32_t)smooth_at, "4D4D/3D3D/4000/4100/4150", dialect, LIB3DSC_OK, 2);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 0x4100);
    expect_warning(warning_n(&r, 1), LIB3DSC_E_PARENT, (uint32_t)mat_at, "4D4D/3D3D/4000/4100/4130", dialect);
    /* lenient: both decoded as the mesh's own, after their warnings */
    v = first_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)smooth_at);
    CHECK(v && v->known && v->id == 0x4150 && v->parent == 0x4100 && v > warning_n(&r, 0));
    v = first_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)smooth_at);
    CHECK(v && v->first == 0 && v->count == 2 && v->total == 2 && v->u[0] == 1u && v->u[1] == 0x80000006u);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_RAW, (uint32_t)smooth_at), 0);
    v = first_at(&r, LIB3DSC_EV_VALUE, (uint32_t)mat_at);
    CHECK(v && v->known && v->id == 0x4130 && strcmp(v->str, "mat") == 0 && v->u[0] == 1u);
    v = first_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)mat_at);
    CHECK(v && v->count == 1 && v->u16[0] == 1);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_RAW, (uint32_t)mat_at), 0);
    expect_object_c(&r);
    tk_free(&b);

    /* a smoothing list of three masks for two faces is not the mesh's: unknown */
    put_lists_beside(&b, 3, &smooth_at, &mat_at);
    both_modes(&r, &b, LIB3DSC_E_PARENT, (uint32_t)smooth_at, "4D4D/3D3D/4000/4100/4150",
               "known chunk where it may not stand; kept as unknown", LIB3DSC_OK, 2);
    v = first_at(&r, LIB3DSC_EV_BEGIN, (uint32_t)smooth_at);
    CHECK(v && !v->known);
    v = first_at(&r, LIB3DSC_EV_RAW, (uint32_t)smooth_at);
    CHECK(v && v->raw_kind == LIB3DSC_RAW_UNKNOWN && v->raw_size == 12);
    expect_warning(warning_n(&r, 1), LIB3DSC_E_PARENT, (uint32_t)mat_at, "4D4D/3D3D/4000/4100/4130", dialect);
    tk_free(&b);

    /* before the face array, the face count is not known: unknown */
    tk_open_object(&b, "a");
    tk_begin(&b, 0x4100);
    put_points(&b, 3);
    at = b.len;
    tk_begin(&b, 0x4150);
    tk_u32(&b, 1);
    tk_end(&b);
    tk_begin(&b, 0x4120);
    tk_u16(&b, 1);
    tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 7);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_PARENT, (uint32_t)at, "4D4D/3D3D/4000/4100/4150",
               "known chunk where it may not stand; kept as unknown", LIB3DSC_OK, 1);
    CHECK_EQ_INT(n_at(&r, LIB3DSC_EV_ARRAY, (uint32_t)at), 0);
    expect_object_c(&r);
    tk_free(&b);
    rec_free(&r);
    CASE_END("smoothing and material lists beside the face array");
}

/* Faces in a mesh that has no point array: reported at the mesh's end (no
 * vertex they index exists), with the largest index as the detail. */
static void test_faces_without_vertices(void)
{
    tk_buf b;
    rec r;
    size_t end_at;
    CASE_BEGIN;
    memset(&r, 0, sizeof r);
    tk_open_object(&b, "a");
    tk_begin(&b, 0x4100);
    tk_begin(&b, 0x4120);
    tk_u16(&b, 2);
    tk_u16(&b, 0); tk_u16(&b, 1); tk_u16(&b, 2); tk_u16(&b, 7);
    tk_u16(&b, 2); tk_u16(&b, 1); tk_u16(&b, 0); tk_u16(&b, 7);
    tk_end(&b); /* 4120 */
    tk_end(&b); /* 4100 */
    end_at = b.len;
    tk_end(&b); /* 4000 */
    put_object(&b, "c", 3);
    close_all(&b);
    both_modes(&r, &b, LIB3DSC_E_INDEX, (uint32_t)end_at, "4D4D/3D3D/4000/4100", "faces in a mesh without vertices",
               LIB3DSC_OK, 1);
    CHECK_EQ_INT(warning_n(&r, 0)->detail, 2);
    /* the faces came before the warning, the mesh's END after it */
    CHECK_EQ_INT(n_id(&r, LIB3DSC_EV_ARRAY, 0x4120), 2);
    CHECK(first_at(&r, LIB3DSC_EV_END, (uint32_t)(end_at - 6u - 2u - 2u * 8u - 6u)) > warning_n(&r, 0));
    expect_object_c(&r);
    tk_free(&b);
    rec_free(&r);
    CASE_END("faces in a mesh without vertices");
}

/* ---- smoke: damaged copies of the valid file --------------------------------- */

static uint32_t rng_state = 0x3D5C0DEu;

static uint32_t rnd(void)
{
    uint32_t x = rng_state; /* xorshift32 */
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return rng_state = x;
}

static unsigned long smoke_failures;

static void smoke_check(int ok, unsigned long iter, const char *what)
{
    tk_checks++;
    if (ok)
        return;
    tk_failures++;
    if (++smoke_failures <= 20)
        fprintf(stderr, "smoke iteration %lu: %s\n", iter, what);
}

static void smoke_props(const rec *r, const lib3dsc_parser *p, lib3dsc_status st, size_t len, int strict,
                        unsigned long iter)
{
    const lib3dsc_error *e = lib3dsc_last_error(p);
    uint32_t last_pos = 0, last_at = 0;
    size_t i;
    int order_ok = 1, pos_ok = 1;
    smoke_check(!r->runaway, iter, "runaway event stream");
    smoke_check(st == LIB3DSC_OK || (st < 0 && st >= LIB3DSC_E_IO), iter, "final status");
    if (st < 0) {
        char msg[300];
        smoke_check(e->code == st, iter, "last_error code = status");
        smoke_check(e->offset <= len, iter, "error offset within the input");
        smoke_check(e->message && (e->message[0] || !TK_NAMES), iter, "error message");
        smoke_check(e->depth <= LIB3DSC_MAX_DEPTH + 1, iter, "error path depth");
        smoke_check(lib3dsc_format_error(e, msg, sizeof msg) > 0 && msg[0], iter, "formatted error");
    }
    if (strict)
        smoke_check(n_type(r, LIB3DSC_EV_WARNING) == 0, iter, "strict mode emits no warning");
    for (i = 0; i < r->n; i++) {
        const rev *v = &r->ev[i];
        uint32_t at = 0;
        int positional = 1;
        if (v->pos < last_pos)
            pos_ok = 0;
        last_pos = v->pos;
        switch (v->type) {
        case LIB3DSC_EV_BEGIN: at = v->chunk_offset; pos_ok &= v->chunk_offset + 6u == v->pos; break;
        case LIB3DSC_EV_RAW: at = v->raw_offset; pos_ok &= v->raw_offset + v->raw_size == v->pos; break;
        case LIB3DSC_EV_WARNING: at = v->offset; pos_ok &= v->offset <= v->pos; break;
        default: positional = 0; break;
        }
        if (positional) {
            if (at < last_at || at > len)
                order_ok = 0;
            last_at = at;
        }
    }
    smoke_check(pos_ok, iter, "lib3dsc_offset() at events never decreases and matches the event");
    smoke_check(order_ok, iter, "event offsets never decrease");
    smoke_check(nesting_ok(r, st == LIB3DSC_OK), iter, "BEGIN/END pairing");
}

static int same_log(const tk_log *a, const tk_log *b)
{
    return a->len == b->len && (a->len == 0 || memcmp(a->text, b->text, a->len) == 0);
}

static void test_smoke(void)
{
    enum { ITERATIONS = 4000 };
    model m;
    rec lenient, strict;
    lib3dsc_parser p, ps;
    uint8_t *buf;
    unsigned long iter, outcome[17], warned[17];
    size_t base_len;
    int c;
    CASE_BEGIN;
    memset(outcome, 0, sizeof outcome);
    memset(warned, 0, sizeof warned);
    memset(&lenient, 0, sizeof lenient);
    memset(&strict, 0, sizeof strict);
    build_valid(&m);
    base_len = m.b.len;
    buf = (uint8_t *)malloc(base_len + 64);
    for (iter = 0; iter < ITERATIONS; iter++) {
        size_t len = base_len, i, nflip;
        uint32_t kind = rnd() % 4;
        lib3dsc_status st, sst;
        memcpy(buf, m.b.data, base_len);
        if (kind == 1 || kind == 3) {
            /* a random chunk gets a random, near or tiny length */
            const span *s = &m.s[rnd() % (uint32_t)m.ns];
            uint32_t old = s->end - s->start, v;
            switch (rnd() % 3) {
            case 0: v = rnd(); break;
            case 1: v = old + (rnd() % 33) - 16; break;
            default: v = rnd() % 8; break;
            }
            buf[s->start + 2] = (uint8_t)v;
            buf[s->start + 3] = (uint8_t)(v >> 8);
            buf[s->start + 4] = (uint8_t)(v >> 16);
            buf[s->start + 5] = (uint8_t)(v >> 24);
        }
        if (kind == 0 || kind == 3) {
            nflip = 1 + rnd() % 4;
            for (i = 0; i < nflip; i++) {
                size_t at = rnd() % len;
                if (rnd() & 1)
                    buf[at] ^= (uint8_t)(1u << (rnd() % 8));
                else
                    buf[at] = (uint8_t)rnd();
            }
        }
        if (kind == 2)
            len = rnd() % (len + 1);
        if (kind == 3 && (rnd() & 3) == 0) {
            size_t extra = rnd() % 64;
            for (i = 0; i < extra; i++)
                buf[len + i] = (uint8_t)rnd();
            len += extra;
        }
        lenient.limit = strict.limit = 4 * (unsigned long)len + 64;
        st = run_opt(&lenient, &p, buf, len, 0, 0, 0);
        smoke_props(&lenient, &p, st, len, 0, iter);
        outcome[st <= 0 && st >= -16 ? -st : 16]++;
        for (i = 0; i < lenient.n; i++)
            if (lenient.ev[i].type == LIB3DSC_EV_WARNING && lenient.ev[i].code <= 0 && lenient.ev[i].code >= -16)
                warned[-lenient.ev[i].code]++;
        sst = run_opt(&strict, &ps, buf, len, LIB3DSC_STRICT, 0, 0);
        smoke_props(&strict, &ps, sst, len, 1, iter);
        /* strict fails exactly where lenient first warned */
        {
            const rev *w = warning_n(&lenient, 0);
            const lib3dsc_error *se = lib3dsc_last_error(&ps);
            if (w) {
                smoke_check(sst == w->code && se->offset == w->offset, iter,
                            "strict error = lenient's first warning");
            } else {
                smoke_check(sst == st, iter, "no warning: strict status = lenient status");
                if (st < 0)
                    smoke_check(se->offset == lib3dsc_last_error(&p)->offset, iter,
                                "no warning: same error offset");
            }
        }
        /* now and then: the same events whatever the piece size */
        if (iter % 16 == 0) {
            static const size_t pieces[] = { 1, 3, 64 };
            tk_log ref;
            lib3dsc_parser pr;
            uint32_t flags = (iter / 16) % 2 ? LIB3DSC_STRICT : 0;
            lib3dsc_status rst;
            size_t k;
            tk_log_init(&ref);
            rst = tk_parse(buf, len, 0, flags, &ref, &pr);
            for (k = 0; k < 3; k++) {
                tk_log got;
                lib3dsc_parser pg;
                lib3dsc_status gst;
                tk_log_init(&got);
                gst = tk_parse(buf, len, pieces[k], flags, &got, &pg);
                smoke_check(gst == rst && same_log(&got, &ref), iter, "events independent of piece size");
                if (rst < 0)
                    smoke_check(lib3dsc_last_error(&pg)->offset == lib3dsc_last_error(&pr)->offset, iter,
                                "error offset independent of piece size");
                tk_log_free(&got);
            }
            tk_log_free(&ref);
        }
    }
    /* what the damaged copies led to, to see the run reaches many paths */
    printf("smoke: %d iterations; lenient outcomes:", ITERATIONS);
    for (c = 0; c < 17; c++)
        if (outcome[c])
            printf(" %s %lu,", c ? lib3dsc_strerror((lib3dsc_status)-c) : "ok", outcome[c]);
    printf("\nsmoke: warnings:");
    for (c = 0; c < 17; c++)
        if (warned[c])
            printf(" %s %lu,", lib3dsc_strerror((lib3dsc_status)-c), warned[c]);
    printf("\n");
    free(buf);
    tk_free(&m.b);
    rec_free(&lenient);
    rec_free(&strict);
    CASE_END("smoke");
}

/* ---- data/invalid ---------------------------------------------------------- */

typedef struct invalid_case {
    const char *rel;
    lib3dsc_status lenient;
    uint32_t lenient_at;
    lib3dsc_status strict;
    uint32_t strict_at;
    size_t nwarn;
    struct { lib3dsc_status code; uint32_t at; } warn[4];
} invalid_case;

/* Verified with `3dsc validate [--strict]`. */
static const invalid_case invalid_cases[] = {
    { "assimp/empty.3ds", LIB3DSC_E_TRUNCATED, 0, LIB3DSC_E_TRUNCATED, 0, 0, { { LIB3DSC_OK, 0 } } },
    { "not-3ds/PAM.PRJ", LIB3DSC_E_NOT_3DS, 0, LIB3DSC_E_NOT_3DS, 0, 0, { { LIB3DSC_OK, 0 } } },
    { "not-3ds/countries.prj", LIB3DSC_E_NOT_3DS, 0, LIB3DSC_E_NOT_3DS, 0, 0, { { LIB3DSC_OK, 0 } } },
    { "utf8-mangled/portalgun.3ds", LIB3DSC_E_TRUNCATED, 190864, LIB3DSC_E_TRUNCATED, 190864, 0,
      { { LIB3DSC_OK, 0 } } },
    { "assimp-history/pyramob@a8a1ca98.3DS", LIB3DSC_E_TRUNCATED, 693758, LIB3DSC_E_INDEX, 413004, 4,
      { { LIB3DSC_E_INDEX, 413004 }, { LIB3DSC_E_BOUNDS, 629612 }, { LIB3DSC_E_BOUNDS, 692546 },
        { LIB3DSC_E_BOUNDS, 692851 } } },
};
#define N_INVALID (sizeof invalid_cases / sizeof invalid_cases[0])

static unsigned long invalid_seen;

static void check_invalid(const char *path, const char *rel)
{
    const invalid_case *c = NULL;
    uint8_t *data;
    size_t len, i;
    rec r;
    lib3dsc_parser p;
    lib3dsc_status st, sst;
    char msg[300];
    int fails = tk_failures;
    for (i = 0; i < N_INVALID; i++)
        if (strcmp(invalid_cases[i].rel, rel) == 0)
            c = &invalid_cases[i];
    data = tk_read_file(path, &len);
    CHECK(data != NULL);
    if (!data)
        return;
    memset(&r, 0, sizeof r);
    invalid_seen++;
    /* rejected in both modes, with a message */
    st = run_opt(&r, &p, data, len, 0, 0, 65536);
    CHECK(st < 0);
    CHECK(lib3dsc_last_error(&p)->code == st);
    CHECK(lib3dsc_format_error(lib3dsc_last_error(&p), msg, sizeof msg) > 0 && strstr(msg, ": ") != NULL);
    CHECK(strcmp(lib3dsc_last_error(&p)->message, "no error") != 0);
    if (c) {
        CHECK_EQ_INT(st, c->lenient);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, c->lenient_at);
        CHECK_EQ_INT(n_type(&r, LIB3DSC_EV_WARNING), c->nwarn);
        for (i = 0; i < c->nwarn; i++) {
            const rev *w = warning_n(&r, i);
            CHECK(w && w->code == c->warn[i].code && w->offset == c->warn[i].at);
        }
    }
    sst = run_opt(&r, &p, data, len, LIB3DSC_STRICT, 0, 65536);
    CHECK(sst < 0);
    CHECK(lib3dsc_format_error(lib3dsc_last_error(&p), msg, sizeof msg) > 0 && strstr(msg, ": ") != NULL);
    if (c) {
        CHECK_EQ_INT(sst, c->strict);
        CHECK_EQ_INT(lib3dsc_last_error(&p)->offset, c->strict_at);
    }
    if (tk_failures != fails)
        fprintf(stderr, "  ^ in %s (%s)\n", path, c ? "expected codes known" : "no expectation");
    rec_free(&r);
    free(data);
}

#ifdef HAVE_DIRENT
static void walk(const char *dir, const char *rel)
{
    DIR *d = opendir(dir);
    struct dirent *de;
    if (!d)
        return;
    while ((de = readdir(d)) != NULL) {
        char path[1024], sub[512];
        struct stat sb;
        if (de->d_name[0] == '.')
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        snprintf(sub, sizeof sub, "%s%s%s", rel, rel[0] ? "/" : "", de->d_name);
        if (stat(path, &sb) != 0)
            continue;
        if (S_ISDIR(sb.st_mode))
            walk(path, sub);
        else if (S_ISREG(sb.st_mode))
            check_invalid(path, sub);
    }
    closedir(d);
}
#endif

static void test_invalid_files(const char *dir)
{
    CASE_BEGIN;
    invalid_seen = 0;
#ifdef HAVE_DIRENT
    walk(dir, "");
#else
    {
        size_t i;
        for (i = 0; i < N_INVALID; i++) {
            char path[1024];
            snprintf(path, sizeof path, "%s/%s", dir, invalid_cases[i].rel);
            check_invalid(path, invalid_cases[i].rel);
        }
    }
#endif
    /* every file with an expectation was found (and read) */
    CHECK(invalid_seen >= N_INVALID);
    printf("data/invalid: %lu files from %s\n", invalid_seen, dir);
    CASE_END("data/invalid");
}

int main(int argc, char **argv)
{
    char dir[1024];
    int i;
    if (argc > 1) {
        snprintf(dir, sizeof dir, "%s", argv[1]);
    } else {
        /* tests/core/../../data/invalid, from this file's own path */
        const char *f = __FILE__, *slash = strrchr(f, '/');
        const char *bslash = strrchr(f, '\\');
        if (bslash && (!slash || bslash > slash))
            slash = bslash;
        if (slash)
            snprintf(dir, sizeof dir, "%.*s/../../data/invalid", (int)(slash - f), f);
        else
            snprintf(dir, sizeof dir, "../../data/invalid");
    }
    test_valid_file();
    test_truncation();
    test_empty_and_short();
    test_bounds();
    test_header();
    for (i = 0; i < 4; i++) {
        unsigned announced = i < 2 ? 5u : 0xFFFFu;
        count_case(0x4110, "4D4D/3D3D/4000/4100", i % 2, announced);
        count_case(0x4120, "4D4D/3D3D/4000/4100", i % 2, announced);
        count_case(0x4140, "4D4D/3D3D/4000/4100", i % 2, announced);
        count_case(0x4111, "4D4D/3D3D/4000/4100", i % 2, announced);
    }
    count_case(0x4130, "4D4D/3D3D/4000/4100/4120", 0, 5);
    test_count_track();
    test_face_index();
    test_faces_before_points();
    test_faces_without_vertices();
    test_warning_keeps_pending_value();
    test_material_index();
    test_depth();
    test_string_unterminated();
    test_string_too_long();
    test_not_3ds();
    test_trailing();
    test_layout();
    test_parent();
    test_lists_beside_faces();
    test_smoke();
    test_invalid_files(dir);
    return tk_finish("test_malformed");
}
