/* SPDX-License-Identifier: BSD-3-Clause */
/* The info record: the summary, the drawn counts, the current frame and the
 * first warnings' texts (the rules are in lib3dsc.h).  Freestanding: its
 * memory comes from the caller's lib3dsc_grow_fn. */
#include "internal.h"

#define NO_NAME ((size_t)-1)

static size_t text_length(const char *s)
{
    size_t n = 0;
    while (s[n])
        n++;
    return n;
}

static int text_compare(const char *a, const char *b)
{
    while (*a && *a == *b) {
        a++;
        b++;
    }
    return (int)(unsigned char)*a - (int)(unsigned char)*b;
}

/* room for one more element of size bytes at *items; 0 if out of memory */
static int grow(lib3dsc_info *in, void **items, size_t *room, size_t count, size_t size)
{
    void *bigger;
    size_t want;
    if (count < *room)
        return 1;
    want = *room ? *room * 2 : 16;
    if (!in->grow_ || want > (size_t)-1 / size)
        return 0;
    bigger = in->grow_(in->ctx_, *items, want * size);
    if (!bigger)
        return 0;
    *items = bigger;
    *room = want;
    return 1;
}

/* s copied to the end of text_: its offset there, or NO_NAME (failed_ set) */
static size_t keep_text(lib3dsc_info *in, const char *s)
{
    size_t n = text_length(s) + 1, at = in->text_used_;
    void *text = in->text_;
    while (in->text_room_ - in->text_used_ < n) {
        if (!grow(in, &text, &in->text_room_, in->text_room_, 1)) {
            in->failed_ = 1;
            return NO_NAME;
        }
        in->text_ = (char *)text;
    }
    LIB3DSC_MEMCPY(in->text_ + at, s, n);
    in->text_used_ += n;
    return at;
}

static const char *text_at(const lib3dsc_info *in, size_t at)
{
    return in->text_ + at;
}

void lib3dsc_info_init(lib3dsc_info *in, lib3dsc_grow_fn grow_fn, void *ctx)
{
    if (!in)
        return;
    lib3dsc_summary_init(&in->summary);
    in->drawn_known = in->has_current_frame = in->current_frame_in_ticks = 0;
    in->drawn_nodes = in->drawn_vertices = in->drawn_faces = 0;
    in->current_frame = 0.0;
    in->current_frame_raw = 0;
    in->warnings_kept = 0;
    in->grow_ = grow_fn;
    in->ctx_ = ctx;
    in->failed_ = 0;
    in->text_ = NULL;
    in->text_used_ = in->text_room_ = 0;
    in->meshes_ = NULL;
    in->mesh_count_ = in->mesh_room_ = 0;
    in->nodes_ = NULL;
    in->node_count_ = in->node_room_ = 0;
    in->object_[0] = 0;
    in->in_node_ = in->in_hide_ = in->have_last_frame_ = in->has_segment_ = 0;
    in->segment_start_ = in->segment_end_ = in->last_frame_ = 0;
    in->toggles_ = 0;
}

static int is_node(uint16_t id)
{
    return id >= LIB3DSC_CHUNK_AMBIENT_NODE_TAG && id <= LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG;
}

static void begin(lib3dsc_info *in, const lib3dsc_chunk *c)
{
    void *items;
    if (is_node(c->id)) {
        lib3dsc_info_node_ *n;
        items = in->nodes_;
        if (!grow(in, &items, &in->node_room_, in->node_count_, sizeof *in->nodes_)) {
            in->failed_ = 1;
            return;
        }
        in->nodes_ = (lib3dsc_info_node_ *)items;
        n = &in->nodes_[in->node_count_++];
        n->name_ = NO_NAME;
        n->draws_ = c->id == LIB3DSC_CHUNK_OBJECT_NODE_TAG;
        n->hidden_ = 0;
        in->in_node_ = 1;
    } else if (in->in_node_ && c->id == LIB3DSC_CHUNK_HIDE_TRACK_TAG) {
        in->in_hide_ = 1;
        in->toggles_ = 0;
        in->have_last_frame_ = 0;
    } else if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
        lib3dsc_info_mesh_ *m;
        size_t name;
        items = in->meshes_;
        if (!grow(in, &items, &in->mesh_room_, in->mesh_count_, sizeof *in->meshes_)) {
            in->failed_ = 1;
            return;
        }
        in->meshes_ = (lib3dsc_info_mesh_ *)items;
        name = keep_text(in, in->object_);
        if (name == NO_NAME)
            return;
        m = &in->meshes_[in->mesh_count_++];
        m->name_ = name;
        m->vertices_ = m->faces_ = 0;
    }
}

