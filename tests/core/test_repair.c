/* SPDX-License-Identifier: BSD-3-Clause */
/* The repair passes (lib3dsc_survey, lib3dsc_repairer): the damaged inputs
 * of tests/check_copy.py, each repaired into a file the strict parser
 * accepts with exactly the faces, lists and counts expected; well-formed
 * files (the arguments) copied byte for byte; the APIs' own errors.
 *
 * usage: test_repair FILE... */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

/* ---- a counting allocator that can refuse ------------------------------- */

typedef struct allocator {
    long live;          /* blocks not freed */
    long calls;
    long fail_at;       /* refuse the n-th allocation (1-based; 0 never) */
} allocator;

static void *test_grow(void *ctx, void *p, size_t size)
{
    allocator *a = (allocator *)ctx;
    void *q;
    if (size == 0) {
        if (p)
            a->live--;
        free(p);
        return NULL;
    }
    if (++a->calls == a->fail_at)
        return NULL;
    q = realloc(p, size);
    if (q && !p)
        a->live++;
    return q;
}

/* ---- the two passes -------------------------------------------------------- */

static lib3dsc_action survey_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_survey_event((lib3dsc_survey *)user, ev);
}

static lib3dsc_action repair_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_repair_event((lib3dsc_repairer *)user, ev);
}

/* Survey data into s (initialised); the parse status. */
static lib3dsc_status survey(const uint8_t *data, size_t len, size_t piece, lib3dsc_survey *s)
{
    lib3dsc_parser p;
    lib3dsc_init(&p, NULL, survey_event, s);
    return tk_feed_all(&p, data, len, piece);
}

/* Both passes into out (zeroed here), with a seek callback when the
 * survey says lengths are patched.  Returns the first failure: the
 * survey's parse, lib3dsc_survey_end, or the writing parse. */
static lib3dsc_status repair(const uint8_t *data, size_t len, unsigned flags, lib3dsc_survey *s,
                             allocator *a, tk_sink *out)
{
    lib3dsc_writer w;
    lib3dsc_repairer r;
    lib3dsc_parser p;
    lib3dsc_status st;
    memset(out, 0, sizeof *out);
    lib3dsc_survey_init(s, test_grow, a);
    if ((st = survey(data, len, 0, s)) < 0)
        return st;
    if ((st = lib3dsc_survey_end(s)) < 0)
        return st;
    lib3dsc_writer_init(&w, tk_sink_write, lib3dsc_repair_patches(s, flags) ? tk_sink_seek : NULL, out);
    CHECK_EQ_INT(lib3dsc_repair_init(&r, &w, s, flags), LIB3DSC_OK);
    lib3dsc_init(&p, NULL, repair_event, &r);
    st = tk_feed_all(&p, data, len, 7);
    if (lib3dsc_writer_error(&w)->code < 0)
        return lib3dsc_writer_error(&w)->code;
    return st;
}

/* ---- what a parse holds ----------------------------------------------------- */

typedef struct contents {
    lib3dsc_summary summary;
    uint16_t faces[16][4];
    uint32_t nfaces;
    uint16_t groups[16];
    uint32_t ngroups;
    uint32_t smooth[16];
    uint32_t nsmooth;
    unsigned long excess, doubles, floats;
    float percent;
} contents;

static void record_array(contents *c, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    uint32_t i;
    for (i = 0; i < a->count; i++) {
        switch (ev->chunk->id) {
        case LIB3DSC_CHUNK_FACE_ARRAY:
            if (c->nfaces < 16)
                memcpy(c->faces[c->nfaces++], a->data.u16 + 4 * i, 4 * sizeof(uint16_t));
            break;
        case LIB3DSC_CHUNK_MSH_MAT_GROUP:
            if (c->ngroups < 16)
                c->groups[c->ngroups++] = a->data.u16[i];
            break;
        case LIB3DSC_CHUNK_SMOOTH_GROUP:
            if (c->nsmooth < 16)
                c->smooth[c->nsmooth++] = a->data.u32[i];
            break;
        default:
            break;
        }
    }
}

