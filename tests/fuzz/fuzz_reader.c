/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * libFuzzer target for the reader.  The last FUZZ_TRAILER bytes of the
 * input choose how it is parsed, the rest is the file:
 *
 *   t[0]  piece size: 0 the whole file in one feed, 1..127 that many bytes
 *         per feed, 128..255 sizes drawn from 0..t[0]-127 (empty feeds too)
 *   t[1]  bit 0 strict; bits 1-2 action: none, SKIP at event k, STOP at
 *         event k, SUSPEND at every k-th event; bit 3 pull through
 *         lib3dsc_parse_reader instead of feeding; bits 4-7 max_depth % 13
 *   t[2]  k, low byte (with t[3]: k = t[2] | t[3] << 8; 0 counts as 1)
 *   t[3]  k, high byte
 *   t[4]  0: batches in the parser; n: a lent batch buffer of 384 + 16n bytes
 *
 * Two more runs check the parses that need not see every byte, each against
 * its reference, without changing the outcome the replay records: with
 * pulling, the configured run again through lib3dsc_parse_seekable (reads
 * of the configured sizes; what the parser skips is seeked over); without
 * SKIP or STOP, the first chunk begun at or after event k whose ancestors
 * a parse can start inside is parsed on its own (lib3dsc_start_inside, the
 * configured pieces, pulling and suspensions) and must give the events the
 * whole-buffer run gave for it.
 *
 * Shorter inputs are parsed whole with the defaults.  Every event is
 * checked against the contract as it arrives, and the run is compared with
 * a whole-buffer parse of the same file: same events (a digest of every
 * field), same status, same error offset.  Any violation aborts.
 */
#include "fuzz_reader.h"
#include "fuzz_digest.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lib3dsc/lib3dsc.h"

typedef struct config {
    size_t piece;          /* 0: whole input */
    size_t piece_max;      /* > 0: varying sizes 0..piece_max */
    uint32_t flags;
    uint32_t max_depth;    /* 0: default */
    lib3dsc_action action; /* CONTINUE: none */
    unsigned long at;      /* event number (1-based) or period of the action */
    int pull;              /* through lib3dsc_parse_reader */
    int seekable;          /* pull through lib3dsc_parse_seekable instead */
    size_t batch_size;     /* 0: the parser's own */
} config;

typedef struct open_chunk {
    uint16_t id;
    uint32_t offset, length;
    uint32_t next_first;   /* first index the next ARRAY batch must have */
    uint32_t raw_end;      /* RAW pieces come in order, without overlap */
} open_chunk;

typedef struct run {
    const config *cfg;
    const lib3dsc_parser *p;
    size_t size;
    unsigned long events;
    uint64_t h;
    uint32_t last_pos;
    uint32_t last_begin;
    uint32_t dialect_at;   /* 1 + chunk offset of the last dialect warning, or 0 */
    int begun;
    unsigned open;
    open_chunk stack[LIB3DSC_MAX_DEPTH];
    uint32_t rng;
    size_t pull_off;
    const uint8_t *data;
    /* the chunk to parse on its own (pick_from > 0): chosen in the
     * whole-buffer run, its events digested apart */
    unsigned long pick_from;   /* first event number it may begin at */
    int pick_state;            /* 0 looking, 1 inside it, 2 ended */
    uint64_t pick_h;
    unsigned long pick_events;
    unsigned pick_depth;
    uint8_t startable[LIB3DSC_MAX_DEPTH + 1]; /* a parse can start inside open chunk i */
    lib3dsc_span pick_path[LIB3DSC_MAX_DEPTH];
    uint32_t pick_offset;
    /* a run that starts inside chunks: its ancestors and start */
    const lib3dsc_span *start_path;
    unsigned start_depth;
    uint32_t start_offset;
} run;

/* ---- the contract, checked event by event ---- */

