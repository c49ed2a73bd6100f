// SPDX-License-Identifier: BSD-3-Clause
#include "import_views.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "import_motion.hpp"
#include "lib3dsc/gltf.hpp"
#include "lib3dsc/names.hpp"
#include "node_names.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

constexpr double pi = 3.14159265358979323846;
double degrees(double rad) { return rad * 180.0 / pi; }

// The nodes of the default scene (the first scene without one; every root
// node without scenes), depth first, parents before children, each once.
std::vector<int> scene_nodes(const tinygltf::Model &model, const Motion &motion)
{
    std::vector<int> todo;
    int s = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
    if (s >= 0 && size_t(s) < model.scenes.size())
        todo = model.scenes[size_t(s)].nodes;
    else
        for (size_t n = 0; n < model.nodes.size(); ++n)
            if (motion.parent(int(n)) < 0)
                todo.push_back(int(n));
    std::vector<int> out;
    std::set<int> seen;
    std::reverse(todo.begin(), todo.end());   // a stack: depth first, in the file's order
    while (!todo.empty()) {
        int n = todo.back();
        todo.pop_back();
        if (n < 0 || size_t(n) >= model.nodes.size() || !seen.insert(n).second)
            continue;
        out.push_back(n);
        const std::vector<int> &children = model.nodes[size_t(n)].children;
        todo.insert(todo.end(), children.rbegin(), children.rend());
    }
    return out;
}

std::array<double, 4> v4(const V3 &v) { return {{v[0], v[1], v[2], 0}}; }
std::array<double, 4> v4(double x) { return {{x, 0, 0, 0}}; }

Vec3 to_float(const V3 &v) { return {{float(v[0]), float(v[1]), float(v[2])}}; }

// A keyframer node without a parent, its tracks one key each at frame 0.
KeyframerNode view_node(uint16_t chunk_id, const std::string &name, size_t index,
                        const std::vector<std::pair<uint16_t, std::array<double, 4>>> &rest)
{
    KeyframerNode n;
    n.chunk_id = chunk_id;
    n.id = int32_t(index);
    n.name = name;
    for (const auto &r : rest)
        n.tracks.push_back(linear_track(r.first, {0}, {r.second}));
    return n;
}

const tinygltf::Value *member(const tinygltf::Value &v, const char *key)
{
    return v.IsObject() && v.Has(key) ? &v.Get(key) : nullptr;
}

}  // namespace

std::string view_name(const tinygltf::Node &node, const std::string &own)
{
    std::string v = node.name;
    if (const tinygltf::Value *meant = member(node.extras, "name"))
        if (meant->IsString())
            v = meant->Get<std::string>();
    for (const char *tail : {camera_node_suffix, light_node_suffix})
        if (v.size() > std::strlen(tail) && v.compare(v.size() - std::strlen(tail), std::string::npos, tail) == 0)
            v.erase(v.size() - std::strlen(tail));
    return v.empty() ? own : v;
}

