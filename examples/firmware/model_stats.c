/* SPDX-License-Identifier: BSD-3-Clause */
#include "model_stats.h"

#include "lib3dsc/lib3dsc.h"

/* The whole parser state, fixed at build time; the firmware budget is 1 KB. */
typedef char parser_fits_in_1k[sizeof(lib3dsc_parser) <= 1024 ? 1 : -1];

static lib3dsc_parser fw_parser;
static model_stats fw_stats;
static lib3dsc_status fw_status;
static int fw_have_box;

static void widen(float *box, const float *xyz)
{
    unsigned i;
    for (i = 0; i < 3; i++) {
        if (xyz[i] < box[i])
            box[i] = xyz[i];
        if (xyz[i] > box[3 + i])
            box[3 + i] = xyz[i];
    }
}

static lib3dsc_action on_event(void *user, const lib3dsc_event *ev)
{
    model_stats *s = (model_stats *)user;
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        s->chunks++;
        if (ev->chunk->info && ev->chunk->id == LIB3DSC_CHUNK_NAMED_OBJECT)
            s->objects++;
        else if (ev->chunk->info && ev->chunk->id == LIB3DSC_CHUNK_N_TRI_OBJECT)
            s->meshes++;
        break;
    case LIB3DSC_EV_VALUE:
        if (ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY)
            s->vertices += ev->u.value.count;
        else if (ev->chunk->id == LIB3DSC_CHUNK_FACE_ARRAY)
            s->faces += ev->u.value.count;
        break;
    case LIB3DSC_EV_ARRAY:
        if (ev->chunk->id == LIB3DSC_CHUNK_POINT_ARRAY) {
            const float *xyz = ev->u.array.data.f32;
            uint32_t i;
            if (!fw_have_box) {
                /* the file's first vertex opens the box */
                unsigned k;
                for (k = 0; k < 3; k++)
                    s->bbox[k] = s->bbox[3 + k] = xyz[k];
                fw_have_box = 1;
            }
            for (i = 0; i < ev->u.array.count; i++)
                widen(s->bbox, xyz + 3 * i);
        }
        break;
    case LIB3DSC_EV_WARNING:
        s->warnings++;
        break;
    default:
        break;
    }
    return LIB3DSC_CONTINUE;
}

void model_stats_begin(void)
{
    model_stats zero = { 0 };
    fw_stats = zero;
    fw_have_box = 0;
    fw_status = lib3dsc_init(&fw_parser, NULL, on_event, &fw_stats);
}

int model_stats_byte(uint8_t byte)
{
    if (fw_status >= 0)
        fw_status = lib3dsc_feed(&fw_parser, &byte, 1, NULL);
    return fw_status < 0 ? (int)fw_status : 0;
}

const model_stats *model_stats_end(void)
{
    if (fw_status >= 0)
        fw_status = lib3dsc_finish(&fw_parser);
    fw_stats.status = fw_status;
    if (fw_status < 0) {
        const lib3dsc_error *e = lib3dsc_last_error(&fw_parser);
        fw_stats.error_offset = e->offset;
        lib3dsc_format_error(e, fw_stats.error, sizeof fw_stats.error);
    }
    return &fw_stats;
}
