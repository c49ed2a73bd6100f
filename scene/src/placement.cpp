// SPDX-License-Identifier: BSD-3-Clause
// Placement: which node draws which mesh, where, at a time (contract in
// placement.hpp).  The node tree and track math are keyframer*.cpp's.
#include "lib3dsc/placement.hpp"
#include "lib3dsc/cpu.hpp"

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

// On x86-64 with GCC (LIB3DSC_X86_AVX2), points and normals also have 4-lane AVX2 loops, taken
// at run time where the CPU has AVX2 (points 1.8x, normals 1.9x faster).  They
// use no FMA, and each value gets the scalar code's operations in its
// order: the results are the same bit for bit on every CPU.

namespace {

// p is read whole before out is written: out may be p
void place_point(const float *p, const Mat4 &t, float *out)
{
    const double x = p[0], y = p[1], z = p[2];
    for (size_t r = 0; r < 3; ++r)
        out[r] = float(t[r * 4 + 0] * x + t[r * 4 + 1] * y + t[r * 4 + 2] * z + t[r * 4 + 3]);
}

// inv: the transform's inverse; normals go by its transpose (column r of inv)
void place_normal(const float *n, const Mat4 &inv, float *out)
{
    double v[3];
    for (size_t r = 0; r < 3; ++r)
        v[r] = inv[0 * 4 + r] * n[0] + inv[1 * 4 + r] * n[1] + inv[2 * 4 + r] * n[2];
    double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (size_t r = 0; r < 3; ++r)
        out[r] = len > 0 ? float(v[r] / len) : 0.0f;
}

#ifdef LIB3DSC_X86_AVX2
// x, y and z of 4 triples, each in a vector of 4 doubles
struct Triples4 {
    __m256d x, y, z;
};

LIB3DSC_AVX2 inline Triples4 load4(const float *p)
{
    __m128 f[3];
    lib3dsc::load_triples4(p, f);
    return {_mm256_cvtps_pd(f[0]), _mm256_cvtps_pd(f[1]), _mm256_cvtps_pd(f[2])};
}

// rows[r] holds coordinate r of the 4 triples
LIB3DSC_AVX2 inline void store4(const __m128 rows[3], float *q)
{
    alignas(16) float f[3][4];
    for (size_t r = 0; r < 3; ++r)
        _mm_store_ps(f[r], rows[r]);
    for (size_t i = 0; i < 4; ++i) {
        q[3 * i] = f[0][i];
        q[3 * i + 1] = f[1][i];
        q[3 * i + 2] = f[2][i];
    }
}

// place_point on 4 points at a time.  Returns how many it placed (a
// multiple of 4).
LIB3DSC_AVX2 size_t place_points_avx2(const float *p, size_t count, const Mat4 &t, float *out)
{
    __m256d m[12];   // m[4 * r + c]: t[4 * r + c] in every lane
    for (size_t i = 0; i < 12; ++i)
        m[i] = _mm256_set1_pd(t[i]);
    size_t k = 0;
    for (; k + 4 <= count; k += 4) {
        const Triples4 in = load4(p + 3 * k);
        __m128 rows[3];
        for (size_t r = 0; r < 3; ++r)
            rows[r] = _mm256_cvtpd_ps(_mm256_add_pd(
                _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(m[4 * r], in.x), _mm256_mul_pd(m[4 * r + 1], in.y)),
                              _mm256_mul_pd(m[4 * r + 2], in.z)),
                m[4 * r + 3]));
        store4(rows, out + 3 * k);
    }
    return k;
}

// place_normal on 4 normals at a time, x, y and z each in a vector of 4
// doubles; a zero or NaN length masks the quotients to +0.  Returns how many
// it placed (a multiple of 4).
LIB3DSC_AVX2 size_t place_normals_avx2(const float *n, size_t count, const Mat4 &inv, float *out)
{
    __m256d m[9];   // m[3 * c + r]: inv[4 * c + r] in every lane
    for (size_t c = 0; c < 3; ++c)
        for (size_t r = 0; r < 3; ++r)
            m[3 * c + r] = _mm256_set1_pd(inv[4 * c + r]);
    const __m256d zero = _mm256_setzero_pd();
    size_t k = 0;
    for (; k + 4 <= count; k += 4) {
        const Triples4 in = load4(n + 3 * k);
        __m256d v[3];
        for (size_t r = 0; r < 3; ++r)
            v[r] = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(m[r], in.x), _mm256_mul_pd(m[3 + r], in.y)),
                                 _mm256_mul_pd(m[6 + r], in.z));
        const __m256d len = _mm256_sqrt_pd(_mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(v[0], v[0]), _mm256_mul_pd(v[1], v[1])), _mm256_mul_pd(v[2], v[2])));
        const __m256d nonzero = _mm256_cmp_pd(len, zero, _CMP_GT_OQ);
        __m128 rows[3];
        for (size_t r = 0; r < 3; ++r)
            rows[r] = _mm256_cvtpd_ps(_mm256_and_pd(_mm256_div_pd(v[r], len), nonzero));
        store4(rows, out + 3 * k);
    }
    return k;
}
#define AVX2_LOOP(f) f
#else
#define AVX2_LOOP(f) nullptr
#endif

using WideLoop = size_t (*)(const float *, size_t, const Mat4 &, float *);
using OneTriple = void (*)(const float *, const Mat4 &, float *);

// wide on the first triples where the CPU has AVX2, one on the rest
void place_each(const float *in, size_t count, const Mat4 &m, float *out, WideLoop wide, OneTriple one)
{
    size_t k = 0;
    if (wide && cpu_has_avx2())  // wide is null without LIB3DSC_X86_AVX2
        k = wide(in, count, m, out);
    for (; k < count; ++k)
        one(in + 3 * k, m, out + 3 * k);
}

}  // namespace

void place_points(const float *p, size_t count, const Mat4 &t, float *out)
{
    place_each(p, count, t, out, AVX2_LOOP(place_points_avx2), place_point);
}

void place_normals(const float *n, size_t count, const Mat4 &t, float *out)
{
    place_each(n, count, mat4_inverse(t), out, AVX2_LOOP(place_normals_avx2), place_normal);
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
