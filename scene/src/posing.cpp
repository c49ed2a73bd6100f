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

PosedCamera pose_camera(const Scene &scene, const CameraLightNodes &nodes, const std::vector<NodePose> &poses,
                        size_t camera)
{
    const Camera &cam = scene.cameras[camera];
    PosedCamera out;
    out.position = doubles(cam.position);
    out.target = doubles(cam.target);
    out.roll = double(cam.roll);
    out.lens = double(cam.lens);
    out.fov = camera_fov_of_lens(out.lens);
    if (const NodePose *p = node_pose(poses, nodes.camera, camera)) {
        out.position = origin_of(*p);
        if (p->roll)
            out.roll = *p->roll;
        if (p->fov) {
            out.fov = *p->fov;
            out.lens = camera_lens_of_fov(out.fov);
        }
        out.hidden = p->hidden;
    }
    if (const NodePose *p = node_pose(poses, nodes.camera_target, camera))
        out.target = origin_of(*p);
    return out;
}

PosedLight pose_light(const Scene &scene, const CameraLightNodes &nodes, const std::vector<NodePose> &poses,
                      size_t light)
{
    const Light &l = scene.lights[light];
    PosedLight out;
    out.position = doubles(l.position);
    out.target = doubles(l.target);
    out.color = doubles(l.color);
    out.hotspot = double(l.hotspot);
    out.falloff = double(l.falloff);
    if (const NodePose *p = node_pose(poses, nodes.light, light)) {
        out.position = origin_of(*p);
        if (p->color)
            out.color = *p->color;
        if (p->hotspot)
            out.hotspot = *p->hotspot;
        if (p->falloff)
            out.falloff = *p->falloff;
        out.hidden = p->hidden;
    }
    if (const NodePose *p = node_pose(poses, nodes.light_target, light))
        out.target = origin_of(*p);
    return out;
}

PosedCamerasAndLights pose_cameras_and_lights(const Scene &scene, const CameraLightNodes &nodes,
                                              const std::vector<NodePose> &poses)
{
    PosedCamerasAndLights out;
    out.cameras = scene.cameras;
    out.lights = scene.lights;
    for (size_t c = 0; c < out.cameras.size(); ++c) {
        const PosedCamera p = pose_camera(scene, nodes, poses, c);
        Camera &cam = out.cameras[c];
        if (node_pose(poses, nodes.camera, c)) {  // else as stored, bit for bit
            cam.position = floats(p.position);
            cam.roll = float(p.roll);
            cam.lens = float(p.lens);
        }
        if (node_pose(poses, nodes.camera_target, c))
            cam.target = floats(p.target);
        out.camera_fov.push_back(p.fov);
        out.camera_hidden.push_back(p.hidden);
    }
    for (size_t l = 0; l < out.lights.size(); ++l) {
        const PosedLight p = pose_light(scene, nodes, poses, l);
        Light &light = out.lights[l];
        if (node_pose(poses, nodes.light, l)) {
            light.position = floats(p.position);
            light.color = floats(p.color);
            light.hotspot = float(p.hotspot);
            light.falloff = float(p.falloff);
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

}  // namespace lib3dsc
