/* SPDX-License-Identifier: BSD-3-Clause */
/* The summary record: counts, bounds and versions added up from events. */
#include "internal.h"

void lib3dsc_summary_init(lib3dsc_summary *s)
{
    unsigned k;
    if (!s)
        return;
    s->root = 0;
    s->has_version = s->has_mesh_version = s->has_frames = s->has_bbox = 0;
    s->version = s->mesh_version = 0;
    s->frames[0] = s->frames[1] = 0;
    for (k = 0; k < 6; k++)
        s->bbox[k] = 0.0f;
    s->objects = s->meshes = s->vertices = s->faces = s->texcoords = 0;
    s->materials = s->maps = s->cameras = s->lights = s->spotlights = 0;
    s->kf_nodes = s->kf_keys = s->chunks = s->unknown_chunks = s->warnings = 0;
}

/* The bounding box is the hot loop of a summary: four vertices are twelve
 * floats, kept in twelve lane-wise accumulators (lanes k, k+3, k+6, k+9
 * hold the same axis), folded into three at the end.  Every path computes
 * (v < lo ? v : lo) per lane, so they give the same result, NaNs included. */
typedef struct lanes {
    float lo[12], hi[12];
} lanes;

#if defined(__SSE__) && (defined(__GNUC__) || defined(__clang__))
/* SSE's minps and maxps compute exactly that.  The compiler builtins
 * need no intrinsics header (those pull in a hosted libc), and neither
 * GCC 12 nor clang 14 vectorise the plain loop below. */
typedef float lib3dsc__f4 __attribute__((vector_size(16)));
/* the same, at any float's address (loads and stores of unaligned data) */
typedef float lib3dsc__f4u __attribute__((vector_size(16), aligned(4), may_alias));

static void grow_lanes(lanes *l, const float *v, uint32_t groups)
{
    lib3dsc__f4u *lo = (lib3dsc__f4u *)l->lo, *hi = (lib3dsc__f4u *)l->hi;
    const lib3dsc__f4u *in = (const lib3dsc__f4u *)v;
    lib3dsc__f4 l0 = lo[0], l1 = lo[1], l2 = lo[2];
    lib3dsc__f4 h0 = hi[0], h1 = hi[1], h2 = hi[2];
    for (; groups; groups--, in += 3) {
        lib3dsc__f4 a = in[0], b = in[1], c = in[2];
        l0 = __builtin_ia32_minps(a, l0);
        h0 = __builtin_ia32_maxps(a, h0);
        l1 = __builtin_ia32_minps(b, l1);
        h1 = __builtin_ia32_maxps(b, h1);
        l2 = __builtin_ia32_minps(c, l2);
        h2 = __builtin_ia32_maxps(c, h2);
    }
    lo[0] = l0, lo[1] = l1, lo[2] = l2;
    hi[0] = h0, hi[1] = h1, hi[2] = h2;
}
#else
static void grow_lanes(lanes *l, const float *v, uint32_t groups)
{
    uint32_t k;
    for (; groups; groups--, v += 12) {
        for (k = 0; k < 12; k++) {
            l->lo[k] = v[k] < l->lo[k] ? v[k] : l->lo[k];
            l->hi[k] = v[k] > l->hi[k] ? v[k] : l->hi[k];
        }
    }
}
#endif

/* Grows box (min xyz, max xyz) over n vertices. */
static void grow_box(float *box, const float *v, uint32_t n)
{
    lanes l;
    uint32_t i, k;
    for (k = 0; k < 12; k++) {
        l.lo[k] = box[k % 3];
        l.hi[k] = box[3 + k % 3];
    }
    grow_lanes(&l, v, n / 4);
    v += 12 * (size_t)(n / 4);
    for (i = n / 4 * 4; i < n; i++, v += 3) {
        for (k = 0; k < 3; k++) {
            l.lo[k] = v[k] < l.lo[k] ? v[k] : l.lo[k];
            l.hi[k] = v[k] > l.hi[k] ? v[k] : l.hi[k];
        }
    }
    for (k = 0; k < 3; k++) {
        float lo = l.lo[k], hi = l.hi[k];
        uint32_t j;
        for (j = k + 3; j < 12; j += 3) {
            lo = l.lo[j] < lo ? l.lo[j] : lo;
            hi = l.hi[j] > hi ? l.hi[j] : hi;
        }
        box[k] = lo;
        box[3 + k] = hi;
    }
}

static void count_begin(lib3dsc_summary *s, const lib3dsc_chunk *c)
{
    switch (c->id) {
    case LIB3DSC_CHUNK_NAMED_OBJECT: s->objects++; break;
    case LIB3DSC_CHUNK_N_TRI_OBJECT: s->meshes++; break;
    case LIB3DSC_CHUNK_MAT_ENTRY: s->materials++; break;
    case LIB3DSC_CHUNK_N_CAMERA: s->cameras++; break;
    case LIB3DSC_CHUNK_N_DIRECT_LIGHT: s->lights++; break;
    case LIB3DSC_CHUNK_DL_SPOTLIGHT: s->spotlights++; break;
    default:
        if (c->id >= LIB3DSC_CHUNK_AMBIENT_NODE_TAG && c->id <= LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG)
            s->kf_nodes++;
        else if (lib3dsc_map_kind(c->id))
            s->maps++;
        break;
    }
}

static void count_value(lib3dsc_summary *s, const lib3dsc_chunk *c, const lib3dsc_value *v)
{
    switch (c->id) {
    case LIB3DSC_CHUNK_M3D_VERSION: s->has_version = 1; s->version = v->u32; break;
    case LIB3DSC_CHUNK_MESH_VERSION: s->has_mesh_version = 1; s->mesh_version = v->u32; break;
    case LIB3DSC_CHUNK_POINT_ARRAY: s->vertices += v->count; break;
    case LIB3DSC_CHUNK_FACE_ARRAY: s->faces += v->count; break;
    case LIB3DSC_CHUNK_TEX_VERTS: s->texcoords += v->count; break;
    case LIB3DSC_CHUNK_KFSEG:
        s->has_frames = 1;
        s->frames[0] = v->kfseg.start;
        s->frames[1] = v->kfseg.end;
        break;
    default:
        if (c->info->layout == LIB3DSC_LAYOUT_TRACK)
            s->kf_keys += v->track.count;
        break;
    }
}

static void count_vertices(lib3dsc_summary *s, const lib3dsc_array *a)
{
    const float *v = a->data.f32;
    float *b = s->bbox;
    if (a->count && !s->has_bbox) {
        b[0] = b[3] = v[0];
        b[1] = b[4] = v[1];
        b[2] = b[5] = v[2];
        s->has_bbox = 1;
    }
    grow_box(b, v, a->count);
}

lib3dsc_action lib3dsc_summary_event(lib3dsc_summary *s, const lib3dsc_event *ev)
{
    const lib3dsc_chunk *c = ev->chunk;
    if (ev->type == LIB3DSC_EV_WARNING) {
        s->warnings++;
        return LIB3DSC_CONTINUE;
    }
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        s->chunks++;
        if (c->depth == 0)
            s->root = c->id;
        if (!c->info) {
            s->unknown_chunks++;
            return LIB3DSC_SKIP;
        }
        count_begin(s, c);
        break;
    case LIB3DSC_EV_VALUE:
        count_value(s, c, &ev->u.value);
        break;
    case LIB3DSC_EV_ARRAY:
        if (c->id == LIB3DSC_CHUNK_POINT_ARRAY)
            count_vertices(s, &ev->u.array);
        break;
    default:
        break;
    }
    return LIB3DSC_CONTINUE;
}
