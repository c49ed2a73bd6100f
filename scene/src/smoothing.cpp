// SPDX-License-Identifier: BSD-3-Clause
// Smoothing groups from per-corner normals (the rule is in smoothing.hpp).
#include "lib3dsc/smoothing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace lib3dsc {

namespace {

struct Union {
    std::vector<uint32_t> up;
    explicit Union(size_t n) : up(n) { std::iota(up.begin(), up.end(), 0u); }
    uint32_t root(uint32_t a)
    {
        while (up[a] != a)
            a = up[a] = up[up[a]];
        return a;
    }
    void join(uint32_t a, uint32_t b)
    {
        a = root(a), b = root(b);
        if (a != b)
            up[std::max(a, b)] = std::min(a, b);   // the root is the region's first face
    }
};

void unit(const float *n, double out[3])
{
    double l = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
    for (int i = 0; i < 3; ++i)
        out[i] = l > 0 ? n[i] / l : 0.0;
}

}  // namespace

SmoothingGroups smoothing_from_normals(size_t vertex_count, const std::vector<uint32_t> &corners,
                                       const std::vector<float> &normals, double tolerance_deg)
{
    if (corners.size() % 3 != 0 || normals.size() != corners.size() * 3)
        throw std::invalid_argument("smoothing_from_normals: 3 corners and 9 normal values per face");
    const size_t nf = corners.size() / 3;
    for (uint32_t c : corners)
        if (c >= vertex_count)
            throw std::invalid_argument("smoothing_from_normals: a corner indexes past the vertices");
    const double cos_tol = std::cos(tolerance_deg * 3.14159265358979323846 / 180.0);

    // Corners by vertex (counting sort).
    std::vector<uint32_t> start(vertex_count + 1, 0), by_vertex(corners.size());
    for (uint32_t c : corners)
        ++start[c + 1];
    for (size_t v = 0; v < vertex_count; ++v)
        start[v + 1] += start[v];
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t k = 0; k < corners.size(); ++k)
        by_vertex[fill[corners[k]]++] = uint32_t(k);

    // At each vertex, the corners' normals in clusters; a cluster's faces are one region.
    Union regions(nf);
    std::vector<uint32_t> cluster_of(corners.size());
    std::vector<std::array<double, 3>> cluster_normal;
    std::vector<uint32_t> cluster_face;
    auto cluster_vertex = [&](size_t v) {
        cluster_normal.clear();
        cluster_face.clear();
        for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
            uint32_t k = by_vertex[i];
            double n[3];
            unit(&normals[size_t(k) * 3], n);
            size_t c = 0;
            for (; c < cluster_normal.size(); ++c) {
                const auto &m = cluster_normal[c];
                if (n[0] * m[0] + n[1] * m[1] + n[2] * m[2] >= cos_tol)
                    break;
            }
            if (c == cluster_normal.size()) {
                cluster_normal.push_back({{n[0], n[1], n[2]}});
                cluster_face.push_back(k / 3);
            }
            cluster_of[k] = uint32_t(c);
        }
    };
    for (size_t v = 0; v < vertex_count; ++v) {
        cluster_vertex(v);
        for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
            uint32_t k = by_vertex[i];
            regions.join(k / 3, cluster_face[cluster_of[k]]);
        }
    }

    // Hard-edge neighbours: regions of different clusters at a vertex.
    SmoothingGroups out;
    std::vector<uint32_t> region(nf);
    for (size_t f = 0; f < nf; ++f) {
        region[f] = regions.root(uint32_t(f));
        if (region[f] == f)
            ++out.regions;
    }
    std::vector<std::vector<uint32_t>> hard(nf);
    std::vector<std::pair<uint32_t, uint32_t>> here;   // (cluster, region)
    for (size_t v = 0; v < vertex_count; ++v) {
        cluster_vertex(v);
        here.clear();
        for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
            uint32_t k = by_vertex[i];
            here.push_back({cluster_of[k], region[k / 3]});
        }
        std::sort(here.begin(), here.end());
        here.erase(std::unique(here.begin(), here.end()), here.end());
        bool self = false;
        for (size_t a = 0; a < here.size(); ++a)
            for (size_t b = a + 1; b < here.size(); ++b) {
                if (here[a].first == here[b].first)
                    continue;
                if (here[a].second == here[b].second) {
                    self = true;
                    continue;
                }
                hard[here[a].second].push_back(here[b].second);
                hard[here[b].second].push_back(here[a].second);
            }
        if (self)
            ++out.self_hard;
    }

    // Greedy colouring in order of the regions' first faces.
    std::vector<int> colour(nf, -1);
    out.masks.assign(nf, 0);
    for (size_t r = 0; r < nf; ++r) {
        if (region[r] != r)
            continue;
        uint32_t used_count[32] = {};
        for (uint32_t n : hard[r])
            if (colour[n] >= 0)
                ++used_count[colour[n]];
        int pick = -1;
        for (int b = 0; b < 32 && pick < 0; ++b)
            if (used_count[b] == 0)
                pick = b;
        if (pick < 0) {
            pick = int(std::min_element(used_count, used_count + 32) - used_count);
            ++out.shared;
        }
        colour[r] = pick;
    }
    for (size_t f = 0; f < nf; ++f)
        out.masks[f] = 1u << colour[region[f]];
    return out;
}

}  // namespace lib3dsc
