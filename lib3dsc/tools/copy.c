/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * 3dsc copy: parse a file and write it again through the writer.  Known
 * chunks are re-encoded from their decoded values, unknown ones pass raw.
 *
 * A file the strict parser accepts is copied in one pass with each chunk's
 * length stated up front (taken from the input and checked by the writer),
 * so the output is byte-identical and may go to a pipe.  A file that only
 * the lenient parser accepts is repaired: a first pass finds what cannot be
 * trusted, the second writes the rest with patched lengths.  Repairs:
 *   - a known chunk whose fields or elements did not all arrive, or that
 *     stands where it may not: dropped, with its sub-chunks;
 *   - bytes after a chunk's data: dropped;
 *   - faces with an index beyond the vertex count: dropped, and the
 *     face-material lists and smoothing groups renumbered to match;
 *   - face-material entries beyond the face count: dropped;
 *   - smoothing groups: trimmed or zero-padded to the face count.
 * The writer never emits the non-standard DOUBLE_PERCENTAGE (0x0032), so a
 * file holding one gets FLOAT_PERCENTAGE (0x0031) instead, with patched
 * lengths, even when it is otherwise well-formed.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

/* Faces of one face array that a repair drops. */
typedef struct face_fix {
    uint32_t offset;   /* of the FACE_ARRAY chunk */
    uint32_t faces;    /* as stored */
    uint32_t kept;
    uint8_t *dropped;  /* per face */
    uint32_t *renumber;
} face_fix;

typedef struct survey {
    unsigned long warnings;
    unsigned long doubles;      /* 0032 chunks, written as 0031 */
    uint32_t *drops;   /* offsets of chunks to drop, sorted after the pass */
    size_t ndrops, capdrops;
    face_fix *fixes;
    size_t nfixes, capfixes;
    struct list_fix { uint32_t offset, count; } *lists; /* face-material lists that shrink */
    size_t nlists, caplists;
    uint32_t faces;             /* of the open face array, as stored */
    /* per open chunk: what arrived */
    struct {
        int got_value;
        uint32_t elements, total;
    } open[LIB3DSC_MAX_DEPTH + 1];
    uint32_t mesh_vertices;     /* of the open mesh; ~0 unknown */
    face_fix *current;          /* face array being surveyed */
    int oom;
} survey;

static void *grow(void *p, size_t *cap, size_t need, size_t elem, int *oom)
{
    if (need <= *cap)
        return p;
    {
        size_t n = *cap ? *cap * 2 : 16;
        void *q;
        while (n < need)
            n *= 2;
        q = realloc(p, n * elem);
        if (!q) {
            *oom = 1;
            return p;
        }
        *cap = n;
        return q;
    }
}

