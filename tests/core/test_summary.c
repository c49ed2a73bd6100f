/* SPDX-License-Identifier: BSD-3-Clause */
/* lib3dsc_summary: every field on hand-made bytes, whatever the feed size;
 * the info record (lib3dsc_info: drawn counts, current frame, warnings'
 * texts, out of memory) and the root checks;
 * and the reference counts and bounds of data/expected.jsonl (made with
 * lib3ds 1.3) for every file listed there.  Placement: as stored (the
 * summary's bbox is over the vertices as the file stores them; the drawn_*
 * fields are checked by tool:reference and cxx:placement).
 *
 * usage: test_summary DATA_DIR */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

static lib3dsc_action on_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_summary_event((lib3dsc_summary *)user, ev);
}

/* Parse data in pieces of piece bytes (0: whole) into s. */
static lib3dsc_status summarise(const void *data, size_t len, size_t piece, lib3dsc_summary *s)
{
    lib3dsc_parser p;
    lib3dsc_summary_init(s);
    lib3dsc_init(&p, NULL, on_event, s);
    return tk_feed_all(&p, data, len, piece);
}

static void put_floats(tk_buf *b, const float *f, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; i++)
        tk_f32(b, f[i]);
}

/* Seven vertices (one group of four and a tail of three), the box of
 * which is [-3, -2, -7] .. [6, 5, 4]. */
static const float points[7][3] = {
    {1, 2, 3}, {-3, 0, 0}, {0, 5, -7}, {6, 1, 1}, {0.5f, -2, 4}, {2, 2, 2}, {0, 0, 0},
};

static void build_scene(tk_buf *b)
{
    static const float camera[8] = {1, 2, 3, 4, 5, 6, 0, 35};
    static const float spot[5] = {0, 0, 0, 30, 45};
    unsigned i;
    tk_init(b);
    tk_begin(b, LIB3DSC_CHUNK_M3DMAGIC);
    tk_begin(b, LIB3DSC_CHUNK_M3D_VERSION); tk_u32(b, 3); tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_MDATA);
    tk_begin(b, LIB3DSC_CHUNK_MESH_VERSION); tk_u32(b, 7); tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_MAT_ENTRY);
    tk_begin(b, LIB3DSC_CHUNK_MAT_NAME); tk_str(b, "red"); tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_MAT_TEXMAP);
    tk_begin(b, LIB3DSC_CHUNK_MAT_MAPNAME); tk_str(b, "red.png"); tk_end(b);
    tk_end(b);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_NAMED_OBJECT); tk_str(b, "box");
    tk_begin(b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    tk_begin(b, LIB3DSC_CHUNK_POINT_ARRAY); tk_u16(b, 7);
    for (i = 0; i < 7; i++)
        put_floats(b, points[i], 3);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_TEX_VERTS); tk_u16(b, 7);
    for (i = 0; i < 14; i++)
        tk_f32(b, 0.5f);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_FACE_ARRAY); tk_u16(b, 2);
    tk_u16(b, 0); tk_u16(b, 1); tk_u16(b, 2); tk_u16(b, 7);
    tk_u16(b, 3); tk_u16(b, 4); tk_u16(b, 5); tk_u16(b, 7);
    tk_end(b);
    tk_end(b);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_NAMED_OBJECT); tk_str(b, "cam");
    tk_begin(b, LIB3DSC_CHUNK_N_CAMERA); put_floats(b, camera, 8); tk_end(b);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_NAMED_OBJECT); tk_str(b, "lamp");
    tk_begin(b, LIB3DSC_CHUNK_N_DIRECT_LIGHT); put_floats(b, spot, 3);
    tk_begin(b, LIB3DSC_CHUNK_DL_SPOTLIGHT); put_floats(b, spot, 5); tk_end(b);
    tk_end(b);
    tk_end(b);
    tk_begin(b, 0x7ABC); tk_u32(b, 0xDEADBEEFu); tk_end(b); /* unknown */
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_KFDATA);
    tk_begin(b, LIB3DSC_CHUNK_KFSEG); tk_u32(b, 5); tk_u32(b, 95); tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_OBJECT_NODE_TAG);
    tk_node_hdr(b, "box", 0, 0, 0xFFFF);
    tk_begin(b, LIB3DSC_CHUNK_POS_TRACK_TAG);
    tk_u16(b, 0); tk_u32(b, 0); tk_u32(b, 0); tk_u32(b, 2);
    for (i = 0; i < 2; i++) {
        tk_u32(b, 10 * i); tk_u16(b, 0);
        tk_f32(b, 1); tk_f32(b, 2); tk_f32(b, 3);
    }
    tk_end(b);
    tk_end(b);
    tk_end(b);
    tk_end(b);
}

