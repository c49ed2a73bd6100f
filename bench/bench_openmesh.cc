// SPDX-License-Identifier: BSD-3-Clause
// OpenMesh reading a file into a TriMesh with default options: .3ds through
// lib3dsc's module, .ply and .om through OpenMesh's own readers.
//   bench_openmesh FILE                    read, print the counts
//   bench_openmesh --convert IN OUT...     read IN, write each OUT (binary PLY, OM)
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstdio>
#include <cstring>

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

namespace {

bool read(Mesh& mesh, const char* path)
{
    if (OpenMesh::IO::read_mesh(mesh, path))
        return true;
    std::fprintf(stderr, "bench_openmesh: cannot read %s\n", path);
    return false;
}

}  // namespace

int main(int argc, char** argv)
{
    Mesh mesh;
    if (argc == 2) {
        if (!read(mesh, argv[1]))
            return 1;
        std::printf("{\"vertices\": %zu, \"faces\": %zu, \"edges\": %zu}\n", mesh.n_vertices(),
                    mesh.n_faces(), mesh.n_edges());
        return 0;
    }
    if (argc >= 4 && std::strcmp(argv[1], "--convert") == 0) {
        if (!read(mesh, argv[2]))
            return 1;
        for (int i = 3; i < argc; ++i)
            if (!OpenMesh::IO::write_mesh(mesh, argv[i], OpenMesh::IO::Options::Binary)) {
                std::fprintf(stderr, "bench_openmesh: cannot write %s\n", argv[i]);
                return 1;
            }
        return 0;
    }
    std::fprintf(stderr, "usage: bench_openmesh FILE | bench_openmesh --convert IN OUT...\n");
    return 2;
}