static void check_begin(run *r, const lib3dsc_chunk *c, uint32_t pos)
{
    uint64_t end = (uint64_t)c->offset + c->length;
    REQUIRE(c->depth == r->open);
    REQUIRE(c->length >= 6);
    REQUIRE((uint64_t)c->offset + 6 <= pos);
    if (r->begun)
        REQUIRE(c->offset > r->last_begin);
    if (r->open) {
        const open_chunk *parent = &r->stack[r->open - 1];
        REQUIRE(c->parent_id == parent->id);
        REQUIRE(c->offset >= parent->raw_end);
        REQUIRE(c->offset >= parent->offset + 6u);
        REQUIRE(end <= (uint64_t)parent->offset + parent->length);
    } else {
        REQUIRE(!r->begun); /* one root */
        REQUIRE(c->offset == 0 && c->parent_id == 0);
    }
    /* the reader and the table API agree: a known chunk is typed where it
     * may stand, and kept as unknown where it may not, but for the dialect
     * of a list beside its mesh's face array, which is typed after the
     * warning that names it */
    if (lib3dsc_chunk_lookup(c->id) && !lib3dsc_chunk_allowed_in(c->id, c->parent_id)) {
#ifdef LIB3DSC_NO_NAMES
        int dialect = c->info != NULL; /* no text names the dialect: its placement is checked */
#else
        int dialect = r->dialect_at == c->offset + 1u;
#endif
        REQUIRE((c->info != NULL) == dialect);
        if (dialect)
            REQUIRE(c->parent_id == LIB3DSC_CHUNK_N_TRI_OBJECT &&
                    (c->id == LIB3DSC_CHUNK_MSH_MAT_GROUP ||
                     (c->id == LIB3DSC_CHUNK_SMOOTH_GROUP && (c->length - 6u) % 4u == 0)));
    }
    r->dialect_at = 0;
    if (lib3dsc_chunk_lookup(c->id)) {
        REQUIRE(c->info != NULL || !lib3dsc_chunk_allowed_in(c->id, c->parent_id));
        REQUIRE(strcmp(lib3dsc_chunk_name(c->id), lib3dsc_chunk_lookup(c->id)->name) == 0);
    } else {
        REQUIRE(c->info == NULL && strcmp(lib3dsc_chunk_name(c->id), "UNKNOWN") == 0);
    }
    if (c->info)
        REQUIRE(c->info->id == c->id && lib3dsc_chunk_lookup(c->id) == c->info);
    r->begun = 1;
    r->last_begin = c->offset;
    r->stack[r->open].id = c->id;
    r->stack[r->open].offset = c->offset;
    r->stack[r->open].length = c->length;
    r->stack[r->open].next_first = 0;
    r->stack[r->open].raw_end = c->offset + 6u;
    r->open++;
}

static open_chunk *check_current(run *r, const lib3dsc_chunk *c)
{
    open_chunk *o;
    REQUIRE(r->open > 0);
    o = &r->stack[r->open - 1];
    REQUIRE(c->id == o->id && c->offset == o->offset && c->length == o->length);
    REQUIRE(c->depth == r->open - 1u);
    return o;
}

static void check_raw(run *r, const lib3dsc_chunk *c, const lib3dsc_raw *raw, uint32_t pos)
{
    open_chunk *o = check_current(r, c);
    REQUIRE(raw->size >= 1 && raw->size <= LIB3DSC_SCRATCH_SIZE);
    REQUIRE(raw->offset >= o->raw_end);
    REQUIRE((uint64_t)raw->offset + raw->size <= (uint64_t)o->offset + o->length);
    REQUIRE(raw->offset + raw->size <= pos);
    if (!c->info)
        REQUIRE(raw->kind == LIB3DSC_RAW_UNKNOWN);
    else if (c->info->layout == LIB3DSC_LAYOUT_OPAQUE)
        REQUIRE(raw->kind == LIB3DSC_RAW_OPAQUE);
    else
        REQUIRE(raw->kind == LIB3DSC_RAW_EXCESS);
    o->raw_end = raw->offset + raw->size;
}

/* Every field of an event, into h. */
static void hash_event(uint64_t *h, const lib3dsc_event *ev)
{
    const lib3dsc_chunk *c = ev->chunk;
    h_u32(h, (uint32_t)ev->type);
    if (c) {
        h_u32(h, c->id);
        h_u32(h, c->parent_id);
        h_u32(h, c->offset);
        h_u32(h, c->length);
        h_u32(h, c->depth);
        h_u32(h, c->info ? 1u : 0u);
    }
    switch (ev->type) {
    case LIB3DSC_EV_VALUE: h_value(h, c->info->layout, &ev->u.value); break;
    case LIB3DSC_EV_ARRAY: h_array(h, c->info->layout, &ev->u.array); break;
    case LIB3DSC_EV_RAW:
        h_u32(h, ev->u.raw.offset);
        h_u32(h, ev->u.raw.kind);
        h_u32(h, ev->u.raw.size);
        h_bytes(h, ev->u.raw.bytes, ev->u.raw.size);
        break;
    case LIB3DSC_EV_WARNING:
        h_u32(h, (uint32_t)ev->u.warning.code);
        h_u32(h, ev->u.warning.offset);
        h_u32(h, ev->u.warning.detail);
        h_u16s(h, ev->u.warning.path, ev->u.warning.depth);
        break;
    default: break;
    }
}

