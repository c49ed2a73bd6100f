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
 * f float, D double, z NUL-terminated string, n char[11]. */
const lib3dsc__layout lib3dsc__layouts[LIB3DSC_LAYOUT_COUNT_] = {
    /* CONTAINER */ { "", LIB3DSC__A_NONE, 1, 0, { 0 } },
    /* FLAG */ { "", LIB3DSC__A_NONE, 0, 0, { 0 } },
    /* OPAQUE */ { "", LIB3DSC__A_NONE, 0, 0, { 0 } },
    /* U8 */ { "b", LIB3DSC__A_NONE, 0, 1, { OFF(u8) } },
    /* U16 */ { "w", LIB3DSC__A_NONE, 0, 1, { OFF(u16) } },
    /* U32 */ { "d", LIB3DSC__A_NONE, 0, 1, { OFF(u32) } },
    /* FLOAT */ { "f", LIB3DSC__A_NONE, 0, 1, { OFF(f32) } },
    /* DOUBLE */ { "D", LIB3DSC__A_NONE, 0, 1, { OFF(f64) } },
    /* STRZ */ { "z", LIB3DSC__A_NONE, 0, 1, { OFF(str) } },
    /* NAMED */ { "z", LIB3DSC__A_NONE, 1, 1, { OFF(str) } },
    /* COLOR_F */ { "fff", LIB3DSC__A_NONE, 0, 1, { OFF(color_f[0]), OFF(color_f[1]), OFF(color_f[2]) } },
    /* COLOR_24 */ { "bbb", LIB3DSC__A_NONE, 0, 1, { OFF(color_24[0]), OFF(color_24[1]), OFF(color_24[2]) } },
    /* VECTOR */ { "fff", LIB3DSC__A_NONE, 0, 1, { OFF(vec[0]), OFF(vec[1]), OFF(vec[2]) } },
    /* RANGE */ { "ff", LIB3DSC__A_NONE, 0, 1, { OFF(range[0]), OFF(range[1]) } },
    /* BOX */ { "ffffff", LIB3DSC__A_NONE, 0, 1,
                { OFF(box[0]), OFF(box[1]), OFF(box[2]), OFF(box[3]), OFF(box[4]), OFF(box[5]) } },
    /* MATRIX */ { "ffffffffffff", LIB3DSC__A_NONE, 0, 1,
                   { OFF(matrix[0]), OFF(matrix[1]), OFF(matrix[2]), OFF(matrix[3]), OFF(matrix[4]),
                     OFF(matrix[5]), OFF(matrix[6]), OFF(matrix[7]), OFF(matrix[8]), OFF(matrix[9]),
                     OFF(matrix[10]), OFF(matrix[11]) } },
    /* GRADIENT */ { "f", LIB3DSC__A_NONE, 1, 1, { OFF(gradient) } },
    /* FOG */ { "ffff", LIB3DSC__A_NONE, 1, 1,
                { OFF(fog.near_plane), OFF(fog.near_density), OFF(fog.far_plane), OFF(fog.far_density) } },
    /* DCUE */ { "ffff", LIB3DSC__A_NONE, 1, 1,
                 { OFF(dcue.near_plane), OFF(dcue.near_dim), OFF(dcue.far_plane), OFF(dcue.far_dim) } },
    /* LAYER_FOG */ { "fffd", LIB3DSC__A_NONE, 1, 1,
                      { OFF(layer_fog.near_y), OFF(layer_fog.far_y), OFF(layer_fog.density),
                        OFF(layer_fog.flags) } },
    /* LIGHT */ { "fff", LIB3DSC__A_NONE, 1, 1, { OFF(light.pos[0]), OFF(light.pos[1]), OFF(light.pos[2]) } },
    /* SPOTLIGHT */ { "fffff", LIB3DSC__A_NONE, 1, 1,
                      { OFF(spot.target[0]), OFF(spot.target[1]), OFF(spot.target[2]), OFF(spot.hotspot),
                        OFF(spot.falloff) } },
    /* CAMERA */ { "ffffffff", LIB3DSC__A_NONE, 1, 1,
                   { OFF(camera.pos[0]), OFF(camera.pos[1]), OFF(camera.pos[2]), OFF(camera.target[0]),
                     OFF(camera.target[1]), OFF(camera.target[2]), OFF(camera.roll), OFF(camera.lens) } },
    /* LOCAL_SHADOW */ { "ffw", LIB3DSC__A_NONE, 0, 1, { OFF(shadow.bias), OFF(shadow.filter), OFF(shadow.size) } },
    /* VIEW_LAYOUT */ { "wwwwwww", LIB3DSC__A_NONE, 1, 1,
                        { OFF(view_layout[0]), OFF(view_layout[1]), OFF(view_layout[2]), OFF(view_layout[3]),
                          OFF(view_layout[4]), OFF(view_layout[5]), OFF(view_layout[6]) } },
    /* VIEW_SIZE */ { "wwww", LIB3DSC__A_NONE, 0, 1,
                      { OFF(view_size.x), OFF(view_size.y), OFF(view_size.w), OFF(view_size.h) } },
    /* VIEW_DATA */ { "wwwwwwwffffffn", LIB3DSC__A_NONE, 0, 1,
                      { OFF(view_data.flags), OFF(view_data.axis_lock), OFF(view_data.x), OFF(view_data.y),
                        OFF(view_data.w), OFF(view_data.h), OFF(view_data.type), OFF(view_data.zoom),
                        OFF(view_data.center[0]), OFF(view_data.center[1]), OFF(view_data.center[2]),
                        OFF(view_data.horiz_angle), OFF(view_data.vert_angle), OFF(view_data.camera) } },
    /* VIEW_STD */ { "ffff", LIB3DSC__A_NONE, 0, 1,
                     { OFF(view_std.target[0]), OFF(view_std.target[1]), OFF(view_std.target[2]),
                       OFF(view_std.width) } },
    /* VIEW_USER */ { "fffffff", LIB3DSC__A_NONE, 0, 1,
                      { OFF(view_user.target[0]), OFF(view_user.target[1]), OFF(view_user.target[2]),
                        OFF(view_user.width), OFF(view_user.horiz_angle), OFF(view_user.vert_angle),
                        OFF(view_user.roll_angle) } },
    /* TEXINFO */ { "wfffffffffffffffffffff", LIB3DSC__A_NONE, 0, 1,
                    { OFF(texinfo.map_type), OFF(texinfo.tile[0]), OFF(texinfo.tile[1]), OFF(texinfo.pos[0]),
                      OFF(texinfo.pos[1]), OFF(texinfo.pos[2]), OFF(texinfo.scale), OFF(texinfo.matrix[0]),
                      OFF(texinfo.matrix[1]), OFF(texinfo.matrix[2]), OFF(texinfo.matrix[3]),
                      OFF(texinfo.matrix[4]), OFF(texinfo.matrix[5]), OFF(texinfo.matrix[6]),
                      OFF(texinfo.matrix[7]), OFF(texinfo.matrix[8]), OFF(texinfo.matrix[9]),
                      OFF(texinfo.matrix[10]), OFF(texinfo.matrix[11]), OFF(texinfo.planar_size[0]),
                      OFF(texinfo.planar_size[1]), OFF(texinfo.cylinder_height) } },
    /* BOXMAP */ { "zzzzzz", LIB3DSC__A_NONE, 0, 1,
                   { OFF(boxmap[0]), OFF(boxmap[1]), OFF(boxmap[2]), OFF(boxmap[3]), OFF(boxmap[4]),
                     OFF(boxmap[5]) } },
    /* ACUBIC */ { "bbwdd", LIB3DSC__A_NONE, 0, 1,
                   { OFF(acubic.shade), OFF(acubic.antialias), OFF(acubic.flags), OFF(acubic.size),
                     OFF(acubic.frame_step) } },
    /* KFHDR */ { "wzd", LIB3DSC__A_NONE, 0, 1, { OFF(kfhdr.revision), OFF(kfhdr.name), OFF(kfhdr.anim_length) } },
    /* KFSEG */ { "dd", LIB3DSC__A_NONE, 0, 1, { OFF(kfseg.start), OFF(kfseg.end) } },
    /* NODE_HDR */ { "zwww", LIB3DSC__A_NONE, 0, 1,
                     { OFF(node_hdr.name), OFF(node_hdr.flags1), OFF(node_hdr.flags2), OFF(node_hdr.parent) } },
    /* POINT_ARRAY */ { "c", LIB3DSC__A_POINT, 0, 1, { OFF(count) } },
    /* POINT_FLAGS */ { "c", LIB3DSC__A_U16, 0, 1, { OFF(count) } },
    /* FACE_ARRAY */ { "c", LIB3DSC__A_FACE, 1, 1, { OFF(count) } },
    /* MAT_GROUP */ { "zc", LIB3DSC__A_U16, 0, 1, { OFF(mat_group.name), OFF(mat_group.count) } },
    /* TEX_VERTS */ { "c", LIB3DSC__A_UV, 0, 1, { OFF(count) } },
    /* SMOOTH_GROUP */ { "", LIB3DSC__A_U32, 0, 1, { 0 } },
    /* TRACK */ { "wddd", LIB3DSC__A_KEY, 0, 1,
                  { OFF(track.flags), OFF(track.unknown[0]), OFF(track.unknown[1]), OFF(track.count) } },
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
