/* SPDX-License-Identifier: BSD-3-Clause */
/* The writer: byte-exact round trips of every data file under all three
 * length strategies, a scene written from scratch and read back, every
 * refusal, and the mesh splitter on a 200k-vertex mesh.
 * Usage: test_writer [FILE...]  (the data files for the round trips) */
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

static void roundtrip_file(const char *path)
{
    static const char *names[] = { "stated", "patched", "planned" };
    size_t len;
    uint8_t *data = tk_read_file(path, &len);
    tk_log ref;
    lib3dsc_parser p;
    int how;
    CASE_BEGIN;
    if (!data) {
        fprintf(stderr, "%s: cannot read\n", path);
        tk_failures++;
        return;
    }
    tk_log_init(&ref);
    CHECK_EQ_INT(tk_parse(data, len, 0, 0, &ref, &p), LIB3DSC_OK);
    for (how = TK_STATED; how <= TK_PLANNED; how++) {
        tk_sink out;
        tk_log got;
        lib3dsc_status st = tk_rewrite(data, len, how, &out);
        CHECK_EQ_INT(st, LIB3DSC_OK);
        if (st != LIB3DSC_OK)
            fprintf(stderr, "%s (%s): rewrite failed: %d\n", path, names[how], (int)st);
        CHECK_EQ_INT(out.len, len);
        CHECK(out.len == len && memcmp(out.data, data, len) == 0);
        /* the re-read event stream, offsets and decoded values included */
        tk_log_init(&got);
        CHECK_EQ_INT(tk_parse(out.data, out.len, 0, 0, &got, &p), LIB3DSC_OK);
        CHECK(got.len == ref.len && memcmp(got.text, ref.text, ref.len) == 0);
        if (how == TK_PATCHED)
            CHECK(out.seeks <= 2 * 100000ul); /* only headers that left the buffer are sought */
        tk_log_free(&got);
        free(out.data);
    }
    tk_log_free(&ref);
    free(data);
    CASE_END(path);
}

/* ---- a scene from scratch, three ways ---- */

static lib3dsc_status put(lib3dsc_writer *w, uint16_t id, const lib3dsc_value *v)
{
    return lib3dsc_write_chunk(w, id, v);
}

static lib3dsc_status put_color(lib3dsc_writer *w, uint16_t id, float r, float g, float b)
{
    lib3dsc_value v;
    lib3dsc_status st;
    v.color_f[0] = r, v.color_f[1] = g, v.color_f[2] = b;
    if ((st = lib3dsc_write_begin(w, id, lib3dsc_chunk_size(id, NULL, lib3dsc_chunk_size(LIB3DSC_CHUNK_COLOR_F, &v, 0)))) < 0 ||
        (st = put(w, LIB3DSC_CHUNK_COLOR_F, &v)) < 0)
        return st;
    return lib3dsc_write_end(w);
}

/* A small scene.  With stated = 1 every length is summed up front. */
static lib3dsc_status write_scene(lib3dsc_writer *w, int stated)
{
    static const float xyz[4 * 3] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1 };
    static const uint16_t faces[2 * 4] = { 0, 1, 2, 7, 0, 2, 3, 3 };
    static const uint32_t smooth[2] = { 1, 2 };
    static const uint16_t mat_faces[2] = { 1, 0 };
    lib3dsc_value v, cnt, ver, name, grp, sm;
    lib3dsc_array a;
    lib3dsc_status st;
    uint64_t l_color, l_mat, l_points, l_grp, l_sm, l_faces, l_mesh, l_obj, l_mdata, l_root;
    memset(&a, 0, sizeof a);
    ver.u32 = 3;
    name.str = "quad";
    cnt.count = 4;
    grp.mat_group.name = "red";
    grp.mat_group.count = 2;
    sm.count = 2;
    v.color_f[0] = 1, v.color_f[1] = 0, v.color_f[2] = 0;
    l_color = lib3dsc_chunk_size(LIB3DSC_CHUNK_MAT_DIFFUSE, NULL, lib3dsc_chunk_size(LIB3DSC_CHUNK_COLOR_F, &v, 0));
    {
        lib3dsc_value n;
        n.str = "red";
        l_mat = lib3dsc_chunk_size(LIB3DSC_CHUNK_MAT_ENTRY, NULL, lib3dsc_chunk_size(LIB3DSC_CHUNK_MAT_NAME, &n, 0) + l_color);
    }
    l_points = lib3dsc_chunk_size(LIB3DSC_CHUNK_POINT_ARRAY, &cnt, 0);
    l_grp = lib3dsc_chunk_size(LIB3DSC_CHUNK_MSH_MAT_GROUP, &grp, 0);
    l_sm = lib3dsc_chunk_size(LIB3DSC_CHUNK_SMOOTH_GROUP, &sm, 0);
    {
        lib3dsc_value fc;
        fc.count = 2;
        l_faces = lib3dsc_chunk_size(LIB3DSC_CHUNK_FACE_ARRAY, &fc, l_grp + l_sm);
    }
    l_mesh = lib3dsc_chunk_size(LIB3DSC_CHUNK_N_TRI_OBJECT, NULL, l_points + l_faces);
    l_obj = lib3dsc_chunk_size(LIB3DSC_CHUNK_NAMED_OBJECT, &name, l_mesh);
    l_mdata = lib3dsc_chunk_size(LIB3DSC_CHUNK_MDATA, NULL, lib3dsc_chunk_size(LIB3DSC_CHUNK_MESH_VERSION, &ver, 0) + l_mat + l_obj);
    l_root = lib3dsc_chunk_size(LIB3DSC_CHUNK_M3DMAGIC, NULL, lib3dsc_chunk_size(LIB3DSC_CHUNK_M3D_VERSION, &ver, 0) + l_mdata);
