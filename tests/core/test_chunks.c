/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Unit tests per chunk group on hand-built bytes.  Each test builds a small
 * file with the tk_ builder, parses it (strict, so any warning fails) with a
 * recorder that copies every event, and checks the decoded values exactly.
 * Every file is also parsed through tk_parse byte by byte and with a
 * suspension at every event, and the text logs must equal the whole-buffer
 * log.  Floats are exactly representable, so they are compared with ==.
 */
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

/* ---- counted checks: the suite reports how many it made ---------------- */

/* After a helper's checks: say where it was called from if one failed. */
#define FROM(line, before) \
    do { \
        if (tk_failures > (before)) \
            fprintf(stderr, "  ... in the helper called from line %d\n", (line)); \
    } while (0)

#define ANY 0x10000u /* any parent id */
#define STR_CAP (LIB3DSC_SCRATCH_SIZE + 1)

/* ---- the recorder: copies of every event -------------------------------- */

/* Pointers in an event die when the callback returns, so a record holds its
 * own copies and re-points the value's strings, the array data and the raw
 * bytes at them.  Records are allocated one by one so those pointers stay
 * valid while the list grows. */
typedef struct rec {
    lib3dsc_event_type type;
    lib3dsc_chunk chunk;
    lib3dsc_value v;
    char s[6][STR_CAP];
    uint8_t cam[12];
    lib3dsc_array a;
    void *data;
    char (*names)[STR_CAP]; /* morph target names, one per key */
    lib3dsc_raw raw;
    uint8_t bytes[LIB3DSC_SCRATCH_SIZE];
    lib3dsc_error w;
} rec;

typedef struct recorder {
    rec **r;
    size_t n, cap;
    lib3dsc_status status;
    lib3dsc_error err;
} recorder;

static const char *keep(char *dst, const char *src)
{
    size_t n;
    if (!src)
        return NULL;
    n = strlen(src);
    if (n >= STR_CAP)
        n = STR_CAP - 1;
    memcpy(dst, src, n);
    dst[n] = 0;
    return dst;
}

static size_t elem_size(unsigned layout)
{
    switch (layout) {
    case LIB3DSC_LAYOUT_POINT_ARRAY: return 12;
    case LIB3DSC_LAYOUT_TEX_VERTS: return 8;
    case LIB3DSC_LAYOUT_FACE_ARRAY: return 8;
    case LIB3DSC_LAYOUT_POINT_FLAGS: case LIB3DSC_LAYOUT_MAT_GROUP: return 2;
    case LIB3DSC_LAYOUT_SMOOTH_GROUP: return 4;
    case LIB3DSC_LAYOUT_TRACK: return sizeof(lib3dsc_key);
    default: return 0;
    }
}

static void copy_value(rec *r, const lib3dsc_value *v)
{
    unsigned i;
    r->v = *v;
    switch (r->chunk.info->layout) {
    case LIB3DSC_LAYOUT_STRZ: case LIB3DSC_LAYOUT_NAMED: r->v.str = keep(r->s[0], v->str); break;
    case LIB3DSC_LAYOUT_BOXMAP:
        for (i = 0; i < 6; i++)
            r->v.boxmap[i] = keep(r->s[i], v->boxmap[i]);
        break;
    case LIB3DSC_LAYOUT_KFHDR: r->v.kfhdr.name = keep(r->s[0], v->kfhdr.name); break;
    case LIB3DSC_LAYOUT_NODE_HDR: r->v.node_hdr.name = keep(r->s[0], v->node_hdr.name); break;
    case LIB3DSC_LAYOUT_MAT_GROUP: r->v.mat_group.name = keep(r->s[0], v->mat_group.name); break;
    default: break;
    }
}

static void copy_array(rec *r, const lib3dsc_array *a)
{
    size_t es = elem_size(r->chunk.info->layout), n = es * a->count;
    r->a = *a;
    r->data = malloc(n ? n : 1);
    if (!r->data)
        abort();
    if (n)
        memcpy(r->data, a->data.f32, n);
    r->a.data.f32 = (const float *)r->data;
    if (r->chunk.info->layout == LIB3DSC_LAYOUT_TRACK) {
        lib3dsc_key *k = (lib3dsc_key *)r->data;
        uint32_t i;
        r->names = calloc(a->count ? a->count : 1, sizeof *r->names);
        if (!r->names)
            abort();
        for (i = 0; i < a->count; i++)
            k[i].morph_name = keep(r->names[i], a->data.keys[i].morph_name);
    }
}

static lib3dsc_action on_rec(void *user, const lib3dsc_event *ev)
{
    recorder *R = (recorder *)user;
    rec *r = (rec *)calloc(1, sizeof *r);
    if (!r)
        abort();
    if (R->n == R->cap) {
        R->cap = R->cap ? 2 * R->cap : 256;
        R->r = (rec **)realloc(R->r, R->cap * sizeof *R->r);
        if (!R->r)
            abort();
    }
    R->r[R->n++] = r;
    r->type = ev->type;
    if (ev->chunk)
        r->chunk = *ev->chunk;
    switch (ev->type) {
    case LIB3DSC_EV_VALUE: copy_value(r, &ev->u.value); break;
    case LIB3DSC_EV_ARRAY: copy_array(r, &ev->u.array); break;
    case LIB3DSC_EV_RAW:
        r->raw = ev->u.raw;
        CHECK(ev->u.raw.size <= LIB3DSC_SCRATCH_SIZE);
        memcpy(r->bytes, ev->u.raw.bytes,
               ev->u.raw.size <= LIB3DSC_SCRATCH_SIZE ? ev->u.raw.size : LIB3DSC_SCRATCH_SIZE);
        r->raw.bytes = r->bytes;
        break;
    case LIB3DSC_EV_WARNING: r->w = ev->u.warning; break;
    default: break;
    }
    return LIB3DSC_CONTINUE;
}

static void rec_free(recorder *R)
{
    size_t i;
    for (i = 0; i < R->n; i++) {
        free(R->r[i]->data);
        free(R->r[i]->names);
        free(R->r[i]);
    }
    free(R->r);
    memset(R, 0, sizeof *R);
}

/* The k-th event of type t for chunk id under parent (ANY: any parent). */
static const rec *find(const recorder *R, lib3dsc_event_type t, unsigned id, unsigned parent,
                       unsigned k)
{
    size_t i;
    for (i = 0; i < R->n; i++) {
        const rec *r = R->r[i];
        if (r->type == t && r->chunk.id == id && (parent == ANY || r->chunk.parent_id == parent)) {
            if (k == 0)
                return r;
            k--;
        }
    }
    return NULL;
}

static unsigned count(const recorder *R, lib3dsc_event_type t, unsigned id)
{
    unsigned n = 0;
    size_t i;
    for (i = 0; i < R->n; i++)
        n += R->r[i]->type == t && R->r[i]->chunk.id == id;
    return n;
}

static unsigned count_type(const recorder *R, lib3dsc_event_type t)
{
    unsigned n = 0;
    size_t i;
    for (i = 0; i < R->n; i++)
        n += R->r[i]->type == t;
    return n;
}

static size_t index_of(const recorder *R, const rec *r)
{
    size_t i;
    for (i = 0; i < R->n; i++)
        if (R->r[i] == r)
            return i;
    return R->n;
}

/* Like find, but a missing event is a failure and yields an all-zero record
 * (strings NULL), so the checks that follow fail instead of crashing. */
static const rec *need(const recorder *R, lib3dsc_event_type t, unsigned id, unsigned parent,
                       unsigned k, int line)
{
    static rec none;
    const rec *r = find(R, t, id, parent, k);
    tk_checks++;
    if (!r) {
        fprintf(stderr, "%s:%d: no event %d #%u for chunk %04X under %04X\n", __FILE__, line,
                (int)t, k, id, parent);
        tk_failures++;
        return &none;
    }
    return r;
}
#define VAL(R, id) (&need(R, LIB3DSC_EV_VALUE, id, ANY, 0, __LINE__)->v)
#define VALK(R, id, k) (&need(R, LIB3DSC_EV_VALUE, id, ANY, k, __LINE__)->v)
#define VALIN(R, id, parent) (&need(R, LIB3DSC_EV_VALUE, id, parent, 0, __LINE__)->v)
#define VALINK(R, id, parent, k) (&need(R, LIB3DSC_EV_VALUE, id, parent, k, __LINE__)->v)
#define BEGIN(R, id, k) need(R, LIB3DSC_EV_BEGIN, id, ANY, k, __LINE__)

/* Every BEGIN has its END in nesting order; parent ids and depths follow
 * the nesting; a chunk's own events come in the documented order (VALUE,
 * ARRAY batches, RAW pieces, sub-chunks) and lie inside its span. */
static void check_structure(const recorder *R, int line)
{
    const lib3dsc_chunk *stack[LIB3DSC_MAX_DEPTH + 1];
    int stage[LIB3DSC_MAX_DEPTH + 1];
    unsigned depth = 0;
    size_t i;
    int before = tk_failures;
    for (i = 0; i < R->n; i++) {
        const rec *r = R->r[i];
        const lib3dsc_chunk *c = &r->chunk;
        switch (r->type) {
        case LIB3DSC_EV_BEGIN:
            CHECK(depth <= LIB3DSC_MAX_DEPTH);
            if (depth > LIB3DSC_MAX_DEPTH)
                return;
            CHECK_EQ_INT(c->depth, depth);
            CHECK_EQ_INT(c->parent_id, depth ? stack[depth - 1]->id : 0);
            CHECK(c->length >= 6);
            if (depth) {
                const lib3dsc_chunk *p = stack[depth - 1];
                CHECK(c->offset >= p->offset + 6);
                CHECK(c->offset + c->length <= p->offset + p->length);
                stage[depth - 1] = 4;
            }
            stack[depth] = c;
            stage[depth] = 0;
            depth++;
            break;
        case LIB3DSC_EV_END:
            CHECK(depth > 0);
            if (depth == 0)
                return;
            depth--;
            CHECK_EQ_INT(c->id, stack[depth]->id);
            CHECK_EQ_INT(c->offset, stack[depth]->offset);
            CHECK_EQ_INT(c->length, stack[depth]->length);
            break;
        case LIB3DSC_EV_VALUE: case LIB3DSC_EV_ARRAY: case LIB3DSC_EV_RAW: {
            int s = r->type == LIB3DSC_EV_VALUE ? 1 : r->type == LIB3DSC_EV_ARRAY ? 2 : 3;
            CHECK(depth > 0);
            if (depth == 0)
                return;
            CHECK_EQ_INT(c->offset, stack[depth - 1]->offset);
            CHECK(s > stage[depth - 1] || (s >= 2 && s == stage[depth - 1]));
            stage[depth - 1] = s;
            if (r->type == LIB3DSC_EV_RAW) {
                CHECK(r->raw.offset >= c->offset + 6);
                CHECK(r->raw.offset + r->raw.size <= c->offset + c->length);
            }
            break;
        }
        default: break;
        }
    }
    CHECK_EQ_INT(depth, 0);
    FROM(line, before);
}

/* The cheap extra check: byte-by-byte feeding and suspending at every
 * event give the same text log and status as the whole buffer. */
static void check_same_log(const tk_buf *b, uint32_t flags, int line)
{
    tk_log whole, bytes, susp;
    lib3dsc_parser p;
    lib3dsc_status s0, s1, s2;
    int before = tk_failures;
    tk_log_init(&whole);
    tk_log_init(&bytes);
    tk_log_init(&susp);
    susp.suspend_every = 1;
    s0 = tk_parse(b->data, b->len, 0, flags, &whole, &p);
    s1 = tk_parse(b->data, b->len, 1, flags, &bytes, &p);
    s2 = tk_parse(b->data, b->len, 0, flags, &susp, &p);
    CHECK_EQ_INT(s1, s0);
    CHECK_EQ_INT(s2, s0);
    CHECK_EQ_INT(bytes.len, whole.len);
    CHECK_EQ_INT(susp.len, whole.len);
    CHECK(whole.len == 0 || (bytes.len == whole.len && memcmp(bytes.text, whole.text, whole.len) == 0));
    CHECK(whole.len == 0 || (susp.len == whole.len && memcmp(susp.text, whole.text, whole.len) == 0));
    tk_log_free(&whole);
    tk_log_free(&bytes);
    tk_log_free(&susp);
    FROM(line, before);
}

/* Parse the whole buffer into R; returns the final status. */
static lib3dsc_status run_(recorder *R, const tk_buf *b, uint32_t flags, int line)
{
    lib3dsc_parser p;
    lib3dsc_options o;
    memset(R, 0, sizeof *R);
    memset(&o, 0, sizeof o);
    o.flags = flags;
    CHECK_EQ_INT(lib3dsc_init(&p, &o, on_rec, R), LIB3DSC_OK);
    R->status = lib3dsc_parse_buffer(&p, b->data, b->len);
    R->err = *lib3dsc_last_error(&p);
    if (R->status == LIB3DSC_OK)
        check_structure(R, line);
    check_same_log(b, flags, line);
    return R->status;
}
#define RUN(R, b, flags) run_(R, b, flags, __LINE__)

/* A well-formed file: strict mode, status OK, no warning. */
static void run_ok_(recorder *R, const tk_buf *b, int line)
{
    int before = tk_failures;
    tk_log strict, lenient;
    lib3dsc_parser p;
    /* a file without problems reads the same in both modes */
    tk_log_init(&strict);
    tk_log_init(&lenient);
    CHECK_EQ_INT(tk_parse(b->data, b->len, 0, 0, &lenient, &p), LIB3DSC_OK);
    CHECK_EQ_INT(tk_parse(b->data, b->len, 0, LIB3DSC_STRICT, &strict, &p), LIB3DSC_OK);
    CHECK(strict.len == lenient.len && (strict.len == 0 || memcmp(strict.text, lenient.text, strict.len) == 0));
    tk_log_free(&strict);
    tk_log_free(&lenient);
    CHECK_EQ_INT(run_(R, b, LIB3DSC_STRICT, line), LIB3DSC_OK);
    CHECK_EQ_INT(count_type(R, LIB3DSC_EV_WARNING), 0);
    {
        /* the writer gives every well-formed file back byte for byte, but
         * for the non-standard 0032, which it refuses to write */
        tk_sink out;
        lib3dsc_status st = tk_rewrite(b->data, b->len, TK_STATED, &out);
        if (count(R, LIB3DSC_EV_BEGIN, LIB3DSC_CHUNK_DOUBLE_PERCENTAGE)) {
            CHECK_EQ_INT(st, LIB3DSC_E_LAYOUT);
        } else {
            CHECK_EQ_INT(st, LIB3DSC_OK);
            CHECK(out.len == b->len && memcmp(out.data, b->data, b->len) == 0);
        }
        free(out.data);
    }
    if (R->status != LIB3DSC_OK) {
        char msg[256];
        lib3dsc_format_error(&R->err, msg, sizeof msg);
        fprintf(stderr, "  error: %s\n", msg);
    }
    FROM(line, before);
}
#define RUN_OK(R, b) run_ok_(R, b, __LINE__)

