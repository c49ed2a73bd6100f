// SPDX-License-Identifier: BSD-3-Clause
// Meshes: one glTF mesh per stored 3DS mesh (instances share it), one
// primitive per material, smoothing-group normals, V-flipped UVs; a mesh whose
// matrix no TRS node can hold written with that matrix baked in.
#ifndef LIB3DSC_GLTF_GEOMETRY_HPP
#define LIB3DSC_GLTF_GEOMETRY_HPP

#include <array>

#include "document.hpp"
#include "lib3dsc/scene.hpp"
#include "pose.hpp"

namespace lib3dsc {
namespace gltf {

// What a drawing node does to its mesh's stored vertices besides its own
// transform and pivot: A = mesh_vertex_transform(identity, 0, matrix), the
// mesh matrix's inverse with lib3ds's mirror (keyframer.hpp).  glTF nodes are
// TRS, so where A's linear part is a rotation times a scale (its columns
// orthogonal within 1e-6) the node holds A; otherwise (a shear) A is baked
// into the vertices, which every node drawing the mesh shares, and the node
// holds no more than the pivot.
struct MeshFrame {
    bool baked = false;
    Mat4 bake = mat4_identity();   // applied to the vertices (A when baked)
    Trs trs;                       // the rest, for the node (A when not baked)
};
MeshFrame mesh_frame(const std::array<float, 12> &mesh_matrix);

// The glTF meshes: every scene mesh with faces once, in file order, baked
// where bake_first says (a mesh the keyframer draws through a shear); the
// other form of a mesh is written on demand (a sheared mesh that is also drawn
// as stored: a morph target no node names).  Materials keep the scene's indices.
class MeshTable {
public:
    MeshTable(Document &doc, const Scene &scene, const std::vector<bool> &bake_first);
    // The glTF mesh of scene mesh i in that form, or -1 for a mesh without
    // faces (glTF meshes need a primitive).
    int index(size_t mesh, bool baked);

private:
    Document &doc_;
    const Scene &scene_;
    std::vector<std::array<int, 2>> index_;   // per mesh: plain, baked (-2: not written yet)
    SmoothNormals sn_;                        // reused between meshes
};

}  // namespace gltf
}  // namespace lib3dsc

#endif
