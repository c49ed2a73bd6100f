// SPDX-License-Identifier: BSD-3-Clause
#include "import_motion.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "lib3dsc/gltf.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

constexpr double pi = 3.14159265358979323846;

double dot4(const Quat &a, const Quat &b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

Quat normalized(const Quat &q)
{
    double n = std::sqrt(dot4(q, q));
    return n > 0 && std::isfinite(n) ? Quat{q.w / n, q.x / n, q.y / n, q.z / n} : Quat{};
}

// glTF's slerp: the short way (b negated when the dot is negative).
Quat slerp_short(const Quat &a, Quat b, double u)
{
    double d = dot4(a, b);
    if (d < 0) {
        b = Quat{-b.w, -b.x, -b.y, -b.z};
        d = -d;
    }
    double ka = 1 - u, kb = u;
    if (d < 1 - 1e-12) {
        double om = std::acos(std::min(1.0, d)), s = std::sin(om);
        ka = std::sin((1 - u) * om) / s;
        kb = std::sin(u * om) / s;
    }
    return normalized(Quat{ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z});
}

// One accessor's elements as doubles (normalized integers as glTF maps them);
// false where it cannot be read.
bool read_accessor(const tinygltf::Model &m, int index, size_t width, std::vector<double> &out, std::string &why)
{
    if (index < 0 || size_t(index) >= m.accessors.size()) {
        why = "no accessor " + std::to_string(index);
        return false;
    }
    const tinygltf::Accessor &a = m.accessors[size_t(index)];
    if (a.sparse.isSparse) {
        why = "sparse accessor " + std::to_string(index) + " (not read)";
        return false;
    }
    if (size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type))) != width) {
        why = "accessor " + std::to_string(index) + " has the wrong type";
        return false;
    }
    if (a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size()) {
        out.assign(a.count * width, 0.0);   // glTF: no buffer view means zeros
        return true;
    }
    const tinygltf::BufferView &v = m.bufferViews[size_t(a.bufferView)];
    int comp = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
    int stride = a.ByteStride(v);
    if (comp <= 0 || stride <= 0 || v.buffer < 0 || size_t(v.buffer) >= m.buffers.size()) {
        why = "accessor " + std::to_string(index) + " has a bad layout";
        return false;
    }
    const std::vector<unsigned char> &data = m.buffers[size_t(v.buffer)].data;
    size_t start = v.byteOffset + a.byteOffset, need = a.count ? (a.count - 1) * size_t(stride) + width * size_t(comp) : 0;
    if (start > data.size() || need > data.size() - start || need > v.byteLength) {
        why = "accessor " + std::to_string(index) + " runs past its buffer";
        return false;
    }
    out.resize(a.count * width);
    for (size_t e = 0; e < a.count; ++e)
        for (size_t c = 0; c < width; ++c) {
            const unsigned char *p = data.data() + start + e * size_t(stride) + c * size_t(comp);
            double x = 0;
            switch (a.componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); x = f; break; }
            case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t i; std::memcpy(&i, p, 1); x = a.normalized ? std::max(i / 127.0, -1.0) : i; break; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: x = a.normalized ? p[0] / 255.0 : p[0]; break;
            case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t i; std::memcpy(&i, p, 2); x = a.normalized ? std::max(i / 32767.0, -1.0) : i; break; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t i; std::memcpy(&i, p, 2); x = a.normalized ? i / 65535.0 : i; break; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t i; std::memcpy(&i, p, 4); x = i; break; }
            default: why = "accessor " + std::to_string(index) + " has an unknown component type"; return false;
            }
            out[e * width + c] = x;
        }
    return true;
}

