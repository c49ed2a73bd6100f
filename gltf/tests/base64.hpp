// SPDX-License-Identifier: BSD-3-Clause
// The import tests' data URIs: bytes as base64 (RFC 4648, padded).
#ifndef LIB3DSC_GLTF_TESTS_BASE64_HPP
#define LIB3DSC_GLTF_TESTS_BASE64_HPP

#include <cstdint>
#include <string>
#include <vector>

inline std::string base64(const std::vector<uint8_t> &b)
{
    static const char abc[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string s;
    for (size_t i = 0; i < b.size(); i += 3) {
        uint32_t v = uint32_t(b[i]) << 16 | (i + 1 < b.size() ? uint32_t(b[i + 1]) << 8 : 0) |
                     (i + 2 < b.size() ? b[i + 2] : 0);
        s += abc[v >> 18 & 63];
        s += abc[v >> 12 & 63];
        s += i + 1 < b.size() ? abc[v >> 6 & 63] : '=';
        s += i + 2 < b.size() ? abc[v & 63] : '=';
    }
    return s;
}

#endif
