// SPDX-License-Identifier: BSD-3-Clause
// Tests of the OpenMesh writer: meshes written with write_mesh and read back
// with read_mesh and with the core's C API (reference.cc).
//
//   test_om_write api WORKDIR     round trips, fans, smoothing, options, errors
//   test_om_write big WORKDIR     a 150k-vertex grid split into objects and reassembled
//   test_om_write peers WORKDIR   writes files and manifest.json for check_om_write.py
// Placement: as stored (files are read back with the reader's default).
#include "reference.hpp"
#include "support.hpp"

#include "lib3dsc/openmesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace {

using namespace om_test;
using Vec2f = OpenMesh::Vec2f;
using Vec3uc = OpenMesh::Vec3uc;

struct FloatColorTraits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec4f Color;
};
using FloatTriMesh = OpenMesh::TriMesh_ArrayKernelT<FloatColorTraits>;

const Vec3uc palette[5] = {Vec3uc(255, 0, 0), Vec3uc(0, 128, 255), Vec3uc(17, 34, 51),
                           Vec3uc(250, 250, 5), Vec3uc(0, 0, 0)};
constexpr float pi_f = 3.14159265f;

template <class M> void request_attributes(M& mesh)
{
    mesh.request_vertex_texcoords2D();
    mesh.request_face_colors();
}

bool file_exists(const std::string& path)
{
    return std::ifstream(path).good();
}

// ---- meshes -------------------------------------------------------------------

// An nx by ny grid of vertices over a wavy surface, positions and UVs that
// are not round numbers, one face colour from the palette per cell (or per
// quadrant when `quadrants`, for few materials).  TriMesh: two triangles a
// cell; PolyMesh: one quad a cell.
template <class M> M grid(int nx, int ny, bool quadrants = false)
{
    M mesh;
    request_attributes(mesh);
    std::vector<typename M::VertexHandle> vh;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const float x = float(i) * 0.37f + float(j) * 0.001f, y = float(j) * 0.53f;
            const float z = std::sin(float(i) * 0.3f) * std::cos(float(j) * 0.2f);
            vh.push_back(mesh.add_vertex(Vec3f(x, y, z)));
            mesh.set_texcoord2D(vh.back(), Vec2f(float(i) / float(nx - 1), float(j) / float(ny - 1)));
        }
    auto at = [&](int i, int j) { return vh[size_t(j * nx + i)]; };
    for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            const size_t c = quadrants ? size_t((2 * i >= nx) + 2 * (2 * j >= ny)) : size_t(i + 2 * j) % 5;
            std::vector<typename M::FaceHandle> cell;
            if constexpr (bool(M::IsTriMesh)) {
                cell.push_back(mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1)));
                cell.push_back(mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1)));
            } else {
                cell.push_back(mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)));
            }
            for (auto fh : cell)
                mesh.set_color(fh, palette[c]);
        }
    return mesh;
}

// Apart from a quad grid: a pentagon, a hexagon, a quad and a triangle on
// their own vertices, on a circle each.
PolyMesh polygons()
{
    PolyMesh mesh = grid<PolyMesh>(4, 3);
    const int sides[4] = {5, 6, 4, 3};
    for (int s = 0; s < 4; ++s) {
        std::vector<PolyMesh::VertexHandle> vh;
        for (int k = 0; k < sides[s]; ++k) {
            const float a = 2 * pi_f * float(k) / float(sides[s]);
            vh.push_back(mesh.add_vertex(Vec3f(10.0f + 3.0f * float(s) + std::cos(a), std::sin(a), 0.25f)));
            mesh.set_texcoord2D(vh.back(), Vec2f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a)));
        }
        mesh.set_color(mesh.add_face(vh), palette[size_t(s)]);
    }
    return mesh;
}

// A unit cube of six quads, outward.
PolyMesh cube()
{
    PolyMesh mesh;
    std::vector<PolyMesh::VertexHandle> v;
    for (int k = 0; k < 8; ++k)
        v.push_back(mesh.add_vertex(Vec3f(float(k & 1), float((k >> 1) & 1), float((k >> 2) & 1))));
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads)
        mesh.add_face(v[size_t(q[0])], v[size_t(q[1])], v[size_t(q[2])], v[size_t(q[3])]);
    return mesh;
}

