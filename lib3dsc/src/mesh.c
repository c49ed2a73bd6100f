/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Writing a triangle mesh of any size as 3DS objects.  A 3DS mesh holds at
 * most 65535 vertices and faces, so a larger mesh becomes several objects.
 * Faces are taken in order and a part closes when the next face would not
 * fit; a vertex shared across the cut is written in both parts.  Vertices
 * no face uses follow in the last part while it has room, then in parts of
 * their own (no faces), so every vertex is written.  Every length is
 * computed before its chunk starts, so no seek is needed.
 */
#include "internal.h"

#define PART_MAX 65535u
#define BATCH 64u
/* map[] words: USED (some face uses the vertex), the part's stamp, the
 * vertex's number in that part */
#define USED 0x80000000u
#define STAMP_MAX 0x7FFFu
#define STAMP_OF(word) (((word) >> 16) & STAMP_MAX)

typedef struct part {
    uint32_t first_face, face_count, vertex_count;
    const uint32_t *globals; /* local vertex -> mesh vertex; NULL: identity */
    uint32_t *map;           /* mesh vertex -> USED | stamp << 16 | local */
    uint32_t stamp;
    uint32_t *material_faces; /* per material: faces in the part */
} part;

size_t lib3dsc_mesh_scratch_size(const lib3dsc_mesh *m)
{
    size_t words = (size_t)m->vertex_count + m->material_count + PART_MAX;
    if (words < m->vertex_count || words > (size_t)-1 / 4u)
        return 0;
    return words * 4u;
}

static uint32_t local_index(const part *p, uint32_t v)
{
    return p->globals ? p->map[v] & 0xFFFFu : v;
}

static uint16_t face_material(const lib3dsc_mesh *m, uint32_t f)
{
    return m->face_materials ? m->face_materials[f] : (uint16_t)LIB3DSC_NO_MATERIAL;
}

static lib3dsc_status put_batch(lib3dsc_writer *w, uint32_t first, uint32_t count, const void *data)
{
    lib3dsc_array a;
    a.first = first;
    a.count = count;
    a.total = 0;
    a.data.f32 = (const float *)data;
    return lib3dsc_write_array(w, &a);
}

/* Per-vertex floats (xyz or uv) of the part's vertices, in local order. */
static lib3dsc_status put_vertex_floats(lib3dsc_writer *w, const part *p, const float *src, unsigned per)
{
    float batch[BATCH * 3];
    uint32_t i = 0;
    lib3dsc_status st = LIB3DSC_OK;
    if (!p->globals)
        return put_batch(w, 0, p->vertex_count, src);
    while (i < p->vertex_count && st == LIB3DSC_OK) {
        uint32_t n = 0, k;
        for (; n < BATCH && i + n < p->vertex_count; n++)
            for (k = 0; k < per; k++)
                batch[n * per + k] = src[(size_t)p->globals[i + n] * per + k];
        st = put_batch(w, i, n, batch);
        i += n;
    }
    return st;
}

static lib3dsc_status put_faces(lib3dsc_writer *w, const lib3dsc_mesh *m, const part *p)
{
    uint16_t batch[BATCH * 4];
    uint32_t i = 0;
    lib3dsc_status st = LIB3DSC_OK;
    while (i < p->face_count && st == LIB3DSC_OK) {
        uint32_t n = 0;
        for (; n < BATCH && i + n < p->face_count; n++) {
            const uint32_t f = p->first_face + i + n, *abc = m->faces + 3 * (size_t)f;
            batch[4 * n] = (uint16_t)local_index(p, abc[0]);
            batch[4 * n + 1] = (uint16_t)local_index(p, abc[1]);
            batch[4 * n + 2] = (uint16_t)local_index(p, abc[2]);
            batch[4 * n + 3] = m->face_flags ? m->face_flags[f] : 7u;
        }
        st = put_batch(w, i, n, batch);
        i += n;
    }
    return st;
}