/* What lib3dsc_start_inside takes as an ancestor: a chunk the table places
 * there, with sub-chunks after its fields, neither a mesh nor an array. */
static int can_start_inside(const lib3dsc_chunk *c)
{
    return c->info && lib3dsc_start_allowed_in(c->id, c->parent_id);
}

/* The picked chunk's own events: the warnings just before its BEGIN (about
 * it: it is misplaced), then everything up to its END. */
static void pick_event(run *r, const lib3dsc_event *ev, unsigned long n)
{
    const lib3dsc_chunk *c = ev->chunk;
    if (r->pick_state == 0) {
        if (ev->type == LIB3DSC_EV_BEGIN && n >= r->pick_from && c->depth > 0 && r->startable[c->depth - 1]) {
            unsigned i;
            r->pick_state = 1;
            r->pick_depth = c->depth;
            r->pick_offset = c->offset;
            for (i = 0; i < c->depth; i++) {
                r->pick_path[i].id = r->stack[i].id;
                r->pick_path[i].offset = r->stack[i].offset;
                r->pick_path[i].length = r->stack[i].length;
            }
        } else if (ev->type != LIB3DSC_EV_WARNING) {
            r->pick_h = H_INIT;
            r->pick_events = 0;
            return;
        }
    }
    if (r->pick_state == 2)
        return;
    hash_event(&r->pick_h, ev);
    r->pick_events++;
    if (r->pick_state == 1 && ev->type == LIB3DSC_EV_END && c->depth == r->pick_depth)
        r->pick_state = 2;
}

static void check_error(const lib3dsc_error *e, size_t input_size)
{
    char line[320];
    size_t need;
    REQUIRE(e->code < 0);
#ifdef LIB3DSC_NO_NAMES
    REQUIRE(e->message != NULL && e->message[0] == 0); /* no texts: the code is printed */
    REQUIRE(lib3dsc_strerror(e->code) != NULL);
#else
    REQUIRE(e->message != NULL && e->message[0] != 0);
    REQUIRE(lib3dsc_strerror(e->code) != NULL && lib3dsc_strerror(e->code)[0] != 0);
#endif
    REQUIRE(e->depth <= LIB3DSC_MAX_DEPTH + 1);
    REQUIRE(e->offset <= input_size);
    need = lib3dsc_format_error(e, line, sizeof line);
    REQUIRE(need < sizeof line && strlen(line) == need);
    REQUIRE(strstr(line, e->message) != NULL);
}

