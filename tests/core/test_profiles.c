/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The build-time profiles (config.h) against the full profile with names,
 * on every input given (files, or directories of them), lenient and strict:
 *
 *   geometry   the same events as full for the chunks it keeps; a chunk it
 *              does not know comes as BEGIN (no info), its payload as
 *              LIB3DSC_RAW_UNKNOWN pieces of the input's bytes, END, and
 *              nothing of what full reads inside it (sub-chunks, values,
 *              warnings, nor the E_PARENT warning about a misplaced one).
 *              Where full fails on such a chunk or inside one, geometry
 *              gives full's events before it; where the input ends inside one, both
 *              fail with E_TRUNCATED at its end, but for lenient full
 *              accepting an end between two of its sub-chunks.
 *   no names   the same events, statuses and errors; every text "", chunk
 *              names the id in hex.
 *
 * Each profile is compiled into this test from the core's sources, its
 * symbols renamed (test_profiles_rename.h), so the test runs in any build.
 */
#include <stdlib.h>
#include <string.h>

#include "fuzz_digest.h"
#include "testkit.h"

#define DECLARE(prefix) \
    lib3dsc_status prefix##lib3dsc_init(lib3dsc_parser *, const lib3dsc_options *, lib3dsc_event_fn, void *); \
    lib3dsc_status prefix##lib3dsc_feed(lib3dsc_parser *, const void *, size_t, size_t *); \
    lib3dsc_status prefix##lib3dsc_finish(lib3dsc_parser *); \
    const lib3dsc_error *prefix##lib3dsc_last_error(const lib3dsc_parser *); \
    const lib3dsc_chunk_info *prefix##lib3dsc_chunk_lookup(uint16_t); \
    const char *prefix##lib3dsc_chunk_name(uint16_t); \
    const char *prefix##lib3dsc_strerror(lib3dsc_status); \
    unsigned prefix##lib3dsc_config(void);
DECLARE(full_)
DECLARE(geo_)
DECLARE(nn_)

typedef struct decoder {
    const char *name;
    lib3dsc_status (*init)(lib3dsc_parser *, const lib3dsc_options *, lib3dsc_event_fn, void *);
    lib3dsc_status (*feed)(lib3dsc_parser *, const void *, size_t, size_t *);
    lib3dsc_status (*finish)(lib3dsc_parser *);
    const lib3dsc_error *(*last_error)(const lib3dsc_parser *);
    const lib3dsc_chunk_info *(*lookup)(uint16_t);
} decoder;

#define DECODER(prefix, name) \
    { name, prefix##lib3dsc_init, prefix##lib3dsc_feed, prefix##lib3dsc_finish, prefix##lib3dsc_last_error, \
      prefix##lib3dsc_chunk_lookup }
static const decoder full = DECODER(full_, "full"), geo = DECODER(geo_, "geometry"),
                     nn = DECODER(nn_, "full, no names");

/* One event, reduced to what two profiles must agree on. */
typedef struct ev {
    int type;
    uint16_t id;
    int known;
    uint32_t offset, depth, length;
    int code;           /* warnings */
    uint16_t warn_id;   /* the chunk a warning is about */
    uint64_t digest;    /* value, batch, raw bytes, or warning details */
} ev;

typedef struct run {
    ev *e;
    size_t n, cap;
    lib3dsc_status status;
    lib3dsc_error error;
} run;

static ev *push(run *r)
{
    ev *e;
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 256;
        r->e = (ev *)realloc(r->e, r->cap * sizeof *r->e);
        if (!r->e)
            abort();
    }
    e = &r->e[r->n++];
    memset(e, 0, sizeof *e);
    return e;
}

static lib3dsc_action record(void *user, const lib3dsc_event *x)
{
    run *r = (run *)user;
    ev *e = push(r);
    uint64_t h = H_INIT;
    e->type = x->type;
    if (x->chunk) {
        e->id = x->chunk->id;
        e->known = x->chunk->info != NULL;
        e->offset = x->chunk->offset;
        e->depth = x->chunk->depth;
        e->length = x->chunk->length;
    }
    switch (x->type) {
    case LIB3DSC_EV_VALUE: h_value(&h, x->chunk->info->layout, &x->u.value); break;
    case LIB3DSC_EV_ARRAY: h_array(&h, x->chunk->info->layout, &x->u.array); break;
    case LIB3DSC_EV_RAW:
        h_u32(&h, x->u.raw.offset);
        h_u32(&h, x->u.raw.kind);
        h_bytes(&h, x->u.raw.bytes, x->u.raw.size);
        break;
    case LIB3DSC_EV_WARNING:
        e->code = x->u.warning.code;
        e->warn_id = x->u.warning.chunk_id;
        h_u32(&h, x->u.warning.offset);
        h_u32(&h, x->u.warning.detail);
        h_u32(&h, x->u.warning.chunk_offset);
        h_u16s(&h, x->u.warning.path, x->u.warning.depth);
        break;
    default: break;
    }
    e->digest = h;
    return LIB3DSC_CONTINUE;
}

