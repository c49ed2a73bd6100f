// SPDX-License-Identifier: BSD-3-Clause
// The keyframer's node tree: ids and parents, world matrices, and where a
// node draws its mesh.  Track math is in keyframer_tracks.cpp.
#include "lib3dsc/keyframer.hpp"

#include <cmath>
#include <map>
#include <sstream>

namespace lib3dsc {

Mat4 mat4_identity() { return Mat4{{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}; }

Mat4 mat4_multiply(const Mat4 &a, const Mat4 &b)
{
    Mat4 r{};
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) {
            double s = 0;
            for (size_t k = 0; k < 4; ++k)
                s += a[i * 4 + k] * b[k * 4 + j];
            r[i * 4 + j] = s;
        }
    return r;
}

Mat4 mat4_inverse(const Mat4 &m)
{
    // Inverse of the 3x3 part by cofactors, then the translation.
    auto at = [&](size_t r, size_t c) { return m[r * 4 + c]; };
    double c00 = at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1);
    double c01 = at(1, 2) * at(2, 0) - at(1, 0) * at(2, 2);
    double c02 = at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0);
    double det = at(0, 0) * c00 + at(0, 1) * c01 + at(0, 2) * c02;
    if (det == 0 || !std::isfinite(det))
        return mat4_identity();
    double inv[3][3] = {
        {c00, at(0, 2) * at(2, 1) - at(0, 1) * at(2, 2), at(0, 1) * at(1, 2) - at(0, 2) * at(1, 1)},
        {c01, at(0, 0) * at(2, 2) - at(0, 2) * at(2, 0), at(0, 2) * at(1, 0) - at(0, 0) * at(1, 2)},
        {c02, at(0, 1) * at(2, 0) - at(0, 0) * at(2, 1), at(0, 0) * at(1, 1) - at(0, 1) * at(1, 0)}};
    Mat4 r = mat4_identity();
    for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < 3; ++j)
            r[i * 4 + j] = inv[i][j] / det;
    for (size_t i = 0; i < 3; ++i)
        r[i * 4 + 3] = -(r[i * 4 + 0] * at(0, 3) + r[i * 4 + 1] * at(1, 3) + r[i * 4 + 2] * at(2, 3));
    return r;
}

std::array<double, 3> mat4_apply(const Mat4 &m, const std::array<double, 3> &p)
{
    std::array<double, 3> r{};
    for (size_t i = 0; i < 3; ++i)
        r[i] = m[i * 4 + 0] * p[0] + m[i * 4 + 1] * p[1] + m[i * 4 + 2] * p[2] + m[i * 4 + 3];
    return r;
}

Mat4 quat_matrix(const Quat &q)
{
    double w = q.w, x = q.x, y = q.y, z = q.z;
    return Mat4{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0,
                 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0,
                 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0,
                 0, 0, 0, 1}};
}

std::vector<std::array<double, 4>> rotation_keys(const std::vector<Quat> &rotations)
{
    std::vector<std::array<double, 4>> keys;
    keys.reserve(rotations.size());
    Quat have;   // the previous key's rotation as a reader rebuilds it
    for (const Quat &q : rotations) {
        Quat conj{have.w, -have.x, -have.y, -have.z};
        Quat d = quat_multiply(q, conj);
        if (d.w < 0)
            d = Quat{-d.w, -d.x, -d.y, -d.z};   // the short way
        double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        std::array<float, 4> k{{0.0f, 0.0f, 0.0f, 1.0f}};
        if (s >= 1e-12)   // q(axis, -angle) = d: angle 2 atan2(s, w), axis -v / s
            k = {{float(2.0 * std::atan2(s, d.w)), float(-d.x / s), float(-d.y / s), float(-d.z / s)}};
        keys.push_back({{k[0], k[1], k[2], k[3]}});
        double n = std::sqrt(double(k[1]) * k[1] + double(k[2]) * k[2] + double(k[3]) * k[3]);
        if (n > 0 && k[0] != 0) {
            double h = -0.5 * double(k[0]), sh = std::sin(h) / n;
            have = quat_multiply(Quat{std::cos(h), k[1] * sh, k[2] * sh, k[3] * sh}, have);
            double len = std::sqrt(have.w * have.w + have.x * have.x + have.y * have.y + have.z * have.z);
            have = Quat{have.w / len, have.x / len, have.y / len, have.z / len};
        }
    }
    return keys;
}

