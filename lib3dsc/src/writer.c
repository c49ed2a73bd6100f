/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The writer: the parser's mirror.  Fields are encoded by walking the same
 * layout entries the parser decodes with (layout.c).  Every check runs
 * before the bytes it guards are written, so a refused call leaves the
 * output as it was.
 */
#include "internal.h"

#define UNKNOWN_COUNT 0xFFFFFFFFu
#define NO_LIMIT (~(uint64_t)0)
#define MAX_CHUNK 0xFFFFFFFFu

enum stage { ST_FIELDS = 0, ST_ELEMENTS, ST_DATA_DONE };

/* ---- little-endian encoding -------------------------------------------- */

static void wr16(uint8_t *b, uint16_t v)
{
    b[0] = (uint8_t)v;
    b[1] = (uint8_t)(v >> 8);
}

static void wr32(uint8_t *b, uint32_t v)
{
    b[0] = (uint8_t)v;
    b[1] = (uint8_t)(v >> 8);
    b[2] = (uint8_t)(v >> 16);
    b[3] = (uint8_t)(v >> 24);
}

static void wrf(uint8_t *b, float f)
{
    uint32_t u;
    LIB3DSC_MEMCPY(&u, &f, sizeof u);
    wr32(b, u);
}

static size_t str_len(const char *s, size_t cap)
{
    size_t n = 0;
    while (n <= cap && s[n])
        n++;
    return n;
}

/* ---- state and errors -------------------------------------------------- */

static lib3dsc_wframe_ *wtop(lib3dsc_writer *w)
{
    return &w->stack_[w->depth_ - 1];
}

static const lib3dsc__layout *open_layout(lib3dsc_writer *w)
{
    const lib3dsc_chunk_info *info = lib3dsc__info_at(wtop(w)->info_index);
    return info ? &lib3dsc__layouts[info->layout] : NULL;
}

lib3dsc_status lib3dsc__writer_fail(lib3dsc_writer *w, lib3dsc_status code, const char *msg, uint32_t detail)
{
    lib3dsc_error *e = &w->error_;
    unsigned i;
    e->code = code;
    e->offset = w->pos_ > MAX_CHUNK ? MAX_CHUNK : (uint32_t)w->pos_;
    e->detail = detail;
    e->message = msg;
    e->depth = w->depth_;
    for (i = 0; i < w->depth_; i++)
        e->path[i] = w->stack_[i].id;
    e->chunk_id = w->depth_ ? wtop(w)->id : 0;
    e->chunk_offset = w->depth_ ? (uint32_t)wtop(w)->start : 0;
    w->status_ = code;
    return code;
}

#define wfail lib3dsc__writer_fail

static lib3dsc_status flush(lib3dsc_writer *w)
{
    if (w->fill_ && w->write_(w->ctx_, w->buf_, w->fill_) != 0)
        return wfail(w, LIB3DSC_E_IO, "write callback failed", 0);
    w->fill_ = 0;
    return LIB3DSC_OK;
}

/* Room for n more bytes under the nearest stated length. */
static lib3dsc_status reserve(lib3dsc_writer *w, uint64_t n)
{
    if (w->depth_ && w->pos_ + n > wtop(w)->limit)
        return wfail(w, LIB3DSC_E_LENGTH, "more bytes than the chunk length stated", (uint32_t)n);
    return LIB3DSC_OK;
}

static lib3dsc_status put(lib3dsc_writer *w, const void *data, size_t n)
{
    const uint8_t *p = (const uint8_t *)data;
    while (n) {
        size_t k = LIB3DSC_WRITE_BUFFER - w->fill_;
        if (k == 0) {
            lib3dsc_status st = flush(w);
            if (st != LIB3DSC_OK)
                return st;
            continue;
        }
        if (k > n)
            k = n;
        LIB3DSC_MEMCPY(w->buf_ + w->fill_, p, k);
        w->fill_ += (uint32_t)k;
        w->pos_ += k;
        p += k;
        n -= k;
    }
    return LIB3DSC_OK;
}

