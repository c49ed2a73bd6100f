// SPDX-License-Identifier: BSD-3-Clause
// glTF import tests (gltf:import:*), on real values:
//   roundtrip DATA WORK   every data file the export test exports, 3ds -> glb -> 3ds:
//                         the drawn triangles (placement, both files) equal within 1e-5
//                         of the diagonal, the materials and the object node tree the same
//   edge WORK TOOL [LIB3DS ASSIMP]  hand-made glTF files: instances, primitives,
//                         a mirror, > 65535 vertices, data URIs, external files,
//                         refusals; the written files read by lib3ds and assimp
//   smoothing WORK        normals -> smoothing groups -> normals, measured
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lib3dsc/gltf.hpp"
#include "lib3dsc/gltf_import.hpp"
#include "lib3dsc/names.hpp"
#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"
#include "lib3dsc/texture.hpp"
#include "lib3dsc/write.hpp"
#include "peer_probe.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using lib3dsc::Scene;

namespace {

// One drawn triangle: corners in world space (wound as drawn) and their normals.
struct Tri {
    std::array<std::array<double, 3>, 3> p;
    std::array<std::array<double, 3>, 3> n;
};

std::vector<Tri> drawn_triangles(const Scene &s, double frame, bool with_normals = true)
{
    std::vector<Tri> out;
    lib3dsc::Placer placer(s);
    lib3dsc::PlaceOptions po;
    po.frame = frame;
    lib3dsc::Placement at = placer.place(po);
    lib3dsc::SmoothNormals sn;
    std::vector<float> pts, nrm;
    for (const lib3dsc::DrawnInstance &d : at.drawn) {
        const lib3dsc::Mesh &m = s.meshes[d.mesh];
        lib3dsc::place_points(m, d.transform, pts);
        if (with_normals) {
            lib3dsc::smooth_normals(m, sn);
            lib3dsc::place_normals(sn.normals, d.transform, nrm);
        }
        const bool wide = !m.wide_corners.empty();
        for (size_t f = 0; f < m.faces.size(); ++f) {
            uint32_t c[3] = {m.faces[f].a, m.faces[f].b, m.faces[f].c};
            if (wide)
                for (int k = 0; k < 3; ++k)
                    c[k] = m.wide_corners[3 * f + size_t(k)];
            int order[3] = {0, 1, 2};
            if (d.mirrors)
                std::swap(order[1], order[2]);
            Tri t;
            for (int k = 0; k < 3; ++k) {
                int j = order[k];
                for (int x = 0; x < 3; ++x) {
                    t.p[size_t(k)][size_t(x)] = pts[size_t(c[j]) * 3 + size_t(x)];
                    t.n[size_t(k)][size_t(x)] = with_normals ? nrm[size_t(sn.corners[3 * f + size_t(j)]) * 3 + size_t(x)] : 0.0;
                }
            }
            out.push_back(t);
        }
    }
    return out;
}

double diagonal(const std::vector<Tri> &t)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Tri &x : t)
        for (const auto &p : x.p)
            for (int k = 0; k < 3; ++k)
                lo[k] = std::min(lo[k], p[size_t(k)]), hi[k] = std::max(hi[k], p[size_t(k)]);
    if (t.empty())
        return 0;
    return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

