// SPDX-License-Identifier: BSD-3-Clause
// The .3ds writer: an OpenMesh BaseExporter's mesh, gathered into the core's
// lib3dsc_mesh (triangles, UVs, smoothing groups, materials) and written by
// lib3dsc_write_mesh, which splits it at 65535 vertices or faces.
#include "format.hpp"
#include "lib3dsc/openmesh.hpp"

#include "lib3dsc/lib3dsc.h"

#include <OpenMesh/Core/IO/exporter/BaseExporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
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
constexpr size_t object_name_max = 10;   // 3D Studio's own limit
constexpr unsigned smoothing_bits = 32;
constexpr double pi = 3.14159265358979323846;

// Everything lib3dsc_mesh points at, and what the log reports.
struct Gathered {
    std::string name;
    std::vector<float> points, uvs;
    std::vector<uint32_t> triangles, smoothing;
    std::vector<uint16_t> edge_flags, face_materials;
    std::vector<std::string> material_names;
    std::vector<std::array<float, 3>> material_colors;
    std::vector<const char*> material_name_ptrs;
    size_t polygons_fanned = 0;     // faces of more than 3 sides
    size_t faces_dropped = 0;       // fewer than 3 vertices
    size_t patches_flat = 0;        // smoothing patches left in group 0: no bit was free

    lib3dsc_mesh mesh()
    {
        material_name_ptrs.clear();
        for (const std::string& n : material_names)
            material_name_ptrs.push_back(n.c_str());
        lib3dsc_mesh m;
        std::memset(&m, 0, sizeof m);
        m.name = name.c_str();
        m.vertex_count = uint32_t(points.size() / 3);
        m.vertices = points.data();
        m.uvs = uvs.empty() ? nullptr : uvs.data();
        m.face_count = uint32_t(triangles.size() / 3);
        m.faces = triangles.data();
        m.face_flags = edge_flags.data();
        m.smoothing = smoothing.empty() ? nullptr : smoothing.data();
        m.face_materials = face_materials.empty() ? nullptr : face_materials.data();
        m.material_names = material_name_ptrs.empty() ? nullptr : material_name_ptrs.data();
        m.material_count = uint32_t(material_names.size());
        return m;
    }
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

std::string object_name(const std::string& filename)
{
    const std::string::size_type slash = filename.find_last_of("/\\");
    std::string stem = slash == std::string::npos ? filename : filename.substr(slash + 1);
    const std::string::size_type dot = stem.rfind('.');
    if (dot != std::string::npos)
        stem.resize(dot);
    if (stem.size() > object_name_max)
        stem.resize(object_name_max);
    for (char& c : stem)
        if (!std::isgraph(static_cast<unsigned char>(c)))
            c = '_';
    return stem.empty() ? "mesh" : stem;
}

std::string color_name(const std::array<float, 3>& c)
{
    char buf[16];
    auto byte = [](float v) {
        return unsigned(std::lround(std::min(1.0f, std::max(0.0f, v)) * 255.0f));
    };
    std::snprintf(buf, sizeof buf, "color_%02X%02X%02X", byte(c[0]), byte(c[1]), byte(c[2]));
    return buf;
}

class Gatherer {
public:
    Gatherer(BaseExporter& be, const Options& opt, double crease)
        : be_(be), opt_(opt), crease_(crease) {}

