// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
// MeshLab keeps texture coordinates per wedge (face corner) and colours per
// face; 3DS keeps one UV per vertex and colours in materials.  So a vertex
// whose corners disagree on the UV is written once per UV, and each distinct
// (material name, colour, texture) of the faces becomes one material.
#include "export.hpp"

#include "import.hpp"

#include "lib3dsc/lib3dsc.h"

#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>
#include <unordered_map>

namespace lib3dsc::meshlab {

namespace {

using Mask = vcg::tri::io::Mask;

constexpr uint32_t unused = ~0u;
constexpr size_t object_name_max = 10;  // 3D Studio's limit for object names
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

struct OutMaterial {
    std::string name;
    uint8_t rgb[3];
    std::string texture;    // file name, or empty
};

// What lib3dsc_mesh points at.
struct Gathered {
    std::string name;
    std::vector<float> points, uvs;
    std::vector<uint32_t> triangles;
    std::vector<uint16_t> face_materials;
    std::vector<OutMaterial> materials;
    std::vector<const char *> material_names;
    size_t seam_copies = 0;  // vertices written again for a second UV
};

std::string object_name(const std::string &path)
{
    std::string stem = path.substr(path.find_last_of('/') + 1);
    stem = stem.substr(0, stem.rfind('.'));
    if (stem.size() > object_name_max)
        stem.resize(object_name_max);
    for (char &c : stem)
        if (static_cast<unsigned char>(c) <= ' ' || static_cast<unsigned char>(c) >= 0x7F)
            c = '_';
    return stem.empty() ? std::string("mesh") : stem;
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

    void gather(Gathered &g)
    {
        std::vector<uint32_t> out_of(cm_.vert.size(), unused);
        for (size_t i = 0; i < cm_.vert.size(); ++i) {
            if (cm_.vert[i].IsD())
                continue;
            out_of[i] = uint32_t(g.points.size() / 3);
            const Point3m &p = cm_.vert[i].cP();
            g.points.insert(g.points.end(), {float(p[0]), float(p[1]), float(p[2])});
            if (vertex_uvs_)
                g.uvs.insert(g.uvs.end(), {float(cm_.vert[i].cT().U()), float(cm_.vert[i].cT().V())});
        }
        if (wedge_uvs_)
            g.uvs.assign(g.points.size() / 3 * 2, 0.0f);
        std::vector<bool> uv_set(wedge_uvs_ ? g.points.size() / 3 : 0, false);
        std::unordered_map<UvKey, uint32_t, UvKeyHash> seams;
        std::map<MaterialKey, uint16_t> material_index;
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
            if (key.name < 0 && !key.coloured && key.texture < 0)
                continue;
            auto it = material_index.find(key);
            if (it == material_index.end())
                it = material_index.emplace(key, add_material(g, key)).first;
            g.face_materials.resize(g.triangles.size() / 3 - 1, LIB3DSC_NO_MATERIAL);
            g.face_materials.push_back(it->second);
        }
        if (!g.face_materials.empty())
            g.face_materials.resize(g.triangles.size() / 3, LIB3DSC_NO_MATERIAL);
        for (const OutMaterial &m : g.materials)
            g.material_names.push_back(m.name.c_str());
    }

