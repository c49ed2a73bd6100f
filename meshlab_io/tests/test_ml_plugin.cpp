// SPDX-License-Identifier: BSD-3-Clause (this file; it links GPL MeshLab, see ../README.md)
// test_ml_plugin PLUGIN DATA_DIR
// Loads the built plugin as MeshLab does (QPluginLoader, the 2020.09 IID) and
// opens files into a MeshDocument directly: what meshlabserver cannot show
// (one layer per object, the setting's default, face colours, texture
// numbers, material names, a failed open leaving no layer behind), checked
// against lib3dsc's scene layer reading the same files.
#include <common/interfaces.h>

#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QPluginLoader>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "load_plugin.hpp"
#include "placement_support.hpp"  // lib3ds_holds_last_key
#include "test_support.hpp"       // data/expected.jsonl

namespace {

int failures = 0;

#undef CHECK  // the testkit's: this file counts its own
#define CHECK(cond)                                                              \
    do {                                                                         \
        if (!(cond)) {                                                           \
            std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
            ++failures;                                                          \
        }                                                                        \
    } while (0)

const char layer_parameter[] = "MeshLab::IO::3DS::OneLayerPerObject";
const char stored_parameter[] = "MeshLab::IO::3DS::VerticesAsStored";

lib3dsc::Scene read_scene(const std::string &path)
{
    lib3dsc::Scene scene;
    const lib3dsc::ReadResult r = lib3dsc::read_path(path, scene);
    if (!r)
        std::fprintf(stderr, "%s: %s\n", path.c_str(), r.message.c_str());
    return scene;
}

unsigned char byte_of(float v)
{
    return static_cast<unsigned char>(std::lround(std::fmin(1.0f, std::fmax(0.0f, v)) * 255.0f));
}

bool open_into(MeshIOInterface *io, MeshDocument &md, const std::string &path, const RichParameterList &par,
               int &mask)
{
    MeshModel *mm = md.addNewMesh(QString::fromStdString(path), "file", true);
    return io->open("3ds", QString::fromStdString(path), *mm, mask, par);
}

void check_merged_and_layers(MeshIOInterface *io, RichParameterList globals, const std::string &path)
{
    const lib3dsc::Scene scene = read_scene(path);
    CHECK(scene.meshes.size() == 4);
    size_t vertices = 0, faces = 0;
    for (const lib3dsc::Mesh &m : scene.meshes)
        vertices += m.vertex_count(), faces += m.face_count();

    MeshDocument merged;
    int mask = 0;
    CHECK(open_into(io, merged, path, globals, mask));
    CHECK(merged.size() == 1);
    CHECK(size_t(merged.meshList[0]->cm.vn) == vertices);
    CHECK(size_t(merged.meshList[0]->cm.fn) == faces);

    globals.setValue(layer_parameter, BoolValue(true));
    MeshDocument layered;
    CHECK(open_into(io, layered, path, globals, mask));
    CHECK(size_t(layered.size()) == scene.meshes.size());
    for (int i = 0; i < layered.size() && size_t(i) < scene.meshes.size(); ++i) {
        const MeshModel *mm = layered.meshList[i];
        const lib3dsc::Mesh &m = scene.meshes[size_t(i)];
        CHECK(mm->label().toStdString() == m.name);
        CHECK(size_t(mm->cm.vn) == m.vertex_count());
        CHECK(size_t(mm->cm.fn) == m.face_count());
        // added layers get their box and normals as MeshLab gives the first
        CHECK(i == 0 || (!mm->cm.bbox.IsNull() && mm->cm.vert[0].cN().Norm() > 0.99f));
        // room.3ds has no keyframer: drawn as stored, bit for bit
        CHECK(m.vertex_count() == 0 || (mm->cm.vert[0].cP()[0] == m.points[0] &&
                                        mm->cm.vert[0].cP()[2] == m.points[2]));
    }
    std::printf("%s: merged %zu/%zu; %d layers named after their objects\n", path.c_str(), vertices, faces,
                layered.size());
}

// Every face: colour = its material's diffuse, wedge UVs = the file's, texture
// number = its material's texture1 in cm.textures, material name kept.
void check_materials(MeshIOInterface *io, const RichParameterList &globals, const std::string &path)
{
    const lib3dsc::Scene scene = read_scene(path);
    MeshDocument md;
    int mask = 0;
    io->clearErrorString();
    io->setLog(&md.Log);
    CHECK(open_into(io, md, path, globals, mask));
    io->setLog(nullptr);
    QString log;
    for (const auto &entry : md.Log.logStringList())
        log += entry.second + "\n";
    std::string listed = "lib3dsc: materials: ";
    for (size_t i = 0; i < scene.materials.size(); ++i)
        listed += (i ? ", " : "") + scene.materials[i].name;
    CHECK(log.contains(QString::fromStdString(listed)));  // the names, in MeshLab's log
    CHECK(mask & vcg::tri::io::Mask::IOM_FACECOLOR);
    CHECK(mask & vcg::tri::io::Mask::IOM_WEDGTEXCOORD);
    CMeshO &cm = md.meshList[0]->cm;
    CHECK(vcg::tri::HasPerFaceColor(cm) && vcg::tri::HasPerWedgeTexCoord(cm));
    CHECK(vcg::tri::HasPerFaceAttribute(cm, "lib3dsc_material"));
    CHECK(vcg::tri::HasPerMeshAttribute(cm, "lib3dsc_material_names"));
    if (failures)
        return;
    auto material = vcg::tri::Allocator<CMeshO>::FindPerFaceAttribute<int>(cm, "lib3dsc_material");
    auto names = vcg::tri::Allocator<CMeshO>::FindPerMeshAttribute<std::vector<std::string>>(cm, "lib3dsc_material_names");
    CHECK(names().size() == scene.materials.size());
    for (size_t i = 0; i < names().size() && i < scene.materials.size(); ++i)
        CHECK(names()[i] == scene.materials[i].name);
    size_t f = 0, textured = 0;
    bool all_equal = true;
    for (const lib3dsc::Mesh &m : scene.meshes) {
        for (size_t j = 0; j < m.faces.size(); ++j, ++f) {
            const CFaceO &face = cm.face[f];
            const int mi = m.face_material[j];
            all_equal = all_equal && material[f] == mi;
            if (mi < 0)
                continue;
            const lib3dsc::Material &mat = scene.materials[size_t(mi)];
            all_equal = all_equal && face.cC()[0] == byte_of(mat.diffuse[0]) && face.cC()[1] == byte_of(mat.diffuse[1]) &&
                        face.cC()[2] == byte_of(mat.diffuse[2]);
            const lib3dsc::MapInfo *map = mat.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
            const int t = face.cWT(0).N();
            if (map) {
                ++textured;
                // the stored name, or the file beside it whose name differs only in case
                all_equal = all_equal && t >= 0 && size_t(t) < cm.textures.size() &&
                            QString::fromStdString(cm.textures[size_t(t)])
                                    .compare(QString::fromStdString(map->file_name), Qt::CaseInsensitive) == 0;
            }
            const uint16_t corner[3] = {m.faces[j].a, m.faces[j].b, m.faces[j].c};
            for (int k = 0; k < 3 && !m.uvs.empty(); ++k)
                all_equal = all_equal && face.cWT(k).U() == m.uvs[2 * corner[k]] && face.cWT(k).V() == m.uvs[2 * corner[k] + 1];
        }
    }
    CHECK(all_equal);
    CHECK(size_t(cm.fn) == f);
    CHECK(textured > 0);
    const QDir folder = QFileInfo(QString::fromStdString(path)).absoluteDir();
    for (const std::string &t : cm.textures)
        CHECK(QFileInfo::exists(folder.filePath(QString::fromStdString(t))));  // IMAGE1.JPG is image1.jpg
    CHECK(io->errorMsg().isEmpty());  // no warning: every texture found
    std::printf("%s: %zu faces, %zu textured, %zu textures, %zu material names as in the file\n", path.c_str(), f,
                textured, cm.textures.size(), names().size());
}

// Bounds and counts of every live vertex and face of every layer.
struct Drawn {
    size_t vertices = 0, faces = 0;
    double box[6] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
};

Drawn drawn_of(const MeshDocument &md)
{
    Drawn d;
    for (const MeshModel *mm : md.meshList) {
        d.vertices += size_t(mm->cm.vn);
        d.faces += size_t(mm->cm.fn);
        for (const CVertexO &v : mm->cm.vert) {
            if (v.IsD())
                continue;
            for (int k = 0; k < 3; ++k) {
                d.box[k] = std::min(d.box[k], double(v.cP()[k]));
                d.box[k + 3] = std::max(d.box[k + 3], double(v.cP()[k]));
            }
        }
    }
    return d;
}

// Every data file with a keyframer, opened as MeshLab opens it (one mesh, the
// default placement): the drawn counts and bounds of lib3ds 1.3's evaluation
// (data/expected.jsonl), where lib3ds does not differ by design.
void check_placement(MeshIOInterface *io, const RichParameterList &globals, const std::string &data)
{
    int files = 0, bounded = 0;
    for (const t3::Expected &e : t3::read_expected(data)) {
        if (e.num("kf_nodes") == 0 || e.raw("drawn_vertices").empty())
            continue;
        const std::string path = data + "/" + e.file();
        MeshDocument md;
        int mask = 0;
        if (!open_into(io, md, path, globals, mask)) {
            std::fprintf(stderr, "%s: did not open\n", path.c_str());
            ++failures;
            continue;
        }
        ++files;
        const Drawn d = drawn_of(md);
        if (d.vertices != size_t(e.num("drawn_vertices")) || d.faces != size_t(e.num("drawn_faces"))) {
            std::fprintf(stderr, "%s: %zu vertices, %zu faces drawn; lib3ds draws %ld, %ld\n", path.c_str(),
                         d.vertices, d.faces, e.num("drawn_vertices"), e.num("drawn_faces"));
            ++failures;
        }
        const std::vector<double> want = e.list("drawn_bbox");
        if (want.size() != 6 || d.vertices == 0 || t3::lib3ds_holds_last_key(read_scene(path).keyframer))
            continue;
        ++bounded;
        const double diag = std::sqrt((want[3] - want[0]) * (want[3] - want[0]) +
                                      (want[4] - want[1]) * (want[4] - want[1]) +
                                      (want[5] - want[2]) * (want[5] - want[2]));
        for (int k = 0; k < 6; ++k)
            if (std::fabs(d.box[k] - want[size_t(k)]) > 1e-5 * std::max(diag, 1e-6)) {
                std::fprintf(stderr, "%s: drawn bounds[%d] %.9g, lib3ds %.9g\n", path.c_str(), k, d.box[k],
                             want[size_t(k)]);
                ++failures;
            }
    }
    std::printf("placed by the keyframer: %d files with lib3ds's drawn counts, bounds of %d within 1e-5\n",
                files, bounded);
    CHECK(files >= 30 && bounded >= 25);
}

// CITY.3DS: 36 meshes drawn by 57 nodes.  One layer per drawing, the copies
// named after their instance; vertices as stored on request.
void check_instances(MeshIOInterface *io, RichParameterList globals, const std::string &path)
{
    const lib3dsc::Scene scene = read_scene(path);
    const lib3dsc::Placement at = lib3dsc::Placer(scene).place();
    size_t stored_vertices = 0;
    for (const lib3dsc::Mesh &m : scene.meshes)
        stored_vertices += m.vertex_count();
    CHECK(scene.meshes.size() == 36 && at.drawn.size() == 57);
    globals.setValue(layer_parameter, BoolValue(true));
    MeshDocument layered;
    int mask = 0;
    CHECK(open_into(io, layered, path, globals, mask));
    CHECK(layered.size() == 57);
    globals.setValue(layer_parameter, BoolValue(false));
    globals.setValue(stored_parameter, BoolValue(true));
    MeshDocument stored;
    CHECK(open_into(io, stored, path, globals, mask));
    CHECK(stored.size() == 1 && size_t(stored.meshList[0]->cm.vn) == stored_vertices);
    std::printf("%s: 57 layers for 57 drawings of 36 meshes; %zu vertices as stored\n", path.c_str(),
                stored_vertices);
}

// Mirrored drawings keep their faces facing out: in every data file, each
// mesh drawn once (its layer, with one layer per object) by a transform with
// a negative determinant has every face's normal along the stored face's
// normal through the transform's inverse transpose.
void check_winding(MeshIOInterface *io, RichParameterList globals, const std::string &data)
{
    int meshes = 0, faces = 0;
    globals.setValue(layer_parameter, BoolValue(true));
    for (const t3::Expected &e : t3::read_expected(data)) {
        const std::string path = data + "/" + e.file();
        if (e.num("kf_nodes") == 0)
            continue;
        const lib3dsc::Scene scene = read_scene(path);
        const lib3dsc::Placement at = lib3dsc::Placer(scene).place();
        std::vector<int> draws(scene.meshes.size(), 0);
        for (const lib3dsc::DrawnInstance &d : at.drawn)
            draws[d.mesh] += d.hidden ? 0 : 1;
        MeshDocument md;
        int mask = 0;
        bool opened = false;
        for (const lib3dsc::DrawnInstance &d : at.drawn) {
            if (d.hidden || !d.mirrors || draws[d.mesh] != 1 || d.mesh != d.node_mesh)
                continue;
            if (!opened && !(opened = open_into(io, md, path, globals, mask)))
                break;
            const lib3dsc::Mesh &m = scene.meshes[d.mesh];
            const CMeshO &cm = md.meshList[int(d.mesh)]->cm;
            const lib3dsc::Mat4 inv = lib3dsc::mat4_inverse(d.transform);
            CHECK(size_t(cm.fn) == m.face_count());
            ++meshes;
            for (size_t f = 0; f < m.faces.size() && f < cm.face.size(); ++f) {
                const lib3dsc::Face &sf = m.faces[f];
                const float *a = &m.points[3 * size_t(sf.a)], *b = &m.points[3 * size_t(sf.b)],
                            *c = &m.points[3 * size_t(sf.c)];
                const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
                const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
                const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                     e1[0] * e2[1] - e1[1] * e2[0]};
                double want[3];
                for (int r = 0; r < 3; ++r)
                    want[r] = inv[0 * 4 + size_t(r)] * n[0] + inv[1 * 4 + size_t(r)] * n[1] +
                              inv[2 * 4 + size_t(r)] * n[2];
                const Point3m got = vcg::TriangleNormal(cm.face[f]);
                const double dot = want[0] * got[0] + want[1] * got[1] + want[2] * got[2];
                const double size = std::sqrt(want[0] * want[0] + want[1] * want[1] + want[2] * want[2]) *
                                    double(got.Norm());
                if (size > 1e-12) {
                    ++faces;
                    if (dot <= 0.99 * size) {
                        std::fprintf(stderr, "%s: mesh %s face %zu faces inwards after mirroring\n",
                                     path.c_str(), m.name.c_str(), f);
                        ++failures;
                    }
                }
            }
        }
    }
    std::printf("mirrored drawings: %d meshes, %d faces facing out\n", meshes, faces);
    CHECK(meshes >= 1 && faces >= 10);
}