static lib3dsc_action record_event(void *user, const lib3dsc_event *ev)
{
    contents *c = (contents *)user;
    if (ev->type == LIB3DSC_EV_ARRAY)
        record_array(c, ev);
    else if (ev->type == LIB3DSC_EV_RAW && ev->u.raw.kind == LIB3DSC_RAW_EXCESS)
        c->excess += ev->u.raw.size;
    else if (ev->type == LIB3DSC_EV_VALUE && ev->chunk->id == LIB3DSC_CHUNK_FLOAT_PERCENTAGE) {
        c->floats++;
        c->percent = ev->u.value.f32;
    } else if (ev->type == LIB3DSC_EV_BEGIN && ev->chunk->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE)
        c->doubles++;
    lib3dsc_summary_event(&c->summary, ev);
    return LIB3DSC_CONTINUE; /* every byte, unknown chunks too */
}

static lib3dsc_status read_back(const uint8_t *data, size_t len, uint32_t flags, contents *c)
{
    lib3dsc_parser p;
    lib3dsc_options opt;
    memset(c, 0, sizeof *c);
    memset(&opt, 0, sizeof opt);
    opt.flags = flags;
    lib3dsc_summary_init(&c->summary);
    lib3dsc_init(&p, &opt, record_event, c);
    return tk_feed_all(&p, data, len, 0);
}

/* ---- the damaged files of check_copy.py --------------------------------- */

typedef struct scene {
    const uint16_t (*faces)[4];
    unsigned nfaces;
    const uint16_t *groups;
    unsigned ngroups;
    const uint32_t *smooth;
    unsigned nsmooth;
    unsigned point_excess;      /* bytes after the points */
    int short_chunk;            /* a MASTER_SCALE of 2 bytes in 3D3D */
    int misplaced_chunk;        /* a POINT_ARRAY in 3D3D */
    int shininess_double;       /* a DOUBLE_PERCENTAGE in the material */
    int faces_first;            /* the face array before the point array */
    int no_points;              /* no point array; the faces written twice,
                                 * as two face arrays */
    int lists_beside;           /* the face-material and smoothing lists
                                 * after the face array, under the mesh (the
                                 * exporter dialect) */
    int second_points;          /* a second point array after the faces,
                                 * of 3 vertices (face 1 uses vertex 3) */
} scene;

static const uint16_t quad_faces[2][4] = {{0, 1, 2, 7}, {0, 2, 3, 7}};
static const uint16_t quad_groups[2] = {0, 1};
static const uint32_t quad_smooth[2] = {1, 1};

static void build_points(tk_buf *b, const scene *sc)
{
    static const float pts[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    unsigned i, k;
    tk_begin(b, LIB3DSC_CHUNK_POINT_ARRAY); tk_u16(b, 4);
    for (i = 0; i < 4; i++)
        for (k = 0; k < 3; k++)
            tk_f32(b, pts[i][k]);
    for (i = 0; i < sc->point_excess; i++)
        tk_u8(b, i + 1);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_TEX_VERTS); tk_u16(b, 4);
    for (i = 0; i < 4; i++) {
        tk_f32(b, pts[i][0]);
        tk_f32(b, pts[i][1]);
    }
    tk_end(b);
}

static void build_faces(tk_buf *b, const scene *sc)
{
    const uint16_t (*faces)[4] = sc->faces ? sc->faces : quad_faces;
    unsigned nfaces = sc->faces ? sc->nfaces : 2, i, k;
    const uint16_t *groups = sc->groups ? sc->groups : quad_groups;
    unsigned ngroups = sc->groups ? sc->ngroups : 2;
    const uint32_t *smooth = sc->smooth ? sc->smooth : quad_smooth;
    unsigned nsmooth = sc->smooth ? sc->nsmooth : 2;
    tk_begin(b, LIB3DSC_CHUNK_FACE_ARRAY); tk_u16(b, nfaces);
    for (i = 0; i < nfaces; i++)
        for (k = 0; k < 4; k++)
            tk_u16(b, faces[i][k]);
    if (sc->lists_beside)
        tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_MSH_MAT_GROUP); tk_str(b, "red"); tk_u16(b, ngroups);
    for (i = 0; i < ngroups; i++)
        tk_u16(b, groups[i]);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_SMOOTH_GROUP);
    for (i = 0; i < nsmooth; i++)
        tk_u32(b, smooth[i]);
    tk_end(b);
    if (!sc->lists_beside)
        tk_end(b);
}

