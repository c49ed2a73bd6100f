/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * lib3dsc: a streaming reader for Autodesk 3D Studio files (.3ds, .prj, .mli).
 *
 * The parser is a push parser.  The caller owns its state (a lib3dsc_parser,
 * a plain struct of fixed size), feeds bytes in pieces of any size, and
 * receives one stream of events through a single callback.  Feeding one byte
 * at a time gives exactly the same events as feeding the whole file.  The
 * library never allocates, never seeks, has no global state and needs no
 * stdio; one parser per thread, as many parsers as you like.
 *
 * Quick start:
 *
 *     static lib3dsc_action on_event(void *user, const lib3dsc_event *ev) {
 *         if (ev->type == LIB3DSC_EV_ARRAY && ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY)
 *             use_vertices(ev->u.array.first, ev->u.array.count, ev->u.array.data.f32);
 *         return LIB3DSC_CONTINUE;
 *     }
 *     lib3dsc_parser p;
 *     lib3dsc_init(&p, NULL, on_event, my_state);
 *     while (have_bytes) lib3dsc_feed(&p, buf, n, NULL);   // check the status
 *     status = lib3dsc_finish(&p);                          // LIB3DSC_OK or an error
 *
 * Event order for a chunk: BEGIN, then VALUE (the decoded fields, for layouts
 * that have fields), then ARRAY batches (for array layouts), RAW pieces (for
 * unknown and opaque payloads), the events of its sub-chunks, and END.
 * WARNING events may come between any two events.  Every BEGIN gets its END,
 * unless parsing fails with an error.  After a warning about a chunk's
 * data, the rest of that chunk's data may be missing (lenient mode drops
 * what it cannot trust, then goes on with the next chunk).
 *
 * Pointer lifetime: every pointer inside an event (the chunk, strings, array
 * data, raw bytes, the error) points into the parser state or the fed buffer
 * and is valid only until the callback returns.  Copy what you keep.
 */
#ifndef LIB3DSC_H
#define LIB3DSC_H

#include <stddef.h>
#include <stdint.h>

#include "lib3dsc/chunks.h"
#include "lib3dsc/config.h"  /* build-time profile: what the decoder decodes */

#define LIB3DSC_VERSION_MAJOR 0
#define LIB3DSC_VERSION_MINOR 1
#define LIB3DSC_VERSION_PATCH 0

#if defined(_WIN32) && !defined(LIB3DSC_STATIC)
#  ifdef LIB3DSC_BUILDING
#    define LIB3DSC_API __declspec(dllexport)
#  else
#    define LIB3DSC_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define LIB3DSC_API __attribute__((visibility("default")))
#else
#  define LIB3DSC_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Deepest nesting of open chunks, the root included.  Real files use 7. */
#define LIB3DSC_MAX_DEPTH 12
/* Bytes of the parser's own buffer: the longest string plus the fields of
 * one chunk, and the default size of an array batch. */
#define LIB3DSC_SCRATCH_SIZE 384
/* Longest string delivered whole: LIB3DSC_SCRATCH_SIZE - 17 characters in
 * chunk fields, LIB3DSC_MORPH_NAME_MAX in morph keys.  Longer ones are cut
 * with a LIB3DSC_E_STRING warning (an error in strict mode). */
#define LIB3DSC_MORPH_NAME_MAX 255

/* ---- status codes ------------------------------------------------------ */

/* Zero and positive: no failure.  Negative: failure.  Codes are only ever
 * appended.  The same codes name warnings: a warning is a condition that
 * strict mode reports as that error and lenient mode survives. */
typedef enum lib3dsc_status {
    LIB3DSC_OK = 0,           /* finish(): the file is complete              */
    LIB3DSC_NEED_MORE = 1,    /* feed(): all input used, more expected       */
    LIB3DSC_SUSPENDED = 2,    /* a callback asked to suspend; feed again     */
    LIB3DSC_DONE = 3,         /* feed(): the root chunk is complete          */
    LIB3DSC_E_ARG = -1,       /* bad argument (NULL parser, ...)             */
    LIB3DSC_E_STATE = -2,     /* call out of order (feed after finish, ...)  */
    LIB3DSC_E_NOT_3DS = -3,   /* first chunk is not 4D4D, C23D or 3DAA       */
    LIB3DSC_E_HEADER = -4,    /* chunk length under 6, or no room for a header */
    LIB3DSC_E_BOUNDS = -5,    /* chunk longer than what is left of its parent */
    LIB3DSC_E_TRUNCATED = -6, /* input ended inside a chunk                  */
    LIB3DSC_E_DEPTH = -7,     /* nesting deeper than the limit               */
    LIB3DSC_E_COUNT = -8,     /* element count does not fit its chunk        */
    LIB3DSC_E_STRING = -9,    /* string not terminated in its chunk, or too long */
    LIB3DSC_E_INDEX = -10,    /* face or face-material index out of range    */
    LIB3DSC_E_TRAILING = -11, /* bytes after the root chunk                  */
    LIB3DSC_E_STOPPED = -12,  /* a callback returned LIB3DSC_STOP            */
    LIB3DSC_E_LAYOUT = -13,   /* payload shorter or longer than its layout   */
    LIB3DSC_E_PARENT = -14,   /* known chunk where it may not stand: kept as
                               * unknown (raw), except the exporter dialect of
                               * a smoothing list (4150, one mask per face) or
                               * a face-material list (4130) straight under
                               * the mesh (4100) after its face array: then
                               * decoded as that mesh's own list, with a
                               * warning message that names the dialect */
    LIB3DSC_E_IO = -15,       /* read/write/seek error in a callback or helper */
    LIB3DSC_E_LENGTH = -16,   /* writer: bytes written differ from the length
                                 declared, or a chunk would pass 4 GiB       */
    LIB3DSC_E_MEMORY = -17    /* a caller-given allocator (lib3dsc_grow_fn)
                                 refused memory                              */
} lib3dsc_status;

/* What a callback tells the parser. */
typedef enum lib3dsc_action {
    LIB3DSC_CONTINUE = 0,
    LIB3DSC_SKIP = 1,     /* skip the rest of the current chunk (its END still comes);
                             ignored on END and WARNING events */
    LIB3DSC_STOP = 2,     /* stop: feed() returns LIB3DSC_E_STOPPED, for good */
    LIB3DSC_SUSPEND = 3   /* return from feed() now with LIB3DSC_SUSPENDED;
                             feed the unconsumed rest to resume */
} lib3dsc_action;

/* ---- the chunk table --------------------------------------------------- */

typedef struct lib3dsc_chunk_info {
    uint16_t id;
    uint8_t layout;      /* lib3dsc_layout */
    uint8_t parents;     /* lib3dsc_parents */
    const char *name;    /* "POINT_ARRAY"; static (LIB3DSC_NO_NAMES: "4110") */
} lib3dsc_chunk_info;

/* A chunk as the parser sees it. */
typedef struct lib3dsc_chunk {
    uint16_t id;
    uint16_t parent_id;  /* 0 for the root */
    uint32_t length;     /* as stored: header (6 bytes) + payload */
    uint32_t offset;     /* absolute offset of its header */
    uint32_t depth;      /* 0 for the root */
    const lib3dsc_chunk_info *info; /* NULL for an unknown chunk, or a known
                                       one that stands where it may not */
} lib3dsc_chunk;

/* ---- decoded values (LIB3DSC_EV_VALUE) ----------------------------------
 * Raw values as stored; meaning as documented.  Field names follow the
 * layouts in chunks.h.  Angles are in degrees except rotation keys (radians).
 * Strings are NUL-terminated copies inside the parser state. */

