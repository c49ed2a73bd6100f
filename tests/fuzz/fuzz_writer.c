/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * libFuzzer target for the writer round trip: parse, forward every event
 * to a writer, parse the output again.  The input ends in the same
 * FUZZ_TRAILER bytes as the reader target's, so the two share a corpus;
 * this target reads t[1] bit 0 (strict) and t[4] (a lent batch buffer of
 * 384 + 16n bytes, so ARRAY batches of every size reach the writer).
 *
 * Every input is written three ways: lengths stated at begin (the input's
 * ev->chunk->length, no seek), patched through a memory sink with seek,
 * and a length plan recorded into a discarding sink and replayed into one
 * without seek.  What must hold:
 *
 *  - parse failed: nothing about the output (the writer saw a partial
 *    stream); a refusal has a code from accepted_refusal, a message and a
 *    formatted line.
 *  - parse succeeded without warnings: all three writers succeed and write
 *    the input byte for byte; except when the input holds a typed
 *    DOUBLE_PERCENTAGE (0x0032), which every writer refuses with
 *    LIB3DSC_E_LAYOUT.
 *  - parse succeeded with warnings (lenient): each writer may refuse, with
 *    a code from accepted_refusal.  The patched and planned writers
 *    succeed or fail together and then write the same bytes; a stated
 *    writer that succeeds writes those bytes too.  When the patched writer
 *    succeeds, its output parses (lenient) with no error; its warnings are
 *    the first parse's about data kept as it is (describes_kept_data), and
 *    its events equal the forwarded ones: types, ids, parents, depths,
 *    typed or not, decoded values, array batches, raw pieces (the digest of
 *    the first parse, warnings left out; offsets and lengths left out,
 *    since dropped bytes move them).  Written again (patched, lenient),
 *    that output gives itself byte for byte.
 *
 * And every input the parse takes is repaired (lib3dsc_survey, then
 * lib3dsc_repairer into a patched writer, as `3dsc repair` does): both
 * passes succeed, and the output parses strict with no warning; an input
 * without warnings (and without 0x0032) comes out byte for byte.
 */
#include "fuzz_writer.h"
#include "fuzz_digest.h"

#include <string.h>

/* What a writer may answer to a stream the reader repaired or cut short:
 * counts or indices the reader let through (with a warning), fields or
 * elements a short chunk left out, and, with stated lengths, lengths that
 * no longer add up.  The rest (E_STATE, E_PARENT, E_STRING, E_ARG, ...)
 * would mean the reader delivered what the writer cannot take back. */
static int accepted_refusal(lib3dsc_status st, int stated)
{
    return st == LIB3DSC_E_COUNT || st == LIB3DSC_E_INDEX || st == LIB3DSC_E_LAYOUT ||
           (stated && st == LIB3DSC_E_LENGTH);
}

/* ---- output sinks ---- */

typedef struct sink {
    uint8_t *data;
    size_t len, pos, cap;
} sink;

static int sink_write(void *ctx, const void *p, size_t n)
{
    sink *s = (sink *)ctx;
    if (s->pos + n > s->cap) {
        size_t cap = (s->pos + n) * 2 + 1024;
        uint8_t *grown = (uint8_t *)realloc(s->data, cap);
        REQUIRE(grown != NULL);
        s->data = grown;
        s->cap = cap;
    }
    memcpy(s->data + s->pos, p, n);
    s->pos += n;
    if (s->pos > s->len)
        s->len = s->pos;
    return 0;
}

static int sink_seek(void *ctx, uint64_t off)
{
    sink *s = (sink *)ctx;
    REQUIRE(off <= s->len); /* the writer only seeks back to a header */
    s->pos = (size_t)off;
    return 0;
}

static int discard(void *ctx, const void *p, size_t n)
{
    (void)ctx, (void)p, (void)n;
    return 0;
}

static int same_bytes(const sink *s, const uint8_t *data, size_t size)
{
    return s->len == size && (size == 0 || memcmp(s->data, data, size) == 0);
}

/* ---- the event stream, as the writer sees it ---- */

typedef struct stream {
    uint64_t h;
    unsigned long warnings;
    unsigned long kept;      /* warnings about data the writer keeps as it is */
    uint64_t kept_h;         /* their code, detail and chunk path */
    int has_0032;            /* a typed DOUBLE_PERCENTAGE chunk */
} stream;

/* A misplaced known chunk is kept as unknown, bytes past a chunk's layout
 * as raw excess, and faces of a mesh without a point array as they are (the
 * writer cannot know the vertex count; dropping them is repair's job): the
 * writer writes all three back, so the output warns again. */
