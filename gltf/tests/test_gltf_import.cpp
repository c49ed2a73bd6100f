// SPDX-License-Identifier: BSD-3-Clause
// glTF import tests (gltf:import:*), on real values:
//   roundtrip DATA WORK   every data file the export test exports, 3ds -> glb -> 3ds:
//                         the drawn triangles (placement, both files) equal within 1e-5
//                         of the diagonal, the materials and the object node tree the same
//   edge WORK TOOL [LIB3DS ASSIMP]  hand-made glTF files: instances, primitives,
//                         a mirror, > 65535 vertices, data URIs, external files,
//                         refusals; the written files read by lib3ds and assimp
//   smoothing WORK        normals -> smoothing groups -> normals, measured
//   blender BLENDER SCRIPT WORK [LIB3DS ASSIMP]  a scene Blender builds and exports
//                         (blender_scene.py), drawn where Blender draws it
#include <sys/wait.h>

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

#if defined(__has_include)
#if __has_include(<valgrind/valgrind.h>)
#include <valgrind/valgrind.h>
#define LIB3DSC_HAVE_VALGRIND_H 1
#endif
#endif

#include "base64.hpp"
#include "lib3dsc/gltf.hpp"
#include "lib3dsc/gltf_import.hpp"
#include "lib3dsc/names.hpp"
#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"
#include "lib3dsc/smoothing.hpp"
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

int run_tool(const std::string &tool, const std::string &args, std::string &err);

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
        // a view dummy without children should not have been made: listed, so the trees differ
        if ((view(k) && (k.chunk_id != LIB3DSC_CHUNK_OBJECT_NODE_TAG || !tree.children(i).empty())) ||
            morphs.count(k.name) || morphs.count(k.instance))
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

// The memcheck step runs the adapter tests under valgrind (x40-x160): there
// the round trip takes the data files under 16 KiB only, as that step's
// other whole-file tests do; the native run covers every file.
bool under_valgrind()
{
#ifdef LIB3DSC_HAVE_VALGRIND_H
    return RUNNING_ON_VALGRIND != 0;
#else
    return false;
#endif
}

// exporter: a 3dsc-gltf program to export with, else the library's export_scene.
int roundtrip(const std::string &data, const std::string &work, const std::string &exporter)
{
    fs::create_directories(work);
    std::vector<fs::path> files;
    for (const auto &e : fs::recursive_directory_iterator(data)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (e.is_regular_file() && (ext == ".3ds" || ext == ".prj") && (!under_valgrind() || e.file_size() < 16384))
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    size_t done = 0, corners = 0, within = 0, triangles = 0, animated_frames = 0;
    for (const fs::path &src : files) {
        Scene orig;
        if (!read_file(src.string(), orig))
            continue;   // the export test checks that the export refuses it too
        const std::string rel = fs::relative(src, data).generic_string();
        std::string stem = rel;
        std::replace(stem.begin(), stem.end(), '/', '_');
        const std::string glb = work + "/" + stem + ".glb";
        std::string error;
        if (!exporter.empty()) {
            if (!t3::check(run_tool(exporter, "'" + src.string() + "' '" + glb + "'", error) == 0, rel + ": exported (" + error + ")"))
                continue;
        } else {
            lib3dsc::gltf::Export e = lib3dsc::gltf::export_scene(orig, src.string(), glb);
            if (!t3::check(lib3dsc::gltf::write_output(e, glb, &error), rel + ": exported (" + error + ")"))
                continue;
        }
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
        if (m.within < m.corners)
            std::printf("%s: %zu of %zu corners within 1 degree\n", rel.c_str(), m.within, m.corners);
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
        // An animated file: the drawing at the integer frames of its segment (every one up to
        // 61, else 61 spread evenly, its start and end included), the import's frame f - start
        // being the original's f.  The export draws a morph track's mesh at the frame but does
        // not animate it (README.md), so a file with one is compared at the start only.
        if (placer.is_animated() && morphs.empty()) {
            const double end = placer.frames().end;
            const size_t all = size_t(end - start) + 1, cap = under_valgrind() ? 5 : 61;
            size_t bad = 0, tried = 0;
            for (size_t i = 0; i < std::min(all, cap); ++i) {
                const double f = all <= cap ? start + double(i) : start + std::round(double(i) * (end - start) / double(cap - 1));
                std::vector<Tri> w = drawn_triangles(orig, f, false), g = drawn_triangles(back, f - start, false);
                ++tried;
                // 1e-5 of the diagonal, or two float32 steps of the largest coordinate where the
                // scene has moved that far from the origin (both files store float32: ship.3ds
                // flies 18,000 units, 300 diagonals, where a step is 0.002)
                double far = 0;
                for (const Tri &t : w)
                    for (const auto &p : t.p)
                        for (double x : p)
                            far = std::max(far, std::fabs(x));
                const double tol_f = std::max(tol, far * std::ldexp(1.0, -22));
                const size_t unmatched = w.size() == g.size() ? match_triangles(w, g, tol_f).unmatched : w.size();
                if (unmatched != 0 && bad++ == 0)
                    std::fprintf(stderr, "%s: frame %g: %zu of %zu triangles drawn elsewhere (%zu drawn)\n", rel.c_str(), f,
                                 unmatched, w.size(), g.size());
            }
            animated_frames += tried;
            t3::check(bad == 0, rel + ": drawn as the original at each of " + std::to_string(tried) + " frames (" +
                                    std::to_string(bad) + " differ)");
        }
    }
    std::printf("round trip: %zu animated frames compared\n", animated_frames);
    std::printf("round trip: %zu files, %zu triangles; smoothing: %zu of %zu corners (%.3f%%) within 1 degree of the glTF's normals\n",
                done, triangles, within, corners, corners ? 100.0 * double(within) / double(corners) : 0.0);
    t3::check(done >= (under_valgrind() ? 5u : 30u), "round trip covers the data files (" + std::to_string(done) + ")");
    return tk_failures ? 1 : 0;
}


// ---- hand-made glTF files ----

// Buffer views and accessors over one binary buffer.
struct Builder {
    std::vector<uint8_t> bin;
    std::vector<std::string> views, accessors;

    int view(const void *data, size_t n)
    {
        while (bin.size() % 4)
            bin.push_back(0);
        size_t at = bin.size();
        bin.insert(bin.end(), static_cast<const uint8_t *>(data), static_cast<const uint8_t *>(data) + n);
        views.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(at) + ",\"byteLength\":" + std::to_string(n) + "}");
        return int(views.size() - 1);
    }
    int floats(const std::vector<float> &v, int nc)
    {
        int bv = view(v.data(), v.size() * 4);
        std::string type = nc == 2 ? "VEC2" : "VEC3";
        std::string mm;
        if (nc == 3) {
            float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
            for (size_t i = 0; i < v.size(); ++i)
                lo[i % 3] = std::min(lo[i % 3], v[i]), hi[i % 3] = std::max(hi[i % 3], v[i]);
            std::ostringstream o;
            o.precision(9);
            o << ",\"min\":[" << lo[0] << "," << lo[1] << "," << lo[2] << "],\"max\":[" << hi[0] << "," << hi[1] << "," << hi[2] << "]";
            mm = o.str();
        }
        accessors.push_back("{\"bufferView\":" + std::to_string(bv) + ",\"componentType\":5126,\"count\":" +
                            std::to_string(v.size() / size_t(nc)) + ",\"type\":\"" + type + "\"" + mm + "}");
        return int(accessors.size() - 1);
    }
    int indices(const std::vector<uint32_t> &v, bool wide)
    {
        int bv;
        if (wide) {
            bv = view(v.data(), v.size() * 4);
        } else {
            std::vector<uint16_t> s(v.begin(), v.end());
            bv = view(s.data(), s.size() * 2);
        }
        accessors.push_back("{\"bufferView\":" + std::to_string(bv) + ",\"componentType\":" + (wide ? "5125" : "5123") +
                            ",\"count\":" + std::to_string(v.size()) + ",\"type\":\"SCALAR\"}");
        return int(accessors.size() - 1);
    }
    std::string json(const std::string &body, const std::string &buffer_uri) const
    {
        std::string j = "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":" + std::to_string(bin.size());
        if (!buffer_uri.empty())
            j += ",\"uri\":\"" + buffer_uri + "\"";
        j += "}],\"bufferViews\":[";
        for (size_t i = 0; i < views.size(); ++i)
            j += (i ? "," : "") + views[i];
        j += "],\"accessors\":[";
        for (size_t i = 0; i < accessors.size(); ++i)
            j += (i ? "," : "") + accessors[i];
        return j + "]," + body + "}";
    }
};