/* Percent chunks: INT_PERCENTAGE 0..100 in u16; FLOAT_PERCENTAGE as stored
 * (writers disagree whether the range is 0..1 or 0..100); the assimp-only
 * DOUBLE_PERCENTAGE in f64.  Colour chunks: COLOR_F/COLOR_24 are the colours
 * as edited, LIN_COLOR_F/LIN_COLOR_24 the linear ("gamma corrected" in
 * 3dsinfo.txt) forms; both are delivered when both are stored.
 * MAT_MAP_USCALE (0xA354) is the U scale and 0xA356 the V scale (3dsinfo.txt
 * swaps them); MAT_MAP_ANG (0xA35C) the rotation in degrees.
 * MASTER_SCALE: size of one unit, as stored.  N_CAMERA lens: focal length in
 * mm.  Rotation track keys are angle-axis rotations relative to the previous
 * key, not absolute. */
typedef union lib3dsc_value {
    uint8_t u8;
    uint16_t u16;
    uint32_t u32;
    float f32;
    double f64;
    const char *str;
    float color_f[3];
    uint8_t color_24[3];
    float vec[3];
    float range[2];                 /* CAM_RANGES: near, far */
    float box[6];                   /* BOUNDBOX: min xyz, max xyz */
    float matrix[12];               /* MESH_MATRIX: X axis, Y axis, Z axis, origin */
    float gradient;                 /* V_GRADIENT: position of the middle colour */
    struct { float near_plane, near_density, far_plane, far_density; } fog;
    struct { float near_plane, near_dim, far_plane, far_dim; } dcue;
    struct { float near_y, far_y, density; uint32_t flags; } layer_fog;
    struct { float pos[3]; } light;
    struct { float target[3]; float hotspot, falloff; } spot;
    struct { float pos[3]; float target[3]; float roll, lens; } camera;
    struct { float bias, filter; uint16_t size; } shadow;
    uint16_t view_layout[7];        /* style, active, -, swap, -, swap prior, swap view */
    struct { uint16_t x, y, w, h; } view_size;
    struct {
        uint16_t flags, axis_lock, x, y, w, h, type;
        float zoom, center[3], horiz_angle, vert_angle;
        char camera[12];            /* the 11 stored bytes + an added NUL */
    } view_data;
    struct { float target[3]; float width; } view_std;
    struct { float target[3]; float width, horiz_angle, vert_angle, roll_angle; } view_user;
    struct {
        uint16_t map_type;
        float tile[2], pos[3], scale, matrix[12], planar_size[2], cylinder_height;
    } texinfo;
    const char *boxmap[6];          /* front, back, left, right, top, bottom */
    struct { uint8_t shade, antialias; uint16_t flags; uint32_t size, frame_step; } acubic;
    struct { uint16_t revision; const char *name; uint32_t anim_length; } kfhdr;
    struct { uint32_t start, end; } kfseg;
    struct { const char *name; uint16_t flags1, flags2, parent; } node_hdr;
    uint32_t count;                 /* array layouts: elements that follow */
    struct { const char *name; uint32_t count; } mat_group;
    struct { uint16_t flags; uint32_t unknown[2]; uint32_t count; } track;
} lib3dsc_value;

/* One track key.  spline_flags bit 0..4 say which of tension, continuity,
 * bias, ease_to, ease_from were stored (the others are 0).  value: position
 * or scale xyz; rotation angle (rad) and axis xyz; FOV, roll, hotspot or
 * falloff in value[0]; colour rgb; nothing for the hide track.  morph_name is
 * set for MORPH_TRACK_TAG keys only. */
typedef struct lib3dsc_key {
    uint32_t frame;
    uint16_t spline_flags;
    float tension, continuity, bias, ease_to, ease_from;
    float value[4];
    const char *morph_name;
} lib3dsc_key;

#define LIB3DSC_KEY_TENSION    0x01u
#define LIB3DSC_KEY_CONTINUITY 0x02u
#define LIB3DSC_KEY_BIAS       0x04u
#define LIB3DSC_KEY_EASE_TO    0x08u
#define LIB3DSC_KEY_EASE_FROM  0x10u

/* One batch of array elements (LIB3DSC_EV_ARRAY).  Batches of a chunk come
 * in order, first = 0, 1*n, 2*n, ...; the batch size depends only on the
 * options, never on how the input was split.
 *   POINT_ARRAY   f32: x y z per vertex
 *   TEX_VERTS     f32: u v per vertex
 *   FACE_ARRAY    u16: a b c flags per face (flags bit 0 CA, 1 BC, 2 AB visible)
 *   POINT_FLAG_ARRAY, MSH_MAT_GROUP (face numbers)   u16: one per element
 *   SMOOTH_GROUP  u32: group bit mask per face
 *   tracks        keys */
typedef struct lib3dsc_array {
    uint32_t first;      /* index of the batch's first element */
    uint32_t count;      /* elements in this batch */
    uint32_t total;      /* elements in the chunk */
    union {
        const float *f32;
        const uint16_t *u16;
        const uint32_t *u32;
        const lib3dsc_key *keys;
    } data;
} lib3dsc_array;

typedef enum lib3dsc_raw_kind {
    LIB3DSC_RAW_UNKNOWN = 0, /* payload of an unknown (or misplaced) chunk */
    LIB3DSC_RAW_OPAQUE = 1,  /* payload of a known chunk kept as bytes    */
    LIB3DSC_RAW_EXCESS = 2   /* bytes after a known chunk's fields        */
} lib3dsc_raw_kind;

/* Payload bytes (LIB3DSC_EV_RAW), in pieces of at most LIB3DSC_SCRATCH_SIZE
 * bytes cut at fixed positions from the payload start. */
typedef struct lib3dsc_raw {
    uint32_t offset;     /* absolute offset of bytes[0] */
    uint32_t size;
    const uint8_t *bytes;
    uint32_t kind;       /* lib3dsc_raw_kind */
} lib3dsc_raw;

/* An error or warning.  offset is the byte at which the problem was
 * detected (absolute, from the first byte fed); path holds the ids of the
 * open chunks, root first, the chunk concerned last. */
typedef struct lib3dsc_error {
    lib3dsc_status code;
    uint32_t offset;
    uint32_t chunk_offset;   /* header of the chunk concerned (0 if none) */
    uint16_t chunk_id;       /* the chunk concerned (0 if none) */
    uint16_t depth;          /* entries used in path */
    uint16_t path[LIB3DSC_MAX_DEPTH + 1];
    uint32_t detail;         /* the offending count, index or length; 0 if none */
    const char *message;     /* static text, never NULL ("" with LIB3DSC_NO_NAMES) */
} lib3dsc_error;

typedef enum lib3dsc_event_type {
    LIB3DSC_EV_BEGIN = 1,
    LIB3DSC_EV_END = 2,
    LIB3DSC_EV_VALUE = 3,
    LIB3DSC_EV_ARRAY = 4,
    LIB3DSC_EV_RAW = 5,
    LIB3DSC_EV_WARNING = 6
} lib3dsc_event_type;

typedef struct lib3dsc_event {
    lib3dsc_event_type type;
    const lib3dsc_chunk *chunk;   /* the chunk the event belongs to; NULL only
                                     for a warning about bytes after the root */
    union {
        lib3dsc_value value;      /* LIB3DSC_EV_VALUE */
        lib3dsc_array array;      /* LIB3DSC_EV_ARRAY */
        lib3dsc_raw raw;          /* LIB3DSC_EV_RAW */
        lib3dsc_error warning;    /* LIB3DSC_EV_WARNING */
    } u;
} lib3dsc_event;

typedef lib3dsc_action (*lib3dsc_event_fn)(void *user, const lib3dsc_event *ev);