#define LEN(x) (stated ? (x) : LIB3DSC_LENGTH_PATCH)
    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_M3DMAGIC, LEN(l_root))) < 0 ||
        (st = put(w, LIB3DSC_CHUNK_M3D_VERSION, &ver)) < 0 ||
        (st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_MDATA, LEN(l_mdata))) < 0 ||
        (st = put(w, LIB3DSC_CHUNK_MESH_VERSION, &ver)) < 0 ||
        (st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_MAT_ENTRY, LEN(l_mat))) < 0)
        return st;
    v.str = "red";
    if ((st = put(w, LIB3DSC_CHUNK_MAT_NAME, &v)) < 0 || (st = put_color(w, LIB3DSC_CHUNK_MAT_DIFFUSE, 1, 0, 0)) < 0 ||
        (st = lib3dsc_write_end(w)) < 0 ||
        (st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_NAMED_OBJECT, LEN(l_obj))) < 0 ||
        (st = lib3dsc_write_value(w, &name)) < 0 ||
        (st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_N_TRI_OBJECT, LEN(l_mesh))) < 0 ||
        (st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_POINT_ARRAY, LEN(l_points))) < 0 ||
        (st = lib3dsc_write_value(w, &cnt)) < 0)
        return st;
    a.count = 4, a.data.f32 = xyz;
    if ((st = lib3dsc_write_array(w, &a)) < 0 || (st = lib3dsc_write_end(w)) < 0)
        return st;
    cnt.count = 2;
    a.count = 2, a.data.u16 = faces;
    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_FACE_ARRAY, LEN(l_faces))) < 0 ||
        (st = lib3dsc_write_value(w, &cnt)) < 0 || (st = lib3dsc_write_array(w, &a)) < 0 ||
        (st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_MSH_MAT_GROUP, LEN(l_grp))) < 0 ||
        (st = lib3dsc_write_value(w, &grp)) < 0)
        return st;
    /* two batches of one, as the parser's batches come */
    a.count = 1, a.data.u16 = mat_faces;
    if ((st = lib3dsc_write_array(w, &a)) < 0)
        return st;
    a.first = 1, a.data.u16 = mat_faces + 1;
    if ((st = lib3dsc_write_array(w, &a)) < 0 || (st = lib3dsc_write_end(w)) < 0)
        return st;
    a.first = 0, a.count = 2, a.data.u32 = smooth;
    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_SMOOTH_GROUP, LEN(l_sm))) < 0 ||
        (st = lib3dsc_write_value(w, &sm)) < 0 || (st = lib3dsc_write_array(w, &a)) < 0 ||
        (st = lib3dsc_write_end(w)) < 0)
        return st;
#undef LEN
    if ((st = lib3dsc_write_end(w)) < 0 || (st = lib3dsc_write_end(w)) < 0 || (st = lib3dsc_write_end(w)) < 0 ||
        (st = lib3dsc_write_end(w)) < 0)
        return st;
    return lib3dsc_write_end(w);
}

typedef struct scene_seen {
    uint32_t version, mesh_version, points, faces, groups, smooth[2];
    float xyz[12];
    uint16_t face[8], group[2];
    char mat[16], obj[16], grp[16];
    float diffuse[3];
} scene_seen;

static lib3dsc_action scene_event(void *user, const lib3dsc_event *ev)
{
    scene_seen *s = (scene_seen *)user;
    const lib3dsc_array *a = &ev->u.array;
    uint32_t i;
    if (ev->type == LIB3DSC_EV_VALUE) {
        switch (ev->chunk->id) {
        case LIB3DSC_CHUNK_M3D_VERSION: s->version = ev->u.value.u32; break;
        case LIB3DSC_CHUNK_MESH_VERSION: s->mesh_version = ev->u.value.u32; break;
        case LIB3DSC_CHUNK_MAT_NAME: strncpy(s->mat, ev->u.value.str, 15); break;
        case LIB3DSC_CHUNK_NAMED_OBJECT: strncpy(s->obj, ev->u.value.str, 15); break;
        case LIB3DSC_CHUNK_MSH_MAT_GROUP: strncpy(s->grp, ev->u.value.mat_group.name, 15); break;
        case LIB3DSC_CHUNK_COLOR_F: memcpy(s->diffuse, ev->u.value.color_f, sizeof s->diffuse); break;
        default: break;
        }
    } else if (ev->type == LIB3DSC_EV_ARRAY) {
        for (i = 0; i < a->count; i++) {
            uint32_t k = a->first + i;
            switch (ev->chunk->id) {
            case LIB3DSC_CHUNK_POINT_ARRAY: memcpy(s->xyz + 3 * k, a->data.f32 + 3 * i, 12); s->points++; break;
            case LIB3DSC_CHUNK_FACE_ARRAY: memcpy(s->face + 4 * k, a->data.u16 + 4 * i, 8); s->faces++; break;
            case LIB3DSC_CHUNK_MSH_MAT_GROUP: s->group[k] = a->data.u16[i]; s->groups++; break;
            case LIB3DSC_CHUNK_SMOOTH_GROUP: s->smooth[k] = a->data.u32[i]; break;
            default: break;
            }
        }
    }
    return LIB3DSC_CONTINUE;
}

