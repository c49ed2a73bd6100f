/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Repair in two passes (see lib3dsc.h): the survey notes the offsets of the
 * chunks to drop, the faces to drop per face array (with their new
 * numbers), the face-material lists that shrink and the lists beside their
 * face array (held, to be written into it); the write pass hands the events
 * of a second parse to a writer, filtered by those notes.
 *
 * Which faces go depends on the mesh's vertex count.  Faces that come
 * before it (no point array yet) are pending: their fix keeps each face's
 * largest index, and the face-material lists inside are held, until the
 * point array ends (or the mesh, with none: then every face goes).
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
    s->faces_bound_ = 0;
    s->current_ = s->mesh_fixes_ = 0;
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
    for (i = 0; i < s->nmoves_; i++) {
        release(s, s->moves_[i].values);
        release(s, s->moves_[i].name);
    }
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

/* The first bad face of a face array opens its fix (faces before it keep
 * their numbers), or its count does when no vertex count is known yet. */
static lib3dsc_face_fix_ *open_fix(lib3dsc_survey *s, uint32_t offset, uint32_t total, uint32_t pending)
{
    lib3dsc_face_fix_ *fx;
    if (!reserve(s, (void **)&s->fixes_, &s->capfixes_, s->nfixes_ + 1, sizeof *s->fixes_))
        return NULL;
    fx = &s->fixes_[s->nfixes_];
    fx->offset = offset;
    fx->faces = fx->kept = total;
    fx->seen = 0;
    fx->pending = pending;
    fx->renumber = s->grow_ ? (uint32_t *)s->grow_(s->ctx_, NULL, (total ? total : 1u) * sizeof(uint32_t))
                               : NULL;
    if (!fx->renumber) {
        s->status_ = LIB3DSC_E_MEMORY;
        return NULL;
    }
    s->current_ = (uint32_t)++s->nfixes_;
    return fx;
}

static uint32_t largest_index(const uint16_t *f)
{
    uint32_t m = f[0] > f[1] ? f[0] : f[1];
    return m > f[2] ? m : f[2];
}

static void keep_bound(lib3dsc_survey *s, uint32_t largest)
{
    if (largest + 1u > s->faces_bound_)
        s->faces_bound_ = largest + 1u;
}

