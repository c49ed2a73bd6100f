// SPDX-License-Identifier: BSD-3-Clause
// The .3ds writer: an OpenMesh BaseExporter's mesh, gathered into a
// lib3dsc::Scene (one mesh of triangles, UVs, smoothing groups and face
// materials; a material per face colour) and written by the scene layer's
// write_scene, which splits a mesh over 65535 vertices or faces into parts.
#include "format.hpp"
#include "lib3dsc/openmesh.hpp"

#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/names.hpp"
#include "lib3dsc/write.hpp"

#include <OpenMesh/Core/IO/exporter/BaseExporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace lib3dsc::openmesh {

namespace {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Vec3f;
using OpenMesh::IO::BaseExporter;
using OpenMesh::IO::Options;

const char log_prefix[] = "[3DSWriter] : ";
constexpr size_t max_part = 65535;       // vertices or faces in one 3DS object
constexpr unsigned smoothing_bits = 32;
constexpr double pi = 3.14159265358979323846;

// What the log reports besides the scene.
struct Notes {
    size_t polygons_fanned = 0;     // faces of more than 3 sides
    size_t faces_dropped = 0;       // fewer than 3 vertices
    size_t patches_flat = 0;        // smoothing patches left in group 0: no bit was free
};

// One face of the exporter that is written (not deleted, 3 or more sides).
struct Polygon {
    uint32_t first;     // its first entry in corner_list
    uint32_t count;
};

// ---- smoothing groups -------------------------------------------------------

struct DisjointSets {
    std::vector<uint32_t> parent;
    explicit DisjointSets(size_t n) : parent(n)
    {
        for (size_t i = 0; i < n; ++i)
            parent[i] = uint32_t(i);
    }
    uint32_t find(uint32_t x)
    {
        while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
        return x;
    }
    void join(uint32_t a, uint32_t b)
    {
        a = find(a), b = find(b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);  // lowest face names the set
    }
};

// Newell's normal: a polygon's area vector, robust for non-planar ones.
Vec3f polygon_normal(const std::vector<float>& points, const uint32_t* corners, uint32_t n)
{
    Vec3f sum(0, 0, 0);
    for (uint32_t i = 0; i < n; ++i) {
        const float* p = &points[3 * size_t(corners[i])];
        const float* q = &points[3 * size_t(corners[(i + 1) % n])];
        sum[0] += (p[1] - q[1]) * (p[2] + q[2]);
        sum[1] += (p[2] - q[2]) * (p[0] + q[0]);
        sum[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    return sum;
}

// A mask per polygon.  Polygons that meet across an edge of exactly two
// polygons, with normals less than the crease apart, form a smooth patch
// (transitively); each patch gets one bit, chosen greedily in the order of
// the patches' first polygons so that no two patches sharing a vertex share
// a bit.  A patch that finds all 32 bits taken is left flat (mask 0).
std::vector<uint32_t> smoothing_masks(const std::vector<Polygon>& polygons,
                                      const std::vector<uint32_t>& corner_list,
                                      const std::vector<Vec3f>& normals, double crease_degrees, size_t& patches_flat)
{
    const size_t np = polygons.size();
    struct Edge {
        uint32_t lo, hi, polygon;
        bool operator<(const Edge& o) const
        {
            return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : polygon < o.polygon;
        }
    };
    std::vector<Edge> edges;
    edges.reserve(corner_list.size());
    for (size_t p = 0; p < np; ++p) {
        const uint32_t* c = &corner_list[polygons[p].first];
        const uint32_t n = polygons[p].count;
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t a = c[i], b = c[(i + 1) % n];
            edges.push_back({std::min(a, b), std::max(a, b), uint32_t(p)});
        }
    }
    std::sort(edges.begin(), edges.end());

    const double min_cos = std::cos(crease_degrees * pi / 180.0);
    DisjointSets patches(np);
    for (size_t i = 0; i < edges.size();) {
        size_t j = i + 1;
        while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
            ++j;
        if (j - i == 2) {  // boundary and non-manifold edges are creases
            const Vec3f& a = normals[edges[i].polygon];
            const Vec3f& b = normals[edges[i + 1].polygon];
            const double la = a.norm(), lb = b.norm();
            if (la > 0 && lb > 0 && double(OpenMesh::dot(a, b)) > min_cos * la * lb)
                patches.join(edges[i].polygon, edges[i + 1].polygon);
        }
        i = j;
    }

    // Which patches touch each vertex, then which patches touch each other.
    std::vector<uint32_t> patch_of(np);
    for (size_t p = 0; p < np; ++p)
        patch_of[p] = patches.find(uint32_t(p));
    std::vector<std::pair<uint32_t, uint32_t>> at_vertex;  // (vertex, patch)
    at_vertex.reserve(corner_list.size());
    for (size_t p = 0; p < np; ++p)
        for (uint32_t i = 0; i < polygons[p].count; ++i)
            at_vertex.emplace_back(corner_list[polygons[p].first + i], patch_of[p]);
    std::sort(at_vertex.begin(), at_vertex.end());
    at_vertex.erase(std::unique(at_vertex.begin(), at_vertex.end()), at_vertex.end());
    std::vector<std::pair<uint32_t, uint32_t>> touching;  // both directions
    for (size_t i = 0; i < at_vertex.size();) {
        size_t j = i;
        while (j < at_vertex.size() && at_vertex[j].first == at_vertex[i].first)
            ++j;
        for (size_t a = i; a < j; ++a)
            for (size_t b = i; b < j; ++b)
                if (a != b)
                    touching.emplace_back(at_vertex[a].second, at_vertex[b].second);
        i = j;
    }
    std::sort(touching.begin(), touching.end());
    touching.erase(std::unique(touching.begin(), touching.end()), touching.end());

    // Patches are named by their lowest polygon, so ascending order is the
    // order of first polygons; a neighbour not yet coloured has mask 0.
    std::vector<uint32_t> patch_mask(np, 0);
    size_t t = 0;
    for (size_t p = 0; p < np; ++p) {
        if (patch_of[p] != p)
            continue;
        uint32_t taken = 0;
        while (t < touching.size() && touching[t].first < p)
            ++t;
        for (size_t k = t; k < touching.size() && touching[k].first == p; ++k)
            taken |= patch_mask[touching[k].second];
        if (taken == ~0u) {
            ++patches_flat;
            continue;
        }
        unsigned bit = 0;
        while (bit < smoothing_bits && (taken & (1u << bit)))
            ++bit;
        patch_mask[p] = 1u << bit;
    }
    std::vector<uint32_t> masks(np);
    for (size_t p = 0; p < np; ++p)
        masks[p] = patch_mask[patch_of[p]];
    return masks;
}

// ---- gathering --------------------------------------------------------------

// The file's stem, the wanted object name (names.hpp cleans and cuts it).
std::string file_stem(const std::string& filename)
{
    const std::string::size_type slash = filename.find_last_of("/\\");
    std::string stem = slash == std::string::npos ? filename : filename.substr(slash + 1);
    const std::string::size_type dot = stem.rfind('.');
    if (dot != std::string::npos)
        stem.resize(dot);
    return stem;
}

class Gatherer {
public:
    Gatherer(BaseExporter& be, const Options& opt, double crease)
        : be_(be), opt_(opt), crease_(crease) {}

    // The mesh into scene (empty mesh: no object); false with a message
    // when it cannot be written.
    bool gather(const std::string& stem, lib3dsc::Scene& scene, Notes& notes, std::string& error)
    {
        const size_t nv = be_.n_vertices();
        if (nv > size_t(UINT32_MAX)) {
            error = "more than 2^32 vertices";
            return false;
        }
        scene.version = 3;
        scene.mesh_version = 3;
        // MASTER_SCALE 1 (the default) is written as 3D Studio writes it: as if stored
        scene.stored.mdata.order = {LIB3DSC_CHUNK_MESH_VERSION, LIB3DSC_CHUNK_MASTER_SCALE};
        lib3dsc::Mesh m;
        m.has_matrix = true;   // identity, as 3D Studio writes every mesh's
        m.points.resize(3 * nv);
        for (size_t v = 0; v < nv; ++v) {
            const Vec3f p = be_.point(VertexHandle(int(v)));
            for (int k = 0; k < 3; ++k)
                m.points[3 * v + size_t(k)] = p[k];
        }
        if (opt_.check(Options::VertexTexCoord)) {
            m.uvs.resize(2 * nv);
            for (size_t v = 0; v < nv; ++v) {
                const OpenMesh::Vec2f t = be_.texcoord(VertexHandle(int(v)));
                m.uvs[2 * v] = t[0], m.uvs[2 * v + 1] = t[1];
            }
        }
        collect_polygons(notes);
        if (!colors(scene, error))
            return false;
        fan(m, notes);
        if (nv == 0)
            return true;
        lib3dsc::ObjectNames names;
        m.name = names.take(stem, lib3dsc::object_name_max - lib3dsc::part_suffix_room(nv, m.faces.size()));
        scene.meshes.push_back(std::move(m));
        scene.mesh_count = 1;
        return true;
    }

private:
    void collect_polygons(Notes& notes)
    {
        const bool status = be_.has_face_status();
        std::vector<VertexHandle> vh;
        for (size_t f = 0, nf = be_.n_faces(); f < nf; ++f) {
            const FaceHandle fh{int(f)};
            if (status && be_.status(fh).deleted())
                continue;
            be_.get_vhandles(fh, vh);
            if (vh.size() < 3) {
                ++notes.faces_dropped;
                continue;
            }
            polygons_.push_back({uint32_t(corners_.size()), uint32_t(vh.size())});
            faces_.push_back(fh);
            for (const VertexHandle& h : vh)
                corners_.push_back(uint32_t(h.idx()));
        }
    }

    // One colour-only material per distinct colour (names.hpp's names).
    bool colors(lib3dsc::Scene& scene, std::string& error)
    {
        if (!opt_.check(Options::FaceColor))
            return true;
        std::map<std::array<float, 3>, int32_t> index;
        lib3dsc::ObjectNames names;
        polygon_material_.resize(polygons_.size());
        for (size_t p = 0; p < polygons_.size(); ++p) {
            const Vec3f c = be_.colorf(faces_[p]);
            const lib3dsc::Rgb rgb{{c[0], c[1], c[2]}};
            auto it = index.find(rgb);
            if (it == index.end()) {
                if (index.size() >= LIB3DSC_NO_MATERIAL) {
                    error = "more than 65535 distinct face colours (one material each)";
                    return false;
                }
                lib3dsc::Material mat;
                // Float colours that round to the same bytes get the one uniqueness rule's ~2, ...
                mat.name = names.take(lib3dsc::color_material_name(rgb), lib3dsc::material_name_max);
                mat.defined = true;
                mat.ambient = mat.diffuse = rgb;
                it = index.emplace(rgb, int32_t(scene.materials.size())).first;
                scene.materials.push_back(std::move(mat));
            }
            polygon_material_[p] = it->second;
        }
        return true;
    }

    std::vector<Vec3f> polygon_normals(const std::vector<float>& points) const
    {
        std::vector<Vec3f> normals(polygons_.size());
        const bool given = opt_.check(Options::FaceNormal);
        for (size_t p = 0; p < polygons_.size(); ++p)
            normals[p] = given ? be_.normal(faces_[p])
                               : polygon_normal(points, &corners_[polygons_[p].first], polygons_[p].count);
        return normals;
    }

    // Polygon (v0 v1 ... vn-1) becomes (v0 vi vi+1): its own edges stay
    // visible, the fan's diagonals are hidden edges.  Over 65535 vertices the
    // corners go into wide_corners (Mesh's 32-bit indices).
    void fan(lib3dsc::Mesh& m, Notes& notes)
    {
        std::vector<uint32_t> masks;
        if (opt_.check(Options::VertexNormal) || opt_.check(Options::FaceNormal))
            masks = smoothing_masks(polygons_, corners_, polygon_normals(m.points), crease_, notes.patches_flat);
        size_t triangles = 0;
        for (const Polygon& p : polygons_)
            triangles += p.count - 2;
        const bool wide = m.vertex_count() > max_part;
        m.faces.reserve(triangles);
        if (wide)
            m.wide_corners.reserve(3 * triangles);
        m.has_smoothing = !masks.empty();
        m.smoothing.reserve(triangles);
        m.face_material.reserve(triangles);
        for (size_t p = 0; p < polygons_.size(); ++p) {
            const uint32_t* c = &corners_[polygons_[p].first];
            const uint32_t n = polygons_[p].count;
            if (n > 3)
                ++notes.polygons_fanned;
            for (uint32_t k = 0; k + 2 < n; ++k) {
                const bool ab = k == 0, ca = k + 3 == n;
                const uint16_t flags = uint16_t((ca ? 1u : 0u) | 2u | (ab ? 4u : 0u));
                if (wide) {
                    m.wide_corners.insert(m.wide_corners.end(), {c[0], c[k + 1], c[k + 2]});
                    m.faces.push_back({0, 0, 0, flags});
                } else {
                    m.faces.push_back({uint16_t(c[0]), uint16_t(c[k + 1]), uint16_t(c[k + 2]), flags});
                }
                m.smoothing.push_back(masks.empty() ? 0u : masks[p]);
                m.face_material.push_back(polygon_material_.empty() ? -1 : polygon_material_[p]);
            }
        }
    }

    BaseExporter& be_;
    const Options opt_;
    const double crease_;
    std::vector<Polygon> polygons_;
    std::vector<FaceHandle> faces_;           // per polygon
    std::vector<uint32_t> corners_;           // vertex indices, polygon after polygon
    std::vector<int32_t> polygon_material_;   // per polygon, when colours are written
};

// ---- writing ----------------------------------------------------------------

// What OpenMesh's BaseWriter::check tests, with the reason spelled out.
bool requested_present(BaseExporter& be, const Options& opt, std::string& missing)
{
    const struct {
        Options::Flag flag;
        bool present;
        const char* what;
    } wanted[] = {
        {Options::VertexNormal, be.has_vertex_normals(), "vertex normals"},
        {Options::VertexTexCoord, be.has_vertex_texcoords(), "vertex texture coordinates"},
        {Options::VertexColor, be.has_vertex_colors(), "vertex colours"},
        {Options::FaceNormal, be.has_face_normals(), "face normals"},
        {Options::FaceColor, be.has_face_colors(), "face colours"},
    };
    for (const auto& w : wanted)
        if (opt.check(w.flag) && !w.present)
            missing += (missing.empty() ? "" : ", ") + std::string(w.what);
    return missing.empty();
}

// Requested options the format has no place for: said, then ignored.
void log_unsupported(const Options& opt)
{
    const struct {
        Options::Flag flag;
        const char* what;
    } unsupported[] = {
        {Options::VertexColor, "vertex colours"},
        {Options::FaceTexCoord, "per-face texture coordinates"},
        {Options::EdgeColor, "edge colours"},
        {Options::ColorAlpha, "colour alpha"},
        {Options::Status, "status flags"},
    };
    for (const auto& u : unsupported)
        if (opt.check(u.flag))
            omlog() << log_prefix << u.what << " are not written (.3ds has no place for them)\n";
}

void log_written(const lib3dsc::Scene& scene, const Notes& notes)
{
    if (notes.polygons_fanned)
        omlog() << log_prefix << notes.polygons_fanned
                << " polygons of more than 3 sides were written as fans of triangles\n";
    if (notes.faces_dropped)
        omlog() << log_prefix << notes.faces_dropped << " faces of fewer than 3 vertices were not written\n";
    if (notes.patches_flat)
        omlog() << log_prefix << notes.patches_flat
                << " smooth patches found all 32 smoothing groups taken around them and were written flat\n";
    if (scene.meshes.empty())
        return;
    const lib3dsc::Mesh& m = scene.meshes[0];
    const size_t nv = m.vertex_count(), nt = m.face_count();
    if (nv > max_part || nt > max_part)
        omlog() << log_prefix << nv << " vertices and " << nt << " triangles: written as objects "
                << m.name << ".1, " << m.name << ".2, ... of at most 65535 vertices and faces each\n";
}

// The shared body of both write() overloads: out is null for a file.
bool write_to(std::ostream* out, const std::string& filename, BaseExporter& be, const Options& opt,
              double crease)
{
    const std::string where = filename.empty() ? std::string() : filename + ": ";
    std::string error;
    if (!requested_present(be, opt, error)) {
        omerr() << log_prefix << where << "the mesh has no " << error << " to write\n";
        return false;
    }
    log_unsupported(opt);
    lib3dsc::Scene scene;
    Notes notes;
    Gatherer gatherer(be, opt, crease);
    if (!gatherer.gather(file_stem(filename), scene, notes, error)) {
        omerr() << log_prefix << where << error << "\n";
        return false;
    }
    // A stream is never sought, not even asked its position (it may be a
    // pipe): a sink without seek, so write_scene plans the lengths.
    lib3dsc::WriteSink sink;
    sink.write = [out](const void* data, size_t n) {
        out->write(static_cast<const char*>(data), std::streamsize(n));
        return bool(*out);
    };
    const lib3dsc::WriteResult r = out ? lib3dsc::write_scene(scene, sink) : lib3dsc::write_path(filename, scene);
    if (!r) {
        omerr() << log_prefix << where << r.message << "\n";
        return false;
    }
    if (out && !out->flush()) {
        omerr() << log_prefix << "cannot write the output\n";
        return false;
    }
    log_written(scene, notes);
    return true;
}

}  // namespace

// The format's facts are format.hpp's, shared with the reader.
std::string Writer3DS::get_description() const { return format_description; }
std::string Writer3DS::get_extensions() const { return format_extension; }
bool Writer3DS::can_u_write(const std::string& filename) const { return has_3ds_extension(filename); }

bool Writer3DS::write(const std::string& filename, BaseExporter& exporter, Options opt,
                      std::streamsize) const
{
    if (write_to(nullptr, filename, exporter, opt, crease_degrees_))
        return true;
    std::remove(filename.c_str());  // no half-written file is left behind
    return false;
}

bool Writer3DS::write(std::ostream& out, BaseExporter& exporter, Options opt,
                      std::streamsize) const
{
    if (!out) {
        omerr() << log_prefix << "cannot write to the stream\n";
        return false;
    }
    return write_to(&out, std::string(), exporter, opt, crease_degrees_);
}

}  // namespace lib3dsc::openmesh
