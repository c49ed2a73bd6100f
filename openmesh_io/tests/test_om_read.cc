// SPDX-License-Identifier: BSD-3-Clause
// Tests of the OpenMesh reader against the core's own events and against
// OpenMesh's OBJ reader given the same geometry.
//
//   test_om_read file FILE.3ds WORKDIR   one data file, TriMesh and PolyMesh
//   test_om_read damaged BAD GOOD WORKDIR  a file the core rejects, then a good one
//   test_om_read api WORKDIR             registration, options, hand-made files
//   test_om_read placed DATA_DIR FILE    keyframer placement (PlaceSettings)
//   test_om_read dialect ORIGINAL DIALECT  a dialect file's normals against its original's
// Placement: as stored (the reader's default) in every mode but "placed".
#include "reference.hpp"
#include "support.hpp"

#include "lib3dsc/openmesh.hpp"

#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/Utils/color_cast.hh>
#include <OpenMesh/Tools/Utils/MeshCheckerT.hh>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace om_test;

const Options with_normals = attributes + Options::VertexNormal;

template <class M> void request_all(M& mesh)
{
    mesh.request_vertex_texcoords2D();
    mesh.request_face_colors();
    mesh.request_vertex_normals();
    mesh.request_halfedge_normals();
}


Vec3f raw_point(const RefMesh& m, size_t v)
{
    return Vec3f(m.points[3 * v], m.points[3 * v + 1], m.points[3 * v + 2]);
}

Vec3f raw_face_normal(const RefMesh& m, size_t f)
{
    const auto& t = m.faces[f];
    const Vec3f a = raw_point(m, t[0]), b = raw_point(m, t[1]), c = raw_point(m, t[2]);
    return OpenMesh::cross(b - a, c - a);
}

OpenMesh::Vec3uc expected_color(const std::array<float, 3>& c)
{
    return OpenMesh::color_cast<OpenMesh::Vec3uc>(Vec3f(c[0], c[1], c[2]));
}

bool near(const Vec3f& a, const Vec3f& b, float tol)
{
    return (a - b).norm() <= tol;
}

// Where the reference's vertices and faces are in an OpenMesh mesh.  The
// reader adds each object's vertices, then its faces; a face the importer
// puts on copies of its vertices appends three consecutive vertices there,
// so later objects start further on.
template <class M> struct Layout {
    struct Corner3 {
        const RefMesh* mesh;
        size_t face;                          // in the reference mesh
        typename M::FaceHandle fh;
        typename M::HalfedgeHandle h[3];      // h[k] points at corner k
        bool copied;
    };
    std::vector<size_t> base;                 // per reference mesh: its first vertex
    std::vector<Corner3> faces;               // every face added, in order
    std::vector<int> copy_of;                 // per vertex: the original a copy copies, or -1
    std::vector<const RefMesh*> owner;        // per vertex: the reference mesh it comes from
    bool has_uv(size_t v) const { return owner[v] && !owner[v]->uvs.empty(); }
    bool complete = false;                    // every face and vertex accounted for
};

// Rotate fh's halfedges so that the k-th points at raw corner k; false if
// the face is neither on the mesh's own vertices nor on fresh copies.
template <class M>
bool find_corners(const M& mesh, typename Layout<M>::Corner3& c, size_t base)
{
    std::vector<typename M::HalfedgeHandle> h;
    for (auto he : mesh.fh_range(c.fh))
        h.push_back(he);
    if (h.size() != 3)
        return false;
    const auto& t = c.mesh->faces[c.face];
    for (size_t r = 0; r < 3; ++r) {
        bool original = true, copied = true;
        const int first = mesh.to_vertex_handle(h[r]).idx();
        for (size_t k = 0; k < 3; ++k) {
            const int v = mesh.to_vertex_handle(h[(r + k) % 3]).idx();
            original = original && size_t(v) == base + t[k];
            copied = copied && v == first + int(k) && size_t(first) >= base + c.mesh->vertex_count();
        }
        if (original || copied) {
            for (size_t k = 0; k < 3; ++k)
                c.h[k] = h[(r + k) % 3];
            c.copied = copied && !original;
            return true;
        }
    }
    return false;
}

template <class M> Layout<M> layout_of(const M& mesh, const RefFile& ref)
{
    Layout<M> L;
    L.copy_of.assign(mesh.n_vertices(), -1);
    L.owner.assign(mesh.n_vertices(), nullptr);
    size_t next = 0, base = 0;
    bool matched = true;
    for (const RefMesh& m : ref.meshes) {
        L.base.push_back(base);
        size_t copies = 0;
        for (size_t f = 0; f < m.faces.size(); ++f) {
            if (RefFile::skipped(m, f))
                continue;
            typename Layout<M>::Corner3 c;
            c.mesh = &m;
            c.face = f;
            c.fh = typename M::FaceHandle(int(next++));
            c.copied = false;
            if (next > mesh.n_faces() || !find_corners(mesh, c, base)) {
                matched = false;
                continue;
            }
            if (c.copied) {
                for (size_t k = 0; k < 3; ++k)
                    L.copy_of[size_t(mesh.to_vertex_handle(c.h[k]).idx())] = int(base + m.faces[f][k]);
                ++copies;
            }
            L.faces.push_back(c);
        }
        const size_t end = std::min(base + m.vertex_count() + 3 * copies, mesh.n_vertices());
        for (size_t v = base; v < end; ++v)
            L.owner[v] = &m;
        base += m.vertex_count() + 3 * copies;
    }
    L.complete = matched && next == mesh.n_faces() && base == mesh.n_vertices();
    CHECK(L.complete);
    return L;
}