/* A quad (4 vertices, 2 faces) with UVs, a material list and smoothing,
 * with what sc changes. */
static void build(tk_buf *b, const scene *sc)
{
    tk_open_mdata(b);
    tk_begin(b, LIB3DSC_CHUNK_MAT_ENTRY);
    tk_begin(b, LIB3DSC_CHUNK_MAT_NAME); tk_str(b, "red"); tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_MAT_DIFFUSE);
    tk_begin(b, LIB3DSC_CHUNK_COLOR_F); tk_f32(b, 1); tk_f32(b, 0); tk_f32(b, 0); tk_end(b);
    tk_end(b);
    if (sc->shininess_double) {
        tk_begin(b, LIB3DSC_CHUNK_MAT_SHININESS);
        tk_begin(b, LIB3DSC_CHUNK_DOUBLE_PERCENTAGE); tk_f64(b, 0.25); tk_end(b);
        tk_end(b);
    }
    tk_end(b);
    if (sc->short_chunk) {
        tk_begin(b, LIB3DSC_CHUNK_MASTER_SCALE); tk_u16(b, 0); tk_end(b);
    }
    if (sc->misplaced_chunk) {
        tk_begin(b, LIB3DSC_CHUNK_POINT_ARRAY); tk_u16(b, 0); tk_end(b);
    }
    tk_begin(b, LIB3DSC_CHUNK_NAMED_OBJECT); tk_str(b, "quad");
    tk_begin(b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    if (sc->no_points) {
        build_faces(b, sc);
        build_faces(b, sc);
    } else if (sc->faces_first) {
        build_faces(b, sc);
        build_points(b, sc);
    } else {
        build_points(b, sc);
        build_faces(b, sc);
    }
    if (sc->second_points) {
        unsigned i;
        tk_begin(b, LIB3DSC_CHUNK_POINT_ARRAY); tk_u16(b, 3);
        for (i = 0; i < 9; i++)
            tk_f32(b, (float)i);
        tk_end(b);
    }
    tk_end(b);
    tk_end(b);
    tk_end(b);
    tk_end(b);
}

/* What the repair of a case must give. */
typedef struct outcome {
    unsigned long dropped_chunks, dropped_faces, shortened_lists;
    long chunk_change;                  /* chunks after - before */
    unsigned nfaces;
    uint16_t faces[4][4];
    unsigned ngroups;
    uint16_t groups[4];
    uint32_t smooth[4];                 /* one per kept face */
    long vertex_change;                 /* vertices after - before */
} outcome;

/* Repairs data and checks the survey's counts, that the strict parser
 * takes the result without a warning, and what it holds. */
static void check_repair(const char *name, const uint8_t *data, size_t len, const outcome *want)
{
    CASE_BEGIN;
    lib3dsc_survey s;
    allocator a = {0, 0, 0};
    tk_sink out;
    contents before, after;
    unsigned i, k;
    CHECK_EQ_INT(repair(data, len, 0, &s, &a, &out), LIB3DSC_OK);
    CHECK_EQ_INT(s.warnings, 1);
    CHECK_EQ_INT(s.doubles, 0);
    CHECK_EQ_INT(s.dropped_chunks, want->dropped_chunks);
    CHECK_EQ_INT(s.dropped_faces, want->dropped_faces);
    CHECK_EQ_INT(s.shortened_lists, want->shortened_lists);
    CHECK_EQ_INT(lib3dsc_repair_patches(&s, 0), 1);
    lib3dsc_survey_free(&s);
    CHECK_EQ_INT(a.live, 0);
    read_back(data, len, 0, &before);
    CHECK_EQ_INT(read_back(out.data, out.len, LIB3DSC_STRICT, &after), LIB3DSC_OK);
    CHECK_EQ_INT(after.summary.warnings, 0);
    CHECK_EQ_INT(after.excess, 0);
    CHECK_EQ_INT((long)after.summary.vertices - (long)before.summary.vertices, want->vertex_change);
    CHECK_EQ_INT(after.summary.texcoords, before.summary.texcoords);
    CHECK_EQ_INT(after.summary.materials, before.summary.materials);
    CHECK_EQ_INT(after.summary.meshes, before.summary.meshes);
    CHECK_EQ_INT(after.summary.faces, before.summary.faces - want->dropped_faces);
    CHECK_EQ_INT((long)after.summary.chunks - (long)before.summary.chunks, want->chunk_change);
    CHECK_EQ_INT(after.nfaces, want->nfaces);
    for (i = 0; i < want->nfaces && i < after.nfaces; i++)
        for (k = 0; k < 4; k++)
            CHECK_EQ_INT(after.faces[i][k], want->faces[i][k]);
    CHECK_EQ_INT(after.ngroups, want->ngroups);
    for (i = 0; i < want->ngroups && i < after.ngroups; i++)
        CHECK_EQ_INT(after.groups[i], want->groups[i]);
    CHECK_EQ_INT(after.nsmooth, want->nfaces);
    for (i = 0; i < want->nfaces && i < after.nsmooth; i++)
        CHECK_EQ_INT(after.smooth[i], want->smooth[i]);
    free(out.data);
    CASE_END(name);
}