/* Gather the ARRAY batches of the k-th chunk id under parent: they must come
 * in order with first = 0, cap, 2 cap, ..., full batches of cap elements
 * but the last, and the given total.  Copies the elements into out. */
static uint32_t gather_(const recorder *R, unsigned id, unsigned parent, unsigned k, uint32_t total,
                        uint32_t cap, size_t es, void *out, unsigned *batches, int line)
{
    const rec *b = find(R, LIB3DSC_EV_BEGIN, id, parent, k);
    uint32_t got = 0;
    unsigned nb = 0;
    size_t i;
    int before = tk_failures;
    CHECK(b != NULL);
    if (!b) {
        FROM(line, before);
        return 0;
    }
    for (i = 0; i < R->n; i++) {
        const rec *r = R->r[i];
        uint32_t want;
        if (r->type != LIB3DSC_EV_ARRAY || r->chunk.offset != b->chunk.offset || r->chunk.id != id)
            continue;
        want = total - got < cap ? total - got : cap;
        CHECK_EQ_INT(r->a.first, got);
        CHECK_EQ_INT(r->a.count, want);
        CHECK_EQ_INT(r->a.total, total);
        if (r->a.first != got || r->a.count > total - got)
            break;
        memcpy((uint8_t *)out + got * es, r->data, r->a.count * es);
        got += r->a.count;
        nb++;
    }
    CHECK_EQ_INT(got, total);
    if (batches)
        *batches = nb;
    FROM(line, before);
    return got;
}
#define GATHER(R, id, parent, k, total, cap, es, out, nb) \
    gather_(R, id, parent, k, total, cap, es, out, nb, __LINE__)

/* A zero-length chunk: its BEGIN (length 6, under parent) is followed at
 * once by its END, and it has no VALUE. */
static void check_flag_(const recorder *R, unsigned id, unsigned parent, unsigned k, int line)
{
    const rec *b = find(R, LIB3DSC_EV_BEGIN, id, parent, k);
    size_t i;
    int before = tk_failures;
    CHECK(b != NULL);
    if (b) {
        i = index_of(R, b);
        CHECK_EQ_INT(b->chunk.length, 6);
        CHECK(b->chunk.info != NULL && b->chunk.info->id == id);
        CHECK(i + 1 < R->n && R->r[i + 1]->type == LIB3DSC_EV_END &&
               R->r[i + 1]->chunk.offset == b->chunk.offset && R->r[i + 1]->chunk.id == id);
    }
    CHECK_EQ_INT(count(R, LIB3DSC_EV_VALUE, id), 0);
    FROM(line, before);
}
#define FLAG(R, id, parent) check_flag_(R, id, parent, 0, __LINE__)

/* The RAW pieces of the k-th chunk id: kind, offsets that follow each
 * other from the payload start, sizes within the limit, bytes as given. */
static void check_raw_(const recorder *R, unsigned id, unsigned parent, unsigned k, uint32_t kind,
                       const uint8_t *want, size_t n, int line)
{
    const rec *b = find(R, LIB3DSC_EV_BEGIN, id, parent, k);
    size_t i, got = 0;
    int before = tk_failures;
    CHECK(b != NULL);
    if (!b) {
        FROM(line, before);
        return;
    }
    for (i = 0; i < R->n; i++) {
        const rec *r = R->r[i];
        if (r->type != LIB3DSC_EV_RAW || r->chunk.offset != b->chunk.offset)
            continue;
        CHECK_EQ_INT(r->raw.kind, kind);
        CHECK_EQ_INT(r->raw.offset, b->chunk.offset + 6 + got);
        CHECK(r->raw.size > 0 && r->raw.size <= LIB3DSC_SCRATCH_SIZE);
        /* fixed cut positions: every piece but the last is full */
        CHECK(got + r->raw.size == n || r->raw.size == LIB3DSC_SCRATCH_SIZE);
        CHECK(got + r->raw.size <= n && memcmp(r->bytes, want + got, r->raw.size) == 0);
        got += r->raw.size;
    }
    CHECK_EQ_INT(got, n);
    FROM(line, before);
}
#define RAWCHK(R, id, parent, kind, want, n) check_raw_(R, id, parent, 0, kind, want, n, __LINE__)

/* ---- builder shorthands ------------------------------------------------- */

static void f3(tk_buf *b, float x, float y, float z) { tk_f32(b, x); tk_f32(b, y); tk_f32(b, z); }
static void ch_u8(tk_buf *b, unsigned id, unsigned v) { tk_begin(b, id); tk_u8(b, v); tk_end(b); }
static void ch_u16(tk_buf *b, unsigned id, unsigned v) { tk_begin(b, id); tk_u16(b, v); tk_end(b); }
static void ch_u32(tk_buf *b, unsigned id, uint32_t v) { tk_begin(b, id); tk_u32(b, v); tk_end(b); }
static void ch_f32(tk_buf *b, unsigned id, float v) { tk_begin(b, id); tk_f32(b, v); tk_end(b); }
static void ch_f64(tk_buf *b, unsigned id, double v) { tk_begin(b, id); tk_f64(b, v); tk_end(b); }
static void ch_str(tk_buf *b, unsigned id, const char *s) { tk_begin(b, id); tk_str(b, s); tk_end(b); }
static void ch_vec(tk_buf *b, unsigned id, float x, float y, float z)
{
    tk_begin(b, id);
    f3(b, x, y, z);
    tk_end(b);
}
static void ch_rgb24(tk_buf *b, unsigned id, unsigned r, unsigned g, unsigned bl)
{
    tk_begin(b, id);
    tk_u8(b, r);
    tk_u8(b, g);
    tk_u8(b, bl);
    tk_end(b);
}
static void ch_bytes(tk_buf *b, unsigned id, const void *p, size_t n)
{
    tk_begin(b, id);
    tk_bytes(b, p, n);
    tk_end(b);
}

/* Stored length of the chunk whose header is at off (patched by tk_end). */
static uint32_t len_at(const tk_buf *b, size_t off)
{
    const uint8_t *p = b->data + off + 2;
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static void check_rgbf(const lib3dsc_value *v, float r, float g, float b)
{
    CHECK_EQ_FLOAT(v->color_f[0], r);
    CHECK_EQ_FLOAT(v->color_f[1], g);
    CHECK_EQ_FLOAT(v->color_f[2], b);
}
static void check_rgb24(const lib3dsc_value *v, unsigned r, unsigned g, unsigned b)
{
    CHECK_EQ_INT(v->color_24[0], r);
    CHECK_EQ_INT(v->color_24[1], g);
    CHECK_EQ_INT(v->color_24[2], b);
}
static void check_vec(const float *v, float x, float y, float z)
{
    CHECK_EQ_FLOAT(v[0], x);
    CHECK_EQ_FLOAT(v[1], y);
    CHECK_EQ_FLOAT(v[2], z);
}

/* ---- colours and percents ----------------------------------------------- */

static void test_colours_percents(void)
{
    tk_buf b;
    recorder R;
    tk_open_mdata(&b);
    tk_begin(&b, 0x1200);
    ch_vec(&b, 0x0010, 0.25f, 0.5f, 1.0f);
    ch_vec(&b, 0x0013, 0.125f, 0.75f, 2.0f);
    tk_end(&b);
    tk_begin(&b, 0x2100);
    ch_rgb24(&b, 0x0011, 1, 128, 255);
    ch_rgb24(&b, 0x0012, 0, 64, 254);
    tk_end(&b);
    tk_begin(&b, 0xAFFF);
    ch_str(&b, 0xA000, "Paint");
    tk_begin(&b, 0xA020); /* both forms of both kinds in one parent */
    ch_rgb24(&b, 0x0011, 200, 100, 50);
    ch_rgb24(&b, 0x0012, 201, 101, 51);
    ch_vec(&b, 0x0010, 0.0625f, 0.5f, 0.875f);
    ch_vec(&b, 0x0013, -0.5f, 3.5f, 0.0f);
    tk_end(&b);
    tk_begin(&b, 0xA040);
    ch_u16(&b, 0x0030, 75);
    tk_end(&b);
    tk_begin(&b, 0xA041);
    ch_f32(&b, 0x0031, 0.375f);
    tk_end(&b);
    tk_begin(&b, 0xA042);
    ch_f64(&b, 0x0032, 62.5);
    tk_end(&b);
    tk_begin(&b, 0xA050);
    ch_u16(&b, 0x0030, 65535); /* the whole u16 range comes through as stored */
    ch_f32(&b, 0x0031, 100.0f);
    ch_f64(&b, 0x0032, -0.001953125);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);

    check_rgbf(VALIN(&R, 0x0010, 0x1200), 0.25f, 0.5f, 1.0f);
    check_rgbf(VALIN(&R, 0x0013, 0x1200), 0.125f, 0.75f, 2.0f);
    check_rgb24(VALIN(&R, 0x0011, 0x2100), 1, 128, 255);
    check_rgb24(VALIN(&R, 0x0012, 0x2100), 0, 64, 254);
    check_rgb24(VALIN(&R, 0x0011, 0xA020), 200, 100, 50);
    check_rgb24(VALIN(&R, 0x0012, 0xA020), 201, 101, 51);
    check_rgbf(VALIN(&R, 0x0010, 0xA020), 0.0625f, 0.5f, 0.875f);
    check_rgbf(VALIN(&R, 0x0013, 0xA020), -0.5f, 3.5f, 0.0f);
    CHECK_EQ_INT(VALIN(&R, 0x0030, 0xA040)->u16, 75);
    CHECK_EQ_FLOAT(VALIN(&R, 0x0031, 0xA041)->f32, 0.375f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x0032, 0xA042)->f64, 62.5);
    CHECK_EQ_INT(VALIN(&R, 0x0030, 0xA050)->u16, 65535);
    CHECK_EQ_FLOAT(VALIN(&R, 0x0031, 0xA050)->f32, 100.0f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x0032, 0xA050)->f64, -0.001953125);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0x0010), 2);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0x0032), 2);
    rec_free(&R);
    tk_free(&b);
}

/* ---- file and editor settings ------------------------------------------ */

static void build_view_std(tk_buf *b, unsigned id, float base)
{
    tk_begin(b, id);
    f3(b, base, base + 0.5f, base - 0.25f);
    tk_f32(b, base * 2.0f);
    tk_end(b);
}

