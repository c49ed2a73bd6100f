/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Repair in two passes (see lib3dsc.h): the survey notes the offsets of the
 * chunks to drop, the faces to drop per face array (with their new
 * numbers) and the face-material lists that shrink; the write pass hands
 * the events of a second parse to a writer, filtered by those notes.
 */
#include "internal.h"

#define DROPPED 0xFFFFFFFFu

/* ---- the survey's memory ----------------------------------------------- */

/* Grows the array at *items (elem bytes each) to hold need; a sticky
 * LIB3DSC_E_MEMORY when the caller's allocator refuses. */
static int reserve(lib3dsc_survey *s, void **items, size_t *cap, size_t need, size_t elem)
{
    size_t n;
    void *grown;
    if (need <= *cap)
        return 1;
    n = *cap ? *cap * 2 : 16;
    while (n < need)
        n *= 2;
    grown = s->grow_ && n <= (size_t)-1 / elem ? s->grow_(s->ctx_, *items, n * elem) : NULL;
    if (!grown) {
        s->status_ = LIB3DSC_E_MEMORY;
        return 0;
    }
    *items = grown;
    *cap = n;
    return 1;
}

static void release(lib3dsc_survey *s, void *p)
{
    if (p && s->grow_)
        s->grow_(s->ctx_, p, 0);
}

lib3dsc_status lib3dsc_survey_init(lib3dsc_survey *s, lib3dsc_grow_fn grow, void *ctx)
{
    if (!s)
        return LIB3DSC_E_ARG;
    s->warnings = s->doubles = s->dropped_chunks = s->dropped_faces = s->shortened_lists = s->moved_lists = 0;
    s->grow_ = grow;
    s->ctx_ = ctx;
    s->status_ = LIB3DSC_OK;
    s->faces_ = 0;
    s->mesh_vertices_ = DROPPED;
    s->current_ = 0;
    s->face_array_ = s->smoothed_ = s->moving_ = 0;
    s->moves_ = NULL;
    s->nmoves_ = s->capmoves_ = 0;
    s->drops_ = NULL;
    s->ndrops_ = s->capdrops_ = 0;
    s->fixes_ = NULL;
    s->nfixes_ = s->capfixes_ = 0;
    s->lists_ = NULL;
    s->nlists_ = s->caplists_ = 0;
    return LIB3DSC_OK;
}

void lib3dsc_survey_free(lib3dsc_survey *s)
{
    size_t i;
    if (!s)
        return;
    for (i = 0; i < s->nfixes_; i++)
        release(s, s->fixes_[i].renumber);
    for (i = 0; i < s->nmoves_; i++)
        release(s, s->moves_[i].masks);
    release(s, s->moves_);
    s->moves_ = NULL;
    s->nmoves_ = s->capmoves_ = 0;
    release(s, s->fixes_);
    release(s, s->drops_);
    release(s, s->lists_);
    s->fixes_ = NULL;
    s->drops_ = NULL;
    s->lists_ = NULL;
    s->nfixes_ = s->capfixes_ = s->ndrops_ = s->capdrops_ = s->nlists_ = s->caplists_ = 0;
}

/* ---- the survey pass --------------------------------------------------- */

static void add_drop(lib3dsc_survey *s, uint32_t offset)
{
    if (reserve(s, (void **)&s->drops_, &s->capdrops_, s->ndrops_ + 1, sizeof *s->drops_))
        s->drops_[s->ndrops_++] = offset;
}

/* Number faces fx->seen .. upto - 1 as kept. */
static void keep_faces(lib3dsc_face_fix_ *fx, uint32_t upto)
{
    uint32_t next = fx->seen - (fx->faces - fx->kept);
    for (; fx->seen < upto; fx->seen++)
        fx->renumber[fx->seen] = next++;
}

static lib3dsc_face_fix_ *current_fix(const lib3dsc_survey *s)
{
    return s->current_ ? &s->fixes_[s->current_ - 1] : NULL;
}

