// SPDX-License-Identifier: BSD-3-Clause
// Placement (placement.hpp): hand-built keyframers (instances, hide, morph,
// mirror, meshes no node draws, no keyframer at all), the normals' inverse
// transpose, and every data file with drawn counts in data/expected.jsonl
// (lib3ds 1.3's evaluation at the segment start): the same drawn nodes,
// vertices and faces, and bounds within 1e-5 of the drawn scene's diagonal.
// Also the builder's Scene::keyframer against the core's summary, and
// posing.hpp's cameras and lights on a hand-built keyframer, and camera_frame.
//
//     test_scene_placement DATA_DIR
#include <lib3dsc/cpu.hpp>
#include <lib3dsc/lib3dsc_stdio.h>
#include <lib3dsc/placement.hpp>
#include <lib3dsc/posing.hpp>

#include <cfloat>
#include <cmath>
#include <cstring>

#include "placement_support.hpp"
#include "test_support.hpp"

using namespace lib3dsc;
using t3::put_mesh;
using t3::put_node;

namespace {

Key key_at(uint32_t frame, float x, float y, float z)
{
    Key k;
    k.frame = frame;
    k.value = {{x, y, z, 0}};
    return k;
}

Track track_of(uint16_t id, std::vector<Key> keys)
{
    Track t;
    t.chunk_id = id;
    t.keys = std::move(keys);
    return t;
}

KeyframerNode object_node(const std::string &name, std::vector<Track> tracks)
{
    KeyframerNode n;
    n.chunk_id = LIB3DSC_CHUNK_OBJECT_NODE_TAG;
    n.name = name;
    n.tracks = std::move(tracks);
    return n;
}

MeshRef ref(const std::string &name, size_t vertices)
{
    MeshRef r;
    r.name = name;
    r.vertex_count = vertices;
    return r;
}

void hand_built()
{
    // "box" drawn twice (an instance moved by +10 x, hidden from frame 5),
    // "tri" morphing to "box2" at frame 3 (same count) and "bad" (other count),
    // "loose" drawn by no node, "$$$DUMMY" drawing nothing.
    Keyframer kf;
    kf.has_segment = true;
    kf.segment_start = 2;
    kf.segment_end = 8;
    kf.nodes.push_back(object_node("box", {track_of(LIB3DSC_CHUNK_POS_TRACK_TAG, {key_at(0, 0, 0, 0)})}));
    KeyframerNode inst = object_node("box", {track_of(LIB3DSC_CHUNK_POS_TRACK_TAG, {key_at(0, 10, 0, 0)}),
                                             track_of(LIB3DSC_CHUNK_HIDE_TRACK_TAG, {key_at(5, 0, 0, 0)})});
    inst.instance = "copy";
    kf.nodes.push_back(inst);
    Key to_self = key_at(0, 0, 0, 0), to_box2 = key_at(3, 0, 0, 0), to_bad = key_at(6, 0, 0, 0);
    to_self.morph_name = "tri";
    to_box2.morph_name = "box2";
    to_bad.morph_name = "bad";
    kf.nodes.push_back(object_node("tri", {track_of(LIB3DSC_CHUNK_MORPH_TRACK_TAG, {to_self, to_box2, to_bad}),
                                           track_of(LIB3DSC_CHUNK_SCL_TRACK_TAG, {key_at(0, -1, 1, 1)})}));
    kf.nodes.push_back(object_node("$$$DUMMY", {track_of(LIB3DSC_CHUNK_SCL_TRACK_TAG, {key_at(0, -1, 1, 1)})}));
    kf.nodes.push_back(object_node("nothing", {}));
    std::vector<MeshRef> meshes{ref("box", 8), ref("tri", 3), ref("box2", 3), ref("bad", 4), ref("loose", 1)};
    meshes[2].matrix = {{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 5}};   // box2's origin at z = 5
    // box2 and bad are named by the morph keys only: drawn as stored too.
    Placer placer(kf, meshes);
    t3::check(placer.is_animated(), "the morph track's keys on three frames: animated");
    Keyframer one_node;
    one_node.nodes = {kf.nodes[0]};
    t3::check(!Placer(one_node, meshes).is_animated(),
              "one key per track: not animated");
    Placement at = placer.place();
    t3::check_eq(at.frame, 2.0, "default frame: the segment start");
    t3::check_eq(at.drawn.size(), size_t(6), "3 drawing nodes + box2, bad, loose as stored");
    const int want_node[] = {0, 1, 2, -1, -1, -1};
    const uint32_t want_mesh[] = {0, 0, 1, 2, 3, 4};
    for (size_t i = 0; i < at.drawn.size() && i < 6; ++i) {
        t3::check_eq(at.drawn[i].node, want_node[i], "drawn " + std::to_string(i) + ": node");
        t3::check_eq(at.drawn[i].mesh, want_mesh[i], "drawn " + std::to_string(i) + ": mesh");
        t3::check(!at.drawn[i].hidden, "drawn " + std::to_string(i) + ": shown");
        t3::check_eq(at.drawn[i].mirrors, i == 2, "drawn " + std::to_string(i) + ": only tri (scale -1 x) mirrors");
    }
    t3::check_eq(at.drawn[1].instance, std::string("copy"), "instance name");
    t3::check_eq(at.drawn[1].transform[3], 10.0, "instance moved by its own track");
    t3::check_eq(at.drawn[0].transform[3], 0.0, "first node not moved");
    t3::check(at.drawn[5].transform == mat4_identity(), "a mesh no node draws: as stored");
    t3::check(placer.place(PlaceOptions{5.0, true}).drawn[1].hidden, "hidden from the hide key on");
    t3::check(!placer.place(PlaceOptions{4.5, true}).drawn[1].hidden, "shown before it");
    Placement morphed = placer.place(PlaceOptions{4.0, true});
    t3::check_eq(morphed.drawn[2].mesh, 2u, "morph to box2 (3 vertices as tri)");
    t3::check_eq(morphed.drawn[2].node_mesh, 1u, "its own mesh stays tri");
    t3::check_eq(morphed.drawn[2].transform[11], -5.0, "the target's own mesh matrix takes it to object space");
    t3::check(morphed.warnings.empty(), "no warning for a fitting morph target");
    Placement refused = placer.place(PlaceOptions{7.0, true});
    t3::check_eq(refused.drawn[2].mesh, 1u, "morph to bad (4 vertices) refused: own mesh");
    t3::check_eq(refused.warnings.size(), size_t(1), "one warning for it");

    kf.nodes[0].tracks[0].keys.push_back(key_at(10, 0, 0, 20));
    Placer moving(kf, meshes);
    t3::check(moving.is_animated(), "two position keys: animated");
    t3::check_near(moving.place(PlaceOptions{5.0, false}).drawn[0].transform[11], 10.0, 1e-12,
                   "frame 5 of 0..10: half way (ease off)");
    t3::check_near(moving.place(PlaceOptions{2.5, false}).drawn[0].transform[11], 5.0, 1e-12, "fractional frame");
    t3::check(moving.frames().has_segment && moving.frames().start == 2 && moving.frames().end == 8, "frames");

    Placer none(Keyframer(), meshes);
    Placement plain = none.place();
    t3::check_eq(plain.drawn.size(), meshes.size(), "no keyframer: every mesh, as stored");
    for (size_t i = 0; i < plain.drawn.size(); ++i)
        t3::check(plain.drawn[i].node == -1 && plain.drawn[i].mesh == i && plain.drawn[i].transform == mat4_identity(),
                  "no keyframer: mesh " + std::to_string(i) + " as stored");
}

void points_and_normals()
{
    Mesh m;
    m.points = {1, 2, 3, -1, 0, 0.5f};
    // Scale x by 2, then translate by (1, 0, 0): points scale, normals shrink in x.
    Mat4 t{{2, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    std::vector<float> out;
    place_points(m, t, out);
    t3::check(out == std::vector<float>({3, 2, 3, -1, 0, 0.5f}), "place_points");
    std::vector<float> n{1, 1, 0, 0, 0, 0}, nout;
    place_normals(n, t, nout);
    const float k = float(1 / std::sqrt(1.25));
    t3::check_near(nout[0], 0.5 * k, 1e-6, "normal x by the inverse transpose");
    t3::check_near(nout[1], k, 1e-6, "normal y, renormalized");
    t3::check(nout[3] == 0 && nout[4] == 0 && nout[5] == 0, "zero normal stays zero");
    // A rotation of 90 degrees about z with a shear-free scale: normal follows the rotation.
    Mat4 r{{0, -3, 0, 0, 3, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1}};
    place_normals({1, 0, 0}, r, nout);
    t3::check_near(nout[0], 0, 1e-12, "rotated normal x");
    t3::check_near(nout[1], 1, 1e-12, "rotated normal y");
}

// place_points and place_normals against their formulas (double arithmetic,
// one triple at a time, rounded to float once), bit for bit: the contract a
// faster version must keep.  Counts of 0 to 600, zero, tiny, huge and NaN
// normals, a rotating, shearing transform.
void formulas_bit_for_bit()
{
    const Mat4 t{{0.8, -0.6, 0.3, 12.5, 0.6, 0.8, -0.25, -3, 0.1, 0.2, 1.7, 0.125, 0, 0, 0, 1}};
    const Mat4 inv = mat4_inverse(t);
    size_t wrong = 0, values = 0;
    for (size_t count : {0, 1, 7, 255, 256, 257, 600}) {
        std::vector<float> in(3 * count), pts(3 * count), nrm(3 * count);
        uint32_t seed = 12345;
        for (float &f : in) {
            seed = seed * 1664525u + 1013904223u;
            f = float(int32_t(seed >> 8) - (1 << 23)) / 4096.0f;
        }
        for (size_t i = 0; i + 2 < in.size(); i += 3 * 5)   // a zero normal every 5th
            in[i] = in[i + 1] = in[i + 2] = 0;
        if (count > 100) {
            in[3 * 99] = 1e-30f;    // squares underflow: zero length
            in[3 * 98 + 1] = std::nanf("");
            in[3 * 97 + 2] = 3e38f; // squares overflow float, not double
        }
        place_points(in.data(), count, t, pts.data());
        place_normals(in.data(), count, t, nrm.data());
        // in place: the same values
        std::vector<float> pts_here = in, nrm_here = in;
        place_points(pts_here.data(), count, t, pts_here.data());
        place_normals(nrm_here.data(), count, t, nrm_here.data());
        wrong += std::memcmp(pts_here.data(), pts.data(), pts.size() * sizeof(float)) != 0;
        wrong += std::memcmp(nrm_here.data(), nrm.data(), nrm.size() * sizeof(float)) != 0;
        for (size_t k = 0; k < 3 * count; k += 3) {
            double v[3];
            for (size_t r = 0; r < 3; ++r) {
                const float p = float(t[r * 4] * in[k] + t[r * 4 + 1] * in[k + 1] + t[r * 4 + 2] * in[k + 2] + t[r * 4 + 3]);
                wrong += std::memcmp(&p, &pts[k + r], sizeof p) != 0;
                v[r] = inv[r] * in[k] + inv[4 + r] * in[k + 1] + inv[8 + r] * in[k + 2];
            }
            const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            for (size_t r = 0; r < 3; ++r) {
                const float q = len > 0 ? float(v[r] / len) : 0.0f;
                wrong += std::memcmp(&q, &nrm[k + r], sizeof q) != 0;
            }
            values += 6;
        }
    }
    t3::check_eq(wrong, size_t(0), "every placed value as its formula gives it (" + std::to_string(values) + ")");
}

// The bytes tests/check_cli.py gives 3dsc info (lib3ds draws them the same):
// mesh A drawn by nodes 0 (shown), 1 (instance "copy", hidden by a key at the
// segment start), 2 (two keys on that frame, the second replacing the first:
// hidden), 4 (hidden from frame 5); a $$$DUMMY; mesh B drawn by no node.
void hand_bytes()
{
    tk_buf b;
    tk_init(&b);
    tk_begin(&b, LIB3DSC_CHUNK_M3DMAGIC);
    tk_begin(&b, LIB3DSC_CHUNK_MDATA);
    put_mesh(b, "A", {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
    put_mesh(b, "B", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {0, 1, 2, 1, 3, 2});
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_KFDATA);
    tk_begin(&b, LIB3DSC_CHUNK_KFSEG);
    tk_u32(&b, 0);
    tk_u32(&b, 100);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_KFCURTIME);
    tk_u32(&b, 101 * 160);
    tk_end(&b);
    const std::vector<uint32_t> at_start{0}, twice{0, 0}, later{5};
    put_node(b, 0, "A", nullptr, nullptr);
    put_node(b, 1, "A", &at_start, "copy");
    put_node(b, 2, "A", &twice, nullptr);
    put_node(b, 3, "$$$DUMMY", nullptr, nullptr);
    put_node(b, 4, "A", &later, nullptr);
    tk_end(&b);
    tk_end(&b);
    std::vector<uint8_t> bytes = t3::take_bytes(b);
    Scene scene;
    t3::check(bool(read_buffer(bytes.data(), bytes.size(), scene)), "hand bytes read");
    const Keyframer &kf = scene.keyframer;
    t3::check_eq(kf.nodes.size(), size_t(5), "hand bytes: 5 nodes");
    t3::check(kf.has_current_frame && kf.current_frame_in_ticks() && kf.current_frame() == 101, "KFCURTIME in ticks");
    t3::check_eq(kf.nodes[1].instance, std::string("copy"), "instance name kept");
    t3::check(kf.nodes[2].tracks.size() == 1 && kf.nodes[2].tracks[0].keys.size() == 2, "both hide keys kept");
    Placer placer(scene);
    Placement at = placer.place();
    const bool hidden[] = {false, true, true, false};
    t3::check_eq(at.drawn.size(), size_t(5), "4 nodes draw A, B as stored");
    long vertices = 0, shown = 0;
    for (size_t i = 0; i < at.drawn.size(); ++i) {
        if (i < 4)
            t3::check_eq(at.drawn[i].hidden, hidden[i], "hand bytes: node " + std::to_string(at.drawn[i].node) + " hidden");
        if (!at.drawn[i].hidden) {
            vertices += long(scene.meshes[at.drawn[i].mesh].vertex_count());
            shown += at.drawn[i].node >= 0;
        }
    }
    t3::check_eq(shown, 2L, "drawn nodes, as 3dsc info counts them");
    t3::check_eq(vertices, 10L, "drawn vertices, as 3dsc info counts them");
    t3::check(placer.place(PlaceOptions{5.0, true}).drawn[3].hidden, "node 4 hidden from frame 5");
    t3::check_eq(at.drawn[4].node, -1, "B: no node");
}

lib3dsc_action count(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_summary_event(static_cast<lib3dsc_summary *>(user), ev);
}

void reference(const std::string &data)
{
    int files = 0, instanced = 0, compared = 0, left_out = 0;
    for (const t3::Expected &e : t3::read_expected(data)) {
        if (e.raw("drawn_nodes").empty())
            continue;
        const std::string path = data + "/" + e.file();
        Scene scene;
        if (!t3::check(bool(read_path(path, scene)), e.file() + ": reads"))
            continue;
        ++files;
        // The builder's keyframer: every node and key the core counts.
        lib3dsc_summary s;
        lib3dsc_summary_init(&s);
        lib3dsc_parser p;
        lib3dsc_init(&p, nullptr, count, &s);
        lib3dsc_parse_path(&p, path.c_str());
        size_t keys = 0;
        for (const KeyframerNode &n : scene.keyframer.nodes)
            for (const Track &t : n.tracks)
                keys += t.keys.size();
        t3::check_eq(scene.keyframer.nodes.size(), size_t(s.kf_nodes), e.file() + ": keyframer nodes");
        t3::check_eq(scene.keyframer.nodes.size(), scene.nodes.size(), e.file() + ": keyframer nodes = Scene::nodes");
        t3::check_eq(uint64_t(keys), s.kf_keys, e.file() + ": keys");

        // lib3ds 1.3 holds a track's last key before its first: bounds are
        // left out where a drawing node (or an ancestor) starts moving later.
        const bool lib3ds_differs = t3::lib3ds_holds_last_key(scene.keyframer);
        PlaceOptions no_ease;   // lib3ds ignores ease
        no_ease.ease = false;
        Placement at = Placer(scene).place(no_ease);
        long nodes = 0, vertices = 0, faces = 0;
        double lo[3] = {DBL_MAX, DBL_MAX, DBL_MAX}, hi[3] = {-DBL_MAX, -DBL_MAX, -DBL_MAX};
        std::vector<float> xyz;
        for (const DrawnInstance &d : at.drawn) {
            if (d.hidden)
                continue;
            nodes += d.node >= 0;
            const Mesh &m = scene.meshes[d.mesh];
            vertices += long(m.vertex_count());
            faces += long(m.face_count());
            place_points(m, d.transform, xyz);
            for (size_t i = 0; i < xyz.size(); ++i) {
                lo[i % 3] = std::min(lo[i % 3], double(xyz[i]));
                hi[i % 3] = std::max(hi[i % 3], double(xyz[i]));
            }
        }
        instanced += nodes > long(scene.meshes.size());
        t3::check_eq(nodes, e.num("drawn_nodes"), e.file() + ": drawn nodes");
        t3::check_eq(vertices, e.num("drawn_vertices"), e.file() + ": drawn vertices");
        t3::check_eq(faces, e.num("drawn_faces"), e.file() + ": drawn faces");
        std::vector<double> box = e.list("drawn_bbox");
        if (!t3::check_eq(box.size(), size_t(vertices ? 6 : 0), e.file() + ": drawn bbox") || box.empty())
            continue;
        if (lib3ds_differs) {
            ++left_out;
            continue;
        }
        ++compared;
        double diag = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) +
                                (box[5] - box[2]) * (box[5] - box[2]));
        for (size_t c = 0; c < 3; ++c) {
            t3::check_near(lo[c], box[c], 1e-5 * std::max(diag, 1e-6), e.file() + ": drawn min " + std::to_string(c));
            t3::check_near(hi[c], box[3 + c], 1e-5 * std::max(diag, 1e-6), e.file() + ": drawn max " + std::to_string(c));
        }
    }
    std::printf("placement vs lib3ds 1.3 at the segment start: %d files (%d with more drawn nodes than meshes) "
                "agree on drawn counts; bounds agree on %d, left out on %d (a track starting after the segment start)\n",
                files, instanced, compared, left_out);
    t3::check(compared >= 25, "bounds compared on at least 25 files");
    t3::check(files >= 30, "at least 30 files with drawn counts");
    t3::check(instanced >= 5, "files with instances");
}

void city(const std::string &data)
{
    Scene scene;
    t3::check(bool(read_path(data + "/secondreality/VISU/C/CITY.3DS", scene)), "CITY.3DS reads");
    Placement at = Placer(scene).place();
    size_t nodes = 0, instances = 0;
    for (const DrawnInstance &d : at.drawn) {
        nodes += d.node >= 0;
        instances += !d.instance.empty();
    }
    t3::check_eq(scene.meshes.size(), size_t(36), "CITY.3DS: 36 meshes");
    t3::check_eq(nodes, size_t(57), "CITY.3DS: 57 drawing nodes");
    t3::check_eq(at.drawn.size(), size_t(57), "CITY.3DS: every mesh drawn by a node");
    t3::check(instances >= 21, "CITY.3DS: instance names on the copies");
}

// posing.hpp's rule on a hand-built keyframer: the first node of a camera's
// or light's name and kind moves it (a second camera node of the same name,
// and an omni light node named like the spot, move nothing); targets from
// their own node kinds; tracks give roll, FOV (lens = 2400 / FOV), colour,
// cones and hide; an object without a node stays as stored.
void posing()
{
    tk_buf b;
    tk_init(&b);
    tk_begin(&b, LIB3DSC_CHUNK_M3DMAGIC);
    tk_begin(&b, LIB3DSC_CHUNK_MDATA);
    auto object = [&](const char *name, unsigned kind, const std::vector<float> &values, const std::vector<float> *spot) {
        tk_begin(&b, LIB3DSC_CHUNK_NAMED_OBJECT);
        tk_str(&b, name);
        tk_begin(&b, kind);
        for (float v : values)
            tk_f32(&b, v);
        if (spot)
            t3::put_floats(b, LIB3DSC_CHUNK_DL_SPOTLIGHT, *spot);
        tk_end(&b);
        tk_end(&b);
    };
    object("Cam", LIB3DSC_CHUNK_N_CAMERA, {0, -10, 0, 0, 0, 0, 5, 50}, nullptr);  // position, target, roll, lens
    object("Still", LIB3DSC_CHUNK_N_CAMERA, {1, 1, 1, 2, 2, 2, 0, 35}, nullptr);
    const std::vector<float> cone = {0, 0, 0, 10, 15};                            // target, hotspot, falloff
    object("Spot", LIB3DSC_CHUNK_N_DIRECT_LIGHT, {0, 0, 10}, &cone);
    object("Omni", LIB3DSC_CHUNK_N_DIRECT_LIGHT, {3, 3, 3}, nullptr);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_KFDATA);
    t3::put_segment(b, 0, 10);
    t3::begin_node(b, LIB3DSC_CHUNK_CAMERA_NODE_TAG, 0, "Cam");
    t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {1, 2, 3});
    t3::put_track(b, LIB3DSC_CHUNK_FOV_TRACK_TAG, {0}, {60});
    t3::put_track(b, LIB3DSC_CHUNK_ROLL_TRACK_TAG, {0}, {30});
    tk_end(&b);
    t3::begin_node(b, LIB3DSC_CHUNK_TARGET_NODE_TAG, 1, "Cam");
    t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {4, 5, 6});
    tk_end(&b);
    t3::begin_node(b, LIB3DSC_CHUNK_CAMERA_NODE_TAG, 2, "Cam");  // a second of that name: moves nothing
    t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {9, 9, 9});
    t3::put_track(b, LIB3DSC_CHUNK_FOV_TRACK_TAG, {0}, {20});
    tk_end(&b);
    t3::begin_node(b, LIB3DSC_CHUNK_LIGHT_NODE_TAG, 3, "Spot");  // an omni node: not the spot's
    t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {8, 8, 8});
    tk_end(&b);
    t3::begin_node(b, LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG, 4, "Spot");
    t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {7, 8, 9});
    t3::put_track(b, LIB3DSC_CHUNK_COL_TRACK_TAG, {0}, {1, 0, 0.5f});
    t3::put_track(b, LIB3DSC_CHUNK_HOT_TRACK_TAG, {0}, {20});
    t3::put_track(b, LIB3DSC_CHUNK_FALL_TRACK_TAG, {0}, {40});
    t3::put_track(b, LIB3DSC_CHUNK_HIDE_TRACK_TAG, {0}, {});
    tk_end(&b);
    t3::begin_node(b, LIB3DSC_CHUNK_L_TARGET_NODE_TAG, 5, "Spot");
    t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {-1, -2, -3});
    tk_end(&b);
    t3::begin_node(b, LIB3DSC_CHUNK_LIGHT_NODE_TAG, 6, "Omni");
    t3::put_track(b, LIB3DSC_CHUNK_POS_TRACK_TAG, {0}, {0, 0, 5});
    tk_end(&b);
    tk_end(&b);
    tk_end(&b);
    const std::vector<uint8_t> bytes = t3::take_bytes(b);
    Scene scene;
    t3::check(read_buffer(bytes.data(), bytes.size(), scene).ok, "posing: the hand-built file reads");
    const CameraLightNodes nodes = camera_light_nodes(scene);
    t3::check(nodes.camera == std::vector<int32_t>{0, -1} && nodes.camera_target == std::vector<int32_t>{1, -1},
              "posing: Cam by nodes 0 and 1, Still by none");
    t3::check(nodes.light == std::vector<int32_t>{4, 6} && nodes.light_target == std::vector<int32_t>{5, -1},
              "posing: Spot by its spotlight node 4 and target 5, Omni by node 6");
    const KeyframerTree tree(scene.keyframer);
    const PosedCamerasAndLights at = pose_cameras_and_lights(scene, nodes, tree.evaluate(0));
    const Camera &cam = at.cameras[0];
    t3::check(cam.position == Vec3{{1, 2, 3}} && cam.target == Vec3{{4, 5, 6}}, "posing: Cam at its nodes");
    t3::check_near(cam.roll, 30, 0, "posing: Cam's roll track");
    t3::check_near(at.camera_fov[0], 60, 0, "posing: Cam's FOV track, not the second node's");
    t3::check_near(cam.lens, 40, 1e-5, "posing: Cam's lens = 2400 / 60");
    t3::check(at.cameras[1].position == Vec3{{1, 1, 1}} && at.cameras[1].lens == 35.0f, "posing: Still as stored");
    t3::check_near(at.camera_fov[1], 2400.0 / 35.0, 1e-5, "posing: Still's FOV from its lens");
    const Light &spot = at.lights[0];
    t3::check(spot.position == Vec3{{7, 8, 9}} && spot.target == Vec3{{-1, -2, -3}}, "posing: Spot at its nodes");
    t3::check(spot.color == Rgb{{1, 0, 0.5f}} && spot.hotspot == 20.0f && spot.falloff == 40.0f,
              "posing: Spot's colour and cone tracks");
    t3::check(at.light_hidden[0] && !at.light_hidden[1] && !at.camera_hidden[0], "posing: Spot hidden by its hide track");
    t3::check(at.lights[1].position == Vec3{{0, 0, 5}}, "posing: Omni at its node");

    // The same in double precision (glTF export's): pose_camera, pose_light.
    const std::vector<NodePose> poses = tree.evaluate(0);
    const PosedCamera c0 = pose_camera(scene, nodes, poses, 0);
    t3::check(c0.position == std::array<double, 3>{{1, 2, 3}} && c0.target == std::array<double, 3>{{4, 5, 6}},
              "pose_camera: Cam at its nodes");
    t3::check(c0.roll == 30 && c0.fov == 60 && c0.lens == 40 && !c0.hidden, "pose_camera: Cam's tracks, lens 2400 / 60");
    const PosedCamera c1 = pose_camera(scene, nodes, poses, 1);
    t3::check(c1.position == std::array<double, 3>{{1, 1, 1}} && c1.lens == 35, "pose_camera: Still as stored");
    t3::check_near(c1.fov, 2400.0 / 35.0, 0, "pose_camera: Still's FOV from its lens");
    const PosedLight l0 = pose_light(scene, nodes, poses, 0);
    t3::check(l0.position == std::array<double, 3>{{7, 8, 9}} && l0.target == std::array<double, 3>{{-1, -2, -3}},
              "pose_light: Spot at its nodes");
    t3::check(l0.color == std::array<double, 3>{{1, 0, 0.5}} && l0.hotspot == 20 && l0.falloff == 40 && l0.hidden,
              "pose_light: Spot's colour, cone and hide tracks");

    // A lens of 0 gives no angle (NaN, which glTF writes as 45 degrees); a FOV track gives one.
    Scene lensless;
    lensless.cameras.resize(1);
    lensless.cameras[0].name = "Zero";
    const CameraLightNodes none = camera_light_nodes(lensless);
    t3::check(std::isnan(pose_camera(lensless, none, {}, 0).fov), "pose_camera: lens 0, no track: NaN fov");
    t3::check(std::isnan(pose_cameras_and_lights(lensless, none, {}).camera_fov[0]),
              "pose_cameras_and_lights: lens 0, no track: NaN fov");
    NodePose tracked;
    tracked.fov = 45.0;
    const CameraLightNodes byNode0{{0}, {-1}, {}, {}};
    const PosedCamera z = pose_camera(lensless, byNode0, {tracked}, 0);
    t3::check(z.fov == 45 && std::fabs(z.lens - 2400.0 / 45) < 1e-12, "pose_camera: lens 0 with a FOV track: the track's");
}

