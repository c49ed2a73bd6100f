// SPDX-License-Identifier: BSD-3-Clause
// A Wavefront OBJ/MTL made a lib3dsc::Scene (obj_import.hpp; the mapping is
// documented in obj/README.md).  tinyobjloader reads and triangulates; this
// file only maps what it gives.
#include "lib3dsc/obj_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include <tiny_obj_loader.h>

#include "lib3dsc/names.hpp"
#include "lib3dsc/texture.hpp"

namespace fs = std::filesystem;

namespace lib3dsc {
namespace obj {
namespace {

float unit(double x)
{
    return float(std::min(1.0, std::max(0.0, x)));
}

// tinyobjloader's messages, a line each (its lines without a letter, such as
// a lone ".", dropped).
void add_lines(std::vector<std::string> &to, const std::string &text)
{
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        if (std::any_of(line.begin(), line.end(), [](unsigned char c) { return std::isalpha(c); }))
            to.push_back(line);
}

// The file a map names: as written (relative to the OBJ's folder, '\' read as
// '/'), else by its file name in that folder, case-insensitively (texture.hpp).
std::string find_texture(const std::string &name, const fs::path &obj_dir, TextureFinder &finder,
                         std::string *warning)
{
    std::string written = name;
    std::replace(written.begin(), written.end(), '\\', '/');
    std::error_code ec;
    const fs::path direct = fs::path(written).is_absolute() ? fs::path(written) : obj_dir / written;
    if (fs::is_regular_file(direct, ec))
        return direct.string();
    return finder.find(name, warning);
}

struct MapSource {
    uint16_t chunk_id;
    const std::string *name;
    const tinyobj::texture_option_t *option;
};

Material make_material(const tinyobj::material_t &m, ObjectNames &names, const fs::path &obj_dir,
                       TextureFinder &finder, TextureWriter &copies, ImportResult &result)
{
    Material out;
    out.name = names.take(m.name, material_name_max);
    if (out.name != m.name)
        result.renames.emplace_back(m.name, out.name);
    out.defined = true;
    for (int c = 0; c < 3; ++c) {
        out.ambient[c] = unit(m.ambient[c]);
        out.diffuse[c] = unit(m.diffuse[c]);
        out.specular[c] = unit(m.specular[c]);
    }
    out.shininess = unit(m.shininess / 1000.0);
    // 3DS draws no highlight at strength 0; Ks alone says how bright it is.
    out.shininess_strength = std::max({out.specular[0], out.specular[1], out.specular[2]}) > 0 ? 1.0f : 0.0f;
    out.transparency = unit(1.0 - m.dissolve);   // tinyobjloader reads Tr as 1 - d
    out.shading = 3;                             // Phong: illum is not mapped
    const MapSource maps[] = {{LIB3DSC_CHUNK_MAT_TEXMAP, &m.diffuse_texname, &m.diffuse_texopt},
                              {LIB3DSC_CHUNK_MAT_BUMPMAP, &m.bump_texname, &m.bump_texopt},
                              {LIB3DSC_CHUNK_MAT_OPACMAP, &m.alpha_texname, &m.alpha_texopt}};
    for (const MapSource &s : maps) {
        if (s.name->empty())
            continue;
        std::string warning;
        const std::string source = find_texture(*s.name, obj_dir, finder, &warning);
        const std::string file = source.empty() ? std::string() : copies.copy(source, &warning);
        if (file.empty()) {
            result.warnings.push_back("material '" + m.name + "': " + warning + "; the map is left out");
            continue;
        }
        MapInfo map;
        map.chunk_id = s.chunk_id;
        map.kind = map_kind_name(s.chunk_id);
        map.file_name = file;
        map.u_scale = float(s.option->scale[0]);
        map.v_scale = float(s.option->scale[1]);
        map.u_offset = float(s.option->origin_offset[0]);
        map.v_offset = float(s.option->origin_offset[1]);
        out.maps.push_back(map);
    }
    return out;
}

// One bit per smoothing group, groups that share a vertex position on
// different bits: greedy colouring in rising group id, the lowest bit no
// coloured neighbour has.  Past 32 colours the bit fewest neighbours have.
// Returns false when some neighbours had to share a bit.
bool smoothing_masks(const std::vector<uint32_t> &group, const std::vector<int> &corner_position,
                     std::vector<uint32_t> &masks)
{
    std::map<int, std::set<uint32_t>> at_position;
    for (size_t f = 0; f < group.size(); ++f)
        if (group[f] != 0)
            for (int k = 0; k < 3; ++k)
                at_position[corner_position[3 * f + k]].insert(group[f]);
    std::map<uint32_t, std::set<uint32_t>> neighbours;
    for (size_t f = 0; f < group.size(); ++f)
        if (group[f] != 0)
            neighbours[group[f]];
    for (const auto &p : at_position)
        for (uint32_t a : p.second)
            for (uint32_t b : p.second)
                if (a != b)
                    neighbours[a].insert(b);
    std::map<uint32_t, int> bit;
    bool separate = true;
    for (const auto &g : neighbours) {
        int uses[32] = {0};
        for (uint32_t n : g.second) {
            const auto b = bit.find(n);
            if (b != bit.end())
                ++uses[b->second];
        }
        const int best = int(std::min_element(uses, uses + 32) - uses);
        separate = separate && uses[best] == 0;
        bit[g.first] = best;
    }
    masks.assign(group.size(), 0);
    for (size_t f = 0; f < group.size(); ++f)
        if (group[f] != 0)
            masks[f] = uint32_t(1) << bit[group[f]];
    return separate;
}

struct ShapeGroup {
    std::string name;
    std::vector<const tinyobj::shape_t *> shapes;
};

// The meshes: tinyobjloader's shapes, those of one name joined.
std::vector<ShapeGroup> group_shapes(const std::vector<tinyobj::shape_t> &shapes, const std::string &unnamed)
{
    std::vector<ShapeGroup> groups;
    std::map<std::string, size_t> by_name;
    for (const tinyobj::shape_t &s : shapes) {
        if (s.mesh.indices.empty())
            continue;
        const std::string name = s.name.empty() ? unnamed : s.name;
        const auto at = by_name.emplace(name, groups.size());
        if (at.second)
            groups.push_back(ShapeGroup{name, {}});
        groups[at.first->second].shapes.push_back(&s);
    }
    return groups;
}

// Builds one mesh; false with result.message on an index past the file's
// vertices or a coordinate that is not finite.
bool make_mesh(const ShapeGroup &group, const tinyobj::attrib_t &attrib, size_t materials,
               const ImportOptions &opt, Mesh &mesh, ImportResult &result)
{
    const long positions = long(attrib.vertices.size() / 3), texcoords = long(attrib.texcoords.size() / 2);
    std::unordered_map<uint64_t, uint32_t> vertex_of;
    std::vector<uint32_t> corners, groups;
    std::vector<int> corner_position;
    std::vector<float> uvs;
    bool any_uv = false, bad_uv = false;
    for (const tinyobj::shape_t *s : group.shapes) {
        const tinyobj::mesh_t &m = s->mesh;
        size_t at = 0;
        for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
            const size_t n = m.num_face_vertices[f];
            if (n != 3) {   // tinyobjloader triangulates; anything else is skipped
                at += n;
                continue;
            }
            for (size_t k = 0; k < 3; ++k) {
                const tinyobj::index_t &ix = m.indices[at + k];
                if (ix.vertex_index < 0 || ix.vertex_index >= positions) {
                    result.message = "object '" + group.name + "': a face names vertex " +
                                     std::to_string(ix.vertex_index + 1) + " of " + std::to_string(positions);
                    return false;
                }
                int t = ix.texcoord_index;
                if (t >= texcoords) {
                    bad_uv = true;
                    t = -1;
                }
                any_uv = any_uv || t >= 0;
                const uint64_t key = (uint64_t(uint32_t(ix.vertex_index)) << 32) | uint32_t(t + 1);
                const auto v = vertex_of.emplace(key, uint32_t(vertex_of.size()));
                if (v.second) {
                    const float *p = &attrib.vertices[3 * size_t(ix.vertex_index)];
                    const float *uv = t >= 0 ? &attrib.texcoords[2 * size_t(t)] : nullptr;
                    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) ||
                        (uv && (!std::isfinite(uv[0]) || !std::isfinite(uv[1])))) {
                        result.message = "object '" + group.name + "': vertex " + std::to_string(ix.vertex_index + 1) +
                                         " or its texture coordinate is not a finite number";
                        return false;
                    }
                    if (opt.up == ImportOptions::Up::y)
                        mesh.points.insert(mesh.points.end(), {p[0], 0.0f - p[2], p[1]});  // 0 - z: no -0
                    else
                        mesh.points.insert(mesh.points.end(), {p[0], p[1], p[2]});
                    uvs.push_back(uv ? uv[0] : 0.0f);
                    uvs.push_back(uv ? uv[1] : 0.0f);
                }
                corners.push_back(v.first->second);
                corner_position.push_back(ix.vertex_index);
            }
            at += 3;
            const int material = f < m.material_ids.size() ? m.material_ids[f] : -1;
            mesh.face_material.push_back(material >= 0 && size_t(material) < materials ? material : -1);
            groups.push_back(f < m.smoothing_group_ids.size() ? m.smoothing_group_ids[f] : 0);
        }
    }
    if (bad_uv)
        result.warnings.push_back("object '" + group.name + "': texture coordinates past the file's; those corners get (0, 0)");
    if (any_uv)
        mesh.uvs = std::move(uvs);
    const size_t faces = groups.size();
    const bool wide = mesh.vertex_count() > 65535;
    mesh.faces.assign(faces, Face{0, 0, 0, 7});   // every edge visible: the polygons' edges are not known
    if (wide)
        mesh.wide_corners = corners;
    else
        for (size_t f = 0; f < faces; ++f)
            mesh.faces[f] = Face{uint16_t(corners[3 * f]), uint16_t(corners[3 * f + 1]),
                                 uint16_t(corners[3 * f + 2]), 7};
    if (!smoothing_masks(groups, corner_position, mesh.smoothing))
        result.warnings.push_back("object '" + group.name +
                                  "': its smoothing groups need more than 32 bits; some that meet share one");
    mesh.has_smoothing = true;
    return true;
}

}  // namespace

