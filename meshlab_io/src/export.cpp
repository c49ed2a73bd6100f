// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
// MeshLab keeps texture coordinates per wedge (face corner) and colours per
// face; 3DS keeps one UV per vertex and colours in materials.  So a vertex
// whose corners disagree on the UV is written once per UV, and each distinct
// (material name, colour, texture) of the faces becomes one material.  The
// result is a lib3dsc::Scene, written by the scene layer (write.hpp), which
// also splits a mesh over 65535 vertices or faces into parts.
#include "export.hpp"

#include "import.hpp"

#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/names.hpp"
#include "lib3dsc/write.hpp"

#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>
#include <unordered_map>

namespace lib3dsc::meshlab {

namespace {

using Mask = vcg::tri::io::Mask;

constexpr uint32_t unused = ~0u;
constexpr size_t max_part = 65535;      // vertices or faces of one 3DS object

struct MaterialKey {
    int name = -1;          // into the imported names, or -1
    bool coloured = false;
    uint8_t rgb[3] = {0, 0, 0};
    int texture = -1;       // into cm.textures, or -1
    bool operator<(const MaterialKey &o) const
    {
        return std::tie(name, coloured, rgb[0], rgb[1], rgb[2], texture) <
               std::tie(o.name, o.coloured, o.rgb[0], o.rgb[1], o.rgb[2], o.texture);
    }
};

// The mesh's corners, 32-bit until they go into the Mesh.
struct Gathered {
    lib3dsc::Mesh mesh;
    std::vector<uint32_t> triangles;
    size_t seam_copies = 0;  // vertices written again for a second UV
};

// The file's stem, the wanted object name (names.hpp cleans and cuts it).
std::string file_stem(const std::string &path)
{
    std::string stem = path.substr(path.find_last_of('/') + 1);
    return stem.substr(0, stem.rfind('.'));
}

struct UvKey {
    uint32_t vertex;
    float u, v;
    bool operator==(const UvKey &o) const { return vertex == o.vertex && u == o.u && v == o.v; }
};
struct UvKeyHash {
    size_t operator()(const UvKey &k) const
    {
        uint32_t u, v;
        std::memcpy(&u, &k.u, 4);
        std::memcpy(&v, &k.v, 4);
        return (size_t(k.vertex) * 0x9E3779B97F4A7C15ull) ^ (size_t(u) << 1) ^ (size_t(v) * 31u);
    }
};

class Gatherer {
public:
    Gatherer(const CMeshO &cm, int mask) : cm_(cm)
    {
        wedge_uvs_ = (mask & Mask::IOM_WEDGTEXCOORD) && vcg::tri::HasPerWedgeTexCoord(cm);
        vertex_uvs_ = !wedge_uvs_ && (mask & Mask::IOM_VERTTEXCOORD) && vcg::tri::HasPerVertexTexCoord(cm);
        colours_ = (mask & Mask::IOM_FACECOLOR) && vcg::tri::HasPerFaceColor(cm);
        if (vcg::tri::HasPerFaceAttribute(cm, face_material_attribute) &&
            vcg::tri::HasPerMeshAttribute(cm, material_names_attribute)) {
            CMeshO &writable = const_cast<CMeshO &>(cm);  // vcg's look-ups are not const
            material_ = vcg::tri::Allocator<CMeshO>::FindPerFaceAttribute<int>(writable, face_material_attribute);
            has_materials_ = true;
            names_ = vcg::tri::Allocator<CMeshO>::FindPerMeshAttribute<std::vector<std::string>>(
                writable, material_names_attribute)();
        }
    }

