// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the placement tests of the scene layer and the adapters:
// hand-built meshes and object nodes (testkit bytes), and where lib3ds 1.3's
// evaluation at the segment start is no reference.
#ifndef LIB3DSC_PLACEMENT_SUPPORT_HPP
#define LIB3DSC_PLACEMENT_SUPPORT_HPP

#include <lib3dsc/keyframer.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "testkit.h"

namespace t3 {

// A named triangle mesh: x y z per vertex, a b c per face (flags 7).
inline void put_mesh(tk_buf &b, const char *name, const std::vector<float> &xyz, const std::vector<uint16_t> &abc)
{
    tk_begin(&b, LIB3DSC_CHUNK_NAMED_OBJECT);
    tk_str(&b, name);
    tk_begin(&b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    tk_begin(&b, LIB3DSC_CHUNK_POINT_ARRAY);
    tk_u16(&b, uint16_t(xyz.size() / 3));
    for (float x : xyz)
        tk_f32(&b, x);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_FACE_ARRAY);
    tk_u16(&b, uint16_t(abc.size() / 3));
    for (size_t i = 0; i < abc.size(); ++i) {
        tk_u16(&b, abc[i]);
        if (i % 3 == 2)
            tk_u16(&b, 7);
    }
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
}

// A chunk of floats only (a camera, a colour, a spotlight's cone).
inline void put_floats(tk_buf &b, unsigned id, const std::vector<float> &values)
{
    tk_begin(&b, id);
    for (float v : values)
        tk_f32(&b, v);
    tk_end(&b);
}

// KFSEG: the keyframer's segment.
inline void put_segment(tk_buf &b, uint32_t start, uint32_t end)
{
    tk_begin(&b, LIB3DSC_CHUNK_KFSEG);
    tk_u32(&b, start);
    tk_u32(&b, end);
    tk_end(&b);
}

// Opens a node chunk of the kind (0xB002 object, 0xB003 camera, ...) with
// its NODE_ID and a NODE_HDR without a parent; the caller adds tracks and
// closes it (tk_end).
inline void begin_node(tk_buf &b, unsigned kind, uint16_t id, const char *name)
{
    tk_begin(&b, kind);
    tk_begin(&b, LIB3DSC_CHUNK_NODE_ID);
    tk_u16(&b, id);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_NODE_HDR);
    tk_str(&b, name);
    tk_u16(&b, 0);
    tk_u16(&b, 0);
    tk_u16(&b, 0xFFFF);
    tk_end(&b);
}

// A track of keys at frames, without TCB values, each with its share of
// values (1 for FOV, roll, hotspot, falloff; 3 for position, scale,
// colour); none for a hide track.
inline void put_track(tk_buf &b, unsigned id, const std::vector<uint32_t> &frames, const std::vector<float> &values)
{
    tk_begin(&b, id);
    tk_u16(&b, 0);
    tk_u32(&b, 0);
    tk_u32(&b, 0);
    tk_u32(&b, uint32_t(frames.size()));
    const size_t per = frames.empty() ? 0 : values.size() / frames.size();
    for (size_t k = 0; k < frames.size(); ++k) {
        tk_u32(&b, frames[k]);
        tk_u16(&b, 0);
        for (size_t v = 0; v < per; ++v)
            tk_f32(&b, values[k * per + v]);
    }
    tk_end(&b);
}

// An object node without a parent: hide keys at the frames of *hide, an
// instance name, and a one-key scale track of *scale, each when given.
inline void put_node(tk_buf &b, uint16_t id, const char *name, const std::vector<uint32_t> *hide,
                     const char *instance, const std::array<float, 3> *scale = nullptr)
{
    begin_node(b, LIB3DSC_CHUNK_OBJECT_NODE_TAG, id, name);
    if (instance) {
        tk_begin(&b, LIB3DSC_CHUNK_INSTANCE_NAME);
        tk_str(&b, instance);
        tk_end(&b);
    }
    if (scale)
        put_track(b, LIB3DSC_CHUNK_SCL_TRACK_TAG, {0}, {(*scale)[0], (*scale)[1], (*scale)[2]});
    if (hide)
        put_track(b, LIB3DSC_CHUNK_HIDE_TRACK_TAG, *hide, {});
    tk_end(&b);
}

// lib3ds 1.3 holds a track's last key before its first: its drawn bounds at
// the segment start are no reference where a node drawing a mesh (or an
// ancestor) has a position, rotation or scale track of several keys starting
// after the segment start.
inline bool lib3ds_holds_last_key(const lib3dsc::Keyframer &kf)
{
    lib3dsc::KeyframerTree tree(kf);
    for (size_t i = 0; i < tree.size(); ++i)
        for (int n = int(i); kf.nodes[i].draws_mesh() && n >= 0; n = tree.parent(size_t(n)))
            for (uint16_t id : {LIB3DSC_CHUNK_POS_TRACK_TAG, LIB3DSC_CHUNK_ROT_TRACK_TAG, LIB3DSC_CHUNK_SCL_TRACK_TAG}) {
                const lib3dsc::TrackCurve *c = tree.curve(size_t(n), id);
                if (c && c->size() > 1 && c->first_frame() > kf.segment_start)
                    return true;
            }
    return false;
}

}  // namespace t3

#endif
