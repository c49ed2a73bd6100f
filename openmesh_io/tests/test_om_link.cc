// SPDX-License-Identifier: BSD-3-Clause
// A program that uses OpenMesh's API only: linking lib3dsc::openmesh is all
// it does for .3ds.  Linked against the static module with
// link_register.cc, its prepare step calls the register function instead
// (link_nothing.cc: no call, no reference).  One object serves both.
//   test_om_link FILE.3ds VERTICES FACES
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstdio>
#include <cstdlib>

extern "C" int lib3dsc_om_test_prepare(void);

int main(int argc, char** argv)
{
    if (argc != 4)
        return 2;
    if (!lib3dsc_om_test_prepare()) {
        std::fprintf(stderr, "register_io failed\n");
        return 1;
    }
    OpenMesh::TriMesh_ArrayKernelT<> mesh;
    if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
        std::fprintf(stderr, "read_mesh failed: the module is not registered\n");
        return 1;
    }
    const unsigned long v = std::strtoul(argv[2], nullptr, 10), f = std::strtoul(argv[3], nullptr, 10);
    std::printf("%zu vertices, %zu faces\n", mesh.n_vertices(), mesh.n_faces());
    return mesh.n_vertices() == v && mesh.n_faces() == f ? 0 : 1;
}
