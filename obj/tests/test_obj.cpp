// SPDX-License-Identifier: BSD-3-Clause
// The OBJ importer's tests, on OBJ/MTL files this test writes: each import is
// written as .3ds, read back with the scene layer and compared with what the
// OBJ text says (positions, UV seams, smoothing, materials, maps, names);
// the peers (lib3ds 1.3, assimp) count the triangles; the tools' exit codes.
//
//   test_obj import WORK
//   test_obj peers WORK PROBE_LIB3DS PROBE_ASSIMP
//   test_obj cli WORK 3DSC_OBJ 3DSC [--gltf]
//   test_obj vtk WORK 3DSC
//   test_obj blender WORK BLENDER blender_obj.py
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "lib3dsc/obj_import.hpp"
#include "lib3dsc/scene.hpp"
#include "lib3dsc/write.hpp"
#include "peer_probe.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using lib3dsc::obj::ImportOptions;
using lib3dsc::obj::ImportResult;

namespace {

std::string work;

void write_text(const std::string &path, const std::string &text)
{
    std::ofstream(path, std::ios::binary) << text;
}

std::string read_text(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A fresh-made folder under the work folder.
std::string folder(const std::string &name)
{
    const std::string dir = work + "/" + name;
    fs::create_directories(dir);
    return dir;
}

// Imports, writes and reads back: the scene as a .3ds reader sees it.
lib3dsc::Scene round_trip(const std::string &obj, const std::string &name, ImportResult &r,
                          ImportOptions opt = {})
{
    lib3dsc::Scene imported, back;
    r = lib3dsc::obj::import_obj(obj, imported, opt);
    if (!t3::check(r.ok, name + ": imports: " + r.message))
        return back;
    const std::string out = work + "/" + name + ".3ds";
    const lib3dsc::WriteResult w = lib3dsc::write_path(out, imported);
    if (!t3::check(w.ok, name + ": written: " + w.message))
        return back;
    t3::check(lib3dsc::read_path(out, back).ok, name + ": reads back");
    return back;
}

const lib3dsc::Mesh *mesh_named(const lib3dsc::Scene &s, const std::string &name)
{
    for (const lib3dsc::Mesh &m : s.meshes)
        if (m.name == name)
            return &m;
    return nullptr;
}

bool has_warning(const ImportResult &r, const std::string &part)
{
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [&](const std::string &w) { return w.find(part) != std::string::npos; });
}

// Two objects, groups, two materials, a UV seam, Y up.
void test_geometry()
{
    const std::string dir = folder("geometry");
    write_text(dir + "/g.obj",
               "# two squares sharing an edge, then a triangle\n"
               "mtllib g.mtl\n"
               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 5 6 7\n"
               "vt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\nvt 1 0\nvt 1 1\nvt 0.25 0.75\n"
               "o Plate\n"
               "usemtl Blue\n"
               "f 1/1 2/2 3/3 4/4\n"
               "usemtl Green\n"
               "f 2/5 5/2 6/3 3/6\n"   // vertices 2 and 3 again, with other UVs: a seam
               "o Tri\n"
               "f 7/7 5/2 6/3\n");
    write_text(dir + "/g.mtl", "newmtl Blue\nKd 0 0 1\nnewmtl Green\nKd 0 1 0\n");
    ImportResult r;
    lib3dsc::Scene s = round_trip(dir + "/g.obj", "geometry", r);
    if (!t3::check_eq(s.meshes.size(), 2u, "geometry: meshes"))
        return;
    const lib3dsc::Mesh *plate = mesh_named(s, "Plate"), *tri = mesh_named(s, "Tri");
    if (!t3::check(plate && tri, "geometry: Plate and Tri"))
        return;
    // (position, uv) pairs: square 1 uses 4, square 2 adds 2 and 3 with new UVs and 5, 6.
    t3::check_eq(plate->vertex_count(), 8u, "geometry: Plate's vertices (a seam splits 2 of them)");
    t3::check_eq(plate->face_count(), 4u, "geometry: Plate's triangles");
    t3::check_eq(tri->vertex_count(), 3u, "geometry: Tri's vertices");
    t3::check_eq(tri->uvs.size(), 6u, "geometry: Tri's UVs");
    // Y up -> Z up: (5, 6, 7) is (5, -7, 6).
    bool found = false;
    for (size_t v = 0; v < tri->vertex_count(); ++v)
        if (tri->points[3 * v] == 5 && tri->points[3 * v + 1] == -7 && tri->points[3 * v + 2] == 6)
            found = tri->uvs[2 * v] == 0.25f && tri->uvs[2 * v + 1] == 0.75f;
    t3::check(found, "geometry: (5, 6, 7) is (5, -7, 6) in Z up, with its UV (0.25, 0.75)");
    // Every (position, uv) pair of the OBJ is one vertex of Plate.
    std::set<std::vector<float>> want = {{0, 0, 0, 0, 0},   {1, 0, 0, 0.5, 0}, {1, 0, 1, 0.5, 1}, {0, 0, 1, 0, 1},
                                         {1, 0, 0, 1, 0},   {2, 0, 0, 0.5, 0}, {2, 0, 1, 0.5, 1}, {1, 0, 1, 1, 1}};
    std::set<std::vector<float>> got;
    for (size_t v = 0; v < plate->vertex_count(); ++v)
        got.insert({plate->points[3 * v], plate->points[3 * v + 1], plate->points[3 * v + 2], plate->uvs[2 * v],
                    plate->uvs[2 * v + 1]});
    t3::check(got == want, "geometry: Plate's vertices are the OBJ's (position, uv) pairs, Z up");
    // usemtl per face: the first square's two triangles Blue, the second's Green, Tri's Green.
    const int blue = s.find_material("Blue"), green = s.find_material("Green");
    t3::check(blue >= 0 && green >= 0, "geometry: both materials written");
    t3::check(plate->face_material == std::vector<int32_t>({blue, blue, green, green}), "geometry: Plate's face materials");
    t3::check(tri->face_material == std::vector<int32_t>({green}), "geometry: usemtl carries over to the next object");
    // No `s`: faceted (mask 0).
    t3::check(plate->smoothing == std::vector<uint32_t>(4, 0), "geometry: no s statement is faceted");

    // --up z keeps the coordinates.
    ImportOptions z;
    z.up = ImportOptions::Up::z;
    lib3dsc::Scene sz = round_trip(dir + "/g.obj", "geometry-z", r, z);
    const lib3dsc::Mesh *tz = mesh_named(sz, "Tri");
    found = false;
    for (size_t v = 0; tz && v < tz->vertex_count(); ++v)
        found = found || (tz->points[3 * v] == 5 && tz->points[3 * v + 1] == 6 && tz->points[3 * v + 2] == 7);
    t3::check(found, "geometry: up z keeps (5, 6, 7)");
}

// A 6 x 4 grid of quads whose `s` groups are laid out in a pattern, the same
// id used again far away (a group need not be connected), ids past 32, and
// `s off`: every pair of triangles that share an edge is smooth across it in
// the .3ds (masks share a bit) exactly when the OBJ puts them in one group.
void test_smoothing()
{
    const std::string dir = folder("smoothing");
    const int nx = 6, ny = 4;
    const unsigned groups[ny][nx] = {{1, 1, 2, 2, 0, 40},
                                     {1, 1, 2, 0, 0, 40},
                                     {7, 7, 1000, 1000, 3, 3},
                                     {7, 2, 2, 1000, 3, 1}};
    std::ostringstream obj;
    for (int y = 0; y <= ny; ++y)
        for (int x = 0; x <= nx; ++x)
            obj << "v " << x << " " << y << " 0\n";
    std::vector<unsigned> per_triangle;
    for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
            const int a = y * (nx + 1) + x + 1;
            obj << "s " << (groups[y][x] ? std::to_string(groups[y][x]) : std::string("off")) << "\n";
            obj << "f " << a << " " << a + 1 << " " << a + nx + 2 << " " << a + nx + 1 << "\n";
            per_triangle.push_back(groups[y][x]);
            per_triangle.push_back(groups[y][x]);
        }
    write_text(dir + "/s.obj", obj.str());
    ImportResult r;
    lib3dsc::Scene s = round_trip(dir + "/s.obj", "smoothing", r);
    if (!t3::check_eq(s.meshes.size(), 1u, "smoothing: one mesh"))
        return;
    const lib3dsc::Mesh &m = s.meshes[0];
    t3::check_eq(m.name, std::string("s"), "smoothing: faces outside any o or g take the file's stem");
    if (!t3::check_eq(m.face_count(), per_triangle.size(), "smoothing: triangles"))
        return;
    // Edges by their end positions (as a reader that welds would see them).
    std::map<std::vector<float>, std::vector<size_t>> by_edge;
    for (size_t f = 0; f < m.face_count(); ++f) {
        const uint16_t c[3] = {m.faces[f].a, m.faces[f].b, m.faces[f].c};
        for (int k = 0; k < 3; ++k) {
            std::vector<float> p = {m.points[3 * c[k]], m.points[3 * c[k] + 1], m.points[3 * c[k] + 2]};
            std::vector<float> q = {m.points[3 * c[(k + 1) % 3]], m.points[3 * c[(k + 1) % 3] + 1],
                                    m.points[3 * c[(k + 1) % 3] + 2]};
            if (q < p)
                std::swap(p, q);
            p.insert(p.end(), q.begin(), q.end());
            by_edge[p].push_back(f);
        }
    }
    size_t shared = 0, smooth = 0, mismatched = 0;
    for (const auto &e : by_edge) {
        if (e.second.size() != 2)
            continue;
        const size_t f = e.second[0], g = e.second[1];
        const bool obj_smooth = per_triangle[f] != 0 && per_triangle[f] == per_triangle[g];
        const bool ds_smooth = (m.smoothing[f] & m.smoothing[g]) != 0;
        ++shared;
        smooth += obj_smooth;
        mismatched += obj_smooth != ds_smooth;
    }
    t3::check_eq(shared, size_t(3 * nx * ny - nx - ny), "smoothing: shared edges");   // 2 per quad inside + diagonals
    t3::check(smooth > 10 && smooth < shared, "smoothing: both smooth and hard edges tested");
    t3::check_eq(mismatched, 0u, "smoothing: edges whose smooth/hard differs from the s groups");
    for (size_t f = 0; f < m.face_count(); ++f) {
        const uint32_t mask = m.smoothing[f];
        if (per_triangle[f] == 0)
            t3::check_eq(mask, 0u, "smoothing: s off is mask 0");
        else
            t3::check(mask != 0 && (mask & (mask - 1)) == 0, "smoothing: one bit per group");
    }
    t3::check(!has_warning(r, "32 bits"), "smoothing: no warning for a colourable layout");