static void add_drop(survey *s, uint32_t offset)
{
    s->drops = (uint32_t *)grow(s->drops, &s->capdrops, s->ndrops + 1, sizeof *s->drops, &s->oom);
    if (!s->oom)
        s->drops[s->ndrops++] = offset;
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

static int is_dropped(const survey *s, uint32_t offset)
{
    return s->ndrops && bsearch(&offset, s->drops, s->ndrops, sizeof *s->drops, cmp_u32) != NULL;
}

static face_fix *find_fix(const survey *s, uint32_t offset)
{
    size_t i;
    for (i = 0; i < s->nfixes; i++)
        if (s->fixes[i].offset == offset)
            return &s->fixes[i];
    return NULL;
}

static void mark_bad_faces(survey *s, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    uint32_t i;
    for (i = 0; i < a->count; i++) {
        const uint16_t *f = a->data.u16 + 4 * (size_t)i;
        face_fix *fx = s->current;
        if (f[0] < s->mesh_vertices && f[1] < s->mesh_vertices && f[2] < s->mesh_vertices)
            continue;
        if (!fx) {
            s->fixes = (face_fix *)grow(s->fixes, &s->capfixes, s->nfixes + 1, sizeof *s->fixes, &s->oom);
            if (s->oom)
                return;
            fx = &s->fixes[s->nfixes++];
            fx->offset = ev->chunk->offset;
            fx->faces = a->total;
            fx->kept = a->total;
            fx->dropped = (uint8_t *)calloc(a->total, 1);
            fx->renumber = (uint32_t *)calloc(a->total, sizeof *fx->renumber);
            if (!fx->dropped || !fx->renumber) {
                s->oom = 1;
                return;
            }
            s->current = fx;
        }
        fx->dropped[a->first + i] = 1;
        fx->kept--;
    }
}

/* Entries of a face-material list that point at no kept face. */
static void survey_list(survey *s, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    const face_fix *fx = s->current;
    uint32_t i, gone = 0;
    struct list_fix *lf;
    for (i = 0; i < a->count; i++) {
        uint16_t face = a->data.u16[i];
        gone += face >= s->faces || (fx && fx->dropped[face]);
    }
    if (!gone)
        return;
    if (!s->nlists || s->lists[s->nlists - 1].offset != ev->chunk->offset) {
        s->lists = (struct list_fix *)grow(s->lists, &s->caplists, s->nlists + 1, sizeof *s->lists, &s->oom);
        if (s->oom)
            return;
        s->lists[s->nlists].offset = ev->chunk->offset;
        s->lists[s->nlists++].count = a->total;
    }
    lf = &s->lists[s->nlists - 1];
    lf->count -= gone;
}

static lib3dsc_action survey_event(void *user, const lib3dsc_event *ev)
{
    survey *s = (survey *)user;
    const lib3dsc_chunk *c = ev->chunk;
    switch (ev->type) {
    case LIB3DSC_EV_WARNING:
        s->warnings++;
        if (ev->u.warning.code == LIB3DSC_E_PARENT)
            add_drop(s, ev->u.warning.chunk_offset);
        break;
    case LIB3DSC_EV_BEGIN:
        s->doubles += c->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE && c->info;
        s->open[c->depth].got_value = 0;
        s->open[c->depth].elements = s->open[c->depth].total = 0;
        if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT)
            s->mesh_vertices = 0xFFFFFFFFu;
        else if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            s->current = NULL;
        break;
    case LIB3DSC_EV_VALUE:
        s->open[c->depth].got_value = 1;
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            s->faces = ev->u.value.count;
        s->open[c->depth].total = c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP ? ev->u.value.mat_group.count
                                : c->info->layout == LIB3DSC_LAYOUT_TRACK ? ev->u.value.track.count
                                : ev->u.value.count;
        break;
    case LIB3DSC_EV_ARRAY:
        s->open[c->depth].elements += ev->u.array.count;
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            mark_bad_faces(s, ev);
        else if (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
            survey_list(s, ev);
        break;
    case LIB3DSC_EV_END:
        if (c->info && lib3dsc_chunk_lookup(c->id)) {
            unsigned layout = c->info->layout;
            int has_value = layout > LIB3DSC_LAYOUT_OPAQUE;
            int arrays = layout >= LIB3DSC_LAYOUT_POINT_ARRAY;
            if ((has_value && !s->open[c->depth].got_value) ||
                (arrays && s->open[c->depth].elements != s->open[c->depth].total))
                add_drop(s, c->offset);
            else if (c->id == LIB3DSC_CHUNK_POINT_ARRAY)
                s->mesh_vertices = s->open[c->depth].total;
        }
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY && s->current) {
            face_fix *fx = s->current;
            uint32_t i, next = 0;
            for (i = 0; i < fx->faces; i++)
                fx->renumber[i] = fx->dropped[i] ? 0xFFFFFFFFu : next++;
        }
        break;
    default:
        break;
    }
    return LIB3DSC_CONTINUE;
}

/* ---- the writing pass ----------------------------------------------------- */

typedef struct copier {
    lib3dsc_writer writer;
    const survey *survey;
    int repair, patch;
    uint32_t skip_depth;        /* inside a dropped chunk when non-zero */
    /* the face array whose lists are being written */
    const face_fix *fix;
    uint32_t faces_kept;
    uint32_t written;           /* elements of the open list written so far */
    uint16_t list_buf[4096];
    lib3dsc_status status;
} copier;

static int write_file(void *ctx, const void *data, size_t n)
{
    return fwrite(data, 1, n, (FILE *)ctx) == n ? 0 : -1;
}

static int seek_file(void *ctx, uint64_t offset)
{
    if (offset > 0x7FFFFFFFu)
        return -1;
    return fseek((FILE *)ctx, (long)offset, SEEK_SET);
}

/* Write the filtered elements in list_buf: n uint16 words, per of them
 * to an element. */
static lib3dsc_status put_list(copier *cp, uint32_t n, uint32_t per)
{
    lib3dsc_array a;
    lib3dsc_status st;
    memset(&a, 0, sizeof a);
    a.first = cp->written;
    a.count = n / per;
    a.data.u16 = cp->list_buf;
    st = lib3dsc_write_array(&cp->writer, &a);
    cp->written += a.count;
    return st;
}