static void check_scene(const char *name, const scene *sc, const outcome *want)
{
    tk_buf b;
    build(&b, sc);
    check_repair(name, b.data, b.len, want);
    tk_free(&b);
}

static void test_damaged(void)
{
    static const uint16_t bad_face[2][4] = {{0, 1, 9, 7}, {0, 2, 3, 7}};
    static const uint16_t bad_second[4][4] = {{0, 1, 2, 7}, {0, 1, 9, 7}, {0, 2, 3, 7}, {1, 2, 3, 7}};
    static const uint16_t shuffled[4] = {3, 1, 0, 2};
    static const uint32_t four_masks[4] = {1, 2, 4, 8};
    static const uint16_t bad_entry[2] = {0, 5};
    static const uint32_t one_mask[1] = {1}, three_masks[3] = {1, 2, 4};
    /* dropped chunks, faces, lists; chunk change; faces; groups; masks */
    static const outcome intact = {0, 0, 0, 0, 2, {{0, 1, 2, 7}, {0, 2, 3, 7}}, 2, {0, 1}, {1, 1}};
    scene sc;
    outcome want;
    tk_buf b;
    size_t stated;

    memset(&sc, 0, sizeof sc);
    sc.smooth = one_mask, sc.nsmooth = 1;
    want = intact, want.smooth[1] = 0; /* padded with "no group" */
    check_scene("smooth-short", &sc, &want);

    memset(&sc, 0, sizeof sc);
    sc.smooth = three_masks, sc.nsmooth = 3;
    want = intact, want.smooth[1] = 2; /* trimmed */
    check_scene("smooth-long", &sc, &want);

    memset(&sc, 0, sizeof sc);
    sc.faces = bad_face, sc.nfaces = 2;
    {
        /* face 0 goes; face 1 becomes face 0, and so does its list entry */
        static const outcome w = {0, 1, 1, 0, 1, {{0, 2, 3, 7}}, 1, {0}, {1}};
        check_scene("bad-face", &sc, &w);
    }

    memset(&sc, 0, sizeof sc);
    sc.faces = bad_second, sc.nfaces = 4;
    sc.groups = shuffled, sc.ngroups = 4;
    sc.smooth = four_masks, sc.nsmooth = 4;
    {
        /* faces 0, 2, 3 become 0, 1, 2 in the list and the smoothing too */
        static const outcome w = {0, 1, 1, 0, 3, {{0, 1, 2, 7}, {0, 2, 3, 7}, {1, 2, 3, 7}},
                                  3, {2, 0, 1}, {1, 4, 8}};
        check_scene("bad-face-renumbered", &sc, &w);
    }

    memset(&sc, 0, sizeof sc);
    sc.groups = bad_entry, sc.ngroups = 2;
    want = intact, want.shortened_lists = 1, want.ngroups = 1, want.groups[1] = 0;
    check_scene("bad-material-entry", &sc, &want);

    memset(&sc, 0, sizeof sc);
    sc.point_excess = 3;
    check_scene("excess-bytes", &sc, &intact);

    memset(&sc, 0, sizeof sc);
    sc.short_chunk = 1;
    want = intact, want.dropped_chunks = 1, want.chunk_change = -1;
    check_scene("short-chunk", &sc, &want);

    memset(&sc, 0, sizeof sc);
    sc.misplaced_chunk = 1;
    check_scene("misplaced-chunk", &sc, &want);

    memset(&sc, 0, sizeof sc);
    build(&b, &sc);
    stated = b.len + 40; /* the root claims more than there is */
    tk_patch_u32(&b, 2, (uint32_t)stated);
    check_repair("truncated-root", b.data, b.len, &intact);
    tk_free(&b);

    build(&b, &sc);
    tk_bytes(&b, "\0\0\0\0\0\0\0", 7);
    check_repair("trailing-bytes", b.data, b.len, &intact);
    tk_free(&b);

    memset(&sc, 0, sizeof sc);
    sc.faces_first = 1;
    sc.faces = bad_face, sc.nfaces = 2;
    sc.smooth = four_masks, sc.nsmooth = 2;
    {
        /* the faces come before the vertex count: face 0 still goes, and
         * its list entry and mask with it */
        static const outcome w = {0, 1, 1, 0, 1, {{0, 2, 3, 7}}, 1, {0}, {2}};
        check_scene("faces-before-points", &sc, &w);
    }

    memset(&sc, 0, sizeof sc);
    sc.second_points = 1;
    want = intact, want.dropped_chunks = 1, want.chunk_change = -1, want.vertex_change = -3;
    check_scene("second-point-array-too-short", &sc, &want); /* it goes; the faces stay */

    memset(&sc, 0, sizeof sc);
    sc.no_points = 1;
    {
        /* both face arrays go, with their four lists */
        static const outcome w = {2, 4, 0, -6, 0, {{0}}, 0, {0}, {0}};
        check_scene("faces-without-vertices", &sc, &w);
    }
}

