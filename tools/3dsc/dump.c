/* SPDX-License-Identifier: BSD-3-Clause */
/* 3dsc dump: the chunk tree with decoded values, a few elements of each
 * array. */
#include <stdint.h>
#include <stdio.h>

#include "commands.h"
#include "json.h"

#define DUMP_ELEMENTS 4

typedef struct dumper {
    int pending;              /* a BEGIN line not yet ended */
    uint32_t depth;
    uint32_t raw_shown;
} dumper;

static void indent(uint32_t depth)
{
    uint32_t i;
    for (i = 0; i < depth; i++)
        fputs("  ", stdout);
}

static void end_pending(dumper *d)
{
    if (d->pending) {
        putchar('\n');
        d->pending = 0;
    }
}

static void print_floats(const float *f, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; i++)
        printf(i ? " %.9g" : "%.9g", f[i]);
}

static void print_str(const char *s)
{
    json_string(s); /* quoted and escaped */
}

static void print_value(const lib3dsc_chunk *c, const lib3dsc_value *v)
{
    unsigned i;
    switch (c->info->layout) {
    case LIB3DSC_LAYOUT_U8: printf("%u", v->u8); break;
    case LIB3DSC_LAYOUT_U16: printf("%u", v->u16); break;
    case LIB3DSC_LAYOUT_U32: printf("%lu", (unsigned long)v->u32); break;
    case LIB3DSC_LAYOUT_FLOAT: printf("%.9g", v->f32); break;
    case LIB3DSC_LAYOUT_DOUBLE: printf("%.17g", v->f64); break;
    case LIB3DSC_LAYOUT_STRZ:
    case LIB3DSC_LAYOUT_NAMED: print_str(v->str); break;
    case LIB3DSC_LAYOUT_COLOR_F: printf("rgb "); print_floats(v->color_f, 3); break;
    case LIB3DSC_LAYOUT_COLOR_24: printf("rgb %u %u %u", v->color_24[0], v->color_24[1], v->color_24[2]); break;
    case LIB3DSC_LAYOUT_VECTOR: print_floats(v->vec, 3); break;
    case LIB3DSC_LAYOUT_RANGE: printf("near %.9g far %.9g", v->range[0], v->range[1]); break;
    case LIB3DSC_LAYOUT_BOX: printf("min "); print_floats(v->box, 3); printf(" max "); print_floats(v->box + 3, 3); break;
    case LIB3DSC_LAYOUT_MATRIX:
        for (i = 0; i < 4; i++) {
            printf(i ? " | " : "");
            print_floats(v->matrix + 3 * i, 3);
        }
        break;
    case LIB3DSC_LAYOUT_GRADIENT: printf("midpoint %.9g", v->gradient); break;
    case LIB3DSC_LAYOUT_FOG:
        printf("near %.9g density %.9g far %.9g density %.9g", v->fog.near_plane,
               v->fog.near_density, v->fog.far_plane, v->fog.far_density);
        break;
    case LIB3DSC_LAYOUT_DCUE:
        printf("near %.9g dim %.9g far %.9g dim %.9g", v->dcue.near_plane, v->dcue.near_dim,
               v->dcue.far_plane, v->dcue.far_dim);
        break;
    case LIB3DSC_LAYOUT_LAYER_FOG:
        printf("near_y %.9g far_y %.9g density %.9g flags 0x%lx", v->layer_fog.near_y,
               v->layer_fog.far_y, v->layer_fog.density, (unsigned long)v->layer_fog.flags);
        break;
    case LIB3DSC_LAYOUT_LIGHT: printf("pos "); print_floats(v->light.pos, 3); break;
    case LIB3DSC_LAYOUT_SPOTLIGHT:
        printf("target "); print_floats(v->spot.target, 3);
        printf(" hotspot %.9g falloff %.9g", v->spot.hotspot, v->spot.falloff);
        break;
    case LIB3DSC_LAYOUT_CAMERA:
        printf("pos "); print_floats(v->camera.pos, 3);
        printf(" target "); print_floats(v->camera.target, 3);
        printf(" roll %.9g lens %.9g mm", v->camera.roll, v->camera.lens);
        break;
    case LIB3DSC_LAYOUT_LOCAL_SHADOW:
        printf("bias %.9g filter %.9g size %u", v->shadow.bias, v->shadow.filter, v->shadow.size);
        break;
    case LIB3DSC_LAYOUT_VIEW_LAYOUT:
        printf("style %u active %u swap %u swap_prior %u swap_view %u (words", v->view_layout[0],
               v->view_layout[1], v->view_layout[3], v->view_layout[5], v->view_layout[6]);
        for (i = 0; i < 7; i++)
            printf(" %u", v->view_layout[i]);
        printf(")");
        break;
    case LIB3DSC_LAYOUT_VIEW_SIZE:
        printf("x %u y %u w %u h %u", v->view_size.x, v->view_size.y, v->view_size.w, v->view_size.h);
        break;
    case LIB3DSC_LAYOUT_VIEW_DATA:
        printf("flags 0x%x axis_lock %u x %u y %u w %u h %u type %u zoom %.9g center ",
               v->view_data.flags, v->view_data.axis_lock, v->view_data.x, v->view_data.y,
               v->view_data.w, v->view_data.h, v->view_data.type, v->view_data.zoom);
        print_floats(v->view_data.center, 3);
        printf(" horiz %.9g vert %.9g camera ", v->view_data.horiz_angle, v->view_data.vert_angle);
        print_str(v->view_data.camera);
        break;
    case LIB3DSC_LAYOUT_VIEW_STD:
        printf("target "); print_floats(v->view_std.target, 3); printf(" width %.9g", v->view_std.width);
        break;
    case LIB3DSC_LAYOUT_VIEW_USER:
        printf("target "); print_floats(v->view_user.target, 3);
        printf(" width %.9g horiz %.9g vert %.9g roll %.9g", v->view_user.width,
               v->view_user.horiz_angle, v->view_user.vert_angle, v->view_user.roll_angle);
        break;
    case LIB3DSC_LAYOUT_TEXINFO:
        printf("type %u tile ", v->texinfo.map_type); print_floats(v->texinfo.tile, 2);
        printf(" pos "); print_floats(v->texinfo.pos, 3);
        printf(" scale %.9g matrix ", v->texinfo.scale); print_floats(v->texinfo.matrix, 12);
        printf(" planar "); print_floats(v->texinfo.planar_size, 2);
        printf(" cylinder %.9g", v->texinfo.cylinder_height);
        break;
    case LIB3DSC_LAYOUT_BOXMAP:
        for (i = 0; i < 6; i++) {
            printf(i ? " " : "");
            print_str(v->boxmap[i]);
        }
        break;
    case LIB3DSC_LAYOUT_ACUBIC:
        printf("shade %u antialias %u flags 0x%x size %lu frame_step %lu", v->acubic.shade,
               v->acubic.antialias, v->acubic.flags, (unsigned long)v->acubic.size,
               (unsigned long)v->acubic.frame_step);
        break;
    case LIB3DSC_LAYOUT_KFHDR:
        printf("revision %u name ", v->kfhdr.revision);
        print_str(v->kfhdr.name);
        printf(" length %lu", (unsigned long)v->kfhdr.anim_length);
        break;
    case LIB3DSC_LAYOUT_KFSEG:
        printf("%lu..%lu", (unsigned long)v->kfseg.start, (unsigned long)v->kfseg.end);
        break;
    case LIB3DSC_LAYOUT_NODE_HDR:
        print_str(v->node_hdr.name);
        printf(" flags 0x%04x 0x%04x parent %d", v->node_hdr.flags1, v->node_hdr.flags2,
               v->node_hdr.parent == 0xFFFF ? -1 : (int)v->node_hdr.parent);
        break;
    case LIB3DSC_LAYOUT_MAT_GROUP:
        print_str(v->mat_group.name);
        printf(" count %lu", (unsigned long)v->mat_group.count);
        break;
    case LIB3DSC_LAYOUT_TRACK:
        printf("flags 0x%04x count %lu", v->track.flags, (unsigned long)v->track.count);
        break;
    default:
        printf("count %lu", (unsigned long)v->count);
        break;
    }
}

