// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer (C++17, target lib3dsc::cxx): the core's event stream
// turned into meshes, materials, lights, cameras and the keyframer
// hierarchy.  The VTK reader, the ParaView plugin and the OpenMesh module
// build on it; it never re-parses bytes (the core does, once).
//
//     lib3dsc::Scene scene;
//     lib3dsc::ReadOptions opt;
//     opt.on_mesh = [&](lib3dsc::Mesh& m) { use(m); };   // each mesh once complete
//     lib3dsc::ReadResult r = lib3dsc::read_path("x.3ds", scene, opt);
//     if (!r) std::cerr << r.message << "\n";  // "offset N (0x..): 4D4D/3D3D/...: ..."
//
// This header is a public, installed API, versioned with the project: it
// is extended, not broken.  It includes only the standard library, the
// core's lib3dsc/lib3dsc.h and the keyframer model (lib3dsc/keyframer.hpp).
//
// Keyframer.  Scene::keyframer holds the whole keyframer section: every node
// with its tracks and keys, KFSEG and KFCURTIME (keyframer.hpp evaluates it;
// placement.hpp draws the meshes where it puts them).  Scene::nodes is the
// older view of the same nodes without their tracks, kept for existing users.
//
// Meshes.  Each N_TRI_OBJECT (0x4100) is delivered to ReadOptions::on_mesh
// at its END, so only one object's geometry is held at a time; the callback
// may move the vectors out.  Without on_mesh the meshes are kept in
// Scene::meshes.  Vertices, faces and UVs are exactly what the file stores
// (3DS stores vertices in world space; the mesh matrix is informational).
// A damaged object keeps what arrived: the vertices and faces read, UVs
// only if there is one per vertex, faces only if all three corners index
// vertices read (each drop is a warning).
//
// Materials.  Scene::materials is the table of MAT_ENTRY blocks in file
// order.  Mesh::face_material indexes it.  A face list (0x4130) naming a
// material not seen yet appends a placeholder (defined == false) that a later
// MAT_ENTRY of that name fills, so indices never move.
//
// Values.  Positions and lengths are in the file's units, as stored
// (MASTER_SCALE is reported, never applied).  Angles are degrees.
// Percentages become fractions 0..1 (INT_PERCENTAGE / 100; a float
// percent above 1 is taken as 0..100).  Colours are 0..1 per channel and
// prefer the "as edited" form (0x0010/0x0011) over the linear one
// (0x0012/0x0013), whatever their order.  Map U/V scale is 0xA354/0xA356
// (3dsinfo.txt swaps them); rotation 0xA35C.
//
// Errors.  The read functions return a ReadResult: the core's error (byte
// offset and chunk path, from lib3dsc_format_error) or an I/O error.
// Lenient mode (the default) keeps what a damaged file still holds and
// lists its warnings in Scene::warnings; strict mode (ReadOptions::strict)
// makes every warning an error.
// An exception thrown by a callback (or std::bad_alloc) stops the parse
// and propagates out of the read function as it was thrown; the Scene then
// holds what was read so far.
//
// Threads.  No global state: separate calls on separate Scenes may run at
// the same time.
#ifndef LIB3DSC_SCENE_HPP
#define LIB3DSC_SCENE_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "lib3dsc/keyframer.hpp"
#include "lib3dsc/lib3dsc.h"