static void check_scene(const lib3dsc_summary *s)
{
    static const float box[6] = {-3, -2, -7, 6, 5, 4}; /* of points[] */
    unsigned k;
    CHECK_EQ_INT(s->root, LIB3DSC_CHUNK_M3DMAGIC);
    CHECK_EQ_INT(s->has_version, 1);
    CHECK_EQ_INT(s->version, 3);
    CHECK_EQ_INT(s->has_mesh_version, 1);
    CHECK_EQ_INT(s->mesh_version, 7);
    CHECK_EQ_INT(s->objects, 3);
    CHECK_EQ_INT(s->meshes, 1);
    CHECK_EQ_INT(s->vertices, 7);
    CHECK_EQ_INT(s->faces, 2);
    CHECK_EQ_INT(s->texcoords, 7);
    CHECK_EQ_INT(s->materials, 1);
    CHECK_EQ_INT(s->maps, 1);
    CHECK_EQ_INT(s->cameras, 1);
    CHECK_EQ_INT(s->lights, 1);
    CHECK_EQ_INT(s->spotlights, 1);
    CHECK_EQ_INT(s->kf_nodes, 1);
    CHECK_EQ_INT(s->kf_keys, 2);
    CHECK_EQ_INT(s->has_frames, 1);
    CHECK_EQ_INT(s->frames[0], 5);
    CHECK_EQ_INT(s->frames[1], 95);
    CHECK_EQ_INT(s->has_bbox, 1);
    for (k = 0; k < 6; k++)
        CHECK_EQ_FLOAT(s->bbox[k], box[k]);
    /* 4D4D 0002 3D3D 3D3E AFFF A000 A200 A300 4000 4100 4110 4140 4120
     * 4000 4700 4000 4600 4610 7ABC B000 B008 B002 B010 B020 */
    CHECK_EQ_INT(s->chunks, 24);
    CHECK_EQ_INT(s->unknown_chunks, 1);
    CHECK_EQ_INT(s->warnings, 0);
}

static void test_scene(void)
{
    CASE_BEGIN;
    tk_buf b;
    lib3dsc_summary whole, bytewise;
    build_scene(&b);
    CHECK_EQ_INT(summarise(b.data, b.len, 0, &whole), LIB3DSC_OK);
    check_scene(&whole);
    CHECK_EQ_INT(summarise(b.data, b.len, 1, &bytewise), LIB3DSC_OK);
    check_scene(&bytewise);
    tk_free(&b);
    CASE_END("every field of a hand-made scene, whole and byte by byte");
}

/* A lenient parse counts its warnings; what it dropped is not counted. */
static void test_warnings(void)
{
    CASE_BEGIN;
    tk_buf b;
    lib3dsc_summary s;
    tk_open_object(&b, "quad");
    tk_begin(&b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    tk_begin(&b, LIB3DSC_CHUNK_POINT_ARRAY); tk_u16(&b, 1);
    tk_f32(&b, 1); tk_f32(&b, 2); tk_f32(&b, 3);
    tk_u8(&b, 0xEE); /* a byte after the data: a warning */
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_POINT_ARRAY); tk_u16(&b, 0); tk_end(&b); /* misplaced in 3D3D */
    tk_end(&b);
    tk_end(&b);
    CHECK_EQ_INT(summarise(b.data, b.len, 0, &s), LIB3DSC_OK);
    CHECK_EQ_INT(s.warnings, 2);
    CHECK_EQ_INT(s.vertices, 1);
    CHECK_EQ_INT(s.chunks, 6);
    CHECK_EQ_INT(s.unknown_chunks, 1);
    CHECK_EQ_INT(s.has_version, 0);
    CHECK_EQ_INT(s.has_mesh_version, 0);
    CHECK_EQ_INT(s.has_frames, 0);
    CHECK_EQ_FLOAT(s.bbox[0], 1);
    CHECK_EQ_FLOAT(s.bbox[5], 3);
    tk_free(&b);
    CASE_END("warnings counted, misplaced chunks unknown");
}