void import_views(const tinygltf::Model &model, const ImportOptions &opt, Scene &scene, std::vector<ImportedNode> &nodes,
                  ImportResult &result)
{
    // The rest pose: import_animation moves what opt.animation animates.
    Motion motion(model, -1, opt.fps, result.warnings);
    SceneBox box = scene_box(scene, motion);
    ObjectNames names;
    for (const Mesh &m : scene.meshes)
        names.take(m.name);
    for (const Camera &c : scene.cameras)
        names.take(c.name);
    for (const Light &l : scene.lights)
        names.take(l.name);
    auto name_of = [&](const std::string &own, const char *fallback) {
        std::string wanted = !own.empty() ? own : fallback;
        std::string got = names.take(wanted);
        if (got != wanted)
            result.renames.emplace_back(wanted, got);
        return got;
    };
    auto add_node = [&](ImportedNode::Role role, int gltf_node, KeyframerNode kn, double distance, int object,
                        bool directional) {
        ImportedNode in;
        in.role = role;
        in.gltf_node = gltf_node;
        in.kf_node = scene.keyframer.nodes.size();
        in.target_distance = distance;
        in.object = object;
        in.directional = directional;
        scene.keyframer.nodes.push_back(std::move(kn));
        nodes.push_back(in);
    };

    for (int n : scene_nodes(model, motion)) {
        const tinygltf::Node &node = model.nodes[size_t(n)];
        Mat4 world = mat4_multiply(z_up_matrix(), motion.world(n, 0.0));
        double distance = default_target_diagonals * box.diagonal;
        if (const tinygltf::Value *d = member(node.extras, "target_distance"))
            if (d->IsNumber() && d->GetNumberAsDouble() > 0 && std::isfinite(d->GetNumberAsDouble()))
                distance = d->GetNumberAsDouble();

        if (node.camera >= 0 && size_t(node.camera) < model.cameras.size()) {
            const tinygltf::Camera &gc = model.cameras[size_t(node.camera)];
            Camera cam;
            cam.name = name_of(view_name(node, gc.name), "Camera");
            double hfov = orthographic_hfov_deg;
            if (gc.type == "perspective" && gc.perspective.yfov > 0) {
                double aspect = gc.perspective.aspectRatio > 0 ? gc.perspective.aspectRatio : camera_aspect;
                hfov = degrees(2 * std::atan(std::tan(gc.perspective.yfov / 2) * aspect));
            } else {
                result.warnings.push_back("camera '" + cam.name + "': " +
                                          (gc.type == "orthographic" ? std::string("orthographic")
                                                                     : "type '" + gc.type + "'") +
                                          ", made a perspective camera of " + std::to_string(orthographic_hfov_deg) +
                                          " degrees");
            }
            ViewPlace v = view_place(world, distance, false, box);
            cam.position = to_float(v.position);
            cam.target = to_float(v.target);
            cam.roll = float(v.roll);
            cam.lens = float(camera_lens_of_fov(hfov));
            int index = int(scene.cameras.size());
            scene.cameras.push_back(cam);
            add_node(ImportedNode::Role::camera, n,
                     view_node(LIB3DSC_CHUNK_CAMERA_NODE_TAG, cam.name, scene.keyframer.nodes.size(),
                               {{LIB3DSC_CHUNK_POS_TRACK_TAG, v4(v.position)},
                                {LIB3DSC_CHUNK_FOV_TRACK_TAG, v4(hfov)},
                                {LIB3DSC_CHUNK_ROLL_TRACK_TAG, v4(v.roll)}}),
                     distance, index, false);
            add_node(ImportedNode::Role::camera_target, n,
                     view_node(LIB3DSC_CHUNK_TARGET_NODE_TAG, cam.name, scene.keyframer.nodes.size(),
                               {{LIB3DSC_CHUNK_POS_TRACK_TAG, v4(v.target)}}),
                     distance, index, false);
        }

        const tinygltf::Value *lv = nullptr;
        auto ext = node.extensions.find("KHR_lights_punctual");
        if (ext != node.extensions.end())
            lv = member(ext->second, "light");
        if (!lv || !lv->IsNumber())
            continue;
        int li = lv->GetNumberAsInt();
        if (li < 0 || size_t(li) >= model.lights.size()) {
            result.warnings.push_back("node '" + node.name + "': light " + std::to_string(li) + " does not exist");
            continue;
        }
        const tinygltf::Light &gl = model.lights[size_t(li)];
        Light light;
        light.name = name_of(view_name(node, gl.name), "Light");
        if (gl.color.size() == 3)
            for (size_t c = 0; c < 3; ++c)
                light.color[c] = float(std::isfinite(gl.color[c]) ? std::min(1.0, std::max(0.0, gl.color[c])) : 1.0);
        if (gl.intensity > 0 && std::isfinite(gl.intensity)) {
            light.multiplier = float(gl.intensity);
        } else {
            light.off = true;   // as our exporter writes an off light; turned on it is a plain one
            light.multiplier = 1;
        }
        if (gl.range > 0)
            result.warnings.push_back("light '" + light.name + "': range " + std::to_string(gl.range) +
                                      " dropped (3DS lights have no cut-off range)");
        bool directional = gl.type == "directional";
        if (gl.type != "point" && gl.type != "spot" && !directional) {
            result.warnings.push_back("light '" + light.name + "': type '" + gl.type + "' unknown, left out");
            continue;
        }
        ViewPlace v = view_place(world, distance, directional, box);
        light.position = to_float(v.position);
        int index = int(scene.lights.size());
        std::array<double, 4> color{{light.color[0], light.color[1], light.color[2], 0}};
        if (gl.type == "point") {
            scene.lights.push_back(light);
            add_node(ImportedNode::Role::light, n,
                     view_node(LIB3DSC_CHUNK_LIGHT_NODE_TAG, light.name, scene.keyframer.nodes.size(),
                               {{LIB3DSC_CHUNK_POS_TRACK_TAG, v4(v.position)}, {LIB3DSC_CHUNK_COL_TRACK_TAG, color}}),
                     distance, index, false);
            continue;
        }
        light.spot = true;
        light.target = to_float(v.target);
        if (directional) {
            // The scene's bounding sphere (radius diagonal / 2) inside the
            // hotspot, seen from directional_distance diagonals away; the
            // overshoot flag lights outside the cone too, as the sun does.
            double half = std::atan(0.5 / directional_distance);
            light.hotspot = float(degrees(2 * half));
            light.falloff = float(degrees(2 * std::atan(0.55 / directional_distance)));
            light.overshoot = true;
            result.warnings.push_back("light '" + light.name +
                                      "': directional, made a spot with overshoot " +
                                      std::to_string(directional_distance) + " scene diagonals back along its direction");
        } else {
            light.falloff = float(degrees(2 * gl.spot.outerConeAngle));
            light.hotspot = std::min(light.falloff, float(degrees(2 * gl.spot.innerConeAngle)));   // 3DS: within
        }
        scene.lights.push_back(light);
        add_node(ImportedNode::Role::light, n,
                 view_node(LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG, light.name, scene.keyframer.nodes.size(),
                           {{LIB3DSC_CHUNK_POS_TRACK_TAG, v4(v.position)},
                            {LIB3DSC_CHUNK_COL_TRACK_TAG, color},
                            {LIB3DSC_CHUNK_HOT_TRACK_TAG, v4(light.hotspot)},
                            {LIB3DSC_CHUNK_FALL_TRACK_TAG, v4(light.falloff)}}),
                 distance, index, directional);
        add_node(ImportedNode::Role::light_target, n,
                 view_node(LIB3DSC_CHUNK_L_TARGET_NODE_TAG, light.name, scene.keyframer.nodes.size(),
                           {{LIB3DSC_CHUNK_POS_TRACK_TAG, v4(v.target)}}),
                 distance, index, directional);
    }

    // Ambient light: asset.extras.ambient_light, [r, g, b] 0..1, where a writer gives it.
    if (const tinygltf::Value *a = member(model.asset.extras, "ambient_light"))
        if (a->IsArray() && a->ArrayLen() == 3) {
            scene.has_ambient = true;
            for (int c = 0; c < 3; ++c) {
                double x = a->Get(c).IsNumber() ? a->Get(c).GetNumberAsDouble() : 0.0;
                scene.ambient[size_t(c)] = float(std::isfinite(x) ? std::min(1.0, std::max(0.0, x)) : 0.0);
            }
        }
}

}  // namespace gltf
}  // namespace lib3dsc