V3 column(const Mat4 &m, size_t c) { return {{m[c], m[4 + c], m[8 + c]}}; }
double norm(const V3 &a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double dot(const V3 &a, const V3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Mat4 trs_matrix(const NodeTrs &n)
{
    Mat4 m = quat_matrix(normalized(n.r));
    for (size_t row = 0; row < 3; ++row) {
        for (size_t c = 0; c < 3; ++c)
            m[row * 4 + c] *= n.s[c];
        m[row * 4 + 3] = n.t[row];
    }
    return m;
}

// glTF matrices are column-major.
Mat4 node_matrix(const std::vector<double> &cm)
{
    Mat4 m = mat4_identity();
    for (size_t col = 0; col < 4; ++col)
        for (size_t row = 0; row < 3; ++row)
            m[row * 4 + col] = cm[col * 4 + row];
    return m;
}

}  // namespace

std::vector<double> SamplerKeys::at(double t) const
{
    const size_t n = times.size(), w = width, group = interpolation == Interpolation::cubic ? 3 * w : w;
    const size_t off = interpolation == Interpolation::cubic ? w : 0;   // the value within a key's group
    std::vector<double> r(w, 0.0);
    if (n == 0)
        return r;
    auto value = [&](size_t k) { return values.begin() + long(k * group + off); };
    size_t i = 0;
    double u = -1;
    if (t >= times[n - 1]) {
        i = n - 1;
    } else if (t > times[0]) {
        i = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
        u = (t - times[i]) / (times[i + 1] - times[i]);
    }
    if (u < 0 || interpolation == Interpolation::step) {
        std::copy(value(i), value(i) + long(w), r.begin());
    } else if (interpolation == Interpolation::linear && rotation) {
        auto q = [&](size_t k) { auto v = value(k); return Quat{v[3], v[0], v[1], v[2]}; };
        Quat s = slerp_short(q(i), q(i + 1), u);
        r = {s.x, s.y, s.z, s.w};
    } else if (interpolation == Interpolation::linear) {
        for (size_t c = 0; c < w; ++c)
            r[c] = (1 - u) * value(i)[long(c)] + u * value(i + 1)[long(c)];
    } else {
        double dt = times[i + 1] - times[i], u2 = u * u, u3 = u2 * u;
        double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
        const double *out_tangent = &values[i * group + 2 * w], *in_tangent = &values[(i + 1) * group];
        for (size_t c = 0; c < w; ++c)
            r[c] = h00 * value(i)[long(c)] + h10 * dt * out_tangent[c] + h01 * value(i + 1)[long(c)] +
                   h11 * dt * in_tangent[c];
    }
    if (rotation) {
        Quat q = normalized(Quat{r[3], r[0], r[1], r[2]});
        r = {q.x, q.y, q.z, q.w};
    }
    return r;
}

Motion::Motion(const tinygltf::Model &model, int animation, double fps, std::vector<std::string> &warnings)
    : model_(model), parent_(model.nodes.size(), -1), channel_(model.nodes.size(), {{-1, -1, -1}})
{
    for (size_t i = 0; i < model.nodes.size(); ++i)
        for (int c : model.nodes[i].children)
            if (c >= 0 && size_t(c) < parent_.size() && parent_[size_t(c)] < 0 && c != int(i))
                parent_[size_t(c)] = int(i);
    if (animation < 0 || size_t(animation) >= model.animations.size())
        return;
    const tinygltf::Animation &anim = model.animations[size_t(animation)];
    const std::string name = "animation '" + anim.name + "'";
    for (const tinygltf::AnimationChannel &ch : anim.channels) {
        Path path;
        if (ch.target_path == "translation")
            path = Path::translation;
        else if (ch.target_path == "rotation")
            path = Path::rotation;
        else if (ch.target_path == "scale")
            path = Path::scale;
        else
            continue;   // weights and the like: the caller warns
        if (ch.target_node < 0 || size_t(ch.target_node) >= model.nodes.size() || ch.sampler < 0 ||
            size_t(ch.sampler) >= anim.samplers.size()) {
            warnings.push_back(name + ": a channel with no node or sampler, left out");
            continue;
        }
        const tinygltf::AnimationSampler &s = anim.samplers[size_t(ch.sampler)];
        SamplerKeys k;
        k.rotation = path == Path::rotation;
        k.width = k.rotation ? 4 : 3;
        if (s.interpolation == "LINEAR" || s.interpolation.empty())
            k.interpolation = SamplerKeys::Interpolation::linear;
        else if (s.interpolation == "STEP")
            k.interpolation = SamplerKeys::Interpolation::step;
        else if (s.interpolation == "CUBICSPLINE")
            k.interpolation = SamplerKeys::Interpolation::cubic;
        else {
            warnings.push_back(name + ": interpolation '" + s.interpolation + "' unknown, channel left out");
            continue;
        }
        std::string why;
        std::vector<double> times;
        if (!read_accessor(model, s.input, 1, times, why) || !read_accessor(model, s.output, k.width, k.values, why)) {
            warnings.push_back(name + ": " + why + ", channel left out");
            continue;
        }
        size_t per = k.interpolation == SamplerKeys::Interpolation::cubic ? 3 : 1;
        bool rising = true;
        for (size_t i = 0; i < times.size(); ++i)
            rising = rising && std::isfinite(times[i]) && times[i] >= 0 && (i == 0 || times[i] > times[i - 1]);
        if (times.empty() || k.values.size() != times.size() * per * k.width || !rising) {
            warnings.push_back(name + ": a sampler whose times or outputs do not match (glTF needs rising times and "
                                      "one output per time), channel left out");
            continue;
        }
        for (double &t : times) {
            double f = std::round(t * fps);
            if (float(f / fps) == float(t))
                t = f / fps;
        }
        k.times = std::move(times);
        end_time_ = std::max(end_time_, k.times.back());
        channel_[size_t(ch.target_node)][size_t(path)] = int(keys_.size());
        keys_.push_back(std::move(k));
    }
}

const SamplerKeys *Motion::channel(int node, Path path) const
{
    int k = channel_[size_t(node)][size_t(path)];
    return k < 0 ? nullptr : &keys_[size_t(k)];
}

bool Motion::animated(int node) const
{
    const auto &c = channel_[size_t(node)];
    return c[0] >= 0 || c[1] >= 0 || c[2] >= 0;
}

bool Motion::moves(int node) const
{
    for (int n = node, depth = 0; n >= 0 && depth <= int(size()); n = parent_[size_t(n)], ++depth)
        if (animated(n))
            return true;
    return false;
}

NodeTrs Motion::local(int node, double t) const
{
    const tinygltf::Node &n = model_.nodes[size_t(node)];
    NodeTrs r;
    if (n.matrix.size() == 16) {
        Mat4 m = node_matrix(n.matrix);
        r.t = {{m[3], m[7], m[11]}};
        Mat4 unit = m;
        for (size_t c = 0; c < 3; ++c) {
            r.s[c] = norm(column(m, c));
            for (size_t row = 0; row < 3; ++row)
                unit[row * 4 + c] = r.s[c] > 0 ? m[row * 4 + c] / r.s[c] : (row == c ? 1 : 0);
        }
        r.r = matrix_rotation(unit);
    }
    if (n.translation.size() == 3)
        r.t = {{n.translation[0], n.translation[1], n.translation[2]}};
    if (n.rotation.size() == 4)
        r.r = normalized(Quat{n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]});
    if (n.scale.size() == 3)
        r.s = {{n.scale[0], n.scale[1], n.scale[2]}};
    if (const SamplerKeys *k = channel(node, Path::translation)) {
        std::vector<double> v = k->at(t);
        r.t = {{v[0], v[1], v[2]}};
    }
    if (const SamplerKeys *k = channel(node, Path::rotation)) {
        std::vector<double> v = k->at(t);
        r.r = Quat{v[3], v[0], v[1], v[2]};
    }
    if (const SamplerKeys *k = channel(node, Path::scale)) {
        std::vector<double> v = k->at(t);
        r.s = {{v[0], v[1], v[2]}};
    }
    return r;
}