/* ---- options ----------------------------------------------------------- */

#define LIB3DSC_STRICT 0x1u  /* every warning is an error */

/* Zero-initialised (or NULL) means defaults: lenient, LIB3DSC_MAX_DEPTH,
 * batches in the parser's own buffer. */
typedef struct lib3dsc_options {
    uint32_t flags;             /* LIB3DSC_STRICT */
    uint32_t max_depth;         /* 1..LIB3DSC_MAX_DEPTH; 0 = LIB3DSC_MAX_DEPTH */
    /* Optional larger buffer for array batches, owned by the caller and
     * untouched by it while the parser lives.  Fewer, larger batches are
     * faster; the events are otherwise the same.  Must be aligned for
     * float and pointers.  Used only if larger than LIB3DSC_SCRATCH_SIZE. */
    void *batch_buffer;
    size_t batch_buffer_size;
} lib3dsc_options;

/* ---- the parser state -------------------------------------------------- */

typedef struct lib3dsc_frame_ {
    uint32_t offset, end;
    uint16_t id;
    uint16_t info_index;        /* into the chunk table; 0xFFFF unknown */
} lib3dsc_frame_;

/* A complete type so that it can live on the stack, in a static or inside
 * another struct.  Its members are private: do not touch them. */
typedef struct lib3dsc_parser {
    /* --- private bits follow --- */
    lib3dsc_event_fn fn_;
    void *user_;
    uint8_t *batch_;            /* where array batches are built */
    uint32_t batch_size_;
    uint32_t flags_;
    uint32_t max_depth_;
    int32_t status_;            /* sticky once negative */
    uint32_t pos_;              /* absolute offset of the next byte */
    uint32_t skip_end_;         /* SKIP phase runs up to here */
    uint32_t fill_;             /* bytes gathered in scratch_ */
    uint32_t field_start_;      /* where the current field began in scratch_ */
    uint32_t index_;            /* array elements decoded so far */
    uint32_t total_;            /* array elements in the chunk */
    uint32_t batch_fill_;       /* elements waiting in the batch */
    uint32_t batch_max_;        /* largest index in the batch */
    uint32_t array_start_;      /* offset of element 0 */
    uint32_t elem_fill_;        /* bytes of a split element in elem_ */
    uint32_t elem_need_;
    uint32_t mesh_vertices_;    /* counts of the open mesh; ~0 unknown */
    uint32_t mesh_faces_;
    uint32_t faces_bound_;      /* largest index + 1 of the open mesh's faces
                                 * read so far; 0 none */
    uint16_t field_;            /* position in the layout's field list */
    uint8_t phase_;
    uint8_t depth_;
    uint8_t halt_;
    uint8_t note_;              /* one-shot warning bits */
    uint8_t hdr_fill_;
    uint8_t raw_kind_;
    uint8_t key_stage_;
    uint8_t hdr_[6];
    uint8_t base_depth_;        /* open ancestors of a parse started inside
                                   them (lib3dsc_start_inside); 0: whole file */
    lib3dsc_frame_ stack_[LIB3DSC_MAX_DEPTH];
    lib3dsc_chunk chunk_;
    lib3dsc_error error_;
    lib3dsc_event event_;
    uint8_t elem_[48];
    union {
        uint8_t b[LIB3DSC_SCRATCH_SIZE];
        float f[LIB3DSC_SCRATCH_SIZE / 4];
        void *align_;
    } scratch_;
} lib3dsc_parser;

/* ---- functions --------------------------------------------------------- */

/* Prepare p for a new parse.  opt may be NULL; fn must not be NULL; user is
 * passed to every callback untouched.  Returns LIB3DSC_OK or LIB3DSC_E_ARG.
 * Calling it again resets the parser (a failed parser is reused this way). */
LIB3DSC_API lib3dsc_status lib3dsc_init(lib3dsc_parser *p, const lib3dsc_options *opt,
                                        lib3dsc_event_fn fn, void *user);

/* Feed len bytes.  Returns LIB3DSC_NEED_MORE when all were used and the root
 * chunk is not complete, LIB3DSC_DONE when the root chunk has ended (any
 * bytes after it are checked as trailing bytes), LIB3DSC_SUSPENDED when a
 * callback asked to, or an error (negative; sticky: every later call returns
 * it until lib3dsc_init).  If consumed is not NULL it receives the number of
 * bytes used, which is len except after a suspension or an error. */
LIB3DSC_API lib3dsc_status lib3dsc_feed(lib3dsc_parser *p, const void *data, size_t len,
                                        size_t *consumed);

/* Declare the end of input.  Events still due (END of chunks that ended
 * with the last byte) are delivered first; a SUSPEND returned during finish
 * is ignored.  Returns LIB3DSC_OK when the root chunk was
 * complete (lenient mode also accepts an input that ends between chunks
 * before the root's stated end, with a LIB3DSC_E_TRUNCATED warning and END
 * events for the chunks still open), else LIB3DSC_E_TRUNCATED or the sticky
 * error. */
LIB3DSC_API lib3dsc_status lib3dsc_finish(lib3dsc_parser *p);

/* The error that stopped the parser (code LIB3DSC_OK if none). */
LIB3DSC_API const lib3dsc_error *lib3dsc_last_error(const lib3dsc_parser *p);

/* Bytes consumed so far. */
LIB3DSC_API uint32_t lib3dsc_offset(const lib3dsc_parser *p);

LIB3DSC_API void *lib3dsc_user(const lib3dsc_parser *p);

/* Short static description of a status code ("" with LIB3DSC_NO_NAMES). */
LIB3DSC_API const char *lib3dsc_strerror(lib3dsc_status status);

/* Write "offset N (0xHEX): 4D4D/3D3D/4000: message" into buf (always
 * NUL-terminated when n > 0).  Returns the length it needed, as snprintf.
 * An empty message (LIB3DSC_NO_NAMES) is written as "error -6", the code. */
LIB3DSC_API size_t lib3dsc_format_error(const lib3dsc_error *e, char *buf, size_t n);

/* Write a chunk path "4D4D/3D3D/4000" into buf, as above. */
LIB3DSC_API size_t lib3dsc_format_path(const uint16_t *ids, size_t count, char *buf, size_t n);

/* The options the library was built with (config.h): LIB3DSC_CONFIG_*
 * bits, 0 for the full profile with names.  Compare with LIB3DSC_CONFIG. */
LIB3DSC_API unsigned lib3dsc_config(void);

/* The table entry of a known id, or NULL (of the ids the profile knows). */
LIB3DSC_API const lib3dsc_chunk_info *lib3dsc_chunk_lookup(uint16_t id);
/* The whole table, count entries, in chunks.h order. */
LIB3DSC_API const lib3dsc_chunk_info *lib3dsc_chunk_table(size_t *count);
/* "POINT_ARRAY", or "UNKNOWN" for an unknown id (LIB3DSC_NO_NAMES: the
 * id in hex, "4110"). */
LIB3DSC_API const char *lib3dsc_chunk_name(uint16_t id);
/* Whether known chunk id may stand inside parent_id (0 = as the first chunk). */
LIB3DSC_API int lib3dsc_chunk_allowed_in(uint16_t id, uint16_t parent_id);
/* Whether a parse can start inside chunk id standing in parent_id (0 = as
 * the first chunk): what lib3dsc_start_inside asks of each ancestor, a
 * known chunk placed there whose layout has sub-chunks, neither a mesh
 * (4100) nor an array (4120). */
