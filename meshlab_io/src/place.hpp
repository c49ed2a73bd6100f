// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
// Placing imported objects where 3D Studio's keyframer draws them at the
// segment start (lib3dsc's Placer, the rule every adapter follows).  The
// import appends each object as stored while the file streams in; the
// keyframer comes at the file's end, so placing happens afterwards, on the
// MeshLab meshes themselves.
#ifndef LIB3DSC_MESHLAB_PLACE_HPP
#define LIB3DSC_MESHLAB_PLACE_HPP

#include <common/meshmodel.h>

#include "lib3dsc/placement.hpp"

#include <string>
#include <vector>

namespace lib3dsc::meshlab {

// Where one object landed in MeshLab: its layer and its ranges there.
struct StoredBlock {
    MeshModel *layer = nullptr;
    size_t first_vertex = 0, vertices = 0;
    size_t first_face = 0, faces = 0;
};

struct PlaceCounts {
    size_t drawn = 0;           // instances drawn (hidden ones left out)
    size_t vertices = 0, faces = 0;
};

// Places every block by at (blocks[i] is mesh i of the Placer): a mesh drawn
// once is moved in place, each further instance is a copy (in a layer of its
// own when per_object and the layer belongs to a document), a mirrored one
// has its winding reversed, and a mesh drawn by hidden nodes only is deleted.
// Notes for the log go into notes; layers it adds, into added_layers.
PlaceCounts place_blocks(const Placement &at, std::vector<StoredBlock> &blocks,
                         const std::vector<std::string> &mesh_names, bool per_object,
                         std::vector<std::string> &notes, std::vector<MeshModel *> &added_layers);

}  // namespace lib3dsc::meshlab

#endif
