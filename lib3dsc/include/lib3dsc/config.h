/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Build-time configuration of the core: what the decoder decodes.
 *
 * Two options, both off by default (the "full" profile with names, what the
 * desktop tools and every adapter build).  Define them the same way for the
 * library and for everything that includes lib3dsc.h: with CMake,
 *
 *     -DLIB3DSC_PROFILE=geometry   defines LIB3DSC_PROFILE_GEOMETRY
 *     -DLIB3DSC_NAMES=OFF          defines LIB3DSC_NO_NAMES
 *
 * puts them on lib3dsc::core for its users too; other build systems pass
 * -D flags, or name a header of their own in LIB3DSC_USER_CONFIG
 * (-DLIB3DSC_USER_CONFIG='"my_lib3dsc_config.h"'), read here first.  No
 * public type changes with them, so the parser state has one size.
 *
 * LIB3DSC_PROFILE_GEOMETRY
 *     The chunk table holds the roots (4D4D, C23D, 3DAA), MDATA (3D3D),
 *     NAMED_OBJECT (4000), N_TRI_OBJECT (4100) and a mesh's POINT_ARRAY,
 *     TEX_VERTS, MESH_MATRIX, FACE_ARRAY, MSH_MAT_GROUP and SMOOTH_GROUP:
 *     LIB3DSC_GEOMETRY_LIST below.  Those give the events of the full
 *     profile.  Every other chunk is unknown to the library (info NULL):
 *     BEGIN, its payload as LIB3DSC_RAW_UNKNOWN pieces, END; a callback can
 *     skip it like any chunk.  Materials, lights, cameras, viewports and the
 *     keyframer are so passed through raw, with no warning about their
 *     contents.  The writer knows the same chunks (it writes any other as
 *     raw bytes), and so do lib3dsc_chunk_lookup, lib3dsc_chunk_table and
 *     lib3dsc_chunk_allowed_in.
 *
 * LIB3DSC_NO_NAMES
 *     Leaves out the chunk names and the parser's message texts (codes,
 *     offsets, details and paths stay; the writer, not part of a decoding
 *     firmware, keeps its messages):
 *       lib3dsc_chunk_name(id)  the id in hex, "4D4D" (of a known chunk;
 *                               "UNKNOWN" for any other id); info->name too
 *       lib3dsc_map_kind(id)    "" for a map or mask block, NULL otherwise
 *       lib3dsc_strerror(code)  ""
 *       lib3dsc_error.message   ""
 *       lib3dsc_format_error    "offset 190864 (0x2E990): 4D4D/0001: error -6":
 *                               the offset, the chunk path as ids, the code
 */
#ifndef LIB3DSC_CONFIG_H
#define LIB3DSC_CONFIG_H

#ifdef LIB3DSC_USER_CONFIG
#include LIB3DSC_USER_CONFIG
#endif

/* The options as bits: LIB3DSC_CONFIG is what this header was read with,
 * lib3dsc_config() (lib3dsc.h) what the library was built with; the two
 * should be equal. */
typedef enum lib3dsc_config_bit {
    LIB3DSC_CONFIG_GEOMETRY = 0x1, /* LIB3DSC_PROFILE_GEOMETRY */
    LIB3DSC_CONFIG_NO_NAMES = 0x2  /* LIB3DSC_NO_NAMES */
} lib3dsc_config_bit;

#ifdef LIB3DSC_PROFILE_GEOMETRY
#define LIB3DSC_CONFIG_GEOMETRY_BIT_ 0x1u
#else
#define LIB3DSC_CONFIG_GEOMETRY_BIT_ 0u
#endif
#ifdef LIB3DSC_NO_NAMES
#define LIB3DSC_CONFIG_NO_NAMES_BIT_ 0x2u
#else
#define LIB3DSC_CONFIG_NO_NAMES_BIT_ 0u
#endif
#define LIB3DSC_CONFIG (LIB3DSC_CONFIG_GEOMETRY_BIT_ | LIB3DSC_CONFIG_NO_NAMES_BIT_)

/* The chunks the geometry profile knows, as LIB3DSC_CHUNK_LIST names them. */
#define LIB3DSC_GEOMETRY_LIST(X) \
    X(M3DMAGIC) X(CMAGIC) X(MLIBMAGIC) X(MDATA) X(NAMED_OBJECT) X(N_TRI_OBJECT) \
    X(POINT_ARRAY) X(TEX_VERTS) X(MESH_MATRIX) X(FACE_ARRAY) X(MSH_MAT_GROUP) X(SMOOTH_GROUP)

#endif /* LIB3DSC_CONFIG_H */
