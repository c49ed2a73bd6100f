// SPDX-License-Identifier: BSD-3-Clause
//
// glTF import: the cameras and KHR_lights_punctual lights of the default
// scene as 3DS cameras and lights with their keyframer nodes (gltf/README.md,
// "Import: cameras, lights and animation", says every mapping decision).
#ifndef LIB3DSC_GLTF_IMPORT_VIEWS_HPP
#define LIB3DSC_GLTF_IMPORT_VIEWS_HPP

#include <vector>

#include "import_animation.hpp"

namespace tinygltf {
class Node;
}

namespace lib3dsc {
namespace gltf {

// The name a node's camera or light takes: the node's, as our exporter meant
// it (extras.name before its " #2" suffixes) without its " (camera)" or
// " (light)" tail; else the glTF camera's or light's own name.  import_tree
// passes over the keyframer nodes our exporter wrote for them by this name.
std::string view_name(const tinygltf::Node &node, const std::string &own);

// Appends to Scene::cameras and Scene::lights one camera or light per glTF
// node of the default scene holding one (a node holding both gives both), and
// their keyframer nodes without parents, each with one key at frame 0 (the
// rest pose, world positions): camera + camera target, omni, spot + light
// target.  Each keyframer node gets an ImportedNode (its role, the glTF node,
// the target distance) in nodes, for import_animation.  Names: the glTF
// camera's or light's name, else the node's, made unique among the scene's
// objects by names.hpp's ObjectNames (renames in result.renames).  Call it
// after the meshes are in the scene (their names are taken first, their size
// sets the defaults).
void import_views(const tinygltf::Model &model, const ImportOptions &opt, Scene &scene, std::vector<ImportedNode> &nodes,
                  ImportResult &result);

// Without the node's extras.target_distance, a target is this many scene
// diagonals (import_motion.hpp SceneBox) ahead.
constexpr double default_target_diagonals = 1;
// The horizontal field of view given to an orthographic camera, degrees.
constexpr double orthographic_hfov_deg = 45;

}  // namespace gltf
}  // namespace lib3dsc

#endif
