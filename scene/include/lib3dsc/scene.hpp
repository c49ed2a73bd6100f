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
// core's lib3dsc/lib3dsc.h and the keyframer model (lib3dsc/keyframer.hpp,
// which includes lib3dsc/chunk.hpp).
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
// The whole file.  Besides what the adapters draw, the Scene holds every
// field the core decodes (settings, flags, light, camera, material and map
// parameters), the chunks it does not name as Chunks where they stood
// (viewports, default views, unknown ids: chunk.hpp), and how each
// container was stored (the `stored` members: chunk order, colour and
// percent forms), so write_scene (write.hpp) writes an unedited scene of a
// well-formed file back byte-identical.  A known chunk where it may not
// stand (raw to the core) starts no mesh, node or material; it is kept as a
// Chunk.  The write rules for names are in names.hpp.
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
    float blur = 0.0f;           // MAT_MAP_TEXBLUR (0xA353), as stored
    // Tints, 24-bit as stored: 0xA360, 0xA362 (one-channel maps), 0xA364,
    // 0xA366, 0xA368 (RGB maps).  Written when stored or not black.
    std::array<uint8_t, 3> tint_1{{0, 0, 0}}, tint_2{{0, 0, 0}};
    std::array<uint8_t, 3> red_tint{{0, 0, 0}}, green_tint{{0, 0, 0}}, blue_tint{{0, 0, 0}};
    HolderForm stored;           // the block's sub-chunks; values[0]: the amount's form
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
    float shininess_3 = 0.0f;    // MAT_SHIN3PCT (0xA042), 0..1
    float transparency_falloff = 0.0f;  // MAT_XPFALL (0xA052), 0..1
    float reflection_blur = 0.0f;       // MAT_REFBLUR (0xA053), 0..1
    float wire_size = 0.0f;      // MAT_WIRE_SIZE (0xA087); written when stored or non-zero
    // Flag chunks, true when present: 0xA080 self-illumination on, 0xA082
    // decal, 0xA083 additive, 0xA085 wire, 0xA088 face map, 0xA08A falloff
    // inside, 0xA08C soften (Phong), 0xA08E wire in units, 0xA240 use
    // falloff, 0xA250 use reflection blur.
    bool self_illum_flag = false, decal = false, additive = false, wire = false;
    bool face_map = false, falloff_in = false, soften = false, wire_absolute = false;
    bool use_falloff = false, use_blur = false;
    std::vector<MapInfo> maps;   // in file order
    // How it was stored (chunk.hpp): MAT_ENTRY's sub-chunks, and each
    // colour and percent holder's.
    struct Form {
        ChunkForm entry;
        HolderForm ambient, diffuse, specular, shininess, shininess_strength, shininess_3,
            transparency, transparency_falloff, reflection_blur, self_illum;
    } stored;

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

// The flag chunks of a NAMED_OBJECT (0x4000), true when present (OBJ_HIDDEN
// is Mesh::hidden, Light::hidden, Camera::hidden).
struct ObjectFlags {
    bool lofter_visible = false;   // 0x4011
    bool no_cast = false;          // 0x4012 OBJ_DOESNT_CAST
    bool matte = false;            // 0x4013
    bool fast = false;             // 0x4014
    bool procedural = false;       // 0x4015
    bool frozen = false;           // 0x4016
    bool no_receive = false;       // 0x4017 OBJ_DONT_RCVSHADOW
};

// How an object was stored: its place among MDATA's objects (write_scene
// writes objects in this order; new ones, kNewObject, after the others) and
// its NAMED_OBJECT's sub-chunks.
inline constexpr uint32_t kNewObject = 0xFFFFFFFFu;
struct ObjectForm {
    uint32_t position = kNewObject;
    ChunkForm object;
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
    // For a mesh built with more than 65536 vertices (never from a read: a
    // file's indices are 16-bit): a b c per face as 32-bit indices, which
    // then replace the faces' a b c (Face::flags still apply).  write_scene
    // writes such a mesh as parts (names.hpp).
    std::vector<uint32_t> wide_corners;
    std::vector<uint32_t> smoothing;     // one mask per face (0 when the file has none)
    std::vector<int32_t> face_material;  // one per face: index into Scene::materials, -1 none
    bool has_smoothing = false;  // the file has a SMOOTH_GROUP chunk (0x4150)
    bool has_matrix = false;     // the file has a MESH_MATRIX (0x4160)
    // X, Y, Z axes then the origin, 3 floats each; identity when absent.
    std::array<float, 12> matrix{{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}};
    bool hidden = false;         // OBJ_HIDDEN (0x4010) present
    ObjectFlags object;          // its object's other flags
    std::vector<uint16_t> point_flags;   // POINT_FLAG_ARRAY (0x4111), one per vertex, or empty
    bool has_color = false;      // MESH_COLOR (0x4165)
    uint8_t color = 0;
    // How it was stored: the object, N_TRI_OBJECT's and FACE_ARRAY's
    // sub-chunks, and the material of each face list (MSH_MAT_GROUP) in
    // file order (write_scene lists each material's faces in rising order).
    // group_faces: each list's faces as stored, kept only when the lists
    // are not in that form (faces out of order, or listed twice); written
    // as they are while they still give face_material.
    struct Form : ObjectForm {
        ChunkForm mesh, faces;
        std::vector<int32_t> groups;
        std::vector<std::vector<uint16_t>> group_faces;
    } stored;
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
    bool hidden = false;         // OBJ_HIDDEN (0x4010) present
    ObjectFlags object;
    // Flag chunks, true when present: 0x4625 attenuation on, 0x4627 ray-traced
    // shadows, 0x4630 casts shadows, 0x4650 cone shown, 0x4651 rectangular
    // spot, 0x4652 overshoot.
    bool attenuate = false, ray_shade = false, shadowed = false;
    bool see_cone = false, rectangular = false, overshoot = false;
    bool has_local_shadow = false;       // DL_LOCAL_SHADOW2 (0x4641)
    float shadow_bias = 0.0f, shadow_filter = 0.0f;
    uint16_t shadow_map_size = 0;
    std::string projector;       // DL_SPOT_PROJECTOR (0x4653) bitmap, or empty
    std::vector<std::string> excludes;   // DL_EXCLUDE (0x4654) object names, in file order
    // Written when stored or non-zero: 0x4656 roll (degrees), 0x4657
    // aspect, 0x4658 ray bias, 0x4659 inner and 0x465A outer range.
    float spot_roll = 0.0f, spot_aspect = 0.0f, ray_bias = 0.0f;
    float inner_range = 0.0f, outer_range = 0.0f;
    // How it was stored: N_DIRECT_LIGHT's sub-chunks (values[0]: the
    // colour's form) and DL_SPOTLIGHT's.
    struct Form : ObjectForm {
        HolderForm light;
        ChunkForm spot;
    } stored;
};