/* A contiguous region of at most LIB3DSC_WRITE_BUFFER bytes to encode into. */
static uint8_t *room_for(lib3dsc_writer *w, uint32_t n)
{
    if (LIB3DSC_WRITE_BUFFER - w->fill_ < n && flush(w) != LIB3DSC_OK)
        return NULL;
    return w->buf_ + w->fill_;
}

static void commit(lib3dsc_writer *w, uint32_t n)
{
    w->fill_ += n;
    w->pos_ += n;
}

static lib3dsc_status check(const lib3dsc_writer *w)
{
    if (!w)
        return LIB3DSC_E_ARG;
    return w->status_ < 0 ? (lib3dsc_status)w->status_ : LIB3DSC_OK;
}

/* ---- public: set-up ----------------------------------------------------- */

lib3dsc_status lib3dsc_writer_init(lib3dsc_writer *w, lib3dsc_write_fn write, lib3dsc_seek_fn seek, void *ctx)
{
    if (!w || !write)
        return LIB3DSC_E_ARG;
    w->write_ = write;
    w->seek_ = seek;
    w->ctx_ = ctx;
    w->status_ = LIB3DSC_OK;
    w->fill_ = 0;
    w->pos_ = 0;
    w->depth_ = 0;
    w->mesh_vertices_ = w->mesh_faces_ = UNKNOWN_COUNT;
    w->mesh_max_index_ = 0;
    w->plan_ = NULL;
    w->plan_size_ = w->plan_next_ = 0;
    w->plan_mode_ = 0;
    w->error_.code = LIB3DSC_OK;
    w->error_.message = "ok";
    w->error_.offset = w->error_.chunk_offset = w->error_.detail = 0;
    w->error_.chunk_id = w->error_.depth = 0;
    return LIB3DSC_OK;
}

lib3dsc_status lib3dsc_writer_plan(lib3dsc_writer *w, unsigned mode, uint32_t *lengths, uint32_t capacity)
{
    if (!w || (mode != LIB3DSC_PLAN_RECORD && mode != LIB3DSC_PLAN_REPLAY) || (capacity && !lengths))
        return LIB3DSC_E_ARG;
    if (w->pos_ != 0)
        return wfail(w, LIB3DSC_E_STATE, "a plan is set before the first chunk", 0);
    w->plan_ = lengths;
    w->plan_size_ = capacity;
    w->plan_next_ = 0;
    w->plan_mode_ = (uint8_t)mode;
    return LIB3DSC_OK;
}

uint32_t lib3dsc_writer_plan_used(const lib3dsc_writer *w)
{
    return w->plan_next_;
}

const lib3dsc_error *lib3dsc_writer_error(const lib3dsc_writer *w)
{
    return &w->error_;
}

uint64_t lib3dsc_writer_offset(const lib3dsc_writer *w)
{
    return w->pos_;
}

lib3dsc_status lib3dsc_writer_flush(lib3dsc_writer *w)
{
    lib3dsc_status st = check(w);
    return st != LIB3DSC_OK ? st : flush(w);
}

/* ---- sizes --------------------------------------------------------------- */

uint32_t lib3dsc_key_size(uint16_t track_id, const lib3dsc_key *k)
{
    uint32_t n = lib3dsc__key_file_size(track_id, k->spline_flags);
    if (track_id == LIB3DSC_CHUNK_MORPH_TRACK_TAG)
        n += (uint32_t)str_len(k->morph_name ? k->morph_name : "", LIB3DSC_MORPH_NAME_MAX) + 1u;
    return n;
}

static uint32_t value_count(unsigned layout, const lib3dsc_value *v)
{
    switch (layout) {
    case LIB3DSC_LAYOUT_MAT_GROUP: return v->mat_group.count;
    case LIB3DSC_LAYOUT_TRACK: return v->track.count;
    default: return v->count;
    }
}

/* Bytes of the fields of v under layout d (strings as they would be cut at
 * cap + 1, so the caller can see they are too long). */
