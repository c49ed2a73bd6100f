// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
#include "place.hpp"

#include "import.hpp"  // the per-face material attribute's name
#include "lib3dsc/text.hpp"

#include <utility>

namespace lib3dsc::meshlab {

namespace {

using Allocator = vcg::tri::Allocator<CMeshO>;
using Mask = vcg::tri::io::Mask;

Point3m placed_point(const Mat4 &t, const Point3m &p)
{
    const std::array<double, 3> q = mat4_apply(t, {{double(p[0]), double(p[1]), double(p[2])}});
    return Point3m(Scalarm(q[0]), Scalarm(q[1]), Scalarm(q[2]));
}

void reverse_winding(CFaceO &f, bool wedges)
{
    std::swap(f.V(1), f.V(2));
    if (wedges)
        std::swap(f.WT(1), f.WT(2));
}

// One more drawing of block b (positions stored) into layer dst.
void add_copy(const StoredBlock &b, const std::vector<Point3m> &stored, const DrawnInstance &d, MeshModel &dst)
{
    CMeshO &src = b.layer->cm;
    const bool wedges = vcg::tri::HasPerWedgeTexCoord(src);
    if (wedges && !vcg::tri::HasPerWedgeTexCoord(dst.cm))
        dst.Enable(Mask::IOM_WEDGTEXCOORD);
    const size_t base = dst.cm.vert.size(), first_face = dst.cm.face.size();
    if (b.vertices > 0) {
        auto vi = Allocator::AddVertices(dst.cm, b.vertices);
        for (size_t i = 0; i < b.vertices; ++i, ++vi)
            vi->P() = placed_point(d.transform, stored[i]);
    }
    if (b.faces == 0)
        return;
    Allocator::AddFaces(dst.cm, b.faces);  // src may be dst: index it only after this
    auto src_material = Allocator::GetPerFaceAttribute<int>(src, face_material_attribute);
    auto dst_material = Allocator::GetPerFaceAttribute<int>(dst.cm, face_material_attribute);
    for (size_t j = 0; j < b.faces; ++j) {
        const CFaceO &from = src.face[b.first_face + j];
        CFaceO &to = dst.cm.face[first_face + j];
        for (int k = 0; k < 3; ++k) {
            const size_t v = size_t(vcg::tri::Index(src, from.cV(k))) - b.first_vertex;
            to.V(k) = &dst.cm.vert[base + v];
            if (wedges)
                to.WT(k) = from.cWT(k);
        }
        dst_material[first_face + j] = src_material[b.first_face + j];
        if (d.mirrors)
            reverse_winding(to, wedges);
    }
}

}  // namespace

PlaceCounts place_blocks(const Placement &at, std::vector<StoredBlock> &blocks,
                         const std::vector<std::string> &mesh_names, bool per_object,
                         std::vector<std::string> &notes, std::vector<MeshModel *> &added_layers)
{
    PlaceCounts counts;
    std::vector<std::vector<const DrawnInstance *>> uses(blocks.size());
    for (const DrawnInstance &d : at.drawn)
        if (!d.hidden && d.mesh < blocks.size())
            uses[d.mesh].push_back(&d);
    std::vector<std::vector<Point3m>> stored(blocks.size());
    for (size_t m = 0; m < blocks.size(); ++m) {
        if (uses[m].empty())
            continue;
        const CMeshO &cm = blocks[m].layer->cm;
        for (size_t i = 0; i < blocks[m].vertices; ++i)
            stored[m].push_back(cm.vert[blocks[m].first_vertex + i].cP());
    }
    // Copies first: they read the stored faces, which moving in place and
    // mirroring change.
    for (size_t m = 0; m < blocks.size(); ++m) {
        for (size_t k = 1; k < uses[m].size(); ++k) {
            const DrawnInstance &d = *uses[m][k];
            MeshModel *dst = blocks[m].layer;
            if (per_object && dst->parent) {
                const std::string label =
                    d.instance.empty() ? mesh_names[m] + "#" + std::to_string(k + 1) : d.instance;
                dst = dst->parent->addNewMesh(dst->fullName(), QString::fromStdString(lib3dsc::to_utf8(label)), false);
                added_layers.push_back(dst);
            }
            add_copy(blocks[m], stored[m], d, *dst);
        }
    }
    for (size_t m = 0; m < blocks.size(); ++m) {
        const StoredBlock &b = blocks[m];
        CMeshO &cm = b.layer->cm;
        if (uses[m].empty()) {
            for (size_t j = 0; j < b.faces; ++j)
                Allocator::DeleteFace(cm, cm.face[b.first_face + j]);
            for (size_t i = 0; i < b.vertices; ++i)
                Allocator::DeleteVertex(cm, cm.vert[b.first_vertex + i]);
            if (b.vertices + b.faces > 0)
                notes.push_back("object \"" + mesh_names[m] + "\": hidden at the segment start, left out");
            continue;
        }
        const DrawnInstance &d = *uses[m].front();
        if (d.transform != mat4_identity())  // as stored: left bit for bit
            for (size_t i = 0; i < b.vertices; ++i)
                cm.vert[b.first_vertex + i].P() = placed_point(d.transform, stored[m][i]);
        if (d.mirrors)
            for (size_t j = 0; j < b.faces; ++j)
                reverse_winding(cm.face[b.first_face + j], vcg::tri::HasPerWedgeTexCoord(cm));
        counts.drawn += uses[m].size();
        counts.vertices += uses[m].size() * b.vertices;
        counts.faces += uses[m].size() * b.faces;
    }
    // Deleted elements out last, once no block's indices are needed.
    std::vector<MeshModel *> compacted;
    for (size_t m = 0; m < blocks.size(); ++m) {
        MeshModel *layer = blocks[m].layer;
        bool done = false;
        for (MeshModel *c : compacted)
            done = done || c == layer;
        if (uses[m].empty() && !done) {
            Allocator::CompactEveryVector(layer->cm);
            compacted.push_back(layer);
        }
    }
    return counts;
}

}  // namespace lib3dsc::meshlab