namespace {

// S(sx, sy, sz) followed by T(tx, ty, tz).
Mat4 scale_then_translate(double sx, double sy, double sz, double tx, double ty, double tz)
{
    return Mat4{{sx, 0, 0, tx, 0, sy, 0, ty, 0, 0, sz, tz, 0, 0, 0, 1}};
}

Mat4 translation(double x, double y, double z) { return scale_then_translate(1, 1, 1, x, y, z); }
Mat4 scaling(double x, double y, double z) { return scale_then_translate(x, y, z, 0, 0, 0); }

std::string node_label(const KeyframerNode &n, size_t i)
{
    std::ostringstream s;
    s << "keyframer node " << i << " '" << n.name << "'";
    return s.str();
}

}  // namespace

bool KeyframerNode::draws_mesh() const
{
    return chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG && !is_dummy() && !name.empty();
}

const Track *KeyframerNode::track(uint16_t id) const
{
    const Track *found = nullptr;
    for (const Track &t : tracks)
        if (t.chunk_id == id)
            found = &t;
    return found;
}

bool Keyframer::current_frame_in_ticks() const
{
    return has_current_frame && has_segment && current_frame_raw > segment_end && current_frame_raw % 160 == 0;
}

double Keyframer::current_frame() const
{
    return current_frame_in_ticks() ? current_frame_raw / 160.0 : double(current_frame_raw);
}

KeyframerTree::KeyframerTree(const Keyframer &kf)
{
    const size_t n = kf.nodes.size();
    kind_.resize(n);
    ids_.resize(n);
    parent_.assign(n, -1);
    children_.resize(n);
    curves_.resize(n);
    std::map<uint32_t, size_t> by_id;
    for (size_t i = 0; i < n; ++i) {
        const KeyframerNode &node = kf.nodes[i];
        kind_[i] = node.chunk_id;
        ids_[i] = node.id >= 0 ? uint32_t(node.id) : uint32_t(i);   // lib3ds: sequence number unless NODE_ID
        auto ins = by_id.emplace(ids_[i], i);
        if (!ins.second)
            warnings_.push_back(node_label(node, i) + ": node id " + std::to_string(ids_[i]) +
                                " already used by node " + std::to_string(ins.first->second) +
                                "; children naming it attach to the first");
        for (uint16_t kind = LIB3DSC_CHUNK_POS_TRACK_TAG; kind <= LIB3DSC_CHUNK_HIDE_TRACK_TAG; ++kind)
            if (const Track *t = node.track(kind))
                curves_[i].emplace_back(kind, TrackCurve(*t));
    }
    for (size_t i = 0; i < n; ++i) {
        uint16_t p = kf.nodes[i].parent;
        if (p == 0xFFFF)
            continue;
        auto it = by_id.find(p);
        if (it == by_id.end())
            warnings_.push_back(node_label(kf.nodes[i], i) + ": unknown parent id " + std::to_string(p) +
                                "; placed at the root");
        else
            parent_[i] = int(it->second);
    }
    // Break every cycle at its member that comes first in the file.
    std::vector<int> state(n, 0);   // 0 unseen, 1 on the current path, 2 done
    for (size_t start = 0; start < n; ++start) {
        std::vector<size_t> path;
        int cur = int(start);
        while (cur >= 0 && state[size_t(cur)] == 0) {
            state[size_t(cur)] = 1;
            path.push_back(size_t(cur));
            cur = parent_[size_t(cur)];
        }
        if (cur >= 0 && state[size_t(cur)] == 1) {
            size_t first = size_t(cur);
            for (size_t k = path.size(); k-- > 0 && path[k] != size_t(cur);)
                first = std::min(first, path[k]);
            warnings_.push_back(node_label(kf.nodes[first], first) + ": its parent chain is a cycle; placed at the root");
            parent_[first] = -1;
        }
        for (size_t k : path)
            state[k] = 2;
    }
    for (size_t i = 0; i < n; ++i) {
        if (parent_[i] < 0)
            roots_.push_back(i);
        else
            children_[size_t(parent_[i])].push_back(i);
    }
    order_ = roots_;
    for (size_t k = 0; k < order_.size(); ++k)
        for (size_t c : children_[order_[k]])
            order_.push_back(c);
}

