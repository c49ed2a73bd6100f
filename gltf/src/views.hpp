// SPDX-License-Identifier: BSD-3-Clause
// Cameras and lights (KHR_lights_punctual): one glTF node each under the
// root, placed by the Poser at the frame and driven by it for the animation.
#ifndef LIB3DSC_GLTF_VIEWS_HPP
#define LIB3DSC_GLTF_VIEWS_HPP

#include <functional>
#include <string>
#include <vector>

#include "document.hpp"
#include "pose.hpp"

namespace lib3dsc {
namespace gltf {

// add_root_child appends a node under the root, named (made unique) after
// the name given, and returns its index.  Camera nodes are "NAME (camera)",
// light nodes "NAME (light)" (the keyframer's camera and light nodes are
// "NAME"); camera and spot nodes carry extras.target_distance, the distance
// from the eye to the target at the frame.
using AddRootChild = std::function<size_t(json::Value, const std::string &)>;
void add_cameras(Document &doc, const Scene &scene, const Poser &poser, double frame, std::vector<Driven> &driven,
                 const AddRootChild &add_root_child);
void add_lights(Document &doc, const Scene &scene, const Poser &poser, double frame, std::vector<Driven> &driven,
                const AddRootChild &add_root_child);

}  // namespace gltf
}  // namespace lib3dsc

#endif