// OpenMesh's own importer given the reference's lists in the reader's
// order (each object's vertices, then its faces): the connectivity the
// reader must give, halfedge for halfedge.
template <class M> M importer_mesh(const RefFile& ref)
{
    M out;
    OpenMesh::IO::ImporterT<M> importer(out);
    for (const RefMesh& m : ref.meshes) {
        const size_t base = out.n_vertices();
        for (size_t v = 0; v < m.vertex_count(); ++v)
            importer.add_vertex(raw_point(m, v));
        for (size_t f = 0; f < m.faces.size(); ++f) {
            if (RefFile::skipped(m, f))
                continue;
            OpenMesh::IO::BaseImporter::VHandles corners;
            for (size_t k = 0; k < 3; ++k)
                corners.emplace_back(int(base + m.faces[f][k]));
            importer.add_face(corners);
        }
    }
    return out;
}

// How many handles differ between two meshes' connectivity (every
// halfedge's vertex, next, previous and face; every vertex's and face's
// halfedge), or the count of all if the sizes differ.
template <class M> size_t connectivity_differences(const M& a, const M& b)
{
    if (a.n_vertices() != b.n_vertices() || a.n_edges() != b.n_edges() || a.n_faces() != b.n_faces())
        return a.n_halfedges() + b.n_halfedges() + 1;
    size_t differ = 0;
    for (auto h : a.halfedges()) {
        differ += a.to_vertex_handle(h) != b.to_vertex_handle(h);
        differ += a.next_halfedge_handle(h) != b.next_halfedge_handle(h);
        differ += a.prev_halfedge_handle(h) != b.prev_halfedge_handle(h);
        differ += a.face_handle(h) != b.face_handle(h);
    }
    for (auto v : a.vertices())
        differ += a.halfedge_handle(v) != b.halfedge_handle(v);
    for (auto f : a.faces())
        differ += a.halfedge_handle(f) != b.halfedge_handle(f);
    return differ;
}

// Positions as stored, texture coordinates and face colours as the file has them.
template <class M> void check_against_file(const M& mesh, const RefFile& ref, const Options& got)
{
    const Layout<M> L = layout_of(mesh, ref);
    if (!L.complete)
        return;
    size_t mismatched_points = 0, mismatched_uvs = 0, mismatched_colors = 0;
    bool any_color = false;
    for (size_t k = 0; k < ref.meshes.size(); ++k) {
        const RefMesh& m = ref.meshes[k];
        for (size_t i = 0; i < m.vertex_count(); ++i) {
            const typename M::VertexHandle vh{int(L.base[k] + i)};
            mismatched_points += mesh.point(vh) != raw_point(m, i);
            if (got.vertex_has_texcoord() && !m.uvs.empty())
                mismatched_uvs += mesh.texcoord2D(vh) != OpenMesh::Vec2f(m.uvs[2 * i], m.uvs[2 * i + 1]);
        }
    }
    for (const auto& c : L.faces) {
        const RefMesh& m = *c.mesh;
        for (size_t k = 0; k < 3; ++k) {
            const auto vh = mesh.to_vertex_handle(c.h[k]);
            const size_t raw = m.faces[c.face][k];
            mismatched_points += mesh.point(vh) != raw_point(m, raw);
            if (got.vertex_has_texcoord() && !m.uvs.empty())
                mismatched_uvs += mesh.texcoord2D(vh) != OpenMesh::Vec2f(m.uvs[2 * raw], m.uvs[2 * raw + 1]);
        }
        if (const auto* color = ref.face_color(m, c.face)) {
            any_color = true;
            mismatched_colors += mesh.color(c.fh) != expected_color(*color);
        }
    }
    CHECK_EQ_INT(mismatched_points, 0);
    CHECK_EQ_INT(mismatched_uvs, 0);
    CHECK_EQ_INT(mismatched_colors, 0);
    CHECK_EQ_INT(got.vertex_has_texcoord(), ref.uv_count() > 0);
    CHECK_EQ_INT(got.face_has_color(), any_color);
}

// The mesh equals what OpenMesh's OBJ reader makes of the same lists.  The
// OBJ reader adds every vertex before any face, so its copies for
// non-manifold faces come after all the file's vertices; vertex numbers are
// compared through that renumbering.
template <class M> void check_against_obj(const M& mesh, const M& obj, const RefFile& ref)
{
    CHECK_EQ_INT(mesh.n_vertices(), obj.n_vertices());
    CHECK_EQ_INT(mesh.n_faces(), obj.n_faces());
    CHECK_EQ_INT(mesh.n_edges(), obj.n_edges());
    const Layout<M> L = layout_of(mesh, ref);
    if (!L.complete || mesh.n_vertices() != obj.n_vertices() || mesh.n_faces() != obj.n_faces())
        return;
    std::vector<int> to_obj(mesh.n_vertices(), -1);
    size_t raw_base = 0, next_copy = ref.vertex_count();
    for (size_t k = 0; k < ref.meshes.size(); ++k) {
        for (size_t i = 0; i < ref.meshes[k].vertex_count(); ++i)
            to_obj[L.base[k] + i] = int(raw_base + i);
        raw_base += ref.meshes[k].vertex_count();
    }
    for (size_t v = 0; v < to_obj.size(); ++v)
        if (L.copy_of[v] >= 0)
            to_obj[v] = int(next_copy++);
    size_t mismatched_points = 0, mismatched_faces = 0, mismatched_uvs = 0, mismatched_colors = 0;
    for (auto vh : mesh.vertices()) {
        const typename M::VertexHandle ov{to_obj[size_t(vh.idx())]};
        mismatched_points += mesh.point(vh) != obj.point(ov);
        // OBJ sets texture coordinates on the file's vertices, through face corners
        if (L.copy_of[size_t(vh.idx())] < 0 && !obj.is_isolated(ov) && L.has_uv(size_t(vh.idx())))
            mismatched_uvs += mesh.texcoord2D(vh) != obj.texcoord2D(ov);
    }
    for (const auto& c : L.faces) {
        std::vector<int> a, b;
        for (auto vh : mesh.fv_range(c.fh))
            a.push_back(to_obj[size_t(vh.idx())]);
        for (auto vh : obj.fv_range(c.fh))
            b.push_back(vh.idx());
        mismatched_faces += a != b;
        if (ref.face_color(*c.mesh, c.face))
            mismatched_colors += mesh.color(c.fh) != obj.color(c.fh);
    }
    CHECK_EQ_INT(mismatched_points, 0);
    CHECK_EQ_INT(mismatched_faces, 0);
    CHECK_EQ_INT(mismatched_uvs, 0);
    CHECK_EQ_INT(mismatched_colors, 0);
}

