// SPDX-License-Identifier: BSD-3-Clause
// What lib3ds 1.3 and assimp read of files write_scene wrote: a scene built
// from nothing and an edited read scene, with the counts and material
// colours written.
#include "built_scene.hpp"
#include "lib3dsc/write.hpp"
#include "peer_probes.hpp"
#include "test_support.hpp"

namespace {

void check_peers(const lib3dsc::Scene &s, const std::string &file, const std::string &lib3ds,
                 const std::string &assimp, const std::string &what)
{
    lib3dsc::WriteResult r = lib3dsc::write_path(file, s);
    if (!t3::check(r.ok, what + ": written: " + r.message))
        return;
    const std::string a = t3::run_probe(lib3ds, file), b = t3::run_probe(assimp, file);
    size_t defined = 0;
    for (const lib3dsc::Material &m : s.materials)
        defined += m.defined;
    t3::check_eq(t3::probe_items(a, "meshes"), long(s.meshes.size()), what + ": lib3ds meshes");
    t3::check_eq(t3::probe_items(a, "materials"), long(defined), what + ": lib3ds materials");
    t3::check_eq(t3::probe_items(a, "cameras"), long(s.cameras.size()), what + ": lib3ds cameras");
    t3::check_eq(t3::probe_items(a, "lights"), long(s.lights.size()), what + ": lib3ds lights");
    t3::check_eq(t3::probe_items(a, "nodes"), long(s.keyframer.nodes.size()), what + ": lib3ds keyframer nodes");
    t3::check_eq(t3::probe_items(b, "cameras"), long(s.cameras.size()), what + ": assimp cameras");
    t3::check_eq(t3::probe_items(b, "lights"), long(s.lights.size()), what + ": assimp lights");
    t3::check(t3::probe_items(b, "materials") >= long(defined), what + ": assimp has every material");
    for (const lib3dsc::Material &m : s.materials) {
        if (!m.defined)
            continue;
        const std::vector<double> x = t3::probe_diffuse(a, m.name), y = t3::probe_diffuse(b, m.name);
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