namespace lib3dsc {

// x, y, z in the file's units (or a direction).
using Vec3 = std::array<float, 3>;
// red, green, blue, each 0..1.
using Rgb = std::array<float, 3>;

// What the root chunk says the file is (Scene::root).
enum class RootKind { unknown, model /* 4D4D .3ds */, project /* C23D .prj */, library /* 3DAA .mli */ };

// One texture or mask block of a material (0xA200..0xA34C).  What the
// block leaves out keeps the defaults below (full amount, no transform).
struct MapInfo {
    uint16_t chunk_id = 0;       // 0xA200 texture1, 0xA230 bump, ...
    std::string kind;            // "texture1", "bump", "opacity_mask", ... (map_kind_name)
    std::string file_name;       // MAT_MAPNAME (0xA300), as stored; empty if absent
    float amount = 1.0f;         // the block's percent chunk, 0..1
    float u_scale = 1.0f, v_scale = 1.0f;    // 0xA354, 0xA356
    float u_offset = 0.0f, v_offset = 0.0f;  // 0xA358, 0xA35A, as stored
    float rotation = 0.0f;       // 0xA35C, degrees
    uint16_t tiling = 0;         // MAT_MAP_TILING (0xA351) flags, as stored
};

// What a map's U/V scale, rotation and offset do to a vertex's (u, v), one rule
// for every adapter: scaled, then turned by `rotation` degrees (counter-
// clockwise in UV), then offset, T(offset) R(rotation) S(scale).  Row-major 2x3:
// u' = m[0] u + m[1] v + m[2], v' = m[3] u + m[4] v + m[5].
std::array<double, 6> map_uv_transform(const MapInfo &map);

// One MAT_ENTRY (0xAFFF), or a placeholder for a name only a face list used.
struct Material {
    std::string name;            // MAT_NAME (0xA000)
    bool defined = false;        // a MAT_ENTRY was read (else only named by a face list)
    Rgb ambient{{0, 0, 0}}, diffuse{{0, 0, 0}}, specular{{0, 0, 0}};  // 0xA010, 0xA020, 0xA030
    float shininess = 0.0f;           // 0xA040, 0..1
    float shininess_strength = 0.0f;  // 0xA041, 0..1
    float transparency = 0.0f;   // 0xA050, 0..1 (0 opaque)
    float self_illum = 0.0f;     // 0xA084, 0..1
    bool two_sided = false;      // MAT_TWO_SIDE (0xA081) present
    // MAT_SHADING (0xA100), as stored: 0 wire, 1 flat, 2 Gouraud, 3 Phong, 4 metal.
    uint16_t shading = 0;
    std::vector<MapInfo> maps;   // in file order