static void test_empty(void)
{
    CASE_BEGIN;
    lib3dsc_summary s;
    static const uint8_t not_3ds[6] = {0x12, 0x34, 6, 0, 0, 0};
    CHECK_EQ_INT(summarise(not_3ds, sizeof not_3ds, 0, &s), LIB3DSC_E_NOT_3DS);
    CHECK_EQ_INT(s.root, 0);
    CHECK_EQ_INT(s.chunks, 0);
    CHECK_EQ_INT(s.has_bbox, 0);
    lib3dsc_summary_init(NULL); /* harmless */
    CASE_END("nothing counted before the first chunk");
}

/* ---- the info record (lib3dsc_info) ---------------------------------- */

/* An allocator that counts live blocks and fails from its limit-th call on. */
typedef struct counted {
    unsigned long calls, limit, live;
} counted;

static void *counted_grow(void *ctx, void *ptr, size_t size)
{
    counted *c = (counted *)ctx;
    void *q;
    if (size == 0) {
        c->live -= ptr != NULL;
        free(ptr);
        return NULL;
    }
    if (c->calls++ >= c->limit)
        return NULL;
    q = realloc(ptr, size);
    if (q && !ptr)
        c->live++;
    return q;
}

static lib3dsc_action info_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_info_event((lib3dsc_info *)user, ev);
}

static lib3dsc_status read_info(const tk_buf *b, size_t piece, lib3dsc_info *in)
{
    lib3dsc_parser p;
    lib3dsc_status st;
    lib3dsc_init(&p, NULL, info_event, in);
    st = tk_feed_all(&p, b->data, b->len, piece);
    lib3dsc_info_end(in);
    return st;
}

static void add_mesh(tk_buf *b, const char *name, unsigned vertices, unsigned faces)
{
    unsigned i;
    tk_begin(b, LIB3DSC_CHUNK_NAMED_OBJECT);
    tk_str(b, name);
    tk_begin(b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    tk_begin(b, LIB3DSC_CHUNK_POINT_ARRAY);
    tk_u16(b, vertices);
    for (i = 0; i < 3 * vertices; i++)
        tk_f32(b, (float)i);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_FACE_ARRAY);
    tk_u16(b, faces);
    for (i = 0; i < faces; i++) {
        tk_u16(b, 0); tk_u16(b, 1); tk_u16(b, 2); tk_u16(b, 7);
    }
    tk_end(b);
    tk_end(b);
    tk_end(b);
}

/* A keyframer node; hide_frames: the keys of its hide track (n < 0: none). */
static void add_node(tk_buf *b, unsigned tag, unsigned id, const char *name, const uint32_t *hide_frames, int n)
{
    int k;
    tk_begin(b, tag);
    tk_begin(b, LIB3DSC_CHUNK_NODE_ID); tk_u16(b, id); tk_end(b);
    tk_node_hdr(b, name, 0, 0, 0xFFFF);
    if (n >= 0) {
        tk_begin(b, LIB3DSC_CHUNK_HIDE_TRACK_TAG);
        tk_u16(b, 0); tk_u32(b, 0); tk_u32(b, 0); tk_u32(b, (uint32_t)n);
        for (k = 0; k < n; k++) {
            tk_u32(b, hide_frames[k]);
            tk_u16(b, 0);
        }
        tk_end(b);
    }
    tk_end(b);
}

/* Meshes A (3 vertices, 1 face), B (4, 2) and a second A (5, 0); object
 * nodes A (drawn), A hidden at frame 0, A with two keys on frame 0 (the
 * second replaces the first: hidden), $$$DUMMY, A hidden from frame 5 only
 * (drawn); a camera node named B (not an object node: B is drawn as
 * stored); KFCURTIME 101 frames in ticks. */
static void info_scene(tk_buf *b)
{
    static const uint32_t at0[1] = {0}, twice0[2] = {0, 0}, at5[1] = {5};
    tk_open_mdata(b);
    add_mesh(b, "A", 3, 1);
    add_mesh(b, "B", 4, 2);
    add_mesh(b, "A", 5, 0);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_KFDATA);
    tk_begin(b, LIB3DSC_CHUNK_KFSEG); tk_u32(b, 0); tk_u32(b, 100); tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_KFCURTIME); tk_u32(b, 101 * 160); tk_end(b);
    add_node(b, LIB3DSC_CHUNK_OBJECT_NODE_TAG, 0, "A", NULL, -1);
    add_node(b, LIB3DSC_CHUNK_OBJECT_NODE_TAG, 1, "A", at0, 1);
    add_node(b, LIB3DSC_CHUNK_OBJECT_NODE_TAG, 2, "A", twice0, 2);
    add_node(b, LIB3DSC_CHUNK_OBJECT_NODE_TAG, 3, "$$$DUMMY", NULL, -1);
    add_node(b, LIB3DSC_CHUNK_OBJECT_NODE_TAG, 4, "A", at5, 1);
    add_node(b, LIB3DSC_CHUNK_CAMERA_NODE_TAG, 5, "B", NULL, -1);
    tk_end(b);
    tk_end(b);
}