static void mark_bad_faces(lib3dsc_survey *s, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    uint32_t i;
    for (i = 0; i < a->count; i++) {
        const uint16_t *f = a->data.u16 + 4 * (size_t)i;
        lib3dsc_face_fix_ *fx = current_fix(s);
        uint32_t index = a->first + i;
        if (fx && fx->pending) {
            if (index < fx->faces) {
                fx->renumber[index] = largest_index(f);
                fx->seen = index + 1;
            }
            continue;
        }
        if (largest_index(f) < s->mesh_vertices_) {
            keep_bound(s, largest_index(f));
            continue;
        }
        if (!fx && (fx = open_fix(s, ev->chunk->offset, a->total, 0)) == NULL)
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

/* Whether a face-material entry points at a kept face of a face array of
 * faces faces, with fix fx (or none). */
static int entry_kept(const lib3dsc_face_fix_ *fx, uint32_t faces, uint32_t face)
{
    return face < faces && !(fx && face_dropped(fx, face));
}

/* The face-material list at offset (of total entries) loses gone of them. */
static void shorten_list(lib3dsc_survey *s, uint32_t offset, uint32_t total, uint32_t gone)
{
    if (!gone)
        return;
    if (!s->nlists_ || s->lists_[s->nlists_ - 1].offset != offset) {
        if (!reserve(s, (void **)&s->lists_, &s->caplists_, s->nlists_ + 1, sizeof *s->lists_))
            return;
        s->lists_[s->nlists_].offset = offset;
        s->lists_[s->nlists_++].count = total;
    }
    s->lists_[s->nlists_ - 1].count -= gone;
}

/* Entries of a face-material list that point at no kept face. */
static void survey_list(lib3dsc_survey *s, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    lib3dsc_face_fix_ *fx = current_fix(s);
    uint32_t i, gone = 0;
    if (fx)
        keep_faces(fx, fx->faces);
    for (i = 0; i < a->count; i++)
        gone += !entry_kept(fx, s->faces_, a->data.u16[i]);
    shorten_list(s, ev->chunk->offset, a->total, gone);
}

/* The vertex count of the open mesh is known (vertices, or DROPPED for
 * none: every face goes, its face arrays whole): the pending faces of its
 * fixes are numbered, and the face-material lists held for them counted. */
static void settle_pending(lib3dsc_survey *s, uint32_t vertices)
{
    size_t i, k;
    for (i = s->mesh_fixes_; i < s->nfixes_; i++) {
        lib3dsc_face_fix_ *fx = &s->fixes_[i];
        uint32_t f, next = 0;
        if (!fx->pending)
            continue;
        for (f = 0; f < fx->faces; f++) {
            int kept = f < fx->seen && vertices != DROPPED && fx->renumber[f] < vertices;
            if (kept)
                keep_bound(s, fx->renumber[f]);
            fx->renumber[f] = kept ? next++ : DROPPED;
        }
        fx->kept = next;
        fx->seen = fx->faces;
        fx->pending = 0;
        for (k = 0; k < s->nmoves_; k++) {
            lib3dsc_move_fix_ *h = &s->moves_[k];
            const uint16_t *faces = (const uint16_t *)(const void *)h->values;
            uint32_t e, gone = h->count - h->filled;
            if (h->moved || h->face_array != fx->offset || !h->values)
                continue;
            for (e = 0; e < h->filled; e++)
                gone += !entry_kept(fx, fx->faces, faces[e]);
            if (vertices != DROPPED)
                shorten_list(s, h->list, h->count, gone);
            release(s, h->values);
            h->values = NULL;
        }
    }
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
        if (incomplete(s, c)) {
            add_drop(s, c->offset);
        } else if (c->id == LIB3DSC_CHUNK_POINT_ARRAY) {
            uint32_t vertices = s->open_[c->depth].total;
            if (s->mesh_vertices_ != DROPPED && vertices < s->faces_bound_) {
                /* a later point array too short for the faces kept by the
                 * count before it: it goes, that count stays */
                add_drop(s, c->offset);
            } else {
                s->mesh_vertices_ = vertices;
                settle_pending(s, vertices);
            }
        }
    }
    if (c->id == LIB3DSC_CHUNK_FACE_ARRAY && current_fix(s) && !current_fix(s)->pending)
        keep_faces(current_fix(s), current_fix(s)->faces);
    /* faces and no (whole) point array: no face has its vertices; each face
     * array goes, with its material and smoothing lists */
    if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT && c->info && s->mesh_vertices_ == DROPPED) {
        size_t i;
        settle_pending(s, DROPPED);
        for (i = s->mesh_fixes_; i < s->nfixes_; i++)
            add_drop(s, s->fixes_[i].offset);
    }
}

/* Holds the list whose BEGIN is c: beside the open mesh's face array
 * (moved: written inside that face array; the list itself is dropped, as a
 * misplaced chunk), or inside a pending face array. */
static void open_hold(lib3dsc_survey *s, const lib3dsc_chunk *c, int moved)
{
    lib3dsc_move_fix_ *m;
    if (!reserve(s, (void **)&s->moves_, &s->capmoves_, s->nmoves_ + 1, sizeof *s->moves_))
        return;
    m = &s->moves_[s->nmoves_++];
    m->face_array = moved ? s->face_array_ - 1u : current_fix(s)->offset;
    m->list = c->offset;
    m->id = c->id;
    m->moved = (uint32_t)moved;
    m->count = m->filled = 0;
    m->values = NULL;
    m->name = NULL;
    s->moving_ = (uint32_t)s->nmoves_;
}

static void *take_memory(lib3dsc_survey *s, size_t size)
{
    void *p = s->grow_ ? s->grow_(s->ctx_, NULL, size ? size : 1u) : NULL;
    if (!p)
        s->status_ = LIB3DSC_E_MEMORY;
    return p;
}

