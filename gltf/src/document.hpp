// SPDX-License-Identifier: BSD-3-Clause
// The glTF document while it is assembled: the top-level arrays, the binary
// buffer and the warnings.  Each part of the exporter (geometry, materials,
// scene graph, animation) appends to it; export_scene writes it.
#ifndef LIB3DSC_GLTF_DOCUMENT_HPP
#define LIB3DSC_GLTF_DOCUMENT_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "json.hpp"

namespace lib3dsc {
namespace gltf {

// glTF's numeric codes.
enum : int {
    component_u16 = 5123,
    component_u32 = 5125,
    component_f32 = 5126,
    target_array_buffer = 34962,
    target_element_array_buffer = 34963,
};

struct Document {
    json::Value nodes = json::Value::array(), meshes = json::Value::array(),
                accessors = json::Value::array(), buffer_views = json::Value::array(),
                materials = json::Value::array(), textures = json::Value::array(),
                images = json::Value::array(), samplers = json::Value::array(),
                cameras = json::Value::array(), lights = json::Value::array(),
                animations = json::Value::array();
    std::vector<std::string> extensions_used;
    std::vector<uint8_t> bin;
    std::vector<std::string> warnings;

    // A buffer view of count elements of element_size bytes (1, 2 or 4), 4-byte
    // aligned in bin and little-endian as glTF requires (swapped on big-endian
    // hosts); target 0 for none.
    size_t add_view(const void *data, size_t count, size_t element_size, int target);
    // An accessor of floats, ncomp per element (type "SCALAR", "VEC2", ...),
    // with the per-component min and max.
    size_t add_floats(const std::vector<float> &values, size_t ncomp, const char *type, int target);
    // An index accessor: uint16 when every index fits below 65535, else uint32.
    size_t add_indices(const std::vector<uint32_t> &indices);
    size_t add_node(json::Value node);
    void use_extension(const std::string &name);
    void warn(std::string text) { warnings.push_back(std::move(text)); }
};

}  // namespace gltf
}  // namespace lib3dsc

#endif