// Smoothing-group normals: flat for group 0, one normal per group at a
// vertex, unit length; the vertex normal is that normal where only one
// normal meets.  Faces on copies carry their corner normals on the copies:
// OpenMesh's importer gives their halfedges none.
template <class M> void check_normals(const M& mesh, const RefFile& ref)
{
    const Layout<M> L = layout_of(mesh, ref);
    if (!L.complete)
        return;
    std::map<size_t, std::vector<std::pair<uint32_t, Vec3f>>> at_vertex;
    size_t flat = 0, bad_flat = 0, bad_length = 0;
    for (const auto& c : L.faces) {
        const RefMesh& m = *c.mesh;
        const uint32_t mask = c.face < m.smoothing.size() ? m.smoothing[c.face] : 0;
        const Vec3f fn = raw_face_normal(m, c.face);
        for (size_t k = 0; k < 3; ++k) {
            const auto vh = mesh.to_vertex_handle(c.h[k]);
            const Vec3f n = c.copied ? mesh.normal(vh) : mesh.normal(c.h[k]);
            const float len = n.norm();
            bad_length += !(std::fabs(len - 1.0f) < 1e-4f || len == 0.0f);
            if (mask == 0 && fn.norm() > 0.0f) {
                ++flat;
                bad_flat += !near(n, fn.normalized(), 1e-5f);
            }
            // a copy stands for its original here
            const int original = L.copy_of[size_t(vh.idx())];
            at_vertex[original >= 0 ? size_t(original) : size_t(vh.idx())].emplace_back(mask, n);
        }
    }
    CHECK_EQ_INT(bad_length, 0);
    CHECK_EQ_INT(bad_flat, 0);
    size_t split = 0, bad_group = 0, bad_vertex = 0;
    for (const auto& [v, list] : at_vertex) {
        bool one_normal = true;
        for (size_t i = 0; i < list.size(); ++i)
            for (size_t j = i + 1; j < list.size(); ++j) {
                if (list[i].first & list[j].first)
                    bad_group += list[i].second != list[j].second;
                one_normal = one_normal && list[i].second == list[j].second;
            }
        split += !one_normal;
        if (one_normal)
            bad_vertex += !near(mesh.normal(typename M::VertexHandle(int(v))), list[0].second, 1e-6f);
    }
    CHECK_EQ_INT(bad_group, 0);
    CHECK_EQ_INT(bad_vertex, 0);
    std::printf("  normals: %zu flat corners, %zu vertices in faces (%zu with several normals)\n",
                flat, at_vertex.size(), split);
}

// Path and stream reads agree on everything the reader sets.
template <class M> bool same_mesh(const M& a, const M& b, const RefFile& ref)
{
    if (a.n_vertices() != b.n_vertices() || a.n_faces() != b.n_faces())
        return false;
    const Layout<M> L = layout_of(a, ref);
    bool same = L.complete;
    for (auto vh : a.vertices())
        same = same && a.point(vh) == b.point(vh) && a.normal(vh) == b.normal(vh) &&
               (!L.has_uv(size_t(vh.idx())) || a.texcoord2D(vh) == b.texcoord2D(vh));
    for (const auto& c : L.faces) {
        for (size_t k = 0; k < 3; ++k)
            same = same && a.to_vertex_handle(c.h[k]) == b.to_vertex_handle(c.h[k]) &&
                   (c.copied || a.normal(c.h[k]) == b.normal(c.h[k]));
        if (ref.face_color(*c.mesh, c.face))
            same = same && a.color(c.fh) == b.color(c.fh);
    }
    return same;
}

