/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * The payload layouts (layout.c) against lib3dsc_value: every layout has a
 * row; its letters are known ones; each field lands inside the member the
 * layout decodes into (chunks.h names it), with the size its letter
 * decodes to, in file order and without overlapping another field.  A
 * profile that leaves a layout out (no chunk it knows has it) leaves its
 * row all zero.
 */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"
#include "testkit.h"

#define MEMBER(layout, member) \
    { LIB3DSC_LAYOUT_##layout, offsetof(lib3dsc_value, member), sizeof(((lib3dsc_value *)0)->member) }

/* The member each layout with fields decodes into, as chunks.h says. */
static const struct {
    unsigned layout;
    size_t offset, size;
} members[] = {
    MEMBER(U8, u8), MEMBER(U16, u16), MEMBER(U32, u32), MEMBER(FLOAT, f32), MEMBER(DOUBLE, f64),
    MEMBER(STRZ, str), MEMBER(NAMED, str), MEMBER(COLOR_F, color_f), MEMBER(COLOR_24, color_24),
    MEMBER(VECTOR, vec), MEMBER(RANGE, range), MEMBER(BOX, box), MEMBER(MATRIX, matrix),
    MEMBER(GRADIENT, gradient), MEMBER(FOG, fog), MEMBER(DCUE, dcue), MEMBER(LAYER_FOG, layer_fog),
    MEMBER(LIGHT, light), MEMBER(SPOTLIGHT, spot), MEMBER(CAMERA, camera), MEMBER(LOCAL_SHADOW, shadow),
    MEMBER(VIEW_LAYOUT, view_layout), MEMBER(VIEW_SIZE, view_size), MEMBER(VIEW_DATA, view_data),
    MEMBER(VIEW_STD, view_std), MEMBER(VIEW_USER, view_user), MEMBER(TEXINFO, texinfo),
    MEMBER(BOXMAP, boxmap), MEMBER(ACUBIC, acubic), MEMBER(KFHDR, kfhdr), MEMBER(KFSEG, kfseg),
    MEMBER(NODE_HDR, node_hdr), MEMBER(POINT_ARRAY, count), MEMBER(POINT_FLAGS, count),
    MEMBER(FACE_ARRAY, count), MEMBER(MAT_GROUP, mat_group), MEMBER(TEX_VERTS, count),
    MEMBER(TRACK, track),
};

/* Layouts without stored fields. */
static const unsigned no_fields[] = { LIB3DSC_LAYOUT_CONTAINER, LIB3DSC_LAYOUT_FLAG, LIB3DSC_LAYOUT_OPAQUE,
                                      LIB3DSC_LAYOUT_SMOOTH_GROUP };

/* Bytes a field letter takes in lib3dsc_value, and in the file (0: a
 * string, as long as it is); 0, 0 for an unknown letter. */
static void letter_sizes(char f, size_t *in_value, unsigned *in_file)
{
    static const struct { char f; size_t value; unsigned file; } sizes[] = {
        { 'b', 1, 1 }, { 'w', 2, 2 }, { 'c', 4, 2 }, { 'd', 4, 4 }, { 'f', 4, 4 }, { 'D', 8, 8 },
        { 'z', sizeof(const char *), 0 }, { 'n', 12, 11 },
    };
    size_t i;
    *in_value = 0;
    *in_file = 0;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        if (sizes[i].f == f) {
            *in_value = sizes[i].value;
            *in_file = sizes[i].file;
        }
    }
}

#define ALIGN_OF(type) offsetof(struct { char c; type t; }, t)

/* The alignment of the C type a letter decodes to. */
static size_t letter_align(char f)
{
    switch (f) {
    case 'w': return ALIGN_OF(uint16_t);
    case 'c': case 'd': return ALIGN_OF(uint32_t);
    case 'f': return ALIGN_OF(float);
    case 'D': return ALIGN_OF(double);
    case 'z': return ALIGN_OF(const char *);
    default: return 1;
    }
}

