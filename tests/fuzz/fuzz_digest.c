/* SPDX-License-Identifier: BSD-3-Clause */
/* The event digest both fuzz targets compare event streams with. */
#include "fuzz_digest.h"

#include <string.h>


void h_bytes(uint64_t *h, const void *p, size_t n)
{
    const uint8_t *b = (const uint8_t *)p;
    size_t i;
    for (i = 0; i < n; i++) {
        *h ^= b[i];
        *h *= 0x100000001B3ull;
    }
}

void h_u32(uint64_t *h, uint32_t v)
{
    uint8_t b[4];
    b[0] = (uint8_t)v;
    b[1] = (uint8_t)(v >> 8);
    b[2] = (uint8_t)(v >> 16);
    b[3] = (uint8_t)(v >> 24);
    h_bytes(h, b, 4);
}

void h_str(uint64_t *h, const char *s)
{
    REQUIRE(s != NULL);
    h_bytes(h, s, strlen(s) + 1);
}

/* Numbers go in as little-endian bytes, so digests match across hosts. */
void h_floats(uint64_t *h, const float *f, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        uint32_t u;
        memcpy(&u, f + i, sizeof u);
        h_u32(h, u);
    }
}

void h_u16s(uint64_t *h, const uint16_t *v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        h_u32(h, v[i]);
}

void h_value(uint64_t *h, unsigned layout, const lib3dsc_value *v)
{
    unsigned i;
    switch (layout) {
    case LIB3DSC_LAYOUT_U8: h_u32(h, v->u8); break;
    case LIB3DSC_LAYOUT_U16: h_u32(h, v->u16); break;
    case LIB3DSC_LAYOUT_U32: h_u32(h, v->u32); break;
    case LIB3DSC_LAYOUT_DOUBLE: {
        uint64_t u;
        memcpy(&u, &v->f64, sizeof u);
        h_u32(h, (uint32_t)u);
        h_u32(h, (uint32_t)(u >> 32));
        break;
    }
    case LIB3DSC_LAYOUT_STRZ: case LIB3DSC_LAYOUT_NAMED: h_str(h, v->str); break;
    case LIB3DSC_LAYOUT_COLOR_24: h_bytes(h, v->color_24, 3); break;
    case LIB3DSC_LAYOUT_LAYER_FOG: h_floats(h, &v->layer_fog.near_y, 3); h_u32(h, v->layer_fog.flags); break;
    case LIB3DSC_LAYOUT_LOCAL_SHADOW: h_floats(h, &v->shadow.bias, 2); h_u32(h, v->shadow.size); break;
    case LIB3DSC_LAYOUT_VIEW_LAYOUT: h_u16s(h, v->view_layout, 7); break;
    case LIB3DSC_LAYOUT_VIEW_SIZE:
        h_u32(h, v->view_size.x); h_u32(h, v->view_size.y);
        h_u32(h, v->view_size.w); h_u32(h, v->view_size.h);
        break;
    case LIB3DSC_LAYOUT_VIEW_DATA:
        h_u32(h, v->view_data.flags); h_u32(h, v->view_data.axis_lock);
        h_u32(h, v->view_data.x); h_u32(h, v->view_data.y); h_u32(h, v->view_data.w);
        h_u32(h, v->view_data.h); h_u32(h, v->view_data.type);
        h_floats(h, &v->view_data.zoom, 1); h_floats(h, v->view_data.center, 3);
        h_floats(h, &v->view_data.horiz_angle, 1); h_floats(h, &v->view_data.vert_angle, 1);
        /* 11 stored bytes and the added NUL, whatever they hold */
        h_bytes(h, v->view_data.camera, 12);
        REQUIRE(v->view_data.camera[11] == 0);
        break;
    case LIB3DSC_LAYOUT_TEXINFO: h_u32(h, v->texinfo.map_type); h_floats(h, v->texinfo.tile, 21); break;
    case LIB3DSC_LAYOUT_BOXMAP:
        for (i = 0; i < 6; i++)
            h_str(h, v->boxmap[i]);
        break;
    case LIB3DSC_LAYOUT_ACUBIC:
        h_u32(h, v->acubic.shade); h_u32(h, v->acubic.antialias); h_u32(h, v->acubic.flags);
        h_u32(h, v->acubic.size); h_u32(h, v->acubic.frame_step);
        break;
    case LIB3DSC_LAYOUT_KFHDR: h_u32(h, v->kfhdr.revision); h_str(h, v->kfhdr.name); h_u32(h, v->kfhdr.anim_length); break;
    case LIB3DSC_LAYOUT_KFSEG: h_u32(h, v->kfseg.start); h_u32(h, v->kfseg.end); break;
    case LIB3DSC_LAYOUT_NODE_HDR:
        h_str(h, v->node_hdr.name); h_u32(h, v->node_hdr.flags1);
        h_u32(h, v->node_hdr.flags2); h_u32(h, v->node_hdr.parent);
        break;
    case LIB3DSC_LAYOUT_MAT_GROUP: h_str(h, v->mat_group.name); h_u32(h, v->mat_group.count); break;
    case LIB3DSC_LAYOUT_POINT_ARRAY: case LIB3DSC_LAYOUT_POINT_FLAGS: case LIB3DSC_LAYOUT_FACE_ARRAY:
    case LIB3DSC_LAYOUT_TEX_VERTS: case LIB3DSC_LAYOUT_SMOOTH_GROUP: h_u32(h, v->count); break;
    case LIB3DSC_LAYOUT_TRACK:
        h_u32(h, v->track.flags); h_u32(h, v->track.unknown[0]);
        h_u32(h, v->track.unknown[1]); h_u32(h, v->track.count);
        break;
    case LIB3DSC_LAYOUT_FLOAT: case LIB3DSC_LAYOUT_GRADIENT: h_floats(h, &v->f32, 1); break;
    case LIB3DSC_LAYOUT_COLOR_F: case LIB3DSC_LAYOUT_VECTOR: case LIB3DSC_LAYOUT_LIGHT: h_floats(h, v->vec, 3); break;
    case LIB3DSC_LAYOUT_RANGE: h_floats(h, v->range, 2); break;
    case LIB3DSC_LAYOUT_BOX: h_floats(h, v->box, 6); break;
    case LIB3DSC_LAYOUT_MATRIX: h_floats(h, v->matrix, 12); break;
    case LIB3DSC_LAYOUT_FOG: case LIB3DSC_LAYOUT_DCUE: case LIB3DSC_LAYOUT_VIEW_STD: h_floats(h, v->box, 4); break;
    case LIB3DSC_LAYOUT_SPOTLIGHT: h_floats(h, v->box, 5); break;
    case LIB3DSC_LAYOUT_VIEW_USER: h_floats(h, v->matrix, 7); break;
    case LIB3DSC_LAYOUT_CAMERA: h_floats(h, v->matrix, 8); break;
    default: REQUIRE(!"VALUE event for a layout without fields");
    }
}