template <class M>
void check_file(const char* kind, const std::string& path, const RefFile& ref,
                const std::string& obj_path)
{
    CASE_BEGIN;
    M mesh, obj, streamed, normals;
    request_all(mesh);
    request_all(obj);
    request_all(streamed);
    request_all(normals);

    Options got = attributes;
    CHECK(OpenMesh::IO::read_mesh(mesh, path, got));
    check_against_file(mesh, ref, got);
    const M oracle = importer_mesh<M>(ref);
    CHECK_EQ_INT(connectivity_differences(mesh, oracle), 0);

    Options obj_got = attributes;
    CHECK(OpenMesh::IO::read_mesh(obj, obj_path, obj_got));
    check_against_obj(mesh, obj, ref);

    Options normals_got = with_normals;
    CHECK(OpenMesh::IO::read_mesh(normals, path, normals_got));
    CHECK_EQ_INT(normals_got.vertex_has_normal(), normals.n_faces() > 0);
    check_normals(normals, ref);
    CHECK_EQ_INT(connectivity_differences(normals, oracle), 0);

    // Vertex normals without halfedge normals: the same mesh, the same normals.
    M vertex_normals;
    vertex_normals.request_vertex_normals();
    Options vertex_normals_got = with_normals;
    CHECK(OpenMesh::IO::read_mesh(vertex_normals, path, vertex_normals_got));
    CHECK(vertex_normals_got == normals_got);
    CHECK_EQ_INT(connectivity_differences(vertex_normals, oracle), 0);
    if (vertex_normals.n_vertices() == normals.n_vertices()) {
        size_t other_normal = 0;
        for (auto vh : normals.vertices())
            other_normal += vertex_normals.normal(vh) != normals.normal(vh);
        CHECK_EQ_INT(other_normal, 0);
    }

    std::ifstream in(path, std::ios::binary);
    Options stream_got = with_normals;
    CHECK(OpenMesh::IO::read_mesh(streamed, in, ".3ds", stream_got));
    CHECK(stream_got == normals_got);
    CHECK(same_mesh(streamed, normals, ref));

    std::printf("  %s: %zu vertices, %zu faces (file: %zu vertices, %zu uvs), options %s%s%s\n",
                kind, mesh.n_vertices(), mesh.n_faces(), ref.vertex_count(), ref.uv_count(),
                got.vertex_has_texcoord() ? "VertexTexCoord " : "",
                got.face_has_color() ? "FaceColor " : "",
                normals_got.vertex_has_normal() ? "VertexNormal" : "");
    CASE_END(kind);
}

std::string file_stem(const std::string& path)
{
    std::string s = path.substr(path.find_last_of('/') + 1);
    for (char& c : s)
        if (c == '.' || c == ' ')
            c = '_';
    return s;
}

int run_file(const std::string& path, const std::string& work)
{
    const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
    CHECK(ref.ok);
    const std::string obj = om_test::write_obj(ref, work + "/" + file_stem(path));
    CHECK(!obj.empty());
    check_file<TriMesh>("TriMesh", path, ref, obj);
    check_file<PolyMesh>("PolyMesh", path, ref, obj);
    return tk_finish(path.c_str());
}

// The core's message reaches omerr(), read_mesh returns false and reports
// nothing read, by path and by stream.
void expect_rejected(const std::string& path, const std::string& core_message)
{
    CASE_BEGIN;
    TriMesh mesh;
    request_all(mesh);
    {
        Capture err(omerr());
        Options opt = attributes;
        CHECK(!OpenMesh::IO::read_mesh(mesh, path, opt));
        CHECK(!opt.vertex_has_texcoord() && !opt.face_has_color());
        CHECK(err.has("[3DSReader] : " + path + ": " + core_message));
        std::printf("  omerr: %s", err.str().c_str());
    }
    {
        Capture err(omerr());
        std::ifstream in(path, std::ios::binary);
        Options opt = attributes;
        CHECK(!OpenMesh::IO::read_mesh(mesh, in, "3ds", opt));
        CHECK(err.has("[3DSReader] : " + core_message));
    }
    CASE_END(path.c_str());
}

void write_bytes(const std::string& path, const uint8_t* data, size_t size)
{
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

int run_damaged(const std::string& bad, const std::string& good, const std::string& work)
{
    const RefFile bad_ref = om_test::parse_reference(om_test::read_bytes(bad));
    CHECK(!bad_ref.ok);
    CHECK(!bad_ref.error.empty());
    expect_rejected(bad, bad_ref.error);

    // A good file cut in the middle of its data.
    const std::vector<uint8_t> bytes = om_test::read_bytes(good);
    const std::string cut = work + "/cut_" + file_stem(good) + ".3ds";
    write_bytes(cut, bytes.data(), bytes.size() / 2);
    const RefFile cut_ref =
        om_test::parse_reference(std::vector<uint8_t>(bytes.begin(), bytes.begin() + long(bytes.size() / 2)));
    CHECK(!cut_ref.ok);
    CHECK(cut_ref.error.find("offset ") == 0);
    expect_rejected(cut, cut_ref.error);

    // The program goes on: the next read works.
    const RefFile ref = om_test::parse_reference(bytes);
    TriMesh mesh;
    request_all(mesh);
    Options opt = attributes;
    CHECK(OpenMesh::IO::read_mesh(mesh, good, opt));
    check_against_file(mesh, ref, opt);
    CHECK(mesh.n_faces() > 0);
    return tk_finish(bad.c_str());
}

// ---- hand-made files --------------------------------------------------------

struct HandFace {
    unsigned a, b, c;
    uint32_t smooth;
};

struct HandObject {
    std::vector<Vec3f> points;
    std::vector<OpenMesh::Vec2f> uvs;
    std::vector<HandFace> faces;
    std::string material;  // one group with every face, or none
};

// A count-prefixed array of float vectors: points or texture coordinates.
template <class Vec>
void put_vectors(tk_buf* b, unsigned id, const std::vector<Vec>& items)
{
    tk_begin(b, id);
    tk_u16(b, unsigned(items.size()));
    for (const Vec& v : items)
        for (size_t k = 0; k < Vec::size(); ++k)
            tk_f32(b, v[k]);
    tk_end(b);
}

void put_object(tk_buf* b, const char* name, const HandObject& o)
{
    tk_begin(b, LIB3DSC_CHUNK_NAMED_OBJECT);
    tk_str(b, name);
    tk_begin(b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    put_vectors(b, LIB3DSC_CHUNK_POINT_ARRAY, o.points);
    if (!o.uvs.empty())
        put_vectors(b, LIB3DSC_CHUNK_TEX_VERTS, o.uvs);
    tk_begin(b, LIB3DSC_CHUNK_FACE_ARRAY);
    tk_u16(b, unsigned(o.faces.size()));
    for (const HandFace& f : o.faces) {
        tk_u16(b, f.a);
        tk_u16(b, f.b);
        tk_u16(b, f.c);
        tk_u16(b, 7);
    }
    if (!o.material.empty()) {
        tk_begin(b, LIB3DSC_CHUNK_MSH_MAT_GROUP);
        tk_str(b, o.material.c_str());
        tk_u16(b, unsigned(o.faces.size()));
        for (size_t i = 0; i < o.faces.size(); ++i)
            tk_u16(b, unsigned(i));
        tk_end(b);
    }
    tk_begin(b, LIB3DSC_CHUNK_SMOOTH_GROUP);
    for (const HandFace& f : o.faces)
        tk_u32(b, f.smooth);
    tk_end(b);
    tk_end(b);  // FACE_ARRAY
    tk_end(b);  // N_TRI_OBJECT
    tk_end(b);  // NAMED_OBJECT
}

void put_material(tk_buf* b, const char* name, unsigned color_chunk, const uint8_t rgb[3])
{
    tk_begin(b, LIB3DSC_CHUNK_MAT_ENTRY);
    tk_begin(b, LIB3DSC_CHUNK_MAT_NAME);
    tk_str(b, name);
    tk_end(b);
    tk_begin(b, LIB3DSC_CHUNK_MAT_DIFFUSE);
    tk_begin(b, color_chunk);
    tk_bytes(b, rgb, 3);
    tk_end(b);
    tk_end(b);
    tk_end(b);
}

// A file of objects, then materials (so face lists name them first).
std::string hand_file(const std::string& path, const std::vector<HandObject>& objects,
                      const std::function<void(tk_buf*)>& materials = nullptr)
{
    tk_buf b;
    tk_open_mdata(&b);
    for (size_t i = 0; i < objects.size(); ++i)
        put_object(&b, ("obj" + std::to_string(i)).c_str(), objects[i]);
    if (materials)
        materials(&b);
    tk_end(&b);  // MDATA
    tk_end(&b);  // M3DMAGIC
    write_bytes(path, b.data, b.len);
    tk_free(&b);
    return path;
}

// Two triangles of equal area folded at a right angle along the edge 0-1.
HandObject fold(uint32_t smooth0, uint32_t smooth1)
{
    HandObject o;
    o.points = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, 0, 1)};
    o.faces = {{0, 1, 2, smooth0}, {1, 0, 3, smooth1}};
    return o;
}

