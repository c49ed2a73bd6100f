// SPDX-License-Identifier: BSD-3-Clause
// glTF import: a glTF mesh's primitives as one 3DS object's geometry
// (vertices welded by position and UV, triangles, per-face materials,
// smoothing groups from the normals).
#include <tiny_gltf.h>

#include <cstring>
#include <tuple>
#include <unordered_map>

#include "import_internal.hpp"
#include "lib3dsc/smoothing.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

struct WeldKey {
    std::array<uint64_t, 5> bits;
    bool operator==(const WeldKey &o) const { return bits == o.bits; }
};
struct WeldHash {
    size_t operator()(const WeldKey &k) const
    {
        uint64_t h = 1469598103934665603ull;
        for (uint64_t b : k.bits)
            h = (h ^ b) * 1099511628211ull + (h >> 29);
        return size_t(h);
    }
};
uint64_t bits_of(double v)
{
    if (v == 0)
        v = 0;   // -0 and 0 weld
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

int attribute(const tinygltf::Primitive &p, const char *name)
{
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

}  // namespace

MeshGeometry mesh_geometry(ImportState &st, int mesh_index)
{
    MeshGeometry g;
    const tinygltf::Mesh &mesh = st.model.meshes[size_t(mesh_index)];
    const std::string label = "mesh " + std::to_string(mesh_index) + " '" + mesh.name + "'";
    std::unordered_map<WeldKey, uint32_t, WeldHash> weld;
    // per attribute set (POSITION, NORMAL, TEXCOORD_0): each raw vertex's welded index and normal
    struct Raw {
        std::vector<uint32_t> welded;
        std::vector<double> normals;
    };
    std::map<std::tuple<int, int, int>, Raw> raws;
    bool any_uv = false;
    for (const tinygltf::Primitive &p : mesh.primitives)
        any_uv = any_uv || attribute(p, "TEXCOORD_0") >= 0;
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const tinygltf::Primitive &p = mesh.primitives[pi];
        const std::string where = label + " primitive " + std::to_string(pi);
        if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            st.result.warnings.push_back(where + ": points or lines (mode " + std::to_string(p.mode) +
                                         ") have no 3DS form; skipped");
            continue;
        }
        if (!p.targets.empty())
            st.warn_once("morph", "morph targets are not imported: the geometry is the rest pose (" + where + ")");
        if (attribute(p, "COLOR_0") >= 0)
            st.warn_once("color", "vertex colours are not imported (3DS has none): " + where);
        if (attribute(p, "JOINTS_0") >= 0)
            st.warn_once("skin", "skins are not imported: the geometry is the rest pose (" + where + ")");
        const int pos_a = attribute(p, "POSITION"), nrm_a = attribute(p, "NORMAL"), uv_a = attribute(p, "TEXCOORD_0");
        std::string error;
        if (pos_a < 0) {
            st.result.warnings.push_back(where + ": no POSITION; skipped");
            continue;
        }
        auto key = std::make_tuple(pos_a, nrm_a, uv_a);
        auto found = raws.find(key);
        if (found == raws.end()) {
            std::vector<double> pos, nrm, uv;
            int nc = 0;
            bool ok = read_accessor(st.model, pos_a, pos, nc, error) && nc == 3;
            size_t n = pos.size() / 3;
            if (ok && nrm_a >= 0)
                ok = read_accessor(st.model, nrm_a, nrm, nc, error) && nc == 3 && nrm.size() == pos.size();
            if (ok && uv_a >= 0)
                ok = read_accessor(st.model, uv_a, uv, nc, error) && nc == 2 && uv.size() == 2 * n;
            if (!ok) {
                st.result.warnings.push_back(where + ": " + (error.empty() ? "attributes of the wrong type or count" : error) +
                                             "; skipped");
                continue;
            }
            Raw raw;
            raw.normals = std::move(nrm);
            raw.welded.resize(n);
            for (size_t v = 0; v < n; ++v) {
                double u = uv.empty() ? 0.0 : uv[2 * v], t = uv.empty() ? 0.0 : 1.0 - uv[2 * v + 1];   // V flipped
                WeldKey k{{bits_of(pos[3 * v]), bits_of(pos[3 * v + 1]), bits_of(pos[3 * v + 2]), bits_of(u), bits_of(t)}};
                auto ins = weld.emplace(k, uint32_t(g.points.size() / 3));
                if (ins.second) {
                    g.points.insert(g.points.end(), {pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]});
                    if (any_uv)
                        g.uvs.insert(g.uvs.end(), {float(u), float(t)});
                }
                raw.welded[v] = ins.first->second;
            }
            found = raws.emplace(key, std::move(raw)).first;
        }
        const Raw &raw = found->second;
        const size_t n = raw.welded.size();
        std::vector<uint32_t> idx;
        if (p.indices >= 0) {
            if (!read_indices(st.model, p.indices, idx, error)) {
                st.result.warnings.push_back(where + ": " + error + "; skipped");
                continue;
            }
        } else {
            idx.resize(n);
            for (size_t i = 0; i < n; ++i)
                idx[i] = uint32_t(i);
        }
        bool in_range = true;
        for (uint32_t i : idx)
            in_range = in_range && i < n;
        if (!in_range) {
            st.result.warnings.push_back(where + ": an index past its " + std::to_string(n) + " vertices; skipped");
            continue;
        }
        int32_t material = -1;
        if (p.material >= 0 && size_t(p.material) < st.material_of.size())
            material = st.material_of[size_t(p.material)];
        auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
            for (uint32_t r : {a, b, c}) {
                g.corners.push_back(raw.welded[r]);
                for (int k = 0; k < 3; ++k)
                    g.normals.push_back(raw.normals.empty() ? 0.0f : float(raw.normals[size_t(r) * 3 + size_t(k)]));
            }
            g.has_normal.push_back(raw.normals.empty() ? 0 : 1);
            g.face_material.push_back(material);
        };
        if (p.mode == TINYGLTF_MODE_TRIANGLES) {
            for (size_t i = 0; i + 2 < idx.size(); i += 3)
                add(idx[i], idx[i + 1], idx[i + 2]);
        } else if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (size_t i = 0; i + 2 < idx.size(); ++i)
                if (i % 2 == 0)
                    add(idx[i], idx[i + 1], idx[i + 2]);
                else
                    add(idx[i + 1], idx[i], idx[i + 2]);
        } else {
            for (size_t i = 1; i + 1 < idx.size(); ++i)
                add(idx[0], idx[i], idx[i + 1]);
        }
    }
    g.ok = true;
    return g;
}

