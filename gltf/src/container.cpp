// SPDX-License-Identifier: BSD-3-Clause
// The glTF containers: .gltf (JSON, with the buffer in a .bin beside it)
// and .glb (one file: header, JSON chunk, BIN chunk).
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lib3dsc/gltf.hpp"

namespace lib3dsc {
namespace gltf {

int output_kind(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    for (char &c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".gltf" ? 1 : ext == ".glb" ? 2 : 0;
}

namespace {

void put_u32(std::vector<uint8_t> &out, uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out.push_back(uint8_t(v >> (8 * i)));
}

bool write_file(const std::string &path, const void *data, size_t size, std::string *error)
{
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (f)
        f.write(static_cast<const char *>(data), std::streamsize(size));
    if (f)
        f.close();
    if (!f) {
        if (error)
            *error = "cannot write '" + path + "': " + std::strerror(errno);
        return false;
    }
    return true;
}

}  // namespace

std::vector<uint8_t> glb_bytes(const Export &e)
{
    std::string json = e.json;
    while (json.size() % 4)
        json += ' ';
    size_t bin = (e.bin.size() + 3) / 4 * 4;
    size_t total = 12 + 8 + json.size() + (e.bin.empty() ? 0 : 8 + bin);
    std::vector<uint8_t> out;
    out.reserve(total);
    put_u32(out, 0x46546C67u);   // "glTF"
    put_u32(out, 2);
    put_u32(out, uint32_t(total));
    put_u32(out, uint32_t(json.size()));
    put_u32(out, 0x4E4F534Au);   // "JSON"
    out.insert(out.end(), json.begin(), json.end());
    if (!e.bin.empty()) {
        put_u32(out, uint32_t(bin));
        put_u32(out, 0x004E4942u);   // "BIN\0"
        out.insert(out.end(), e.bin.begin(), e.bin.end());
        out.resize(total, 0);
    }
    return out;
}

bool write_output(const Export &e, const std::string &out_path, std::string *error)
{
    if (output_kind(out_path) == 2) {
        std::vector<uint8_t> glb = glb_bytes(e);
        return write_file(out_path, glb.data(), glb.size(), error);
    }
    if (!e.bin.empty()) {
        std::filesystem::path bin = std::filesystem::path(out_path).replace_extension(".bin");
        if (!write_file(bin.string(), e.bin.data(), e.bin.size(), error))
            return false;
    }
    return write_file(out_path, e.json.data(), e.json.size(), error);
}

}  // namespace gltf
}  // namespace lib3dsc