template <class M>
Vec3f corner_normal(const M& mesh, int face, int vertex)
{
    for (auto hh : mesh.fh_range(typename M::FaceHandle(face)))
        if (mesh.to_vertex_handle(hh).idx() == vertex)
            return mesh.normal(hh);
    return Vec3f(0, 0, 0);
}

void check_fold(const std::string& work)
{
    CASE_BEGIN;
    const Vec3f up(0, 0, 1), side(0, 1, 0);  // face 0 and face 1 normals
    const Vec3f mean = (up + side).normalized();
    struct Want {
        uint32_t s0, s1;
        bool shared;  // one normal across the fold
    } cases[] = {{1, 1, true}, {3, 2, true}, {0, 0, false}, {1, 2, false}, {1, 0, false}};
    for (const Want& w : cases) {
        const std::string path = hand_file(work + "/fold.3ds", {fold(w.s0, w.s1)});
        TriMesh mesh;
        request_all(mesh);
        Options opt = with_normals;
        CHECK(OpenMesh::IO::read_mesh(mesh, path, opt));
        CHECK(opt.vertex_has_normal());
        CHECK_EQ_INT(mesh.n_faces(), 2);
        for (int v : {0, 1}) {
            CHECK(near(corner_normal(mesh, 0, v), w.shared ? mean : up, 1e-6f));
            CHECK(near(corner_normal(mesh, 1, v), w.shared ? mean : side, 1e-6f));
            // one group or two, the vertex normal is the mean
            CHECK(near(mesh.normal(TriMesh::VertexHandle(v)), mean, 1e-6f));
        }
        CHECK(near(corner_normal(mesh, 0, 2), up, 1e-6f));
        CHECK(near(corner_normal(mesh, 1, 3), side, 1e-6f));
        CHECK(near(mesh.normal(TriMesh::VertexHandle(2)), up, 1e-6f));
        CHECK(near(mesh.normal(TriMesh::VertexHandle(3)), side, 1e-6f));
    }
    CASE_END("smoothing groups on a fold");
}

