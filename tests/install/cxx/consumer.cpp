// SPDX-License-Identifier: BSD-3-Clause
// Reads a file with an installed lib3dsc::cxx and prints its totals.
#include <lib3dsc/scene.hpp>

#include <cstdio>
#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    lib3dsc::Scene scene;
    const lib3dsc::ReadResult r = lib3dsc::read_path(argv[1], scene);
    if (!r) {
        std::cerr << r.message << "\n";
        return 1;
    }
    size_t vertices = 0, faces = 0;
    for (const lib3dsc::Mesh &m : scene.meshes) {
        vertices += m.vertex_count();
        faces += m.face_count();
    }
    std::printf("meshes %zu vertices %zu faces %zu materials %zu\n", scene.meshes.size(), vertices, faces,
                scene.materials.size());
    return 0;
}
