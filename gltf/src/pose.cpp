// SPDX-License-Identifier: BSD-3-Clause
#include "pose.hpp"

#include <cmath>

#include "lib3dsc/gltf.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

Trs rigid(const Mat4 &m)
{
    Trs t;
    t.translation = {{m[3], m[7], m[11]}};
    t.rotation = matrix_rotation(m);
    return t;
}

}  // namespace

Poser::Poser(const Scene &scene, const KeyframerTree &tree)
    : scene_(scene), tree_(tree), links_(camera_light_nodes(scene))
{
}

// Where the scene layer poses them (lib3dsc/posing.hpp), in double precision.
Mat4 Poser::camera_matrix(size_t c, const std::vector<NodePose> &poses) const
{
    const PosedCamera cam = pose_camera(scene_, links_, poses, c);
    return look_at(cam.position, cam.target, cam.roll);
}

Mat4 Poser::light_matrix(size_t l, const std::vector<NodePose> &poses) const
{
    const PosedLight light = pose_light(scene_, links_, poses, l);
    if (!scene_.lights[l].spot) {
        Mat4 m = mat4_identity();
        m[3] = light.position[0], m[7] = light.position[1], m[11] = light.position[2];
        return m;
    }
    return look_at(light.position, light.target, 0.0);
}

double Poser::camera_hfov(size_t c, const std::vector<NodePose> &poses) const
{
    return pose_camera(scene_, links_, poses, c).fov;
}

std::vector<Trs> Poser::at(const std::vector<Driven> &driven, double t) const
{
    std::vector<NodePose> poses = tree_.evaluate(t);
    std::vector<Trs> out;
    out.reserve(driven.size());
    for (const Driven &d : driven) {
        Trs trs;
        switch (d.kind) {
        case Driven::Kind::node: {
            const NodePose &p = poses[d.source];
            trs.translation = p.position;
            if (scene_.keyframer.nodes[d.source].chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG) {
                trs.rotation = p.rotation;
                trs.scale = p.scale;
            }
            break;
        }
        case Driven::Kind::visibility:
            if (poses[d.source].hidden)
                trs.scale = {{0, 0, 0}};
            break;
        case Driven::Kind::camera: trs = rigid(camera_matrix(d.source, poses)); break;
        case Driven::Kind::light: trs = rigid(light_matrix(d.source, poses)); break;
        }
        for (double &x : trs.translation)
            if (!std::isfinite(x))
                x = 0;
        for (double &x : trs.scale)
            if (!std::isfinite(x))
                x = 1;
        double n = std::sqrt(trs.rotation.w * trs.rotation.w + trs.rotation.x * trs.rotation.x +
                             trs.rotation.y * trs.rotation.y + trs.rotation.z * trs.rotation.z);
        if (n > 0 && std::isfinite(n)) {
            trs.rotation.w /= n, trs.rotation.x /= n, trs.rotation.y /= n, trs.rotation.z /= n;
        } else {
            trs.rotation = Quat();
        }
        out.push_back(trs);
    }
    return out;
}

}  // namespace gltf
}  // namespace lib3dsc