static lib3dsc_action on_event(void *user, const lib3dsc_event *ev)
{
    run *r = (run *)user;
    const lib3dsc_chunk *c = ev->chunk;
    uint32_t pos = lib3dsc_offset(r->p);
    unsigned long n = ++r->events;
    const config *cfg = r->cfg;
    uint32_t depth_limit = cfg->max_depth ? cfg->max_depth : LIB3DSC_MAX_DEPTH;

    REQUIRE(lib3dsc_user(r->p) == user);
    REQUIRE(pos >= r->last_pos); /* offsets never go back */
    REQUIRE(pos <= r->size);
    r->last_pos = pos;
    hash_event(&r->h, ev);
    if (r->pick_from)
        pick_event(r, ev, n);
    if (c) {
        REQUIRE(c->depth < depth_limit);
        REQUIRE(pos <= (uint64_t)c->offset + c->length);
    } else {
        /* only a warning about bytes after the root has no chunk */
        REQUIRE(ev->type == LIB3DSC_EV_WARNING && r->open == 0 && r->begun);
    }
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        check_begin(r, c, pos);
        r->startable[c->depth] = (uint8_t)(can_start_inside(c) && (c->depth == 0 || r->startable[c->depth - 1]));
        break;
    case LIB3DSC_EV_END:
        check_current(r, c);
        /* a chunk ends at its end, or early when lenient mode accepts an
         * input that stops between chunks */
        REQUIRE(pos == (uint64_t)c->offset + c->length ||
                (pos == r->size && !(cfg->flags & LIB3DSC_STRICT)));
        r->open--;
        break;
    case LIB3DSC_EV_VALUE:
        check_current(r, c);
        REQUIRE(c->info != NULL);
        break;
    case LIB3DSC_EV_ARRAY: {
        open_chunk *o = check_current(r, c);
        const lib3dsc_array *a = &ev->u.array;
        REQUIRE(c->info != NULL);
        REQUIRE(a->first == o->next_first);
        REQUIRE(a->count >= 1 && a->count <= a->total - a->first);
        REQUIRE(a->data.f32 != NULL);
        o->next_first += a->count;
        break;
    }
    case LIB3DSC_EV_RAW: check_raw(r, c, &ev->u.raw, pos); break;
    case LIB3DSC_EV_WARNING:
        REQUIRE(!(cfg->flags & LIB3DSC_STRICT)); /* strict mode fails instead */
        if (c)
            check_current(r, c);
        check_error(&ev->u.warning, r->size);
        if (ev->u.warning.code == LIB3DSC_E_PARENT && strstr(ev->u.warning.message, "exporter dialect"))
            r->dialect_at = ev->u.warning.chunk_offset + 1u;
        break;
    default: REQUIRE(!"unknown event type");
    }
    if (cfg->action == LIB3DSC_SUSPEND)
        return n % cfg->at == 0 ? LIB3DSC_SUSPEND : LIB3DSC_CONTINUE;
    return n == cfg->at ? cfg->action : LIB3DSC_CONTINUE;
}

/* ---- feeding ---- */

/* The size of the next piece, at most left.  Feeds may be empty; reads
 * (allow_empty 0) may not, since an empty read means the end of input. */
static size_t next_piece(run *r, size_t left, int allow_empty)
{
    size_t k;
    const config *cfg = r->cfg;
    if (cfg->piece_max) {
        r->rng ^= r->rng << 13;
        r->rng ^= r->rng >> 17;
        r->rng ^= r->rng << 5;
        k = allow_empty ? r->rng % (cfg->piece_max + 1) : 1u + r->rng % cfg->piece_max;
    } else {
        k = cfg->piece ? cfg->piece : left;
    }
    return k < left ? k : left;
}

static long pull_read(void *ctx, void *buf, size_t n)
{
    run *r = (run *)ctx;
    size_t k = next_piece(r, r->size - r->pull_off, 0);
    if (k > n)
        k = n;
    if (k)
        memcpy(buf, r->data + r->pull_off, k);
    r->pull_off += k;
    return (long)k;
}

/* Past the end: the position stays, as lib3dsc_source_seek_fn says. */
static int pull_seek(void *ctx, uint32_t offset)
{
    run *r = (run *)ctx;
    REQUIRE(offset > r->pull_off); /* only forward, over bytes the parser skips */
    if (offset > r->size)
        return 1;
    r->pull_off = offset;
    return 0;
}

static lib3dsc_status pull_all(run *r, lib3dsc_parser *p, const uint8_t *data)
{
    static uint8_t buf[4096];
    r->data = data;
    r->pull_off = r->start_offset;
    if (r->cfg->seekable)
        return lib3dsc_parse_seekable(p, pull_read, pull_seek, r, buf, sizeof buf);
    return lib3dsc_parse_reader(p, pull_read, r, buf, 512);
}

static lib3dsc_status feed_all(run *r, lib3dsc_parser *p, const uint8_t *data, size_t size)
{
    size_t off = r->start_offset;
    lib3dsc_status st = LIB3DSC_NEED_MORE;
    while (off < size) {
        size_t k = next_piece(r, size - off, 1), used = 0;
        st = lib3dsc_feed(p, data + off, k, &used);
        REQUIRE(used <= k);
        off += used;
        REQUIRE(lib3dsc_offset(p) == off);
        if (st < 0)
            return st;
        REQUIRE(st == LIB3DSC_NEED_MORE || st == LIB3DSC_DONE || st == LIB3DSC_SUSPENDED);
        if (st == LIB3DSC_DONE && r->start_depth) {
            REQUIRE(lib3dsc_feed(p, data + off, size - off, &used) == LIB3DSC_DONE && used == 0);
            break; /* the chunk started at has ended: what follows is not this parse's */
        }
        if (st != LIB3DSC_SUSPENDED)
            REQUIRE(used == k);
    }
    while (st == LIB3DSC_SUSPENDED)
        st = lib3dsc_feed(p, data + off, 0, NULL);
    if (st < 0)
        return st;
    return lib3dsc_finish(p);
}