void put_file(const std::string &path, const std::string &bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string glb(const std::string &json, std::vector<uint8_t> bin)
{
    std::string j = json;
    while (j.size() % 4)
        j += ' ';
    while (bin.size() % 4)
        bin.push_back(0);
    auto u32 = [](uint32_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
    std::string out = "glTF" + u32(2) + u32(uint32_t(12 + 8 + j.size() + 8 + bin.size()));
    out += u32(uint32_t(j.size())) + "JSON" + j;
    out += u32(uint32_t(bin.size())) + "BIN" + std::string(1, '\0') + std::string(bin.begin(), bin.end());
    return out;
}

// A unit cube around the origin: 24 vertices (split at the edges, as glTF
// does), per-face normals, 12 triangles wound outwards.
void cube(std::vector<float> &pos, std::vector<float> &nrm, std::vector<uint32_t> &idx)
{
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            uint32_t base = uint32_t(pos.size() / 3);
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            float c[4][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}};
            for (auto &q : c) {
                float p[3];
                p[axis] = 0.5f * float(sign);
                p[u] = q[0];
                p[v] = q[1];
                pos.insert(pos.end(), p, p + 3);
                float n[3] = {0, 0, 0};
                n[axis] = float(sign);
                nrm.insert(nrm.end(), n, n + 3);
            }
            if (sign > 0)
                idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
            else
                idx.insert(idx.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
        }
}

using M4 = lib3dsc::Mat4;
M4 trs(std::array<double, 3> t, lib3dsc::Quat q, std::array<double, 3> s)
{
    M4 m = lib3dsc::quat_matrix(q);
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            m[size_t(r * 4 + c)] *= s[size_t(c)];
        m[size_t(r * 4 + 3)] = t[size_t(r)];
    }
    return m;
}
// glTF's Y up to 3DS's Z up, written out independently of the importer: (x, y, z) -> (x, -z, y).
const M4 yz = {{1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1}};

// The triangles glTF draws: world corners, wound as the front faces (reversed where det < 0).
void expect_triangles(std::vector<Tri> &out, const std::vector<float> &pos, const std::vector<uint32_t> &idx, const M4 &world,
                      const std::vector<float> &normals = {})
{
    M4 w = lib3dsc::mat4_multiply(yz, world);
    double det = w[0] * (w[5] * w[10] - w[6] * w[9]) - w[1] * (w[4] * w[10] - w[6] * w[8]) + w[2] * (w[4] * w[9] - w[5] * w[8]);
    for (size_t f = 0; f + 2 < idx.size(); f += 3) {
        Tri t{};
        for (int k = 0; k < 3; ++k) {
            uint32_t v = idx[f + size_t(det < 0 && k ? 3 - k : k)];
            t.p[size_t(k)] = lib3dsc::mat4_apply(w, {{pos[v * 3], pos[v * 3 + 1], pos[v * 3 + 2]}});
            if (!normals.empty()) {   // rotations and uniform scales only: the normal turns as the points do
                std::array<double, 3> o = lib3dsc::mat4_apply(w, {{0, 0, 0}});
                std::array<double, 3> e = lib3dsc::mat4_apply(w, {{normals[v * 3], normals[v * 3 + 1], normals[v * 3 + 2]}});
                t.n[size_t(k)] = {{e[0] - o[0], e[1] - o[1], e[2] - o[2]}};
            }
        }
        out.push_back(t);
    }
}

struct Imported {
    Scene scene, back;
    lib3dsc::gltf::ImportResult result;
};

bool import_case(const std::string &path, const std::string &work, Imported &im, const std::string &what)
{
    lib3dsc::gltf::ImportOptions opt;
    opt.texture_dir = work;
    im.result = lib3dsc::gltf::import_gltf(path, im.scene, opt);
    if (!t3::check(bool(im.result), what + ": imported (" + im.result.message + ")"))
        return false;
    if (!written(im.scene, im.back, what))
        return false;
    return lib3dsc::write_path(work + "/" + fs::path(path).stem().string() + ".3ds", im.scene).ok;
}