static void parse(const decoder *d, const uint8_t *data, size_t len, uint32_t flags, run *r)
{
    lib3dsc_parser p;
    lib3dsc_options o;
    memset(&o, 0, sizeof o);
    o.flags = flags;
    r->n = 0;
    d->init(&p, &o, record, r);
    r->status = d->feed(&p, data, len, NULL);
    if (r->status >= 0)
        r->status = d->finish(&p);
    r->error = *d->last_error(&p);
}

static int same_ev(const ev *a, const ev *b)
{
    return a->type == b->type && a->id == b->id && a->known == b->known && a->offset == b->offset &&
           a->depth == b->depth && a->length == b->length && a->code == b->code && a->warn_id == b->warn_id &&
           a->digest == b->digest;
}

static void report(const char *what, const char *path, uint32_t flags, size_t i, const ev *a, const ev *b)
{
    fprintf(stderr, "%s: %s (%s), event %lu: type %d %04X@%lu known %d code %d / type %d %04X@%lu known %d "
            "code %d\n", what, path, flags ? "strict" : "lenient", (unsigned long)i, a ? a->type : 0,
            a ? a->id : 0, a ? (unsigned long)a->offset : 0, a ? a->known : 0, a ? a->code : 0, b ? b->type : 0,
            b ? b->id : 0, b ? (unsigned long)b->offset : 0, b ? b->known : 0, b ? b->code : 0);
}

/* The raw pieces geometry gives for the payload of a chunk it does not
 * know, as far as the input goes. */
static size_t expect_raw(run *out, const ev *begin, const uint8_t *data, size_t len)
{
    uint32_t start = begin->offset + 6u, end = begin->offset + begin->length, at;
    size_t n = 0;
    for (at = start; at < end; at += LIB3DSC_SCRATCH_SIZE) {
        uint32_t size = end - at < LIB3DSC_SCRATCH_SIZE ? end - at : LIB3DSC_SCRATCH_SIZE;
        ev *e;
        uint64_t h = H_INIT;
        if ((size_t)at + size > len)
            break; /* a piece cut by the end of input never comes */
        e = push(out);
        e->type = LIB3DSC_EV_RAW;
        e->id = begin->id;
        e->offset = begin->offset;
        e->depth = begin->depth;
        e->length = begin->length;
        h_u32(&h, at);
        h_u32(&h, LIB3DSC_RAW_UNKNOWN);
        h_bytes(&h, data + at, size);
        e->digest = h;
        n++;
    }
    return n;
}

/* Full's events as geometry must give them.  *cut: full's parse ended
 * (failed) inside a chunk geometry reads raw, so geometry goes on past it. */
static void project(const run *f, const uint8_t *data, size_t len, run *out, int *cut)
{
    size_t i = 0;
    out->n = 0;
    *cut = 0;
    while (i < f->n) {
        const ev *e = &f->e[i];
        if (e->type == LIB3DSC_EV_WARNING && e->code == LIB3DSC_E_PARENT && geo_lib3dsc_chunk_lookup(e->warn_id) == NULL &&
            i + 1 < f->n && f->e[i + 1].type == LIB3DSC_EV_BEGIN && f->e[i + 1].id == e->warn_id) {
            i++; /* about a misplaced chunk geometry does not know: no warning */
            continue;
        }
        if (e->type == LIB3DSC_EV_BEGIN && e->known && geo_lib3dsc_chunk_lookup(e->id) == NULL) {
            size_t j;
            ev *b = push(out);
            *b = *e;
            b->known = 0;
            b->digest = H_INIT;
            expect_raw(out, e, data, len);
            for (j = i + 1; j < f->n; j++)
                if (f->e[j].type == LIB3DSC_EV_END && f->e[j].offset == e->offset && f->e[j].depth == e->depth)
                    break;
            if (j == f->n) {
                *cut = 1; /* no END: the parse stopped inside */
                return;
            }
            b = push(out);
            *b = f->e[j];
            b->known = 0;
            i = j + 1;
            continue;
        }
        *push(out) = *e;
        i++;
    }
}

static int failures_here;

static void compare(const char *what, const char *path, uint32_t flags, const run *want, const run *got,
                    size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (i >= got->n || i >= want->n || !same_ev(&want->e[i], &got->e[i])) {
            report(what, path, flags, i, i < want->n ? &want->e[i] : NULL, i < got->n ? &got->e[i] : NULL);
            CHECK(0);
            failures_here++;
            return;
        }
        tk_checks++;
    }
}

