/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The push parser: framing, payload decoding and the event stream.
 *
 * Every step function below may be called with no input; it returns 1 when
 * it made progress (consumed bytes or moved to another phase), 0 when it
 * needs more input, and a negative status on failure.  State changes happen
 * before an event is emitted, so a callback that suspends leaves the parser
 * ready to go on from the next step.
 */
#include "internal.h"

#include <float.h>

typedef char lib3dsc__float_is_ieee32[(sizeof(float) == 4 && FLT_RADIX == 2) ? 1 : -1];
typedef char lib3dsc__double_is_ieee64[(sizeof(double) == 8) ? 1 : -1];

/* PH_VALUE: the chunk's fields are decoded into event_.u.value and checked
 * against the chunk; the mesh checks and the VALUE event are next.  A
 * warning raised by the checks may suspend the parse; the value waits in
 * the event (problem() keeps it intact) and this phase goes on from there
 * when the parse does. */
enum phase { PH_HEADER = 0, PH_FIELDS, PH_ARRAY, PH_RAW, PH_SKIP, PH_DONE, PH_FINISHED, PH_PUSH, PH_VALUE };

/* note_ bits.  All but NOTE_TRAILING are cleared when a chunk begins.
 * NOTE_TRUNC is not a one-shot: it says the string being gathered lost
 * characters, and is cleared when the warning for it goes out.  The others
 * are one-shot warnings, each explained where it is tested. */
#define NOTE_TRUNC 0x01u
#define NOTE_INDEX 0x02u
#define NOTE_EXCESS 0x04u
#define NOTE_MESH 0x08u
#define NOTE_TRAILING 0x80u

#define UNKNOWN_COUNT 0xFFFFFFFFu
/* Room kept after a string for the fixed fields that may follow it. */
#define STRING_RESERVE 16u
#define NO_CHILD (-1L)

/* bytes per element in a batch */
static const uint8_t elem_out_size[] = { 0, 12, 8, 8, 2, 4, sizeof(lib3dsc_key) };

/* ---- little-endian decoding -------------------------------------------- */

static uint16_t rd16(const uint8_t *b)
{
    return (uint16_t)(b[0] | (b[1] << 8));
}

static uint32_t rd32(const uint8_t *b)
{
    return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
}

static float rdf(const uint8_t *b)
{
    uint32_t u = rd32(b);
    float f;
    LIB3DSC_MEMCPY(&f, &u, sizeof f);
    return f;
}

/* The field letters only layouts of the full profile have. */
#define FULL_FIELDS LIB3DSC__TRACKS

#if FULL_FIELDS
static double rdd(const uint8_t *b)
{
    uint64_t u = (uint64_t)rd32(b) | ((uint64_t)rd32(b + 4) << 32);
    double d;
    LIB3DSC_MEMCPY(&d, &u, sizeof d);
    return d;
}
#endif

static size_t min_size(size_t a, size_t b)
{
    return a < b ? a : b;
}

/* ---- small helpers ------------------------------------------------------ */

typedef struct cursor {
    const uint8_t *p;
    size_t n;
} cursor;

static void advance(lib3dsc_parser *ps, cursor *c, size_t k)
{
    c->p += k;
    c->n -= k;
    ps->pos_ += (uint32_t)k;
}

static lib3dsc_frame_ *top(lib3dsc_parser *ps)
{
    return &ps->stack_[ps->depth_ - 1];
}

static uint32_t room(const lib3dsc_parser *ps)
{
    return ps->stack_[ps->depth_ - 1].end - ps->pos_;
}

static unsigned layout_of(const lib3dsc_parser *ps)
{
    return ps->chunk_.info ? ps->chunk_.info->layout : LIB3DSC_LAYOUT_OPAQUE;
}

static void load_chunk(lib3dsc_parser *ps, unsigned level)
{
    const lib3dsc_frame_ *f = &ps->stack_[level];
    ps->chunk_.id = f->id;
    ps->chunk_.parent_id = level ? ps->stack_[level - 1].id : 0;
    ps->chunk_.length = f->end - f->offset;
    ps->chunk_.offset = f->offset;
    ps->chunk_.depth = level;
    ps->chunk_.info = lib3dsc__info_at(f->info_index);
}

/* Message texts are arguments of fill_error, fail, problem and bad_start;
 * without names (config.h) the macros below drop them before compiling,
 * so no text is stored and no argument passed. */
#ifdef LIB3DSC_NO_NAMES
#define MSG_PARAM
#define MSG_ARG(msg)
#define MSG_VALUE ""
#else
#define MSG_PARAM const char *msg,
#define MSG_ARG(msg) msg,
#define MSG_VALUE msg
#endif
#define fill_error(ps, e, code, msg, offset, detail, child) \
    fill_error_(ps, e, code, MSG_ARG(msg) offset, detail, child)
#define fail(ps, code, msg, offset, detail, child) fail_(ps, code, MSG_ARG(msg) offset, detail, child)
#define problem(ps, code, msg, offset, detail, child) problem_(ps, code, MSG_ARG(msg) offset, detail, child)
#define bad_start(ps, code, msg, a, detail) bad_start_(ps, code, MSG_ARG(msg) a, detail)

/* Inlined into its two callers: as a call of its own it would add a frame
 * to the deepest path (problem() failing in strict mode). */
#if defined(__GNUC__) || defined(__clang__)
#define ALWAYS_INLINE __inline__ __attribute__((always_inline))
#else
#define ALWAYS_INLINE
#endif
static ALWAYS_INLINE void fill_error_(const lib3dsc_parser *ps, lib3dsc_error *e, lib3dsc_status code,
                                      MSG_PARAM uint32_t offset, uint32_t detail, long child)
{
    unsigned i;
    e->code = code;
    e->offset = offset;
    e->detail = detail;
    e->message = MSG_VALUE;
    for (i = 0; i < ps->depth_; i++)
        e->path[i] = ps->stack_[i].id;
    e->depth = ps->depth_;
    e->chunk_id = ps->depth_ ? ps->stack_[ps->depth_ - 1].id : 0;
    e->chunk_offset = ps->depth_ ? ps->stack_[ps->depth_ - 1].offset : 0;
    if (child >= 0) {
        e->path[e->depth++] = (uint16_t)child;
        e->chunk_id = (uint16_t)child;
        e->chunk_offset = ps->pos_ - 6u;
    }
}

static int fail_(lib3dsc_parser *ps, lib3dsc_status code, MSG_PARAM uint32_t offset,
                 uint32_t detail, long child)
{
    fill_error(ps, &ps->error_, code, msg, offset, detail, child);
    ps->status_ = code;
    return code;
}

