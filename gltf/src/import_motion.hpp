// SPDX-License-Identifier: BSD-3-Clause
//
// glTF import: the glTF's own motion, evaluated by glTF's rules (one
// animation's samplers over the nodes' rest TRS, world matrices through the
// node tree), and the few rules the views and the animation share: Y up to
// Z up, the scene's size, where a camera or light node puts its 3DS view.
#ifndef LIB3DSC_GLTF_IMPORT_MOTION_HPP
#define LIB3DSC_GLTF_IMPORT_MOTION_HPP

#include <array>
#include <string>
#include <vector>

#include "lib3dsc/keyframer.hpp"
#include "lib3dsc/scene.hpp"

namespace tinygltf {
class Model;
}

namespace lib3dsc {
namespace gltf {

using V3 = std::array<double, 3>;

// One sampler's keys.  values: width numbers per key; CUBICSPLINE keys hold
// three groups (in-tangent, value, out-tangent), as glTF stores them.
struct SamplerKeys {
    enum class Interpolation { linear, step, cubic };
    Interpolation interpolation = Interpolation::linear;
    bool rotation = false;       // values are quaternions x y z w
    size_t width = 3;
    std::vector<double> times, values;
    // The value at time t (seconds) by glTF's rules: clamped before the first
    // and after the last key; LINEAR slerps rotations the short way; STEP
    // holds; CUBICSPLINE is Hermite with the tangents times the key interval;
    // rotations normalized.
    std::vector<double> at(double t) const;
};

enum class Path { translation, rotation, scale };

// A glTF node's local TRS.
struct NodeTrs {
    V3 t{{0, 0, 0}};
    Quat r;
    V3 s{{1, 1, 1}};
};

// The nodes of a model moved by one of its animations (-1: none, the rest pose).
class Motion {
public:
    // Channels that cannot be read (a bad accessor, an unknown
    // interpolation, sparse outputs) are left out, each with a warning.
    // Key times within float precision of a frame at fps (the float nearest
    // to frame / fps) are taken as frame / fps exactly: glTF stores float
    // seconds, which cannot say 1/30 more precisely.
    Motion(const tinygltf::Model &model, int animation, double fps, std::vector<std::string> &warnings);

    size_t size() const { return parent_.size(); }
    int parent(int node) const { return parent_[size_t(node)]; }
    // The sampler driving node's path, or nullptr.
    const SamplerKeys *channel(int node, Path path) const;
    bool animated(int node) const;   // any path of the node itself
    bool moves(int node) const;      // the node or one of its ancestors is animated
    double end_time() const { return end_time_; }   // the last key time of every channel read

    NodeTrs local(int node, double t) const;
    Mat4 local_matrix(int node, double t) const;   // a node's matrix where it has one and no channel
    Mat4 world(int node, double t) const;          // glTF space (Y up)

private:
    const tinygltf::Model &model_;
    std::vector<int> parent_;
    std::vector<std::array<int, 3>> channel_;      // per node and path: index into keys_, -1
    std::vector<SamplerKeys> keys_;
    double end_time_ = 0;
};

// glTF's Y up to 3DS's Z up, (x, y, z) -> (x, -z, y): +90 degrees about X.
// World matrices go through it (z_up_matrix * world); our exporter's root
// "3DS Z up to glTF Y up" is its inverse, so under that root the file's own
// 3DS coordinates come back.
Mat4 z_up_matrix();
Quat z_up_rotation();
V3 z_up(const V3 &p);

// The scene's size for tolerances and defaults: the box of the stored
// vertices (Scene::meshes) and of every node's world origin at rest, turned Z
// up; a diagonal of 1 where that box is a point.
struct SceneBox {
    V3 centre{{0, 0, 0}};
    double diagonal = 1;
};
SceneBox scene_box(const Scene &scene, const Motion &motion);

// Where a camera's or light's node puts its 3DS view.  world: the glTF
// node's world matrix turned Z up.  The view looks along the node's -Z, the
// target target_distance ahead; roll is what makes look_at(position, target,
// roll) (gltf.hpp) the node's rotation.  A directional light: a spot
// directional_distance * diagonal back along its direction from the scene's
// centre, aimed at the centre.
constexpr double directional_distance = 10;
struct ViewPlace {
    V3 position{{0, 0, 0}}, target{{0, 0, 1}};
    double roll = 0;             // degrees
};
ViewPlace view_place(const Mat4 &world, double target_distance, bool directional, const SceneBox &box);

// A key of a linear segment: TCB continuity -1 (3DS's Hermite tangents are then
// the chords to the neighbouring keys, so the segments are straight).
Key linear_key(uint32_t frame, const std::array<double, 4> &value);
// A track of these keys.
Track linear_track(uint16_t chunk_id, const std::vector<uint32_t> &frames,
                   const std::vector<std::array<double, 4>> &values);
// Replace node's track of that kind (or add it).
void set_track(KeyframerNode &node, Track track);

}  // namespace gltf
}  // namespace lib3dsc

#endif
