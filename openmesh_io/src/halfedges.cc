// SPDX-License-Identifier: BSD-3-Clause
#include "halfedges.hpp"

#include <array>
#include <utility>

namespace lib3dsc::openmesh {

void HalfedgeBuilder::number_edges(const std::vector<Triangle>& faces, size_t vertex_count)
{
    // Bucket every corner's edge by its lower vertex; a bucket holds that
    // vertex's edges to higher vertices, a handful.
    bucket_start_.assign(vertex_count + 1, 0);
    for (const Triangle& t : faces)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = t.v[k], b = t.v[(k + 1) % 3];
            ++bucket_start_[(a < b ? a : b) + 1];
        }
    for (size_t v = 0; v < vertex_count; ++v)
        bucket_start_[v + 1] += bucket_start_[v];
    bucket_size_.assign(vertex_count, 0);
    buckets_.resize(3 * faces.size());
    edge_from_.clear();
    edge_to_.clear();
    corner_halfedge_.resize(3 * faces.size());
    corner_new_.assign(faces.size(), 0);

    for (size_t f = 0; f < faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = faces[f].v[k], b = faces[f].v[(k + 1) % 3];
            const uint32_t lo = a < b ? a : b, hi = a ^ b ^ lo;
            const uint32_t first = bucket_start_[lo], count = bucket_size_[lo];
            uint32_t& h = corner_halfedge_[3 * f + size_t(k)];
            uint32_t i = first;
            while (i < first + count && buckets_[i].upper != hi)
                ++i;
            if (i < first + count) {
                h = a == lo ? buckets_[i].halfedge : buckets_[i].halfedge ^ 1u;
            } else {
                const uint32_t e = uint32_t(edge_from_.size());
                edge_from_.push_back(a);
                edge_to_.push_back(b);
                h = 2 * e;
                buckets_[i] = BucketEntry{hi, a == lo ? h : h ^ 1u};
                ++bucket_size_[lo];
                corner_new_[f] = uint8_t(corner_new_[f] | (1u << k));
            }
        }
}

bool HalfedgeBuilder::build(const std::vector<Triangle>& faces, size_t vertex_count)
{
    number_edges(faces, vertex_count);
    const size_t halfedges = 2 * edge_from_.size();
    next_.assign(halfedges, none);
    prev_.assign(halfedges, none);
    in_face_.assign(halfedges, 0);
    out_.assign(vertex_count, none);
    for (size_t f = 0; f < faces.size(); ++f)
        if (!add(faces[f], f))
            return false;
    for (size_t h = 0; h < halfedges; ++h)
        if (next_[h] == none)
            return false;
    return true;
}

// One face, as add_face takes it.  Every read below sees the mesh before
// this face: the new links are collected and stored at the end, in order
// (a later link to the same halfedge wins), as add_face does.
bool HalfedgeBuilder::add(const Triangle& t, size_t f)
{
    const uint32_t* h = &corner_halfedge_[3 * f];
    const unsigned fresh = corner_new_[f];
    auto is_new = [fresh](int k) { return (fresh >> k) & 1u; };

    // Refused: a corner with no gap left around it, or an edge that has a
    // face on this side already.
    for (int k = 0; k < 3; ++k)
        if (!boundary_vertex(t.v[k]) || (!is_new(k) && in_face_[h[k]]))
            return false;

    std::array<std::pair<uint32_t, uint32_t>, 18> links;
    size_t n_links = 0;
    auto link = [&](uint32_t from, uint32_t to) { links[n_links++] = {from, to}; };

    // Two old edges meeting at a corner, not yet consecutive on the
    // boundary: what lies between them moves to another gap around the
    // vertex, the first boundary halfedge met turning from the second edge.
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        if (is_new(k) || is_new(k1))
            continue;
        const uint32_t in = h[k], out = h[k1];
        if (next_[in] == out)
            continue;
        uint32_t gap_in = out ^ 1u;
        size_t steps = 0;
        do {
            if (next_[gap_in] == none || ++steps > next_.size())
                return false;
            gap_in = next_[gap_in] ^ 1u;
        } while (in_face_[gap_in]);
        if (gap_in == in)
            return false;  // no other gap
        link(gap_in, next_[in]);
        link(prev_[out], next_[gap_in]);
        link(in, out);
    }

    // The boundary around each corner, and the halfedge its vertex keeps.
    bool recheck[3] = {false, false, false};
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        const uint32_t v = t.v[k1], in = h[k], out = h[k1];
        const uint32_t outer_in = out ^ 1u, outer_out = in ^ 1u;
        if (is_new(k) && is_new(k1)) {
            if (out_[v] == none) {
                out_[v] = outer_out;
                link(outer_in, outer_out);
            } else {
                const uint32_t gap_out = out_[v];
                link(prev_[gap_out], outer_out);
                link(outer_in, gap_out);
            }
            link(in, out);
        } else if (is_new(k)) {
            link(prev_[out], outer_out);
            out_[v] = outer_out;
            link(in, out);
        } else if (is_new(k1)) {
            link(outer_in, next_[in]);
            out_[v] = next_[in];
            link(in, out);
        } else {
            recheck[k1] = out_[v] == out;
        }
        in_face_[in] = 1;
    }

    for (size_t i = 0; i < n_links; ++i) {
        next_[links[i].first] = links[i].second;
        prev_[links[i].second] = links[i].first;
    }
    for (int k = 0; k < 3; ++k)
        if (recheck[k])
            boundary_outgoing(t.v[k]);
    return true;
}

// The vertex's outgoing halfedge now has a face: keep the first boundary
// one met turning clockwise, if there is one.
void HalfedgeBuilder::boundary_outgoing(uint32_t v)
{
    const uint32_t start = out_[v];
    uint32_t h = start;
    do {
        if (!in_face_[h]) {
            out_[v] = h;
            return;
        }
        h = next_[h ^ 1u];
    } while (h != start && h != none);
}

size_t HalfedgeBuilder::emit(OpenMesh::IO::BaseImporter& importer, size_t vertex_base) const
{
    using OpenMesh::HalfedgeHandle;
    using OpenMesh::VertexHandle;
    const int h0 = int(2 * importer.n_edges()), v0 = int(vertex_base);
    for (size_t e = 0; e < edge_from_.size(); ++e)
        importer.add_edge(VertexHandle(v0 + int(edge_from_[e])), VertexHandle(v0 + int(edge_to_[e])));
    const size_t first_face = importer.n_faces();
    for (size_t f = 0; f < corner_new_.size(); ++f) {
        const uint32_t* h = &corner_halfedge_[3 * f];
        // add_face's face halfedge: the one from the last corner
        const OpenMesh::FaceHandle fh = importer.add_face(HalfedgeHandle(h0 + int(h[2])));
        for (int k = 0; k < 3; ++k)
            importer.set_face(HalfedgeHandle(h0 + int(h[k])), fh);
    }
    for (size_t h = 0; h < next_.size(); ++h)
        importer.set_next(HalfedgeHandle(h0 + int(h)), HalfedgeHandle(h0 + int(next_[h])));
    for (size_t v = 0; v < out_.size(); ++v)
        if (out_[v] != none)
            importer.set_halfedge(VertexHandle(v0 + int(v)), HalfedgeHandle(h0 + int(out_[v])));
    return first_face;
}

}  // namespace lib3dsc::openmesh