    // 40 groups around one vertex: 32 bits cannot keep them apart; warned.
    std::ostringstream fan;
    fan << "v 0 0 0\n";
    for (int k = 0; k < 40; ++k)
        fan << "v " << std::cos(k * 0.157) << " " << std::sin(k * 0.157) << " 0\n";
    for (int k = 0; k < 40; ++k)
        fan << "s " << k + 1 << "\nf 1 " << k + 2 << " " << (k + 1) % 40 + 2 << "\n";
    write_text(dir + "/fan.obj", fan.str());
    lib3dsc::Scene f = round_trip(dir + "/fan.obj", "fan", r);
    t3::check(has_warning(r, "more than 32 bits"), "smoothing: 40 groups at one vertex are warned about");
    if (t3::check_eq(f.meshes.size(), 1u, "fan: one mesh")) {
        std::set<uint32_t> masks(f.meshes[0].smoothing.begin(), f.meshes[0].smoothing.end());
        t3::check_eq(masks.size(), 32u, "fan: every one of the 32 bits used");
    }
}

// Kd Ka Ks Ns d Tr and the three maps with -s / -o; textures copied under
// unique 8.3 names; a missing texture warned, its material kept.
void test_materials()
{
    const std::string dir = work + "/materials", out = work + "/materials-tex";
    fs::create_directories(dir + "/textures");
    fs::remove_all(out);
    fs::create_directories(out);
    write_text(dir + "/textures/Long Texture Name.png", "first image");
    write_text(dir + "/longtexture name.png", "second image");
    write_text(dir + "/LONGTEXT.png", "third image");
    write_text(dir + "/bumpy.tga", "bump");
    write_text(dir + "/m.mtl",
               "newmtl Painted\n"
               "Ka 0.1 0.2 0.3\nKd 0.8 0.6 0.4\nKs 0.5 0.5 0.5\nNs 250\nd 0.75\nillum 2\n"
               "map_Kd -s 2 3 1 -o 0.5 0.25 0 textures/Long Texture Name.png\n"
               "map_bump bumpy.tga\n"
               "map_d -o 0.125 0 0 longtexture name.png\n"
               "newmtl SecondMaterialLongName\n"
               "Kd 1 1 1\nTr 0.25\nNs 2000\n"
               "map_Kd LONGTEXT.png\n"
               "newmtl SecondMaterialLongNameToo\n"
               "Kd 0 0 0\nmap_Kd textures/Long Texture Name.png\nbump missing.png\n");
    std::ostringstream obj;
    obj << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n";
    for (const char *m : {"Painted", "SecondMaterialLongName", "SecondMaterialLongNameToo"})
        obj << "usemtl " << m << "\nf 1/1 2/2 3/3\n";
    write_text(dir + "/m.obj", obj.str());
    ImportOptions opt;
    opt.texture_dir = out;
    ImportResult r;
    lib3dsc::Scene s = round_trip(dir + "/m.obj", "materials", r, opt);
    if (!t3::check_eq(s.materials.size(), 3u, "materials: three"))
        return;
    const lib3dsc::Material &p = s.materials[0], &q = s.materials[1], &t = s.materials[2];
    t3::check_eq(p.name, std::string("Painted"), "materials: first name");
    t3::check_eq(q.name, std::string("SecondMaterialLo"), "materials: a name cut to 16 bytes");
    t3::check_eq(t.name, std::string("SecondMaterial~2"), "materials: the cut name made unique");
    t3::check(std::count(r.renames.begin(), r.renames.end(),
                         std::make_pair(std::string("SecondMaterialLongNameToo"), std::string("SecondMaterial~2"))) == 1,
              "materials: the rename reported");
    const float want_ka[3] = {0.1f, 0.2f, 0.3f}, want_kd[3] = {0.8f, 0.6f, 0.4f};
    for (int c = 0; c < 3; ++c) {
        t3::check_near(p.ambient[c], want_ka[c], 1e-6, "materials: Ka");
        t3::check_near(p.diffuse[c], want_kd[c], 1e-6, "materials: Kd");
        t3::check_near(p.specular[c], 0.5, 1e-6, "materials: Ks");
    }
    t3::check_near(p.shininess, 0.25, 1e-6, "materials: Ns 250 is shininess 0.25");
    t3::check_near(p.shininess_strength, 1, 1e-6, "materials: Ks non-black: strength 1");
    t3::check_near(p.transparency, 0.25, 1e-6, "materials: d 0.75 is transparency 0.25");
    t3::check_near(q.transparency, 0.25, 1e-6, "materials: Tr 0.25 is transparency 0.25");
    t3::check_near(q.shininess, 1, 1e-6, "materials: Ns past 1000 is shininess 1");
    t3::check_near(q.shininess_strength, 0, 1e-6, "materials: no Ks: strength 0");
    const lib3dsc::MapInfo *tex = p.find_map(LIB3DSC_CHUNK_MAT_TEXMAP), *bump = p.find_map(LIB3DSC_CHUNK_MAT_BUMPMAP),
                           *opac = p.find_map(LIB3DSC_CHUNK_MAT_OPACMAP);
    if (t3::check(tex && bump && opac, "materials: texture, bump and opacity maps")) {
        t3::check_eq(tex->file_name, std::string("LONG_TEX.PNG"), "materials: map_Kd's 8.3 name");
        t3::check(tex->u_scale == 2 && tex->v_scale == 3 && tex->u_offset == 0.5f && tex->v_offset == 0.25f,
                  "materials: -s 2 3 and -o 0.5 0.25 as U/V scale and offset");
        t3::check_eq(bump->file_name, std::string("BUMPY.TGA"), "materials: map_bump's name");
        t3::check_eq(opac->file_name, std::string("LONGTEXT.PNG"), "materials: map_d's name");
        t3::check(opac->u_offset == 0.125f && opac->u_scale == 1, "materials: map_d's -o");
    }
    const lib3dsc::MapInfo *qt = q.find_map(LIB3DSC_CHUNK_MAT_TEXMAP), *tt = t.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
    if (t3::check(qt && tt, "materials: the other two textured")) {
        t3::check_eq(qt->file_name, std::string("LONGTE~2.PNG"), "materials: another LONGTEXT.PNG, made unique");
        t3::check_eq(tt->file_name, std::string("LONG_TEX.PNG"), "materials: the same file, the same name");
    }
    t3::check(t.find_map(LIB3DSC_CHUNK_MAT_BUMPMAP) == nullptr, "materials: a missing bump file: no map");
    t3::check(has_warning(r, "missing.png"), "materials: the missing texture warned about");
    t3::check_eq(read_text(out + "/LONG_TEX.PNG"), std::string("first image"), "materials: copied file 1");
    t3::check_eq(read_text(out + "/LONGTEXT.PNG"), std::string("second image"), "materials: copied file 2");
    t3::check_eq(read_text(out + "/LONGTE~2.PNG"), std::string("third image"), "materials: copied file 3");
    t3::check_eq(read_text(out + "/BUMPY.TGA"), std::string("bump"), "materials: copied bump");
    size_t files = 0;
    for (const auto &e : fs::directory_iterator(out))
        files += e.is_regular_file();
    t3::check_eq(files, 4u, "materials: four files copied (one used twice)");
    if (t3::check_eq(s.meshes.size(), 1u, "materials: one mesh"))
        t3::check(s.meshes[0].face_material == std::vector<int32_t>({0, 1, 2}), "materials: face materials");

    // No MTL: warned, faces without material.
    write_text(dir + "/nomtl.obj", "mtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Painted\nf 1 2 3\n");
    lib3dsc::Scene n = round_trip(dir + "/nomtl.obj", "nomtl", r);
    t3::check(!r.warnings.empty(), "materials: a missing MTL is a warning");
    t3::check(n.materials.empty() && n.meshes.size() == 1 && n.meshes[0].face_material == std::vector<int32_t>({-1}),
              "materials: without the MTL, faces have no material");
}

