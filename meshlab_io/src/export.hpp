// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
// Writing: a MeshLab mesh as a .3ds file through lib3dsc's scene writer.
#ifndef LIB3DSC_MESHLAB_EXPORT_HPP
#define LIB3DSC_MESHLAB_EXPORT_HPP

#include <common/meshmodel.h>

#include <string>
#include <vector>

namespace lib3dsc::meshlab {

// The vcg::tri::io::Mask bits save() can write.
int export_capability();

struct ExportResult {
    bool ok = false;
    std::string error;                 // the writer's message (output offset, chunk path) or I/O
    std::vector<std::string> notes;    // what was changed on the way (split, UV seams, ...)
};

// Writes cm to path: vertices, triangles, per-vertex or wedge UVs and face
// colours (as materials) as far as mask asks and the mesh has them,
// gathered into a lib3dsc::Scene and written by lib3dsc::write_path.  A
// mesh over 65535 vertices or faces becomes several objects (write.hpp);
// names follow names.hpp.  dos_texture_names: texture file names in their
// 8.3 form (WriteOptions::dos_texture_names).  On failure no file is left
// behind.
ExportResult export_3ds(const std::string &path, const CMeshO &cm, int mask, bool dos_texture_names = false);

}  // namespace lib3dsc::meshlab

#endif