// One N_CAMERA (0x4700).
struct Camera {
    std::string name;            // of its NAMED_OBJECT
    Vec3 position{{0, 0, 0}}, target{{0, 0, 0}};
    float roll = 0.0f;           // degrees
    float lens = 0.0f;           // focal length, mm
    float near_range = 0.0f, far_range = 0.0f;  // CAM_RANGES (0x4720), 0 if absent
    bool has_ranges = false;     // CAM_RANGES present
    bool see_cone = false;       // CAM_SEE_CONE (0x4710) present
    bool hidden = false;         // OBJ_HIDDEN (0x4010) present
    ObjectFlags object;
    struct Form : ObjectForm {
        ChunkForm camera;        // N_CAMERA's sub-chunks
    } stored;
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

// MDATA's background settings.  Colours 0..1 as Rgb elsewhere.
struct Background {
    std::string bitmap;          // BIT_MAP (0x1100), or empty
    bool use_bitmap = false;     // USE_BIT_MAP (0x1101) present
    bool has_solid = false;      // SOLID_BGND (0x1200)
    Rgb solid{{0, 0, 0}};
    bool use_solid = false;      // USE_SOLID_BGND (0x1201)
    bool has_gradient = false;   // V_GRADIENT (0x1300): middle position, top, middle, bottom
    float gradient_position = 0.0f;
    std::array<Rgb, 3> gradient{{{{0, 0, 0}}, {{0, 0, 0}}, {{0, 0, 0}}}};
    bool use_gradient = false;   // USE_V_GRADIENT (0x1301)
};

// FOG (0x2200), LAYER_FOG (0x2302), DISTANCE_CUE (0x2300) and their use flags.
struct Atmosphere {
    bool has_fog = false;
    float fog_near_plane = 0, fog_near_density = 0, fog_far_plane = 0, fog_far_density = 0;
    Rgb fog_color{{0, 0, 0}};
    bool fog_background = false; // FOG_BGND (0x2210)
    bool use_fog = false;        // USE_FOG (0x2201)
    bool has_layer_fog = false;
    float layer_near_y = 0, layer_far_y = 0, layer_density = 0;
    uint32_t layer_flags = 0;
    Rgb layer_color{{0, 0, 0}};
    bool use_layer_fog = false;  // USE_LAYER_FOG (0x2303)
    bool has_distance_cue = false;
    float cue_near_plane = 0, cue_near_dim = 0, cue_far_plane = 0, cue_far_dim = 0;
    bool cue_background = false; // DCUE_BGND (0x2310)
    bool use_distance_cue = false;  // USE_DISTANCE_CUE (0x2301)
};

// MDATA's shadow settings (0x1400..0x1470), written when stored or non-zero.
struct ShadowSettings {
    float low_bias = 0, high_bias = 0;   // LO_SHADOW_BIAS, HI_SHADOW_BIAS
    uint16_t map_size = 0, samples = 0;  // SHADOW_MAP_SIZE, SHADOW_SAMPLES
    uint32_t range = 0;                  // SHADOW_RANGE
    float filter = 0, ray_bias = 0;      // SHADOW_FILTER, RAY_BIAS
    bool ray_shade = false;              // RAYSHADE present
};

// A NAMED_OBJECT without a mesh, light or camera, kept whole at its place
// among the objects (ObjectForm::position).
struct OtherObject {
    uint32_t position = kNewObject;
    Chunk chunk;
};

// Everything one read found.  Each read function resets it first.
struct Scene {
    RootKind root = RootKind::unknown;
    uint32_t version = 0;        // M3D_VERSION (0x0002), 0 if absent
    uint32_t mesh_version = 0;   // MESH_VERSION (0x3D3E), 0 if absent
    float master_scale = 1.0f;   // MASTER_SCALE (0x0100), as stored
    bool has_ambient = false;    // AMBIENT_LIGHT (0x2100)
    Rgb ambient{{0, 0, 0}};
    Background background;
    Atmosphere atmosphere;
    ShadowSettings shadows;
    bool has_o_consts = false;   // O_CONSTS (0x1500)
    Vec3 o_consts{{0, 0, 0}};
    std::vector<OtherObject> other_objects;  // in file order
    // How it was stored: the root's and MDATA's sub-chunks (viewports,
    // default views, a project's shaper and lofter sections are Chunks in
    // their extras) and the settings' holders.
    struct Form {
        ChunkForm root, mdata;
        HolderForm ambient, solid, gradient, fog, layer_fog;
        ChunkForm distance_cue;
    } stored;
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