void h_array(uint64_t *h, unsigned layout, const lib3dsc_array *a)
{
    uint32_t i;
    h_u32(h, a->first);
    h_u32(h, a->count);
    h_u32(h, a->total);
    switch (layout) {
    case LIB3DSC_LAYOUT_POINT_ARRAY: h_floats(h, a->data.f32, 3u * a->count); break;
    case LIB3DSC_LAYOUT_TEX_VERTS: h_floats(h, a->data.f32, 2u * a->count); break;
    case LIB3DSC_LAYOUT_FACE_ARRAY: h_u16s(h, a->data.u16, 4u * a->count); break;
    case LIB3DSC_LAYOUT_POINT_FLAGS: case LIB3DSC_LAYOUT_MAT_GROUP: h_u16s(h, a->data.u16, a->count); break;
    case LIB3DSC_LAYOUT_SMOOTH_GROUP:
        for (i = 0; i < a->count; i++)
            h_u32(h, a->data.u32[i]);
        break;
    case LIB3DSC_LAYOUT_TRACK:
        for (i = 0; i < a->count; i++) {
            const lib3dsc_key *k = &a->data.keys[i];
            h_u32(h, k->frame);
            h_u32(h, k->spline_flags);
            h_floats(h, &k->tension, 1); h_floats(h, &k->continuity, 1); h_floats(h, &k->bias, 1);
            h_floats(h, &k->ease_to, 1); h_floats(h, &k->ease_from, 1);
            h_floats(h, k->value, 4);
            if (k->morph_name)
                h_str(h, k->morph_name);
            else
                h_u32(h, 0xFFFFFFFFu);
        }
        break;
    default: REQUIRE(!"ARRAY event for a layout without elements");
    }
}

