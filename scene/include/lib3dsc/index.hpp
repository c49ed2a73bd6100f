// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: reading a share of a file (ranks, threads, lazy
// loading).  Three steps, each usable alone:
//
//     lib3dsc::FileIndex index;
//     lib3dsc::index_path("x.3ds", index);               // headers only: cheap
//     lib3dsc::RankPlan plan = lib3dsc::assign_ranks(index, nranks);
//     lib3dsc::Scene scene;
//     lib3dsc::read_objects("x.3ds", index, plan.objects_of(rank), scene);
//
// The index pass reads chunk headers and seeks over payloads (the core's
// lib3dsc_parse_seekable): of a mesh it reads the headers and the 2-byte
// counts of its vertex and face arrays, never the arrays; the keyframer
// section (small: nodes and keys, no geometry) is read whole.  Its cost
// grows with the number of chunks, not with the geometry.
//
// read_objects decodes the chosen objects from their byte ranges
// (lib3dsc_start_inside), plus every chunk that is not an object (the
// materials, the master scale, the keyframer section, ...), and reads no
// byte of any other object.  The Scene it gives holds, for those objects,
// what read_path gives: the same meshes (Mesh::index as in the whole file),
// lights and cameras; the same materials, keyframer and nodes.  Warnings
// are those of the bytes read.  (One difference: a face list naming a
// material that no MAT_ENTRY defines gets a placeholder numbered in the
// order of the objects read, which may differ from the whole file's.)
#ifndef LIB3DSC_INDEX_HPP
#define LIB3DSC_INDEX_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {

// What a NAMED_OBJECT (0x4000) holds, by its first typed sub-chunk.
enum class ObjectKind { other, mesh /* 0x4100 */, light /* 0x4600 */, camera /* 0x4700 */ };

// One NAMED_OBJECT, as the index pass saw it.
struct IndexedObject {
    std::string name;            // its name field
    uint32_t offset = 0;         // of its header (absolute)
    uint32_t length = 0;         // as stored: header + payload
    ObjectKind kind = ObjectKind::other;
    // Of its N_TRI_OBJECT: the counts its POINT_ARRAY (0x4110) and
    // FACE_ARRAY (0x4120) state (0 when absent).  A count a damaged chunk
    // cannot hold is the one the core recovers from its length.
    uint32_t vertices = 0, faces = 0;
    // Of its N_TRI_OBJECT: its MESH_MATRIX (0x4160), as Mesh::matrix has it
    // (the last one where there are several; the identity without one), so
    // that a Placer can be made from the index (MeshRef) before any mesh is read.
    std::array<float, 12> matrix{{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}};
    int32_t mesh_index = -1;     // Mesh::index its mesh gets in a whole read; -1: no mesh
    // Keyframer nodes that draw it: indices into FileIndex::nodes of the
    // object nodes (0xB002) whose NODE_HDR names it.
    std::vector<uint32_t> nodes;
    uint64_t size() const { return uint64_t(vertices) + faces; }  // the work of decoding it
};

// A chunk that is not an object, inside the root (depth 1) or inside
// MDATA (depth 2): read_objects reads each of them for every share.
struct SharedChunk {
    uint16_t id = 0;
    uint32_t offset = 0, length = 0;
    uint32_t depth = 0;
};

// The index of one file.
struct FileIndex {
    lib3dsc_span root{};         // the root chunk (id 0: none read)
    lib3dsc_span mdata{};        // MDATA (0x3D3D) inside it (id 0: none)
    std::vector<IndexedObject> objects;   // in file order
    std::vector<SharedChunk> shared;      // in file order
    // The keyframer section, decoded whole (Scene::nodes / Scene::keyframer
    // of a whole read).
    std::vector<Node> nodes;
    Keyframer keyframer;
    uint64_t file_size = 0;      // bytes in the file
    uint64_t bytes_read = 0;     // bytes the pass read (the rest it seeked over)
    size_t warning_count = 0;    // warnings of the bytes it read
};

// Build the index of the file at path in one pass.  ReadOptions::strict is
// honoured; the callbacks are not used.  The ReadResult is a read's: on a
// format error (the index then holds what came before it) or an I/O error.
ReadResult index_path(const std::string &path, FileIndex &index, const ReadOptions &opt = {});

// Objects assigned to ranks.
struct RankPlan {
    unsigned ranks = 0;
    std::vector<uint32_t> object_rank;   // per FileIndex::objects entry
    // Per FileIndex::nodes entry: the rank of the object it draws, -1 for a
    // node drawing none (dummies; every rank has the whole keyframer).
    std::vector<int32_t> node_rank;
    std::vector<uint64_t> load;          // per rank: sum of IndexedObject::size()
    // Indices of the objects of rank r, in file order.
    std::vector<uint32_t> objects_of(unsigned r) const;
    // Largest load over the ideal (total / ranks); 1 for an even split, and
    // for a file without geometry.
    double balance() const;
};

// Assign the index's objects to ranks (at least 1) by size, vertices +
// faces: objects of one name (a mesh and the nodes that draw it, which go
// by name) form one group; groups, largest first (then in file order), go
// each to the rank with the least load so far (the lowest such rank).  A
// pure function of the index: every rank computes the same plan.
RankPlan assign_ranks(const FileIndex &index, unsigned ranks);

// Bytes read_objects read, and the chunks it parsed.
struct ReadStats {
    uint64_t bytes_read = 0;
    size_t chunks = 0;
};

// Decode the objects with these indices (into index.objects, any order,
// each at most once) and every shared chunk of the file at path into scene
// (reset first), reading only their byte ranges; see the top of this
// header.  opt as for read_path (on_mesh gets each mesh as it ends; its
// progress reports bytes read of the ranges' total).  index must be the
// index of this file.  Errors: a bad object index is a ReadResult with
// LIB3DSC_E_ARG; a range that does not parse as its chunk, the core's error.
ReadResult read_objects(const std::string &path, const FileIndex &index, const std::vector<uint32_t> &objects,
                        Scene &scene, const ReadOptions &opt = {}, ReadStats *stats = nullptr);

}  // namespace lib3dsc

#endif  // LIB3DSC_INDEX_HPP
