// SPDX-License-Identifier: BSD-3-Clause
// 3dsc-gltf: a 3DS file as glTF 2.0 (.gltf + .bin, or .glb), and glTF 2.0 as
// a 3DS file (IN .gltf/.glb, OUT .3ds).  `3dsc convert` runs it for both.
// Exit status, both directions: 0 written, 1 a bad or unreadable input (3DS
// or glTF), 2 usage or an output that cannot be written.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lib3dsc/gltf.hpp"
#include "lib3dsc/gltf_import.hpp"
#include "lib3dsc/scene.hpp"
#include "lib3dsc/write.hpp"

namespace {

const char usage_text[] =
    "usage: 3dsc-gltf IN OUT.gltf|OUT.glb [--frame F] [--strict] [--texture-path DIR]...\n"
    "       3dsc-gltf IN.gltf|IN.glb OUT.3ds [--texture-dir DIR] [--animation N|NAME] [--fps F] [--verbose]\n"
    "  writes IN as glTF 2.0: the keyframer's node tree posed at frame F (default\n"
    "  the segment start) and its animation; .gltf writes OUT.bin beside it.\n"
    "  --strict           refuse a damaged IN (default: read what it holds, warn)\n"
    "  --texture-path DIR look for textures there too, after IN's folder\n"
    "  From glTF to 3DS:\n"
    "  --texture-dir DIR  where the images are written (default: OUT's folder)\n"
    "  --animation N|NAME the animation that becomes the keyframer (default the first)\n"
    "  --fps F            keyframer frames per second of glTF time (default 30)\n"
    "  --verbose          print the table of renamed names\n"
    "exit status: 0 written, 1 a bad or unreadable input, 2 usage or an unwritable output\n";

int usage()
{
    std::fputs(usage_text, stderr);
    return 2;
}

bool parse_frame(const std::string &text, double &frame)
{
    char *end = nullptr;
    frame = std::strtod(text.c_str(), &end);
    return !text.empty() && end && *end == '\0' && std::isfinite(frame);
}

// --name VALUE or --name=VALUE at argv[i]: 1 taken (i moved to the value), 0 not this option, -1 no value.
int take(const std::string &name, int argc, char **argv, int &i, std::string &value)
{
    std::string a = argv[i];
    if (a == name) {
        if (i + 1 >= argc)
            return -1;
        value = argv[++i];
        return 1;
    }
    if (a.rfind(name + "=", 0) == 0) {
        value = a.substr(name.size() + 1);
        return 1;
    }
    return 0;
}

// IN then OUT; false (usage) for an unknown option or a third file.
bool take_file(const std::string &a, std::string &in, std::string &out)
{
    if (a.size() > 1 && a[0] == '-')
        return false;
    if (in.empty())
        in = a;
    else if (out.empty())
        out = a;
    else
        return false;
    return true;
}

bool ends_with_ci(const std::string &s, const char *tail)
{
    std::string t = tail;
    if (s.size() < t.size())
        return false;
    for (size_t i = 0; i < t.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - t.size() + i])) != t[i])
            return false;
    return true;
}