static void test_info_drawn(void)
{
    CASE_BEGIN;
    tk_buf b;
    lib3dsc_info in;
    counted mem = {0, (unsigned long)-1, 0};
    size_t piece;
    info_scene(&b);
    for (piece = 0; piece <= 1; piece++) {
        lib3dsc_info_init(&in, counted_grow, &mem);
        CHECK_EQ_INT(read_info(&b, piece, &in), LIB3DSC_OK);
        CHECK_EQ_INT(in.summary.meshes, 3);
        CHECK_EQ_INT(in.summary.kf_nodes, 6);
        CHECK_EQ_INT(in.drawn_known, 1);
        CHECK_EQ_INT(in.drawn_nodes, 2);
        CHECK_EQ_INT(in.drawn_vertices, 2 * 3 + 4 + 5);
        CHECK_EQ_INT(in.drawn_faces, 2 * 1 + 2 + 0);
        CHECK_EQ_INT(in.has_current_frame, 1);
        CHECK_EQ_INT(in.current_frame_raw, 101 * 160);
        CHECK_EQ_INT(in.current_frame_in_ticks, 1);
        CHECK_EQ_FLOAT(in.current_frame, 101.0);
        CHECK_EQ_INT(in.warnings_kept, 0);
        CHECK(lib3dsc_info_warning(&in, 0) == NULL);
        lib3dsc_info_free(&in);
        CHECK_EQ_INT(mem.live, 0);
        CHECK_EQ_INT(in.mesh_count_, 0);
    }
    tk_free(&b);
    CASE_END("info: drawn counts, hidden and dummy nodes, instances, the current frame in ticks");
}

/* Out of memory at any allocation: the drawn counts are unknown, the
 * summary and the current frame whole, nothing leaked. */
static void test_info_no_memory(void)
{
    CASE_BEGIN;
    tk_buf b;
    lib3dsc_info in;
    counted mem = {0, (unsigned long)-1, 0};
    unsigned long needed, limit;
    info_scene(&b);
    lib3dsc_info_init(&in, counted_grow, &mem);
    CHECK_EQ_INT(read_info(&b, 0, &in), LIB3DSC_OK);
    lib3dsc_info_free(&in);
    needed = mem.calls;
    CHECK(needed >= 3);   /* names, meshes, nodes, the count's index */
    for (limit = 0; limit < needed; limit++) {
        mem.calls = mem.live = 0;
        mem.limit = limit;
        lib3dsc_info_init(&in, counted_grow, &mem);
        CHECK_EQ_INT(read_info(&b, 0, &in), LIB3DSC_OK);
        CHECK_EQ_INT(in.drawn_known, 0);
        CHECK_EQ_INT(in.drawn_nodes, 0);
        CHECK_EQ_INT(in.drawn_vertices, 0);
        CHECK_EQ_INT(in.summary.meshes, 3);
        CHECK_EQ_INT(in.summary.vertices, 12);
        CHECK_EQ_INT(in.has_current_frame, 1);
        lib3dsc_info_free(&in);
        CHECK_EQ_INT(mem.live, 0);
    }
    lib3dsc_info_init(&in, NULL, NULL);
    CHECK_EQ_INT(read_info(&b, 0, &in), LIB3DSC_OK);
    CHECK_EQ_INT(in.drawn_known, 0);
    CHECK_EQ_INT(in.summary.kf_nodes, 6);
    CHECK_EQ_FLOAT(in.current_frame, 101.0);
    lib3dsc_info_free(&in);
    tk_free(&b);
    CASE_END("info: out of memory anywhere, or no allocator");
}

typedef struct both {
    lib3dsc_info info;
    char texts[LIB3DSC_INFO_WARNINGS + 5][256];
    unsigned long seen;
} both;

