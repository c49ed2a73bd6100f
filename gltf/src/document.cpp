// SPDX-License-Identifier: BSD-3-Clause
#include "document.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace lib3dsc {
namespace gltf {

namespace {
bool host_is_big_endian()
{
    const uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
}
}  // namespace

size_t Document::add_view(const void *data, size_t count, size_t element_size, int target)
{
    while (bin.size() % 4)
        bin.push_back(0);
    size_t offset = bin.size(), bytes = count * element_size;
    bin.resize(offset + bytes);
    if (bytes)
        std::memcpy(bin.data() + offset, data, bytes);
    if (element_size > 1 && host_is_big_endian())
        for (size_t i = offset; i < offset + bytes; i += element_size)
            std::reverse(bin.begin() + std::ptrdiff_t(i), bin.begin() + std::ptrdiff_t(i + element_size));
    json::Value view = json::Value::object();
    view["buffer"] = 0;
    view["byteOffset"] = offset;
    view["byteLength"] = bytes;
    if (target)
        view["target"] = target;
    buffer_views.push(std::move(view));
    return buffer_views.size() - 1;
}

size_t Document::add_floats(const std::vector<float> &values, size_t ncomp, const char *type, int target)
{
    size_t count = values.size() / ncomp;
    std::vector<float> lo(ncomp, std::numeric_limits<float>::max()), hi(ncomp, -std::numeric_limits<float>::max());
    for (size_t i = 0; i < count * ncomp; ++i) {
        lo[i % ncomp] = std::min(lo[i % ncomp], values[i]);
        hi[i % ncomp] = std::max(hi[i % ncomp], values[i]);
    }
    json::Value acc = json::Value::object();
    acc["bufferView"] = add_view(values.data(), count * ncomp, sizeof(float), target);
    acc["componentType"] = int(component_f32);
    acc["count"] = count;
    acc["type"] = type;
    acc["min"] = json::Value::array_of(lo);
    acc["max"] = json::Value::array_of(hi);
    accessors.push(std::move(acc));
    return accessors.size() - 1;
}

size_t Document::add_indices(const std::vector<uint32_t> &indices)
{
    uint32_t lo = indices.empty() ? 0 : *std::min_element(indices.begin(), indices.end());
    uint32_t hi = indices.empty() ? 0 : *std::max_element(indices.begin(), indices.end());
    json::Value acc = json::Value::object();
    // 65535 is the primitive-restart value of uint16 indices: glTF forbids it.
    if (hi < 65535) {
        std::vector<uint16_t> small(indices.begin(), indices.end());
        acc["bufferView"] = add_view(small.data(), small.size(), 2, target_element_array_buffer);
        acc["componentType"] = int(component_u16);
    } else {
        acc["bufferView"] = add_view(indices.data(), indices.size(), 4, target_element_array_buffer);
        acc["componentType"] = int(component_u32);
    }
    acc["count"] = indices.size();
    acc["type"] = "SCALAR";
    json::Value mn = json::Value::array(), mx = json::Value::array();
    mn.push(lo);
    mx.push(hi);
    acc["min"] = std::move(mn);
    acc["max"] = std::move(mx);
    accessors.push(std::move(acc));
    return accessors.size() - 1;
}

size_t Document::add_node(json::Value node)
{
    nodes.push(std::move(node));
    return nodes.size() - 1;
}

void Document::use_extension(const std::string &name)
{
    if (std::find(extensions_used.begin(), extensions_used.end(), name) == extensions_used.end())
        extensions_used.push_back(name);
}

}  // namespace gltf
}  // namespace lib3dsc
