/* SPDX-License-Identifier: BSD-3-Clause */
/* 3dsc: inspect 3D Studio files with lib3dsc.  Streams: memory does not grow
 * with the file. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lib3dsc/lib3dsc.h"
#include "tool.h"

#ifdef __SSE__
#include <xmmintrin.h>
#endif

#define MAX_LISTED_WARNINGS 100

static const char usage_text[] =
    "usage: 3dsc [--chunk-size N] COMMAND [OPTIONS] FILE...\n"
    "  info [--json] FILE           summary of the file\n"
    "  dump FILE                    chunk tree with decoded values\n"
    "  validate [--strict] FILE...  check files; exit 1 if any is invalid\n"
    "  copy [--strict] [--patch] IN OUT\n"
    "                               re-encode IN into OUT (OUT may be -); a damaged\n"
    "                               IN is repaired (OUT must then be a file)\n"
    "  convert [--no-normals] [--strict] IN OUT\n"
    "                               write IN with VTK's writers, chosen by OUT's\n"
    "                               extension (runs 3dsc-convert, built with VTK)\n"
    "FILE may be - for standard input.  --chunk-size N sets the size of the\n"
    "pieces fed to the parser (default 65536); the output does not depend on it.\n";

/* convert_exec.c: runs 3dsc-convert */
int lib3dsc_tool_convert(const char *argv0, int argc, char **argv);

static int usage(void)
{
    fputs(usage_text, stderr);
    return EXIT_USAGE;
}

/* ---- feeding a file ---------------------------------------------------- */

/* Keeps array batches large for speed; events do not depend on it. */
static float batch_buffer[16384];

int feed_path(run *r, const char *path)
{
    lib3dsc_options opt;
    FILE *f;
    unsigned char *buf;
    int io_error = 0;
    memset(&opt, 0, sizeof opt);
    opt.flags = r->strict ? LIB3DSC_STRICT : 0u;
    opt.batch_buffer = batch_buffer;
    opt.batch_buffer_size = sizeof batch_buffer;
    if (strcmp(path, "-") == 0) {
        f = stdin;
    } else if (!(f = fopen(path, "rb"))) {
        fprintf(stderr, "3dsc: %s: %s\n", path, strerror(errno));
        return EXIT_USAGE;
    }
    buf = (unsigned char *)malloc(r->chunk_size);
    if (!buf) {
        fprintf(stderr, "3dsc: out of memory\n");
        if (f != stdin)
            fclose(f);
        return EXIT_USAGE;
    }
    lib3dsc_init(&r->parser, &opt, r->fn, r->user);
    r->status = LIB3DSC_NEED_MORE;
    for (;;) {
        size_t got = fread(buf, 1, r->chunk_size, f), off = 0;
        if (got == 0) {
            if (ferror(f))
                io_error = 1;
            break;
        }
        while (off < got && r->status != LIB3DSC_E_STOPPED) {
            size_t used = 0;
            r->status = lib3dsc_feed(&r->parser, buf + off, got - off, &used);
            off += used;
            if (r->status < 0)
                break;
        }
        if (r->status < 0)
            break;
    }
    if (io_error) {
        fprintf(stderr, "3dsc: %s: read error\n", path);
    } else if (r->status >= 0) {
        r->status = lib3dsc_finish(&r->parser);
    }
    free(buf);
    if (f != stdin)
        fclose(f);
    return io_error ? EXIT_USAGE : 0;
}

/* ---- info -------------------------------------------------------------- */

typedef struct info {
    int has_version, has_mesh_version, has_frames, has_bbox;
    uint32_t version, mesh_version, frames[2];
    unsigned long objects, meshes, vertices, faces, texcoords, materials, maps, cameras, lights,
        spotlights, kf_nodes, kf_keys, chunks, unknown_chunks;
    float bbox[6];
    uint16_t root;
    unsigned long warning_count;
    char *warnings[MAX_LISTED_WARNINGS];
} info;

