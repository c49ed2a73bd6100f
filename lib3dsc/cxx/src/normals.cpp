// SPDX-License-Identifier: BSD-3-Clause
// Smoothing-group normals and the vertex split they imply (the rule is in
// scene.hpp).  Geometry only: it reads a Mesh and needs nothing else here.
#include "lib3dsc/scene.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace lib3dsc {

namespace {

// Groups of the corners at one vertex; buffers reused from vertex to vertex.
struct VertexGroups {
    std::vector<uint32_t> mask;    // union of the members' masks (0: a faceted face)
    std::vector<uint32_t> merged;  // representative group
    std::vector<float> sum;        // 3 per group
    std::vector<uint32_t> of_corner;
    std::vector<uint32_t> point;   // output point per representative

    uint32_t root(uint32_t g) const
    {
        while (merged[g] != g)
            g = merged[g];
        return g;
    }

    uint32_t add(uint32_t m, const float *n)
    {
        uint32_t g = uint32_t(mask.size());
        mask.push_back(m);
        merged.push_back(g);
        sum.insert(sum.end(), n, n + 3);
        return g;
    }
};

uint32_t face_mask(const Mesh &m, size_t face)
{
    return face < m.smoothing.size() ? m.smoothing[face] : 0u;
}

// dst = s / |s|, or left 0 for a degenerate sum.
void set_unit(float *dst, const float *s)
{
    float len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (len > 0.0f) {
        dst[0] = s[0] / len;
        dst[1] = s[1] / len;
        dst[2] = s[2] / len;
    }
}

}  // namespace

void smooth_normals(const Mesh &mesh, SmoothNormals &out)
{
    const size_t nv = mesh.vertex_count();
    const size_t nf = mesh.faces.size();
    const float *p = mesh.points.data();
    out.point_source.resize(nv);
    for (size_t v = 0; v < nv; ++v)
        out.point_source[v] = uint32_t(v);
    out.normals.assign(nv * 3, 0.0f);
    out.corners.resize(nf * 3);

    // Unnormalised face normals: twice the area, so larger faces weigh more.
    std::vector<float> fn(nf * 3);
    std::vector<uint32_t> start(nv + 1, 0);
    for (size_t f = 0; f < nf; ++f) {
        const Face &fc = mesh.faces[f];
        if (fc.a >= nv || fc.b >= nv || fc.c >= nv)
            throw std::invalid_argument("smooth_normals: face index past the vertices");
        const float *a = p + 3 * fc.a, *b = p + 3 * fc.b, *c = p + 3 * fc.c;
        float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        fn[3 * f + 0] = e1[1] * e2[2] - e1[2] * e2[1];
        fn[3 * f + 1] = e1[2] * e2[0] - e1[0] * e2[2];
        fn[3 * f + 2] = e1[0] * e2[1] - e1[1] * e2[0];
        ++start[fc.a + 1];
        ++start[fc.b + 1];
        ++start[fc.c + 1];
    }
    // Corners by vertex (counting sort).
    for (size_t v = 0; v < nv; ++v)
        start[v + 1] += start[v];
    std::vector<uint32_t> by_vertex(nf * 3);
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (size_t f = 0; f < nf; ++f) {
            const Face &fc = mesh.faces[f];
            by_vertex[fill[fc.a]++] = uint32_t(3 * f + 0);
            by_vertex[fill[fc.b]++] = uint32_t(3 * f + 1);
            by_vertex[fill[fc.c]++] = uint32_t(3 * f + 2);
        }
    }

    VertexGroups g;
    for (size_t v = 0; v < nv; ++v) {
        const uint32_t first = start[v], last = start[v + 1];
        if (first == last)
            continue;
        // Most vertices sit inside one smoothing group: one normal, no split.
        const uint32_t m0 = face_mask(mesh, by_vertex[first] / 3);
        bool one_group = m0 != 0;
        for (uint32_t k = first + 1; k < last && one_group; ++k)
            one_group = face_mask(mesh, by_vertex[k] / 3) == m0;
        if (one_group) {
            float s[3] = {0, 0, 0};
            for (uint32_t k = first; k < last; ++k) {
                const float *n = &fn[3 * size_t(by_vertex[k] / 3)];
                s[0] += n[0];
                s[1] += n[1];
                s[2] += n[2];
                out.corners[by_vertex[k]] = uint32_t(v);
            }
            set_unit(&out.normals[3 * v], s);
            continue;
        }
        g.mask.clear();
        g.merged.clear();
        g.sum.clear();
        g.of_corner.clear();
        g.point.clear();
        for (uint32_t k = first; k < last; ++k) {
            const uint32_t face = by_vertex[k] / 3;
            const uint32_t m = face_mask(mesh, face);
            const float *n = &fn[3 * size_t(face)];
            uint32_t target = UINT32_MAX;
            if (m != 0) {
                // Live smoothing groups have disjoint masks, so at most 32.
                for (uint32_t h = 0; h < g.mask.size(); ++h) {
                    if (g.merged[h] != h || !(g.mask[h] & m))
                        continue;
                    if (target == UINT32_MAX) {
                        target = h;
                        continue;
                    }
                    g.merged[h] = target;
                    g.mask[target] |= g.mask[h];
                    for (int i = 0; i < 3; ++i)
                        g.sum[3 * target + i] += g.sum[3 * h + i];
                }
            }
            if (target == UINT32_MAX) {
                target = g.add(m, n);
            } else {
                g.mask[target] |= m;
                for (int i = 0; i < 3; ++i)
                    g.sum[3 * target + i] += n[i];
            }
            g.of_corner.push_back(target);
        }
        g.point.assign(g.mask.size(), UINT32_MAX);
        for (uint32_t k = first; k < last; ++k) {
            const uint32_t r = g.root(g.of_corner[k - first]);
            if (g.point[r] == UINT32_MAX) {
                // The first group at a vertex keeps its index; the others are copies.
                uint32_t pt = uint32_t(v);
                if (k != first) {
                    pt = uint32_t(out.point_source.size());
                    out.point_source.push_back(uint32_t(v));
                    out.normals.insert(out.normals.end(), 3, 0.0f);
                }
                g.point[r] = pt;
                set_unit(&out.normals[3 * size_t(pt)], &g.sum[3 * r]);
            }
            out.corners[by_vertex[k]] = g.point[r];
        }
    }
}

}  // namespace lib3dsc