// Object names: 10 bytes, unique, repeated groups joined, renames reported.
void test_names()
{
    const std::string dir = folder("names");
    write_text(dir + "/n.obj",
               "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
               "g wall\nf 1 2 3\n"
               "g VeryLongObjectName_A\nf 1 2 3\n"
               "g wall\nf 1 3 2\n"
               "g VeryLongObjectName_B\nf 1 2 3\n"
               "o WALL\nf 1 2 3\n");
    ImportResult r;
    lib3dsc::Scene s = round_trip(dir + "/n.obj", "names", r);
    std::vector<std::string> names;
    for (const lib3dsc::Mesh &m : s.meshes)
        names.push_back(m.name);
    t3::check(names == std::vector<std::string>({"wall", "VeryLongOb", "VeryLong~2", "WALL~2"}),
              "names: meshes by name, cut to 10 bytes, unique without case");
    if (t3::check(!s.meshes.empty(), "names: meshes"))
        t3::check_eq(s.meshes[0].face_count(), 2u, "names: a group named twice is one mesh");
    t3::check(r.renames == std::vector<std::pair<std::string, std::string>>(
                               {{"VeryLongObjectName_A", "VeryLongOb"}, {"VeryLongObjectName_B", "VeryLong~2"},
                                {"WALL", "WALL~2"}}),
              "names: the renames reported");
}

