// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
// Reading: a .3ds or .prj file through lib3dsc's scene layer into MeshLab
// meshes (CMeshO), all objects in one mesh or one layer per object.
#ifndef LIB3DSC_MESHLAB_IMPORT_HPP
#define LIB3DSC_MESHLAB_IMPORT_HPP

#include <common/meshmodel.h>

#include <string>
#include <vector>

namespace lib3dsc::meshlab {

// Per-face material index and the material names behind it, kept on the mesh
// so that a save writes the names it read (MeshLab has no material concept).
extern const char *const face_material_attribute;  // per face, int: index or -1
extern const char *const material_names_attribute; // per mesh, std::vector<std::string>

struct ImportResult {
    bool ok = false;
    int mask = 0;                       // vcg::tri::io::Mask bits found in the file
    std::string error;                  // the parser's message when !ok
    std::vector<std::string> warnings;  // the parser's (the first 100) and ours
    size_t warning_count = 0;           // all of them, also those not listed
    size_t meshes = 0, vertices = 0, faces = 0;   // drawn (placed) or stored
    bool placed = false;                // by the keyframer (else as stored)
    size_t drawn = 0;                   // instances drawn, when placed
    std::vector<std::string> material_names;  // in file order
    std::vector<std::string> texture_names;
};

// Reads path into target; with one_layer_per_object, objects after the first
// go into new layers of target's document (target itself gets the first).
// Vertices are placed as the keyframer draws the scene at the segment start
// (instances as copies, hidden objects left out), or with as_stored as the
// file stores them.  progress may be null.  Never throws for a bad file; the
// result says why.
ImportResult import_3ds(const std::string &path, MeshModel &target, bool one_layer_per_object,
                        bool as_stored, vcg::CallBackPos *progress);

}  // namespace lib3dsc::meshlab

#endif
