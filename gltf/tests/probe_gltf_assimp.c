/* SPDX-License-Identifier: BSD-3-Clause */
/* probe_gltf_assimp FILE: what assimp makes of a glTF file, as JSON: the faces
 * drawn (each node's meshes' faces, over nodes whose world matrix is not
 * singular: a hidden node is scaled to 0), the bounds of their vertices
 * through the world matrices, material names and diffuse texture paths.
 * assimp's structure validation runs: it refuses, among others, two nodes of
 * one name. */
#include <math.h>
#include <stdio.h>

#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

static unsigned long long faces;
static double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };

static void multiply(const struct aiMatrix4x4 *a, const struct aiMatrix4x4 *b, struct aiMatrix4x4 *out)
{
    const float *x = &a->a1, *y = &b->a1;
    float *o = &out->a1;
    int r, c, k;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++) {
            float s = 0;
            for (k = 0; k < 4; k++)
                s += x[r * 4 + k] * y[k * 4 + c];
            o[r * 4 + c] = s;
        }
}

static double det3(const struct aiMatrix4x4 *m)
{
    return m->a1 * (m->b2 * m->c3 - m->b3 * m->c2) - m->a2 * (m->b1 * m->c3 - m->b3 * m->c1) +
           m->a3 * (m->b1 * m->c2 - m->b2 * m->c1);
}

/* s as a JSON string: quotes, backslashes and control bytes escaped. */
static void print_string(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

/* Depth-first; node trees of 3DS scenes are shallow (the keyframer's depth). */
static void walk(const struct aiScene *s, const struct aiNode *n, const struct aiMatrix4x4 *parent)
{
    struct aiMatrix4x4 world;
    unsigned i, v;
    multiply(parent, &n->mTransformation, &world);
    if (fabs(det3(&world)) > 0) {
        for (i = 0; i < n->mNumMeshes; i++) {
            const struct aiMesh *m = s->mMeshes[n->mMeshes[i]];
            faces += m->mNumFaces;
            for (v = 0; v < m->mNumVertices; v++) {
                const struct aiVector3D *p = &m->mVertices[v];
                double q[3];
                int k;
                q[0] = world.a1 * p->x + world.a2 * p->y + world.a3 * p->z + world.a4;
                q[1] = world.b1 * p->x + world.b2 * p->y + world.b3 * p->z + world.b4;
                q[2] = world.c1 * p->x + world.c2 * p->y + world.c3 * p->z + world.c4;
                for (k = 0; k < 3; k++) {
                    if (q[k] < lo[k])
                        lo[k] = q[k];
                    if (q[k] > hi[k])
                        hi[k] = q[k];
                }
            }
        }
    }
    for (i = 0; i < n->mNumChildren; i++)
        walk(s, n->mChildren[i], &world);
}

int main(int argc, char **argv)
{
    const struct aiScene *s;
    struct aiMatrix4x4 identity = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    unsigned i, textures = 0;
    if (argc != 2) {
        fputs("usage: probe_gltf_assimp FILE\n", stderr);
        return 2;
    }
    if (!(s = aiImportFile(argv[1], aiProcess_ValidateDataStructure))) {
        fprintf(stderr, "probe_gltf_assimp: %s: %s\n", argv[1], aiGetErrorString());
        return 1;
    }
    walk(s, s->mRootNode, &identity);
    printf("{\"drawn_faces\": %llu, \"bounds\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g], \"materials\": [", faces, lo[0],
           lo[1], lo[2], hi[0], hi[1], hi[2]);
    for (i = 0; i < s->mNumMaterials; i++) {
        struct aiString name;
        name.length = 0, name.data[0] = 0;
        aiGetMaterialString(s->mMaterials[i], AI_MATKEY_NAME, &name);
        fputs(i ? ", " : "", stdout);
        print_string(name.data);
    }
    printf("], \"textures\": [");
    for (i = 0; i < s->mNumMaterials; i++) {
        struct aiString tex;
        tex.length = 0, tex.data[0] = 0;
        if (aiGetMaterialString(s->mMaterials[i], AI_MATKEY_TEXTURE(aiTextureType_DIFFUSE, 0), &tex) == aiReturn_SUCCESS) {
            fputs(textures++ ? ", " : "", stdout);
            print_string(tex.data);
        }
    }
    printf("]}\n");
    aiReleaseImport(s);
    return 0;
}