    void gather(Gathered &g, lib3dsc::Scene &scene)
    {
        std::vector<float> &points = g.mesh.points, &uvs = g.mesh.uvs;
        std::vector<uint32_t> out_of(cm_.vert.size(), unused);
        for (size_t i = 0; i < cm_.vert.size(); ++i) {
            if (cm_.vert[i].IsD())
                continue;
            out_of[i] = uint32_t(points.size() / 3);
            const Point3m &p = cm_.vert[i].cP();
            points.insert(points.end(), {float(p[0]), float(p[1]), float(p[2])});
            if (vertex_uvs_)
                uvs.insert(uvs.end(), {float(cm_.vert[i].cT().U()), float(cm_.vert[i].cT().V())});
        }
        if (wedge_uvs_)
            uvs.assign(points.size() / 3 * 2, 0.0f);
        std::vector<bool> uv_set(wedge_uvs_ ? points.size() / 3 : 0, false);
        std::unordered_map<UvKey, uint32_t, UvKeyHash> seams;
        std::map<MaterialKey, int32_t> material_index;
        for (const CFaceO &f : cm_.face) {
            if (f.IsD() || f.cV(0)->IsD() || f.cV(1)->IsD() || f.cV(2)->IsD())
                continue;
            for (int k = 0; k < 3; ++k) {
                uint32_t out = out_of[size_t(vcg::tri::Index(cm_, f.cV(k)))];
                if (wedge_uvs_)
                    out = wedge_vertex(g, out, f.cWT(k).U(), f.cWT(k).V(), uv_set, seams);
                g.triangles.push_back(out);
            }
            const MaterialKey key = material_key(f);
            int32_t material = -1;
            if (key.name >= 0 || key.coloured || key.texture >= 0) {
                auto it = material_index.find(key);
                if (it == material_index.end())
                    it = material_index.emplace(key, add_material(scene, key)).first;
                material = it->second;
            }
            g.mesh.face_material.push_back(material);
        }
    }

    bool too_many_materials() const { return too_many_; }

private:
    // The output vertex for corner UV (u, v) of output vertex out.
    uint32_t wedge_vertex(Gathered &g, uint32_t out, float u, float v, std::vector<bool> &uv_set,
                          std::unordered_map<UvKey, uint32_t, UvKeyHash> &seams)
    {
        std::vector<float> &uvs = g.mesh.uvs;
        if (!uv_set[out]) {
            uv_set[out] = true;
            uvs[2 * size_t(out)] = u, uvs[2 * size_t(out) + 1] = v;
            return out;
        }
        if (uvs[2 * size_t(out)] == u && uvs[2 * size_t(out) + 1] == v)
            return out;
        const UvKey key{out, u, v};
        auto it = seams.find(key);
        if (it != seams.end())
            return it->second;
        std::vector<float> &points = g.mesh.points;
        const uint32_t copy = uint32_t(points.size() / 3);
        points.insert(points.end(), {points[3 * size_t(out)], points[3 * size_t(out) + 1], points[3 * size_t(out) + 2]});
        g.mesh.uvs.insert(g.mesh.uvs.end(), {u, v});
        g.seam_copies += 1;
        seams.emplace(key, copy);
        return copy;
    }

    MaterialKey material_key(const CFaceO &f) const
    {
        MaterialKey key;
        if (has_materials_) {
            const int m = material_[f];
            if (m >= 0 && size_t(m) < names_.size())
                key.name = m;
        }
        if (colours_) {
            key.coloured = true;
            for (int c = 0; c < 3; ++c)
                key.rgb[c] = f.cC()[c];
        }
        if (wedge_uvs_) {
            const int t = f.cWT(0).N();
            if (t >= 0 && size_t(t) < cm_.textures.size())
                key.texture = t;
        }
        return key;
    }

    // The host's name if it has one, else a colour-only (color_RRGGBB) or
    // texture_N name; made unique by names.hpp's rule (~2, ~3, ...).
    int32_t add_material(lib3dsc::Scene &scene, const MaterialKey &key)
    {
        if (scene.materials.size() >= LIB3DSC_NO_MATERIAL) {
            too_many_ = true;
            return -1;
        }
        const uint8_t grey[3] = {204, 204, 204};
        const uint8_t *rgb = key.coloured ? key.rgb : grey;
        lib3dsc::Material m;
        m.defined = true;
        m.diffuse = {{rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f}};
        m.ambient = m.diffuse;
        const std::string wanted = key.name >= 0 ? names_[size_t(key.name)]
                                   : key.texture >= 0 && !key.coloured ? "texture_" + std::to_string(key.texture)
                                                                       : lib3dsc::color_material_name(m.diffuse);
        m.name = material_names_.take(wanted, lib3dsc::material_name_max);
        if (key.texture >= 0) {
            lib3dsc::MapInfo map;
            map.chunk_id = LIB3DSC_CHUNK_MAT_TEXMAP;
            map.kind = lib3dsc::map_kind_name(map.chunk_id);
            map.file_name = cm_.textures[size_t(key.texture)];
            m.maps.push_back(std::move(map));
        }
        scene.materials.push_back(std::move(m));
        return int32_t(scene.materials.size() - 1);
    }

