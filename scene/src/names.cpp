// SPDX-License-Identifier: BSD-3-Clause
// The write rules for names (the contract is in names.hpp).
#include "lib3dsc/names.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lib3dsc {

namespace {

bool continues_sequence(char c)
{
    return (static_cast<unsigned char>(c) & 0xC0u) == 0x80u;
}

std::string folded(std::string s)
{
    for (char &c : s)
        if (c >= 'a' && c <= 'z')
            c = char(c - 'a' + 'A');
    return s;
}

}  // namespace

std::string clean_object_name(const std::string &wanted, size_t limit)
{
    std::string out = wanted;
    if (out.size() > limit) {
        size_t n = limit;
        while (n > 0 && continues_sequence(out[n]))
            --n;
        out.resize(n);
    }
    for (char &c : out)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
            c = '_';
    return out.empty() ? std::string("object").substr(0, std::max<size_t>(limit, 1)) : out;
}

std::string ObjectNames::take(const std::string &wanted, size_t limit)
{
    std::string name = clean_object_name(wanted, limit);
    for (unsigned k = 2; !taken_.insert(folded(name)).second; ++k) {
        const std::string suffix = "~" + std::to_string(k);
        name = clean_object_name(wanted, limit > suffix.size() ? limit - suffix.size() : 1) + suffix;
    }
    return name;
}

size_t part_suffix_room(size_t vertices, size_t faces)
{
    constexpr size_t part_max = 65535;
    if (vertices <= part_max && faces <= part_max)
        return 0;
    // a part holds at least 65535 / 3 faces, or 65535 vertices no face uses
    const size_t parts = faces / (part_max / 3) + vertices / part_max + 2;
    size_t digits = 1;
    for (size_t p = parts; p >= 10; p /= 10)
        ++digits;
    return 1 + digits;
}

std::string color_material_name(const Rgb &color)
{
    auto byte = [](float v) { return unsigned(std::lround(std::min(1.0f, std::max(0.0f, v)) * 255.0f)); };
    char buf[16];
    std::snprintf(buf, sizeof buf, "color_%02X%02X%02X", byte(color[0]), byte(color[1]), byte(color[2]));
    return buf;
}

bool is_dos_file_name(const std::string &name)
{
    return name == dos_file_name(name);
}

std::string dos_file_name(const std::string &file_name)
{
    std::string name = file_name.substr(file_name.find_last_of("/\\:") + 1);
    const size_t dot = name.rfind('.');
    std::string stem = name.substr(0, dot), ext = dot == std::string::npos ? "" : name.substr(dot + 1);
    auto dos = [](std::string s, size_t n) {
        s = folded(s.substr(0, n));
        for (char &c : s)
            if (static_cast<unsigned char>(c) <= ' ' || static_cast<unsigned char>(c) >= 0x7F ||
                std::string("\"*+,./;:<=>?[\\]|").find(c) != std::string::npos)
                c = '_';
        return s;
    };
    stem = dos(stem, 8);
    ext = dos(ext, 3);
    if (stem.empty())
        stem = "_";
    return ext.empty() ? stem : stem + "." + ext;
}

std::string unique_dos_name(const std::string &file_name, std::set<std::string> &taken)
{
    const std::string dos = dos_file_name(file_name);
    const size_t dot = dos.rfind('.');
    const std::string stem = dos.substr(0, dot), ext = dot == std::string::npos ? "" : dos.substr(dot);
    std::string name = dos;
    for (unsigned n = 2; taken.count(name); ++n) {
        const std::string suffix = "~" + std::to_string(n);
        name = stem.substr(0, 8 - std::min<size_t>(8, suffix.size())) + suffix + ext;
    }
    taken.insert(name);
    return name;
}

size_t rename_object(Scene &scene, const std::string &from, const std::string &to)
{
    size_t changed = 0;
    auto rename = [&](std::string &name) {
        if (name == from) {
            name = to;
            ++changed;
        }
    };
    for (Mesh &m : scene.meshes)
        rename(m.name);
    for (Light &l : scene.lights) {
        rename(l.name);
        for (std::string &e : l.excludes)
            rename(e);
    }
    for (Camera &c : scene.cameras)
        rename(c.name);
    for (Node &n : scene.nodes)
        rename(n.name);
    for (KeyframerNode &n : scene.keyframer.nodes) {
        rename(n.name);
        for (Track &t : n.tracks)
            if (t.chunk_id == LIB3DSC_CHUNK_MORPH_TRACK_TAG)
                for (Key &k : t.keys)
                    rename(k.morph_name);
    }
    return changed;
}

}  // namespace lib3dsc
