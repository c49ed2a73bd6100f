// SPDX-License-Identifier: BSD-3-Clause
// glTF import: accessors read from tinygltf's buffers, every read bounds-checked.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "import_internal.hpp"

namespace lib3dsc {
namespace gltf {

namespace {

size_t component_size(int type)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

double decode(const unsigned char *p, int type, bool normalized)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t v;
        std::memcpy(&v, p, 1);
        return normalized ? std::max(double(v) / 127.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : double(p[0]);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v = int16_t(uint16_t(p[0] | (p[1] << 8)));
        return normalized ? std::max(double(v) / 32767.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        double v = double(uint16_t(p[0] | (p[1] << 8)));
        return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        const uint32_t v = le32(p);
        return normalized ? v / 4294967295.0 : double(v);
    }
    default: {   // float, little-endian
        const uint32_t b = le32(p);
        float f;
        std::memcpy(&f, &b, 4);
        return double(f);
    }
    }
}

// The bytes of `count` elements of `element` bytes each, `stride` apart, from
// view + offset: nullptr (error set) when any falls outside the view or buffer.
const unsigned char *view_bytes(const tinygltf::Model &model, int view, size_t offset, size_t count,
                                size_t element, size_t &stride, std::string &error)
{
    if (view < 0 || size_t(view) >= model.bufferViews.size()) {
        error = "bufferView " + std::to_string(view) + " does not exist";
        return nullptr;
    }
    const tinygltf::BufferView &bv = model.bufferViews[size_t(view)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size()) {
        error = "bufferView " + std::to_string(view) + ": buffer " + std::to_string(bv.buffer) + " does not exist";
        return nullptr;
    }
    const std::vector<unsigned char> &data = model.buffers[size_t(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset) {
        error = "bufferView " + std::to_string(view) + " runs past its buffer's " + std::to_string(data.size()) +
                " bytes";
        return nullptr;
    }
    stride = bv.byteStride ? bv.byteStride : element;
    if (stride < element) {
        error = "bufferView " + std::to_string(view) + ": byteStride below the element size";
        return nullptr;
    }
    // offset + stride * (count - 1) + element <= byteLength, without overflow
    if (count > 0 && (offset > bv.byteLength || element > bv.byteLength - offset ||
                      (count - 1) > (bv.byteLength - offset - element) / stride)) {
        error = "bufferView " + std::to_string(view) + " holds fewer than the " + std::to_string(count) +
                " elements read from it";
        return nullptr;
    }
    return data.data() + bv.byteOffset + offset;
}

}  // namespace

bool read_accessor(const tinygltf::Model &model, int index, std::vector<double> &out, int &components,
                   std::string &error)
{
    if (index < 0 || size_t(index) >= model.accessors.size()) {
        error = "accessor " + std::to_string(index) + " does not exist";
        return false;
    }
    const tinygltf::Accessor &a = model.accessors[size_t(index)];
    const std::string where = "accessor " + std::to_string(index) + ": ";
    int nc = 0;
    switch (a.type) {
    case TINYGLTF_TYPE_SCALAR: nc = 1; break;
    case TINYGLTF_TYPE_VEC2: nc = 2; break;
    case TINYGLTF_TYPE_VEC3: nc = 3; break;
    case TINYGLTF_TYPE_VEC4: nc = 4; break;
    default: error = where + "a matrix or unknown type where a scalar or vector belongs"; return false;
    }
    size_t cs = component_size(a.componentType);
    if (cs == 0) {
        error = where + "unknown componentType " + std::to_string(a.componentType);
        return false;
    }
    if (a.count > (size_t(1) << 31)) {
        error = where + "count " + std::to_string(a.count) + " too large";
        return false;
    }
    components = nc;
    out.assign(a.count * size_t(nc), 0.0);
    const size_t element = cs * size_t(nc);
    if (a.bufferView >= 0) {
        size_t stride = 0;
        const unsigned char *p = view_bytes(model, a.bufferView, a.byteOffset, a.count, element, stride, error);
        if (!p) {
            error = where + error;
            return false;
        }
        for (size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < nc; ++c)
                out[i * size_t(nc) + size_t(c)] = decode(p + i * stride + size_t(c) * cs, a.componentType, a.normalized);
    }
    if (a.sparse.isSparse && a.sparse.count > 0) {
        size_t n = size_t(a.sparse.count), is = component_size(a.sparse.indices.componentType), stride = 0;
        const int it = a.sparse.indices.componentType;
        if (it != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && it != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            it != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            error = where + "sparse indices of an unknown type";
            return false;
        }
        const unsigned char *ip = view_bytes(model, a.sparse.indices.bufferView, size_t(std::max(0, a.sparse.indices.byteOffset)),
                                             n, is, stride, error);
        if (!ip) {
            error = where + "sparse indices: " + error;
            return false;
        }
        size_t istride = is, vstride = 0;
        const unsigned char *vp = view_bytes(model, a.sparse.values.bufferView, size_t(std::max(0, a.sparse.values.byteOffset)),
                                             n, element, vstride, error);
        if (!vp) {
            error = where + "sparse values: " + error;
            return false;
        }
        vstride = element;   // sparse views are tightly packed
        for (size_t k = 0; k < n; ++k) {
            double target = decode(ip + k * istride, a.sparse.indices.componentType, false);
            if (!(target >= 0) || target >= double(a.count)) {
                error = where + "sparse index " + std::to_string(size_t(target)) + " past count " + std::to_string(a.count);
                return false;
            }
            for (int c = 0; c < nc; ++c)
                out[size_t(target) * size_t(nc) + size_t(c)] =
                    decode(vp + k * vstride + size_t(c) * cs, a.componentType, a.normalized);
        }
    }
    for (double v : out)
        if (!std::isfinite(v)) {
            error = where + "a value that is not finite";
            return false;
        }
    return true;
}

bool read_indices(const tinygltf::Model &model, int index, std::vector<uint32_t> &out, std::string &error)
{
    std::vector<double> v;
    int nc = 0;
    if (!read_accessor(model, index, v, nc, error))
        return false;
    const tinygltf::Accessor &a = model.accessors[size_t(index)];
    if (nc != 1 || a.normalized || a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE || a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
        error = "accessor " + std::to_string(index) + ": indices must be unsigned integer scalars";
        return false;
    }
    out.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        out[i] = uint32_t(v[i]);
    return true;
}

}  // namespace gltf
}  // namespace lib3dsc