/* The exporter dialect: face lists beside their face array are moved back
 * into it, giving the file with the lists in place byte for byte. */
static void test_lists_beside(void)
{
    CASE_BEGIN;
    scene sc;
    tk_buf beside, in_place;
    lib3dsc_survey s;
    allocator a = {0, 0, 0};
    tk_sink out;
    memset(&sc, 0, sizeof sc);
    build(&in_place, &sc);
    sc.lists_beside = 1;
    build(&beside, &sc);
    CHECK(beside.len == in_place.len && memcmp(beside.data, in_place.data, beside.len) != 0);
    CHECK_EQ_INT(repair(beside.data, beside.len, 0, &s, &a, &out), LIB3DSC_OK);
    CHECK_EQ_INT(s.warnings, 2);
    CHECK_EQ_INT(s.moved_lists, 2);
    CHECK_EQ_INT(s.dropped_chunks + s.dropped_faces + s.shortened_lists, 0);
    CHECK_EQ_INT(out.len, in_place.len);
    CHECK(out.len == in_place.len && memcmp(out.data, in_place.data, out.len) == 0);
    lib3dsc_survey_free(&s);
    CHECK_EQ_INT(a.live, 0);
    free(out.data);
    tk_free(&beside);
    tk_free(&in_place);
    CASE_END("lists beside their face array moved into it");
}

/* A well-formed file needs no memory and comes out byte for byte, with
 * stated lengths (no seek) or, with LIB3DSC_REPAIR_PATCH, patched ones. */
static void check_exact(const char *name, const uint8_t *data, size_t len)
{
    CASE_BEGIN;
    lib3dsc_survey s;
    tk_sink out;
    unsigned flags;
    for (flags = 0; flags <= LIB3DSC_REPAIR_PATCH; flags += LIB3DSC_REPAIR_PATCH) {
        allocator a = {0, 0, 0};
        CHECK_EQ_INT(repair(data, len, flags, &s, &a, &out), LIB3DSC_OK);
        CHECK_EQ_INT(s.warnings, 0);
        CHECK_EQ_INT(s.dropped_chunks + s.dropped_faces + s.shortened_lists, 0);
        CHECK_EQ_INT(a.calls, 0);
        CHECK_EQ_INT(lib3dsc_repair_patches(&s, flags), s.doubles != 0 || flags != 0);
        if (s.doubles == 0) {
            CHECK_EQ_INT(out.len, len);
            CHECK(out.len == len && memcmp(out.data, data, len) == 0);
            CHECK_EQ_INT(out.seeks != 0, flags != 0);
        }
        lib3dsc_survey_free(&s);
        free(out.data);
    }
    CASE_END(name);
}

