// SPDX-License-Identifier: BSD-3-Clause
#include "scene_items.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

#include "lib3dsc/chunks.h"

namespace nb = nanobind;

namespace lib3dsc_py {
namespace {

const std::pair<const char *, bool lib3dsc::ObjectFlags::*> object_flags[] = {
    {"lofter_visible", &lib3dsc::ObjectFlags::lofter_visible}, {"no_cast", &lib3dsc::ObjectFlags::no_cast},
    {"matte", &lib3dsc::ObjectFlags::matte},                   {"fast", &lib3dsc::ObjectFlags::fast},
    {"procedural", &lib3dsc::ObjectFlags::procedural},         {"frozen", &lib3dsc::ObjectFlags::frozen},
    {"no_receive", &lib3dsc::ObjectFlags::no_receive}};

}  // namespace

nb::object object_flag_names(const lib3dsc::ObjectFlags &flags)
{
    nb::list names;
    for (const auto &f : object_flags)
        if (flags.*f.second)
            names.append(nb::str(f.first));
    return nb::module_::import_("builtins").attr("frozenset")(names);
}

lib3dsc::ObjectFlags object_flags_of(nb::handle d)
{
    lib3dsc::ObjectFlags out;
    for (nb::handle h : nb::iter(d["object_flags"])) {
        const std::string name = nb::cast<std::string>(h);
        const auto *f = std::find_if(std::begin(object_flags), std::end(object_flags),
                                     [&](const auto &e) { return name == e.first; });
        if (f == std::end(object_flags))
            throw nb::value_error(("unknown object flag \"" + name + "\"").c_str());
        out.*f->second = true;
    }
    return out;
}

lib3dsc::Light light_of(nb::handle d, lib3dsc::Light l)
{
    l.name = get<std::string>(d, "name");
    l.position = floats<3>(d, "position");
    l.color = floats<3>(d, "color");
    l.multiplier = get<float>(d, "multiplier");
    l.off = get<bool>(d, "off");
    l.spot = get<bool>(d, "spot");
    l.target = floats<3>(d, "target");
    l.hotspot = get<float>(d, "hotspot");
    l.falloff = get<float>(d, "falloff");
    l.attenuate = get<bool>(d, "attenuate");
    l.inner_range = get<float>(d, "inner_range");
    l.outer_range = get<float>(d, "outer_range");
    l.hidden = get<bool>(d, "hidden");
    l.object = object_flags_of(d);
    return l;
}

lib3dsc::Camera camera_of(nb::handle d, lib3dsc::Camera c)
{
    c.name = get<std::string>(d, "name");
    c.position = floats<3>(d, "position");
    c.target = floats<3>(d, "target");
    c.roll = get<float>(d, "roll");
    c.lens = get<float>(d, "lens");
    c.near_range = get<float>(d, "near_range");
    c.far_range = get<float>(d, "far_range");
    c.has_ranges = c.has_ranges || c.near_range != 0 || c.far_range != 0;
    c.hidden = get<bool>(d, "hidden");
    c.object = object_flags_of(d);
    return c;
}

lib3dsc::Track track_of(nb::handle d, lib3dsc::Track t)
{
    t.chunk_id = get<uint16_t>(d, "chunk_id");
    t.flags = get<uint16_t>(d, "flags");
    const auto frames = array<uint32_t>(d, "frames");
    const auto values = array<float>(d, "values");
    const auto flags = array<uint16_t>(d, "spline_flags");
    const auto tcb = array<float>(d, "tcb");
    const auto ease = array<float>(d, "ease");
    const auto morph = get<std::vector<std::string>>(d, "morph_names");
    const size_t n = frames.size();
    const bool morph_track = t.chunk_id == LIB3DSC_CHUNK_MORPH_TRACK_TAG;
    if (values.size() != 4 * n || flags.size() != n || tcb.size() != 3 * n || ease.size() != 2 * n ||
        (morph_track && morph.size() != n))
        throw nb::value_error("a track's arrays disagree on its key count");
    t.keys.assign(n, lib3dsc::Key{});
    for (size_t i = 0; i < n; ++i) {
        lib3dsc::Key &k = t.keys[i];
        k.frame = frames[i];
        k.spline_flags = flags[i];
        k.tension = tcb[3 * i];
        k.continuity = tcb[3 * i + 1];
        k.bias = tcb[3 * i + 2];
        k.ease_to = ease[2 * i];
        k.ease_from = ease[2 * i + 1];
        std::copy(values.begin() + long(4 * i), values.begin() + long(4 * i + 4), k.value.begin());
        if (i < morph.size())
            k.morph_name = morph[i];
    }
    return t;
}

lib3dsc::KeyframerNode node_of(nb::handle d, lib3dsc::KeyframerNode base)
{
    lib3dsc::KeyframerNode n = base;
    n.chunk_id = get<uint16_t>(d, "chunk_id");
    n.id = get<int32_t>(d, "id");
    const int parent = get<int>(d, "parent");
    if (n.id < -1 || n.id > 0xFFFF || parent < -1 || parent >= 0xFFFF)
        throw nb::value_error(("node " + std::to_string(n.id) + ": id or parent out of range").c_str());
    n.parent = parent < 0 ? uint16_t(0xFFFF) : uint16_t(parent);
    n.name = get<std::string>(d, "name");
    n.instance = get<std::string>(d, "instance");
    n.flags1 = get<uint16_t>(d, "flags1");
    n.flags2 = get<uint16_t>(d, "flags2");
    n.pivot = floats<3>(d, "pivot");
    n.has_bbox = !nb::object(d["bbox"]).is_none();
    if (n.has_bbox)
        n.bbox = floats<6>(d, "bbox");
    n.tracks.clear();
    for (nb::handle h : get<nb::list>(d, "tracks"))
        n.tracks.push_back(track_of(h, start(&base.tracks, origin_of(h))));
    return n;
}

}  // namespace lib3dsc_py
