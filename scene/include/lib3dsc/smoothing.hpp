// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: smoothing groups from normals, the inverse of
// smooth_normals (scene.hpp), one rule for every importer (glTF, OBJ).
//
// Input: a triangle mesh's corners (3 vertex indices per face) and a normal
// per corner, where the vertices are shared between faces wherever the
// surface is continuous (a format that splits vertices at hard edges, as
// glTF does, is welded by position and UV first).  At each vertex the corners
// whose normals agree (within `tolerance_deg`) form a cluster: its faces are
// smooth there and get a common bit.  Faces of different clusters at a vertex
// meet at a hard edge and may share no bit, so every cluster of the one
// conflicts with every cluster of the other.  Clusters of the same faces are
// one (one bit); a cluster of one face needs none (a face alone at each
// corner is faceted, mask 0).  The clusters are coloured greedily with the
// 32 bits, in order of their first corner (vertex order), each the lowest bit
// no conflicting cluster has; a face's mask is the OR of its clusters' bits.
// So smooth_normals (scene.hpp) of the result gives each corner the mean of
// its cluster's faces.
//
// Limits.  3DS has 32 bits: a cluster whose conflicts already use all 32
// takes the bit fewest of them use (`shared` counts those clusters: some of
// their hard edges then smooth).  Two faces smooth at one vertex and hard at
// another cannot be told apart by bits (3DS smooths by shared bits,
// whatever the vertex): `self_hard` counts such vertices; they smooth.
// So do vertices where more than 256 smooth clusters meet (counted there too),
// which keeps the work bounded on any input.
// A mesh without normals has none to follow: its faces get mask 0
// (faceted), as glTF draws a primitive without NORMAL flat.
#ifndef LIB3DSC_SMOOTHING_HPP
#define LIB3DSC_SMOOTHING_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lib3dsc {

struct SmoothingGroups {
    std::vector<uint32_t> masks;   // one per face
    size_t regions = 0;            // smooth clusters (of two faces or more) given a bit
    size_t shared = 0;             // clusters that had to take a bit a conflicting one has
    size_t self_hard = 0;          // vertices where faces smooth elsewhere meet at a hard edge
};

// corners: 3 per face, each below vertex_count; normals: 9 floats per face
// (corner a, b, c), need not be unit.  Throws std::invalid_argument when a
// corner indexes past vertex_count or the sizes disagree.
SmoothingGroups smoothing_from_normals(size_t vertex_count, const std::vector<uint32_t> &corners,
                                       const std::vector<float> &normals, double tolerance_deg = 0.5);

}  // namespace lib3dsc

#endif