    bool too_many_materials() const { return too_many_; }

private:
    // The output vertex for corner UV (u, v) of output vertex out.
    uint32_t wedge_vertex(Gathered &g, uint32_t out, float u, float v, std::vector<bool> &uv_set,
                          std::unordered_map<UvKey, uint32_t, UvKeyHash> &seams)
    {
        if (!uv_set[out]) {
            uv_set[out] = true;
            g.uvs[2 * size_t(out)] = u, g.uvs[2 * size_t(out) + 1] = v;
            return out;
        }
        if (g.uvs[2 * size_t(out)] == u && g.uvs[2 * size_t(out) + 1] == v)
            return out;
        const UvKey key{out, u, v};
        auto it = seams.find(key);
        if (it != seams.end())
            return it->second;
        const uint32_t copy = uint32_t(g.points.size() / 3);
        g.points.insert(g.points.end(), {g.points[3 * size_t(out)], g.points[3 * size_t(out) + 1],
                                         g.points[3 * size_t(out) + 2]});
        g.uvs.insert(g.uvs.end(), {u, v});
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

    uint16_t add_material(Gathered &g, const MaterialKey &key)
    {
        if (g.materials.size() >= LIB3DSC_NO_MATERIAL) {
            too_many_ = true;
            return LIB3DSC_NO_MATERIAL;
        }
        OutMaterial m;
        char colour_name[16];
        const uint8_t grey[3] = {204, 204, 204};
        const uint8_t *rgb = key.coloured ? key.rgb : grey;
        std::snprintf(colour_name, sizeof colour_name, "color_%02X%02X%02X", rgb[0], rgb[1], rgb[2]);
        std::string name = key.name >= 0 ? names_[size_t(key.name)]
                           : key.texture >= 0 && !key.coloured ? "texture_" + std::to_string(key.texture)
                                                               : std::string(colour_name);
        // Another colour or texture on faces of the same name: name.2, name.3, ...
        const unsigned seen = used_[name]++;
        if (seen > 0)
            name += "." + std::to_string(seen + 1);
        m.name = name;
        std::memcpy(m.rgb, rgb, 3);
        if (key.texture >= 0)
            m.texture = cm_.textures[size_t(key.texture)];
        g.materials.push_back(m);
        return uint16_t(g.materials.size() - 1);
    }

    const CMeshO &cm_;
    bool wedge_uvs_ = false, vertex_uvs_ = false, colours_ = false, too_many_ = false;
    bool has_materials_ = false;
    mutable CMeshO::PerFaceAttributeHandle<int> material_;  // vcg's handles index non-const
    std::vector<std::string> names_;
    std::map<std::string, unsigned> used_;
};

// ---- writing ------------------------------------------------------------

void put_u32(lib3dsc_writer &w, uint16_t id, uint32_t x)
{
    lib3dsc_value v;
    v.u32 = x;
    lib3dsc_write_chunk(&w, id, &v);
}

void put_string(lib3dsc_writer &w, uint16_t id, const std::string &s)
{
    lib3dsc_value v;
    v.str = s.c_str();
    lib3dsc_write_chunk(&w, id, &v);
}

void put_colour(lib3dsc_writer &w, uint16_t id, const uint8_t rgb[3])
{
    lib3dsc_value v;
    std::memcpy(v.color_24, rgb, 3);
    lib3dsc_write_begin(&w, id, LIB3DSC_LENGTH_PATCH);
    lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_COLOR_24, &v);
    lib3dsc_write_end(&w);
}

void write_material(lib3dsc_writer &w, const OutMaterial &m)
{
    static const uint8_t black[3] = {0, 0, 0};
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MAT_ENTRY, LIB3DSC_LENGTH_PATCH);
    put_string(w, LIB3DSC_CHUNK_MAT_NAME, m.name);
    put_colour(w, LIB3DSC_CHUNK_MAT_AMBIENT, m.rgb);
    put_colour(w, LIB3DSC_CHUNK_MAT_DIFFUSE, m.rgb);
    put_colour(w, LIB3DSC_CHUNK_MAT_SPECULAR, black);
    if (!m.texture.empty()) {
        lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MAT_TEXMAP, LIB3DSC_LENGTH_PATCH);
        lib3dsc_value amount;
        amount.u16 = 100;
        lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_INT_PERCENTAGE, &amount);
        put_string(w, LIB3DSC_CHUNK_MAT_MAPNAME, m.texture);
        lib3dsc_write_end(&w);
    }
    lib3dsc_write_end(&w);
}

int file_write(void *file, const void *data, size_t n)
{
    return std::fwrite(data, 1, n, static_cast<std::FILE *>(file)) == n ? 0 : -1;
}