/* Face numbers (within the part) of the part's faces using material mat. */
static lib3dsc_status put_material_faces(lib3dsc_writer *w, const lib3dsc_mesh *m, const part *p, uint32_t mat)
{
    uint16_t batch[BATCH];
    uint32_t f = 0, done = 0;
    lib3dsc_status st = LIB3DSC_OK;
    while (f < p->face_count && st == LIB3DSC_OK) {
        uint32_t n = 0;
        for (; f < p->face_count && n < BATCH; f++)
            if (face_material(m, p->first_face + f) == mat)
                batch[n++] = (uint16_t)f;
        if (n)
            st = put_batch(w, done, n, batch);
        done += n;
    }
    return st;
}

static lib3dsc_status write_part(lib3dsc_writer *w, const lib3dsc_mesh *m, const part *p, const char *name)
{
    static const float identity[12] = { 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 };
    lib3dsc_value v, obj;
    uint64_t points, uvs = 0, matrix, lists = 0, smooth = 0, faces, mesh;
    uint32_t i;
    lib3dsc_status st;

    v.count = p->vertex_count;
    points = lib3dsc_chunk_size(LIB3DSC_CHUNK_POINT_ARRAY, &v, 0);
    if (m->uvs)
        uvs = lib3dsc_chunk_size(LIB3DSC_CHUNK_TEX_VERTS, &v, 0);
    matrix = lib3dsc_chunk_size(LIB3DSC_CHUNK_MESH_MATRIX, NULL, 48);
    for (i = 0; i < m->material_count; i++) {
        if (!p->material_faces[i])
            continue;
        v.mat_group.name = m->material_names[i];
        v.mat_group.count = p->material_faces[i];
        lists += lib3dsc_chunk_size(LIB3DSC_CHUNK_MSH_MAT_GROUP, &v, 0);
    }
    v.count = p->face_count;
    if (m->smoothing)
        smooth = lib3dsc_chunk_size(LIB3DSC_CHUNK_SMOOTH_GROUP, &v, 0);
    faces = lib3dsc_chunk_size(LIB3DSC_CHUNK_FACE_ARRAY, &v, lists + smooth);
    mesh = 6u + points + uvs + matrix + faces;
    obj.str = name;

    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_NAMED_OBJECT,
                                  lib3dsc_chunk_size(LIB3DSC_CHUNK_NAMED_OBJECT, &obj, mesh))) != LIB3DSC_OK ||
        (st = lib3dsc_write_value(w, &obj)) != LIB3DSC_OK ||
        (st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_N_TRI_OBJECT, mesh)) != LIB3DSC_OK)
        return st;

    v.count = p->vertex_count;
    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_POINT_ARRAY, points)) != LIB3DSC_OK ||
        (st = lib3dsc_write_value(w, &v)) != LIB3DSC_OK ||
        (st = put_vertex_floats(w, p, m->vertices, 3)) != LIB3DSC_OK ||
        (st = lib3dsc_write_end(w)) != LIB3DSC_OK)
        return st;
    if (m->uvs && ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_TEX_VERTS, uvs)) != LIB3DSC_OK ||
                   (st = lib3dsc_write_value(w, &v)) != LIB3DSC_OK ||
                   (st = put_vertex_floats(w, p, m->uvs, 2)) != LIB3DSC_OK ||
                   (st = lib3dsc_write_end(w)) != LIB3DSC_OK))
        return st;
    LIB3DSC_MEMCPY(v.matrix, m->matrix ? m->matrix : identity, sizeof v.matrix);
    if ((st = lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MESH_MATRIX, &v)) != LIB3DSC_OK)
        return st;

    v.count = p->face_count;
    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_FACE_ARRAY, faces)) != LIB3DSC_OK ||
        (st = lib3dsc_write_value(w, &v)) != LIB3DSC_OK || (st = put_faces(w, m, p)) != LIB3DSC_OK)
        return st;
    for (i = 0; i < m->material_count; i++) {
        if (!p->material_faces[i])
            continue;
        v.mat_group.name = m->material_names[i];
        v.mat_group.count = p->material_faces[i];
        if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_MSH_MAT_GROUP,
                                      lib3dsc_chunk_size(LIB3DSC_CHUNK_MSH_MAT_GROUP, &v, 0))) != LIB3DSC_OK ||
            (st = lib3dsc_write_value(w, &v)) != LIB3DSC_OK ||
            (st = put_material_faces(w, m, p, i)) != LIB3DSC_OK || (st = lib3dsc_write_end(w)) != LIB3DSC_OK)
            return st;
    }
    if (m->smoothing) {
        v.count = p->face_count;
        if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_SMOOTH_GROUP, smooth)) != LIB3DSC_OK ||
            (st = lib3dsc_write_value(w, &v)) != LIB3DSC_OK ||
            (st = put_batch(w, 0, p->face_count, m->smoothing + p->first_face)) != LIB3DSC_OK ||
            (st = lib3dsc_write_end(w)) != LIB3DSC_OK)
            return st;
    }
    if ((st = lib3dsc_write_end(w)) != LIB3DSC_OK || (st = lib3dsc_write_end(w)) != LIB3DSC_OK)
        return st;
    return lib3dsc_write_end(w);
}

