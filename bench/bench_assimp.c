/* SPDX-License-Identifier: BSD-3-Clause */
/* bench_assimp: import a file with assimp's C API, no post-processing, and
 * walk the result: counts and the bounding box over every vertex.  assimp
 * stores three vertices per face (its 3DS loader unshares them) and splits
 * each mesh by material, so its counts are in its own terms. */
#include <stdio.h>

#include <assimp/cimport.h>
#include <assimp/scene.h>

static unsigned long count_nodes(const struct aiNode *n)
{
    unsigned long c = 1;
    unsigned i;
    for (i = 0; i < n->mNumChildren; i++)
        c += count_nodes(n->mChildren[i]);
    return c;
}

int main(int argc, char **argv)
{
    const struct aiScene *s;
    unsigned long vertices = 0, faces = 0, texcoords = 0;
    float lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
    int any = 0;
    unsigned i;
    if (argc != 2) {
        fputs("usage: bench_assimp FILE\n", stderr);
        return 2;
    }
    s = aiImportFile(argv[1], 0);
    if (!s) {
        fprintf(stderr, "bench_assimp: %s: %s\n", argv[1], aiGetErrorString());
        return 1;
    }
    for (i = 0; i < s->mNumMeshes; i++) {
        const struct aiMesh *m = s->mMeshes[i];
        unsigned j;
        vertices += m->mNumVertices;
        faces += m->mNumFaces;
        if (m->mTextureCoords[0])
            texcoords += m->mNumVertices;
        for (j = 0; j < m->mNumVertices; j++) {
            const float v[3] = { m->mVertices[j].x, m->mVertices[j].y, m->mVertices[j].z };
            int k;
            for (k = 0; k < 3; k++) {
                if (!any || v[k] < lo[k]) lo[k] = v[k];
                if (!any || v[k] > hi[k]) hi[k] = v[k];
            }
            any = 1;
        }
    }
    /* nodes below the root: one per keyframer node */
    printf("{\"meshes\": %u, \"vertices\": %lu, \"faces\": %lu, \"texcoords\": %lu, "
           "\"materials\": %u, \"kf_nodes\": %lu, \"animations\": %u, \"bbox\": ",
           s->mNumMeshes, vertices, faces, texcoords, s->mNumMaterials,
           s->mRootNode ? count_nodes(s->mRootNode) - 1 : 0ul, s->mNumAnimations);
    if (any)
        printf("[%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]}\n", lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    else
        printf("null}\n");
    aiReleaseImport(s);
    return 0;
}