ImportResult import_obj(const std::string &path, Scene &scene, const ImportOptions &opt)
{
    ImportResult result;
    scene = Scene();
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        result.message = "a folder, not an OBJ file";
        return result;
    }
    const bool parsed = reader.ParseFromFile(path, config);
    add_lines(result.warnings, reader.Warning());
    if (!parsed || !reader.Valid()) {
        std::vector<std::string> lines;
        add_lines(lines, reader.Error());
        result.message = lines.empty() ? "cannot read '" + path + "'" : lines.front();
        for (size_t i = 1; i < lines.size(); ++i)
            result.message += "; " + lines[i];
        return result;
    }
    const fs::path obj_dir = fs::path(path).parent_path();
    TextureFinder finder(obj_dir.string());
    TextureWriter copies(opt.texture_dir);
    ObjectNames material_names, object_names;
    Scene built;
    built.root = RootKind::model;
    built.version = 3;
    built.mesh_version = 3;
    for (const tinyobj::material_t &m : reader.GetMaterials())
        built.materials.push_back(make_material(m, material_names, obj_dir, finder, copies, result));
    const std::vector<tinyobj::shape_t> &shapes = reader.GetShapes();
    size_t other = 0;
    for (const tinyobj::shape_t &s : shapes)
        other += s.lines.indices.size() + s.points.indices.size();
    if (other)
        result.warnings.push_back("lines and points are left out (3DS meshes hold triangles)");
    for (const ShapeGroup &g : group_shapes(shapes, fs::path(path).stem().string())) {
        Mesh mesh;
        if (!make_mesh(g, reader.GetAttrib(), built.materials.size(), opt, mesh, result))
            return result;
        if (mesh.faces.empty())
            continue;
        mesh.index = uint32_t(built.meshes.size());
        const size_t room = part_suffix_room(mesh.vertex_count(), mesh.face_count());
        mesh.name = object_names.take(g.name, object_name_max - room);
        if (mesh.name != g.name)
            result.renames.emplace_back(g.name, mesh.name);
        built.meshes.push_back(std::move(mesh));
    }
    if (built.meshes.empty()) {
        result.message = "no faces (3DS meshes hold triangles)";
        return result;
    }
    built.mesh_count = uint32_t(built.meshes.size());
    scene = std::move(built);
    result.ok = true;
    return result;
}

}  // namespace obj
}  // namespace lib3dsc
