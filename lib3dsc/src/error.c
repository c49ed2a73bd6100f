/* SPDX-License-Identifier: BSD-3-Clause */
/* Status strings and error formatting, without stdio. */
#include "internal.h"

const char *lib3dsc_strerror(lib3dsc_status status)
{
#ifdef LIB3DSC_NO_NAMES
    (void)status;
    return "";
#else
    switch (status) {
    case LIB3DSC_OK: return "ok";
    case LIB3DSC_NEED_MORE: return "more input needed";
    case LIB3DSC_SUSPENDED: return "suspended by the callback";
    case LIB3DSC_DONE: return "root chunk complete";
    case LIB3DSC_E_ARG: return "invalid argument";
    case LIB3DSC_E_STATE: return "call out of order";
    case LIB3DSC_E_NOT_3DS: return "not a 3DS, .prj or .mli file";
    case LIB3DSC_E_HEADER: return "bad chunk header";
    case LIB3DSC_E_BOUNDS: return "chunk overruns its parent";
    case LIB3DSC_E_TRUNCATED: return "truncated input";
    case LIB3DSC_E_DEPTH: return "chunks nested too deep";
    case LIB3DSC_E_COUNT: return "element count does not fit its chunk";
    case LIB3DSC_E_STRING: return "bad string";
    case LIB3DSC_E_INDEX: return "index out of range";
    case LIB3DSC_E_TRAILING: return "bytes after the root chunk";
    case LIB3DSC_E_STOPPED: return "stopped by the callback";
    case LIB3DSC_E_LAYOUT: return "payload does not match the chunk's layout";
    case LIB3DSC_E_PARENT: return "chunk in the wrong place";
    case LIB3DSC_E_IO: return "read, write or seek error";
    case LIB3DSC_E_LENGTH: return "bytes written differ from the chunk length";
    case LIB3DSC_E_MEMORY: return "out of memory";
    default: return "unknown status";
    }
#endif
}

/* A bounded string builder that counts what it would have written. */
typedef struct sink {
    char *buf;
    size_t cap, len;
} sink;

static void put_char(sink *s, char ch)
{
    if (s->len + 1 < s->cap)
        s->buf[s->len] = ch;
    s->len++;
}

static void put_str(sink *s, const char *str)
{
    while (*str)
        put_char(s, *str++);
}

static void put_uint(sink *s, uint32_t v, unsigned base, unsigned min_digits)
{
    char tmp[12];
    unsigned n = 0;
    do {
        unsigned d = (unsigned)(v % base);
        tmp[n++] = (char)(d < 10 ? '0' + d : 'A' + d - 10);
        v /= base;
    } while (v);
    while (n < min_digits)
        tmp[n++] = '0';
    while (n)
        put_char(s, tmp[--n]);
}

static size_t done(sink *s)
{
    if (s->cap)
        s->buf[s->len < s->cap ? s->len : s->cap - 1] = 0;
    return s->len;
}

static void put_path(sink *s, const uint16_t *ids, size_t count)
{
    size_t i;
    for (i = 0; i < count; i++) {
        if (i)
            put_char(s, '/');
        put_uint(s, ids[i], 16, 4);
    }
}

size_t lib3dsc_format_path(const uint16_t *ids, size_t count, char *buf, size_t n)
{
    sink s;
    s.buf = buf;
    s.cap = buf ? n : 0;
    s.len = 0;
    put_path(&s, ids, count);
    return done(&s);
}

size_t lib3dsc_format_error(const lib3dsc_error *e, char *buf, size_t n)
{
    const char *msg;
    sink s;
    s.buf = buf;
    s.cap = buf ? n : 0;
    s.len = 0;
    if (!e)
        return done(&s);
    put_str(&s, "offset ");
    put_uint(&s, e->offset, 10, 1);
    put_str(&s, " (0x");
    put_uint(&s, e->offset, 16, 1);
    put_str(&s, "): ");
    if (e->depth) {
        put_path(&s, e->path, e->depth);
    } else {
        put_str(&s, "-");
    }
    put_str(&s, ": ");
    msg = e->message ? e->message : lib3dsc_strerror(e->code);
    if (*msg) {
        put_str(&s, msg);
    } else { /* no texts (LIB3DSC_NO_NAMES): the code */
        put_str(&s, e->code < 0 ? "error -" : "error ");
        put_uint(&s, e->code < 0 ? (uint32_t)-(int32_t)e->code : (uint32_t)e->code, 10, 1);
    }
    return done(&s);
}
