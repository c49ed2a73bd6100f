// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: the naming rules of a written 3DS file, one home for
// every writer (the VTK writer, the MeshLab export, the OpenMesh writer,
// Python's lib3dsc.write), and renaming an object with the nodes that
// animate it.
//
// Object names.  3D Studio reads at most 10 bytes of an object's name.
// clean_object_name cuts a name to `limit` bytes (at a UTF-8 sequence
// start, so a multi-byte character is never split) and turns control bytes
// (below 0x20, and 0x7F) into '_'; an empty name becomes "object".
// ObjectNames hands out names unique within one file, compared without case
// (the DOS-era tools fold it): a name taken already gets "~2", "~3", ...
// with the name cut to leave room.  A writer that leaves the 3DS limit
// (VTK's LongNames) passes a larger limit.
//
// Parts.  A mesh of more than 65535 vertices or faces is written as parts
// (lib3dsc_write_mesh, write_scene) named "name.1", "name.2", ...;
// part_suffix_room says how many bytes of the limit those suffixes need.
//
// Colour-only materials (a face colour without a named material) are named
// color_RRGGBB (each channel clamped to 0..1, rounded to 0..255, upper-case hex).
// Material names: the same cleaning, made unique within a file by an
// ObjectNames of their own (another name space) with limit
// material_name_max (two colours that round alike: color_1A334D,
// color_1A334D~2).
//
// Texture names.  3D Studio (DOS) opens 8.3 file names only: dos_file_name
// gives an 8.3 form of a map's file name (directories dropped, the stem and
// extension cut to 8 and 3 characters, upper-cased, characters DOS refuses
// turned into '_'); WriteOptions::dos_texture_names applies it when writing.
#ifndef LIB3DSC_NAMES_HPP
#define LIB3DSC_NAMES_HPP

#include <cstddef>
#include <set>
#include <string>

#include "lib3dsc/scene.hpp"

namespace lib3dsc {

inline constexpr size_t object_name_max = 10;   // 3D Studio's limit
inline constexpr size_t material_name_max = 16; // 3D Studio's limit for MAT_NAME

std::string clean_object_name(const std::string &wanted, size_t limit = object_name_max);

class ObjectNames {
public:
    // A clean name for `wanted`, unique among the names this object gave out.
    std::string take(const std::string &wanted, size_t limit = object_name_max);

private:
    std::set<std::string> taken_;   // folded to upper case
};

// Bytes that ".N" part suffixes need for a mesh of this size: 0 when it
// fits one object.
size_t part_suffix_room(size_t vertices, size_t faces);

std::string color_material_name(const Rgb &color);

bool is_dos_file_name(const std::string &file_name);   // already 8.3, no directory
std::string dos_file_name(const std::string &file_name);
// dos_file_name made unique among `taken` (upper case 8.3 names, which it
// joins): "STEM~2.EXT", "STEM~3.EXT", ... with the stem cut to leave room.
// The importers' texture files (texture.hpp's TextureWriter).
std::string unique_dos_name(const std::string &file_name, std::set<std::string> &taken);

// Rename the mesh, light or camera named `from` (every one of that name) to
// `to`, and relink what names it: the keyframer nodes whose NODE_HDR name is
// `from` (Scene::keyframer and its older view Scene::nodes), morph keys and
// light excludes naming it.  A node's name is its only link to the object,
// so renaming a KeyframerNode alone relinks it to another object (or to
// none).  Returns how many names changed.
size_t rename_object(Scene &scene, const std::string &from, const std::string &to);

}  // namespace lib3dsc

#endif