    // The first map block with this chunk id, or nullptr.  The pointer is
    // into maps: valid while the material lives and maps is not changed.
    const MapInfo *find_map(uint16_t chunk_id) const;
};

// The colour of a face without a material, or with a material the file names
// but never defines: 150/255 grey, the diffuse of 3D Studio's and lib3ds's
// default material.  One rule for the adapters that colour such faces.
inline constexpr unsigned char no_material_color_byte = 150;
inline constexpr Rgb no_material_color{{no_material_color_byte / 255.0f, no_material_color_byte / 255.0f,
                                        no_material_color_byte / 255.0f}};

// One triangle: three indices into its mesh's vertices and the face flags,
// laid out as the file stores them (8 bytes).
struct Face {
    uint16_t a, b, c;
    uint16_t flags;              // bit 0 CA, 1 BC, 2 AB edge visible; 3, 4 U/V wrap
};

// One N_TRI_OBJECT (0x4100).  The per-face vectors (smoothing,
// face_material) have one entry per face, always; every face index is
// below vertex_count().
struct Mesh {
    std::string name;            // of its NAMED_OBJECT (0x4000)
    uint32_t index = 0;          // 0, 1, 2 ... in file order
    std::vector<float> points;   // x y z per vertex (POINT_ARRAY, 0x4110)
    std::vector<float> uvs;      // u v per vertex (TEX_VERTS, 0x4140), or empty
    std::vector<Face> faces;     // FACE_ARRAY (0x4120)
    std::vector<uint32_t> smoothing;     // one mask per face (0 when the file has none)
    std::vector<int32_t> face_material;  // one per face: index into Scene::materials, -1 none
    bool has_smoothing = false;  // the file has a SMOOTH_GROUP chunk (0x4150)
    bool has_matrix = false;     // the file has a MESH_MATRIX (0x4160)
    // X, Y, Z axes then the origin, 3 floats each; identity when absent.
    std::array<float, 12> matrix{{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}};
    bool hidden = false;         // OBJ_HIDDEN (0x4010) present
    size_t vertex_count() const { return points.size() / 3; }
    size_t face_count() const { return faces.size(); }
};

// One N_DIRECT_LIGHT (0x4600): an omni light, or a spot with DL_SPOTLIGHT.
struct Light {
    std::string name;            // of its NAMED_OBJECT
    Vec3 position{{0, 0, 0}};
    Rgb color{{1, 1, 1}};
    float multiplier = 1.0f;     // DL_MULTIPLIER (0x465B)
    bool off = false;            // DL_OFF (0x4620) present
    bool spot = false;           // has DL_SPOTLIGHT (0x4610); the fields below are its
    Vec3 target{{0, 0, 0}};
    float hotspot = 0.0f, falloff = 0.0f;  // cone angles, degrees
};

// One N_CAMERA (0x4700).
struct Camera {
    std::string name;            // of its NAMED_OBJECT
    Vec3 position{{0, 0, 0}}, target{{0, 0, 0}};
    float roll = 0.0f;           // degrees
    float lens = 0.0f;           // focal length, mm
    float near_range = 0.0f, far_range = 0.0f;  // CAM_RANGES (0x4720), 0 if absent
};

// A camera's field of view (degrees, horizontal) from its lens (mm), and back:
// 3D Studio relates them as 2400 / x (50 mm is 48 degrees; lib3ds 1.3 does the
// same), and the files it and 3ds Max write store lenses and FOV keys that agree
// so (a 45-degree key beside a 53.33 mm lens), which a 36 mm film model would
// not give (45 degrees is 43.5 mm there).  NaN for x <= 0.  One rule for every
// adapter (VTK's camera arrays and importer, glTF).
double camera_fov_of_lens(double lens_mm);
double camera_lens_of_fov(double fov_degrees);

// A keyframer node (0xB001..0xB007).  Track keys are not kept here (they
// are in Scene::keyframer, whose nodes are these, in the same order).
struct Node {
    uint16_t chunk_id = 0;       // 0xB002 object, 0xB003 camera, ...
    int32_t id = -1;             // NODE_ID (0xB030), -1 if absent
    // NODE_HDR's parent field as stored (in files with NODE_ID chunks, the
    // parent's NODE_ID); -1 for none (0xFFFF).
    int32_t parent = -1;
    std::string name;            // NODE_HDR name: the object it animates ("$$$DUMMY" for dummies)
    std::string instance;        // INSTANCE_NAME (0xB011), or empty
    uint16_t flags1 = 0, flags2 = 0;  // NODE_HDR flags, as stored
    Vec3 pivot{{0, 0, 0}};       // PIVOT (0xB013)
};

// Everything one read found.  Each read function resets it first.
struct Scene {
    RootKind root = RootKind::unknown;
    uint32_t version = 0;        // M3D_VERSION (0x0002), 0 if absent
    uint32_t mesh_version = 0;   // MESH_VERSION (0x3D3E), 0 if absent
    float master_scale = 1.0f;   // MASTER_SCALE (0x0100), as stored
    std::vector<Material> materials;     // in file order, placeholders included
    std::vector<Light> lights;   // in file order
    std::vector<Camera> cameras; // in file order
    std::vector<Node> nodes;     // in file order
    bool has_frames = false;     // KFSEG (0xB008) present
    uint32_t frame_start = 0, frame_end = 0;  // KFSEG
    // The keyframer section in full: nodes (as in `nodes`, same order) with
    // tracks, every key, BOUNDBOX, KFSEG and KFCURTIME.  Small: it grows with
    // the number of nodes and keys, never with the geometry.
    Keyframer keyframer;
    uint32_t mesh_count = 0;     // meshes delivered (to on_mesh or into meshes)
    std::vector<Mesh> meshes;    // only when ReadOptions::on_mesh is empty
    // The first 100 warnings, one line each: the core's (formatted as
    // ReadResult::message) and this layer's own (dropped UVs or faces).
    std::vector<std::string> warnings;
    size_t warning_count = 0;    // all of them, also those past the first 100

