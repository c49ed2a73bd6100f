/* SPDX-License-Identifier: BSD-3-Clause */
/* Declarations shared by the core's own files; not installed. */
#ifndef LIB3DSC_INTERNAL_H
#define LIB3DSC_INTERNAL_H

#define LIB3DSC_BUILDING 1
#include "lib3dsc/lib3dsc.h"

#define LIB3DSC_NO_INFO 0xFFFFu

/* Message texts; "" without names (config.h), so none is stored. */
#ifdef LIB3DSC_NO_NAMES
#define LIB3DSC__MSG(text) ""
#else
#define LIB3DSC__MSG(text) text
#endif

/* The geometry profile (config.h) keeps the chunks, parent sets and
 * layouts whose probe below is defined: LIB3DSC__KEPT(kind, NAME) is 1 for
 * those, else 0, and LIB3DSC__IF_KEPT(kind, NAME, m)(args) is m(args) or
 * nothing.  (A defined probe expands to two items, which moves 1 into the
 * second place.) */
#ifdef LIB3DSC_PROFILE_GEOMETRY
#define LIB3DSC__GEO_CHUNK_M3DMAGIC ~, 1
#define LIB3DSC__GEO_CHUNK_CMAGIC ~, 1
#define LIB3DSC__GEO_CHUNK_MLIBMAGIC ~, 1
#define LIB3DSC__GEO_CHUNK_MDATA ~, 1
#define LIB3DSC__GEO_CHUNK_NAMED_OBJECT ~, 1
#define LIB3DSC__GEO_CHUNK_N_TRI_OBJECT ~, 1
#define LIB3DSC__GEO_CHUNK_POINT_ARRAY ~, 1
#define LIB3DSC__GEO_CHUNK_TEX_VERTS ~, 1
#define LIB3DSC__GEO_CHUNK_MESH_MATRIX ~, 1
#define LIB3DSC__GEO_CHUNK_FACE_ARRAY ~, 1
#define LIB3DSC__GEO_CHUNK_MSH_MAT_GROUP ~, 1
#define LIB3DSC__GEO_CHUNK_SMOOTH_GROUP ~, 1
/* the parent sets of those chunks */
#define LIB3DSC__GEO_SET_ROOT ~, 1
#define LIB3DSC__GEO_SET_MAIN_PRJ ~, 1
#define LIB3DSC__GEO_SET_MDATA ~, 1
#define LIB3DSC__GEO_SET_OBJECT ~, 1
#define LIB3DSC__GEO_SET_MESH ~, 1
#define LIB3DSC__GEO_SET_FACES ~, 1
/* their layouts, and OPAQUE (what an unknown chunk is read as) */
#define LIB3DSC__GEO_LAYOUT_CONTAINER ~, 1
#define LIB3DSC__GEO_LAYOUT_OPAQUE ~, 1
#define LIB3DSC__GEO_LAYOUT_NAMED ~, 1
#define LIB3DSC__GEO_LAYOUT_MATRIX ~, 1
#define LIB3DSC__GEO_LAYOUT_POINT_ARRAY ~, 1
#define LIB3DSC__GEO_LAYOUT_FACE_ARRAY ~, 1
#define LIB3DSC__GEO_LAYOUT_MAT_GROUP ~, 1
#define LIB3DSC__GEO_LAYOUT_TEX_VERTS ~, 1
#define LIB3DSC__GEO_LAYOUT_SMOOTH_GROUP ~, 1
#define LIB3DSC__SECOND(a, b, ...) b
#define LIB3DSC__PROBE(x) LIB3DSC__SECOND(x, 0, ~)
#define LIB3DSC__KEPT(kind, name) LIB3DSC__PROBE(LIB3DSC__GEO_##kind##_##name)
/* no track layout: the key decoder is left out */
#define LIB3DSC__TRACKS 0
#else
#define LIB3DSC__KEPT(kind, name) 1
#define LIB3DSC__TRACKS 1
#endif
#define LIB3DSC__CAT_(a, b) a##b
#define LIB3DSC__CAT(a, b) LIB3DSC__CAT_(a, b)
#define LIB3DSC__DROP(...)
#define LIB3DSC__WHEN_0(m) LIB3DSC__DROP
#define LIB3DSC__WHEN_1(m) m
#define LIB3DSC__IF_KEPT(kind, name, m) LIB3DSC__CAT(LIB3DSC__WHEN_, LIB3DSC__KEPT(kind, name))(m)

/* -ffreestanding turns memcpy into a real call; the builtin keeps the
 * 4-byte float copies inline. */
#if defined(__GNUC__) || defined(__clang__)
#define LIB3DSC_MEMCPY(d, s, n) __builtin_memcpy((d), (s), (n))
#else
#include <string.h>
#define LIB3DSC_MEMCPY(d, s, n) memcpy((d), (s), (n))
#endif

/* Array kinds of the array layouts. */
enum lib3dsc__array_kind {
    LIB3DSC__A_NONE = 0, LIB3DSC__A_POINT, LIB3DSC__A_UV, LIB3DSC__A_FACE,
    LIB3DSC__A_U16, LIB3DSC__A_U32, LIB3DSC__A_KEY, LIB3DSC__A_COUNT_
};

#define LIB3DSC__MAX_FIELDS 22

typedef struct lib3dsc__layout {
    const char *fields;  /* field letters, see layout.c */
    const uint8_t *offsets; /* of each field in lib3dsc_value */
    uint8_t array;       /* enum lib3dsc__array_kind */
    uint8_t children;    /* sub-chunks follow the data */
    uint8_t value;       /* a VALUE event is emitted */
} lib3dsc__layout;

/* Rows of the layouts the profile leaves out (no chunk it knows has them)
 * are all zero. */
extern const lib3dsc__layout lib3dsc__layouts[LIB3DSC_LAYOUT_COUNT_];
/* bytes per array element in the file (0: keys, variable) */
extern const uint8_t lib3dsc__elem_file_size[LIB3DSC__A_COUNT_];
unsigned lib3dsc__field_size(char f);
/* floats per key of a track, after the spline data */
unsigned lib3dsc__track_values(uint16_t id);
/* bytes of a track key in the file: frame, flags, the spline floats the
 * flags select and the values (a morph key's name follows them) */
uint32_t lib3dsc__key_file_size(uint16_t track_id, unsigned spline_flags);

uint16_t lib3dsc__lookup_index(uint16_t id);
const lib3dsc_chunk_info *lib3dsc__info_at(uint16_t index);
int lib3dsc__parent_ok(unsigned set, uint16_t parent);
/* A misplaced 4150 or 4130 that is its mesh's own list (the exporter
 * dialect, table.c): the reader decodes it, the writer takes it typed. */
int lib3dsc__beside_faces(uint16_t id, uint16_t parent_id, uint32_t mesh_faces, uint32_t length);
/* Records a writer error (sticky) and returns code. */
lib3dsc_status lib3dsc__writer_fail(lib3dsc_writer *w, lib3dsc_status code, const char *msg, uint32_t detail);
/* Records LIB3DSC_E_IO as the parser's sticky error. */
void lib3dsc__fail_io(lib3dsc_parser *p);

#endif
