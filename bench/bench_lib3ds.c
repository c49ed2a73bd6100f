/* SPDX-License-Identifier: BSD-3-Clause */
/* bench_lib3ds: load a file with lib3ds 1.3 and report what 3dsc info
 * reports: counts and the bounding box over every stored vertex. */
#include <stdio.h>

#include <lib3ds/file.h>
#include <lib3ds/material.h>
#include <lib3ds/mesh.h>
#include <lib3ds/node.h>

static unsigned long count_nodes(const Lib3dsNode *n)
{
    unsigned long c = 0;
    for (; n; n = n->next)
        c += 1 + count_nodes(n->childs);
    return c;
}

int main(int argc, char **argv)
{
    Lib3dsFile *f;
    const Lib3dsMesh *m;
    const Lib3dsMaterial *mat;
    unsigned long meshes = 0, vertices = 0, faces = 0, texcoords = 0, materials = 0;
    float lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    int any = 0;
    if (argc != 2) {
        fputs("usage: bench_lib3ds FILE\n", stderr);
        return 2;
    }
    f = lib3ds_file_load(argv[1]);
    if (!f) {
        fprintf(stderr, "bench_lib3ds: %s: lib3ds_file_load failed\n", argv[1]);
        return 1;
    }
    for (m = f->meshes; m; m = m->next) {
        Lib3dsDword i;
        meshes++;
        vertices += m->points;
        faces += m->faces;
        texcoords += m->texels;
        for (i = 0; i < m->points; i++) {
            const float *v = m->pointL[i].pos;
            int k;
            for (k = 0; k < 3; k++) {
                if (!any || v[k] < lo[k]) lo[k] = v[k];
                if (!any || v[k] > hi[k]) hi[k] = v[k];
            }
            any = 1;
        }
    }
    for (mat = f->materials; mat; mat = mat->next)
        materials++;
    printf("{\"meshes\": %lu, \"vertices\": %lu, \"faces\": %lu, \"texcoords\": %lu, "
           "\"materials\": %lu, \"kf_nodes\": %lu, \"frames\": [%ld, %ld], \"bbox\": ",
           meshes, vertices, faces, texcoords, materials, count_nodes(f->nodes),
           (long)f->segment_from, (long)f->segment_to);
    if (any)
        printf("[%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]}\n", lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    else
        printf("null}\n");
    lib3ds_file_free(f);
    return 0;
}
