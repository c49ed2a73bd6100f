// SPDX-License-Identifier: BSD-3-Clause
// lib3dsc's OpenMesh IO module: a reader and a writer for Autodesk 3D Studio
// .3ds files.
//
// Linking the CMake target lib3dsc::openmesh is enough: the module registers
// itself with OpenMesh::IO::IOManager() when the program starts, so
//     OpenMesh::IO::read_mesh(mesh, "scene.3ds", opt);
//     OpenMesh::IO::write_mesh(mesh, "out.3ds", opt);
// just work.  Programs linked some other way (a hand-written link line
// against a static build of the module) call lib3dsc::openmesh::register_io()
// once before reading.
#ifndef LIB3DSC_OPENMESH_HPP
#define LIB3DSC_OPENMESH_HPP

#include <OpenMesh/Core/IO/reader/BaseReader.hh>
#include <OpenMesh/Core/IO/writer/BaseWriter.hh>

#include <iosfwd>
#include <optional>
#include <string>

#if defined(__GNUC__)
#  define LIB3DSC_OPENMESH_API __attribute__((visibility("default")))
#else
#  define LIB3DSC_OPENMESH_API
#endif

namespace lib3dsc::openmesh {

// Where the reader puts the vertices (Reader3DS::set_placement).
struct PlaceSettings {
    // false (the default): positions as the file stores them.  true: as the
    // keyframer draws the scene (lib3dsc/placement.hpp): each object node
    // naming a mesh adds a placed copy of it (instances included), a mesh no
    // node draws is added as stored, nodes hidden at that frame are left out;
    // normals go through the inverse transpose, and the winding is reversed
    // where the node's transform mirrors.  Costs the whole file's meshes in
    // memory while reading (the keyframer comes at the file's end).
    bool by_keyframer = false;
    std::optional<double> frame;   // keyframer placement: default the segment start
    bool ease = true;              // false: ignore the keys' ease (as lib3ds)
};

// All mesh objects of a file go into the one mesh, positions as stored (3DS
// keeps vertices in world space; the 0x4160 matrix is not applied) unless
// set_placement() asks for the keyframer's placement.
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

    // As stored by default; applies to every later read through this reader
    // (reader() is the one the IOManager uses: set it before read_mesh).
    const PlaceSettings& placement() const { return placement_; }
    void set_placement(const PlaceSettings& p) { placement_ = p; }

private:
    PlaceSettings placement_;
};

// Writes the mesh through the scene layer (a lib3dsc::Scene written by
// lib3dsc::write_path, or write_scene for a stream) as one object (or
// objects "name.1", "name.2", ... of at most 65535 vertices and faces each),
// named after the file by lib3dsc/names.hpp's rules (at most 10 bytes;
// "object" for a stream).  Polygons become fans of triangles.  Options, each written only when asked for; asking
// for something the mesh lacks fails, as in OpenMesh's own writers:
//   VertexTexCoord  texture coordinates (0x4140)
//   FaceColor       one material per distinct colour, "color_RRGGBB"
//                   (colours that round alike: "color_RRGGBB~2", ...),
//                   diffuse and ambient = the colour as COLOR_F (exact),
//                   specular black; faces assigned by 0x4130 lists
//   VertexNormal    smoothing groups (0x4150): faces whose normals differ
//   or FaceNormal   by less than crease_angle() across an edge are smoothed
//                   together; FaceNormal takes the mesh's face normals, else
//                   they are computed from the positions
// Positions go out as floats (double meshes are rounded).  A file gets
// M3D_VERSION 3, MESH_VERSION 3 and MASTER_SCALE 1.  Streams are written
// without seeking (planned lengths: the file is produced twice, the first
// time into nothing).
class LIB3DSC_OPENMESH_API Writer3DS : public OpenMesh::IO::BaseWriter {
public:
    std::string get_description() const override;
    std::string get_extensions() const override;
    bool write(const std::string& filename, OpenMesh::IO::BaseExporter& exporter,
               OpenMesh::IO::Options opt, std::streamsize precision = 6) const override;
    bool write(std::ostream& out, OpenMesh::IO::BaseExporter& exporter,
               OpenMesh::IO::Options opt, std::streamsize precision = 6) const override;
    // Exactly "3ds" in any case, as for reading.
    bool can_u_write(const std::string& filename) const override;

    // The smoothing crease in degrees, in (0, 180]; default 45.
    double crease_angle() const { return crease_degrees_; }
    void set_crease_angle(double degrees) { crease_degrees_ = degrees; }

private:
    double crease_degrees_ = 45.0;
};

// The instances the IOManager holds.
LIB3DSC_OPENMESH_API Reader3DS& reader();
LIB3DSC_OPENMESH_API Writer3DS& writer();

// Register the reader and the writer with IOManager(); safe to call any
// number of times.  Returns whether IOManager() can now read and write "3ds".
LIB3DSC_OPENMESH_API bool register_io();

}  // namespace lib3dsc::openmesh

// The same for C callers and the link anchor: 1 when registered.
extern "C" LIB3DSC_OPENMESH_API int lib3dsc_openmesh_register(void);

#endif