LIB3DSC_API int lib3dsc_start_allowed_in(uint16_t id, uint16_t parent_id);
/* Whether id may be a file's first chunk: a 3DS file (M3DMAGIC 4D4D), a
 * project (CMAGIC C23D) or a material library (MLIBMAGIC 3DAA), the
 * chunks.h rows whose parents are ROOT.  The reader and the writer accept
 * no other. */
LIB3DSC_API int lib3dsc_is_root_id(uint16_t id);
/* Whether the first size bytes of a file start as a file the reader takes:
 * a whole chunk header (6 bytes) with a root id (lib3dsc_is_root_id) and a
 * length of at least 6.  For guessing a file's type from its head. */
LIB3DSC_API int lib3dsc_is_root_header(const void *head, size_t size);
/* For a map or mask block (LIB3DSC_MAP_LIST in chunks.h) its label,
 * "texture1", "bump", "opacity_mask", ... ("" with LIB3DSC_NO_NAMES);
 * NULL for any other id. */
LIB3DSC_API const char *lib3dsc_map_kind(uint16_t id);

/* ---- skipping by seek, and parsing one chunk of a file ------------------
 *
 * The parser never seeks, but what it discards it need not be fed.  While it
 * skips (a callback returned LIB3DSC_SKIP, or lenient mode drops the rest of
 * a damaged chunk) lib3dsc_skip_pending says how many bytes it will still
 * discard; a caller that can seek moves its source that far and tells the
 * parser with lib3dsc_skip.  The events are the same as if the bytes had
 * been fed.  lib3dsc_parse_seekable does this for read + seek callbacks.
 *
 * A parse can also start inside known chunks: after lib3dsc_init, give
 * lib3dsc_start_inside the ancestors (root first, as a first parse saw them
 * in its BEGIN events) and the offset of one chunk inside the last of them,
 * then feed the bytes from that offset.  That chunk's events are those of a
 * whole parse (ids, parents, depth, offsets, values, warnings and their
 * paths); no event comes for the ancestors.  The parse is done
 * (LIB3DSC_DONE, then finish returns LIB3DSC_OK) at the chunk's END; feed
 * stops there and leaves the bytes after it unconsumed.  A file's objects
 * (NAMED_OBJECT 4000 inside 4D4D/3D3D) can so be read each on its own, in
 * any order, by separate parsers.  State a whole parse carries from one
 * sibling to the next is not known (there is none that changes events of
 * a NAMED_OBJECT, a MAT_ENTRY or a keyframer node). */

/* One open chunk: its id, header offset and stored length (header
 * included), as lib3dsc_chunk has them. */
typedef struct lib3dsc_span {
    uint16_t id;
    uint32_t offset;
    uint32_t length;
} lib3dsc_span;

/* Bytes the parser will discard before it looks at input again: non-zero
 * only while it skips (after a SKIP, or a lenient drop).  0 for NULL or a
 * failed parser. */
LIB3DSC_API uint32_t lib3dsc_skip_pending(const lib3dsc_parser *p);

/* The caller skipped n of the pending bytes itself (it seeked over them):
 * the parser goes on as if they had been fed.  Returns LIB3DSC_OK, or
 * LIB3DSC_E_ARG (not sticky) when n is more than lib3dsc_skip_pending. */
LIB3DSC_API lib3dsc_status lib3dsc_skip(lib3dsc_parser *p, uint32_t n);

/* Start the parse inside ancestors[0..count-1] (root first: the root at
 * offset 0, each inside the one before) at the chunk header at offset,
 * inside the last ancestor.  Call right after lib3dsc_init, before any
 * feed.  The ancestors must be chunks the table places there whose layout
 * has sub-chunks (their fields are not read), at most max_depth - 1 of
 * them, and neither a mesh (4100) nor a face array (4120): a parse inside
 * those would miss the counts that their later sub-chunks are checked
 * against.  Errors (sticky, with the path of the ancestors
 * checked so far): LIB3DSC_E_STATE (not right after init), LIB3DSC_E_ARG
 * (NULL, count 0), LIB3DSC_E_NOT_3DS (ancestors[0] no root, or not at 0),
 * LIB3DSC_E_HEADER (a length under 6), LIB3DSC_E_BOUNDS (an ancestor not
 * inside the one before, or offset + 6 not inside the last),
 * LIB3DSC_E_DEPTH (too many), LIB3DSC_E_PARENT (an ancestor the table does
 * not place in the one before, or not one of the layouts above).  Feeding: a
 * chunk header at offset that does not fit the last ancestor fails with
 * LIB3DSC_E_BOUNDS or LIB3DSC_E_HEADER (there is no chunk to skip to);
 * input that ends before the chunk's end is LIB3DSC_E_TRUNCATED, or in
 * lenient mode, between two of its sub-chunks, the warning and END events
 * a whole parse gives, down to the chunk. */
LIB3DSC_API lib3dsc_status lib3dsc_start_inside(lib3dsc_parser *p, const lib3dsc_span *ancestors,
                                                unsigned count, uint32_t offset);

/* ---- conveniences on top of feed (no stdio; see lib3dsc_stdio.h) -------- */

/* Feed a whole buffer and finish.  Returns LIB3DSC_OK, LIB3DSC_SUSPENDED (feed
 * the rest yourself, then finish) or an error. */
LIB3DSC_API lib3dsc_status lib3dsc_parse_buffer(lib3dsc_parser *p, const void *data, size_t len);

/* Read callback: fill up to n bytes of buf; return the count, 0 at the end
 * of input, or a negative number on a read error. */
typedef long (*lib3dsc_read_fn)(void *ctx, void *buf, size_t n);

/* Pull bytes through read into buf (caller's, any size > 0) and feed them,
 * then finish.  A suspension is resumed at once (use feed directly to act
 * on it).  A parse started inside chunks (lib3dsc_start_inside) finishes at
 * its chunk's END, without reading further.  Returns LIB3DSC_OK or an error
 * (LIB3DSC_E_IO on a read error). */
LIB3DSC_API lib3dsc_status lib3dsc_parse_reader(lib3dsc_parser *p, lib3dsc_read_fn read,
                                                void *ctx, void *buf, size_t bufsize);

/* Source seek callback: move the input to absolute offset (of the whole
 * file, as the parser counts).  Returns 0 when it moved, a positive number
 * when offset is past the end of input (the position unchanged: the parser
 * then reads on and reports the truncation as a fed parse does), negative
 * on failure. */
typedef int (*lib3dsc_source_seek_fn)(void *ctx, uint32_t offset);

/* As lib3dsc_parse_reader from a source that can seek, positioned at the
 * parser's offset (0, or the offset given to lib3dsc_start_inside): bytes
 * the parser would discard (lib3dsc_skip_pending) beyond those already read
 * are seeked over, not read.  Reads start at 512 bytes after each seek and
 * double up to bufsize while the parser keeps every byte, so a pass that
 * skips most payloads reads little more than the headers it decodes.  Ends
 * without reading further once a parse started inside chunks is done.
 * Returns LIB3DSC_OK or an error (LIB3DSC_E_IO on a read or seek error). */
LIB3DSC_API lib3dsc_status lib3dsc_parse_seekable(lib3dsc_parser *p, lib3dsc_read_fn read,
                                                  lib3dsc_source_seek_fn seek, void *ctx, void *buf,
                                                  size_t bufsize);