Mat4 Motion::local_matrix(int node, double t) const
{
    const tinygltf::Node &n = model_.nodes[size_t(node)];
    if (n.matrix.size() == 16 && !animated(node))
        return node_matrix(n.matrix);   // exactly, shear included
    return trs_matrix(local(node, t));
}

Mat4 Motion::world(int node, double t) const
{
    Mat4 m = local_matrix(node, t);
    int depth = 0;
    for (int p = parent_[size_t(node)]; p >= 0 && depth <= int(size()); p = parent_[size_t(p)], ++depth)
        m = mat4_multiply(local_matrix(p, t), m);
    return m;
}

Mat4 z_up_matrix()
{
    Mat4 m = mat4_identity();
    m[5] = 0, m[6] = -1, m[9] = 1, m[10] = 0;
    return m;
}

Quat z_up_rotation()
{
    const double h = 0.70710678118654752;
    return Quat{h, h, 0, 0};
}

V3 z_up(const V3 &p) { return {{p[0], -p[2], p[1]}}; }

SceneBox scene_box(const Scene &scene, const Motion &motion)
{
    V3 lo{{0, 0, 0}}, hi{{0, 0, 0}};
    bool any = false;
    auto add = [&](const V3 &p) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            return;
        for (size_t k = 0; k < 3; ++k) {
            lo[k] = any ? std::min(lo[k], p[k]) : p[k];
            hi[k] = any ? std::max(hi[k], p[k]) : p[k];
        }
        any = true;
    };
    for (const Mesh &m : scene.meshes)
        for (size_t i = 0; i + 2 < m.points.size(); i += 3)
            add({{m.points[i], m.points[i + 1], m.points[i + 2]}});
    for (size_t n = 0; n < motion.size(); ++n) {
        Mat4 w = motion.world(int(n), 0.0);
        add(z_up({{w[3], w[7], w[11]}}));
    }
    SceneBox box;
    for (size_t k = 0; k < 3; ++k)
        box.centre[k] = 0.5 * (lo[k] + hi[k]);
    double d = norm({{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}});
    box.diagonal = d > 0 && std::isfinite(d) ? d : 1.0;
    return box;
}