// Two 3x2 strips of triangles meeting along x = 0 at `degrees` of bend.
TriMesh fold(float degrees)
{
    TriMesh mesh;
    const float a = degrees * pi_f / 180.0f;
    std::vector<TriMesh::VertexHandle> v;
    for (int j = 0; j < 3; ++j)
        for (int i = -2; i <= 2; ++i) {
            const float t = float(i);
            v.push_back(mesh.add_vertex(i <= 0 ? Vec3f(t, float(j), 0)
                                               : Vec3f(t * std::cos(a), float(j), t * std::sin(a))));
        }
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            const size_t c = size_t(5 * j + i);
            mesh.add_face(v[c], v[c + 1], v[c + 6]);
            mesh.add_face(v[c], v[c + 6], v[c + 5]);
        }
    return mesh;
}

// ---- comparisons ----------------------------------------------------------------

template <class M> std::vector<int> corners(const M& m, typename M::FaceHandle fh)
{
    std::vector<int> c;
    for (auto v : m.fv_range(fh))
        c.push_back(v.idx());
    return c;
}

// The same cycle of vertices, whichever corner each starts at.
bool same_cycle(std::vector<int> a, const std::vector<int>& b)
{
    if (a.size() != b.size())
        return false;
    for (size_t r = 0; r < a.size(); ++r) {
        if (a == b)
            return true;
        std::rotate(a.begin(), a.begin() + 1, a.end());
    }
    return false;
}