// Past 65535 vertices: wide corners, written as parts, every triangle kept.
void test_large()
{
    const std::string dir = folder("large");
    const int n = 260;   // 261 x 261 = 68121 vertices, 135200 triangles
    std::string obj = "o BigGridObject\n";
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x)
            obj += "v " + std::to_string(x) + " 0 " + std::to_string(y) + "\n";
    obj += "s 1\n";
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const int a = y * (n + 1) + x + 1;
            obj += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 2) + " " +
                   std::to_string(a + n + 1) + "\n";
        }
    write_text(dir + "/big.obj", obj);
    lib3dsc::Scene imported;
    const ImportResult r = lib3dsc::obj::import_obj(dir + "/big.obj", imported);
    if (!t3::check(r.ok && imported.meshes.size() == 1, "large: imports"))
        return;
    const lib3dsc::Mesh &m = imported.meshes[0];
    t3::check_eq(m.vertex_count(), size_t((n + 1) * (n + 1)), "large: vertices");
    t3::check_eq(m.wide_corners.size(), size_t(3 * 2 * n * n), "large: wide corners");
    t3::check_eq(m.name, std::string("BigGridO"), "large: the name leaves room for the part suffix");
    lib3dsc::Scene back;
    ImportResult again;
    back = round_trip(dir + "/big.obj", "large", again);
    size_t faces = 0;
    float top = 0;
    for (const lib3dsc::Mesh &p : back.meshes) {
        faces += p.face_count();
        for (size_t v = 0; v < p.vertex_count(); ++v)
            top = std::max(top, p.points[3 * v + 2]);
        t3::check(p.vertex_count() <= 65535, "large: each part within 16 bits");
    }
    t3::check(back.meshes.size() >= 2, "large: written as parts");
    t3::check_eq(faces, size_t(2 * n * n), "large: every triangle written");
    t3::check_eq(top, float(0), "large: y = 0 up is z = 0");
}