static lib3dsc_action emit(lib3dsc_parser *ps, lib3dsc_event_type type, const lib3dsc_chunk *ch)
{
    lib3dsc_action a;
    ps->event_.type = type;
    ps->event_.chunk = ch;
    a = ps->fn_(ps->user_, &ps->event_);
    if (a == LIB3DSC_SUSPEND) {
        ps->halt_ = 1;
        a = LIB3DSC_CONTINUE;
    }
    return a;
}

static int stopped(lib3dsc_parser *ps)
{
    return fail(ps, LIB3DSC_E_STOPPED, "stopped by the callback", ps->pos_, 0, NO_CHILD);
}

static void start_skip(lib3dsc_parser *ps, uint32_t end)
{
    ps->skip_end_ = end;
    ps->phase_ = PH_SKIP;
}

/* Act on what a callback returned for BEGIN, VALUE, ARRAY or RAW. */
static int after(lib3dsc_parser *ps, lib3dsc_action a)
{
    if (a == LIB3DSC_STOP)
        return stopped(ps);
    if (a == LIB3DSC_SKIP)
        start_skip(ps, top(ps)->end);
    return 1;
}

/* A condition strict mode fails on and lenient mode reports.  Returns 0 to
 * go on, or the failure.  The warning is built in the event's union, over
 * whatever an event still to come keeps there (the value of PH_VALUE); those
 * bytes are saved and put back, so a warning can be raised anywhere. */
/* A callback that stops on a warning: problem() returns this, every caller
 * passes it straight up, and feed or finish records the stop (stopped())
 * with the parser as problem() left it.  Recording it there keeps
 * problem()'s copy of the union off the stack meanwhile: it is the deepest
 * frame of the decoder. */
#define STOP_PENDING (-0x7FFF)

static int problem_(lib3dsc_parser *ps, lib3dsc_status code, MSG_PARAM uint32_t offset,
                    uint32_t detail, long child)
{
    uint8_t saved[sizeof(lib3dsc_error)];
    lib3dsc_action a;
    if (ps->flags_ & LIB3DSC_STRICT)
        return fail(ps, code, msg, offset, detail, child);
    LIB3DSC_MEMCPY(saved, &ps->event_.u, sizeof saved);
    fill_error(ps, &ps->event_.u.warning, code, msg, offset, detail, child);
    a = emit(ps, LIB3DSC_EV_WARNING, ps->depth_ ? &ps->chunk_ : NULL);
    LIB3DSC_MEMCPY(&ps->event_.u, saved, sizeof saved);
    return a == LIB3DSC_STOP ? STOP_PENDING : 0;
}

/* r, or the stop problem() left pending, recorded. */
static int settle(lib3dsc_parser *ps, int r)
{
    return r == STOP_PENDING ? stopped(ps) : r;
}

/* ---- values ------------------------------------------------------------- */

/* size_t indices and pointer steps let compilers turn these loops into
 * plain vector copies on little-endian hosts. */
static void read_floats(const uint8_t *s, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++, s += 4) {
        uint32_t u = rd32(s);
        LIB3DSC_MEMCPY(out + i, &u, sizeof u);
    }
}

/* Walks the layout's fields over the gathered bytes; the same walk in the
 * writer encodes them. */
static void decode_value(lib3dsc_parser *ps, unsigned layout, lib3dsc_value *v)
{
    const lib3dsc__layout *d = &lib3dsc__layouts[layout];
    const uint8_t *s = ps->scratch_.b;
    unsigned i;
    for (i = 0; d->fields[i]; i++) {
        uint8_t *dst = (uint8_t *)v + d->offsets[i];
        switch (d->fields[i]) {
#if FULL_FIELDS
        case 'b': *dst = *s; break;
        case 'w': { uint16_t w = rd16(s); LIB3DSC_MEMCPY(dst, &w, sizeof w); break; }
#endif
        case 'c': { uint32_t c = rd16(s); LIB3DSC_MEMCPY(dst, &c, sizeof c); break; }
#if FULL_FIELDS
        case 'd': { uint32_t u = rd32(s); LIB3DSC_MEMCPY(dst, &u, sizeof u); break; }
#endif
        case 'f': { float f = rdf(s); LIB3DSC_MEMCPY(dst, &f, sizeof f); break; }
#if FULL_FIELDS
        case 'D': { double x = rdd(s); LIB3DSC_MEMCPY(dst, &x, sizeof x); break; }
        case 'n': LIB3DSC_MEMCPY(dst, s, 12); s += 12; continue; /* with the added NUL */
#endif
        default: { /* z: the gathered copy is NUL-terminated */
            const char *str = (const char *)s;
            LIB3DSC_MEMCPY(dst, &str, sizeof str);
            while (*s)
                s++;
            s++;
            continue;
        }
        }
        s += lib3dsc__field_size(d->fields[i]);
    }
    if (layout == LIB3DSC_LAYOUT_SMOOTH_GROUP)
        v->count = 0; /* set by the caller */
}

static uint32_t batch_capacity(const lib3dsc_parser *ps, unsigned kind)
{
#if LIB3DSC__TRACKS
    if (kind == LIB3DSC__A_KEY && ps->chunk_.id == LIB3DSC_CHUNK_MORPH_TRACK_TAG)
        return 1; /* the key's name follows it in the batch buffer */
#endif
    return ps->batch_size_ / elem_out_size[kind];
}

/* What follows the data of the current chunk: its sub-chunks, or a check
 * that nothing is left over. */
static void after_data(lib3dsc_parser *ps)
{
    if (lib3dsc__layouts[layout_of(ps)].children || room(ps) == 0) {
        ps->phase_ = PH_HEADER;
    } else {
        ps->phase_ = PH_RAW;
        ps->raw_kind_ = LIB3DSC_RAW_EXCESS;
        ps->fill_ = 0;
    }
}

/* The number of elements an array layout's decoded value announces. */
static uint32_t announced_count(const lib3dsc_parser *ps, unsigned layout, const lib3dsc_value *v)
{
#if LIB3DSC__TRACKS
    if (layout == LIB3DSC_LAYOUT_TRACK)
        return v->track.count;
#endif
    if (layout == LIB3DSC_LAYOUT_SMOOTH_GROUP)
        return room(ps) / 4u; /* no count stored: one per face to the end */
    if (layout == LIB3DSC_LAYOUT_MAT_GROUP)
        return v->mat_group.count;
    return v->count;
}

/* A count too large for its chunk is taken from the chunk's length when
 * the length is a whole number of elements of an array that has nothing
 * after it (vertices, UVs, faces without sub-chunks: a count overwritten
 * by 0xFFFF, say).  Vertex flags are read as far as they go, an odd byte
 * left being the chunk's excess. */
