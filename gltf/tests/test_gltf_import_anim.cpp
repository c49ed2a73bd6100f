// SPDX-License-Identifier: BSD-3-Clause
// glTF import, the animated half: glTF files written here (JSON with a
// data-URI buffer) with every interpolation kind, on- and off-grid keys, a
// turn over 180 degrees between keys, cameras and every light kind; the
// Scene that import_views / import_animation build is evaluated by
// KeyframerTree at every integer frame (and again after write_path and
// read_path) against closed-form values of the glTF worked out here.
//
//     test_gltf_import_anim tracks|views WORK_DIR
//     test_gltf_import_anim roundtrip WORK_DIR DATA_DIR   data files' cameras and
//                                     lights through our exporter and back, and
//                                     Blender's camera_lights.glb against Blender
#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "base64.hpp"
#include "import_animation.hpp"
#include "import_motion.hpp"
#include "import_views.hpp"
#include "lib3dsc/gltf.hpp"
#include "lib3dsc/posing.hpp"
#include "lib3dsc/write.hpp"
#include "test_support.hpp"

using namespace lib3dsc;
using gltf::ImportedNode;

namespace {

constexpr double pi = 3.14159265358979323846;

// ---- a glTF file in JSON, its buffer a data URI ----

struct Doc {
    std::vector<uint8_t> bin;
    std::vector<std::string> accessors, views, nodes, samplers, channels;
    std::string extra;   // more top-level members, each with a trailing comma

    int floats(const std::vector<float> &v, const char *type)
    {
        size_t at = bin.size();
        bin.resize(at + v.size() * 4);
        std::memcpy(bin.data() + at, v.data(), v.size() * 4);
        size_t width = std::string(type) == "SCALAR" ? 1 : std::string(type) == "VEC3" ? 3 : 4;
        views.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(at) + ",\"byteLength\":" +
                        std::to_string(v.size() * 4) + "}");
        std::ostringstream a;
        a << "{\"bufferView\":" << views.size() - 1 << ",\"componentType\":5126,\"count\":" << v.size() / width
          << ",\"type\":\"" << type << "\"";
        if (width == 1) {
            float lo = v[0], hi = v[0];
            for (float x : v)
                lo = std::min(lo, x), hi = std::max(hi, x);
            a << ",\"min\":[" << lo << "],\"max\":[" << hi << "]";
        }
        a << "}";
        accessors.push_back(a.str());
        return int(accessors.size()) - 1;
    }
    int node(const std::string &json)
    {
        nodes.push_back(json);
        return int(nodes.size()) - 1;
    }
    void channel(int node, const char *path, const char *interp, const std::vector<float> &times,
                 const std::vector<float> &values, const char *type)
    {
        int in = floats(times, "SCALAR"), out = floats(values, type);
        samplers.push_back("{\"input\":" + std::to_string(in) + ",\"output\":" + std::to_string(out) +
                           ",\"interpolation\":\"" + interp + "\"}");
        channels.push_back("{\"sampler\":" + std::to_string(samplers.size() - 1) + ",\"target\":{\"node\":" +
                           std::to_string(node) + ",\"path\":\"" + path + "\"}}");
    }
    static std::string list(const std::vector<std::string> &v)
    {
        std::string s;
        for (size_t i = 0; i < v.size(); ++i)
            s += (i ? "," : "") + v[i];
        return s;
    }
    std::string json(const std::string &scene_nodes) const
    {
        while (bin.size() % 4)
            const_cast<std::vector<uint8_t> &>(bin).push_back(0);
        std::string s = "{\"asset\":{\"version\":\"2.0\",\"extras\":{\"ambient_light\":[0.1,0.2,0.3]}}," + extra +
                        "\"scene\":0,\"scenes\":[{\"nodes\":[" + scene_nodes + "]}],\"nodes\":[" + list(nodes) + "],";
        if (!channels.empty())
            s += "\"animations\":[{\"name\":\"take\",\"samplers\":[" + list(samplers) + "],\"channels\":[" +
                 list(channels) + "]}],";
        s += "\"accessors\":[" + list(accessors) + "],\"bufferViews\":[" + list(views) + "],\"buffers\":[{\"byteLength\":" +
             std::to_string(bin.size()) + ",\"uri\":\"data:application/octet-stream;base64," + base64(bin) + "\"}]}";
        return s;
    }
};

bool load(const std::string &json, tinygltf::Model &model)
{
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    bool ok = loader.LoadASCIIFromString(&model, &err, &warn, json.c_str(), unsigned(json.size()), "");
    return t3::check(ok, "tinygltf reads the test's glTF: " + err + warn);
}

// ---- 3DS side ----

Mat4 translate(double x, double y, double z)
{
    Mat4 m = mat4_identity();
    m[3] = x, m[7] = y, m[11] = z;
    return m;
}
Mat4 rot_z(double a)
{
    Mat4 m = mat4_identity();
    m[0] = std::cos(a), m[1] = -std::sin(a), m[4] = std::sin(a), m[5] = std::cos(a);
    return m;
}
Mat4 rot_y(double a)
{
    Mat4 m = mat4_identity();
    m[0] = std::cos(a), m[2] = std::sin(a), m[8] = -std::sin(a), m[10] = std::cos(a);
    return m;
}
Mat4 scale(double s)
{
    Mat4 m = mat4_identity();
    m[0] = m[5] = m[10] = s;
    return m;
}
// glTF Y up -> 3DS Z up: (x, y, z) -> (x, -z, y).
Mat4 z_up()
{
    Mat4 m = mat4_identity();
    m[5] = 0, m[6] = -1, m[9] = 1, m[10] = 0;
    return m;
}

// How far two world matrices are, in lengths: translations directly, the
// linear part as its effect on a diagonal-long lever.
double matrix_error(const Mat4 &a, const Mat4 &b, double diagonal)
{
    double e = 0;
    for (size_t r = 0; r < 3; ++r)
        for (size_t c = 0; c < 4; ++c)
            e = std::max(e, std::fabs(a[r * 4 + c] - b[r * 4 + c]) * (c == 3 ? 1 : diagonal));
    return e;
}

Mesh box_mesh(double half)
{
    Mesh m;
    m.name = "box";
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k)
            m.points.push_back(float((i >> k & 1) ? half : -half));
    m.faces.push_back(Face{0, 1, 2, 7});
    m.smoothing.push_back(0);
    m.face_material.push_back(-1);
    return m;
}

