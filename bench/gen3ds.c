/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * gen3ds: write a large, realistic .3ds file for the benchmark.
 *
 * The scene is a terrain cut into square tiles, one mesh object per tile,
 * each tile as close to the 16-bit vertex and face limits as a grid allows
 * (the way exporters split big meshes).  Every chunk length is computed
 * from the counts before anything is written, so the file is streamed out
 * through a small buffer whatever its size.  Output is a pure function of
 * the options (fixed seed by default).
 *
 * Prints one JSON line with the counts a reader must find, in the terms of
 * `3dsc info --json` (plus material_groups and bytes).
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json.h"

#define CH 6u /* chunk header: u16 id, u32 length */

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

/* ---- output ------------------------------------------------------------ */

typedef struct writer {
    FILE *f;
    unsigned char buf[1u << 16];
    size_t n;
    uint64_t total;
    unsigned long chunks;
    int failed;
} writer;

static void w_flush(writer *w)
{
    if (w->n && fwrite(w->buf, 1, w->n, w->f) != w->n)
        w->failed = 1;
    w->n = 0;
}

static void w_room(writer *w, size_t k)
{
    if (w->n + k > sizeof w->buf)
        w_flush(w);
}

static void w_u8(writer *w, uint8_t v)
{
    w_room(w, 1);
    w->buf[w->n++] = v;
    w->total++;
}

static void w_u16(writer *w, uint16_t v)
{
    w_room(w, 2);
    w->buf[w->n++] = (unsigned char)(v & 0xFFu);
    w->buf[w->n++] = (unsigned char)(v >> 8);
    w->total += 2;
}

static void w_u32(writer *w, uint32_t v)
{
    w_room(w, 4);
    w->buf[w->n++] = (unsigned char)(v & 0xFFu);
    w->buf[w->n++] = (unsigned char)((v >> 8) & 0xFFu);
    w->buf[w->n++] = (unsigned char)((v >> 16) & 0xFFu);
    w->buf[w->n++] = (unsigned char)(v >> 24);
    w->total += 4;
}

static void w_f32(writer *w, float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    w_u32(w, u);
}

static void w_strz(writer *w, const char *s)
{
    do
        w_u8(w, (uint8_t)*s);
    while (*s++);
}

static void w_chunk(writer *w, uint16_t id, uint64_t length)
{
    w_u16(w, id);
    w_u32(w, (uint32_t)length);
    w->chunks++;
}

/* ---- sizes (whole chunks, header included) ------------------------------ */

static uint64_t strz_size(const char *s)
{
    return (uint64_t)strlen(s) + 1u;
}

static uint64_t material_size(const material *m)
{
    uint64_t colour = CH + CH + 3u;   /* A010/A020/A030 holding 0011 */
    uint64_t percent = CH + CH + 2u;  /* A040 holding 0030 */
    uint64_t texmap = CH + (CH + 2u) + (CH + strz_size(m->map));
    return CH + (CH + strz_size(m->name)) + 3u * colour + percent + texmap;
}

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

static uint64_t faces_size(const object_layout *o)
{
    uint64_t s = CH + 2u + 8u * (uint64_t)o->faces;
    int g;
    for (g = 0; g < 2; g++)
        if (o->group_faces[g])
            s += CH + strz_size(o->group_mat[g]->name) + 2u + 2u * (uint64_t)o->group_faces[g];
    return s + CH + 4u * (uint64_t)o->faces;
}

static uint64_t mesh_size(const object_layout *o)
{
    return CH + (CH + 2u + 12u * (uint64_t)o->vertices) + (CH + 2u + 8u * (uint64_t)o->vertices) +
           (CH + 48u) + faces_size(o);
}

static uint64_t object_size(const params *p, uint32_t index)
{
    object_layout o;
    char name[16];
    layout_object(p, index, &o);
    object_name(index, name);
    return CH + strz_size(name) + mesh_size(&o);
}

static uint64_t track_size(uint32_t keys, uint32_t floats)
{
    return CH + 2u + 8u + 4u + (uint64_t)keys * (4u + 2u + 4u * floats);
}

