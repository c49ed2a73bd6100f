// SPDX-License-Identifier: BSD-3-Clause
#include "drawn_scene.hpp"

#include <new>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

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

// The faces as uint32 a b c (b and c swapped where mirrored), into out[3 * faces].
void convert_faces(const lib3dsc::Mesh &src, bool mirrored, uint32_t *out)
{
    for (const lib3dsc::Face &f : src.faces) {
        *out++ = f.a;
        *out++ = mirrored ? f.c : f.b;
        *out++ = mirrored ? f.b : f.c;
    }
}

void copy_edge_flags(const lib3dsc::Mesh &src, uint16_t *out)
{
    for (const lib3dsc::Face &f : src.faces)
        *out++ = f.flags;
}

}  // namespace

Block::Block(size_t bytes)
{
    if (bytes == 0)
        return;
    constexpr size_t huge = size_t(2) << 20;
    bytes = (bytes + huge - 1) & ~(huge - 1);
    data_ = static_cast<char *>(::operator new(bytes, std::align_val_t(huge)));
    // hints, ignored where the kernel lacks them
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(data_, bytes, MADV_HUGEPAGE);
#endif
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    // every page gets written: fault them in at once (on 4 KiB pages 160 ms, not 260, here)
    madvise(data_, bytes, MADV_POPULATE_WRITE);
#endif
}

Block::~Block()
{
    if (data_)
        ::operator delete(data_, std::align_val_t(size_t(2) << 20));
}

namespace {

// Each mesh's vectors moved out (the emptied Mesh keeps its forms for a write).
void as_stored(DrawnScene &d)
{
    auto &meshes = d.scene.meshes;
    d.meshes.resize(meshes.size());
    // every mesh's faces and edge flags in one block, as a keyframer read's (fresh pages cost)
    BlockPlan plan;
    std::vector<std::pair<size_t, size_t>> at(meshes.size());
    for (size_t i = 0; i < meshes.size(); ++i) {
        const size_t nf = meshes[i].faces.size();
        at[i] = {plan.take(nf * 3 * sizeof(uint32_t)), plan.take(nf * sizeof(uint16_t))};
    }
    d.block = std::make_unique<Block>(plan.bytes);
    char *base = d.block->data();
    for (size_t i = 0; i < meshes.size(); ++i) {
        lib3dsc::Mesh &src = meshes[i];
        OutMesh &o = d.meshes[i];
        o.mesh_index = static_cast<uint32_t>(i);
        o.matrix = mesh_matrix(src);
        take_object(src, o);
        auto *faces = reinterpret_cast<uint32_t *>(base + at[i].first);
        auto *flags = reinterpret_cast<uint16_t *>(base + at[i].second);
        convert_faces(src, false, faces);
        copy_edge_flags(src, flags);
        o.drawn_faces = faces;
        o.drawn_edge_flags = flags;
        o.face_count = src.faces.size();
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
    // Drawings of one mesh share its edge flags, and its faces where wound alike.
    struct Shared {
        bool wanted[2] = {false, false};   // [mirrored]
        size_t faces[2] = {0, 0};          // their offsets in the block
        size_t edge_flags = 0;
    };
    std::vector<Shared> shared(meshes.size());
    struct Placing {
        OutMesh *drawing;
        size_t at;
    };
    std::vector<Placing> placing;
    d.meshes.reserve(at.drawn.size());
    for (const lib3dsc::DrawnInstance &di : at.drawn) {
        if (di.hidden)
            continue;
        d.meshes.emplace_back();
        OutMesh &o = d.meshes.back();
        o.mesh_index = di.mesh;
        o.node = di.node;
        o.instance = di.instance;
        o.mirrored = di.mirrors;
        o.matrix = di.transform;
        o.stored_points = di.transform == identity;
        take_object(meshes[di.mesh], o);
        o.stored_arrays = true;
        shared[di.mesh].wanted[o.mirrored] = true;
    }
    BlockPlan plan;
    for (OutMesh &o : d.meshes)
        if (!o.stored_points)
            placing.push_back({&o, plan.take(meshes[o.mesh_index].points.size() / 3 * 3 * sizeof(float))});
    for (size_t m = 0; m < shared.size(); ++m) {
        Shared &sh = shared[m];
        const size_t nf = meshes[m].faces.size();
        for (int w = 0; w < 2; ++w)
            if (sh.wanted[w])
                sh.faces[w] = plan.take(nf * 3 * sizeof(uint32_t));
        if (sh.wanted[0] || sh.wanted[1])
            sh.edge_flags = plan.take(nf * sizeof(uint16_t));
    }
    d.block = std::make_unique<Block>(plan.bytes);
    char *base = d.block->data();
    // (on two threads these copies measured no faster: the fresh pages are what costs)
    for (const Placing &p : placing) {
        const lib3dsc::Mesh &src = meshes[p.drawing->mesh_index];
        float *out = reinterpret_cast<float *>(base + p.at);
        lib3dsc::place_points(src.points.data(), src.points.size() / 3, p.drawing->matrix, out);
        p.drawing->drawn_points = out;
    }
    for (size_t m = 0; m < shared.size(); ++m) {
        const Shared &sh = shared[m];
        for (int w = 0; w < 2; ++w)
            if (sh.wanted[w])
                convert_faces(meshes[m], w == 1, reinterpret_cast<uint32_t *>(base + sh.faces[w]));
        if (sh.wanted[0] || sh.wanted[1])
            copy_edge_flags(meshes[m], reinterpret_cast<uint16_t *>(base + sh.edge_flags));
    }
    for (OutMesh &o : d.meshes) {
        const Shared &sh = shared[o.mesh_index];
        o.drawn_faces = reinterpret_cast<const uint32_t *>(base + sh.faces[o.mirrored]);
        o.drawn_edge_flags = reinterpret_cast<const uint16_t *>(base + sh.edge_flags);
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
