// SPDX-License-Identifier: BSD-3-Clause
// lib3dsc's OpenMesh IO module: a reader for Autodesk 3D Studio .3ds files.
//
// Linking the CMake target lib3dsc::openmesh is enough: the module registers
// itself with OpenMesh::IO::IOManager() when the program starts, so
//     OpenMesh::IO::read_mesh(mesh, "scene.3ds", opt);
// just works.  Programs linked some other way (a hand-written link line
// against a static build of the module) call lib3dsc::openmesh::register_io()
// once before reading.
#ifndef LIB3DSC_OPENMESH_HPP
#define LIB3DSC_OPENMESH_HPP

#include <OpenMesh/Core/IO/reader/BaseReader.hh>

#include <iosfwd>
#include <string>

#if defined(__GNUC__)
#  define LIB3DSC_OPENMESH_API __attribute__((visibility("default")))
#else
#  define LIB3DSC_OPENMESH_API
#endif

namespace lib3dsc::openmesh {

// All mesh objects of a file go into the one mesh, positions as stored (3DS
// keeps vertices in world space; the 0x4160 matrix is not applied).
// Options in: what the caller wants.  Options out: what was read.
//   VertexTexCoord  texture coordinates (0x4140)
//   FaceColor       the diffuse colour of each face's material
//   VertexNormal    normals from the smoothing groups: halfedge normals per
//                   face corner, vertex normals as the mean of a vertex's
//                   corner normals (faces in group 0 are flat)
// Damaged files: the core's message goes to omerr(), read() returns false.
class LIB3DSC_OPENMESH_API Reader3DS : public OpenMesh::IO::BaseReader {
public:
    std::string get_description() const override;
    std::string get_extensions() const override;
    std::string get_magic() const override;
    bool read(const std::string& filename, OpenMesh::IO::BaseImporter& importer,
              OpenMesh::IO::Options& opt) override;
    bool read(std::istream& in, OpenMesh::IO::BaseImporter& importer,
              OpenMesh::IO::Options& opt) override;
    // The file's extension is exactly "3ds" in any case (the base class
    // matches substrings, so "ds" or a trailing dot would pass).
    bool can_u_read(const std::string& filename) const override;
};

// The instance the IOManager holds.
LIB3DSC_OPENMESH_API Reader3DS& reader();

// Register the module with IOManager(); safe to call any number of times.
// Returns whether IOManager() can now read "3ds".
LIB3DSC_OPENMESH_API bool register_io();

}  // namespace lib3dsc::openmesh

// The same for C callers and the link anchor: 1 when registered.
extern "C" LIB3DSC_OPENMESH_API int lib3dsc_openmesh_register(void);

#endif