static uint64_t fields_size(const lib3dsc__layout *d, const lib3dsc_value *v)
{
    uint64_t n = 0;
    unsigned i;
    for (i = 0; d->fields[i]; i++) {
        if (d->fields[i] == 'z') {
            const char *s;
            LIB3DSC_MEMCPY(&s, (const uint8_t *)v + d->offsets[i], sizeof s);
            n += str_len(s ? s : "", LIB3DSC_WRITER_STRING_MAX) + 1u;
        } else {
            n += lib3dsc__field_size(d->fields[i]);
        }
    }
    return n;
}

uint64_t lib3dsc_chunk_size(uint16_t id, const lib3dsc_value *v, uint64_t extra)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    uint64_t n = 6u + extra;
    if (info && v) {
        const lib3dsc__layout *d = &lib3dsc__layouts[info->layout];
        n += fields_size(d, v);
        if (d->array)
            n += (uint64_t)value_count(info->layout, v) * lib3dsc__elem_file_size[d->array];
    }
    return n;
}

/* ---- chunks -------------------------------------------------------------- */

static void reset_mesh(lib3dsc_writer *w)
{
    w->mesh_vertices_ = w->mesh_faces_ = UNKNOWN_COUNT;
    w->mesh_max_index_ = 0;
}

lib3dsc_status lib3dsc_write_begin(lib3dsc_writer *w, uint16_t id, uint64_t length)
{
    lib3dsc_status st = check(w);
    lib3dsc_wframe_ *f;
    uint16_t index;
    uint8_t *h;
    int planned;
    if (st != LIB3DSC_OK)
        return st;
    if (w->depth_ == 0) {
        if (w->pos_ != 0)
            return wfail(w, LIB3DSC_E_STATE, "the root chunk is already written", id);
        if (!lib3dsc_is_root_id(id))
            return wfail(w, LIB3DSC_E_NOT_3DS, "first chunk must be 4D4D, C23D or 3DAA", id);
    } else {
        const lib3dsc__layout *d = open_layout(w);
        if (w->depth_ >= LIB3DSC_MAX_DEPTH)
            return wfail(w, LIB3DSC_E_DEPTH, "chunks nested too deep", w->depth_);
        if (!d)
            return wfail(w, LIB3DSC_E_STATE, "an unknown chunk takes raw bytes only", id);
        if (!d->children)
            return wfail(w, LIB3DSC_E_LAYOUT, "this chunk's layout has no sub-chunks", id);
        if (wtop(w)->stage != ST_DATA_DONE)
            return wfail(w, wtop(w)->stage == ST_FIELDS ? LIB3DSC_E_LAYOUT : LIB3DSC_E_COUNT,
                         wtop(w)->stage == ST_FIELDS ? "sub-chunk before the chunk's fields"
                                                     : "sub-chunk before all elements are written",
                         id);
    }
    planned = length == LIB3DSC_LENGTH_PATCH && w->plan_mode_;
    if (planned) {
        if (w->plan_next_ >= w->plan_size_)
            return wfail(w, LIB3DSC_E_ARG, "more chunks than the length plan holds", w->plan_next_);
        if (w->plan_mode_ == LIB3DSC_PLAN_REPLAY)
            length = w->plan_[w->plan_next_];
    }
    if (length == LIB3DSC_LENGTH_PATCH) {
        if (!w->seek_ && w->plan_mode_ != LIB3DSC_PLAN_RECORD)
            return wfail(w, LIB3DSC_E_ARG, "length to patch but no seek callback", id);
    } else if (length < 6u) {
        return wfail(w, LIB3DSC_E_HEADER, "chunk length under 6", (uint32_t)length);
    } else if (length > MAX_CHUNK) {
        return wfail(w, LIB3DSC_E_LENGTH, "chunk would exceed 4 GiB", id);
    }
    if ((st = reserve(w, length == LIB3DSC_LENGTH_PATCH ? 6u : length)) != LIB3DSC_OK)
        return st;
    index = lib3dsc__lookup_index(id);
    if (index != LIB3DSC_NO_INFO && !lib3dsc_chunk_allowed_in(id, w->depth_ ? wtop(w)->id : 0) &&
        !(w->depth_ && lib3dsc__beside_faces(id, wtop(w)->id, w->mesh_faces_,
                                             length == LIB3DSC_LENGTH_PATCH ? 0u : (uint32_t)length)))
        index = LIB3DSC_NO_INFO; /* the reader will see it as unknown */
    if ((h = room_for(w, 6)) == NULL)
        return (lib3dsc_status)w->status_;
    wr16(h, id);
    wr32(h + 2, (uint32_t)length);
    f = &w->stack_[w->depth_];
    f->start = w->pos_;
    f->end = length == LIB3DSC_LENGTH_PATCH ? 0 : w->pos_ + length;
    f->limit = f->end ? f->end : (w->depth_ ? wtop(w)->limit : NO_LIMIT);
    f->expected = f->written = 0;
    f->plan_index = planned ? w->plan_next_++ : 0;
    f->id = id;
    f->info_index = index;
    {
        const lib3dsc_chunk_info *info = lib3dsc__info_at(index);
        f->stage = (uint8_t)(info && lib3dsc__layouts[info->layout].value ? ST_FIELDS : ST_DATA_DONE);
    }
    commit(w, 6);
    w->depth_++;
    if (id == LIB3DSC_CHUNK_N_TRI_OBJECT && index != LIB3DSC_NO_INFO)
        reset_mesh(w); /* a misplaced 4100 is raw to the reader: no new mesh */
    return LIB3DSC_OK;
}