void check_failure(MeshIOInterface *io, RichParameterList globals, const std::string &path)
{
    lib3dsc::Scene scene;
    const lib3dsc::ReadResult r = lib3dsc::read_path(path, scene);
    CHECK(!r);
    globals.setValue(layer_parameter, BoolValue(true));
    MeshDocument md;
    int mask = 0;
    io->clearErrorString();
    CHECK(!open_into(io, md, path, globals, mask));
    CHECK(md.size() == 1);  // no layer left behind
    CHECK(io->errorMsg().contains(QString::fromStdString(r.message)));
    std::printf("%s: fails with \"%s\"\n", path.c_str(), r.message.c_str());
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: test_ml_plugin PLUGIN DATA_DIR\n");
        return 2;
    }
    QCoreApplication app(argc, argv);
    QPluginLoader loader(argv[1]);
    bool iid_ok = false;
    MeshIOInterface *io = ml_test::load_plugin(loader, iid_ok);
    CHECK(iid_ok);
    if (!io)
        return 1;
    RichParameterList globals;
    io->initGlobalParameterSet(nullptr, globals);
    CHECK(globals.hasParameter(layer_parameter) && !globals.getBool(layer_parameter));  // merged by default
    CHECK(globals.hasParameter(stored_parameter) && !globals.getBool(stored_parameter));  // placed by default
    int capability = 0, defaults = 0;
    QString format = "3DS";
    io->GetExportMaskCapability(format, capability, defaults);
    CHECK(capability & vcg::tri::io::Mask::IOM_FACECOLOR);
    CHECK(capability & vcg::tri::io::Mask::IOM_WEDGTEXCOORD);

    const std::string data = argv[2];
    check_merged_and_layers(io, globals, data + "/irrlicht/media/room.3ds");
    check_materials(io, globals, data + "/assimp/models/3DS/test1.3ds");
    check_failure(io, globals, data + "/invalid/assimp-history/pyramob@a8a1ca98.3DS");
    check_placement(io, globals, data);
    check_instances(io, globals, data + "/secondreality/VISU/C/CITY.3DS");
    check_winding(io, globals, data);
    if (failures) {
        std::fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    return 0;
}