static void test_editor(void)
{
    static const uint8_t window[] = { 9, 8, 7, 6, 5 };
    static const unsigned views[] = { 0x3010, 0x3020, 0x3030, 0x3040, 0x3050, 0x3060 };
    tk_buf b;
    recorder R;
    unsigned i;
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    ch_u32(&b, 0x0002, 3);
    tk_begin(&b, 0x3D3D);
    ch_u32(&b, 0x3D3E, 0x00010003u);
    ch_f32(&b, 0x0100, 0.0625f);
    ch_str(&b, 0x1100, "back.tga");
    tk_flag(&b, 0x1101);
    tk_begin(&b, 0x1200);
    ch_vec(&b, 0x0010, 0.5f, 0.25f, 0.125f);
    tk_end(&b);
    tk_flag(&b, 0x1201);
    tk_begin(&b, 0x1300); /* midpoint, then top, middle, bottom colours */
    tk_f32(&b, 0.75f);
    ch_vec(&b, 0x0010, 1.0f, 0.0f, 0.0f);
    ch_vec(&b, 0x0010, 0.0f, 1.0f, 0.0f);
    ch_vec(&b, 0x0010, 0.0f, 0.0f, 1.0f);
    ch_vec(&b, 0x0013, 0.5f, 0.5f, 0.5f);
    tk_end(&b);
    tk_flag(&b, 0x1301);
    ch_f32(&b, 0x1400, 1.5f);
    ch_f32(&b, 0x1410, 2.5f);
    ch_u16(&b, 0x1420, 512);
    ch_u16(&b, 0x1430, 4);
    ch_u32(&b, 0x1440, 0x12345678u);
    ch_f32(&b, 0x1450, 3.25f);
    ch_f32(&b, 0x1460, 0.5f);
    tk_flag(&b, 0x1470);
    ch_vec(&b, 0x1500, 1.5f, -2.5f, 3.75f);
    tk_begin(&b, 0x2100);
    ch_vec(&b, 0x0010, 0.0625f, 0.125f, 0.25f);
    tk_end(&b);
    tk_begin(&b, 0x2200);
    tk_f32(&b, 10.0f);
    tk_f32(&b, 0.25f);
    tk_f32(&b, 1000.0f);
    tk_f32(&b, 0.75f);
    ch_vec(&b, 0x0010, 0.5f, 0.5f, 0.5f);
    tk_flag(&b, 0x2210);
    tk_end(&b);
    tk_flag(&b, 0x2201);
    tk_begin(&b, 0x2300);
    tk_f32(&b, 5.0f);
    tk_f32(&b, 0.125f);
    tk_f32(&b, 500.0f);
    tk_f32(&b, 0.875f);
    tk_flag(&b, 0x2310);
    tk_end(&b);
    tk_flag(&b, 0x2301);
    tk_begin(&b, 0x2302);
    tk_f32(&b, -10.0f);
    tk_f32(&b, 20.5f);
    tk_f32(&b, 0.5f);
    tk_u32(&b, 0x00100003u);
    ch_vec(&b, 0x0010, 0.25f, 0.75f, 1.0f);
    tk_flag(&b, 0x2210);
    tk_end(&b);
    tk_flag(&b, 0x2303);
    tk_begin(&b, 0x3000);
    for (i = 0; i < 6; i++)
        build_view_std(&b, views[i], (float)(i + 1) * 8.0f);
    tk_begin(&b, 0x3070);
    f3(&b, 1.0f, 2.0f, 3.0f);
    tk_f32(&b, 400.0f);
    tk_f32(&b, 30.0f);
    tk_f32(&b, -45.0f);
    tk_f32(&b, 12.5f);
    tk_end(&b);
    ch_str(&b, 0x3080, "Camera01");
    ch_bytes(&b, 0x3090, window, sizeof window);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);

    CHECK_EQ_INT(VAL(&R, 0x0002)->u32, 3);
    CHECK_EQ_INT(VAL(&R, 0x3D3E)->u32, 0x00010003u);
    CHECK_EQ_FLOAT(VAL(&R, 0x0100)->f32, 0.0625f);
    CHECK_EQ_STR(VAL(&R, 0x1100)->str, "back.tga");
    FLAG(&R, 0x1101, 0x3D3D);
    check_rgbf(VALIN(&R, 0x0010, 0x1200), 0.5f, 0.25f, 0.125f);
    FLAG(&R, 0x1201, 0x3D3D);
    CHECK_EQ_FLOAT(VAL(&R, 0x1300)->gradient, 0.75f);
    check_rgbf(VALINK(&R, 0x0010, 0x1300, 0), 1.0f, 0.0f, 0.0f);
    check_rgbf(VALINK(&R, 0x0010, 0x1300, 1), 0.0f, 1.0f, 0.0f);
    check_rgbf(VALINK(&R, 0x0010, 0x1300, 2), 0.0f, 0.0f, 1.0f);
    check_rgbf(VALIN(&R, 0x0013, 0x1300), 0.5f, 0.5f, 0.5f);
    /* the gradient's VALUE comes before its colour sub-chunks */
    CHECK(index_of(&R, need(&R, LIB3DSC_EV_VALUE, 0x1300, ANY, 0, __LINE__)) <
           index_of(&R, need(&R, LIB3DSC_EV_BEGIN, 0x0010, 0x1300, 0, __LINE__)));
    FLAG(&R, 0x1301, 0x3D3D);
    CHECK_EQ_FLOAT(VAL(&R, 0x1400)->f32, 1.5f);
    CHECK_EQ_FLOAT(VAL(&R, 0x1410)->f32, 2.5f);
    CHECK_EQ_INT(VAL(&R, 0x1420)->u16, 512);
    CHECK_EQ_INT(VAL(&R, 0x1430)->u16, 4);
    CHECK_EQ_INT(VAL(&R, 0x1440)->u32, 0x12345678u);
    CHECK_EQ_FLOAT(VAL(&R, 0x1450)->f32, 3.25f);
    CHECK_EQ_FLOAT(VAL(&R, 0x1460)->f32, 0.5f);
    FLAG(&R, 0x1470, 0x3D3D);
    check_vec(VAL(&R, 0x1500)->vec, 1.5f, -2.5f, 3.75f);
    check_rgbf(VALIN(&R, 0x0010, 0x2100), 0.0625f, 0.125f, 0.25f);
    {
        const lib3dsc_value *v = VAL(&R, 0x2200);
        CHECK_EQ_FLOAT(v->fog.near_plane, 10.0f);
        CHECK_EQ_FLOAT(v->fog.near_density, 0.25f);
        CHECK_EQ_FLOAT(v->fog.far_plane, 1000.0f);
        CHECK_EQ_FLOAT(v->fog.far_density, 0.75f);
    }
    check_rgbf(VALIN(&R, 0x0010, 0x2200), 0.5f, 0.5f, 0.5f);
    FLAG(&R, 0x2210, 0x2200);
    FLAG(&R, 0x2201, 0x3D3D);
    {
        const lib3dsc_value *v = VAL(&R, 0x2300);
        CHECK_EQ_FLOAT(v->dcue.near_plane, 5.0f);
        CHECK_EQ_FLOAT(v->dcue.near_dim, 0.125f);
        CHECK_EQ_FLOAT(v->dcue.far_plane, 500.0f);
        CHECK_EQ_FLOAT(v->dcue.far_dim, 0.875f);
    }
    FLAG(&R, 0x2310, 0x2300);
    FLAG(&R, 0x2301, 0x3D3D);
    {
        const lib3dsc_value *v = VAL(&R, 0x2302);
        CHECK_EQ_FLOAT(v->layer_fog.near_y, -10.0f);
        CHECK_EQ_FLOAT(v->layer_fog.far_y, 20.5f);
        CHECK_EQ_FLOAT(v->layer_fog.density, 0.5f);
        CHECK_EQ_INT(v->layer_fog.flags, 0x00100003u);
    }
    check_rgbf(VALIN(&R, 0x0010, 0x2302), 0.25f, 0.75f, 1.0f);
    check_flag_(&R, 0x2210, 0x2302, 0, __LINE__);
    FLAG(&R, 0x2303, 0x3D3D);
    CHECK(BEGIN(&R, 0x3000, 0)->chunk.info != NULL);
    for (i = 0; i < 6; i++) {
        const lib3dsc_value *v = VALIN(&R, views[i], 0x3000);
        float base = (float)(i + 1) * 8.0f;
        check_vec(v->view_std.target, base, base + 0.5f, base - 0.25f);
        CHECK_EQ_FLOAT(v->view_std.width, base * 2.0f);
    }
    {
        const lib3dsc_value *v = VALIN(&R, 0x3070, 0x3000);
        check_vec(v->view_user.target, 1.0f, 2.0f, 3.0f);
        CHECK_EQ_FLOAT(v->view_user.width, 400.0f);
        CHECK_EQ_FLOAT(v->view_user.horiz_angle, 30.0f);
        CHECK_EQ_FLOAT(v->view_user.vert_angle, -45.0f);
        CHECK_EQ_FLOAT(v->view_user.roll_angle, 12.5f);
    }
    CHECK_EQ_STR(VALIN(&R, 0x3080, 0x3000)->str, "Camera01");
    RAWCHK(&R, 0x3090, 0x3000, LIB3DSC_RAW_OPAQUE, window, sizeof window);
    rec_free(&R);
    tk_free(&b);
}

/* ---- objects and meshes -------------------------------------------------- */

#define NV 200u /* vertices: 7 batches of 32 (the last 8), 2 batches of flags */
#define NF 250u /* faces: 6 batches of 48; smoothing groups: 3 of 96 */
#define NMA 200u /* entries of the first face-material list: 2 batches of 192 */
#define NMB 50u

static float vx(uint32_t i) { return (float)i * 0.5f; }
static float vy(uint32_t i) { return -(float)i; }
static float vz(uint32_t i) { return (float)i * 0.25f + 1000.0f; }
static unsigned fa(uint32_t i) { return i % NV; }
static unsigned fb(uint32_t i) { return (i * 7u + 1u) % NV; }
static unsigned fc(uint32_t i) { return (i * 13u + 2u) % NV; }
static uint32_t smooth(uint32_t i) { return (0x80000000u >> (i % 32u)) | i; }
static float tu(uint32_t i) { return (float)i * 0.00390625f; }
static float tv(uint32_t i) { return 1.0f - (float)i * 0.0078125f; }

static const char *const boxmap_a[6] = { "front", "back", "left", "right", "top", "bottom" };
static const char *const boxmap_b[6] = { "F.tga", "", "L.tga", "R.tga", "T.tga", "B.tga" };

static void test_objects_meshes(void)
{
    static const uint8_t proc[] = { 0xDE, 0xAD, 0x00, 0xBE, 0xEF, 0x4D, 0x4D };
    static const unsigned obj_flags[] = { 0x4010, 0x4011, 0x4012, 0x4013, 0x4014, 0x4015, 0x4016, 0x4017 };
    tk_buf b;
    recorder R;
    uint32_t i;
    size_t o_mdata, o_obj, o_mesh, o_pts, o_faces, o_grp;
    float *pts = (float *)calloc(3u * NV, sizeof(float));
    uint16_t *flags = (uint16_t *)calloc(NV, 2), *faces = (uint16_t *)calloc(4u * NF, 2);
    uint16_t *grp = (uint16_t *)calloc(NMA, 2);
    uint32_t *sg = (uint32_t *)calloc(NF, 4);
    float *uv = (float *)calloc(2u * NV, sizeof(float));
    unsigned nb;
    if (!pts || !flags || !faces || !grp || !sg || !uv)
        abort();

    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    o_mdata = b.len;
    tk_begin(&b, 0x3D3D);
    o_obj = b.len;
    tk_begin(&b, 0x4000);
    tk_str(&b, "Box01");
    for (i = 0; i < 8; i++)
        tk_flag(&b, obj_flags[i]);
    ch_u16(&b, 0x4F00, 7);
    ch_u16(&b, 0x4F10, 0xFFFF);
    o_mesh = b.len;
    tk_begin(&b, 0x4100);
    o_pts = b.len;
    tk_begin(&b, 0x4110);
    tk_u16(&b, NV);
    for (i = 0; i < NV; i++)
        f3(&b, vx(i), vy(i), vz(i));
    tk_end(&b);
    tk_begin(&b, 0x4111);
    tk_u16(&b, NV);
    for (i = 0; i < NV; i++)
        tk_u16(&b, (i * 3u) ^ 0x8000u);
    tk_end(&b);
    o_faces = b.len;
    tk_begin(&b, 0x4120);
    tk_u16(&b, NF);
    for (i = 0; i < NF; i++) {
        tk_u16(&b, fa(i));
        tk_u16(&b, fb(i));
        tk_u16(&b, fc(i));
        tk_u16(&b, i & 7u);
    }
    o_grp = b.len;
    tk_begin(&b, 0x4130);
    tk_str(&b, "MatA");
    tk_u16(&b, NMA);
    for (i = 0; i < NMA; i++)
        tk_u16(&b, i);
    tk_end(&b);
    tk_begin(&b, 0x4130);
    tk_str(&b, "MatB");
    tk_u16(&b, NMB);
    for (i = 0; i < NMB; i++)
        tk_u16(&b, NF - 1u - i);
    tk_end(&b);
    tk_begin(&b, 0x4150);
    for (i = 0; i < NF; i++)
        tk_u32(&b, smooth(i));
    tk_end(&b);
    tk_begin(&b, 0x4190);
    for (i = 0; i < 6; i++)
        tk_str(&b, boxmap_a[i]);
    tk_end(&b);
    tk_end(&b); /* 4120 */
    tk_begin(&b, 0x4140);
    tk_u16(&b, NV);
    for (i = 0; i < NV; i++) {
        tk_f32(&b, tu(i));
        tk_f32(&b, tv(i));
    }
    tk_end(&b);
    tk_begin(&b, 0x4160);
    for (i = 0; i < 12; i++)
        tk_f32(&b, (float)i * 1.5f - 4.0f);
    tk_end(&b);
    ch_u8(&b, 0x4165, 5);
    tk_begin(&b, 0x4170);
    tk_u16(&b, 2);
    for (i = 0; i < 21; i++)
        tk_f32(&b, (float)i * 0.25f + 100.0f);
    tk_end(&b);
    ch_str(&b, 0x4181, "proc.pxp");
    ch_bytes(&b, 0x4182, proc, sizeof proc);
    tk_begin(&b, 0x4190); /* a box map may also stand in the mesh */
    for (i = 0; i < 6; i++)
        tk_str(&b, boxmap_b[i]);
    tk_end(&b);
    tk_end(&b); /* 4100 */
    ch_str(&b, 0x4181, "objproc"); /* and these in the object */
    ch_bytes(&b, 0x4182, proc, 3);
    tk_end(&b); /* 4000 */
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);

    /* chunk fields on BEGIN for the nested path 4D4D/3D3D/4000/4100/4120/4130 */
    {
        const rec *r = BEGIN(&R, 0x4D4D, 0);
        CHECK_EQ_INT(r->chunk.id, 0x4D4D);
        CHECK_EQ_INT(r->chunk.parent_id, 0);
        CHECK_EQ_INT(r->chunk.offset, 0);
        CHECK_EQ_INT(r->chunk.length, b.len);
        CHECK_EQ_INT(r->chunk.depth, 0);
        CHECK_EQ_STR(r->chunk.info ? r->chunk.info->name : NULL, TK_TEXT("M3DMAGIC", "4D4D"));
        r = BEGIN(&R, 0x3D3D, 0);
        CHECK_EQ_INT(r->chunk.parent_id, 0x4D4D);
        CHECK_EQ_INT(r->chunk.offset, o_mdata);
        CHECK_EQ_INT(r->chunk.offset, 6);
        CHECK_EQ_INT(r->chunk.length, b.len - 6);
        CHECK_EQ_INT(r->chunk.depth, 1);
        r = BEGIN(&R, 0x4000, 0);
        CHECK_EQ_INT(r->chunk.parent_id, 0x3D3D);
        CHECK_EQ_INT(r->chunk.offset, o_obj);
        CHECK_EQ_INT(r->chunk.length, b.len - 12);
        CHECK_EQ_INT(r->chunk.depth, 2);
        r = BEGIN(&R, 0x4100, 0);
        CHECK_EQ_INT(r->chunk.parent_id, 0x4000);
        CHECK_EQ_INT(r->chunk.offset, o_mesh);
        CHECK_EQ_INT(r->chunk.offset, 12 + 6 + 6 + 8 * 6 + 2 * 8);
        CHECK_EQ_INT(r->chunk.length, len_at(&b, o_mesh));
        CHECK_EQ_INT(r->chunk.depth, 3);
        r = BEGIN(&R, 0x4110, 0);
        CHECK_EQ_INT(r->chunk.parent_id, 0x4100);
        CHECK_EQ_INT(r->chunk.offset, o_pts);
        CHECK_EQ_INT(r->chunk.offset, o_mesh + 6);
        CHECK_EQ_INT(r->chunk.length, 6 + 2 + 12 * NV);
        CHECK_EQ_INT(r->chunk.depth, 4);
        CHECK(r->chunk.info == lib3dsc_chunk_lookup(0x4110));
        r = BEGIN(&R, 0x4120, 0);
        CHECK_EQ_INT(r->chunk.parent_id, 0x4100);
        CHECK_EQ_INT(r->chunk.offset, o_faces);
        CHECK_EQ_INT(r->chunk.offset, o_pts + 6 + 2 + 12 * NV + 6 + 2 + 2 * NV);
        CHECK_EQ_INT(r->chunk.length, len_at(&b, o_faces));
        CHECK_EQ_INT(r->chunk.depth, 4);
        r = BEGIN(&R, 0x4130, 0);
        CHECK_EQ_INT(r->chunk.parent_id, 0x4120);
        CHECK_EQ_INT(r->chunk.offset, o_grp);
        CHECK_EQ_INT(r->chunk.offset, o_faces + 6 + 2 + 8 * NF);
        CHECK_EQ_INT(r->chunk.length, 6 + 5 + 2 + 2 * NMA);
        CHECK_EQ_INT(r->chunk.depth, 5);
    }

    CHECK_EQ_STR(VAL(&R, 0x4000)->str, "Box01");
    for (i = 0; i < 8; i++)
        check_flag_(&R, obj_flags[i], 0x4000, 0, __LINE__);
    CHECK_EQ_INT(VAL(&R, 0x4F00)->u16, 7);
    CHECK_EQ_INT(VAL(&R, 0x4F10)->u16, 0xFFFF);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0x4100), 0);

    CHECK_EQ_INT(VAL(&R, 0x4110)->count, NV);
    GATHER(&R, 0x4110, ANY, 0, NV, LIB3DSC_SCRATCH_SIZE / 12, 12, pts, &nb);
    CHECK_EQ_INT(LIB3DSC_SCRATCH_SIZE / 12, 32);
    CHECK_EQ_INT(nb, 7);
    for (i = 0; i < NV; i++)
        check_vec(pts + 3 * i, vx(i), vy(i), vz(i));

    CHECK_EQ_INT(VAL(&R, 0x4111)->count, NV);
    GATHER(&R, 0x4111, ANY, 0, NV, LIB3DSC_SCRATCH_SIZE / 2, 2, flags, &nb);
    CHECK_EQ_INT(nb, 2);
    for (i = 0; i < NV; i++)
        CHECK_EQ_INT(flags[i], (i * 3u) ^ 0x8000u);

    CHECK_EQ_INT(VAL(&R, 0x4120)->count, NF);
    GATHER(&R, 0x4120, ANY, 0, NF, LIB3DSC_SCRATCH_SIZE / 8, 8, faces, &nb);
    CHECK_EQ_INT(nb, 6);
    for (i = 0; i < NF; i++) {
        CHECK_EQ_INT(faces[4 * i], fa(i));
        CHECK_EQ_INT(faces[4 * i + 1], fb(i));
        CHECK_EQ_INT(faces[4 * i + 2], fc(i));
        CHECK_EQ_INT(faces[4 * i + 3], i & 7u);
    }

    CHECK_EQ_STR(VALK(&R, 0x4130, 0)->mat_group.name, "MatA");
    CHECK_EQ_INT(VALK(&R, 0x4130, 0)->mat_group.count, NMA);
    GATHER(&R, 0x4130, 0x4120, 0, NMA, LIB3DSC_SCRATCH_SIZE / 2, 2, grp, &nb);
    CHECK_EQ_INT(nb, 2);
    for (i = 0; i < NMA; i++)
        CHECK_EQ_INT(grp[i], i);
    CHECK_EQ_STR(VALK(&R, 0x4130, 1)->mat_group.name, "MatB");
    CHECK_EQ_INT(VALK(&R, 0x4130, 1)->mat_group.count, NMB);
    GATHER(&R, 0x4130, 0x4120, 1, NMB, LIB3DSC_SCRATCH_SIZE / 2, 2, grp, &nb);
    CHECK_EQ_INT(nb, 1);
    for (i = 0; i < NMB; i++)
        CHECK_EQ_INT(grp[i], NF - 1u - i);

    CHECK_EQ_INT(VAL(&R, 0x4150)->count, NF); /* no count stored: one u32 per face */
    GATHER(&R, 0x4150, 0x4120, 0, NF, LIB3DSC_SCRATCH_SIZE / 4, 4, sg, &nb);
    CHECK_EQ_INT(nb, 3);
    for (i = 0; i < NF; i++)
        CHECK_EQ_INT(sg[i], smooth(i));

    for (i = 0; i < 6; i++) {
        CHECK_EQ_STR(VALIN(&R, 0x4190, 0x4120)->boxmap[i], boxmap_a[i]);
        CHECK_EQ_STR(VALIN(&R, 0x4190, 0x4100)->boxmap[i], boxmap_b[i]);
    }

    CHECK_EQ_INT(VAL(&R, 0x4140)->count, NV);
    GATHER(&R, 0x4140, ANY, 0, NV, LIB3DSC_SCRATCH_SIZE / 8, 8, uv, &nb);
    CHECK_EQ_INT(nb, 5);
    for (i = 0; i < NV; i++) {
        CHECK_EQ_FLOAT(uv[2 * i], tu(i));
        CHECK_EQ_FLOAT(uv[2 * i + 1], tv(i));
    }

    for (i = 0; i < 12; i++)
        CHECK_EQ_FLOAT(VAL(&R, 0x4160)->matrix[i], (float)i * 1.5f - 4.0f);
    CHECK_EQ_INT(VAL(&R, 0x4165)->u8, 5);
    {
        const lib3dsc_value *v = VAL(&R, 0x4170);
        float w[21];
        for (i = 0; i < 21; i++)
            w[i] = (float)i * 0.25f + 100.0f;
        CHECK_EQ_INT(v->texinfo.map_type, 2);
        CHECK_EQ_FLOAT(v->texinfo.tile[0], w[0]);
        CHECK_EQ_FLOAT(v->texinfo.tile[1], w[1]);
        check_vec(v->texinfo.pos, w[2], w[3], w[4]);
        CHECK_EQ_FLOAT(v->texinfo.scale, w[5]);
        for (i = 0; i < 12; i++)
            CHECK_EQ_FLOAT(v->texinfo.matrix[i], w[6 + i]);
        CHECK_EQ_FLOAT(v->texinfo.planar_size[0], w[18]);
        CHECK_EQ_FLOAT(v->texinfo.planar_size[1], w[19]);
        CHECK_EQ_FLOAT(v->texinfo.cylinder_height, w[20]);
    }
    CHECK_EQ_STR(VALIN(&R, 0x4181, 0x4100)->str, "proc.pxp");
    CHECK_EQ_STR(VALIN(&R, 0x4181, 0x4000)->str, "objproc");
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0x4182), 0);
    RAWCHK(&R, 0x4182, 0x4100, LIB3DSC_RAW_OPAQUE, proc, sizeof proc);
    RAWCHK(&R, 0x4182, 0x4000, LIB3DSC_RAW_OPAQUE, proc, 3);
    CHECK(BEGIN(&R, 0x4182, 0)->chunk.info != NULL);

    rec_free(&R);
    tk_free(&b);
    free(pts);
    free(flags);
    free(faces);
    free(grp);
    free(sg);
    free(uv);
}

