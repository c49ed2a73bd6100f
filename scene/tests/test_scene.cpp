// SPDX-License-Identifier: BSD-3-Clause
// The scene layer against the reference counts of every data file, the three
// input paths against each other, and smoothing-group normals on built cubes.
// Placement: as stored (Scene::meshes holds the file's vertices; the
// keyframer's placement is test_scene_placement.cpp's).
#include <lib3dsc/scene.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "test_support.hpp"

namespace {

struct Totals {
    long meshes = 0, vertices = 0, faces = 0, texcoords = 0;
    double bbox[6] = {FLT_MAX, FLT_MAX, FLT_MAX, -FLT_MAX, -FLT_MAX, -FLT_MAX};
    uint64_t checksum = 1469598103934665603ull;  // FNV-1a over every decoded value

    void add(const lib3dsc::Mesh &m)
    {
        ++meshes;
        vertices += long(m.vertex_count());
        faces += long(m.face_count());
        texcoords += long(m.uvs.size() / 2);
        for (size_t i = 0; i < m.points.size(); ++i) {
            bbox[i % 3] = std::min(bbox[i % 3], double(m.points[i]));
            bbox[3 + i % 3] = std::max(bbox[3 + i % 3], double(m.points[i]));
        }
        mix(m.points.data(), m.points.size() * 4);
        mix(m.uvs.data(), m.uvs.size() * 4);
        mix(m.faces.data(), m.faces.size() * 8);
        mix(m.smoothing.data(), m.smoothing.size() * 4);
        mix(m.face_material.data(), m.face_material.size() * 4);
    }
    void mix(const void *p, size_t n)
    {
        const uint8_t *b = static_cast<const uint8_t *>(p);
        for (size_t i = 0; i < n; ++i)
            checksum = (checksum ^ b[i]) * 1099511628211ull;
    }
};

void check_reference(const std::string &data)
{
    auto rows = t3::read_expected(data);
    t3::check(rows.size() >= 40, "expected.jsonl has the reference rows");
    for (const t3::Expected &e : rows) {
        const std::string name = e.file(), path = data + "/" + name;
        Totals by_path, by_stream, by_buffer;
        lib3dsc::Scene scene;
        lib3dsc::ReadOptions opt;
        opt.on_mesh = [&](lib3dsc::Mesh &m) { by_path.add(m); };
        uint64_t last_done = 0, last_total = 0;
        opt.on_progress = [&](uint64_t done, uint64_t total) { last_done = done; last_total = total; };
        lib3dsc::ReadResult r = lib3dsc::read_path(path, scene, opt);
        t3::check(r.ok, name + " reads: " + r.message);
        t3::check_eq(by_path.meshes, e.num("meshes"), name + " meshes");
        t3::check_eq(long(scene.mesh_count), e.num("meshes"), name + " mesh_count");
        t3::check_eq(by_path.vertices, e.num("vertices"), name + " vertices");
        t3::check_eq(by_path.faces, e.num("faces"), name + " faces");
        t3::check_eq(by_path.texcoords, e.num("texcoords"), name + " texcoords");
        long defined = long(std::count_if(scene.materials.begin(), scene.materials.end(),
                                          [](const lib3dsc::Material &m) { return m.defined; }));
        t3::check_eq(defined, e.num("materials"), name + " materials");
        t3::check_eq(long(scene.cameras.size()), e.num("cameras"), name + " cameras");
        t3::check_eq(long(scene.lights.size()), e.num("lights"), name + " lights");
        t3::check_eq(long(std::count_if(scene.lights.begin(), scene.lights.end(),
                                        [](const lib3dsc::Light &l) { return l.spot; })),
                     e.num("spotlights"), name + " spotlights");
        t3::check_eq(long(scene.nodes.size()), e.num("kf_nodes"), name + " kf nodes");
        if (e.is_null("frames")) {
            t3::check(!scene.has_frames, name + " has no KFSEG");
        } else {
            auto fr = e.list("frames");
            t3::check(scene.has_frames && fr.size() == 2 && scene.frame_start == fr[0] &&
                          scene.frame_end == fr[1], name + " frames");
        }
        auto bb = e.list("bbox");
        for (size_t i = 0; i < bb.size() && i < 6; ++i)
            t3::check_near(by_path.bbox[i], bb[i], 1e-5 * std::max(1.0, std::fabs(bb[i])),
                           name + " bbox[" + std::to_string(i) + "]");
        t3::check(last_total > 0 && last_done == last_total, name + " progress reaches the end");

        // The same file through a stream and a buffer gives the same data.
        std::ifstream in(path, std::ios::binary);
        std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::istringstream sin(std::string(bytes.begin(), bytes.end()));
        opt.on_mesh = [&](lib3dsc::Mesh &m) { by_stream.add(m); };
        t3::check(lib3dsc::read_stream(sin, scene, opt).ok, name + " reads from a stream");
        opt.on_mesh = [&](lib3dsc::Mesh &m) { by_buffer.add(m); };
        t3::check(lib3dsc::read_buffer(bytes.data(), bytes.size(), scene, opt).ok, name + " reads from memory");
        t3::check(by_stream.checksum == by_path.checksum && by_buffer.checksum == by_path.checksum,
                  name + " path, stream and buffer agree");
    }
}

// Without on_mesh the meshes stay in the scene; a material table as stored.
void check_materials(const std::string &data)
{
    lib3dsc::Scene s;
    auto r = lib3dsc::read_path(data + "/assimp/models/3DS/cube_with_diffuse_texture.3DS", s);
    t3::check(r.ok, "cube_with_diffuse_texture reads");
    if (!t3::check_eq(s.materials.size(), 1u, "one material") || !t3::check_eq(s.meshes.size(), 1u, "one mesh"))
        return;
    const lib3dsc::Material &m = s.materials[0];
    t3::check_eq(m.name, std::string("01 - Default"), "material name");
    t3::check_near(m.ambient[0], 150 / 255.0, 1e-6, "ambient");
    t3::check_near(m.diffuse[2], 150 / 255.0, 1e-6, "diffuse");
    t3::check_near(m.specular[1], 229 / 255.0, 1e-6, "specular");
    t3::check_near(m.shininess, 0.10, 1e-6, "shininess 10%");
    t3::check_near(m.transparency, 0.0, 0.0, "transparency");
    t3::check_eq(m.shading, 3, "shading");
    const lib3dsc::MapInfo *tex = m.find_map(0xA200);
    if (t3::check(tex != nullptr, "texture map")) {
        t3::check_eq(tex->file_name, std::string("TEST.PNG"), "texture file");
        t3::check_eq(tex->kind, std::string("texture1"), "texture kind");
        t3::check_near(tex->amount, 1.0, 0.0, "texture amount");
        t3::check_near(tex->u_scale, 1.0, 0.0, "default U scale");
    }
    const lib3dsc::Mesh &mesh = s.meshes[0];
    t3::check_eq(mesh.name, std::string("Quader01"), "mesh name");
    t3::check(mesh.has_matrix && mesh.has_smoothing, "matrix and smoothing present");
    t3::check_eq(mesh.smoothing[0], 2u, "face 0 smoothing mask");
    t3::check_eq(mesh.smoothing[11], 0x40u, "face 11 smoothing mask");
    t3::check_eq(mesh.faces[0].c, 3, "face 0 corner c");
    t3::check_eq(mesh.faces[0].flags, 6, "face 0 flags");
    t3::check(std::all_of(mesh.face_material.begin(), mesh.face_material.end(), [](int32_t i) { return i == 0; }),
              "every face has material 0");

    // A UV transform file: scale and offset as stored.
    lib3dsc::Scene u;
    lib3dsc::read_path(data + "/assimp/history/UVTransformTest/UVTransform_OffsetU0.56V0.5_ScaleU10V2_Rotate45.3DS", u);
    const lib3dsc::MapInfo *map = u.materials.empty() ? nullptr : u.materials[0].find_map(0xA200);
    if (t3::check(map != nullptr, "UV transform map")) {
        t3::check_near(map->u_scale, 10.0, 1e-5, "U scale (0xA354)");
        t3::check_near(map->v_scale, 2.0, 1e-5, "V scale (0xA356)");
        t3::check_near(map->u_offset, 0.56, 1e-5, "U offset");
        t3::check_near(map->v_offset, -0.5, 1e-5, "V offset as stored");
        t3::check_near(std::fabs(map->rotation), 45.0, 1e-4, "rotation");
    }
}

void check_hierarchy(const std::string &data)
{
    lib3dsc::Scene s;
    t3::check(lib3dsc::read_path(data + "/assimp/models/3DS/CameraRollAnimWithChildObject.3ds", s).ok,
              "child-object file reads");
    int children = 0;
    for (const lib3dsc::Node &n : s.nodes)
        if (n.parent >= 0) {
            ++children;
            bool parent_exists = std::any_of(s.nodes.begin(), s.nodes.end(),
                                             [&](const lib3dsc::Node &p) { return p.id == n.parent; });
            t3::check(parent_exists, "node " + n.name + " has its parent in the file");
        }
    t3::check(children >= 1, "a node has a parent");
}

void check_errors(const std::string &data)
{
    lib3dsc::Scene s;
    auto r = lib3dsc::read_path(data + "/invalid/assimp-history/pyramob@a8a1ca98.3DS", s);
    t3::check(!r.ok && r.message.rfind("offset ", 0) == 0 && r.message.find("4D4D") != std::string::npos,
              "damaged file fails with offset and path: " + r.message);
    r = lib3dsc::read_path(data + "/no/such/file.3ds", s);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_IO && r.message.find("cannot open") != std::string::npos,
              "missing file: " + r.message);
    r = lib3dsc::read_path(data + "/invalid/not-3ds/countries.prj", s);
    t3::check(!r.ok && r.error.code == LIB3DSC_E_NOT_3DS, "not a 3DS file: " + r.message);
    const uint8_t good[6] = {0x4D, 0x4D, 6, 0, 0, 0}, short_len[6] = {0x4D, 0x4D, 5, 0, 0, 0};
    t3::check(lib3dsc::can_read(good, 6) && !lib3dsc::can_read(short_len, 6) && !lib3dsc::can_read(good, 5),
              "can_read checks the root id and length");
    // An exception from a callback reaches the caller.
    lib3dsc::ReadOptions opt;
    opt.on_mesh = [](lib3dsc::Mesh &) { throw std::runtime_error("from on_mesh"); };
    bool thrown = false;
    try {
        lib3dsc::read_path(data + "/assimp/models/3DS/test1.3ds", s, opt);
    } catch (const std::runtime_error &) {
        thrown = true;
    }
    t3::check(thrown, "callback exceptions propagate");
}

