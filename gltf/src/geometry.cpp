// SPDX-License-Identifier: BSD-3-Clause
#include "geometry.hpp"

#include <cmath>
#include <map>

#include "lib3dsc/gltf.hpp"
#include "lib3dsc/text.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

// Non-finite values (damaged files) become 0: glTF accessors must be finite.
size_t sanitize(std::vector<float> &v)
{
    size_t bad = 0;
    for (float &x : v)
        if (!std::isfinite(x)) {
            x = 0;
            ++bad;
        }
    return bad;
}

json::Value one_mesh(Document &doc, const Mesh &mesh, size_t material_count, SmoothNormals &sn)
{
    smooth_normals(mesh, sn);
    const size_t points = sn.point_source.size();
    std::vector<float> pos(points * 3), nrm(sn.normals);
    for (size_t p = 0; p < points; ++p)
        for (size_t k = 0; k < 3; ++k)
            pos[p * 3 + k] = mesh.points[size_t(sn.point_source[p]) * 3 + k];
    size_t bad = sanitize(pos);
    // glTF normals must be unit: unused vertices and degenerate faces (0 here) get +Z.
    for (size_t p = 0; p < points; ++p) {
        float *n = &nrm[p * 3];
        double len = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
        if (!(std::fabs(len - 1.0) < 1e-3)) {
            if (len > 1e-6 && std::isfinite(len))
                n[0] = float(n[0] / len), n[1] = float(n[1] / len), n[2] = float(n[2] / len);
            else
                n[0] = 0, n[1] = 0, n[2] = 1;
        }
    }
    json::Value attributes = json::Value::object();
    attributes["POSITION"] = doc.add_floats(pos, 3, "VEC3", target_array_buffer);
    attributes["NORMAL"] = doc.add_floats(nrm, 3, "VEC3", target_array_buffer);
    if (mesh.uvs.size() == mesh.vertex_count() * 2) {
        std::vector<float> uv(points * 2);
        for (size_t p = 0; p < points; ++p) {
            uv[p * 2] = mesh.uvs[size_t(sn.point_source[p]) * 2];
            uv[p * 2 + 1] = flip_v(mesh.uvs[size_t(sn.point_source[p]) * 2 + 1]);
        }
        bad += sanitize(uv);
        attributes["TEXCOORD_0"] = doc.add_floats(uv, 2, "VEC2", target_array_buffer);
    }
    if (bad)
        doc.warn("mesh '" + to_utf8(mesh.name) + "': " + std::to_string(bad) +
                 " non-finite coordinates written as 0");

    // Faces by material, in the order of the materials' first use; -1 (or an
    // index past the table) is a primitive without material.
    std::map<int, std::vector<uint32_t>> by_material;
    std::vector<int> order;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        int m = f < mesh.face_material.size() ? mesh.face_material[f] : -1;
        if (m < 0 || size_t(m) >= material_count)
            m = -1;
        auto it = by_material.find(m);
        if (it == by_material.end()) {
            it = by_material.emplace(m, std::vector<uint32_t>()).first;
            order.push_back(m);
        }
        for (size_t k = 0; k < 3; ++k)
            it->second.push_back(sn.corners[f * 3 + k]);
    }
    json::Value primitives = json::Value::array();
    for (int m : order) {
        json::Value prim = json::Value::object();
        prim["attributes"] = attributes;
        prim["indices"] = doc.add_indices(by_material[m]);
        if (m >= 0)
            prim["material"] = m;
        primitives.push(std::move(prim));
    }
    json::Value out = json::Value::object();
    out["name"] = to_utf8(mesh.name);
    out["primitives"] = std::move(primitives);
    return out;
}

}  // namespace

std::vector<int> add_meshes(Document &doc, const Scene &scene)
{
    std::vector<int> index(scene.meshes.size(), -1);
    SmoothNormals sn;
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh &mesh = scene.meshes[i];
        if (mesh.faces.empty())
            continue;
        doc.meshes.push(one_mesh(doc, mesh, scene.materials.size(), sn));
        index[i] = int(doc.meshes.size() - 1);
    }
    return index;
}

}  // namespace gltf
}  // namespace lib3dsc