static void print_key(uint16_t id, const lib3dsc_key *k)
{
    printf("frame %lu", (unsigned long)k->frame);
    if (k->spline_flags & LIB3DSC_KEY_TENSION) printf(" tension %.9g", k->tension);
    if (k->spline_flags & LIB3DSC_KEY_CONTINUITY) printf(" continuity %.9g", k->continuity);
    if (k->spline_flags & LIB3DSC_KEY_BIAS) printf(" bias %.9g", k->bias);
    if (k->spline_flags & LIB3DSC_KEY_EASE_TO) printf(" ease_to %.9g", k->ease_to);
    if (k->spline_flags & LIB3DSC_KEY_EASE_FROM) printf(" ease_from %.9g", k->ease_from);
    switch (id) {
    case LIB3DSC_CHUNK_POS_TRACK_TAG: case LIB3DSC_CHUNK_SCL_TRACK_TAG: case LIB3DSC_CHUNK_COL_TRACK_TAG:
        printf(" value "); print_floats(k->value, 3); break;
    case LIB3DSC_CHUNK_ROT_TRACK_TAG:
        printf(" angle %.9g axis ", k->value[0]); print_floats(k->value + 1, 3); break;
    case LIB3DSC_CHUNK_MORPH_TRACK_TAG:
        printf(" target "); print_str(k->morph_name ? k->morph_name : ""); break;
    case LIB3DSC_CHUNK_HIDE_TRACK_TAG: break;
    default: printf(" value %.9g", k->value[0]); break;
    }
}