/* ======================================================================
 * The writer
 *
 * The mirror of the parser: chunks go out through a write callback, in
 * order, with nothing held but the open chunks.  Write a chunk as
 *
 *     lib3dsc_write_begin(w, id, length);   // length from lib3dsc_chunk_size,
 *                                           // or LIB3DSC_LENGTH_PATCH
 *     lib3dsc_write_value(w, &value);       // its fields, if its layout has any
 *     lib3dsc_write_array(w, &array);       // array elements, in batches
 *     lib3dsc_write_raw(w, bytes, n);       // raw payload (unknown chunks, ...)
 *     ... sub-chunks ...
 *     lib3dsc_write_end(w);
 *
 * The arguments are the parser's event records, so a parser callback can
 * hand every event straight to a writer (that is what `3dsc copy` does).
 * Leaf chunks take one call: lib3dsc_write_chunk(w, id, &value).
 *
 * Lengths.  A chunk's 4-byte length comes before its payload.  Either the
 * caller states it at begin (computed with lib3dsc_chunk_size and
 * lib3dsc_key_size, so a pipe or a UART works; end checks that exactly that
 * many bytes were written), or passes LIB3DSC_LENGTH_PATCH and the writer
 * fills it in at end through the seek callback.  Both give the same bytes.
 * A third way needs neither sums nor seeks: run the same writing code
 * twice, first with LIB3DSC_PLAN_RECORD (a write callback that discards is
 * enough) and then with LIB3DSC_PLAN_REPLAY into the real sink; every
 * begin given LIB3DSC_LENGTH_PATCH takes its length from the plan.
 *
 * Checks.  The writer refuses, with an error and before writing anything
 * wrong: counts over 65535 in a 16-bit count, elements beyond or short of
 * the count, face indices not below the mesh's vertex count, face-material
 * entries not below its face count, smoothing lists that differ from the
 * face count, strings longer than LIB3DSC_WRITER_STRING_MAX (morph names:
 * LIB3DSC_MORPH_NAME_MAX), fields or arrays for a chunk whose layout has none, chunks
 * over 4 GiB or longer than the length stated for their parent, and the
 * non-standard DOUBLE_PERCENTAGE (0x0032).  Errors are sticky, like the
 * parser's; lib3dsc_writer_error gives code, message, output offset and
 * the path of open chunks.
 *
 * Placement.  A known id written where chunks.h does not allow it is a
 * chunk the reader will treat as unknown: it takes raw bytes only.
 * ====================================================================== */

/* Write callback: write all n bytes; return 0, or non-zero on failure. */
typedef int (*lib3dsc_write_fn)(void *ctx, const void *data, size_t n);
/* Seek callback: move the output to absolute offset; 0 or non-zero. */
typedef int (*lib3dsc_seek_fn)(void *ctx, uint64_t offset);

/* begin() length meaning "patch it at end through the seek callback" */
#define LIB3DSC_LENGTH_PATCH 0u
/* Bytes the writer gathers before calling the write callback. */
#define LIB3DSC_WRITE_BUFFER 256

typedef struct lib3dsc_wframe_ {
    uint64_t start;             /* offset of the header */
    uint64_t end;               /* stated end, or 0 when patched */
    uint64_t limit;             /* nearest stated end of it or an ancestor */
    uint32_t expected;          /* array elements due */
    uint32_t plan_index;        /* its entry in a recorded length plan */
    uint32_t written;           /* array elements written */
    uint16_t id;
    uint16_t info_index;        /* 0xFFFF: unknown or misplaced: raw only */
    uint8_t stage;              /* fields not yet, fields done, elements done */
    uint8_t pad_[3];
} lib3dsc_wframe_;

/* Caller-owned, fixed size; members private. */
typedef struct lib3dsc_writer {
    lib3dsc_write_fn write_;
    lib3dsc_seek_fn seek_;
    void *ctx_;
    int32_t status_;
    uint32_t fill_;
    uint64_t pos_;              /* offset of the next byte */
    uint32_t mesh_vertices_;    /* of the open mesh; ~0 not yet written */
    uint32_t mesh_faces_;
    uint32_t mesh_max_index_;   /* largest face index written in the mesh, + 1 */
    uint32_t *plan_;            /* lengths recorded or replayed */
    uint32_t plan_size_;
    uint32_t plan_next_;
    uint8_t plan_mode_;
    uint8_t depth_;
    uint8_t pad_[2];
    lib3dsc_wframe_ stack_[LIB3DSC_MAX_DEPTH];
    lib3dsc_error error_;
    uint8_t buf_[LIB3DSC_WRITE_BUFFER];
} lib3dsc_writer;

/* Prepare w.  write must not be NULL; seek may be NULL (then every length
 * must be stated).  Returns LIB3DSC_OK or LIB3DSC_E_ARG. */
LIB3DSC_API lib3dsc_status lib3dsc_writer_init(lib3dsc_writer *w, lib3dsc_write_fn write,
                                               lib3dsc_seek_fn seek, void *ctx);

/* Length plans (see above).  lengths: one entry per chunk begun with
 * LIB3DSC_LENGTH_PATCH, in begin order; capacity entries.  Call right after
 * init.  RECORD needs no seek callback; REPLAY checks every length. */
#define LIB3DSC_PLAN_RECORD 1u
#define LIB3DSC_PLAN_REPLAY 2u
LIB3DSC_API lib3dsc_status lib3dsc_writer_plan(lib3dsc_writer *w, unsigned mode, uint32_t *lengths,
                                               uint32_t capacity);
/* Entries used so far: after a RECORD pass, how many the plan needs. */
LIB3DSC_API uint32_t lib3dsc_writer_plan_used(const lib3dsc_writer *w);

/* Open chunk id.  length: its whole length (header, fields, elements, raw
 * bytes and sub-chunks) or LIB3DSC_LENGTH_PATCH.  The first chunk must be
 * a root (4D4D, C23D, 3DAA), and only one root is written. */
LIB3DSC_API lib3dsc_status lib3dsc_write_begin(lib3dsc_writer *w, uint16_t id, uint64_t length);

/* The fields of the open chunk, right after begin, from the lib3dsc_value
 * member its layout names (chunks.h).  For array layouts the value carries
 * the element count (count, mat_group.count, track.count; for
 * SMOOTH_GROUP, count is the number of masks, which is not stored).
 * view_data.camera: its first 11 bytes are written as they are. */
LIB3DSC_API lib3dsc_status lib3dsc_write_value(lib3dsc_writer *w, const lib3dsc_value *v);

/* Elements a->first .. a->first + a->count - 1 of the open array chunk, in
 * the element form of lib3dsc_array.  first must continue where the last
 * batch ended; total, when not 0, must equal the count given in the value. */
LIB3DSC_API lib3dsc_status lib3dsc_write_array(lib3dsc_writer *w, const lib3dsc_array *a);

/* Raw payload bytes of the open chunk: the whole payload of an unknown or
 * opaque chunk, or bytes after a known chunk's data (as the parser's
 * LIB3DSC_RAW_EXCESS pieces).  Not before a known chunk's fields. */
LIB3DSC_API lib3dsc_status lib3dsc_write_raw(lib3dsc_writer *w, const void *bytes, size_t n);

/* Close the open chunk: check its length (or patch it) and its element
 * count.  Closing the root flushes the output. */
LIB3DSC_API lib3dsc_status lib3dsc_write_end(lib3dsc_writer *w);

/* A whole leaf chunk: begin with the computed length, value (v may be NULL
 * for layouts without fields), end.  Not for array or child layouts. */
LIB3DSC_API lib3dsc_status lib3dsc_write_chunk(lib3dsc_writer *w, uint16_t id, const lib3dsc_value *v);

/* Hand one parser event on: BEGIN opens the chunk with the parser's length
 * (or LIB3DSC_LENGTH_PATCH when patch is non-zero), VALUE, ARRAY, RAW and
 * END write as lib3dsc_write_value/_array/_raw/_end do, WARNING is ignored.
 * Called from a parser callback for every event, it copies the file. */
