// SPDX-License-Identifier: BSD-3-Clause
#include "drawn_scene.hpp"

#include <utility>

namespace lib3dsc_py {
namespace {

// The mesh matrix (3 axes, origin) as a row-major 4x4 acting on columns.
std::array<double, 16> mesh_matrix(const lib3dsc::Mesh &m)
{
    const auto &a = m.matrix;
    return {{a[0], a[3], a[6], a[9], a[1], a[4], a[7], a[10], a[2], a[5], a[8], a[11], 0, 0, 0, 1}};
}

// The object's name and flags, and whether it has UVs.
void take_object(const lib3dsc::Mesh &src, OutMesh &out)
{
    out.name = src.name;
    out.hidden = src.hidden;
    out.object = src.object;
    out.has_uv = !src.uvs.empty();
}

// The faces as uint32 a b c (b and c swapped where mirrored), their flags apart.
void convert_faces(const lib3dsc::Mesh &src, bool mirrored, OutMesh &out)
{
    const size_t n = src.faces.size();
    out.faces.resize(n * 3);
    out.edge_flags.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const lib3dsc::Face &f = src.faces[i];
        out.faces[i * 3] = f.a;
        out.faces[i * 3 + 1] = mirrored ? f.c : f.b;
        out.faces[i * 3 + 2] = mirrored ? f.b : f.c;
        out.edge_flags[i] = f.flags;
    }
}

// Each mesh's vectors moved out (the emptied Mesh keeps its forms for a write).
void as_stored(DrawnScene &d)
{
    auto &meshes = d.scene.meshes;
    d.meshes.resize(meshes.size());
    for (size_t i = 0; i < meshes.size(); ++i) {
        lib3dsc::Mesh &src = meshes[i];
        OutMesh &o = d.meshes[i];
        o.mesh_index = static_cast<uint32_t>(i);
        o.matrix = mesh_matrix(src);
        take_object(src, o);
        convert_faces(src, false, o);
        std::vector<lib3dsc::Face>().swap(src.faces);
        o.uv = std::move(src.uvs);
        o.smoothing = std::move(src.smoothing);
        o.face_material = std::move(src.face_material);
        o.points = std::move(src.points);
    }
}

void placed(DrawnScene &d, const ReadRequest &req)
{
    auto &meshes = d.scene.meshes;
    lib3dsc::Placer placer(d.scene);
    lib3dsc::PlaceOptions po;
    po.frame = req.frame;
    lib3dsc::Placement at = placer.place(po);
    d.frame = at.frame;
    d.placement_warnings = at.warnings;
    for (const std::string &w : placer.warnings())
        d.placement_warnings.push_back(w);
    const lib3dsc::Mat4 identity = lib3dsc::mat4_identity();
    // The stored meshes stay whole (a write without flatten writes them): what a
    // drawing shares with its stored mesh is left there for read-only views.
    for (const lib3dsc::DrawnInstance &di : at.drawn) {
        if (di.hidden)
            continue;
        lib3dsc::Mesh &src = meshes[di.mesh];
        d.meshes.emplace_back();
        OutMesh &o = d.meshes.back();
        o.mesh_index = di.mesh;
        o.node = di.node;
        o.instance = di.instance;
        o.mirrored = di.mirrors;
        o.matrix = di.transform;
        o.stored_points = di.transform == identity;
        if (!o.stored_points)
            lib3dsc::place_points(src, di.transform, o.points);
        take_object(src, o);
        convert_faces(src, di.mirrors, o);
        o.stored_arrays = true;
    }
    // a morph can make a mesh's name differ from the node's own mesh: keep the node's
    for (OutMesh &o : d.meshes)
        if (o.node >= 0)
            o.name = d.scene.keyframer.nodes[static_cast<size_t>(o.node)].name;
}

void finish(const ReadRequest &req, DrawnScene &d)
{
    for (const lib3dsc::Mesh &m : d.scene.meshes)
        d.vertex_counts.push_back(m.vertex_count());
    if (req.keyframer)
        placed(d, req);
    else
        as_stored(d);
}

lib3dsc::ReadOptions options(const ReadRequest &req)
{
    lib3dsc::ReadOptions opt;
    opt.strict = req.strict;
    return opt;
}

}  // namespace

void read_path(const std::string &path, const ReadRequest &req, DrawnScene &out)
{
    out.result = lib3dsc::read_path(path, out.scene, options(req));
    finish(req, out);
}

void read_buffer(const void *data, size_t size, const ReadRequest &req, DrawnScene &out)
{
    out.result = lib3dsc::read_buffer(data, size, out.scene, options(req));
    finish(req, out);
}

}  // namespace lib3dsc_py