lib3dsc::Mesh read_cube(const uint32_t masks[6])
{
    std::vector<uint8_t> bytes = t3::cube_3ds(masks);
    lib3dsc::Scene s;
    auto r = lib3dsc::read_buffer(bytes.data(), bytes.size(), s);
    t3::check(r.ok && s.meshes.size() == 1, "built cube reads: " + r.message);
    return s.meshes.empty() ? lib3dsc::Mesh() : s.meshes[0];
}

// Every corner's normal: unit, and (when axis) the face's axis.
void check_cube_normals(const lib3dsc::Mesh &m, const lib3dsc::SmoothNormals &n, bool axis, const std::string &what)
{
    bool unit = true, aligned = true;
    for (size_t i = 0; i < n.corners.size(); ++i) {
        const float *v = &n.normals[3 * n.corners[i]];
        double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
        unit = unit && std::fabs(len - 1.0) < 1e-6;
        int ones = 0;
        for (int k = 0; k < 3; ++k)
            ones += std::fabs(std::fabs(v[k]) - 1.0f) < 1e-6f;
        aligned = aligned && ones == 1;
        t3::check(n.point_source[n.corners[i]] == (&m.faces[i / 3].a)[i % 3], what + " corner copies its vertex");
    }
    t3::check(unit, what + ": unit normals");
    if (axis)
        t3::check(aligned, what + ": axis-aligned normals");
}

