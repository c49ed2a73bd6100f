// SPDX-License-Identifier: BSD-3-Clause
// What lib3ds 1.3 and assimp read of files write_scene wrote: a scene built
// from nothing and an edited read scene, with the counts and material
// colours written.
#include "built_scene.hpp"
#include "lib3dsc/write.hpp"
#include "test_support.hpp"

#include <memory>

namespace {

std::string run(const std::string &probe, const std::string &file)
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

// Items of the top-level JSON array `key`.
long count_items(const std::string &json, const std::string &key)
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

// The diffuse colour the probe gives the material of that name.
std::vector<double> diffuse_of(const std::string &json, const std::string &name)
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

void check_peers(const lib3dsc::Scene &s, const std::string &file, const std::string &lib3ds,
                 const std::string &assimp, const std::string &what)
{
    lib3dsc::WriteResult r = lib3dsc::write_path(file, s);
    if (!t3::check(r.ok, what + ": written: " + r.message))
        return;
    const std::string a = run(lib3ds, file), b = run(assimp, file);
    size_t defined = 0;
    for (const lib3dsc::Material &m : s.materials)
        defined += m.defined;
    t3::check_eq(count_items(a, "meshes"), long(s.meshes.size()), what + ": lib3ds meshes");
    t3::check_eq(count_items(a, "materials"), long(defined), what + ": lib3ds materials");
    t3::check_eq(count_items(a, "cameras"), long(s.cameras.size()), what + ": lib3ds cameras");
    t3::check_eq(count_items(a, "lights"), long(s.lights.size()), what + ": lib3ds lights");
    t3::check_eq(count_items(a, "nodes"), long(s.keyframer.nodes.size()), what + ": lib3ds keyframer nodes");
    t3::check_eq(count_items(b, "cameras"), long(s.cameras.size()), what + ": assimp cameras");
    t3::check_eq(count_items(b, "lights"), long(s.lights.size()), what + ": assimp lights");
    t3::check(count_items(b, "materials") >= long(defined), what + ": assimp has every material");
    for (const lib3dsc::Material &m : s.materials) {
        if (!m.defined)
            continue;
        const std::vector<double> x = diffuse_of(a, m.name), y = diffuse_of(b, m.name);
        bool ok = x.size() == 3 && y.size() == 3;
        for (size_t c = 0; ok && c < 3; ++c)
            ok = std::fabs(x[c] - m.diffuse[c]) <= 0.5 / 255 && std::fabs(y[c] - m.diffuse[c]) <= 0.5 / 255;
        t3::check(ok, what + ": material " + m.name + "'s diffuse, in lib3ds and assimp");
    }
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 5) {
        std::fprintf(stderr, "usage: test_write_peers PROBE_LIB3DS PROBE_ASSIMP DATA_DIR OUT_DIR\n");
        return 2;
    }
    const std::string lib3ds = argv[1], assimp = argv[2], data = argv[3], out = argv[4];
    check_peers(t3::built_scene(), out + "/built.3ds", lib3ds, assimp, "built from nothing");
    lib3dsc::Scene s;
    if (t3::check(lib3dsc::read_path(data + "/secondreality/3DS/PASKA2.3DS", s).ok, "PASKA2 reads")) {
        s.materials[1].diffuse = {{1, 0, 0}};
        s.meshes.pop_back();
        check_peers(s, out + "/edited.3ds", lib3ds, assimp, "PASKA2 edited");
    }
    return tk_finish("test_write_peers");
}