/* ---- lights and cameras ------------------------------------------------- */

static void test_lights_cameras(void)
{
    static const uint8_t shadow_old[] = { 1, 2, 3, 4 };
    static const unsigned light_flags[] = { 0x4620, 0x4625 };
    static const unsigned spot_flags[] = { 0x4627, 0x4630, 0x4650, 0x4651, 0x4652 };
    tk_buf b;
    recorder R;
    unsigned i;
    tk_open_object(&b, "Light01");
    tk_begin(&b, 0x4600);
    f3(&b, 1.0f, 2.0f, 3.0f);
    ch_vec(&b, 0x0010, 1.0f, 0.5f, 0.25f);
    tk_flag(&b, 0x4620);
    tk_flag(&b, 0x4625);
    ch_f32(&b, 0x4659, 10.0f);
    ch_f32(&b, 0x465A, 100.5f);
    ch_f32(&b, 0x465B, 1.25f);
    tk_begin(&b, 0x4610);
    f3(&b, 4.0f, 5.0f, 6.0f);
    tk_f32(&b, 30.0f);
    tk_f32(&b, 45.0f);
    tk_flag(&b, 0x4627);
    tk_flag(&b, 0x4630);
    ch_bytes(&b, 0x4640, shadow_old, sizeof shadow_old);
    tk_begin(&b, 0x4641);
    tk_f32(&b, 0.5f);
    tk_f32(&b, 2.0f);
    tk_u16(&b, 1024);
    tk_end(&b);
    tk_flag(&b, 0x4650);
    tk_flag(&b, 0x4651);
    tk_flag(&b, 0x4652);
    ch_str(&b, 0x4653, "proj.tga");
    ch_str(&b, 0x4654, "Box01");
    ch_str(&b, 0x4654, "Box02");
    ch_f32(&b, 0x4656, 15.5f);
    ch_f32(&b, 0x4657, 1.5f);
    ch_f32(&b, 0x4658, 0.25f);
    tk_end(&b); /* 4610 */
    tk_end(&b); /* 4600 */
    tk_end(&b); /* 4000 */
    tk_begin(&b, 0x4000);
    tk_str(&b, "Camera01");
    tk_begin(&b, 0x4700);
    f3(&b, 1.0f, 2.0f, 3.0f);
    f3(&b, -1.0f, -2.0f, -3.0f);
    tk_f32(&b, 5.5f);
    tk_f32(&b, 35.0f);
    tk_flag(&b, 0x4710);
    tk_begin(&b, 0x4720);
    tk_f32(&b, 0.5f);
    tk_f32(&b, 1000.0f);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);

    CHECK_EQ_STR(VALK(&R, 0x4000, 0)->str, "Light01");
    check_vec(VAL(&R, 0x4600)->light.pos, 1.0f, 2.0f, 3.0f);
    check_rgbf(VALIN(&R, 0x0010, 0x4600), 1.0f, 0.5f, 0.25f);
    for (i = 0; i < 2; i++)
        check_flag_(&R, light_flags[i], 0x4600, 0, __LINE__);
    CHECK_EQ_FLOAT(VALIN(&R, 0x4659, 0x4600)->f32, 10.0f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x465A, 0x4600)->f32, 100.5f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x465B, 0x4600)->f32, 1.25f);
    {
        const lib3dsc_value *v = VALIN(&R, 0x4610, 0x4600);
        check_vec(v->spot.target, 4.0f, 5.0f, 6.0f);
        CHECK_EQ_FLOAT(v->spot.hotspot, 30.0f);
        CHECK_EQ_FLOAT(v->spot.falloff, 45.0f);
    }
    for (i = 0; i < 5; i++)
        check_flag_(&R, spot_flags[i], 0x4610, 0, __LINE__);
    RAWCHK(&R, 0x4640, 0x4610, LIB3DSC_RAW_OPAQUE, shadow_old, sizeof shadow_old);
    {
        const lib3dsc_value *v = VALIN(&R, 0x4641, 0x4610);
        CHECK_EQ_FLOAT(v->shadow.bias, 0.5f);
        CHECK_EQ_FLOAT(v->shadow.filter, 2.0f);
        CHECK_EQ_INT(v->shadow.size, 1024);
    }
    CHECK_EQ_STR(VALIN(&R, 0x4653, 0x4610)->str, "proj.tga");
    CHECK_EQ_STR(VALINK(&R, 0x4654, 0x4610, 0)->str, "Box01");
    CHECK_EQ_STR(VALINK(&R, 0x4654, 0x4610, 1)->str, "Box02");
    CHECK_EQ_FLOAT(VALIN(&R, 0x4656, 0x4610)->f32, 15.5f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x4657, 0x4610)->f32, 1.5f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x4658, 0x4610)->f32, 0.25f);

    CHECK_EQ_STR(VALK(&R, 0x4000, 1)->str, "Camera01");
    {
        const lib3dsc_value *v = VALIN(&R, 0x4700, 0x4000);
        check_vec(v->camera.pos, 1.0f, 2.0f, 3.0f);
        check_vec(v->camera.target, -1.0f, -2.0f, -3.0f);
        CHECK_EQ_FLOAT(v->camera.roll, 5.5f);
        CHECK_EQ_FLOAT(v->camera.lens, 35.0f);
    }
    FLAG(&R, 0x4710, 0x4700);
    CHECK_EQ_FLOAT(VALIN(&R, 0x4720, 0x4700)->range[0], 0.5f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x4720, 0x4700)->range[1], 1000.0f);
    rec_free(&R);
    tk_free(&b);
}

/* ---- viewports ---------------------------------------------------------- */

/* The camera field is 11 bytes; what follows the name's NUL is kept. */
static const uint8_t cam_a[11] = { 'C', 'a', 'm', '1', 0, 'X', 'Y', 'Z', 0x7F, 0x01, 0xFE };
static const uint8_t cam_b[11] = { 'C', 'a', 'm', 'e', 'r', 'a', '0', '1', 0, 0xAA, 0xBB };
/* all 11 bytes used: only the added NUL ends the name */
static const uint8_t cam_c[11] = { 'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H', 'I', 'J', 'K' };

static void build_view_data(tk_buf *b, unsigned id, unsigned base, const uint8_t cam[11])
{
    unsigned i;
    tk_begin(b, id);
    for (i = 0; i < 7; i++)
        tk_u16(b, base + i);
    tk_f32(b, 2.5f + (float)base);
    f3(b, 1.5f, -2.0f, 4.0f + (float)base);
    tk_f32(b, 45.0f);
    tk_f32(b, -30.0f);
    tk_bytes(b, cam, 11);
    tk_end(b);
}

static void check_view_data(const lib3dsc_value *v, unsigned base, const uint8_t cam[11], const char *name)
{
    uint8_t want[12];
    CHECK_EQ_INT(v->view_data.flags, base);
    CHECK_EQ_INT(v->view_data.axis_lock, base + 1);
    CHECK_EQ_INT(v->view_data.x, base + 2);
    CHECK_EQ_INT(v->view_data.y, base + 3);
    CHECK_EQ_INT(v->view_data.w, base + 4);
    CHECK_EQ_INT(v->view_data.h, base + 5);
    CHECK_EQ_INT(v->view_data.type, base + 6);
    CHECK_EQ_FLOAT(v->view_data.zoom, 2.5f + (float)base);
    check_vec(v->view_data.center, 1.5f, -2.0f, 4.0f + (float)base);
    CHECK_EQ_FLOAT(v->view_data.horiz_angle, 45.0f);
    CHECK_EQ_FLOAT(v->view_data.vert_angle, -30.0f);
    CHECK_EQ_STR(v->view_data.camera, name);
    memcpy(want, cam, 11);
    want[11] = 0;
    CHECK(memcmp(v->view_data.camera, want, 12) == 0);
}