// The up vector of a view, before roll (the VTK importer's cameras, glTF's look_at).
void view_up_rule()
{
    using V = std::array<double, 3>;
    const V z{{0, 0, 1}}, y{{0, 1, 0}};
    t3::check(view_up(V{{1, 2, 0}}) == z, "view_up: a level view: Z");
    t3::check(view_up(V{{0.01, 0, 1}}) == z, "view_up: 0.57 degrees off vertical: still Z");
    t3::check(view_up(V{{0, 0, -5}}) == y, "view_up: straight down: Y");
    t3::check(view_up(V{{1e-4, 0, 2e4}}) == y, "view_up: within 0.999999 of straight up: Y");
    t3::check(view_up(V{{0, 0, 0}}) == z, "view_up: no direction: Z");
    t3::check(view_up(V{{NAN, 0, 1}}) == z, "view_up: a NaN direction: Z");
}

// The AVX2 guard and its check (lib3dsc/cpu.hpp): the CPU's answer, or false without the guard.
void avx2_check()
{
#ifdef LIB3DSC_X86_AVX2
    t3::check(cpu_has_avx2() == bool(__builtin_cpu_supports("avx2")), "cpu_has_avx2: the CPU's answer");
    const float p[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    if (cpu_has_avx2()) {
        __m128 xyz[3];
        load_triples4(p, xyz);
        alignas(16) float got[3][4];
        for (int c = 0; c < 3; ++c)
            _mm_store_ps(got[c], xyz[c]);
        t3::check(got[0][0] == 1 && got[0][3] == 10 && got[1][1] == 5 && got[2][2] == 9 && got[2][3] == 12,
                  "load_triples4: x, y and z of 4 triples");
    }
#else
    t3::check(!cpu_has_avx2(), "cpu_has_avx2: false without LIB3DSC_X86_AVX2");
#endif
}

// camera_frame: looking along +Y from the origin, unrolled: right +X, up +Z, backwards -Y;
// a roll of 90 degrees turns up to the camera's left (-X); straight down: up +Y.
void camera_frames()
{
    auto column = [](const Mat4 &m, int c) { return std::array<double, 3>{{m[c], m[4 + c], m[8 + c]}}; };
    auto near3 = [](const std::array<double, 3> &a, const std::array<double, 3> &b) {
        return std::abs(a[0] - b[0]) < 1e-12 && std::abs(a[1] - b[1]) < 1e-12 && std::abs(a[2] - b[2]) < 1e-12;
    };
    const Mat4 f = camera_frame(Vec3{{0, 0, 0}}, Vec3{{0, 5, 0}}, 0);
    t3::check(near3(column(f, 0), {{1, 0, 0}}) && near3(column(f, 1), {{0, 0, 1}}) && near3(column(f, 2), {{0, -1, 0}}),
              "camera_frame: right, up, backwards");
    const Mat4 r = camera_frame(Vec3{{1, 2, 3}}, Vec3{{1, 7, 3}}, 90);
    t3::check(near3(column(r, 1), {{-1, 0, 0}}) && near3(column(r, 0), {{0, 0, 1}}), "camera_frame: roll 90 turns up left");
    t3::check(near3(column(r, 3), {{1, 2, 3}}) && r[15] == 1, "camera_frame: the position");
    const Mat4 d = camera_frame(Vec3{{0, 0, 9}}, Vec3{{0, 0, 0}}, 0);
    t3::check(near3(column(d, 1), {{0, 1, 0}}) && near3(column(d, 2), {{0, 0, 1}}), "camera_frame: straight down, Y up");
    const Mat4 z = camera_frame(Vec3{{4, 4, 4}}, Vec3{{4, 4, 4}}, 0);
    t3::check(near3(column(z, 2), {{0, 0, 1}}), "camera_frame: at its target, looking down -Z");
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: test_scene_placement DATA_DIR\n");
        return 2;
    }
    hand_built();
    hand_bytes();
    points_and_normals();
    formulas_bit_for_bit();
    posing();
    view_up_rule();
    avx2_check();
    camera_frames();
    reference(argv[1]);
    city(argv[1]);
    return tk_finish("test_scene_placement");
}
