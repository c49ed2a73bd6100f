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

/* Feed one piece that was read, resuming after suspensions.  Returns the
 * last status; stops at LIB3DSC_DONE of a parse started inside chunks,
 * which takes no more bytes. */
static lib3dsc_status feed_piece(lib3dsc_parser *p, const unsigned char *bytes, size_t n)
{
    size_t off = 0;
    lib3dsc_status st = LIB3DSC_NEED_MORE;
    while (off < n) {
        size_t used = 0;
        st = lib3dsc_feed(p, bytes + off, n - off, &used);
        if (st < 0 || (st == LIB3DSC_DONE && p->base_depth_))
            return st;
        off += used;
    }
    return st;
}

/* Read one piece and feed it.  Returns 1 to go on, or 0 with the final
 * status in *st: finish's at the end of input or once a parse started
 * inside chunks is done, the feed's error, or LIB3DSC_E_IO. */
static int pull_piece(lib3dsc_parser *p, lib3dsc_read_fn read, void *ctx, void *buf, size_t n,
                      lib3dsc_status *st)
{
    long got = read(ctx, buf, n);
    if (got < 0) {
        lib3dsc__fail_io(p);
        *st = LIB3DSC_E_IO;
        return 0;
    }
    if (got == 0) {
        *st = lib3dsc_finish(p);
        return 0;
    }
    *st = feed_piece(p, (const unsigned char *)buf, (size_t)got);
    if (*st < 0)
        return 0;
    if (*st == LIB3DSC_DONE && p->base_depth_) {
        *st = lib3dsc_finish(p); /* the chunk started at has ended */
        return 0;
    }
    return 1;
}

lib3dsc_status lib3dsc_parse_reader(lib3dsc_parser *p, lib3dsc_read_fn read, void *ctx, void *buf,
                                    size_t bufsize)
{
    lib3dsc_status st;
    if (!p || !read || !buf || bufsize == 0)
        return LIB3DSC_E_ARG;
    while (pull_piece(p, read, ctx, buf, bufsize, &st)) {
    }
    return st;
}

/* First read after a seek; reads double from there while the parser keeps
 * every byte. */
#define SEEKABLE_FIRST_READ 512u

lib3dsc_status lib3dsc_parse_seekable(lib3dsc_parser *p, lib3dsc_read_fn read, lib3dsc_source_seek_fn seek,
                                      void *ctx, void *buf, size_t bufsize)
{
    size_t first = bufsize < SEEKABLE_FIRST_READ ? bufsize : SEEKABLE_FIRST_READ, want = first;
    lib3dsc_status st;
    if (!p || !read || !seek || !buf || bufsize == 0)
        return LIB3DSC_E_ARG;
    while (pull_piece(p, read, ctx, buf, want, &st)) {
        uint32_t pending = lib3dsc_skip_pending(p);
        if (pending) {
            int moved = seek(ctx, lib3dsc_offset(p) + pending);
            if (moved < 0) {
                lib3dsc__fail_io(p);
                return LIB3DSC_E_IO;
            }
            if (moved == 0) {
                lib3dsc_skip(p, pending);
                want = first;
                continue;
            }
            /* past the end of input: read on, so truncation is reported as
             * when every byte is fed */
        }
        if (want < bufsize)
            want = bufsize / 2 < want ? bufsize : want * 2;
    }
    return st;
}
