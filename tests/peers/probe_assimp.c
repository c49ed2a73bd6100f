/* SPDX-License-Identifier: BSD-3-Clause */
/* probe_assimp: what assimp makes of a file, as JSON (no post-processing).
 * assimp splits 3DS meshes by material and unshares vertices (three per
 * face), so its meshes are named after the object with a suffix. */
#include <stdio.h>

#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/scene.h>

int main(int argc, char **argv)
{
    const struct aiScene *s;
    unsigned i;
    if (argc != 2) {
        fputs("usage: probe_assimp FILE\n", stderr);
        return 2;
    }
    if (!(s = aiImportFile(argv[1], 0))) {
        fprintf(stderr, "probe_assimp: %s: %s\n", argv[1], aiGetErrorString());
        return 1;
    }
    printf("{\"meshes\": [");
    for (i = 0; i < s->mNumMeshes; i++) {
        const struct aiMesh *m = s->mMeshes[i];
        printf("%s{\"name\": \"%s\", \"vertices\": %u, \"faces\": %u, \"uvs\": %d, \"normals\": %d, \"material\": %u}",
               i ? ", " : "", m->mName.data, m->mNumVertices, m->mNumFaces, m->mTextureCoords[0] != NULL,
               m->mNormals != NULL, m->mMaterialIndex);
    }
    printf("], \"materials\": [");
    for (i = 0; i < s->mNumMaterials; i++) {
        struct aiString name, tex;
        struct aiColor4D diffuse = { 0, 0, 0, 0 };
        name.length = 0, name.data[0] = 0, tex.length = 0, tex.data[0] = 0;
        aiGetMaterialString(s->mMaterials[i], AI_MATKEY_NAME, &name);
        aiGetMaterialColor(s->mMaterials[i], AI_MATKEY_COLOR_DIFFUSE, &diffuse);
        aiGetMaterialString(s->mMaterials[i], AI_MATKEY_TEXTURE(aiTextureType_DIFFUSE, 0), &tex);
        printf("%s{\"name\": \"%s\", \"diffuse\": [%.9g, %.9g, %.9g], \"texture\": \"%s\"}", i ? ", " : "",
               name.data, diffuse.r, diffuse.g, diffuse.b, tex.data);
    }
    printf("], \"cameras\": [");
    for (i = 0; i < s->mNumCameras; i++)
        printf("%s{\"name\": \"%s\"}", i ? ", " : "", s->mCameras[i]->mName.data);
    printf("], \"lights\": [");
    for (i = 0; i < s->mNumLights; i++)
        printf("%s{\"name\": \"%s\", \"type\": %d, \"color\": [%.9g, %.9g, %.9g]}", i ? ", " : "",
               s->mLights[i]->mName.data, (int)s->mLights[i]->mType, s->mLights[i]->mColorDiffuse.r,
               s->mLights[i]->mColorDiffuse.g, s->mLights[i]->mColorDiffuse.b);
    printf("], \"channels\": [");
    if (s->mNumAnimations) {
        const struct aiAnimation *a = s->mAnimations[0];
        for (i = 0; i < a->mNumChannels; i++)
            printf("%s{\"node\": \"%s\", \"pos_keys\": %u, \"rot_keys\": %u, \"scl_keys\": %u}", i ? ", " : "",
                   a->mChannels[i]->mNodeName.data, a->mChannels[i]->mNumPositionKeys,
                   a->mChannels[i]->mNumRotationKeys, a->mChannels[i]->mNumScalingKeys);
    }
    printf("]}\n");
    aiReleaseImport(s);
    return 0;
}