/* Grows b (min xyz, max xyz) over n vertices.  Four vertices are twelve
 * floats, kept in twelve lane-wise accumulators (lanes k, k+3, k+6, k+9
 * hold the same axis); with SSE the lanes are three vectors.  Both paths
 * compute (v < lo ? v : lo) per lane, so they give the same result. */
static void bbox_update(float *b, const float *v, uint32_t n)
{
    float lo[12], hi[12];
    uint32_t i = 0, k;
    for (k = 0; k < 12; k++) {
        lo[k] = b[k % 3];
        hi[k] = b[3 + k % 3];
    }
#ifdef __SSE__
    {
        __m128 l0 = _mm_loadu_ps(lo), l1 = _mm_loadu_ps(lo + 4), l2 = _mm_loadu_ps(lo + 8);
        __m128 h0 = _mm_loadu_ps(hi), h1 = _mm_loadu_ps(hi + 4), h2 = _mm_loadu_ps(hi + 8);
        for (; i + 4 <= n; i += 4, v += 12) {
            __m128 a = _mm_loadu_ps(v), c = _mm_loadu_ps(v + 4), d = _mm_loadu_ps(v + 8);
            l0 = _mm_min_ps(a, l0); h0 = _mm_max_ps(a, h0);
            l1 = _mm_min_ps(c, l1); h1 = _mm_max_ps(c, h1);
            l2 = _mm_min_ps(d, l2); h2 = _mm_max_ps(d, h2);
        }
        _mm_storeu_ps(lo, l0); _mm_storeu_ps(lo + 4, l1); _mm_storeu_ps(lo + 8, l2);
        _mm_storeu_ps(hi, h0); _mm_storeu_ps(hi + 4, h1); _mm_storeu_ps(hi + 8, h2);
    }
#endif
    for (; i + 4 <= n; i += 4, v += 12) {
        for (k = 0; k < 12; k++) {
            lo[k] = v[k] < lo[k] ? v[k] : lo[k];
            hi[k] = v[k] > hi[k] ? v[k] : hi[k];
        }
    }
    for (; i < n; i++, v += 3) {
        for (k = 0; k < 3; k++) {
            lo[k] = v[k] < lo[k] ? v[k] : lo[k];
            hi[k] = v[k] > hi[k] ? v[k] : hi[k];
        }
    }
    for (k = 0; k < 3; k++) {
        float l = lo[k], h = hi[k];
        uint32_t j;
        for (j = k + 3; j < 12; j += 3) {
            l = lo[j] < l ? lo[j] : l;
            h = hi[j] > h ? hi[j] : h;
        }
        b[k] = l;
        b[3 + k] = h;
    }
}

static char *format_problem(const lib3dsc_error *e)
{
    size_t n = lib3dsc_format_error(e, NULL, 0) + 1;
    char *s = (char *)malloc(n);
    if (s)
        lib3dsc_format_error(e, s, n);
    return s;
}