    // False with a message when the mesh cannot be written.
    bool gather(Gathered& g, std::string& error)
    {
        const size_t nv = be_.n_vertices();
        if (nv > size_t(UINT32_MAX)) {
            error = "more than 2^32 vertices";
            return false;
        }
        g.points.resize(3 * nv);
        for (size_t v = 0; v < nv; ++v) {
            const Vec3f p = be_.point(VertexHandle(int(v)));
            for (int k = 0; k < 3; ++k)
                g.points[3 * v + size_t(k)] = p[k];
        }
        if (opt_.check(Options::VertexTexCoord)) {
            g.uvs.resize(2 * nv);
            for (size_t v = 0; v < nv; ++v) {
                const OpenMesh::Vec2f t = be_.texcoord(VertexHandle(int(v)));
                g.uvs[2 * v] = t[0], g.uvs[2 * v + 1] = t[1];
            }
        }
        collect_polygons(g);
        if (!colors(g, error))
            return false;
        fan(g);
        return true;
    }

private:
    void collect_polygons(Gathered& g)
    {
        const bool status = be_.has_face_status();
        std::vector<VertexHandle> vh;
        for (size_t f = 0, nf = be_.n_faces(); f < nf; ++f) {
            const FaceHandle fh{int(f)};
            if (status && be_.status(fh).deleted())
                continue;
            be_.get_vhandles(fh, vh);
            if (vh.size() < 3) {
                ++g.faces_dropped;
                continue;
            }
            polygons_.push_back({uint32_t(corners_.size()), uint32_t(vh.size())});
            faces_.push_back(fh);
            for (const VertexHandle& h : vh)
                corners_.push_back(uint32_t(h.idx()));
        }
    }

    bool colors(Gathered& g, std::string& error)
    {
        if (!opt_.check(Options::FaceColor))
            return true;
        std::map<std::array<float, 3>, uint16_t> index;
        std::map<std::string, unsigned> names_used;
        polygon_material_.resize(polygons_.size());
        for (size_t p = 0; p < polygons_.size(); ++p) {
            const Vec3f c = be_.colorf(faces_[p]);
            const std::array<float, 3> rgb{{c[0], c[1], c[2]}};
            auto it = index.find(rgb);
            if (it == index.end()) {
                if (index.size() >= LIB3DSC_NO_MATERIAL) {
                    error = "more than 65535 distinct face colours (one material each)";
                    return false;
                }
                std::string name = color_name(rgb);
                // Float colours that round to the same bytes: color_RRGGBB.2, ...
                const unsigned seen = names_used[name]++;
                if (seen > 0)
                    name += "." + std::to_string(seen + 1);
                it = index.emplace(rgb, uint16_t(index.size())).first;
                g.material_names.push_back(name);
                g.material_colors.push_back(rgb);
            }
            polygon_material_[p] = it->second;
        }
        return true;
    }

    std::vector<Vec3f> polygon_normals(const Gathered& g) const
    {
        std::vector<Vec3f> normals(polygons_.size());
        const bool given = opt_.check(Options::FaceNormal);
        for (size_t p = 0; p < polygons_.size(); ++p)
            normals[p] = given ? be_.normal(faces_[p])
                               : polygon_normal(g.points, &corners_[polygons_[p].first], polygons_[p].count);
        return normals;
    }

    // Polygon (v0 v1 ... vn-1) becomes (v0 vi vi+1): its own edges stay
    // visible, the fan's diagonals are hidden edges.
    void fan(Gathered& g)
    {
        std::vector<uint32_t> masks;
        if (opt_.check(Options::VertexNormal) || opt_.check(Options::FaceNormal))
            masks = smoothing_masks(polygons_, corners_, polygon_normals(g), crease_, g.patches_flat);
        size_t triangles = 0;
        for (const Polygon& p : polygons_)
            triangles += p.count - 2;
        g.triangles.reserve(3 * triangles);
        g.edge_flags.reserve(triangles);
        if (!masks.empty())
            g.smoothing.reserve(triangles);
        if (!polygon_material_.empty())
            g.face_materials.reserve(triangles);
        for (size_t p = 0; p < polygons_.size(); ++p) {
            const uint32_t* c = &corners_[polygons_[p].first];
            const uint32_t n = polygons_[p].count;
            if (n > 3)
                ++g.polygons_fanned;
            for (uint32_t k = 0; k + 2 < n; ++k) {
                g.triangles.insert(g.triangles.end(), {c[0], c[k + 1], c[k + 2]});
                const bool ab = k == 0, ca = k + 3 == n;
                g.edge_flags.push_back(uint16_t((ca ? 1u : 0u) | 2u | (ab ? 4u : 0u)));
                if (!masks.empty())
                    g.smoothing.push_back(masks[p]);
                if (!polygon_material_.empty())
                    g.face_materials.push_back(polygon_material_[p]);
            }
        }
    }

