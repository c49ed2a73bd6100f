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
inline void set_unit(float *dst, const float *s)
{
    float len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (len > 0.0f) {
        dst[0] = s[0] / len;
        dst[1] = s[1] / len;
        dst[2] = s[2] / len;
    }
}

// Twice the area of face fc, as a vector: unnormalised, so larger faces weigh more.
inline void face_normal(const float *p, const Face &fc, float *n)
{
    const float *a = p + 3 * fc.a, *b = p + 3 * fc.b, *c = p + 3 * fc.c;
    const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

// Every face with mask 0: each corner is a group of its own with its face's
// normal, so the points follow from the corner counts alone, in the order the
// grouping in smooth_normals gives them (vertex by vertex, a vertex's corners
// in face order, the first keeping the vertex's index).  Sizes out itself and
// writes every element once: no zero fill first (a fifth of its time).
void faceted_normals(const Mesh &mesh, SmoothNormals &out)
{
    const size_t nv = mesh.vertex_count(), nf = mesh.faces.size();
    std::vector<uint32_t> &next = out.work.fill, &count = out.work.start;
    count.assign(nv, 0);
    for (const Face &fc : mesh.faces) {
        if (fc.a >= nv || fc.b >= nv || fc.c >= nv)
            throw std::invalid_argument("smooth_normals: face index past the vertices");
        ++count[fc.a];
        ++count[fc.b];
        ++count[fc.c];
    }
    next.resize(nv);
    size_t total = nv;
    for (size_t v = 0; v < nv; ++v) {
        next[v] = uint32_t(total);   // its next copy; count[v] != 0: its first corner is still to come
        total += count[v] ? count[v] - 1 : 0;
    }
    out.point_source.resize(total);
    out.normals.resize(3 * total);
    out.corners.resize(3 * nf);
    uint32_t *source = out.point_source.data(), *corners = out.corners.data();
    float *normals = out.normals.data();
    for (size_t v = 0; v < nv; ++v) {
        source[v] = uint32_t(v);
        if (count[v] == 0)   // unused: no face writes it
            normals[3 * v] = normals[3 * v + 1] = normals[3 * v + 2] = 0.0f;
    }
    const float *p = mesh.points.data();
    for (size_t f = 0; f < nf; ++f) {
        const Face &fc = mesh.faces[f];
        float n[3], unit[3] = {0.0f, 0.0f, 0.0f};
        face_normal(p, fc, n);
        set_unit(unit, n);
        const uint32_t corner[3] = {fc.a, fc.b, fc.c};
        for (size_t i = 0; i < 3; ++i) {
            const uint32_t v = corner[i];
            uint32_t pt = v;
            if (count[v] != 0) {
                count[v] = 0;   // the first corner keeps the vertex
            } else {
                pt = next[v]++;
                source[pt] = v;
            }
            float *dst = normals + 3 * size_t(pt);
            dst[0] = unit[0];
            dst[1] = unit[1];
            dst[2] = unit[2];
            corners[3 * f + i] = pt;
        }
    }
}

// A further point at vertex v (another group there), its normal 0 for now.
uint32_t copy_point(SmoothNormals &out, uint32_t v)
{
    const uint32_t pt = uint32_t(out.point_source.size());
    out.point_source.push_back(v);
    out.normals.insert(out.normals.end(), 3, 0.0f);
    return pt;
}

}  // namespace

