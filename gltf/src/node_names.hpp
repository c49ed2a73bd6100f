// SPDX-License-Identifier: BSD-3-Clause
//
// The names our exporter gives the nodes it adds (gltf/README.md), which
// the importer recognises to fold them back: one definition for both.
#ifndef LIB3DSC_GLTF_NODE_NAMES_HPP
#define LIB3DSC_GLTF_NODE_NAMES_HPP

namespace lib3dsc {
namespace gltf {

constexpr const char root_node_name[] = "3DS Z up to glTF Y up";   // the Y-up root
constexpr const char mesh_node_suffix[] = " (mesh)";               // a node's mesh child
constexpr const char visibility_node_suffix[] = " (visibility)";   // a hide track's node
constexpr const char camera_node_suffix[] = " (camera)";           // a camera under the root
constexpr const char light_node_suffix[] = " (light)";             // a light under the root

}  // namespace gltf
}  // namespace lib3dsc

#endif
