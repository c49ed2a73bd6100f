// SPDX-License-Identifier: BSD-3-Clause
// 3dsc-gltf: a 3DS file as glTF 2.0 (.gltf + .bin, or .glb).  `3dsc convert`
// runs it for those two extensions.  Exit status: 0 written, 2 any error
// (usage, unreadable or refused input, unwritable output).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lib3dsc/gltf.hpp"
#include "lib3dsc/scene.hpp"

namespace {

const char usage_text[] =
    "usage: 3dsc-gltf IN OUT.gltf|OUT.glb [--frame F] [--strict] [--texture-path DIR]...\n"
    "  writes IN as glTF 2.0: the keyframer's node tree posed at frame F (default\n"
    "  the segment start) and its animation; .gltf writes OUT.bin beside it.\n"
    "  --strict           refuse a damaged IN (default: read what it holds, warn)\n"
    "  --texture-path DIR look for textures there too, after IN's folder\n";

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

}  // namespace

int main(int argc, char **argv)
{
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
        } else if (a.size() > 1 && a[0] == '-') {
            return usage();
        } else if (in.empty()) {
            in = a;
        } else if (out.empty()) {
            out = a;
        } else {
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
        return 2;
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