static void test_files(int argc, char **argv)
{
    int i, copied = 0;
    for (i = 1; i < argc; i++) {
        size_t len;
        uint8_t *data = tk_read_file(argv[i], &len);
        tk_log log;
        lib3dsc_parser p;
        CHECK(data != NULL);
        if (!data)
            continue;
        tk_log_init(&log);
        /* only the files the strict parser takes are copied exactly */
        if (tk_parse(data, len, 0, LIB3DSC_STRICT, &log, &p) == LIB3DSC_OK) {
            check_exact(argv[i], data, len);
            copied++;
        }
        tk_log_free(&log);
        free(data);
    }
    CHECK(copied > 0);
}

static void test_double(void)
{
    CASE_BEGIN;
    scene sc;
    tk_buf b;
    lib3dsc_survey s;
    allocator a = {0, 0, 0};
    tk_sink out;
    contents c;
    memset(&sc, 0, sizeof sc);
    sc.shininess_double = 1;
    build(&b, &sc);
    CHECK_EQ_INT(repair(b.data, b.len, 0, &s, &a, &out), LIB3DSC_OK);
    CHECK_EQ_INT(s.warnings, 0);
    CHECK_EQ_INT(s.doubles, 1);
    CHECK_EQ_INT(lib3dsc_repair_patches(&s, 0), 1);
    CHECK_EQ_INT(read_back(out.data, out.len, LIB3DSC_STRICT, &c), LIB3DSC_OK);
    CHECK_EQ_INT(c.doubles, 0);
    CHECK_EQ_INT(c.floats, 1);
    CHECK_EQ_FLOAT(c.percent, 0.25f);
    CHECK_EQ_INT(out.len, b.len - 4); /* a double became a float */
    lib3dsc_survey_free(&s);
    free(out.data);
    tk_free(&b);
    CASE_END("DOUBLE_PERCENTAGE written as FLOAT_PERCENTAGE");
}

/* ---- the APIs' own errors ------------------------------------------------- */

static void test_out_of_memory(void)
{
    CASE_BEGIN;
    static const uint16_t bad_face[2][4] = {{0, 1, 9, 7}, {0, 2, 3, 7}};
    scene sc;
    tk_buf b;
    lib3dsc_survey s;
    lib3dsc_repairer r;
    lib3dsc_writer w;
    tk_sink out;
    long n, needed;
    allocator a = {0, 0, 0};
    memset(&sc, 0, sizeof sc);
    sc.faces = bad_face, sc.nfaces = 2;
    build(&b, &sc);
    /* how many allocations the survey makes: the fixes, the renumbering, the list */
    CHECK_EQ_INT(repair(b.data, b.len, 0, &s, &a, &out), LIB3DSC_OK);
    needed = a.calls;
    CHECK_EQ_INT(needed, 3);
    lib3dsc_survey_free(&s);
    free(out.data);
    /* refuse each one in turn: a clear status, nothing leaked */
    for (n = 1; n <= needed; n++) {
        allocator refusing = {0, 0, 0};
        refusing.fail_at = n;
        CHECK_EQ_INT(repair(b.data, b.len, 0, &s, &refusing, &out), LIB3DSC_E_STOPPED);
        CHECK_EQ_INT(lib3dsc_survey_end(&s), LIB3DSC_E_MEMORY);
        CHECK_EQ_INT(lib3dsc_survey_event(&s, NULL), LIB3DSC_STOP); /* sticky */
        lib3dsc_writer_init(&w, tk_sink_write, tk_sink_seek, &out);
        CHECK_EQ_INT(lib3dsc_repair_init(&r, &w, &s, 0), LIB3DSC_E_ARG);
        lib3dsc_survey_free(&s);
        CHECK_EQ_INT(refusing.live, 0);
        free(out.data);
    }
    /* no allocator at all */
    lib3dsc_survey_init(&s, NULL, NULL);
    CHECK_EQ_INT(survey(b.data, b.len, 0, &s), LIB3DSC_E_STOPPED);
    CHECK_EQ_INT(lib3dsc_survey_end(&s), LIB3DSC_E_MEMORY);
    lib3dsc_survey_free(&s);
    CHECK_EQ_STR(lib3dsc_strerror(LIB3DSC_E_MEMORY), TK_TEXT("out of memory", ""));
    tk_free(&b);
    CASE_END("out of memory");
}

