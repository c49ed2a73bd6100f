// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
// Each object the scene layer delivers is appended to a MeshLab mesh as it
// completes, so only one object's arrays are held besides MeshLab's copy.
// Colours and texture numbers wait for the end of the file: a face list may
// name a material whose MAT_ENTRY comes later.
#include "import.hpp"
#include "place.hpp"

#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"
#include "lib3dsc/text.hpp"
#include "lib3dsc/texture.hpp"

#include <QFileInfo>

#include <cmath>
#include <string>
#include <vector>

namespace lib3dsc::meshlab {

const char *const face_material_attribute = "lib3dsc_material";
const char *const material_names_attribute = "lib3dsc_material_names";

namespace {

using Allocator = vcg::tri::Allocator<CMeshO>;
using Mask = vcg::tri::io::Mask;

// MeshLab's own colour for a face without a material (the stock plugin's too).
const vcg::Color4b no_material_colour(204, 204, 204, 255);

unsigned char colour_byte(float v)
{
    const float clamped = v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v;
    return static_cast<unsigned char>(std::lround(clamped * 255.0f));
}

class Importer {
public:
    Importer(MeshModel &target, bool one_layer_per_object, ImportResult &result)
        : target_(target), per_object_(one_layer_per_object), result_(result)
    {
        if (per_object_ && target_.parent == nullptr) {
            per_object_ = false;
            note("one layer per object needs a MeshLab document: all objects go into one mesh");
        }
    }

    void add(lib3dsc::Mesh &mesh)
    {
        MeshModel &model = layer_for(mesh);
        CMeshO &cm = model.cm;
        const size_t nv = mesh.vertex_count();
        std::vector<const lib3dsc::Face *> kept;
        kept.reserve(mesh.faces.size());
        for (const lib3dsc::Face &f : mesh.faces) {
            if (f.a < nv && f.b < nv && f.c < nv)
                kept.push_back(&f);
        }
        if (kept.size() != mesh.faces.size())
            note("object \"" + mesh.name + "\": " + std::to_string(mesh.faces.size() - kept.size()) +
                 " faces with a vertex index beyond its " + std::to_string(nv) + " vertices left out");

        const size_t base = cm.vert.size();
        if (nv > 0) {
            auto vi = Allocator::AddVertices(cm, nv);
            for (size_t i = 0; i < nv; ++i, ++vi)
                vi->P() = Point3m(mesh.points[3 * i], mesh.points[3 * i + 1], mesh.points[3 * i + 2]);
        }
        const bool uvs = mesh.uvs.size() >= 2 * nv && nv > 0;
        if (uvs && !vcg::tri::HasPerWedgeTexCoord(cm))
            model.Enable(Mask::IOM_WEDGTEXCOORD);
        if (!kept.empty()) {
            const size_t first_face = cm.face.size();
            Allocator::AddFaces(cm, kept.size());
            auto material = Allocator::GetPerFaceAttribute<int>(cm, face_material_attribute);
            for (size_t j = 0; j < kept.size(); ++j) {
                CFaceO &face = cm.face[first_face + j];
                const uint16_t corner[3] = {kept[j]->a, kept[j]->b, kept[j]->c};
                for (int k = 0; k < 3; ++k) {
                    face.V(k) = &cm.vert[base + corner[k]];
                    if (vcg::tri::HasPerWedgeTexCoord(cm)) {
                        face.WT(k).U() = uvs ? mesh.uvs[2 * size_t(corner[k])] : 0.0f;
                        face.WT(k).V() = uvs ? mesh.uvs[2 * size_t(corner[k]) + 1] : 0.0f;
                        face.WT(k).N() = -1;  // set in finish() from the face's material
                    }
                }
                const size_t index = size_t(kept[j] - mesh.faces.data());
                material[first_face + j] = index < mesh.face_material.size() ? mesh.face_material[index] : -1;
            }
        }
        if (uvs)
            result_.mask |= Mask::IOM_WEDGTEXCOORD;
        StoredBlock block;
        block.layer = &model;
        block.first_vertex = base;
        block.vertices = nv;
        block.first_face = cm.face.size() - kept.size();
        block.faces = kept.size();
        blocks_.push_back(block);
        refs_.push_back(MeshRef::of(mesh));
        names_.push_back(mesh.name);
        result_.meshes += 1;
        result_.vertices += nv;
        result_.faces += kept.size();
    }

    // Every object where the keyframer draws it at the segment start.
    void place(const lib3dsc::Scene &scene)
    {
        if (scene.keyframer.nodes.empty())
            return;  // drawn as stored: nothing to move
        const Placer placer(scene.keyframer, refs_);
        const Placement at = placer.place();
        for (const std::string &w : placer.warnings())
            note(w);
        for (const std::string &w : at.warnings)
            note(w);
        std::vector<std::string> notes;
        std::vector<MeshModel *> added;
        const PlaceCounts c = place_blocks(at, blocks_, names_, per_object_, notes, added);
        for (const std::string &n : notes)
            note(n);
        layers_.insert(layers_.end(), added.begin(), added.end());
        result_.placed = true;
        result_.drawn = c.drawn;
        result_.vertices = c.vertices;
        result_.faces = c.faces;
    }

