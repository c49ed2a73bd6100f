// SPDX-License-Identifier: BSD-3-Clause
//
// glTF import: one glTF animation as keyframer tracks.  The static importer
// (import_gltf.cpp) makes the nodes; this fills their tracks and the segment.
#ifndef LIB3DSC_GLTF_IMPORT_ANIMATION_HPP
#define LIB3DSC_GLTF_IMPORT_ANIMATION_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "lib3dsc/gltf_import.hpp"
#include "lib3dsc/scene.hpp"

namespace tinygltf {
class Model;
}

namespace lib3dsc {
namespace gltf {

// What one keyframer node made by the static importer follows.
struct ImportedNode {
    enum class Role { object, dummy, camera, camera_target, light, light_target };
    Role role = Role::object;
    int gltf_node = -1;          // index into model.nodes whose transform it takes
    size_t kf_node = 0;          // index into scene.keyframer.nodes
    // object and dummy nodes: the keyframer node's parent is the glTF parent's
    // node, and its tracks are the glTF node's local TRS; a root's (z_up) are
    // first turned from glTF's Y up to 3DS's Z up (x, y, z) -> (x, -z, y).
    // The children of our own exporter's root ("3DS Z up to glTF Y up", not
    // made a node) have no parent and z_up false: that root's turn and ours
    // cancel, so their TRS is taken as it is.
    // camera, light and their targets: no parent; the tracks are world
    // positions (and a camera's roll, a spot's target) from the glTF node's
    // world transform.
    bool z_up = false;
    double target_distance = 1;  // camera_target and light_target: along the node's -Z
    // object nodes made from our own exporter's "name (visibility)" node
    // (gltf/README.md): that glTF node's index, whose scale (0 hidden, 1
    // shown) becomes the node's hide track; -1 for none.
    int visibility_node = -1;
    // camera and light roles (import_views): index into Scene::cameras or
    // Scene::lights, whose stored position, target and roll the animation
    // sets to its segment start; -1 for none.
    int object = -1;
    // light and light_target of a KHR_lights_punctual directional light: a
    // spot far back along its direction, aimed at the scene's centre
    // (import_views.hpp).
    bool directional = false;
};

// Fills the tracks of nodes (every node gets at least one key at the
// segment start: its rest transform, set by the static importer or here) and
// Keyframer's segment from opt.animation at opt.fps.  Errors (an animation
// opt names that the file lacks) set result.ok = false and result.message;
// warnings append to result.warnings.
void import_animation(const tinygltf::Model &model, const std::vector<ImportedNode> &nodes,
                      const ImportOptions &opt, Scene &scene, ImportResult &result);

}  // namespace gltf
}  // namespace lib3dsc

#endif