ViewPlace view_place(const Mat4 &world, double target_distance, bool directional, const SceneBox &box)
{
    V3 x = column(world, 0), z = column(world, 2);
    double zl = norm(z), xl = norm(x);
    V3 dir = zl > 0 ? V3{{-z[0] / zl, -z[1] / zl, -z[2] / zl}} : V3{{0, 0, -1}};
    ViewPlace v;
    if (directional) {
        double d = directional_distance * box.diagonal;
        v.target = box.centre;
        v.position = {{box.centre[0] - d * dir[0], box.centre[1] - d * dir[1], box.centre[2] - d * dir[2]}};
    } else {
        v.position = {{world[3], world[7], world[11]}};
        for (size_t k = 0; k < 3; ++k)
            v.target[k] = v.position[k] + target_distance * dir[k];
    }
    // look_at with roll 0 gives right r0 and up u0; a roll turns right to r0 cos + u0 sin.
    Mat4 base = look_at(v.position, v.target, 0.0);
    if (xl > 0) {
        double c = dot(x, column(base, 0)) / xl, s = dot(x, column(base, 1)) / xl;
        v.roll = std::atan2(s, c) * 180.0 / pi;
    }
    return v;
}

Key linear_key(uint32_t frame, const std::array<double, 4> &value)
{
    Key k;
    k.frame = frame;
    k.spline_flags = LIB3DSC_KEY_CONTINUITY;
    k.continuity = -1;
    for (size_t c = 0; c < 4; ++c)
        k.value[c] = float(value[c]);
    return k;
}

Track linear_track(uint16_t chunk_id, const std::vector<uint32_t> &frames, const std::vector<std::array<double, 4>> &values)
{
    Track t;
    t.chunk_id = chunk_id;
    for (size_t i = 0; i < frames.size(); ++i)
        t.keys.push_back(linear_key(frames[i], values[i]));
    return t;
}

void set_track(KeyframerNode &node, Track track)
{
    for (Track &t : node.tracks)
        if (t.chunk_id == track.chunk_id) {
            t = std::move(track);
            return;
        }
    // 3D Studio's order: by chunk id (position, rotation, scale, ...).
    auto at = std::find_if(node.tracks.begin(), node.tracks.end(),
                           [&](const Track &t) { return t.chunk_id > track.chunk_id; });
    node.tracks.insert(at, std::move(track));
}

}  // namespace gltf
}  // namespace lib3dsc
