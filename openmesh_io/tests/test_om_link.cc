// SPDX-License-Identifier: BSD-3-Clause
// A program that uses OpenMesh's API only: linking lib3dsc::openmesh is all
// it does for .3ds.  Built with LIB3DSC_OM_EXPLICIT against the static
// module, it calls the register function instead.
//   test_om_link FILE.3ds VERTICES FACES
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#ifdef LIB3DSC_OM_EXPLICIT
#include "lib3dsc/openmesh.hpp"
#endif

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
    if (argc != 4)
        return 2;
#ifdef LIB3DSC_OM_EXPLICIT
    if (!lib3dsc::openmesh::register_io()) {
        std::fprintf(stderr, "register_io failed\n");
        return 1;
    }
#endif
    OpenMesh::TriMesh_ArrayKernelT<> mesh;
    if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
        std::fprintf(stderr, "read_mesh failed: the module is not registered\n");
        return 1;
    }
    const unsigned long v = std::strtoul(argv[2], nullptr, 10), f = std::strtoul(argv[3], nullptr, 10);
    std::printf("%zu vertices, %zu faces\n", mesh.n_vertices(), mesh.n_faces());
    return mesh.n_vertices() == v && mesh.n_faces() == f ? 0 : 1;
}