static void size_hold(lib3dsc_survey *s, const lib3dsc_value *v)
{
    lib3dsc_move_fix_ *m = &s->moves_[s->moving_ - 1];
    uint32_t count = m->id == LIB3DSC_CHUNK_MSH_MAT_GROUP ? v->mat_group.count : v->count;
    if (m->moved && m->id == LIB3DSC_CHUNK_MSH_MAT_GROUP) {
        size_t n = 0;
        while (v->mat_group.name[n])
            n++;
        if ((m->name = (char *)take_memory(s, n + 1)) == NULL)
            return;
        LIB3DSC_MEMCPY(m->name, v->mat_group.name, n + 1);
    }
    if ((m->values = (uint32_t *)take_memory(s, (size_t)count * sizeof(uint32_t))) != NULL)
        m->count = count;
}

static void fill_hold(lib3dsc_survey *s, const lib3dsc_array *a)
{
    lib3dsc_move_fix_ *m = &s->moves_[s->moving_ - 1];
    uint16_t *faces = (uint16_t *)(void *)m->values;
    uint32_t i;
    for (i = 0; i < a->count && m->values && a->first + i < m->count; i++) {
        if (m->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
            faces[a->first + i] = a->data.u16[i];
        else
            m->values[a->first + i] = a->data.u32[i];
    }
    if (m->values && a->first + i > m->filled)
        m->filled = a->first + i;
}

/* The BEGIN of a face list c (typed): whether the survey holds it. */
static void begin_list(lib3dsc_survey *s, const lib3dsc_chunk *c)
{
    const lib3dsc_face_fix_ *fx = current_fix(s);
    if (c->parent_id == LIB3DSC_CHUNK_FACE_ARRAY) {
        if (c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
            s->smoothed_ = 1;
        else if (fx && fx->pending)
            open_hold(s, c, 0);
    } else if (s->face_array_ && (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP || !s->smoothed_)) {
        open_hold(s, c, 1);
        if (c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
            s->smoothed_ = 1;
    }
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
        if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT && c->info) {
            s->mesh_vertices_ = DROPPED;
            s->faces_bound_ = 0;
            s->face_array_ = s->smoothed_ = 0;
            s->current_ = 0;
            s->mesh_fixes_ = (uint32_t)s->nfixes_;
        } else if ((c->id == LIB3DSC_CHUNK_SMOOTH_GROUP || c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP) && c->info) {
            begin_list(s, c);
        } else if (c->id == LIB3DSC_CHUNK_FACE_ARRAY) {
            s->current_ = 0;
            if (c->info)
                s->face_array_ = c->offset + 1u;
        }
        break;
    case LIB3DSC_EV_VALUE:
        s->open_[c->depth].got_value = 1;
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY) {
            s->faces_ = ev->u.value.count;
            if (c->info && s->faces_ && s->mesh_vertices_ == DROPPED)
                open_fix(s, c->offset, s->faces_, 1);
        }
        s->open_[c->depth].total = stated_total(c, &ev->u.value);
        if (s->moving_)
            size_hold(s, &ev->u.value);
        break;
    case LIB3DSC_EV_ARRAY:
        s->open_[c->depth].elements += ev->u.array.count;
        if (s->moving_)
            fill_hold(s, &ev->u.array);
        else if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            mark_bad_faces(s, ev);
        else if (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
            survey_list(s, ev);
        break;
    case LIB3DSC_EV_END:
        if (c->id == LIB3DSC_CHUNK_SMOOTH_GROUP || c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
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

lib3dsc_status lib3dsc_survey_end(lib3dsc_survey *s)
{
    size_t i, n;
    if (!s)
        return LIB3DSC_E_ARG;
    if (s->status_ < 0)
        return (lib3dsc_status)s->status_;
    sort_offsets(s->drops_, s->ndrops_);
    /* a chunk may be noted twice (incomplete, and a face array of a mesh
     * without vertices) */
    for (i = 0, n = 0; i < s->ndrops_; i++)
        if (n == 0 || s->drops_[n - 1] != s->drops_[i])
            s->drops_[n++] = s->drops_[i];
    s->ndrops_ = n;
    s->dropped_faces = 0;
    for (i = 0; i < s->nfixes_; i++)
        s->dropped_faces += s->fixes_[i].faces - s->fixes_[i].kept;
    s->shortened_lists = s->nlists_;
    /* a moved list leaves its place (a drop), but is not lost */
    s->moved_lists = 0;
    for (i = 0; i < s->nmoves_; i++)
        s->moved_lists += s->moves_[i].moved && is_dropped(s, s->moves_[i].list);
    s->dropped_chunks = s->ndrops_ - s->moved_lists;
    return LIB3DSC_OK;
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
            if (!entry_kept(fx, fx ? fx->faces : r->faces_kept_, face))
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

/* A held list moved into the open face array, in the form of the lists
 * in place: a face-material list keeps the entries of kept faces,
 * renumbered; a smoothing list one mask per kept face (short: "no group"
 * for the rest). */
static lib3dsc_status write_moved_list(lib3dsc_repairer *r, const lib3dsc_move_fix_ *m)
{
    lib3dsc_chunk list;
    lib3dsc_event ev;
    lib3dsc_value v;
    lib3dsc_status st;
    int materials = m->id == LIB3DSC_CHUNK_MSH_MAT_GROUP;
    const uint16_t *faces = (const uint16_t *)(const void *)m->values;
    list.id = (uint16_t)m->id;
    list.parent_id = LIB3DSC_CHUNK_FACE_ARRAY;
    list.offset = m->list;
    list.length = 0;
    list.depth = 0;
    list.info = lib3dsc_chunk_lookup(list.id);
    ev.type = LIB3DSC_EV_ARRAY;
    ev.chunk = &list;
    ev.u.array.first = 0;
    ev.u.array.count = m->filled;
    ev.u.array.total = m->count;
    if (materials)
        ev.u.array.data.u16 = faces;
    else
        ev.u.array.data.u32 = m->values;
    if (materials) {
        uint32_t e;
        v.mat_group.name = m->name;
        v.mat_group.count = 0;
        for (e = 0; e < m->filled; e++)
            v.mat_group.count += (uint32_t)entry_kept(r->fix_, r->fix_ ? r->fix_->faces : r->faces_kept_, faces[e]);
    } else {
        v.count = r->faces_kept_;
    }
    r->written_ = 0;
    if ((st = lib3dsc_write_begin(r->writer_, list.id, LIB3DSC_LENGTH_PATCH)) != LIB3DSC_OK ||
        (st = lib3dsc_write_value(r->writer_, &v)) != LIB3DSC_OK ||
        (ev.u.array.count && (st = write_filtered(r, &ev)) != LIB3DSC_OK) ||
        (!materials && (st = pad_smoothing(r)) != LIB3DSC_OK))
        return st;
    return lib3dsc_write_end(r->writer_);
}

/* The lists moved into the face array at offset, in the order they came. */
static lib3dsc_status write_moved(lib3dsc_repairer *r, uint32_t offset)
{
    const lib3dsc_survey *s = r->survey_;
    lib3dsc_status st = LIB3DSC_OK;
    size_t i;
    for (i = 0; i < s->nmoves_ && st == LIB3DSC_OK; i++) {
        const lib3dsc_move_fix_ *m = &s->moves_[i];
        if (m->moved && m->face_array == offset && m->values && (m->name || m->id == LIB3DSC_CHUNK_SMOOTH_GROUP))
            st = write_moved_list(r, m);
    }
    return st;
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
            /* its events are read and ignored, not skipped: a skipped chunk
             * that the input cuts short fails the parse, where the survey's
             * parse, which read it, closed it leniently */
            r->skip_depth_ = c->depth + 1u;
            return LIB3DSC_CONTINUE;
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