static lib3dsc_action info_event(void *user, const lib3dsc_event *ev)
{
    info *in = (info *)user;
    const lib3dsc_chunk *c = ev->chunk;
    switch (ev->type) {
    case LIB3DSC_EV_BEGIN:
        in->chunks++;
        if (c->depth == 0)
            in->root = c->id;
        if (!c->info) {
            in->unknown_chunks++;
            return LIB3DSC_SKIP; /* its bytes are not needed here */
        }
        switch (c->id) {
        case LIB3DSC_CHUNK_NAMED_OBJECT: in->objects++; break;
        case LIB3DSC_CHUNK_N_TRI_OBJECT: in->meshes++; break;
        case LIB3DSC_CHUNK_MAT_ENTRY: in->materials++; break;
        case LIB3DSC_CHUNK_N_CAMERA: in->cameras++; break;
        case LIB3DSC_CHUNK_N_DIRECT_LIGHT: in->lights++; break;
        case LIB3DSC_CHUNK_DL_SPOTLIGHT: in->spotlights++; break;
        default:
            if (c->id >= 0xB001 && c->id <= 0xB007)
                in->kf_nodes++;
            else if (lib3dsc_map_kind(c->id))
                in->maps++;
            break;
        }
        break;
    case LIB3DSC_EV_VALUE:
        switch (c->id) {
        case LIB3DSC_CHUNK_M3D_VERSION: in->has_version = 1; in->version = ev->u.value.u32; break;
        case LIB3DSC_CHUNK_MESH_VERSION: in->has_mesh_version = 1; in->mesh_version = ev->u.value.u32; break;
        case LIB3DSC_CHUNK_POINT_ARRAY: in->vertices += ev->u.value.count; break;
        case LIB3DSC_CHUNK_FACE_ARRAY: in->faces += ev->u.value.count; break;
        case LIB3DSC_CHUNK_TEX_VERTS: in->texcoords += ev->u.value.count; break;
        case LIB3DSC_CHUNK_KFSEG:
            in->has_frames = 1;
            in->frames[0] = ev->u.value.kfseg.start;
            in->frames[1] = ev->u.value.kfseg.end;
            break;
        default:
            if (c->info->layout == LIB3DSC_LAYOUT_TRACK)
                in->kf_keys += ev->u.value.track.count;
            break;
        }
        break;
    case LIB3DSC_EV_ARRAY:
        if (c->id == LIB3DSC_CHUNK_POINT_ARRAY) {
            const float *v = ev->u.array.data.f32;
            uint32_t n = ev->u.array.count;
            float *b = in->bbox;
            if (n && !in->has_bbox) {
                b[0] = b[3] = v[0];
                b[1] = b[4] = v[1];
                b[2] = b[5] = v[2];
                in->has_bbox = 1;
            }
            bbox_update(b, v, n);
        }
        break;
    case LIB3DSC_EV_WARNING:
        if (in->warning_count < MAX_LISTED_WARNINGS)
            in->warnings[in->warning_count] = format_problem(&ev->u.warning);
        in->warning_count++;
        break;
    default:
        break;
    }
    return LIB3DSC_CONTINUE;
}

static void json_string(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            printf("\\%c", ch);
        else if (ch < 0x20 || ch >= 0x7F)
            printf("\\u%04x", ch);
        else
            putchar(ch);
    }
    putchar('"');
}

static const char *root_name(uint16_t id)
{
    switch (id) {
    case LIB3DSC_CHUNK_M3DMAGIC: return "3ds";
    case LIB3DSC_CHUNK_CMAGIC: return "prj";
    case LIB3DSC_CHUNK_MLIBMAGIC: return "mli";
    default: return NULL;
    }
}