void check_smoothing()
{
    const uint32_t six[6] = {1, 2, 4, 8, 16, 32}, none[6] = {0, 0, 0, 0, 0, 0};
    const uint32_t all[6] = {1, 1, 1, 1, 1, 1}, chain[6] = {1, 8, 3, 16, 32, 2};
    lib3dsc::SmoothNormals n;

    lib3dsc::Mesh m = read_cube(six);
    t3::check_eq(m.face_material[0], 0, "face 0 is Red");
    t3::check_eq(m.face_material[2], -1, "face 2 has no material");
    lib3dsc::smooth_normals(m, n);
    t3::check_eq(n.point_source.size(), 24u, "six groups: 24 points");
    check_cube_normals(m, n, true, "six groups");
    for (size_t v = 0; v < 8; ++v)
        t3::check_eq(n.point_source[v], v, "first points are the file's vertices");

    m = read_cube(none);
    lib3dsc::smooth_normals(m, n);
    t3::check_eq(n.point_source.size(), 36u, "group 0: one point per corner");
    check_cube_normals(m, n, true, "group 0");

    m = read_cube(all);
    lib3dsc::smooth_normals(m, n);
    t3::check_eq(n.point_source.size(), 8u, "one group: no split");
    const float *c = &n.normals[3 * 6];  // vertex (1,1,1): along the diagonal
    t3::check(c[0] > 0.3f && c[1] > 0.3f && c[2] > 0.3f, "smooth corner points outward");
    check_cube_normals(m, n, false, "one group");

    // -z (1) and -x (2) share no bit, but both share one with -y (3): at
    // vertex 0, where all three meet, they form one group; at vertex 3,
    // where -y is absent, they stay apart.
    m = read_cube(chain);
    lib3dsc::smooth_normals(m, n);
    const uint32_t v0_mz = n.corners[0], v0_my = n.corners[3 * 4 + 0], v0_mx = n.corners[3 * 10 + 1];
    t3::check(v0_mz == v0_my && v0_my == v0_mx, "vertex 0: one group through -y");
    const float *g = &n.normals[3 * v0_mz];
    t3::check(g[0] < 0 && g[1] < 0 && g[2] < 0, "vertex 0 normal points away from the cube");
    const uint32_t v3_mz = n.corners[3 * 1 + 1], v3_mx = n.corners[3 * 10 + 0];
    t3::check(n.point_source[v3_mz] == 3 && n.point_source[v3_mx] == 3 && v3_mz != v3_mx,
              "vertex 3: -z and -x apart");
}

