// SPDX-License-Identifier: BSD-3-Clause
// 3dsc-obj: a Wavefront OBJ (with its MTL) as a .3ds.  `3dsc convert IN.obj
// OUT.3ds` runs it.  Exit status: 0 written, 1 an OBJ that cannot be read,
// 2 usage or an OUT that cannot be written.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lib3dsc/obj_import.hpp"
#include "lib3dsc/write.hpp"

namespace {

const char usage_text[] =
    "usage: 3dsc-obj IN.obj OUT.3ds [--texture-dir DIR] [--up y|z] [--verbose]\n"
    "  writes the OBJ (and its MTL) as a 3DS file: objects and groups as meshes,\n"
    "  materials and their texture maps, smoothing groups.\n"
    "  --texture-dir DIR  where texture files are copied with 8.3 names (default OUT's folder)\n"
    "  --up y|z           the OBJ's up axis (default y, turned to 3DS's Z up)\n"
    "  --verbose          list the meshes and every rename\n";

int usage()
{
    std::fputs(usage_text, stderr);
    return 2;
}

// The arguments with each --option=value split in two.
std::vector<std::string> split_arguments(int argc, char **argv)
{
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const size_t eq = a.find('=');
        if (a.rfind("--", 0) == 0 && eq != std::string::npos) {
            args.push_back(a.substr(0, eq));
            args.push_back(a.substr(eq + 1));
        } else {
            args.push_back(a);
        }
    }
    return args;
}

}  // namespace

int main(int argc, char **argv)
{
    lib3dsc::obj::ImportOptions opt;
    std::string in, out;
    bool verbose = false, texture_dir = false;
    const std::vector<std::string> args = split_arguments(argc, argv);
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        const bool has_value = i + 1 < args.size();
        if (a == "-h" || a == "--help") {
            std::fputs(usage_text, stdout);
            return 0;
        } else if (a == "--verbose") {
            verbose = true;
        } else if (a == "--texture-dir") {
            if (!has_value || args[i + 1].empty()) {
                std::fputs("3dsc-obj: --texture-dir needs a folder\n", stderr);
                return usage();
            }
            opt.texture_dir = args[++i];
            texture_dir = true;
        } else if (a == "--up") {
            const std::string axis = has_value ? args[++i] : std::string();
            if (axis != "y" && axis != "z") {
                std::fputs("3dsc-obj: --up is y or z\n", stderr);
                return usage();
            }
            opt.up = axis == "y" ? lib3dsc::obj::ImportOptions::Up::y : lib3dsc::obj::ImportOptions::Up::z;
        } else if (a.size() > 1 && a[0] == '-') {
            return usage();
        } else if (in.empty() || out.empty()) {
            (in.empty() ? in : out) = a;
        } else {
            return usage();
        }
    }
    if (in.empty() || out.empty())
        return usage();
    if (!texture_dir) {
        const std::filesystem::path dir = std::filesystem::path(out).parent_path();
        opt.texture_dir = dir.empty() ? "." : dir.string();
    }
    lib3dsc::Scene scene;
    const lib3dsc::obj::ImportResult r = lib3dsc::obj::import_obj(in, scene, opt);
    for (const std::string &w : r.warnings)
        std::fprintf(stderr, "3dsc-obj: %s: warning: %s\n", in.c_str(), w.c_str());
    if (!r) {
        std::fprintf(stderr, "3dsc-obj: %s: %s\n", in.c_str(), r.message.c_str());
        return 1;
    }
    if (verbose) {
        for (const lib3dsc::Mesh &m : scene.meshes)
            std::fprintf(stderr, "3dsc-obj: mesh '%s': %zu vertices, %zu faces\n", m.name.c_str(),
                         m.vertex_count(), m.face_count());
        for (const auto &n : r.renames)
            std::fprintf(stderr, "3dsc-obj: renamed '%s' -> '%s'\n", n.first.c_str(), n.second.c_str());
    }
    const lib3dsc::WriteResult w = lib3dsc::write_path(out, scene);
    if (!w) {
        std::fprintf(stderr, "3dsc-obj: cannot write %s: %s\n", out.c_str(), w.message.c_str());
        return 2;
    }
    return 0;
}