void smooth_normals(const Mesh &mesh, SmoothNormals &out)
{
    const size_t nv = mesh.vertex_count();
    const size_t nf = mesh.faces.size();
    const float *p = mesh.points.data();
    bool faceted = nf > 0;
    for (size_t f = 0; f < nf && faceted; ++f)
        faceted = face_mask(mesh, f) == 0;
    if (faceted) {
        faceted_normals(mesh, out);
        return;
    }
    out.point_source.resize(nv);
    for (size_t v = 0; v < nv; ++v)
        out.point_source[v] = uint32_t(v);
    out.normals.assign(nv * 3, 0.0f);
    out.corners.resize(nf * 3);

    // Unnormalised face normals: twice the area, so larger faces weigh more.
    // A vertex whose faces all have one nonzero mask (most of them) is one
    // group: its normal is summed in face order straight into the output.
    // The others go through the corner-by-vertex grouping below.
    enum : uint8_t { unused = 0, one_group = 1, grouped = 2 };
    SmoothNormals::Work &w = out.work;
    std::vector<float> &fn = w.face_normals;
    std::vector<uint32_t> &vertex_mask = w.vertex_mask, &start = w.start, &by_vertex = w.by_vertex,
                          &fill = w.fill;
    std::vector<uint8_t> &state = w.vertex_state;
    fn.resize(nf * 3);
    vertex_mask.resize(nv);
    state.assign(nv, unused);
    for (size_t f = 0; f < nf; ++f) {
        const Face &fc = mesh.faces[f];
        if (fc.a >= nv || fc.b >= nv || fc.c >= nv)
            throw std::invalid_argument("smooth_normals: face index past the vertices");
        face_normal(p, fc, &fn[3 * f]);
        const uint32_t m = face_mask(mesh, f);
        for (uint32_t v : {fc.a, fc.b, fc.c}) {
            if (state[v] == unused && m != 0) {
                state[v] = one_group;
                vertex_mask[v] = m;
            } else if (state[v] != one_group || vertex_mask[v] != m) {
                state[v] = grouped;
            }
        }
    }
    // One-group vertices summed; the others' corners counted.
    start.assign(nv + 1, 0);
    bool any_grouped = false;
    for (size_t f = 0; f < nf; ++f) {
        const Face &fc = mesh.faces[f];
        const float *n = &fn[3 * f];
        const uint32_t corner[3] = {fc.a, fc.b, fc.c};
        for (size_t i = 0; i < 3; ++i) {
            const uint32_t v = corner[i];
            if (state[v] == one_group) {
                float *s = &out.normals[3 * size_t(v)];
                s[0] += n[0];
                s[1] += n[1];
                s[2] += n[2];
                out.corners[3 * f + i] = v;
            } else {
                ++start[v + 1];
                any_grouped = true;
            }
        }
    }
    for (size_t v = 0; v < nv; ++v) {
        if (state[v] == one_group) {
            float *s = &out.normals[3 * v];
            const float sum[3] = {s[0], s[1], s[2]};
            s[0] = s[1] = s[2] = 0.0f;
            set_unit(s, sum);
        }
    }
    if (!any_grouped)
        return;
    // The grouped vertices' corners by vertex, in face order (counting sort).
    for (size_t v = 0; v < nv; ++v)
        start[v + 1] += start[v];
    by_vertex.resize(start[nv]);
    fill.assign(start.begin(), start.end() - 1);
    for (size_t f = 0; f < nf; ++f) {
        const Face &fc = mesh.faces[f];
        const uint32_t corner[3] = {fc.a, fc.b, fc.c};
        for (uint32_t i = 0; i < 3; ++i)
            if (state[corner[i]] == grouped)
                by_vertex[fill[corner[i]]++] = uint32_t(3 * f + i);
    }

    VertexGroups g;
    for (size_t v = 0; v < nv; ++v) {
        const uint32_t first = start[v], last = start[v + 1];
        if (state[v] != grouped)
            continue;
        bool own = true;   // every corner's face has mask 0: each its own group
        for (uint32_t k = first; k < last && own; ++k)
            own = face_mask(mesh, by_vertex[k] / 3) == 0;
        if (own) {
            for (uint32_t k = first; k < last; ++k) {
                const uint32_t pt = k == first ? uint32_t(v) : copy_point(out, uint32_t(v));
                set_unit(&out.normals[3 * size_t(pt)], &fn[3 * size_t(by_vertex[k] / 3)]);
                out.corners[by_vertex[k]] = pt;
            }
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
                const uint32_t pt = k == first ? uint32_t(v) : copy_point(out, uint32_t(v));
                g.point[r] = pt;
                set_unit(&out.normals[3 * size_t(pt)], &g.sum[3 * r]);
            }
            out.corners[by_vertex[k]] = g.point[r];
        }
    }
}

}  // namespace lib3dsc