// scene.hpp's smoothing rule stated directly, as an oracle for every mesh of
// every data file: at a vertex, corners whose masks share a bit (through any
// chain of corners) are one group, a mask-0 corner is one alone; the group of
// the vertex's first corner (face order) keeps the vertex, each other group
// is a new point, in vertex order and then first-corner order; a group's
// normal is the normalised sum of its faces' cross products.  One
// SmoothNormals serves every mesh, as the readers use it.
void check_normals_oracle(const std::string &data)
{
    lib3dsc::SmoothNormals n;
    size_t meshes = 0, points = 0, split = 0, normals = 0;
    for (const t3::Expected &e : t3::read_expected(data)) {
        lib3dsc::Scene scene;
        if (!lib3dsc::read_path(data + "/" + e.file(), scene).ok)
            continue;
        for (const lib3dsc::Mesh &m : scene.meshes) {
            const size_t nv = m.vertex_count(), nf = m.face_count();
            std::vector<std::vector<uint32_t>> at(nv);  // per vertex, its corners in face order
            for (size_t f = 0; f < nf; ++f) {
                const uint32_t c[3] = {m.faces[f].a, m.faces[f].b, m.faces[f].c};
                for (uint32_t i = 0; i < 3; ++i)
                    at[c[i]].push_back(uint32_t(3 * f + i));
            }
            std::vector<uint32_t> source(nv), corners(3 * nf);
            for (size_t v = 0; v < nv; ++v)
                source[v] = uint32_t(v);
            std::vector<double> sums(3 * nv, 0.0);
            auto mask = [&](uint32_t corner) { return m.smoothing[corner / 3]; };
            for (size_t v = 0; v < nv; ++v) {
                const std::vector<uint32_t> &list = at[v];
                std::vector<size_t> group(list.size());
                for (size_t i = 0; i < list.size(); ++i)
                    group[i] = i;
                // label propagation until no shared bit joins two labels
                for (bool changed = true; changed;) {
                    changed = false;
                    for (size_t i = 0; i < list.size(); ++i)
                        for (size_t j = 0; j < list.size(); ++j)
                            if ((mask(list[i]) & mask(list[j])) && group[j] < group[i]) {
                                group[i] = group[j];
                                changed = true;
                            }
                }
                std::vector<size_t> point_of(list.size(), SIZE_MAX);
                for (size_t i = 0; i < list.size(); ++i) {
                    size_t &pt = point_of[group[i]];
                    if (pt == SIZE_MAX) {
                        pt = i == 0 ? v : source.size();
                        if (i != 0) {
                            source.push_back(uint32_t(v));
                            sums.insert(sums.end(), 3, 0.0);
                        }
                    }
                    corners[list[i]] = uint32_t(pt);
                    const lib3dsc::Face &fc = m.faces[list[i] / 3];
                    const float *a = &m.points[3 * fc.a], *b = &m.points[3 * fc.b], *c = &m.points[3 * fc.c];
                    // float cross products, as a float reader must form them (a
                    // tiny face's differ from double's); the sums in double
                    const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
                    const float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
                    sums[3 * pt + 0] += double(e1[1] * e2[2] - e1[2] * e2[1]);
                    sums[3 * pt + 1] += double(e1[2] * e2[0] - e1[0] * e2[2]);
                    sums[3 * pt + 2] += double(e1[0] * e2[1] - e1[1] * e2[0]);
                }
            }
            lib3dsc::smooth_normals(m, n);
            const std::string what = e.file() + " " + m.name;
            t3::check(n.point_source == source, what + ": points as the rule splits them");
            t3::check(n.corners == corners, what + ": corners as the rule groups them");
            t3::check_eq(n.normals.size(), 3 * source.size(), what + ": a normal per point");
            bool near = n.normals.size() == sums.size();
            for (size_t p = 0; near && p < source.size(); ++p) {
                const double *s = &sums[3 * p];
                const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
                if (len < 1e-12)
                    continue;  // unused or degenerate: the sum's direction means nothing
                for (int i = 0; i < 3; ++i)
                    near = near && std::fabs(double(n.normals[3 * p + size_t(i)]) - s[i] / len) < 1e-4;
                ++normals;
            }
            t3::check(near, what + ": normals within 1e-4 of the rule's");
            ++meshes;
            points += nv;
            split += source.size() - nv;
        }
    }
    t3::check(meshes > 250 && split > 10000, "the oracle saw many meshes and split points: " +
                                                std::to_string(meshes) + ", " + std::to_string(split));
    std::printf("normals oracle: %zu meshes, %zu vertices, %zu split points, %zu normals compared\n", meshes,
                points, split, normals);
}