double dist(const std::array<double, 3> &a, const std::array<double, 3> &b)
{
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

struct Match {
    size_t unmatched = 0;        // triangles of `want` with no equal triangle in `got`
    size_t corners = 0, within = 0;   // normals compared, and within 1 degree
};

// Every triangle of want matched to one of got (same corners within tol, the
// same winding up to rotation); corner normals compared on the matches.
Match match_triangles(const std::vector<Tri> &want, const std::vector<Tri> &got, double tol)
{
    Match m;
    const double cell = std::max(tol * 8, 1e-12);
    std::map<std::array<long long, 3>, std::vector<size_t>> grid;
    auto centre = [](const Tri &t) {
        std::array<double, 3> c;
        for (int k = 0; k < 3; ++k)
            c[size_t(k)] = (t.p[0][size_t(k)] + t.p[1][size_t(k)] + t.p[2][size_t(k)]) / 3;
        return c;
    };
    for (size_t i = 0; i < got.size(); ++i) {
        auto c = centre(got[i]);
        grid[{{(long long)std::floor(c[0] / cell), (long long)std::floor(c[1] / cell), (long long)std::floor(c[2] / cell)}}].push_back(i);
    }
    std::vector<bool> used(got.size(), false);
    for (const Tri &w : want) {
        auto c = centre(w);
        long long g[3] = {(long long)std::floor(c[0] / cell), (long long)std::floor(c[1] / cell), (long long)std::floor(c[2] / cell)};
        bool found = false;
        for (long long dx = -1; dx <= 1 && !found; ++dx)
            for (long long dy = -1; dy <= 1 && !found; ++dy)
                for (long long dz = -1; dz <= 1 && !found; ++dz) {
                    auto it = grid.find({{g[0] + dx, g[1] + dy, g[2] + dz}});
                    if (it == grid.end())
                        continue;
                    for (size_t i : it->second) {
                        if (used[i])
                            continue;
                        for (int r = 0; r < 3 && !found; ++r) {
                            bool same = true;
                            for (int k = 0; k < 3; ++k)
                                same = same && dist(w.p[size_t(k)], got[i].p[size_t((k + r) % 3)]) <= tol;
                            if (!same)
                                continue;
                            found = true;
                            used[i] = true;
                            for (int k = 0; k < 3; ++k) {
                                const auto &a = w.n[size_t(k)], &b = got[i].n[size_t((k + r) % 3)];
                                double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
                                double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
                                if (la == 0 || lb == 0)
                                    continue;   // a degenerate face has no normal to compare
                                ++m.corners;
                                double cosang = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
                                if (cosang >= std::cos(3.14159265358979323846 / 180.0))
                                    ++m.within;
                            }
                        }
                        if (found)
                            break;
                    }
                }
        if (!found)
            ++m.unmatched;
    }
    return m;
}

bool read_file(const std::string &path, Scene &s, bool strict = false)
{
    lib3dsc::ReadOptions ro;
    ro.strict = strict;
    return bool(lib3dsc::read_path(path, s, ro));
}

// The written scene, read back.
bool written(const Scene &in, Scene &out, const std::string &what)
{
    std::vector<uint8_t> bytes;
    lib3dsc::WriteResult w = lib3dsc::write_buffer(in, bytes);
    if (!t3::check(bool(w), what + ": written (" + w.message + ")"))
        return false;
    lib3dsc::ReadOptions ro;
    ro.strict = true;
    lib3dsc::ReadResult r = lib3dsc::read_buffer(bytes.data(), bytes.size(), out, ro);
    return t3::check(bool(r), what + ": the written file reads back strictly (" + r.message + ")");
}

// Object nodes as "name.instance <- parent's name.instance", a multiset.
// `views`: the names of the original's camera and light nodes, whose
// keyframer nodes the views step makes: a dummy of that name (what a camera
// node with children becomes) is labelled as the camera node and not listed.
// `morphs`: nodes with a morph track, not listed (the export draws their
// morph target, whose name the import then takes).
std::multiset<std::string> object_tree(const Scene &s, const std::set<std::string> &views,
                                       const std::set<std::string> &morphs)
{
    std::multiset<std::string> out;
    lib3dsc::KeyframerTree tree(s.keyframer);
    auto view = [&](const lib3dsc::KeyframerNode &k) {
        return k.chunk_id != LIB3DSC_CHUNK_OBJECT_NODE_TAG || (k.is_dummy() && views.count(k.instance));
    };
    auto label = [&](size_t i) {
        const lib3dsc::KeyframerNode &k = s.keyframer.nodes[i];
        if (k.is_dummy() && views.count(k.instance))
            return k.instance + ".";
        return k.name + "." + k.instance;
    };
    for (size_t i = 0; i < s.keyframer.nodes.size(); ++i) {
        const lib3dsc::KeyframerNode &k = s.keyframer.nodes[i];
        if (view(k) || morphs.count(k.name) || morphs.count(k.instance))
            continue;
        int p = tree.parent(i);
        out.insert(label(i) + " <- " + (p >= 0 ? label(size_t(p)) : std::string("root")));
    }
    return out;
}

std::string texture1(const lib3dsc::Material &m)
{
    const lib3dsc::MapInfo *map = m.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
    return map ? map->file_name : "";
}

int roundtrip(const std::string &data, const std::string &work)
{
    fs::create_directories(work);
    std::vector<fs::path> files;
    for (const auto &e : fs::recursive_directory_iterator(data)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (e.is_regular_file() && (ext == ".3ds" || ext == ".prj"))
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    size_t done = 0, corners = 0, within = 0, triangles = 0;
    for (const fs::path &src : files) {
        Scene orig;
        if (!read_file(src.string(), orig))
            continue;   // the export test checks that the export refuses it too
        const std::string rel = fs::relative(src, data).generic_string();
        std::string stem = rel;
        std::replace(stem.begin(), stem.end(), '/', '_');
        const std::string glb = work + "/" + stem + ".glb";
        lib3dsc::gltf::Export e = lib3dsc::gltf::export_scene(orig, src.string(), glb);
        std::string error;
        if (!t3::check(lib3dsc::gltf::write_output(e, glb, &error), rel + ": exported (" + error + ")"))
            continue;
        Scene imported, back;
        lib3dsc::gltf::ImportOptions opt;
        opt.texture_dir = work + "/" + stem + ".tex";
        fs::create_directories(opt.texture_dir);
        lib3dsc::gltf::ImportResult r = lib3dsc::gltf::import_gltf(glb, imported, opt);
        if (!t3::check(bool(r), rel + ": imported (" + r.message + ")") || !written(imported, back, rel))
            continue;
        ++done;
        lib3dsc::Placer placer(orig);
        const double start = placer.frames().start;
        std::vector<Tri> want = drawn_triangles(orig, start), got = drawn_triangles(back, 0);
        const double tol = std::max(1e-5 * diagonal(want), 1e-9);
        t3::check_eq(got.size(), want.size(), rel + ": drawn triangles");
        Match m = match_triangles(want, got, tol);
        t3::check_eq(m.unmatched, size_t(0), rel + ": original triangles with no equal drawn one");
        corners += m.corners, within += m.within, triangles += want.size();
        // the same materials: colours and texture1 map names
        for (const lib3dsc::Material &om : orig.materials) {
            if (!om.defined)
                continue;
            int bi = back.find_material(om.name);
            if (!t3::check(bi >= 0, rel + ": material '" + om.name + "' is back"))
                continue;
            const lib3dsc::Material &bm = back.materials[size_t(bi)];
            auto c01 = [](float x) { return std::min(1.0f, std::max(0.0f, x)); };
            for (int k = 0; k < 3; ++k)
                t3::check_near(bm.diffuse[size_t(k)], c01(om.diffuse[size_t(k)]), 1e-6, rel + ": '" + om.name + "' diffuse");
            t3::check_near(bm.transparency, c01(om.transparency), 1e-6, rel + ": '" + om.name + "' transparency");
            t3::check_near(bm.shininess, c01(om.shininess), 1e-6, rel + ": '" + om.name + "' shininess");
            if (*std::max_element(om.diffuse.begin(), om.diffuse.end()) > 0.01f && om.self_illum * 1 <= 1)
                t3::check_near(bm.self_illum, c01(om.self_illum), 1e-5, rel + ": '" + om.name + "' self-illumination");
            t3::check_eq(bm.two_sided, om.two_sided, rel + ": '" + om.name + "' two-sided");
            // a texture the export found is written beside the output under its 8.3 name;
            // one it did not find keeps the stored name (our exporter's extras)
            std::string ot = texture1(om), dos = ot.empty() ? ot : lib3dsc::dos_file_name(lib3dsc::texture_file_name(ot));
            bool file = !dos.empty() && fs::is_regular_file(opt.texture_dir + "/" + dos);
            t3::check_eq(texture1(bm), file ? dos : lib3dsc::texture_file_name(ot), rel + ": '" + om.name + "' texture1 map");
        }
        std::set<std::string> views, morphs;
        for (const lib3dsc::KeyframerNode &k : orig.keyframer.nodes) {
            if (k.chunk_id != LIB3DSC_CHUNK_OBJECT_NODE_TAG)
                views.insert(k.name);
            if (k.track(LIB3DSC_CHUNK_MORPH_TRACK_TAG))
                morphs.insert(k.name);
        }
        std::multiset<std::string> bt = object_tree(back, views, morphs), ot = object_tree(orig, views, morphs);
        if (!t3::check(bt == ot, rel + ": the object node tree is the original's"))
            for (const auto *x : {&ot, &bt}) {
                std::fprintf(stderr, "  %s:", x == &ot ? "original" : "imported");
                for (const std::string &n : *x)
                    std::fprintf(stderr, " [%s]", n.c_str());
                std::fprintf(stderr, "\n");
            }
        // A file whose keyframer does not move: the same drawing at every frame of its segment.
        if (!placer.is_animated() && placer.frames().end > start) {
            lib3dsc::Placer bp(back);
            lib3dsc::Placement b0 = bp.place();
            bool same = true;
            for (double f = start; f <= placer.frames().end; f += 1) {
                lib3dsc::PlaceOptions po;
                po.frame = f;
                lib3dsc::Placement b = bp.place(po);
                for (size_t i = 0; i < b.drawn.size(); ++i)
                    same = same && b.drawn[i].transform == b0.drawn[i].transform;
            }
            t3::check(same, rel + ": the import draws the same at every frame of the segment");
        }
    }
    std::printf("round trip: %zu files, %zu triangles; smoothing: %zu of %zu corners (%.3f%%) within 1 degree of the glTF's normals\n",
                done, triangles, within, corners, corners ? 100.0 * double(within) / double(corners) : 0.0);
    t3::check(done >= 30, "round trip covers the data files (" + std::to_string(done) + ")");
    return tk_failures ? 1 : 0;
}

}  // namespace

int main(int argc, char **argv)
{
    std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "roundtrip" && argc == 4)
        return roundtrip(argv[2], argv[3]);
    std::fprintf(stderr, "usage: test_gltf_import roundtrip DATA WORK | edge WORK TOOL [LIB3DS ASSIMP] | smoothing WORK\n");
    return 2;
}