/* Faces, face-material numbers and smoothing masks of a repaired mesh. */
static lib3dsc_status write_filtered(copier *cp, const lib3dsc_event *ev)
{
    const lib3dsc_array *a = &ev->u.array;
    const face_fix *fx = cp->fix;
    uint32_t i, n = 0;
    lib3dsc_status st = LIB3DSC_OK;
    uint16_t id = ev->chunk->id;
    uint32_t per = id == LIB3DSC_CHUNK_FACE_ARRAY ? 4u : id == LIB3DSC_CHUNK_SMOOTH_GROUP ? 2u : 1u;
    for (i = 0; i < a->count && st == LIB3DSC_OK; i++) {
        uint32_t index = a->first + i;
        if (id == LIB3DSC_CHUNK_FACE_ARRAY) {
            if (fx && fx->dropped[index])
                continue;
            memcpy(cp->list_buf + n, a->data.u16 + 4 * (size_t)i, 4 * sizeof(uint16_t));
            n += 4;
        } else if (id == LIB3DSC_CHUNK_MSH_MAT_GROUP) {
            uint32_t face = a->data.u16[i];
            if (face >= (fx ? fx->faces : cp->faces_kept) || (fx && fx->dropped[face]))
                continue;
            cp->list_buf[n++] = (uint16_t)(fx ? fx->renumber[face] : face);
        } else { /* smoothing: one mask per kept face */
            uint32_t mask = a->data.u32[i];
            if ((fx && (index >= fx->faces || fx->dropped[index])) ||
                cp->written + n / 2 >= cp->faces_kept)
                continue;
            memcpy(cp->list_buf + n, &mask, sizeof mask);
            n += 2;
        }
        if (n + 4 > sizeof cp->list_buf / sizeof cp->list_buf[0]) {
            st = put_list(cp, n, per);
            n = 0;
        }
    }
    if (st == LIB3DSC_OK && n)
        st = put_list(cp, n, per);
    return st;
}

/* Surviving entries of a face-material list, from the survey. */
static uint32_t list_count(const survey *s, uint32_t offset, uint32_t stored)
{
    size_t i;
    for (i = 0; i < s->nlists; i++)
        if (s->lists[i].offset == offset)
            return s->lists[i].count;
    return stored;
}

static lib3dsc_action copy_event(void *user, const lib3dsc_event *ev)
{
    copier *cp = (copier *)user;
    const lib3dsc_chunk *c = ev->chunk;
    lib3dsc_writer *w = &cp->writer;
    lib3dsc_status st = LIB3DSC_OK;
    if (cp->skip_depth) {
        if (ev->type == LIB3DSC_EV_END && c->depth + 1u == cp->skip_depth)
            cp->skip_depth = 0;
        return LIB3DSC_CONTINUE;
    }
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        if (cp->repair && is_dropped(cp->survey, c->offset)) {
            cp->skip_depth = c->depth + 1u;
            return LIB3DSC_SKIP;
        }
        if (c->id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
            cp->fix = NULL;
            cp->faces_kept = 0;
        } else if (c->id == LIB3DSC_CHUNK_FACE_ARRAY) {
            cp->fix = cp->repair ? find_fix(cp->survey, c->offset) : NULL;
        }
        cp->written = 0;
        if (c->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE && c->info)
            st = lib3dsc_write_begin(w, LIB3DSC_CHUNK_FLOAT_PERCENTAGE, LIB3DSC_LENGTH_PATCH);
        else
            st = lib3dsc_write_begin(w, c->id, cp->patch ? LIB3DSC_LENGTH_PATCH : c->length);
        break;
    case LIB3DSC_EV_VALUE: {
        lib3dsc_value v = ev->u.value;
        if (c->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE)
            v.f32 = (float)ev->u.value.f64;
        if (c->id == LIB3DSC_CHUNK_FACE_ARRAY)
            cp->faces_kept = cp->fix ? cp->fix->kept : v.count;
        if (cp->repair) {
            if (c->id == LIB3DSC_CHUNK_FACE_ARRAY || c->id == LIB3DSC_CHUNK_SMOOTH_GROUP)
                v.count = cp->faces_kept;
            else if (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP)
                v.mat_group.count = list_count(cp->survey, c->offset, v.mat_group.count);
        }
        st = lib3dsc_write_value(w, &v);
        break;
    }
    case LIB3DSC_EV_ARRAY:
        if (cp->repair && (c->id == LIB3DSC_CHUNK_FACE_ARRAY || c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP ||
                           c->id == LIB3DSC_CHUNK_SMOOTH_GROUP))
            st = write_filtered(cp, ev);
        else
            st = lib3dsc_write_array(w, &ev->u.array);
        break;
    case LIB3DSC_EV_RAW:
        if (!(cp->repair && ev->u.raw.kind == LIB3DSC_RAW_EXCESS))
            st = lib3dsc_write_raw(w, ev->u.raw.bytes, ev->u.raw.size);
        break;
    case LIB3DSC_EV_END:
        if (cp->repair && c->id == LIB3DSC_CHUNK_SMOOTH_GROUP && cp->written < cp->faces_kept) {
            /* pad a short list with "no group" */
            memset(cp->list_buf, 0, sizeof cp->list_buf);
            while (st == LIB3DSC_OK && cp->written < cp->faces_kept) {
                uint32_t n = cp->faces_kept - cp->written;
                n = n > 2048 ? 2048 : n;
                st = put_list(cp, 2 * n, 2);
            }
        }
        if (st == LIB3DSC_OK)
            st = lib3dsc_write_end(w);
        break;
    default:
        break;
    }
    if (st < 0) {
        cp->status = st;
        return LIB3DSC_STOP;
    }
    return LIB3DSC_CONTINUE;
}

