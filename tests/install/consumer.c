/* SPDX-License-Identifier: BSD-3-Clause */
/* Counts the meshes of a file through an installed lib3dsc. */
#include <stdio.h>

#include <lib3dsc/lib3dsc.h>
#include <lib3dsc/lib3dsc_stdio.h>

static lib3dsc_action count_meshes(void *user, const lib3dsc_event *ev)
{
    if (ev->type == LIB3DSC_EV_BEGIN && ev->chunk->id == LIB3DSC_CHUNK_N_TRI_OBJECT)
        ++*(unsigned *)user;
    return LIB3DSC_CONTINUE;
}

int main(int argc, char **argv)
{
    lib3dsc_parser p;
    unsigned meshes = 0;
    if (argc != 2)
        return 2;
    lib3dsc_init(&p, NULL, count_meshes, &meshes);
    if (lib3dsc_parse_path(&p, argv[1]) != LIB3DSC_OK)
        return 1;
    printf("meshes %u\n", meshes);
    return 0;
}