/* The segment and the current frame: kept without memory too. */
static void keep_time(lib3dsc_info *in, const lib3dsc_chunk *c, const lib3dsc_value *v)
{
    if (c->id == LIB3DSC_CHUNK_KFSEG) {
        in->has_segment_ = 1;
        in->segment_start_ = v->kfseg.start;
        in->segment_end_ = v->kfseg.end;
    } else if (c->id == LIB3DSC_CHUNK_KFCURTIME) {
        in->has_current_frame = 1;
        in->current_frame_raw = v->u32;
    }
}

static void value(lib3dsc_info *in, const lib3dsc_chunk *c, const lib3dsc_value *v)
{
    lib3dsc_info_mesh_ *m = in->mesh_count_ ? &in->meshes_[in->mesh_count_ - 1] : NULL;
    lib3dsc_info_node_ *n = in->in_node_ ? &in->nodes_[in->node_count_ - 1] : NULL;
    size_t k;
    switch (c->id) {
    case LIB3DSC_CHUNK_POINT_ARRAY: if (m) m->vertices_ = v->count; break;
    case LIB3DSC_CHUNK_FACE_ARRAY: if (m) m->faces_ = v->count; break;
    case LIB3DSC_CHUNK_NAMED_OBJECT:
        /* as strncpy into a buffer of that size less one, ended */
        for (k = 0; k < sizeof in->object_ - 1 && v->str[k]; k++)
            in->object_[k] = v->str[k];
        in->object_[k] = 0;
        break;
    case LIB3DSC_CHUNK_NODE_HDR:
        if (n && n->name_ == NO_NAME) {
            n->name_ = keep_text(in, v->node_hdr.name);
            if (n->name_ != NO_NAME && text_compare(text_at(in, n->name_), "$$$DUMMY") == 0)
                n->draws_ = 0;
        }
        break;
    default:
        keep_time(in, c, v);
        break;
    }
}

static void keys(lib3dsc_info *in, const lib3dsc_array *a)
{
    uint32_t i;
    for (i = 0; i < a->count; i++) {
        uint32_t f = a->data.keys[i].frame;
        if (in->have_last_frame_ && f == in->last_frame_)
            continue;   /* replaces the key before it: no toggle of its own */
        in->have_last_frame_ = 1;
        in->last_frame_ = f;
        if (f <= in->segment_start_)
            in->toggles_++;
    }
}

static void keep_warning(lib3dsc_info *in, const lib3dsc_error *e)
{
    char line[256];   /* lib3dsc_format_error's longest text is under 200 bytes */
    size_t at;
    if (in->warnings_kept >= LIB3DSC_INFO_WARNINGS || in->summary.warnings != in->warnings_kept)
        return;   /* full, or a text was lost: keep the kept ones the first */
    lib3dsc_format_error(e, line, sizeof line);
    at = keep_text(in, line);
    if (at != NO_NAME)
        in->warning_at_[in->warnings_kept++] = at;
}

static void track(lib3dsc_info *in, const lib3dsc_event *ev)
{
    const lib3dsc_chunk *c = ev->chunk;
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN: begin(in, c); break;
    case LIB3DSC_EV_VALUE: value(in, c, &ev->u.value); break;
    case LIB3DSC_EV_ARRAY:
        if (in->in_hide_ && c->id == LIB3DSC_CHUNK_HIDE_TRACK_TAG)
            keys(in, &ev->u.array);
        break;
    case LIB3DSC_EV_END:
        if (in->in_hide_ && c->id == LIB3DSC_CHUNK_HIDE_TRACK_TAG) {
            in->nodes_[in->node_count_ - 1].hidden_ = (uint8_t)(in->toggles_ % 2);
            in->in_hide_ = 0;
        } else if (in->in_node_ && is_node(c->id)) {
            in->in_node_ = 0;
        }
        break;
    default:
        break;
    }
}

lib3dsc_action lib3dsc_info_event(lib3dsc_info *in, const lib3dsc_event *ev)
{
    if (ev->type == LIB3DSC_EV_WARNING)
        keep_warning(in, &ev->u.warning);
    if (!in->failed_)
        track(in, ev);
    else if (ev->type == LIB3DSC_EV_VALUE)
        keep_time(in, ev->chunk, &ev->u.value);
    return lib3dsc_summary_event(&in->summary, ev);
}

/* Meshes by name, then file order: the first of a name first. */
static int mesh_before(const lib3dsc_info *in, size_t a, size_t b)
{
    int c = text_compare(text_at(in, in->meshes_[a].name_), text_at(in, in->meshes_[b].name_));
    return c ? c < 0 : a < b;
}