// The exporter dialect (lists beside the face array, data/dialects/, made by
// tests/make_dialects.py): the same meshes as the original file, smoothing
// masks, face materials and smooth normals included, with one warning per
// moved list; strict mode refuses the file.
void check_dialects(const std::string &data)
{
    struct Pair {
        const char *original, *dialect;
        size_t moved;
    };
    const Pair pairs[] = {
        {"misc-github/PlayeRom_OpenGLFramework-3dsLoader/shield.3DS", "dialects/shield-smoothing-beside.3DS", 1},
        {"irrlicht/media/room.3ds", "dialects/room-lists-beside.3ds", 8},
    };
    for (const Pair &p : pairs) {
        const std::string name = p.dialect;
        lib3dsc::Scene want, got;
        t3::check(lib3dsc::read_path(data + "/" + p.original, want).ok, name + ": original reads");
        lib3dsc::ReadResult r = lib3dsc::read_path(data + "/" + p.dialect, got);
        t3::check(r.ok, name + " reads: " + r.message);
        t3::check_eq(got.warning_count, p.moved, name + ": one warning per moved list");
        t3::check(std::all_of(got.warnings.begin(), got.warnings.end(),
                              [](const std::string &w) { return w.find("exporter dialect") != std::string::npos; }),
                  name + ": the warnings name the dialect");
        if (!t3::check_eq(got.meshes.size(), want.meshes.size(), name + ": meshes"))
            continue;
        Totals a, b;
        size_t smooth_faces = 0;
        lib3dsc::SmoothNormals na, nb;
        for (size_t i = 0; i < want.meshes.size(); ++i) {
            const lib3dsc::Mesh &w = want.meshes[i], &g = got.meshes[i];
            a.add(w);
            b.add(g);
            t3::check(g.has_smoothing == w.has_smoothing, name + ": has_smoothing of " + w.name);
            t3::check(g.smoothing == w.smoothing, name + ": smoothing masks of " + w.name);
            t3::check(g.face_material == w.face_material, name + ": face materials of " + w.name);
            smooth_faces += size_t(std::count_if(w.smoothing.begin(), w.smoothing.end(), [](uint32_t m) { return m != 0; }));
            lib3dsc::smooth_normals(w, na);
            lib3dsc::smooth_normals(g, nb);
            t3::check(na.normals == nb.normals && na.point_source == nb.point_source,
                      name + ": smooth normals of " + w.name);
        }
        t3::check(smooth_faces > 0, name + ": the original has smoothed faces");
        t3::check_eq(b.checksum, a.checksum, name + ": every decoded value as the original's");
        lib3dsc::Scene strict;
        lib3dsc::ReadOptions opt;
        opt.strict = true;
        r = lib3dsc::read_path(data + "/" + p.dialect, strict, opt);
        t3::check(!r.ok && r.error.code == LIB3DSC_E_PARENT, name + ": strict mode refuses it");
    }
}

}  // namespace

