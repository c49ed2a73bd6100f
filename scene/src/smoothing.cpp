// SPDX-License-Identifier: BSD-3-Clause
// Smoothing groups from per-corner normals (the rule is in smoothing.hpp).
#include "lib3dsc/smoothing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace lib3dsc {

namespace {

// Hard edges are told apart among at most this many smooth clusters meeting
// at one vertex (beyond, that vertex smooths: counted in self_hard).
constexpr size_t max_clusters_at_vertex = 256;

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

    // At each vertex, the corners' normals in clusters: the faces of one
    // cluster are smooth there and need a common bit.
    std::vector<uint32_t> cluster_of(corners.size());   // global cluster of each corner
    std::vector<uint32_t> cluster_size;
    std::vector<std::array<double, 3>> here_normal;
    std::vector<uint32_t> here_id;
    for (size_t v = 0; v < vertex_count; ++v) {
        here_normal.clear();
        here_id.clear();
        for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
            uint32_t k = by_vertex[i];
            double n[3];
            unit(&normals[size_t(k) * 3], n);
            size_t c = 0;
            for (; c < here_normal.size(); ++c) {
                const auto &m = here_normal[c];
                if (n[0] * m[0] + n[1] * m[1] + n[2] * m[2] >= cos_tol)
                    break;
            }
            if (c == here_normal.size()) {
                here_normal.push_back({{n[0], n[1], n[2]}});
                here_id.push_back(uint32_t(cluster_size.size()));
                cluster_size.push_back(0);
            }
            cluster_of[k] = here_id[c];
            ++cluster_size[here_id[c]];
        }
    }
    // Clusters of the same faces (a quad's two triangles at both ends of its
    // diagonal, say) are one smoothing relation: one bit for all of them.
    {
        std::vector<std::vector<uint32_t>> faces_of(cluster_size.size());
        for (size_t k = 0; k < corners.size(); ++k)
            if (cluster_size[cluster_of[k]] > 1)
                faces_of[cluster_of[k]].push_back(uint32_t(k / 3));
        std::map<std::vector<uint32_t>, uint32_t> first;
        std::vector<uint32_t> same(cluster_size.size());
        for (size_t c = 0; c < faces_of.size(); ++c) {
            std::sort(faces_of[c].begin(), faces_of[c].end());
            same[c] = faces_of[c].empty() ? uint32_t(c) : first.emplace(faces_of[c], uint32_t(c)).first->second;
        }
        for (uint32_t &c : cluster_of)
            c = same[c];
    }
    const size_t nc = cluster_size.size();

    // Faces of different clusters at a vertex may share no bit: every cluster
    // of the one conflicts with every cluster of the other.  A cluster with
    // one corner needs no bit of its own.
    SmoothingGroups out;
    std::vector<std::vector<uint32_t>> conflict(nc);
    std::vector<bool> live(nc, false);   // clusters still named by a corner
    for (uint32_t c : cluster_of)
        live[c] = true;
    for (size_t c = 0; c < nc; ++c)
        out.regions += live[c] && cluster_size[c] > 1;
    // Per vertex: each local cluster's faces' clusters (deduplicated), so the
    // work is clusters x clusters there, not corners x corners.
    std::vector<std::pair<uint32_t, uint32_t>> local;   // (local cluster, a cluster of one of its faces)
    std::vector<uint32_t> group_start;
    for (size_t v = 0; v < vertex_count; ++v) {
        local.clear();
        for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
            uint32_t k = by_vertex[i];
            for (uint32_t a = 0; a < 3; ++a) {
                uint32_t c = cluster_of[k / 3 * 3 + a];
                if (cluster_size[c] > 1)
                    local.push_back({cluster_of[k], c});
            }
        }
        std::sort(local.begin(), local.end());
        local.erase(std::unique(local.begin(), local.end()), local.end());
        group_start.clear();
        for (size_t i = 0; i < local.size(); ++i)
            if (i == 0 || local[i].first != local[i - 1].first)
                group_start.push_back(uint32_t(i));
        group_start.push_back(uint32_t(local.size()));
        bool self = false;
        if (group_start.size() > max_clusters_at_vertex + 1) {   // bounded work on any input
            ++out.self_hard;
            continue;
        }
        for (size_t g = 0; g + 1 < group_start.size(); ++g)
            for (size_t h = g + 1; h + 1 < group_start.size(); ++h)
                for (uint32_t i = group_start[g]; i < group_start[g + 1]; ++i)
                    for (uint32_t j = group_start[h]; j < group_start[h + 1]; ++j) {
                        uint32_t ca = local[i].second, cb = local[j].second;
                        if (ca == cb) {   // smooth elsewhere, hard here: bits cannot say both
                            self = true;
                            continue;
                        }
                        conflict[ca].push_back(cb);
                        conflict[cb].push_back(ca);
                    }
        if (self)
            ++out.self_hard;
    }
    for (std::vector<uint32_t> &c : conflict) {
        std::sort(c.begin(), c.end());
        c.erase(std::unique(c.begin(), c.end()), c.end());
    }

    // Greedy colouring in cluster order.
    std::vector<int> colour(nc, -1);
    for (size_t c = 0; c < nc; ++c) {
        if (cluster_size[c] < 2 || !live[c])
            continue;
        uint32_t used_count[32] = {};
        for (uint32_t n : conflict[c])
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
        colour[c] = pick;
    }
    out.masks.assign(nf, 0);
    for (size_t k = 0; k < corners.size(); ++k)
        if (colour[cluster_of[k]] >= 0)
            out.masks[k / 3] |= 1u << colour[cluster_of[k]];
    return out;
}

}  // namespace lib3dsc