static int describes_kept_data(const lib3dsc_error *w)
{
    return w->code == LIB3DSC_E_PARENT ||
           (w->code == LIB3DSC_E_LAYOUT && strcmp(w->message, "chunk longer than its layout") == 0) ||
           (w->code == LIB3DSC_E_INDEX && strcmp(w->message, "faces in a mesh without vertices") == 0);
}

static lib3dsc_action on_digest(void *user, const lib3dsc_event *ev)
{
    stream *s = (stream *)user;
    const lib3dsc_chunk *c = ev->chunk;
    if (ev->type == LIB3DSC_EV_WARNING) {
        s->warnings++;
        if (describes_kept_data(&ev->u.warning)) {
            s->kept++;
            h_u32(&s->kept_h, (uint32_t)ev->u.warning.code);
            h_u32(&s->kept_h, ev->u.warning.detail);
            h_u16s(&s->kept_h, ev->u.warning.path, ev->u.warning.depth);
        }
        return LIB3DSC_CONTINUE;
    }
    h_u32(&s->h, (uint32_t)ev->type);
    h_u32(&s->h, c->id);
    h_u32(&s->h, c->parent_id);
    h_u32(&s->h, c->depth);
    h_u32(&s->h, c->info ? 1u : 0u);
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        if (c->id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE && c->info)
            s->has_0032 = 1;
        break;
    case LIB3DSC_EV_VALUE: h_value(&s->h, c->info->layout, &ev->u.value); break;
    case LIB3DSC_EV_ARRAY: h_array(&s->h, c->info->layout, &ev->u.array); break;
    case LIB3DSC_EV_RAW:
        h_u32(&s->h, ev->u.raw.kind);
        h_u32(&s->h, (uint32_t)ev->u.raw.size);
        h_bytes(&s->h, ev->u.raw.bytes, ev->u.raw.size);
        break;
    default: break;
    }
    return LIB3DSC_CONTINUE;
}

typedef struct parse_cfg {
    uint32_t flags;
    size_t batch_size;       /* 0: the parser's own */
} parse_cfg;

static void init_parser(lib3dsc_parser *p, const parse_cfg *cfg, lib3dsc_event_fn cb, void *user)
{
    static union { double d; void *p; uint8_t b[LIB3DSC_SCRATCH_SIZE + 16 * 255]; } batch;
    lib3dsc_options opt;
    memset(&opt, 0, sizeof opt);
    opt.flags = cfg->flags;
    if (cfg->batch_size) {
        opt.batch_buffer = batch.b;
        opt.batch_buffer_size = cfg->batch_size;
    }
    REQUIRE(lib3dsc_init(p, &opt, cb, user) == LIB3DSC_OK);
}

static lib3dsc_status parse_digest(const uint8_t *data, size_t size, const parse_cfg *cfg, stream *s)
{
    lib3dsc_parser p;
    memset(s, 0, sizeof *s);
    s->h = s->kept_h = H_INIT;
    init_parser(&p, cfg, on_digest, s);
    return lib3dsc_parse_buffer(&p, data, size);
}

/* ---- forwarding ---- */

enum { STATED, PATCHED, PLANNED };

typedef struct forward {
    lib3dsc_writer w;
    int stated;
    lib3dsc_status refused;  /* the writer's first error */
} forward;

static lib3dsc_action on_forward(void *user, const lib3dsc_event *ev)
{
    forward *f = (forward *)user;
    lib3dsc_status st = lib3dsc_write_event(&f->w, ev, !f->stated);
    if (st < 0) {
        f->refused = st;
        return LIB3DSC_STOP;
    }
    return LIB3DSC_CONTINUE;
}

static void check_refusal(const lib3dsc_writer *w, lib3dsc_status st)
{
    const lib3dsc_error *e = lib3dsc_writer_error(w);
    char line[320];
    size_t need;
    REQUIRE(e->code == st);
    REQUIRE(e->message != NULL && e->message[0] != 0);
    REQUIRE(e->offset <= lib3dsc_writer_offset(w));
    need = lib3dsc_format_error(e, line, sizeof line);
    REQUIRE(need < sizeof line && strlen(line) == need);
    /* sticky */
    REQUIRE(lib3dsc_write_end((lib3dsc_writer *)w) == st);
}

/* One parse forwarded to f->w; the writer's status (its refusal, else
 * OK), with parse_st the parser's. */