LIB3DSC_API lib3dsc_status lib3dsc_write_event(lib3dsc_writer *w, const lib3dsc_event *ev, int patch);

/* Pass buffered bytes to the write callback (end of the root does this). */
LIB3DSC_API lib3dsc_status lib3dsc_writer_flush(lib3dsc_writer *w);

/* The error that stopped the writer (code LIB3DSC_OK if none); offset is
 * the output offset, path the open chunks. */
LIB3DSC_API const lib3dsc_error *lib3dsc_writer_error(const lib3dsc_writer *w);

/* Bytes written so far (buffered ones included). */
LIB3DSC_API uint64_t lib3dsc_writer_offset(const lib3dsc_writer *w);

/* Length of chunk id holding value v (NULL for layouts without fields):
 * header, fields and fixed-size array elements counted from v, plus
 * extra bytes (sub-chunks, raw bytes, the keys of a track).  The result
 * may pass 4 GiB; begin refuses that. */
LIB3DSC_API uint64_t lib3dsc_chunk_size(uint16_t id, const lib3dsc_value *v, uint64_t extra);

/* Bytes of one key in track chunk track_id, as written. */
LIB3DSC_API uint32_t lib3dsc_key_size(uint16_t track_id, const lib3dsc_key *k);

/* Longest string the writer accepts in a chunk's fields: the longest the
 * parser delivers whole, so every written file reads back unchanged. */
#define LIB3DSC_WRITER_STRING_MAX (LIB3DSC_SCRATCH_SIZE - 17)

/* ---- meshes of any size ---------------------------------------------- */

#define LIB3DSC_NO_MATERIAL 0xFFFFu

/* A triangle mesh with 32-bit indices.  Optional arrays may be NULL. */
typedef struct lib3dsc_mesh {
    const char *name;
    uint32_t vertex_count;
    const float *vertices;             /* x y z per vertex */
    const float *uvs;                  /* u v per vertex, or NULL */
    uint32_t face_count;
    const uint32_t *faces;             /* a b c per face */
    const uint16_t *face_flags;        /* per face, or NULL (then 7: all edges shown) */
    const uint32_t *smoothing;         /* group mask per face, or NULL */
    const uint16_t *face_materials;    /* per face: index into material_names, or
                                          LIB3DSC_NO_MATERIAL; or NULL */
    const char *const *material_names;
    uint32_t material_count;
    const float *matrix;               /* MESH_MATRIX, 12 floats; NULL: identity */
} lib3dsc_mesh;

/* Scratch bytes lib3dsc_write_mesh needs for m: 4 per vertex, 4 per
 * material, and 4 per vertex of one part (0 on overflow). */
LIB3DSC_API size_t lib3dsc_mesh_scratch_size(const lib3dsc_mesh *m);

/* Write mesh m as named objects (4000 with a 4100 inside) into the open
 * MDATA (3D3D) chunk, splitting it into parts of at most 65535 vertices
 * and 65535 faces when it is larger.  Parts are named "name.1", "name.2",
 * ... (a mesh that fits keeps its name).  A vertex used by faces of two
 * parts is written in both; vertices no face uses are written in the last
 * part while it has room, then in parts of their own (no faces), so every
 * input vertex is written at least once.  Each part keeps its faces' UVs,
 * edge flags, smoothing groups and materials.  Lengths are computed, so no seek is
 * needed.  scratch: caller memory of lib3dsc_mesh_scratch_size bytes,
 * aligned for uint32_t.  Faces are split in their order, so neighbouring
 * faces share parts.  Returns LIB3DSC_OK or an error, recorded in the
 * writer like its own: LIB3DSC_E_INDEX for a face index not below
 * vertex_count (or a material index not below material_count; both are
 * checked before anything is written), LIB3DSC_E_ARG for short scratch,
 * LIB3DSC_E_COUNT for over 65535 vertices without faces. */
LIB3DSC_API lib3dsc_status lib3dsc_write_mesh(lib3dsc_writer *w, const lib3dsc_mesh *m,
                                              void *scratch, size_t scratch_size);

/* How many named objects lib3dsc_write_mesh writes for m: 1 when it fits,
 * else its parts ("name.1" ... "name.N"); 0 for a mesh it would refuse.
 * The same split, nothing written, in the same scratch: a scene writer
 * learns the part names before it writes what refers to them (the
 * keyframer nodes that animate the mesh). */
LIB3DSC_API uint32_t lib3dsc_mesh_part_count(const lib3dsc_mesh *m, void *scratch, size_t scratch_size);
/* Part k's name (k from 1) as lib3dsc_write_mesh writes it: "name.k", name
 * cut so that it fits LIB3DSC_WRITER_STRING_MAX bytes.  out: that many
 * bytes and one for the NUL. */
LIB3DSC_API void lib3dsc_mesh_part_name(char *out, const char *name, uint32_t k);

/* ======================================================================
 * The summary: what a file holds, in counts (`3dsc info`)
 *
 * A caller-owned record that adds up the parser's events; no memory, no
 * stdio.  Hand it every event, from your own callback or as the whole one:
 *
 *     static lib3dsc_action on_event(void *user, const lib3dsc_event *ev) {
 *         return lib3dsc_summary_event((lib3dsc_summary *)user, ev);
 *     }
 *     lib3dsc_summary s;
 *     lib3dsc_summary_init(&s);
 *     lib3dsc_init(&p, NULL, on_event, &s);   ... feed, finish ...
 *
 * Counts are as the chunks state them (vertices: the counts of the
 * POINT_ARRAY chunks, ...), of the chunks the parser delivered: in lenient
 * mode what it dropped is not counted.  After an error the record holds
 * what came before it.
 * ====================================================================== */

typedef struct lib3dsc_summary {
    uint16_t root;              /* id of the root chunk (4D4D, C23D, 3DAA); 0: none */
    uint8_t has_version;        /* an M3D_VERSION (0002) came: version is set */
    uint8_t has_mesh_version;   /* a MESH_VERSION (3D3E) came */
    uint8_t has_frames;         /* a KFSEG (B008) came: frames is set */
    uint8_t has_bbox;           /* at least one vertex came: bbox is set */
    uint32_t version;           /* the last M3D_VERSION */
    uint32_t mesh_version;      /* the last MESH_VERSION */
    uint32_t frames[2];         /* the last KFSEG: start, end */
    float bbox[6];              /* over every vertex of every POINT_ARRAY: min xyz, max xyz */
    uint64_t objects;           /* NAMED_OBJECT (4000) chunks */
    uint64_t meshes;            /* N_TRI_OBJECT (4100) */
    uint64_t vertices;          /* sum of the POINT_ARRAY (4110) counts */
    uint64_t faces;             /* sum of the FACE_ARRAY (4120) counts */
    uint64_t texcoords;         /* sum of the TEX_VERTS (4140) counts */
    uint64_t materials;         /* MAT_ENTRY (AFFF) */
    uint64_t maps;              /* map and mask blocks (LIB3DSC_MAP_LIST) */
    uint64_t cameras;           /* N_CAMERA (4700) */
    uint64_t lights;            /* N_DIRECT_LIGHT (4600), spotlights included */
    uint64_t spotlights;        /* DL_SPOTLIGHT (4610) */
    uint64_t kf_nodes;          /* keyframer nodes (B001..B007) */
    uint64_t kf_keys;           /* sum of the key counts of the track chunks */
    uint64_t chunks;            /* every chunk begun, the root included */
    uint64_t unknown_chunks;    /* unknown ids, and known ones where they may not stand */
    uint64_t warnings;          /* WARNING events */
} lib3dsc_summary;

/* Set every count to 0 and every has_ flag to "not seen". */
LIB3DSC_API void lib3dsc_summary_init(lib3dsc_summary *s);