static void test_scene(void)
{
    static uint32_t plan[64];
    tk_sink stated, patched, planned;
    lib3dsc_writer w;
    lib3dsc_parser p;
    scene_seen seen;
    CASE_BEGIN;
    memset(&stated, 0, sizeof stated);
    memset(&patched, 0, sizeof patched);
    memset(&planned, 0, sizeof planned);
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &stated);
    CHECK_EQ_INT(write_scene(&w, 1), LIB3DSC_OK);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &patched);
    CHECK_EQ_INT(write_scene(&w, 0), LIB3DSC_OK);
    CHECK(patched.seeks == 0); /* the whole scene fits the writer's buffer */
    lib3dsc_writer_init(&w, tk_discard, NULL, NULL);
    CHECK_EQ_INT(lib3dsc_writer_plan(&w, LIB3DSC_PLAN_RECORD, plan, 64), LIB3DSC_OK);
    CHECK_EQ_INT(write_scene(&w, 0), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_writer_plan_used(&w), 9); /* the chunks begun with PATCH */
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &planned);
    CHECK_EQ_INT(lib3dsc_writer_plan(&w, LIB3DSC_PLAN_REPLAY, plan, 64), LIB3DSC_OK);
    CHECK_EQ_INT(write_scene(&w, 0), LIB3DSC_OK);
    CHECK_EQ_INT(stated.len, 199);
    CHECK(stated.len == patched.len && memcmp(stated.data, patched.data, stated.len) == 0);
    CHECK(stated.len == planned.len && memcmp(stated.data, planned.data, stated.len) == 0);
    CHECK_EQ_INT(lib3dsc_writer_offset(&w), 199);

    memset(&seen, 0, sizeof seen);
    lib3dsc_options opt;
    memset(&opt, 0, sizeof opt);
    opt.flags = LIB3DSC_STRICT;
    lib3dsc_init(&p, &opt, scene_event, &seen);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, stated.data, stated.len), LIB3DSC_OK);
    CHECK_EQ_INT(seen.version, 3);
    CHECK_EQ_INT(seen.mesh_version, 3);
    CHECK_EQ_STR(seen.mat, "red");
    CHECK_EQ_STR(seen.obj, "quad");
    CHECK_EQ_STR(seen.grp, "red");
    CHECK_EQ_FLOAT(seen.diffuse[0], 1);
    CHECK_EQ_FLOAT(seen.diffuse[1], 0);
    CHECK_EQ_INT(seen.points, 4);
    CHECK_EQ_FLOAT(seen.xyz[11], 1);
    CHECK_EQ_FLOAT(seen.xyz[7], 1);
    CHECK_EQ_INT(seen.faces, 2);
    CHECK_EQ_INT(seen.face[4], 0);
    CHECK_EQ_INT(seen.face[6], 3);
    CHECK_EQ_INT(seen.face[3], 7);
    CHECK_EQ_INT(seen.groups, 2);
    CHECK_EQ_INT(seen.group[0], 1);
    CHECK_EQ_INT(seen.smooth[1], 2);
    free(stated.data);
    free(patched.data);
    free(planned.data);
    CASE_END("scene");
}

/* ---- refusals ---- */

/* A writer with 4D4D / 3D3D / 4000 "o" / 4100 open (patched lengths). */
static void open_mesh(lib3dsc_writer *w, tk_sink *s)
{
    lib3dsc_value v;
    memset(s, 0, sizeof *s);
    lib3dsc_writer_init(w, tk_sink_write, tk_sink_seek, s);
    lib3dsc_write_begin(w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(w, LIB3DSC_CHUNK_NAMED_OBJECT, LIB3DSC_LENGTH_PATCH);
    v.str = "o";
    lib3dsc_write_value(w, &v);
    lib3dsc_write_begin(w, LIB3DSC_CHUNK_N_TRI_OBJECT, LIB3DSC_LENGTH_PATCH);
}

static lib3dsc_status points(lib3dsc_writer *w, uint32_t n)
{
    static const float xyz[9] = { 0 };
    lib3dsc_value v;
    lib3dsc_array a;
    lib3dsc_status st;
    v.count = n;
    memset(&a, 0, sizeof a);
    a.count = n < 3 ? n : 3;
    a.data.f32 = xyz;
    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_POINT_ARRAY, LIB3DSC_LENGTH_PATCH)) < 0 ||
        (st = lib3dsc_write_value(w, &v)) < 0 || (st = lib3dsc_write_array(w, &a)) < 0)
        return st;
    return lib3dsc_write_end(w);
}

/* One face (a b c) in an open mesh that has 3 vertices. */
static lib3dsc_status one_face(lib3dsc_writer *w, uint16_t a_, uint16_t b_, uint16_t c_)
{
    uint16_t f[4];
    lib3dsc_value v;
    lib3dsc_array a;
    lib3dsc_status st;
    f[0] = a_, f[1] = b_, f[2] = c_, f[3] = 7;
    v.count = 1;
    memset(&a, 0, sizeof a);
    a.count = 1;
    a.data.u16 = f;
    if ((st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_FACE_ARRAY, LIB3DSC_LENGTH_PATCH)) < 0 ||
        (st = lib3dsc_write_value(w, &v)) < 0)
        return st;
    return lib3dsc_write_array(w, &a);
}

#define REFUSED(call, want, msg_part) \
    do { \
        size_t before_ = s.len; \
        lib3dsc_status st_ = (call); \
        CHECK_EQ_INT(st_, want); \
        CHECK_EQ_INT(lib3dsc_writer_error(&w)->code, want); \
        CHECK(strstr(lib3dsc_writer_error(&w)->message, msg_part) != NULL); \
        CHECK_EQ_INT(s.len, before_);              /* nothing went out */ \
        CHECK_EQ_INT(lib3dsc_write_end(&w), want); /* and it is sticky */ \
        free(s.data); \
    } while (0)

typedef struct beside_seen {
    int dialect_warnings, typed_lists, misplaced;
    uint32_t mask;
} beside_seen;

static lib3dsc_action on_beside(void *user, const lib3dsc_event *ev)
{
    beside_seen *b = (beside_seen *)user;
    /* the dialect's warning names it; without texts, it is the E_PARENT
     * warning before a list that comes typed */
    if (ev->type == LIB3DSC_EV_WARNING && TK_NAMES)
        b->dialect_warnings += ev->u.warning.code == LIB3DSC_E_PARENT &&
                               strstr(ev->u.warning.message, "exporter dialect") != NULL;
    if (ev->type == LIB3DSC_EV_WARNING && !TK_NAMES)
        b->misplaced = ev->u.warning.code == LIB3DSC_E_PARENT;
    if (ev->type == LIB3DSC_EV_BEGIN && !TK_NAMES) {
        b->dialect_warnings += b->misplaced && ev->chunk->info != NULL;
        b->misplaced = 0;
    }
    if (ev->type == LIB3DSC_EV_ARRAY && ev->chunk->id == LIB3DSC_CHUNK_SMOOTH_GROUP &&
        ev->chunk->parent_id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
        b->typed_lists++;
        b->mask = ev->u.array.data.u32[0];
    }
    return LIB3DSC_CONTINUE;
}

