// SPDX-License-Identifier: BSD-3-Clause
// openmesh_decimate: simplify a .3ds model with OpenMesh's quadric decimater.
//
//   openmesh_decimate IN.3ds OUT.3ds TARGET_FACES
//
// All of the .3ds handling is OpenMesh's own read_mesh and write_mesh: the
// program links lib3dsc::openmesh and the module registers itself.  Texture
// coordinates and face colours (the materials' diffuse colours) are kept
// where the file has them; normals come from the smoothing groups on the
// way in and become smoothing groups again on the way out.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <cstdio>
#include <cstdlib>
#include <string>

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
using OpenMesh::IO::Options;

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: openmesh_decimate IN.3ds OUT.3ds TARGET_FACES\n");
        return 2;
    }
    char* end = nullptr;
    const unsigned long target = std::strtoul(argv[3], &end, 10);
    if (*argv[3] == '\0' || *end != '\0' || target == 0) {
        std::fprintf(stderr, "openmesh_decimate: TARGET_FACES must be a positive number, not '%s'\n", argv[3]);
        return 2;
    }

    Mesh mesh;
    mesh.request_vertex_texcoords2D();
    mesh.request_face_colors();
    mesh.request_vertex_normals();
    mesh.request_face_normals();
    Options opt = Options(Options::VertexTexCoord) + Options::FaceColor + Options::VertexNormal;
    if (!OpenMesh::IO::read_mesh(mesh, argv[1], opt)) {
        std::fprintf(stderr, "openmesh_decimate: cannot read %s\n", argv[1]);  // the reason is on omerr()
        return 1;
    }
    const size_t faces_before = mesh.n_faces(), vertices_before = mesh.n_vertices();

    OpenMesh::Decimater::DecimaterT<Mesh> decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<Mesh>::Handle quadric;
    decimater.add(quadric);
    if (!decimater.initialize()) {
        std::fprintf(stderr, "openmesh_decimate: the decimater cannot start\n");
        return 1;
    }
    decimater.decimate_to_faces(0, target);
    mesh.garbage_collection();  // collapsed elements go, so indices are dense again
    mesh.update_normals();

    // Write back what was read, and the normals as smoothing groups.
    Options out = Options::VertexNormal;
    if (opt.vertex_has_texcoord())
        out += Options::VertexTexCoord;
    if (opt.face_has_color())
        out += Options::FaceColor;
    if (!OpenMesh::IO::write_mesh(mesh, argv[2], out)) {
        std::fprintf(stderr, "openmesh_decimate: cannot write %s\n", argv[2]);
        return 1;
    }
    std::printf("%s: %zu vertices, %zu faces -> %s: %zu vertices, %zu faces\n", argv[1], vertices_before,
                faces_before, argv[2], mesh.n_vertices(), mesh.n_faces());
    return 0;
}