/* Mesh-level checks of an array chunk's count, before it is written. */
static lib3dsc_status check_mesh_count(lib3dsc_writer *w, unsigned layout, uint32_t count)
{
    switch (layout) {
    case LIB3DSC_LAYOUT_POINT_ARRAY:
        if (w->mesh_max_index_ && count < w->mesh_max_index_)
            return wfail(w, LIB3DSC_E_INDEX, "faces already written use vertices beyond this count", count);
        w->mesh_vertices_ = count;
        break;
    case LIB3DSC_LAYOUT_FACE_ARRAY:
        w->mesh_faces_ = count;
        break;
    case LIB3DSC_LAYOUT_SMOOTH_GROUP:
        if (w->mesh_faces_ != UNKNOWN_COUNT && count != w->mesh_faces_)
            return wfail(w, LIB3DSC_E_COUNT, "smoothing groups do not match the face count", count);
        break;
    default:
        break;
    }
    return LIB3DSC_OK;
}

/* Everything that can be wrong with the fields of v, before a byte goes out. */
static lib3dsc_status validate_fields(lib3dsc_writer *w, const lib3dsc__layout *d, const lib3dsc_value *v)
{
    unsigned i;
    for (i = 0; d->fields[i]; i++) {
        const uint8_t *src = (const uint8_t *)v + d->offsets[i];
        if (d->fields[i] == 'z') {
            const char *s;
            LIB3DSC_MEMCPY(&s, src, sizeof s);
            if (!s)
                return wfail(w, LIB3DSC_E_ARG, "string field is NULL", i);
            if (str_len(s, LIB3DSC_WRITER_STRING_MAX) > LIB3DSC_WRITER_STRING_MAX)
                return wfail(w, LIB3DSC_E_STRING, "string too long for the chunk", LIB3DSC_WRITER_STRING_MAX);
        } else if (d->fields[i] == 'c') {
            uint32_t c;
            LIB3DSC_MEMCPY(&c, src, sizeof c);
            if (c > 0xFFFFu)
                return wfail(w, LIB3DSC_E_COUNT, "more than 65535 elements in one chunk", c);
        }
    }
    return LIB3DSC_OK;
}

