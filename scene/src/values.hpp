// SPDX-License-Identifier: BSD-3-Clause
// Internal to the scene layer: what a colour or percent chunk's stored value
// means in the model, one rule for the builder (reading) and the writer
// (which writes the stored value back while it still means the model's).
#ifndef LIB3DSC_CXX_VALUES_HPP
#define LIB3DSC_CXX_VALUES_HPP

#include "lib3dsc/scene.hpp"

#include <vector>

namespace lib3dsc::detail {

inline bool is_color_chunk(uint16_t id)
{
    return id == LIB3DSC_CHUNK_COLOR_F || id == LIB3DSC_CHUNK_COLOR_24 ||
           id == LIB3DSC_CHUNK_LIN_COLOR_F || id == LIB3DSC_CHUNK_LIN_COLOR_24;
}

inline bool is_edited_color(uint16_t id)
{
    return id == LIB3DSC_CHUNK_COLOR_F || id == LIB3DSC_CHUNK_COLOR_24;
}

inline bool is_percent_chunk(uint16_t id)
{
    return id == LIB3DSC_CHUNK_INT_PERCENTAGE || id == LIB3DSC_CHUNK_FLOAT_PERCENTAGE ||
           id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE;
}

inline bool is_float_color(uint16_t id)
{
    return id == LIB3DSC_CHUNK_COLOR_F || id == LIB3DSC_CHUNK_LIN_COLOR_F;
}

inline Rgb to_rgb(uint16_t id, const lib3dsc_value &v)
{
    if (is_float_color(id))
        return {{v.color_f[0], v.color_f[1], v.color_f[2]}};
    return {{v.color_24[0] / 255.0f, v.color_24[1] / 255.0f, v.color_24[2] / 255.0f}};
}

// Writers disagree on the float form's range; above 1 it can only be 0..100.
inline float percent_fraction(uint16_t id, double stored)
{
    double x = id == LIB3DSC_CHUNK_INT_PERCENTAGE ? stored / 100.0 : stored;
    if (id != LIB3DSC_CHUNK_INT_PERCENTAGE && x > 1.0)
        x /= 100.0;
    return float(x);
}

inline float to_fraction(uint16_t id, const lib3dsc_value &v)
{
    return percent_fraction(id, id == LIB3DSC_CHUNK_INT_PERCENTAGE ? v.u16
                                : id == LIB3DSC_CHUNK_FLOAT_PERCENTAGE ? double(v.f32) : v.f64);
}

// The stored value of a colour or percent chunk, as ValueForm keeps it.
inline std::array<double, 3> stored_value(uint16_t id, const lib3dsc_value &v)
{
    if (is_float_color(id))
        return {{v.color_f[0], v.color_f[1], v.color_f[2]}};
    if (is_color_chunk(id))
        return {{double(v.color_24[0]), double(v.color_24[1]), double(v.color_24[2])}};
    if (id == LIB3DSC_CHUNK_INT_PERCENTAGE)
        return {{double(v.u16), 0, 0}};
    return {{id == LIB3DSC_CHUNK_FLOAT_PERCENTAGE ? double(v.f32) : v.f64, 0, 0}};
}

// The string members of a value of chunk id, in the layout's order (a kept
// Chunk holds them apart, in Chunk::strings).
inline std::vector<const char **> string_members(uint16_t id, lib3dsc_value &v)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    switch (info ? info->layout : 0) {
    case LIB3DSC_LAYOUT_STRZ: case LIB3DSC_LAYOUT_NAMED: return {&v.str};
    case LIB3DSC_LAYOUT_MAT_GROUP: return {&v.mat_group.name};
    case LIB3DSC_LAYOUT_KFHDR: return {&v.kfhdr.name};
    case LIB3DSC_LAYOUT_NODE_HDR: return {&v.node_hdr.name};
    case LIB3DSC_LAYOUT_BOXMAP: {
        std::vector<const char **> all;
        for (auto &s : v.boxmap)
            all.push_back(&s);
        return all;
    }
    default: return {};
    }
}

// Bytes of one array element in lib3dsc_array's form; 0 for layouts
// without elements (and for tracks, whose elements are keys).
inline size_t element_bytes(uint16_t id)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    switch (info ? info->layout : 0) {
    case LIB3DSC_LAYOUT_POINT_ARRAY: return 12;
    case LIB3DSC_LAYOUT_TEX_VERTS: case LIB3DSC_LAYOUT_FACE_ARRAY: return 8;
    case LIB3DSC_LAYOUT_SMOOTH_GROUP: return 4;
    case LIB3DSC_LAYOUT_POINT_FLAGS: case LIB3DSC_LAYOUT_MAT_GROUP: return 2;
    default: return 0;
    }
}

// The value's element count member, for array layouts (nullptr otherwise).
inline uint32_t *element_count_member(uint16_t id, lib3dsc_value &v)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    switch (info ? info->layout : 0) {
    case LIB3DSC_LAYOUT_MAT_GROUP: return &v.mat_group.count;
    case LIB3DSC_LAYOUT_TRACK: return &v.track.count;
    default: return element_bytes(id) ? &v.count : nullptr;
    }
}

}  // namespace lib3dsc::detail

#endif