static int recoverable(unsigned layout, uint32_t left)
{
    switch (layout) {
    case LIB3DSC_LAYOUT_POINT_ARRAY: return left % 12u == 0;
    case LIB3DSC_LAYOUT_TEX_VERTS: return left % 8u == 0;
    case LIB3DSC_LAYOUT_FACE_ARRAY: return left % 8u == 0;
    case LIB3DSC_LAYOUT_POINT_FLAGS: return 1;
    default: return 0;
    }
}

/* Every field is gathered: decode them once into the event's union, check
 * the count against the chunk (recovering it where it can be), and go to
 * PH_VALUE.  Runs once a chunk (the phase moves on before any warning goes
 * out). */
static int fields_done(lib3dsc_parser *ps)
{
    unsigned layout = layout_of(ps);
    const lib3dsc__layout *d = &lib3dsc__layouts[layout];
    lib3dsc_value *v = &ps->event_.u.value;
    uint32_t total, left, min_elem;
    int r;
    decode_value(ps, layout, v);
    ps->phase_ = PH_VALUE;
    if (!d->array)
        return 1;
    total = announced_count(ps, layout, v);
    if (layout == LIB3DSC_LAYOUT_SMOOTH_GROUP)
        v->count = total;
    left = room(ps);
    min_elem = lib3dsc__elem_file_size[d->array];
#if LIB3DSC__TRACKS
    if (d->array == LIB3DSC__A_KEY)
        min_elem = lib3dsc__key_file_size(ps->chunk_.id, 0) /* no spline data; a morph name's NUL */
                   + (ps->chunk_.id == LIB3DSC_CHUNK_MORPH_TRACK_TAG);
#endif
    if (total > left / min_elem) {
        if (recoverable(layout, left)) {
            /* v is kept through the warning (problem saves it) */
            v->count = left / min_elem;
            r = problem(ps, LIB3DSC_E_COUNT,
                        ps->flags_ & LIB3DSC_STRICT ? "element count does not fit its chunk"
                        : layout == LIB3DSC_LAYOUT_POINT_FLAGS
                            ? "element count does not fit its chunk; the vertex flags there read"
                            : "element count does not fit its chunk; recovered from its length",
                        ps->pos_, total, NO_CHILD);
            return r < 0 ? r : 1; /* the mesh checks follow in step_value */
        }
        r = problem(ps, LIB3DSC_E_COUNT, "element count does not fit its chunk", ps->pos_, total, NO_CHILD);
        if (r < 0)
            return r;
        start_skip(ps, top(ps)->end);
        return 1;
    }
    return 1;
}

/* The array's count against the open mesh, once a chunk (NOTE_MESH; a
 * suspension on the warning comes back to PH_VALUE past it). */
static int check_mesh_counts(lib3dsc_parser *ps, unsigned layout, uint32_t total)
{
    if (ps->note_ & NOTE_MESH)
        return 0;
    ps->note_ |= NOTE_MESH;
    if (layout == LIB3DSC_LAYOUT_SMOOTH_GROUP && ps->mesh_faces_ != UNKNOWN_COUNT && total != ps->mesh_faces_)
        return problem(ps, LIB3DSC_E_COUNT, "smoothing groups do not match the face count", ps->pos_, total,
                       NO_CHILD);
    if (layout == LIB3DSC_LAYOUT_POINT_ARRAY && ps->faces_bound_ > total)
        return problem(ps, LIB3DSC_E_INDEX, "faces before this point array use vertices beyond its count",
                       ps->pos_, ps->faces_bound_ - 1u, NO_CHILD);
    return 0;
}

/* PH_VALUE: check the count against the mesh, set up what follows the
 * fields, then emit the value. */
static int step_value(lib3dsc_parser *ps)
{
    unsigned layout = layout_of(ps);
    const lib3dsc__layout *d = &lib3dsc__layouts[layout];
    const lib3dsc_value *v = &ps->event_.u.value;
    if (d->array) {
        uint32_t total = announced_count(ps, layout, v); /* no byte read since fields_done */
        int r = check_mesh_counts(ps, layout, total);
        if (r < 0)
            return r;
        if (ps->halt_)
            return 1; /* back here after the suspension */
        if (layout == LIB3DSC_LAYOUT_POINT_ARRAY) {
            ps->mesh_vertices_ = total;
        } else if (layout == LIB3DSC_LAYOUT_FACE_ARRAY) {
            ps->mesh_faces_ = total;
        }
        ps->total_ = total;
        ps->index_ = 0;
        ps->batch_fill_ = 0;
        ps->batch_max_ = 0;
        ps->elem_fill_ = 0;
        ps->key_stage_ = 0;
        ps->fill_ = 0;
        ps->array_start_ = ps->pos_;
        ps->phase_ = PH_ARRAY;
    } else {
        after_data(ps);
    }
    if (!d->value)
        return 1;
    return after(ps, emit(ps, LIB3DSC_EV_VALUE, &ps->chunk_));
}

/* ---- phases ------------------------------------------------------------- */

static int close_top(lib3dsc_parser *ps)
{
    lib3dsc_action a;
    load_chunk(ps, ps->depth_ - 1u);
    ps->depth_--;
    if (ps->depth_ == ps->base_depth_)
        ps->phase_ = PH_DONE; /* the root, or the chunk a parse started at */
    a = emit(ps, LIB3DSC_EV_END, &ps->chunk_);
    if (ps->depth_)
        load_chunk(ps, ps->depth_ - 1u);
    if (a == LIB3DSC_STOP)
        return stopped(ps);
    return 1;
}

static int push(lib3dsc_parser *ps, uint16_t id, uint32_t offset, uint32_t length, uint16_t index)
{
    lib3dsc_frame_ *f = &ps->stack_[ps->depth_];
    const lib3dsc_chunk_info *info;
    f->offset = offset;
    f->end = offset + length;
    f->id = id;
    f->info_index = index;
    ps->depth_++;
    load_chunk(ps, ps->depth_ - 1u);
    info = ps->chunk_.info;
    ps->note_ &= NOTE_TRAILING;
    ps->fill_ = 0;
    ps->field_ = 0;
    ps->field_start_ = 0;
    ps->index_ = 0;
    if (!info) {
        ps->phase_ = PH_RAW;
        ps->raw_kind_ = LIB3DSC_RAW_UNKNOWN;
    } else if (info->layout == LIB3DSC_LAYOUT_OPAQUE) {
        ps->phase_ = PH_RAW;
        ps->raw_kind_ = LIB3DSC_RAW_OPAQUE;
    } else if (info->layout == LIB3DSC_LAYOUT_CONTAINER) {
        ps->phase_ = PH_HEADER;
    } else {
        ps->phase_ = PH_FIELDS;
    }
    if (id == LIB3DSC_CHUNK_N_TRI_OBJECT && info) {
        ps->mesh_vertices_ = UNKNOWN_COUNT;
        ps->mesh_faces_ = UNKNOWN_COUNT;
        ps->faces_bound_ = 0;
    }
    return after(ps, emit(ps, LIB3DSC_EV_BEGIN, &ps->chunk_));
}