KeyframerNode object_node(const std::string &name, int parent_index, const std::array<double, 3> &pos)
{
    KeyframerNode n;
    n.chunk_id = LIB3DSC_CHUNK_OBJECT_NODE_TAG;
    n.name = name;
    n.parent = parent_index < 0 ? 0xFFFF : uint16_t(parent_index);
    n.tracks.push_back(gltf::linear_track(LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {{{pos[0], pos[1], pos[2], 0}}}));
    n.tracks.push_back(gltf::linear_track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {0}, {{{0, 0, 0, 1}}}));
    n.tracks.push_back(gltf::linear_track(LIB3DSC_CHUNK_SCL_TRACK_TAG, {0}, {{{1, 1, 1, 0}}}));
    return n;
}

size_t keys_of(const KeyframerNode &n, uint16_t id)
{
    const Track *t = n.track(id);
    return t ? t->keys.size() : 0;
}

bool has_warning(const gltf::ImportResult &r, const std::string &part)
{
    for (const std::string &w : r.warnings)
        if (w.find(part) != std::string::npos)
            return true;
    return false;
}

// Written and read back: the same keyframer as far as the checks go.
bool round_trip(const Scene &scene, const std::string &path, Scene &back)
{
    WriteResult w = write_path(path, scene);
    if (!t3::check(w.ok, "write_path " + path + ": " + w.message))
        return false;
    ReadResult r = read_path(path, back);
    return t3::check(r.ok, "read_path " + path + ": " + r.message);
}

// ---- rotation_keys (scene layer) against KeyframerTree ----

void check_rotation_keys()
{
    // Absolute rotations with turns of 0, 90, 200 (taken as -160), 179 and
    // 359 (as -1) degrees between keys, about changing axes, and q and -q.
    std::vector<Quat> abs;
    Quat q;
    const double turns[][4] = {{0, 0, 0, 1}, {90, 1, 0, 0}, {200, 0, 0, 1}, {179, 0, 1, 1}, {359, 1, 2, 3}, {0, 0, 0, 1}};
    for (const auto &t : turns) {
        double n = std::sqrt(t[1] * t[1] + t[2] * t[2] + t[3] * t[3]), h = t[0] * pi / 360;
        q = quat_multiply(Quat{std::cos(h), std::sin(h) * t[1] / n, std::sin(h) * t[2] / n, std::sin(h) * t[3] / n}, q);
        abs.push_back(q);
    }
    abs[3] = Quat{-abs[3].w, -abs[3].x, -abs[3].y, -abs[3].z};   // the same rotation
    std::vector<std::array<double, 4>> keys = rotation_keys(abs);
    Keyframer kf;
    KeyframerNode n;
    n.chunk_id = LIB3DSC_CHUNK_OBJECT_NODE_TAG;
    n.name = "r";
    std::vector<uint32_t> frames;
    for (size_t i = 0; i < keys.size(); ++i)
        frames.push_back(uint32_t(10 * i));
    n.tracks.push_back(gltf::linear_track(LIB3DSC_CHUNK_ROT_TRACK_TAG, frames, keys));
    kf.nodes.push_back(n);
    KeyframerTree tree(kf);
    double worst = 0, biggest = 0;
    for (size_t i = 0; i < abs.size(); ++i) {
        Quat got = tree.evaluate(10.0 * i)[0].rotation;
        double d = std::fabs(got.w * abs[i].w + got.x * abs[i].x + got.y * abs[i].y + got.z * abs[i].z);
        worst = std::max(worst, 2 * std::acos(std::min(1.0, d)));
        biggest = std::max(biggest, keys[i][0]);
    }
    t3::check(worst < 1e-6, "rotation_keys: KeyframerTree gives every absolute rotation back (worst " +
                                std::to_string(worst) + " rad)");
    t3::check(biggest <= pi + 1e-12, "rotation_keys: every key turns the short way (at most 180 degrees)");
    t3::check_near(keys[2][0], 160 * pi / 180, 1e-6, "rotation_keys: 200 degrees taken as a 160-degree turn");
    t3::check_near(keys[5][0], 0, 1e-6, "rotation_keys: the same rotation again turns by 0");
    // Half way between keys 1 and 2 the track has turned 80 degrees back about Z.
    Quat mid = tree.evaluate(15)[0].rotation, want = quat_multiply(Quat{std::cos(-80 * pi / 360), 0, 0, std::sin(-80 * pi / 360)}, abs[1]);
    double d = std::fabs(mid.w * want.w + mid.x * want.x + mid.y * want.y + mid.z * want.z);
    t3::check(2 * std::acos(std::min(1.0, d)) < 1e-6, "rotation_keys: a continuity -1 segment is glTF's short slerp");
}

// ---- animation tracks ----

