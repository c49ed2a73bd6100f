// SPDX-License-Identifier: BSD-3-Clause
// Every field of a Scene as one line each, "path = value" (floats exact, in
// hex), so that two scenes are compared field by field and the first field
// that differs is named.  Forms (chunk.hpp) and kept Chunks included.
#ifndef LIB3DSC_SCENE_FIELDS_HPP
#define LIB3DSC_SCENE_FIELDS_HPP

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "lib3dsc/scene.hpp"

namespace t3 {

class Fields {
public:
    std::vector<std::string> lines;

    void put(const std::string &path, const std::string &v) { lines.push_back(path + " = " + v); }
    void put(const std::string &p, float x) { put(p, hex(x)); }
    void put(const std::string &p, double x) { put(p, hex(x)); }
    void put(const std::string &p, bool x) { put(p, std::string(x ? "true" : "false")); }
    void put(const std::string &p, uint8_t x) { put(p, std::to_string(x)); }
    void put(const std::string &p, uint16_t x) { put(p, std::to_string(x)); }
    void put(const std::string &p, uint32_t x) { put(p, std::to_string(x)); }
    void put(const std::string &p, int32_t x) { put(p, std::to_string(x)); }
    void put(const std::string &p, uint64_t x) { put(p, std::to_string(x)); }
    template <class T, size_t N>
    void put(const std::string &p, const std::array<T, N> &a)
    {
        for (size_t i = 0; i < N; ++i)
            put(p + "[" + std::to_string(i) + "]", a[i]);
    }
    template <class T>
    void put(const std::string &p, const std::vector<T> &v)
    {
        put(p + ".size", uint64_t(v.size()));
        for (size_t i = 0; i < v.size(); ++i)
            put(p + "[" + std::to_string(i) + "]", v[i]);
    }
    void put(const std::string &p, const lib3dsc::Face &f)
    {
        put(p, std::to_string(f.a) + " " + std::to_string(f.b) + " " + std::to_string(f.c) + " " +
                   std::to_string(f.flags));
    }
    void put(const std::string &p, const lib3dsc::Key &k)
    {
        put(p + ".frame", k.frame);
        put(p + ".spline_flags", k.spline_flags);
        put(p + ".tcb", std::array<float, 3>{{k.tension, k.continuity, k.bias}});
        put(p + ".ease", std::array<float, 2>{{k.ease_to, k.ease_from}});
        put(p + ".value", k.value);
        put(p + ".morph_name", k.morph_name);
    }
    void put(const std::string &p, const lib3dsc::Chunk &c)
    {
        put(p + ".id", c.id);
        put(p + ".has_value", c.has_value);
        if (c.has_value) {
            // the value's bytes with its string pointers nulled, as the builder keeps it
            const uint8_t *b = reinterpret_cast<const uint8_t *>(&c.value);
            std::string hexbytes;
            for (size_t i = 0; i < sizeof c.value; ++i) {
                char t[3];
                std::snprintf(t, sizeof t, "%02x", b[i]);
                hexbytes += t;
            }
            put(p + ".value", hexbytes);
        }
        put(p + ".strings", c.strings);
        put(p + ".element_count", c.element_count);
        put(p + ".elements", c.elements);
        put(p + ".keys", c.keys);
        put(p + ".raw", c.raw);
        put(p + ".children", c.children);
    }
    void put(const std::string &p, const lib3dsc::ChunkForm &f)
    {
        put(p + ".order", f.order);
        put(p + ".extras", f.extras);
    }
    void put(const std::string &p, const lib3dsc::ValueForm &v)
    {
        put(p + ".chunk_id", v.chunk_id);
        put(p + ".slot", v.slot);
        put(p + ".stored", v.stored);
    }
    void put(const std::string &p, const lib3dsc::HolderForm &h)
    {
        put(p + ".chunks", h.chunks);
        put(p + ".values", h.values);
    }
    void put(const std::string &p, const lib3dsc::ObjectFlags &o)
    {
        put(p, std::array<bool, 7>{{o.lofter_visible, o.no_cast, o.matte, o.fast, o.procedural, o.frozen,
                                    o.no_receive}});
    }
    void put(const std::string &p, const lib3dsc::MapInfo &m)
    {
        put(p + ".chunk_id", m.chunk_id);
        put(p + ".kind", m.kind);
        put(p + ".file_name", m.file_name);
        put(p + ".amount", m.amount);
        put(p + ".scale", std::array<float, 2>{{m.u_scale, m.v_scale}});
        put(p + ".offset", std::array<float, 2>{{m.u_offset, m.v_offset}});
        put(p + ".rotation", m.rotation);
        put(p + ".tiling", m.tiling);
        put(p + ".blur", m.blur);
        put(p + ".tint_1", m.tint_1);
        put(p + ".tint_2", m.tint_2);
        put(p + ".red_tint", m.red_tint);
        put(p + ".green_tint", m.green_tint);
        put(p + ".blue_tint", m.blue_tint);
        put(p + ".stored", m.stored);
    }
    void put(const std::string &p, const lib3dsc::Material &m)
    {
        put(p + ".name", m.name);
        put(p + ".defined", m.defined);
        put(p + ".ambient", m.ambient);
        put(p + ".diffuse", m.diffuse);
        put(p + ".specular", m.specular);
        put(p + ".percents", std::array<float, 7>{{m.shininess, m.shininess_strength, m.shininess_3, m.transparency,
                                                   m.transparency_falloff, m.reflection_blur, m.self_illum}});
        put(p + ".two_sided", m.two_sided);
        put(p + ".shading", m.shading);
        put(p + ".wire_size", m.wire_size);
        put(p + ".flags", std::array<bool, 10>{{m.self_illum_flag, m.decal, m.additive, m.wire, m.face_map,
                                                m.falloff_in, m.soften, m.wire_absolute, m.use_falloff, m.use_blur}});
        put(p + ".maps", m.maps);
        const auto &f = m.stored;
        put(p + ".stored.entry", f.entry);
        put(p + ".stored.ambient", f.ambient);
        put(p + ".stored.diffuse", f.diffuse);
        put(p + ".stored.specular", f.specular);
        put(p + ".stored.shininess", f.shininess);
        put(p + ".stored.shininess_strength", f.shininess_strength);
        put(p + ".stored.shininess_3", f.shininess_3);
        put(p + ".stored.transparency", f.transparency);
        put(p + ".stored.transparency_falloff", f.transparency_falloff);
        put(p + ".stored.reflection_blur", f.reflection_blur);
        put(p + ".stored.self_illum", f.self_illum);
    }
    void object_form(const std::string &p, const lib3dsc::ObjectForm &f)
    {
        put(p + ".position", f.position);
        put(p + ".object", f.object);
    }
    void put(const std::string &p, const lib3dsc::Mesh &m)
    {
        put(p + ".name", m.name);
        put(p + ".index", m.index);
        put(p + ".points", m.points);
        put(p + ".uvs", m.uvs);
        put(p + ".faces", m.faces);
        put(p + ".wide_corners", m.wide_corners);
        put(p + ".smoothing", m.smoothing);
        put(p + ".face_material", m.face_material);
        put(p + ".has_smoothing", m.has_smoothing);
        put(p + ".has_matrix", m.has_matrix);
        put(p + ".matrix", m.matrix);
        put(p + ".hidden", m.hidden);
        put(p + ".object", m.object);
        put(p + ".point_flags", m.point_flags);
        put(p + ".has_color", m.has_color);
        put(p + ".color", m.color);
        object_form(p + ".stored", m.stored);
        put(p + ".stored.mesh", m.stored.mesh);
        put(p + ".stored.faces", m.stored.faces);
        put(p + ".stored.groups", m.stored.groups);
        put(p + ".stored.group_faces.size", uint64_t(m.stored.group_faces.size()));
        for (size_t k = 0; k < m.stored.group_faces.size(); ++k)
            put(p + ".stored.group_faces[" + std::to_string(k) + "]", m.stored.group_faces[k]);
    }
    void put(const std::string &p, const lib3dsc::Light &l)
    {
        put(p + ".name", l.name);
        put(p + ".position", l.position);
        put(p + ".color", l.color);
        put(p + ".multiplier", l.multiplier);
        put(p + ".off", l.off);
        put(p + ".spot", l.spot);
        put(p + ".target", l.target);
        put(p + ".cone", std::array<float, 2>{{l.hotspot, l.falloff}});
        put(p + ".hidden", l.hidden);
        put(p + ".object", l.object);
        put(p + ".flags", std::array<bool, 6>{{l.attenuate, l.ray_shade, l.shadowed, l.see_cone, l.rectangular,
                                               l.overshoot}});
        put(p + ".has_local_shadow", l.has_local_shadow);
        put(p + ".shadow", std::array<float, 2>{{l.shadow_bias, l.shadow_filter}});
        put(p + ".shadow_map_size", l.shadow_map_size);
        put(p + ".projector", l.projector);
        put(p + ".excludes", l.excludes);
        put(p + ".spot_values", std::array<float, 5>{{l.spot_roll, l.spot_aspect, l.ray_bias, l.inner_range,
                                                      l.outer_range}});
        object_form(p + ".stored", l.stored);
        put(p + ".stored.light", l.stored.light);
        put(p + ".stored.spot", l.stored.spot);
    }
    void put(const std::string &p, const lib3dsc::Camera &c)
    {
        put(p + ".name", c.name);
        put(p + ".position", c.position);
        put(p + ".target", c.target);
        put(p + ".roll", c.roll);
        put(p + ".lens", c.lens);
        put(p + ".ranges", std::array<float, 2>{{c.near_range, c.far_range}});
        put(p + ".has_ranges", c.has_ranges);
        put(p + ".see_cone", c.see_cone);
        put(p + ".hidden", c.hidden);
        put(p + ".object", c.object);
        object_form(p + ".stored", c.stored);
        put(p + ".stored.camera", c.stored.camera);
    }
    void put(const std::string &p, const lib3dsc::Track &t)
    {
        put(p + ".chunk_id", t.chunk_id);
        put(p + ".flags", t.flags);
        put(p + ".header_words", t.header_words);
        put(p + ".keys", t.keys);
    }
    void put(const std::string &p, const lib3dsc::KeyframerNode &n)
    {
        put(p + ".chunk_id", n.chunk_id);
        put(p + ".id", n.id);
        put(p + ".parent", n.parent);
        put(p + ".name", n.name);
        put(p + ".instance", n.instance);
        put(p + ".flags", std::array<uint16_t, 2>{{n.flags1, n.flags2}});
        put(p + ".pivot", n.pivot);
        put(p + ".has_bbox", n.has_bbox);
        put(p + ".bbox", n.bbox);
        put(p + ".morph_smooth", n.morph_smooth);
        put(p + ".tracks", n.tracks);
        put(p + ".stored", n.stored);
    }
    void put(const std::string &p, const lib3dsc::OtherObject &o)
    {
        put(p + ".position", o.position);
        put(p + ".chunk", o.chunk);
    }

