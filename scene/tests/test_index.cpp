// SPDX-License-Identifier: BSD-3-Clause
// The object index, rank assignment and share decoding (index.hpp), each
// against a whole read of every data file: the index's objects are the
// file's NAMED_OBJECTs (offsets, lengths, names, counts, nodes); the shares
// of 1, 2 and 3 ranks hold every mesh once, equal to the whole read's, and
// read no byte of another rank's objects; the index pass of a gen3ds file
// reads a small fraction of it; bad indexes are refused with their errors.
//
//   test_index DATA_DIR SCRATCH_DIR [GEN3DS]
#include "lib3dsc/index.hpp"
#include "lib3dsc/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

// The NAMED_OBJECTs inside the first MDATA, by a whole core parse.
struct Spans {
    std::vector<lib3dsc_span> objects;
    uint32_t mdata_offset = 0, mdata_end = 0;
    bool in_mdata = false;
};

lib3dsc_action collect_objects(void *user, const lib3dsc_event *ev)
{
    Spans *s = static_cast<Spans *>(user);
    const lib3dsc_chunk *c = ev->chunk;
    if (ev->type != LIB3DSC_EV_BEGIN)
        return LIB3DSC_CONTINUE;
    if (c->depth == 1 && c->id == LIB3DSC_CHUNK_MDATA && c->info && s->mdata_end == 0) {
        s->mdata_offset = c->offset;
        s->mdata_end = c->offset + c->length;
    }
    if (c->depth == 2 && c->id == LIB3DSC_CHUNK_NAMED_OBJECT && c->info && c->offset > s->mdata_offset &&
        c->offset < s->mdata_end)
        s->objects.push_back(lib3dsc_span{c->id, c->offset, c->length});
    return LIB3DSC_CONTINUE;
}

bool same_mesh(const lib3dsc::Mesh &a, const lib3dsc::Mesh &b)
{
    if (a.faces.size() != b.faces.size())
        return false;
    for (size_t i = 0; i < a.faces.size(); ++i)
        if (a.faces[i].a != b.faces[i].a || a.faces[i].b != b.faces[i].b || a.faces[i].c != b.faces[i].c ||
            a.faces[i].flags != b.faces[i].flags)
            return false;
    return a.name == b.name && a.index == b.index && a.points == b.points && a.uvs == b.uvs &&
           a.smoothing == b.smoothing && a.face_material == b.face_material && a.has_smoothing == b.has_smoothing &&
           a.has_matrix == b.has_matrix && a.matrix == b.matrix && a.hidden == b.hidden;
}

// What every share holds whole: materials, nodes, the keyframer's size, the header values.
void check_shared_parts(const lib3dsc::Scene &got, const lib3dsc::Scene &whole, const std::string &what)
{
    t3::check(got.root == whole.root, what + ": root kind");
    t3::check_eq(got.version, whole.version, what + ": version");
    t3::check_eq(got.mesh_version, whole.mesh_version, what + ": mesh version");
    t3::check_eq(got.master_scale, whole.master_scale, what + ": master scale");
    t3::check_eq(got.materials.size(), whole.materials.size(), what + ": materials");
    for (size_t i = 0; i < std::min(got.materials.size(), whole.materials.size()); ++i) {
        const lib3dsc::Material &a = got.materials[i], &b = whole.materials[i];
        t3::check(a.name == b.name && a.defined == b.defined && a.diffuse == b.diffuse && a.maps.size() == b.maps.size() &&
                      a.shininess == b.shininess && a.transparency == b.transparency,
                  what + ": material " + std::to_string(i));
    }
    t3::check_eq(got.nodes.size(), whole.nodes.size(), what + ": nodes");
    for (size_t i = 0; i < std::min(got.nodes.size(), whole.nodes.size()); ++i)
        t3::check(got.nodes[i].name == whole.nodes[i].name && got.nodes[i].id == whole.nodes[i].id &&
                      got.nodes[i].parent == whole.nodes[i].parent && got.nodes[i].chunk_id == whole.nodes[i].chunk_id,
                  what + ": node " + std::to_string(i));
    t3::check_eq(got.keyframer.nodes.size(), whole.keyframer.nodes.size(), what + ": keyframer nodes");
    t3::check_eq(got.has_frames, whole.has_frames, what + ": KFSEG");
    t3::check_eq(got.frame_end, whole.frame_end, what + ": last frame");
}

// Bytes of the index's shared chunks.
uint64_t shared_bytes(const lib3dsc::FileIndex &index)
{
    uint64_t n = 0;
    for (const lib3dsc::SharedChunk &s : index.shared)
        n += s.length;
    return n;
}