    const CMeshO &cm_;
    bool wedge_uvs_ = false, vertex_uvs_ = false, colours_ = false, too_many_ = false;
    bool has_materials_ = false;
    mutable CMeshO::PerFaceAttributeHandle<int> material_;  // vcg's handles index non-const
    std::vector<std::string> names_;
    lib3dsc::ObjectNames material_names_;
};

// The gathered corners into the Mesh's faces (all edges visible), as
// wide_corners past 65535 vertices.
void set_faces(Gathered &g)
{
    lib3dsc::Mesh &m = g.mesh;
    const size_t nf = g.triangles.size() / 3;
    const bool wide = m.vertex_count() > max_part;
    m.faces.resize(nf);
    for (size_t f = 0; f < nf; ++f) {
        const uint32_t *c = &g.triangles[3 * f];
        m.faces[f] = wide ? lib3dsc::Face{0, 0, 0, 7} : lib3dsc::Face{uint16_t(c[0]), uint16_t(c[1]), uint16_t(c[2]), 7};
    }
    if (wide)
        m.wide_corners = std::move(g.triangles);
    m.smoothing.assign(nf, 0);
}

}  // namespace

int export_capability()
{
    return Mask::IOM_VERTCOORD | Mask::IOM_FACEINDEX | Mask::IOM_FACECOLOR | Mask::IOM_WEDGTEXCOORD |
           Mask::IOM_VERTTEXCOORD;
}

ExportResult export_3ds(const std::string &path, const CMeshO &cm, int mask, bool dos_texture_names)
{
    ExportResult result;
    if (size_t(cm.vn) > size_t(UINT32_MAX) / 2 || size_t(cm.fn) > size_t(UINT32_MAX) / 3) {
        result.error = "the mesh is too large for a 3DS file";
        return result;
    }
    lib3dsc::Scene scene;
    scene.version = 3;
    scene.mesh_version = 3;
    // MASTER_SCALE 1 (the default) is written as 3D Studio writes it: as if stored
    scene.stored.mdata.order = {LIB3DSC_CHUNK_MESH_VERSION, LIB3DSC_CHUNK_MASTER_SCALE};
    Gathered g;
    g.mesh.has_matrix = true;   // identity, as 3D Studio writes every mesh's
    Gatherer gatherer(cm, mask);
    gatherer.gather(g, scene);
    if (gatherer.too_many_materials()) {
        result.error = "more than 65535 distinct face colours, textures and materials (one 3DS material each)";
        return result;
    }
    set_faces(g);
    const size_t nv = g.mesh.vertex_count(), nf = g.mesh.face_count();
    lib3dsc::ObjectNames names;
    g.mesh.name = names.take(file_stem(path), lib3dsc::object_name_max - lib3dsc::part_suffix_room(nv, nf));
    const std::string name = g.mesh.name;
    if (nv > 0) {
        scene.meshes.push_back(std::move(g.mesh));
        scene.mesh_count = 1;
    }
    lib3dsc::WriteOptions options;
    options.dos_texture_names = dos_texture_names;
    const lib3dsc::WriteResult r = lib3dsc::write_path(path, scene, options);
    if (!r) {
        result.error = r.message;
        std::remove(path.c_str());
        return result;
    }
    if (g.seam_copies)
        result.notes.push_back(std::to_string(g.seam_copies) +
                               " vertices written again for a second texture coordinate (3DS has one per vertex)");
    if (nv > max_part || nf > max_part)
        result.notes.push_back(std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces: written as objects " +
                               name + ".1, " + name + ".2, ... of at most 65535 vertices and faces each");
    result.ok = true;
    return result;
}

}  // namespace lib3dsc::meshlab