/* One parse of data with cfg.  pick_from > 0: choose a chunk to parse on
 * its own (see pick_event).  start: parse only the chunk start picked. */
static lib3dsc_status parse_once(run *r, lib3dsc_parser *p, const config *cfg, const uint8_t *data,
                                 size_t size, uint32_t seed, unsigned long pick_from, const run *start)
{
    static union { double d; void *p; uint8_t b[LIB3DSC_SCRATCH_SIZE + 16 * 255]; } batch;
    lib3dsc_options opt;
    lib3dsc_status st;
    memset(r, 0, sizeof *r);
    r->cfg = cfg;
    r->p = p;
    r->size = size;
    r->h = H_INIT;
    r->rng = seed | 1u;
    r->pick_from = pick_from;
    r->pick_h = H_INIT;
    memset(&opt, 0, sizeof opt);
    opt.flags = cfg->flags;
    opt.max_depth = cfg->max_depth;
    if (cfg->batch_size) {
        opt.batch_buffer = batch.b;
        opt.batch_buffer_size = cfg->batch_size;
    }
    REQUIRE(lib3dsc_init(p, &opt, on_event, r) == LIB3DSC_OK);
    if (start) {
        unsigned i;
        r->start_path = start->pick_path;
        r->start_depth = start->pick_depth;
        r->start_offset = start->pick_offset;
        REQUIRE(lib3dsc_start_inside(p, r->start_path, r->start_depth, r->start_offset) == LIB3DSC_OK);
        REQUIRE(lib3dsc_offset(p) == r->start_offset);
        for (i = 0; i < r->start_depth; i++) {
            r->stack[i].id = r->start_path[i].id;
            r->stack[i].offset = r->start_path[i].offset;
            r->stack[i].length = r->start_path[i].length;
            r->stack[i].raw_end = r->start_path[i].offset + 6u;
        }
        r->open = r->start_depth;
        r->begun = 1;
        r->last_begin = r->start_path[r->start_depth - 1].offset;
        r->last_pos = r->start_offset;
    }
    st = cfg->pull ? pull_all(r, p, data) : feed_all(r, p, data, size);
    REQUIRE(st == LIB3DSC_OK || st < 0);
    if (st == LIB3DSC_OK) {
        REQUIRE(r->open == r->start_depth && r->begun); /* every BEGIN got its END */
        REQUIRE(lib3dsc_last_error(p)->code == LIB3DSC_OK);
        REQUIRE(lib3dsc_feed(p, data, 0, NULL) == LIB3DSC_E_STATE);
    } else {
        const lib3dsc_error *e = lib3dsc_last_error(p);
        REQUIRE(e->code == st);
        check_error(e, size);
        /* sticky */
        REQUIRE(lib3dsc_feed(p, data, size, NULL) == st);
        REQUIRE(lib3dsc_finish(p) == st);
    }
    if (cfg->action == LIB3DSC_STOP && r->events >= cfg->at)
        REQUIRE(st == LIB3DSC_E_STOPPED);
    if (st == LIB3DSC_E_STOPPED)
        REQUIRE(cfg->action == LIB3DSC_STOP && r->events == cfg->at);
    return st;
}

static void read_config(const uint8_t *t, config *cfg)
{
    static const lib3dsc_action actions[4] = { LIB3DSC_CONTINUE, LIB3DSC_SKIP, LIB3DSC_STOP, LIB3DSC_SUSPEND };
    memset(cfg, 0, sizeof *cfg);
    if (t[0] < 128)
        cfg->piece = t[0];
    else
        cfg->piece_max = (size_t)t[0] - 127u;
    cfg->flags = (t[1] & 1u) ? LIB3DSC_STRICT : 0u;
    cfg->action = actions[(t[1] >> 1) & 3u];
    cfg->pull = (t[1] >> 3) & 1u;
    cfg->max_depth = (uint32_t)(t[1] >> 4) % (LIB3DSC_MAX_DEPTH + 1u);
    cfg->at = (unsigned long)t[2] | ((unsigned long)t[3] << 8);
    if (cfg->at == 0)
        cfg->at = 1;
    cfg->batch_size = t[4] ? LIB3DSC_SCRATCH_SIZE + 16u * t[4] : 0;
}