    // Index of the first material of that name, or -1.
    int find_material(const std::string &name) const;
};

// How a read function reads.  Default-constructed: lenient, meshes kept in
// Scene::meshes, no progress reports.
struct ReadOptions {
    bool strict = false;         // LIB3DSC_STRICT: every warning is an error
    // Called once per mesh when its N_TRI_OBJECT ends.  The Mesh is valid
    // only during the call and may be moved from; the Scene holds what was
    // read before it (a later MAT_ENTRY may still fill a placeholder that
    // face_material points to).  An exception from it stops the read and
    // propagates to the read function's caller.
    std::function<void(Mesh &)> on_mesh;
    // Called after each piece fed to the parser (64 KiB from files and
    // streams, 1 MiB from buffers): bytes so far, total bytes (0 if the
    // stream cannot tell).  After a whole read the last call has
    // done == total (when total is known).  May throw, as on_mesh.
    std::function<void(uint64_t done, uint64_t total)> on_progress;
};

// The outcome of a read.  true when the whole input parsed (in lenient
// mode, possibly with warnings in Scene::warnings).
struct ReadResult {
    bool ok = false;
    // Empty when ok; else "offset N (0xN): 4D4D/3D3D/...: what" for a
    // format error, or an I/O message ("cannot open 'x.3ds': No such file
    // or directory").
    std::string message;
    // The core's error: code (LIB3DSC_OK when ok, LIB3DSC_E_IO for I/O),
    // byte offset, chunk path; its message pointer is static text.
    lib3dsc_error error{};
    explicit operator bool() const { return ok; }
};

// Read the file at path (binary, from its start; closed before returning).
ReadResult read_path(const std::string &path, Scene &scene, const ReadOptions &opt = {});
// Read size bytes at data, which must stay valid and unchanged during the
// call and are not kept after it.  Never copies them.
ReadResult read_buffer(const void *data, size_t size, Scene &scene, const ReadOptions &opt = {});
// Read from the stream's position to its end.  A seekable stream is asked
// its size for progress and put back.  After a whole read the stream is at
// its end (eofbit and failbit set); a read error (badbit) is an I/O failure.
ReadResult read_stream(std::istream &in, Scene &scene, const ReadOptions &opt = {});

// Whether the first bytes start a 3DS, project or material library file
// (root id 4D4D/C23D/3DAA and a length of at least 6).  Needs 6 bytes:
// false when size < 6.  Reads nothing past head[5].
bool can_read(const void *head, size_t size);

// "texture1", "bump", ... for a map or mask chunk id (static text, the same
// as lib3dsc_map_kind()); nullptr for any other id.
const char *map_kind_name(uint16_t chunk_id);

// Smoothing-group normals with the vertex split they imply.  At each vertex
// the faces that share a smoothing bit (directly or through other faces
// there) form one group with one normal, the area-weighted mean of their
// face normals; a face with mask 0 is a group of its own (faceted).  Every
// group is one output point: the first group at a vertex keeps the vertex's
// index, further groups are appended after the mesh's vertices, so points
// 0..n-1 are the file's vertices in order and bounds are unchanged.
struct SmoothNormals {
    std::vector<uint32_t> point_source;  // per output point: the mesh vertex it copies
    std::vector<float> normals;          // x y z per output point (unit, or 0 for unused vertices
                                         // and degenerate faces)
    std::vector<uint32_t> corners;       // 3 per face: output point of corners a, b, c
    // smooth_normals's own buffers, kept so that a SmoothNormals reused
    // across meshes allocates (and pages in) nothing new; their contents
    // mean nothing to the caller.
    struct Work {
        std::vector<float> face_normals;
        std::vector<uint32_t> vertex_mask, start, by_vertex, fill;
        std::vector<uint8_t> vertex_state;
    } work;
};
// Fills out (its previous contents are replaced; reusing one SmoothNormals
// across meshes saves allocations).  A mesh whose smoothing vector is
// shorter than its faces counts the missing masks as 0.  Throws
// std::invalid_argument if a face indexes past the vertices (never for a
// Mesh from the read functions).
void smooth_normals(const Mesh &mesh, SmoothNormals &out);

}  // namespace lib3dsc

#endif  // LIB3DSC_SCENE_HPP