static void test_viewports(void)
{
    static const uint8_t old[] = { 0x11, 0x22 };
    uint8_t junk[64];
    tk_buf b;
    recorder R;
    unsigned i;
    tk_open_mdata(&b);
    /* an unknown chunk of 0xFF first fills the parser's buffer, so a missing
     * terminator after the 11 camera bytes would show */
    memset(junk, 0xFF, sizeof junk);
    ch_bytes(&b, 0x1234, junk, sizeof junk);
    tk_begin(&b, 0x7001);
    for (i = 0; i < 7; i++)
        tk_u16(&b, 0x100 + i);
    build_view_data(&b, 0x7011, 10, cam_a);
    build_view_data(&b, 0x7012, 20, cam_b);
    ch_bytes(&b, 0x1234, junk, sizeof junk);
    build_view_data(&b, 0x7011, 30, cam_c);
    tk_begin(&b, 0x7020);
    tk_u16(&b, 0);
    tk_u16(&b, 1);
    tk_u16(&b, 640);
    tk_u16(&b, 480);
    tk_end(&b);
    ch_bytes(&b, 0x7010, old, sizeof old);
    tk_end(&b);
    ch_bytes(&b, 0x7000, old, sizeof old);
    ch_bytes(&b, 0x7030, old, 1);
    tk_end(&b);
    tk_begin(&b, 0xB000);
    tk_begin(&b, 0x7001);
    for (i = 0; i < 7; i++)
        tk_u16(&b, 0x200 + i);
    tk_begin(&b, 0x7020);
    tk_u16(&b, 3);
    tk_u16(&b, 4);
    tk_u16(&b, 320);
    tk_u16(&b, 200);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);

    for (i = 0; i < 7; i++) {
        CHECK_EQ_INT(VALIN(&R, 0x7001, 0x3D3D)->view_layout[i], 0x100 + i);
        CHECK_EQ_INT(VALIN(&R, 0x7001, 0xB000)->view_layout[i], 0x200 + i);
    }
    check_view_data(VALIN(&R, 0x7011, 0x7001), 10, cam_a, "Cam1");
    check_view_data(VALIN(&R, 0x7012, 0x7001), 20, cam_b, "Camera01");
    check_view_data(VALINK(&R, 0x7011, 0x7001, 1), 30, cam_c, "ABCDEFGHIJK");
    {
        const lib3dsc_value *v = VALINK(&R, 0x7020, 0x7001, 0);
        CHECK_EQ_INT(v->view_size.x, 0);
        CHECK_EQ_INT(v->view_size.y, 1);
        CHECK_EQ_INT(v->view_size.w, 640);
        CHECK_EQ_INT(v->view_size.h, 480);
        v = VALINK(&R, 0x7020, 0x7001, 1);
        CHECK_EQ_INT(v->view_size.x, 3);
        CHECK_EQ_INT(v->view_size.y, 4);
        CHECK_EQ_INT(v->view_size.w, 320);
        CHECK_EQ_INT(v->view_size.h, 200);
    }
    CHECK_EQ_INT(BEGIN(&R, 0x7020, 1)->chunk.depth, 3);
    RAWCHK(&R, 0x7010, 0x7001, LIB3DSC_RAW_OPAQUE, old, sizeof old);
    RAWCHK(&R, 0x7000, 0x3D3D, LIB3DSC_RAW_OPAQUE, old, sizeof old);
    RAWCHK(&R, 0x7030, 0x3D3D, LIB3DSC_RAW_OPAQUE, old, 1);
    rec_free(&R);
    tk_free(&b);
}

/* ---- materials ---------------------------------------------------------- */

static const unsigned maps[16] = { 0xA200, 0xA204, 0xA210, 0xA220, 0xA230, 0xA33A, 0xA33C, 0xA33D,
                                   0xA33E, 0xA340, 0xA342, 0xA344, 0xA346, 0xA348, 0xA34A, 0xA34C };
static const unsigned map_cols[5] = { 0xA360, 0xA362, 0xA364, 0xA366, 0xA368 };

static void sxp_blob(uint8_t *out, unsigned m)
{
    unsigned i;
    for (i = 0; i < 20; i++)
        out[i] = (uint8_t)(m * 16u + i);
}

static void test_materials(void)
{
    static const unsigned mat_flags[] = { 0xA080, 0xA081, 0xA082, 0xA083, 0xA085, 0xA088,
                                          0xA08A, 0xA08C, 0xA08E, 0xA240, 0xA250 };
    tk_buf b;
    recorder R;
    unsigned i, m;
    char name[32];
    uint8_t blob[20];
    tk_open_mdata(&b);
    tk_begin(&b, 0xAFFF);
    ch_str(&b, 0xA000, "Steel");
    tk_begin(&b, 0xA010);
    ch_rgb24(&b, 0x0011, 1, 2, 3);
    ch_rgb24(&b, 0x0012, 4, 5, 6);
    tk_end(&b);
    tk_begin(&b, 0xA020);
    ch_vec(&b, 0x0010, 0.5f, 0.25f, 0.125f);
    ch_vec(&b, 0x0013, 0.75f, 0.375f, 0.1875f);
    tk_end(&b);
    tk_begin(&b, 0xA030);
    ch_rgb24(&b, 0x0011, 255, 254, 253);
    ch_vec(&b, 0x0010, 1.0f, 1.0f, 0.0f);
    tk_end(&b);
    tk_begin(&b, 0xA040);
    ch_u16(&b, 0x0030, 10);
    tk_end(&b);
    tk_begin(&b, 0xA041);
    ch_u16(&b, 0x0030, 20);
    tk_end(&b);
    tk_begin(&b, 0xA042);
    ch_f32(&b, 0x0031, 0.25f);
    tk_end(&b);
    tk_begin(&b, 0xA050);
    ch_u16(&b, 0x0030, 30);
    tk_end(&b);
    tk_begin(&b, 0xA052);
    ch_f32(&b, 0x0031, 0.625f);
    tk_end(&b);
    tk_begin(&b, 0xA053);
    ch_f64(&b, 0x0032, 12.5);
    tk_end(&b);
    tk_begin(&b, 0xA084);
    ch_u16(&b, 0x0030, 40);
    tk_end(&b);
    for (i = 0; i < sizeof mat_flags / sizeof mat_flags[0]; i++)
        tk_flag(&b, mat_flags[i]);
    ch_f32(&b, 0xA087, 2.5f);
    ch_u16(&b, 0xA100, 3);
    ch_u16(&b, 0xA252, 55); /* the bump percent also stands in the material */
    for (m = 0; m < 16; m++) {
        tk_begin(&b, maps[m]);
        ch_u16(&b, 0x0030, m * 5u);
        sprintf(name, "map%04X.tga", maps[m]);
        ch_str(&b, 0xA300, name);
        ch_u16(&b, 0xA351, 0x10u + m);
        ch_f32(&b, 0xA353, (float)m * 0.125f);
        ch_f32(&b, 0xA354, 1.0f + (float)m);
        ch_f32(&b, 0xA356, 2.0f + (float)m);
        ch_f32(&b, 0xA358, (float)m * 0.5f);
        ch_f32(&b, 0xA35A, (float)m * -0.25f);
        ch_f32(&b, 0xA35C, (float)m * 10.0f);
        for (i = 0; i < 5; i++)
            ch_rgb24(&b, map_cols[i], m, 10u * i, 255u - m - i);
        tk_begin(&b, 0xA310);
        tk_u8(&b, m);
        tk_u8(&b, 1);
        tk_u16(&b, 0x0F00u | m);
        tk_u32(&b, 100u + m);
        tk_u32(&b, 0x80000000u + m);
        tk_end(&b);
        sxp_blob(blob, m);
        ch_bytes(&b, 0xA320, blob, sizeof blob);
        if (maps[m] == 0xA230)
            ch_u16(&b, 0xA252, 77);
        tk_end(&b);
    }
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);

    CHECK_EQ_STR(VAL(&R, 0xA000)->str, "Steel");
    check_rgb24(VALIN(&R, 0x0011, 0xA010), 1, 2, 3);
    check_rgb24(VALIN(&R, 0x0012, 0xA010), 4, 5, 6);
    check_rgbf(VALIN(&R, 0x0010, 0xA020), 0.5f, 0.25f, 0.125f);
    check_rgbf(VALIN(&R, 0x0013, 0xA020), 0.75f, 0.375f, 0.1875f);
    check_rgb24(VALIN(&R, 0x0011, 0xA030), 255, 254, 253);
    check_rgbf(VALIN(&R, 0x0010, 0xA030), 1.0f, 1.0f, 0.0f);
    CHECK_EQ_INT(VALIN(&R, 0x0030, 0xA040)->u16, 10);
    CHECK_EQ_INT(VALIN(&R, 0x0030, 0xA041)->u16, 20);
    CHECK_EQ_FLOAT(VALIN(&R, 0x0031, 0xA042)->f32, 0.25f);
    CHECK_EQ_INT(VALIN(&R, 0x0030, 0xA050)->u16, 30);
    CHECK_EQ_FLOAT(VALIN(&R, 0x0031, 0xA052)->f32, 0.625f);
    CHECK_EQ_FLOAT(VALIN(&R, 0x0032, 0xA053)->f64, 12.5);
    CHECK_EQ_INT(VALIN(&R, 0x0030, 0xA084)->u16, 40);
    for (i = 0; i < sizeof mat_flags / sizeof mat_flags[0]; i++)
        check_flag_(&R, mat_flags[i], 0xAFFF, 0, __LINE__);
    CHECK_EQ_FLOAT(VAL(&R, 0xA087)->f32, 2.5f);
    CHECK_EQ_INT(VAL(&R, 0xA100)->u16, 3);
    CHECK_EQ_INT(VALIN(&R, 0xA252, 0xAFFF)->u16, 55);
    CHECK_EQ_INT(VALIN(&R, 0xA252, 0xA230)->u16, 77);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0xA252), 2);
    for (m = 0; m < 16; m++) {
        unsigned id = maps[m];
        const lib3dsc_value *v;
        int before = tk_failures;
        CHECK(BEGIN(&R, id, 0)->chunk.parent_id == 0xAFFF);
        CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, id), 0);
        CHECK_EQ_INT(VALIN(&R, 0x0030, id)->u16, m * 5u);
        sprintf(name, "map%04X.tga", id);
        CHECK_EQ_STR(VALIN(&R, 0xA300, id)->str, name);
        CHECK_EQ_INT(VALIN(&R, 0xA351, id)->u16, 0x10u + m);
        CHECK_EQ_FLOAT(VALIN(&R, 0xA353, id)->f32, (float)m * 0.125f);
        CHECK_EQ_FLOAT(VALIN(&R, 0xA354, id)->f32, 1.0f + (float)m);
        CHECK_EQ_FLOAT(VALIN(&R, 0xA356, id)->f32, 2.0f + (float)m);
        CHECK_EQ_FLOAT(VALIN(&R, 0xA358, id)->f32, (float)m * 0.5f);
        CHECK_EQ_FLOAT(VALIN(&R, 0xA35A, id)->f32, (float)m * -0.25f);
        CHECK_EQ_FLOAT(VALIN(&R, 0xA35C, id)->f32, (float)m * 10.0f);
        for (i = 0; i < 5; i++)
            check_rgb24(VALIN(&R, map_cols[i], id), m, 10u * i, 255u - m - i);
        v = VALIN(&R, 0xA310, id);
        CHECK_EQ_INT(v->acubic.shade, m);
        CHECK_EQ_INT(v->acubic.antialias, 1);
        CHECK_EQ_INT(v->acubic.flags, 0x0F00u | m);
        CHECK_EQ_INT(v->acubic.size, 100u + m);
        CHECK_EQ_INT(v->acubic.frame_step, 0x80000000u + m);
        sxp_blob(blob, m);
        check_raw_(&R, 0xA320, id, 0, LIB3DSC_RAW_OPAQUE, blob, sizeof blob, __LINE__);
        if (tk_failures > before)
            fprintf(stderr, "  ... in map %04X\n", id);
    }
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0xA320), 0);
    rec_free(&R);
    tk_free(&b);
}

/* ---- keyframer ---------------------------------------------------------- */

/* Spline flag combinations the keys cycle through: none, tension only, all
 * five, continuity + ease to, and single ones. */
static const unsigned spline_cycle[] = { 0x00, 0x01, 0x1F, 0x0A, 0x04, 0x10, 0x02, 0x08, 0x15, 0x1E };
#define NCYCLE (sizeof spline_cycle / sizeof spline_cycle[0])

static unsigned track_nvalues(unsigned id)
{
    switch (id) {
    case 0xB020: case 0xB022: case 0xB025: return 3;
    case 0xB021: return 4;
    case 0xB026: case 0xB029: return 0;
    default: return 1;
    }
}
static unsigned key_flags(unsigned seed, unsigned k) { return spline_cycle[(k + seed) % NCYCLE]; }
static uint32_t key_frame(unsigned seed, unsigned k) { return seed * 1000u + k * 5u; }
static float key_tcb(unsigned seed, unsigned k, unsigned i)
{
    return (float)(seed + k) + 0.125f * (float)(i + 1);
}
static float key_val(unsigned seed, unsigned k, unsigned j)
{
    return (float)(seed * 100u + k) * 0.5f - (float)j * 0.25f;
}
static void morph_name(char *out, unsigned seed, unsigned k) { sprintf(out, "target_%u_%u", seed, k); }

typedef struct track_spec {
    unsigned node, id, flags, nkeys, seed;
    uint32_t u0, u1;
} track_spec;

