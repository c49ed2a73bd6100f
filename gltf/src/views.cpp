// SPDX-License-Identifier: BSD-3-Clause
#include "views.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "lib3dsc/gltf.hpp"
#include "lib3dsc/text.hpp"
#include "node_names.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

double distance(const std::array<double, 3> &a, const std::array<double, 3> &b)
{
    double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    return std::isfinite(d) ? d : 0.0;
}

// A near plane for every camera: 1e-4 of the stored geometry's diagonal.
double near_plane(const Scene &scene)
{
    float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool any = false;
    for (const Mesh &m : scene.meshes)
        for (size_t i = 0; i + 2 < m.points.size(); i += 3)
            for (size_t k = 0; k < 3; ++k) {
                float x = m.points[i + k];
                if (!std::isfinite(x))
                    continue;
                lo[k] = any ? std::min(lo[k], x) : x;
                hi[k] = any ? std::max(hi[k], x) : x;
                if (k == 2)
                    any = true;
            }
    double d = std::sqrt(double(hi[0] - lo[0]) * (hi[0] - lo[0]) + double(hi[1] - lo[1]) * (hi[1] - lo[1]) +
                         double(hi[2] - lo[2]) * (hi[2] - lo[2]));
    return d > 0 && std::isfinite(d) ? std::max(d * 1e-4, 1e-6) : 0.01;
}

}  // namespace

void add_cameras(Document &doc, const Scene &scene, const Poser &poser, double frame, std::vector<Driven> &driven,
                 const AddRootChild &add_root_child)
{
    std::vector<NodePose> poses = poser.poses(frame);
    double znear = near_plane(scene);
    for (size_t c = 0; c < scene.cameras.size(); ++c) {
        json::Value cam = json::Value::object();
        cam["name"] = to_utf8(scene.cameras[c].name);
        cam["type"] = "perspective";
        cam["perspective"]["yfov"] = yfov_from_horizontal(poser.camera_hfov(c, poses));
        cam["perspective"]["aspectRatio"] = camera_aspect;
        cam["perspective"]["znear"] = znear;
        doc.cameras.push(std::move(cam));
        json::Value node = json::Value::object();
        node["camera"] = c;
        const PosedCamera posed = pose_camera(scene, poser.links(), poses, c);
        node["extras"]["target_distance"] = distance(posed.position, posed.target);
        size_t at = add_root_child(std::move(node), to_utf8(scene.cameras[c].name) + camera_node_suffix);
        driven.push_back({Driven::Kind::camera, c, at});
    }
}

void add_lights(Document &doc, const Scene &scene, const Poser &poser, double frame, std::vector<Driven> &driven,
                const AddRootChild &add_root_child)
{
    std::vector<NodePose> poses = poser.poses(frame);
    for (size_t l = 0; l < scene.lights.size(); ++l) {
        const Light &li = scene.lights[l];
        int kf = poser.links().light[l];
        json::Value light = json::Value::object();
        light["name"] = to_utf8(li.name);
        light["type"] = li.spot ? "spot" : "point";
        std::array<double, 3> color = {{li.color[0], li.color[1], li.color[2]}};
        if (kf >= 0 && poses[size_t(kf)].color)
            color = *poses[size_t(kf)].color;
        for (double &x : color)
            x = std::isfinite(x) ? std::min(1.0, std::max(0.0, x)) : 1.0;
        light["color"] = json::Value::numbers({color[0], color[1], color[2]});
        double intensity = li.off ? 0.0 : double(li.multiplier);
        if (!(intensity >= 0)) {
            doc.warn("light '" + to_utf8(li.name) + "': multiplier " + std::to_string(li.multiplier) +
                     " written as intensity 0 (glTF has no negative light)");
            intensity = 0;
        }
        light["intensity"] = intensity;
        if (li.spot) {
            double hot = li.hotspot, fall = li.falloff;
            if (kf >= 0 && poses[size_t(kf)].hotspot)
                hot = *poses[size_t(kf)].hotspot;
            if (kf >= 0 && poses[size_t(kf)].falloff)
                fall = *poses[size_t(kf)].falloff;
            SpotCone cone = spot_cone(hot, fall);
            light["spot"]["innerConeAngle"] = cone.inner;
            light["spot"]["outerConeAngle"] = cone.outer;
        }
        doc.lights.push(std::move(light));
        doc.use_extension("KHR_lights_punctual");
        json::Value node = json::Value::object();
        node["extensions"]["KHR_lights_punctual"]["light"] = l;
        if (li.spot) {
            const PosedLight posed = pose_light(scene, poser.links(), poses, l);
            node["extras"]["target_distance"] = distance(posed.position, posed.target);
        }
        driven.push_back({Driven::Kind::light, l, add_root_child(std::move(node), to_utf8(li.name) + light_node_suffix)});
    }
}

}  // namespace gltf
}  // namespace lib3dsc
