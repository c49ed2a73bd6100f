// SPDX-License-Identifier: BSD-3-Clause
// Cameras and lights as the keyframer poses them (the rule is in posing.hpp).
#include "lib3dsc/posing.hpp"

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

}  // namespace lib3dsc
