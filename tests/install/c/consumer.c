/* SPDX-License-Identifier: BSD-3-Clause */
/* Counts the meshes, vertices and faces of a file through an installed lib3dsc. */
#include <stdio.h>

#include <lib3dsc/lib3dsc.h>
#include <lib3dsc/lib3dsc_stdio.h>

struct counts {
    unsigned long meshes, vertices, faces;
};

static lib3dsc_action count(void *user, const lib3dsc_event *ev)
{
    struct counts *c = user;
    if (ev->type == LIB3DSC_EV_BEGIN && ev->chunk->id == LIB3DSC_CHUNK_N_TRI_OBJECT)
        ++c->meshes;
    else if (ev->type == LIB3DSC_EV_ARRAY && ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY)
        c->vertices += ev->u.array.count;
    else if (ev->type == LIB3DSC_EV_ARRAY && ev->chunk->id == LIB3DSC_CHUNK_FACE_ARRAY)
        c->faces += ev->u.array.count;
    return LIB3DSC_CONTINUE;
}

int main(int argc, char **argv)
{
    lib3dsc_parser p;
    struct counts c = {0, 0, 0};
    if (argc != 2)
        return 2;
    lib3dsc_init(&p, NULL, count, &c);
    if (lib3dsc_parse_path(&p, argv[1]) != LIB3DSC_OK)
        return 1;
    printf("meshes %lu vertices %lu faces %lu\n", c.meshes, c.vertices, c.faces);
    return 0;
}