/* A misplaced chunk that is the exporter dialect of a list beside its
 * mesh's face array (see lib3dsc__beside_faces); the parent is open. */
static int beside_faces(const lib3dsc_parser *ps, uint16_t id, uint32_t length)
{
    return lib3dsc__beside_faces(id, ps->stack_[ps->depth_ - 1].id, ps->mesh_faces_, length);
}

/* The open chunk is a mesh about to close that had faces and no point
 * array: no vertex they index exists (known only at the mesh's end, whether
 * it ends in the input or lenient finish closes it).  Returns 1 after the
 * warning, 0 when there is nothing to report, or a failure.  The bound is
 * cleared first, so a suspension on the warning closes the mesh when the
 * parse goes on. */
static int report_faces_without_vertices(lib3dsc_parser *ps)
{
    const lib3dsc_frame_ *mesh = top(ps);
    uint32_t bound = ps->faces_bound_;
    int r;
    if (mesh->id != LIB3DSC_CHUNK_N_TRI_OBJECT || ps->mesh_vertices_ != UNKNOWN_COUNT || bound == 0 ||
        mesh->info_index == LIB3DSC_NO_INFO)
        return 0;
    ps->faces_bound_ = 0;
    r = problem(ps, LIB3DSC_E_INDEX, "faces in a mesh without vertices", ps->pos_, bound - 1u, NO_CHILD);
    return r < 0 ? r : 1;
}

static int step_header(lib3dsc_parser *ps, cursor *c)
{
    uint16_t id, index;
    uint32_t length, offset;
    size_t k;
    lib3dsc_frame_ *parent = ps->depth_ ? top(ps) : NULL;
    int r;
    if (parent && ps->hdr_fill_ == 0) {
        uint32_t left = room(ps);
        if (left == 0) {
            r = report_faces_without_vertices(ps);
            return r != 0 ? r : close_top(ps);
        }
        if (left < 6) {
            /* (never at a start given to lib3dsc_start_inside: it was checked) */
            r = problem(ps, LIB3DSC_E_HEADER, "no room for a chunk header before the parent's end",
                        ps->pos_, left, NO_CHILD);
            if (r < 0)
                return r;
            start_skip(ps, parent->end);
            return 1;
        }
    }
    if (c->n == 0)
        return 0;
    k = min_size(6u - ps->hdr_fill_, c->n);
    LIB3DSC_MEMCPY(ps->hdr_ + ps->hdr_fill_, c->p, k);
    advance(ps, c, k);
    ps->hdr_fill_ = (uint8_t)(ps->hdr_fill_ + k);
    if (ps->hdr_fill_ < 6)
        return 1;
    ps->hdr_fill_ = 0;
    id = rd16(ps->hdr_);
    length = rd32(ps->hdr_ + 2);
    offset = ps->pos_ - 6u;
    if (!parent) {
        if (!lib3dsc_is_root_id(id))
            return fail(ps, LIB3DSC_E_NOT_3DS, "first chunk is not a 3DS, .prj or .mli root", offset, id, id);
        if (length < 6)
            return fail(ps, LIB3DSC_E_HEADER, "chunk length under 6", offset, length, id);
        return push(ps, id, offset, length, lib3dsc__lookup_index(id));
    }
    if (length < 6 || length - 6u > parent->end - ps->pos_) {
        int short_len = length < 6;
        if (ps->depth_ == ps->base_depth_) /* a start inside: no chunk to skip to */
            return fail(ps, short_len ? LIB3DSC_E_HEADER : LIB3DSC_E_BOUNDS,
                        short_len ? "chunk length under 6 at the start given"
                                  : "chunk at the start given is longer than what is left of its parent",
                        offset, length, id);
        r = problem(ps, short_len ? LIB3DSC_E_HEADER : LIB3DSC_E_BOUNDS,
                    short_len ? "chunk length under 6" : "chunk longer than what is left of its parent",
                    offset, length, id);
        if (r < 0)
            return r;
        start_skip(ps, parent->end);
        return 1;
    }
    if (ps->depth_ >= ps->max_depth_) {
        r = problem(ps, LIB3DSC_E_DEPTH, "chunks nested deeper than the limit", offset, ps->depth_, id);
        if (r < 0)
            return r;
        start_skip(ps, offset + length);
        return 1;
    }
    index = lib3dsc__lookup_index(id);
    if (index != LIB3DSC_NO_INFO && !lib3dsc__parent_ok(lib3dsc__info_at(index)->parents, parent->id)) {
        /* the chunk is pushed by the next step, so that a callback that
         * suspends on the warning sees nothing more in this feed */
        ps->phase_ = PH_PUSH;
        r = problem(ps, LIB3DSC_E_PARENT,
                    beside_faces(ps, id, length)
                        ? "face list beside its mesh's face array (exporter dialect); read as the mesh's own"
                        : "known chunk where it may not stand; kept as unknown",
                    offset, parent->id, id);
        return r < 0 ? r : 1;
    }
    return push(ps, id, offset, length, index);
}

/* Push the chunk whose header is still in hdr_: typed when it is a face
 * list beside its face array, else as unknown.  Nothing has been read since
 * step_header, so beside_faces answers as it did there. */
static int step_push(lib3dsc_parser *ps)
{
    uint16_t id = rd16(ps->hdr_);
    uint32_t length = rd32(ps->hdr_ + 2);
    return push(ps, id, ps->pos_ - 6u, length,
                beside_faces(ps, id, length) ? lib3dsc__lookup_index(id) : LIB3DSC_NO_INFO);
}

/* Gathers a NUL-terminated string into buf from the next input bytes (at
 * most left of them): keeps up to cap characters, notes the rest as cut
 * (NOTE_TRUNC), and NUL-terminates buf at fill_ once the string's NUL is
 * read.  Returns 1 when it was, 0 when the string goes on.  Needs c->n > 0
 * and left > 0. */
static int gather_string(lib3dsc_parser *ps, cursor *c, uint8_t *buf, size_t cap, uint32_t left)
{
    size_t lim = min_size(c->n, left), i = 0, keep;
    while (i < lim && c->p[i] != 0)
        i++;
    keep = ps->fill_ < cap ? min_size(i, cap - ps->fill_) : 0;
    if (keep < i)
        ps->note_ |= NOTE_TRUNC;
    LIB3DSC_MEMCPY(buf + ps->fill_, c->p, keep);
    ps->fill_ += (uint32_t)keep;
    if (i == lim) {
        advance(ps, c, i);
        return 0;
    }
    buf[ps->fill_] = 0;
    advance(ps, c, i + 1);
    return 1;
}