static uint64_t node_size(uint32_t index)
{
    char name[16];
    object_name(index, name);
    return CH + (CH + 2u) + (CH + strz_size(name) + 6u) + (CH + 12u) + track_size(POS_KEYS, 3) +
           track_size(ROT_KEYS, 4) + track_size(SCL_KEYS, 3);
}

typedef struct sizes {
    uint64_t materials, objects, nodes, mdata, kf, root;
} sizes;

static void compute_sizes(const params *p, sizes *s)
{
    uint32_t i;
    memset(s, 0, sizeof *s);
    for (i = 0; i < MATERIAL_COUNT; i++)
        s->materials += material_size(&materials[i]);
    for (i = 0; i < p->objects; i++) {
        s->objects += object_size(p, i);
        s->nodes += node_size(i);
    }
    s->mdata = CH + (CH + 4u) + (CH + 4u) + s->materials + s->objects;
    s->kf = CH + (CH + 2u + strz_size(kf_name) + 4u) + (CH + 8u) + s->nodes;
    s->root = CH + (CH + 4u) + s->mdata + s->kf;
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

static void write_colour(writer *w, uint16_t id, const uint8_t *rgb)
{
    w_chunk(w, id, CH + CH + 3u);
    w_chunk(w, 0x0011, CH + 3u);
    w_u8(w, rgb[0]);
    w_u8(w, rgb[1]);
    w_u8(w, rgb[2]);
}

static void write_material(writer *w, const material *m)
{
    uint8_t ambient[3], specular[3] = { 229, 229, 229 };
    int k;
    for (k = 0; k < 3; k++)
        ambient[k] = (uint8_t)(m->diffuse[k] / 3u);
    w_chunk(w, 0xAFFF, material_size(m));
    w_chunk(w, 0xA000, CH + strz_size(m->name));
    w_strz(w, m->name);
    write_colour(w, 0xA010, ambient);
    write_colour(w, 0xA020, m->diffuse);
    write_colour(w, 0xA030, specular);
    w_chunk(w, 0xA040, CH + CH + 2u);
    w_chunk(w, 0x0030, CH + 2u);
    w_u16(w, m->shininess);
    w_chunk(w, 0xA200, CH + (CH + 2u) + (CH + strz_size(m->map)));
    w_chunk(w, 0x0030, CH + 2u); /* map strength */
    w_u16(w, 100);
    w_chunk(w, 0xA300, CH + strz_size(m->map));
    w_strz(w, m->map);
}

/* X, Y, Z axes and origin: vertices are stored in world space */
static const float identity[12] = { 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 };

static void write_object(writer *w, const params *p, uint32_t index, bbox *box)
{
    object_layout o;
    char name[16];
    uint32_t across = tiles_across(p->objects);
    uint32_t tx = index % across, ty = index / across;
    uint32_t C = p->columns, R = p->strips, s, r, c;
    double dx = TILE_SIZE / (double)(C - 1u), dy = TILE_SIZE / (double)R;
    int g;

    layout_object(p, index, &o);
    object_name(index, name);
    w_chunk(w, 0x4000, object_size(p, index));
    w_strz(w, name);
    w_chunk(w, 0x4100, mesh_size(&o));

    w_chunk(w, 0x4110, CH + 2u + 12u * (uint64_t)o.vertices);
    w_u16(w, (uint16_t)o.vertices);
    for (s = 0; s < R; s++)
        for (r = 0; r < 2u; r++)
            for (c = 0; c < C; c++) {
                uint32_t gx = tx * (C - 1u) + c, gy = ty * R + s + r;
                float v[3];
                v[0] = (float)(gx * dx);
                v[1] = (float)(gy * dy);
                v[2] = height(p->seed, gx * dx, gy * dy, gx, gy);
                bbox_add(box, v);
                w_f32(w, v[0]);
                w_f32(w, v[1]);
                w_f32(w, v[2]);
            }

    w_chunk(w, 0x4140, CH + 2u + 8u * (uint64_t)o.vertices);
    w_u16(w, (uint16_t)o.vertices);
    for (s = 0; s < R; s++)
        for (r = 0; r < 2u; r++)
            for (c = 0; c < C; c++) {
                w_f32(w, (float)c / (float)(C - 1u));
                w_f32(w, (float)(s + r) / (float)R);
            }

    w_chunk(w, 0x4160, CH + 48u);
    for (c = 0; c < 12u; c++)
        w_f32(w, identity[c]);

    w_chunk(w, 0x4120, faces_size(&o));
    w_u16(w, (uint16_t)o.faces);
    for (s = 0; s < R; s++) {
        uint32_t base = s * 2u * C;
        for (c = 0; c + 1u < C; c++) {
            uint32_t tl = base + c, tr = tl + 1u, bl = tl + C, br = bl + 1u;
            /* edge bits: 4 AB, 2 BC, 1 CA visible; the diagonal is hidden */
            w_u16(w, (uint16_t)tl); w_u16(w, (uint16_t)tr); w_u16(w, (uint16_t)br); w_u16(w, 6);
            w_u16(w, (uint16_t)tl); w_u16(w, (uint16_t)br); w_u16(w, (uint16_t)bl); w_u16(w, 3);
        }
    }
    /* material A on even strips, B on odd ones: interleaved face lists */
    for (g = 0; g < 2; g++) {
        uint32_t per_strip = 2u * (C - 1u), f;
        if (!o.group_faces[g])
            continue;
        w_chunk(w, 0x4130, CH + strz_size(o.group_mat[g]->name) + 2u + 2u * (uint64_t)o.group_faces[g]);
        w_strz(w, o.group_mat[g]->name);
        w_u16(w, (uint16_t)o.group_faces[g]);
        for (s = (uint32_t)g; s < R; s += 2u)
            for (f = 0; f < per_strip; f++)
                w_u16(w, (uint16_t)(s * per_strip + f));
    }
    w_chunk(w, 0x4150, CH + 4u * (uint64_t)o.faces);
    for (s = 0; s < R; s++)
        for (c = 0; c < 2u * (C - 1u); c++)
            w_u32(w, (s & 1u) ? 0x2u : 0x1u);
}

static void write_key_head(writer *w, uint32_t frame)
{
    w_u32(w, frame);
    w_u16(w, 0); /* no tension/continuity/bias/ease */
}

static void write_track_head(writer *w, uint16_t id, uint32_t keys, uint32_t floats)
{
    w_chunk(w, id, track_size(keys, floats));
    w_u16(w, 0);
    w_u32(w, 0);
    w_u32(w, 0);
    w_u32(w, keys);
}

static void write_node(writer *w, uint32_t index)
{
    char name[16];
    float lift = 1.0f + (float)(index % 7u) * 0.5f;
    object_name(index, name);
    w_chunk(w, 0xB002, node_size(index));
    w_chunk(w, 0xB030, CH + 2u);
    w_u16(w, (uint16_t)index);
    w_chunk(w, 0xB010, CH + strz_size(name) + 6u);
    w_strz(w, name);
    w_u16(w, 0);
    w_u16(w, 0);
    w_u16(w, 0xFFFF);
    /* pivot and first keys at the origin: the vertices are stored in world
     * space with an identity mesh matrix */
    w_chunk(w, 0xB013, CH + 12u);
    w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, 0.0f);

    write_track_head(w, 0xB020, POS_KEYS, 3);
    write_key_head(w, 0); w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, 0.0f);
    write_key_head(w, FRAMES_END / 2u); w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, lift);
    write_key_head(w, FRAMES_END); w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, 0.0f);

    write_track_head(w, 0xB021, ROT_KEYS, 4);
    write_key_head(w, 0); w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, 1.0f);
    write_key_head(w, FRAMES_END / 2u); w_f32(w, 0.05f); w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, 1.0f);
    write_key_head(w, FRAMES_END); w_f32(w, -0.05f); w_f32(w, 0.0f); w_f32(w, 0.0f); w_f32(w, 1.0f);

    write_track_head(w, 0xB022, SCL_KEYS, 3);
    write_key_head(w, 0); w_f32(w, 1.0f); w_f32(w, 1.0f); w_f32(w, 1.0f);
    write_key_head(w, FRAMES_END); w_f32(w, 1.0f); w_f32(w, 1.0f); w_f32(w, 1.02f);
}