static void print_element(const lib3dsc_chunk *c, const lib3dsc_array *a, uint32_t i)
{
    switch (c->info->layout) {
    case LIB3DSC_LAYOUT_POINT_ARRAY: print_floats(a->data.f32 + 3 * i, 3); break;
    case LIB3DSC_LAYOUT_TEX_VERTS: print_floats(a->data.f32 + 2 * i, 2); break;
    case LIB3DSC_LAYOUT_FACE_ARRAY:
        printf("%u %u %u flags 0x%x", a->data.u16[4 * i], a->data.u16[4 * i + 1],
               a->data.u16[4 * i + 2], a->data.u16[4 * i + 3]);
        break;
    case LIB3DSC_LAYOUT_SMOOTH_GROUP: printf("0x%08lx", (unsigned long)a->data.u32[i]); break;
    case LIB3DSC_LAYOUT_TRACK: print_key(c->id, &a->data.keys[i]); break;
    default: printf("%u", a->data.u16[i]); break;
    }
}

static lib3dsc_action dump_event(void *user, const lib3dsc_event *ev)
{
    dumper *d = (dumper *)user;
    const lib3dsc_chunk *c = ev->chunk;
    uint32_t i;
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        end_pending(d);
        indent(c->depth);
        printf("%04X %s @%lu len %lu", c->id, c->info ? c->info->name : "UNKNOWN",
               (unsigned long)c->offset, (unsigned long)c->length);
        d->pending = 1;
        d->raw_shown = 0;
        break;
    case LIB3DSC_EV_VALUE:
        printf(": ");
        print_value(c, &ev->u.value);
        end_pending(d);
        break;
    case LIB3DSC_EV_ARRAY: {
        const lib3dsc_array *a = &ev->u.array;
        end_pending(d);
        for (i = 0; i < a->count; i++) {
            uint32_t index = a->first + i;
            if (index < DUMP_ELEMENTS || index == a->total - 1) {
                if (index == a->total - 1 && index > DUMP_ELEMENTS) {
                    indent(c->depth + 1);
                    printf("... %lu more\n", (unsigned long)(a->total - 1 - DUMP_ELEMENTS));
                }
                indent(c->depth + 1);
                printf("[%lu] ", (unsigned long)index);
                print_element(c, a, i);
                putchar('\n');
            }
        }
        break;
    }
    case LIB3DSC_EV_RAW: {
        const lib3dsc_raw *r = &ev->u.raw;
        end_pending(d);
        if (d->raw_shown == 0) {
            indent(c->depth + 1);
            printf("%s bytes:", r->kind == LIB3DSC_RAW_EXCESS ? "excess" : "raw");
            for (i = 0; i < r->size && i < 16; i++)
                printf(" %02x", r->bytes[i]);
            if (c->length - 6 > 16)
                printf(" ...");
            putchar('\n');
        }
        d->raw_shown += r->size;
        break;
    }
    case LIB3DSC_EV_WARNING: {
        char line[PROBLEM_MAX];
        end_pending(d);
        problem_text(&ev->u.warning, line);
        indent(c ? c->depth + 1 : 0);
        printf("warning: %s\n", line);
        break;
    }
    case LIB3DSC_EV_END:
        end_pending(d);
        break;
    }
    return LIB3DSC_CONTINUE;
}

int cmd_dump(const feed_options *opt, const char *path)
{
    lib3dsc_parser p;
    lib3dsc_status status;
    dumper d = {0, 0, 0};
    int rc = feed_path(opt, path, dump_event, &d, &p, &status);
    end_pending(&d);
    if (rc)
        return rc;
    if (status < 0) {
        char line[PROBLEM_MAX];
        problem_text(lib3dsc_last_error(&p), line);
        printf("error: %s\n", line);
        fprintf(stderr, "3dsc: %s: %s\n", path, line);
        return EXIT_INVALID;
    }
    return 0;
}