/* The warning for a gathered string that was cut, once its caller has moved
 * on past it (so a suspension here resumes after the string). */
static int warn_if_cut(lib3dsc_parser *ps)
{
    if (!(ps->note_ & NOTE_TRUNC))
        return 0;
    ps->note_ &= (uint8_t)~NOTE_TRUNC;
    return problem(ps, LIB3DSC_E_STRING, "string longer than the parser's buffer; cut", ps->pos_ - 1u, 0,
                   NO_CHILD);
}

static int step_fields(lib3dsc_parser *ps, cursor *c)
{
    const char f = lib3dsc__layouts[layout_of(ps)].fields[ps->field_];
    uint32_t left;
    size_t k;
    int r;
    if (f == 0)
        return fields_done(ps);
    left = room(ps);
    if (left == 0) {
        r = f == 'z'
            ? problem(ps, LIB3DSC_E_STRING, "string not terminated inside its chunk", ps->pos_, 0, NO_CHILD)
            : problem(ps, LIB3DSC_E_LAYOUT, "chunk shorter than its layout", ps->pos_, ps->chunk_.length, NO_CHILD);
        if (r < 0)
            return r;
        ps->phase_ = PH_HEADER; /* the chunk ends with no value */
        return 1;
    }
    if (c->n == 0)
        return 0;
    if (f == 'z') {
        if (!gather_string(ps, c, ps->scratch_.b, LIB3DSC_SCRATCH_SIZE - STRING_RESERVE - 1u, left))
            return 1;
        ps->fill_++; /* the NUL stays in the gathered fields */
        ps->field_++;
        ps->field_start_ = ps->fill_;
        r = warn_if_cut(ps);
        return r < 0 ? r : 1;
    }
    {
        unsigned size = lib3dsc__field_size(f);
        k = min_size(min_size(size - (ps->fill_ - ps->field_start_), c->n), left);
        LIB3DSC_MEMCPY(ps->scratch_.b + ps->fill_, c->p, k);
        ps->fill_ += (uint32_t)k;
        advance(ps, c, k);
        if (ps->fill_ - ps->field_start_ == size) {
#if FULL_FIELDS
            if (f == 'n')
                ps->scratch_.b[ps->fill_++] = 0;
#endif
            ps->field_++;
            ps->field_start_ = ps->fill_;
        }
    }
    return 1;
}

/* Decodes n elements; for faces and u16 lists returns the largest index
 * seen, so the range check needs no second pass. */
static unsigned decode_elems(unsigned kind, const uint8_t *src, uint32_t n, uint8_t *dst)
{
    size_t i;
    unsigned max = 0;
    switch (kind) {
    case LIB3DSC__A_POINT:
        read_floats(src, (float *)(void *)dst, 3u * (size_t)n);
        break;
    case LIB3DSC__A_UV:
        read_floats(src, (float *)(void *)dst, 2u * (size_t)n);
        break;
    case LIB3DSC__A_FACE: {
        uint16_t *o = (uint16_t *)(void *)dst;
        for (i = 0; i < n; i++, src += 8, o += 4) {
            uint16_t a = rd16(src), b = rd16(src + 2), c = rd16(src + 4);
            unsigned m = a > b ? a : b;
            o[0] = a;
            o[1] = b;
            o[2] = c;
            o[3] = rd16(src + 6);
            m = m > c ? m : c;
            max = m > max ? m : max;
        }
        break;
    }
    case LIB3DSC__A_U16: {
        uint16_t *o = (uint16_t *)(void *)dst;
        for (i = 0; i < n; i++, src += 2) {
            uint16_t v = rd16(src);
            o[i] = v;
            max = v > max ? v : max;
        }
        break;
    }
    case LIB3DSC__A_U32: {
        uint32_t *o = (uint32_t *)(void *)dst;
        for (i = 0; i < n; i++, src += 4)
            o[i] = rd32(src);
        break;
    }
    default:
        break;
    }
    return max;
}

/* Report out-of-range indices in the batch about to go out (once a chunk).
 * The batch's largest index was kept while decoding; the offender is
 * searched only when there is one. */
static int check_indices(lib3dsc_parser *ps, uint32_t first, uint32_t n)
{
    unsigned layout = layout_of(ps);
    const uint16_t *v = (const uint16_t *)(const void *)ps->batch_;
    size_t i, count, step;
    uint32_t limit;
    /* the mesh's faces so far: check_mesh_counts checks every point array
     * that follows against them (a second one may hold fewer vertices), and
     * the mesh's end them when no point array came */
    if (layout == LIB3DSC_LAYOUT_FACE_ARRAY && ps->batch_max_ + 1u > ps->faces_bound_)
        ps->faces_bound_ = ps->batch_max_ + 1u;
    if (layout == LIB3DSC_LAYOUT_FACE_ARRAY && ps->mesh_vertices_ == UNKNOWN_COUNT)
        return 0; /* no vertex count yet */
    /* one warning a chunk; also keeps a batch held back by a suspension on
     * this warning from raising it again when flush_batch comes back */
    if (ps->note_ & NOTE_INDEX)
        return 0;
    if (layout == LIB3DSC_LAYOUT_FACE_ARRAY && ps->mesh_vertices_ != UNKNOWN_COUNT) {
        limit = ps->mesh_vertices_;
        step = 4;
    } else if (layout == LIB3DSC_LAYOUT_MAT_GROUP && ps->mesh_faces_ != UNKNOWN_COUNT) {
        limit = ps->mesh_faces_;
        step = 1;
    } else {
        return 0;
    }
    if (ps->batch_max_ < limit)
        return 0;
    count = (size_t)n * step;
    for (i = 0; i < count; i++) {
        if ((step == 1 || i % 4 != 3) && v[i] >= limit) {
            ps->note_ |= NOTE_INDEX;
            return problem(ps, LIB3DSC_E_INDEX,
                           step == 4 ? "face index beyond the vertex count"
                                     : "face-material entry beyond the face count",
                           ps->array_start_ + (uint32_t)((first + i / step) * (step == 4 ? 8u : 2u)),
                           v[i], NO_CHILD);
        }
    }
    return 0;
}