    BaseExporter& be_;
    const Options opt_;
    const double crease_;
    std::vector<Polygon> polygons_;
    std::vector<FaceHandle> faces_;           // per polygon
    std::vector<uint32_t> corners_;           // vertex indices, polygon after polygon
    std::vector<uint16_t> polygon_material_;  // per polygon, when colours are written
};

// ---- writing ----------------------------------------------------------------

void begin(lib3dsc_writer& w, uint16_t id)
{
    lib3dsc_write_begin(&w, id, LIB3DSC_LENGTH_PATCH);
}

void put_u32(lib3dsc_writer& w, uint16_t id, uint32_t x)
{
    lib3dsc_value v;
    v.u32 = x;
    lib3dsc_write_chunk(&w, id, &v);
}

void put_color(lib3dsc_writer& w, uint16_t id, const std::array<float, 3>& rgb)
{
    lib3dsc_value v;
    std::copy(rgb.begin(), rgb.end(), v.color_f);
    begin(w, id);
    lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_COLOR_F, &v);
    lib3dsc_write_end(&w);
}

// Chunks begun with LIB3DSC_LENGTH_PATCH: the ones the plan holds.
uint32_t patched_chunks(const Gathered& g)
{
    return uint32_t(2 + 4 * g.material_names.size());
}

// The whole file.  Errors are sticky in the writer: the caller checks once.
void write_file(lib3dsc_writer& w, Gathered& g, std::vector<uint32_t>& scratch)
{
    begin(w, LIB3DSC_CHUNK_M3DMAGIC);
    put_u32(w, LIB3DSC_CHUNK_M3D_VERSION, 3);
    begin(w, LIB3DSC_CHUNK_MDATA);
    put_u32(w, LIB3DSC_CHUNK_MESH_VERSION, 3);
    lib3dsc_value v;
    v.f32 = 1.0f;
    lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_MASTER_SCALE, &v);
    static const std::array<float, 3> black{{0, 0, 0}};
    for (size_t i = 0; i < g.material_names.size(); ++i) {
        begin(w, LIB3DSC_CHUNK_MAT_ENTRY);
        v.str = g.material_names[i].c_str();
        lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_MAT_NAME, &v);
        put_color(w, LIB3DSC_CHUNK_MAT_AMBIENT, g.material_colors[i]);
        put_color(w, LIB3DSC_CHUNK_MAT_DIFFUSE, g.material_colors[i]);
        put_color(w, LIB3DSC_CHUNK_MAT_SPECULAR, black);
        lib3dsc_write_end(&w);
    }
    if (!g.points.empty()) {
        const lib3dsc_mesh m = g.mesh();
        const size_t bytes = lib3dsc_mesh_scratch_size(&m);
        scratch.resize((bytes + 3) / 4);
        lib3dsc_write_mesh(&w, &m, scratch.data(), bytes);
    }
    lib3dsc_write_end(&w);
    lib3dsc_write_end(&w);
}

std::string writer_message(const lib3dsc_writer& w)
{
    char buf[256];
    lib3dsc_format_error(lib3dsc_writer_error(&w), buf, sizeof buf);
    return buf;
}

bool failed(const lib3dsc_writer& w)
{
    return lib3dsc_writer_error(&w)->code != LIB3DSC_OK;
}

struct StreamSink {
    std::ostream& out;
    std::streamoff start;  // where the file begins in the stream
};

int sink_write(void* ctx, const void* data, size_t n)
{
    auto* s = static_cast<StreamSink*>(ctx);
    s->out.write(static_cast<const char*>(data), std::streamsize(n));
    return s->out ? 0 : -1;
}