static int cmd_info(size_t chunk_size, int json, const char *path)
{
    run r;
    info in;
    char *err = NULL;
    unsigned long i;
    int rc;
    memset(&in, 0, sizeof in);
    memset(&r, 0, sizeof r);
    r.chunk_size = chunk_size;
    r.fn = info_event;
    r.user = &in;
    rc = feed_path(&r, path);
    if (rc)
        return rc;
    if (r.status < 0)
        err = format_problem(lib3dsc_last_error(&r.parser));
    if (json) {
        printf("{\"file\": ");
        json_string(path);
        printf(", \"ok\": %s, \"root\": ", r.status < 0 ? "false" : "true");
        if (root_name(in.root))
            json_string(root_name(in.root));
        else
            printf("null");
        if (in.has_version) printf(", \"version\": %lu", (unsigned long)in.version);
        else printf(", \"version\": null");
        if (in.has_mesh_version) printf(", \"mesh_version\": %lu", (unsigned long)in.mesh_version);
        else printf(", \"mesh_version\": null");
        printf(", \"objects\": %lu, \"meshes\": %lu, \"vertices\": %lu, \"faces\": %lu, "
               "\"texcoords\": %lu, \"materials\": %lu, \"maps\": %lu, \"cameras\": %lu, "
               "\"lights\": %lu, \"spotlights\": %lu, \"kf_nodes\": %lu, \"kf_keys\": %lu",
               in.objects, in.meshes, in.vertices, in.faces, in.texcoords, in.materials, in.maps,
               in.cameras, in.lights, in.spotlights, in.kf_nodes, in.kf_keys);
        if (in.has_frames) printf(", \"frames\": [%lu, %lu]", (unsigned long)in.frames[0], (unsigned long)in.frames[1]);
        else printf(", \"frames\": null");
        if (in.has_bbox)
            printf(", \"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]", in.bbox[0], in.bbox[1],
                   in.bbox[2], in.bbox[3], in.bbox[4], in.bbox[5]);
        else
            printf(", \"bbox\": null");
        printf(", \"chunks\": %lu, \"unknown_chunks\": %lu, \"warning_count\": %lu, \"warnings\": [",
               in.chunks, in.unknown_chunks, in.warning_count);
        for (i = 0; i < in.warning_count && i < MAX_LISTED_WARNINGS; i++) {
            if (i)
                printf(", ");
            json_string(in.warnings[i] ? in.warnings[i] : "?");
        }
        printf("]");
        if (err) {
            printf(", \"error\": ");
            json_string(err);
        }
        printf("}\n");
    } else {
        printf("file:        %s\n", path);
        printf("root:        %s\n", root_name(in.root) ? root_name(in.root) : "-");
        if (in.has_version) printf("version:     %lu\n", (unsigned long)in.version);
        if (in.has_mesh_version) printf("mesh version: %lu\n", (unsigned long)in.mesh_version);
        printf("objects:     %lu (%lu meshes, %lu cameras, %lu lights, %lu spotlights)\n",
               in.objects, in.meshes, in.cameras, in.lights, in.spotlights);
        printf("geometry:    %lu vertices, %lu faces, %lu texture coordinates\n", in.vertices,
               in.faces, in.texcoords);
        printf("materials:   %lu (%lu maps)\n", in.materials, in.maps);
        printf("keyframer:   %lu nodes, %lu keys", in.kf_nodes, in.kf_keys);
        if (in.has_frames)
            printf(", frames %lu..%lu", (unsigned long)in.frames[0], (unsigned long)in.frames[1]);
        printf("\n");
        if (in.has_bbox)
            printf("bbox:        %.9g %.9g %.9g .. %.9g %.9g %.9g\n", in.bbox[0], in.bbox[1],
                   in.bbox[2], in.bbox[3], in.bbox[4], in.bbox[5]);
        printf("chunks:      %lu (%lu unknown)\n", in.chunks, in.unknown_chunks);
        for (i = 0; i < in.warning_count && i < MAX_LISTED_WARNINGS; i++)
            printf("warning:     %s\n", in.warnings[i] ? in.warnings[i] : "?");
        if (in.warning_count > MAX_LISTED_WARNINGS)
            printf("warning:     ... %lu more\n", in.warning_count - MAX_LISTED_WARNINGS);
    }
    if (err)
        fprintf(stderr, "3dsc: %s: %s\n", path, err);
    for (i = 0; i < in.warning_count && i < MAX_LISTED_WARNINGS; i++)
        free(in.warnings[i]);
    free(err);
    return r.status < 0 ? EXIT_INVALID : 0;
}

/* ---- dump -------------------------------------------------------------- */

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
        char line[256];
        end_pending(d);
        lib3dsc_format_error(&ev->u.warning, line, sizeof line);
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

static int cmd_dump(size_t chunk_size, const char *path)
{
    run r;
    dumper d;
    int rc;
    memset(&r, 0, sizeof r);
    memset(&d, 0, sizeof d);
    r.chunk_size = chunk_size;
    r.fn = dump_event;
    r.user = &d;
    rc = feed_path(&r, path);
    end_pending(&d);
    if (rc)
        return rc;
    if (r.status < 0) {
        char line[256];
        lib3dsc_format_error(lib3dsc_last_error(&r.parser), line, sizeof line);
        printf("error: %s\n", line);
        fprintf(stderr, "3dsc: %s: %s\n", path, line);
        return EXIT_INVALID;
    }
    return 0;
}

/* ---- validate ---------------------------------------------------------- */

typedef struct validator {
    const char *path;
} validator;

