/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gen3ds: write a large, realistic .3ds file for the benchmark.
 *
 * The scene is a terrain cut into square tiles, one mesh object per tile,
 * each tile as close to the 16-bit vertex and face limits as a grid allows
 * (the way exporters split big meshes).  Written through the core's writer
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

typedef struct params {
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
    object_name(index, name);
    v.str = name;
    begin(o, LIB3DSC_CHUNK_NAMED_OBJECT, &v);
    begin(o, LIB3DSC_CHUNK_N_TRI_OBJECT, NULL);

    v.count = ol.vertices;
    begin(o, LIB3DSC_CHUNK_POINT_ARRAY, &v);
    e = elements_of(o, F32, 3);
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

    v.count = ol.vertices;
    begin(o, LIB3DSC_CHUNK_TEX_VERTS, &v);
    e = elements_of(o, F32, 2);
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

    v.count = ol.faces;
    begin(o, LIB3DSC_CHUNK_FACE_ARRAY, &v);
    e = elements_of(o, U16, 4);
    for (s = 0; s < R; s++) {
        uint32_t base = s * 2u * C;
        for (c = 0; c + 1u < C; c++) {
            uint32_t tl = base + c, tr = tl + 1u, bl = tl + C, br = bl + 1u;
            /* edge bits: 4 AB, 2 BC, 1 CA visible; the diagonal is hidden */
            uint16_t upper[4], lower[4];
            upper[0] = (uint16_t)tl, upper[1] = (uint16_t)tr, upper[2] = (uint16_t)br, upper[3] = 6;
            lower[0] = (uint16_t)tl, lower[1] = (uint16_t)br, lower[2] = (uint16_t)bl, lower[3] = 3;
            put_u16(e, upper);
            put_u16(e, lower);
        }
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
    v.count = ol.faces;
    begin(o, LIB3DSC_CHUNK_SMOOTH_GROUP, &v);
    e = elements_of(o, U32, 1);
    for (s = 0; s < R; s++)
        for (c = 0; c < 2u * (C - 1u); c++)
            put_u32(e, (s & 1u) ? 0x2u : 0x1u);
    elements_flush(e);
    end(o);
    end(o); /* FACE_ARRAY */
    end(o); /* N_TRI_OBJECT */
    end(o); /* NAMED_OBJECT */
}

/* A track of count keys (no tension/continuity/bias/ease): key k at
 * frames[k] holds values[k]. */
static void write_track(out *o, uint16_t id, uint32_t count, const uint32_t *frames,
                        const float (*values)[4])
{
    lib3dsc_key keys[3];
    lib3dsc_value v;
    lib3dsc_array a;
    uint32_t k;
    memset(keys, 0, sizeof keys);
    for (k = 0; k < count; k++) {
        keys[k].frame = frames[k];
        memcpy(keys[k].value, values[k], sizeof keys[k].value);
    }
    memset(&v, 0, sizeof v);
    v.track.count = count;
    begin(o, id, &v);
    a.first = 0;
    a.count = a.total = count;
    a.data.keys = keys;
    lib3dsc_write_array(&o->w, &a);
    end(o);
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

static void write_file(out *o, const params *p, bbox *box)
{
    uint32_t i;
    lib3dsc_value v;
    begin(o, LIB3DSC_CHUNK_M3DMAGIC, NULL);
    leaf(o, LIB3DSC_CHUNK_M3D_VERSION, &(lib3dsc_value){ .u32 = 3 });
    begin(o, LIB3DSC_CHUNK_MDATA, NULL);
    leaf(o, LIB3DSC_CHUNK_MESH_VERSION, &(lib3dsc_value){ .u32 = 3 });
    leaf(o, LIB3DSC_CHUNK_MASTER_SCALE, &(lib3dsc_value){ .f32 = 1.0f });
    for (i = 0; i < MATERIAL_COUNT; i++)
        write_material(o, &materials[i]);
    for (i = 0; i < p->objects; i++)
        write_object(o, p, i, box);
    end(o);
    begin(o, LIB3DSC_CHUNK_KFDATA, NULL);
    v.kfhdr.revision = 5;
    v.kfhdr.name = kf_name;
    v.kfhdr.anim_length = FRAMES_END;
    leaf(o, LIB3DSC_CHUNK_KFHDR, &v);
    v.kfseg.start = 0;
    v.kfseg.end = FRAMES_END;
    leaf(o, LIB3DSC_CHUNK_KFSEG, &v);
    for (i = 0; i < p->objects; i++)
        write_node(o, i);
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
    write_object(&measuring, p, index, &box);
    after_object = lib3dsc_writer_offset(&measuring.w);
    end(&measuring);
    begin(&measuring, LIB3DSC_CHUNK_KFDATA, NULL);
    before_node = lib3dsc_writer_offset(&measuring.w);
    write_node(&measuring, index);
    return (after_object - before_object) + (lib3dsc_writer_offset(&measuring.w) - before_node);
}

/* ---- command line ----------------------------------------------------------- */

static void usage(void)
{
    fputs("usage: gen3ds (--size-mb N | --objects N) [--strips N] [--columns N] [--seed N] OUT\n"
          "  --size-mb N   pick the object count for about N MB (10^6 bytes)\n"
          "  --objects N   exactly N mesh objects\n"
          "  --strips N, --columns N  vertex bands per tile and vertices per band row\n"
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
    if (p.objects > 0xFFFEu) {
        fprintf(stderr, "gen3ds: at most 65534 objects (node ids are 16-bit)\n");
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