/* A mesh of 3 vertices and one face, and a smoothing list begun beside its
 * face array. */
static lib3dsc_status begin_beside(lib3dsc_writer *w, tk_sink *s, uint64_t length)
{
    lib3dsc_status st;
    open_mesh(w, s);
    if ((st = points(w, 3)) < 0 || (st = one_face(w, 0, 1, 2)) < 0 || (st = lib3dsc_write_end(w)) < 0)
        return st;
    return lib3dsc_write_begin(w, LIB3DSC_CHUNK_SMOOTH_GROUP, length);
}

/* Closes the smoothing list and what holds it, and reads the file back. */
static beside_seen read_back_beside(lib3dsc_writer *w, tk_sink *s)
{
    lib3dsc_parser p;
    beside_seen seen;
    int i;
    for (i = 0; i < 5; i++) /* 4150, mesh, object, 3D3D, root */
        CHECK_EQ_INT(lib3dsc_write_end(w), LIB3DSC_OK);
    memset(&seen, 0, sizeof seen);
    lib3dsc_init(&p, NULL, on_beside, &seen);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, s->data, s->len), LIB3DSC_OK);
    free(s->data);
    return seen;
}

/* The exporter dialect of a smoothing list beside the face array: typed
 * once the face count is known, so reading back gives the typed list the
 * reader delivers; a stated length that is not one mask per face is raw,
 * as the reader takes it. */
static void test_beside_faces(void)
{
    tk_sink s;
    lib3dsc_writer w;
    lib3dsc_value v;
    lib3dsc_array a;
    beside_seen seen;
    uint32_t mask = 5;
    CASE_BEGIN;
    CHECK_EQ_INT(begin_beside(&w, &s, LIB3DSC_LENGTH_PATCH), LIB3DSC_OK);
    v.count = 1;
    CHECK_EQ_INT(lib3dsc_write_value(&w, &v), LIB3DSC_OK);
    memset(&a, 0, sizeof a);
    a.count = 1;
    a.data.u32 = &mask;
    CHECK_EQ_INT(lib3dsc_write_array(&w, &a), LIB3DSC_OK);
    seen = read_back_beside(&w, &s);
    CHECK_EQ_INT(seen.dialect_warnings, 1);
    CHECK_EQ_INT(seen.typed_lists, 1);
    CHECK_EQ_INT(seen.mask, 5);

    /* two masks for one face: refused typed */
    begin_beside(&w, &s, LIB3DSC_LENGTH_PATCH);
    v.count = 2;
    REFUSED(lib3dsc_write_value(&w, &v), LIB3DSC_E_COUNT, "smoothing groups do not match");
    /* stated as two masks: raw bytes, as the reader keeps it */
    begin_beside(&w, &s, 14);
    v.count = 2;
    REFUSED(lib3dsc_write_value(&w, &v), LIB3DSC_E_PARENT, "may not stand");
    begin_beside(&w, &s, 14);
    CHECK_EQ_INT(lib3dsc_write_raw(&w, "\1\0\0\0\2\0\0\0", 8), LIB3DSC_OK);
    seen = read_back_beside(&w, &s);
    CHECK_EQ_INT(seen.dialect_warnings, 0);
    CHECK_EQ_INT(seen.typed_lists, 0);
    CASE_END("writer: smoothing list beside the face array");
}