static void test_arguments(void)
{
    CASE_BEGIN;
    lib3dsc_survey s;
    lib3dsc_repairer r;
    lib3dsc_writer w;
    tk_sink out;
    memset(&out, 0, sizeof out);
    CHECK_EQ_INT(lib3dsc_survey_init(NULL, NULL, NULL), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_survey_end(NULL), LIB3DSC_E_ARG);
    lib3dsc_survey_free(NULL);
    CHECK_EQ_INT(lib3dsc_survey_init(&s, NULL, NULL), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_survey_end(&s), LIB3DSC_OK);
    lib3dsc_writer_init(&w, tk_sink_write, NULL, &out);
    CHECK_EQ_INT(lib3dsc_repair_init(NULL, &w, &s, 0), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_repair_init(&r, NULL, &s, 0), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_repair_init(&r, &w, NULL, 0), LIB3DSC_E_ARG);
    CHECK_EQ_INT(lib3dsc_repair_init(&r, &w, &s, 0), LIB3DSC_OK);
    lib3dsc_survey_free(&s);
    CASE_END("arguments");
}

/* The write pass of s over data into a sink; the parse status. */
static lib3dsc_status write_pass(const tk_buf *b, const lib3dsc_survey *s, lib3dsc_seek_fn seek,
                                 long fail_after, lib3dsc_writer *w)
{
    lib3dsc_repairer r;
    lib3dsc_parser p;
    tk_sink out;
    lib3dsc_status st;
    memset(&out, 0, sizeof out);
    out.fail_after = fail_after;
    lib3dsc_writer_init(w, tk_sink_write, seek, &out);
    lib3dsc_repair_init(&r, w, s, 0);
    lib3dsc_init(&p, NULL, repair_event, &r);
    st = tk_feed_all(&p, b->data, b->len, 0);
    free(out.data);
    return st;
}

/* The writer's failures stop the write pass and stay in the writer. */
static void test_writer_failures(void)
{
    CASE_BEGIN;
    static const uint32_t one_mask[1] = {1};
    scene sc;
    tk_buf b;
    lib3dsc_survey s;
    lib3dsc_writer w;
    allocator a = {0, 0, 0};
    memset(&sc, 0, sizeof sc);
    sc.smooth = one_mask, sc.nsmooth = 1;
    build(&b, &sc);
    lib3dsc_survey_init(&s, test_grow, &a);
    CHECK_EQ_INT(survey(b.data, b.len, 1, &s), LIB3DSC_OK);
    CHECK_EQ_INT(lib3dsc_survey_end(&s), LIB3DSC_OK);
    /* a repair patches lengths: without a seek callback the writer refuses */
    CHECK_EQ_INT(write_pass(&b, &s, NULL, 0, &w), LIB3DSC_E_STOPPED);
    CHECK_EQ_INT(lib3dsc_writer_error(&w)->code, LIB3DSC_E_ARG);
    /* the sink fails on its first write */
    CHECK_EQ_INT(write_pass(&b, &s, tk_sink_seek, 1, &w), LIB3DSC_E_STOPPED);
    CHECK_EQ_INT(lib3dsc_writer_error(&w)->code, LIB3DSC_E_IO);
    lib3dsc_survey_free(&s);
    CHECK_EQ_INT(a.live, 0);
    tk_free(&b);
    CASE_END("writer failures");
}

int main(int argc, char **argv)
{
    test_damaged();
    test_lists_beside();
    test_double();
    test_files(argc, argv);
    test_out_of_memory();
    test_arguments();
    test_writer_failures();
    return tk_finish("test_repair");
}