/* Heapsort of mesh indices: no recursion, no memory. */
static void sift_down(const lib3dsc_info *in, size_t *v, size_t root, size_t n)
{
    for (;;) {
        size_t child = 2 * root + 1, t;
        if (child >= n)
            return;
        if (child + 1 < n && mesh_before(in, v[child], v[child + 1]))
            child++;
        if (!mesh_before(in, v[root], v[child]))
            return;
        t = v[root];
        v[root] = v[child];
        v[child] = t;
        root = child;
    }
}

static void sort_meshes(const lib3dsc_info *in, size_t *v, size_t n)
{
    size_t i;
    for (i = n / 2; i-- > 0;)
        sift_down(in, v, i, n);
    while (n > 1) {
        size_t t = v[0];
        v[0] = v[--n];
        v[n] = t;
        sift_down(in, v, 0, n);
    }
}

/* The first mesh named name in sorted (of n), or n. */
static size_t find_mesh(const lib3dsc_info *in, const size_t *sorted, size_t n, const char *name)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (text_compare(text_at(in, in->meshes_[sorted[mid]].name_), name) < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < n && text_compare(text_at(in, in->meshes_[sorted[lo]].name_), name) == 0 ? sorted[lo] : n;
}

/* The drawn counts; sorted has room for an index per mesh, named a flag
 * per mesh (set: an object node names it). */
static void count_drawn(lib3dsc_info *in, size_t *sorted, uint8_t *named)
{
    size_t i, n = in->mesh_count_;
    for (i = 0; i < n; i++) {
        sorted[i] = i;
        named[i] = 0;
    }
    sort_meshes(in, sorted, n);
    for (i = 0; i < in->node_count_; i++) {
        const lib3dsc_info_node_ *node = &in->nodes_[i];
        size_t m;
        if (!node->draws_ || node->name_ == NO_NAME)
            continue;
        m = find_mesh(in, sorted, n, text_at(in, node->name_));
        if (m == n)
            continue;
        named[m] = 1;
        if (node->hidden_)
            continue;
        in->drawn_nodes++;
        in->drawn_vertices += in->meshes_[m].vertices_;
        in->drawn_faces += in->meshes_[m].faces_;
    }
    for (i = 0; i < n; i++)
        if (!named[i]) {
            in->drawn_vertices += in->meshes_[i].vertices_;
            in->drawn_faces += in->meshes_[i].faces_;
        }
}

void lib3dsc_info_end(lib3dsc_info *in)
{
    size_t n;
    void *scratch = NULL;
    if (!in)
        return;
    n = in->mesh_count_;
    in->drawn_known = 0;
    in->drawn_nodes = in->drawn_vertices = in->drawn_faces = 0;
    if (!in->failed_ && in->grow_ && n < (size_t)-1 / (sizeof(size_t) + 1))
        scratch = in->grow_(in->ctx_, NULL, n * (sizeof(size_t) + 1) + 1);
    if (scratch) {
        count_drawn(in, (size_t *)scratch, (uint8_t *)scratch + n * sizeof(size_t));
        in->grow_(in->ctx_, scratch, 0);
        in->drawn_known = 1;
    }
    if (in->has_current_frame) {
        uint32_t raw = in->current_frame_raw;
        in->current_frame_in_ticks = in->has_segment_ && raw > in->segment_end_ && raw % 160u == 0;
        in->current_frame = in->current_frame_in_ticks ? raw / 160.0 : (double)raw;
    }
}

const char *lib3dsc_info_warning(const lib3dsc_info *in, size_t i)
{
    return in && i < in->warnings_kept ? text_at(in, in->warning_at_[i]) : NULL;
}

const char *lib3dsc_root_name(uint16_t id)
{
    switch (id) {
    case LIB3DSC_CHUNK_M3DMAGIC: return "3ds";
    case LIB3DSC_CHUNK_CMAGIC: return "prj";
    case LIB3DSC_CHUNK_MLIBMAGIC: return "mli";
    default: return NULL;
    }
}

void lib3dsc_info_free(lib3dsc_info *in)
{
    if (!in)
        return;
    if (in->grow_) {
        if (in->text_)
            in->grow_(in->ctx_, in->text_, 0);
        if (in->meshes_)
            in->grow_(in->ctx_, in->meshes_, 0);
        if (in->nodes_)
            in->grow_(in->ctx_, in->nodes_, 0);
    }
    lib3dsc_info_init(in, in->grow_, in->ctx_);
}
