// SPDX-License-Identifier: BSD-3-Clause
// The reader's importer side: the scene layer's meshes, one at a time, into
// OpenMesh's BaseImporter, with the tallies the log and the Options report.
#ifndef LIB3DSC_OPENMESH_MESH_SINK_HPP
#define LIB3DSC_OPENMESH_MESH_SINK_HPP

#include "halfedges.hpp"
#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"

#include <OpenMesh/Core/IO/Options.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace lib3dsc::openmesh {

using OpenMesh::FaceHandle;
using OpenMesh::VertexHandle;
using OpenMesh::IO::BaseImporter;
using OpenMesh::IO::Options;

inline OpenMesh::Vec3f unit_rgb(const Rgb& c)
{
    auto clamp01 = [](float v) { return std::min(1.0f, std::max(0.0f, v)); };
    return OpenMesh::Vec3f(clamp01(c[0]), clamp01(c[1]), clamp01(c[2]));
}

// Each material's face colour as the Scene had it when a mesh ended (a
// copy: the read may still be adding materials on its own thread).
struct MaterialColour {
    bool defined;
    Rgb diffuse;
};
using MaterialColours = std::vector<MaterialColour>;

inline MaterialColours material_colours(const Scene& scene)
{
    MaterialColours out;
    out.reserve(scene.materials.size());
    for (const Material& m : scene.materials)
        out.push_back(MaterialColour{m.defined, m.diffuse});
    return out;
}

// Feeds the meshes of one file into the importer as the scene layer
// completes them, and keeps the tallies the log and the Options report.
class MeshSink {
public:
    MeshSink(BaseImporter& importer, const Options& wanted, const Scene& scene)
        : importer_(importer), scene_(scene),
          want_uv_(wanted.vertex_has_texcoord()), want_color_(wanted.face_has_color()),
          want_normals_(wanted.vertex_has_normal()),
          halfedge_normals_(want_normals_ && may_have_halfedge_normals(importer))
    {
        corner_.resize(3);
    }

    // The mesh as stored, or (transform given) placed by it, the winding
    // reversed where it mirrors; colours: the materials when it ended
    // (read only when face colours are wanted).
    void add(const Mesh& mesh, const MaterialColours& colours, const Mat4* transform = nullptr,
             bool mirrors = false)
    {
        colours_ = &colours;
        const size_t nv = mesh.vertex_count();
        const size_t nf = mesh.face_count();
        reserve(nv, nf);
        const float* points = mesh.points.data();
        if (transform) {
            place_points(mesh, *transform, placed_);
            points = placed_.data();
        }
        order_ = mirrors ? std::array<int, 3>{{0, 2, 1}} : std::array<int, 3>{{0, 1, 2}};

        const size_t base = importer_.n_vertices();
        const bool uv = want_uv_ && !mesh.uvs.empty();  // one per vertex, or none
        for (size_t i = 0; i < nv; ++i) {
            const float* p = &points[3 * i];
            const VertexHandle vh = importer_.add_vertex(OpenMesh::Vec3f(p[0], p[1], p[2]));
            if (uv)
                importer_.set_texcoord(vh, uv_of(mesh, i));
        }
        uv_read_ = uv_read_ || uv;

        if (want_normals_ && nf > 0) {
            smooth_normals(mesh, normals_);
            if (transform) {
                place_normals(normals_.normals, *transform, placed_normals_);
                normals_.normals.swap(placed_normals_);
            }
        }
        // The faces OpenMesh can take, their corners in the order added.
        triangles_.clear();
        source_face_.clear();
        for (size_t f = 0; f < nf; ++f) {
            const Face& face = mesh.faces[f];
            const uint32_t idx[3] = {face.a, face.b, face.c};
            // The scene layer has dropped faces that point past the vertices.
            if (idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2]) {
                ++degenerate;
                continue;
            }
            triangles_.push_back(Triangle{{idx[order_[0]], idx[order_[1]], idx[order_[2]]}});
            source_face_.push_back(uint32_t(f));
        }
        if (!halfedge_normals_ && halfedges_.build(triangles_, nv)) {
            const size_t first = halfedges_.emit(importer_, base);
            for (size_t i = 0; i < source_face_.size(); ++i)
                color_face(mesh, source_face_[i], FaceHandle(int(first + i)));
        } else {
            // A face that does not fit the topology goes onto three new
            // copies of its vertices; only the attributes make each copy
            // worth spotting.
            const bool copies_need_attributes = uv || want_normals_;
            const size_t vertices = base + nv;
            for (size_t i = 0; i < triangles_.size(); ++i)
                add_face(mesh, source_face_[i], triangles_[i], base, uv, copies_need_attributes);
            if (!copies_need_attributes)
                non_manifold += (importer_.n_vertices() - vertices) / 3;
        }
        if (want_normals_ && nf > 0)
            set_vertex_normals(nv, base);
    }

    // The whole read's totals, known up front: one reserve.
    void reserve_total(size_t nv, size_t nf)
    {
        // room for the copies of a few non-manifold faces
        reserve_exactly(nv + nv / 64, nf);
    }

    // Faces whose material was only defined after them get their colour now.
    void finish()
    {
        for (const auto& [fh, material] : late_colors_) {
            const Material& m = scene_.materials[size_t(material)];
            if (m.defined) {
                importer_.set_color(fh, unit_rgb(m.diffuse));
                color_read_ = true;
            }
        }
        late_colors_.clear();
    }

    void progress(uint64_t done, uint64_t total)
    {
        bytes_done_ = done;
        bytes_total_ = total;
    }

    // Whether add() reads its MaterialColours.
    bool wants_colours() const { return want_color_; }

    Options read_options() const
    {
        Options out;
        if (uv_read_)
            out += Options::VertexTexCoord;
        if (color_read_)
            out += Options::FaceColor;
        if (normals_read_)
            out += Options::VertexNormal;
        return out;
    }

    size_t degenerate = 0;    // a corner repeated: not added
    size_t non_manifold = 0;  // added on their own copies of their vertices

