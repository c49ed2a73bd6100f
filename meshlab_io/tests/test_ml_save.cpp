// SPDX-License-Identifier: BSD-3-Clause (this file; it links GPL MeshLab, see ../README.md)
// test_ml_save PLUGIN WORK_DIR PROBE_LIB3DS PROBE_ASSIMP
// The plugin's save (as MeshLab calls it, with its save parameters) on meshes
// built here, read back by lib3dsc's scene layer, lib3ds 1.3 and assimp
// (tests/support/peer_probe.hpp, the harness of cxx:write_peers): a 300x300
// grid in two face colours (90,000 vertices, 178,802 faces: split into parts
// that keep every vertex), and three textured and coloured faces whose
// material names meet (names.hpp's ~2) and whose texture name is written as
// held or, with the 8.3 parameter, in its DOS form.
#include <common/interfaces.h>

#include "lib3dsc/names.hpp"
#include "lib3dsc/scene.hpp"

#include <QCoreApplication>

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "load_plugin.hpp"
#include "peer_probe.hpp"
#include "test_support.hpp"

namespace {

using Mask = vcg::tri::io::Mask;

const char dos_parameter[] = "DosTextureNames";

struct Want {
    std::string name;
    std::array<int, 3> rgb;
    std::string texture;   // as the probes should read it
};

bool save(MeshIOInterface *io, MeshModel &mm, const std::string &path, int mask, bool dos_names)
{
    RichParameterList par;
    io->initSaveParameter("3DS", mm, par);
    if (!t3::check(par.hasParameter(dos_parameter) && !par.getBool(dos_parameter),
                   "the 8.3 save parameter, off by default"))
        return false;
    par.setValue(dos_parameter, BoolValue(dos_names));
    const bool ok = io->save("3DS", QString::fromStdString(path), mm, mask, par);
    return t3::check(ok, path + ": saved: " + io->errorMsg().toStdString());
}

// lib3ds and assimp read the faces, lib3ds the vertices (assimp unshares
// them) and meshes, both the materials by name with their colours and textures.
void check_peers(const std::string &path, const std::string &lib3ds, const std::string &assimp, long meshes,
                 long vertices, long faces, const std::vector<Want> &materials)
{
    const std::string a = t3::run_probe(lib3ds, path), b = t3::run_probe(assimp, path);
    t3::check_eq(t3::count_items(a, "meshes"), meshes, path + ": lib3ds meshes");
    t3::check_eq(t3::sum_items(a, "meshes", "vertices"), vertices, path + ": lib3ds vertices");
    t3::check_eq(t3::sum_items(a, "meshes", "faces"), faces, path + ": lib3ds faces");
    t3::check_eq(t3::sum_items(b, "meshes", "faces"), faces, path + ": assimp faces");
    t3::check_eq(t3::count_items(a, "materials"), long(materials.size()), path + ": lib3ds materials");
    t3::check(t3::count_items(b, "materials") >= long(materials.size()), path + ": assimp has every material");
    for (const Want &w : materials) {
        for (const std::string *json : {&a, &b}) {
            const char *peer = json == &a ? "lib3ds" : "assimp";
            const std::vector<double> rgb = t3::diffuse_of(*json, w.name);
            bool ok = rgb.size() == 3;
            for (size_t c = 0; ok && c < 3; ++c)
                ok = std::fabs(rgb[c] - w.rgb[c] / 255.0) <= 0.5 / 255;
            t3::check(ok, path + ": " + peer + ": material " + w.name + "'s diffuse");
            t3::check_eq(t3::texture_of(*json, w.name), w.texture, path + ": " + peer + ": " + w.name + "'s texture");
        }
    }
}

void check_grid(MeshIOInterface *io, const std::string &work, const std::string &lib3ds, const std::string &assimp)
{
    const int n = 300;
    MeshDocument md;
    MeshModel &mm = *md.addNewMesh("", "grid", true);
    mm.updateDataMask(MeshModel::MM_FACECOLOR);
    CMeshO &cm = mm.cm;
    auto v = vcg::tri::Allocator<CMeshO>::AddVertices(cm, size_t(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i, ++v)
            v->P() = Point3m(Scalarm(i), Scalarm(j), Scalarm((i * 7 + j * 3) % 11) / 10);
    auto f = vcg::tri::Allocator<CMeshO>::AddFaces(cm, size_t(2) * (n - 1) * (n - 1));
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const int a = j * n + i;
            const vcg::Color4b colour = (i + j) % 2 ? vcg::Color4b(200, 40, 40, 255) : vcg::Color4b(30, 90, 220, 255);
            const int corners[2][3] = {{a, a + 1, a + n + 1}, {a, a + n + 1, a + n}};
            for (const auto &c : corners) {
                for (int k = 0; k < 3; ++k)
                    f->V(k) = &cm.vert[size_t(c[k])];
                f->C() = colour;
                ++f;
            }
        }
    const std::string path = work + "/grid.3ds";
    if (!save(io, mm, path, Mask::IOM_VERTCOORD | Mask::IOM_FACEINDEX | Mask::IOM_FACECOLOR, false))
        return;
    lib3dsc::Scene s;
    if (!t3::check(lib3dsc::read_path(path, s).ok, "grid.3ds reads"))
        return;
    // parts of at most 65535 vertices and faces, named grid.1, grid.2, ...
    long vertices = 0, faces = 0;
    std::set<std::array<float, 3>> seen;
    for (size_t k = 0; k < s.meshes.size(); ++k) {
        const lib3dsc::Mesh &m = s.meshes[k];
        t3::check_eq(m.name, "grid." + std::to_string(k + 1), "part name");
        t3::check(m.vertex_count() <= 65535 && m.face_count() <= 65535, m.name + " within the limits");
        vertices += long(m.vertex_count());
        faces += long(m.face_count());
        for (size_t i = 0; i < m.vertex_count(); ++i)
            seen.insert({{m.points[3 * i], m.points[3 * i + 1], m.points[3 * i + 2]}});
    }
    t3::check(s.meshes.size() >= 3, "grid.3ds: split into 3 or more objects");
    t3::check_eq(faces, 2L * (n - 1) * (n - 1), "grid.3ds faces");
    t3::check_eq(long(seen.size()), long(n) * n, "grid.3ds: every vertex kept");
    check_peers(path, lib3ds, assimp, long(s.meshes.size()), vertices, faces,
                {{"color_1E5ADC", {{30, 90, 220}}, ""}, {"color_C82828", {{200, 40, 40}}, ""}});
    std::printf("grid: %zu objects, %ld vertices, %ld faces\n", s.meshes.size(), vertices, faces);
}

void check_textured(MeshIOInterface *io, const std::string &work, const std::string &lib3ds,
                    const std::string &assimp)
{
    MeshDocument md;
    MeshModel &mm = *md.addNewMesh("", "quad", true);
    mm.updateDataMask(MeshModel::MM_FACECOLOR | MeshModel::MM_WEDGTEXCOORD);
    CMeshO &cm = mm.cm;
    const std::string texture = "maps/brick wall long.png";
    cm.textures.push_back(texture);
    auto v = vcg::tri::Allocator<CMeshO>::AddVertices(cm, 4);
    for (int k = 0; k < 4; ++k, ++v)
        v->P() = Point3m(Scalarm(k & 1), Scalarm(k >> 1), 0);
    // red textured, blue textured, red untextured: three materials, two wanting color_FF0000
    const int corners[3][3] = {{0, 1, 3}, {0, 3, 2}, {1, 3, 2}};
    const vcg::Color4b colours[3] = {{255, 0, 0, 255}, {0, 0, 255, 255}, {255, 0, 0, 255}};
    auto f = vcg::tri::Allocator<CMeshO>::AddFaces(cm, 3);
    for (int i = 0; i < 3; ++i, ++f) {
        for (int k = 0; k < 3; ++k) {
            f->V(k) = &cm.vert[size_t(corners[i][k])];
            f->WT(k).U() = Scalarm(corners[i][k] & 1);
            f->WT(k).V() = Scalarm(corners[i][k] >> 1);
            f->WT(k).N() = short(i < 2 ? 0 : -1);
        }
        f->C() = colours[i];
    }
    const int mask = Mask::IOM_VERTCOORD | Mask::IOM_FACEINDEX | Mask::IOM_FACECOLOR | Mask::IOM_WEDGTEXCOORD;
    for (bool dos : {false, true}) {
        const std::string path = work + (dos ? "/quad-dos.3ds" : "/quad.3ds");
        if (!save(io, mm, path, mask, dos))
            continue;
        const std::string written = dos ? "BRICK_WA.PNG" : texture;
        t3::check_eq(lib3dsc::dos_file_name(texture), "BRICK_WA.PNG", "the 8.3 form");
        lib3dsc::Scene s;
        if (!t3::check(lib3dsc::read_path(path, s).ok, path + " reads") || !t3::check_eq(s.meshes.size(), 1u, "one mesh"))
            continue;
        t3::check_eq(s.meshes[0].name, dos ? "quad-dos" : "quad", "object name: the file's stem");
        check_peers(path, lib3ds, assimp, 1, long(s.meshes[0].vertex_count()), 3,
                    {{"color_FF0000", {{255, 0, 0}}, written},
                     {"color_0000FF", {{0, 0, 255}}, written},
                     {"color_FF0000~2", {{255, 0, 0}}, ""}});
    }
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 5) {
        std::fprintf(stderr, "usage: test_ml_save PLUGIN WORK_DIR PROBE_LIB3DS PROBE_ASSIMP\n");
        return 2;
    }
    QCoreApplication app(argc, argv);
    QPluginLoader loader(argv[1]);
    bool iid_ok = false;
    MeshIOInterface *io = ml_test::load_plugin(loader, iid_ok);
    if (!t3::check(iid_ok && io, "the plugin loads"))
        return 1;
    check_grid(io, argv[2], argv[3], argv[4]);
    check_textured(io, argv[2], argv[3], argv[4]);
    return tk_finish("test_ml_save");
}