int sink_seek(void* ctx, uint64_t offset)
{
    auto* s = static_cast<StreamSink*>(ctx);
    s->out.seekp(s->start + std::streamoff(offset));
    return s->out ? 0 : -1;
}

int discard(void*, const void*, size_t)
{
    return 0;
}

// Into a seekable file: one pass, lengths patched.
bool write_seekable(std::ostream& out, Gathered& g, std::string& error)
{
    StreamSink sink{out, std::streamoff(out.tellp())};
    lib3dsc_writer w;
    std::vector<uint32_t> scratch;
    lib3dsc_writer_init(&w, sink_write, sink_seek, &sink);
    write_file(w, g, scratch);
    if (failed(w)) {
        error = writer_message(w);
        return false;
    }
    return true;
}

// Into any stream, never seeking: a length plan recorded into nothing, then
// replayed into the stream.
bool write_unseekable(std::ostream& out, Gathered& g, std::string& error)
{
    std::vector<uint32_t> plan(patched_chunks(g)), scratch;
    lib3dsc_writer w;
    lib3dsc_writer_init(&w, discard, nullptr, nullptr);
    lib3dsc_writer_plan(&w, LIB3DSC_PLAN_RECORD, plan.data(), uint32_t(plan.size()));
    write_file(w, g, scratch);
    if (!failed(w)) {
        StreamSink sink{out, 0};
        lib3dsc_writer_init(&w, sink_write, nullptr, &sink);
        lib3dsc_writer_plan(&w, LIB3DSC_PLAN_REPLAY, plan.data(), uint32_t(plan.size()));
        write_file(w, g, scratch);
    }
    if (failed(w)) {
        error = writer_message(w);
        return false;
    }
    return true;
}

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

void log_written(const Gathered& g)
{
    const size_t nv = g.points.size() / 3, nt = g.triangles.size() / 3;
    if (g.polygons_fanned)
        omlog() << log_prefix << g.polygons_fanned
                << " polygons of more than 3 sides were written as fans of triangles\n";
    if (g.faces_dropped)
        omlog() << log_prefix << g.faces_dropped << " faces of fewer than 3 vertices were not written\n";
    if (g.patches_flat)
        omlog() << log_prefix << g.patches_flat
                << " smooth patches found all 32 smoothing groups taken around them and were written flat\n";
    if (nv > max_part || nt > max_part)
        omlog() << log_prefix << nv << " vertices and " << nt << " triangles: written as objects "
                << g.name << ".1, " << g.name << ".2, ... of at most 65535 vertices and faces each\n";
}

// The shared body of both write() overloads.
bool write_to(std::ostream& out, bool seekable, const std::string& filename,
              BaseExporter& be, const Options& opt, double crease)
{
    const std::string where = filename.empty() ? std::string() : filename + ": ";
    std::string error;
    if (!requested_present(be, opt, error)) {
        omerr() << log_prefix << where << "the mesh has no " << error << " to write\n";
        return false;
    }
    log_unsupported(opt);
    Gathered g;
    g.name = object_name(filename);
    Gatherer gatherer(be, opt, crease);
    const bool ok = gatherer.gather(g, error) &&
                    (seekable ? write_seekable(out, g, error) : write_unseekable(out, g, error));
    if (!ok) {
        omerr() << log_prefix << where << error << "\n";
        return false;
    }
    out.flush();
    if (!out) {
        omerr() << log_prefix << where << "cannot write the output\n";
        return false;
    }
    log_written(g);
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
    std::ofstream out(filename, std::ios::out | std::ios::binary | std::ios::trunc);
    if (!out) {
        omerr() << log_prefix << "cannot open " << filename << " for writing\n";
        return false;
    }
    if (write_to(out, true, filename, exporter, opt, crease_degrees_))
        return true;
    out.close();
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
    return write_to(out, false, std::string(), exporter, opt, crease_degrees_);
}

}  // namespace lib3dsc::openmesh
