// SPDX-License-Identifier: BSD-3-Clause
// The Python module's read step, without Python: a Scene read by the scene
// layer, its meshes as stored or as the keyframer draws them (Placer), each
// in the arrays the module hands to numpy (faces widened to uint32, the
// edge flags apart), or, for a drawn mesh's arrays that equal the stored
// ones, left in the stored mesh (the module views them).  Runs with the
// GIL released.
#ifndef LIB3DSC_PY_DRAWN_SCENE_HPP
#define LIB3DSC_PY_DRAWN_SCENE_HPP

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc_py {

struct OutMesh {
    std::string name;
    uint32_t mesh_index = 0;      // the stored mesh (Scene::meshes order)
    int node = -1;                // keyframer node drawing it, -1: as stored
    std::string instance;         // the node's INSTANCE_NAME
    bool mirrored = false;        // the transform mirrors (winding reversed)
    bool hidden = false;          // OBJ_HIDDEN on the stored mesh
    lib3dsc::ObjectFlags object;  // its object's other flags
    std::vector<float> points;    // x y z per vertex
    std::vector<float> uv;        // u v per vertex, or empty
    bool has_uv = false;
    // keyframer: points (an identity transform), and uv, smoothing and
    // face_material, are the stored mesh's (Scene::meshes[mesh_index]), not in here
    bool stored_points = false;
    bool stored_arrays = false;
    // The faces and edge flags are in DrawnScene::block (as stored: face_count
    // of them, each mesh its own; keyframer: the stored mesh's count, drawings of
    // a mesh sharing its edge flags, and its faces where wound alike), and so
    // are a keyframer read's placed points
    size_t face_count = 0;
    const float *drawn_points = nullptr;
    const uint32_t *drawn_faces = nullptr;
    const uint16_t *drawn_edge_flags = nullptr;
    std::vector<uint32_t> smoothing;
    std::vector<int32_t> face_material;
    std::array<double, 16> matrix{};   // row-major 4x4
};

struct ReadRequest {
    bool strict = false;
    bool keyframer = true;             // false: as stored
    std::optional<double> frame;       // keyframer only; default the segment start
};

// Where each array goes in a Block: 64-byte aligned, as malloc's would be at least.
struct BlockPlan {
    size_t bytes = 0;
    size_t take(size_t n)
    {
        const size_t at = bytes;
        bytes += (n + 63) & ~size_t(63);
        return at;
    }
};

// One allocation for the arrays of every drawing of a read, on huge pages where
// the kernel gives them: a fresh 4 KiB page costs about as much as filling it.
class Block {
public:
    explicit Block(size_t bytes);
    ~Block();
    Block(const Block &) = delete;
    Block &operator=(const Block &) = delete;
    char *data() { return data_; }

private:
    char *data_ = nullptr;
};

struct DrawnScene {
    lib3dsc::Scene scene;              // as_stored: its meshes' vectors moved out into `meshes`
    lib3dsc::ReadResult result;
    std::vector<OutMesh> meshes;
    std::vector<size_t> vertex_counts; // of scene.meshes, as read
    double frame = 0;                  // the time placed at (keyframer)
    std::vector<std::string> placement_warnings;
    std::unique_ptr<Block> block;      // keyframer: the drawings' arrays
};

// Read from a path or a buffer, then place.  Never throws for bad input
// (the result says); std::bad_alloc propagates.
void read_path(const std::string &path, const ReadRequest &req, DrawnScene &out);
void read_buffer(const void *data, size_t size, const ReadRequest &req, DrawnScene &out);

}  // namespace lib3dsc_py

#endif
