// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: smoothing groups from normals, the inverse of
// smooth_normals (scene.hpp), one rule for every importer (glTF, OBJ).
//
// Input: a triangle mesh's corners (3 vertex indices per face) and a normal
// per corner, where the vertices are shared between faces wherever the
// surface is continuous (a format that splits vertices at hard edges, as
// glTF does, is welded by position and UV first).  At each vertex the corners
// whose normals agree (within `tolerance_deg`) say their faces are smooth
// there: those faces are joined into one region; faces meeting at a vertex
// with different normals are a hard edge.  Each region gets one smoothing
// bit, coloured greedily (regions in order of their first face, each the
// lowest bit none of its hard-edge neighbours has), so smooth faces share a
// bit and faces across a hard edge share none.
//
// Limits.  3DS has 32 bits: a region whose neighbours already use all 32
// takes the bit fewest of them use (`shared` counts those regions: some of
// their hard edges then smooth).  A region that meets itself across a hard
// edge (a ring of faces smooth face to face but hard where it closes) cannot
// be told apart by one bit: `self_hard` counts such vertices; they smooth.
// A mesh without normals has none to follow: its faces get mask 0
// (faceted), as glTF draws a primitive without NORMAL flat.
#ifndef LIB3DSC_SMOOTHING_HPP
#define LIB3DSC_SMOOTHING_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lib3dsc {

struct SmoothingGroups {
    std::vector<uint32_t> masks;   // one per face, a single bit each
    size_t regions = 0;            // smooth regions found
    size_t shared = 0;             // regions that had to share a bit with a neighbour
    size_t self_hard = 0;          // vertices where a region meets itself across a hard edge
};

// corners: 3 per face, each below vertex_count; normals: 9 floats per face
// (corner a, b, c), need not be unit.  Throws std::invalid_argument when a
// corner indexes past vertex_count or the sizes disagree.
SmoothingGroups smoothing_from_normals(size_t vertex_count, const std::vector<uint32_t> &corners,
                                       const std::vector<float> &normals, double tolerance_deg = 0.5);

}  // namespace lib3dsc

#endif
