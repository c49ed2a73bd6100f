// SPDX-License-Identifier: BSD-3-Clause
// Cameras and lights as the keyframer poses them (the rule is in posing.hpp).
#include "lib3dsc/posing.hpp"

#include <cmath>
#include <string>

namespace lib3dsc {

namespace {

int32_t first_node(const Keyframer &kf, uint16_t kind, const std::string &name)
{
    for (size_t i = 0; i < kf.nodes.size(); ++i)
        if (kf.nodes[i].chunk_id == kind && kf.nodes[i].name == name)
            return int32_t(i);
    return -1;
}

const NodePose *pose_of(const std::vector<NodePose> &poses, int32_t node)
{
    return node >= 0 && size_t(node) < poses.size() ? &poses[size_t(node)] : nullptr;
}

Vec3 origin_of(const NodePose &p)
{
    return {{float(p.world[3]), float(p.world[7]), float(p.world[11])}};
}

}  // namespace

CameraLightNodes camera_light_nodes(const Scene &scene)
{
    const Keyframer &kf = scene.keyframer;
    CameraLightNodes n;
    for (const Camera &c : scene.cameras) {
        n.camera.push_back(first_node(kf, LIB3DSC_CHUNK_CAMERA_NODE_TAG, c.name));
        n.camera_target.push_back(first_node(kf, LIB3DSC_CHUNK_TARGET_NODE_TAG, c.name));
    }
    for (const Light &l : scene.lights) {
        n.light.push_back(first_node(kf, l.spot ? LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG : LIB3DSC_CHUNK_LIGHT_NODE_TAG, l.name));
        n.light_target.push_back(l.spot ? first_node(kf, LIB3DSC_CHUNK_L_TARGET_NODE_TAG, l.name) : -1);
    }
    return n;
}

PosedCamerasAndLights pose_cameras_and_lights(const Scene &scene, const CameraLightNodes &nodes,
                                              const std::vector<NodePose> &poses)
{
    PosedCamerasAndLights out;
    out.cameras = scene.cameras;
    out.lights = scene.lights;
    out.camera_hidden.assign(out.cameras.size(), false);
    out.light_hidden.assign(out.lights.size(), false);
    for (size_t c = 0; c < out.cameras.size(); ++c) {
        Camera &cam = out.cameras[c];
        double fov = camera_fov_of_lens(double(cam.lens));
        if (const NodePose *p = c < nodes.camera.size() ? pose_of(poses, nodes.camera[c]) : nullptr) {
            cam.position = origin_of(*p);
            if (p->roll)
                cam.roll = float(*p->roll);
            if (p->fov) {
                fov = *p->fov;
                cam.lens = float(camera_lens_of_fov(fov));
            }
            out.camera_hidden[c] = p->hidden;
        }
        if (const NodePose *p = c < nodes.camera_target.size() ? pose_of(poses, nodes.camera_target[c]) : nullptr)
            cam.target = origin_of(*p);
        out.camera_fov.push_back(fov);
    }
    for (size_t l = 0; l < out.lights.size(); ++l) {
        Light &light = out.lights[l];
        if (const NodePose *p = l < nodes.light.size() ? pose_of(poses, nodes.light[l]) : nullptr) {
            light.position = origin_of(*p);
            if (p->color)
                light.color = {{float((*p->color)[0]), float((*p->color)[1]), float((*p->color)[2])}};
            if (p->hotspot)
                light.hotspot = float(*p->hotspot);
            if (p->falloff)
                light.falloff = float(*p->falloff);
            out.light_hidden[l] = p->hidden;
        }
        if (const NodePose *p = l < nodes.light_target.size() ? pose_of(poses, nodes.light_target[l]) : nullptr)
            light.target = origin_of(*p);
    }
    return out;
}

Mat4 camera_frame(const Vec3 &position, const Vec3 &target, double roll_degrees)
{
    using V = std::array<double, 3>;
    auto cross = [](const V &a, const V &b) {
        return V{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
    };
    auto unit = [](V a) {
        const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        for (double &x : a)
            x /= n;
        return a;
    };
    V d{{double(target[0]) - position[0], double(target[1]) - position[1], double(target[2]) - position[2]}};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const V forward = len > 0 ? V{{d[0] / len, d[1] / len, d[2] / len}} : V{{0, 0, -1}};
    const bool vertical = len == 0 || std::abs(forward[2]) > 0.999999;
    const V up0 = vertical ? V{{0, 1, 0}} : V{{0, 0, 1}};
    const V right = unit(cross(forward, up0));
    const V up = cross(right, forward);
    const double a = roll_degrees * std::acos(-1.0) / 180.0, c = std::cos(a), s = std::sin(a);
    // rolled by -roll about the view direction: up goes towards -right
    V r, u;
    for (int k = 0; k < 3; ++k) {
        r[k] = right[k] * c + up[k] * s;
        u[k] = up[k] * c - right[k] * s;
    }
    return {{r[0], u[0], -forward[0], double(position[0]), r[1], u[1], -forward[1], double(position[1]),
             r[2], u[2], -forward[2], double(position[2]), 0, 0, 0, 1}};
}

}  // namespace lib3dsc