/* The first bad face of a face array opens its fix; faces before it keep
 * their numbers. */
static lib3dsc_face_fix_ *open_fix(lib3dsc_survey *s, const lib3dsc_event *ev)
{
    lib3dsc_face_fix_ *fx;
    uint32_t total = ev->u.array.total;
    if (!reserve(s, (void **)&s->fixes_, &s->capfixes_, s->nfixes_ + 1, sizeof *s->fixes_))
        return NULL;
    fx = &s->fixes_[s->nfixes_];
    fx->offset = ev->chunk->offset;
    fx->faces = fx->kept = total;
    fx->seen = 0;
    fx->renumber = s->grow_ ? (uint32_t *)s->grow_(s->ctx_, NULL, (total ? total : 1u) * sizeof(uint32_t))
                               : NULL;
    if (!fx->renumber) {
        s->status_ = LIB3DSC_E_MEMORY;
        return NULL;
    }
    s->current_ = (uint32_t)++s->nfixes_;
    return fx;
}

static void mark_bad_faces(lib3dsc_survey *s, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    uint32_t i;
    for (i = 0; i < a->count; i++) {
        const uint16_t *f = a->data.u16 + 4 * (size_t)i;
        lib3dsc_face_fix_ *fx = current_fix(s);
        uint32_t index = a->first + i;
        if (f[0] < s->mesh_vertices_ && f[1] < s->mesh_vertices_ && f[2] < s->mesh_vertices_)
            continue;
        if (!fx && (fx = open_fix(s, ev)) == NULL)
            return;
        keep_faces(fx, index);
        fx->renumber[index] = DROPPED;
        fx->seen = index + 1;
        fx->kept--;
    }
}

static int face_dropped(const lib3dsc_face_fix_ *fx, uint32_t face)
{
    return face < fx->faces && fx->renumber[face] == DROPPED;
}

/* Entries of a face-material list that point at no kept face. */
static void survey_list(lib3dsc_survey *s, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    lib3dsc_face_fix_ *fx = current_fix(s);
    uint32_t i, gone = 0;
    if (fx)
        keep_faces(fx, fx->faces);
    for (i = 0; i < a->count; i++) {
        uint16_t face = a->data.u16[i];
        gone += face >= s->faces_ || (fx && face_dropped(fx, face));
    }
    if (!gone)
        return;
    if (!s->nlists_ || s->lists_[s->nlists_ - 1].offset != ev->chunk->offset) {
        if (!reserve(s, (void **)&s->lists_, &s->caplists_, s->nlists_ + 1, sizeof *s->lists_))
            return;
        s->lists_[s->nlists_].offset = ev->chunk->offset;
        s->lists_[s->nlists_++].count = a->total;
    }
    s->lists_[s->nlists_ - 1].count -= gone;
}

/* A known chunk's fields, or its elements, did not all arrive. */
static int incomplete(const lib3dsc_survey *s, const lib3dsc_chunk *c)
{
    unsigned layout = c->info->layout;
    int has_value = layout > LIB3DSC_LAYOUT_OPAQUE;
    int arrays = layout >= LIB3DSC_LAYOUT_POINT_ARRAY;
    return (has_value && !s->open_[c->depth].got_value) ||
           (arrays && s->open_[c->depth].elements != s->open_[c->depth].total);
}

static void survey_end_of(lib3dsc_survey *s, const lib3dsc_chunk *c)
{
    if (c->info && lib3dsc_chunk_lookup(c->id)) {
        if (incomplete(s, c))
            add_drop(s, c->offset);
        else if (c->id == LIB3DSC_CHUNK_POINT_ARRAY)
            s->mesh_vertices_ = s->open_[c->depth].total;
    }
    if (c->id == LIB3DSC_CHUNK_FACE_ARRAY && current_fix(s))
        keep_faces(current_fix(s), current_fix(s)->faces);
    /* faces and no (whole) point array: no face has its vertices; the face
     * array goes, with its material and smoothing lists */
    if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT && c->info && s->face_array_ && s->faces_ &&
        s->mesh_vertices_ == DROPPED)
        add_drop(s, s->face_array_ - 1u);
}