// IN.gltf|IN.glb OUT.3ds
int import_main(int argc, char **argv)
{
    lib3dsc::gltf::ImportOptions opt;
    std::string in, out;
    bool verbose = false, texture_dir_given = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i], value;
        int got;
        if (a == "--verbose") {
            verbose = true;
        } else if ((got = take("--texture-dir", argc, argv, i, value)) != 0) {
            if (got < 0 || value.empty()) {
                std::fputs("3dsc-gltf: --texture-dir needs a folder\n", stderr);
                return usage();
            }
            opt.texture_dir = value;
            texture_dir_given = true;
        } else if ((got = take("--animation", argc, argv, i, value)) != 0) {
            if (got < 0) {
                std::fputs("3dsc-gltf: --animation needs an index or a name\n", stderr);
                return usage();
            }
            opt.animation = value;
        } else if ((got = take("--fps", argc, argv, i, value)) != 0) {
            double f = 0;
            if (got < 0 || !parse_frame(value, f) || !(f > 0)) {
                std::fputs("3dsc-gltf: --fps needs a positive number\n", stderr);
                return usage();
            }
            opt.fps = f;
        } else if (!take_file(a, in, out)) {
            return usage();
        }
    }
    if (in.empty() || out.empty())
        return usage();
    if (!ends_with_ci(out, ".3ds")) {
        std::fprintf(stderr, "3dsc-gltf: %s: from glTF the output must end in .3ds\n", out.c_str());
        return usage();
    }
    if (!texture_dir_given) {
        opt.texture_dir = std::filesystem::path(out).parent_path().string();
        if (opt.texture_dir.empty())
            opt.texture_dir = ".";
    }
    lib3dsc::Scene scene;
    lib3dsc::gltf::ImportResult r = lib3dsc::gltf::import_gltf(in, scene, opt);
    if (!r) {
        std::fprintf(stderr, "3dsc-gltf: %s: %s\n", in.c_str(), r.message.c_str());
        return 1;
    }
    for (const std::string &w : r.warnings)
        std::fprintf(stderr, "3dsc-gltf: %s: warning: %s\n", in.c_str(), w.c_str());
    if (verbose) {
        std::fprintf(stdout, "%zu renamed\n", r.renames.size());
        for (const auto &n : r.renames)
            std::fprintf(stdout, "  '%s' -> '%s'\n", n.first.c_str(), n.second.c_str());
    }
    lib3dsc::WriteResult w = lib3dsc::write_path(out, scene);
    if (!w) {
        std::fprintf(stderr, "3dsc-gltf: %s: %s\n", out.c_str(), w.message.c_str());
        return 2;
    }
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    // glTF in, 3DS out: the import.  Which direction is decided by the two
    // file arguments' extensions.
    {
        std::string files[2];
        int n = 0;
        for (int i = 1; i < argc && n < 2; ++i) {
            std::string a = argv[i];
            if (a == "--texture-dir" || a == "--animation" || a == "--fps" || a == "--frame" || a == "--texture-path") {
                ++i;
                continue;
            }
            if (a.empty() || a[0] != '-')
                files[n++] = a;
        }
        if (n == 2 && (ends_with_ci(files[0], ".gltf") || ends_with_ci(files[0], ".glb")) &&
            lib3dsc::gltf::output_kind(files[1]) == 0)
            return import_main(argc, argv);
    }
    lib3dsc::gltf::ExportOptions opt;
    lib3dsc::ReadOptions read;
    std::string in, out;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i], value;
        int got;
        if (a == "-h" || a == "--help") {
            std::fputs(usage_text, stdout);
            return 0;
        } else if (a == "--strict") {
            read.strict = true;
        } else if ((got = take("--frame", argc, argv, i, value)) != 0) {
            double f = 0;
            if (got < 0 || !parse_frame(value, f)) {
                std::fputs("3dsc-gltf: --frame needs a number\n", stderr);
                return usage();
            }
            opt.frame = f;
        } else if ((got = take("--texture-path", argc, argv, i, value)) != 0) {
            if (got < 0 || value.empty()) {
                std::fputs("3dsc-gltf: --texture-path needs a folder\n", stderr);
                return usage();
            }
            opt.texture_path.push_back(value);
        } else if (!take_file(a, in, out)) {
            return usage();
        }
    }
    if (in.empty() || out.empty())
        return usage();
    if (lib3dsc::gltf::output_kind(out) == 0) {
        std::fprintf(stderr, "3dsc-gltf: %s: the output must end in .gltf or .glb\n", out.c_str());
        return usage();
    }
    lib3dsc::Scene scene;
    lib3dsc::ReadResult r = lib3dsc::read_path(in, scene, read);
    if (!r) {
        std::fprintf(stderr, "3dsc-gltf: %s: %s\n", in.c_str(), r.message.c_str());
        return 1;
    }
    for (const std::string &w : scene.warnings)
        std::fprintf(stderr, "3dsc-gltf: %s: warning: %s\n", in.c_str(), w.c_str());
    if (scene.warning_count > scene.warnings.size())
        std::fprintf(stderr, "3dsc-gltf: %s: warning: %zu more warnings\n", in.c_str(),
                     scene.warning_count - scene.warnings.size());
    lib3dsc::gltf::Export e = lib3dsc::gltf::export_scene(scene, in, out, opt);
    for (const std::string &w : e.warnings)
        std::fprintf(stderr, "3dsc-gltf: %s: warning: %s\n", in.c_str(), w.c_str());
    std::string error;
    if (!lib3dsc::gltf::write_output(e, out, &error)) {
        std::fprintf(stderr, "3dsc-gltf: %s\n", error.c_str());
        return 2;
    }
    return 0;
}