/* "name.k": the part's name, cut so that the suffix always fits. */
static void part_name(char *out, const char *name, uint32_t k)
{
    char digits[11];
    unsigned nd = 0, n = 0, cap;
    do {
        digits[nd++] = (char)('0' + k % 10u);
        k /= 10u;
    } while (k);
    cap = LIB3DSC_WRITER_STRING_MAX - 1u - nd;
    while (n < cap && name[n])
        out[n] = name[n], n++;
    out[n++] = '.';
    while (nd)
        out[n++] = digits[--nd];
    out[n] = 0;
}

/* A refusal, recorded in w (NULL: only counting parts). */
static lib3dsc_status refuse(lib3dsc_writer *w, lib3dsc_status code, const char *msg, uint32_t detail)
{
    return w ? lib3dsc__writer_fail(w, code, msg, detail) : code;
}

static lib3dsc_status check_mesh(lib3dsc_writer *w, const lib3dsc_mesh *m, size_t scratch_size)
{
    size_t f;
    if (!m || !m->name || (m->vertex_count && !m->vertices) || (m->face_count && !m->faces) ||
        (m->material_count && !m->material_names))
        return refuse(w, LIB3DSC_E_ARG, "mesh lacks a name or an array its counts need", 0);
    for (f = 0; f < 3u * (size_t)m->face_count; f++)
        if (m->faces[f] >= m->vertex_count)
            return refuse(w, LIB3DSC_E_INDEX, "mesh face index beyond its vertex count", m->faces[f]);
    for (f = 0; m->face_materials && f < m->face_count; f++)
        if (m->face_materials[f] != LIB3DSC_NO_MATERIAL && m->face_materials[f] >= m->material_count)
            return refuse(w, LIB3DSC_E_INDEX, "mesh face material beyond its material count", m->face_materials[f]);
    if (scratch_size < lib3dsc_mesh_scratch_size(m) || lib3dsc_mesh_scratch_size(m) == 0)
        return refuse(w, LIB3DSC_E_ARG, "mesh scratch smaller than lib3dsc_mesh_scratch_size", 0);
    return LIB3DSC_OK;
}

static void count_materials(const lib3dsc_mesh *m, part *p)
{
    uint32_t i;
    for (i = 0; i < m->material_count; i++)
        p->material_faces[i] = 0;
    for (i = 0; i < p->face_count; i++) {
        uint16_t mat = face_material(m, p->first_face + i);
        if (mat != LIB3DSC_NO_MATERIAL)
            p->material_faces[mat]++;
    }
}

/* Appends the vertices from `from` on that no face uses to part p while it
 * has room; returns where the next part goes on (the vertex count when
 * none is left). */
static uint32_t add_unused(const lib3dsc_mesh *m, part *p, uint32_t *locals, uint32_t from)
{
    uint32_t v;
    for (v = from; v < m->vertex_count; v++) {
        if (p->map[v] & USED)
            continue;
        if (p->vertex_count == PART_MAX)
            break;
        locals[p->vertex_count++] = v;
    }
    return v;
}

/* Part k of m: written to w, or (w NULL) only counted. */
static lib3dsc_status emit(lib3dsc_writer *w, const lib3dsc_mesh *m, part *p, uint32_t k)
{
    char name[LIB3DSC_WRITER_STRING_MAX + 1];
    if (!w)
        return LIB3DSC_OK;
    count_materials(m, p);
    part_name(name, m->name, k);
    return write_part(w, m, p, name);
}