bool same_bits(const Vec3f& a, const Vec3f& b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// The triangles of `written` as the writer fans them: (v0, vk+1, vk+2).
template <class M> std::vector<std::pair<std::vector<int>, typename M::FaceHandle>> fans(const M& written)
{
    std::vector<std::pair<std::vector<int>, typename M::FaceHandle>> out;
    for (auto fh : written.faces()) {
        const std::vector<int> c = corners(written, fh);
        for (size_t k = 0; k + 2 < c.size(); ++k)
            out.push_back({{c[0], c[k + 1], c[k + 2]}, fh});
    }
    return out;
}

// A single-object round trip: vertices in order, triangles in fan order.
template <class W, class R> void check_round_trip(const W& written, const R& read, bool colors)
{
    CHECK_EQ_INT(read.n_vertices(), written.n_vertices());
    size_t exact = 0, uv = 0;
    for (auto vh : written.vertices()) {
        const typename R::VertexHandle rh(vh.idx());
        exact += same_bits(read.point(rh), written.point(vh));
        uv += read.texcoord2D(rh) == written.texcoord2D(vh);
    }
    CHECK_EQ_INT(exact, written.n_vertices());
    CHECK_EQ_INT(uv, written.n_vertices());
    const auto tris = fans(written);
    CHECK_EQ_INT(read.n_faces(), tris.size());
    size_t same = 0, colored = 0;
    for (size_t f = 0; f < tris.size() && f < read.n_faces(); ++f) {
        const typename R::FaceHandle rh{int(f)};
        same += same_cycle(corners(read, rh), tris[f].first);
        colored += colors && read.color(rh) == written.color(tris[f].second);
    }
    CHECK_EQ_INT(same, tris.size());
    CHECK_EQ_INT(colored, colors ? tris.size() : 0);
}

template <class M> bool write_ok(const M& mesh, const std::string& path, Options opt)
{
    const bool ok = OpenMesh::IO::write_mesh(mesh, path, opt);
    if (!ok)
        std::fprintf(stderr, "write_mesh %s failed\n", path.c_str());
    return ok;
}

// ---- cases ------------------------------------------------------------------

void check_registration()
{
    CASE_BEGIN;
    using OpenMesh::IO::IOManager;
    CHECK(lib3dsc::openmesh::register_io());
    CHECK(IOManager().can_write("3ds"));
    CHECK(IOManager().can_write("3DS"));
    CHECK(!IOManager().can_write("ds"));
    const auto& w = lib3dsc::openmesh::writer();
    CHECK(w.can_u_write("out.3ds"));
    CHECK(w.can_u_write("dir.v2/OUT.3DS"));
    CHECK(!w.can_u_write("out.ds"));
    CHECK(!w.can_u_write("out.3ds.tmp"));
    CHECK(IOManager().qt_write_filters().find("Autodesk 3D Studio ( *.3ds )") != std::string::npos);
    CASE_END("registration");
}

// A streambuf that takes bytes and refuses every seek, like a pipe.
class PipeBuf : public std::streambuf {
public:
    std::string bytes;
    unsigned seeks = 0;

protected:
    int_type overflow(int_type c) override
    {
        if (c != traits_type::eof())
            bytes.push_back(char(c));
        return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override
    {
        bytes.append(s, size_t(n));
        return n;
    }
    pos_type seekoff(off_type, std::ios_base::seekdir, std::ios_base::openmode) override
    {
        ++seeks;
        return pos_type(off_type(-1));
    }
    pos_type seekpos(pos_type, std::ios_base::openmode) override
    {
        ++seeks;
        return pos_type(off_type(-1));
    }
};

std::string as_string(const std::vector<uint8_t>& b)
{
    return std::string(b.begin(), b.end());
}

void check_trimesh(const std::string& work)
{
    CASE_BEGIN;
    const TriMesh mesh = grid<TriMesh>(7, 5);
    const std::string path = work + "/tri.3ds";
    CHECK(write_ok(mesh, path, attributes));
    TriMesh back;
    request_attributes(back);
    Options opt = attributes;
    CHECK(OpenMesh::IO::read_mesh(back, path, opt));
    CHECK(opt.vertex_has_texcoord() && opt.face_has_color());
    check_round_trip(mesh, back, true);

    // The file as the core sees it: one object named after the file, five
    // materials named by colour, the colours as floats.
    const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
    CHECK(ref.ok);
    CHECK_EQ_INT(ref.meshes.size(), 1);
    if (!ref.meshes.empty())
        CHECK_EQ_STR(ref.meshes[0].name.c_str(), "tri");
    CHECK_EQ_INT(ref.diffuse.size(), 5);
    CHECK(ref.diffuse.count("color_FF0000") && ref.diffuse.count("color_0080FF") &&
          ref.diffuse.count("color_112233") && ref.diffuse.count("color_FAFA05") &&
          ref.diffuse.count("color_000000"));
    if (ref.diffuse.count("color_0080FF")) {
        const auto& c = ref.diffuse.at("color_0080FF");
        CHECK_EQ_FLOAT(c[1], 128.0f / 255.0f);
    }
    CHECK(ref.meshes.empty() || ref.meshes[0].smoothing.empty());  // no normals asked for

    // A stream that cannot seek gets the bytes of a file of the same name
    // ("object", names.hpp's name for no name), through a length plan.
    PipeBuf pipe;
    std::ostream out(&pipe);
    CHECK(OpenMesh::IO::write_mesh(mesh, out, "3ds", attributes));
    CHECK_EQ_INT(pipe.seeks, 0);
    CHECK(write_ok(mesh, work + "/object.3ds", attributes));
    CHECK(pipe.bytes == as_string(om_test::read_bytes(work + "/object.3ds")));
    std::istringstream in(pipe.bytes);
    TriMesh from_stream;
    request_attributes(from_stream);
    opt = attributes;
    CHECK(OpenMesh::IO::read_mesh(from_stream, in, ".3ds", opt));
    check_round_trip(mesh, from_stream, true);
    CASE_END("TriMesh with UVs and face colours: file and pipe");
}

void check_polymesh(const std::string& work)
{
    CASE_BEGIN;
    const PolyMesh mesh = polygons();
    size_t triangles = 0;
    for (auto fh : mesh.faces())
        triangles += mesh.valence(fh) - 2;
    CHECK_EQ_INT(triangles, 6 * 2 + (3 + 4 + 2 + 1));
    const std::string path = work + "/poly.3ds";
    Capture log(omlog());
    CHECK(write_ok(mesh, path, attributes));
    CHECK(log.has("[3DSWriter] : 9 polygons of more than 3 sides were written as fans of triangles"));
    PolyMesh back;
    request_attributes(back);
    Options opt = attributes;
    CHECK(OpenMesh::IO::read_mesh(back, path, opt));
    CHECK_EQ_INT(back.n_faces(), triangles);
    check_round_trip(mesh, back, true);

    // The fans' diagonals are hidden edges; the polygons' own edges are not.
    const std::vector<uint8_t> bytes = om_test::read_bytes(path);
    lib3dsc_parser p;
    struct Flags {
        std::vector<uint16_t> flags;
    } got;
    lib3dsc_init(&p, nullptr, [](void* user, const lib3dsc_event* ev) {
        if (ev->type == LIB3DSC_EV_ARRAY && ev->chunk->id == LIB3DSC_CHUNK_FACE_ARRAY)
            for (uint32_t i = 0; i < ev->u.array.count; ++i)
                static_cast<Flags*>(user)->flags.push_back(ev->u.array.data.u16[4 * i + 3]);
        return LIB3DSC_CONTINUE;
    }, &got);
    CHECK_EQ_INT(lib3dsc_parse_buffer(&p, bytes.data(), bytes.size()), LIB3DSC_OK);
    // grid quads: (AB BC) then (BC CA); pentagon: AB+BC, BC, BC+CA
    const uint16_t want[] = {6, 3, 6, 3, 6, 3, 6, 3, 6, 3, 6, 3, 6, 2, 3, 6, 2, 2, 3, 6, 3, 7};
    CHECK_EQ_INT(got.flags.size(), sizeof want / sizeof want[0]);
    CHECK(got.flags.size() == sizeof want / sizeof want[0] &&
          std::equal(got.flags.begin(), got.flags.end(), want));
    CASE_END("PolyMesh: polygons fanned, sum(n-2) triangles, hidden diagonals");
}

void check_float_colors(const std::string& work)
{
    CASE_BEGIN;
    FloatTriMesh mesh;
    mesh.request_face_colors();
    std::vector<FloatTriMesh::VertexHandle> v;
    for (int k = 0; k < 4; ++k)
        v.push_back(mesh.add_vertex(Vec3f(float(k & 1), float(k >> 1), 0)));
    // OpenMesh 9's exporter compiles for Vec4f colours, not Vec3f ones.
    const OpenMesh::Vec4f a(0.1f, 0.2f, 0.3f, 1), b(0.1001f, 0.2f, 0.3f, 1);  // both 1A 33 4D
    mesh.set_color(mesh.add_face(v[0], v[1], v[3]), a);
    mesh.set_color(mesh.add_face(v[0], v[3], v[2]), b);
    const std::string path = work + "/float.3ds";
    CHECK(write_ok(mesh, path, Options::FaceColor));
    const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
    CHECK(ref.diffuse.count("color_1A334D") && ref.diffuse.count("color_1A334D~2"));
    FloatTriMesh back;
    back.request_face_colors();
    Options opt = Options::FaceColor;
    CHECK(OpenMesh::IO::read_mesh(back, path, opt));
    CHECK_EQ_INT(back.n_faces(), 2);
    if (back.n_faces() == 2) {
        CHECK(back.color(FloatTriMesh::FaceHandle(0)) == a);  // bit for bit
        CHECK(back.color(FloatTriMesh::FaceHandle(1)) == b);
    }
    CASE_END("float colours exact, names kept apart");
}

// Masks of every triangle of a written file's only object.
std::vector<uint32_t> masks_of(const std::string& path)
{
    const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
    return ref.meshes.size() == 1 ? ref.meshes[0].smoothing : std::vector<uint32_t>{0xDEAD};
}

template <class M> Vec3f corner_normal(const M& mesh, typename M::HalfedgeHandle h)
{
    return mesh.normal(h);
}

void check_smoothing(const std::string& work)
{
    CASE_BEGIN;
    // The cube: six patches, a bit each, sides that share a vertex apart.
    PolyMesh box = cube();
    box.request_face_normals();
    box.update_face_normals();
    const std::string path = work + "/cube.3ds";
    CHECK(write_ok(box, path, Options::FaceNormal));
    const std::vector<uint32_t> m = masks_of(path);
    CHECK_EQ_INT(m.size(), 12);
    if (m.size() == 12) {
        std::set<uint32_t> bits;
        for (size_t s = 0; s < 6; ++s) {
            CHECK(m[2 * s] == m[2 * s + 1] && m[2 * s] != 0 && (m[2 * s] & (m[2 * s] - 1)) == 0);
            bits.insert(m[2 * s]);
        }
        // opposite sides (0-1, 2-3, 4-5) may share; neighbours may not
        for (size_t s = 0; s < 6; ++s)
            for (size_t t = 0; t < 6; ++t)
                if (s != t && s / 2 != t / 2)
                    CHECK(m[2 * s] != m[2 * t]);
        CHECK_EQ_INT(bits.size(), 3);  // greedy: 1, 2, 4 paired with the opposite sides
    }
    // Read back with normals: every corner is flat.
    TriMesh back;
    back.request_vertex_normals();
    back.request_halfedge_normals();
    back.request_face_normals();
    Options opt = Options::VertexNormal;
    CHECK(OpenMesh::IO::read_mesh(back, path, opt));
    CHECK(opt.vertex_has_normal());
    back.update_face_normals();
    size_t flat = 0;
    for (auto fh : back.faces())
        for (auto h : back.fh_range(fh))
            flat += (back.normal(h) - back.normal(fh)).norm() < 1e-6f;
    CHECK_EQ_INT(flat, 36);

    // Folds: under the crease one group, over it two that do not meet.
    struct Want {
        float bend;
        double crease;
        bool one_group;
    } wants[] = {{30, 45, true}, {90, 45, false}, {90, 100, true}, {10, 5, false}};
    for (const Want& w : wants) {
        TriMesh f = fold(w.bend);
        f.request_vertex_normals();
        f.request_face_normals();
        f.update_normals();
        lib3dsc::openmesh::writer().set_crease_angle(w.crease);
        const std::string fp = work + "/fold.3ds";
        CHECK(write_ok(f, fp, Options::VertexNormal));
        const std::vector<uint32_t> fm = masks_of(fp);
        CHECK_EQ_INT(fm.size(), 16);
        if (fm.size() != 16)
            continue;
        // faces 0,1 and 8,9 are left of the fold in their rows (cells 0 and 1)
        const uint32_t left = fm[0], right = fm[4];
        for (size_t k = 0; k < 16; ++k)
            CHECK(fm[k] == ((k % 8) < 4 ? left : right));
        CHECK(left != 0 && right != 0);
        CHECK(w.one_group ? left == right : (left & right) == 0);
        // what the reader makes of it: one normal per vertex on the fold, or two
        TriMesh rb;
        rb.request_vertex_normals();
        rb.request_halfedge_normals();
        Options ro = Options::VertexNormal;
        CHECK(OpenMesh::IO::read_mesh(rb, fp, ro));
        std::set<std::array<float, 3>> at_fold;
        for (auto h : rb.halfedges())
            if (!rb.is_boundary(h) && rb.to_vertex_handle(h).idx() == 7) {  // (0, 1, 0): on the fold
                const Vec3f n = rb.normal(h);
                at_fold.insert({{n[0], n[1], n[2]}});
            }
        CHECK_EQ_INT(at_fold.size(), w.one_group ? 1 : 2);
    }
    lib3dsc::openmesh::writer().set_crease_angle(45);

    // No normals asked for: no smoothing chunk.
    CHECK(write_ok(box, path, Options()));
    CHECK(masks_of(path).empty());
    CASE_END("smoothing groups from normals and the crease angle");
}

// 34 triangles around one vertex, each on its own other two vertices: 34
// patches that all touch, so two find the 32 bits taken.
void check_smoothing_overflow(const std::string& work)
{
    CASE_BEGIN;
    TriMesh mesh;
    const auto centre = mesh.add_vertex(Vec3f(0, 0, 0));
    for (int k = 0; k < 34; ++k) {
        const float a = 2 * pi_f * float(k) / 34.0f, b = a + 0.1f;
        const auto p = mesh.add_vertex(Vec3f(std::cos(a), std::sin(a), 0));
        const auto q = mesh.add_vertex(Vec3f(std::cos(b), std::sin(b), 0));
        mesh.add_face(centre, p, q);
    }
    mesh.request_vertex_normals();
    mesh.request_face_normals();
    mesh.update_normals();
    const std::string path = work + "/overflow.3ds";
    Capture log(omlog());
    CHECK(write_ok(mesh, path, Options::VertexNormal));
    CHECK(log.has("2 smooth patches found all 32 smoothing groups taken around them and were written flat"));
    const std::vector<uint32_t> m = masks_of(path);
    CHECK_EQ_INT(m.size(), 34);
    for (size_t k = 0; k < m.size(); ++k)
        CHECK_EQ_INT(m[k], k < 32 ? (1u << k) : 0u);
    CASE_END("more than 32 touching patches");
}

void check_options_and_errors(const std::string& work)
{
    CASE_BEGIN;
    TriMesh bare = grid<TriMesh>(3, 3);
    bare.release_face_colors();
    const std::string path = work + "/refused.3ds";
    std::remove(path.c_str());
    {
        Capture err(omerr());
        CHECK(!OpenMesh::IO::write_mesh(bare, path, attributes));
        CHECK(err.has("[3DSWriter] : " + path + ": the mesh has no face colours to write"));
        CHECK(!file_exists(path));
    }
    {
        // Vertex colours are present and asked for, but .3ds has no place for them.
        bare.request_vertex_colors();
        Capture log(omlog());
        CHECK(write_ok(bare, path, Options(Options::VertexColor) + Options::VertexTexCoord));
        CHECK(log.has("[3DSWriter] : vertex colours are not written (.3ds has no place for them)"));
        const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
        CHECK(ref.ok && ref.uv_count() == 9 && ref.diffuse.empty());
    }
    {
        // The core refuses a part it cannot split: its message, offset and path.
        TriMesh points;
        for (int k = 0; k < 70000; ++k)
            points.add_vertex(Vec3f(float(k), 0, 0));
        Capture err(omerr());
        CHECK(!OpenMesh::IO::write_mesh(points, path));
        CHECK(err.has("[3DSWriter] : " + path + ": offset "));
        CHECK(err.has(": 4D4D/3D3D: over 65535 vertices and no faces to split them by"));
        CHECK(!file_exists(path));
        PipeBuf pipe;
        std::ostream out(&pipe);
        CHECK(!OpenMesh::IO::write_mesh(points, out, "3ds"));
        CHECK(err.has("[3DSWriter] : offset "));
        CHECK(pipe.bytes.empty());  // the refusal came in the recording pass
    }
    {
        std::ostringstream broken;
        broken.setstate(std::ios::badbit);
        Capture err(omerr());
        CHECK(!OpenMesh::IO::write_mesh(bare, broken, "3ds"));
        CHECK(err.has("[3DSWriter] : cannot write to the stream"));
        Capture err2(omerr());
        CHECK(!OpenMesh::IO::write_mesh(bare, work + "/no/such/dir/x.3ds"));
        CHECK(err2.has("cannot create '" + work + "/no/such/dir/x.3ds': No such file or directory"));
    }
    {
        // Deleted faces are not written; an empty mesh is a file without objects.
        TriMesh g = grid<TriMesh>(3, 3);
        g.request_face_status();
        g.request_edge_status();
        g.request_vertex_status();
        g.delete_face(TriMesh::FaceHandle(0), false);
        CHECK(write_ok(g, path, Options()));
        TriMesh back;
        CHECK(OpenMesh::IO::read_mesh(back, path));
        CHECK_EQ_INT(back.n_faces(), 7);
        CHECK(write_ok(TriMesh(), path, Options()));
        const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
        CHECK(ref.ok && ref.meshes.empty());
    }
    CASE_END("options and errors");
}

int run_api(const std::string& work)
{
    check_registration();
    check_trimesh(work);
    check_polymesh(work);
    check_float_colors(work);
    check_smoothing(work);
    check_smoothing_overflow(work);
    check_options_and_errors(work);
    return tk_finish("openmesh write api");
}

// ---- the split mesh -------------------------------------------------------------

constexpr int big_side = 388;  // 150544 vertices, 299538 triangles

std::array<float, 3> key(const Vec3f& p)
{
    return {{p[0], p[1], p[2]}};
}

int run_big(const std::string& work)
{
    CASE_BEGIN;
    const TriMesh mesh = grid<TriMesh>(big_side, big_side, true);
    CHECK_EQ_INT(mesh.n_vertices(), 150544);
    const std::string path = work + "/big.3ds";
    Capture log(omlog());
    CHECK(write_ok(mesh, path, attributes));
    CHECK(log.has("150544 vertices and 299538 triangles: written as objects big.1, big.2, ..."));

    // The core's view: five objects within the limits, named in order.
    const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
    CHECK(ref.ok);
    CHECK(ref.meshes.size() >= 3);
    size_t faces = 0;
    for (size_t i = 0; i < ref.meshes.size(); ++i) {
        const RefMesh& m = ref.meshes[i];
        // A named string: CHECK_EQ_STR keeps the pointers past the statement
        // that makes them, so a temporary's would dangle.
        const std::string want_name = "big." + std::to_string(i + 1);
        CHECK_EQ_STR(m.name.c_str(), want_name.c_str());
        CHECK(m.vertex_count() <= 65535 && m.faces.size() <= 65535 && !m.faces.empty());
        CHECK_EQ_INT(m.uvs.size(), 2 * m.vertex_count());
        faces += m.faces.size();
    }
    CHECK_EQ_INT(faces, 299538);
    std::printf("big.3ds: %zu objects, %zu vertices written (%zu in the mesh), %zu bytes\n",
                ref.meshes.size(), ref.vertex_count(), mesh.n_vertices(), om_test::read_bytes(path).size());

    // Read back as one mesh: the same positions, and face f on the same
    // three points with the same UVs and colour.
    TriMesh back;
    request_attributes(back);
    Options opt = attributes;
    CHECK(OpenMesh::IO::read_mesh(back, path, opt));
    CHECK_EQ_INT(back.n_faces(), mesh.n_faces());
    CHECK_EQ_INT(back.n_vertices(), ref.vertex_count());
    std::set<std::array<float, 3>> want, got;
    for (auto vh : mesh.vertices())
        want.insert(key(mesh.point(vh)));
    for (auto vh : back.vertices())
        got.insert(key(back.point(vh)));
    CHECK(want == got);
    size_t same = 0;
    for (size_t f = 0; f < mesh.n_faces() && f < back.n_faces(); ++f) {
        const TriMesh::FaceHandle a{int(f)};
        std::vector<std::pair<std::array<float, 3>, Vec2f>> ca, cb;
        for (auto v : mesh.fv_range(a))
            ca.emplace_back(key(mesh.point(v)), mesh.texcoord2D(v));
        for (auto v : back.fv_range(a))
            cb.emplace_back(key(back.point(v)), back.texcoord2D(v));
        bool match = false;
        for (int r = 0; r < 3 && !match; ++r) {
            match = ca == cb;
            std::rotate(cb.begin(), cb.begin() + 1, cb.end());
        }
        same += match && mesh.color(a) == back.color(a);
    }
    CHECK_EQ_INT(same, mesh.n_faces());
    CASE_END("150k-vertex grid split and reassembled");
    return tk_finish("openmesh write big");
}

// ---- files for the peer readers ---------------------------------------------------

template <class M>
void peer_file(std::ofstream& manifest, bool& first, const std::string& work, const std::string& name,
               const M& mesh, Options opt)
{
    const std::string path = work + "/" + name + ".3ds";
    size_t triangles = 0;
    for (auto fh : mesh.faces())
        triangles += mesh.valence(fh) - 2;
    CHECK(write_ok(mesh, path, opt));
    const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
    manifest << (first ? "" : ",\n") << "{\"file\": \"" << path << "\", \"triangles\": " << triangles
             << ", \"mesh_vertices\": " << mesh.n_vertices() << ", \"file_vertices\": " << ref.vertex_count()
             << ", \"objects\": " << ref.meshes.size() << ", \"uvs\": " << (opt.vertex_has_texcoord() ? 1 : 0)
             << ", \"materials\": {";
    bool first_material = true;
    for (const auto& [material, rgb] : ref.diffuse) {
        manifest << (first_material ? "" : ", ") << "\"" << material << "\": [" << rgb[0] << ", " << rgb[1]
                 << ", " << rgb[2] << "]";
        first_material = false;
    }
    manifest << "}}";
    first = false;
}

int run_peers(const std::string& work)
{
    std::ofstream manifest(work + "/manifest.json");
    manifest.precision(9);
    manifest << "[\n";
    bool first = true;
    peer_file(manifest, first, work, "tri", grid<TriMesh>(7, 5), attributes);
    peer_file(manifest, first, work, "poly", polygons(), attributes);
    PolyMesh box = cube();
    box.request_face_normals();
    box.update_face_normals();
    peer_file(manifest, first, work, "cube", box, Options::FaceNormal);
    peer_file(manifest, first, work, "big", grid<TriMesh>(big_side, big_side, true), attributes);
    manifest << "\n]\n";
    manifest.close();
    CHECK(manifest.good());
    return tk_finish("openmesh write peers");
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "";
    if (argc == 3 && mode == "api")
        return run_api(argv[2]);
    if (argc == 3 && mode == "big")
        return run_big(argv[2]);
    if (argc == 3 && mode == "peers")
        return run_peers(argv[2]);
    std::fprintf(stderr, "usage: test_om_write api|big|peers WORKDIR\n");
    return 2;
}