static void test_refusals(void)
{
    lib3dsc_writer w;
    tk_sink s;
    lib3dsc_value v;
    lib3dsc_array a;
    char longname[LIB3DSC_WRITER_STRING_MAX + 2];
    CASE_BEGIN;

    open_mesh(&w, &s);
    v.count = 65536;
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_POINT_ARRAY, LIB3DSC_LENGTH_PATCH);
    REFUSED(lib3dsc_write_value(&w, &v), LIB3DSC_E_COUNT, "65535");

    open_mesh(&w, &s);
    points(&w, 3);
    REFUSED(one_face(&w, 0, 1, 3), LIB3DSC_E_INDEX, "face index beyond the vertex count");
    {
        char line[200];
        lib3dsc_format_error(lib3dsc_writer_error(&w), line, sizeof line);
        CHECK(strstr(line, "4D4D/3D3D/4000/4100/4120: face index") != NULL);
        CHECK_EQ_INT(lib3dsc_writer_error(&w)->detail, 3);
    }

    /* a 4100 inside the mesh is misplaced, raw to the reader: it starts no
     * mesh, so the vertex count still holds (found by fuzz_writer) */
    open_mesh(&w, &s);
    points(&w, 3);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_N_TRI_OBJECT, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_end(&w);
    REFUSED(one_face(&w, 0, 1, 3), LIB3DSC_E_INDEX, "face index beyond the vertex count");

    /* faces first, then too few vertices for them */
    open_mesh(&w, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_POINT_FLAG_ARRAY, LIB3DSC_LENGTH_PATCH);
    v.count = 0;
    lib3dsc_write_value(&w, &v);
    lib3dsc_write_end(&w);
    one_face(&w, 0, 1, 5);
    lib3dsc_write_end(&w);
    REFUSED(points(&w, 5), LIB3DSC_E_INDEX, "beyond this count");

    open_mesh(&w, &s);
    points(&w, 3);
    one_face(&w, 0, 1, 2);
    {
        uint16_t entry = 1;
        v.mat_group.name = "m";
        v.mat_group.count = 1;
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MSH_MAT_GROUP, LIB3DSC_LENGTH_PATCH);
        lib3dsc_write_value(&w, &v);
        memset(&a, 0, sizeof a);
        a.count = 1;
        a.data.u16 = &entry;
        REFUSED(lib3dsc_write_array(&w, &a), LIB3DSC_E_INDEX, "face-material entry");
    }

    open_mesh(&w, &s);
    points(&w, 3);
    one_face(&w, 0, 1, 2);
    v.count = 2;
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_SMOOTH_GROUP, LIB3DSC_LENGTH_PATCH);
    REFUSED(lib3dsc_write_value(&w, &v), LIB3DSC_E_COUNT, "smoothing groups");

    /* more elements than the count, and ending short of it */
    open_mesh(&w, &s);
    {
        static const float xyz[6] = { 0 };
        v.count = 1;
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_POINT_ARRAY, LIB3DSC_LENGTH_PATCH);
        lib3dsc_write_value(&w, &v);
        memset(&a, 0, sizeof a);
        a.count = 2;
        a.data.f32 = xyz;
        REFUSED(lib3dsc_write_array(&w, &a), LIB3DSC_E_COUNT, "more elements");
    }
    open_mesh(&w, &s);
    v.count = 2;
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_POINT_ARRAY, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_value(&w, &v);
    REFUSED(lib3dsc_write_end(&w), LIB3DSC_E_COUNT, "fewer elements");

    /* a name too long for what a reader takes back whole */
    memset(longname, 'n', sizeof longname - 1);
    longname[sizeof longname - 1] = 0;
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
    v.str = longname;
    REFUSED(lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_NAMED_OBJECT, &v), LIB3DSC_E_LAYOUT, "not a leaf");
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_NAMED_OBJECT, LIB3DSC_LENGTH_PATCH);
    REFUSED(lib3dsc_write_value(&w, &v), LIB3DSC_E_STRING, "too long");
    longname[LIB3DSC_WRITER_STRING_MAX] = 0; /* exactly the limit: accepted */
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_NAMED_OBJECT, LIB3DSC_LENGTH_PATCH);
    CHECK_EQ_INT(lib3dsc_write_value(&w, &v), LIB3DSC_OK);
    free(s.data);

    /* chunks over 4 GiB, stated or patched */
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &s);
    REFUSED(lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, (uint64_t)1 << 32), LIB3DSC_E_LENGTH, "4 GiB");
    CHECK(lib3dsc_chunk_size(LIB3DSC_CHUNK_POINT_ARRAY, &(lib3dsc_value){ .count = 65535 }, (uint64_t)0xFFFFFFFFu) >
          0xFFFFFFFFu);

    /* stated length not met, or passed */
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, 20);
    REFUSED(lib3dsc_write_end(&w), LIB3DSC_E_LENGTH, "shorter than the length stated");
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, 12);
    v.u32 = 3;
    REFUSED(lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_M3D_VERSION, &v), LIB3DSC_E_LENGTH, "more bytes");

    /* patching without a seek callback */
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &s);
    REFUSED(lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH), LIB3DSC_E_ARG, "seek");

    /* 0032 never goes out; first chunk must be a root; one root only */
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MAT_ENTRY, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MAT_SHININESS, LIB3DSC_LENGTH_PATCH);
    v.f64 = 0.5;
    REFUSED(lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_DOUBLE_PERCENTAGE, &v), LIB3DSC_E_LAYOUT, "0032");
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    REFUSED(lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, 6), LIB3DSC_E_NOT_3DS, "first chunk");
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, 6);
    lib3dsc_write_end(&w);
    CHECK_EQ_INT(s.len, 6);
    REFUSED(lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, 6), LIB3DSC_E_STATE, "already written");

    /* order: raw before fields, sub-chunk in a leaf, fields of a misplaced chunk */
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3D_VERSION, LIB3DSC_LENGTH_PATCH);
    REFUSED(lib3dsc_write_raw(&w, "abcd", 4), LIB3DSC_E_STATE, "before the chunk's data");
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3D_VERSION, LIB3DSC_LENGTH_PATCH);
    v.u32 = 3;
    lib3dsc_write_value(&w, &v);
    REFUSED(lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3D_VERSION, 10), LIB3DSC_E_LAYOUT, "no sub-chunks");
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_POINT_ARRAY, LIB3DSC_LENGTH_PATCH); /* not in 4D4D */
    v.count = 0;
    REFUSED(lib3dsc_write_value(&w, &v), LIB3DSC_E_PARENT, "may not stand");
    /* ...but raw bytes in it are fine: the reader takes it as unknown */
    memset(&s, 0, sizeof s);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_POINT_ARRAY, LIB3DSC_LENGTH_PATCH);
    CHECK_EQ_INT(lib3dsc_write_raw(&w, "\x01\x00", 2), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_write_end(&w), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_write_end(&w), LIB3DSC_OK);
    CHECK_EQ_INT(s.len, 14);
    CHECK_EQ_INT(s.data[2], 14);
    CHECK_EQ_INT(s.data[8], 8);
    free(s.data);

    /* a failing sink */
    memset(&s, 0, sizeof s);
    s.fail_after = 1;
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &s);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, 6);
    CHECK_EQ_INT(lib3dsc_write_end(&w), LIB3DSC_E_IO);
    CHECK_EQ_INT(lib3dsc_writer_error(&w)->code, LIB3DSC_E_IO);
    free(s.data);

    /* a plan too short for the chunks */
    {
        uint32_t plan[1];
        memset(&s, 0, sizeof s);
        lib3dsc_writer_init(&w, tk_discard, NULL, NULL);
        lib3dsc_writer_plan(&w, LIB3DSC_PLAN_RECORD, plan, 1);
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
        REFUSED(lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH), LIB3DSC_E_ARG, "plan");
    }
    CASE_END("refusals");
}

/* ---- the splitter ---- */

#define GRID 448u /* 448 x 448 = 200704 vertices, 2 * 447^2 = 399618 faces */