static void check_layout(unsigned layout, size_t m_offset, size_t m_size, int has_fields)
{
    const lib3dsc__layout *d = &lib3dsc__layouts[layout];
    size_t n, i, end = m_offset, k, table_size;
    const lib3dsc_chunk_info *table = lib3dsc_chunk_table(&table_size);
    int used = 0;
    for (k = 0; k < table_size; k++)
        used |= table[k].layout == layout;
    if (!d->fields) {
        /* left out: no chunk of the table has it (OPAQUE is what an unknown chunk is read as) */
        CHECK(!used && layout != LIB3DSC_LAYOUT_OPAQUE);
        CHECK(d->offsets == NULL && d->array == 0 && d->children == 0 && d->value == 0);
        return;
    }
    n = strlen(d->fields);
    CHECK_EQ_INT(d->offsets != NULL, n > 0);
    CHECK(n <= LIB3DSC__MAX_FIELDS);
    CHECK_EQ_INT(n > 0, has_fields);
    CHECK_EQ_INT(d->value, has_fields || d->array != LIB3DSC__A_NONE);
    CHECK(d->array < LIB3DSC__A_COUNT_);
    for (i = 0; i < n && i < LIB3DSC__MAX_FIELDS; i++) {
        size_t size;
        unsigned file_size;
        letter_sizes(d->fields[i], &size, &file_size);
        CHECK(size > 0);
        CHECK_EQ_INT(lib3dsc__field_size(d->fields[i]), file_size);
        /* in the member, after the previous field */
        CHECK(d->offsets[i] >= end);
        CHECK(d->offsets[i] + size <= m_offset + m_size);
        end = d->offsets[i] + size;
        CHECK_EQ_INT(d->offsets[i] % letter_align(d->fields[i]), 0);
    }
}

static void test_layouts(void)
{
    unsigned seen[LIB3DSC_LAYOUT_COUNT_];
    size_t i;
    CASE_BEGIN;
    memset(seen, 0, sizeof seen);
    for (i = 0; i < sizeof members / sizeof members[0]; i++) {
        check_layout(members[i].layout, members[i].offset, members[i].size, 1);
        seen[members[i].layout]++;
    }
    for (i = 0; i < sizeof no_fields / sizeof no_fields[0]; i++) {
        check_layout(no_fields[i], 0, 0, 0);
        seen[no_fields[i]]++;
    }
    /* every layout is checked once */
    for (i = 0; i < LIB3DSC_LAYOUT_COUNT_; i++)
        CHECK_EQ_INT(seen[i], 1);
    CASE_END("layouts");
}

/* Fixed-size fields in the file, by layout: the sums chunks.h documents. */
static void test_file_sizes(void)
{
    static const struct { unsigned layout, bytes; } sums[] = {
        { LIB3DSC_LAYOUT_COLOR_24, 3 }, { LIB3DSC_LAYOUT_MATRIX, 48 }, { LIB3DSC_LAYOUT_LAYER_FOG, 16 },
        { LIB3DSC_LAYOUT_LOCAL_SHADOW, 10 }, { LIB3DSC_LAYOUT_VIEW_DATA, 49 }, { LIB3DSC_LAYOUT_TEXINFO, 86 },
        { LIB3DSC_LAYOUT_ACUBIC, 12 }, { LIB3DSC_LAYOUT_TRACK, 14 }, { LIB3DSC_LAYOUT_KFHDR, 6 },
    };
    size_t i, k;
    CASE_BEGIN;
    for (i = 0; i < sizeof sums / sizeof sums[0]; i++) {
        const char *f = lib3dsc__layouts[sums[i].layout].fields;
        unsigned total = 0;
        if (!f)
            continue; /* left out of the profile */
        for (k = 0; f[k]; k++)
            total += lib3dsc__field_size(f[k]);
        CHECK_EQ_INT(total, sums[i].bytes);
    }
    CASE_END("file sizes");
}

int main(void)
{
    test_layouts();
    test_file_sizes();
    return tk_finish("test_layout");
}