static lib3dsc_action validate_event(void *user, const lib3dsc_event *ev)
{
    validator *v = (validator *)user;
    if (ev->type == LIB3DSC_EV_WARNING) {
        char line[256];
        lib3dsc_format_error(&ev->u.warning, line, sizeof line);
        printf("%s: %s (warning)\n", v->path, line);
    } else if (ev->type == LIB3DSC_EV_BEGIN && ev->chunk->info == NULL) {
        return LIB3DSC_SKIP;
    }
    return LIB3DSC_CONTINUE;
}

static int cmd_validate(size_t chunk_size, int strict, int argc, char **argv)
{
    int i, worst = 0;
    for (i = 0; i < argc; i++) {
        run r;
        validator v;
        int rc;
        memset(&r, 0, sizeof r);
        v.path = argv[i];
        r.chunk_size = chunk_size;
        r.strict = strict;
        r.fn = validate_event;
        r.user = &v;
        rc = feed_path(&r, argv[i]);
        if (rc) {
            worst = EXIT_USAGE;
            continue;
        }
        if (r.status < 0) {
            char line[256];
            lib3dsc_format_error(lib3dsc_last_error(&r.parser), line, sizeof line);
            printf("%s: %s\n", argv[i], line);
            if (worst < EXIT_INVALID)
                worst = EXIT_INVALID;
        }
    }
    return worst;
}

/* ---- main -------------------------------------------------------------- */

int main(int argc, char **argv)
{
    size_t chunk_size = 65536;
    int i = 1;
    const char *cmd;
    for (;;) {
        if (i < argc && strcmp(argv[i], "--chunk-size") == 0 && i + 1 < argc) {
            char *end;
            unsigned long v = strtoul(argv[i + 1], &end, 10);
            if (*end || v == 0 || argv[i + 1][0] == '-')
                return usage();
            chunk_size = v;
            i += 2;
        } else if (i < argc && strncmp(argv[i], "--chunk-size=", 13) == 0) {
            char *end;
            unsigned long v = strtoul(argv[i] + 13, &end, 10);
            if (*end || v == 0)
                return usage();
            chunk_size = v;
            i++;
        } else {
            break;
        }
    }
    if (i >= argc)
        return usage();
    cmd = argv[i++];
    if (strcmp(cmd, "convert") == 0)
        return lib3dsc_tool_convert(argv[0], argc - i, argv + i);
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) {
        fputs(usage_text, stdout);
        return 0;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("3dsc %d.%d.%d\n", LIB3DSC_VERSION_MAJOR, LIB3DSC_VERSION_MINOR, LIB3DSC_VERSION_PATCH);
        return 0;
    }
    {
        /* options after the command, before and among the files */
        int json = 0, strict = 0, patch = 0, nfiles = 0, j;
        char **files = argv + i;
        for (j = i; j < argc; j++) {
            if (strcmp(argv[j], "--json") == 0 && strcmp(cmd, "info") == 0)
                json = 1;
            else if (strcmp(argv[j], "--strict") == 0 && (strcmp(cmd, "validate") == 0 || strcmp(cmd, "copy") == 0))
                strict = 1;
            else if (strcmp(argv[j], "--patch") == 0 && strcmp(cmd, "copy") == 0)
                patch = 1;
            else if (strcmp(argv[j], "--chunk-size") == 0 && j + 1 < argc) {
                char *end;
                unsigned long v = strtoul(argv[j + 1], &end, 10);
                if (*end || v == 0 || argv[j + 1][0] == '-')
                    return usage();
                chunk_size = v;
                j++;
            } else if (argv[j][0] == '-' && argv[j][1] != 0)
                return usage();
            else
                files[nfiles++] = argv[j];
        }
        if (strcmp(cmd, "info") == 0 && nfiles == 1)
            return cmd_info(chunk_size, json, files[0]);
        if (strcmp(cmd, "dump") == 0 && nfiles == 1)
            return cmd_dump(chunk_size, files[0]);
        if (strcmp(cmd, "validate") == 0 && nfiles >= 1)
            return cmd_validate(chunk_size, strict, nfiles, files);
        if (strcmp(cmd, "copy") == 0 && nfiles == 2)
            return cmd_copy(chunk_size, strict, patch, files[0], files[1]);
    }
    return usage();
}