void check_shares(const std::string &path, const lib3dsc::FileIndex &index, const lib3dsc::Scene &whole,
                  unsigned ranks)
{
    const std::string what = path + " with " + std::to_string(ranks) + " ranks";
    const lib3dsc::RankPlan plan = lib3dsc::assign_ranks(index, ranks);
    t3::check_eq(plan.object_rank.size(), index.objects.size(), what + ": a rank per object");
    std::vector<int> held(whole.meshes.size(), 0);
    std::vector<int> object_seen(index.objects.size(), 0);
    uint64_t largest_object = 0;
    for (const lib3dsc::IndexedObject &o : index.objects)
        largest_object = std::max(largest_object, o.size());
    for (unsigned r = 0; r < ranks; ++r) {
        const std::vector<uint32_t> mine = plan.objects_of(r);
        uint64_t own_bytes = 0, load = 0;
        for (uint32_t o : mine) {
            ++object_seen[o];
            own_bytes += index.objects[o].length;
            load += index.objects[o].size();
        }
        t3::check_eq(load, plan.load[r], what + ": load of rank " + std::to_string(r));
        lib3dsc::Scene share;
        lib3dsc::ReadStats stats;
        const lib3dsc::ReadResult res = lib3dsc::read_objects(path, index, mine, share, {}, &stats);
        t3::check(res.ok, what + ": rank " + std::to_string(r) + " reads its share: " + res.message);
        // no byte of another rank's objects: only its own ranges and the shared chunks
        t3::check(stats.bytes_read <= own_bytes + shared_bytes(index),
                  what + ": rank " + std::to_string(r) + " read " + std::to_string(stats.bytes_read) +
                      " bytes, its ranges hold " + std::to_string(own_bytes + shared_bytes(index)));
        t3::check_eq(stats.chunks, mine.size() + index.shared.size(), what + ": ranges parsed");
        check_shared_parts(share, whole, what + " rank " + std::to_string(r));
        for (const lib3dsc::Mesh &m : share.meshes) {
            if (!t3::check(m.index < whole.meshes.size(), what + ": mesh index in range"))
                continue;
            ++held[m.index];
            t3::check(same_mesh(m, whole.meshes[m.index]), what + ": mesh " + std::to_string(m.index) +
                                                                " as in the whole read");
        }
        for (const lib3dsc::Light &l : share.lights)
            t3::check(std::any_of(whole.lights.begin(), whole.lights.end(),
                                  [&](const lib3dsc::Light &w) { return w.name == l.name && w.position == l.position; }),
                      what + ": light " + l.name + " as in the whole read");
    }
    for (size_t m = 0; m < held.size(); ++m)
        t3::check_eq(held[m], 1, what + ": mesh " + std::to_string(m) + " held by exactly one rank");
    for (size_t o = 0; o < object_seen.size(); ++o)
        t3::check_eq(object_seen[o], 1, what + ": object " + std::to_string(o) + " on exactly one rank");
    // greedy by size: no rank is more than the largest object above another
    const auto [lo, hi] = std::minmax_element(plan.load.begin(), plan.load.end());
    t3::check(*hi - *lo <= largest_object, what + ": balanced within the largest object");
    for (uint32_t o = 0; o < index.objects.size(); ++o)
        for (uint32_t n : index.objects[o].nodes)
            t3::check_eq(plan.node_rank[n], int32_t(plan.object_rank[o]), what + ": node with its mesh");
    // the same plan however often it is computed (every rank computes its own)
    const lib3dsc::RankPlan again = lib3dsc::assign_ranks(index, ranks);
    t3::check(again.object_rank == plan.object_rank && again.node_rank == plan.node_rank, what + ": deterministic");
}