Mesh scene_mesh(ImportState &st, const MeshGeometry &g, const std::string &name, const Mat4 &to_stored,
                const std::array<float, 12> &matrix, bool rewind)
{
    (void)st;
    Mesh m;
    m.name = name;
    const size_t nv = g.points.size() / 3, nf = g.corners.size() / 3;
    m.points.resize(nv * 3);
    for (size_t v = 0; v < nv; ++v) {
        std::array<double, 3> p = mat4_apply(to_stored, {{g.points[3 * v], g.points[3 * v + 1], g.points[3 * v + 2]}});
        for (size_t k = 0; k < 3; ++k)
            m.points[3 * v + k] = float(p[k]);
    }
    m.uvs = g.uvs;
    m.faces.resize(nf);
    const bool wide = nv > 65535;
    if (wide)
        m.wide_corners.resize(nf * 3);
    for (size_t f = 0; f < nf; ++f) {
        uint32_t a = g.corners[3 * f], b = g.corners[3 * f + 1], c = g.corners[3 * f + 2];
        if (rewind)
            std::swap(b, c);
        m.faces[f] = Face{uint16_t(a), uint16_t(b), uint16_t(c), 7};
        if (wide) {
            m.wide_corners[3 * f] = a;
            m.wide_corners[3 * f + 1] = b;
            m.wide_corners[3 * f + 2] = c;
        }
    }
    m.face_material = g.face_material;
    m.smoothing.assign(nf, 0);
    m.has_smoothing = true;
    bool any_normal = false;
    for (uint8_t h : g.has_normal)
        any_normal = any_normal || h;
    if (any_normal) {
        SmoothingGroups s = smoothing_from_normals(nv, g.corners, g.normals);
        for (size_t f = 0; f < nf; ++f)
            m.smoothing[f] = g.has_normal[f] ? s.masks[f] : 0u;
        if (s.shared)
            st.result.warnings.push_back("object '" + name + "': " + std::to_string(s.regions) +
                                         " smooth clusters need more than 32 smoothing groups; " +
                                         std::to_string(s.shared) + " share a group with a neighbour");
    }
    m.matrix = matrix;
    m.has_matrix = true;
    return m;
}

}  // namespace gltf
}  // namespace lib3dsc
