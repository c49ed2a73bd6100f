/* SPDX-License-Identifier: BSD-3-Clause */
#include "testkit.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

int tk_failures = 0;
unsigned long tk_checks = 0;

int tk_finish(const char *suite)
{
    /* a suite that ran no check tested nothing: its arguments or its loop are wrong */
    if (tk_checks == 0) {
        fprintf(stderr, "%s: no checks ran\n", suite);
        return EXIT_FAILURE;
    }
    if (tk_failures) {
        fprintf(stderr, "%s: %d of %lu checks failed\n", suite, tk_failures, tk_checks);
        return EXIT_FAILURE;
    }
    printf("%s: all %lu checks passed\n", suite, tk_checks);
    return EXIT_SUCCESS;
}

static void grow(tk_buf *b, size_t n)
{
    if (b->len + n > b->cap) {
        size_t cap = b->cap ? b->cap : 256;
        while (cap < b->len + n)
            cap *= 2;
        b->data = (uint8_t *)realloc(b->data, cap);
        if (!b->data)
            abort();
        b->cap = cap;
    }
}

void tk_init(tk_buf *b) { memset(b, 0, sizeof *b); }
void tk_free(tk_buf *b) { free(b->data); memset(b, 0, sizeof *b); }

void tk_bytes(tk_buf *b, const void *p, size_t n)
{
    grow(b, n);
    if (n)
        memcpy(b->data + b->len, p, n);
    b->len += n;
}

void tk_u8(tk_buf *b, unsigned v) { uint8_t x = (uint8_t)v; tk_bytes(b, &x, 1); }
void tk_u16(tk_buf *b, unsigned v) { tk_u8(b, v & 0xFF); tk_u8(b, (v >> 8) & 0xFF); }
void tk_u32(tk_buf *b, uint32_t v) { tk_u16(b, v & 0xFFFF); tk_u16(b, v >> 16); }

void tk_f32(tk_buf *b, float v)
{
    uint32_t u;
    memcpy(&u, &v, 4);
    tk_u32(b, u);
}

void tk_f64(tk_buf *b, double v)
{
    uint64_t u;
    memcpy(&u, &v, 8);
    tk_u32(b, (uint32_t)u);
    tk_u32(b, (uint32_t)(u >> 32));
}

void tk_str(tk_buf *b, const char *s) { tk_bytes(b, s, strlen(s) + 1); }

void tk_patch_u32(tk_buf *b, size_t at, uint32_t v)
{
    b->data[at] = (uint8_t)v;
    b->data[at + 1] = (uint8_t)(v >> 8);
    b->data[at + 2] = (uint8_t)(v >> 16);
    b->data[at + 3] = (uint8_t)(v >> 24);
}

void tk_begin(tk_buf *b, unsigned id)
{
    b->open[b->depth++] = b->len;
    tk_u16(b, id);
    tk_u32(b, 0);
}

void tk_end(tk_buf *b)
{
    size_t start = b->open[--b->depth];
    tk_patch_u32(b, start + 2, (uint32_t)(b->len - start));
}

void tk_open_mdata(tk_buf *b)
{
    tk_init(b);
    tk_begin(b, 0x4D4D);
    tk_begin(b, 0x3D3D);
}

void tk_node_hdr(tk_buf *b, const char *name, unsigned flags1, unsigned flags2, unsigned parent)
{
    tk_begin(b, 0xB010);
    tk_str(b, name);
    tk_u16(b, flags1);
    tk_u16(b, flags2);
    tk_u16(b, parent);
    tk_end(b);
}

void tk_open_object(tk_buf *b, const char *name)
{
    tk_open_mdata(b);
    tk_begin(b, 0x4000);
    tk_str(b, name);
}

void tk_flag(tk_buf *b, unsigned id)
{
    tk_begin(b, id);
    tk_end(b);
}

/* ---- event log ---- */

static void logf_(tk_log *l, const char *fmt, ...)
{
    va_list ap;
    int n;
    for (;;) {
        size_t room = l->cap - l->len;
        va_start(ap, fmt);
        n = vsnprintf(l->text ? l->text + l->len : NULL, room, fmt, ap);
        va_end(ap);
        if (n >= 0 && (size_t)n < room) {
            l->len += (size_t)n;
            return;
        }
        l->cap = l->cap ? l->cap * 2 : 4096;
        while (l->cap - l->len <= (size_t)n)
            l->cap *= 2;
        l->text = (char *)realloc(l->text, l->cap);
        if (!l->text)
            abort();
    }
}

void tk_log_init(tk_log *l) { memset(l, 0, sizeof *l); }
void tk_log_free(tk_log *l) { free(l->text); memset(l, 0, sizeof *l); }

