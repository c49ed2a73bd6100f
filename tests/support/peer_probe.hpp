// SPDX-License-Identifier: BSD-3-Clause
// What the peer readers (tests/peers/probe_lib3ds, probe_assimp) say of a
// file, for the C++ tests that check written files against them: the probe
// run, and look-ups in its one-line JSON (no JSON library: the probes'
// output has a fixed shape).
#ifndef LIB3DSC_PEER_PROBE_HPP
#define LIB3DSC_PEER_PROBE_HPP

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace t3 {

// The probe's standard output for file (empty if it could not run).
inline std::string run_probe(const std::string &probe, const std::string &file)
{
    std::string out;
    std::unique_ptr<FILE, int (*)(FILE *)> p(popen(("'" + probe + "' '" + file + "'").c_str(), "r"), pclose);
    if (!p)
        return out;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p.get())) > 0)
        out.append(buf, n);
    return out;
}

// Where the top-level JSON array `key` starts and ends ('[' and its ']'),
// or npos for both without it.
inline std::pair<size_t, size_t> array_span(const std::string &json, const std::string &key)
{
    size_t at = json.find("\"" + key + "\": [");
    if (at == std::string::npos)
        return {std::string::npos, std::string::npos};
    at = json.find('[', at);
    int depth = 0;
    for (size_t i = at; i < json.size(); ++i) {
        if (json[i] == '[' || json[i] == '{')
            ++depth;
        else if ((json[i] == ']' || json[i] == '}') && --depth == 0)
            return {at, i};
    }
    return {at, json.size()};
}

// Items of the top-level JSON array `key`, or -1 without it.
inline long count_items(const std::string &json, const std::string &key)
{
    const std::pair<size_t, size_t> span = array_span(json, key);
    if (span.first == std::string::npos)
        return -1;
    long items = 0;
    int depth = 0;
    for (size_t i = span.first; i < span.second; ++i) {
        const char c = json[i];
        if (c == '[' || c == '{')
            items += (c == '{' && depth == 1), ++depth;
        else if (c == ']' || c == '}')
            --depth;
    }
    return items;
}

// The sum of the number `field` over the items of the top-level array `key`
// (the meshes' "vertices", "faces"), or -1 without the array.
inline long sum_items(const std::string &json, const std::string &key, const std::string &field)
{
    const std::pair<size_t, size_t> span = array_span(json, key);
    if (span.first == std::string::npos)
        return -1;
    const std::string tag = "\"" + field + "\": ";
    long sum = 0;
    for (size_t i = json.find(tag, span.first); i < span.second; i = json.find(tag, i + 1))
        sum += std::strtol(json.c_str() + i + tag.size(), nullptr, 10);
    return sum;
}

// The diffuse colour the probe gives the material of that name (empty if none).
inline std::vector<double> diffuse_of(const std::string &json, const std::string &name)
{
    std::vector<double> rgb;
    size_t at = json.find("{\"name\": \"" + name + "\", \"diffuse\": [");
    if (at == std::string::npos)
        return rgb;
    const char *p = json.c_str() + json.find('[', at) + 1;
    for (int i = 0; i < 3; ++i) {
        char *end;
        rgb.push_back(std::strtod(p, &end));
        p = end + 1;
    }
    return rgb;
}

// The texture file name the probe gives the material of that name (both
// probes list it after the diffuse colour); empty if none.
inline std::string texture_of(const std::string &json, const std::string &name)
{
    const size_t at = json.find("{\"name\": \"" + name + "\", \"diffuse\": [");
    const size_t tex = at == std::string::npos ? at : json.find("\"texture\": \"", at);
    if (tex == std::string::npos)
        return std::string();
    const size_t from = tex + 12, to = json.find('"', from);
    return json.substr(from, to - from);
}

}  // namespace t3

#endif