lib3dsc_status lib3dsc_write_value(lib3dsc_writer *w, const lib3dsc_value *v)
{
    lib3dsc_status st = check(w);
    const lib3dsc__layout *d;
    lib3dsc_wframe_ *f;
    unsigned layout, i;
    uint64_t size;

    if (st != LIB3DSC_OK)
        return st;
    if (!v)
        return wfail(w, LIB3DSC_E_ARG, "no value", 0);
    if (w->depth_ == 0)
        return wfail(w, LIB3DSC_E_STATE, "no chunk is open", 0);
    f = wtop(w);
    d = open_layout(w);
    if (!d && lib3dsc__lookup_index(f->id) != LIB3DSC_NO_INFO)
        return wfail(w, LIB3DSC_E_PARENT, "known chunk where it may not stand; it takes raw bytes only", f->id);
    if (!d || !d->value || f->stage != ST_FIELDS)
        return wfail(w, LIB3DSC_E_LAYOUT, d && d->value ? "fields already written" : "this chunk has no fields", f->id);
    if (f->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE)
        return wfail(w, LIB3DSC_E_LAYOUT, "0032 is not standard 3DS; write FLOAT_PERCENTAGE (0031)", f->id);
    layout = lib3dsc__info_at(f->info_index)->layout;
    if ((st = validate_fields(w, d, v)) != LIB3DSC_OK)
        return st;
    size = fields_size(d, v);
    if (d->array)
        size += (uint64_t)value_count(layout, v) * lib3dsc__elem_file_size[d->array];
    if ((st = reserve(w, size)) != LIB3DSC_OK)
        return st;
    if (d->array && (st = check_mesh_count(w, layout, value_count(layout, v))) != LIB3DSC_OK)
        return st;
    for (i = 0; d->fields[i]; i++) {
        const uint8_t *src = (const uint8_t *)v + d->offsets[i];
        char fl = d->fields[i];
        if (fl == 'z') {
            const char *s;
            LIB3DSC_MEMCPY(&s, src, sizeof s);
            st = put(w, s, str_len(s, LIB3DSC_WRITER_STRING_MAX) + 1u);
        } else if (fl == 'n') {
            st = put(w, src, 11);
        } else {
            uint8_t b[8], *o = b;
            uint32_t n = lib3dsc__field_size(fl);
            switch (fl) {
            case 'b': b[0] = *src; break;
            case 'w': { uint16_t x; LIB3DSC_MEMCPY(&x, src, sizeof x); wr16(o, x); break; }
            case 'c': { uint32_t x; LIB3DSC_MEMCPY(&x, src, sizeof x); wr16(o, (uint16_t)x); break; }
            case 'd': case 'f': { uint32_t x; LIB3DSC_MEMCPY(&x, src, sizeof x); wr32(o, x); break; }
            default: { /* D */
                uint64_t x;
                LIB3DSC_MEMCPY(&x, src, sizeof x);
                wr32(o, (uint32_t)x);
                wr32(o + 4, (uint32_t)(x >> 32));
                break;
            }
            }
            st = put(w, b, n);
        }
        if (st != LIB3DSC_OK)
            return st;
    }
    if (d->array) {
        f->expected = value_count(layout, v);
        f->written = 0;
    }
    f->stage = (uint8_t)(d->array && f->expected ? ST_ELEMENTS : ST_DATA_DONE);
    return LIB3DSC_OK;
}