static void build_track(tk_buf *b, const track_spec *t)
{
    unsigned k, i;
    char name[32];
    tk_begin(b, t->id);
    tk_u16(b, t->flags);
    tk_u32(b, t->u0);
    tk_u32(b, t->u1);
    tk_u32(b, t->nkeys);
    for (k = 0; k < t->nkeys; k++) {
        unsigned sf = key_flags(t->seed, k);
        tk_u32(b, key_frame(t->seed, k));
        tk_u16(b, sf);
        for (i = 0; i < 5; i++)
            if (sf & (1u << i))
                tk_f32(b, key_tcb(t->seed, k, i));
        for (i = 0; i < track_nvalues(t->id); i++)
            tk_f32(b, key_val(t->seed, k, i));
        if (t->id == 0xB026) {
            morph_name(name, t->seed, k);
            tk_str(b, name);
        }
    }
    tk_end(b);
}

static void check_track(const recorder *R, const track_spec *t, int line)
{
    const rec *vr = find(R, LIB3DSC_EV_VALUE, t->id, t->node, 0);
    lib3dsc_key *keys = (lib3dsc_key *)calloc(t->nkeys + 1u, sizeof *keys);
    /* keys per default batch: 384 / sizeof(lib3dsc_key), 6 on LP64 (56-byte
     * keys), 8 where pointers are 4 bytes; morph keys come one per batch */
    uint32_t cap = t->id == 0xB026 ? 1u : (uint32_t)(LIB3DSC_SCRATCH_SIZE / sizeof(lib3dsc_key));
    unsigned k, i, nb;
    char name[32];
    int before = tk_failures;
    if (!keys)
        abort();
    CHECK(vr != NULL);
    if (vr) {
        CHECK_EQ_INT(vr->v.track.flags, t->flags);
        CHECK_EQ_INT(vr->v.track.unknown[0], t->u0);
        CHECK_EQ_INT(vr->v.track.unknown[1], t->u1);
        CHECK_EQ_INT(vr->v.track.count, t->nkeys);
    }
    if (gather_(R, t->id, t->node, 0, t->nkeys, cap, sizeof *keys, keys, &nb, line) == t->nkeys) {
        CHECK_EQ_INT(nb, (t->nkeys + cap - 1) / cap);
        for (k = 0; k < t->nkeys; k++) {
            const lib3dsc_key *key = &keys[k];
            unsigned sf = key_flags(t->seed, k);
            const float *tcb[5];
            tcb[0] = &key->tension;
            tcb[1] = &key->continuity;
            tcb[2] = &key->bias;
            tcb[3] = &key->ease_to;
            tcb[4] = &key->ease_from;
            CHECK_EQ_INT(key->frame, key_frame(t->seed, k));
            CHECK_EQ_INT(key->spline_flags, sf);
            for (i = 0; i < 5; i++) /* absent ones read 0 */
                CHECK_EQ_FLOAT(*tcb[i], (sf & (1u << i)) ? key_tcb(t->seed, k, i) : 0.0f);
            for (i = 0; i < 4; i++)
                CHECK_EQ_FLOAT(key->value[i], i < track_nvalues(t->id) ? key_val(t->seed, k, i) : 0.0f);
            if (t->id == 0xB026) {
                morph_name(name, t->seed, k);
                CHECK_EQ_STR(key->morph_name, name);
            } else {
                CHECK(key->morph_name == NULL);
            }
        }
    }
    free(keys);
    if (tk_failures > before)
        fprintf(stderr, "  ... in track %04X of node %04X, called from line %d\n", t->id, t->node, line);
}

typedef struct node_spec {
    unsigned id;
    const char *name;
    unsigned flags1, flags2, parent, node_id;
} node_spec;

static void test_keyframer(void)
{
    static const node_spec nodes[] = {
        { 0xB001, "$AMBIENT$", 0x0000, 0x0000, 0xFFFF, 0 },
        { 0xB002, "Box01", 0x4800, 0x0001, 0xFFFF, 1 },
        { 0xB003, "Camera01", 0x0000, 0x0002, 0xFFFF, 2 },
        { 0xB004, "Camera01", 0x0010, 0x0000, 0xFFFF, 3 },
        { 0xB005, "Omni01", 0x0000, 0x0000, 1, 4 },
        { 0xB006, "Spot01", 0x0000, 0x0000, 0xFFFF, 5 },
        { 0xB007, "Spot01", 0x8000, 0x8000, 0xFFFF, 6 },
    };
    static const track_spec tracks[] = {
        { 0xB001, 0xB025, 0x0002, 2, 1, 0, 0 },
        { 0xB002, 0xB020, 0x0003, 20, 2, 0x11111111u, 0x22222222u }, /* several batches */
        { 0xB002, 0xB021, 0x0000, 11, 3, 0, 0 },
        { 0xB002, 0xB022, 0x0040, 10, 4, 7, 8 },
        { 0xB002, 0xB026, 0x0000, 5, 5, 0, 0 },
        { 0xB002, 0xB029, 0x0008, 10, 6, 0, 1 },
        { 0xB003, 0xB020, 0x0000, 3, 7, 0, 0 },
        { 0xB003, 0xB023, 0x0000, 4, 8, 0, 0 },
        { 0xB003, 0xB024, 0x0000, 4, 9, 0, 0 },
        { 0xB004, 0xB020, 0x0000, 1, 10, 0, 0 },
        { 0xB005, 0xB020, 0x0000, 2, 11, 0, 0 },
        { 0xB005, 0xB025, 0x0000, 7, 12, 0, 0 },
        { 0xB006, 0xB020, 0x0000, 1, 13, 0, 0 },
        { 0xB007, 0xB020, 0x0000, 1, 14, 0, 0 },
        { 0xB007, 0xB027, 0x0000, 9, 15, 0, 0 },
        { 0xB007, 0xB028, 0x0000, 10, 16, 0, 0 },
        { 0xB007, 0xB024, 0x0000, 0, 17, 0, 0 }, /* a track with no keys */
    };
    static const uint8_t prescale[] = { 1, 2, 3 };
    tk_buf b;
    recorder R;
    size_t n, t;
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    tk_begin(&b, 0xB000);
    tk_begin(&b, 0xB00A);
    tk_u16(&b, 5);
    tk_str(&b, "MAXSCENE");
    tk_u32(&b, 100);
    tk_end(&b);
    tk_begin(&b, 0xB008);
    tk_u32(&b, 10);
    tk_u32(&b, 0x00012345u);
    tk_end(&b);
    ch_u32(&b, 0xB009, 42);
    for (n = 0; n < sizeof nodes / sizeof nodes[0]; n++) {
        const node_spec *ns = &nodes[n];
        tk_begin(&b, ns->id);
        ch_u16(&b, 0xB030, ns->node_id);
        tk_node_hdr(&b, ns->name, ns->flags1, ns->flags2, ns->parent);
        if (ns->id == 0xB002) {
            ch_str(&b, 0xB011, "inst01");
            ch_vec(&b, 0xB013, 1.5f, -2.5f, 0.125f);
            tk_begin(&b, 0xB014);
            f3(&b, -1.0f, -2.0f, -3.0f);
            f3(&b, 4.0f, 5.0f, 6.0f);
            tk_end(&b);
            ch_f32(&b, 0xB015, 30.0f);
            ch_bytes(&b, 0xB012, prescale, sizeof prescale);
            ch_str(&b, 0x80F0, "Group/Box01");
        }
        for (t = 0; t < sizeof tracks / sizeof tracks[0]; t++)
            if (tracks[t].node == ns->id)
                build_track(&b, &tracks[t]);
        tk_end(&b);
    }
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);

    {
        const lib3dsc_value *v = VAL(&R, 0xB00A);
        CHECK_EQ_INT(v->kfhdr.revision, 5);
        CHECK_EQ_STR(v->kfhdr.name, "MAXSCENE");
        CHECK_EQ_INT(v->kfhdr.anim_length, 100);
        v = VAL(&R, 0xB008);
        CHECK_EQ_INT(v->kfseg.start, 10);
        CHECK_EQ_INT(v->kfseg.end, 0x00012345u);
        CHECK_EQ_INT(VAL(&R, 0xB009)->u32, 42);
    }
    for (n = 0; n < sizeof nodes / sizeof nodes[0]; n++) {
        const node_spec *ns = &nodes[n];
        const lib3dsc_value *v = VALIN(&R, 0xB010, ns->id);
        CHECK_EQ_INT(BEGIN(&R, ns->id, 0)->chunk.parent_id, 0xB000);
        CHECK_EQ_STR(v->node_hdr.name, ns->name);
        CHECK_EQ_INT(v->node_hdr.flags1, ns->flags1);
        CHECK_EQ_INT(v->node_hdr.flags2, ns->flags2);
        CHECK_EQ_INT(v->node_hdr.parent, ns->parent);
        CHECK_EQ_INT(VALIN(&R, 0xB030, ns->id)->u16, ns->node_id);
    }
    CHECK_EQ_STR(VALIN(&R, 0xB011, 0xB002)->str, "inst01");
    check_vec(VALIN(&R, 0xB013, 0xB002)->vec, 1.5f, -2.5f, 0.125f);
    {
        const lib3dsc_value *v = VALIN(&R, 0xB014, 0xB002);
        CHECK_EQ_FLOAT(v->box[0], -1.0f);
        CHECK_EQ_FLOAT(v->box[1], -2.0f);
        CHECK_EQ_FLOAT(v->box[2], -3.0f);
        CHECK_EQ_FLOAT(v->box[3], 4.0f);
        CHECK_EQ_FLOAT(v->box[4], 5.0f);
        CHECK_EQ_FLOAT(v->box[5], 6.0f);
    }
    CHECK_EQ_FLOAT(VALIN(&R, 0xB015, 0xB002)->f32, 30.0f);
    RAWCHK(&R, 0xB012, 0xB002, LIB3DSC_RAW_OPAQUE, prescale, sizeof prescale);
    CHECK_EQ_STR(VALIN(&R, 0x80F0, 0xB002)->str, "Group/Box01");
    for (t = 0; t < sizeof tracks / sizeof tracks[0]; t++)
        check_track(&R, &tracks[t], __LINE__);
    /* a track without keys has no batch at all */
    CHECK(find(&R, LIB3DSC_EV_ARRAY, 0xB024, 0xB007, 0) == NULL);
    rec_free(&R);
    tk_free(&b);
}

/* A morph target name is a string like any other: one the parser cannot
 * keep whole must be reported (E_STRING, an error in strict mode), never
 * shortened silently.  350 characters: shorter than what the parser keeps
 * of any field string (a 0xB010 name this long comes through whole). */
static void test_morph_name_cut(void)
{
    char name[351];
    tk_buf b;
    recorder R;
    lib3dsc_status st;
    lib3dsc_key key;
    memset(name, 'm', 350);
    name[350] = 0;
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    tk_begin(&b, 0xB000);
    tk_begin(&b, 0xB002);
    tk_node_hdr(&b, name, 0, 0, 0xFFFF);
    tk_begin(&b, 0xB026);
    tk_u16(&b, 0);
    tk_u32(&b, 0);
    tk_u32(&b, 0);
    tk_u32(&b, 1);
    tk_u32(&b, 0);
    tk_u16(&b, 0);
    tk_str(&b, name);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    st = RUN(&R, &b, LIB3DSC_STRICT);
    if (st == LIB3DSC_OK) {
        CHECK_EQ_STR(VAL(&R, 0xB010)->node_hdr.name, name);
        memset(&key, 0, sizeof key);
        if (GATHER(&R, 0xB026, ANY, 0, 1, 1, sizeof key, &key, NULL) == 1) {
            CHECK(key.morph_name != NULL);
            /* BUG (reader.c, step_keys): cut to 327 characters, no warning */
            CHECK_EQ_INT(key.morph_name ? strlen(key.morph_name) : 0, 350);
        }
    } else {
        CHECK_EQ_INT(st, LIB3DSC_E_STRING);
    }
    rec_free(&R);
    tk_free(&b);
}

/* ---- .prj and .mli roots ------------------------------------------------ */

static void test_prj_mli(void)
{
    tk_buf b;
    recorder R;
    const rec *r;
    /* a project: editor data and keyframer under C23D */
    tk_init(&b);
    tk_begin(&b, 0xC23D);
    tk_begin(&b, 0x3D3D);
    ch_u32(&b, 0x3D3E, 3);
    tk_begin(&b, 0xAFFF);
    ch_str(&b, 0xA000, "PrjMat");
    tk_end(&b);
    tk_begin(&b, 0x4000);
    tk_str(&b, "Tri");
    tk_begin(&b, 0x4100);
    tk_begin(&b, 0x4110);
    tk_u16(&b, 1);
    f3(&b, 7.0f, 8.0f, 9.0f);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_begin(&b, 0xB000);
    ch_u32(&b, 0xB009, 12);
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);
    r = BEGIN(&R, 0xC23D, 0);
    CHECK_EQ_INT(r->chunk.depth, 0);
    CHECK_EQ_INT(r->chunk.parent_id, 0);
    CHECK_EQ_INT(r->chunk.length, b.len);
    CHECK_EQ_STR(r->chunk.info ? r->chunk.info->name : NULL, TK_TEXT("CMAGIC", "C23D"));
    CHECK_EQ_INT(BEGIN(&R, 0x3D3D, 0)->chunk.parent_id, 0xC23D);
    CHECK_EQ_INT(BEGIN(&R, 0xB000, 0)->chunk.parent_id, 0xC23D);
    CHECK_EQ_INT(VAL(&R, 0x3D3E)->u32, 3);
    CHECK_EQ_STR(VAL(&R, 0xA000)->str, "PrjMat");
    CHECK_EQ_STR(VAL(&R, 0x4000)->str, "Tri");
    {
        float p[3];
        GATHER(&R, 0x4110, 0x4100, 0, 1, 32, 12, p, NULL);
        check_vec(p, 7.0f, 8.0f, 9.0f);
    }
    CHECK_EQ_INT(VAL(&R, 0xB009)->u32, 12);
    rec_free(&R);
    tk_free(&b);

    /* a material library: materials straight under 3DAA */
    tk_init(&b);
    tk_begin(&b, 0x3DAA);
    ch_u32(&b, 0x3D3E, 2);
    tk_begin(&b, 0xAFFF);
    ch_str(&b, 0xA000, "Lib1");
    tk_begin(&b, 0xA020);
    ch_rgb24(&b, 0x0011, 9, 8, 7);
    tk_end(&b);
    tk_end(&b);
    tk_begin(&b, 0xAFFF);
    ch_str(&b, 0xA000, "Lib2");
    tk_begin(&b, 0xA200);
    ch_str(&b, 0xA300, "wood.gif");
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    RUN_OK(&R, &b);
    r = BEGIN(&R, 0x3DAA, 0);
    CHECK_EQ_INT(r->chunk.depth, 0);
    CHECK_EQ_INT(r->chunk.length, b.len);
    CHECK_EQ_STR(r->chunk.info ? r->chunk.info->name : NULL, TK_TEXT("MLIBMAGIC", "3DAA"));
    CHECK_EQ_INT(BEGIN(&R, 0xAFFF, 0)->chunk.parent_id, 0x3DAA);
    CHECK_EQ_INT(BEGIN(&R, 0xAFFF, 1)->chunk.parent_id, 0x3DAA);
    CHECK_EQ_INT(BEGIN(&R, 0xAFFF, 1)->chunk.depth, 1);
    CHECK_EQ_INT(VAL(&R, 0x3D3E)->u32, 2);
    CHECK_EQ_STR(VALK(&R, 0xA000, 0)->str, "Lib1");
    CHECK_EQ_STR(VALK(&R, 0xA000, 1)->str, "Lib2");
    check_rgb24(VALIN(&R, 0x0011, 0xA020), 9, 8, 7);
    CHECK_EQ_STR(VALIN(&R, 0xA300, 0xA200)->str, "wood.gif");
    rec_free(&R);
    tk_free(&b);
}