// The two shared rules of scene.hpp: the map U/V transform and lens <-> FOV.
void check_rules()
{
    lib3dsc::MapInfo map;
    map.u_scale = 2, map.v_scale = 3, map.u_offset = 0.25f, map.v_offset = -0.5f, map.rotation = 90;
    const std::array<double, 6> m = lib3dsc::map_uv_transform(map);
    // (1, 0) scaled to (2, 0), turned a quarter counter-clockwise to (0, 2), offset to (0.25, 1.5)
    t3::check_near(m[0] * 1 + m[1] * 0 + m[2], 0.25, 1e-12, "map transform: u of (1, 0)");
    t3::check_near(m[3] * 1 + m[4] * 0 + m[5], 1.5, 1e-12, "map transform: v of (1, 0)");
    // (0, 1) scaled to (0, 3), turned to (-3, 0), offset to (-2.75, -0.5)
    t3::check_near(m[0] * 0 + m[1] * 1 + m[2], -2.75, 1e-12, "map transform: u of (0, 1)");
    t3::check_near(m[3] * 0 + m[4] * 1 + m[5], -0.5, 1e-12, "map transform: v of (0, 1)");
    const std::array<double, 6> id = lib3dsc::map_uv_transform(lib3dsc::MapInfo{});
    t3::check(id == std::array<double, 6>{{1, 0, 0, 0, 1, 0}}, "default map: identity");
    t3::check_near(lib3dsc::camera_fov_of_lens(50), 48.0, 1e-12, "50 mm is 48 degrees");
    t3::check_near(lib3dsc::camera_lens_of_fov(45), 53.333333333333336, 1e-12, "45 degrees is 53.33 mm");
    t3::check(std::isnan(lib3dsc::camera_fov_of_lens(0)), "lens 0: NaN");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: test_scene DATA_DIR\n");
        return 2;
    }
    std::string data = argv[1];
    check_reference(data);
    check_materials(data);
    check_hierarchy(data);
    check_errors(data);
    check_smoothing();
    check_dialects(data);
    check_normals_oracle(data);
    check_rules();
    return tk_finish("test_scene");
}