/* Index checks of a batch against the open mesh, before it is written. */
static lib3dsc_status check_batch(lib3dsc_writer *w, unsigned kind, uint16_t id, const lib3dsc_array *a)
{
    uint32_t i, max = 0;
    if (kind == LIB3DSC__A_FACE) {
        const uint16_t *v = a->data.u16;
        for (i = 0; i < a->count; i++, v += 4) {
            uint32_t m = v[0] > v[1] ? v[0] : v[1];
            m = m > v[2] ? m : v[2];
            max = m > max ? m : max;
        }
        if (w->mesh_vertices_ != UNKNOWN_COUNT && a->count && max >= w->mesh_vertices_)
            return wfail(w, LIB3DSC_E_INDEX, "face index beyond the vertex count", max);
        if (a->count && max + 1u > w->mesh_max_index_)
            w->mesh_max_index_ = max + 1u;
    } else if (kind == LIB3DSC__A_U16 && id == LIB3DSC_CHUNK_MSH_MAT_GROUP) {
        for (i = 0; i < a->count; i++)
            max = a->data.u16[i] > max ? a->data.u16[i] : max;
        if (w->mesh_faces_ != UNKNOWN_COUNT && a->count && max >= w->mesh_faces_)
            return wfail(w, LIB3DSC_E_INDEX, "face-material entry beyond the face count", max);
    } else if (kind == LIB3DSC__A_KEY && id == LIB3DSC_CHUNK_MORPH_TRACK_TAG) {
        for (i = 0; i < a->count; i++) {
            const char *s = a->data.keys[i].morph_name;
            if (s && str_len(s, LIB3DSC_MORPH_NAME_MAX) > LIB3DSC_MORPH_NAME_MAX)
                return wfail(w, LIB3DSC_E_STRING, "morph name too long", LIB3DSC_MORPH_NAME_MAX);
        }
    }
    return LIB3DSC_OK;
}

static lib3dsc_status put_key(lib3dsc_writer *w, uint16_t id, const lib3dsc_key *k)
{
    uint8_t b[48], *o = b + 6;
    const float tcb[5] = { k->tension, k->continuity, k->bias, k->ease_to, k->ease_from };
    unsigned i, nv = lib3dsc__track_values(id);
    wr32(b, k->frame);
    wr16(b + 4, k->spline_flags);
    for (i = 0; i < 5; i++) {
        if (k->spline_flags & (1u << i)) {
            wrf(o, tcb[i]);
            o += 4;
        }
    }
    for (i = 0; i < nv; i++, o += 4)
        wrf(o, k->value[i]);
    {
        lib3dsc_status st = put(w, b, (size_t)(o - b));
        if (st != LIB3DSC_OK || id != LIB3DSC_CHUNK_MORPH_TRACK_TAG)
            return st;
    }
    {
        const char *s = k->morph_name ? k->morph_name : "";
        return put(w, s, str_len(s, LIB3DSC_MORPH_NAME_MAX) + 1u);
    }
}

/* Fixed-size elements: encode into the buffer in runs that fit it. */
static lib3dsc_status put_elements(lib3dsc_writer *w, unsigned kind, const lib3dsc_array *a)
{
    uint32_t es = lib3dsc__elem_file_size[kind], per = LIB3DSC_WRITE_BUFFER / es, done = 0;
    while (done < a->count) {
        uint32_t n = a->count - done, i;
        uint8_t *o;
        if (n > per)
            n = per;
        if ((o = room_for(w, n * es)) == NULL)
            return (lib3dsc_status)w->status_;
        switch (kind) {
        case LIB3DSC__A_POINT: case LIB3DSC__A_UV: {
            const float *src = a->data.f32 + (size_t)done * (es / 4u);
            for (i = 0; i < n * (es / 4u); i++)
                wrf(o + 4u * i, src[i]);
            break;
        }
        case LIB3DSC__A_FACE: case LIB3DSC__A_U16: {
            const uint16_t *src = a->data.u16 + (size_t)done * (es / 2u);
            for (i = 0; i < n * (es / 2u); i++)
                wr16(o + 2u * i, src[i]);
            break;
        }
        default: { /* U32 */
            const uint32_t *src = a->data.u32 + done;
            for (i = 0; i < n; i++)
                wr32(o + 4u * i, src[i]);
            break;
        }
        }
        commit(w, n * es);
        done += n;
    }
    return LIB3DSC_OK;
}

