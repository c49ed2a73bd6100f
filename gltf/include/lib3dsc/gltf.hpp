// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc glTF export (C++17, target lib3dsc::gltf, on lib3dsc::cxx only):
// a Scene read with its meshes kept, written as glTF 2.0 (.gltf + .bin, or
// one .glb).  gltf/README.md documents every mapping decision; the mapping
// functions below are those decisions, public so that tests and other
// adapters can check them.
//
//     lib3dsc::Scene scene;
//     lib3dsc::read_path("x.3ds", scene);
//     lib3dsc::gltf::ExportOptions opt;
//     lib3dsc::gltf::Export out = lib3dsc::gltf::export_scene(scene, "x.3ds", "out/x.glb", opt);
//     lib3dsc::gltf::write_glb(out, "out/x.glb");     // or write_gltf(out, "out/x.gltf")
#ifndef LIB3DSC_GLTF_HPP
#define LIB3DSC_GLTF_HPP

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lib3dsc/keyframer.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {
namespace gltf {

struct ExportOptions {
    std::optional<double> frame;              // the static pose; default: the segment start
    std::vector<std::string> texture_path;    // folders searched after the model's (TextureFinder)
    bool animation = true;                    // sample the keyframer over the segment
};

// A glTF asset in memory: the JSON text and the binary buffer it indexes
// (buffer 0; its uri is set for .gltf, absent for .glb).
struct Export {
    std::string json;
    std::vector<uint8_t> bin;
    std::vector<std::string> warnings;        // missing textures, clamped values, ...
};

// The scene as glTF.  out_path is where the file will be written: image
// uris are relative to its folder, and a .gltf's buffer is "<stem>.bin"
// beside it (binary = false) or the GLB chunk (binary = true).
Export export_scene(const Scene &scene, const std::string &model_path, const std::string &out_path,
                    const ExportOptions &opt = {});
// The glTF file types by extension, ASCII-case-insensitively: 1 ".gltf", 2 ".glb", 0 neither.
int output_kind(const std::string &path);
// The .glb bytes: header, JSON chunk (space padded), BIN chunk (zero padded).
std::vector<uint8_t> glb_bytes(const Export &e);
// Write the file (and a .gltf's .bin); false with *error set on failure.
bool write_output(const Export &e, const std::string &out_path, std::string *error);

// ---- the mapping decisions ----

// 3DS stores no image aspect, so the export writes this one (4:3, the VGA
// screens 3D Studio ran on).
constexpr double camera_aspect = 4.0 / 3.0;
// Horizontal field of view (degrees) of a lens in mm: 2400 / lens, the rule
// of 3D Studio, lib3ds and vtk3DSReader's CameraFOVs (the files agree with it:
// TargetCameraAnim.3ds stores 53.33 mm with a 45-degree FOV key; 36 mm film,
// 2 atan(18 / lens), would give 37.3).  A lens <= 0 gives 45 degrees.
double horizontal_fov_deg(double lens_mm);
// glTF's yfov (radians) for a horizontal field of view at camera_aspect.
double yfov_from_horizontal(double hfov_deg);

// A spot's cone: glTF's half angles in radians from 3DS's full hotspot and
// falloff angles in degrees; 0 <= inner < outer <= pi/2 as KHR_lights_punctual needs.
struct SpotCone {
    double inner = 0, outer = 0;
};
SpotCone spot_cone(double hotspot_deg, double falloff_deg);

// KHR_texture_transform of a map (V flipped like the coordinates).
struct TextureTransform {
    std::array<double, 2> offset{{0, 0}};
    double rotation = 0;                       // radians
    std::array<double, 2> scale{{1, 1}};
    bool identity() const { return offset[0] == 0 && offset[1] == 0 && rotation == 0 && scale[0] == 1 && scale[1] == 1; }
};
TextureTransform texture_transform(const MapInfo &map);
// glTF's texture origin is the top-left corner, 3DS's the bottom-left.
inline float flip_v(float v) { return 1.0f - v; }

// metallic-roughness from a 3DS material.
struct PbrMaterial {
    std::array<double, 4> base_color{{1, 1, 1, 1}};   // diffuse, alpha = 1 - transparency
    double metallic = 0, roughness = 1;               // roughness = 1 - shininess
    std::array<double, 3> emissive{{0, 0, 0}};        // diffuse * self-illumination
    bool blend = false;                               // transparency > 0
    bool double_sided = false;
};
PbrMaterial pbr_material(const Material &m);

// The root node's rotation, 3DS's Z up to glTF's Y up: -90 degrees about X
// ((x, y, z) -> (x, z, -y)); glTF order x, y, z, w.
constexpr double yup_rotation[4] = {-0.70710678118654752, 0, 0, 0.70710678118654752};
// Animation time: frames at 30 per second (3ds Max's default; 3DS stores none).
constexpr double frames_per_second = 30.0;

// Where a camera or a spot at eye looks towards target with roll (degrees): the
// rigid matrix of a glTF node whose -Z is the view direction and +Y the image's
// up (world up is 3DS's +Z, +Y looking straight up or down), the up vector
// turned towards the camera's left by a positive roll, as lib3ds 1.3's
// lib3ds_matrix_camera and vtk3DSSceneImporter turn it.
Mat4 look_at(const std::array<double, 3> &eye, const std::array<double, 3> &target, double roll_deg);
// A rotation matrix's unit quaternion (the upper 3x3 of m, assumed orthonormal).
Quat matrix_rotation(const Mat4 &m);

}  // namespace gltf
}  // namespace lib3dsc

#endif