static void log_hex(tk_log *l, const void *p, size_t n)
{
    const uint8_t *b = (const uint8_t *)p;
    size_t i;
    for (i = 0; i < n; i++)
        logf_(l, "%02x", b[i]);
}

/* Values are logged as the bytes of the whole union, so every field counts;
 * string pointers are replaced by their text. */
static void log_value(tk_log *l, const lib3dsc_chunk *c, const lib3dsc_value *v)
{
    lib3dsc_value copy = *v;
    unsigned i;
    switch (c->info->layout) {
    case LIB3DSC_LAYOUT_STRZ: case LIB3DSC_LAYOUT_NAMED:
        logf_(l, " str=\"%s\"", v->str); return;
    case LIB3DSC_LAYOUT_BOXMAP:
        for (i = 0; i < 6; i++) logf_(l, " \"%s\"", v->boxmap[i]);
        return;
    case LIB3DSC_LAYOUT_KFHDR:
        logf_(l, " rev=%u name=\"%s\" len=%lu", v->kfhdr.revision, v->kfhdr.name, (unsigned long)v->kfhdr.anim_length);
        return;
    case LIB3DSC_LAYOUT_NODE_HDR:
        logf_(l, " name=\"%s\" %u %u %u", v->node_hdr.name, v->node_hdr.flags1, v->node_hdr.flags2, v->node_hdr.parent);
        return;
    case LIB3DSC_LAYOUT_MAT_GROUP:
        logf_(l, " name=\"%s\" count=%lu", v->mat_group.name, (unsigned long)v->mat_group.count);
        return;
    case LIB3DSC_LAYOUT_VIEW_DATA:
        logf_(l, " camera=");
        log_hex(l, v->view_data.camera, 12);
        break;
    default:
        break;
    }
    logf_(l, " bytes=");
    /* the union holds padding; log only the members' bytes of known sizes */
    switch (c->info->layout) {
    case LIB3DSC_LAYOUT_U8: logf_(l, "%u", v->u8); break;
    case LIB3DSC_LAYOUT_U16: logf_(l, "%u", v->u16); break;
    case LIB3DSC_LAYOUT_U32: logf_(l, "%lu", (unsigned long)v->u32); break;
    case LIB3DSC_LAYOUT_COLOR_24: logf_(l, "%u,%u,%u", v->color_24[0], v->color_24[1], v->color_24[2]); break;
    case LIB3DSC_LAYOUT_DOUBLE: log_hex(l, &v->f64, 8); break;
    case LIB3DSC_LAYOUT_VIEW_LAYOUT: log_hex(l, v->view_layout, sizeof v->view_layout); break;
    case LIB3DSC_LAYOUT_VIEW_SIZE: log_hex(l, &v->view_size, sizeof v->view_size); break;
    case LIB3DSC_LAYOUT_LOCAL_SHADOW:
        log_hex(l, &v->shadow.bias, 8); logf_(l, ",%u", v->shadow.size); break;
    case LIB3DSC_LAYOUT_ACUBIC:
        logf_(l, "%u,%u,%u,%lu,%lu", v->acubic.shade, v->acubic.antialias, v->acubic.flags,
              (unsigned long)v->acubic.size, (unsigned long)v->acubic.frame_step);
        break;
    case LIB3DSC_LAYOUT_KFSEG: logf_(l, "%lu,%lu", (unsigned long)v->kfseg.start, (unsigned long)v->kfseg.end); break;
    case LIB3DSC_LAYOUT_TRACK:
        logf_(l, "%u,%lu,%lu,%lu", v->track.flags, (unsigned long)v->track.unknown[0],
              (unsigned long)v->track.unknown[1], (unsigned long)v->track.count);
        break;
    case LIB3DSC_LAYOUT_LAYER_FOG:
        log_hex(l, &v->layer_fog, 12); logf_(l, ",%lu", (unsigned long)v->layer_fog.flags); break;
    case LIB3DSC_LAYOUT_VIEW_DATA:
        log_hex(l, &v->view_data, 14); log_hex(l, &v->view_data.zoom, 24); break;
    case LIB3DSC_LAYOUT_TEXINFO:
        logf_(l, "%u,", v->texinfo.map_type); log_hex(l, v->texinfo.tile, 84); break;
    case LIB3DSC_LAYOUT_POINT_ARRAY: case LIB3DSC_LAYOUT_POINT_FLAGS: case LIB3DSC_LAYOUT_FACE_ARRAY:
    case LIB3DSC_LAYOUT_TEX_VERTS: case LIB3DSC_LAYOUT_SMOOTH_GROUP:
        logf_(l, "count=%lu", (unsigned long)v->count); break;
    default: {
        /* all remaining layouts are runs of floats */
        static const unsigned nfloats[LIB3DSC_LAYOUT_COUNT_] = {
            [LIB3DSC_LAYOUT_FLOAT] = 1, [LIB3DSC_LAYOUT_COLOR_F] = 3, [LIB3DSC_LAYOUT_VECTOR] = 3,
            [LIB3DSC_LAYOUT_RANGE] = 2, [LIB3DSC_LAYOUT_BOX] = 6, [LIB3DSC_LAYOUT_MATRIX] = 12,
            [LIB3DSC_LAYOUT_GRADIENT] = 1, [LIB3DSC_LAYOUT_FOG] = 4, [LIB3DSC_LAYOUT_DCUE] = 4,
            [LIB3DSC_LAYOUT_LIGHT] = 3, [LIB3DSC_LAYOUT_SPOTLIGHT] = 5, [LIB3DSC_LAYOUT_CAMERA] = 8,
            [LIB3DSC_LAYOUT_VIEW_STD] = 4, [LIB3DSC_LAYOUT_VIEW_USER] = 7,
        };
        log_hex(l, &copy, 4u * nfloats[c->info->layout]);
        break;
    }
    }
}

