// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer (C++17): the core's event stream turned into meshes,
// materials, lights, cameras and the keyframer hierarchy.  It is what the
// VTK reader and the OpenMesh module build on; it never re-parses bytes.
//
//     lib3dsc::Scene scene;
//     lib3dsc::ReadOptions opt;
//     opt.on_mesh = [&](lib3dsc::Mesh& m) { use(m); };   // each mesh once complete
//     lib3dsc::ReadResult r = lib3dsc::read_path("x.3ds", scene, opt);
//     if (!r) std::cerr << r.message << "\n";  // "offset N (0x..): 4D4D/3D3D/...: ..."
//
// Meshes.  Each N_TRI_OBJECT (0x4100) is delivered to ReadOptions::on_mesh
// at its END, so only one object's geometry is held at a time; the callback
// may move the vectors out.  Without on_mesh the meshes are kept in
// Scene::meshes.  Vertices, faces and UVs are exactly what the file stores
// (3DS stores vertices in world space; the mesh matrix is informational).
//
// Materials.  Scene::materials is the table of MAT_ENTRY blocks in file
// order.  Mesh::face_material indexes it.  A face list (0x4130) naming a
// material not seen yet appends a placeholder (defined == false) that a later
// MAT_ENTRY of that name fills, so indices never move.
//
// Values.  Percentages become fractions 0..1 (INT_PERCENTAGE / 100; a float
// percent above 1 is taken as 0..100).  Colours prefer the "as edited" form
// (0x0010/0x0011) and fall back to the linear one (0x0012/0x0013).  Map U/V
// scale is 0xA354/0xA356 (3dsinfo.txt swaps them); rotation 0xA35C, degrees.
//
// Errors.  ReadResult carries the core's message from lib3dsc_format_error
// (byte offset and chunk path), or an I/O message.  Lenient mode (the
// default) keeps what a damaged file still holds and lists its warnings.
#ifndef LIB3DSC_SCENE_HPP
#define LIB3DSC_SCENE_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "lib3dsc/lib3dsc.h"

