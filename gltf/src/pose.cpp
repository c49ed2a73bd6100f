// SPDX-License-Identifier: BSD-3-Clause
#include "pose.hpp"

#include <cmath>

#include "lib3dsc/gltf.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

std::array<double, 3> origin_of(const Mat4 &world) { return {{world[3], world[7], world[11]}}; }
std::array<double, 3> vec(const Vec3 &v) { return {{double(v[0]), double(v[1]), double(v[2])}}; }

Trs rigid(const Mat4 &m)
{
    Trs t;
    t.translation = origin_of(m);
    t.rotation = matrix_rotation(m);
    return t;
}

}  // namespace

Poser::Poser(const Scene &scene, const KeyframerTree &tree)
    : scene_(scene), tree_(tree), links_(camera_light_nodes(scene))
{
}

Mat4 Poser::camera_matrix(size_t c, const std::vector<NodePose> &poses) const
{
    const Camera &cam = scene_.cameras[c];
    std::array<double, 3> eye = vec(cam.position), target = vec(cam.target);
    double roll = cam.roll;
    if (links_.camera[c] >= 0) {
        const NodePose &p = poses[size_t(links_.camera[c])];
        eye = origin_of(p.world);
        if (p.roll)
            roll = *p.roll;
    }
    if (links_.camera_target[c] >= 0)
        target = origin_of(poses[size_t(links_.camera_target[c])].world);
    return look_at(eye, target, roll);
}

Mat4 Poser::light_matrix(size_t l, const std::vector<NodePose> &poses) const
{
    const Light &light = scene_.lights[l];
    std::array<double, 3> eye = vec(light.position), target = vec(light.target);
    if (links_.light[l] >= 0)
        eye = origin_of(poses[size_t(links_.light[l])].world);
    if (links_.light_target[l] >= 0)
        target = origin_of(poses[size_t(links_.light_target[l])].world);
    if (!light.spot) {
        Mat4 m = mat4_identity();
        m[3] = eye[0], m[7] = eye[1], m[11] = eye[2];
        return m;
    }
    return look_at(eye, target, 0.0);
}

double Poser::camera_hfov(size_t c, const std::vector<NodePose> &poses) const
{
    if (links_.camera[c] >= 0 && poses[size_t(links_.camera[c])].fov)
        return *poses[size_t(links_.camera[c])].fov;
    return horizontal_fov_deg(scene_.cameras[c].lens);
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