static void check_input(const char *path, const uint8_t *data, size_t len)
{
    static run f, g, n, proj;
    uint32_t flags;
    for (flags = 0; flags <= LIB3DSC_STRICT; flags += LIB3DSC_STRICT) {
        int cut;
        parse(&full, data, len, flags, &f);
        parse(&geo, data, len, flags, &g);
        parse(&nn, data, len, flags, &n);
        /* no names: the same stream, the same error but for its text */
        compare("no names", path, flags, &f, &n, f.n > n.n ? f.n : n.n);
        CHECK_EQ_INT(n.status, f.status);
        CHECK_EQ_INT(n.error.code, f.error.code);
        CHECK_EQ_INT(n.error.offset, f.error.offset);
        CHECK_EQ_INT(n.error.depth, f.error.depth);
        CHECK_EQ_INT(n.error.detail, f.error.detail);
        CHECK(memcmp(n.error.path, f.error.path, sizeof f.error.path) == 0);
        CHECK_EQ_STR(n.error.message, "");
        /* geometry: full's stream, projected */
        project(&f, data, len, &proj, &cut);
        if (f.status < 0) {
            /* full failed on a chunk geometry does not know (strict: a
             * misplaced one), or inside one: geometry goes on past it */
            unsigned k;
            for (k = 0; k < f.error.depth; k++)
                cut |= geo_lib3dsc_chunk_lookup(f.error.path[k]) == NULL;
        }
        if (cut) {
            compare("geometry (before full's failure)", path, flags, &proj, &g, proj.n);
            continue;
        }
        if (g.status == LIB3DSC_E_TRUNCATED && g.error.offset == len && f.status != g.status) {
            /* lenient full accepted an end between two sub-chunks of a
             * chunk geometry reads raw: the events up to the end agree */
            CHECK(f.status == LIB3DSC_OK && !flags);
            compare("geometry (input ends in a raw chunk)", path, flags, &proj, &g,
                    proj.n < g.n ? proj.n : g.n);
            continue;
        }
        compare("geometry", path, flags, &proj, &g, proj.n > g.n ? proj.n : g.n);
        CHECK_EQ_INT(g.status, f.status);
        CHECK_EQ_INT(g.error.code, f.error.code);
        CHECK_EQ_INT(g.error.offset, f.error.offset);
    }
}

static void check_path(const char *path, unsigned long *files);

#include <dirent.h>
#include <sys/stat.h>

static void check_path(const char *path, unsigned long *files)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        fprintf(stderr, "test_profiles: cannot read %s\n", path);
        CHECK(0);
        return;
    }
    if (S_ISDIR(st.st_mode)) {
        DIR *d = opendir(path);
        struct dirent *de;
        char **names = NULL;
        size_t n = 0, i;
        if (!d)
            return;
        while ((de = readdir(d)) != NULL) {
            if (de->d_name[0] == '.')
                continue;
            names = (char **)realloc(names, (n + 1) * sizeof *names);
            names[n] = (char *)malloc(strlen(path) + strlen(de->d_name) + 2);
            sprintf(names[n], "%s/%s", path, de->d_name);
            n++;
        }
        closedir(d);
        for (i = 0; i < n; i++) {
            check_path(names[i], files);
            free(names[i]);
        }
        free(names);
        return;
    }
    {
        size_t len;
        uint8_t *data = tk_read_file(path, &len);
        CHECK(data != NULL || len == 0);
        check_input(path, data ? data : (const uint8_t *)"", data ? len : 0);
        free(data);
        (*files)++;
    }
}

int main(int argc, char **argv)
{
    unsigned long files = 0;
    int i;
    CHECK_EQ_INT(full_lib3dsc_config(), 0);
    CHECK_EQ_INT(geo_lib3dsc_config(), LIB3DSC_CONFIG_GEOMETRY);
    CHECK_EQ_INT(nn_lib3dsc_config(), LIB3DSC_CONFIG_NO_NAMES);
    CHECK_EQ_STR(geo_lib3dsc_chunk_name(0x4110), "POINT_ARRAY");
    CHECK_EQ_STR(geo_lib3dsc_chunk_name(0xA000), "UNKNOWN");
    CHECK_EQ_STR(nn_lib3dsc_chunk_name(0x4110), "4110");
    CHECK_EQ_STR(nn_lib3dsc_chunk_name(0xA000), "A000");
    CHECK_EQ_STR(nn_lib3dsc_strerror(LIB3DSC_E_TRUNCATED), "");
    for (i = 1; i < argc; i++)
        check_path(argv[i], &files);
    CHECK(files > 0);
    fprintf(stderr, "test_profiles: %lu inputs, %d with a difference\n", files, failures_here);
    return tk_finish("test_profiles");
}
