/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gen3ds: write a large, realistic .3ds file for the benchmark.
 *
 * --profile tiles (the default): a terrain cut into square tiles, one mesh
 * object per tile, each tile as close to the 16-bit vertex and face limits as
 * a grid allows (the way exporters split big meshes).  --profile real: meshes
 * drawn from the shape measured over real files (bench/shape.py; the real
 * profile's section below).  Written through the core's writer
 * (lib3dsc_write_*), which patches each chunk's length at its end, so the
 * file goes out through small buffers whatever its size.  Output is a pure
 * function of the options (fixed seed by default).
 *
 * Prints one JSON line with the counts a reader must find, in the terms of
 * `3dsc info --json` (plus material_groups, bytes and seed).
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lib3dsc/lib3dsc.h"

/* Each tile is `strips` bands of two vertex rows; bands do not share
 * vertices (as at a smoothing or UV seam), which keeps both the vertex
 * and the face count near 65535. */
#define DEFAULT_STRIPS 127u
#define DEFAULT_COLUMNS 258u
#define TILE_SIZE 256.0 /* world units per tile side */
#define FRAMES_END 100u

typedef struct material {
    const char *name;
    const char *map;
    uint8_t diffuse[3];
    uint16_t shininess;
} material;

static const material materials[] = {
    { "Granite", "GRANITE.JPG", { 128, 124, 120 }, 25 },
    { "Moss", "MOSS01.JPG", { 70, 104, 48 }, 8 },
    { "Sand", "SAND.PNG", { 212, 190, 140 }, 12 },
    { "Clay", "CLAY_RED.TGA", { 160, 82, 45 }, 15 },
    { "Basalt", "BASALT.BMP", { 52, 50, 54 }, 40 },
    { "Grass", "GRASS02.JPG", { 86, 130, 60 }, 5 },
    { "Snow", "SNOW.PNG", { 240, 244, 250 }, 60 },
    { "Gravel", "GRAVEL.TGA", { 112, 106, 98 }, 20 },
};
#define MATERIAL_COUNT (sizeof materials / sizeof materials[0])

static const char kf_name[] = "MAXSCENE";

/* Keys per track: position, rotation, scale. */
#define POS_KEYS 3u
#define ROT_KEYS 3u
#define SCL_KEYS 2u

typedef enum profile { TILES, REAL } profile;

typedef struct params {
    profile profile;
    uint32_t objects;
    uint32_t strips, columns;
    uint32_t seed;
} params;

/* ---- output: the core's writer ------------------------------------------ */

/* Every length is patched at its chunk's end through the seek callback, so
 * the writer computes them all; sizes wanted before writing (the object
 * count for --size-mb, the 4 GiB check) come from writing into a sink that
 * discards. */
typedef struct out {
    lib3dsc_writer w;
    FILE *f;                    /* NULL: discard (measuring) */
    unsigned long chunks;       /* chunks begun */
} out;

static int out_write(void *ctx, const void *data, size_t n)
{
    out *o = (out *)ctx;
    return o->f && fwrite(data, 1, n, o->f) != n;
}

static int out_seek(void *ctx, uint64_t offset)
{
    out *o = (out *)ctx;
    return o->f && (offset > (uint64_t)LONG_MAX || fseek(o->f, (long)offset, SEEK_SET) != 0);
}

static void out_init(out *o, FILE *f)
{
    o->f = f;
    o->chunks = 0;
    lib3dsc_writer_init(&o->w, out_write, out_seek, o);
}

/* Errors are sticky: main checks lib3dsc_writer_error once, at the end. */
static void begin(out *o, uint16_t id, const lib3dsc_value *v)
{
    o->chunks++;
    lib3dsc_write_begin(&o->w, id, LIB3DSC_LENGTH_PATCH);
    if (v)
        lib3dsc_write_value(&o->w, v);
}

static void end(out *o)
{
    lib3dsc_write_end(&o->w);
}

static void leaf(out *o, uint16_t id, const lib3dsc_value *v)
{
    o->chunks++;
    lib3dsc_write_chunk(&o->w, id, v);
}

/* An array chunk's elements, handed to the writer a batch at a time. */
#define BATCH 4096u
typedef enum element_type { F32, U16, U32 } element_type;
typedef struct elements {
    lib3dsc_writer *w;
    element_type type;
    unsigned width;             /* values per element */
    uint32_t first, n;
    float f32[3 * BATCH];
    uint16_t u16[4 * BATCH];
    uint32_t u32[BATCH];
} elements;

static elements *elements_of(out *o, element_type type, unsigned width)
{
    static elements e;          /* 96 KiB: not on the stack */
    e.w = &o->w;
    e.type = type;
    e.width = width;
    e.first = e.n = 0;
    return &e;
}

static void elements_flush(elements *e)
{
    lib3dsc_array a;
    if (!e->n)
        return;
    a.first = e->first;
    a.count = e->n;
    a.total = 0;
    if (e->type == F32)
        a.data.f32 = e->f32;
    else if (e->type == U16)
        a.data.u16 = e->u16;
    else
        a.data.u32 = e->u32;
    lib3dsc_write_array(e->w, &a);
    e->first += e->n;
    e->n = 0;
}

/* where the next element's values go */
static size_t next_element(elements *e)
{
    if (e->n == BATCH)
        elements_flush(e);
    return (size_t)e->width * e->n++;
}

static void put_f32(elements *e, const float *v)
{
    memcpy(e->f32 + next_element(e), v, e->width * sizeof *v);
}

static void put_u16(elements *e, const uint16_t *v)
{
    memcpy(e->u16 + next_element(e), v, e->width * sizeof *v);
}

static void put_u32(elements *e, uint32_t v)
{
    e->u32[next_element(e)] = v;
}

/* ---- layout ------------------------------------------------------------- */

typedef struct object_layout {
    uint32_t vertices, faces;
    uint32_t group_faces[2];          /* faces of the two materials */
    const material *group_mat[2];
} object_layout;

static void layout_object(const params *p, uint32_t index, object_layout *o)
{
    uint32_t per_strip = 2u * (p->columns - 1u);
    uint32_t even_strips = (p->strips + 1u) / 2u;
    o->vertices = 2u * p->columns * p->strips;
    o->faces = per_strip * p->strips;
    o->group_faces[0] = per_strip * even_strips;
    o->group_faces[1] = o->faces - o->group_faces[0];
    o->group_mat[0] = &materials[index % MATERIAL_COUNT];
    o->group_mat[1] = &materials[(index * 3u + 1u) % MATERIAL_COUNT];
    if (o->group_mat[1] == o->group_mat[0])
        o->group_mat[1] = &materials[(index + 1u) % MATERIAL_COUNT];
}

/* Names stay within the 10 characters 3D Studio allows. */
static void object_name(uint32_t index, char *buf)
{
    sprintf(buf, index < 10000u ? "Tile%04u" : "T%08u", (unsigned)index);
}


/* A NAMED_OBJECT (named by object_name into buf) and its N_TRI_OBJECT, open. */
static void begin_object(out *o, uint32_t index, char *buf)
{
    lib3dsc_value v;
    object_name(index, buf);
    v.str = buf;
    begin(o, LIB3DSC_CHUNK_NAMED_OBJECT, &v);
    begin(o, LIB3DSC_CHUNK_N_TRI_OBJECT, NULL);
}

/* An array chunk of count elements, open; its elements go through the result. */
static elements *begin_array(out *o, uint16_t id, uint32_t count, element_type type, unsigned width)
{
    lib3dsc_value v;
    v.count = count;
    begin(o, id, &v);
    return elements_of(o, type, width);
}

/* Quad tl tr / bl br as two faces; edge bits: 4 AB, 2 BC, 1 CA visible, the
 * diagonal hidden. */
static void put_quad(elements *e, uint32_t tl, uint32_t tr, uint32_t bl, uint32_t br)
{
    uint16_t upper[4], lower[4];
    upper[0] = (uint16_t)tl, upper[1] = (uint16_t)tr, upper[2] = (uint16_t)br, upper[3] = 6;
    lower[0] = (uint16_t)tl, lower[1] = (uint16_t)br, lower[2] = (uint16_t)bl, lower[3] = 3;
    put_u16(e, upper);
    put_u16(e, lower);
}

/* ---- geometry ------------------------------------------------------------ */

/* Integer hash of a global grid position: the same vertex of two strips or
 * two tiles gets the same jitter, so seams close. */
static double jitter(uint32_t seed, uint32_t gx, uint32_t gy)
{
    uint32_t h = seed * 0x9E3779B1u ^ gx * 0x85EBCA77u ^ gy * 0xC2B2AE3Du;
    h ^= h >> 15;
    h *= 0x2C1B3C6Du;
    h ^= h >> 12;
    h *= 0x297A2D39u;
    h ^= h >> 15;
    return (double)(h >> 8) / 16777216.0 - 0.5;
}

static float height(uint32_t seed, double x, double y, uint32_t gx, uint32_t gy)
{
    double z = 40.0 * sin(x * 0.0061) * cos(y * 0.0047) + 12.0 * sin(x * 0.023 + y * 0.017) +
               3.0 * sin(x * 0.11) * sin(y * 0.13) + 0.5 * jitter(seed, gx, gy);
    return (float)z;
}

typedef struct bbox {
    float lo[3], hi[3];
    int any;
} bbox;

static void bbox_add(bbox *b, const float *v)
{
    int k;
    for (k = 0; k < 3; k++) {
        if (!b->any || v[k] < b->lo[k]) b->lo[k] = v[k];
        if (!b->any || v[k] > b->hi[k]) b->hi[k] = v[k];
    }
    b->any = 1;
}

static uint32_t tiles_across(uint32_t objects)
{
    uint32_t t = (uint32_t)ceil(sqrt((double)objects));
    while ((uint64_t)t * t < objects)
        t++;
    return t ? t : 1u;
}


/* ---- writing --------------------------------------------------------------- */

static void write_colour(out *o, uint16_t id, const uint8_t *rgb)
{
    lib3dsc_value v;
    memcpy(v.color_24, rgb, 3);
    begin(o, id, NULL);
    leaf(o, LIB3DSC_CHUNK_COLOR_24, &v);
    end(o);
}

static void write_material(out *o, const material *m)
{
    uint8_t ambient[3], specular[3] = { 229, 229, 229 };
    int k;
    for (k = 0; k < 3; k++)
        ambient[k] = (uint8_t)(m->diffuse[k] / 3u);
    begin(o, LIB3DSC_CHUNK_MAT_ENTRY, NULL);
    leaf(o, LIB3DSC_CHUNK_MAT_NAME, &(lib3dsc_value){ .str = m->name });
    write_colour(o, LIB3DSC_CHUNK_MAT_AMBIENT, ambient);
    write_colour(o, LIB3DSC_CHUNK_MAT_DIFFUSE, m->diffuse);
    write_colour(o, LIB3DSC_CHUNK_MAT_SPECULAR, specular);
    begin(o, LIB3DSC_CHUNK_MAT_SHININESS, NULL);
    leaf(o, LIB3DSC_CHUNK_INT_PERCENTAGE, &(lib3dsc_value){ .u16 = m->shininess });
    end(o);
    begin(o, LIB3DSC_CHUNK_MAT_TEXMAP, NULL);
    leaf(o, LIB3DSC_CHUNK_INT_PERCENTAGE, &(lib3dsc_value){ .u16 = 100 }); /* map strength */
    leaf(o, LIB3DSC_CHUNK_MAT_MAPNAME, &(lib3dsc_value){ .str = m->map });
    end(o);
    end(o);
}

/* X, Y, Z axes and origin: vertices are stored in world space */
static const float identity[12] = { 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 };

static void write_object(out *o, const params *p, uint32_t index, bbox *box)
{
    object_layout ol;
    char name[16];
    uint32_t across = tiles_across(p->objects);
    uint32_t tx = index % across, ty = index / across;
    uint32_t C = p->columns, R = p->strips, s, r, c;
    double dx = TILE_SIZE / (double)(C - 1u), dy = TILE_SIZE / (double)R;
    lib3dsc_value v;
    elements *e;
    int g;

    layout_object(p, index, &ol);
    begin_object(o, index, name);

    e = begin_array(o, LIB3DSC_CHUNK_POINT_ARRAY, ol.vertices, F32, 3);
    for (s = 0; s < R; s++)
        for (r = 0; r < 2u; r++)
            for (c = 0; c < C; c++) {
                uint32_t gx = tx * (C - 1u) + c, gy = ty * R + s + r;
                float pt[3];
                pt[0] = (float)(gx * dx);
                pt[1] = (float)(gy * dy);
                pt[2] = height(p->seed, gx * dx, gy * dy, gx, gy);
                bbox_add(box, pt);
                put_f32(e, pt);
            }
    elements_flush(e);
    end(o);

    e = begin_array(o, LIB3DSC_CHUNK_TEX_VERTS, ol.vertices, F32, 2);
    for (s = 0; s < R; s++)
        for (r = 0; r < 2u; r++)
            for (c = 0; c < C; c++) {
                float uv[2];
                uv[0] = (float)c / (float)(C - 1u);
                uv[1] = (float)(s + r) / (float)R;
                put_f32(e, uv);
            }
    elements_flush(e);
    end(o);

    memcpy(v.matrix, identity, sizeof identity);
    leaf(o, LIB3DSC_CHUNK_MESH_MATRIX, &v);

    e = begin_array(o, LIB3DSC_CHUNK_FACE_ARRAY, ol.faces, U16, 4);
    for (s = 0; s < R; s++) {
        uint32_t base = s * 2u * C;
        for (c = 0; c + 1u < C; c++)
            put_quad(e, base + c, base + c + 1u, base + c + C, base + c + C + 1u);
    }
    elements_flush(e);
    /* material A on even strips, B on odd ones: interleaved face lists */
    for (g = 0; g < 2; g++) {
        uint32_t per_strip = 2u * (C - 1u), f;
        if (!ol.group_faces[g])
            continue;
        v.mat_group.name = ol.group_mat[g]->name;
        v.mat_group.count = ol.group_faces[g];
        begin(o, LIB3DSC_CHUNK_MSH_MAT_GROUP, &v);
        e = elements_of(o, U16, 1);
        for (s = (uint32_t)g; s < R; s += 2u)
            for (f = 0; f < per_strip; f++) {
                uint16_t face = (uint16_t)(s * per_strip + f);
                put_u16(e, &face);
            }
        elements_flush(e);
        end(o);
    }
    e = begin_array(o, LIB3DSC_CHUNK_SMOOTH_GROUP, ol.faces, U32, 1);
    for (s = 0; s < R; s++)
        for (c = 0; c < 2u * (C - 1u); c++)
            put_u32(e, (s & 1u) ? 0x2u : 0x1u);
    elements_flush(e);
    end(o);
    end(o); /* FACE_ARRAY */
    end(o); /* N_TRI_OBJECT */
    end(o); /* NAMED_OBJECT */
}

/* A track chunk holding keys[0..count). */
static void write_keys(out *o, uint16_t id, const lib3dsc_key *keys, uint32_t count)
{
    lib3dsc_value v;
    lib3dsc_array a;
    memset(&v, 0, sizeof v);
    v.track.count = count;
    begin(o, id, &v);
    a.first = 0;
    a.count = a.total = count;
    a.data.keys = keys;
    lib3dsc_write_array(&o->w, &a);
    end(o);
}

/* A track of count keys (no tension/continuity/bias/ease): key k at
 * frames[k] holds values[k]. */
static void write_track(out *o, uint16_t id, uint32_t count, const uint32_t *frames,
                        const float (*values)[4])
{
    lib3dsc_key keys[3];
    uint32_t k;
    memset(keys, 0, sizeof keys);
    for (k = 0; k < count; k++) {
        keys[k].frame = frames[k];
        memcpy(keys[k].value, values[k], sizeof keys[k].value);
    }
    write_keys(o, id, keys, count);
}

static void write_node(out *o, uint32_t index)
{
    static const uint32_t three[3] = { 0, FRAMES_END / 2u, FRAMES_END }, two[2] = { 0, FRAMES_END };
    /* rotations: the angle, then the axis */
    static const float rot[3][4] = { { 0.0f, 0, 0, 1.0f }, { 0.05f, 0, 0, 1.0f }, { -0.05f, 0, 0, 1.0f } };
    static const float scl[2][4] = { { 1.0f, 1.0f, 1.0f, 0 }, { 1.0f, 1.0f, 1.02f, 0 } };
    float pos[3][4] = { { 0, 0, 0, 0 }, { 0, 0, 0, 0 }, { 0, 0, 0, 0 } };
    char name[16];
    lib3dsc_value v;
    pos[1][2] = 1.0f + (float)(index % 7u) * 0.5f;
    object_name(index, name);
    begin(o, LIB3DSC_CHUNK_OBJECT_NODE_TAG, NULL);
    leaf(o, LIB3DSC_CHUNK_NODE_ID, &(lib3dsc_value){ .u16 = (uint16_t)index });
    v.node_hdr.name = name;
    v.node_hdr.flags1 = v.node_hdr.flags2 = 0;
    v.node_hdr.parent = 0xFFFF;
    leaf(o, LIB3DSC_CHUNK_NODE_HDR, &v);
    /* pivot and first keys at the origin: the vertices are stored in world
     * space with an identity mesh matrix */
    memset(&v, 0, sizeof v);
    leaf(o, LIB3DSC_CHUNK_PIVOT, &v);
    write_track(o, LIB3DSC_CHUNK_POS_TRACK_TAG, POS_KEYS, three, (const float (*)[4])pos);
    write_track(o, LIB3DSC_CHUNK_ROT_TRACK_TAG, ROT_KEYS, three, rot);
    write_track(o, LIB3DSC_CHUNK_SCL_TRACK_TAG, SCL_KEYS, two, scl);
    end(o);
}

/* ---- the real profile ------------------------------------------------------- */

/* Meshes drawn from the shape measured over the corpus (bench/shape.py,
 * bench/shape-corpus.json, the tables in bench/README.md), their sizes scaled
 * up to the 16-bit limits.  Every choice is a function of (seed, object
 * index), so an object's bytes are known before it is written (--size-mb).
 * Shares are drawn along Weyl sequences (index times an irrational step,
 * from a seeded offset): a run of n objects holds each share to within a few
 * objects rather than the sqrt(n) of independent draws, so small files have
 * the shape too (bench:gen_real checks 60-object files). */
#define REAL_MATERIALS 32u
#define REAL_MIN_VERTICES 2000.0
#define REAL_MAX_VERTICES 50000.0   /* faces stay below 65536 too */
#define REAL_PATCH 100.0            /* world units between object centres */
#define FACETED_SEGMENT 8u          /* quads per private-vertex patch of a faceted mesh */

/* Shares (bench/README.md, "The shape of real files"). */
#define SHARE_FACETED 0.36        /* meshes, every face mask 0 (of meshes >= 1000 vertices) */
#define SHARE_UV 0.92             /* meshes with UVs (of meshes >= 1000 vertices) */
#define SHARE_MULTI_MATERIAL 0.09 /* meshes of 2 or 3 materials */
#define SHARE_MATRIX 0.87         /* mesh matrix (and first keys) not the identity */
#define SHARE_ROTATED 0.81        /* first rotation key not zero */
#define SHARE_NONUNIFORM 0.03
#define SHARE_MIRROR 0.03
#define SHARE_PIVOT 0.01
#define SHARE_INSTANCED 0.16      /* meshes drawn by two nodes, both with instance names */
#define FACE_SHARE_MASK0 0.05     /* faces of smooth meshes with mask 0 */
#define FACE_SHARE_BITS 0.02      /* faces of smooth meshes with two bits */

/* Keys per track: (share, keys), the rest 1 key. */
typedef struct key_share { double share; uint32_t keys; } key_share;
static const key_share pos_keys[] = { { 0.018, 2 }, { 0.043, 5 }, { 0.009, 30 }, { 0.002, 150 } };
static const key_share rot_keys[] = { { 0.018, 2 }, { 0.041, 5 }, { 0.007, 30 }, { 0.004, 150 } };
static const key_share scl_keys[] = { { 0.014, 2 }, { 0.002, 5 } };
#define MAX_KEYS 150u

enum draw { D_OFFSET, D_FACETED, D_UV, D_MULTI, D_MATRIX, D_ROTATED, D_NONUNIFORM, D_MIRROR, D_PIVOT,
            D_INSTANCED, D_POS_KEYS, D_ROT_KEYS, D_SCL_KEYS, D_SIZE, D_GROUPS, D_DRAWS };

static uint64_t mix64(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/* uniform in [0, 1), a pure function of its arguments */
static double unit(uint32_t seed, uint32_t index, uint32_t what)
{
    uint64_t h = mix64(mix64(((uint64_t)seed << 32) | what) ^ index);
    return (double)(h >> 11) / 9007199254740992.0;
}

/* the Weyl sequence of draw `what` at object index: uniform, well spread */
static double spread(uint32_t seed, uint32_t index, enum draw what)
{
    /* fractional parts of square roots; faceted (sqrt 7) and size (sqrt 37) chosen
     * so that the faceted meshes' sizes spread as the others' do (their share of
     * faces within 0.06 of the share of meshes' weight from 40 objects on) */
    static const double step[D_DRAWS] = { 0, 0.64575131106, 0.41421356237, 0.23606797750, 0.75487766625,
                                          0.31662479036, 0.60555127546, 0.12310562562, 0.35889894354,
                                          0.79583152331, 0.58257569496, 0.61803398875, 0.38516480713,
                                          0.08276253030, 0.74456264654 };
    double x = unit(seed, 0, (uint32_t)what) + (double)index * step[what];
    return x - floor(x);
}

static int drawn(const params *p, uint32_t index, enum draw what, double share)
{
    return spread(p->seed, index, what) < share;
}

static uint32_t keys_of(const params *p, uint32_t index, enum draw what, const key_share *t, size_t n)
{
    double x = spread(p->seed, index, what), acc = 0;
    size_t k;
    for (k = 0; k < n; k++) {
        acc += t[k].share;
        if (x < acc)
            return t[k].keys;
    }
    return 1;
}

typedef struct real_layout {
    int faceted, uv, matrix, rotated, nonuniform, mirror, pivot, instanced;
    uint32_t columns;         /* vertices per row */
    uint32_t segment;         /* quads per patch across: columns - 1, or FACETED_SEGMENT */
    uint32_t bands;           /* bands of quad rows, each with its own vertices */
    uint32_t rows;            /* quad rows over all bands */
    uint32_t vertices, faces;
    uint32_t groups;          /* smoothing groups (smooth meshes) */
    uint32_t materials, material[3];
    uint32_t keys[3];         /* position, rotation, scale */
    double angle;
} real_layout;

/* quad rows of band b: 1 or 2 in a smooth mesh (a seam at each band's edge:
 * about 40% of the positions repeat, as measured), 1 in a faceted one */
static uint32_t band_rows(const params *p, uint32_t index, const real_layout *l, uint32_t b)
{
    return l->faceted ? 1u : 1u + (unit(p->seed, index, 1000u + b) < 0.5);
}

static void real_layout_object(const params *p, uint32_t index, real_layout *l)
{
    double v = REAL_MIN_VERTICES * pow(REAL_MAX_VERTICES / REAL_MIN_VERTICES, spread(p->seed, index, D_SIZE));
    uint32_t k, per_row;
    memset(l, 0, sizeof *l);
    l->faceted = drawn(p, index, D_FACETED, SHARE_FACETED);
    l->uv = drawn(p, index, D_UV, SHARE_UV);
    l->matrix = drawn(p, index, D_MATRIX, SHARE_MATRIX);
    l->rotated = l->matrix && drawn(p, index, D_ROTATED, SHARE_ROTATED / SHARE_MATRIX);
    l->nonuniform = drawn(p, index, D_NONUNIFORM, SHARE_NONUNIFORM);
    l->mirror = drawn(p, index, D_MIRROR, SHARE_MIRROR);
    l->pivot = drawn(p, index, D_PIVOT, SHARE_PIVOT);
    l->instanced = drawn(p, index, D_INSTANCED, SHARE_INSTANCED);
    l->angle = l->rotated ? (unit(p->seed, index, 2) - 0.5) * 6.0 : 0.0;
    l->columns = (uint32_t)sqrt(v);
    if (l->faceted) /* whole segments across */
        l->columns = 1u + FACETED_SEGMENT * (1u + (l->columns - 1u) / FACETED_SEGMENT);
    l->segment = l->faceted ? FACETED_SEGMENT : l->columns - 1u;
    per_row = (l->columns - 1u) / l->segment * (l->segment + 1u); /* vertices per vertex row */
    for (;;) {
        uint32_t h = band_rows(p, index, l, l->bands);
        uint32_t nv = l->vertices + per_row * (h + 1u), nf = l->faces + 2u * (l->columns - 1u) * h;
        if (l->bands && (nv > v || nv > 0xFFFFu || nf > 0xFFFFu))
            break;
        l->vertices = nv;
        l->faces = nf;
        l->rows += h;
        l->bands++;
    }
    /* 1-7 groups (7 rarer): with the two-bit faces between them 2g - 1 distinct masks,
     * 6.4 on average as measured */
    l->groups = l->faceted ? 0u : 1u + (uint32_t)(spread(p->seed, index, D_GROUPS) * 6.5);
    l->materials = drawn(p, index, D_MULTI, SHARE_MULTI_MATERIAL) ? 2u + (unit(p->seed, index, 4) < 0.3) : 1u;
    l->material[0] = (uint32_t)(unit(p->seed, index, 5) * REAL_MATERIALS);
    for (k = 1; k < l->materials; k++)
        l->material[k] = (l->material[0] + 11u * k) % REAL_MATERIALS;
    l->keys[0] = keys_of(p, index, D_POS_KEYS, pos_keys, sizeof pos_keys / sizeof pos_keys[0]);
    l->keys[1] = keys_of(p, index, D_ROT_KEYS, rot_keys, sizeof rot_keys / sizeof rot_keys[0]);
    l->keys[2] = keys_of(p, index, D_SCL_KEYS, scl_keys, sizeof scl_keys / sizeof scl_keys[0]);
}

/* Bands in order: 3 runs per material when a mesh has several (face-material
 * runs per material measured 1.15 on average, 91% of meshes having one). */
static uint32_t band_material(const real_layout *l, uint32_t b)
{
    return l->material[(uint64_t)b * 3u * l->materials / l->bands % l->materials];
}

/* Mask of face f (its band b): smooth meshes give each run of bands one
 * group bit, 2% of faces (but in the last group) the next group's bit too,
 * 5% mask 0. */
static uint32_t face_mask(const params *p, uint32_t index, const real_layout *l, uint32_t b, uint32_t f)
{
    uint32_t g, base = index % 32u;
    double x;
    if (l->faceted)
        return 0;
    x = unit(p->seed, index, 0x10000u + f);
    g = (uint32_t)((uint64_t)b * l->groups / l->bands);
    if (x < FACE_SHARE_MASK0)
        return 0;
    if (x < FACE_SHARE_MASK0 + FACE_SHARE_BITS && g + 1u < l->groups)
        return (1u << ((g + base) % 32u)) | (1u << ((g + 1u + base) % 32u));
    return 1u << ((g + base) % 32u);
}

static const char *real_material_name(uint32_t k, char *buf)
{
    sprintf(buf, "Mat%02u", (unsigned)k);
    return buf;
}

static void write_real_material(out *o, uint32_t k)
{
    material m;
    char name[16], map[16];
    m.name = real_material_name(k, name);
    sprintf(map, "TEX%02u.JPG", (unsigned)k);
    m.map = map;
    m.diffuse[0] = (uint8_t)(40u + 7u * k);
    m.diffuse[1] = (uint8_t)(200u - 5u * k);
    m.diffuse[2] = (uint8_t)(90u + 3u * k);
    m.shininess = (uint16_t)(k % 7u * 10u);
    write_material(o, &m);
}

/* Counts of what was written to the file (not to the measuring sink). */
typedef struct real_totals {
    uint64_t vertices, faces, texcoords, keys, groups;
    uint64_t uv_faces;          /* faces of meshes with UVs */
    uint64_t drawn_faces;       /* faces over the nodes drawing them */
    uint32_t nodes;
} real_totals;
static real_totals totals;

/* The object frame: rotation about z by the layout's angle, at the patch centre. */
static void real_frame(const params *p, uint32_t index, const real_layout *l, float m[12])
{
    uint32_t across = tiles_across(p->objects);
    double c = cos(l->angle), s = sin(l->angle);
    memcpy(m, identity, sizeof identity);
    if (!l->matrix)
        return;
    m[0] = (float)c, m[1] = (float)s;
    m[3] = (float)-s, m[4] = (float)c;
    m[9] = (float)((index % across + 0.5) * REAL_PATCH);
    m[10] = (float)((index / across + 0.5) * REAL_PATCH);
    m[11] = 0.0f;
}

static void write_real_object(out *o, const params *p, uint32_t index, bbox *box)
{
    real_layout l;
    char name[16];
    uint32_t across = tiles_across(p->objects);
    double x0 = (index % across) * REAL_PATCH, y0 = (index / across) * REAL_PATCH;
    double dx;
    float frame[12];
    lib3dsc_value v;
    elements *e;
    uint32_t b, q, r, c, s0, k, row0, first, f;

    real_layout_object(p, index, &l);
    dx = REAL_PATCH * 0.9 / (double)(l.columns - 1u);
    begin_object(o, index, name);

    /* vertices: band by band, patch by patch across, row by row */
    e = begin_array(o, LIB3DSC_CHUNK_POINT_ARRAY, l.vertices, F32, 3);
    for (b = 0, row0 = 0; b < l.bands; row0 += band_rows(p, index, &l, b), b++)
        for (s0 = 0; s0 + 1u < l.columns; s0 += l.segment)
            for (r = 0; r <= band_rows(p, index, &l, b); r++)
                for (c = s0; c <= s0 + l.segment; c++) {
                    uint32_t gx = c, gy = row0 + r;
                    double x = x0 + gx * dx, y = y0 + gy * dx;
                    float pt[3];
                    pt[0] = (float)x;
                    pt[1] = (float)y;
                    pt[2] = height(p->seed, x, y, gx + index * 1024u, gy);
                    if (o->f)
                        bbox_add(box, pt);
                    put_f32(e, pt);
                }
    elements_flush(e);
    end(o);

    if (l.uv) { /* each band its own strip of the atlas: the seams differ in v */
        e = begin_array(o, LIB3DSC_CHUNK_TEX_VERTS, l.vertices, F32, 2);
        for (b = 0; b < l.bands; b++) {
            uint32_t h = band_rows(p, index, &l, b);
            for (s0 = 0; s0 + 1u < l.columns; s0 += l.segment)
                for (r = 0; r <= h; r++)
                    for (c = s0; c <= s0 + l.segment; c++) {
                        float uv[2];
                        uv[0] = (float)c / (float)(l.columns - 1u);
                        uv[1] = (float)(b + (double)r / h * 0.9) / (float)l.bands;
                        put_f32(e, uv);
                    }
        }
        elements_flush(e);
        end(o);
    }

    real_frame(p, index, &l, frame);
    memcpy(v.matrix, frame, sizeof frame);
    leaf(o, LIB3DSC_CHUNK_MESH_MATRIX, &v);

    e = begin_array(o, LIB3DSC_CHUNK_FACE_ARRAY, l.faces, U16, 4);
    for (b = 0, first = 0; b < l.bands; b++) {
        uint32_t h = band_rows(p, index, &l, b), w = l.segment + 1u;
        for (s0 = 0; s0 + 1u < l.columns; s0 += l.segment, first += w * (h + 1u))
            for (q = 0; q < h; q++)
                for (c = 0; c < l.segment; c++) {
                    uint32_t tl = first + q * w + c;
                    put_quad(e, tl, tl + 1u, tl + w, tl + w + 1u);
                }
    }
    elements_flush(e);
    /* one face list per material, its bands' faces in rising order */
    for (k = 0; k < l.materials; k++) {
        char mname[16];
        uint32_t count = 0;
        for (b = 0; b < l.bands; b++)
            if (band_material(&l, b) == l.material[k])
                count += 2u * (l.columns - 1u) * band_rows(p, index, &l, b);
        if (!count)
            continue;
        v.mat_group.name = real_material_name(l.material[k], mname);
        v.mat_group.count = count;
        begin(o, LIB3DSC_CHUNK_MSH_MAT_GROUP, &v);
        e = elements_of(o, U16, 1);
        for (b = 0, f = 0; b < l.bands; b++) {
            uint32_t n = 2u * (l.columns - 1u) * band_rows(p, index, &l, b), i;
            if (band_material(&l, b) == l.material[k])
                for (i = 0; i < n; i++) {
                    uint16_t face = (uint16_t)(f + i);
                    put_u16(e, &face);
                }
            f += n;
        }
        elements_flush(e);
        end(o);
        if (o->f)
            totals.groups++;
    }
    e = begin_array(o, LIB3DSC_CHUNK_SMOOTH_GROUP, l.faces, U32, 1);
    for (b = 0, f = 0; b < l.bands; b++) {
        uint32_t n = 2u * (l.columns - 1u) * band_rows(p, index, &l, b), i;
        for (i = 0; i < n; i++, f++)
            put_u32(e, face_mask(p, index, &l, b, f));
    }
    elements_flush(e);
    end(o);
    end(o); /* FACE_ARRAY */
    end(o); /* N_TRI_OBJECT */
    end(o); /* NAMED_OBJECT */
    if (o->f) {
        totals.vertices += l.vertices;
        totals.faces += l.faces;
        totals.texcoords += l.uv ? l.vertices : 0u;
        totals.uv_faces += l.uv ? l.faces : 0u;
        totals.drawn_faces += (1u + (uint32_t)l.instanced) * (uint64_t)l.faces;
    }
}

/* count keys spread over the segment: key 0 holds v0, the others drift */
static void write_real_track(out *o, uint16_t id, uint32_t count, const float v0[4], const float step[4])
{
    static lib3dsc_key keys[MAX_KEYS];
    uint32_t k;
    int j;
    memset(keys, 0, sizeof keys);
    for (k = 0; k < count; k++) {
        keys[k].frame = count > 1u ? k * FRAMES_END / (count - 1u) : 0u;
        for (j = 0; j < 4; j++)
            keys[k].value[j] = k ? step[j] : v0[j];
    }
    if (id != LIB3DSC_CHUNK_ROT_TRACK_TAG) /* rotation keys are relative: the rest absolute */
        for (k = 1; k < count; k++)
            for (j = 0; j < 4; j++)
                keys[k].value[j] = v0[j] + (float)k * step[j];
    write_keys(o, id, keys, count);
    if (o->f)
        totals.keys += count;
}

/* The object's node (id 2 * index) and, for an instanced mesh, a second one
 * (id 2 * index + 1) drawing it 50 units higher; first keys reproduce the
 * mesh matrix (so the mesh is drawn where it is stored), but for the scale. */
static void write_real_nodes(out *o, const params *p, uint32_t index)
{
    real_layout l;
    char name[16], inst[16];
    float frame[12], pos[4] = { 0, 0, 0, 0 }, rot[4] = { 0, 0, 0, 1 }, scl[4] = { 1, 1, 1, 0 };
    static const float pos_step[4] = { 0, 0, 2.0f, 0 }, rot_step[4] = { 0.02f, 0, 0, 1 },
                       scl_step[4] = { 0.01f, 0.01f, 0.01f, 0 };
    lib3dsc_value v;
    uint32_t n;
    real_layout_object(p, index, &l);
    real_frame(p, index, &l, frame);
    object_name(index, name);
    pos[0] = frame[9], pos[1] = frame[10], pos[2] = frame[11];
    rot[0] = (float)l.angle;
    if (l.nonuniform)
        scl[2] = 1.3f;
    if (l.mirror)
        scl[0] = -1.0f;
    for (n = 0; n < 1u + (uint32_t)l.instanced; n++) {
        begin(o, LIB3DSC_CHUNK_OBJECT_NODE_TAG, NULL);
        leaf(o, LIB3DSC_CHUNK_NODE_ID, &(lib3dsc_value){ .u16 = (uint16_t)(2u * index + n) });
        v.node_hdr.name = name;
        v.node_hdr.flags1 = v.node_hdr.flags2 = 0;
        v.node_hdr.parent = 0xFFFF;
        leaf(o, LIB3DSC_CHUNK_NODE_HDR, &v);
        if (l.instanced) {
            sprintf(inst, "%s.%u", n ? "B" : "A", (unsigned)index % 100000u);
            leaf(o, LIB3DSC_CHUNK_INSTANCE_NAME, &(lib3dsc_value){ .str = inst });
        }
        memset(&v, 0, sizeof v);
        if (l.pivot)
            v.vec[0] = 5.0f, v.vec[1] = -3.0f, v.vec[2] = 1.0f;
        leaf(o, LIB3DSC_CHUNK_PIVOT, &v);
        pos[2] = frame[11] + 50.0f * (float)n;
        write_real_track(o, LIB3DSC_CHUNK_POS_TRACK_TAG, l.keys[0], pos, pos_step);
        write_real_track(o, LIB3DSC_CHUNK_ROT_TRACK_TAG, l.keys[1], rot, rot_step);
        write_real_track(o, LIB3DSC_CHUNK_SCL_TRACK_TAG, l.keys[2], scl, scl_step);
        end(o);
        if (o->f)
            totals.nodes++;
    }
}

static void write_file(out *o, const params *p, bbox *box)
{
    uint32_t i;
    lib3dsc_value v;
    begin(o, LIB3DSC_CHUNK_M3DMAGIC, NULL);
    leaf(o, LIB3DSC_CHUNK_M3D_VERSION, &(lib3dsc_value){ .u32 = 3 });
    begin(o, LIB3DSC_CHUNK_MDATA, NULL);
    leaf(o, LIB3DSC_CHUNK_MESH_VERSION, &(lib3dsc_value){ .u32 = 3 });
    leaf(o, LIB3DSC_CHUNK_MASTER_SCALE, &(lib3dsc_value){ .f32 = 1.0f });
    if (p->profile == REAL)
        for (i = 0; i < REAL_MATERIALS; i++)
            write_real_material(o, i);
    else
        for (i = 0; i < MATERIAL_COUNT; i++)
            write_material(o, &materials[i]);
    for (i = 0; i < p->objects; i++) {
        if (p->profile == REAL)
            write_real_object(o, p, i, box);
        else
            write_object(o, p, i, box);
    }
    end(o);
    begin(o, LIB3DSC_CHUNK_KFDATA, NULL);
    v.kfhdr.revision = 5;
    v.kfhdr.name = kf_name;
    v.kfhdr.anim_length = FRAMES_END;
    leaf(o, LIB3DSC_CHUNK_KFHDR, &v);
    v.kfseg.start = 0;
    v.kfseg.end = FRAMES_END;
    leaf(o, LIB3DSC_CHUNK_KFSEG, &v);
    for (i = 0; i < p->objects; i++) {
        if (p->profile == REAL)
            write_real_nodes(o, p, i);
        else
            write_node(o, i);
    }
    end(o);
    end(o);
}

/* ---- sizes, by writing into a sink that discards ------------------------- */

static out measuring;  /* a writer is 1 KiB: not on the stack */

/* Bytes of the file without its objects and nodes. */
static uint64_t frame_bytes(const params *p)
{
    params none = *p;
    bbox box;
    none.objects = 0;
    memset(&box, 0, sizeof box);
    out_init(&measuring, NULL);
    write_file(&measuring, &none, &box);
    return lib3dsc_writer_offset(&measuring.w);
}

/* Bytes object index and its node add to the file. */
static uint64_t object_bytes(const params *p, uint32_t index)
{
    bbox box;
    uint64_t before_object, after_object, before_node;
    memset(&box, 0, sizeof box);
    out_init(&measuring, NULL);
    begin(&measuring, LIB3DSC_CHUNK_M3DMAGIC, NULL);
    begin(&measuring, LIB3DSC_CHUNK_MDATA, NULL);
    before_object = lib3dsc_writer_offset(&measuring.w);
    if (p->profile == REAL)
        write_real_object(&measuring, p, index, &box);
    else
        write_object(&measuring, p, index, &box);
    after_object = lib3dsc_writer_offset(&measuring.w);
    end(&measuring);
    begin(&measuring, LIB3DSC_CHUNK_KFDATA, NULL);
    before_node = lib3dsc_writer_offset(&measuring.w);
    if (p->profile == REAL)
        write_real_nodes(&measuring, p, index);
    else
        write_node(&measuring, index);
    return (after_object - before_object) + (lib3dsc_writer_offset(&measuring.w) - before_node);
}

/* ---- command line ----------------------------------------------------------- */

static void usage(void)
{
    fputs("usage: gen3ds (--size-mb N | --objects N) [--profile tiles|real] [--strips N] [--columns N]\n"
          "              [--seed N] OUT\n"
          "  --size-mb N   pick the object count for about N MB (10^6 bytes)\n"
          "  --objects N   exactly N mesh objects\n"
          "  --profile P   tiles (default): identical terrain tiles at the 16-bit limits;\n"
          "                real: meshes drawn from the shape of real files (bench/README.md)\n"
          "  --strips N, --columns N  tiles: vertex bands per tile and vertices per band row\n"
          "                (default 127 x 258: 65532 vertices, 65278 faces per object)\n"
          "Prints the expected counts as one JSON line.\n", stderr);
}

static int parse_u32(const char *s, uint32_t *out)
{
    char *end;
    unsigned long v;
    errno = 0;
    v = strtoul(s, &end, 10);
    if (errno || *end || end == s || s[0] == '-' || v > 0xFFFFFFFFul)
        return -1;
    *out = (uint32_t)v;
    return 0;
}

int main(int argc, char **argv)
{
    params p;
    bbox box;
    uint32_t size_mb = 0, i;
    const char *out_path = NULL;
    static out o;
    static char buf[1u << 16];
    const lib3dsc_error *err;
    int a;
    uint64_t vertices = 0, faces = 0, groups = 0, total;

    memset(&p, 0, sizeof p);
    p.strips = DEFAULT_STRIPS;
    p.columns = DEFAULT_COLUMNS;
    p.seed = 1;
    for (a = 1; a < argc; a++) {
        uint32_t *dst = NULL;
        if (strcmp(argv[a], "--size-mb") == 0) dst = &size_mb;
        else if (strcmp(argv[a], "--objects") == 0) dst = &p.objects;
        else if (strcmp(argv[a], "--strips") == 0) dst = &p.strips;
        else if (strcmp(argv[a], "--columns") == 0) dst = &p.columns;
        else if (strcmp(argv[a], "--seed") == 0) dst = &p.seed;
        if (dst) {
            if (a + 1 >= argc || parse_u32(argv[a + 1], dst) != 0) {
                usage();
                return 2;
            }
            a++;
        } else if (strcmp(argv[a], "--profile") == 0 && a + 1 < argc &&
                   (strcmp(argv[a + 1], "tiles") == 0 || strcmp(argv[a + 1], "real") == 0)) {
            p.profile = strcmp(argv[a + 1], "real") == 0 ? REAL : TILES;
            a++;
        } else if (argv[a][0] == '-' && argv[a][1]) {
            usage();
            return 2;
        } else if (!out_path) {
            out_path = argv[a];
        } else {
            usage();
            return 2;
        }
    }
    if (!out_path || (!size_mb) == (!p.objects) || p.strips == 0 || p.columns < 2 ||
        (uint64_t)2u * p.strips * p.columns > 0xFFFFu) {
        if (out_path && p.strips && p.columns >= 2)
            fprintf(stderr, "gen3ds: give one of --size-mb and --objects; 2*strips*columns must be <= 65535\n");
        usage();
        return 2;
    }
    if (size_mb) {
        /* grow the scene until it reaches the target */
        uint64_t target = (uint64_t)size_mb * 1000000u;
        params q = p;
        q.objects = 0;
        total = frame_bytes(&q);
        while (total < target && q.objects < 0xFFFEu) {
            uint64_t more = object_bytes(&q, q.objects);
            if (total + more > target && total + more - target > target - total && q.objects > 0)
                break; /* closer without it */
            total += more;
            q.objects++;
        }
        p.objects = q.objects ? q.objects : 1u;
    }
    if (p.objects > (p.profile == REAL ? 0x7FFFu : 0xFFFEu)) {
        fprintf(stderr, "gen3ds: at most %u objects (node ids are 16-bit)\n", p.profile == REAL ? 0x7FFFu : 0xFFFEu);
        return 2;
    }
    total = frame_bytes(&p);
    for (i = 0; i < p.objects && total <= 0xFFFFFFFFu; i++)
        total += object_bytes(&p, i);
    if (total > 0xFFFFFFFFu) {
        fprintf(stderr, "gen3ds: %s%llu bytes do not fit a 32-bit chunk length\n",
                i < p.objects ? "over " : "", (unsigned long long)total);
        return 2;
    }

    out_init(&o, fopen(out_path, "wb"));
    if (!o.f) {
        fprintf(stderr, "gen3ds: %s: %s\n", out_path, strerror(errno));
        return 2;
    }
    setvbuf(o.f, buf, _IOFBF, sizeof buf);
    memset(&box, 0, sizeof box);
    write_file(&o, &p, &box);
    err = lib3dsc_writer_error(&o.w);
    if (err->code != LIB3DSC_OK) {
        char text[256];
        lib3dsc_format_error(err, text, sizeof text);
        fprintf(stderr, "gen3ds: %s: %s\n", out_path, text);
        fclose(o.f);
        return err->code == LIB3DSC_E_IO ? 2 : 3;
    }
    if (fclose(o.f) != 0) {
        fprintf(stderr, "gen3ds: %s: write error\n", out_path);
        return 2;
    }
    if (lib3dsc_writer_offset(&o.w) != total) {
        fprintf(stderr, "gen3ds: internal error: wrote %llu bytes, measured %llu\n",
                (unsigned long long)lib3dsc_writer_offset(&o.w), (unsigned long long)total);
        return 3;
    }
    if (p.profile == REAL) {
        printf("{\"bytes\": %llu, \"version\": 3, \"mesh_version\": 3, "
               "\"objects\": %lu, \"meshes\": %lu, \"vertices\": %llu, \"faces\": %llu, "
               "\"texcoords\": %llu, \"materials\": %u, \"maps\": %u, \"kf_nodes\": %lu, "
               "\"kf_keys\": %llu, \"frames\": [0, %u], "
               "\"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g], \"chunks\": %lu, "
               "\"material_groups\": %llu, \"seed\": %lu, \"profile\": \"real\", "
               "\"drawn_meshes\": %lu, \"drawn_faces\": %llu, \"uv_faces\": %llu}\n",
               (unsigned long long)total, (unsigned long)p.objects, (unsigned long)p.objects,
               (unsigned long long)totals.vertices, (unsigned long long)totals.faces,
               (unsigned long long)totals.texcoords, REAL_MATERIALS, REAL_MATERIALS,
               (unsigned long)totals.nodes, (unsigned long long)totals.keys, FRAMES_END,
               box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2], o.chunks,
               (unsigned long long)totals.groups, (unsigned long)p.seed, (unsigned long)totals.nodes,
               (unsigned long long)totals.drawn_faces, (unsigned long long)totals.uv_faces);
        return 0;
    }
    for (i = 0; i < p.objects; i++) {
        object_layout ol;
        layout_object(&p, i, &ol);
        vertices += ol.vertices;
        faces += ol.faces;
        groups += (ol.group_faces[0] != 0) + (ol.group_faces[1] != 0);
    }
    printf("{\"bytes\": %llu, \"version\": 3, \"mesh_version\": 3, "
           "\"objects\": %lu, \"meshes\": %lu, \"vertices\": %llu, \"faces\": %llu, "
           "\"texcoords\": %llu, \"materials\": %lu, \"maps\": %lu, \"kf_nodes\": %lu, "
           "\"kf_keys\": %llu, \"frames\": [0, %u], "
           "\"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g], \"chunks\": %lu, "
           "\"material_groups\": %llu, \"seed\": %lu}\n",
           (unsigned long long)total, (unsigned long)p.objects,
           (unsigned long)p.objects, (unsigned long long)vertices, (unsigned long long)faces,
           (unsigned long long)vertices, (unsigned long)MATERIAL_COUNT,
           (unsigned long)MATERIAL_COUNT, (unsigned long)p.objects,
           (unsigned long long)p.objects * (POS_KEYS + ROT_KEYS + SCL_KEYS), FRAMES_END,
           box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2], o.chunks,
           (unsigned long long)groups, (unsigned long)p.seed);
    return 0;
}