private:
    // Whether the target mesh keeps halfedge normals (OpenMesh's name for
    // the property); an importer without a kernel may.
    static bool may_have_halfedge_normals(BaseImporter& importer)
    {
        OpenMesh::BaseKernel* kernel = importer.kernel();
        return !kernel || kernel->_get_hprop("h:normals") != nullptr;
    }

    static OpenMesh::Vec2f uv_of(const Mesh& mesh, size_t i)
    {
        return OpenMesh::Vec2f(mesh.uvs[2 * i], mesh.uvs[2 * i + 1]);
    }

    OpenMesh::Vec3f corner_normal(size_t f, int k) const
    {
        const float* n = &normals_.normals[3 * size_t(normals_.corners[3 * f + size_t(k)])];
        return OpenMesh::Vec3f(n[0], n[1], n[2]);
    }

    // One face through the importer's add_face, which checks it against the
    // mesh so far and copies its vertices where it does not fit.
    void add_face(const Mesh& mesh, size_t f, const Triangle& t, size_t base, bool uv,
                  bool copies_need_attributes)
    {
        for (int k = 0; k < 3; ++k) {
            corner_[size_t(k)] = VertexHandle(int(base + t.v[k]));
            // Before add_face: the importer hands these to the face's halfedges.
            if (want_normals_)
                importer_.set_normal(corner_[size_t(k)], corner_normal(f, order_[size_t(k)]));
        }
        const size_t vertices_before = copies_need_attributes ? importer_.n_vertices() : 0;
        const FaceHandle fh = importer_.add_face(corner_);
        if (!fh.is_valid()) {
            ++degenerate;
            return;
        }
        if (copies_need_attributes && importer_.n_vertices() != vertices_before)
            copied_face(mesh, f, t, vertices_before, uv);
        color_face(mesh, f, fh);
    }

    // The importer adds a face that does not fit the mesh's topology on new
    // copies of its three vertices: give them the corners' attributes.
    // Counted here when there are attributes, else from the vertices added.
    void copied_face(const Mesh& mesh, size_t f, const Triangle& t, size_t first_copy, bool uv)
    {
        ++non_manifold;
        for (int k = 0; k < 3; ++k) {
            const VertexHandle copy(int(first_copy + size_t(k)));
            if (uv)
                importer_.set_texcoord(copy, uv_of(mesh, t.v[k]));
            if (want_normals_)
                importer_.set_normal(copy, corner_normal(f, order_[size_t(k)]));
        }
    }

    void color_face(const Mesh& mesh, size_t f, FaceHandle fh)
    {
        if (!want_color_ || f >= mesh.face_material.size())
            return;
        const int32_t material = mesh.face_material[f];
        if (material < 0 || size_t(material) >= colours_->size())
            return;
        const MaterialColour& m = (*colours_)[size_t(material)];
        if (m.defined) {
            importer_.set_color(fh, unit_rgb(m.diffuse));
            color_read_ = true;
        } else {
            late_colors_.emplace_back(fh, material);
        }
    }

    // One normal per vertex: the mean of its smoothing groups' normals (the
    // groups' own normals are on the halfedges).
    void set_vertex_normals(size_t nv, size_t base)
    {
        sums_.assign(3 * nv, 0.0f);
        for (size_t p = 0; p < normals_.point_source.size(); ++p) {
            const size_t v = normals_.point_source[p];
            for (int k = 0; k < 3; ++k)
                sums_[3 * v + size_t(k)] += normals_.normals[3 * p + size_t(k)];
        }
        for (size_t v = 0; v < nv; ++v) {
            OpenMesh::Vec3f n(sums_[3 * v], sums_[3 * v + 1], sums_[3 * v + 2]);
            const float len = n.norm();
            // zero for a vertex no face uses
            importer_.set_normal(VertexHandle(int(base + v)), len > 0.0f ? n / len : n);
        }
        normals_read_ = true;
    }

    // Without reserve_total (a stream): reserve the whole mesh's arrays once
    // where possible, the counts so far scaled by the bytes still to come
    // (the stream's size is known).  Without that, or when the guess or the
    // totals fall short, grow by half: reserving each object's exact total
    // would copy every array once per object.
    void reserve(size_t nv, size_t nf)
    {
        const size_t want_v = importer_.n_vertices() + nv;
        const size_t want_f = importer_.n_faces() + nf;
        if (want_v <= reserved_v_ && want_f <= reserved_f_)
            return;
        size_t next_v = reserved_v_ + reserved_v_ / 2, next_f = reserved_f_ + reserved_f_ / 2;
        if (bytes_done_ > 0 && bytes_total_ > bytes_done_) {
            const double rest = double(bytes_total_) / double(bytes_done_) * 1.02;
            next_v = std::max(next_v, size_t(double(want_v) * rest));
            next_f = std::max(next_f, size_t(double(want_f) * rest));
        }
        reserve_exactly(std::max(want_v, next_v), std::max(want_f, next_f));
    }

    void reserve_exactly(size_t nv, size_t nf)
    {
        reserved_v_ = nv;
        reserved_f_ = nf;
        // edges: V + F - 2 on a closed mesh of genus 0
        importer_.reserve(unsigned(reserved_v_), unsigned(reserved_v_ + reserved_f_),
                          unsigned(reserved_f_));
    }

    BaseImporter& importer_;
    const Scene& scene_;
    const bool want_uv_, want_color_, want_normals_;
    // The smoothing groups' normals go onto halfedges: only the importer's
    // add_face sets those, face by face.
    const bool halfedge_normals_;
    bool uv_read_ = false, color_read_ = false, normals_read_ = false;
    const MaterialColours* colours_ = nullptr;  // add()'s
    BaseImporter::VHandles corner_;
    SmoothNormals normals_;
    std::vector<float> sums_;
    std::vector<Triangle> triangles_;      // this mesh's faces OpenMesh can take
    std::vector<uint32_t> source_face_;    // per triangle: its face in the mesh
    HalfedgeBuilder halfedges_;
    std::vector<float> placed_, placed_normals_;   // this mesh placed (keyframer placement)
    std::array<int, 3> order_{{0, 1, 2}};          // corner order: {0, 2, 1} reverses the winding
    std::vector<std::pair<FaceHandle, int32_t>> late_colors_;
    size_t reserved_v_ = 0, reserved_f_ = 0;
    uint64_t bytes_done_ = 0, bytes_total_ = 0;  // of the input, 0 if unknown
};

}  // namespace lib3dsc::openmesh

#endif
