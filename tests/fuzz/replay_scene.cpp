// SPDX-License-Identifier: BSD-3-Clause
// A plain main() around the scene round-trip target (fuzz_scene.cpp), for
// any compiler: every file given (a directory: every regular file in it,
// sorted) goes through its checks, which abort on a failure.
//
//   fuzz_scene_replay PATH...
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int main(int argc, char **argv)
{
    namespace fs = std::filesystem;
    if (argc < 2) {
        std::fprintf(stderr, "usage: fuzz_scene_replay PATH...\n");
        return 2;
    }
    unsigned long replayed = 0;
    for (int i = 1; i < argc; ++i) {
        std::vector<fs::path> files;
        std::error_code ec;
        if (fs::is_directory(argv[i], ec)) {
            for (const fs::directory_entry &e : fs::recursive_directory_iterator(argv[i]))
                if (e.is_regular_file())
                    files.push_back(e.path());
            std::sort(files.begin(), files.end());
        } else {
            files.push_back(argv[i]);
        }
        if (files.empty()) {
            std::fprintf(stderr, "fuzz_scene_replay: %s: no files\n", argv[i]);
            return 1;
        }
        for (const fs::path &f : files) {
            std::ifstream in(f, std::ios::binary);
            if (!in) {
                std::fprintf(stderr, "fuzz_scene_replay: cannot read %s\n", f.c_str());
                return 1;
            }
            const std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(b.data(), b.size());
            ++replayed;
        }
    }
    std::printf("fuzz_scene_replay: %lu inputs\n", replayed);
    return 0;
}
