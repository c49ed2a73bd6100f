// SPDX-License-Identifier: BSD-3-Clause
// Placement: which node draws which mesh, where, at a time (contract in
// placement.hpp).  The node tree and track math are keyframer*.cpp's.
#include "lib3dsc/placement.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace lib3dsc {

namespace {

double det3(const Mat4 &m)
{
    return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
           m[2] * (m[4] * m[9] - m[5] * m[8]);
}

std::vector<MeshRef> refs_of(const std::vector<Mesh> &meshes)
{
    std::vector<MeshRef> refs;
    refs.reserve(meshes.size());
    for (const Mesh &m : meshes)
        refs.push_back(MeshRef::of(m));
    return refs;
}

}  // namespace

MeshRef MeshRef::of(const Mesh &m)
{
    MeshRef r;
    r.name = m.name;
    r.vertex_count = m.vertex_count();
    r.matrix = m.matrix;
    return r;
}

Placer::Placer(const Scene &scene) : Placer(scene.keyframer, refs_of(scene.meshes)) {}

Placer::Placer(const Keyframer &kf, std::vector<MeshRef> meshes)
    : kf_(kf), tree_(kf_), meshes_(std::move(meshes))
{
    for (size_t i = 0; i < meshes_.size(); ++i)
        by_name_.emplace(meshes_[i].name, int(i));   // the first of each name, as lib3ds
    std::vector<bool> drawn(meshes_.size(), false);
    node_mesh_.assign(kf_.nodes.size(), -1);
    for (size_t i = 0; i < kf_.nodes.size(); ++i) {
        const KeyframerNode &n = kf_.nodes[i];
        auto found = by_name_.find(n.name);
        if (n.draws_mesh() && found != by_name_.end()) {
            node_mesh_[i] = found->second;
            drawn[size_t(found->second)] = true;
        }
        for (const Track &t : n.tracks) {
            const TrackCurve *c = tree_.curve(i, t.chunk_id);
            animated_ = animated_ || (c && c->size() > 1);
        }
    }
    for (size_t i = 0; i < meshes_.size(); ++i)
        if (!drawn[i])
            undrawn_.push_back(uint32_t(i));
    frames_.has_segment = kf_.has_segment;
    if (kf_.has_segment) {
        frames_.start = kf_.segment_start;
        frames_.end = kf_.segment_end;
    }
}

Placement Placer::place(const PlaceOptions &opt) const
{
    Placement out;
    out.frame = opt.frame ? *opt.frame : frames_.start;
    EvalOptions eval;
    eval.ease = opt.ease;
    std::vector<NodePose> poses = tree_.evaluate(out.frame, eval);
    const std::map<std::string, int> &by_name = by_name_;
    for (size_t i = 0; i < kf_.nodes.size(); ++i) {
        if (node_mesh_[i] < 0)
            continue;
        const KeyframerNode &n = kf_.nodes[i];
        const NodePose &pose = poses[i];
        DrawnInstance d;
        d.node = int(i);
        d.instance = n.instance;
        d.node_mesh = d.mesh = uint32_t(node_mesh_[i]);
        const MeshRef &own = meshes_[d.node_mesh];
        if (pose.morph && !pose.morph->empty() && *pose.morph != own.name) {
            auto target = by_name.find(*pose.morph);
            if (target != by_name.end() && meshes_[size_t(target->second)].vertex_count == own.vertex_count)
                d.mesh = uint32_t(target->second);
            else
                out.warnings.push_back("node " + std::to_string(i) + " '" + n.name + "': morph target '" +
                                       *pose.morph +
                                       (target == by_name.end() ? "' is no mesh" : "' has another vertex count") +
                                       ", its own mesh drawn");
        }
        // The target's own matrix takes its stored vertices to object space,
        // where the node's matrix takes over (3D Studio morphs in object space).
        d.transform = mesh_vertex_transform(pose.world, n.pivot, meshes_[d.mesh].matrix);
        d.mirrors = det3(d.transform) < 0;
        d.hidden = pose.hidden;
        out.drawn.push_back(std::move(d));
    }
    for (uint32_t m : undrawn_) {
        DrawnInstance d;
        d.mesh = d.node_mesh = m;
        out.drawn.push_back(std::move(d));
    }
    return out;
}

void place_points(const float *p, size_t count, const Mat4 &t, float *out)
{
    for (size_t k = 0; k < 3 * count; k += 3)
        for (size_t r = 0; r < 3; ++r)
            out[k + r] = float(t[r * 4 + 0] * p[k] + t[r * 4 + 1] * p[k + 1] + t[r * 4 + 2] * p[k + 2] + t[r * 4 + 3]);
}

void place_normals(const float *n, size_t count, const Mat4 &t, float *out)
{
    const Mat4 inv = mat4_inverse(t);   // normals go by its transpose: column r of inv
    for (size_t k = 0; k < 3 * count; k += 3) {
        double v[3];
        for (size_t r = 0; r < 3; ++r)
            v[r] = inv[0 * 4 + r] * n[k] + inv[1 * 4 + r] * n[k + 1] + inv[2 * 4 + r] * n[k + 2];
        double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (size_t r = 0; r < 3; ++r)
            out[k + r] = len > 0 ? float(v[r] / len) : 0.0f;
    }
}

void place_points(const Mesh &mesh, const Mat4 &t, std::vector<float> &out)
{
    out.resize(mesh.points.size() - mesh.points.size() % 3);
    place_points(mesh.points.data(), out.size() / 3, t, out.data());
}

void place_normals(const std::vector<float> &n, const Mat4 &t, std::vector<float> &out)
{
    out.resize(n.size() - n.size() % 3);
    place_normals(n.data(), out.size() / 3, t, out.data());
}

}  // namespace lib3dsc