static lib3dsc_action both_event(void *user, const lib3dsc_event *ev)
{
    both *x = (both *)user;
    if (ev->type == LIB3DSC_EV_WARNING && x->seen < LIB3DSC_INFO_WARNINGS + 5)
        lib3dsc_format_error(&ev->u.warning, x->texts[x->seen++], sizeof x->texts[0]);
    return lib3dsc_info_event(&x->info, ev);
}

/* The texts of the first LIB3DSC_INFO_WARNINGS warnings, as
 * lib3dsc_format_error writes them; the rest only counted. */
static void test_info_warnings(void)
{
    CASE_BEGIN;
    static both x;
    tk_buf b;
    lib3dsc_parser p;
    counted mem = {0, (unsigned long)-1, 0};
    unsigned i;
    tk_open_mdata(&b);
    for (i = 0; i < LIB3DSC_INFO_WARNINGS + 5; i++) {
        tk_begin(&b, LIB3DSC_CHUNK_POINT_ARRAY); tk_u16(&b, 0); tk_end(&b); /* misplaced: a warning each */
    }
    tk_end(&b);
    tk_end(&b);
    x.seen = 0;
    lib3dsc_info_init(&x.info, counted_grow, &mem);
    lib3dsc_init(&p, NULL, both_event, &x);
    CHECK_EQ_INT(tk_feed_all(&p, b.data, b.len, 0), LIB3DSC_OK);
    lib3dsc_info_end(&x.info);
    CHECK_EQ_INT(x.info.summary.warnings, LIB3DSC_INFO_WARNINGS + 5);
    CHECK_EQ_INT(x.info.warnings_kept, LIB3DSC_INFO_WARNINGS);
    for (i = 0; i < LIB3DSC_INFO_WARNINGS; i++)
        CHECK_EQ_STR(lib3dsc_info_warning(&x.info, i), x.texts[i]);
    CHECK(strstr(x.texts[0], "4D4D/3D3D/4110") != NULL);
    CHECK(lib3dsc_info_warning(&x.info, LIB3DSC_INFO_WARNINGS) == NULL);
    CHECK_EQ_INT(x.info.drawn_known, 1);   /* no meshes: nothing drawn */
    CHECK_EQ_INT(x.info.drawn_vertices, 0);
    CHECK_EQ_INT(x.info.has_current_frame, 0);
    lib3dsc_info_free(&x.info);
    CHECK_EQ_INT(mem.live, 0);
    tk_free(&b);
    CASE_END("info: the first warnings' texts");
}

static void test_roots(void)
{
    CASE_BEGIN;
    static const uint8_t model[6] = {0x4D, 0x4D, 6, 0, 0, 0}, library[8] = {0xAA, 0x3D, 8, 0, 0, 0, 0, 0};
    static const uint8_t short_root[6] = {0x4D, 0x4D, 5, 0, 0, 0}, mdata[6] = {0x3D, 0x3D, 6, 0, 0, 0};
    unsigned long roots = 0, id;
    for (id = 0; id <= 0xFFFFu; id++)
        roots += lib3dsc_is_root_id((uint16_t)id) != 0;
    CHECK_EQ_INT(roots, 3);
    CHECK_EQ_INT(lib3dsc_is_root_id(LIB3DSC_CHUNK_M3DMAGIC), 1);
    CHECK_EQ_INT(lib3dsc_is_root_id(LIB3DSC_CHUNK_CMAGIC), 1);
    CHECK_EQ_INT(lib3dsc_is_root_id(LIB3DSC_CHUNK_MLIBMAGIC), 1);
    CHECK_EQ_INT(lib3dsc_is_root_id(LIB3DSC_CHUNK_SMAGIC), 0);   /* only inside a project */
    CHECK_EQ_INT(lib3dsc_is_root_header(model, sizeof model), 1);
    CHECK_EQ_INT(lib3dsc_is_root_header(library, sizeof library), 1);
    CHECK_EQ_INT(lib3dsc_is_root_header(model, 5), 0);
    CHECK_EQ_INT(lib3dsc_is_root_header(short_root, sizeof short_root), 0);
    CHECK_EQ_INT(lib3dsc_is_root_header(mdata, sizeof mdata), 0);
    CHECK_EQ_INT(lib3dsc_is_root_header(NULL, 6), 0);
    CHECK_EQ_STR(lib3dsc_root_name(LIB3DSC_CHUNK_M3DMAGIC), "3ds");
    CHECK_EQ_STR(lib3dsc_root_name(LIB3DSC_CHUNK_CMAGIC), "prj");
    CHECK_EQ_STR(lib3dsc_root_name(LIB3DSC_CHUNK_MLIBMAGIC), "mli");
    CHECK(lib3dsc_root_name(LIB3DSC_CHUNK_MDATA) == NULL);
    CASE_END("root ids, root headers, root names");
}