/* Add one event.  Returns LIB3DSC_SKIP at the BEGIN of a chunk the table
 * does not place there (unknown or misplaced: the summary needs none of
 * its bytes; continuing instead gives the same summary, more slowly),
 * else LIB3DSC_CONTINUE. */
LIB3DSC_API lib3dsc_action lib3dsc_summary_event(lib3dsc_summary *s, const lib3dsc_event *ev);

/* Memory for the records that keep some (the info record, the repair
 * survey), as realloc: ptr NULL allocates, size 0 frees ptr (the result is
 * then ignored); NULL on failure, ptr left intact.  The survey's memory
 * needs no alignment beyond uint32_t, the info record's that of size_t and
 * uint64_t (malloc's is enough for both). */
typedef void *(*lib3dsc_grow_fn)(void *ctx, void *ptr, size_t size);

/* ======================================================================
 * Info: the record `3dsc info` prints and Python's lib3dsc.info() returns
 *
 * The summary, plus what the keyframer draws at the segment start, its
 * current frame and the texts of the first warnings.  A caller-owned record
 * like the summary, but it keeps a few bytes per mesh and per keyframer node
 * (names and counts, never anything per vertex or face), which it asks of a
 * caller-given lib3dsc_grow_fn: the core has no
 * allocator of its own.
 *
 *     static lib3dsc_action on_event(void *user, const lib3dsc_event *ev) {
 *         return lib3dsc_info_event((lib3dsc_info *)user, ev);
 *     }
 *     lib3dsc_info in;
 *     lib3dsc_info_init(&in, my_realloc, NULL);
 *     lib3dsc_init(&p, NULL, on_event, &in);   ... feed, finish ...
 *     lib3dsc_info_end(&in);                    ... read in.drawn_*, ...
 *     lib3dsc_info_free(&in);
 *
 * Drawn: object nodes (B002, not $$$DUMMY) whose name is a mesh's (the
 * first mesh of that name) and that are not hidden at the segment start,
 * each counting its mesh's vertices and faces (instances count once per
 * node), plus every mesh no object node names, counted as stored.  A file
 * without keyframer nodes draws every mesh.  The scene layer's Placer
 * agrees.  Hidden at the segment start: the node's last hide track (B029)
 * has an odd number of keys at or before it (each key toggles; a key on
 * the frame of the one before it replaces it).  The segment start is
 * KFSEG's as known when the hide track arrives (KFSEG precedes the nodes
 * in files as 3D Studio writes them), else 0.  Morph tracks are not
 * followed: a node counts its own mesh.
 *
 * Current frame: KFCURTIME in frames.  3ds Max writes it in ticks (160 per
 * frame), seen as a multiple of 160 past the segment's end (the scene
 * layer's Keyframer::current_frame() reads it the same way).
 * ====================================================================== */

/* Warnings whose texts the record keeps, the first ones. */
#define LIB3DSC_INFO_WARNINGS 100

typedef struct lib3dsc_info_mesh_ {
    size_t name_;               /* offset in text_ */
    uint64_t vertices_, faces_;
} lib3dsc_info_mesh_;

typedef struct lib3dsc_info_node_ {
    size_t name_;               /* offset in text_; (size_t)-1 none yet */
    uint8_t draws_;             /* an object node, not $$$DUMMY */
    uint8_t hidden_;            /* at the segment start */
} lib3dsc_info_node_;

typedef struct lib3dsc_info {
    lib3dsc_summary summary;
    /* set by lib3dsc_info_end */
    uint8_t drawn_known;        /* 0: out of memory, the drawn counts are unknown (0) */
    uint8_t has_current_frame;  /* a KFCURTIME came: the current_frame fields are set */
    uint8_t current_frame_in_ticks; /* current_frame_raw was read as ticks */
    uint64_t drawn_nodes, drawn_vertices, drawn_faces;
    double current_frame;       /* in frames */
    uint32_t current_frame_raw; /* as stored */
    /* texts kept, up to LIB3DSC_INFO_WARNINGS (fewer when out of memory) */
    size_t warnings_kept;
    /* --- private bits follow --- */
    lib3dsc_grow_fn grow_;
    void *ctx_;
    uint8_t failed_;            /* out of memory */
    char *text_;                /* names and warning texts, each NUL-ended */
    size_t text_used_, text_room_;
    lib3dsc_info_mesh_ *meshes_;
    size_t mesh_count_, mesh_room_;
    lib3dsc_info_node_ *nodes_;
    size_t node_count_, node_room_;
    size_t warning_at_[LIB3DSC_INFO_WARNINGS]; /* offsets in text_ */
    char object_[LIB3DSC_SCRATCH_SIZE];        /* the last NAMED_OBJECT's name */
    uint8_t in_node_, in_hide_, have_last_frame_, has_segment_;
    uint32_t segment_start_, segment_end_, last_frame_;
    unsigned long toggles_;
} lib3dsc_info;

/* Prepare in; grow (called with ctx) gives it memory.  grow may be NULL:
 * then the drawn counts are unknown and no texts are kept (the summary and
 * the current frame need no memory). */
LIB3DSC_API void lib3dsc_info_init(lib3dsc_info *in, lib3dsc_grow_fn grow, void *ctx);

/* Add one event (it goes to the summary too).  Returns what
 * lib3dsc_summary_event returns. */
LIB3DSC_API lib3dsc_action lib3dsc_info_event(lib3dsc_info *in, const lib3dsc_event *ev);

/* After the parse (finished or failed): set the drawn counts and the
 * current frame.  Counting needs memory once more (an index per mesh);
 * without it drawn_known is 0. */
LIB3DSC_API void lib3dsc_info_end(lib3dsc_info *in);

/* The text of kept warning i (< warnings_kept), as lib3dsc_format_error
 * writes it; valid until lib3dsc_info_free. */
LIB3DSC_API const char *lib3dsc_info_warning(const lib3dsc_info *in, size_t i);

/* The short name of a root chunk id: "3ds" (4D4D), "prj" (C23D), "mli"
 * (3DAA); NULL for any other id. */
LIB3DSC_API const char *lib3dsc_root_name(uint16_t id);

/* Give back the record's memory; in is then as after init. */
LIB3DSC_API void lib3dsc_info_free(lib3dsc_info *in);

/* ======================================================================
 * Repair: copy a file the lenient parser accepts so that the strict one does
 *
 * Two passes over the same input, each a whole parse (lenient, or strict
 * to refuse damaged files), each with its own call:
 *
 *   survey   lib3dsc_survey_event for every event, then lib3dsc_survey_end:
 *            records what cannot be trusted.  Needs memory in proportion
 *            to the damage (none for a well-formed file, except for a
 *            face array before its mesh's point array), which it asks of
 *            a caller-given realloc-like callback.
 *   write    lib3dsc_repair_event for every event: hands the events to a
 *            writer, minus what the survey found.
 *
 * The write pass drops
 *   - a known chunk whose fields or elements did not all arrive, or that
 *     stands where it may not (with its sub-chunks);
 *   - bytes after a chunk's data (LIB3DSC_RAW_EXCESS);
 *   - faces with an index not below the mesh's vertex count (wherever the
 *     point array stands), renumbering the face-material lists and
 *     smoothing groups to match;
 *   - every face array of a mesh without a (whole) point array, with its
 *     lists;
 *   - a point array after the first of its mesh whose count is below what
 *     the faces kept so far use (the mesh keeps the count they were kept by);
 *   - face-material entries not below the face count;
 * and trims or zero-pads smoothing groups to the face count.  A smoothing
 * list or face-material lists beside their face array (the exporter
 * dialect, LIB3DSC_E_PARENT) are moved into it, after its own sub-chunks,
 * in the order they came (a smoothing list only when the face array has
 * none of its own).  It writes
 * the non-standard DOUBLE_PERCENTAGE (0x0032) as FLOAT_PERCENTAGE (0x0031).
 * A survey without warnings repairs nothing: the write pass is then a
 * plain copy (0032 aside), byte-identical to the input.
 *
 * Lengths.  The write pass states each chunk's length as the input has it
 * (so the output may be a pipe) unless lib3dsc_repair_patches says it
 * patches them: then the writer needs a seek callback.
 * ====================================================================== */

