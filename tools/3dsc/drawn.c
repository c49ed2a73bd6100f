/* SPDX-License-Identifier: BSD-3-Clause */
/* The drawn counts of 3dsc info (the rules are in drawn.h). */
#include "drawn.h"

#include <stdlib.h>
#include <string.h>

/* room for one more element of size bytes at *items; 0 if out of memory */
static int grow(void **items, size_t *room, size_t count, size_t size)
{
    void *bigger;
    size_t want;
    if (count < *room)
        return 1;
    want = *room ? *room * 2 : 16;
    bigger = realloc(*items, want * size);
    if (!bigger)
        return 0;
    *items = bigger;
    *room = want;
    return 1;
}

static char *copy_name(const char *s)
{
    size_t n = strlen(s) + 1;
    char *c = (char *)malloc(n);
    if (c)
        memcpy(c, s, n);
    return c;
}

void drawn_init(drawn *d)
{
    memset(d, 0, sizeof *d);
}

static int is_node(uint16_t id)
{
    return id >= LIB3DSC_CHUNK_AMBIENT_NODE_TAG && id <= LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG;
}

static void begin(drawn *d, const lib3dsc_chunk *c)
{
    if (is_node(c->id)) {
        drawn_node *n;
        if (!grow((void **)&d->nodes, &d->node_room, d->node_count, sizeof *d->nodes)) {
            d->failed = 1;
            return;
        }
        n = &d->nodes[d->node_count++];
        n->name = NULL;
        n->draws = c->id == LIB3DSC_CHUNK_OBJECT_NODE_TAG;
        n->hidden = 0;
        d->in_node = 1;
    } else if (d->in_node && c->id == LIB3DSC_CHUNK_HIDE_TRACK_TAG) {
        d->in_hide = 1;
        d->toggles = 0;
        d->have_last_frame = 0;
    } else if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
        if (!grow((void **)&d->meshes, &d->mesh_room, d->mesh_count, sizeof *d->meshes)) {
            d->failed = 1;
            return;
        }
        memset(&d->meshes[d->mesh_count], 0, sizeof *d->meshes);
        d->meshes[d->mesh_count].name = copy_name(d->object);
        if (!d->meshes[d->mesh_count++].name)
            d->failed = 1;
    }
}

static void value(drawn *d, const lib3dsc_chunk *c, const lib3dsc_value *v)
{
    drawn_mesh *m = d->mesh_count ? &d->meshes[d->mesh_count - 1] : NULL;
    drawn_node *n = d->in_node ? &d->nodes[d->node_count - 1] : NULL;
    switch (c->id) {
    case LIB3DSC_CHUNK_POINT_ARRAY: if (m) m->vertices = v->count; break;
    case LIB3DSC_CHUNK_FACE_ARRAY: if (m) m->faces = v->count; break;
    case LIB3DSC_CHUNK_NAMED_OBJECT:
        strncpy(d->object, v->str, sizeof d->object - 1);
        break;
    case LIB3DSC_CHUNK_KFSEG:
        d->has_segment = 1;
        d->segment_start = v->kfseg.start;
        d->segment_end = v->kfseg.end;
        break;
    case LIB3DSC_CHUNK_KFCURTIME:
        d->has_current = 1;
        d->current_raw = v->u32;
        break;
    case LIB3DSC_CHUNK_NODE_HDR:
        if (n && !n->name) {
            n->name = copy_name(v->node_hdr.name);
            if (!n->name)
                d->failed = 1;
            else if (strcmp(n->name, "$$$DUMMY") == 0)
                n->draws = 0;
        }
        break;
    default:
        break;
    }
}

static void keys(drawn *d, const lib3dsc_array *a)
{
    uint32_t i;
    for (i = 0; i < a->count; i++) {
        uint32_t f = a->data.keys[i].frame;
        if (d->have_last_frame && f == d->last_frame)
            continue;   /* replaces the key before it: no toggle of its own */
        d->have_last_frame = 1;
        d->last_frame = f;
        if (f <= d->segment_start)
            d->toggles++;
    }
}

void drawn_event(drawn *d, const lib3dsc_event *ev)
{
    const lib3dsc_chunk *c = ev->chunk;
    if (d->failed)
        return;
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN: begin(d, c); break;
    case LIB3DSC_EV_VALUE: value(d, c, &ev->u.value); break;
    case LIB3DSC_EV_ARRAY:
        if (d->in_hide && c->id == LIB3DSC_CHUNK_HIDE_TRACK_TAG)
            keys(d, &ev->u.array);
        break;
    case LIB3DSC_EV_END:
        if (d->in_hide && c->id == LIB3DSC_CHUNK_HIDE_TRACK_TAG) {
            d->nodes[d->node_count - 1].hidden = (int)(d->toggles % 2);
            d->in_hide = 0;
        } else if (d->in_node && is_node(c->id)) {
            d->in_node = 0;
        }
        break;
    default:
        break;
    }
}

/* Meshes sorted by name, then file order (their place in the one array):
 * the first of a name first. */
static int by_name(const void *a, const void *b)
{
    const drawn_mesh *x = *(const drawn_mesh *const *)a, *y = *(const drawn_mesh *const *)b;
    int c = strcmp(x->name, y->name);
    return c ? c : (x < y ? -1 : x > y);
}

/* The first mesh named name in sorted (of n), or NULL. */
static const drawn_mesh *find_mesh(const drawn_mesh **sorted, size_t n, const char *name)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (strcmp(sorted[mid]->name, name) < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < n && strcmp(sorted[lo]->name, name) == 0 ? sorted[lo] : NULL;
}

drawn_totals drawn_count(const drawn *d)
{
    drawn_totals t = {0, 0, 0};
    const drawn_mesh **sorted;
    size_t i;
    unsigned char *named;
    if (d->failed)
        return t;
    sorted = (const drawn_mesh **)malloc((d->mesh_count + 1) * sizeof *sorted);
    named = (unsigned char *)calloc(d->mesh_count + 1, 1);
    if (!sorted || !named) {
        free(sorted);
        free(named);
        return t;
    }
    for (i = 0; i < d->mesh_count; i++)
        sorted[i] = &d->meshes[i];
    qsort(sorted, d->mesh_count, sizeof *sorted, by_name);
    for (i = 0; i < d->node_count; i++) {
        const drawn_node *n = &d->nodes[i];
        const drawn_mesh *m = n->draws && n->name ? find_mesh(sorted, d->mesh_count, n->name) : NULL;
        if (!m)
            continue;
        named[m - d->meshes] = 1;
        if (n->hidden)
            continue;
        t.nodes++;
        t.vertices += m->vertices;
        t.faces += m->faces;
    }
    for (i = 0; i < d->mesh_count; i++)
        if (!named[i]) {
            t.vertices += d->meshes[i].vertices;
            t.faces += d->meshes[i].faces;
        }
    free(sorted);
    free(named);
    return t;
}

int drawn_current_frame(const drawn *d, double *frame, int *ticks)
{
    if (!d->has_current)
        return 0;
    *ticks = d->has_segment && d->current_raw > d->segment_end && d->current_raw % 160 == 0;
    *frame = *ticks ? d->current_raw / 160.0 : (double)d->current_raw;
    return 1;
}

void drawn_free(drawn *d)
{
    size_t i;
    for (i = 0; i < d->mesh_count; i++)
        free(d->meshes[i].name);
    for (i = 0; i < d->node_count; i++)
        free(d->nodes[i].name);
    free(d->meshes);
    free(d->nodes);
    drawn_init(d);
}