// Faces OpenMesh refuses are counted and logged; the rest of the file is read.
void check_refused(const std::string& work)
{
    CASE_BEGIN;
    HandObject o;
    o.points = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, -1, 0),
                Vec3f(0, 0, 1), Vec3f(2, 2, 2)};
    for (size_t i = 0; i < o.points.size(); ++i)
        o.uvs.emplace_back(float(i) / 8.0f, 1.0f - float(i) / 8.0f);
    // three faces on the edge 0-1 (the third is non-manifold), a degenerate
    // one, then a good one after them
    o.faces = {{0, 1, 2, 1}, {1, 0, 3, 1}, {0, 1, 4, 0}, {2, 2, 5, 0}, {2, 4, 5, 0}};
    HandObject second = fold(0, 0);
    const std::string path = hand_file(work + "/refused.3ds", {o, second});
    TriMesh mesh;
    request_all(mesh);
    Capture log(omlog());
    Options opt = with_normals;
    CHECK(OpenMesh::IO::read_mesh(mesh, path, opt));
    CHECK(log.has("1 degenerate faces"));
    CHECK(log.has("1 non-manifold faces were added on copies"));
    // 6 + 4 vertices and 3 copies; 4 + 2 faces
    CHECK_EQ_INT(mesh.n_vertices(), 13);
    CHECK_EQ_INT(mesh.n_faces(), 6);
    // the copies carry the corners' texture coordinates and the face normal
    const int copies[3] = {0, 1, 4};
    for (int k = 0; k < 3; ++k) {
        const TriMesh::VertexHandle copy(6 + k);
        CHECK(mesh.point(copy) == o.points[size_t(copies[k])]);
        CHECK(mesh.texcoord2D(copy) == o.uvs[size_t(copies[k])]);
    }
    CHECK(near(mesh.normal(TriMesh::VertexHandle(6)), Vec3f(0, -1, 0), 1e-6f));
    // the face after the refused ones, and the second object offset by 6 + 3
    std::vector<int> last, second_first;
    for (auto vh : mesh.fv_range(TriMesh::FaceHandle(3)))
        last.push_back(vh.idx());
    for (auto vh : mesh.fv_range(TriMesh::FaceHandle(4)))
        second_first.push_back(vh.idx());
    CHECK(last.size() == 3 && (last == std::vector<int>{2, 4, 5} || last == std::vector<int>{4, 5, 2} ||
                               last == std::vector<int>{5, 2, 4}));
    int lowest = 1 << 30;
    for (int v : second_first)
        lowest = std::min(lowest, v);
    CHECK_EQ_INT(lowest, 9);
    std::printf("  omlog: %s", log.str().c_str());
    CASE_END("refused faces");
}

// A grid of n x n squares, two triangles each, wound alike.
HandObject grid(unsigned n)
{
    HandObject o;
    for (unsigned y = 0; y <= n; ++y)
        for (unsigned x = 0; x <= n; ++x)
            o.points.emplace_back(float(x), float(y), 0.0f);
    for (unsigned y = 0; y < n; ++y)
        for (unsigned x = 0; x < n; ++x) {
            const unsigned a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
            o.faces.push_back({a, b, d, 1});
            o.faces.push_back({a, d, c, 1});
        }
    return o;
}

// The faces in an order drawn from seed, the first keep of them kept.
HandObject shuffled(HandObject o, uint32_t seed, size_t keep)
{
    for (size_t i = o.faces.size(); i > 1; --i) {
        seed = seed * 1664525u + 1013904223u;
        std::swap(o.faces[i - 1], o.faces[(seed >> 8) % i]);
    }
    o.faces.resize(std::min(keep, o.faces.size()));
    return o;
}

// Faces in orders that make OpenMesh relink boundary patches around a
// vertex (several fans meeting, then joined), closed shapes closed by
// their last face, and faces it refuses (a third face on an edge, a face
// on a closed vertex): each file read as OpenMesh's importer builds it.
void check_face_orders(const std::string& work)
{
    CASE_BEGIN;
    HandObject octahedron;
    octahedron.points = {Vec3f(1, 0, 0), Vec3f(-1, 0, 0), Vec3f(0, 1, 0),
                         Vec3f(0, -1, 0), Vec3f(0, 0, 1), Vec3f(0, 0, -1)};
    octahedron.faces = {{0, 2, 4, 1}, {2, 1, 4, 1}, {1, 3, 4, 1}, {3, 0, 4, 1},
                        {2, 0, 5, 1}, {1, 2, 5, 1}, {3, 1, 5, 1}, {0, 3, 5, 1}};
    HandObject crowded = octahedron;  // a face on the closed vertex 4
    crowded.points.emplace_back(0.0f, 0.0f, 2.0f);
    crowded.points.emplace_back(1.0f, 0.0f, 2.0f);
    crowded.faces.push_back({4, 6, 7, 1});
    HandObject fins = grid(2);  // a third face on an inner edge
    fins.points.emplace_back(1.0f, 1.0f, 1.0f);
    fins.faces.push_back({0, 4, 9, 1});

    std::vector<std::vector<HandObject>> files;
    for (uint32_t seed = 1; seed <= 24; ++seed) {
        const HandObject g = grid(3 + seed % 5);
        files.push_back({shuffled(g, seed, g.faces.size()), shuffled(g, seed * 7, g.faces.size() * 2 / 3),
                         shuffled(octahedron, seed, 8), shuffled(g, seed * 13, g.faces.size() / 3)});
    }
    files.push_back({crowded, fins, shuffled(crowded, 5, 9), shuffled(fins, 3, 9), octahedron});

    size_t faces = 0, copies = 0;
    for (size_t i = 0; i < files.size(); ++i) {
        const std::string path = hand_file(work + "/orders.3ds", files[i]);
        const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
        CHECK(ref.ok);
        const TriMesh oracle = importer_mesh<TriMesh>(ref);
        TriMesh mesh;
        Options opt;
        CHECK(OpenMesh::IO::read_mesh(mesh, path, opt));
        CHECK(OpenMesh::Utils::MeshCheckerT<TriMesh>(mesh).check());
        const size_t differ = connectivity_differences(mesh, oracle);
        if (differ)
            std::printf("  file %zu: %zu handles differ\n", i, differ);
        CHECK_EQ_INT(differ, 0);
        faces += mesh.n_faces();
        copies += mesh.n_vertices() - ref.vertex_count();
    }
    // one refused face in each of the last file's four crowded and fins
    // objects (shuffled or not), none elsewhere
    CHECK_EQ_INT(copies, 3 * 4);
    std::printf("  %zu files, %zu faces, %zu vertex copies: as OpenMesh's importer\n", files.size(), faces,
                copies);
    CASE_END("face orders: the importer's connectivity");
}