/* ---- unknown and misplaced chunks --------------------------------------- */

static void test_unknown(void)
{
    uint8_t payload[1000], inner[12];
    tk_buf b;
    recorder R;
    const rec *r;
    size_t i, k;
    for (i = 0; i < sizeof payload; i++)
        payload[i] = (uint8_t)(i * 7u + 3u);
    tk_init(&b);
    tk_begin(&b, 0x4D4D);
    ch_bytes(&b, 0x1234, payload, sizeof payload);
    tk_flag(&b, 0x5678); /* an empty unknown chunk: BEGIN and END only */
    tk_begin(&b, 0x3D3D);
    /* an unknown chunk's payload is not searched for sub-chunks */
    {
        tk_buf in;
        tk_init(&in);
        ch_u32(&in, 0x0002, 99);
        tk_u16(&in, 0);
        tk_u32(&in, 0);
        memcpy(inner, in.data, sizeof inner);
        tk_free(&in);
    }
    ch_bytes(&b, 0xFEDC, inner, sizeof inner);
    tk_end(&b);
    ch_u32(&b, 0x0002, 3); /* a known chunk after them still decodes */
    tk_end(&b);
    /* unknown ids are no problem, not even in strict mode */
    RUN_OK(&R, &b);

    r = BEGIN(&R, 0x1234, 0);
    CHECK(r->chunk.info == NULL);
    CHECK_EQ_INT(r->chunk.offset, 6);
    CHECK_EQ_INT(r->chunk.length, 6 + sizeof payload);
    CHECK_EQ_INT(r->chunk.parent_id, 0x4D4D);
    CHECK_EQ_INT(r->chunk.depth, 1);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0x1234), 0);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_RAW, 0x1234), (sizeof payload + LIB3DSC_SCRATCH_SIZE - 1) / LIB3DSC_SCRATCH_SIZE);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_END, 0x1234), 1);
    RAWCHK(&R, 0x1234, 0x4D4D, LIB3DSC_RAW_UNKNOWN, payload, sizeof payload);
    /* the pieces are cut at 0, 384, 768 from the payload start */
    for (k = 0; k < 3; k++) {
        const rec *p = need(&R, LIB3DSC_EV_RAW, 0x1234, ANY, (unsigned)k, __LINE__);
        CHECK_EQ_INT(p->raw.offset, 12 + k * LIB3DSC_SCRATCH_SIZE);
        CHECK_EQ_INT(p->raw.size, k < 2 ? LIB3DSC_SCRATCH_SIZE : sizeof payload - 2 * LIB3DSC_SCRATCH_SIZE);
        CHECK(p->chunk.info == NULL);
    }
    CHECK(index_of(&R, find(&R, LIB3DSC_EV_END, 0x1234, ANY, 0)) ==
           index_of(&R, find(&R, LIB3DSC_EV_RAW, 0x1234, ANY, 2)) + 1);
    r = BEGIN(&R, 0x5678, 0);
    CHECK(r->chunk.info == NULL);
    CHECK_EQ_INT(r->chunk.length, 6);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_RAW, 0x5678), 0);
    CHECK(index_of(&R, find(&R, LIB3DSC_EV_END, 0x5678, ANY, 0)) == index_of(&R, r) + 1);
    r = BEGIN(&R, 0xFEDC, 0);
    CHECK(r->chunk.info == NULL);
    CHECK_EQ_INT(r->chunk.parent_id, 0x3D3D);
    CHECK_EQ_INT(r->chunk.depth, 2);
    RAWCHK(&R, 0xFEDC, 0x3D3D, LIB3DSC_RAW_UNKNOWN, inner, sizeof inner);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_BEGIN, 0x0002), 1);
    CHECK_EQ_INT(VAL(&R, 0x0002)->u32, 3);
    rec_free(&R);
    tk_free(&b);
}

static void test_misplaced(void)
{
    tk_buf b;
    recorder R;
    const rec *w, *r;
    size_t pt;
    tk_open_mdata(&b);
    pt = b.len;
    tk_begin(&b, 0x4110); /* a vertex list belongs in 4100, not in 3D3D */
    tk_u16(&b, 1);
    f3(&b, 1.0f, 2.0f, 3.0f);
    tk_end(&b);
    ch_f32(&b, 0x0100, 2.0f);
    tk_end(&b);
    tk_end(&b);

    /* lenient: a warning, then the chunk as an unknown one, then the rest */
    CHECK_EQ_INT(RUN(&R, &b, 0), LIB3DSC_OK);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_WARNING, 0x3D3D), 1);
    w = need(&R, LIB3DSC_EV_WARNING, 0x3D3D, ANY, 0, __LINE__);
    CHECK_EQ_INT(w->w.code, LIB3DSC_E_PARENT);
    CHECK_EQ_INT(w->w.offset, pt);
    CHECK_EQ_INT(w->w.chunk_id, 0x4110);
    CHECK_EQ_INT(w->w.chunk_offset, pt);
    CHECK_EQ_INT(w->w.detail, 0x3D3D);
    CHECK_EQ_INT(w->w.depth, 3);
    CHECK_EQ_INT(w->w.path[0], 0x4D4D);
    CHECK_EQ_INT(w->w.path[1], 0x3D3D);
    CHECK_EQ_INT(w->w.path[2], 0x4110);
    r = BEGIN(&R, 0x4110, 0);
    CHECK(r->chunk.info == NULL);
    CHECK_EQ_INT(r->chunk.parent_id, 0x3D3D);
    CHECK(index_of(&R, w) + 1 == index_of(&R, r));
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, 0x4110), 0);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_ARRAY, 0x4110), 0);
    RAWCHK(&R, 0x4110, 0x3D3D, LIB3DSC_RAW_UNKNOWN, b.data + pt + 6, 2 + 12);
    CHECK_EQ_FLOAT(VAL(&R, 0x0100)->f32, 2.0f);
    rec_free(&R);

    /* strict: the same condition is the error */
    CHECK_EQ_INT(RUN(&R, &b, LIB3DSC_STRICT), LIB3DSC_E_PARENT);
    CHECK_EQ_INT(R.err.code, LIB3DSC_E_PARENT);
    CHECK_EQ_INT(R.err.offset, pt);
    CHECK_EQ_INT(R.err.chunk_id, 0x4110);
    CHECK_EQ_INT(R.err.chunk_offset, pt);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_BEGIN, 0x4110), 0);
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_BEGIN, 0x0100), 0);
    rec_free(&R);
    tk_free(&b);
}

/* ---- the chunk table API ------------------------------------------------ */

/* The list itself, expanded here: the table must hold exactly these
 * entries, in this order. */
#define X_ROW(name, id, layout, parents) \
    { id, LIB3DSC_LAYOUT_##layout, LIB3DSC_PARENTS_##parents, #name },
static const lib3dsc_chunk_info list_rows[] = { LIB3DSC_CHUNK_LIST(X_ROW) };
#undef X_ROW
#define N_ROWS (sizeof list_rows / sizeof list_rows[0])

static const lib3dsc_chunk_info *list_find(unsigned id)
{
    size_t i;
    for (i = 0; i < N_ROWS; i++)
        if (list_rows[i].id == id)
            return &list_rows[i];
    return NULL;
}

/* The rows of LIB3DSC_CHUNK_LIST the profile keeps (config.h), in order. */
static size_t kept_rows(const lib3dsc_chunk_info **out)
{
#define X_GEO_ID(name) LIB3DSC_CHUNK_##name,
    static const unsigned geometry[] = { LIB3DSC_GEOMETRY_LIST(X_GEO_ID) };
#undef X_GEO_ID
    size_t i, k, n = 0;
    for (i = 0; i < N_ROWS; i++) {
        int keep = TK_FULL;
        for (k = 0; k < sizeof geometry / sizeof geometry[0]; k++)
            keep |= list_rows[i].id == geometry[k];
        if (keep)
            out[n++] = &list_rows[i];
    }
    return n;
}

/* A table entry's name: the list's, or (no names) the id in hex. */
static const char *row_name(const lib3dsc_chunk_info *row, char *hex)
{
    snprintf(hex, 8, "%04X", row->id);
    return TK_TEXT(row->name, hex);
}

static void test_table_api(void)
{
    size_t n, i, j, n_kept;
    const lib3dsc_chunk_info *t = lib3dsc_chunk_table(&n), *kept[N_ROWS];
    int dup = 0, bad = 0, wrong_lookup = 0;
    unsigned id;
    char hex[8];
    n_kept = kept_rows(kept);
    CHECK(t != NULL);
    CHECK_EQ_INT(n, n_kept);
    CHECK(n >= (TK_FULL ? 203 : 12)); /* everything the first table had is still there */
    CHECK(lib3dsc_chunk_table(NULL) == t);
    for (i = 0; i < n && i < n_kept; i++) {
        for (j = i + 1; j < n; j++)
            dup += t[i].id == t[j].id;
        /* the entry is the list's row; lookup finds the entry itself */
        bad += t[i].id != kept[i]->id || t[i].layout != kept[i]->layout ||
               t[i].parents != kept[i]->parents || strcmp(t[i].name, row_name(kept[i], hex)) != 0;
        bad += lib3dsc_chunk_lookup(t[i].id) != &t[i];
        bad += strcmp(lib3dsc_chunk_name(t[i].id), t[i].name) != 0;
        bad += t[i].layout >= LIB3DSC_LAYOUT_COUNT_ || t[i].parents >= LIB3DSC_PARENTS_COUNT_;
        bad += t[i].name[0] == 0;
    }
    CHECK_EQ_INT(dup, 0);
    CHECK_EQ_INT(bad, 0);
    /* every other id is unknown to every function */
    for (id = 0; id <= 0xFFFF; id++) {
        const lib3dsc_chunk_info *row = list_find(id);
        if (row && lib3dsc_chunk_lookup((uint16_t)id) == NULL && !TK_FULL)
            row = NULL; /* left out of the profile: unknown */
        const lib3dsc_chunk_info *c = lib3dsc_chunk_lookup((uint16_t)id);
        if (row) {
            wrong_lookup += c == NULL || c->id != id;
        } else {
            wrong_lookup += c != NULL;
            wrong_lookup += strcmp(lib3dsc_chunk_name((uint16_t)id), "UNKNOWN") != 0;
            wrong_lookup += lib3dsc_chunk_allowed_in((uint16_t)id, 0x4D4D) != 0;
            wrong_lookup += lib3dsc_chunk_allowed_in((uint16_t)id, 0) != 0;
        }
    }
    CHECK_EQ_INT(wrong_lookup, 0);
    CHECK_EQ_STR(lib3dsc_chunk_name(0x4110), TK_TEXT("POINT_ARRAY", "4110"));
    CHECK_EQ_STR(lib3dsc_chunk_name(0x1234), "UNKNOWN");
    CHECK_EQ_STR(lib3dsc_chunk_name(0x4D4D), TK_TEXT("M3DMAGIC", "4D4D"));
    CHECK_EQ_STR(lib3dsc_chunk_name(0xA354), TK_FULL ? TK_TEXT("MAT_MAP_USCALE", "A354") : "UNKNOWN");
    CHECK(lib3dsc_chunk_lookup(0x1234) == NULL);
    CHECK(lib3dsc_chunk_lookup(0xFFFF) == NULL);
    {
        const lib3dsc_chunk_info *c = lib3dsc_chunk_lookup(0x4110);
        CHECK(c != NULL);
        if (c) {
            CHECK_EQ_INT(c->id, 0x4110);
            CHECK_EQ_INT(c->layout, LIB3DSC_LAYOUT_POINT_ARRAY);
            CHECK_EQ_INT(c->parents, LIB3DSC_PARENTS_MESH);
            CHECK_EQ_STR(c->name, TK_TEXT("POINT_ARRAY", "4110"));
        }
        if (!TK_FULL) {
            /* no keyframer, no DOUBLE_PERCENTAGE, and the kept ones: the list's */
            CHECK(lib3dsc_chunk_lookup(0xB021) == NULL && lib3dsc_chunk_lookup(0x0032) == NULL);
            CHECK_EQ_INT(lib3dsc_config(), LIB3DSC_CONFIG);
            CHECK(LIB3DSC_CONFIG & LIB3DSC_CONFIG_GEOMETRY);
            return;
        }
        c = lib3dsc_chunk_lookup(0xB021);
        CHECK(c != NULL && c->layout == LIB3DSC_LAYOUT_TRACK && c->parents == LIB3DSC_PARENTS_NODE);
        c = lib3dsc_chunk_lookup(0x0032);
        CHECK(c != NULL && c->layout == LIB3DSC_LAYOUT_DOUBLE);
    }
    CHECK_EQ_INT(LIB3DSC_CHUNK_POINT_ARRAY, 0x4110);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4110, 0x4100), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4110, 0x3D3D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4D4D, 0), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xC23D, 0), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x3DAA, 0), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4D4D, 0x4D4D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x3D3D, 0), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x1234, 0x4D4D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x1234, 0), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0002, 0x4D4D), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0002, 0xC23D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x3D3D, 0xC23D), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x3D3E, 0x3DAA), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xAFFF, 0x3DAA), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xAFFF, 0x4D4D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0010, 0xA020), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0011, 0x4600), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0010, 0xA040), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0030, 0xA040), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0030, 0xA34C), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0030, 0xA020), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xA252, 0xA230), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xA252, 0xA200), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xA310, 0xAFFF), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xA300, 0xAFFF), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x2210, 0x2302), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x2310, 0x2200), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x7001, 0xB000), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x7011, 0x7001), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x7011, 0x3D3D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4181, 0x4000), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4190, 0x4120), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4150, 0x4100), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4654, 0x4610), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x4610, 0x4610), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xB010, 0xB001), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xB010, 0xB007), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xB010, 0xB008), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xB010, 0xB000), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0xAFFF, 0x3DFF), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0100, 0x2D2D), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0100, 0x4D4D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x2D2D, 0xC23D), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x2D2D, 0x4D4D), 0);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0000, 0x4110), 1);
    CHECK_EQ_INT(lib3dsc_chunk_allowed_in(0x0000, 0), 0);
}