static void log_array(tk_log *l, const lib3dsc_chunk *c, const lib3dsc_array *a)
{
    uint32_t i;
    logf_(l, " first=%lu count=%lu total=%lu", (unsigned long)a->first, (unsigned long)a->count,
          (unsigned long)a->total);
    switch (c->info->layout) {
    case LIB3DSC_LAYOUT_POINT_ARRAY: log_hex(l, a->data.f32, 12u * a->count); break;
    case LIB3DSC_LAYOUT_TEX_VERTS: log_hex(l, a->data.f32, 8u * a->count); break;
    case LIB3DSC_LAYOUT_FACE_ARRAY: log_hex(l, a->data.u16, 8u * a->count); break;
    case LIB3DSC_LAYOUT_SMOOTH_GROUP: log_hex(l, a->data.u32, 4u * a->count); break;
    case LIB3DSC_LAYOUT_TRACK:
        for (i = 0; i < a->count; i++) {
            const lib3dsc_key *k = &a->data.keys[i];
            logf_(l, " [%lu %u ", (unsigned long)k->frame, k->spline_flags);
            log_hex(l, &k->tension, 20);
            logf_(l, " ");
            log_hex(l, k->value, 16);
            if (k->morph_name)
                logf_(l, " \"%s\"", k->morph_name);
            logf_(l, "]");
        }
        break;
    default: log_hex(l, a->data.u16, 2u * a->count); break;
    }
}

lib3dsc_action tk_log_event(void *user, const lib3dsc_event *ev)
{
    tk_log *l = (tk_log *)user;
    const lib3dsc_chunk *c = ev->chunk;
    unsigned long n = ++l->events;
    if (c)
        logf_(l, "%u %04X@%lu+%lu<%04X> ", (unsigned)c->depth, c->id, (unsigned long)c->offset,
              (unsigned long)c->length, c->parent_id);
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN: logf_(l, "BEGIN %s", c->info ? c->info->name : "?"); break;
    case LIB3DSC_EV_END: logf_(l, "END"); break;
    case LIB3DSC_EV_VALUE: logf_(l, "VALUE"); log_value(l, c, &ev->u.value); break;
    case LIB3DSC_EV_ARRAY: logf_(l, "ARRAY"); log_array(l, c, &ev->u.array); break;
    case LIB3DSC_EV_RAW:
        logf_(l, "RAW kind=%lu @%lu ", (unsigned long)ev->u.raw.kind, (unsigned long)ev->u.raw.offset);
        log_hex(l, ev->u.raw.bytes, ev->u.raw.size);
        break;
    case LIB3DSC_EV_WARNING: {
        char line[256];
        lib3dsc_format_error(&ev->u.warning, line, sizeof line);
        logf_(l, "WARNING %d %s", (int)ev->u.warning.code, line);
        break;
    }
    }
    logf_(l, "\n");
    if (l->stop_at && n == l->stop_at)
        return LIB3DSC_STOP;
    if (l->skip_at && n == l->skip_at)
        return LIB3DSC_SKIP;
    if (l->suspend_every && n % l->suspend_every == 0)
        return LIB3DSC_SUSPEND;
    return LIB3DSC_CONTINUE;
}