lib3dsc_status lib3dsc_write_array(lib3dsc_writer *w, const lib3dsc_array *a)
{
    lib3dsc_status st = check(w);
    lib3dsc_wframe_ *f;
    const lib3dsc__layout *d;
    uint64_t bytes = 0;
    uint32_t i;
    if (st != LIB3DSC_OK)
        return st;
    if (!a || (a->count && !a->data.f32))
        return wfail(w, LIB3DSC_E_ARG, "no array", 0);
    if (w->depth_ == 0)
        return wfail(w, LIB3DSC_E_STATE, "no chunk is open", 0);
    f = wtop(w);
    d = open_layout(w);
    if (!d || !d->array)
        return wfail(w, LIB3DSC_E_LAYOUT, "this chunk holds no array", f->id);
    if (f->stage == ST_FIELDS)
        return wfail(w, LIB3DSC_E_STATE, "array elements before the chunk's fields", f->id);
    if (a->first != f->written)
        return wfail(w, LIB3DSC_E_STATE, "batch does not continue the last one", a->first);
    if ((a->total && a->total != f->expected) || a->count > f->expected - f->written)
        return wfail(w, LIB3DSC_E_COUNT, "more elements than the count", a->count);
    if ((st = check_batch(w, d->array, f->id, a)) != LIB3DSC_OK)
        return st;
    if (d->array == LIB3DSC__A_KEY) {
        for (i = 0; i < a->count; i++)
            bytes += lib3dsc_key_size(f->id, &a->data.keys[i]);
        if ((st = reserve(w, bytes)) != LIB3DSC_OK)
            return st;
        for (i = 0; i < a->count; i++)
            if ((st = put_key(w, f->id, &a->data.keys[i])) != LIB3DSC_OK)
                return st;
    } else {
        if ((st = put_elements(w, d->array, a)) != LIB3DSC_OK)
            return st;
    }
    f->written += a->count;
    if (f->written == f->expected)
        f->stage = ST_DATA_DONE;
    return LIB3DSC_OK;
}

/* The open chunk is typed only as the dialect of a list beside its mesh's
 * face array (the table does not place it in its parent). */
static int beside_dialect(const lib3dsc_writer *w)
{
    const lib3dsc_wframe_ *f = &w->stack_[w->depth_ - 1];
    return w->depth_ >= 2 && !lib3dsc_chunk_allowed_in(f->id, w->stack_[w->depth_ - 2].id);
}

lib3dsc_status lib3dsc_write_raw(lib3dsc_writer *w, const void *bytes, size_t n)
{
    lib3dsc_status st = check(w);
    const lib3dsc__layout *d;
    if (st != LIB3DSC_OK)
        return st;
    if (!bytes && n)
        return wfail(w, LIB3DSC_E_ARG, "no bytes", 0);
    if (w->depth_ == 0)
        return wfail(w, LIB3DSC_E_STATE, "no chunk is open", 0);
    d = open_layout(w);
    if (d && wtop(w)->stage == ST_FIELDS && wtop(w)->end == 0 && beside_dialect(w)) {
        /* a list beside the face array whose length was not stated: the
         * reader took it as unknown (its length did not fit the face count),
         * so it comes as bytes, and is written as bytes */
        wtop(w)->info_index = LIB3DSC_NO_INFO;
        wtop(w)->stage = ST_DATA_DONE;
        d = NULL;
    }
    if (d && d->children)
        return wfail(w, LIB3DSC_E_LAYOUT, "raw bytes in a chunk that holds sub-chunks", wtop(w)->id);
    if (d && wtop(w)->stage != ST_DATA_DONE)
        return wfail(w, LIB3DSC_E_STATE, "raw bytes before the chunk's data", wtop(w)->id);
    if ((st = reserve(w, n)) != LIB3DSC_OK)
        return st;
    return put(w, bytes, n);
}

/* Fill in the length of the chunk whose header is at start. */
static lib3dsc_status patch(lib3dsc_writer *w, uint64_t start, uint32_t length)
{
    uint64_t buffered = w->pos_ - w->fill_;
    lib3dsc_status st;
    if (start + 2u >= buffered) { /* the header is still in the buffer */
        wr32(w->buf_ + (start + 2u - buffered), length);
        return LIB3DSC_OK;
    }
    if ((st = flush(w)) != LIB3DSC_OK)
        return st;
    {
        uint8_t b[4];
        wr32(b, length);
        if (w->seek_(w->ctx_, start + 2u) != 0 || w->write_(w->ctx_, b, 4) != 0 ||
            w->seek_(w->ctx_, w->pos_) != 0)
            return wfail(w, LIB3DSC_E_IO, "seek callback failed while patching a length", 0);
    }
    return LIB3DSC_OK;
}