static int flush_batch(lib3dsc_parser *ps)
{
    lib3dsc_array *a = &ps->event_.u.array;
    uint32_t n = ps->batch_fill_, first = ps->index_ - n;
    int r = check_indices(ps, first, n);
    if (r < 0)
        return r;
    if (ps->halt_)
        return 1; /* come back for the batch after the suspension */
    a->first = first;
    a->count = n;
    a->total = ps->total_;
    a->data.f32 = (const float *)(const void *)ps->batch_;
    ps->batch_fill_ = 0;
    ps->batch_max_ = 0;
    if (ps->index_ == ps->total_)
        after_data(ps);
    return after(ps, emit(ps, LIB3DSC_EV_ARRAY, &ps->chunk_));
}

#if LIB3DSC__TRACKS
static void finish_key(lib3dsc_parser *ps)
{
    ps->batch_fill_++;
    ps->index_++;
    ps->elem_fill_ = 0;
    ps->key_stage_ = 0;
}

static void decode_key(lib3dsc_parser *ps, lib3dsc_key *k)
{
    const uint8_t *s = ps->elem_ + 6;
    float *tcb[5];
    unsigned i, nv = lib3dsc__track_values(ps->chunk_.id);
    tcb[0] = &k->tension; tcb[1] = &k->continuity; tcb[2] = &k->bias;
    tcb[3] = &k->ease_to; tcb[4] = &k->ease_from;
    k->frame = rd32(ps->elem_);
    k->spline_flags = rd16(ps->elem_ + 4);
    for (i = 0; i < 5; i++) {
        *tcb[i] = 0.0f;
        if (k->spline_flags & (1u << i)) {
            *tcb[i] = rdf(s);
            s += 4;
        }
    }
    for (i = 0; i < 4; i++)
        k->value[i] = i < nv ? rdf(s + 4 * i) : 0.0f;
    k->morph_name = NULL;
}

static int step_keys(lib3dsc_parser *ps, cursor *c)
{
    uint32_t left = room(ps);
    lib3dsc_key *slot = (lib3dsc_key *)(void *)(ps->batch_ + ps->batch_fill_ * sizeof(lib3dsc_key));
    size_t k;
    if (left == 0) {
        int r = problem(ps, LIB3DSC_E_COUNT, "track keys run past the end of their chunk", ps->pos_,
                        ps->total_, NO_CHILD);
        if (r < 0)
            return r;
        ps->phase_ = PH_HEADER;
        return 1;
    }
    if (c->n == 0)
        return 0;
    if (ps->key_stage_ < 2) {
        uint32_t need = ps->key_stage_ == 0 ? 6u : ps->elem_need_;
        k = min_size(min_size(need - ps->elem_fill_, c->n), left);
        LIB3DSC_MEMCPY(ps->elem_ + ps->elem_fill_, c->p, k);
        advance(ps, c, k);
        ps->elem_fill_ += (uint32_t)k;
        if (ps->elem_fill_ < need)
            return 1;
        if (ps->key_stage_ == 0) {
            ps->elem_need_ = lib3dsc__key_file_size(ps->chunk_.id, rd16(ps->elem_ + 4));
            ps->key_stage_ = 1;
            if (ps->elem_need_ > 6u)
                return 1;
        }
        decode_key(ps, slot);
        if (ps->chunk_.id == LIB3DSC_CHUNK_MORPH_TRACK_TAG) {
            ps->key_stage_ = 2;
            ps->fill_ = 0;
            return 1;
        }
        finish_key(ps);
    } else {
        /* morph target name, kept right after the key */
        uint8_t *name = ps->batch_ + sizeof(lib3dsc_key);
        int r;
        if (!gather_string(ps, c, name, LIB3DSC_MORPH_NAME_MAX, left))
            return 1;
        slot->morph_name = (const char *)name;
        finish_key(ps);
        r = warn_if_cut(ps);
        if (r < 0)
            return r;
        if (ps->halt_)
            return 1; /* the batch goes out after the suspension (step_array) */
    }
    if (ps->batch_fill_ == batch_capacity(ps, LIB3DSC__A_KEY) || ps->index_ == ps->total_)
        return flush_batch(ps);
    return 1;
}

#endif /* LIB3DSC__TRACKS */

static int step_array(lib3dsc_parser *ps, cursor *c)
{
    unsigned kind = lib3dsc__layouts[layout_of(ps)].array, m;
    uint32_t es, cap, n;
    if (ps->batch_fill_ && (ps->index_ == ps->total_ || ps->batch_fill_ == batch_capacity(ps, kind)))
        return flush_batch(ps); /* held back by a suspension */
    if (ps->index_ == ps->total_) {
        after_data(ps);
        return 1;
    }
#if LIB3DSC__TRACKS
    if (kind == LIB3DSC__A_KEY)
        return step_keys(ps, c);
#endif
    if (c->n == 0)
        return 0;
    es = lib3dsc__elem_file_size[kind];
    cap = batch_capacity(ps, kind);
    if (ps->elem_fill_ == 0 && c->n >= es) {
        n = (uint32_t)min_size(c->n / es, cap - ps->batch_fill_);
        if (n > ps->total_ - ps->index_)
            n = ps->total_ - ps->index_;
        m = decode_elems(kind, c->p, n, ps->batch_ + ps->batch_fill_ * elem_out_size[kind]);
        if (m > ps->batch_max_)
            ps->batch_max_ = m;
        advance(ps, c, (size_t)n * es);
        ps->batch_fill_ += n;
        ps->index_ += n;
    } else {
        size_t k = min_size(es - ps->elem_fill_, c->n);
        LIB3DSC_MEMCPY(ps->elem_ + ps->elem_fill_, c->p, k);
        advance(ps, c, k);
        ps->elem_fill_ += (uint32_t)k;
        if (ps->elem_fill_ < es)
            return 1;
        m = decode_elems(kind, ps->elem_, 1, ps->batch_ + ps->batch_fill_ * elem_out_size[kind]);
        if (m > ps->batch_max_)
            ps->batch_max_ = m;
        ps->elem_fill_ = 0;
        ps->batch_fill_++;
        ps->index_++;
    }
    if (ps->batch_fill_ == cap || ps->index_ == ps->total_)
        return flush_batch(ps);
    return 1;
}

static int flush_raw(lib3dsc_parser *ps)
{
    lib3dsc_raw *raw = &ps->event_.u.raw;
    raw->offset = ps->pos_ - ps->fill_;
    raw->size = ps->fill_;
    raw->bytes = ps->scratch_.b;
    raw->kind = ps->raw_kind_;
    ps->fill_ = 0;
    if (room(ps) == 0)
        ps->phase_ = PH_HEADER;
    return after(ps, emit(ps, LIB3DSC_EV_RAW, &ps->chunk_));
}

