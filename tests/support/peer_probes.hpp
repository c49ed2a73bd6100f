// SPDX-License-Identifier: BSD-3-Clause
// Reading the peer probes' JSON (tests/peers: probe_lib3ds, probe_assimp),
// one harness for every test that checks what lib3ds 1.3 and assimp read of
// a written file (the scene layer's write_scene, the host writers).
#ifndef LIB3DSC_PEER_PROBES_HPP
#define LIB3DSC_PEER_PROBES_HPP

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace t3 {

// The probe's standard output on file (its errors are left on stderr).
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

// Items of the top-level JSON array `key`, or -1 without it.
inline long probe_items(const std::string &json, const std::string &key)
{
    size_t at = json.find("\"" + key + "\": [");
    if (at == std::string::npos)
        return -1;
    at = json.find('[', at);
    long items = 0;
    int depth = 0;
    for (size_t i = at; i < json.size(); ++i) {
        const char c = json[i];
        if (c == '[' || c == '{')
            items += (c == '{' && depth == 1), ++depth;
        else if ((c == ']' || c == '}') && --depth == 0)
            break;
    }
    return items;
}

// The diffuse colour the probe gives the material of that name (empty: no such material).
inline std::vector<double> probe_diffuse(const std::string &json, const std::string &name)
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

}  // namespace t3

#endif