static lib3dsc_status forward_all(forward *f, const uint8_t *data, size_t size, const parse_cfg *cfg,
                                  lib3dsc_status *parse_st)
{
    lib3dsc_parser p;
    f->refused = LIB3DSC_OK;
    init_parser(&p, cfg, on_forward, f);
    *parse_st = lib3dsc_parse_buffer(&p, data, size);
    if (f->refused < 0) {
        REQUIRE(*parse_st == LIB3DSC_E_STOPPED);
        check_refusal(&f->w, f->refused);
        return f->refused;
    }
    REQUIRE(lib3dsc_writer_error(&f->w)->code == LIB3DSC_OK);
    return LIB3DSC_OK;
}

static lib3dsc_status write_one(int how, const uint8_t *data, size_t size, const parse_cfg *cfg, sink *out,
                                lib3dsc_status *parse_st)
{
    static forward f;
    lib3dsc_status st;
    memset(out, 0, sizeof *out);
    memset(&f, 0, sizeof f);
    f.stated = how == STATED;
    if (how == PLANNED) {
        /* at most one chunk per 6 input bytes */
        uint32_t cap = (uint32_t)(size / 6 + 1);
        uint32_t *plan = (uint32_t *)calloc(cap, sizeof *plan);
        uint32_t used;
        REQUIRE(plan != NULL);
        REQUIRE(lib3dsc_writer_init(&f.w, discard, NULL, NULL) == LIB3DSC_OK);
        REQUIRE(lib3dsc_writer_plan(&f.w, LIB3DSC_PLAN_RECORD, plan, cap) == LIB3DSC_OK);
        st = forward_all(&f, data, size, cfg, parse_st);
        used = lib3dsc_writer_plan_used(&f.w);
        /* a plan is whole only when every chunk ended: replay only then */
        if (st == LIB3DSC_OK && *parse_st == LIB3DSC_OK) {
            REQUIRE(lib3dsc_writer_init(&f.w, sink_write, NULL, out) == LIB3DSC_OK);
            REQUIRE(lib3dsc_writer_plan(&f.w, LIB3DSC_PLAN_REPLAY, plan, used) == LIB3DSC_OK);
            st = forward_all(&f, data, size, cfg, parse_st);
            if (st == LIB3DSC_OK)
                REQUIRE(lib3dsc_writer_plan_used(&f.w) == used);
        }
        free(plan);
        return st;
    }
    REQUIRE(lib3dsc_writer_init(&f.w, sink_write, how == PATCHED ? sink_seek : NULL, out) == LIB3DSC_OK);
    return forward_all(&f, data, size, cfg, parse_st);
}

/* ---- repair ---- */

/* The two passes, with the survey's memory counted: survey_free must give
 * back every block. */
typedef struct repair_run {
    lib3dsc_survey survey;
    lib3dsc_repairer repairer;
    int writing;             /* the second pass */
    long blocks;             /* the survey's blocks not given back */
    unsigned long warnings;  /* of the strict re-read */
} repair_run;

static void *counted_grow(void *ctx, void *p, size_t size)
{
    repair_run *run = (repair_run *)ctx;
    void *q;
    if (size == 0) {
        run->blocks -= p != NULL;
        free(p);
        return NULL;
    }
    q = realloc(p, size);
    run->blocks += q != NULL && p == NULL;
    return q;
}

static lib3dsc_action on_pass(void *user, const lib3dsc_event *ev)
{
    repair_run *run = (repair_run *)user;
    return run->writing ? lib3dsc_repair_event(&run->repairer, ev) : lib3dsc_survey_event(&run->survey, ev);
}

static lib3dsc_action on_reread(void *user, const lib3dsc_event *ev)
{
    ((repair_run *)user)->warnings += ev->type == LIB3DSC_EV_WARNING;
    return LIB3DSC_CONTINUE;
}