typedef struct split_seen {
    uint32_t objects, parts_ok, vertex_base, face_base, total_faces, total_vertices;
    char names[16][32];
    /* per part */
    float *xyz, *uv;
    uint32_t part_vertices, part_faces;
    uint16_t *faces;
    uint32_t *smooth;
    int16_t *mat;
    int mat_index;
    /* the whole output, faces as corners */
    float *out_corner_xyz, *out_corner_uv;
    uint32_t *out_smooth;
    int16_t *out_mat;
} split_seen;

static const char *const split_materials[3] = { "stone", "moss", "sand" };

static void close_part(split_seen *s)
{
    uint32_t f, c;
    for (f = 0; f < s->part_faces; f++) {
        uint32_t g = s->total_faces + f;
        for (c = 0; c < 3; c++) {
            uint16_t v = s->faces[4 * f + c];
            memcpy(s->out_corner_xyz + 9 * (size_t)g + 3 * c, s->xyz + 3 * (size_t)v, 12);
            memcpy(s->out_corner_uv + 6 * (size_t)g + 2 * c, s->uv + 2 * (size_t)v, 8);
        }
        s->out_smooth[g] = s->smooth[f];
        s->out_mat[g] = s->mat[f];
    }
    s->total_faces += s->part_faces;
    s->total_vertices += s->part_vertices;
}

static lib3dsc_action split_event(void *user, const lib3dsc_event *ev)
{
    split_seen *s = (split_seen *)user;
    const lib3dsc_array *a = &ev->u.array;
    uint32_t i;
    switch (ev->type) {
    case LIB3DSC_EV_VALUE:
        if (ev->chunk->id == LIB3DSC_CHUNK_NAMED_OBJECT && s->objects < 16)
            strncpy(s->names[s->objects], ev->u.value.str, 31);
        if (ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY)
            s->part_vertices = ev->u.value.count;
        if (ev->chunk->id == LIB3DSC_CHUNK_FACE_ARRAY) {
            s->part_faces = ev->u.value.count;
            for (i = 0; i < s->part_faces; i++)
                s->mat[i] = -1;
        }
        if (ev->chunk->id == LIB3DSC_CHUNK_MSH_MAT_GROUP) {
            s->mat_index = -1;
            for (i = 0; i < 3; i++)
                if (strcmp(ev->u.value.mat_group.name, split_materials[i]) == 0)
                    s->mat_index = (int)i;
        }
        break;
    case LIB3DSC_EV_ARRAY:
        for (i = 0; i < a->count; i++) {
            uint32_t k = a->first + i;
            switch (ev->chunk->id) {
            case LIB3DSC_CHUNK_POINT_ARRAY: memcpy(s->xyz + 3 * (size_t)k, a->data.f32 + 3 * i, 12); break;
            case LIB3DSC_CHUNK_TEX_VERTS: memcpy(s->uv + 2 * (size_t)k, a->data.f32 + 2 * i, 8); break;
            case LIB3DSC_CHUNK_FACE_ARRAY: memcpy(s->faces + 4 * (size_t)k, a->data.u16 + 4 * i, 8); break;
            case LIB3DSC_CHUNK_SMOOTH_GROUP: s->smooth[k] = a->data.u32[i]; break;
            case LIB3DSC_CHUNK_MSH_MAT_GROUP: s->mat[a->data.u16[i]] = (int16_t)s->mat_index; break;
            default: break;
            }
        }
        break;
    case LIB3DSC_EV_END:
        if (ev->chunk->id == LIB3DSC_CHUNK_NAMED_OBJECT) {
            s->parts_ok += s->part_vertices <= 65535 && s->part_faces <= 65535;
            close_part(s);
            s->objects++;
        }
        break;
    default:
        break;
    }
    return LIB3DSC_CONTINUE;
}

