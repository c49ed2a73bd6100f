// SPDX-License-Identifier: BSD-3-Clause
#include "reference.hpp"

#include "lib3dsc/lib3dsc.h"

#include <cstdio>
#include <fstream>
#include <iterator>

namespace om_test {

namespace {

struct Collector {
    RefFile* ref;
    std::string material;        // MAT_ENTRY being read
    int color_rank = 0;          // of the colour kept for it: 2 as edited, 1 linear
    std::string group;           // MSH_MAT_GROUP being read
    std::string object;          // NAMED_OBJECT being read
    std::map<std::string, std::array<float, 3>> colors;
};

RefMesh* current_mesh(Collector& c)
{
    return c.ref->meshes.empty() ? nullptr : &c.ref->meshes.back();
}

void take_color(Collector& c, const lib3dsc_event* ev)
{
    const uint16_t id = ev->chunk->id;
    std::array<float, 3> rgb{};
    if (id == LIB3DSC_CHUNK_COLOR_24 || id == LIB3DSC_CHUNK_LIN_COLOR_24) {
        for (int k = 0; k < 3; ++k)
            rgb[size_t(k)] = float(ev->u.value.color_24[k]) / 255.0f;
    } else {
        for (int k = 0; k < 3; ++k)
            rgb[size_t(k)] = ev->u.value.color_f[k];
    }
    const int rank = (id == LIB3DSC_CHUNK_COLOR_24 || id == LIB3DSC_CHUNK_COLOR_F) ? 2 : 1;
    if (rank >= c.color_rank) {  // the as-edited form wins; a later one of a kind replaces
        c.color_rank = rank;
        c.colors[c.material] = rgb;
    }
}

void on_array(Collector& c, const lib3dsc_event* ev)
{
    RefMesh* m = current_mesh(c);
    const lib3dsc_array& a = ev->u.array;
    if (!m)
        return;
    switch (ev->chunk->id) {
    case LIB3DSC_CHUNK_POINT_ARRAY:
        m->points.insert(m->points.end(), a.data.f32, a.data.f32 + 3 * a.count);
        break;
    case LIB3DSC_CHUNK_TEX_VERTS:
        m->uvs.insert(m->uvs.end(), a.data.f32, a.data.f32 + 2 * a.count);
        break;
    case LIB3DSC_CHUNK_FACE_ARRAY:
        for (uint32_t i = 0; i < a.count; ++i)
            m->faces.push_back({a.data.u16[4 * i], a.data.u16[4 * i + 1], a.data.u16[4 * i + 2]});
        break;
    case LIB3DSC_CHUNK_SMOOTH_GROUP:
        m->smoothing.insert(m->smoothing.end(), a.data.u32, a.data.u32 + a.count);
        break;
    case LIB3DSC_CHUNK_MSH_MAT_GROUP:
        m->face_material.resize(m->faces.size());
        for (uint32_t i = 0; i < a.count; ++i)
            if (a.data.u16[i] < m->face_material.size())
                m->face_material[a.data.u16[i]] = c.group;
        break;
    default:
        break;
    }
}

lib3dsc_action on_event(void* user, const lib3dsc_event* ev)
{
    Collector& c = *static_cast<Collector*>(user);
    if (!ev->chunk)
        return LIB3DSC_CONTINUE;
    const uint16_t id = ev->chunk->id;
    if (ev->type == LIB3DSC_EV_VALUE && id == LIB3DSC_CHUNK_NAMED_OBJECT) {
        c.object = ev->u.value.str;
    } else if (ev->type == LIB3DSC_EV_BEGIN && id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
        c.ref->meshes.emplace_back();
        c.ref->meshes.back().name = c.object;
    } else if (ev->type == LIB3DSC_EV_BEGIN && id == LIB3DSC_CHUNK_MAT_ENTRY) {
        c.material.clear();
        c.color_rank = 0;
    } else if (ev->type == LIB3DSC_EV_END && id == LIB3DSC_CHUNK_MAT_ENTRY) {
        c.ref->defined.emplace(c.material, true);
        auto it = c.colors.find(c.material);
        c.ref->diffuse.emplace(c.material, it != c.colors.end() ? it->second
                                                                : std::array<float, 3>{});
        c.colors.clear();
    } else if (ev->type == LIB3DSC_EV_VALUE && id == LIB3DSC_CHUNK_MAT_NAME) {
        c.material = ev->u.value.str;
    } else if (ev->type == LIB3DSC_EV_VALUE && ev->chunk->parent_id == LIB3DSC_CHUNK_MAT_DIFFUSE &&
               (id == LIB3DSC_CHUNK_COLOR_24 || id == LIB3DSC_CHUNK_LIN_COLOR_24 ||
                id == LIB3DSC_CHUNK_COLOR_F || id == LIB3DSC_CHUNK_LIN_COLOR_F)) {
        take_color(c, ev);
    } else if (ev->type == LIB3DSC_EV_VALUE && id == LIB3DSC_CHUNK_MSH_MAT_GROUP) {
        c.group = ev->u.value.mat_group.name;
    } else if (ev->type == LIB3DSC_EV_ARRAY) {
        on_array(c, ev);
    }
    return LIB3DSC_CONTINUE;
}

}  // namespace

size_t RefFile::vertex_count() const
{
    size_t n = 0;
    for (const RefMesh& m : meshes)
        n += m.vertex_count();
    return n;
}

size_t RefFile::uv_count() const
{
    size_t n = 0;
    for (const RefMesh& m : meshes)
        n += m.uvs.size() / 2;
    return n;
}

bool RefFile::out_of_range(const RefMesh& m, size_t f)
{
    const auto& t = m.faces[f];
    const size_t nv = m.vertex_count();
    return t[0] >= nv || t[1] >= nv || t[2] >= nv;
}

bool RefFile::skipped(const RefMesh& m, size_t f)
{
    const auto& t = m.faces[f];
    return out_of_range(m, f) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

const std::array<float, 3>* RefFile::face_color(const RefMesh& m, size_t f) const
{
    if (f >= m.face_material.size() || m.face_material[f].empty())
        return nullptr;
    auto it = diffuse.find(m.face_material[f]);
    return it == diffuse.end() ? nullptr : &it->second;
}

RefFile parse_reference(const std::vector<uint8_t>& bytes)
{
    RefFile ref;
    Collector c;
    c.ref = &ref;
    lib3dsc_parser p;
    lib3dsc_init(&p, nullptr, on_event, &c);
    const lib3dsc_status st = lib3dsc_parse_buffer(&p, bytes.data(), bytes.size());
    ref.ok = st == LIB3DSC_OK;
    // As the scene layer: texture coordinates only when there is one per vertex.
    for (RefMesh& m : ref.meshes)
        if (m.uvs.size() != 2 * m.vertex_count())
            m.uvs.clear();
    if (!ref.ok) {
        char msg[512];
        lib3dsc_format_error(lib3dsc_last_error(&p), msg, sizeof msg);
        ref.error = msg;
    }
    return ref;
}

std::string write_obj(const RefFile& ref, const std::string& base)
{
    const std::string obj_path = base + ".obj";
    const std::string mtl_name = base.substr(base.find_last_of('/') + 1) + ".mtl";
    std::FILE* mtl = std::fopen((base + ".mtl").c_str(), "w");
    std::FILE* obj = std::fopen(obj_path.c_str(), "w");
    if (!mtl || !obj) {
        if (mtl)
            std::fclose(mtl);
        if (obj)
            std::fclose(obj);
        return std::string();
    }
    // Materials as m0, m1, ... (3DS names may hold spaces).
    std::map<std::string, int> number;
    for (const auto& [name, rgb] : ref.diffuse) {
        const int k = int(number.size());
        number[name] = k;
        std::fprintf(mtl, "newmtl m%d\nKd %.9g %.9g %.9g\n", k, double(rgb[0]), double(rgb[1]),
                     double(rgb[2]));
    }
    std::fprintf(obj, "mtllib %s\n", mtl_name.c_str());
    const bool any_uv = ref.uv_count() > 0;
    for (const RefMesh& m : ref.meshes) {
        for (size_t i = 0; i < m.vertex_count(); ++i)
            std::fprintf(obj, "v %.9g %.9g %.9g\n", double(m.points[3 * i]),
                         double(m.points[3 * i + 1]), double(m.points[3 * i + 2]));
        // One vt per vertex (zero where the mesh has none), so vt and v share indices.
        for (size_t i = 0; any_uv && i < m.vertex_count(); ++i) {
            const bool has = 2 * i + 1 < m.uvs.size();
            std::fprintf(obj, "vt %.9g %.9g\n", has ? double(m.uvs[2 * i]) : 0.0,
                         has ? double(m.uvs[2 * i + 1]) : 0.0);
        }
    }
    size_t base_index = 1;
    std::string used = "-";
    for (const RefMesh& m : ref.meshes) {
        for (size_t f = 0; f < m.faces.size(); ++f) {
            if (RefFile::out_of_range(m, f))
                continue;
            const std::string name = f < m.face_material.size() ? m.face_material[f] : "";
            auto it = number.find(name);
            const std::string mat = it == number.end() ? "none" : "m" + std::to_string(it->second);
            if (mat != used) {
                std::fprintf(obj, "usemtl %s\n", mat.c_str());
                used = mat;
            }
            std::fputc('f', obj);
            for (uint16_t v : m.faces[f]) {
                const size_t i = base_index + v;
                if (any_uv)
                    std::fprintf(obj, " %zu/%zu", i, i);
                else
                    std::fprintf(obj, " %zu", i);
            }
            std::fputc('\n', obj);
        }
        base_index += m.vertex_count();
    }
    const bool ok = std::fclose(mtl) == 0 && std::fclose(obj) == 0;
    return ok ? obj_path : std::string();
}

std::vector<uint8_t> read_bytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace om_test