lib3dsc_status lib3dsc_write_end(lib3dsc_writer *w)
{
    lib3dsc_status st = check(w);
    lib3dsc_wframe_ *f;
    if (st != LIB3DSC_OK)
        return st;
    if (w->depth_ == 0)
        return wfail(w, LIB3DSC_E_STATE, "no chunk is open", 0);
    f = wtop(w);
    if (f->stage == ST_FIELDS)
        return wfail(w, LIB3DSC_E_LAYOUT, "chunk ended before its fields", f->id);
    if (f->stage == ST_ELEMENTS)
        return wfail(w, LIB3DSC_E_COUNT, "chunk ended with fewer elements than its count", f->written);
    if (f->end) {
        if (w->pos_ != f->end)
            return wfail(w, LIB3DSC_E_LENGTH, "chunk shorter than the length stated",
                         (uint32_t)(w->pos_ - f->start));
    } else {
        if (w->pos_ - f->start > MAX_CHUNK)
            return wfail(w, LIB3DSC_E_LENGTH, "chunk would exceed 4 GiB", f->id);
        if (w->plan_mode_ == LIB3DSC_PLAN_RECORD)
            w->plan_[f->plan_index] = (uint32_t)(w->pos_ - f->start);
        else if ((st = patch(w, f->start, (uint32_t)(w->pos_ - f->start))) != LIB3DSC_OK)
            return st;
    }
    if (f->id == LIB3DSC_CHUNK_N_TRI_OBJECT && f->info_index != LIB3DSC_NO_INFO)
        reset_mesh(w);
    w->depth_--;
    return w->depth_ == 0 ? flush(w) : LIB3DSC_OK;
}

lib3dsc_status lib3dsc_write_chunk(lib3dsc_writer *w, uint16_t id, const lib3dsc_value *v)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    lib3dsc_status st = check(w);
    if (st != LIB3DSC_OK)
        return st;
    if (info) {
        const lib3dsc__layout *d = &lib3dsc__layouts[info->layout];
        if (d->array || d->children || info->layout == LIB3DSC_LAYOUT_OPAQUE)
            return wfail(w, LIB3DSC_E_LAYOUT, "not a leaf chunk; use begin, value, array, end", id);
        if (d->value && !v)
            return wfail(w, LIB3DSC_E_ARG, "no value", id);
        if (!lib3dsc_chunk_allowed_in(id, w->depth_ ? wtop(w)->id : 0))
            return wfail(w, LIB3DSC_E_PARENT, "known chunk where it may not stand", id);
        if (d->value && (st = validate_fields(w, d, v)) != LIB3DSC_OK)
            return st;
    }
    if ((st = lib3dsc_write_begin(w, id, lib3dsc_chunk_size(id, v, 0))) != LIB3DSC_OK)
        return st;
    if (wtop(w)->stage == ST_FIELDS && (st = lib3dsc_write_value(w, v)) != LIB3DSC_OK)
        return st;
    return lib3dsc_write_end(w);
}

lib3dsc_status lib3dsc_write_event(lib3dsc_writer *w, const lib3dsc_event *ev, int patch)
{
    if (!ev)
        return w ? wfail(w, LIB3DSC_E_ARG, "no event", 0) : LIB3DSC_E_ARG;
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        return lib3dsc_write_begin(w, ev->chunk->id, patch ? LIB3DSC_LENGTH_PATCH : ev->chunk->length);
    case LIB3DSC_EV_VALUE: return lib3dsc_write_value(w, &ev->u.value);
    case LIB3DSC_EV_ARRAY: return lib3dsc_write_array(w, &ev->u.array);
    case LIB3DSC_EV_RAW: return lib3dsc_write_raw(w, ev->u.raw.bytes, ev->u.raw.size);
    case LIB3DSC_EV_END: return lib3dsc_write_end(w);
    default: return check(w);
    }
}
