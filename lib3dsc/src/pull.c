/* SPDX-License-Identifier: BSD-3-Clause */
/* Conveniences on top of lib3dsc_feed; still freestanding. */
#include "internal.h"

lib3dsc_status lib3dsc_parse_buffer(lib3dsc_parser *p, const void *data, size_t len)
{
    lib3dsc_status st = lib3dsc_feed(p, data, len, NULL);
    if (st < 0 || st == LIB3DSC_SUSPENDED)
        return st;
    return lib3dsc_finish(p);
}

lib3dsc_status lib3dsc_parse_reader(lib3dsc_parser *p, lib3dsc_read_fn read, void *ctx, void *buf,
                                    size_t bufsize)
{
    const unsigned char *bytes = (const unsigned char *)buf;
    if (!p || !read || !buf || bufsize == 0)
        return LIB3DSC_E_ARG;
    for (;;) {
        long got = read(ctx, buf, bufsize);
        size_t off = 0;
        if (got < 0) {
            lib3dsc__fail_io(p);
            return LIB3DSC_E_IO;
        }
        if (got == 0)
            return lib3dsc_finish(p);
        while (off < (size_t)got) {
            size_t used = 0;
            lib3dsc_status st = lib3dsc_feed(p, bytes + off, (size_t)got - off, &used);
            if (st < 0)
                return st;
            off += used;
        }
    }
}