/* A smoothing list beside the open mesh's face array (which has none of
 * its own): its masks are kept to be written inside that face array (the
 * list itself is dropped, as a misplaced chunk). */
static void open_move(lib3dsc_survey *s)
{
    lib3dsc_move_fix_ *m;
    if (!reserve(s, (void **)&s->moves_, &s->capmoves_, s->nmoves_ + 1, sizeof *s->moves_))
        return;
    m = &s->moves_[s->nmoves_++];
    m->face_array = s->face_array_ - 1u;
    m->count = m->filled = 0;
    m->masks = NULL;
    s->moving_ = (uint32_t)s->nmoves_;
    s->smoothed_ = 1;
}

static void size_move(lib3dsc_survey *s, uint32_t count)
{
    lib3dsc_move_fix_ *m = &s->moves_[s->moving_ - 1];
    m->masks = s->grow_ ? (uint32_t *)s->grow_(s->ctx_, NULL, (count ? count : 1u) * sizeof(uint32_t)) : NULL;
    if (!m->masks) {
        s->status_ = LIB3DSC_E_MEMORY;
        return;
    }
    m->count = count;
}

static void fill_move(lib3dsc_survey *s, const lib3dsc_array *a)
{
    lib3dsc_move_fix_ *m = &s->moves_[s->moving_ - 1];
    uint32_t i;
    for (i = 0; i < a->count && m->masks && a->first + i < m->count; i++)
        m->masks[a->first + i] = a->data.u32[i];
    if (m->masks && a->first + i > m->filled)
        m->filled = a->first + i;
}