void check_tracks(const std::string &work)
{
    Doc d;
    // Nodes: 0 lin, 1 child, 2 step, 3 cubic, 4 offgrid, 5 spin, 6 zup, 7 lin's visibility, 8 stepoff.
    d.node("{\"name\":\"lin\",\"children\":[1,7]}");
    d.node("{\"name\":\"child\",\"translation\":[1,0,0]}");
    d.node("{\"name\":\"step\"}");
    d.node("{\"name\":\"cubic\"}");
    d.node("{\"name\":\"offgrid\"}");
    d.node("{\"name\":\"spin\"}");
    d.node("{\"name\":\"zup\"}");
    d.node("{\"name\":\"lin (visibility)\"}");
    d.node("{\"name\":\"stepoff\"}");
    d.channel(0, "translation", "LINEAR", {0, 1}, {0, 0, 0, 3, 0, 0}, "VEC3");
    d.channel(1, "scale", "LINEAR", {0, 1}, {1, 1, 1, 2, 2, 2}, "VEC3");
    d.channel(2, "translation", "STEP", {0, 0.5f, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3");
    // in-tangent, value, out-tangent per key: zero tangents, smoothstep
    d.channel(3, "translation", "CUBICSPLINE", {0, 1}, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3");
    d.channel(4, "translation", "LINEAR", {0, 0.51f}, {0, 0, 0, 0, 5.1f, 0}, "VEC3");
    auto qz = [](double deg) {
        double h = deg * pi / 360;
        return std::vector<float>{0, 0, float(std::sin(h)), float(std::cos(h))};
    };
    std::vector<float> spin = qz(0), q200 = qz(200), q40 = qz(40);
    spin.insert(spin.end(), q200.begin(), q200.end());
    spin.insert(spin.end(), q40.begin(), q40.end());
    d.channel(5, "rotation", "LINEAR", {0, 1, 2}, spin, "VEC4");
    d.channel(6, "translation", "LINEAR", {0, 1}, {0, 0, 0, 0, 3, 0}, "VEC3");
    float h = float(std::sqrt(0.5));
    d.channel(6, "rotation", "STEP", {0, 0.5f}, {0, 0, 0, 1, 0, h, 0, h}, "VEC4");
    d.channel(7, "scale", "STEP", {0, 0.4f, 0.8f}, {1, 1, 1, 0, 0, 0, 1, 1, 1}, "VEC3");
    d.channel(8, "translation", "STEP", {0, 0.41f}, {0, 0, 0, 0, 0, 1}, "VEC3");
    d.channel(3, "weights", "LINEAR", {0, 1}, {0, 1}, "SCALAR");
    d.channel(8, "scale", "LINEAR", {0, 1}, {2, 2, 2}, "VEC3");   // one output for two times: left out
    tinygltf::Model model;
    if (!load(d.json("0,2,3,4,5,6,8"), model))
        return;

    // The Scene the static importer would give: a box for the size, one
    // object node per animated glTF node with its rest key.
    Scene scene;
    scene.meshes.push_back(box_mesh(1));
    const double diagonal = 2 * std::sqrt(3.0), tol = 1e-5 * diagonal;
    std::vector<ImportedNode> nodes;
    const int gltf_of[] = {0, 1, 2, 3, 4, 5, 6, 8};
    for (int g : gltf_of) {
        ImportedNode in;
        in.gltf_node = g;
        in.kf_node = scene.keyframer.nodes.size();
        in.z_up = g == 6;
        if (g == 0)
            in.visibility_node = 7;
        std::array<double, 3> rest{{g == 1 ? 1.0 : 0.0, 0, 0}};
        scene.keyframer.nodes.push_back(object_node(model.nodes[size_t(g)].name, g == 1 ? 0 : -1, rest));
        nodes.push_back(in);
    }
    for (size_t i = 0; i < scene.keyframer.nodes.size(); ++i)
        scene.keyframer.nodes[i].id = int32_t(i);

    gltf::ImportOptions opt;
    gltf::ImportResult result;
    result.ok = true;
    gltf::import_animation(model, nodes, opt, scene, result);
    t3::check(result.ok, "import_animation: " + result.message);
    const Keyframer &kf = scene.keyframer;
    t3::check(kf.has_segment && kf.segment_start == 0, "a segment from 0");
    t3::check_eq(kf.segment_end, 60u, "KFSEG ends at ceil(2 s * 30)");

    // Keys: sparse where the glTF is linear on the grid or steps.
    t3::check_eq(keys_of(kf.nodes[0], LIB3DSC_CHUNK_POS_TRACK_TAG), 2u, "lin: LINEAR on grid, 2 keys");
    t3::check_eq(keys_of(kf.nodes[1], LIB3DSC_CHUNK_SCL_TRACK_TAG), 2u, "child: LINEAR scale, 2 keys");
    t3::check_eq(keys_of(kf.nodes[1], LIB3DSC_CHUNK_POS_TRACK_TAG), 1u, "child: its rest position kept");
    t3::check_eq(keys_of(kf.nodes[2], LIB3DSC_CHUNK_POS_TRACK_TAG), 5u, "step: 3 STEP keys as 5 (pairs a frame apart)");
    t3::check_eq(keys_of(kf.nodes[3], LIB3DSC_CHUNK_POS_TRACK_TAG), 31u, "cubic: resampled at frames 0..30");
    t3::check_eq(keys_of(kf.nodes[4], LIB3DSC_CHUNK_POS_TRACK_TAG), 17u, "offgrid: resampled at frames 0..16");
    t3::check_eq(keys_of(kf.nodes[5], LIB3DSC_CHUNK_ROT_TRACK_TAG), 3u, "spin: 3 rotation keys");
    t3::check_eq(keys_of(kf.nodes[6], LIB3DSC_CHUNK_POS_TRACK_TAG), 2u, "zup: 2 position keys");
    t3::check_eq(keys_of(kf.nodes[6], LIB3DSC_CHUNK_ROT_TRACK_TAG), 3u, "zup: STEP rotation as 3 keys");
    t3::check_eq(keys_of(kf.nodes[7], LIB3DSC_CHUNK_POS_TRACK_TAG), 3u, "stepoff: off-grid STEP as 3 keys");
    t3::check_eq(keys_of(kf.nodes[0], LIB3DSC_CHUNK_HIDE_TRACK_TAG), 2u, "lin: hidden once, 2 hide keys");
    if (const Track *hide = kf.nodes[0].track(LIB3DSC_CHUNK_HIDE_TRACK_TAG); hide && hide->keys.size() == 2) {
        t3::check_eq(hide->keys[0].frame, 12u, "hidden from frame 12 (0.4 s)");
        t3::check_eq(hide->keys[1].frame, 24u, "shown again at frame 24 (0.8 s)");
    }
    // The spin's second key turns -160 degrees (the short way to 200), stored as 160 about -Z.
    if (const Track *r = kf.nodes[5].track(LIB3DSC_CHUNK_ROT_TRACK_TAG); r && r->keys.size() == 3) {
        t3::check_near(r->keys[1].value[0], 160 * pi / 180, 1e-6, "spin key 1: 160 degrees");
        t3::check_near(r->keys[1].value[3], 1, 1e-6, "spin key 1: about +Z (angle negated: a -160 degree turn)");
    }
    t3::check(has_warning(result, "CUBICSPLINE"), "a warning names the CUBICSPLINE resampling");
    t3::check(has_warning(result, "off the frame grid"), "a warning names the off-grid resampling");
    t3::check(has_warning(result, "weights"), "a warning says weights are not imported");
    t3::check(has_warning(result, "do not match"), "a warning for the sampler with too few outputs");
    t3::check_eq(keys_of(kf.nodes[7], LIB3DSC_CHUNK_SCL_TRACK_TAG), 1u, "stepoff: the bad scale channel left out");

    // Every frame, against the closed form of the glTF.
    auto expected = [&](size_t node, int k) -> Mat4 {
        double u = std::min(k, 30) / 30.0;
        Mat4 lin = translate(0.3 * std::min(k, 30) / 3.0, 0, 0);   // (0.1 k, 0, 0)
        switch (node) {
        case 0: return lin;
        case 1: return mat4_multiply(lin, mat4_multiply(translate(1, 0, 0), scale(1 + u)));
        case 2: return translate(k < 15 ? 0 : k < 30 ? 1 : 2, 0, 0);
        case 3: return translate(3 * u * u - 2 * u * u * u, 0, 0);
        case 4: return translate(0, k <= 15 ? k / 3.0 : double(5.1f), 0);
        case 5: return rot_z((k <= 30 ? -160.0 * k / 30 : 200 - 160.0 * (std::min(k, 60) - 30) / 30) * pi / 180);
        case 6: return mat4_multiply(z_up(), mat4_multiply(translate(0, 3 * u, 0), k < 15 ? mat4_identity() : rot_y(pi / 2)));
        default: return translate(0, 0, k < 13 ? 0 : 1);
        }
    };
    auto check_all = [&](const Scene &s, const std::string &what) {
        KeyframerTree tree(s.keyframer);
        double worst = 0;
        int bad_hidden = 0;
        for (int k = 0; k <= 66; ++k) {   // past the segment too: tracks hold
            std::vector<NodePose> poses = tree.evaluate(k);
            for (size_t n = 0; n < poses.size(); ++n)
                worst = std::max(worst, matrix_error(poses[n].world, expected(n, k), diagonal));
            bad_hidden += poses[0].hidden != (k >= 12 && k < 24);
        }
        t3::check(worst <= tol, what + ": every frame within 1e-5 of the diagonal (worst " + std::to_string(worst) + ")");
        t3::check_eq(bad_hidden, 0, what + ": frames hidden where the visibility scale is 0");
        // Linear between the sparse keys, fractional frames too.
        std::vector<NodePose> p = tree.evaluate(12.25);
        t3::check_near(p[0].position[0], 1.225, 1e-6, what + ": lin at frame 12.25 (a straight segment)");
        t3::check_near(p[1].scale[0], 1 + 12.25 / 30, 1e-6, what + ": child's scale at frame 12.25");
        p = tree.evaluate(13.5);
        t3::check_near(p[2].position[0], 0, 1e-6, what + ": step holds 0 until frame 14");
        p = tree.evaluate(14.5);
        t3::check_near(p[2].position[0], 0.5, 1e-6, what + ": step ramps over the one frame before its jump");
    };
    check_all(scene, "built");
    Scene back;
    if (round_trip(scene, work + "/tracks.3ds", back))
        check_all(back, "written and read");

    // Errors: a named animation the file lacks, an index past the end.
    for (const char *name : {"missing", "3"}) {
        Scene s2 = scene;
        gltf::ImportResult r;
        r.ok = true;
        opt.animation = name;
        gltf::import_animation(model, nodes, opt, s2, r);
        t3::check(!r.ok && !r.message.empty(), std::string("animation '") + name + "' is an error: " + r.message);
    }
    {
        Scene s2 = scene;
        gltf::ImportResult r;
        r.ok = true;
        gltf::ImportOptions bad;
        bad.fps = 0;
        gltf::import_animation(model, nodes, bad, s2, r);
        t3::check(!r.ok && r.message.find("frames per second") != std::string::npos, "fps 0 is an error: " + r.message);
    }
    opt.animation = "take";
    gltf::ImportResult r;
    r.ok = true;
    Scene s3 = scene;
    gltf::import_animation(model, nodes, opt, s3, r);
    t3::check(r.ok, "the animation by name");
    // --fps 60: the same 2 s are 120 frames; lin's keys at 0 and 60.
    opt.fps = 60;
    Scene s4 = scene;
    gltf::import_animation(model, nodes, opt, s4, r);
    t3::check_eq(s4.keyframer.segment_end, 120u, "at 60 fps the segment is 120 frames");
    if (const Track *t = s4.keyframer.nodes[0].track(LIB3DSC_CHUNK_POS_TRACK_TAG); t && t->keys.size() == 2)
        t3::check_eq(t->keys[1].frame, 60u, "at 60 fps lin's last key is frame 60");
}

// ---- cameras and lights ----

std::string matrix_rotation_json(const Mat4 &m)
{
    Quat q = gltf::matrix_rotation(m);
    std::ostringstream s;
    s.precision(17);
    s << "[" << q.x << "," << q.y << "," << q.z << "," << q.w << "]";
    return s.str();
}

std::string vec_json(const std::array<double, 3> &v)
{
    std::ostringstream s;
    s.precision(17);
    s << "[" << v[0] << "," << v[1] << "," << v[2] << "]";
    return s.str();
}

void check_views(const std::string &work)
{
    Doc d;
    const std::array<double, 3> eye{{1, 2, 3}}, look{{4, 6, 3}}, eye2{{0, -10, 0}}, spot_at{{0, 0, 10}};
    const std::array<double, 3> sun_dir{{1, 1, -1}};
    d.extra = "\"extensionsUsed\":[\"KHR_lights_punctual\"],\"extensions\":{\"KHR_lights_punctual\":{\"lights\":["
              "{\"name\":\"Lamp\",\"type\":\"point\",\"color\":[1,0.5,0.25],\"intensity\":2,\"range\":10},"
              "{\"name\":\"Spot\",\"type\":\"spot\",\"intensity\":0,\"spot\":{\"innerConeAngle\":0.2,\"outerConeAngle\":0.4}},"
              "{\"name\":\"Sun\",\"type\":\"directional\"}]}},"
              "\"cameras\":[{\"name\":\"Cam\",\"type\":\"perspective\",\"perspective\":{\"yfov\":0.8,\"aspectRatio\":1.5,\"znear\":0.1,\"zfar\":100}},"
              "{\"name\":\"Cam2\",\"type\":\"perspective\",\"perspective\":{\"yfov\":0.6,\"znear\":0.1}},"
              "{\"name\":\"Ortho\",\"type\":\"orthographic\",\"orthographic\":{\"xmag\":1,\"ymag\":1,\"znear\":0.1,\"zfar\":10}},"
              "{\"name\":\"CamY\",\"type\":\"perspective\",\"perspective\":{\"yfov\":0.5,\"znear\":0.1}},"
              "{\"name\":\"Unseen\",\"type\":\"perspective\",\"perspective\":{\"yfov\":0.5,\"znear\":0.1}}],";
    // Our exporter's root, Z up to Y up, above nodes in 3DS coordinates.
    d.node("{\"name\":\"3DS Z up to glTF Y up\",\"rotation\":[-0.70710678118654752,0,0,0.70710678118654752],"
           "\"children\":[1,2,3,4,5,6]}");
    d.node("{\"name\":\"Cam\",\"camera\":0,\"translation\":" + vec_json(eye) + ",\"rotation\":" +
           matrix_rotation_json(gltf::look_at(eye, look, 30)) + ",\"extras\":{\"target_distance\":5}}");
    d.node("{\"name\":\"Cam2\",\"camera\":1,\"translation\":" + vec_json(eye2) + ",\"rotation\":" +
           matrix_rotation_json(gltf::look_at(eye2, {{0, 0, 0}}, 0)) + "}");
    d.node("{\"name\":\"Ortho\",\"camera\":2}");
    d.node("{\"name\":\"LampNode\",\"translation\":[5,5,5],\"extensions\":{\"KHR_lights_punctual\":{\"light\":0}}}");
    d.node("{\"name\":\"Spot\",\"translation\":" + vec_json(spot_at) + ",\"rotation\":" +
           matrix_rotation_json(gltf::look_at(spot_at, {{0, 0, 0}}, 0)) +
           ",\"extras\":{\"target_distance\":10},\"extensions\":{\"KHR_lights_punctual\":{\"light\":1}}}");
    d.node("{\"name\":\"Sun\",\"rotation\":" + matrix_rotation_json(gltf::look_at({{0, 0, 0}}, sun_dir, 0)) +
           ",\"extensions\":{\"KHR_lights_punctual\":{\"light\":2}}}");
    // Outside our root: glTF's Y up, at glTF (0, 1, 0) looking down glTF's -Z.
    d.node("{\"name\":\"CamY\",\"camera\":3,\"translation\":[0,1,0]}");
    d.node("{\"name\":\"Unseen\",\"camera\":4}");   // in no scene
    d.channel(2, "translation", "LINEAR", {0, 1}, {0, -10, 0, 3, -10, 0}, "VEC3");
    // Cam rolls from 30 to 90 degrees about its view axis in the first second.
    std::vector<float> rolls;
    for (double roll : {30.0, 90.0}) {
        Quat q = gltf::matrix_rotation(gltf::look_at(eye, look, roll));
        rolls.insert(rolls.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    d.channel(1, "rotation", "LINEAR", {0, 1}, rolls, "VEC4");
    tinygltf::Model model;
    if (!load(d.json("0,7"), model))
        return;

    Scene scene;
    scene.meshes.push_back(box_mesh(20));   // holds every node: the size is the box's
    const double diagonal = 40 * std::sqrt(3.0), tol = 1e-5 * diagonal;
    gltf::ImportOptions opt;
    gltf::ImportResult result;
    result.ok = true;
    std::vector<ImportedNode> nodes;
    gltf::import_views(model, opt, scene, nodes, result);
    gltf::import_animation(model, nodes, opt, scene, result);
    t3::check(result.ok, "import_views and import_animation: " + result.message);
    t3::check_eq(scene.cameras.size(), 4u, "4 cameras (the one in no scene left out)");
    t3::check_eq(scene.lights.size(), 3u, "3 lights");
    // camera + target per camera, omni, spot + target twice
    t3::check_eq(scene.keyframer.nodes.size(), 13u, "13 keyframer nodes");
    t3::check_eq(nodes.size(), 13u, "an ImportedNode per keyframer node");
    t3::check(has_warning(result, "orthographic"), "a warning for the orthographic camera");
    t3::check(has_warning(result, "directional"), "a warning for the directional light");
    t3::check(has_warning(result, "range"), "a note that the range is dropped");
    t3::check(scene.has_ambient && std::fabs(scene.ambient[1] - 0.2f) < 1e-7, "ambient from asset.extras.ambient_light");

    auto check_scene = [&](const Scene &s, const std::string &what) {
        if (!t3::check(s.cameras.size() == 4 && s.lights.size() == 3, what + ": the cameras and lights"))
            return;
        KeyframerTree tree(s.keyframer);
        CameraLightNodes links = camera_light_nodes(s);
        std::vector<NodePose> poses = tree.evaluate(0);
        // Cam: FOV from yfov 0.8 at aspect 1.5, lens by the 2400 / FOV rule.
        double hfov = 2 * std::atan(std::tan(0.4) * 1.5) * 180 / pi;
        PosedCamera cam = pose_camera(s, links, poses, 0);
        t3::check_near(s.cameras[0].lens, 2400 / hfov, 1e-4, what + ": Cam's lens");
        t3::check_near(cam.fov, hfov, 1e-4, what + ": Cam's FOV");
        t3::check_near(cam.roll, 30, 1e-4, what + ": Cam's roll");
        for (size_t k = 0; k < 3; ++k) {
            t3::check_near(cam.position[k], eye[k], 1e-5, what + ": Cam's position");
            t3::check_near(cam.target[k], look[k], 1e-5, what + ": Cam's target (target_distance 5 ahead)");
        }
        t3::check(matrix_error(gltf::look_at(cam.position, cam.target, cam.roll), gltf::look_at(eye, look, 30), 1) < 1e-5,
                  what + ": look_at(position, target, roll) gives the node's rotation back");
        // Ortho: 45 degrees.
        t3::check_near(s.cameras[2].lens, 2400 / 45.0, 1e-4, what + ": Ortho's lens (45 degrees)");
        // CamY: glTF (0, 1, 0) is 3DS (0, 0, 1); glTF's -Z is 3DS's +Y; default distance one diagonal.
        PosedCamera camy = pose_camera(s, links, poses, 3);
        t3::check(matrix_error(translate(camy.position[0], camy.position[1], camy.position[2]), translate(0, 0, 1), 1) < 1e-5 &&
                      matrix_error(translate(camy.target[0], camy.target[1], camy.target[2]), translate(0, diagonal, 1), 1) < 1e-4,
                  what + ": CamY turned Z up, its target a diagonal ahead");
        t3::check_near(camy.roll, 0, 1e-6, what + ": CamY's roll");
        t3::check_near(s.cameras[3].lens, 2400 / (2 * std::atan(std::tan(0.25) * 4 / 3) * 180 / pi), 1e-4,
                       what + ": CamY's lens at the default 4:3");
        // Lamp: an omni light.
        const Light &lamp = s.lights[0];
        t3::check(!lamp.spot && !lamp.off && std::fabs(lamp.multiplier - 2) < 1e-6, what + ": Lamp is an omni, multiplier 2");
        t3::check(lamp.color[1] == 0.5f && lamp.color[2] == 0.25f, what + ": Lamp's colour");
        t3::check(std::fabs(lamp.position[0] - 5) < 1e-5 && std::fabs(lamp.position[2] - 5) < 1e-5, what + ": Lamp's position");
        // Spot: hotspot 2 * 0.2 rad, falloff 2 * 0.4 rad; intensity 0: off.
        const Light &spot = s.lights[1];
        t3::check(spot.spot && spot.off, what + ": Spot is a spot, off");
        t3::check_near(spot.hotspot, 0.4 * 180 / pi, 1e-4, what + ": Spot's hotspot");
        t3::check_near(spot.falloff, 0.8 * 180 / pi, 1e-4, what + ": Spot's falloff");
        PosedLight sp = pose_light(s, links, poses, 1);
        t3::check(matrix_error(translate(sp.target[0], sp.target[1], sp.target[2]), mat4_identity(), 1) < 1e-5,
                  what + ": Spot's target 10 below it");
        // Sun: a spot 10 diagonals back from the centre along its direction.
        const Light &sun = s.lights[2];
        PosedLight su = pose_light(s, links, poses, 2);
        double far = 10 * diagonal / std::sqrt(3.0);
        t3::check(sun.spot && sun.overshoot, what + ": Sun is a spot with overshoot");
        t3::check(matrix_error(translate(su.position[0], su.position[1], su.position[2]), translate(-far, -far, far), 1) < 1e-3 &&
                      matrix_error(translate(su.target[0], su.target[1], su.target[2]), mat4_identity(), 1) < 1e-5,
                  what + ": Sun far back along (1, 1, -1), aimed at the centre");
        t3::check_near(sun.hotspot, 2 * std::atan(0.05) * 180 / pi, 1e-4, what + ": Sun's cone holds the scene");
        // Cam2 moves with its node: (0.1 k, -10, 0), target a diagonal ahead along +Y.
        double worst = 0;
        for (int k = 0; k <= 35; ++k) {
            std::vector<NodePose> p = tree.evaluate(k);
            PosedCamera c2 = pose_camera(s, links, p, 1);
            double x = 0.1 * std::min(k, 30);
            worst = std::max(worst, matrix_error(translate(c2.position[0], c2.position[1], c2.position[2]),
                                                 translate(x, -10, 0), 1));
            worst = std::max(worst, matrix_error(translate(c2.target[0], c2.target[1], c2.target[2]),
                                                 translate(x, -10 + diagonal, 0), 1));
            worst = std::max(worst, std::fabs(c2.roll) * pi / 180 * diagonal);
            PosedCamera c1 = pose_camera(s, links, p, 0);
            worst = std::max(worst, std::fabs(c1.roll - (30 + 60 * std::min(k, 30) / 30.0)) * pi / 180 * diagonal);
            worst = std::max(worst, matrix_error(translate(c1.target[0], c1.target[1], c1.target[2]),
                                                 translate(look[0], look[1], look[2]), 1));
        }
        t3::check(worst <= tol, what + ": Cam2 and Cam's roll at every frame within 1e-5 of the diagonal (worst " +
                                    std::to_string(worst) + ")");
    };
    check_scene(scene, "built");
    // Cam2's node is the third keyframer node (Cam, Cam.target, Cam2): linear, so 2 keys.
    t3::check_eq(keys_of(scene.keyframer.nodes[2], LIB3DSC_CHUNK_POS_TRACK_TAG), 2u, "Cam2's position: 2 keys");
    t3::check_eq(keys_of(scene.keyframer.nodes[3], LIB3DSC_CHUNK_POS_TRACK_TAG), 2u, "Cam2's target: 2 keys");
    t3::check_eq(keys_of(scene.keyframer.nodes[0], LIB3DSC_CHUNK_POS_TRACK_TAG), 1u, "Cam's position (still): 1 key");
    t3::check_eq(keys_of(scene.keyframer.nodes[0], LIB3DSC_CHUNK_ROLL_TRACK_TAG), 2u, "Cam's roll (30 to 90): 2 keys");
    t3::check_eq(keys_of(scene.keyframer.nodes[1], LIB3DSC_CHUNK_POS_TRACK_TAG), 1u, "Cam's target (still): 1 key");
    Scene back;
    if (round_trip(scene, work + "/views.3ds", back))
        check_scene(back, "written and read");
}

// ---- 3ds -> glb (our exporter) -> 3ds: the cameras and lights come back ----

bool no_images(tinygltf::Image *, const int, std::string *, std::string *, int, int, const unsigned char *, int, void *)
{
    return true;   // the views need no pixels
}

// The half of the import this branch holds, with the default options.
gltf::ImportResult import_views_and_animation(const tinygltf::Model &model, Scene &scene)
{
    std::vector<ImportedNode> nodes;
    gltf::ImportOptions opt;
    gltf::ImportResult r;
    r.ok = true;
    gltf::import_views(model, opt, scene, nodes, r);
    gltf::import_animation(model, nodes, opt, scene, r);
    return r;
}

void check_round_trip(const std::string &data, const std::string &work)
{
    const char *files[] = {"assimp/models/3DS/CameraRollAnim.3ds", "assimp/models/3DS/TargetCameraAnim.3ds",
                           "keyframed/PXLSHIP-animated.3DS", "secondreality/VISU/C/SCENE2.3DS"};
    for (const char *f : files) {
        const std::string path = data + "/" + f;
        Scene in;
        if (!t3::check(read_path(path, in).ok, std::string("read ") + f))
            continue;
        gltf::Export e = gltf::export_scene(in, path, work + "/rt.glb");
        std::vector<uint8_t> glb = gltf::glb_bytes(e);
        tinygltf::Model model;
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(no_images, nullptr);
        std::string err, warn;
        if (!t3::check(loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), unsigned(glb.size()), work),
                       std::string(f) + ": tinygltf reads our export: " + err))
            continue;
        Scene out;
        out.meshes = in.meshes;   // the same size
        gltf::ImportResult r = import_views_and_animation(model, out);
        if (!t3::check(r.ok, std::string(f) + ": imported: " + r.message) ||
            !t3::check(out.cameras.size() == in.cameras.size() && out.lights.size() == in.lights.size(),
                       std::string(f) + ": as many cameras and lights"))
            continue;
        Scene back;
        if (!round_trip(out, work + "/rt.3ds", back))
            continue;
        const double diagonal = gltf::scene_box(in, gltf::Motion(model, -1, 30, r.warnings)).diagonal;
        const double tol = 1e-5 * diagonal;
        KeyframerTree t_in(in.keyframer), t_back(back.keyframer);
        CameraLightNodes l_in = camera_light_nodes(in), l_back = camera_light_nodes(back);
        const uint32_t start = in.keyframer.segment_start, frames = in.keyframer.segment_end - start;
        t3::check_eq(back.keyframer.segment_end, frames, std::string(f) + ": the segment's length");
        double worst = 0, worst_fov = 0;
        auto dir = [](const std::array<double, 3> &a, const std::array<double, 3> &b) {
            std::array<double, 3> d{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}};
            double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            return std::array<double, 3>{{d[0] / n, d[1] / n, d[2] / n}};
        };
        auto far = [&](const std::array<double, 3> &a, const std::array<double, 3> &b, double lever) {
            return lever * std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        };
        for (uint32_t k = 0; k <= frames; ++k) {
            std::vector<NodePose> p_in = t_in.evaluate(start + k), p_back = t_back.evaluate(k);
            for (size_t c = 0; c < in.cameras.size(); ++c) {
                PosedCamera a = pose_camera(in, l_in, p_in, c), b = pose_camera(back, l_back, p_back, c);
                worst = std::max({worst, far(a.position, b.position, 1),
                                  far(dir(a.position, a.target), dir(b.position, b.target), diagonal),
                                  std::fabs(std::remainder(a.roll - b.roll, 360.0)) * pi / 180 * diagonal});
                worst_fov = std::max(worst_fov, std::fabs(a.fov - b.fov));
            }
            for (size_t l = 0; l < in.lights.size(); ++l) {
                PosedLight a = pose_light(in, l_in, p_in, l), b = pose_light(back, l_back, p_back, l);
                worst = std::max(worst, far(a.position, b.position, 1));
                if (in.lights[l].spot)
                    worst = std::max(worst, far(dir(a.position, a.target), dir(b.position, b.target), diagonal));
            }
        }
        char worst_text[32];
        std::snprintf(worst_text, sizeof worst_text, "%.3g", worst / diagonal);
        t3::check(worst <= tol, std::string(f) + ": cameras and lights at " + std::to_string(frames + 1) +
                                    " frames within 1e-5 of the diagonal (worst " + worst_text + " diagonals)");
        if (std::getenv("LIB3DSC_TEST_VERBOSE"))
            std::printf("%s: %u frames, worst %s diagonals\n", f, frames + 1, worst_text);
        t3::check(worst_fov < 1e-3, std::string(f) + ": the FOV at the export frame (worst " + std::to_string(worst_fov) +
                                        " degrees)");
        for (size_t l = 0; l < in.lights.size(); ++l) {
            t3::check(back.lights[l].spot == in.lights[l].spot && back.lights[l].off == in.lights[l].off,
                      std::string(f) + ": light kind and on/off");
            t3::check_near(back.lights[l].multiplier, in.lights[l].off ? 1.0 : double(in.lights[l].multiplier), 1e-6,
                           std::string(f) + ": light multiplier");
            if (in.lights[l].spot && in.lights[l].falloff < 180) {
                t3::check_near(back.lights[l].falloff, in.lights[l].falloff, 1e-3, std::string(f) + ": spot falloff");
                t3::check_near(back.lights[l].hotspot, std::min(in.lights[l].hotspot, 0.999f * in.lights[l].falloff), 1e-3,
                               std::string(f) + ": spot hotspot");
            }
        }
    }
}

// ---- a file Blender wrote, against Blender's own evaluation ----

// The rows of the "frames" array of view `name` in a NAME.blender.json
// record (gltf/tests/README.md): px py pz dx dy dz per frame, Blender's Z up.
std::vector<std::vector<double>> view_frames(const std::string &json, const std::string &name,
                                             const char *section = "\"views\"")
{
    std::vector<std::vector<double>> rows;
    size_t at = json.find(section);
    at = at == std::string::npos ? at : json.find("\"" + name + "\"", at);
    at = at == std::string::npos ? at : json.find("\"frames\"", at);
    if (at == std::string::npos)
        return rows;
    const char *p = json.c_str() + json.find('[', at) + 1;
    while (*p && *p != ']') {
        while (*p == ' ' || *p == ',')
            ++p;
        if (*p != '[')
            break;
        ++p;
        std::vector<double> row;
        while (*p && *p != ']') {
            char *end = nullptr;
            row.push_back(std::strtod(p, &end));
            p = end;
            while (*p == ' ' || *p == ',')
                ++p;
        }
        rows.push_back(row);
        ++p;
    }
    return rows;
}

void check_blender(const std::string &data)
{
    const std::string glb = data + "/gltf/camera_lights.glb";
    std::ifstream f(data + "/gltf/camera_lights.blender.json");
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string oracle = ss.str();
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(no_images, nullptr);
    std::string err, warn;
    if (!t3::check(loader.LoadBinaryFromFile(&model, &err, &warn, glb), "tinygltf reads " + glb + ": " + err))
        return;
    Scene scene;
    gltf::ImportResult r = import_views_and_animation(model, scene);
    if (!t3::check(r.ok && scene.cameras.size() == 1 && scene.lights.size() == 3, "camera_lights: 1 camera, 3 lights"))
        return;
    // 35 mm on Blender's 36 mm sensor: 2 atan(18 / 35) across, 3DS's lens 2400 / that in degrees.
    t3::check_near(scene.cameras[0].lens, 2400 / (2 * std::atan(18.0 / 35) * 180 / pi), 1e-3,
                   "camera_lights: the lens by the 2400 / FOV rule");
    KeyframerTree tree(scene.keyframer);
    CameraLightNodes links = camera_light_nodes(scene);
    const double diagonal = 20;   // the scene's reach (the camera moves from (0, -10, 4) to (8, 0, 6))
    double worst = 0;
    size_t compared = 0;
    auto unit = [](const std::array<double, 3> &a, const std::array<double, 3> &b) {
        std::array<double, 3> d{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}};
        double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        return std::array<double, 3>{{d[0] / n, d[1] / n, d[2] / n}};
    };
    auto off = [](const std::array<double, 3> &a, const std::vector<double> &row, size_t from) {
        return std::sqrt((a[0] - row[from]) * (a[0] - row[from]) + (a[1] - row[from + 1]) * (a[1] - row[from + 1]) +
                         (a[2] - row[from + 2]) * (a[2] - row[from + 2]));
    };
    const char *lights[] = {"PointLamp", "SpotLamp", "SunLamp"};
    std::vector<std::vector<double>> cam = view_frames(oracle, "Camera");
    for (size_t k = 0; k < cam.size(); ++k) {
        std::vector<NodePose> poses = tree.evaluate(double(k));
        PosedCamera c = pose_camera(scene, links, poses, 0);
        if (cam[k].size() == 6)
            worst = std::max({worst, off(c.position, cam[k], 0), off(unit(c.position, c.target), cam[k], 3) * diagonal});
        for (size_t l = 0; l < 3; ++l) {
            std::vector<std::vector<double>> rows = view_frames(oracle, lights[l]);
            if (k >= rows.size() || rows[k].size() != 6)
                continue;
            PosedLight pl = pose_light(scene, links, poses, l);
            if (l < 2)
                worst = std::max(worst, off(pl.position, rows[k], 0));
            if (l > 0)
                worst = std::max(worst, off(unit(pl.position, pl.target), rows[k], 3) * diagonal);
            ++compared;
        }
    }
    t3::check(cam.size() == 25 && compared == 75, "camera_lights: 25 frames of the camera and 3 lights compared");
    t3::check(worst <= 1e-5 * diagonal, "camera_lights: the camera and lights at every frame as Blender puts them (worst " +
                                            std::to_string(worst) + ")");
    if (std::getenv("LIB3DSC_TEST_VERBOSE"))
        std::printf("camera_lights.glb against Blender: %zu frames, worst %.3g (%.3g of %g)\n", cam.size(), worst,
                    worst / diagonal, diagonal);
}

// A float VEC3 accessor's elements (the test's inputs are tight float arrays).
std::vector<std::array<double, 3>> vec3s(const tinygltf::Model &m, int accessor)
{
    std::vector<std::array<double, 3>> out;
    const tinygltf::Accessor &a = m.accessors[size_t(accessor)];
    const tinygltf::BufferView &v = m.bufferViews[size_t(a.bufferView)];
    size_t stride = v.byteStride ? v.byteStride : 12;
    for (size_t i = 0; i < a.count; ++i) {
        float f[3];
        std::memcpy(f, m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset + i * stride, 12);
        out.push_back({{f[0], f[1], f[2]}});
    }
    return out;
}

// Blender's animation.glb: every object node's tracks, built from its glTF
// node as the static importer would give them (rest keys, parents, Z up at
// the roots), drawing the glTF's vertices at every frame as Blender drew them
// (the points compared as sets both ways, within 1e-5 of the diagonal of
// Blender's points over every frame).
void check_blender_animation(const std::string &data, const std::string &stem)
{
    const std::string glb = data + "/gltf/" + stem + ".glb";
    std::ifstream f(data + "/gltf/" + stem + ".blender.json");
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string oracle = ss.str();
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    if (!t3::check(loader.LoadBinaryFromFile(&model, &err, &warn, glb), "tinygltf reads " + glb + ": " + err))
        return;
    std::vector<std::string> ignored;
    gltf::Motion rest(model, -1, 30, ignored);
    Scene scene;
    std::vector<ImportedNode> nodes;
    std::vector<int> kf_of(model.nodes.size(), -1);
    std::vector<int> order(model.scenes[0].nodes.begin(), model.scenes[0].nodes.end());
    for (size_t k = 0; k < order.size(); ++k)
        for (int c : model.nodes[size_t(order[k])].children)
            order.push_back(c);
    for (int g : order) {
        gltf::NodeTrs t = rest.local(g, 0);
        bool root = rest.parent(g) < 0;
        std::array<double, 3> p = root ? gltf::z_up(t.t) : t.t;
        Quat q = root ? quat_multiply(gltf::z_up_rotation(), t.r) : t.r;
        KeyframerNode n = object_node(model.nodes[size_t(g)].name, root ? -1 : kf_of[size_t(rest.parent(g))], p);
        n.id = int32_t(scene.keyframer.nodes.size());
        gltf::set_track(n, gltf::linear_track(LIB3DSC_CHUNK_ROT_TRACK_TAG, {0}, rotation_keys({q})));
        gltf::set_track(n, gltf::linear_track(LIB3DSC_CHUNK_SCL_TRACK_TAG, {0}, {{{t.s[0], t.s[1], t.s[2], 0}}}));
        ImportedNode in;
        in.gltf_node = g;
        in.kf_node = scene.keyframer.nodes.size();
        in.z_up = root;
        kf_of[size_t(g)] = int(in.kf_node);
        scene.keyframer.nodes.push_back(n);
        nodes.push_back(in);
    }
    gltf::ImportOptions opt;
    gltf::ImportResult r;
    r.ok = true;
    gltf::import_animation(model, nodes, opt, scene, r);
    if (!t3::check(r.ok, stem + ": imported: " + r.message))
        return;
    size_t keys = 0;
    for (const KeyframerNode &n : scene.keyframer.nodes)
        for (const Track &t : n.tracks)
            keys += t.keys.size();
    KeyframerTree tree(scene.keyframer);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    std::vector<std::pair<int, std::vector<std::vector<double>>>> want;
    for (size_t g = 0; g < model.nodes.size(); ++g)
        if (model.nodes[g].mesh >= 0) {
            want.emplace_back(int(g), view_frames(oracle, model.nodes[g].name, "\"meshes\""));
            for (const auto &row : want.back().second)
                for (size_t i = 0; i + 2 < row.size(); i += 3)
                    for (size_t c = 0; c < 3; ++c)
                        lo[c] = std::min(lo[c], row[i + c]), hi[c] = std::max(hi[c], row[i + c]);
        }
    const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                      (hi[2] - lo[2]) * (hi[2] - lo[2]));
    double worst = 0;
    size_t frames = 0;
    for (const auto &w : want) {
        const tinygltf::Node &gn = model.nodes[size_t(w.first)];
        std::vector<std::array<double, 3>> local;
        for (const tinygltf::Primitive &prim : model.meshes[size_t(gn.mesh)].primitives) {
            std::vector<std::array<double, 3>> v = vec3s(model, prim.attributes.at("POSITION"));
            local.insert(local.end(), v.begin(), v.end());
        }
        for (size_t k = 0; k < w.second.size(); ++k, ++frames) {
            Mat4 world = tree.evaluate(double(k))[size_t(kf_of[size_t(w.first)])].world;
            std::vector<std::array<double, 3>> mine;
            for (const auto &p : local)
                mine.push_back(mat4_apply(world, p));
            const std::vector<double> &row = w.second[k];
            auto nearest = [](const std::array<double, 3> &p, const std::vector<std::array<double, 3>> &set) {
                double best = 1e300;
                for (const auto &q : set)
                    best = std::min(best, std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                                    (p[2] - q[2]) * (p[2] - q[2])));
                return best;
            };
            std::vector<std::array<double, 3>> theirs;
            for (size_t i = 0; i + 2 < row.size(); i += 3)
                theirs.push_back({{row[i], row[i + 1], row[i + 2]}});
            for (const auto &p : theirs)
                worst = std::max(worst, nearest(p, mine));
            for (const auto &p : mine)
                worst = std::max(worst, nearest(p, theirs));
        }
    }
    t3::check(want.size() == 5 && frames == 5 * 31, stem + ": 5 meshes at 31 frames compared");
    t3::check(worst <= 1e-5 * diagonal, stem + ": every mesh at every frame where Blender draws it (worst " +
                                            std::to_string(worst / diagonal) + " of the diagonal)");
    if (std::getenv("LIB3DSC_TEST_VERBOSE")) {
        std::printf("%s against Blender: %zu mesh frames, worst %.3g of the diagonal %g; %zu keys\n", stem.c_str(),
                    frames, worst / diagonal, diagonal, keys);
        for (const std::string &w : r.warnings)
            std::printf("  %s\n", w.c_str());
    }
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3 && argc != 4) {
        std::fprintf(stderr, "usage: test_gltf_import_anim tracks|views WORK_DIR | roundtrip WORK_DIR DATA_DIR\n");
        return 2;
    }
    std::string part = argv[1], work = argv[2];
    std::filesystem::create_directories(work);
    if (part == "tracks") {
        check_rotation_keys();
        check_tracks(work);
    }
    else if (part == "views")
        check_views(work);
    else if (part == "roundtrip" && argc == 4) {
        check_round_trip(argv[3], work);
        check_blender(argv[3]);
        check_blender_animation(argv[3], "animation");
        check_blender_animation(argv[3], "animation_sampled");
    }
    else
        return 2;
    std::printf("%lu checks, %d failed\n", tk_checks, tk_failures);
    return tk_failures ? 1 : 0;
}