    // Colours, texture numbers and names, once every material is known.
    void finish(const lib3dsc::Scene &scene, const std::string &path)
    {
        std::vector<std::string> names;
        for (const lib3dsc::Material &m : scene.materials)
            names.push_back(m.name);
        result_.material_names = names;
        bool any_material = false;
        for (MeshModel *model : layers_) {
            auto material = Allocator::GetPerFaceAttribute<int>(model->cm, face_material_attribute);
            for (const CFaceO &f : model->cm.face)
                any_material = any_material || material[f] >= 0;
        }
        if (any_material)
            result_.mask |= Mask::IOM_FACECOLOR;

        lib3dsc::TextureFinder finder = lib3dsc::TextureFinder::for_model(path);
        for (MeshModel *model : layers_) {
            CMeshO &cm = model->cm;
            Allocator::GetPerMeshAttribute<std::vector<std::string>>(cm, material_names_attribute)() = names;
            auto material = Allocator::GetPerFaceAttribute<int>(cm, face_material_attribute);
            std::vector<int> texture_of(scene.materials.size(), -1);
            for (size_t i = 0; i < scene.materials.size(); ++i) {
                const lib3dsc::MapInfo *map = scene.materials[i].find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
                if (map && !map->file_name.empty())
                    texture_of[i] = texture_number(cm, map->file_name, finder);
            }
            if (any_material)
                model->Enable(Mask::IOM_FACECOLOR);
            for (CFaceO &f : cm.face) {
                const int m = material[f];
                const bool known = m >= 0 && size_t(m) < scene.materials.size();
                if (any_material) {
                    if (known) {
                        const lib3dsc::Rgb &d = scene.materials[size_t(m)].diffuse;
                        f.C() = vcg::Color4b(colour_byte(d[0]), colour_byte(d[1]), colour_byte(d[2]), 255);
                    } else {
                        f.C() = no_material_colour;
                    }
                }
                if (vcg::tri::HasPerWedgeTexCoord(cm) && known)
                    for (int k = 0; k < 3; ++k)
                        f.WT(k).N() = short(texture_of[size_t(m)]);
            }
            // MeshLab updates the mesh it opened into; layers added here
            // get the same from us (MeshModel::UpdateBoxAndNormals).
            if (model != &target_)
                model->UpdateBoxAndNormals();
        }
        result_.mask |= Mask::IOM_VERTCOORD | Mask::IOM_FACEINDEX;
    }

    // After a failed read: layers this import added are taken out again.
    void discard_layers()
    {
        for (MeshModel *model : layers_)
            if (model != &target_)
                target_.parent->delMesh(model);
        layers_.clear();
    }

private:
    MeshModel &layer_for(const lib3dsc::Mesh &mesh)
    {
        if (layers_.empty()) {
            layers_.push_back(&target_);
            if (per_object_)
                target_.setLabel(QString::fromStdString(lib3dsc::to_utf8(mesh.name)));
        } else if (per_object_) {
            layers_.push_back(
                target_.parent->addNewMesh(target_.fullName(), QString::fromStdString(lib3dsc::to_utf8(mesh.name)), false));
        }
        return *layers_.back();
    }

    // Index of the texture in cm.textures, added when new: the file's name
    // as it is on disk beside the model (the scene layer's lookup rule:
    // "IMAGE1.JPG" finds image1.jpg), else the stored file name.
    int texture_number(CMeshO &cm, const std::string &stored, lib3dsc::TextureFinder &finder)
    {
        std::string warning;
        const std::string found = finder.find(stored, &warning);
        const std::string name = found.empty() ? lib3dsc::texture_file_name(stored)
                                               : QFileInfo(QString::fromStdString(found)).fileName().toStdString();
        for (size_t i = 0; i < cm.textures.size(); ++i)
            if (cm.textures[i] == name)
                return int(i);
        cm.textures.push_back(name);
        bool listed = false;
        for (const std::string &t : result_.texture_names)
            listed = listed || t == name;
        if (!listed) {
            result_.texture_names.push_back(name);
            if (found.empty())
                note(warning);
        }
        return int(cm.textures.size() - 1);
    }

    void note(const std::string &warning)
    {
        result_.warnings.push_back(warning);
        result_.warning_count += 1;
    }

    MeshModel &target_;
    bool per_object_;
    ImportResult &result_;
    std::vector<MeshModel *> layers_;
    std::vector<StoredBlock> blocks_;   // per object, in file order
    std::vector<MeshRef> refs_;
    std::vector<std::string> names_;
};

}  // namespace

ImportResult import_3ds(const std::string &path, MeshModel &target, bool one_layer_per_object,
                        bool as_stored, vcg::CallBackPos *progress)
{
    ImportResult result;
    Importer importer(target, one_layer_per_object, result);
    lib3dsc::Scene scene;
    lib3dsc::ReadOptions options;
    options.on_mesh = [&](lib3dsc::Mesh &mesh) { importer.add(mesh); };
    int percent = -1;  // MeshLab's bar is told only when the percentage moves
    if (progress)
        options.on_progress = [progress, &percent](uint64_t done, uint64_t total) {
            const int now = total > 0 ? int(100 * done / total) : -1;
            if (now != percent) {
                percent = now;
                progress(now, "Reading 3DS (lib3dsc)");
            }
        };
    const lib3dsc::ReadResult read = lib3dsc::read_path(path, scene, options);

    std::vector<std::string> ours;
    ours.swap(result.warnings);
    result.warnings = scene.warnings;
    result.warnings.insert(result.warnings.end(), ours.begin(), ours.end());
    result.warning_count += scene.warning_count;
    if (!read) {
        importer.discard_layers();
        result.error = read.message;
        return result;
    }
    if (!as_stored)
        importer.place(scene);
    importer.finish(scene, path);
    result.ok = true;
    return result;
}

}  // namespace lib3dsc::meshlab
