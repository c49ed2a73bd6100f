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

std::array<double, 3> origin_of(const NodePose &p) { return {{p.world[3], p.world[7], p.world[11]}}; }
std::array<double, 3> doubles(const Vec3 &v) { return {{double(v[0]), double(v[1]), double(v[2])}}; }
Vec3 floats(const std::array<double, 3> &v) { return {{float(v[0]), float(v[1]), float(v[2])}}; }

const NodePose *node_pose(const std::vector<NodePose> &poses, const std::vector<int32_t> &nodes, size_t i)
{
    return i < nodes.size() ? pose_of(poses, nodes[i]) : nullptr;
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

// The positions of an object and its target (Camera, Light) into out: their
// nodes' world origins, else as stored.
template <class Object, class Posed>
void place_at_nodes(const Object &object, const NodePose *node, const NodePose *target, Posed &out)
{
    out.position = node ? origin_of(*node) : doubles(object.position);
    out.target = target ? origin_of(*target) : doubles(object.target);
}

PosedCamera pose_camera(const Scene &scene, const CameraLightNodes &nodes, const std::vector<NodePose> &poses,
                        size_t camera)
{
    const Camera &cam = scene.cameras[camera];
    const NodePose *node = node_pose(poses, nodes.camera, camera);
    const NodePose *target = node_pose(poses, nodes.camera_target, camera);
    PosedCamera out;
    place_at_nodes(cam, node, target, out);
    out.roll = node && node->roll ? *node->roll : double(cam.roll);
    const bool tracked = node && node->fov;
    out.fov = tracked ? *node->fov : camera_fov_of_lens(double(cam.lens));
    out.lens = tracked ? camera_lens_of_fov(out.fov) : double(cam.lens);
    out.hidden = node && node->hidden;
    return out;
}

PosedLight pose_light(const Scene &scene, const CameraLightNodes &nodes, const std::vector<NodePose> &poses,
                      size_t light)
{
    const Light &l = scene.lights[light];
    const NodePose *node = node_pose(poses, nodes.light, light);
    const NodePose *target = node_pose(poses, nodes.light_target, light);
    PosedLight out;
    place_at_nodes(l, node, target, out);
    out.color = node && node->color ? *node->color : doubles(l.color);
    out.hotspot = node && node->hotspot ? *node->hotspot : double(l.hotspot);
    out.falloff = node && node->falloff ? *node->falloff : double(l.falloff);
    out.hidden = node && node->hidden;
    return out;
}

PosedCamerasAndLights pose_cameras_and_lights(const Scene &scene, const CameraLightNodes &nodes,
                                              const std::vector<NodePose> &poses)
{
    // What no node moves stays as stored, bit for bit (not through a double).
    PosedCamerasAndLights out;
    out.cameras = scene.cameras;
    out.lights = scene.lights;
    for (size_t c = 0; c < out.cameras.size(); ++c) {
        const PosedCamera p = pose_camera(scene, nodes, poses, c);
        Camera &cam = out.cameras[c];
        if (node_pose(poses, nodes.camera, c))
            cam.position = floats(p.position), cam.roll = float(p.roll), cam.lens = float(p.lens);
        if (node_pose(poses, nodes.camera_target, c))
            cam.target = floats(p.target);
        out.camera_fov.push_back(p.fov);
        out.camera_hidden.push_back(p.hidden);
    }
    for (size_t l = 0; l < out.lights.size(); ++l) {
        const PosedLight p = pose_light(scene, nodes, poses, l);
        Light &light = out.lights[l];
        if (node_pose(poses, nodes.light, l)) {
            light.position = floats(p.position), light.color = floats(p.color);
            light.hotspot = float(p.hotspot), light.falloff = float(p.falloff);
        }
        if (node_pose(poses, nodes.light_target, l))
            light.target = floats(p.target);
        out.light_hidden.push_back(p.hidden);
    }
    return out;
}

std::array<double, 3> view_up(const std::array<double, 3> &d)
{
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const bool vertical = len > 0 && std::fabs(d[2]) > 0.999999 * len;
    return vertical ? std::array<double, 3>{{0, 1, 0}} : std::array<double, 3>{{0, 0, 1}};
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
    const V up0 = view_up(forward);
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