/* An input the parse took (cfg): repaired, it is strict-clean. */
static void check_repair(const uint8_t *data, size_t size, const parse_cfg *cfg, const stream *ref)
{
    static repair_run run;
    lib3dsc_parser p;
    lib3dsc_writer w;
    sink out;
    parse_cfg strict;
    memset(&out, 0, sizeof out);
    memset(&run, 0, sizeof run);
    REQUIRE(lib3dsc_survey_init(&run.survey, counted_grow, &run) == LIB3DSC_OK);
    init_parser(&p, cfg, on_pass, &run);
    REQUIRE(lib3dsc_parse_buffer(&p, data, size) == LIB3DSC_OK);
    REQUIRE(lib3dsc_survey_end(&run.survey) == LIB3DSC_OK);
    REQUIRE(lib3dsc_writer_init(&w, sink_write, sink_seek, &out) == LIB3DSC_OK);
    REQUIRE(lib3dsc_repair_init(&run.repairer, &w, &run.survey, 0) == LIB3DSC_OK);
    run.writing = 1;
    init_parser(&p, cfg, on_pass, &run);
    REQUIRE(lib3dsc_parse_buffer(&p, data, size) == LIB3DSC_OK);
    REQUIRE(lib3dsc_writer_error(&w)->code == LIB3DSC_OK);
    strict.flags = LIB3DSC_STRICT;
    strict.batch_size = 0;
    init_parser(&p, &strict, on_reread, &run);
    REQUIRE(lib3dsc_parse_buffer(&p, out.data, out.len) == LIB3DSC_OK);
    REQUIRE(run.warnings == 0);
    if (ref->warnings == 0 && !ref->has_0032)
        REQUIRE(same_bytes(&out, data, size));
    lib3dsc_survey_free(&run.survey);
    REQUIRE(run.blocks == 0);
    free(out.data);
}

static uint64_t bytes_digest(const sink *s)
{
    uint64_t h = H_INIT;
    h_bytes(&h, s->data, s->len);
    return h;
}

void fuzz_writer_run(const uint8_t *data, size_t size, fuzz_writer_outcome *outcome)
{
    static const uint8_t defaults[FUZZ_TRAILER];
    const uint8_t *t = defaults;
    parse_cfg cfg;
    stream ref, again;
    sink out[3], fixed;
    lib3dsc_status st, wst[3], pst;
    int how;
    if (size >= FUZZ_TRAILER) {
        size -= FUZZ_TRAILER;
        t = data + size;
    }
    cfg.flags = (t[1] & 1u) ? LIB3DSC_STRICT : 0u;
    cfg.batch_size = t[4] ? LIB3DSC_SCRATCH_SIZE + 16u * t[4] : 0;

    st = parse_digest(data, size, &cfg, &ref);
    for (how = STATED; how <= PLANNED; how++) {
        wst[how] = write_one(how, data, size, &cfg, &out[how], &pst);
        /* the parse went as the reference did until the writer stopped it */
        REQUIRE(pst == (wst[how] < 0 ? LIB3DSC_E_STOPPED : st));
    }
    if (st == LIB3DSC_OK && ref.warnings == 0) {
        for (how = STATED; how <= PLANNED; how++) {
            if (ref.has_0032) {
                REQUIRE(wst[how] == LIB3DSC_E_LAYOUT);
            } else {
                REQUIRE(wst[how] == LIB3DSC_OK);
                REQUIRE(same_bytes(&out[how], data, size));
            }
        }
    } else {
        for (how = STATED; how <= PLANNED; how++)
            REQUIRE(wst[how] == LIB3DSC_OK || accepted_refusal(wst[how], how == STATED));
    }
    if (st == LIB3DSC_OK && ref.warnings > 0) {
        REQUIRE(wst[PLANNED] == wst[PATCHED]);
        if (wst[PATCHED] == LIB3DSC_OK) {
            parse_cfg lenient = cfg;
            lenient.flags = 0;
            REQUIRE(same_bytes(&out[PLANNED], out[PATCHED].data, out[PATCHED].len));
            REQUIRE(parse_digest(out[PATCHED].data, out[PATCHED].len, &lenient, &again) == LIB3DSC_OK);
            REQUIRE(again.warnings == again.kept && again.kept_h == ref.kept_h);
            REQUIRE(again.h == ref.h);
            /* and the output is a fixed point: written again, the same bytes */
            REQUIRE(write_one(PATCHED, out[PATCHED].data, out[PATCHED].len, &lenient, &fixed, &pst) ==
                    LIB3DSC_OK);
            REQUIRE(pst == LIB3DSC_OK && same_bytes(&fixed, out[PATCHED].data, out[PATCHED].len));
            free(fixed.data);
        }
        if (wst[STATED] == LIB3DSC_OK)
            REQUIRE(wst[PATCHED] == LIB3DSC_OK && same_bytes(&out[STATED], out[PATCHED].data, out[PATCHED].len));
    }
    if (st == LIB3DSC_OK)
        check_repair(data, size, &cfg, &ref);
    if (outcome) {
        outcome->status = wst[PATCHED];
        outcome->digest = bytes_digest(&out[PATCHED]);
    }
    for (how = STATED; how <= PLANNED; how++)
        free(out[how].data);
}

#ifndef LIB3DSC_FUZZ_LIBRARY /* the replay driver links both targets */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_writer_run(data, size, NULL);
    return 0;
}
#endif