const TrackCurve *KeyframerTree::curve(size_t node, uint16_t id) const
{
    for (const auto &c : curves_[node])
        if (c.first == id)
            return c.second.empty() ? nullptr : &c.second;
    return nullptr;
}

NodePose KeyframerTree::evaluate_local(size_t node, double t, const EvalOptions &opt) const
{
    NodePose pose;
    auto vec3 = [&](uint16_t id, std::array<double, 3> &out) {
        if (const TrackCurve *c = curve(node, id)) {
            std::array<double, 4> v = c->value(t, opt);
            out = {{v[0], v[1], v[2]}};
            return true;
        }
        return false;
    };
    auto scalar = [&](uint16_t id, std::optional<double> &out) {
        if (const TrackCurve *c = curve(node, id))
            out = c->value(t, opt)[0];
    };
    vec3(LIB3DSC_CHUNK_POS_TRACK_TAG, pose.position);
    vec3(LIB3DSC_CHUNK_SCL_TRACK_TAG, pose.scale);
    if (const TrackCurve *c = curve(node, LIB3DSC_CHUNK_ROT_TRACK_TAG))
        pose.rotation = c->rotation(t, opt);
    std::array<double, 3> color{};
    if (vec3(LIB3DSC_CHUNK_COL_TRACK_TAG, color))
        pose.color = color;
    scalar(LIB3DSC_CHUNK_FOV_TRACK_TAG, pose.fov);
    scalar(LIB3DSC_CHUNK_ROLL_TRACK_TAG, pose.roll);
    scalar(LIB3DSC_CHUNK_HOT_TRACK_TAG, pose.hotspot);
    scalar(LIB3DSC_CHUNK_FALL_TRACK_TAG, pose.falloff);
    if (const TrackCurve *c = curve(node, LIB3DSC_CHUNK_HIDE_TRACK_TAG))
        pose.hidden = c->hidden(t);
    if (const TrackCurve *c = curve(node, LIB3DSC_CHUNK_MORPH_TRACK_TAG))
        pose.morph = c->morph(t);
    const std::array<double, 3> &p = pose.position;
    Mat4 local = translation(p[0], p[1], p[2]);
    if (kind_[node] == LIB3DSC_CHUNK_OBJECT_NODE_TAG) {
        local = mat4_multiply(local, quat_matrix(pose.rotation));
        local = mat4_multiply(local, scaling(pose.scale[0], pose.scale[1], pose.scale[2]));
    }
    pose.world = local;
    return pose;
}

std::vector<NodePose> KeyframerTree::evaluate(double t, const EvalOptions &opt) const
{
    std::vector<NodePose> poses(size());
    for (size_t i : order_) {
        poses[i] = evaluate_local(i, t, opt);
        if (parent_[i] >= 0)
            poses[i].world = mat4_multiply(poses[size_t(parent_[i])].world, poses[i].world);
    }
    return poses;
}

Mat4 mesh_matrix4(const std::array<float, 12> &m)
{
    Mat4 r = mat4_identity();
    for (size_t row = 0; row < 3; ++row)
        for (size_t col = 0; col < 4; ++col)
            r[row * 4 + col] = m[col * 3 + row];
    return r;
}

Mat4 mesh_vertex_transform(const Mat4 &world, const std::array<float, 3> &pivot, const std::array<float, 12> &mesh_matrix)
{
    Mat4 m = mesh_matrix4(mesh_matrix);
    double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                 m[2] * (m[4] * m[9] - m[5] * m[8]);
    Mat4 r = mat4_multiply(world, translation(-double(pivot[0]), -double(pivot[1]), -double(pivot[2])));
    if (det < 0)
        r = mat4_multiply(r, scaling(-1, 1, 1));
    return mat4_multiply(r, mat4_inverse(m));
}

}  // namespace lib3dsc