namespace lib3dsc {

using Vec3 = std::array<float, 3>;
using Rgb = std::array<float, 3>;  // 0..1

enum class RootKind { unknown, model /* 4D4D .3ds */, project /* C23D .prj */, library /* 3DAA .mli */ };

// One texture or mask block of a material (0xA200..0xA34C).
struct MapInfo {
    uint16_t chunk_id = 0;       // 0xA200 texture1, 0xA230 bump, ...
    std::string kind;            // "texture1", "bump", "opacity_mask", ... (map_kind_name)
    std::string file_name;       // MAT_MAPNAME
    float amount = 1.0f;         // the block's percent chunk, 0..1
    float u_scale = 1.0f, v_scale = 1.0f, u_offset = 0.0f, v_offset = 0.0f;
    float rotation = 0.0f;       // degrees
    uint16_t tiling = 0;         // MAT_MAP_TILING flags
};

struct Material {
    std::string name;
    bool defined = false;        // a MAT_ENTRY was read (else only named by a face list)
    Rgb ambient{{0, 0, 0}}, diffuse{{0, 0, 0}}, specular{{0, 0, 0}};
    float shininess = 0.0f;      // 0xA040
    float shininess_strength = 0.0f;  // 0xA041
    float transparency = 0.0f;   // 0xA050
    float self_illum = 0.0f;     // 0xA084
    bool two_sided = false;      // 0xA081
    uint16_t shading = 0;        // 0xA100
    std::vector<MapInfo> maps;   // in file order
    const MapInfo *find_map(uint16_t chunk_id) const;
};

struct Face {
    uint16_t a, b, c;
    uint16_t flags;              // bit 0 CA, 1 BC, 2 AB edge visible; 3, 4 U/V wrap
};

struct Mesh {
    std::string name;            // of its NAMED_OBJECT
    uint32_t index = 0;          // 0, 1, 2 ... in file order
    std::vector<float> points;   // x y z per vertex
    std::vector<float> uvs;      // u v per vertex, or empty (no TEX_VERTS)
    std::vector<Face> faces;
    std::vector<uint32_t> smoothing;     // one mask per face (0 when the file has none)
    std::vector<int32_t> face_material;  // one per face: index into Scene::materials, -1 none
    bool has_smoothing = false;  // the file has a SMOOTH_GROUP chunk
    bool has_matrix = false;
    std::array<float, 12> matrix{{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}};  // X, Y, Z axes, origin
    bool hidden = false;         // OBJ_HIDDEN
    size_t vertex_count() const { return points.size() / 3; }
    size_t face_count() const { return faces.size(); }
};

struct Light {
    std::string name;
    Vec3 position{{0, 0, 0}};
    Rgb color{{1, 1, 1}};
    float multiplier = 1.0f;     // DL_MULTIPLIER
    bool off = false;            // DL_OFF
    bool spot = false;           // has DL_SPOTLIGHT
    Vec3 target{{0, 0, 0}};
    float hotspot = 0.0f, falloff = 0.0f;  // degrees
};

struct Camera {
    std::string name;
    Vec3 position{{0, 0, 0}}, target{{0, 0, 0}};
    float roll = 0.0f;           // degrees
    float lens = 0.0f;           // focal length, mm
    float near_range = 0.0f, far_range = 0.0f;  // CAM_RANGES, 0 if absent
};

// A keyframer node (0xB001..0xB007).
struct Node {
    uint16_t chunk_id = 0;       // 0xB002 object, 0xB003 camera, ...
    int32_t id = -1;             // NODE_ID (0xB030), -1 if absent
    int32_t parent = -1;         // NODE_HDR parent id, -1 for none (0xFFFF)
    std::string name;            // NODE_HDR name: the object it animates ("$$$DUMMY" for dummies)
    std::string instance;        // INSTANCE_NAME, or empty
    uint16_t flags1 = 0, flags2 = 0;
    Vec3 pivot{{0, 0, 0}};
};

struct Scene {
    RootKind root = RootKind::unknown;
    uint32_t version = 0;        // M3D_VERSION
    uint32_t mesh_version = 0;   // MESH_VERSION
    float master_scale = 1.0f;
    std::vector<Material> materials;
    std::vector<Light> lights;
    std::vector<Camera> cameras;
    std::vector<Node> nodes;     // in file order
    bool has_frames = false;     // KFSEG present
    uint32_t frame_start = 0, frame_end = 0;
    uint32_t mesh_count = 0;     // meshes delivered
    std::vector<Mesh> meshes;    // only when ReadOptions::on_mesh is empty
    std::vector<std::string> warnings;   // formatted, the first 100
    size_t warning_count = 0;
    int find_material(const std::string &name) const;  // index or -1
};

struct ReadOptions {
    bool strict = false;         // LIB3DSC_STRICT: every warning is an error
    // Called once per mesh when its N_TRI_OBJECT ends; may move from the mesh.
    std::function<void(Mesh &)> on_mesh;
    // Called after each piece fed: bytes so far, total (0 if unknown).
    std::function<void(uint64_t done, uint64_t total)> on_progress;
};

struct ReadResult {
    bool ok = false;
    std::string message;         // empty when ok
    lib3dsc_error error{};       // the core's error (code LIB3DSC_E_IO for I/O)
    explicit operator bool() const { return ok; }
};

ReadResult read_path(const std::string &path, Scene &scene, const ReadOptions &opt = {});
ReadResult read_buffer(const void *data, size_t size, Scene &scene, const ReadOptions &opt = {});
ReadResult read_stream(std::istream &in, Scene &scene, const ReadOptions &opt = {});

// Whether the first bytes start a 3DS, project or material library file
// (root id 4D4D/C23D/3DAA and a length of at least 6).  Needs 6 bytes.
bool can_read(const void *head, size_t size);

// "texture1", "bump", ... for a map or mask chunk id; nullptr otherwise.
const char *map_kind_name(uint16_t chunk_id);  // lib3dsc_map_kind(), for C++ callers

// Smoothing-group normals with the vertex split they imply.  At each vertex
// the faces that share a smoothing bit (directly or through other faces
// there) form one group with one normal, the area-weighted mean of their
// face normals; a face with mask 0 is a group of its own (faceted).  Every
// group is one output point: the first group at a vertex keeps the vertex's
// index, further groups are appended after the mesh's vertices, so points
// 0..n-1 are the file's vertices in order and bounds are unchanged.
struct SmoothNormals {
    std::vector<uint32_t> point_source;  // per output point: the mesh vertex it copies
    std::vector<float> normals;          // x y z per output point (unit, or 0 for unused vertices)
    std::vector<uint32_t> corners;       // 3 per face: output point of corners a, b, c
};
void smooth_normals(const Mesh &mesh, SmoothNormals &out);

}  // namespace lib3dsc

#endif  // LIB3DSC_SCENE_HPP
