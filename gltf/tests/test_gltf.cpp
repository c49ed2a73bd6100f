// SPDX-License-Identifier: BSD-3-Clause
// Unit checks of the glTF export's real values: the mapping functions, and
// exports of in-memory scenes and data files read back from the JSON text
// (member order is the exporter's own, fixed).
//
//     test_gltf DATA_DIR              the checks
//     test_gltf --facts FILE  what lib3dsc says of FILE, as JSON, for
//                                     check_gltf.py: placed bounds (Y up), drawn
//                                     faces, material names, found texture files,
//                                     the glTF's node, mesh and primitive counts,
//                                     each drawn instance's placed bounds
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "json.hpp"
#include "lib3dsc/gltf.hpp"
#include "lib3dsc/placement.hpp"
#include "lib3dsc/text.hpp"
#include "lib3dsc/texture.hpp"
#include "test_support.hpp"

using namespace lib3dsc;

namespace {

constexpr double pi = 3.14159265358979323846;

// The numbers of the array member key that follows anchor in text (empty if absent).
std::vector<double> numbers_after(const std::string &text, const std::string &anchor, const std::string &key)
{
    std::vector<double> out;
    size_t a = text.find(anchor);
    if (a == std::string::npos)
        return out;
    size_t k = text.find("\"" + key + "\":[", a);
    if (k == std::string::npos)
        return out;
    const char *p = text.c_str() + k + key.size() + 4;
    while (*p && *p != ']') {
        char *end = nullptr;
        out.push_back(std::strtod(p, &end));
        p = *end == ',' ? end + 1 : end;
    }
    return out;
}

double number_after(const std::string &text, const std::string &anchor, const std::string &key)
{
    size_t a = text.find(anchor);
    size_t k = a == std::string::npos ? a : text.find("\"" + key + "\":", a);
    if (k == std::string::npos)
        return std::numeric_limits<double>::quiet_NaN();
    return std::strtod(text.c_str() + k + key.size() + 3, nullptr);
}

Key key_at(uint32_t frame, float x, float y, float z, float w = 0)
{
    Key k;
    k.frame = frame;
    k.value = {{x, y, z, w}};
    return k;
}

void check_mappings()
{
    // lens 35 mm: hfov 2400 / 35 = 68.571 degrees; yfov at 4:3 has tan(yfov/2) = 0.75 tan(hfov/2)
    t3::check_near(gltf::horizontal_fov_deg(35), 68.5714286, 1e-6, "hfov of a 35 mm lens (degrees)");
    t3::check_near(gltf::yfov_from_horizontal(gltf::horizontal_fov_deg(35)),
                   2 * std::atan(0.75 * std::tan(2400.0 / 35 / 2 * pi / 180)), 1e-12, "yfov of a 35 mm lens");
    t3::check_near(gltf::yfov_from_horizontal(gltf::horizontal_fov_deg(35)), 0.9453589, 1e-6, "yfov of 35 mm, radians");
    t3::check_near(gltf::horizontal_fov_deg(0), 45, 0, "a lens of 0 gives 45 degrees");

    gltf::SpotCone c = gltf::spot_cone(30, 45);
    t3::check_near(c.inner, 15 * pi / 180, 1e-12, "hotspot 30 -> inner 15 degrees");
    t3::check_near(c.outer, 22.5 * pi / 180, 1e-12, "falloff 45 -> outer 22.5 degrees");
    c = gltf::spot_cone(200, 240);
    t3::check_near(c.outer, pi / 2, 1e-12, "falloff past 180 clamps to a hemisphere");
    t3::check(c.inner < c.outer, "inner below outer after clamping");
    c = gltf::spot_cone(40, 40);
    t3::check(c.inner < c.outer && c.inner > c.outer * 0.99, "hotspot = falloff: inner just below outer");

    t3::check_near(gltf::flip_v(0.125f), 0.875, 0, "V flip");

    MapInfo m;
    m.u_scale = 2, m.v_scale = 3, m.u_offset = 0.25f, m.v_offset = 0.5f;
    gltf::TextureTransform t = gltf::texture_transform(m);
    t3::check_near(t.scale[0], 2, 0, "texture transform: u scale");
    t3::check_near(t.scale[1], 3, 0, "texture transform: v scale");
    t3::check_near(t.offset[0], 0.25, 1e-7, "texture transform: u offset");
    t3::check_near(t.offset[1], 1 - 0.5 - 3, 1e-7, "texture transform: v offset through the flip");
    // The flipped transform maps the flipped image of a point where 3DS's maps it.
    m.rotation = 30;
    t = gltf::texture_transform(m);
    double u = 0.3, v = 0.6, th = 30 * pi / 180;
    double su = 2 * u, sv = 3 * v;   // 3DS: R(theta) S t + o
    double u3 = std::cos(th) * su - std::sin(th) * sv + 0.25, v3 = std::sin(th) * su + std::cos(th) * sv + 0.5;
    double gx = t.scale[0] * u, gy = t.scale[1] * (1 - v);   // glTF: T R(-r) S y
    double ug = std::cos(t.rotation) * gx + std::sin(t.rotation) * gy + t.offset[0];
    double vg = -std::sin(t.rotation) * gx + std::cos(t.rotation) * gy + t.offset[1];
    t3::check_near(ug, u3, 1e-6, "rotated transform: u agrees through the flip");
    t3::check_near(vg, 1 - v3, 1e-6, "rotated transform: v agrees through the flip");

    Material mat;
    mat.defined = true;
    mat.diffuse = {{0.5f, 0.25f, 1}};
    mat.transparency = 0.25f;
    mat.shininess = 0.75f;
    mat.self_illum = 0.5f;
    gltf::PbrMaterial p = gltf::pbr_material(mat);
    t3::check_near(p.base_color[3], 0.75, 1e-7, "alpha = 1 - transparency");
    t3::check(p.blend, "transparent material blends");
    t3::check_near(p.roughness, 0.25, 1e-7, "roughness = 1 - shininess");
    t3::check_near(p.emissive[1], 0.125, 1e-7, "emissive = diffuse * self-illumination");
    t3::check_near(p.metallic, 0, 0, "not metal");

    Mat4 look = gltf::look_at({{0, 0, 0}}, {{0, 10, 0}}, 0);
    t3::check_near(look[2 * 4 + 2], 0, 1e-12, "look along +Y: -Z column has no z");
    t3::check_near(look[1 * 4 + 2], -1, 1e-12, "look along +Y: node -Z is world +Y");
    t3::check_near(look[2 * 4 + 1], 1, 1e-12, "look along +Y: node +Y is world +Z (up)");
    t3::check_near(look[0 * 4 + 0], 1, 1e-12, "look along +Y: node +X (right) is world +X");
    look = gltf::look_at({{0, 0, 0}}, {{0, 10, 0}}, 90);
    t3::check_near(look[0 * 4 + 1], -1, 1e-12, "roll 90: the up vector turns to the camera's left (-X)");
    t3::check_near(look[2 * 4 + 0], 1, 1e-12, "roll 90: the right vector turns up (+Z)");
}

// A scene in memory: a triangle "tri" with UVs, a Latin-1 material name, a
// keyframer node moving it from (0,0,0) at 0 to (10,20,30) at 10, a spot.
Scene small_scene()
{
    Scene s;
    Material m;
    m.name = "caf\xe9";
    m.defined = true;
    m.diffuse = {{1, 0, 0}};
    s.materials.push_back(m);
    Mesh mesh;
    mesh.name = "tri";
    mesh.points = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    mesh.uvs = {0.25f, 0.125f, 0.25f, 0.125f, 0.25f, 0.125f};
    mesh.faces = {{0, 1, 2, 7}};
    mesh.smoothing = {1};
    mesh.face_material = {0};
    s.meshes.push_back(mesh);
    s.mesh_count = 1;
    Light spot;
    spot.name = "Spot01";
    spot.spot = true;
    spot.position = {{0, 0, 10}};
    spot.hotspot = 30;
    spot.falloff = 45;
    spot.multiplier = 2;
    s.lights.push_back(spot);
    Camera cam;
    cam.name = "Cam01";
    cam.position = {{0, -10, 0}};
    cam.lens = 35;
    s.cameras.push_back(cam);
    KeyframerNode n;
    n.chunk_id = LIB3DSC_CHUNK_OBJECT_NODE_TAG;
    n.name = "tri";
    Track pos;
    pos.chunk_id = LIB3DSC_CHUNK_POS_TRACK_TAG;
    pos.keys = {key_at(0, 0, 0, 0), key_at(10, 10, 20, 30)};
    n.tracks.push_back(pos);
    s.keyframer.nodes.push_back(n);
    s.keyframer.has_segment = true;
    s.keyframer.segment_start = 0;
    s.keyframer.segment_end = 10;
    s.has_frames = true;
    s.frame_end = 10;
    return s;
}

void check_small_scene()
{
    Scene s = small_scene();
    gltf::ExportOptions opt;
    opt.frame = 5;
    gltf::Export e = gltf::export_scene(s, "mem/none.3ds", "out.gltf", opt);
    KeyframerTree tree(s.keyframer);
    NodePose at5 = tree.evaluate_local(0, 5);
    std::vector<double> t = numbers_after(e.json, "\"nodes\":[", "translation");
    t3::check_eq(t.size(), size_t(3), "node translation at frame 5");
    for (size_t k = 0; k < 3 && k < t.size(); ++k)
        t3::check_near(t[k], at5.position[k], 1e-12, "node translation = KeyframerTree at frame 5");
    t3::check_near(t.size() == 3 ? t[1] : 0, 10, 1e-9, "two default keys interpolate linearly (y at 5)");
    t3::check(e.json.find("\"name\":\"caf\xc3\xa9\"") != std::string::npos, "Latin-1 e-acute written as UTF-8");
    // TEXCOORD_0 is the third accessor; its min follows the second's max.
    std::vector<double> uvmin;
    size_t at = 0;
    for (int i = 0; i < 3; ++i)
        at = e.json.find("\"componentType\":5126", at + 1);
    uvmin = numbers_after(e.json.substr(at), "\"type\":\"VEC2\"", "min");
    t3::check(uvmin.size() == 2 && std::fabs(uvmin[0] - 0.25) < 1e-7 && std::fabs(uvmin[1] - 0.875) < 1e-7,
              "TEXCOORD_0 (0.25, 0.125) written as (0.25, 0.875)");
    t3::check_near(number_after(e.json, "\"type\":\"spot\"", "innerConeAngle"), 15 * pi / 180, 1e-12, "spot inner cone");
    t3::check_near(number_after(e.json, "\"type\":\"spot\"", "outerConeAngle"), 22.5 * pi / 180, 1e-12, "spot outer cone");
    t3::check_near(number_after(e.json, "\"KHR_lights_punctual\":{\"lights\"", "intensity"), 2, 0, "intensity = multiplier");
    t3::check_near(number_after(e.json, "\"perspective\"", "yfov"), 0.9453589, 1e-6, "camera yfov (lens 35)");
    t3::check(e.json.find("\"animations\"") != std::string::npos, "a moving node is animated");
    t3::check(!e.bin.empty() && e.bin.size() % 4 == 0, "the buffer is 4-byte aligned");
    std::vector<uint8_t> glb = gltf::glb_bytes(e);
    t3::check(glb.size() % 4 == 0 && glb[0] == 'g' && glb[1] == 'l' && glb[2] == 'T' && glb[3] == 'F', "GLB header");
    uint32_t total = uint32_t(glb[8]) | uint32_t(glb[9]) << 8 | uint32_t(glb[10]) << 16 | uint32_t(glb[11]) << 24;
    t3::check_eq(total, glb.size(), "GLB length field");
}

// A camera's angle is the scene layer's PosedCamera::fov: with no angle (NaN,
// a lens of 0) glTF writes 45 degrees; an infinite lens is 2400 / lens = 0
// degrees, written as the narrowest yfov (0.01 degrees), as CameraFOVs gives 0.
void check_lensless_cameras()
{
    Scene s = small_scene();
    s.cameras[0].lens = 0;
    gltf::Export e = gltf::export_scene(s, "mem/none.3ds", "out.gltf");
    t3::check_near(number_after(e.json, "\"perspective\"", "yfov"), 2 * std::atan(0.75 * std::tan(22.5 * pi / 180)),
                   1e-12, "lens 0: yfov from 45 degrees");
    s.cameras[0].lens = std::numeric_limits<float>::infinity();
    e = gltf::export_scene(s, "mem/none.3ds", "out.gltf");
    t3::check_near(number_after(e.json, "\"perspective\"", "yfov"), 2 * std::atan(0.75 * std::tan(0.005 * pi / 180)),
                   1e-12, "an infinite lens: 0 degrees, the narrowest yfov");
}

// RotatingCube.3DS at frame 37: the node's rotation is the keyframer's.
void check_data_file(const std::string &data)
{
    Scene s;
    if (!t3::check(bool(read_path(data + "/assimp/models/3DS/RotatingCube.3DS", s)), "RotatingCube.3DS reads"))
        return;
    gltf::ExportOptions opt;
    opt.frame = 37;
    gltf::Export e = gltf::export_scene(s, data + "/assimp/models/3DS/RotatingCube.3DS", "out.glb", opt);
    KeyframerTree tree(s.keyframer);
    NodePose p = tree.evaluate_local(0, 37);
    std::string anchor = "{\"name\":\"" + to_utf8(s.keyframer.nodes[0].name) + "\"";
    std::vector<double> r = numbers_after(e.json, anchor, "rotation");
    if (t3::check_eq(r.size(), size_t(4), "RotatingCube node rotation at 37")) {
        double dot = r[0] * p.rotation.x + r[1] * p.rotation.y + r[2] * p.rotation.z + r[3] * p.rotation.w;
        t3::check_near(std::fabs(dot), 1, 1e-9, "node rotation = KeyframerTree's at frame 37");
        t3::check(std::fabs(p.rotation.w) < 0.9999, "the cube has turned at frame 37");
    }
    t3::check(e.json.find("\"path\":\"rotation\"") != std::string::npos, "RotatingCube has a rotation channel");
}

// TargetCameraAnim.3ds stores a 53.33 mm lens and a 45-degree FOV key: the
// lens rule gives the key's angle; the export writes the key's.
void check_lens_rule(const std::string &data)
{
    Scene s;
    if (!t3::check(bool(read_path(data + "/assimp/models/3DS/TargetCameraAnim.3ds", s)), "TargetCameraAnim.3ds reads") ||
        !t3::check_eq(s.cameras.size(), size_t(1), "TargetCameraAnim.3ds: one camera"))
        return;
    t3::check_near(gltf::horizontal_fov_deg(s.cameras[0].lens), 45, 1e-5, "2400 / 53.33 mm = the FOV key's 45 degrees");
    gltf::Export e = gltf::export_scene(s, data + "/assimp/models/3DS/TargetCameraAnim.3ds", "out.glb");
    t3::check_near(number_after(e.json, "\"perspective\"", "yfov"), 2 * std::atan(0.75 * std::tan(22.5 * pi / 180)),
                   1e-12, "TargetCameraAnim.3ds: yfov from the 45-degree FOV key");
}

// The text of the node object named name ({"name":"..." up to its closing brace).
std::string node_text(const std::string &text, const std::string &name)
{
    size_t a = text.find("{\"name\":\"" + name + "\"");
    if (a == std::string::npos)
        return std::string();
    int depth = 0;
    for (size_t i = a; i < text.size(); ++i) {
        depth += text[i] == '{' ? 1 : text[i] == '}' ? -1 : 0;
        if (depth == 0)
            return text.substr(a, i + 1 - a);
    }
    return std::string();
}

// A node's T * R * S from its JSON text (glTF's defaults where absent).
Mat4 node_trs(const std::string &node)
{
    std::vector<double> t = numbers_after(node, "{", "translation"), r = numbers_after(node, "{", "rotation"),
                        sc = numbers_after(node, "{", "scale");
    Quat q;
    if (r.size() == 4)
        q.x = r[0], q.y = r[1], q.z = r[2], q.w = r[3];
    Mat4 m = quat_matrix(q);
    for (size_t row = 0; row < 3; ++row)
        for (size_t col = 0; col < 3; ++col)
            m[row * 4 + col] *= sc.size() == 3 ? sc[col] : 1.0;
    for (size_t row = 0; row < 3; ++row)
        m[row * 4 + 3] = t.size() == 3 ? t[row] : 0.0;
    return m;
}

// A sheared mesh matrix (no TRS holds its inverse) drawn by two nodes, one
// an instance, with pivots, a rotation and a non-uniform scale: every node
// is TRS (no "matrix"), the mesh is written once with the shear baked in,
// and each node's drawing (its TRS chain times POSITION) is placement's
// DrawnInstance::transform times the stored vertices, within 1e-5 of the
// diagonal.  Camera and spot nodes carry the eye-target distance.
void check_sheared_mesh()
{
    Scene s = small_scene();
    s.keyframer.nodes.clear();
    Mesh &m = s.meshes[0];
    m.name = "Box";
    m.points.clear();
    for (int i = 0; i < 8; ++i)
        m.points.insert(m.points.end(), {float(i & 1) * 4 + 1, float(i >> 1 & 1) * 3 - 2, float(i >> 2) * 5 + 0.5f});
    m.uvs.clear();
    m.faces = {{0, 1, 3, 7}, {0, 3, 2, 7}, {4, 7, 5, 7}, {4, 6, 7, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
    m.smoothing = std::vector<uint32_t>(6, 1);
    m.face_material = std::vector<int32_t>(6, 0);
    m.matrix = {{2, 0, 0, 0.5f, 1, 0, 0, 0.3f, 1.5f, 1, 2, 3}};   // Y leans on X, Z on Y
    m.has_matrix = true;
    auto object_node = [&](const char *instance, std::array<float, 3> pivot, std::array<float, 3> pos) {
        KeyframerNode n;
        n.chunk_id = LIB3DSC_CHUNK_OBJECT_NODE_TAG;
        n.name = "Box";
        n.instance = instance;
        n.pivot = pivot;
        Track t;
        t.chunk_id = LIB3DSC_CHUNK_POS_TRACK_TAG;
        t.keys = {key_at(0, pos[0], pos[1], pos[2])};
        n.tracks.push_back(t);
        t.chunk_id = LIB3DSC_CHUNK_ROT_TRACK_TAG;
        t.keys = {key_at(0, 0.7f, 0.2f, 0.3f, 0.9f)};
        n.tracks.push_back(t);
        t.chunk_id = LIB3DSC_CHUNK_SCL_TRACK_TAG;
        t.keys = {key_at(0, 1, 2, 0.5f)};
        n.tracks.push_back(t);
        s.keyframer.nodes.push_back(n);
    };
    object_node("", {{0.5f, 0, 1}}, {{10, 0, 0}});
    object_node("b2", {{0, 1, 0}}, {{-5, 3, 2}});
    gltf::ExportOptions opt;
    opt.frame = 0;
    gltf::Export e = gltf::export_scene(s, "mem/none.3ds", "out.gltf", opt);
    t3::check(e.json.find("\"matrix\"") == std::string::npos, "sheared mesh: no node matrix");
    t3::check(e.json.find("\"baked_mesh_matrix\":[2,0,0,0.5,1,0,0,0.30") != std::string::npos,
              "the baked mesh keeps its mesh matrix in extras");
    t3::check(e.json.find("\"mesh\":1") == std::string::npos, "both nodes share one glTF mesh");
    Placement placed = Placer(s).place(PlaceOptions());
    if (!t3::check_eq(placed.drawn.size(), size_t(2), "two drawn instances"))
        return;
    // POSITION is the first accessor, at the buffer's start: the 8 stored
    // vertices first (the smoothing split's extra points after them).
    std::vector<float> pos(24);
    if (!t3::check(e.bin.size() >= pos.size() * 4, "buffer holds the positions"))
        return;
    std::memcpy(pos.data(), e.bin.data(), pos.size() * 4);
    double lo = 1e300, hi = -1e300, worst = 0;
    std::vector<std::array<double, 3>> want;
    for (const DrawnInstance &d : placed.drawn)
        for (size_t v = 0; v < 8; ++v) {
            want.push_back(mat4_apply(d.transform, {{m.points[v * 3], m.points[v * 3 + 1], m.points[v * 3 + 2]}}));
            for (double x : want.back())
                lo = std::min(lo, x), hi = std::max(hi, x);
        }
    const double diag = std::sqrt(3.0) * (hi - lo);
    const char *names[2] = {"Box", "Box.b2"};
    for (size_t i = 0; i < 2; ++i) {
        std::string node = node_text(e.json, names[i]), child = node_text(e.json, std::string(names[i]) + " (mesh)");
        if (!t3::check(!node.empty() && !child.empty(), std::string(names[i]) + " and its mesh child written"))
            continue;
        Mat4 world = mat4_multiply(node_trs(node), node_trs(child));
        for (size_t v = 0; v < 8; ++v) {
            std::array<double, 3> got = mat4_apply(world, {{pos[v * 3], pos[v * 3 + 1], pos[v * 3 + 2]}});
            for (size_t k = 0; k < 3; ++k)
                worst = std::max(worst, std::fabs(got[k] - want[i * 8 + v][k]));
        }
    }
    t3::check(worst <= 1e-5 * diag, "sheared mesh drawn where placement draws it (worst " + std::to_string(worst) +
                                        ", diagonal " + std::to_string(diag) + ")");
    // The unsheared matrix of the same mesh: not baked, the node holds it.
    s.meshes[0].matrix = {{0, 2, 0, -2, 0, 0, 0, 0, 3, 1, 2, 3}};
    e = gltf::export_scene(s, "mem/none.3ds", "out.gltf", opt);
    t3::check(e.json.find("baked_mesh_matrix") == std::string::npos, "a rotation and scale is not baked");
    t3::check(numbers_after(node_text(e.json, "Box (mesh)"), "{", "scale").size() == 3, "its node holds the scale");

    // extras.target_distance: camera (0,-10,0) -> its target (0,0,0); the spot
    // at (0,0,10) -> its target (0,0,0).
    t3::check_near(number_after(e.json, "\"camera\":0,", "target_distance"), 10, 1e-12, "camera target distance");
    t3::check_near(number_after(e.json, "\"KHR_lights_punctual\":{\"light\":0}", "target_distance"), 10, 1e-12,
                   "spot target distance");
}

// Node names are unique (assimp refuses two nodes of one name): two object
// nodes of one name, a camera with its keyframer node and target, a spot.
void check_node_names()
{
    Scene s = small_scene();
    s.keyframer.nodes.push_back(s.keyframer.nodes[0]);   // "tri" twice, no instance name
    KeyframerNode cam;
    cam.chunk_id = LIB3DSC_CHUNK_CAMERA_NODE_TAG;
    cam.name = "Cam01";
    s.keyframer.nodes.push_back(cam);
    cam.chunk_id = LIB3DSC_CHUNK_TARGET_NODE_TAG;
    s.keyframer.nodes.push_back(cam);
    gltf::Export e = gltf::export_scene(s, "mem/none.3ds", "out.gltf");
    // The nodes' own names: "name" members one level inside the nodes array's
    // objects (extras.name is one deeper; the names here hold no braces), in
    // the top-level nodes array (not scenes[0].nodes).
    std::vector<std::string> names;
    int depth = 0;
    for (size_t i = e.json.find("\"nodes\":[{") + 9; i < e.json.size() && depth >= 0; ++i) {
        char c = e.json[i];
        depth += c == '{' || c == '[' ? 1 : c == '}' || c == ']' ? -1 : 0;
        if (depth == 1 && e.json.compare(i, 8, "\"name\":\"") == 0) {
            size_t from = i + 8;
            names.push_back(e.json.substr(from, e.json.find('"', from) - from));
            i = from + names.back().size();
        }
    }
    std::set<std::string> unique(names.begin(), names.end());
    t3::check_eq(unique.size(), names.size(), "every node name is unique");
    for (const char *want : {"3DS Z up to glTF Y up", "tri", "tri #2", "tri (mesh)", "tri #2 (mesh)", "Cam01",
                             "Cam01.target", "Cam01 (camera)", "Spot01 (light)"})
        t3::check(unique.count(want) == 1, std::string("a node named '") + want + "'");
    t3::check_eq(names.size(), size_t(9), "nine nodes");
    t3::check(node_text(e.json, "tri #2").find("\"extras\":{\"name\":\"tri\"}") != std::string::npos,
              "the renamed node keeps its name in extras.name");
}

// --facts: lib3dsc's own view of FILE for check_gltf.py.
int facts(const std::string &file, const char *frame)
{
    Scene s;
    ReadResult r = read_path(file, s);
    if (!r) {
        std::fprintf(stderr, "%s\n", r.message.c_str());
        return 2;
    }
    PlaceOptions po;
    if (frame)
        po.frame = std::strtod(frame, nullptr);
    Placer placer(s);
    Placement placed = placer.place(po);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    uint64_t faces = 0;
    std::vector<float> xyz;
    std::vector<bool> used(s.materials.size(), false);
    size_t morphed = 0;
    std::string instances;   // per drawn instance with faces, in order: its placed bounds, null when hidden
    for (const DrawnInstance &d : placed.drawn) {
        const Mesh &m = s.meshes[d.mesh];
        morphed += d.mesh != d.node_mesh;
        for (int32_t f : m.face_material)
            if (f >= 0 && size_t(f) < used.size())
                used[size_t(f)] = true;
        if (m.faces.empty())
            continue;
        instances += instances.empty() ? "" : ", ";
        if (d.hidden) {
            instances += "null";
            continue;
        }
        faces += m.faces.size();
        place_points(m, d.transform, xyz);
        double ilo[3] = {1e300, 1e300, 1e300}, ihi[3] = {-1e300, -1e300, -1e300};
        for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
            double p[3] = {xyz[i], xyz[i + 2], -double(xyz[i + 1])};   // Z up -> Y up
            for (int k = 0; k < 3; ++k) {
                ilo[k] = std::min(ilo[k], p[k]);
                ihi[k] = std::max(ihi[k], p[k]);
            }
        }
        char buf[160];
        std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]", ilo[0], ilo[1], ilo[2], ihi[0], ihi[1],
                      ihi[2]);
        instances += buf;
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], ilo[k]);
            hi[k] = std::max(hi[k], ihi[k]);
        }
    }
    // The glTF the exporter means to write: the root, every keyframer node, a
    // mesh child per drawing node (and a visibility node where it has a hide
    // track), a node per mesh no node draws, per camera and per light; one
    // mesh per drawn mesh with faces (a reader builds those a node uses), one
    // primitive per material its faces use.
    KeyframerTree tree(s.keyframer);
    size_t nodes = 1 + s.keyframer.nodes.size() + s.cameras.size() + s.lights.size(), meshes = 0, primitives = 0;
    std::set<uint32_t> drawn_meshes;
    for (const DrawnInstance &d : placed.drawn)
        if (!s.meshes[d.mesh].faces.empty()) {
            nodes += 1 + (d.node >= 0 && tree.curve(size_t(d.node), LIB3DSC_CHUNK_HIDE_TRACK_TAG) ? 1 : 0);
            drawn_meshes.insert(d.mesh);
        }
    for (uint32_t i : drawn_meshes) {
        const Mesh &m = s.meshes[i];
        ++meshes;
        std::set<int> groups;
        for (size_t f = 0; f < m.faces.size(); ++f) {
            int g = f < m.face_material.size() ? m.face_material[f] : -1;
            groups.insert(g >= 0 && size_t(g) < s.materials.size() ? g : -1);
        }
        primitives += groups.size();
    }
    std::string out = "{\"drawn_faces\": " + std::to_string(faces) + ", \"gltf_nodes\": " + std::to_string(nodes) +
                      ", \"gltf_meshes\": " + std::to_string(meshes) + ", \"gltf_primitives\": " +
                      std::to_string(primitives) + ", \"morphed\": " + std::to_string(morphed) +
                      ", \"animated\": " + (placer.is_animated() ? "true" : "false") + ", \"segment\": [" +
                      std::to_string(placer.frames().start) + ", " + std::to_string(placer.frames().end) + "], \"bounds\": [";
    char buf[64];
    for (int k = 0; k < 6; ++k) {
        std::snprintf(buf, sizeof buf, "%s%.9g", k ? ", " : "", k < 3 ? lo[k] : hi[k - 3]);
        out += buf;
    }
    out += "], \"instances\": [" + instances + "], \"materials\": [";
    std::string text;
    bool first = true;
    for (size_t i = 0; i < s.materials.size(); ++i) {
        if (!used[i])
            continue;
        text.clear();
        gltf::json::write_string(to_utf8(s.materials[i].name), text);
        out += (first ? "" : ", ") + text;
        first = false;
    }
    out += "], \"textures\": [";
    TextureFinder finder = TextureFinder::for_model(file);
    first = true;
    for (size_t i = 0; i < s.materials.size(); ++i) {
        const MapInfo *map = used[i] ? s.materials[i].find_map(LIB3DSC_CHUNK_MAT_TEXMAP) : nullptr;
        std::string found = map ? finder.find(map->file_name) : std::string();
        if (found.empty())
            continue;
        text.clear();
        gltf::json::write_string(std::filesystem::path(found).filename().string(), text);
        out += (first ? "" : ", ") + text;
        first = false;
    }
    out += "]}";
    std::puts(out.c_str());
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    if ((argc == 3 || argc == 4) && std::string(argv[1]) == "--facts")
        return facts(argv[2], argc == 4 ? argv[3] : nullptr);
    if (argc != 2) {
        std::fputs("usage: test_gltf DATA_DIR | test_gltf --facts FILE [FRAME]\n", stderr);
        return 2;
    }
    check_mappings();
    check_small_scene();
    check_lensless_cameras();
    check_sheared_mesh();
    check_node_names();
    check_data_file(argv[1]);
    check_lens_rule(argv[1]);
    return tk_finish("gltf");
}
