/* SPDX-License-Identifier: BSD-3-Clause */
/* probe_lib3ds: what lib3ds 1.3 makes of a file, as JSON, for the tests
 * that check our written files with a peer: meshes, materials, cameras,
 * lights and keyframer nodes with their key counts. */
#include <stdio.h>

#include <lib3ds/camera.h>
#include <lib3ds/file.h>
#include <lib3ds/light.h>
#include <lib3ds/material.h>
#include <lib3ds/mesh.h>
#include <lib3ds/node.h>

static unsigned count_keys_lin3(const Lib3dsLin3Key *k)
{
    unsigned n = 0;
    for (; k; k = k->next)
        n++;
    return n;
}

static unsigned count_keys_quat(const Lib3dsQuatKey *k)
{
    unsigned n = 0;
    for (; k; k = k->next)
        n++;
    return n;
}

static void print_nodes(const Lib3dsNode *n, int *first)
{
    for (; n; n = n->next) {
        unsigned pos = 0, rot = 0;
        if (n->type == LIB3DS_OBJECT_NODE) {
            pos = count_keys_lin3(n->data.object.pos_track.keyL);
            rot = count_keys_quat(n->data.object.rot_track.keyL);
        } else if (n->type == LIB3DS_CAMERA_NODE) {
            pos = count_keys_lin3(n->data.camera.pos_track.keyL);
        } else if (n->type == LIB3DS_TARGET_NODE) {
            pos = count_keys_lin3(n->data.target.pos_track.keyL);
        }
        printf("%s{\"name\": \"%s\", \"type\": %d, \"id\": %u, \"pos_keys\": %u, \"rot_keys\": %u}",
               *first ? "" : ", ", n->name, (int)n->type, n->node_id, pos, rot);
        *first = 0;
        print_nodes(n->childs, first);
    }
}

int main(int argc, char **argv)
{
    Lib3dsFile *f;
    const Lib3dsMesh *m;
    const Lib3dsMaterial *mat;
    const Lib3dsCamera *c;
    const Lib3dsLight *l;
    int first = 1;
    if (argc != 2) {
        fputs("usage: probe_lib3ds FILE\n", stderr);
        return 2;
    }
    if (!(f = lib3ds_file_load(argv[1]))) {
        fprintf(stderr, "probe_lib3ds: %s: lib3ds_file_load failed\n", argv[1]);
        return 1;
    }
    printf("{\"meshes\": [");
    for (m = f->meshes; m; m = m->next) {
        unsigned long smooth = 0;
        Lib3dsDword i;
        for (i = 0; i < m->faces; i++)
            smooth |= m->faceL[i].smoothing;
        printf("%s{\"name\": \"%s\", \"vertices\": %lu, \"faces\": %lu, \"texcoords\": %lu, "
               "\"smoothing\": %lu, \"face0_material\": \"%s\"}",
               m == f->meshes ? "" : ", ", m->name, (unsigned long)m->points, (unsigned long)m->faces,
               (unsigned long)m->texels, smooth, m->faces ? m->faceL[0].material : "");
    }
    printf("], \"materials\": [");
    for (mat = f->materials; mat; mat = mat->next)
        printf("%s{\"name\": \"%s\", \"diffuse\": [%.9g, %.9g, %.9g], \"texture\": \"%s\", "
               "\"transparency\": %.9g, \"two_sided\": %d}",
               mat == f->materials ? "" : ", ", mat->name, mat->diffuse[0], mat->diffuse[1], mat->diffuse[2],
               mat->texture1_map.name, mat->transparency, mat->two_sided ? 1 : 0);
    printf("], \"cameras\": [");
    for (c = f->cameras; c; c = c->next)
        printf("%s{\"name\": \"%s\", \"position\": [%.9g, %.9g, %.9g]}", c == f->cameras ? "" : ", ", c->name,
               c->position[0], c->position[1], c->position[2]);
    printf("], \"lights\": [");
    for (l = f->lights; l; l = l->next)
        printf("%s{\"name\": \"%s\", \"spot\": %d, \"color\": [%.9g, %.9g, %.9g]}", l == f->lights ? "" : ", ",
               l->name, l->spot_light ? 1 : 0, l->color[0], l->color[1], l->color[2]);
    printf("], \"nodes\": [");
    print_nodes(f->nodes, &first);
    printf("], \"frames\": [%ld, %ld]}\n", (long)f->segment_from, (long)f->segment_to);
    lib3ds_file_free(f);
    return 0;
}