int file_seek(void *file, uint64_t offset)
{
    return offset <= uint64_t(INT64_MAX) && fseeko(static_cast<std::FILE *>(file), off_t(offset), SEEK_SET) == 0
               ? 0 : -1;
}

// The file: version chunks, the materials, the mesh (split by the core).
// The writer's errors are sticky: the caller looks once, at the end.
void write_file(lib3dsc_writer &w, const Gathered &g)
{
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
    put_u32(w, LIB3DSC_CHUNK_M3D_VERSION, 3);
    lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
    put_u32(w, LIB3DSC_CHUNK_MESH_VERSION, 3);
    lib3dsc_value scale;
    scale.f32 = 1.0f;
    lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_MASTER_SCALE, &scale);
    for (const OutMaterial &m : g.materials)
        write_material(w, m);
    if (!g.points.empty()) {
        lib3dsc_mesh mesh;
        std::memset(&mesh, 0, sizeof mesh);
        mesh.name = g.name.c_str();
        mesh.vertex_count = uint32_t(g.points.size() / 3);
        mesh.vertices = g.points.data();
        mesh.uvs = g.uvs.empty() ? nullptr : g.uvs.data();
        mesh.face_count = uint32_t(g.triangles.size() / 3);
        mesh.faces = g.triangles.data();
        mesh.face_materials = g.face_materials.empty() ? nullptr : g.face_materials.data();
        mesh.material_names = g.material_names.empty() ? nullptr : g.material_names.data();
        mesh.material_count = uint32_t(g.material_names.size());
        std::vector<uint32_t> scratch((lib3dsc_mesh_scratch_size(&mesh) + 3) / 4);
        lib3dsc_write_mesh(&w, &mesh, scratch.data(), scratch.size() * 4);
    }
    lib3dsc_write_end(&w);
    lib3dsc_write_end(&w);
}

}  // namespace

int export_capability()
{
    return Mask::IOM_VERTCOORD | Mask::IOM_FACEINDEX | Mask::IOM_FACECOLOR | Mask::IOM_WEDGTEXCOORD |
           Mask::IOM_VERTTEXCOORD;
}

ExportResult export_3ds(const std::string &path, const CMeshO &cm, int mask)
{
    ExportResult result;
    if (size_t(cm.vn) > size_t(UINT32_MAX) / 2 || size_t(cm.fn) > size_t(UINT32_MAX) / 3) {
        result.error = "the mesh is too large for a 3DS file";
        return result;
    }
    Gathered g;
    g.name = object_name(path);
    Gatherer gatherer(cm, mask);
    gatherer.gather(g);
    if (gatherer.too_many_materials()) {
        result.error = "more than 65535 distinct face colours, textures and materials (one 3DS material each)";
        return result;
    }
    std::FILE *file = std::fopen(path.c_str(), "wb");
    if (!file) {
        result.error = "cannot open " + path + " for writing";
        return result;
    }
    lib3dsc_writer w;
    lib3dsc_writer_init(&w, file_write, file_seek, file);
    write_file(w, g);
    const bool closed = std::fclose(file) == 0;
    if (lib3dsc_writer_error(&w)->code != LIB3DSC_OK || !closed) {
        char message[256];
        lib3dsc_format_error(lib3dsc_writer_error(&w), message, sizeof message);
        result.error = lib3dsc_writer_error(&w)->code != LIB3DSC_OK ? std::string(message)
                                                                     : "cannot write " + path;
        std::remove(path.c_str());
        return result;
    }
    const size_t nv = g.points.size() / 3, nf = g.triangles.size() / 3;
    if (g.seam_copies)
        result.notes.push_back(std::to_string(g.seam_copies) +
                               " vertices written again for a second texture coordinate (3DS has one per vertex)");
    if (nv > max_part || nf > max_part)
        result.notes.push_back(std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces: written as objects " +
                               g.name + ".1, " + g.name + ".2, ... of at most 65535 vertices and faces each");
    result.ok = true;
    return result;
}

}  // namespace lib3dsc::meshlab