// Colours from a material defined after the faces that use it, from the
// linear colour when it is the only one; no colour without a material.
void check_materials(const std::string& work)
{
    CASE_BEGIN;
    HandObject a = fold(0, 0), b = fold(0, 0), c = fold(0, 0);
    a.material = "late one";
    b.material = "linear";
    const uint8_t red[3] = {200, 10, 0}, blue[3] = {1, 2, 254};
    const std::string path = hand_file(work + "/materials.3ds", {a, b, c}, [&](tk_buf* buf) {
        put_material(buf, "late one", LIB3DSC_CHUNK_COLOR_24, red);
        put_material(buf, "linear", LIB3DSC_CHUNK_LIN_COLOR_24, blue);
    });
    TriMesh mesh;
    request_all(mesh);
    Options opt = attributes;
    CHECK(OpenMesh::IO::read_mesh(mesh, path, opt));
    CHECK(opt.face_has_color());
    CHECK(!opt.vertex_has_texcoord());
    CHECK_EQ_INT(mesh.n_faces(), 6);
    for (int f = 0; f < 2; ++f) {
        CHECK(mesh.color(TriMesh::FaceHandle(f)) == OpenMesh::Vec3uc(200, 10, 0));
        CHECK(mesh.color(TriMesh::FaceHandle(2 + f)) == OpenMesh::Vec3uc(1, 2, 254));
    }
    CASE_END("face colours from materials");
}

// A BaseImporter that counts what the reader sets.
class CountingImporter : public OpenMesh::IO::ImporterT<TriMesh> {
public:
    using ImporterT::ImporterT;
    using ImporterT::set_color;
    using ImporterT::set_normal;
    using ImporterT::set_texcoord;
    void set_texcoord(OpenMesh::VertexHandle vh, const OpenMesh::Vec2f& uv) override
    {
        ++texcoords;
        ImporterT::set_texcoord(vh, uv);
    }
    void set_color(OpenMesh::FaceHandle fh, const Vec3f& c) override
    {
        ++colors;
        ImporterT::set_color(fh, c);
    }
    void set_normal(OpenMesh::VertexHandle vh, const Vec3f& n) override
    {
        ++normals;
        ImporterT::set_normal(vh, n);
    }
    size_t texcoords = 0, colors = 0, normals = 0;
};

void check_options(const std::string& path)
{
    CASE_BEGIN;
    const RefFile ref = om_test::parse_reference(om_test::read_bytes(path));
    size_t faces = 0, colored = 0;
    for (const RefMesh& m : ref.meshes)
        for (size_t f = 0; f < m.faces.size(); ++f) {
            faces += !RefFile::skipped(m, f);
            colored += !RefFile::skipped(m, f) && ref.face_color(m, f);
        }
    CHECK(ref.uv_count() > 0 && colored > 0);
    const Options asks[] = {Options(), Options(Options::VertexTexCoord),
                            Options(Options::FaceColor), Options(Options::VertexNormal)};
    for (const Options& ask : asks) {
        TriMesh mesh;
        request_all(mesh);
        CountingImporter importer(mesh);
        Options opt = ask;
        CHECK(lib3dsc::openmesh::reader().read(path, importer, opt));
        CHECK(opt == ask);  // this file has all three
        CHECK_EQ_INT(importer.texcoords, ask.vertex_has_texcoord() ? ref.uv_count() : 0);
        CHECK_EQ_INT(importer.colors, ask.face_has_color() ? colored : 0);
        // a normal per corner, then one per vertex
        CHECK_EQ_INT(importer.normals, ask.vertex_has_normal() ? 3 * faces + ref.vertex_count() : 0);
        CHECK_EQ_INT(mesh.n_faces(), faces);
    }
    CASE_END("options honoured");
}

void check_registration()
{
    CASE_BEGIN;
    using OpenMesh::IO::IOManager;
    CHECK(lib3dsc::openmesh::register_io());
    CHECK(lib3dsc::openmesh::register_io());  // again: harmless
    CHECK(IOManager().can_read("3ds"));
    CHECK(IOManager().can_read("3DS"));
    CHECK(!IOManager().can_read("ds"));
    CHECK(!IOManager().can_read("3d"));
    const auto& r = lib3dsc::openmesh::reader();
    CHECK(r.can_u_read("scene.3ds"));
    CHECK(r.can_u_read("SCENE.3DS"));
    CHECK(r.can_u_read("dir.v2/scene.3Ds"));
    CHECK(r.can_u_read("3ds"));
    CHECK(!r.can_u_read("scene."));
    CHECK(!r.can_u_read("scene.ds"));
    CHECK(!r.can_u_read("scene.3ds.bak"));
    CHECK(!r.can_u_read("scene.x3ds"));
    CHECK(IOManager().qt_read_filters().find("Autodesk 3D Studio ( *.3ds )") != std::string::npos);
    CASE_END("registration");
}

int run_api(const std::string& options_file, const std::string& work)
{
    check_registration();
    check_fold(work);
    check_refused(work);
    check_face_orders(work);
    check_materials(work);
    check_options(options_file);
    return tk_finish("openmesh api");
}

// The number after "key": in the line, and the list after "drawn_bbox": (six).
double json_number(const std::string& line, const std::string& key)
{
    const size_t at = line.find("\"" + key + "\": ");
    return at == std::string::npos ? -1 : std::strtod(line.c_str() + at + key.size() + 4, nullptr);
}