static void test_split(void)
{
    const uint32_t nv = GRID * GRID, nf = 2 * (GRID - 1) * (GRID - 1);
    float *xyz = (float *)malloc(12 * (size_t)nv), *uv = (float *)malloc(8 * (size_t)nv);
    uint32_t *faces = (uint32_t *)malloc(12 * (size_t)nf), *smooth = (uint32_t *)malloc(4 * (size_t)nf);
    uint16_t *mats = (uint16_t *)malloc(2 * (size_t)nf);
    uint32_t x, y, f = 0, i, bad = 0;
    lib3dsc_mesh m;
    lib3dsc_writer w;
    lib3dsc_parser p;
    tk_sink out;
    split_seen s;
    void *scratch;
    lib3dsc_value v;
    lib3dsc_options opt;
    CASE_BEGIN;
    for (y = 0; y < GRID; y++)
        for (x = 0; x < GRID; x++) {
            i = y * GRID + x;
            xyz[3 * i] = (float)x, xyz[3 * i + 1] = (float)y, xyz[3 * i + 2] = (float)((x * 7 + y * 3) % 11);
            uv[2 * i] = (float)x / (GRID - 1), uv[2 * i + 1] = (float)y / (GRID - 1);
        }
    for (y = 0; y + 1 < GRID; y++)
        for (x = 0; x + 1 < GRID; x++) {
            uint32_t a = y * GRID + x;
            faces[3 * f] = a, faces[3 * f + 1] = a + 1, faces[3 * f + 2] = a + GRID + 1;
            smooth[f] = 1u << (y % 32);
            mats[f] = (uint16_t)(x % 4 == 3 ? LIB3DSC_NO_MATERIAL : x % 3);
            f++;
            faces[3 * f] = a, faces[3 * f + 1] = a + GRID + 1, faces[3 * f + 2] = a + GRID;
            smooth[f] = 1u << (y % 32);
            mats[f] = (uint16_t)((x + y) % 3);
            f++;
        }
    memset(&m, 0, sizeof m);
    m.name = "terrain";
    m.vertex_count = nv, m.vertices = xyz, m.uvs = uv;
    m.face_count = nf, m.faces = faces, m.smoothing = smooth, m.face_materials = mats;
    m.material_names = split_materials, m.material_count = 3;
    CHECK_EQ_INT(lib3dsc_mesh_scratch_size(&m), 4u * (nv + 3u + 65535u));
    scratch = malloc(lib3dsc_mesh_scratch_size(&m));

    /* refused: short scratch, a bad index; both before any byte */
    memset(&out, 0, sizeof out);
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &out);
    CHECK_EQ_INT(lib3dsc_write_mesh(&w, &m, scratch, 16), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_writer_error(&w)->code, LIB3DSC_E_ARG); /* sticky like the writer's own */
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &out);
    faces[7] = nv;
    CHECK_EQ_INT(lib3dsc_write_mesh(&w, &m, scratch, lib3dsc_mesh_scratch_size(&m)), LIB3DSC_E_INDEX);
    CHECK_EQ_INT(lib3dsc_writer_error(&w)->detail, nv);
    faces[7] = faces[1];
    mats[9] = 3;
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &out);
    CHECK_EQ_INT(lib3dsc_write_mesh(&w, &m, scratch, lib3dsc_mesh_scratch_size(&m)), LIB3DSC_E_INDEX);
    mats[9] = 1;
    CHECK_EQ_INT(out.len, 0);

    /* written into a pipe-like sink: the root length from a recorded plan */
    {
        uint32_t plan[2];
        lib3dsc_writer_init(&w, tk_discard, NULL, NULL);
        lib3dsc_writer_plan(&w, LIB3DSC_PLAN_RECORD, plan, 2);
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
        CHECK_EQ_INT(lib3dsc_write_mesh(&w, &m, scratch, lib3dsc_mesh_scratch_size(&m)), LIB3DSC_OK);
        lib3dsc_write_end(&w);
        CHECK_EQ_INT(lib3dsc_write_end(&w), LIB3DSC_OK);
        lib3dsc_writer_init(&w, tk_sink_write, NULL, &out);
        lib3dsc_writer_plan(&w, LIB3DSC_PLAN_REPLAY, plan, 2);
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
        v.u32 = 3;
        (void)v;
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
        CHECK_EQ_INT(lib3dsc_write_mesh(&w, &m, scratch, lib3dsc_mesh_scratch_size(&m)), LIB3DSC_OK);
        lib3dsc_write_end(&w);
        CHECK_EQ_INT(lib3dsc_write_end(&w), LIB3DSC_OK);
    }

    memset(&s, 0, sizeof s);
    s.xyz = (float *)malloc(12 * 65535), s.uv = (float *)malloc(8 * 65535);
    s.faces = (uint16_t *)malloc(8 * 65535), s.smooth = (uint32_t *)calloc(65535, 4);
    s.mat = (int16_t *)malloc(2 * 65535);
    s.out_corner_xyz = (float *)malloc(36 * (size_t)nf), s.out_corner_uv = (float *)malloc(24 * (size_t)nf);
    s.out_smooth = (uint32_t *)malloc(4 * (size_t)nf), s.out_mat = (int16_t *)malloc(2 * (size_t)nf);
    memset(&opt, 0, sizeof opt);
    opt.flags = LIB3DSC_STRICT;
    lib3dsc_init(&p, &opt, split_event, &s);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, out.data, out.len), LIB3DSC_OK);
    /* 200704 vertices need at least 4 parts; rows shared across cuts add a few */
    CHECK(s.objects >= 4 && s.objects <= 8);
    CHECK_EQ_INT(s.parts_ok, s.objects);
    CHECK_EQ_STR(s.names[0], "terrain.1");
    CHECK_EQ_STR(s.names[3], "terrain.4");
    /* the count and names a scene writer asks for before writing: the split's */
    CHECK_EQ_INT(lib3dsc_mesh_part_count(&m, scratch, lib3dsc_mesh_scratch_size(&m)), s.objects);
    CHECK_EQ_INT(lib3dsc_mesh_part_count(&m, scratch, 16), 0);
    {
        char name[LIB3DSC_WRITER_STRING_MAX + 1];
        lib3dsc_mesh_part_name(name, m.name, 3);
        CHECK_EQ_STR(name, s.names[2]);
    }
    CHECK_EQ_INT(s.total_faces, nf);
    CHECK(s.total_vertices >= nv && s.total_vertices < nv + 8 * GRID);
    /* the union, face by face in order: corner positions, UVs, groups, materials */
    for (f = 0; f < nf && s.total_faces == nf; f++) {
        uint32_t c;
        for (c = 0; c < 3; c++) {
            uint32_t v0 = faces[3 * f + c];
            bad += memcmp(s.out_corner_xyz + 9 * (size_t)f + 3 * c, xyz + 3 * (size_t)v0, 12) != 0;
            bad += memcmp(s.out_corner_uv + 6 * (size_t)f + 2 * c, uv + 2 * (size_t)v0, 8) != 0;
        }
        bad += s.out_smooth[f] != smooth[f];
        bad += s.out_mat[f] != (mats[f] == LIB3DSC_NO_MATERIAL ? -1 : (int16_t)mats[f]);
    }
    CHECK_EQ_INT(bad, 0);
    fprintf(stderr, "split: %u vertices, %u faces -> %u objects, %u vertices written, %lu bytes\n", nv, nf,
            s.objects, s.total_vertices, (unsigned long)out.len);

    /* a mesh that fits keeps its name and every vertex, unreferenced ones too */
    {
        tk_sink small;
        split_seen t;
        lib3dsc_mesh q = m;
        uint32_t plan[2];
        q.vertex_count = 10, q.face_count = 2; /* faces 0..1 use vertices 0, 1, 449 */
        q.vertex_count = GRID + 2;
        memset(&small, 0, sizeof small);
        lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &small);
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
        CHECK_EQ_INT(lib3dsc_write_mesh(&w, &q, scratch, lib3dsc_mesh_scratch_size(&q)), LIB3DSC_OK);
        lib3dsc_write_end(&w);
        CHECK_EQ_INT(lib3dsc_write_end(&w), LIB3DSC_OK);
        (void)plan;
        memset(&t, 0, sizeof t);
        t.xyz = s.xyz, t.uv = s.uv, t.faces = s.faces, t.smooth = s.smooth, t.mat = s.mat;
        t.out_corner_xyz = s.out_corner_xyz, t.out_corner_uv = s.out_corner_uv;
        t.out_smooth = s.out_smooth, t.out_mat = s.out_mat;
        lib3dsc_init(&p, &opt, split_event, &t);
        CHECK_EQ_INT(lib3dsc_parse_buffer(&p, small.data, small.len), LIB3DSC_OK);
        CHECK_EQ_INT(t.objects, 1);
        CHECK_EQ_STR(t.names[0], "terrain");
        CHECK_EQ_INT(t.total_vertices, GRID + 2);
        CHECK_EQ_INT(t.total_faces, 2);
        CHECK_EQ_FLOAT(t.xyz[3 * (GRID + 1)], 1);
        free(small.data);
    }
    free(s.xyz), free(s.uv), free(s.faces), free(s.smooth), free(s.mat);
    free(s.out_corner_xyz), free(s.out_corner_uv), free(s.out_smooth), free(s.out_mat);
    free(out.data), free(scratch);
    free(xyz), free(uv), free(faces), free(smooth), free(mats);
    CASE_END("split");
}