static void free_survey(survey *s)
{
    size_t i;
    for (i = 0; i < s->nfixes; i++) {
        free(s->fixes[i].dropped);
        free(s->fixes[i].renumber);
    }
    free(s->fixes);
    free(s->drops);
    free(s->lists);
}

static void print_error(const char *path, const lib3dsc_error *e)
{
    char line[256];
    lib3dsc_format_error(e, line, sizeof line);
    fprintf(stderr, "3dsc: %s: %s\n", path, line);
}

int cmd_copy(size_t chunk_size, int strict, int patch, const char *in, const char *out)
{
    survey s;
    run r;
    copier *cp;
    FILE *f;
    int rc = 0, to_stdout = strcmp(out, "-") == 0;
    size_t i;
    unsigned long dropped_faces = 0;

    memset(&s, 0, sizeof s);
    memset(&r, 0, sizeof r);
    r.chunk_size = chunk_size;
    r.strict = strict;
    r.fn = survey_event;
    r.user = &s;
    if (strcmp(in, "-") == 0) {
        fputs("3dsc: copy reads its input twice; IN must be a file\n", stderr);
        return EXIT_USAGE;
    }
    if ((rc = feed_path(&r, in)) != 0)
        return rc;
    if (r.status < 0) {
        print_error(in, lib3dsc_last_error(&r.parser));
        free_survey(&s);
        return EXIT_INVALID;
    }
    if (s.oom) {
        fputs("3dsc: out of memory\n", stderr);
        free_survey(&s);
        return EXIT_USAGE;
    }
    if (s.ndrops)
        qsort(s.drops, s.ndrops, sizeof *s.drops, cmp_u32);
    for (i = 0; i < s.nfixes; i++)
        dropped_faces += s.fixes[i].faces - s.fixes[i].kept;

    cp = (copier *)calloc(1, sizeof *cp);
    f = to_stdout ? stdout : fopen(out, "wb");
    if (!cp || !f) {
        fprintf(stderr, "3dsc: %s: cannot open for writing\n", out);
        free(cp);
        free_survey(&s);
        return EXIT_USAGE;
    }
    cp->survey = &s;
    cp->repair = s.warnings != 0;
    cp->patch = patch || cp->repair || s.doubles;
    if (cp->patch && fseek(f, 0, SEEK_CUR) != 0) {
        fputs("3dsc: repairing, converting 0032 or --patch needs a seekable OUT, not a pipe\n", stderr);
        rc = EXIT_USAGE;
    } else {
        lib3dsc_writer_init(&cp->writer, write_file, cp->patch ? seek_file : NULL, f);
        r.fn = copy_event;
        r.user = cp;
        rc = feed_path(&r, in);
        if (rc == 0 && cp->status < 0) {
            print_error(out, lib3dsc_writer_error(&cp->writer));
            rc = EXIT_INVALID;
        } else if (rc == 0 && r.status < 0) {
            print_error(in, lib3dsc_last_error(&r.parser));
            rc = EXIT_INVALID;
        }
    }
    if (fflush(f) != 0 || ferror(f)) {
        fprintf(stderr, "3dsc: %s: write error\n", out);
        rc = EXIT_USAGE;
    }
    if (!to_stdout)
        fclose(f);
    if (rc != 0 && !to_stdout)
        remove(out);
    if (rc == 0 && s.doubles)
        fprintf(stderr, "3dsc: %s: %lu DOUBLE_PERCENTAGE (0032) chunk(s) written as FLOAT_PERCENTAGE (0031)\n",
                in, s.doubles);
    if (rc == 0 && cp->repair)
        fprintf(stderr, "3dsc: %s: repaired %lu warning(s): dropped %lu chunk(s), %lu face(s), "
                        "%lu face-material list(s) shortened\n",
                in, s.warnings, (unsigned long)s.ndrops, dropped_faces, (unsigned long)s.nlists);
    free(cp);
    free_survey(&s);
    return rc;
}