void fuzz_reader_run(const uint8_t *data, size_t size, fuzz_outcome *out)
{
    static const uint8_t defaults[FUZZ_TRAILER];
    const uint8_t *t = defaults;
    config cfg, ref_cfg;
    run r, ref, other;
    lib3dsc_parser p;
    lib3dsc_status st, ref_st;
    uint32_t err_off, ref_off, seed;
    int pick;
    if (size >= FUZZ_TRAILER) {
        size -= FUZZ_TRAILER;
        t = data + size;
    }
    read_config(t, &cfg);
    seed = (uint32_t)t[0] | ((uint32_t)t[2] << 8) | ((uint32_t)t[3] << 16);
    st = parse_once(&r, &p, &cfg, data, size, seed, 0, NULL);
    err_off = st < 0 ? lib3dsc_last_error(&p)->offset : 0;

    /* the reference: one feed, same options, same SKIP/STOP; suspending
     * must change nothing */
    ref_cfg = cfg;
    ref_cfg.piece = 0;
    ref_cfg.piece_max = 0;
    ref_cfg.pull = 0;
    if (ref_cfg.action == LIB3DSC_SUSPEND)
        ref_cfg.action = LIB3DSC_CONTINUE;
    pick = cfg.action == LIB3DSC_CONTINUE || cfg.action == LIB3DSC_SUSPEND;
    ref_st = parse_once(&ref, &p, &ref_cfg, data, size, 1, pick ? cfg.at : 0, NULL);
    ref_off = ref_st < 0 ? lib3dsc_last_error(&p)->offset : 0;
    if (ref_st != st || ref.events != r.events || ref.h != r.h ||
        (st < 0 && lib3dsc_last_error(&p)->offset != err_off)) {
        fprintf(stderr, "fuzz_reader: the configured run (status %d, %lu events, error at %lu) differs "
                "from the whole-buffer run (status %d, %lu events, error at %lu)\n",
                (int)st, r.events, (unsigned long)err_off, (int)ref_st, ref.events,
                (unsigned long)(ref_st < 0 ? lib3dsc_last_error(&p)->offset : 0));
        abort();
    }
    if (cfg.pull) {
        /* again, seeking over what the parser skips */
        config seek_cfg = cfg;
        lib3dsc_status seek_st;
        seek_cfg.seekable = 1;
        seek_st = parse_once(&other, &p, &seek_cfg, data, size, seed, 0, NULL);
        if (seek_st != ref_st || other.events != ref.events || other.h != ref.h ||
            (seek_st < 0 && lib3dsc_last_error(&p)->offset != ref_off)) {
            fprintf(stderr, "fuzz_reader: the run through lib3dsc_parse_seekable (status %d, %lu events) differs "
                    "from the whole-buffer run (status %d, %lu events)\n", (int)seek_st, other.events, (int)ref_st,
                    ref.events);
            abort();
        }
    }
    if (pick && ref.pick_state != 0) {
        /* the picked chunk on its own: its events, and where the whole
         * parse failed inside it, the same failure */
        lib3dsc_status one_st;
        REQUIRE(ref.pick_state == 2 || ref_st < 0);
        one_st = parse_once(&other, &p, &cfg, data, size, seed, 0, &ref);
        if (one_st != (ref.pick_state == 2 ? LIB3DSC_OK : ref_st) || other.events != ref.pick_events ||
            other.h != ref.pick_h || (one_st < 0 && lib3dsc_last_error(&p)->offset != ref_off)) {
            fprintf(stderr, "fuzz_reader: the chunk at %lu parsed on its own (status %d, %lu events) differs from "
                    "its part of the whole-buffer run (%lu events, status %d)\n", (unsigned long)ref.pick_offset,
                    (int)one_st, other.events, ref.pick_events, (int)ref_st);
            abort();
        }
    }
    if (out) {
        out->status = st;
        out->error_offset = err_off;
        out->events = r.events;
        out->digest = r.h;
    }
}

#ifndef LIB3DSC_FUZZ_LIBRARY /* the replay driver links both targets */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_reader_run(data, size, NULL);
    return 0;
}
#endif
