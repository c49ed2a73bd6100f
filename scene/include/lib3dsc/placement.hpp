// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc placement (C++17, scene layer): where the keyframer draws each
// mesh at a time, as 3D Studio's keyframer shows the scene.  One answer for
// every adapter (VTK, ParaView, OpenMesh, 3dsc convert).
//
//     lib3dsc::Scene scene;
//     lib3dsc::read_path("x.3ds", scene);            // meshes kept (no on_mesh)
//     lib3dsc::Placer placer(scene);                 // tree and curves, once
//     lib3dsc::Placement at = placer.place();        // segment start, ease on
//     for (const lib3dsc::DrawnInstance &d : at.drawn) {
//         if (d.hidden) continue;
//         std::vector<float> xyz;
//         lib3dsc::place_points(scene.meshes[d.mesh], d.transform, xyz);
//         // d.mirrors: reverse each triangle's winding
//     }
//
// What is drawn.  One DrawnInstance per object node (0xB002, not $$$DUMMY)
// whose name is a mesh's (the first mesh of that name, as lib3ds finds it),
// in node order: a mesh several nodes name (instances, INSTANCE_NAME) is
// drawn once per node.  Then every mesh no such node names, as stored
// (identity transform, node -1), in mesh order.  A file without keyframer
// nodes draws every mesh as stored.  A node naming no mesh draws nothing.
// The list is the same at every time: a node hidden by its hide track
// (0xB029) stays in it with hidden = true, so partitions never come and go.
//
// Where.  transform = mesh_vertex_transform(world, pivot, mesh matrix)
// (keyframer.hpp): apply it to the vertices as stored.  mirrors is
// det(transform) < 0: triangles must then be wound the other way to keep
// facing outwards.  Normals go through the inverse transpose (place_normals).
//
// Morph.  A node with a morph track (0xB026) draws the object its key at t
// names, when that mesh exists and has the node's own mesh's vertex count
// (transform then uses the target's mesh matrix); otherwise its own mesh,
// with a warning in Placement::warnings.
//
// Time.  Frames are doubles (fractional frames interpolate).  Without one,
// the segment start (KFSEG; 0 when absent); the current frame (KFCURTIME) is
// reported by Keyframer::current_frame(), never used.  Ease is on by default
// (PlaceOptions::ease = false ignores it, as lib3ds does).
//
// Memory and cost.  A Placer holds the keyframer's curves and one small
// record per mesh (name, vertex count, matrix): it grows with the nodes,
// keys and meshes, never with the geometry.  Placing itself needs the
// geometry, which comes at the file's start while the keyframer comes at its
// end: a caller that places must keep the meshes (Scene::meshes, or its own
// copy from ReadOptions::on_mesh) until the keyframer has been read.  That
// is the stored geometry once; a reader that re-places per time step keeps
// it anyway, and each placed copy (place_points) costs as much again.
// place() is O(nodes + keys); place_points O(vertices).
#ifndef LIB3DSC_PLACEMENT_HPP
#define LIB3DSC_PLACEMENT_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lib3dsc/keyframer.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {

// What placement needs of a mesh, without its geometry: adapters that
// stream meshes (ReadOptions::on_mesh) keep one of these per mesh.
struct MeshRef {
    std::string name;
    size_t vertex_count = 0;
    std::array<float, 12> matrix{{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}};   // Mesh::matrix
    static MeshRef of(const Mesh &m);
};

struct PlaceOptions {
    std::optional<double> frame;   // default: the segment start
    bool ease = true;              // false: ignore ease_to / ease_from (as lib3ds)
};

// One mesh drawn once.
struct DrawnInstance {
    int node = -1;                 // index into Keyframer::nodes; -1: a mesh no node draws
    std::string instance;          // the node's INSTANCE_NAME, or empty
    uint32_t mesh = 0;             // the geometry drawn (the morph target when one applies)
    uint32_t node_mesh = 0;        // the mesh the node names (its own mesh; = mesh when no morph)
    Mat4 transform = mat4_identity();   // stored vertices -> drawn ones
    bool mirrors = false;          // det(transform) < 0: reverse the winding
    bool hidden = false;           // hidden by the node's hide track at this time
};

struct Placement {
    double frame = 0;              // the time placed at
    std::vector<DrawnInstance> drawn;
    std::vector<std::string> warnings;   // morph targets refused, one line each
};

// The frames a file's animation covers, for a time-step list.
struct FrameRange {
    bool has_segment = false;      // KFSEG present
    double start = 0, end = 0;     // the segment (0, 0 without one)
};

// The keyframer made ready to place a given set of meshes; immutable after
// construction (place() may run on several threads at once).
class Placer {
public:
    // meshes: in file order, as Scene::meshes (or MeshRef::of of each).
    Placer(const Keyframer &kf, std::vector<MeshRef> meshes);
    // From a Scene read with its meshes kept.  Copies what it needs: the
    // Scene may go away afterwards.
    explicit Placer(const Scene &scene);

    Placement place(const PlaceOptions &opt = {}) const;
    FrameRange frames() const { return frames_; }
    // Whether any track has keys on more than one frame (the scene moves).
    bool is_animated() const { return animated_; }
    // KeyframerTree's warnings (unknown parents, cycles, duplicate ids).
    const std::vector<std::string> &warnings() const { return tree_.warnings(); }

private:
    Keyframer kf_;
    KeyframerTree tree_;
    std::vector<MeshRef> meshes_;
    std::map<std::string, int> by_name_;   // mesh name -> the first mesh of it
    std::vector<int> node_mesh_;   // per node: the mesh it draws, or -1
    std::vector<uint32_t> undrawn_;   // meshes no node draws
    FrameRange frames_;
    bool animated_ = false;
};

// The mesh's vertices through transform, x y z per vertex, into out
// (replaced; reuse it across calls to save allocations).
void place_points(const Mesh &mesh, const Mat4 &transform, std::vector<float> &out);
// Normals (x y z each) through transform's inverse transpose, renormalized
// (zero stays zero), into out.
void place_normals(const std::vector<float> &normals, const Mat4 &transform, std::vector<float> &out);
// The same on count x y z triples the caller owns (in and out are the same
// array, placed in place, or do not overlap): for placing into arrays handed
// out elsewhere (a VTK array reused across time steps, a mesh's own array
// that no one needs as stored) or in slices on several threads.  The vector forms
// above are these on the whole vector: the results are the same bit for bit.
void place_points(const float *in, size_t count, const Mat4 &transform, float *out);
void place_normals(const float *in, size_t count, const Mat4 &transform, float *out);

}  // namespace lib3dsc

#endif  // LIB3DSC_PLACEMENT_HPP
