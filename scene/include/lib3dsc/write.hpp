// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: writing a Scene back to 3DS bytes, through the core's
// writer (lib3dsc.h), the one scene writer every adapter can call.
//
//     lib3dsc::Scene scene;
//     lib3dsc::read_path("in.3ds", scene);
//     scene.materials[0].diffuse = {{1, 0, 0}};
//     lib3dsc::WriteResult r = lib3dsc::write_path("out.3ds", scene);
//     if (!r) std::cerr << r.message << "\n";
//
// What is written: every field of the model (scene.hpp, keyframer.hpp): the
// version chunks, master scale, ambient, background, atmosphere and shadow
// settings, every material with its maps, every mesh (Scene::meshes; a read
// with on_mesh leaves it empty, so those meshes are not written), light and
// camera with their objects' flags, the objects kept whole
// (Scene::other_objects), and the keyframer (Scene::keyframer: KFHDR,
// KFSEG, KFCURTIME, every node with its tracks and keys; Scene::nodes and
// Scene::frame_start/end, the older views of the same, are not read by the
// writer).  Chunks the model does not name (chunk.hpp) are written where
// they stood.
//
// Order and forms.  A container's chunks come in the order its ChunkForm
// holds (what a read stored), then what the model holds beyond it in the
// canonical order; items the order lists but the model no longer has are
// passed over.  A field the file had is written back even when it holds the
// default; a field it lacked (or a scene built from nothing) is written when
// it differs from its default (each field's comment says which).  Colours
// and percentages keep the chunk they were read from (ValueForm); new ones
// are written as COLOR_F and FLOAT_PERCENTAGE (0..1), which read back
// exactly.  A colour chunk beside the edited one that held the same colour
// (the linear form writers store equal to it) takes the new colour too.
// So an unedited read scene of a well-formed file writes its
// input's bytes back, and an edited one differs in the edited chunks and
// their ancestors' lengths.
//
// Meshes.  Faces go into face lists (MSH_MAT_GROUP) by material, in the
// order Mesh::stored.groups lists the materials (then the others, by first
// use), each list's faces in rising order.  A mesh of more than 65535
// vertices or faces is written as parts by lib3dsc_write_mesh (named
// "name.1", "name.2", ...; every vertex, UV seam, smoothing group and
// material kept), in the canonical form; each object node naming it is
// written once per part (its tracks, pivot and parent; the first keeps its
// id, the others take new ones), so the keyframer moves every part as it
// moved the mesh.  Placeholder materials (defined
// false) are not written.
//
// Lengths.  The core's writer states each chunk's length before its
// payload: with WriteOptions::Lengths::planned the scene is walked twice
// (a pass that only measures, then the bytes), so any sink works, a pipe
// included; with patched the lengths are filled in through the sink's seek.
// automatic (the default) patches when the sink can seek, else plans.
// Both give the same bytes.
#ifndef LIB3DSC_WRITE_HPP
#define LIB3DSC_WRITE_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "lib3dsc/scene.hpp"

namespace lib3dsc {

struct WriteOptions {
    enum class Lengths { automatic, planned, patched };
    Lengths lengths = Lengths::automatic;
    // Map file names in their 8.3 form (dos_file_name, names.hpp), for 3D
    // Studio on DOS; off: as the model holds them.
    bool dos_texture_names = false;
};

// Where the bytes go.  write: take all size bytes, false on failure.  seek:
// move to an absolute offset (false on failure), or empty when the sink
// cannot (a pipe).
struct WriteSink {
    std::function<bool(const void *data, size_t size)> write;
    std::function<bool(uint64_t offset)> seek;
};

struct WriteResult {
    bool ok = false;
    // Empty when ok; else "offset N (0xN): 4D4D/3D3D/...: what" for what the
    // core's writer refused (a string too long, a count over 65535, ...) or
    // an I/O message.
    std::string message;
    lib3dsc_error error{};   // the core writer's error (LIB3DSC_OK when ok)
    uint64_t bytes = 0;      // bytes written
    explicit operator bool() const { return ok; }
};

WriteResult write_scene(const Scene &scene, const WriteSink &sink, const WriteOptions &opt = {});
// To a file (created or truncated; seekable, so lengths are patched unless
// the options say planned).
WriteResult write_path(const std::string &path, const Scene &scene, const WriteOptions &opt = {});
// To a stream from its position; a stream that cannot seek gets planned lengths.
WriteResult write_stream(std::ostream &out, const Scene &scene, const WriteOptions &opt = {});
// Appended to out.
WriteResult write_buffer(const Scene &scene, std::vector<uint8_t> &out, const WriteOptions &opt = {});

}  // namespace lib3dsc

#endif
