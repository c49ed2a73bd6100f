/* SPDX-License-Identifier: BSD-3-Clause */
/* bench_assimp_export: what `assimp export IN OUT.3ds` does, through assimp's
 * C API (Debian's libassimp-dev has no command-line tool): import IN with no
 * post-processing, export the scene with its "3ds" exporter.  The peer the
 * glTF import bench (bench/gltf_import.sh) times 3dsc-gltf against. */
#include <stdio.h>

#include <assimp/cexport.h>
#include <assimp/cimport.h>
#include <assimp/scene.h>

int main(int argc, char **argv)
{
    const struct aiScene *s;
    if (argc != 3) {
        fputs("usage: bench_assimp_export IN OUT.3ds\n", stderr);
        return 2;
    }
    s = aiImportFile(argv[1], 0);
    if (!s) {
        fprintf(stderr, "bench_assimp_export: %s: %s\n", argv[1], aiGetErrorString());
        return 1;
    }
    if (aiExportScene(s, "3ds", argv[2], 0) != aiReturn_SUCCESS) {
        fprintf(stderr, "bench_assimp_export: %s: %s\n", argv[2], aiGetErrorString());
        aiReleaseImport(s);
        return 1;
    }
    aiReleaseImport(s);
    return 0;
}