static int step_raw(lib3dsc_parser *ps, cursor *c)
{
    uint32_t left = room(ps);
    size_t k;
    /* the warning comes before the excess bytes; step_raw runs again for
     * each piece of them, and after a suspension on the warning */
    if (ps->raw_kind_ == LIB3DSC_RAW_EXCESS && !(ps->note_ & NOTE_EXCESS)) {
        int r;
        ps->note_ |= NOTE_EXCESS;
        r = problem(ps, LIB3DSC_E_LAYOUT, "chunk longer than its layout", ps->pos_, left, NO_CHILD);
        return r < 0 ? r : 1;
    }
    if (left == 0) {
        if (ps->fill_ > 0)
            return flush_raw(ps);
        ps->phase_ = PH_HEADER;
        return 1;
    }
    if (c->n == 0)
        return 0;
    k = min_size(min_size(left, c->n), LIB3DSC_SCRATCH_SIZE - ps->fill_);
    LIB3DSC_MEMCPY(ps->scratch_.b + ps->fill_, c->p, k);
    ps->fill_ += (uint32_t)k;
    advance(ps, c, k);
    if (ps->fill_ == LIB3DSC_SCRATCH_SIZE || room(ps) == 0)
        return flush_raw(ps);
    return 1;
}

static int step_skip(lib3dsc_parser *ps, cursor *c)
{
    size_t k;
    if (ps->pos_ >= ps->skip_end_) {
        ps->phase_ = PH_HEADER;
        return 1;
    }
    if (c->n == 0)
        return 0;
    k = min_size(ps->skip_end_ - ps->pos_, c->n);
    advance(ps, c, k);
    return 1;
}

static int step_done(lib3dsc_parser *ps, cursor *c)
{
    if (c->n == 0 || ps->base_depth_)
        return 0; /* a parse started inside chunks leaves what follows its chunk */
    if (ps->flags_ & LIB3DSC_STRICT)
        return fail(ps, LIB3DSC_E_TRAILING, "bytes after the root chunk", ps->pos_, 0, NO_CHILD);
    /* once a parse: step_done runs for every later feed of trailing bytes */
    if (!(ps->note_ & NOTE_TRAILING)) {
        int r;
        ps->note_ |= NOTE_TRAILING;
        r = problem(ps, LIB3DSC_E_TRAILING, "bytes after the root chunk; ignored", ps->pos_, 0, NO_CHILD);
        return r < 0 ? r : 1;
    }
    /* offsets saturate past 4 GiB of trailing bytes */
    if (c->n > 0xFFFFFFFFu - ps->pos_) {
        ps->pos_ = 0xFFFFFFFFu;
        c->p += c->n;
        c->n = 0;
    } else {
        advance(ps, c, c->n);
    }
    return 1;
}

static int step(lib3dsc_parser *ps, cursor *c)
{
    switch (ps->phase_) {
    case PH_HEADER: return step_header(ps, c);
    case PH_FIELDS: return step_fields(ps, c);
    case PH_ARRAY: return step_array(ps, c);
    case PH_RAW: return step_raw(ps, c);
    case PH_SKIP: return step_skip(ps, c);
    case PH_DONE: return step_done(ps, c);
    case PH_PUSH: return step_push(ps);
    case PH_VALUE: return step_value(ps);
    default: return fail(ps, LIB3DSC_E_STATE, "feed after finish", ps->pos_, 0, NO_CHILD);
    }
}

/* ---- public functions --------------------------------------------------- */

lib3dsc_status lib3dsc_init(lib3dsc_parser *p, const lib3dsc_options *opt, lib3dsc_event_fn fn,
                            void *user)
{
    size_t i;
    if (!p)
        return LIB3DSC_E_ARG;
    for (i = 0; i < sizeof *p; i++)
        ((unsigned char *)p)[i] = 0;
    p->fn_ = fn;
    p->user_ = user;
    p->batch_ = p->scratch_.b;
    p->batch_size_ = LIB3DSC_SCRATCH_SIZE;
    p->max_depth_ = LIB3DSC_MAX_DEPTH;
    p->mesh_vertices_ = UNKNOWN_COUNT;
    p->mesh_faces_ = UNKNOWN_COUNT;
    p->error_.message = LIB3DSC__MSG("no error");
    if (opt) {
        p->flags_ = opt->flags;
        if (opt->max_depth > LIB3DSC_MAX_DEPTH) {
            p->status_ = LIB3DSC_E_ARG;
            return LIB3DSC_E_ARG;
        }
        if (opt->max_depth)
            p->max_depth_ = opt->max_depth;
        if (opt->batch_buffer && opt->batch_buffer_size > LIB3DSC_SCRATCH_SIZE) {
            p->batch_ = (uint8_t *)opt->batch_buffer;
            p->batch_size_ = opt->batch_buffer_size > 0x7FFFFFFFu ? 0x7FFFFFFFu
                                                                  : (uint32_t)opt->batch_buffer_size;
        }
    }
    if (!fn) {
        p->status_ = LIB3DSC_E_ARG;
        return LIB3DSC_E_ARG;
    }
    return LIB3DSC_OK;
}

lib3dsc_status lib3dsc_feed(lib3dsc_parser *p, const void *data, size_t len, size_t *consumed)
{
    cursor c;
    int r = 1;
    if (consumed)
        *consumed = 0;
    if (!p)
        return LIB3DSC_E_ARG;
    if (p->status_ < 0)
        return (lib3dsc_status)p->status_;
    if (!data && len)
        return (lib3dsc_status)fail(p, LIB3DSC_E_ARG, "no data pointer for a non-empty feed", p->pos_, 0, NO_CHILD);
    if (p->phase_ == PH_FINISHED)
        return (lib3dsc_status)fail(p, LIB3DSC_E_STATE, "feed after finish", p->pos_, 0, NO_CHILD);
    c.p = (const uint8_t *)data;
    c.n = len;
    p->halt_ = 0;
    while (!p->halt_ && (r = step(p, &c)) > 0) {
    }
    if (consumed)
        *consumed = len - c.n;
    if (r < 0)
        return (lib3dsc_status)settle(p, r);
    if (p->halt_) {
        p->halt_ = 0;
        return LIB3DSC_SUSPENDED;
    }
    return p->phase_ == PH_DONE ? LIB3DSC_DONE : LIB3DSC_NEED_MORE;
}

void lib3dsc__fail_io(lib3dsc_parser *p)
{
    if (p->status_ >= 0)
        fail(p, LIB3DSC_E_IO, "read error", p->pos_, 0, NO_CHILD);
}

