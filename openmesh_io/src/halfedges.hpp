// SPDX-License-Identifier: BSD-3-Clause
// One mesh's halfedges, built as OpenMesh's own add_face would build them
// face by face, then handed to the importer whole.
#ifndef LIB3DSC_OPENMESH_HALFEDGES_HPP
#define LIB3DSC_OPENMESH_HALFEDGES_HPP

#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lib3dsc::openmesh {

struct Triangle {
    uint32_t v[3];  // distinct, below the mesh's vertex count
};

// PolyConnectivity::add_face reads the mesh it has built so far (which
// halfedge a vertex points at, the boundary loops) and pays a virtual call
// and a property resize per step.  The same steps on small local arrays
// give the same halfedge numbers, next links, face and vertex halfedges;
// the importer then only stores them.  Only for meshes whose every face
// add_face takes: the first face it would refuse ends build(), and the
// caller adds the mesh face by face instead (the importer copies such a
// face's vertices).
class HalfedgeBuilder {
public:
    // false where add_face would refuse faces[i] (or the links would not
    // close, which add_face's own invariants rule out).
    bool build(const std::vector<Triangle>& faces, size_t vertex_count);

    // The mesh built by build(), on the importer's vertices from
    // vertex_base on, after the importer's edges and faces so far.
    // Returns the handle index of the first face; the rest follow it.
    size_t emit(OpenMesh::IO::BaseImporter& importer, size_t vertex_base) const;

private:
    static constexpr uint32_t none = UINT32_MAX;

    void number_edges(const std::vector<Triangle>& faces, size_t vertex_count);
    bool add(const Triangle& t, size_t f);
    bool boundary_vertex(uint32_t v) const { return out_[v] == none || !in_face_[out_[v]]; }
    void boundary_outgoing(uint32_t v);

    // Edges numbered as add_face creates them: in face order, the halfedge
    // 2e from the first face's corner to the next, 2e + 1 back.
    std::vector<uint32_t> edge_from_, edge_to_;
    // Edges by their lower vertex: per bucket, each edge's upper vertex and
    // its halfedge from the lower vertex to the upper.
    struct BucketEntry {
        uint32_t upper, halfedge;
    };
    std::vector<uint32_t> bucket_start_, bucket_size_;
    std::vector<BucketEntry> buckets_;
    std::vector<uint32_t> corner_halfedge_;  // 3 per face: from corner k to corner k + 1
    std::vector<uint8_t> corner_new_;        // per face, bit k: corner k's edge starts here
    // The mesh so far: per halfedge, its next and previous and whether a
    // face has it; per vertex, the outgoing halfedge add_face keeps.
    std::vector<uint32_t> next_, prev_, out_;
    std::vector<uint8_t> in_face_;
};

}  // namespace lib3dsc::openmesh

#endif