/* ---- the splitter and vertices no face uses ---- */

typedef struct unused_seen {
    uint8_t *seen;      /* per input vertex: its position was written */
    uint32_t nv, written, objects, faces, empty_parts, part_vertices, bad;
} unused_seen;

static lib3dsc_action unused_event(void *user, const lib3dsc_event *ev)
{
    unused_seen *u = (unused_seen *)user;
    uint32_t i;
    if (ev->type == LIB3DSC_EV_VALUE && ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY) {
        u->written += ev->u.value.count;
        u->part_vertices = ev->u.value.count;
        u->bad += ev->u.value.count > 65535;
        u->objects++;
    }
    if (ev->type == LIB3DSC_EV_VALUE && ev->chunk->id == LIB3DSC_CHUNK_FACE_ARRAY) {
        u->faces += ev->u.value.count;
        u->empty_parts += ev->u.value.count == 0 && u->part_vertices > 0;
    }
    if (ev->type == LIB3DSC_EV_ARRAY && ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY)
        for (i = 0; i < ev->u.array.count; i++) {
            /* vertex i of the input sits at (i, i / 2, 1) */
            const float *q = ev->u.array.data.f32 + 3 * (size_t)i;
            uint32_t k = (uint32_t)q[0];
            if (k < u->nv && q[1] == (float)(k / 2u) && q[2] == 1.0f)
                u->seen[k] = 1;
            else
                u->bad++;
        }
    return LIB3DSC_CONTINUE;
}

/* A mesh of 150000 vertices whose faces use the even ones only: the
 * 75000 odd ones go into the last face part and a part of their own. */
static void test_split_unused(void)
{
    const uint32_t nv = 150000, nf = nv / 2 - 2;
    float *xyz = (float *)malloc(12 * (size_t)nv);
    uint32_t *faces = (uint32_t *)malloc(12 * (size_t)nf), i, missing = 0;
    lib3dsc_mesh m;
    lib3dsc_writer w;
    lib3dsc_parser p;
    lib3dsc_options opt;
    tk_sink out;
    unused_seen u;
    void *scratch;
    CASE_BEGIN;
    for (i = 0; i < nv; i++)
        xyz[3 * i] = (float)i, xyz[3 * i + 1] = (float)(i / 2u), xyz[3 * i + 2] = 1.0f;
    for (i = 0; i < nf; i++)
        faces[3 * i] = 2 * i, faces[3 * i + 1] = 2 * i + 2, faces[3 * i + 2] = 2 * i + 4;
    memset(&m, 0, sizeof m);
    m.name = "comb";
    m.vertex_count = nv, m.vertices = xyz, m.face_count = nf, m.faces = faces;
    scratch = malloc(lib3dsc_mesh_scratch_size(&m));
    memset(&out, 0, sizeof out);
    lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &out);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
    CHECK_EQ_INT(lib3dsc_write_mesh(&w, &m, scratch, lib3dsc_mesh_scratch_size(&m)), LIB3DSC_OK);
    lib3dsc_write_end(&w);
    CHECK_EQ_INT(lib3dsc_write_end(&w), LIB3DSC_OK);
    memset(&u, 0, sizeof u);
    u.nv = nv;
    u.seen = (uint8_t *)calloc(nv, 1);
    memset(&opt, 0, sizeof opt);
    opt.flags = LIB3DSC_STRICT;
    lib3dsc_init(&p, &opt, unused_event, &u);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, out.data, out.len), LIB3DSC_OK);
    for (i = 0; i < nv; i++)
        missing += !u.seen[i];
    CHECK_EQ_INT(missing, 0);
    CHECK_EQ_INT(u.bad, 0);
    CHECK(u.written >= nv);
    CHECK_EQ_INT(u.faces, nf);
    CHECK_EQ_INT(u.empty_parts, 1); /* 75000 unused: the rest of the last face part's room, then one more */
    CHECK(u.objects >= 3);
    fprintf(stderr, "split with unused vertices: %u vertices (%u unused), %u faces -> %u objects, %u vertices written\n",
            nv, nv / 2, nf, u.objects, u.written);
    free(u.seen);
    free(out.data);
    free(scratch);
    free(faces);
    free(xyz);
    CASE_END("splitter: vertices no face uses");
}

int main(int argc, char **argv)
{
    int i;
    test_scene();
    test_refusals();
    test_beside_faces();
    test_split();
    test_split_unused();
    for (i = 1; i < argc; i++)
        roundtrip_file(argv[i]);
    fprintf(stderr, "round trips: %d files\n", argc - 1);
    return tk_finish("test_writer");
}