// Keyframer placement on a file with instances: the drawn counts and
// bounds lib3ds 1.3 gives (data/expected.jsonl), at the segment start; the
// default stays as stored.
int run_placed(const std::string& data, const std::string& file)
{
    CASE_BEGIN;
    std::ifstream in(data + "/expected.jsonl");
    std::string line, row;
    while (std::getline(in, line))
        if (line.find("\"file\": \"" + file + "\"") != std::string::npos)
            row = line;
    CHECK(!row.empty());
    double box[6] = {0, 0, 0, 0, 0, 0};
    const size_t at = row.find("\"drawn_bbox\": [");
    CHECK(at != std::string::npos);
    const char* p = row.c_str() + at + 15;
    for (double& b : box) {
        char* end;
        b = std::strtod(p, &end);
        p = end + 1;
    }
    const double diag = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) +
                                  (box[5] - box[2]) * (box[5] - box[2]));
    auto& reader = lib3dsc::openmesh::reader();
    {
        TriMesh stored;
        Options opt;
        CHECK(OpenMesh::IO::read_mesh(stored, data + "/" + file, opt));
        CHECK_EQ_INT(stored.n_faces(), json_number(row, "faces"));   // as stored by default
    }
    lib3dsc::openmesh::PlaceSettings place;
    place.by_keyframer = true;
    place.ease = false;   // lib3ds ignores ease
    reader.set_placement(place);
    TriMesh mesh;
    Options opt;
    Capture log(omlog());
    CHECK(OpenMesh::IO::read_mesh(mesh, data + "/" + file, opt));
    reader.set_placement(lib3dsc::openmesh::PlaceSettings());
    CHECK_EQ_INT(mesh.n_faces(), json_number(row, "drawn_faces"));
    // mirrored nodes' meshes wound the other way round: still one valid mesh
    CHECK(OpenMesh::Utils::MeshCheckerT<TriMesh>(mesh).check());
    // the drawn vertices, plus 3 copies per non-manifold face (the log says how many)
    const long copies = long(mesh.n_vertices()) - long(json_number(row, "drawn_vertices"));
    CHECK(copies >= 0 && copies % 3 == 0);
    CHECK(copies == 0 || log.has(std::to_string(copies / 3) + " non-manifold faces were added on copies"));
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const auto vh : mesh.vertices())
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], double(mesh.point(vh)[c]));
            hi[c] = std::max(hi[c], double(mesh.point(vh)[c]));
        }
    for (int c = 0; c < 3; ++c) {
        CHECK(std::fabs(lo[c] - box[c]) <= 1e-5 * diag);
        CHECK(std::fabs(hi[c] - box[3 + c]) <= 1e-5 * diag);
    }
    std::printf("%s placed: %zu vertices, %zu faces, bounds %g %g %g .. %g %g %g\n", file.c_str(),
                size_t(mesh.n_vertices()), size_t(mesh.n_faces()), lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    CASE_END("keyframer placement: lib3ds's drawn counts and bounds");
    return tk_finish("openmesh placed");
}

// A file in the exporter dialect (data/dialects/: lists beside the face
// array) against the file it was made from: the same mesh, vertex and
// corner normals included, and those are not all flat.
int run_dialect(const std::string& original, const std::string& dialect)
{
    CASE_BEGIN;
    TriMesh want, got;
    request_all(want);
    request_all(got);
    Options want_opt = with_normals, got_opt = with_normals;
    CHECK(OpenMesh::IO::read_mesh(want, original, want_opt));
    CHECK(OpenMesh::IO::read_mesh(got, dialect, got_opt));
    CHECK(got_opt == want_opt && got_opt.vertex_has_normal());
    CHECK_EQ_INT(got.n_vertices(), want.n_vertices());
    CHECK_EQ_INT(got.n_faces(), want.n_faces());
    if (got.n_vertices() == want.n_vertices() && got.n_halfedges() == want.n_halfedges()) {
        size_t points = 0, normals = 0, in_faces = 0, corners = 0, smooth = 0;
        for (auto vh : want.vertices()) {
            points += got.point(vh) == want.point(vh);
            normals += got.normal(vh) == want.normal(vh);
        }
        for (auto hh : want.halfedges()) {
            if (want.is_boundary(hh))
                continue;  // no corner: its normal is not the reader's
            ++in_faces;
            corners += !got.is_boundary(hh) && got.normal(hh) == want.normal(hh);
            const Vec3f flat = want.calc_face_normal(want.face_handle(hh));
            smooth += (want.normal(hh) - flat).norm() > 1e-4f;
        }
        CHECK_EQ_INT(points, want.n_vertices());
        CHECK_EQ_INT(normals, want.n_vertices());
        CHECK_EQ_INT(corners, in_faces);
        CHECK_EQ_INT(in_faces, 3 * want.n_faces());
        CHECK(smooth > 0);
        std::printf("  %s: %zu vertices, %zu corner normals as the original's (%zu smooth)\n", dialect.c_str(),
                    normals, corners, smooth);
    }
    CASE_END("dialect normals equal the original's");
    return tk_finish("openmesh dialect");
}

}  // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "file" && argc == 4)
        return run_file(argv[2], argv[3]);
    if (mode == "damaged" && argc == 5)
        return run_damaged(argv[2], argv[3], argv[4]);
    if (mode == "api" && argc == 4)
        return run_api(argv[2], argv[3]);
    if (mode == "placed" && argc == 4)
        return run_placed(argv[2], argv[3]);
    if (mode == "dialect" && argc == 4)
        return run_dialect(argv[2], argv[3]);
    std::fprintf(stderr,
                 "usage: test_om_read file FILE WORKDIR | damaged BAD GOOD WORKDIR | "
                 "api OPTIONS_FILE WORKDIR | placed DATA_DIR FILE | dialect ORIGINAL DIALECT\n");
    return 2;
}