/* ---- data/expected.jsonl ------------------------------------------------ */

/* The text after "key": in line, or NULL. */
static const char *field(const char *line, const char *key)
{
    char pattern[64];
    const char *at;
    snprintf(pattern, sizeof pattern, "\"%s\": ", key);
    at = strstr(line, pattern);
    return at ? at + strlen(pattern) : NULL;
}

static double number(const char *line, const char *key)
{
    const char *at = field(line, key);
    return at ? strtod(at, NULL) : -1;
}

/* Up to n numbers of the list after key; how many, 0 for null. */
static int numbers(const char *line, const char *key, double *out, int n)
{
    const char *at = field(line, key);
    int got = 0;
    char *end;
    if (!at || *at != '[')
        return 0;
    at++;
    while (got < n) {
        out[got++] = strtod(at, &end);
        if (*end != ',')
            break;
        at = end + 1;
    }
    return got;
}

static double magnitude(double x) { return x < 0 ? -x : x; }

static int close_to(double got, double want)
{
    return magnitude(got - want) <= 1e-6 * (magnitude(want) > 1 ? magnitude(want) : 1);
}

static void check_reference(const char *dir, const char *line)
{
    char name[512], path[1024];
    const char *at = field(line, "file");
    size_t len, n;
    uint8_t *data;
    lib3dsc_summary s;
    lib3dsc_status st;
    double frames[2], box[6];
    int i, nbox;
    if (!at || *at != '"')
        return;
    for (n = 0, at++; *at && *at != '"' && n + 1 < sizeof name; at++)
        name[n++] = *at;
    name[n] = 0;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    data = tk_read_file(path, &len);
    CHECK(data != NULL);
    if (!data)
        return;
    {
        CASE_BEGIN;
        st = summarise(data, len, 0, &s);
        CHECK_EQ_INT(st >= 0, strstr(line, "\"ok\": true") != NULL);
        CHECK_EQ_INT(s.meshes, number(line, "meshes"));
        CHECK_EQ_INT(s.vertices, number(line, "vertices"));
        CHECK_EQ_INT(s.faces, number(line, "faces"));
        CHECK_EQ_INT(s.texcoords, number(line, "texcoords"));
        CHECK_EQ_INT(s.materials, number(line, "materials"));
        CHECK_EQ_INT(s.cameras, number(line, "cameras"));
        CHECK_EQ_INT(s.lights, number(line, "lights"));
        CHECK_EQ_INT(s.spotlights, number(line, "spotlights"));
        CHECK_EQ_INT(s.kf_nodes, number(line, "kf_nodes"));
        CHECK_EQ_INT(s.has_frames, numbers(line, "frames", frames, 2) == 2);
        if (s.has_frames) {
            CHECK_EQ_INT(s.frames[0], frames[0]);
            CHECK_EQ_INT(s.frames[1], frames[1]);
        }
        nbox = numbers(line, "bbox", box, 6);
        CHECK_EQ_INT(s.has_bbox, nbox == 6);
        for (i = 0; s.has_bbox && i < 6; i++)
            CHECK(close_to(s.bbox[i], box[i]));
        CASE_END(name);
    }
    free(data);
}

static void test_reference(const char *dir)
{
    char path[1024], line[4096];
    FILE *f;
    int files = 0;
    snprintf(path, sizeof path, "%s/expected.jsonl", dir);
    f = fopen(path, "r");
    CHECK(f != NULL);
    if (!f)
        return;
    while (fgets(line, sizeof line, f)) {
        check_reference(dir, line);
        files++;
    }
    fclose(f);
    CHECK(files >= 40); /* the list is not lost */
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_summary DATA_DIR\n");
        return 2;
    }
    test_scene();
    test_warnings();
    test_empty();
    test_info_drawn();
    test_info_no_memory();
    test_info_warnings();
    test_roots();
    test_reference(argv[1]);
    return tk_finish("test_summary");
}