void test_errors()
{
    lib3dsc::Scene s;
    ImportResult r = lib3dsc::obj::import_obj(work + "/absent.obj", s);
    t3::check(!r.ok && r.message.find("absent.obj") != std::string::npos, "errors: a missing OBJ: " + r.message);
    write_text(work + "/bad-index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
    r = lib3dsc::obj::import_obj(work + "/bad-index.obj", s);
    t3::check(!r.ok && r.message.find("vertex 9 of 2") != std::string::npos, "errors: a face past the vertices: " + r.message);
    t3::check(s.meshes.empty(), "errors: the scene left empty");
    write_text(work + "/infinite.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
    r = lib3dsc::obj::import_obj(work + "/infinite.obj", s);
    t3::check(!r.ok && r.message.find("vertex 2 or its texture coordinate is not a finite number") != std::string::npos,
              "errors: an infinite coordinate: " + r.message);
    write_text(work + "/empty.obj", "# nothing\nv 0 0 0\nl 1 1\n");
    r = lib3dsc::obj::import_obj(work + "/empty.obj", s);
    t3::check(!r.ok && r.message.find("no faces") != std::string::npos, "errors: no faces: " + r.message);
}

// The triangles lib3ds and assimp read from an import's .3ds.
void test_peers(const std::string &lib3ds, const std::string &assimp)
{
    const std::string dir = folder("peers");
    std::ostringstream obj;
    obj << "mtllib p.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 2 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    obj << "o Box\nusemtl Red\ns 1\nf 1/1 2/2 3/3 4/4\nusemtl Grey\nf 4/1 3/2 5/3\n";
    obj << "o Pentagon\ns off\nf 1 2 3 5 4\n";   // triangulated into 3
    write_text(dir + "/p.obj", obj.str());
    write_text(dir + "/p.mtl", "newmtl Red\nKd 1 0 0\nmap_Kd red brick.png\nnewmtl Grey\nKd 0.5 0.5 0.5\n");
    write_text(dir + "/red brick.png", "image");
    ImportOptions opt;
    opt.texture_dir = work;
    ImportResult r;
    lib3dsc::Scene s = round_trip(dir + "/p.obj", "peers", r, opt);
    const std::string file = work + "/peers.3ds";
    const std::string a = t3::run_probe(lib3ds, file), b = t3::run_probe(assimp, file);
    t3::check_eq(t3::count_items(a, "meshes"), 2L, "peers: lib3ds meshes");
    t3::check_eq(t3::sum_items(a, "meshes", "faces"), 6L, "peers: lib3ds triangles");
    t3::check_eq(t3::sum_items(b, "meshes", "faces"), 6L, "peers: assimp triangles");
    for (const char *m : {"Red", "Grey"}) {
        const std::vector<double> x = t3::diffuse_of(a, m), y = t3::diffuse_of(b, m);
        const double want = std::string(m) == "Red" ? 1.0 : 0.5;
        t3::check(x.size() == 3 && y.size() == 3 && std::fabs(x[0] - want) < 1e-3 && std::fabs(y[0] - want) < 1e-3,
                  std::string("peers: ") + m + "'s diffuse in lib3ds and assimp");
    }
    t3::check_eq(t3::texture_of(a, "Red"), std::string("RED_BRIC.PNG"), "peers: lib3ds's texture name");
    t3::check_eq(t3::texture_of(b, "Red"), std::string("RED_BRIC.PNG"), "peers: assimp's texture name");
}

// The command's exit status; its standard error into err_file, or dropped.
int exit_code(const std::string &command, const std::string &err_file = "/dev/null")
{
    const int status = std::system((command + " >/dev/null 2>'" + err_file + "'").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// 3dsc-obj's exit codes and `3dsc convert`'s routing for OUT .3ds (with_gltf:
// 3dsc-gltf is built beside 3dsc).
void test_cli(const std::string &tool, const std::string &dsc, bool with_gltf)
{
    const std::string dir = work + "/cli";
    fs::remove_all(dir);
    fs::create_directories(dir + "/out");
    write_text(dir + "/c.obj", "mtllib c.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                               "usemtl T\nf 1/1 2/2 3/3\n");
    write_text(dir + "/c.mtl", "newmtl T\nKd 1 1 1\nmap_Kd photo_of_brick.png\n");
    write_text(dir + "/photo_of_brick.png", "image");
    write_text(dir + "/c.txt", "not a model");
    const std::string q = "'", obj = q + dir + "/c.obj" + q;
    t3::check_eq(exit_code(q + tool + q + " " + obj + " '" + dir + "/out/c.3ds'"), 0, "cli: 3dsc-obj writes");
    lib3dsc::Scene s;
    t3::check(lib3dsc::read_path(dir + "/out/c.3ds", s).ok && s.meshes.size() == 1 && s.meshes[0].face_count() == 1,
              "cli: the written file reads, one triangle");
    t3::check_eq(read_text(dir + "/out/PHOTO_OF.PNG"), std::string("image"), "cli: texture copied beside OUT by default");
    fs::create_directories(dir + "/tex");
    t3::check_eq(exit_code(q + tool + q + " --texture-dir '" + dir + "/tex' " + obj + " '" + dir + "/out/d.3ds'"), 0,
                 "cli: --texture-dir");
    t3::check(fs::exists(dir + "/tex/PHOTO_OF.PNG"), "cli: texture copied into --texture-dir");
    t3::check_eq(exit_code(q + tool + q + " --up z --verbose " + obj + " '" + dir + "/out/e.3ds'"), 0, "cli: --up z");
    t3::check_eq(exit_code(q + tool + q + " '" + dir + "/absent.obj' '" + dir + "/out/f.3ds'"), 1, "cli: missing IN is 1");
    t3::check_eq(exit_code(q + tool + q + " " + obj + " '" + dir + "/no/such/dir/c.3ds'"), 2, "cli: unwritable OUT is 2");
    t3::check_eq(exit_code(q + tool + q + " " + obj), 2, "cli: no OUT is usage, 2");
    t3::check_eq(exit_code(q + tool + q + " --up x " + obj + " '" + dir + "/out/g.3ds'"), 2, "cli: --up x is usage, 2");
    t3::check_eq(exit_code(q + tool + q + " --bogus " + obj + " '" + dir + "/out/g.3ds'"), 2, "cli: unknown option, 2");
    t3::check(!fs::exists(dir + "/out/g.3ds"), "cli: nothing written on a usage error");
    // 3dsc convert: IN's extension picks the importer for OUT .3ds.
    t3::check_eq(exit_code(q + dsc + q + " convert " + obj + " '" + dir + "/out/h.3DS'"), 0, "cli: 3dsc convert x.obj y.3ds");
    lib3dsc::Scene h;
    t3::check(lib3dsc::read_path(dir + "/out/h.3DS", h).ok && h.meshes.size() == 1, "cli: 3dsc convert wrote the .3ds");
    t3::check_eq(exit_code(q + dsc + q + " convert '" + dir + "/absent.OBJ' '" + dir + "/out/i.3ds'"), 1,
                 "cli: 3dsc convert of a missing .obj is 1");
    t3::check_eq(exit_code(q + dsc + q + " convert '" + dir + "/c.txt' '" + dir + "/out/j.3ds'"), 2,
                 "cli: 3dsc convert of an unknown input for .3ds is 2");
    t3::check(!fs::exists(dir + "/out/j.3ds"), "cli: nothing written for an unknown input");
    const std::string message = dir + "/message.txt";
    exit_code(q + dsc + q + " convert '" + dir + "/c.txt' '" + dir + "/out/j.3ds'", message);
    const std::string text = read_text(message);
    t3::check(text.find(".obj") != std::string::npos && text.find(".glb") != std::string::npos,
              "cli: the message names the supported inputs: " + text);
    if (with_gltf) {
        // The glTF tool answers for a .glb IN (whatever it then says of a missing file).
        const int code = exit_code(q + dsc + q + " convert '" + dir + "/absent.GLB' '" + dir + "/out/k.3ds'", message);
        t3::check(code != 0 && read_text(message).find("3dsc-gltf") != std::string::npos,
                  "cli: 3dsc convert x.glb y.3ds runs 3dsc-gltf: " + read_text(message));
    }
}

// `3dsc convert x.3ds y.obj` and `y.foo` still run VTK's 3dsc-convert (whose
// exit codes vtk:convert:errors tests).
void test_vtk(const std::string &dsc)
{
    const std::string dir = work + "/vtk";
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_text(dir + "/t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n");
    lib3dsc::Scene s;
    const ImportResult r = lib3dsc::obj::import_obj(dir + "/t.obj", s);
    if (!t3::check(r.ok && lib3dsc::write_path(dir + "/t.3ds", s).ok, "vtk: a .3ds to convert"))
        return;
    const std::string q = "'", in = q + dir + "/t.3ds" + q;
    t3::check_eq(exit_code(q + dsc + q + " convert " + in + " '" + dir + "/t.obj.out.obj'"), 0, "vtk: .3ds to .obj");
    std::istringstream text(read_text(dir + "/t.obj.out.obj"));
    long faces = 0;
    for (std::string line; std::getline(text, line);)
        faces += line.rfind("f ", 0) == 0;
    t3::check_eq(faces, 2L, "vtk: the OBJ VTK wrote has the two faces");
    const std::string message = dir + "/message.txt";
    t3::check_eq(exit_code(q + dsc + q + " convert " + in + " '" + dir + "/t.foo'", message), 2,
                 "vtk: an unknown OUT is usage, 2");
    t3::check(read_text(message).find("unknown output extension") != std::string::npos,
              "vtk: the message is 3dsc-convert's");
}

// Where p (x y z) is within tol of a vertex of m, or npos.
size_t vertex_near(const lib3dsc::Mesh &m, const double *p, double tol, size_t from = 0)
{
    for (size_t v = from; v < m.vertex_count(); ++v)
        if (std::fabs(m.points[3 * v] - p[0]) <= tol && std::fabs(m.points[3 * v + 1] - p[1]) <= tol &&
            std::fabs(m.points[3 * v + 2] - p[2]) <= tol)
            return v;
    return std::string::npos;
}

// The faces of m with a corner within tol of a and one within tol of b.
std::vector<size_t> faces_on_edge(const lib3dsc::Mesh &m, const double *a, const double *b, double tol)
{
    std::vector<bool> at_a(m.vertex_count()), at_b(m.vertex_count());
    for (size_t v = vertex_near(m, a, tol); v != std::string::npos; v = vertex_near(m, a, tol, v + 1))
        at_a[v] = true;
    for (size_t v = vertex_near(m, b, tol); v != std::string::npos; v = vertex_near(m, b, tol, v + 1))
        at_b[v] = true;
    std::vector<size_t> faces;
    for (size_t f = 0; f < m.face_count(); ++f) {
        const uint16_t c[3] = {m.faces[f].a, m.faces[f].b, m.faces[f].c};
        bool has_a = false, has_b = false;
        for (uint16_t v : c)
            has_a = has_a || at_a[v], has_b = has_b || at_b[v];
        if (has_a && has_b)
            faces.push_back(f);
    }
    return faces;
}

// Blender's own OBJ export of a scene it built (blender_obj.py), imported and
// compared with what Blender says of the scene: triangles, world bounds in Z
// up, smooth and sharp edges, materials and the texture.
void test_blender(const std::string &blender, const std::string &script)
{
    const std::string dir = work + "/blender";
    fs::remove_all(dir);
    const std::string log = work + "/blender.log";
    const int code = exit_code("'" + blender + "' -b --factory-startup --python-exit-code 1 --python '" + script +
                                   "' -- '" + dir + "'",
                               log);
    if (!t3::check_eq(code, 0, "blender: the scene exported (" + read_text(log) + ")"))
        return;
    ImportOptions opt;
    opt.texture_dir = work + "/blender-tex";
    fs::remove_all(opt.texture_dir);
    fs::create_directories(opt.texture_dir);
    ImportResult r;
    lib3dsc::Scene s = round_trip(dir + "/scene.obj", "blender", r, opt);
    std::map<std::string, std::string> renamed(r.renames.begin(), r.renames.end());
    std::istringstream expect(read_text(dir + "/expect.txt"));
    size_t objects = 0, edges = 0, smooth = 0, materials = 0;
    for (std::string line; std::getline(expect, line);) {
        std::istringstream in(line);
        std::string kind, name;
        in >> kind >> name;
        const std::string stored = renamed.count(name) ? renamed[name] : name;
        const lib3dsc::Mesh *m = mesh_named(s, stored);
        if (kind == "object") {
            size_t triangles = 0;
            double box[6];
            in >> triangles;
            for (double &x : box)
                in >> x;
            if (!t3::check(m != nullptr, "blender: mesh " + stored + " for " + name))
                continue;
            ++objects;
            t3::check_eq(m->face_count(), triangles, "blender: " + name + "'s triangles");
            double got[6] = {1e30, 1e30, 1e30, -1e30, -1e30, -1e30};
            for (size_t v = 0; v < m->vertex_count(); ++v)
                for (int k = 0; k < 3; ++k) {
                    got[k] = std::min(got[k], double(m->points[3 * v + k]));
                    got[k + 3] = std::max(got[k + 3], double(m->points[3 * v + k]));
                }
            for (int k = 0; k < 6; ++k)   // both files have 6 decimals
                t3::check_near(got[k], box[k], 2e-5, "blender: " + name + "'s world bounds in Z up");
        } else if (kind == "edge" && m) {
            double a[3], b[3];
            int blender_smooth = 0;
            in >> a[0] >> a[1] >> a[2] >> b[0] >> b[1] >> b[2] >> blender_smooth;
            const std::vector<size_t> faces = faces_on_edge(*m, a, b, 1e-5);
            if (!t3::check_eq(faces.size(), 2u, "blender: " + name + ": faces on an edge"))
                continue;
            ++edges;
            smooth += blender_smooth;
            t3::check_eq(int((m->smoothing[faces[0]] & m->smoothing[faces[1]]) != 0), blender_smooth,
                         "blender: " + name + ": smooth across the edge as in Blender");
        } else if (kind == "material") {
            const int i = s.find_material(name);
            if (!t3::check(i >= 0, "blender: material " + name))
                continue;
            ++materials;
            std::string r0, g0, b0, texture;
            in >> r0 >> g0 >> b0 >> texture;
            const lib3dsc::Material &mat = s.materials[size_t(i)];
            if (r0 != "-") {
                const double rgb[3] = {std::stod(r0), std::stod(g0), std::stod(b0)};
                for (int c = 0; c < 3; ++c)
                    t3::check_near(mat.diffuse[c], rgb[c], 1e-6, "blender: " + name + "'s diffuse");
            }
            const lib3dsc::MapInfo *map = mat.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
            if (texture == "-") {
                t3::check(map == nullptr, "blender: " + name + " untextured");
            } else if (t3::check(map != nullptr, "blender: " + name + " textured")) {
                t3::check_eq(map->file_name, std::string("CHECKER_.PNG"), "blender: the texture's 8.3 name");
                t3::check_eq(read_text(opt.texture_dir + "/CHECKER_.PNG"), read_text(dir + "/" + texture),
                             "blender: the texture copied");
            }
        }
    }
    t3::check_eq(objects, 2u, "blender: objects compared");
    t3::check_eq(materials, 3u, "blender: materials compared");
    t3::check(edges > 100 && smooth > 50 && smooth < edges, "blender: smooth and hard edges compared");
    t3::check_eq(s.meshes.size(), 2u, "blender: meshes");
}

}  // namespace

int main(int argc, char **argv)
{
    const std::string mode = argc > 2 ? argv[1] : "";
    if (argc > 2) {
        work = argv[2];
        fs::create_directories(work);
    }
    if (mode == "import" && argc == 3) {
        test_geometry();
        test_smoothing();
        test_materials();
        test_names();
        test_large();
        test_errors();
    } else if (mode == "peers" && argc == 5) {
        test_peers(argv[3], argv[4]);
    } else if (mode == "cli" && (argc == 5 || (argc == 6 && std::string(argv[5]) == "--gltf"))) {
        test_cli(argv[3], argv[4], argc == 6);
    } else if (mode == "blender" && argc == 5) {
        test_blender(argv[3], argv[4]);
    } else if (mode == "vtk" && argc == 4) {
        test_vtk(argv[3]);
    } else {
        std::fprintf(stderr, "usage: test_obj import|peers|cli|vtk|blender WORK [TOOLS...]\n");
        return 2;
    }
    return tk_finish(("test_obj " + mode).c_str());
}