static int write_file(writer *w, const params *p, const sizes *sz, bbox *box)
{
    uint32_t i;
    w_chunk(w, 0x4D4D, sz->root);
    w_chunk(w, 0x0002, CH + 4u);
    w_u32(w, 3);
    w_chunk(w, 0x3D3D, sz->mdata);
    w_chunk(w, 0x3D3E, CH + 4u);
    w_u32(w, 3);
    w_chunk(w, 0x0100, CH + 4u);
    w_f32(w, 1.0f);
    for (i = 0; i < MATERIAL_COUNT; i++)
        write_material(w, &materials[i]);
    for (i = 0; i < p->objects; i++)
        write_object(w, p, i, box);
    w_chunk(w, 0xB000, sz->kf);
    w_chunk(w, 0xB00A, CH + 2u + strz_size(kf_name) + 4u);
    w_u16(w, 5);
    w_strz(w, kf_name);
    w_u32(w, FRAMES_END);
    w_chunk(w, 0xB008, CH + 8u);
    w_u32(w, 0);
    w_u32(w, FRAMES_END);
    for (i = 0; i < p->objects; i++)
        write_node(w, i);
    w_flush(w);
    return w->failed ? -1 : 0;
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
    sizes sz;
    bbox box;
    uint32_t size_mb = 0, i;
    const char *out_path = NULL;
    static writer w;
    int a;
    uint64_t vertices = 0, faces = 0, groups = 0;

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
        uint64_t target = (uint64_t)size_mb * 1000000u, total;
        params q = p;
        q.objects = 0;
        compute_sizes(&q, &sz);
        total = sz.root;
        while (total < target && q.objects < 0xFFFEu) {
            uint64_t more = object_size(&q, q.objects) + node_size(q.objects);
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
    compute_sizes(&p, &sz);
    if (sz.root > 0xFFFFFFFFu) {
        fprintf(stderr, "gen3ds: %llu bytes do not fit a 32-bit chunk length\n",
                (unsigned long long)sz.root);
        return 2;
    }

    w.f = fopen(out_path, "wb");
    if (!w.f) {
        fprintf(stderr, "gen3ds: %s: %s\n", out_path, strerror(errno));
        return 2;
    }
    memset(&box, 0, sizeof box);
    if (write_file(&w, &p, &sz, &box) != 0 || fclose(w.f) != 0) {
        fprintf(stderr, "gen3ds: %s: write error\n", out_path);
        return 2;
    }
    if (w.total != sz.root) {
        fprintf(stderr, "gen3ds: internal error: wrote %llu bytes, planned %llu\n",
                (unsigned long long)w.total, (unsigned long long)sz.root);
        return 3;
    }
    for (i = 0; i < p.objects; i++) {
        object_layout o;
        layout_object(&p, i, &o);
        vertices += o.vertices;
        faces += o.faces;
        groups += (o.group_faces[0] != 0) + (o.group_faces[1] != 0);
    }
    fputs("{\"file\": ", stdout);
    json_string(out_path);
    printf(", \"bytes\": %llu, \"version\": 3, \"mesh_version\": 3, "
           "\"objects\": %lu, \"meshes\": %lu, \"vertices\": %llu, \"faces\": %llu, "
           "\"texcoords\": %llu, \"materials\": %lu, \"maps\": %lu, \"kf_nodes\": %lu, "
           "\"kf_keys\": %llu, \"frames\": [0, %u], "
           "\"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g], \"chunks\": %lu, "
           "\"material_groups\": %llu, \"seed\": %lu}\n",
           (unsigned long long)w.total, (unsigned long)p.objects,
           (unsigned long)p.objects, (unsigned long long)vertices, (unsigned long long)faces,
           (unsigned long long)vertices, (unsigned long)MATERIAL_COUNT,
           (unsigned long)MATERIAL_COUNT, (unsigned long)p.objects,
           (unsigned long long)p.objects * (POS_KEYS + ROT_KEYS + SCL_KEYS), FRAMES_END,
           box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2], w.chunks,
           (unsigned long long)groups, (unsigned long)p.seed);
    return 0;
}
