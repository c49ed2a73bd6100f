// SPDX-License-Identifier: BSD-3-Clause
// The glTF nodes the keyframer moves, and their TRS at a time: one
// definition for the static pose (--frame) and the animation samples.
#ifndef LIB3DSC_GLTF_POSE_HPP
#define LIB3DSC_GLTF_POSE_HPP

#include <array>
#include <vector>

#include "lib3dsc/keyframer.hpp"
#include "lib3dsc/posing.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {
namespace gltf {

struct Trs {
    std::array<double, 3> translation{{0, 0, 0}};
    Quat rotation;
    std::array<double, 3> scale{{1, 1, 1}};
};

// A glTF node the keyframer drives.
struct Driven {
    enum class Kind {
        node,        // a keyframer node's local TRS (source: node index)
        visibility,  // scale 0 where the node's hide track hides it (source: node index)
        camera,      // a camera's rigid placement under the root (source: camera index)
        light,       // a light's rigid placement under the root (source: light index)
    };
    Kind kind = Kind::node;
    size_t source = 0;
    size_t gltf_node = 0;
};

class Poser {
public:
    Poser(const Scene &scene, const KeyframerTree &tree);
    // The TRS of each driven node at frame t, in order.
    std::vector<Trs> at(const std::vector<Driven> &driven, double t) const;
    // A camera's horizontal field of view at t, degrees: PosedCamera::fov
    // (NaN where it has none; yfov_from_horizontal writes 45 degrees then).
    double camera_hfov(size_t camera, const std::vector<NodePose> &poses) const;
    std::vector<NodePose> poses(double t) const { return tree_.evaluate(t); }
    const CameraLightNodes &links() const { return links_; }
    Mat4 camera_matrix(size_t camera, const std::vector<NodePose> &poses) const;
    Mat4 light_matrix(size_t light, const std::vector<NodePose> &poses) const;

private:
    const Scene &scene_;
    const KeyframerTree &tree_;
    CameraLightNodes links_;  // the scene layer's rule (lib3dsc/posing.hpp)
};

}  // namespace gltf
}  // namespace lib3dsc

#endif