lib3dsc_status tk_feed_all(lib3dsc_parser *p, const void *data, size_t len, size_t piece)
{
    const uint8_t *bytes = (const uint8_t *)data;
    size_t off = 0;
    lib3dsc_status st = LIB3DSC_NEED_MORE;
    if (piece == 0)
        piece = len ? len : 1;
    while (off < len) {
        size_t n = len - off < piece ? len - off : piece, used = 0;
        st = lib3dsc_feed(p, bytes + off, n, &used);
        off += used;
        if (st < 0)
            return st;
    }
    /* a suspension on the very last event leaves nothing to feed */
    while (st == LIB3DSC_SUSPENDED)
        st = lib3dsc_feed(p, bytes + off, 0, NULL);
    if (st < 0)
        return st;
    return lib3dsc_finish(p);
}

lib3dsc_status tk_parse(const void *data, size_t len, size_t piece, uint32_t flags, tk_log *log,
                        lib3dsc_parser *p)
{
    lib3dsc_options opt;
    memset(&opt, 0, sizeof opt);
    opt.flags = flags;
    lib3dsc_init(p, &opt, tk_log_event, log);
    return tk_feed_all(p, data, len, piece);
}

uint8_t *tk_read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t cap = 0, n = 0;
    if (!f)
        return NULL;
    for (;;) {
        size_t got;
        if (n == cap) {
            cap = cap ? cap * 2 : 65536;
            buf = (uint8_t *)realloc(buf, cap);
            if (!buf)
                abort();
        }
        got = fread(buf + n, 1, cap - n, f);
        if (got == 0)
            break;
        n += got;
    }
    fclose(f);
    *len = n;
    return buf ? buf : (uint8_t *)malloc(1);
}

/* ---- writer helpers ---- */

int tk_sink_write(void *ctx, const void *p, size_t n)
{
    tk_sink *s = (tk_sink *)ctx;
    s->writes++;
    if (s->fail_after && (long)s->writes >= s->fail_after)
        return -1;
    if (s->pos + n > s->cap) {
        s->cap = (s->pos + n) * 2 + 4096;
        s->data = (uint8_t *)realloc(s->data, s->cap);
        if (!s->data)
            abort();
    }
    memcpy(s->data + s->pos, p, n);
    s->pos += n;
    if (s->pos > s->len)
        s->len = s->pos;
    return 0;
}

int tk_sink_seek(void *ctx, uint64_t off)
{
    tk_sink *s = (tk_sink *)ctx;
    s->seeks++;
    if (off > s->len)
        return -1;
    s->pos = (size_t)off;
    return 0;
}

int tk_discard(void *ctx, const void *p, size_t n)
{
    (void)ctx, (void)p, (void)n;
    return 0;
}

typedef struct forward {
    lib3dsc_writer w;
    int patch;
    lib3dsc_status status;
} forward;

static lib3dsc_action forward_event(void *user, const lib3dsc_event *ev)
{
    forward *f = (forward *)user;
    lib3dsc_status st = lib3dsc_write_event(&f->w, ev, f->patch);
    if (st < 0) {
        f->status = st;
        return LIB3DSC_STOP;
    }
    return LIB3DSC_CONTINUE;
}

static lib3dsc_status forward_all(forward *f, const void *data, size_t len)
{
    lib3dsc_parser p;
    lib3dsc_status st;
    lib3dsc_init(&p, NULL, forward_event, f);
    st = lib3dsc_parse_buffer(&p, data, len);
    return f->status < 0 ? f->status : st;
}

lib3dsc_status tk_rewrite(const void *data, size_t len, int how, tk_sink *out)
{
    static uint32_t plan[1u << 20];
    forward *f = (forward *)calloc(1, sizeof *f);
    lib3dsc_status st;
    if (!f)
        abort();
    memset(out, 0, sizeof *out);
    f->patch = how != TK_STATED;
    if (how == TK_PLANNED) {
        lib3dsc_writer_init(&f->w, tk_discard, NULL, NULL);
        lib3dsc_writer_plan(&f->w, LIB3DSC_PLAN_RECORD, plan, sizeof plan / sizeof plan[0]);
        if ((st = forward_all(f, data, len)) < 0) {
            free(f);
            return st;
        }
        lib3dsc_writer_init(&f->w, tk_sink_write, NULL, out); /* no seek: a pipe */
        lib3dsc_writer_plan(&f->w, LIB3DSC_PLAN_REPLAY, plan, sizeof plan / sizeof plan[0]);
    } else {
        lib3dsc_writer_init(&f->w, tk_sink_write, how == TK_PATCHED ? tk_sink_seek : NULL, out);
    }
    st = forward_all(f, data, len);
    free(f);
    return st;
}
