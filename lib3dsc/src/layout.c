/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The payload layouts, shared by the reader and the writer: the stored
 * fields of each layout, and where each field lands in lib3dsc_value.
 * The reader decodes and the writer encodes by walking the same entry, so
 * the two cannot disagree about a chunk.
 */
#include "internal.h"

#include <stddef.h>

#define OFF(member) ((uint8_t)offsetof(lib3dsc_value, member))

/* Field letters: b u8, w u16, c u16 count (a u32 in the value), d u32,
 * f float, D double, z NUL-terminated string, n char[11].
 *
 * Each layout's fields are one list, F(letter, member) per field in file
 * order; ROW makes both the letter string and the offsets from it, so the
 * two cannot disagree; ROW also checks each letter against its member's
 * type.  test_layout checks the offsets against the members. */
#define LETTER_(letter, member) #letter
#define OFFSET_(letter, member) OFF(member),
#define ROW(fields, array, children, value) \
    { fields(LETTER_), (const uint8_t[]){ fields(OFFSET_) }, LIB3DSC__A_##array, children, SIZES_OK_(fields, value) }
#define ROW_NO_FIELDS(array, children, value) { "", NULL, LIB3DSC__A_##array, children, value }

/* x, once every letter of the list is checked to decode to the size of its
 * member's C type: a wrong letter makes a negative array size, which does
 * not compile. */
#define SIZES_OK_(fields, x) ((uint8_t)((x) + 0u * sizeof(char[(1 fields(SIZE_OK_)) ? 1 : -1])))
#define SIZE_OK_(letter, member) &&sizeof(((lib3dsc_value *)0)->member) == VSIZE_##letter
#define VSIZE_b 1u
#define VSIZE_w 2u
#define VSIZE_c 4u
#define VSIZE_d 4u
#define VSIZE_f 4u
#define VSIZE_D 8u
#define VSIZE_z sizeof(const char *)
#define VSIZE_n 12u

#define U8_(F) F(b, u8)
#define U16_(F) F(w, u16)
#define U32_(F) F(d, u32)
#define FLOAT_(F) F(f, f32)
#define DOUBLE_(F) F(D, f64)
#define STR_(F) F(z, str)
#define COLOR_F_(F) F(f, color_f[0]) F(f, color_f[1]) F(f, color_f[2])
#define COLOR_24_(F) F(b, color_24[0]) F(b, color_24[1]) F(b, color_24[2])
#define VECTOR_(F) F(f, vec[0]) F(f, vec[1]) F(f, vec[2])
#define RANGE_(F) F(f, range[0]) F(f, range[1])
#define BOX_(F) F(f, box[0]) F(f, box[1]) F(f, box[2]) F(f, box[3]) F(f, box[4]) F(f, box[5])
#define MATRIX_(F) \
    F(f, matrix[0]) F(f, matrix[1]) F(f, matrix[2]) F(f, matrix[3]) F(f, matrix[4]) F(f, matrix[5]) \
    F(f, matrix[6]) F(f, matrix[7]) F(f, matrix[8]) F(f, matrix[9]) F(f, matrix[10]) F(f, matrix[11])
#define GRADIENT_(F) F(f, gradient)
#define FOG_(F) F(f, fog.near_plane) F(f, fog.near_density) F(f, fog.far_plane) F(f, fog.far_density)
#define DCUE_(F) F(f, dcue.near_plane) F(f, dcue.near_dim) F(f, dcue.far_plane) F(f, dcue.far_dim)
#define LAYER_FOG_(F) F(f, layer_fog.near_y) F(f, layer_fog.far_y) F(f, layer_fog.density) F(d, layer_fog.flags)
#define LIGHT_(F) F(f, light.pos[0]) F(f, light.pos[1]) F(f, light.pos[2])
#define SPOTLIGHT_(F) \
    F(f, spot.target[0]) F(f, spot.target[1]) F(f, spot.target[2]) F(f, spot.hotspot) F(f, spot.falloff)
#define CAMERA_(F) \
    F(f, camera.pos[0]) F(f, camera.pos[1]) F(f, camera.pos[2]) F(f, camera.target[0]) \
    F(f, camera.target[1]) F(f, camera.target[2]) F(f, camera.roll) F(f, camera.lens)
#define LOCAL_SHADOW_(F) F(f, shadow.bias) F(f, shadow.filter) F(w, shadow.size)
#define VIEW_LAYOUT_(F) \
    F(w, view_layout[0]) F(w, view_layout[1]) F(w, view_layout[2]) F(w, view_layout[3]) \
    F(w, view_layout[4]) F(w, view_layout[5]) F(w, view_layout[6])
#define VIEW_SIZE_(F) F(w, view_size.x) F(w, view_size.y) F(w, view_size.w) F(w, view_size.h)
#define VIEW_DATA_(F) \
    F(w, view_data.flags) F(w, view_data.axis_lock) F(w, view_data.x) F(w, view_data.y) \
    F(w, view_data.w) F(w, view_data.h) F(w, view_data.type) F(f, view_data.zoom) \
    F(f, view_data.center[0]) F(f, view_data.center[1]) F(f, view_data.center[2]) \
    F(f, view_data.horiz_angle) F(f, view_data.vert_angle) F(n, view_data.camera)
#define VIEW_STD_(F) F(f, view_std.target[0]) F(f, view_std.target[1]) F(f, view_std.target[2]) F(f, view_std.width)
#define VIEW_USER_(F) \
    F(f, view_user.target[0]) F(f, view_user.target[1]) F(f, view_user.target[2]) F(f, view_user.width) \
    F(f, view_user.horiz_angle) F(f, view_user.vert_angle) F(f, view_user.roll_angle)
#define TEXINFO_(F) \
    F(w, texinfo.map_type) F(f, texinfo.tile[0]) F(f, texinfo.tile[1]) F(f, texinfo.pos[0]) \
    F(f, texinfo.pos[1]) F(f, texinfo.pos[2]) F(f, texinfo.scale) F(f, texinfo.matrix[0]) \
    F(f, texinfo.matrix[1]) F(f, texinfo.matrix[2]) F(f, texinfo.matrix[3]) F(f, texinfo.matrix[4]) \
    F(f, texinfo.matrix[5]) F(f, texinfo.matrix[6]) F(f, texinfo.matrix[7]) F(f, texinfo.matrix[8]) \
    F(f, texinfo.matrix[9]) F(f, texinfo.matrix[10]) F(f, texinfo.matrix[11]) \
    F(f, texinfo.planar_size[0]) F(f, texinfo.planar_size[1]) F(f, texinfo.cylinder_height)
#define BOXMAP_(F) F(z, boxmap[0]) F(z, boxmap[1]) F(z, boxmap[2]) F(z, boxmap[3]) F(z, boxmap[4]) F(z, boxmap[5])
#define ACUBIC_(F) \
    F(b, acubic.shade) F(b, acubic.antialias) F(w, acubic.flags) F(d, acubic.size) F(d, acubic.frame_step)
#define KFHDR_(F) F(w, kfhdr.revision) F(z, kfhdr.name) F(d, kfhdr.anim_length)
#define KFSEG_(F) F(d, kfseg.start) F(d, kfseg.end)
#define NODE_HDR_(F) F(z, node_hdr.name) F(w, node_hdr.flags1) F(w, node_hdr.flags2) F(w, node_hdr.parent)
#define COUNT_(F) F(c, count)
#define MAT_GROUP_(F) F(z, mat_group.name) F(c, mat_group.count)
#define TRACK_(F) F(w, track.flags) F(d, track.unknown[0]) F(d, track.unknown[1]) F(d, track.count)

/* a row of the layouts the profile keeps (internal.h) */
#define L_ROW(name, ...) [LIB3DSC_LAYOUT_##name] = ROW(__VA_ARGS__),
#define L_ROW_NO_FIELDS(name, ...) [LIB3DSC_LAYOUT_##name] = ROW_NO_FIELDS(__VA_ARGS__),
const lib3dsc__layout lib3dsc__layouts[LIB3DSC_LAYOUT_COUNT_] = {
    LIB3DSC__IF_KEPT(LAYOUT, CONTAINER, L_ROW_NO_FIELDS)(CONTAINER, NONE, 1, 0)
    LIB3DSC__IF_KEPT(LAYOUT, FLAG, L_ROW_NO_FIELDS)(FLAG, NONE, 0, 0)
    LIB3DSC__IF_KEPT(LAYOUT, OPAQUE, L_ROW_NO_FIELDS)(OPAQUE, NONE, 0, 0)
    LIB3DSC__IF_KEPT(LAYOUT, U8, L_ROW)(U8, U8_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, U16, L_ROW)(U16, U16_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, U32, L_ROW)(U32, U32_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, FLOAT, L_ROW)(FLOAT, FLOAT_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, DOUBLE, L_ROW)(DOUBLE, DOUBLE_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, STRZ, L_ROW)(STRZ, STR_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, NAMED, L_ROW)(NAMED, STR_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, COLOR_F, L_ROW)(COLOR_F, COLOR_F_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, COLOR_24, L_ROW)(COLOR_24, COLOR_24_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, VECTOR, L_ROW)(VECTOR, VECTOR_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, RANGE, L_ROW)(RANGE, RANGE_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, BOX, L_ROW)(BOX, BOX_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, MATRIX, L_ROW)(MATRIX, MATRIX_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, GRADIENT, L_ROW)(GRADIENT, GRADIENT_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, FOG, L_ROW)(FOG, FOG_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, DCUE, L_ROW)(DCUE, DCUE_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, LAYER_FOG, L_ROW)(LAYER_FOG, LAYER_FOG_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, LIGHT, L_ROW)(LIGHT, LIGHT_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, SPOTLIGHT, L_ROW)(SPOTLIGHT, SPOTLIGHT_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, CAMERA, L_ROW)(CAMERA, CAMERA_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, LOCAL_SHADOW, L_ROW)(LOCAL_SHADOW, LOCAL_SHADOW_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, VIEW_LAYOUT, L_ROW)(VIEW_LAYOUT, VIEW_LAYOUT_, NONE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, VIEW_SIZE, L_ROW)(VIEW_SIZE, VIEW_SIZE_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, VIEW_DATA, L_ROW)(VIEW_DATA, VIEW_DATA_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, VIEW_STD, L_ROW)(VIEW_STD, VIEW_STD_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, VIEW_USER, L_ROW)(VIEW_USER, VIEW_USER_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, TEXINFO, L_ROW)(TEXINFO, TEXINFO_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, BOXMAP, L_ROW)(BOXMAP, BOXMAP_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, ACUBIC, L_ROW)(ACUBIC, ACUBIC_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, KFHDR, L_ROW)(KFHDR, KFHDR_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, KFSEG, L_ROW)(KFSEG, KFSEG_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, NODE_HDR, L_ROW)(NODE_HDR, NODE_HDR_, NONE, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, POINT_ARRAY, L_ROW)(POINT_ARRAY, COUNT_, POINT, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, POINT_FLAGS, L_ROW)(POINT_FLAGS, COUNT_, U16, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, FACE_ARRAY, L_ROW)(FACE_ARRAY, COUNT_, FACE, 1, 1)
    LIB3DSC__IF_KEPT(LAYOUT, MAT_GROUP, L_ROW)(MAT_GROUP, MAT_GROUP_, U16, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, TEX_VERTS, L_ROW)(TEX_VERTS, COUNT_, UV, 0, 1)
    LIB3DSC__IF_KEPT(LAYOUT, SMOOTH_GROUP, L_ROW_NO_FIELDS)(SMOOTH_GROUP, U32, 0, 1) /* no count stored */
    LIB3DSC__IF_KEPT(LAYOUT, TRACK, L_ROW)(TRACK, TRACK_, KEY, 0, 1)
};

const uint8_t lib3dsc__elem_file_size[LIB3DSC__A_COUNT_] = { 0, 12, 8, 8, 2, 4, 0 };

unsigned lib3dsc__field_size(char f)
{
    switch (f) {
    case 'b': return 1;
    case 'w': case 'c': return 2;
    case 'd': case 'f': return 4;
    case 'D': return 8;
    case 'n': return 11;
    default: return 0; /* z: variable */
    }
}

unsigned lib3dsc__track_values(uint16_t id)
{
    switch (id) {
    case LIB3DSC_CHUNK_POS_TRACK_TAG: case LIB3DSC_CHUNK_SCL_TRACK_TAG:
    case LIB3DSC_CHUNK_COL_TRACK_TAG: return 3;
    case LIB3DSC_CHUNK_ROT_TRACK_TAG: return 4;
    case LIB3DSC_CHUNK_MORPH_TRACK_TAG: case LIB3DSC_CHUNK_HIDE_TRACK_TAG: return 0;
    default: return 1;
    }
}

uint32_t lib3dsc__key_file_size(uint16_t track_id, unsigned spline_flags)
{
    unsigned spline = 0, i;
    for (i = 0; i < 5; i++) /* tension, continuity, bias, ease to, ease from */
        spline += (spline_flags >> i) & 1u;
    return 6u + 4u * (spline + lib3dsc__track_values(track_id));
}