    void scene(const lib3dsc::Scene &s)
    {
        put("root", uint32_t(s.root));
        put("version", s.version);
        put("mesh_version", s.mesh_version);
        put("master_scale", s.master_scale);
        put("has_ambient", s.has_ambient);
        put("ambient", s.ambient);
        const auto &b = s.background;
        put("background.bitmap", b.bitmap);
        put("background.flags", std::array<bool, 6>{{b.use_bitmap, b.has_solid, b.use_solid, b.has_gradient,
                                                     b.use_gradient, false}});
        put("background.solid", b.solid);
        put("background.gradient_position", b.gradient_position);
        for (size_t i = 0; i < 3; ++i)
            put("background.gradient[" + std::to_string(i) + "]", b.gradient[i]);
        const auto &a = s.atmosphere;
        put("atmosphere.fog", std::array<float, 4>{{a.fog_near_plane, a.fog_near_density, a.fog_far_plane,
                                                    a.fog_far_density}});
        put("atmosphere.fog_color", a.fog_color);
        put("atmosphere.layer", std::array<float, 3>{{a.layer_near_y, a.layer_far_y, a.layer_density}});
        put("atmosphere.layer_flags", a.layer_flags);
        put("atmosphere.layer_color", a.layer_color);
        put("atmosphere.cue", std::array<float, 4>{{a.cue_near_plane, a.cue_near_dim, a.cue_far_plane,
                                                    a.cue_far_dim}});
        put("atmosphere.flags", std::array<bool, 9>{{a.has_fog, a.fog_background, a.use_fog, a.has_layer_fog,
                                                     a.use_layer_fog, a.has_distance_cue, a.cue_background,
                                                     a.use_distance_cue, false}});
        const auto &sh = s.shadows;
        put("shadows.f", std::array<float, 4>{{sh.low_bias, sh.high_bias, sh.filter, sh.ray_bias}});
        put("shadows.map_size", sh.map_size);
        put("shadows.samples", sh.samples);
        put("shadows.range", sh.range);
        put("shadows.ray_shade", sh.ray_shade);
        put("has_o_consts", s.has_o_consts);
        put("o_consts", s.o_consts);
        put("materials", s.materials);
        put("meshes", s.meshes);
        put("lights", s.lights);
        put("cameras", s.cameras);
        put("other_objects", s.other_objects);
        const auto &k = s.keyframer;
        put("keyframer.segment", std::array<uint32_t, 2>{{k.segment_start, k.segment_end}});
        put("keyframer.has_segment", k.has_segment);
        put("keyframer.has_current_frame", k.has_current_frame);
        put("keyframer.current_frame_raw", k.current_frame_raw);
        put("keyframer.has_header", k.has_header);
        put("keyframer.header_revision", k.header_revision);
        put("keyframer.header_name", k.header_name);
        put("keyframer.header_length", k.header_length);
        put("keyframer.nodes", k.nodes);
        put("keyframer.stored", k.stored);
        put("stored.root", s.stored.root);
        put("stored.mdata", s.stored.mdata);
        put("stored.ambient", s.stored.ambient);
        put("stored.solid", s.stored.solid);
        put("stored.gradient", s.stored.gradient);
        put("stored.fog", s.stored.fog);
        put("stored.layer_fog", s.stored.layer_fog);
        put("stored.distance_cue", s.stored.distance_cue);
    }

private:
    static std::string hex(double x)
    {
        char t[64];
        std::snprintf(t, sizeof t, "%a", x);
        return t;
    }
};

// forms false: the model's fields only, without how they were stored.
inline std::vector<std::string> fields_of(const lib3dsc::Scene &s, bool forms = true)
{
    Fields f;
    f.scene(s);
    if (!forms)
        f.lines.erase(std::remove_if(f.lines.begin(), f.lines.end(),
                                     [](const std::string &l) { return l.find("stored") != std::string::npos; }),
                      f.lines.end());
    return f.lines;
}

// The first line where the two differ, or "" when they are equal.
inline std::string first_difference(const lib3dsc::Scene &a, const lib3dsc::Scene &b, bool forms = true)
{
    std::vector<std::string> x = fields_of(a, forms), y = fields_of(b, forms);
    for (size_t i = 0; i < x.size() && i < y.size(); ++i)
        if (x[i] != y[i])
            return x[i] + "  vs  " + y[i];
    if (x.size() != y.size())
        return "field count " + std::to_string(x.size()) + " vs " + std::to_string(y.size());
    return "";
}

}  // namespace t3

#endif