static uint32_t stated_total(const lib3dsc_chunk *c, const lib3dsc_value *v)
{
    if (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
        return v->mat_group.count;
    return c->info->layout == LIB3DSC_LAYOUT_TRACK ? v->track.count : v->count;
}

lib3dsc_action lib3dsc_survey_event(lib3dsc_survey *s, const lib3dsc_event *ev)
{
    const lib3dsc_chunk *c;
    if (s->status_ < 0)
        return LIB3DSC_STOP;
    c = ev->chunk;
    switch (ev->type) {
    case LIB3DSC_EV_WARNING:
        s->warnings++;
        if (ev->u.warning.code == LIB3DSC_E_PARENT)
            add_drop(s, ev->u.warning.chunk_offset);
        break;
    case LIB3DSC_EV_BEGIN:
        s->doubles += c->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE && c->info;
        s->open_[c->depth].got_value = 0;
        s->open_[c->depth].elements = s->open_[c->depth].total = 0;
        if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
            s->mesh_vertices_ = DROPPED;
            s->face_array_ = s->smoothed_ = 0;
        } else if (c->id == LIB3DSC_CHUNK_SMOOTH_GROUP && c->info) {
            if (c->parent_id == LIB3DSC_CHUNK_FACE_ARRAY)
                s->smoothed_ = 1;
            else if (s->face_array_ && !s->smoothed_)
                open_move(s);
        } else if (c->id == LIB3DSC_CHUNK_FACE_ARRAY) {
            s->current_ = 0;
            if (c->info)
                s->face_array_ = c->offset + 1u;
        }
        break;
    case LIB3DSC_EV_VALUE:
        s->open_[c->depth].got_value = 1;
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            s->faces_ = ev->u.value.count;
        s->open_[c->depth].total = stated_total(c, &ev->u.value);
        if (s->moving_ && c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
            size_move(s, ev->u.value.count);
        break;
    case LIB3DSC_EV_ARRAY:
        s->open_[c->depth].elements += ev->u.array.count;
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            mark_bad_faces(s, ev);
        else if (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
            survey_list(s, ev);
        else if (s->moving_ && c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
            fill_move(s, &ev->u.array);
        break;
    case LIB3DSC_EV_END:
        if (c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
            s->moving_ = 0;
        survey_end_of(s, c);
        break;
    default:
        break;
    }
    return s->status_ < 0 ? LIB3DSC_STOP : LIB3DSC_CONTINUE;
}

/* Heapsort: no recursion, no memory. */
static void sift_down(uint32_t *v, size_t root, size_t n)
{
    for (;;) {
        size_t child = 2 * root + 1;
        uint32_t t;
        if (child >= n)
            return;
        if (child + 1 < n && v[child + 1] > v[child])
            child++;
        if (v[root] >= v[child])
            return;
        t = v[root];
        v[root] = v[child];
        v[child] = t;
        root = child;
    }
}

static void sort_offsets(uint32_t *v, size_t n)
{
    size_t i;
    for (i = n / 2; i-- > 0;)
        sift_down(v, i, n);
    while (n > 1) {
        uint32_t t = v[0];
        v[0] = v[--n];
        v[n] = t;
        sift_down(v, 0, n);
    }
}

lib3dsc_status lib3dsc_survey_end(lib3dsc_survey *s)
{
    size_t i;
    if (!s)
        return LIB3DSC_E_ARG;
    if (s->status_ < 0)
        return (lib3dsc_status)s->status_;
    sort_offsets(s->drops_, s->ndrops_);
    s->dropped_chunks = s->ndrops_;
    s->dropped_faces = 0;
    for (i = 0; i < s->nfixes_; i++)
        s->dropped_faces += s->fixes_[i].faces - s->fixes_[i].kept;
    s->shortened_lists = s->nlists_;
    s->moved_lists = s->nmoves_;
    return LIB3DSC_OK;
}

static int is_dropped(const lib3dsc_survey *s, uint32_t offset)
{
    size_t lo = 0, hi = s->ndrops_;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->drops_[mid] < offset)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < s->ndrops_ && s->drops_[lo] == offset;
}

static const lib3dsc_face_fix_ *find_fix(const lib3dsc_survey *s, uint32_t offset)
{
    size_t i;
    for (i = 0; i < s->nfixes_; i++)
        if (s->fixes_[i].offset == offset)
            return &s->fixes_[i];
    return NULL;
}

/* Surviving entries of a face-material list. */
static uint32_t list_count(const lib3dsc_survey *s, uint32_t offset, uint32_t stored)
{
    size_t i;
    for (i = 0; i < s->nlists_; i++)
        if (s->lists_[i].offset == offset)
            return s->lists_[i].count;
    return stored;
}

/* ---- the write pass ---------------------------------------------------- */

int lib3dsc_repair_patches(const lib3dsc_survey *s, unsigned flags)
{
    return (flags & LIB3DSC_REPAIR_PATCH) || s->warnings || s->doubles;
}

lib3dsc_status lib3dsc_repair_init(lib3dsc_repairer *r, lib3dsc_writer *w, const lib3dsc_survey *s,
                                   unsigned flags)
{
    if (!r || !w || !s || s->status_ < 0)
        return LIB3DSC_E_ARG;
    r->writer_ = w;
    r->survey_ = s;
    r->repair_ = s->warnings != 0;
    r->patch_ = (uint32_t)lib3dsc_repair_patches(s, flags);
    r->skip_depth_ = 0;
    r->faces_kept_ = 0;
    r->written_ = 0;
    r->fix_ = NULL;
    return LIB3DSC_OK;
}

/* Write n words of data as elements of per words each. */
static lib3dsc_status put_words(lib3dsc_repairer *r, const uint16_t *data, uint32_t n, uint32_t per)
{
    lib3dsc_array a;
    lib3dsc_status st;
    a.first = r->written_;
    a.count = n / per;
    a.total = 0;
    a.data.u16 = data;
    st = lib3dsc_write_array(r->writer_, &a);
    r->written_ += a.count;
    return st;
}

/* Faces, face-material numbers and smoothing masks of a repaired mesh. */
static lib3dsc_status write_filtered(lib3dsc_repairer *r, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    const lib3dsc_face_fix_ *fx = r->fix_;
    uint16_t *buf = r->buf_.u16;
    uint32_t i, n = 0;
    lib3dsc_status st = LIB3DSC_OK;
    uint16_t id = ev->chunk->id;
    uint32_t per = id == LIB3DSC_CHUNK_FACE_ARRAY ? 4u : id == LIB3DSC_CHUNK_SMOOTH_GROUP ? 2u : 1u;
    for (i = 0; i < a->count && st == LIB3DSC_OK; i++) {
        uint32_t index = a->first + i;
        if (id == LIB3DSC_CHUNK_FACE_ARRAY) {
            if (fx && face_dropped(fx, index))
                continue;
            LIB3DSC_MEMCPY(buf + n, a->data.u16 + 4 * (size_t)i, 4 * sizeof(uint16_t));
            n += 4;
        } else if (id == LIB3DSC_CHUNK_MSH_MAT_GROUP) {
            uint32_t face = a->data.u16[i];
            if (face >= (fx ? fx->faces : r->faces_kept_) || (fx && face_dropped(fx, face)))
                continue;
            buf[n++] = (uint16_t)(fx ? fx->renumber[face] : face);
        } else { /* smoothing: one mask per kept face */
            uint32_t mask = a->data.u32[i];
            if ((fx && (index >= fx->faces || face_dropped(fx, index))) ||
                r->written_ + n / 2 >= r->faces_kept_)
                continue;
            LIB3DSC_MEMCPY(buf + n, &mask, sizeof mask);
            n += 2;
        }
        if (n + 4 > LIB3DSC_REPAIR_BUFFER) {
            st = put_words(r, buf, n, per);
            n = 0;
        }
    }
    if (st == LIB3DSC_OK && n)
        st = put_words(r, buf, n, per);
    return st;
}

/* A short smoothing list gets "no group" for the faces it lacks. */
static lib3dsc_status pad_smoothing(lib3dsc_repairer *r)
{
    static const uint32_t none[16] = {0};
    lib3dsc_status st = LIB3DSC_OK;
    while (st == LIB3DSC_OK && r->written_ < r->faces_kept_) {
        uint32_t n = r->faces_kept_ - r->written_;
        n = n > 16 ? 16 : n;
        st = put_words(r, (const uint16_t *)(const void *)none, 2 * n, 2);
    }
    return st;
}

/* The smoothing list moved into the face array at offset, if any: one mask
 * per kept face (short: "no group" for the rest), like the lists in place. */
static lib3dsc_status write_moved(lib3dsc_repairer *r, uint32_t offset)
{
    const lib3dsc_survey *s = r->survey_;
    lib3dsc_chunk smooth;
    lib3dsc_event ev;
    lib3dsc_value v;
    lib3dsc_status st;
    size_t i;
    for (i = 0; i < s->nmoves_ && s->moves_[i].face_array != offset; i++) {
    }
    if (i == s->nmoves_ || !s->moves_[i].masks)
        return LIB3DSC_OK;
    smooth.id = LIB3DSC_CHUNK_SMOOTH_GROUP;
    smooth.parent_id = LIB3DSC_CHUNK_FACE_ARRAY;
    smooth.offset = offset;
    smooth.length = 0;
    smooth.depth = 0;
    smooth.info = lib3dsc_chunk_lookup(LIB3DSC_CHUNK_SMOOTH_GROUP);
    ev.type = LIB3DSC_EV_ARRAY;
    ev.chunk = &smooth;
    ev.u.array.first = 0;
    ev.u.array.count = s->moves_[i].filled;
    ev.u.array.total = s->moves_[i].count;
    ev.u.array.data.u32 = s->moves_[i].masks;
    v.count = r->faces_kept_;
    r->written_ = 0;
    if ((st = lib3dsc_write_begin(r->writer_, LIB3DSC_CHUNK_SMOOTH_GROUP, LIB3DSC_LENGTH_PATCH)) != LIB3DSC_OK ||
        (st = lib3dsc_write_value(r->writer_, &v)) != LIB3DSC_OK ||
        (ev.u.array.count && (st = write_filtered(r, &ev)) != LIB3DSC_OK) ||
        (st = pad_smoothing(r)) != LIB3DSC_OK)
        return st;
    return lib3dsc_write_end(r->writer_);
}

static lib3dsc_status repair_begin(lib3dsc_repairer *r, const lib3dsc_chunk *c)
{
    if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
        r->fix_ = NULL;
        r->faces_kept_ = 0;
    } else if (c->id == LIB3DSC_CHUNK_FACE_ARRAY) {
        r->fix_ = r->repair_ ? find_fix(r->survey_, c->offset) : NULL;
    }
    r->written_ = 0;
    if (c->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE && c->info)
        return lib3dsc_write_begin(r->writer_, LIB3DSC_CHUNK_FLOAT_PERCENTAGE, LIB3DSC_LENGTH_PATCH);
    return lib3dsc_write_begin(r->writer_, c->id, r->patch_ ? LIB3DSC_LENGTH_PATCH : c->length);
}

static lib3dsc_status repair_value(lib3dsc_repairer *r, const lib3dsc_chunk *c, const lib3dsc_value *in)
{
    lib3dsc_value v = *in;
    if (c->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE)
        v.f32 = (float)in->f64;
    if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
        r->faces_kept_ = r->fix_ ? r->fix_->kept : v.count;
    if (r->repair_) {
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY || c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
            v.count = r->faces_kept_;
        else if (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
            v.mat_group.count = list_count(r->survey_, c->offset, v.mat_group.count);
    }
    return lib3dsc_write_value(r->writer_, &v);
}

static int filtered(uint16_t id)
{
    return id == LIB3DSC_CHUNK_FACE_ARRAY || id == LIB3DSC_CHUNK_MSH_MAT_GROUP ||
           id == LIB3DSC_CHUNK_SMOOTH_GROUP;
}

lib3dsc_action lib3dsc_repair_event(lib3dsc_repairer *r, const lib3dsc_event *ev)
{
    const lib3dsc_chunk *c = ev->chunk;
    lib3dsc_writer *w = r->writer_;
    lib3dsc_status st = LIB3DSC_OK;
    if (r->skip_depth_) {
        if (ev->type == LIB3DSC_EV_END && c->depth + 1u == r->skip_depth_)
            r->skip_depth_ = 0;
        return LIB3DSC_CONTINUE;
    }
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        if (r->repair_ && is_dropped(r->survey_, c->offset)) {
            r->skip_depth_ = c->depth + 1u;
            return LIB3DSC_SKIP;
        }
        st = repair_begin(r, c);
        break;
    case LIB3DSC_EV_VALUE:
        st = repair_value(r, c, &ev->u.value);
        break;
    case LIB3DSC_EV_ARRAY:
        if (r->repair_ && filtered(c->id))
            st = write_filtered(r, ev);
        else
            st = lib3dsc_write_array(w, &ev->u.array);
        break;
    case LIB3DSC_EV_RAW:
        if (!(r->repair_ && ev->u.raw.kind == LIB3DSC_RAW_EXCESS))
            st = lib3dsc_write_raw(w, ev->u.raw.bytes, ev->u.raw.size);
        break;
    case LIB3DSC_EV_END:
        if (r->repair_ && c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            st = write_moved(r, c->offset);
        if (r->repair_ && c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
            st = pad_smoothing(r);
        if (st == LIB3DSC_OK)
            st = lib3dsc_write_end(w);
        break;
    default:
        break;
    }
    return st < 0 ? LIB3DSC_STOP : LIB3DSC_CONTINUE;
}
