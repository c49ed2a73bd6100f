// SPDX-License-Identifier: BSD-3-Clause
// _write_scene: a Python Scene (as dicts from python/lib3dsc/__init__.py)
// turned back into a lib3dsc::Scene and written by the scene layer's
// write_scene (write.hpp), the one writer.  Each item with an origin
// starts from that item of the read's _NativeScene (its stored forms, raw
// chunks and the fields Python does not expose) and takes the exposed
// fields from Python; items without one are built from nothing.  New and
// renamed objects and materials get their names by names.hpp (ObjectNames);
// the keyframer nodes, morph keys and excludes that named a renamed object
// follow it (rename_object).
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "lib3dsc/chunks.h"
#include "lib3dsc/names.hpp"
#include "lib3dsc/write.hpp"
#include "native_scene.hpp"
#include "scene_items.hpp"

namespace nb = nanobind;

namespace lib3dsc_py {
namespace {

lib3dsc::MapInfo map_of(nb::handle d, const lib3dsc::Material &base)
{
    lib3dsc::MapInfo m = start(&base.maps, origin_of(d));
    m.chunk_id = get<uint16_t>(d, "chunk_id");
    const char *kind = lib3dsc::map_kind_name(m.chunk_id);
    if (!kind)
        throw nb::value_error(("map chunk_id " + std::to_string(m.chunk_id) + " is not a map block").c_str());
    m.kind = kind;
    m.file_name = get<std::string>(d, "file_name");
    m.amount = get<float>(d, "amount");
    m.u_scale = get<float>(d, "u_scale");
    m.v_scale = get<float>(d, "v_scale");
    m.u_offset = get<float>(d, "u_offset");
    m.v_offset = get<float>(d, "v_offset");
    m.rotation = get<float>(d, "rotation");
    m.tiling = get<uint16_t>(d, "tiling");
    return m;
}

lib3dsc::Material material_of(nb::handle d, const std::vector<lib3dsc::Material> *native)
{
    const lib3dsc::Material base = start(native, origin_of(d));
    lib3dsc::Material m = base;
    m.name = get<std::string>(d, "name");
    m.defined = get<bool>(d, "defined");
    m.ambient = floats<3>(d, "ambient");
    m.diffuse = floats<3>(d, "diffuse");
    m.specular = floats<3>(d, "specular");
    m.shininess = get<float>(d, "shininess");
    m.shininess_strength = get<float>(d, "shininess_strength");
    m.transparency = get<float>(d, "transparency");
    m.self_illum = get<float>(d, "self_illum");
    m.shininess_3 = get<float>(d, "shininess_3");
    m.transparency_falloff = get<float>(d, "transparency_falloff");
    m.reflection_blur = get<float>(d, "reflection_blur");
    m.two_sided = get<bool>(d, "two_sided");
    m.shading = get<uint16_t>(d, "shading");
    m.maps.clear();
    for (nb::handle h : get<nb::list>(d, "maps"))
        m.maps.push_back(map_of(h, base));
    return m;
}

void mesh_of(nb::handle d, lib3dsc::Mesh &m, size_t read_vertices, const std::vector<int32_t> &material_at)
{
    m.points = array<float>(d, "points");
    std::vector<uint32_t> faces = array<uint32_t>(d, "faces");
    std::vector<uint16_t> edges = array<uint16_t>(d, "edge_flags");
    const size_t nv = m.points.size() / 3, nf = faces.size() / 3;
    const bool wide = nv > 0xFFFF;   // corners past 16 bits: written as parts
    m.name = get<std::string>(d, "name");
    m.hidden = get<bool>(d, "hidden");
    m.object = object_flags_of(d);
    m.uvs = array<float>(d, "uv");
    m.face_material = array<int32_t>(d, "face_material");
    m.smoothing = array<uint32_t>(d, "smoothing");
    edges.resize(nf, 7);
    m.faces.resize(nf);
    for (size_t i = 0; i < nf; ++i) {
        lib3dsc::Face &f = m.faces[i];
        f.a = wide ? 0 : uint16_t(faces[3 * i]);
        f.b = wide ? 0 : uint16_t(faces[3 * i + 1]);
        f.c = wide ? 0 : uint16_t(faces[3 * i + 2]);
        f.flags = edges[i];
    }
    m.wide_corners = wide ? std::move(faces) : std::vector<uint32_t>();
    m.has_smoothing = m.has_smoothing ||
                      std::any_of(m.smoothing.begin(), m.smoothing.end(), [](uint32_t s) { return s != 0; });
    nb::object matrix = d["matrix"];
    if (matrix.is_none()) {
        m.has_matrix = false;
    } else {
        const std::array<float, 12> a = floats<12>(d, "matrix");
        m.has_matrix = m.has_matrix || origin_of(d) < 0 || a != m.matrix;
        m.matrix = a;
    }
    if (nv != read_vertices)
        m.point_flags.clear();   // they were the read vertices'

    // the stored face lists name materials by their index in the read: now where Python has them
    for (int32_t &g : m.stored.groups)
        g = g >= 0 && size_t(g) < material_at.size() ? material_at[size_t(g)] : -1;
}

// A new or renamed object's name by names.hpp (cut to fit, "~2" where
// taken), and the relink it implies: (the name its nodes use, the new one).
void cross_name(std::vector<std::pair<std::string, std::string>> &links, lib3dsc::ObjectNames &names,
                std::string &name, const std::string &read_name, size_t limit)
{
    const std::string wanted = name;
    name = names.take(wanted, limit);
    if (!read_name.empty())
        links.emplace_back(read_name, name);   // renamed in Python: its nodes follow
    else if (name != wanted && lib3dsc::clean_object_name(wanted, limit) != wanted)
        links.emplace_back(wanted, name);      // a new name cut to fit: nodes naming it follow
}

// Nodes, morph keys and light excludes follow the renamed objects, through
// rename_object on a Scene of only those (the objects have their names).
void relink(lib3dsc::Scene &out, const std::vector<std::pair<std::string, std::string>> &links)
{
    if (links.empty())
        return;
    lib3dsc::Scene refs;
    refs.keyframer.nodes = std::move(out.keyframer.nodes);
    refs.lights.resize(out.lights.size());
    for (size_t i = 0; i < out.lights.size(); ++i)
        refs.lights[i].excludes = std::move(out.lights[i].excludes);
    // two steps through names no file holds, so that swapped names do not chain
    for (size_t k = 0; k < links.size(); ++k)
        lib3dsc::rename_object(refs, links[k].first, "\x01\x02" + std::to_string(k));
    for (size_t k = 0; k < links.size(); ++k)
        lib3dsc::rename_object(refs, "\x01\x02" + std::to_string(k), links[k].second);
    out.keyframer.nodes = std::move(refs.keyframer.nodes);
    for (size_t i = 0; i < out.lights.size(); ++i)
        out.lights[i].excludes = std::move(refs.lights[i].excludes);
}

// Names read and kept are reserved first (as they are), then new and renamed
// ones are taken.
void name_objects(lib3dsc::Scene &out, const std::vector<std::string> &mesh_read,
                  const std::vector<std::string> &light_read, const std::vector<std::string> &camera_read)
{
    lib3dsc::ObjectNames names;
    std::vector<std::pair<std::string, std::string>> links;
    // kept names first (as read, even where longer than 10 bytes)
    auto reserve = [&](const std::string &name, const std::string &read_name) {
        if (!read_name.empty() && name == read_name)
            names.take(name, name.size() + 1);
    };
    for (size_t i = 0; i < out.meshes.size(); ++i)
        reserve(out.meshes[i].name, mesh_read[i]);
    for (size_t i = 0; i < out.lights.size(); ++i)
        reserve(out.lights[i].name, light_read[i]);
    for (size_t i = 0; i < out.cameras.size(); ++i)
        reserve(out.cameras[i].name, camera_read[i]);
    for (size_t i = 0; i < out.meshes.size(); ++i) {
        lib3dsc::Mesh &m = out.meshes[i];
        if (mesh_read[i].empty() || m.name != mesh_read[i])
            cross_name(links, names, m.name, mesh_read[i],
                       lib3dsc::object_name_max - lib3dsc::part_suffix_room(m.vertex_count(), m.face_count()));
    }
    for (size_t i = 0; i < out.lights.size(); ++i)
        if (light_read[i].empty() || out.lights[i].name != light_read[i])
            cross_name(links, names, out.lights[i].name, light_read[i], lib3dsc::object_name_max);
    for (size_t i = 0; i < out.cameras.size(); ++i)
        if (camera_read[i].empty() || out.cameras[i].name != camera_read[i])
            cross_name(links, names, out.cameras[i].name, camera_read[i], lib3dsc::object_name_max);
    // an empty name links nothing (an unnamed new object; empty morph names stay)
    links.erase(std::remove_if(links.begin(), links.end(),
                               [](const auto &l) { return l.first == l.second || l.first.empty(); }),
                links.end());
    relink(out, links);
}

// Materials: the same rule in a name space of their own, at
// material_name_max; names read and kept stay as they are.  Faces name
// materials by index, so nothing needs relinking.
void name_materials(lib3dsc::Scene &out, const std::vector<std::string> &read)
{
    lib3dsc::ObjectNames names;
    for (size_t i = 0; i < out.materials.size(); ++i)
        if (!read[i].empty() && out.materials[i].name == read[i])
            names.take(read[i], read[i].size() + 1);
    for (size_t i = 0; i < out.materials.size(); ++i) {
        lib3dsc::Material &m = out.materials[i];
        if (read[i].empty() || m.name != read[i])
            m.name = names.take(m.name, lib3dsc::material_name_max);
    }
}

// The read's name of each item with an origin (empty for new ones).
template <class T>
std::vector<std::string> read_names(nb::list items, const std::vector<T> *native)
{
    std::vector<std::string> out;
    for (nb::handle h : items) {
        const int o = origin_of(h);
        out.push_back(native && o >= 0 && size_t(o) < native->size() ? (*native)[size_t(o)].name : std::string());
    }
    return out;
}

// The output Scene: the native one's settings and forms, the lists from Python.
lib3dsc::Scene build(NativeScene *native, nb::dict d)
{
    lib3dsc::Scene out;
    const lib3dsc::Scene *in = native ? &native->scene : nullptr;
    if (in) {
        // everything but the lists (copied one by one below); the lists go
        // back even when the copy throws: drawn meshes' arrays view the meshes
        struct ListsAside {
            lib3dsc::Scene &src;
            std::vector<lib3dsc::Mesh> meshes = std::move(src.meshes);
            std::vector<lib3dsc::KeyframerNode> nodes = std::move(src.keyframer.nodes);
            ~ListsAside()
            {
                src.meshes = std::move(meshes);
                src.keyframer.nodes = std::move(nodes);
            }
        } aside{native->scene};
        out = native->scene;
        out.materials.clear();
        out.lights.clear();
        out.cameras.clear();
    } else {
        out.root = lib3dsc::RootKind::model;
    }
    out.version = get<uint32_t>(d, "version");
    out.mesh_version = get<uint32_t>(d, "mesh_version");
    out.master_scale = get<float>(d, "master_scale");

    nb::list mats = get<nb::list>(d, "materials");
    std::vector<int32_t> material_at(in ? in->materials.size() : 0, -1);
    for (nb::handle h : mats) {
        const int o = origin_of(h);
        if (o >= 0 && size_t(o) < material_at.size() && material_at[size_t(o)] < 0)
            material_at[size_t(o)] = int32_t(out.materials.size());
        out.materials.push_back(material_of(h, in ? &in->materials : nullptr));
    }
    name_materials(out, read_names(mats, in ? &in->materials : nullptr));

    // stored meshes written whole (a keyframer-placed read), then the Python ones
    std::vector<std::string> mesh_read;
    for (nb::handle h : get<nb::list>(d, "stored_meshes")) {
        const size_t i = nb::cast<size_t>(h);
        if (!in || i >= in->meshes.size())
            throw nb::value_error("stored mesh index out of range");
        out.meshes.push_back(in->meshes[i]);
        lib3dsc::Mesh &m = out.meshes.back();
        for (int32_t &g : m.face_material)
            g = g >= 0 && size_t(g) < material_at.size() ? material_at[size_t(g)] : -1;
        for (int32_t &g : m.stored.groups)
            g = g >= 0 && size_t(g) < material_at.size() ? material_at[size_t(g)] : -1;
        mesh_read.push_back(m.name);
    }
    nb::list meshes = get<nb::list>(d, "meshes");
    for (const std::string &n : read_names(meshes, in ? &in->meshes : nullptr))
        mesh_read.push_back(n);
    for (nb::handle h : meshes) {
        const int o = origin_of(h);
        out.meshes.push_back(start(in ? &in->meshes : nullptr, o));
        const bool read = in && o >= 0 && size_t(o) < native->vertex_counts.size();
        mesh_of(h, out.meshes.back(), read ? native->vertex_counts[size_t(o)] : 0, material_at);
    }
    for (uint32_t i = 0; i < out.meshes.size(); ++i)
        out.meshes[i].index = i;

    nb::list lights = get<nb::list>(d, "lights"), cameras = get<nb::list>(d, "cameras");
    for (nb::handle h : lights)
        out.lights.push_back(light_of(h, start(in ? &in->lights : nullptr, origin_of(h))));
    for (nb::handle h : cameras)
        out.cameras.push_back(camera_of(h, start(in ? &in->cameras : nullptr, origin_of(h))));

    lib3dsc::Keyframer &kf = out.keyframer;
    if (get<bool>(d, "keyframer")) {
        for (nb::handle h : get<nb::list>(d, "nodes"))
            kf.nodes.push_back(node_of(h, start(in ? &in->keyframer.nodes : nullptr, origin_of(h))));
        nb::object frames = d["frames"];
        kf.has_segment = !frames.is_none();
        if (kf.has_segment) {
            kf.segment_start = nb::cast<uint32_t>(frames[0]);
            kf.segment_end = nb::cast<uint32_t>(frames[1]);
        }
        nb::object now = d["current_frame"];
        const bool had = kf.has_current_frame;
        kf.has_current_frame = !now.is_none();
        if (kf.has_current_frame && (!had || kf.current_frame() != nb::cast<double>(now))) {
            const double f = nb::cast<double>(now);
            kf.current_frame_raw = uint32_t(std::lround(had && in->keyframer.current_frame_in_ticks() ? f * 160 : f));
        }
    } else {
        // flattened: no keyframer section
        kf = lib3dsc::Keyframer{};
        auto &order = out.stored.root.order;
        order.erase(std::remove(order.begin(), order.end(), uint16_t(LIB3DSC_CHUNK_KFDATA)), order.end());
    }
    out.has_frames = kf.has_segment;
    out.frame_start = kf.segment_start;
    out.frame_end = kf.segment_end;
    name_objects(out, mesh_read, read_names(lights, in ? &in->lights : nullptr),
                 read_names(cameras, in ? &in->cameras : nullptr));
    return out;
}

nb::object write_scene(NativeScene *native, nb::dict d)
{
    const lib3dsc::Scene out = build(native, d);
    std::vector<uint8_t> bytes;
    lib3dsc::WriteResult r;
    {
        nb::gil_scoped_release unlocked;
        r = lib3dsc::write_buffer(out, bytes);
    }
    if (!r)
        return error_dict(r.error, r.message);
    return nb::bytes(reinterpret_cast<const char *>(bytes.data()), bytes.size());
}

}  // namespace

void add_write(nb::module_ &m)
{
    nb::class_<NativeScene>(m, "_NativeScene");
    m.def("_native_mesh_count", [](const NativeScene &n) { return n.scene.meshes.size(); });
    m.def("_write_scene", &write_scene, nb::arg("native").none(), nb::arg("scene"));
    // the map kinds by chunk id (scene.hpp's map_kind_name), for lib3dsc.Map
    nb::dict kinds;
    for (unsigned id = 0xA200; id <= 0xA3FF; ++id)
        if (const char *k = lib3dsc::map_kind_name(uint16_t(id)))
            kinds[nb::int_(id)] = nb::str(k);
    m.attr("_MAP_KINDS") = kinds;
    // node and track chunk ids (lib3dsc/chunks.h), for lib3dsc's constants
    nb::dict ids;
    const std::pair<const char *, unsigned> named[] = {
        {"AMBIENT_NODE", LIB3DSC_CHUNK_AMBIENT_NODE_TAG},      {"OBJECT_NODE", LIB3DSC_CHUNK_OBJECT_NODE_TAG},
        {"CAMERA_NODE", LIB3DSC_CHUNK_CAMERA_NODE_TAG},        {"CAMERA_TARGET_NODE", LIB3DSC_CHUNK_TARGET_NODE_TAG},
        {"LIGHT_NODE", LIB3DSC_CHUNK_LIGHT_NODE_TAG},          {"LIGHT_TARGET_NODE", LIB3DSC_CHUNK_L_TARGET_NODE_TAG},
        {"SPOTLIGHT_NODE", LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG},  {"POSITION_TRACK", LIB3DSC_CHUNK_POS_TRACK_TAG},
        {"ROTATION_TRACK", LIB3DSC_CHUNK_ROT_TRACK_TAG},       {"SCALE_TRACK", LIB3DSC_CHUNK_SCL_TRACK_TAG},
        {"FOV_TRACK", LIB3DSC_CHUNK_FOV_TRACK_TAG},            {"ROLL_TRACK", LIB3DSC_CHUNK_ROLL_TRACK_TAG},
        {"COLOR_TRACK", LIB3DSC_CHUNK_COL_TRACK_TAG},          {"MORPH_TRACK", LIB3DSC_CHUNK_MORPH_TRACK_TAG},
        {"HOTSPOT_TRACK", LIB3DSC_CHUNK_HOT_TRACK_TAG},        {"FALLOFF_TRACK", LIB3DSC_CHUNK_FALL_TRACK_TAG},
        {"HIDE_TRACK", LIB3DSC_CHUNK_HIDE_TRACK_TAG}};
    for (const auto &n : named)
        ids[n.first] = n.second;
    m.attr("_CHUNK_IDS") = ids;
}

}  // namespace lib3dsc_py