void check_file(const std::string &path, bool damaged)
{
    lib3dsc::Scene whole;
    const lib3dsc::ReadResult full = lib3dsc::read_path(path, whole);
    lib3dsc::FileIndex index;
    const lib3dsc::ReadResult indexed = lib3dsc::index_path(path, index);
    t3::check(index.bytes_read <= index.file_size, path + ": the index pass reads at most the file");
    if (damaged) {
        // payloads it never reads cannot fail it; what it reads fails as a read does, with a message
        t3::check(indexed.ok || !indexed.message.empty(), path + ": index error has a message");
        t3::check(indexed.ok || indexed.error.code < 0, path + ": index error has a code");
        return;
    }
    t3::check(full.ok, path + ": whole read: " + full.message);
    t3::check(indexed.ok, path + ": index pass: " + indexed.message);
    std::vector<uint8_t> bytes;
    {
        size_t len = 0;
        uint8_t *data = tk_read_file(path.c_str(), &len);
        bytes.assign(data, data + len);
        std::free(data);
    }
    Spans spans;
    lib3dsc_parser p;
    lib3dsc_init(&p, nullptr, collect_objects, &spans);
    lib3dsc_parse_buffer(&p, bytes.data(), bytes.size());
    t3::check_eq(index.file_size, bytes.size(), path + ": file size");
    if (t3::check_eq(index.objects.size(), spans.objects.size(), path + ": objects")) {
        for (size_t i = 0; i < spans.objects.size(); ++i) {
            t3::check_eq(index.objects[i].offset, spans.objects[i].offset, path + ": object offset");
            t3::check_eq(index.objects[i].length, spans.objects[i].length, path + ": object length");
        }
    }
    size_t meshes = 0;
    for (const lib3dsc::IndexedObject &o : index.objects) {
        if (o.kind != lib3dsc::ObjectKind::mesh)
            continue;
        ++meshes;
        if (!t3::check(o.mesh_index >= 0 && size_t(o.mesh_index) < whole.meshes.size(), path + ": mesh index"))
            continue;
        const lib3dsc::Mesh &m = whole.meshes[size_t(o.mesh_index)];
        t3::check(m.name == o.name, path + ": mesh name " + o.name);
        t3::check_eq(o.vertices, m.vertex_count(), path + ": vertices of " + o.name);
        t3::check_eq(o.faces, m.face_count(), path + ": faces of " + o.name);
        t3::check(o.matrix == m.matrix, path + ": mesh matrix of " + o.name);
    }
    t3::check_eq(meshes, whole.meshes.size(), path + ": meshes");
    t3::check_eq(index.nodes.size(), whole.nodes.size(), path + ": keyframer nodes");
    for (uint32_t o = 0; o < index.objects.size(); ++o)
        for (uint32_t n : index.objects[o].nodes)
            t3::check(index.nodes[n].name == index.objects[o].name &&
                          index.nodes[n].chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG,
                      path + ": node " + std::to_string(n) + " draws " + index.objects[o].name);
    // every object at once: the whole read's scene
    std::vector<uint32_t> all(index.objects.size());
    for (uint32_t i = 0; i < all.size(); ++i)
        all[i] = i;
    lib3dsc::Scene every;
    const lib3dsc::ReadResult res = lib3dsc::read_objects(path, index, all, every);
    t3::check(res.ok, path + ": every object: " + res.message);
    check_shared_parts(every, whole, path + " every object");
    t3::check_eq(every.meshes.size(), whole.meshes.size(), path + ": every object: meshes");
    for (size_t i = 0; i < std::min(every.meshes.size(), whole.meshes.size()); ++i)
        t3::check(same_mesh(every.meshes[i], whole.meshes[i]), path + ": every object: mesh " + std::to_string(i));
    t3::check_eq(every.lights.size(), whole.lights.size(), path + ": every object: lights");
    t3::check_eq(every.cameras.size(), whole.cameras.size(), path + ": every object: cameras");
    for (unsigned ranks : {1u, 2u, 3u})
        check_shares(path, index, whole, ranks);
}

