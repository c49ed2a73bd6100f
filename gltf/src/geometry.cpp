// SPDX-License-Identifier: BSD-3-Clause
#include "geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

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

double det3(const Mat4 &m)
{
    return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
           m[2] * (m[4] * m[9] - m[5] * m[8]);
}

// The mesh with bake applied to its vertices, wound the other way where
// bake mirrors (glTF turns the winding by the nodes' determinants only).
Mesh baked_copy(const Mesh &mesh, const Mat4 &bake)
{
    Mesh b = mesh;
    for (size_t i = 0; i + 2 < b.points.size(); i += 3) {
        std::array<double, 3> p = mat4_apply(bake, {{mesh.points[i], mesh.points[i + 1], mesh.points[i + 2]}});
        for (size_t k = 0; k < 3; ++k)
            b.points[i + k] = float(p[k]);
    }
    if (det3(bake) < 0)
        for (Face &f : b.faces)
            std::swap(f.b, f.c);
    return b;
}

}  // namespace

MeshFrame mesh_frame(const std::array<float, 12> &mesh_matrix)
{
    MeshFrame f;
    const Mat4 a = mesh_vertex_transform(mat4_identity(), {{0, 0, 0}}, mesh_matrix);
    // A = T R S: the scales are the column lengths (x negative where A mirrors),
    // R what is left; it must be a rotation for A to be a TRS.
    Mat4 r = mat4_identity();
    double worst = 0;
    for (size_t c = 0; c < 3; ++c) {
        double len = std::sqrt(a[c] * a[c] + a[4 + c] * a[4 + c] + a[8 + c] * a[8 + c]);
        double s = c == 0 && det3(a) < 0 ? -len : len;
        f.trs.scale[c] = s;
        for (size_t row = 0; row < 3; ++row)
            r[row * 4 + c] = s != 0 ? a[row * 4 + c] / s : (row == c);
    }
    for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < 3; ++j) {
            double dot = r[i] * r[j] + r[4 + i] * r[4 + j] + r[8 + i] * r[8 + j];
            worst = std::max(worst, std::fabs(dot - (i == j ? 1.0 : 0.0)));
        }
    if (!(worst <= 1e-6) || f.trs.scale[0] == 0 || f.trs.scale[1] == 0 || f.trs.scale[2] == 0) {
        f.baked = true;
        f.bake = a;
        f.trs = Trs();
        return f;
    }
    f.trs.translation = {{a[3], a[7], a[11]}};
    f.trs.rotation = matrix_rotation(r);
    return f;
}

MeshTable::MeshTable(Document &doc, const Scene &scene, const std::vector<bool> &bake_first)
    : doc_(doc), scene_(scene), index_(scene.meshes.size(), {{-2, -2}})
{
    for (size_t i = 0; i < scene.meshes.size(); ++i)
        index(i, i < bake_first.size() && bake_first[i]);
}

int MeshTable::index(size_t i, bool baked)
{
    int &slot = index_[i][baked ? 1 : 0];
    if (slot != -2)
        return slot;
    const Mesh &mesh = scene_.meshes[i];
    if (mesh.faces.empty())
        return slot = -1;
    if (!baked) {
        doc_.meshes.push(one_mesh(doc_, mesh, scene_.materials.size(), sn_));
    } else {
        json::Value m = one_mesh(doc_, baked_copy(mesh, mesh_frame(mesh.matrix).bake), scene_.materials.size(), sn_);
        std::vector<double> matrix(mesh.matrix.begin(), mesh.matrix.end());
        m["extras"]["baked_mesh_matrix"] = json::Value::numbers(matrix.data(), matrix.size());
        doc_.meshes.push(std::move(m));
    }
    return slot = int(doc_.meshes.size() - 1);
}

}  // namespace gltf
}  // namespace lib3dsc