/* The split of a checked mesh; *parts counts the objects it makes.  One
 * walk for writing and counting, so the count is the writer's. */
static lib3dsc_status split(lib3dsc_writer *w, const lib3dsc_mesh *m, uint32_t *words, uint32_t *parts)
{
    lib3dsc_status st;
    uint32_t *locals, i, k = 0, unused = 0;
    size_t corner;
    part p;
    p.map = words;
    p.material_faces = words + m->vertex_count;
    locals = p.material_faces + m->material_count;
    if (m->vertex_count <= PART_MAX && m->face_count <= PART_MAX) {
        /* fits: every vertex as it is, unreferenced ones too */
        p.first_face = 0;
        p.face_count = m->face_count;
        p.vertex_count = m->vertex_count;
        p.globals = NULL;
        *parts = 1;
        if (!w)
            return LIB3DSC_OK;
        count_materials(m, &p);
        return write_part(w, m, &p, m->name);
    }
    if (m->face_count == 0)
        return refuse(w, LIB3DSC_E_COUNT, "over 65535 vertices and no faces to split them by", m->vertex_count);
    for (i = 0; i < m->vertex_count; i++)
        p.map[i] = 0;
    for (corner = 0; corner < 3u * (size_t)m->face_count; corner++)
        p.map[m->faces[corner]] = USED;
    p.globals = locals;
    p.stamp = 0;
    p.first_face = 0;
    while (p.first_face < m->face_count) {
        uint32_t f = p.first_face;
        if (++p.stamp > STAMP_MAX) { /* stamps wrapped: forget them all */
            for (i = 0; i < m->vertex_count; i++)
                p.map[i] &= USED;
            p.stamp = 1;
        }
        p.vertex_count = 0;
        for (; f < m->face_count && f - p.first_face < PART_MAX; f++) {
            const uint32_t *abc = m->faces + 3 * (size_t)f;
            uint32_t fresh = 0, c;
            for (c = 0; c < 3; c++)
                fresh += STAMP_OF(p.map[abc[c]]) != p.stamp &&
                         (c < 1 || abc[c] != abc[0]) && (c < 2 || abc[c] != abc[1]);
            if (p.vertex_count + fresh > PART_MAX)
                break;
            for (c = 0; c < 3; c++) {
                if (STAMP_OF(p.map[abc[c]]) != p.stamp) {
                    p.map[abc[c]] = USED | p.stamp << 16 | p.vertex_count;
                    locals[p.vertex_count++] = abc[c];
                }
            }
        }
        p.face_count = f - p.first_face;
        if (f == m->face_count)
            unused = add_unused(m, &p, locals, 0);
        *parts = ++k;
        if ((st = emit(w, m, &p, k)) != LIB3DSC_OK)
            return st;
        p.first_face = f;
    }
    while (unused < m->vertex_count) { /* parts of unused vertices only */
        p.face_count = p.vertex_count = 0;
        unused = add_unused(m, &p, locals, unused);
        *parts = ++k;
        if ((st = emit(w, m, &p, k)) != LIB3DSC_OK)
            return st;
    }
    return LIB3DSC_OK;
}

lib3dsc_status lib3dsc_write_mesh(lib3dsc_writer *w, const lib3dsc_mesh *m, void *scratch, size_t scratch_size)
{
    lib3dsc_status st;
    uint32_t parts = 0;
    if (!w)
        return LIB3DSC_E_ARG;
    if (w->status_ < 0)
        return (lib3dsc_status)w->status_;
    if ((st = check_mesh(w, m, scratch ? scratch_size : 0)) != LIB3DSC_OK)
        return st;
    return split(w, m, (uint32_t *)scratch, &parts);
}

void lib3dsc_mesh_part_name(char *out, const char *name, uint32_t k)
{
    part_name(out, name, k);
}

uint32_t lib3dsc_mesh_part_count(const lib3dsc_mesh *m, void *scratch, size_t scratch_size)
{
    uint32_t parts = 0;
    if (check_mesh(NULL, m, scratch ? scratch_size : 0) != LIB3DSC_OK ||
        split(NULL, m, (uint32_t *)scratch, &parts) != LIB3DSC_OK)
        return 0;
    return parts;
}
