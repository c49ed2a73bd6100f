// SPDX-License-Identifier: BSD-3-Clause
// The tests' own view of a .3ds file, taken from the core's events with the
// C API alone (no scene layer), and its OBJ + MTL rendering for OpenMesh's
// OBJ reader.
#ifndef LIB3DSC_OM_TEST_REFERENCE_HPP
#define LIB3DSC_OM_TEST_REFERENCE_HPP

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace om_test {

struct RefMesh {
    std::string name;                       // of its object (0x4000)
    std::vector<float> points;              // x y z
    std::vector<float> uvs;                 // u v per vertex, or empty (none, or a count
                                            // that does not match the vertices)
    std::vector<std::array<uint16_t, 3>> faces;
    std::vector<uint32_t> smoothing;        // per face, or empty
    std::vector<std::string> face_material; // per face, "" for none
    size_t vertex_count() const { return points.size() / 3; }
};

struct RefFile {
    std::vector<RefMesh> meshes;
    // Diffuse colour (0..1) per material name, first MAT_ENTRY of a name;
    // the as-edited colour (0x0010/0x0011) over the linear one.
    std::map<std::string, std::array<float, 3>> diffuse;
    std::map<std::string, bool> defined;    // MAT_ENTRY seen for the name
    bool ok = false;
    std::string error;                      // lib3dsc_format_error of the failure

    size_t vertex_count() const;
    size_t uv_count() const;
    // A corner outside the mesh: OBJ cannot say this (its indices are global).
    static bool out_of_range(const RefMesh& m, size_t f);
    // A face OpenMesh cannot take: out of range or a corner repeated.
    static bool skipped(const RefMesh& m, size_t f);
    // The colour a face should get, or nullptr.
    const std::array<float, 3>* face_color(const RefMesh& m, size_t f) const;
};

// Parse bytes with the core (lenient) and collect the reference.
RefFile parse_reference(const std::vector<uint8_t>& bytes);

// Write the raw vertex, texture coordinate and face lists as base.obj with
// the face materials in base.mtl (faces indexed across meshes with each
// mesh's vertex offset).  Returns the OBJ's path.
std::string write_obj(const RefFile& ref, const std::string& base);

std::vector<uint8_t> read_bytes(const std::string& path);

}  // namespace om_test

#endif