// An index that does not fit the file, and arguments read_objects refuses.
void check_refusals(const std::string &path)
{
    lib3dsc::FileIndex index;
    lib3dsc::Scene scene;
    t3::check(lib3dsc::index_path(path, index).ok, path + ": indexed");
    if (!t3::check(!index.objects.empty(), path + ": has objects"))
        return;
    lib3dsc::ReadResult r = lib3dsc::read_objects(path, index, {uint32_t(index.objects.size())}, scene);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_ARG && r.message.find("not in the index") != std::string::npos,
              "object index past the index: " + r.message);
    r = lib3dsc::read_objects(path, index, {0, 0}, scene);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_ARG && r.message.find("given twice") != std::string::npos,
              "object given twice: " + r.message);
    lib3dsc::FileIndex beyond = index;
    beyond.objects[0].offset = uint32_t(index.file_size + 100);
    r = lib3dsc::read_objects(path, beyond, {0}, scene);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_BOUNDS && r.message.find("start offset") != std::string::npos,
              "object offset beyond the end: " + r.message);
    lib3dsc::FileIndex shifted = index;
    shifted.objects[0].offset += 2;  // not a chunk header
    lib3dsc::ReadOptions strict;
    strict.strict = true;
    r = lib3dsc::read_objects(path, shifted, {0}, scene, strict);
    t3::check(!r.ok && r.error.code < 0 && r.message.find("offset ") == 0, "object offset off its header: " + r.message);
    lib3dsc::FileIndex bad_parent = index;
    bad_parent.mdata.length = 3;
    r = lib3dsc::read_objects(path, bad_parent, {0}, scene);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_HEADER, "MDATA length under 6: " + r.message);
    lib3dsc::FileIndex short_parent = index;
    short_parent.mdata.length = index.objects[0].offset - index.mdata.offset + 10;
    r = lib3dsc::read_objects(path, short_parent, {0}, scene);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_BOUNDS, "object longer than its MDATA: " + r.message);
    lib3dsc::FileIndex wrong_root = index;
    wrong_root.root.id = LIB3DSC_CHUNK_MDATA;
    r = lib3dsc::read_objects(path, wrong_root, {0}, scene);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_NOT_3DS, "root id not a root: " + r.message);
    r = lib3dsc::read_objects("/nonexistent/x.3ds", index, {0}, scene);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_IO && r.message.find("cannot open") == 0, "missing file: " + r.message);
    lib3dsc::FileIndex none;
    r = lib3dsc::index_path("/nonexistent/x.3ds", none);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_IO, "index of a missing file: " + r.message);
    bool threw = false;
    try {
        lib3dsc::assign_ranks(index, 0);
    } catch (const std::invalid_argument &) {
        threw = true;
    }
    t3::check(threw, "assign_ranks refuses 0 ranks");
}

// A generated terrain: the index pass reads a small fraction of it.
void check_generated(const std::string &gen3ds, const std::string &scratch)
{
    fs::create_directories(scratch);
    const std::string out = scratch + "/gen3ds-12.3ds";
    const std::string cmd = "\"" + gen3ds + "\" --objects 12 --strips 32 \"" + out + "\" > \"" + out + ".json\"";
    if (!t3::check(std::system(cmd.c_str()) == 0, "gen3ds ran: " + cmd))
        return;
    lib3dsc::FileIndex index;
    const lib3dsc::ReadResult r = lib3dsc::index_path(out, index);
    t3::check(r.ok, "generated file indexed: " + r.message);
    t3::check_eq(index.objects.size(), 12u, "generated objects");
    const double fraction = double(index.bytes_read) / double(index.file_size);
    std::printf("gen3ds --objects 12 --strips 32: %llu bytes, the index pass read %llu (%.4f%%)\n",
                (unsigned long long)index.file_size, (unsigned long long)index.bytes_read, 100.0 * fraction);
    t3::check(fraction < 0.01, "the index pass reads under 1% of a generated file");
    lib3dsc::Scene whole;
    t3::check(lib3dsc::read_path(out, whole).ok, "generated file read whole");
    for (const lib3dsc::IndexedObject &o : index.objects)
        if (t3::check(o.mesh_index >= 0 && size_t(o.mesh_index) < whole.meshes.size(), "generated mesh"))
            t3::check(o.vertices == whole.meshes[size_t(o.mesh_index)].vertex_count() &&
                          o.faces == whole.meshes[size_t(o.mesh_index)].face_count(),
                      "generated counts of " + o.name);
    for (unsigned ranks : {2u, 3u}) {
        const lib3dsc::RankPlan plan = lib3dsc::assign_ranks(index, ranks);
        t3::check(plan.balance() < 1.2, "generated file: balance with " + std::to_string(ranks) + " ranks " +
                                            std::to_string(plan.balance()));
        check_shares(out, index, whole, ranks);
    }
}

bool is_model(const fs::path &p)
{
    std::string ext = p.extension().string();
    for (char &c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".3ds" || ext == ".prj";
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: test_index DATA_DIR SCRATCH_DIR [GEN3DS]\n");
        return EXIT_FAILURE;
    }
    const std::string data = argv[1];
    std::vector<std::string> files;
    for (const fs::directory_entry &e : fs::recursive_directory_iterator(data))
        if (e.is_regular_file() && is_model(e.path()))
            files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    t3::check(files.size() >= 40, "the data files are there");
    for (const std::string &f : files)
        check_file(f, f.find("/invalid/") != std::string::npos);
    check_refusals(data + "/secondreality/VISU/C/CITY.3DS");
    if (argc > 3)
        check_generated(argv[3], argv[2]);
    return tk_finish("test_index");
}
