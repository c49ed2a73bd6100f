// SPDX-License-Identifier: BSD-3-Clause
//
// glTF import, shared by its parts: accessor reading (import_accessors.cpp),
// materials and images (import_materials.cpp), meshes (import_meshes.cpp)
// and the node tree (import_tree.cpp); import_gltf.cpp drives them.
#ifndef LIB3DSC_GLTF_IMPORT_INTERNAL_HPP
#define LIB3DSC_GLTF_IMPORT_INTERNAL_HPP

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "import_animation.hpp"
#include "lib3dsc/gltf_import.hpp"
#include "lib3dsc/keyframer.hpp"
#include "lib3dsc/names.hpp"
#include "lib3dsc/scene.hpp"

namespace tinygltf {
class Model;
}

namespace lib3dsc {
namespace gltf {

// Accessor `index` as count x components doubles (normalized integers to
// -1..1 / 0..1 as glTF defines them, sparse substitutions applied).  Every
// byte read is bounds-checked; false with error set when the accessor, its
// view or its buffer is out of range.
bool read_accessor(const tinygltf::Model &model, int index, std::vector<double> &out, int &components,
                   std::string &error);
// An index accessor (unsigned byte, short or int scalars).
bool read_indices(const tinygltf::Model &model, int index, std::vector<uint32_t> &out, std::string &error);

// A little-endian 32-bit word (glTF's buffers and the .glb header).
inline uint32_t le32(const unsigned char *p)
{
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// What the import parts share.
struct ImportState {
    const tinygltf::Model &model;
    const ImportOptions &opt;
    Scene &scene;
    ImportResult &result;
    ObjectNames object_names, material_names;
    std::vector<int> material_of;   // glTF material -> Scene::materials index
    std::map<std::string, bool> warned;

    void warn_once(const std::string &key, const std::string &text)
    {
        if (!warned[key]) {
            warned[key] = true;
            result.warnings.push_back(text);
        }
    }
    // A 3DS name for a glTF one by names.hpp's rule, the rename recorded.
    std::string object_name(const std::string &wanted);
    std::string material_name(const std::string &wanted);
};

// glTF materials -> Scene::materials (all of them, in order), their images
// written into opt.texture_dir.
void import_materials(ImportState &st);

// One glTF mesh as 3DS geometry in the mesh's own space: vertices welded by
// position and UV, triangles, per-corner normals, per-face material.
struct MeshGeometry {
    std::vector<double> points;      // x y z per vertex
    std::vector<float> uvs;          // u v per vertex (3DS's, V flipped), or empty
    std::vector<uint32_t> corners;   // 3 per face
    std::vector<float> normals;      // 9 per face (the glTF's, or 0 where it had none)
    std::vector<uint8_t> has_normal; // per face
    std::vector<int32_t> face_material;
    bool ok = false;
};
MeshGeometry mesh_geometry(ImportState &st, int mesh);

// The Scene mesh named `name` from geometry g, its vertices through `to_stored`
// (glTF mesh space -> the stored vertices), matrix the mesh matrix, faces
// rewound when `rewind`.  Smoothing groups from the normals (smoothing.hpp).
Mesh scene_mesh(ImportState &st, const MeshGeometry &g, const std::string &name, const Mat4 &to_stored,
                const std::array<float, 12> &matrix, bool rewind);

// The default scene's node tree -> keyframer nodes and meshes.
void import_tree(ImportState &st, std::vector<ImportedNode> &nodes);

}  // namespace gltf
}  // namespace lib3dsc

#endif