/* ---- every table entry, in a parent it may stand in --------------------- */

/* The fields of each layout as chunks.h documents them: b u8, w u16, d u32,
 * f float, D double, z string, n char[11].  Arrays are written apart. */
static const char *doc_fields(unsigned layout)
{
    switch (layout) {
    case LIB3DSC_LAYOUT_U8: return "b";
    case LIB3DSC_LAYOUT_U16: return "w";
    case LIB3DSC_LAYOUT_U32: return "d";
    case LIB3DSC_LAYOUT_FLOAT: case LIB3DSC_LAYOUT_GRADIENT: return "f";
    case LIB3DSC_LAYOUT_DOUBLE: return "D";
    case LIB3DSC_LAYOUT_STRZ: case LIB3DSC_LAYOUT_NAMED: return "z";
    case LIB3DSC_LAYOUT_COLOR_F: case LIB3DSC_LAYOUT_VECTOR: case LIB3DSC_LAYOUT_LIGHT: return "fff";
    case LIB3DSC_LAYOUT_COLOR_24: return "bbb";
    case LIB3DSC_LAYOUT_RANGE: return "ff";
    case LIB3DSC_LAYOUT_BOX: return "ffffff";
    case LIB3DSC_LAYOUT_MATRIX: return "ffffffffffff";
    case LIB3DSC_LAYOUT_FOG: case LIB3DSC_LAYOUT_DCUE: case LIB3DSC_LAYOUT_VIEW_STD: return "ffff";
    case LIB3DSC_LAYOUT_LAYER_FOG: return "fffd";
    case LIB3DSC_LAYOUT_SPOTLIGHT: return "fffff";
    case LIB3DSC_LAYOUT_CAMERA: return "ffffffff";
    case LIB3DSC_LAYOUT_LOCAL_SHADOW: return "ffw";
    case LIB3DSC_LAYOUT_VIEW_LAYOUT: return "wwwwwww";
    case LIB3DSC_LAYOUT_VIEW_SIZE: return "wwww";
    case LIB3DSC_LAYOUT_VIEW_DATA: return "wwwwwwwffffffn";
    case LIB3DSC_LAYOUT_VIEW_USER: return "fffffff";
    case LIB3DSC_LAYOUT_TEXINFO: return "wfffffffffffffffffffff";
    case LIB3DSC_LAYOUT_BOXMAP: return "zzzzzz";
    case LIB3DSC_LAYOUT_ACUBIC: return "bbwdd";
    case LIB3DSC_LAYOUT_KFHDR: return "wzd";
    case LIB3DSC_LAYOUT_KFSEG: return "dd";
    case LIB3DSC_LAYOUT_NODE_HDR: return "zwww";
    default: return "";
    }
}

static int is_array_layout(unsigned layout)
{
    return elem_size(layout) != 0;
}

static int has_value(unsigned layout)
{
    return layout != LIB3DSC_LAYOUT_CONTAINER && layout != LIB3DSC_LAYOUT_FLAG &&
           layout != LIB3DSC_LAYOUT_OPAQUE;
}

static const uint8_t opaque_bytes[5] = { 1, 2, 3, 4, 5 };

/* A valid payload for the layout: its fields, then two array elements. */
static void write_payload(tk_buf *b, const lib3dsc_chunk_info *ci)
{
    const char *f;
    unsigned i, j;
    for (f = doc_fields(ci->layout); *f; f++) {
        switch (*f) {
        case 'b': tk_u8(b, 1); break;
        case 'w': tk_u16(b, 1); break;
        case 'd': tk_u32(b, 1); break;
        case 'f': tk_f32(b, 1.0f); break;
        case 'D': tk_f64(b, 1.0); break;
        case 'z': tk_str(b, "s"); break;
        case 'n': tk_bytes(b, "Camera\0\0\0\0\0", 11); break;
        default: break;
        }
    }
    switch (ci->layout) {
    case LIB3DSC_LAYOUT_OPAQUE: tk_bytes(b, opaque_bytes, sizeof opaque_bytes); break;
    case LIB3DSC_LAYOUT_POINT_ARRAY:
        tk_u16(b, 2);
        f3(b, 1.0f, 2.0f, 3.0f);
        f3(b, 4.0f, 5.0f, 6.0f);
        break;
    case LIB3DSC_LAYOUT_POINT_FLAGS: tk_u16(b, 2); tk_u16(b, 1); tk_u16(b, 2); break;
    case LIB3DSC_LAYOUT_FACE_ARRAY:
        tk_u16(b, 2);
        for (i = 0; i < 8; i++)
            tk_u16(b, i == 3 || i == 7 ? 7u : 0u);
        break;
    case LIB3DSC_LAYOUT_MAT_GROUP: tk_str(b, "m"); tk_u16(b, 2); tk_u16(b, 0); tk_u16(b, 1); break;
    case LIB3DSC_LAYOUT_TEX_VERTS:
        tk_u16(b, 2);
        for (i = 0; i < 4; i++)
            tk_f32(b, 0.5f);
        break;
    case LIB3DSC_LAYOUT_SMOOTH_GROUP: tk_u32(b, 1); tk_u32(b, 2); break;
    case LIB3DSC_LAYOUT_TRACK:
        tk_u16(b, 0);
        tk_u32(b, 0);
        tk_u32(b, 0);
        tk_u32(b, 2);
        for (i = 0; i < 2; i++) {
            tk_u32(b, i);
            tk_u16(b, 0);
            for (j = 0; j < track_nvalues(ci->id); j++)
                tk_f32(b, 1.0f);
            if (ci->id == 0xB026)
                tk_str(b, "m");
        }
        break;
    default: break;
    }
}

/* Layouts with sub-chunks after their fields ("+ sub" in chunks.h). */
static int has_children(unsigned layout)
{
    switch (layout) {
    case LIB3DSC_LAYOUT_CONTAINER: case LIB3DSC_LAYOUT_NAMED: case LIB3DSC_LAYOUT_GRADIENT:
    case LIB3DSC_LAYOUT_FOG: case LIB3DSC_LAYOUT_DCUE: case LIB3DSC_LAYOUT_LAYER_FOG:
    case LIB3DSC_LAYOUT_LIGHT: case LIB3DSC_LAYOUT_SPOTLIGHT: case LIB3DSC_LAYOUT_CAMERA:
    case LIB3DSC_LAYOUT_VIEW_LAYOUT: case LIB3DSC_LAYOUT_FACE_ARRAY:
        return 1;
    default:
        return 0;
    }
}

/* Build root .. parents[p] (a chain found by the search), then the entry,
 * parse it strictly and check what the entry's layout promises. */
static void place_entry(const lib3dsc_chunk_info *t, const long *pred, long p,
                        const lib3dsc_chunk_info *ci)
{
    uint16_t chain[LIB3DSC_MAX_DEPTH];
    size_t depth = 0, d;
    long q;
    tk_buf b;
    recorder R;
    const rec *r;
    int before = tk_failures;
    for (q = p; q >= 0 && depth < LIB3DSC_MAX_DEPTH; q = pred[q])
        depth++;
    for (q = p, d = depth; q >= 0 && d > 0; q = pred[q])
        chain[--d] = t[q].id;
    tk_init(&b);
    for (d = 0; d < depth; d++) {
        tk_begin(&b, chain[d]);
        write_payload(&b, lib3dsc_chunk_lookup(chain[d]));
        if (chain[d] == LIB3DSC_CHUNK_N_TRI_OBJECT && ci->id != LIB3DSC_CHUNK_POINT_ARRAY) {
            /* the vertex the payload's faces use (faces need vertices) */
            tk_begin(&b, LIB3DSC_CHUNK_POINT_ARRAY);
            tk_u16(&b, 1);
            f3(&b, 0.0f, 0.0f, 0.0f);
            tk_end(&b);
        }
    }
    tk_begin(&b, ci->id);
    write_payload(&b, ci);
    tk_end(&b);
    for (d = 0; d < depth; d++)
        tk_end(&b);
    RUN_OK(&R, &b);

    r = find(&R, LIB3DSC_EV_BEGIN, ci->id, depth ? chain[depth - 1] : 0, 0);
    CHECK(r != NULL);
    if (r) {
        CHECK(r->chunk.info == ci);
        CHECK_EQ_INT(r->chunk.depth, depth);
    }
    CHECK_EQ_INT(count(&R, LIB3DSC_EV_VALUE, ci->id), has_value(ci->layout) ? 1 : 0);
    if (ci->layout == LIB3DSC_LAYOUT_OPAQUE)
        check_raw_(&R, ci->id, ANY, 0, LIB3DSC_RAW_OPAQUE, opaque_bytes, sizeof opaque_bytes, __LINE__);
    else
        CHECK_EQ_INT(count(&R, LIB3DSC_EV_RAW, ci->id), 0);
    if (is_array_layout(ci->layout)) {
        const lib3dsc_value *v = VAL(&R, ci->id);
        uint32_t total = ci->layout == LIB3DSC_LAYOUT_MAT_GROUP ? v->mat_group.count
                         : ci->layout == LIB3DSC_LAYOUT_TRACK ? v->track.count : v->count;
        uint8_t buf[2 * sizeof(lib3dsc_key)];
        CHECK_EQ_INT(total, 2);
        gather_(&R, ci->id, ANY, 0, 2, ci->id == 0xB026 ? 1u : 2u, elem_size(ci->layout), buf,
                NULL, __LINE__);
    } else {
        CHECK_EQ_INT(count(&R, LIB3DSC_EV_ARRAY, ci->id), 0);
    }
    if (ci->layout == LIB3DSC_LAYOUT_VIEW_DATA)
        CHECK_EQ_STR(VAL(&R, ci->id)->view_data.camera, "Camera");
    if (ci->layout == LIB3DSC_LAYOUT_STRZ || ci->layout == LIB3DSC_LAYOUT_NAMED)
        CHECK_EQ_STR(VAL(&R, ci->id)->str, "s");
    if (tk_failures > before) {
        fprintf(stderr, "  ... for table entry %s (%04X) in ", ci->name, ci->id);
        for (d = 0; d < depth; d++)
            fprintf(stderr, "%04X/", chain[d]);
        fprintf(stderr, "\n");
    }
    rec_free(&R);
    tk_free(&b);
}

/* Every table entry in every parent the placement rules allow (among the
 * chunks with sub-chunks that can be reached from a root), so each id is
 * decoded with its layout and accepted where chunks.h says it may stand.
 * The parent chains are found by a breadth-first search over
 * lib3dsc_chunk_allowed_in, so new entries are covered without edits. */
static void test_every_entry(void)
{
    size_t n, i, head = 0, tail = 0;
    const lib3dsc_chunk_info *t = lib3dsc_chunk_table(&n);
    long *pred = (long *)malloc(n * sizeof *pred), *queue = (long *)malloc(n * sizeof *queue);
    unsigned files = 0;
    if (!pred || !queue)
        abort();
    for (i = 0; i < n; i++) {
        pred[i] = -2; /* not reached */
        if (has_children(t[i].layout) && lib3dsc_chunk_allowed_in(t[i].id, 0)) {
            pred[i] = -1;
            queue[tail++] = (long)i;
        }
    }
    while (head < tail) {
        long p = queue[head++];
        for (i = 0; i < n; i++) {
            if (pred[i] == -2 && has_children(t[i].layout) &&
                lib3dsc_chunk_allowed_in(t[i].id, t[p].id)) {
                pred[i] = p;
                queue[tail++] = (long)i;
            }
        }
    }
    /* every chunk with sub-chunks can be reached from a root */
    for (i = 0; i < n; i++)
        if (has_children(t[i].layout) && pred[i] == -2) {
            CHECK(pred[i] != -2);
            fprintf(stderr, "  ... container %s (%04X) unreachable\n", t[i].name, t[i].id);
        }
    for (i = 0; i < n; i++) {
        unsigned placed = 0;
        size_t k;
        if (lib3dsc_chunk_allowed_in(t[i].id, 0)) {
            place_entry(t, pred, -1, &t[i]);
            placed++;
        }
        for (k = 0; k < tail; k++) {
            if (lib3dsc_chunk_allowed_in(t[i].id, t[queue[k]].id)) {
                place_entry(t, pred, queue[k], &t[i]);
                placed++;
            }
        }
        CHECK(placed > 0);
        if (!placed)
            fprintf(stderr, "  ... %s (%04X) has no reachable parent\n", t[i].name, t[i].id);
        files += placed;
    }
    printf("test_chunks: every entry: %u placements of %lu entries\n", files, (unsigned long)n);
    free(pred);
    free(queue);
}

int main(void)
{
    CHECK_EQ_INT(lib3dsc_config(), LIB3DSC_CONFIG);
    if (!TK_FULL) {
        /* the geometry profile: its table; test_profiles compares its
         * events with the full profile's */
        test_table_api();
        return tk_finish("test_chunks");
    }
    test_colours_percents();
    test_editor();
    test_objects_meshes();
    test_lights_cameras();
    test_viewports();
    test_materials();
    test_keyframer();
    test_morph_name_cut();
    test_prj_mli();
    test_unknown();
    test_misplaced();
    test_table_api();
    test_every_entry();
    return tk_finish("test_chunks");
}
