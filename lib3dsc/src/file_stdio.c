/* SPDX-License-Identifier: BSD-3-Clause */
/* FILE* and path helpers: hosted only, kept out of the freestanding core. */
#include "internal.h"
#include "lib3dsc/lib3dsc_stdio.h"

static long read_file(void *ctx, void *buf, size_t n)
{
    FILE *f = (FILE *)ctx;
    size_t got = fread(buf, 1, n, f);
    if (got == 0 && ferror(f))
        return -1;
    return (long)got;
}

lib3dsc_status lib3dsc_parse_file(lib3dsc_parser *p, FILE *f)
{
    unsigned char buf[65536];
    if (!f)
        return LIB3DSC_E_ARG;
    return lib3dsc_parse_reader(p, read_file, f, buf, sizeof buf);
}

lib3dsc_status lib3dsc_parse_path(lib3dsc_parser *p, const char *path)
{
    FILE *f;
    lib3dsc_status st;
    if (!path)
        return LIB3DSC_E_ARG;
    if (path[0] == '-' && path[1] == 0)
        return lib3dsc_parse_file(p, stdin);
    f = fopen(path, "rb");
    if (!f)
        return LIB3DSC_E_IO;
    st = lib3dsc_parse_file(p, f);
    fclose(f);
    return st;
}
