// SPDX-License-Identifier: BSD-3-Clause
// Edits through write_scene.  One value changed: a chunk-level diff of input
// and output shows that chunk (the lengths of its ancestors when its size
// changes, the nodes a rename relinks) and nothing else.  Structural edits
// (add and remove a mesh, a material, a node, a key) and a scene built from
// nothing: written, read back, the same model field by field.
#include "lib3dsc/names.hpp"
#include "lib3dsc/write.hpp"
#include "built_scene.hpp"
#include "scene_fields.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

namespace {

using lib3dsc::Scene;

std::vector<uint8_t> file_bytes(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every chunk of a file by its path ("4D4D/3D3D/4000#2/4100#0": ids with the
// index among same-id siblings): its length and its own bytes (after the
// header, before its first sub-chunk).
struct ChunkMap {
    struct Entry {
        uint32_t length;
        std::vector<uint8_t> own;
    };
    std::map<std::string, Entry> entries;
};

struct Walker {
    const std::vector<uint8_t> *bytes;
    ChunkMap *out;
    struct Open {
        std::string key;
        uint32_t offset, length, first_child;
        std::map<uint16_t, int> seen;
    };
    std::vector<Open> stack;
};

lib3dsc_action walk_event(void *user, const lib3dsc_event *ev)
{
    Walker &w = *static_cast<Walker *>(user);
    if (ev->type == LIB3DSC_EV_BEGIN) {
        const lib3dsc_chunk &c = *ev->chunk;
        char id[8];
        std::snprintf(id, sizeof id, "%04X", c.id);
        std::string key = id;
        if (!w.stack.empty()) {
            Walker::Open &p = w.stack.back();
            if (p.first_child == 0)
                p.first_child = c.offset;
            key = p.key + "/" + id + "#" + std::to_string(p.seen[c.id]++);
        }
        w.stack.push_back({key, c.offset, c.length, 0, {}});
    } else if (ev->type == LIB3DSC_EV_END) {
        Walker::Open o = w.stack.back();
        w.stack.pop_back();
        const uint32_t end = o.first_child ? o.first_child : o.offset + o.length;
        ChunkMap::Entry e{o.length, std::vector<uint8_t>(w.bytes->begin() + o.offset + 6, w.bytes->begin() + end)};
        w.out->entries[o.key] = e;
    }
    return LIB3DSC_CONTINUE;
}

ChunkMap chunks_of(const std::vector<uint8_t> &bytes)
{
    ChunkMap m;
    Walker w{&bytes, &m, {}};
    lib3dsc_parser p;
    lib3dsc_init(&p, nullptr, walk_event, &w);
    lib3dsc_parse_buffer(&p, bytes.data(), bytes.size());
    return m;
}

// "KEY data" (own bytes differ), "KEY length" (only the length), "KEY added", "KEY removed".
std::set<std::string> chunk_diff(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b)
{
    ChunkMap x = chunks_of(a), y = chunks_of(b);
    std::set<std::string> d;
    for (const auto &kv : x.entries) {
        auto it = y.entries.find(kv.first);
        if (it == y.entries.end())
            d.insert(kv.first + " removed");
        else if (it->second.own != kv.second.own)
            d.insert(kv.first + " data");
        else if (it->second.length != kv.second.length)
            d.insert(kv.first + " length");
    }
    for (const auto &kv : y.entries)
        if (!x.entries.count(kv.first))
            d.insert(kv.first + " added");
    return d;
}

std::string joined(const std::set<std::string> &s)
{
    std::string out;
    for (const std::string &x : s)
        out += (out.empty() ? "" : ", ") + x;
    return out;
}

std::vector<uint8_t> written(const Scene &s)
{
    std::vector<uint8_t> out;
    lib3dsc::WriteResult r = lib3dsc::write_buffer(s, out);
    t3::check(r.ok, "writes: " + r.message);
    return out;
}

void check_diff(const std::vector<uint8_t> &input, const Scene &edited, const std::set<std::string> &want,
                const std::string &what)
{
    std::set<std::string> got = chunk_diff(input, written(edited));
    t3::check(got == want, what + ": chunk diff {" + joined(got) + "}, want {" + joined(want) + "}");
}

// The object chunk key of the object at MDATA position p.
std::string object_key(uint32_t position)
{
    return "4D4D/3D3D#0/4000#" + std::to_string(position);
}

// Write, read back, compare the model (not the forms) with what was written.
void check_model_round_trip(Scene edited, const std::string &what)
{
    for (size_t i = 0; i < edited.meshes.size(); ++i)
        edited.meshes[i].index = uint32_t(i);   // file order, as a read numbers them
    std::vector<uint8_t> bytes = written(edited);
    Scene back;
    lib3dsc::ReadResult r = lib3dsc::read_buffer(bytes.data(), bytes.size(), back);
    t3::check(r.ok && back.warning_count == 0, what + ": reads back without warnings: " + r.message);
    const std::string diff = t3::first_difference(edited, back, false);
    t3::check(diff.empty(), what + ": the same model after writing: " + diff);
}

void single_value_edits(const std::string &data)
{
    const std::string file = data + "/secondreality/3DS/PASKA2.3DS";
    const std::vector<uint8_t> input = file_bytes(file);
    Scene base;
    if (!t3::check(bool(lib3dsc::read_buffer(input.data(), input.size(), base)), "PASKA2 reads"))
        return;
    t3::check(written(base) == input, "unedited: the input's bytes");
    t3::check(!base.lights.empty() && !base.cameras.empty() && base.keyframer.nodes.size() == 6 && base.materials.size() == 5,
              "a light, a camera, 6 keyframer nodes and 5 materials");

    {   // a material colour: that colour chunk only
        Scene s = base;
        s.materials[0].diffuse = {{0.25f, 0.5f, 0.75f}};
        const uint16_t form = s.materials[0].stored.diffuse.values.at(0).chunk_id;
        char id[8];
        std::snprintf(id, sizeof id, "%04X", form);
        check_diff(input, s, {"4D4D/3D3D#0/AFFF#0/A020#0/" + std::string(id) + "#0 data"}, "material colour");
    }
    {   // a vertex: that mesh's point array only
        Scene s = base;
        s.meshes[0].points[4] += 1.0f;
        check_diff(input, s, {object_key(s.meshes[0].stored.position) + "/4100#0/4110#0 data"}, "a vertex");
    }
    {   // a key: that track only
        Scene s = base;
        size_t n = 0;
        while (n < s.keyframer.nodes.size() && (s.keyframer.nodes[n].tracks.empty() ||
                                                s.keyframer.nodes[n].tracks[0].keys.empty()))
            ++n;
        if (t3::check(n < s.keyframer.nodes.size(), "a node with a keyed track")) {
            lib3dsc::KeyframerNode &node = s.keyframer.nodes[n];
            node.tracks[0].keys[0].value[0] += 0.5f;
            char id[8], tid[8];
            std::snprintf(id, sizeof id, "%04X", node.chunk_id);
            std::snprintf(tid, sizeof tid, "%04X", node.tracks[0].chunk_id);
            int same_kind_before = 0;
            for (size_t i = 0; i < n; ++i)
                same_kind_before += s.keyframer.nodes[i].chunk_id == node.chunk_id;
            check_diff(input, s,
                       {"4D4D/B000#0/" + std::string(id) + "#" + std::to_string(same_kind_before) + "/" + tid +
                        "#0 data"},
                       "a key");
        }
    }
    {   // a light's multiplier the file did not store: the new chunk and its ancestors' lengths
        Scene s = base;
        s.lights[0].multiplier = 2.0f;
        const std::string obj = object_key(s.lights[0].stored.position);
        check_diff(input, s,
                   {obj + "/4600#0/465B#0 added", obj + "/4600#0 length", obj + " length", "4D4D/3D3D#0 length",
                    "4D4D length"},
                   "a light multiplier");
        s.lights[0].multiplier = 1.0f;   // back to the default: not written
        check_diff(input, s, {}, "the multiplier back at its default");
    }
    {   // an object's name, same length: its NAMED_OBJECT and the nodes that name it
        Scene s = base;
        const std::string from = s.meshes[0].name;
        std::string to = from;
        to.back() = to.back() == 'Q' ? 'R' : 'Q';
        std::set<std::string> want{object_key(s.meshes[0].stored.position) + " data"};
        std::map<uint16_t, int> seen;
        for (const lib3dsc::KeyframerNode &node : s.keyframer.nodes) {
            char id[8];
            std::snprintf(id, sizeof id, "%04X", node.chunk_id);
            const int k = seen[node.chunk_id]++;
            if (node.name == from)
                want.insert("4D4D/B000#0/" + std::string(id) + "#" + std::to_string(k) + "/B010#0 data");
        }
        t3::check(want.size() >= 2, "the renamed mesh is animated by a node");
        const size_t changed = lib3dsc::rename_object(s, from, to);
        t3::check_eq(changed, want.size() + (s.nodes.size() ? want.size() - 1 : 0), "names changed (both node views)");
        check_diff(input, s, want, "an object renamed");
    }
}

// A colour stored twice (as edited and linear, the same value): an edit changes both.
void linear_companion(const std::string &data)
{
    const std::vector<uint8_t> input = file_bytes(data + "/irrlicht/media/sphere.3ds");
    Scene s;
    if (!t3::check(bool(lib3dsc::read_buffer(input.data(), input.size(), s)), "sphere.3ds reads"))
        return;
    const lib3dsc::HolderForm &h = s.materials[0].stored.diffuse;
    t3::check(h.values.size() == 1 && h.chunks.extras.size() == 1 && h.chunks.extras[0].id == LIB3DSC_CHUNK_LIN_COLOR_24,
              "sphere.3ds: a diffuse COLOR_24 with its LIN_COLOR_24 beside it");
    s.materials[0].diffuse = {{0.2f, 0.4f, 0.6f}};
    const std::vector<uint8_t> out = written(s);
    const std::set<std::string> got = chunk_diff(input, out);
    const std::set<std::string> want{"4D4D/3D3D#0/AFFF#0/A020#0/0011#0 data", "4D4D/3D3D#0/AFFF#0/A020#0/0012#0 data"};
    t3::check(got == want, "both colour forms change: {" + joined(got) + "}");
    Scene back;
    lib3dsc::read_buffer(out.data(), out.size(), back);
    t3::check(back.materials[0].diffuse == lib3dsc::Rgb{{51 / 255.0f, 102 / 255.0f, 153 / 255.0f}},
              "read back: the new colour, rounded to 24 bits");
}

void structural_edits(const std::string &data)
{
    const std::string file = data + "/secondreality/3DS/PASKA2.3DS";
    const std::vector<uint8_t> input = file_bytes(file);
    Scene base;
    if (!lib3dsc::read_buffer(input.data(), input.size(), base))
        return;
    {   // remove a mesh
        Scene s = base;
        s.meshes.erase(s.meshes.begin());
        check_model_round_trip(s, "a mesh removed");
    }
    {   // add a mesh built from nothing, with a new material
        Scene s = base;
        lib3dsc::Material m;
        m.name = "NEWMAT";
        m.defined = true;
        m.diffuse = {{0.1f, 0.2f, 0.3f}};
        m.transparency = 0.25f;
        s.materials.push_back(m);
        lib3dsc::Mesh t;
        t.name = "tri";
        t.points = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        t.uvs = {0, 0, 1, 0, 0, 1};
        t.faces = {lib3dsc::Face{0, 1, 2, 7}};
        t.smoothing = {1};
        t.has_smoothing = true;
        t.face_material = {int32_t(s.materials.size() - 1)};
        s.meshes.push_back(t);
        check_model_round_trip(s, "a mesh and a material added");
    }
    {   // remove a material no face uses (its faces moved to none first)
        Scene s = base;
        const int32_t last = int32_t(s.materials.size() - 1);
        for (lib3dsc::Mesh &m : s.meshes)
            for (int32_t &f : m.face_material)
                if (f == last)
                    f = -1;
        s.materials.pop_back();
        check_model_round_trip(s, "a material removed");
    }
    {   // add and remove a node, add and remove a key
        Scene s = base;
        lib3dsc::KeyframerNode n = s.keyframer.nodes[1];
        n.name = "$$$DUMMY";
        n.stored = lib3dsc::ChunkForm();
        n.id = 99;
        s.keyframer.nodes.push_back(n);
        s.keyframer.nodes.erase(s.keyframer.nodes.begin() + 2);
        for (lib3dsc::KeyframerNode &node : s.keyframer.nodes)
            for (lib3dsc::Track &t : node.tracks)
                if (!t.keys.empty()) {
                    lib3dsc::Key k;   // what is not flagged as stored is 0
                    k.frame = t.keys.back().frame + 7;
                    k.value = t.keys.back().value;
                    k.morph_name = t.keys.back().morph_name;
                    k.spline_flags = LIB3DSC_KEY_TENSION;
                    k.tension = 0.5f;
                    t.keys.push_back(k);
                    t.keys.erase(t.keys.begin());
                }
        check_model_round_trip(s, "a node added and one removed, a key added and one removed per track");
    }
}

void from_nothing()
{
    const Scene s = t3::built_scene();
    check_model_round_trip(s, "a scene built from nothing");
    // the same bytes through a sink that cannot seek
    std::vector<uint8_t> piped;
    lib3dsc::WriteSink sink;
    sink.write = [&](const void *d, size_t n) {
        piped.insert(piped.end(), static_cast<const uint8_t *>(d), static_cast<const uint8_t *>(d) + n);
        return true;
    };
    t3::check(lib3dsc::write_scene(s, sink).ok && piped == written(s), "built scene: planned lengths, same bytes");
    // and the DOS texture names option
    lib3dsc::WriteOptions dos;
    dos.dos_texture_names = true;
    std::vector<uint8_t> bytes;
    lib3dsc::write_buffer(s, bytes, dos);
    Scene back;
    lib3dsc::read_buffer(bytes.data(), bytes.size(), back);
    t3::check(!back.materials.empty() && !back.materials[0].maps.empty() &&
                  back.materials[0].maps[0].file_name == "BRICK.PNG",
              "dos_texture_names writes BRICK.PNG");
}

// Over 65535 vertices: parts "name.1", "name.2", ... that keep every vertex,
// face, UV, smoothing mask and material.
void big_mesh()
{
    Scene s;
    s.root = lib3dsc::RootKind::model;
    lib3dsc::Material m;
    m.name = "Grey";
    m.defined = true;
    s.materials.push_back(m);
    lib3dsc::Mesh g;
    g.name = "Ground";
    const uint32_t side = 300;   // 90000 vertices
    for (uint32_t y = 0; y < side; ++y)
        for (uint32_t x = 0; x < side; ++x) {
            g.points.insert(g.points.end(), {float(x), float(y), 0});
            g.uvs.insert(g.uvs.end(), {float(x) / side, float(y) / side});
        }
    // a grid of two triangles per cell over every vertex: 32-bit corners
    for (uint32_t y = 0; y + 1 < side; ++y)
        for (uint32_t x = 0; x + 1 < side; ++x) {
            const uint32_t v = y * side + x;
            g.wide_corners.insert(g.wide_corners.end(), {v, v + 1, v + side + 1, v, v + side + 1, v + side});
            g.faces.push_back(lib3dsc::Face{0, 0, 0, 3});
            g.faces.push_back(lib3dsc::Face{0, 0, 0, 6});
        }
    g.smoothing.assign(g.faces.size(), 4);
    g.has_smoothing = true;
    g.face_material.assign(g.faces.size(), 0);
    s.meshes.push_back(g);
    std::vector<uint8_t> bytes;
    lib3dsc::WriteResult r = lib3dsc::write_buffer(s, bytes);
    if (!t3::check(r.ok, "a mesh of 90000 vertices writes: " + r.message))
        return;
    Scene back;
    t3::check(lib3dsc::read_buffer(bytes.data(), bytes.size(), back).ok, "and reads");
    size_t vertices = 0, faces = 0;
    bool names = true, kept = true, geometry = true;
    std::vector<uint8_t> seen(side * side, 0);
    for (size_t i = 0; i < back.meshes.size(); ++i) {
        const lib3dsc::Mesh &p = back.meshes[i];
        names = names && p.name == "Ground." + std::to_string(i + 1);
        vertices += p.vertex_count();
        faces += p.face_count();
        for (size_t f = 0; f < p.face_count(); ++f)
            kept = kept && p.smoothing[f] == 4 && p.face_material[f] == 0 && (p.faces[f].flags == 3 || p.faces[f].flags == 6);
        kept = kept && p.uvs.size() == p.points.size() / 3 * 2;
        // each written vertex is a grid vertex with its own UV (seams kept: a copy carries its UV)
        for (size_t v = 0; v < p.vertex_count(); ++v) {
            const uint32_t x = uint32_t(p.points[v * 3]), y = uint32_t(p.points[v * 3 + 1]);
            geometry = geometry && x < side && y < side && p.uvs[v * 2] == float(x) / side &&
                       p.uvs[v * 2 + 1] == float(y) / side;
            if (x < side && y < side)
                seen[y * side + x] = 1;
        }
    }
    t3::check(geometry, "every part's vertices are grid vertices with their UVs");
    t3::check(std::find(seen.begin(), seen.end(), 0) == seen.end(), "every one of the 90000 vertices is in a part");
    t3::check(back.meshes.size() >= 2 && names, "written as parts Ground.1, Ground.2, ...");
    t3::check(vertices >= 90000, "at least 90000 vertices written (shared ones in each part): " + std::to_string(vertices));
    t3::check_eq(faces, g.faces.size(), "every face written once");
    t3::check(kept, "each part keeps its UVs, smoothing groups and material");
}

void name_rules()
{
    t3::check_eq(lib3dsc::clean_object_name("Cylinder_long_name"), std::string("Cylinder_l"), "cut to 10 bytes");
    t3::check_eq(lib3dsc::clean_object_name("a\tb"), std::string("a_b"), "control bytes become _");
    t3::check_eq(lib3dsc::clean_object_name(""), std::string("object"), "empty: object");
    // "Würfel_gr" is 10 bytes (ü takes two); a cut at 2 would split the ü
    t3::check_eq(lib3dsc::clean_object_name("W\xC3\xBCrfel_gro\xC3\x9F"), std::string("W\xC3\xBCrfel_gr"),
                 "UTF-8 counted in bytes");
    t3::check_eq(lib3dsc::clean_object_name("W\xC3\xBCrfel", 2), std::string("W"), "never splits a UTF-8 sequence");
    lib3dsc::ObjectNames names;
    t3::check_eq(names.take("Box"), std::string("Box"), "first Box");
    t3::check_eq(names.take("box"), std::string("box~2"), "box, case folded: box~2");
    t3::check_eq(names.take("Cylinder_long_1"), std::string("Cylinder_l"), "long name cut");
    t3::check_eq(names.take("Cylinder_long_2"), std::string("Cylinder~2"), "cut again and suffixed within 10 bytes");
    t3::check_eq(lib3dsc::color_material_name({{1, 0.5f, 0}}), std::string("color_FF8000"), "color_RRGGBB");
    t3::check_eq(lib3dsc::color_material_name({{2, -1, 0.2f}}), std::string("color_FF0033"), "channels clamped");
    t3::check_eq(lib3dsc::dos_file_name("textures/brick wall.jpeg"), std::string("BRICK_WA.JPE"), "8.3 form");
    t3::check(lib3dsc::is_dos_file_name("BRICK.PNG") && !lib3dsc::is_dos_file_name("brick.png"), "is 8.3");
    t3::check_eq(lib3dsc::part_suffix_room(100, 100), size_t(0), "no parts: no suffix room");
    t3::check_eq(lib3dsc::part_suffix_room(70000, 10), size_t(2), "a few parts: .N");
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: test_write_edit DATA_DIR\n");
        return 2;
    }
    single_value_edits(argv[1]);
    structural_edits(argv[1]);
    linear_companion(argv[1]);
    from_nothing();
    big_mesh();
    name_rules();
    return tk_finish("test_write_edit");
}