typedef struct lib3dsc_face_fix_ {
    uint32_t offset;            /* of the FACE_ARRAY chunk */
    uint32_t faces;             /* as stored */
    uint32_t kept;
    uint32_t seen;              /* faces numbered so far */
    uint32_t pending;           /* the faces came before the mesh's vertex
                                 * count: renumber holds each face's largest
                                 * index until that count is known */
    uint32_t *renumber;         /* per face: its new index, or ~0 if dropped */
} lib3dsc_face_fix_;

typedef struct lib3dsc_list_fix_ {
    uint32_t offset;            /* of the MSH_MAT_GROUP chunk */
    uint32_t count;             /* entries kept */
} lib3dsc_list_fix_;

/* A face list held by the survey: a smoothing or face-material list
 * beside its face array (the exporter dialect), to be written inside that
 * face array; or a face-material list inside a face array whose faces came
 * before the vertex count, whose kept entries are counted once it is known. */
typedef struct lib3dsc_move_fix_ {
    uint32_t face_array;        /* offset of the FACE_ARRAY it belongs in */
    uint32_t list;              /* offset of the list chunk */
    uint32_t id;                /* SMOOTH_GROUP or MSH_MAT_GROUP */
    uint32_t moved;             /* beside its face array: written into it */
    uint32_t count, filled;     /* elements stated, elements read */
    uint32_t *values;           /* masks; or face numbers, as uint16_t */
    char *name;                 /* of a moved face-material list */
} lib3dsc_move_fix_;

/* Caller-owned.  The counts are valid after lib3dsc_survey_end; the
 * members after them are private. */
typedef struct lib3dsc_survey {
    uint64_t warnings;          /* warnings seen; non-zero: the file is repaired */
    uint64_t doubles;           /* DOUBLE_PERCENTAGE chunks, written as 0031 */
    uint64_t dropped_chunks;    /* chunks dropped (with their sub-chunks) */
    uint64_t dropped_faces;
    uint64_t shortened_lists;   /* face-material lists that lose entries */
    uint64_t moved_lists;       /* smoothing and face-material lists beside
                                 * their face array (exporter dialect),
                                 * moved into it */
    /* --- private bits follow --- */
    lib3dsc_grow_fn grow_;
    void *ctx_;
    int32_t status_;            /* sticky once negative */
    uint32_t faces_;            /* of the open face array, as stored */
    uint32_t mesh_vertices_;    /* of the open mesh; ~0 unknown */
    uint32_t faces_bound_;      /* largest index + 1 of the open mesh's kept
                                 * faces (settled ones) */
    uint32_t current_;          /* fix of the open face array + 1; 0 none */
    uint32_t face_array_;       /* offset + 1 of the open mesh's face array; 0 none */
    uint32_t smoothed_;         /* the open mesh's face array has its own 4150 */
    uint32_t moving_;           /* held list being read + 1; 0 none */
    uint32_t mesh_fixes_;       /* first fix of the open mesh */
    uint32_t *drops_;           /* offsets of the chunks to drop (sorted by survey_end) */
    size_t ndrops_, capdrops_;
    lib3dsc_face_fix_ *fixes_;
    size_t nfixes_, capfixes_;
    lib3dsc_list_fix_ *lists_;
    size_t nlists_, caplists_;
    lib3dsc_move_fix_ *moves_;
    size_t nmoves_, capmoves_;
    struct {
        uint32_t got_value;
        uint32_t elements, total;
    } open_[LIB3DSC_MAX_DEPTH + 1];
} lib3dsc_survey;

/* Prepare s; grow (called with ctx) gives it memory.  grow may be NULL (no
 * memory: a file that needs some fails with LIB3DSC_E_MEMORY).  Returns
 * LIB3DSC_OK or LIB3DSC_E_ARG. */
LIB3DSC_API lib3dsc_status lib3dsc_survey_init(lib3dsc_survey *s, lib3dsc_grow_fn grow,
                                               void *ctx);

/* Survey one event.  Returns LIB3DSC_CONTINUE, or LIB3DSC_STOP when the
 * allocator refused (lib3dsc_survey_end then says LIB3DSC_E_MEMORY). */
LIB3DSC_API lib3dsc_action lib3dsc_survey_event(lib3dsc_survey *s, const lib3dsc_event *ev);

/* After a survey pass that parsed without error: sort what was found and
 * set the counts.  Returns LIB3DSC_OK or LIB3DSC_E_MEMORY. */
LIB3DSC_API lib3dsc_status lib3dsc_survey_end(lib3dsc_survey *s);

/* Give the survey's memory back through its callback; s may be surveyed
 * again after lib3dsc_survey_init. */
LIB3DSC_API void lib3dsc_survey_free(lib3dsc_survey *s);

/* Flag for lib3dsc_repair_init: patch every length, even of a file that
 * needs no repair (`3dsc copy --patch`). */
#define LIB3DSC_REPAIR_PATCH 0x1u

/* Whether the write pass after survey s, with flags, patches lengths (and
 * so needs a writer with a seek callback): when the survey saw warnings or
 * DOUBLE_PERCENTAGE chunks, or with LIB3DSC_REPAIR_PATCH. */
LIB3DSC_API int lib3dsc_repair_patches(const lib3dsc_survey *s, unsigned flags);

/* Words of the write pass's filter buffer. */
#define LIB3DSC_REPAIR_BUFFER 1024

/* The write pass.  Caller-owned; members private. */
typedef struct lib3dsc_repairer {
    lib3dsc_writer *writer_;
    const lib3dsc_survey *survey_;
    uint32_t repair_;           /* the survey saw warnings */
    uint32_t patch_;
    uint32_t skip_depth_;       /* inside a dropped chunk when non-zero */
    uint32_t faces_kept_;       /* of the open face array */
    uint32_t written_;          /* elements of the open array written */
    const lib3dsc_face_fix_ *fix_;  /* of the open face array, or NULL */
    union {
        uint16_t u16[LIB3DSC_REPAIR_BUFFER];
        uint32_t u32[LIB3DSC_REPAIR_BUFFER / 2];
    } buf_;
} lib3dsc_repairer;

/* Prepare the write pass of survey s (ended, and kept unchanged while r
 * lives) into writer w (initialised, with a seek callback if
 * lib3dsc_repair_patches says so).  Returns LIB3DSC_OK or LIB3DSC_E_ARG. */
LIB3DSC_API lib3dsc_status lib3dsc_repair_init(lib3dsc_repairer *r, lib3dsc_writer *w,
                                               const lib3dsc_survey *s, unsigned flags);

/* Write one event of the second parse, repaired.  Returns LIB3DSC_CONTINUE
 * (the events of a dropped chunk are taken and ignored, so the parse goes
 * as the survey's did), or LIB3DSC_STOP when the writer failed
 * (lib3dsc_writer_error says why). */
LIB3DSC_API lib3dsc_action lib3dsc_repair_event(lib3dsc_repairer *r, const lib3dsc_event *ev);

#ifdef __cplusplus
}
#endif

#endif /* LIB3DSC_H */