void check_drawn(const Scene &s, const std::vector<Tri> &want, const std::string &what)
{
    std::vector<Tri> got = drawn_triangles(s, 0, false);
    t3::check_eq(got.size(), want.size(), what + ": drawn triangles");
    Match m = match_triangles(want, got, 1e-5 * std::max(diagonal(want), 1.0));
    t3::check_eq(m.unmatched, size_t(0), what + ": triangles drawn where (and wound as) glTF draws them");
}

int run_tool(const std::string &tool, const std::string &args, std::string &err)
{
    std::string log = fs::temp_directory_path().string() + "/gltf-import-tool.log";
    int rc = std::system(("'" + tool + "' " + args + " 2>'" + log + "' >/dev/null").c_str());
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    err = ss.str();
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

void peers(const std::string &file, long triangles, const std::string &lib3ds, const std::string &assimp, const std::string &what)
{
    if (lib3ds.empty())
        return;
    t3::check_eq(t3::sum_items(t3::run_probe(lib3ds, file), "meshes", "faces"), triangles, what + ": lib3ds reads the glTF's triangles");
    t3::check_eq(t3::sum_items(t3::run_probe(assimp, file), "meshes", "faces"), triangles, what + ": assimp reads the glTF's triangles");
}

int edge(const std::string &work, const std::string &tool, const std::string &lib3ds, const std::string &assimp)
{
    fs::remove_all(work);
    fs::create_directories(work);
    std::vector<float> pos, nrm;
    std::vector<uint32_t> idx;
    cube(pos, nrm, idx);
    const double h = std::sqrt(0.5);

    {   // (1) one mesh, three nodes (one a child), in a .gltf with a data-URI buffer
        Builder b;
        int p = b.floats(pos, 3), n = b.floats(nrm, 3), i = b.indices(idx, false);
        std::string body = "\"meshes\":[{\"name\":\"Cube\",\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(p) +
                           ",\"NORMAL\":" + std::to_string(n) + "},\"indices\":" + std::to_string(i) + "}]}],"
                           "\"nodes\":[{\"name\":\"A\",\"mesh\":0,\"translation\":[1,2,3]},"
                           "{\"name\":\"B\",\"mesh\":0,\"rotation\":[0," + std::to_string(h) + ",0," + std::to_string(h) +
                           "],\"scale\":[2,2,2],\"children\":[2]},{\"name\":\"C\",\"mesh\":0,\"translation\":[0,0,3]}],"
                           "\"scenes\":[{\"nodes\":[0,1]}],\"scene\":0";
        put_file(work + "/instances.gltf", b.json(body, "data:application/octet-stream;base64," + base64(b.bin)));
        Imported im;
        if (import_case(work + "/instances.gltf", work, im, "instances")) {
            t3::check_eq(im.scene.meshes.size(), size_t(1), "instances: one stored mesh");
            t3::check_eq(im.scene.meshes[0].vertex_count(), size_t(8), "instances: the cube's vertices welded (24 -> 8)");
            const auto &kn = im.scene.keyframer.nodes;
            t3::check_eq(kn.size(), size_t(3), "instances: three nodes");
            std::set<std::string> inst;
            for (const auto &k : kn) {
                t3::check_eq(k.name, im.scene.meshes[0].name, "instances: each node names the one mesh");
                inst.insert(k.instance);
            }
            t3::check(inst == std::set<std::string>{"A", "B", "C"}, "instances: INSTANCE_NAME A, B, C");
            t3::check(kn.size() == 3 && kn[2].parent == uint16_t(kn[1].id), "instances: C's parent is B");
            std::vector<Tri> want;
            lib3dsc::Quat ry{h, 0, h, 0};
            M4 mb = trs({{0, 0, 0}}, ry, {{2, 2, 2}});
            expect_triangles(want, pos, idx, trs({{1, 2, 3}}, {}, {{1, 1, 1}}));
            expect_triangles(want, pos, idx, mb);
            expect_triangles(want, pos, idx, lib3dsc::mat4_multiply(mb, trs({{0, 0, 3}}, {}, {{1, 1, 1}})));
            check_drawn(im.back, want, "instances");
            // smoothing: the two triangles of a side share a bit, sides meeting share none
            const auto &sm = im.back.meshes[0].smoothing;
            bool pairs = sm.size() == 12, apart = true;
            for (size_t f = 0; pairs && f < 12; f += 2)
                pairs = sm[f] != 0 && sm[f] == sm[f + 1];
            for (size_t a = 0; pairs && a < 12; a += 2)
                for (size_t c = a + 2; c < 12; c += 2)
                    if ((a / 4) != (c / 4))   // sides on different axes meet at an edge
                        apart = apart && (sm[a] & sm[c]) == 0;
            t3::check(pairs && apart, "instances: the cube's smoothing groups follow its hard edges");
            peers(work + "/instances.3ds", 12, lib3ds, assimp, "instances");
        }
    }
    {   // (2) two primitives with two materials (one textured, with KHR_texture_transform), and lines;
        //     a .gltf with an external .bin and an external image
        Builder b;
        std::vector<float> p4 = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, uv = {0, 0, 1, 0, 1, 1, 0, 1};
        int p = b.floats(p4, 3), t = b.floats(uv, 2);
        int i1 = b.indices({0, 1, 2}, false), i2 = b.indices({0, 2, 3}, false), il = b.indices({0, 1}, false);
        std::string body =
            "\"extensionsUsed\":[\"KHR_texture_transform\",\"KHR_materials_emissive_strength\"],"
            "\"images\":[{\"uri\":\"wood%20grain.png\"}],\"textures\":[{\"source\":0,\"sampler\":0}],"
            "\"samplers\":[{\"wrapS\":33071,\"wrapT\":33071}],"
            "\"materials\":[{\"name\":\"Red\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,0,0,0.75],\"metallicFactor\":0,"
            "\"roughnessFactor\":0.25},\"alphaMode\":\"BLEND\",\"doubleSided\":true,\"emissiveFactor\":[0.5,0,0],"
            "\"extensions\":{\"KHR_materials_emissive_strength\":{\"emissiveStrength\":1.5}}},"
            "{\"name\":\"a material name too long for 3DS\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[0,0,1,1],"
            "\"baseColorTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":{\"offset\":[0.25,0.5],"
            "\"rotation\":0.5,\"scale\":[2,3]}}}}}],"
            "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(p) + ",\"TEXCOORD_0\":" +
            std::to_string(t) + "},\"indices\":" + std::to_string(i1) + ",\"material\":0},"
            "{\"attributes\":{\"POSITION\":" + std::to_string(p) + ",\"TEXCOORD_0\":" + std::to_string(t) + "},\"indices\":" +
            std::to_string(i2) + ",\"material\":1},{\"attributes\":{\"POSITION\":" + std::to_string(p) + "},\"indices\":" +
            std::to_string(il) + ",\"mode\":1}]}],"
            "\"nodes\":[{\"name\":\"a node name longer than ten\",\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]";
        put_file(work + "/external.bin", std::string(b.bin.begin(), b.bin.end()));
        const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + "not decoded, copied";
        put_file(work + "/wood grain.png", png);
        put_file(work + "/external.gltf", b.json(body, "external.bin"));
        Imported im;
        fs::create_directories(work + "/tex");
        lib3dsc::gltf::ImportOptions opt;
        opt.texture_dir = work + "/tex";
        im.result = lib3dsc::gltf::import_gltf(work + "/external.gltf", im.scene, opt);
        if (t3::check(bool(im.result), "primitives: imported (" + im.result.message + ")") && written(im.scene, im.back, "primitives")) {
            const Scene &s = im.back;
            t3::check_eq(s.meshes.size(), size_t(1), "primitives: one object");
            t3::check(s.meshes.size() == 1 && s.meshes[0].face_material == std::vector<int32_t>{0, 1},
                      "primitives: per-face materials");
            t3::check(s.meshes.size() == 1 && s.meshes[0].name == "a node nam", "primitives: the object named by the 10-byte rule");
            bool lines = false;
            for (const std::string &w : im.result.warnings)
                lines = lines || w.find("points or lines") != std::string::npos;
            t3::check(lines, "primitives: the lines primitive skipped with a warning");
            if (t3::check_eq(s.materials.size(), size_t(2), "primitives: two materials")) {
                const lib3dsc::Material &r = s.materials[0], &bl = s.materials[1];
                t3::check(r.name == "Red" && r.diffuse == lib3dsc::Rgb{{1, 0, 0}}, "primitives: base colour -> diffuse");
                t3::check_near(r.transparency, 0.25, 1e-6, "primitives: alpha 0.75 (BLEND) -> transparency");
                t3::check_near(r.shininess, 0.75, 1e-6, "primitives: roughness 0.25 -> shininess");
                t3::check_near(r.self_illum, 0.75, 1e-6, "primitives: emissive 0.5 x strength 1.5 of red -> self-illumination");
                t3::check(r.two_sided, "primitives: doubleSided -> two-sided");
                t3::check_eq(bl.name, std::string("a material name "), "primitives: material named by the 16-byte rule");
                const lib3dsc::MapInfo *map = bl.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
                if (t3::check(map != nullptr, "primitives: base-colour texture -> texture1 map")) {
                    t3::check_eq(map->file_name, std::string("WOOD_GRA.PNG"), "primitives: the map's 8.3 name");
                    std::ifstream f(work + "/tex/WOOD_GRA.PNG", std::ios::binary);
                    std::stringstream ss;
                    ss << f.rdbuf();
                    t3::check(ss.str() == png, "primitives: the image written beside the output, its bytes as they were");
                    t3::check_eq(map->tiling & 0x10, 0x10, "primitives: CLAMP_TO_EDGE -> no tiling");
                    lib3dsc::MapInfo m3;   // and the other way: a 3DS transform through glTF and back
                    m3.u_scale = 2, m3.v_scale = 0.5f, m3.u_offset = 0.1f, m3.v_offset = 0.2f, m3.rotation = 30;
                    lib3dsc::MapInfo m4 = lib3dsc::gltf::map_of_texture_transform(lib3dsc::gltf::texture_transform(m3));
                    t3::check(std::fabs(m4.u_scale - 2) < 1e-6 && std::fabs(m4.v_scale - 0.5) < 1e-6 && std::fabs(m4.u_offset - 0.1) < 1e-6 &&
                                  std::fabs(m4.v_offset - 0.2) < 1e-6 && std::fabs(m4.rotation - 30) < 1e-4,
                              "map transform -> KHR_texture_transform -> the same map transform");
                    lib3dsc::gltf::TextureTransform x = lib3dsc::gltf::texture_transform(*map);
                    t3::check(std::fabs(x.offset[0] - 0.25) < 1e-6 && std::fabs(x.offset[1] - 0.5) < 1e-6 &&
                                  std::fabs(x.rotation - 0.5) < 1e-6 && std::fabs(x.scale[0] - 2) < 1e-6 && std::fabs(x.scale[1] - 3) < 1e-6,
                              "primitives: KHR_texture_transform -> map transform -> the same KHR_texture_transform");
                }
            }
            bool renamed = false;
            for (const auto &r : im.result.renames)
                renamed = renamed || (r.first == "a node name longer than ten" && r.second == "a node nam");
            t3::check(renamed, "primitives: the rename listed");
            std::vector<Tri> want;
            expect_triangles(want, p4, {0, 1, 2, 0, 2, 3}, lib3dsc::mat4_identity());
            check_drawn(s, want, "primitives");
            // UVs: V flipped
            t3::check(s.meshes.size() == 1 && s.meshes[0].uvs.size() == 8 && s.meshes[0].uvs[1] == 1.0f,
                      "primitives: one UV per vertex, V flipped");
        }
    }
    {   // (3) a mirrored node (scale -1 in X) under a rotated parent, in a .glb
        Builder b;
        int p = b.floats(pos, 3), n = b.floats(nrm, 3), i = b.indices(idx, false);
        std::string body = "\"meshes\":[{\"name\":\"M\",\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(p) +
                           ",\"NORMAL\":" + std::to_string(n) + "},\"indices\":" + std::to_string(i) + "}]}],"
                           "\"nodes\":[{\"name\":\"P\",\"rotation\":[" + std::to_string(h) + ",0,0," + std::to_string(h) +
                           "],\"children\":[1]},{\"name\":\"Mirror\",\"mesh\":0,\"translation\":[2,0,0],\"scale\":[-1,1,0.5]}],"
                           "\"scenes\":[{\"nodes\":[0]}]";
        put_file(work + "/mirror.glb", glb(b.json(body, ""), b.bin));
        Imported im;
        if (import_case(work + "/mirror.glb", work, im, "mirror")) {
            t3::check(im.scene.keyframer.nodes.size() == 2 && im.scene.keyframer.nodes[0].is_dummy() &&
                          im.scene.keyframer.nodes[0].instance == "P",
                      "mirror: a node without a mesh is a $$$DUMMY with its name as the instance");
            std::vector<Tri> want;
            M4 w = lib3dsc::mat4_multiply(trs({{0, 0, 0}}, {h, h, 0, 0}, {{1, 1, 1}}), trs({{2, 0, 0}}, {}, {{-1, 1, 0.5}}));
            expect_triangles(want, pos, idx, w);
            check_drawn(im.back, want, "mirror");
            peers(work + "/mirror.3ds", 12, lib3ds, assimp, "mirror");
        }
    }
    {   // rotation_keys: absolute rotations -> relative angle-axis keys -> the reader's rotations
        std::vector<lib3dsc::Quat> qs = {{std::cos(0.3), std::sin(0.3), 0, 0}, {0.5, 0.5, 0.5, 0.5}, {0, 0, 0, 1}, {-0.5, 0.5, -0.5, 0.5}};
        std::vector<std::array<double, 4>> keys = lib3dsc::rotation_keys(qs);
        lib3dsc::Track t;
        t.chunk_id = LIB3DSC_CHUNK_ROT_TRACK_TAG;
        for (size_t k = 0; k < keys.size(); ++k) {
            lib3dsc::Key key;
            key.frame = uint32_t(10 * k);
            key.value = {{float(keys[k][0]), float(keys[k][1]), float(keys[k][2]), float(keys[k][3])}};
            t.keys.push_back(key);
            t3::check(keys[k][0] >= 0 && keys[k][0] <= 3.14159266, "rotation_keys: key " + std::to_string(k) + " turns the short way");
        }
        lib3dsc::TrackCurve c(t);
        for (size_t k = 0; k < qs.size(); ++k) {
            lib3dsc::Quat r = c.key_rotation(k);
            double dot = std::fabs(r.w * qs[k].w + r.x * qs[k].x + r.y * qs[k].y + r.z * qs[k].z);
            t3::check_near(dot, 1.0, 1e-6, "rotation_keys: key " + std::to_string(k) + " rebuilds the rotation");
        }
    }
    long big_faces = 0;
    {   // (4) over 65535 vertices: a 260 x 260 grid, uint32 indices, in a .glb
        const int g = 260;
        std::vector<float> gp;
        std::vector<uint32_t> gi;
        for (int y = 0; y < g; ++y)
            for (int x = 0; x < g; ++x)
                gp.insert(gp.end(), {float(x), 0.01f * float((x * 7 + y * 3) % 11), float(y)});
        for (int y = 0; y + 1 < g; ++y)
            for (int x = 0; x + 1 < g; ++x) {
                uint32_t a = uint32_t(y * g + x);
                gi.insert(gi.end(), {a, a + uint32_t(g), a + 1, a + 1, a + uint32_t(g), a + uint32_t(g) + 1});
            }
        big_faces = long(gi.size() / 3);
        Builder b;
        int p = b.floats(gp, 3), i = b.indices(gi, true);
        std::string body = "\"meshes\":[{\"name\":\"Grid\",\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(p) +
                           "},\"indices\":" + std::to_string(i) + "}]}],\"nodes\":[{\"name\":\"Grid\",\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]";
        put_file(work + "/big.glb", glb(b.json(body, ""), b.bin));
        Imported im;
        if (import_case(work + "/big.glb", work, im, "big")) {
            t3::check(im.scene.meshes.size() == 1 && im.scene.meshes[0].vertex_count() == size_t(g * g) &&
                          im.scene.meshes[0].wide_corners.size() == gi.size(),
                      "big: one mesh of 67600 vertices, wide corners");
            t3::check(im.back.meshes.size() >= 2, "big: written as parts (" + std::to_string(im.back.meshes.size()) + ")");
            size_t faces = 0;
            for (const auto &m : im.back.meshes) {
                faces += m.faces.size();
                t3::check(std::all_of(m.smoothing.begin(), m.smoothing.end(), [](uint32_t x) { return x == 0; }),
                          "big: no normals -> faceted (smoothing 0)");
            }
            t3::check_eq(faces, size_t(big_faces), "big: every triangle written");
            std::vector<Tri> want;
            expect_triangles(want, gp, gi, lib3dsc::mat4_identity());
            check_drawn(im.back, want, "big");
            peers(work + "/big.3ds", big_faces, lib3ds, assimp, "big");
        }
    }
    {   // (6) KHR_mesh_quantization: int16 positions in a strided view with a sparse substitution,
        //     normalized ubyte UVs, ubyte indices, a triangle strip
        Builder b;
        std::vector<int16_t> p16 = {0, 0, 0, 0, 10, 0, 0, 0, 0, 10, 0, 0, 10, 10, 0, 0};   // stride 8
        std::vector<uint8_t> uv8 = {0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255, 255, 0, 0};  // stride 4
        std::vector<uint8_t> strip = {0, 1, 2, 3}, sparse_index = {3};
        std::vector<int16_t> sparse_value = {20, 20, 0};
        int pv = b.view(p16.data(), p16.size() * 2), uvv = b.view(uv8.data(), uv8.size());
        b.views[size_t(pv)].insert(b.views[size_t(pv)].size() - 1, ",\"byteStride\":8");
        b.views[size_t(uvv)].insert(b.views[size_t(uvv)].size() - 1, ",\"byteStride\":4");
        int iv = b.view(strip.data(), strip.size()), siv = b.view(sparse_index.data(), 1),
            svv = b.view(sparse_value.data(), sparse_value.size() * 2);
        b.accessors.push_back("{\"bufferView\":" + std::to_string(pv) + ",\"componentType\":5122,\"count\":4,\"type\":\"VEC3\","
                              "\"min\":[0,0,0],\"max\":[20,20,0],\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" +
                              std::to_string(siv) + ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(svv) + "}}}");
        b.accessors.push_back("{\"bufferView\":" + std::to_string(uvv) + ",\"componentType\":5121,\"normalized\":true,\"count\":4,\"type\":\"VEC2\"}");
        b.accessors.push_back("{\"bufferView\":" + std::to_string(iv) + ",\"componentType\":5121,\"count\":4,\"type\":\"SCALAR\"}");
        std::string body = "\"extensionsUsed\":[\"KHR_mesh_quantization\"],\"extensionsRequired\":[\"KHR_mesh_quantization\"],"
                           "\"meshes\":[{\"name\":\"Q\",\"primitives\":[{\"attributes\":{\"POSITION\":0,\"TEXCOORD_0\":1},"
                           "\"indices\":2,\"mode\":5}]}],\"nodes\":[{\"name\":\"Q\",\"mesh\":0,\"scale\":[0.1,0.1,0.1]}],"
                           "\"scenes\":[{\"nodes\":[0]}]";
        put_file(work + "/quantized.glb", glb(b.json(body, ""), b.bin));
        Imported im;
        if (import_case(work + "/quantized.glb", work, im, "quantized")) {
            std::vector<Tri> want;
            expect_triangles(want, {0, 0, 0, 10, 0, 0, 0, 10, 0, 20, 20, 0}, {0, 1, 2, 2, 1, 3},
                             trs({{0, 0, 0}}, {}, {{0.1, 0.1, 0.1}}));
            check_drawn(im.back, want, "quantized");
            peers(work + "/quantized.3ds", 2, lib3ds, assimp, "quantized");
            const std::vector<float> &uv = im.back.meshes.empty() ? std::vector<float>() : im.back.meshes[0].uvs;
            t3::check(uv == std::vector<float>{0, 1, 1, 1, 0, 0, 1, 0}, "quantized: normalized UVs, V flipped");
        }
    }
    {   // (5) refusals: Draco required, not glTF 2.0, a truncated .glb (the tool exits 1)
        put_file(work + "/draco.gltf", "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],"
                                       "\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]}");
        Scene s;
        lib3dsc::gltf::ImportResult r = lib3dsc::gltf::import_gltf(work + "/draco.gltf", s);
        t3::check(!r && r.message.find("KHR_draco_mesh_compression") != std::string::npos,
                  "draco: refused naming the extension (" + r.message + ")");
        std::string err;
        t3::check_eq(run_tool(tool, "'" + work + "/draco.gltf' '" + work + "/draco.3ds'", err), 1, "draco: 3dsc-gltf exits 1");
        t3::check(err.find("KHR_draco_mesh_compression") != std::string::npos, "draco: 3dsc-gltf names the extension");
        put_file(work + "/v1.gltf", "{\"asset\":{\"version\":\"1.0\"}}");
        r = lib3dsc::gltf::import_gltf(work + "/v1.gltf", s);
        t3::check(!r && r.message.find("2.0") != std::string::npos, "v1: glTF 1.0 refused (" + r.message + ")");
        std::ifstream f(work + "/big.glb", std::ios::binary);
        std::stringstream ss;
        ss << f.rdbuf();
        std::string bytes = ss.str();
        put_file(work + "/truncated.glb", bytes.substr(0, bytes.size() / 2));
        int rc = run_tool(tool, "'" + work + "/truncated.glb' '" + work + "/truncated.3ds'", err);
        t3::check_eq(rc, 1, "truncated: 3dsc-gltf exits 1 (" + err + ")");
        t3::check(!fs::exists(work + "/truncated.3ds"), "truncated: nothing written");
        t3::check_eq(run_tool(tool, "'" + work + "/missing.glb' '" + work + "/missing.3ds'", err), 1, "missing input: exit 1");
        t3::check_eq(run_tool(tool, "'" + work + "/instances.gltf' '" + work + "/no/such/dir/x.3ds'", err), 2,
                     "unwritable output: exit 2");
        t3::check_eq(run_tool(tool, "'" + work + "/instances.gltf' '" + work + "/x.3ds' --fps", err), 2, "usage: exit 2");
        t3::check_eq(run_tool(tool, "'" + work + "/external.gltf' '" + work + "/cli.3ds' --verbose", err), 0, "3dsc-gltf IN.gltf OUT.3ds");
        t3::check(fs::is_regular_file(work + "/WOOD_GRA.PNG"), "3dsc-gltf: the texture written beside OUT by default");
        peers(work + "/cli.3ds", 2, lib3ds, assimp, "primitives");
    }
    {   // (6) a .glb with its image in the BIN chunk: the texture beside OUT is the image's
        //     bytes (the loader fills the buffer from the file itself); then the file cut
        //     short at 40 places and its length fields damaged, each refused with a message
        Builder b;
        std::vector<float> p4 = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, uv = {0, 0, 1, 0, 1, 1, 0, 1};
        int p = b.floats(p4, 3), t = b.floats(uv, 2), i = b.indices({0, 1, 2, 0, 2, 3}, false);
        std::string png = std::string("\x89PNG\r\n\x1a\n", 8);
        for (int k = 0; k < 300; ++k)
            png += char(k * 7 + 3);
        int iv = b.view(png.data(), png.size());
        std::string body = "\"images\":[{\"name\":\"inside\",\"bufferView\":" + std::to_string(iv) +
                           ",\"mimeType\":\"image/png\"}],\"textures\":[{\"source\":0}],"
                           "\"materials\":[{\"name\":\"M\",\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}],"
                           "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(p) +
                           ",\"TEXCOORD_0\":" + std::to_string(t) + "},\"indices\":" + std::to_string(i) +
                           ",\"material\":0}]}],\"nodes\":[{\"name\":\"Q\",\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]";
        const std::string bytes = glb(b.json(body, ""), b.bin);
        fs::create_directories(work + "/embedded");
        put_file(work + "/embedded/image.glb", bytes);
        Imported im;
        if (import_case(work + "/embedded/image.glb", work + "/embedded", im, "embedded image")) {
            std::vector<Tri> want;
            expect_triangles(want, p4, {0, 1, 2, 0, 2, 3}, trs({{0, 0, 0}}, {}, {{1, 1, 1}}));
            check_drawn(im.back, want, "embedded image");
            const lib3dsc::MapInfo *map = im.back.materials.empty() ? nullptr
                                                                    : im.back.materials[0].find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
            if (t3::check(map != nullptr, "embedded image: a texture map")) {
                std::ifstream f(work + "/embedded/" + map->file_name, std::ios::binary);
                std::stringstream got;
                got << f.rdbuf();
                t3::check(got.str() == png, "embedded image: " + map->file_name + " holds the image's bytes");
            }
        }
        const size_t json_end = 20 + (size_t(uint8_t(bytes[12])) | size_t(uint8_t(bytes[13])) << 8);
        std::vector<std::pair<std::string, std::string>> damaged;
        for (size_t k = 0; k < 40; ++k) {
            size_t cut = k < 8 ? k * 4 : bytes.size() * k / 40;
            damaged.push_back({"cut at " + std::to_string(cut), bytes.substr(0, cut)});
        }
        auto with_u32 = [&](size_t at, uint32_t v) {
            std::string d = bytes;
            for (int k = 0; k < 4; ++k)
                d[at + size_t(k)] = char(v >> (8 * k));
            return d;
        };
        const uint32_t size = uint32_t(bytes.size()), bin = uint32_t(bytes.size() - json_end - 8);
        damaged.push_back({"length past the file", with_u32(8, size + 4)});
        damaged.push_back({"JSON length 4 GB", with_u32(12, 0xfffffff0u)});
        damaged.push_back({"JSON length past the file", with_u32(12, size)});
        damaged.push_back({"BIN length past the file", with_u32(json_end, bin + 12)});
        damaged.push_back({"BIN shorter than its buffer", with_u32(json_end, 4)});
        damaged.push_back({"BIN chunk of another type", with_u32(json_end + 4, 0x4e4f534a)});
        for (const auto &d : damaged) {
            put_file(work + "/embedded/damaged.glb", d.second);
            Scene s;
            lib3dsc::gltf::ImportResult r = lib3dsc::gltf::import_gltf(work + "/embedded/damaged.glb", s);
            t3::check(!r && !r.message.empty(), "damaged .glb, " + d.first + ": refused (" + r.message + ")");
        }
    }
    return tk_failures ? 1 : 0;
}

// A smooth height field (vertices shared, normals the area-weighted means of
// the faces at each vertex: the scene layer's rule) and a cube (split at its
// edges, flat normals), imported, written, read back: the scene layer's
// smoothing normals against the glTF's.
int smoothing(const std::string &work)
{
    fs::remove_all(work);
    fs::create_directories(work);
    const int g = 12;
    std::vector<float> hp, hn;
    std::vector<uint32_t> hi;
    for (int y = 0; y < g; ++y)
        for (int x = 0; x < g; ++x)
            hp.insert(hp.end(), {float(x), float(std::sin(x * 0.5) * std::cos(y * 0.4)), float(y)});
    for (int y = 0; y + 1 < g; ++y)
        for (int x = 0; x + 1 < g; ++x) {
            uint32_t a = uint32_t(y * g + x);
            hi.insert(hi.end(), {a, a + uint32_t(g), a + 1, a + 1, a + uint32_t(g), a + uint32_t(g) + 1});
        }
    std::vector<double> sum(hp.size(), 0.0);
    for (size_t f = 0; f < hi.size(); f += 3) {
        const float *a = &hp[hi[f] * 3], *b = &hp[hi[f + 1] * 3], *c = &hp[hi[f + 2] * 3];
        double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};   // 2 x area
        for (int k = 0; k < 3; ++k)
            for (int x = 0; x < 3; ++x)
                sum[hi[f + size_t(k)] * 3 + size_t(x)] += n[x];
    }
    for (size_t v = 0; v < sum.size(); v += 3) {
        double l = std::sqrt(sum[v] * sum[v] + sum[v + 1] * sum[v + 1] + sum[v + 2] * sum[v + 2]);
        for (int x = 0; x < 3; ++x)
            hn.push_back(float(sum[v + size_t(x)] / l));
    }
    std::vector<float> cp, cn;
    std::vector<uint32_t> ci;
    cube(cp, cn, ci);
    Builder b;
    int p1 = b.floats(hp, 3), n1 = b.floats(hn, 3), i1 = b.indices(hi, false);
    int p2 = b.floats(cp, 3), n2 = b.floats(cn, 3), i2 = b.indices(ci, false);
    auto prim = [](int p, int n, int i) {
        return "{\"attributes\":{\"POSITION\":" + std::to_string(p) + ",\"NORMAL\":" + std::to_string(n) + "},\"indices\":" + std::to_string(i) + "}";
    };
    std::string body = "\"meshes\":[{\"name\":\"Field\",\"primitives\":[" + prim(p1, n1, i1) + "]},{\"name\":\"Box\",\"primitives\":[" +
                       prim(p2, n2, i2) + "]}],\"nodes\":[{\"name\":\"Field\",\"mesh\":0},{\"name\":\"Box\",\"mesh\":1,\"translation\":[0,3,0]}],"
                       "\"scenes\":[{\"nodes\":[0,1]}]";
    put_file(work + "/smooth.glb", glb(b.json(body, ""), b.bin));
    std::vector<Tri> want;
    expect_triangles(want, hp, hi, lib3dsc::mat4_identity(), hn);
    expect_triangles(want, cp, ci, trs({{0, 3, 0}}, {}, {{1, 1, 1}}), cn);
    Imported im;
    if (!import_case(work + "/smooth.glb", work, im, "smoothing"))
        return 1;
    std::vector<Tri> got = drawn_triangles(im.back, 0);
    Match m = match_triangles(want, got, 1e-5 * diagonal(want));
    t3::check_eq(m.unmatched, size_t(0), "smoothing: the triangles drawn");
    std::printf("smoothing groups: %zu of %zu corners within 1 degree of the glTF's normals\n", m.within, m.corners);
    t3::check(m.corners == want.size() * 3 && m.within == m.corners, "smoothing: every corner within 1 degree of the glTF's normal");
    // One group for everything must fail the same measure (the cube's corners average over its sides).
    Scene one = im.back;
    for (lib3dsc::Mesh &mesh : one.meshes)
        std::fill(mesh.smoothing.begin(), mesh.smoothing.end(), 1u);
    Match bad = match_triangles(want, drawn_triangles(one, 0), 1e-5 * diagonal(want));
    std::printf("one group for everything: %zu of %zu corners within 1 degree\n", bad.within, bad.corners);
    t3::check(bad.within < bad.corners, "smoothing: one group for everything fails the measure");
    // Past 32 groups: 80 faces around one vertex, smooth there in pairs, each pair
    // with its own normal: 40 clusters that must all differ.
    std::vector<uint32_t> corners;
    std::vector<float> normals;
    for (uint32_t f = 0; f < 80; ++f) {
        corners.insert(corners.end(), {0, 1 + f, 1 + (f + 1) % 80});
        float a = float(f / 2) * 0.15f;
        for (int k = 0; k < 3; ++k)
            normals.insert(normals.end(), {std::cos(a), std::sin(a), 5.0f});
    }
    lib3dsc::SmoothingGroups sg = lib3dsc::smoothing_from_normals(81, corners, normals);
    t3::check_eq(sg.regions, size_t(40), "80 faces smooth in pairs (at the centre and the rim): 40 smooth pairs");
    t3::check_eq(sg.shared, size_t(8), "past 32 groups: 8 clusters share a group");
    std::set<uint32_t> first32;
    for (size_t f = 0; f < 64; f += 2)
        first32.insert(sg.masks[f] & sg.masks[f + 1]);
    t3::check_eq(first32.size(), size_t(32), "the first 32 pairs share 32 different groups");
    // 600 pairs at one vertex: past 256 clusters that vertex is not told apart (bounded work).
    corners.clear();
    normals.clear();
    for (uint32_t f = 0; f < 1200; ++f) {
        corners.insert(corners.end(), {0, 1 + f, 1 + (f + 1) % 1200});
        float a = float(f / 2) * 0.01f;
        for (int k = 0; k < 3; ++k)
            normals.insert(normals.end(), {std::cos(a), std::sin(a), 5.0f});
    }
    sg = lib3dsc::smoothing_from_normals(1201, corners, normals);
    t3::check_eq(sg.self_hard, size_t(1), "600 clusters at one vertex: counted, not separated");
    // A face alone at each of its corners needs no group: faceted.
    lib3dsc::SmoothingGroups lone = lib3dsc::smoothing_from_normals(3, {0, 1, 2}, std::vector<float>(9, 1.0f));
    t3::check_eq(lone.masks[0], 0u, "a lone face is faceted (mask 0)");
    return tk_failures ? 1 : 0;
}

// Blender's scene (blender_scene.py): its export imported, written, read back,
// drawn where Blender draws it (its world space is Z up, as 3DS's).
int blender(const std::string &program, const std::string &script, const std::string &work, const std::string &lib3ds,
            const std::string &assimp)
{
    fs::remove_all(work);
    fs::create_directories(work);
    const std::string glb_path = work + "/blender.glb", json_path = work + "/blender.json";
    std::string err;
    int rc = run_tool(program, "-b --factory-startup --python-exit-code 1 --python '" + script + "' -- '" + glb_path + "' '" +
                                   json_path + "'", err);
    if (!t3::check(rc == 0 && fs::is_regular_file(glb_path), "Blender made the scene (" + err.substr(0, 400) + ")"))
        return 1;
    std::ifstream in(json_path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string j = ss.str();
    std::vector<double> v;   // every number after "triangles"
    size_t at = j.find("\"triangles\"");
    size_t end = j.find("]]]", at);
    for (const char *p = j.c_str() + j.find('[', at); p < j.c_str() + end;) {
        char *next;
        double x = std::strtod(p, &next);
        if (next == p) {
            ++p;
            continue;
        }
        v.push_back(x);
        p = next;
    }
    std::vector<Tri> want;
    for (size_t i = 0; i + 8 < v.size(); i += 9) {
        Tri t{};
        for (int k = 0; k < 3; ++k)
            t.p[size_t(k)] = {{v[i + size_t(k) * 3], v[i + size_t(k) * 3 + 1], v[i + size_t(k) * 3 + 2]}};
        want.push_back(t);
    }
    Imported im;
    if (!import_case(glb_path, work, im, "blender"))
        return 1;
    t3::check_eq(want.size(), size_t(12 + 2 * 224 + 12), "blender: Blender's triangles (a cube, two balls, a mirrored cube)");
    t3::check_eq(im.scene.meshes.size(), size_t(2), "blender: the linked duplicates share their stored meshes");
    check_drawn(im.back, want, "blender");
    int m = im.back.find_material("Checkered");
    if (t3::check(m >= 0, "blender: its material")) {
        const lib3dsc::Material &mat = im.back.materials[size_t(m)];
        t3::check_near(mat.shininess, 0.75, 1e-6, "blender: roughness 0.25 -> shininess");
        const lib3dsc::MapInfo *map = mat.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
        std::string png;
        if (map) {
            std::ifstream f(work + "/" + map->file_name, std::ios::binary);
            std::stringstream b;
            b << f.rdbuf();
            png = b.str();
        }
        t3::check(map && lib3dsc::is_dos_file_name(map->file_name) && png.compare(0, 4, "\x89PNG") == 0,
                  "blender: the embedded image written beside the output as an 8.3 PNG the texture1 map names");
    }
    peers(work + "/blender.3ds", 12 + 224, lib3ds, assimp, "blender");
    return tk_failures ? 1 : 0;
}

}  // namespace

int main(int argc, char **argv)
{
    std::string mode = argc > 1 ? argv[1] : "";
    struct Tally {
        ~Tally() { std::printf("%lu checks, %lu failed\n", (unsigned long)tk_checks, (unsigned long)tk_failures); }
    } tally;
    if (mode == "roundtrip" && (argc == 4 || argc == 5))
        return roundtrip(argv[2], argv[3], argc == 5 ? argv[4] : "");
    if (mode == "blender" && (argc == 5 || argc == 7))
        return blender(argv[2], argv[3], argv[4], argc == 7 ? argv[5] : "", argc == 7 ? argv[6] : "");
    if (mode == "smoothing" && argc == 3)
        return smoothing(argv[2]);
    if (mode == "edge" && (argc == 4 || argc == 6))
        return edge(argv[2], argv[3], argc == 6 ? argv[4] : "", argc == 6 ? argv[5] : "");
    std::fprintf(stderr, "usage: test_gltf_import roundtrip DATA WORK | edge WORK TOOL [LIB3DS ASSIMP] | smoothing WORK | blender BLENDER SCRIPT WORK [LIB3DS ASSIMP]\n");
    return 2;
}