lib3dsc_status lib3dsc_finish(lib3dsc_parser *p)
{
    if (!p)
        return LIB3DSC_E_ARG;
    if (p->status_ < 0)
        return (lib3dsc_status)p->status_;
    if (p->phase_ == PH_FINISHED)
        return (lib3dsc_status)fail(p, LIB3DSC_E_STATE, "finish called twice", p->pos_, 0, NO_CHILD);
    {
        /* finish what needs no input (chunks ending right at the last byte,
         * held back by a suspension); suspensions are not honoured here */
        cursor none;
        int r;
        none.p = NULL;
        none.n = 0;
        do {
            p->halt_ = 0;
            r = step(p, &none);
        } while (r > 0);
        p->halt_ = 0;
        if (r < 0)
            return (lib3dsc_status)settle(p, r);
    }
    if (p->phase_ == PH_DONE) {
        p->phase_ = PH_FINISHED;
        return LIB3DSC_OK;
    }
    if (p->pos_ == 0)
        return (lib3dsc_status)fail(p, LIB3DSC_E_TRUNCATED, "empty input", 0, 0, NO_CHILD);
    if (p->depth_ == 0)
        return (lib3dsc_status)fail(p, LIB3DSC_E_TRUNCATED, "input ends inside the first chunk header",
                                    p->pos_, 0, NO_CHILD);
    if (p->depth_ == p->base_depth_)
        return (lib3dsc_status)fail(p, LIB3DSC_E_TRUNCATED, "input ends inside the header at the start given",
                                    p->pos_, 0, NO_CHILD);
    if (p->phase_ == PH_HEADER && p->hdr_fill_ == 0 && room(p) > 0) {
        /* between two chunks: lenient mode accepts a root length that
         * disagrees with the file size */
        int r = problem(p, LIB3DSC_E_TRUNCATED, "input ends before the root chunk's stated end",
                        p->pos_, top(p)->end, NO_CHILD);
        if (r < 0)
            return (lib3dsc_status)settle(p, r);
        while (p->depth_ > p->base_depth_) {
            if ((r = report_faces_without_vertices(p)) < 0 || (r = close_top(p)) < 0)
                return (lib3dsc_status)settle(p, r);
        }
        p->phase_ = PH_FINISHED;
        return LIB3DSC_OK;
    }
    return (lib3dsc_status)fail(p, LIB3DSC_E_TRUNCATED, "input ends inside a chunk", p->pos_,
                                top(p)->end, NO_CHILD);
}

/* ---- skipping by seek, starting inside chunks ---------------------------- */

uint32_t lib3dsc_skip_pending(const lib3dsc_parser *p)
{
    if (!p || p->status_ < 0 || p->phase_ != PH_SKIP || p->skip_end_ <= p->pos_)
        return 0;
    return p->skip_end_ - p->pos_;
}

lib3dsc_status lib3dsc_skip(lib3dsc_parser *p, uint32_t n)
{
    if (!p || n > lib3dsc_skip_pending(p))
        return LIB3DSC_E_ARG;
    p->pos_ += n; /* step_skip leaves PH_SKIP at the next step */
    return LIB3DSC_OK;
}

/* Fails on ancestor a (not yet pushed), naming it in the path. */
static lib3dsc_status bad_start_(lib3dsc_parser *ps, lib3dsc_status code, MSG_PARAM
                                 const lib3dsc_span *a, uint32_t detail)
{
    ps->pos_ = a->offset + 6u; /* fill_error takes the child's header from here */
    return (lib3dsc_status)fail(ps, code, msg, a->offset, detail, a->id);
}

lib3dsc_status lib3dsc_start_inside(lib3dsc_parser *p, const lib3dsc_span *ancestors, unsigned count,
                                    uint32_t offset)
{
    unsigned i;
    if (!p)
        return LIB3DSC_E_ARG;
    if (p->status_ < 0)
        return (lib3dsc_status)p->status_;
    if (p->pos_ != 0 || p->depth_ != 0 || p->phase_ != PH_HEADER || p->hdr_fill_ != 0)
        return (lib3dsc_status)fail(p, LIB3DSC_E_STATE, "start inside chunks only right after init", p->pos_,
                                    0, NO_CHILD);
    if (!ancestors || count == 0)
        return (lib3dsc_status)fail(p, LIB3DSC_E_ARG, "no ancestors given to start inside", 0, 0, NO_CHILD);
    if (count >= p->max_depth_)
        return (lib3dsc_status)fail(p, LIB3DSC_E_DEPTH, "more ancestors than the depth limit leaves room for",
                                    0, count, NO_CHILD);
    for (i = 0; i < count; i++) {
        const lib3dsc_span *a = &ancestors[i];
        uint16_t index = lib3dsc__lookup_index(a->id);
        if (i == 0 && (!lib3dsc_is_root_id(a->id) || a->offset != 0))
            return bad_start(p, LIB3DSC_E_NOT_3DS, "first ancestor is not a root chunk at offset 0", a, a->id);
        if (a->length < 6)
            return bad_start(p, LIB3DSC_E_HEADER, "ancestor length under 6", a, a->length);
        if (a->length > 0xFFFFFFFFu - a->offset ||
            (i > 0 && (a->offset < p->stack_[i - 1].offset + 6u || a->offset + a->length > p->stack_[i - 1].end)))
            return bad_start(p, LIB3DSC_E_BOUNDS, "ancestor not inside the one before it", a, a->length);
        if (!lib3dsc_start_allowed_in(a->id, i ? p->stack_[i - 1].id : 0))
            return bad_start(p, LIB3DSC_E_PARENT,
                             "ancestor the table does not place there, without sub-chunks, or a mesh or face "
                             "array (their sub-chunks are checked against counts read before them)",
                             a, i ? p->stack_[i - 1].id : 0);
        p->stack_[i].offset = a->offset;
        p->stack_[i].end = a->offset + a->length;
        p->stack_[i].id = a->id;
        p->stack_[i].info_index = index;
        p->depth_ = (uint8_t)(i + 1u);
    }
    if (offset < p->stack_[count - 1].offset + 6u || offset > p->stack_[count - 1].end ||
        p->stack_[count - 1].end - offset < 6u)
        return (lib3dsc_status)fail(p, LIB3DSC_E_BOUNDS, "start offset leaves no chunk header inside the last ancestor",
                                    offset, offset, NO_CHILD);
    p->base_depth_ = (uint8_t)count;
    p->pos_ = offset;
    load_chunk(p, count - 1u);
    return LIB3DSC_OK;
}

const lib3dsc_error *lib3dsc_last_error(const lib3dsc_parser *p)
{
    return p ? &p->error_ : NULL;
}

uint32_t lib3dsc_offset(const lib3dsc_parser *p)
{
    return p ? p->pos_ : 0;
}

void *lib3dsc_user(const lib3dsc_parser *p)
{
    return p ? p->user_ : NULL;
}
