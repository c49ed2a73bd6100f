/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * write_scene: write a small 3DS scene from scratch to standard output.
 *
 *   write_scene > scene.3ds        (or | anything: the output never seeks)
 *
 * The scene: a textured, smoothed box with two materials, a camera, an omni
 * light, a spotlight, and a keyframer section that moves and turns the box
 * and flies the camera.
 *
 * Lengths come first in a 3DS chunk, and a pipe cannot seek back, so the
 * scene is written twice: once into a writer that only records every
 * chunk's length (a length plan), then for real with the plan replayed.
 * Writer errors are sticky: once a call fails every later one returns the
 * same error, so the code below checks the status only at the end.
 */
#include <stdio.h>
#include <string.h>

#include "lib3dsc/lib3dsc.h"

#define FRAMES 100u

/* ---- small helpers over the writer -------------------------------------- */

static void begin(lib3dsc_writer *w, uint16_t id)
{
    lib3dsc_write_begin(w, id, LIB3DSC_LENGTH_PATCH); /* length from the plan */
}

static void end(lib3dsc_writer *w)
{
    lib3dsc_write_end(w);
}

static void put_u32(lib3dsc_writer *w, uint16_t id, uint32_t value)
{
    lib3dsc_value v;
    v.u32 = value;
    lib3dsc_write_chunk(w, id, &v);
}

static void put_str(lib3dsc_writer *w, uint16_t id, const char *s)
{
    lib3dsc_value v;
    v.str = s;
    lib3dsc_write_chunk(w, id, &v);
}

/* A colour chunk (material colours, light colour) holding COLOR_F. */
static void put_color(lib3dsc_writer *w, uint16_t id, float r, float g, float b)
{
    lib3dsc_value v;
    v.color_f[0] = r, v.color_f[1] = g, v.color_f[2] = b;
    if (id != LIB3DSC_CHUNK_COLOR_F)
        begin(w, id);
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_COLOR_F, &v);
    if (id != LIB3DSC_CHUNK_COLOR_F)
        end(w);
}

static void put_percent(lib3dsc_writer *w, uint16_t id, unsigned percent)
{
    lib3dsc_value v;
    v.u16 = (uint16_t)percent;
    begin(w, id);
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_INT_PERCENTAGE, &v);
    end(w);
}

static void put_track(lib3dsc_writer *w, uint16_t id, const lib3dsc_key *keys, uint32_t n)
{
    lib3dsc_value v;
    lib3dsc_array a;
    memset(&v, 0, sizeof v);
    memset(&a, 0, sizeof a);
    v.track.flags = 0; /* single play, no loop */
    v.track.count = n;
    a.count = n;
    a.data.keys = keys;
    begin(w, id);
    lib3dsc_write_value(w, &v);
    lib3dsc_write_array(w, &a);
    end(w);
}

/* A key without spline data: a position or scale (x y z), a rotation
 * (angle in radians, then the axis), or a single value in a. */
static lib3dsc_key key(uint32_t frame, float a, float b, float c, float d)
{
    lib3dsc_key k;
    memset(&k, 0, sizeof k);
    k.frame = frame;
    k.value[0] = a, k.value[1] = b, k.value[2] = c, k.value[3] = d;
    return k;
}

static void put_one_key(lib3dsc_writer *w, uint16_t id, lib3dsc_key k)
{
    put_track(w, id, &k, 1);
}

static void node_header(lib3dsc_writer *w, uint16_t node_id, const char *name, uint16_t parent)
{
    lib3dsc_value v;
    v.u16 = node_id;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_NODE_ID, &v);
    v.node_hdr.name = name;
    v.node_hdr.flags1 = 0;
    v.node_hdr.flags2 = 0;
    v.node_hdr.parent = parent;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_NODE_HDR, &v);
}

/* ---- the scene ------------------------------------------------------------ */

/* Opens a material with its name and three colours (rgb each). */
static void begin_material(lib3dsc_writer *w, const char *name, const float colors[3][3])
{
    static const uint16_t ids[3] = { LIB3DSC_CHUNK_MAT_AMBIENT, LIB3DSC_CHUNK_MAT_DIFFUSE, LIB3DSC_CHUNK_MAT_SPECULAR };
    int i;
    begin(w, LIB3DSC_CHUNK_MAT_ENTRY);
    put_str(w, LIB3DSC_CHUNK_MAT_NAME, name);
    for (i = 0; i < 3; i++)
        put_color(w, ids[i], colors[i][0], colors[i][1], colors[i][2]);
}

static void write_materials(lib3dsc_writer *w)
{
    static const float brick[3][3] = { { 0.2f, 0.1f, 0.05f }, { 0.75f, 0.25f, 0.125f }, { 0.5f, 0.5f, 0.5f } };
    static const float glass[3][3] = { { 0.1f, 0.1f, 0.125f }, { 0.5f, 0.75f, 0.875f }, { 1.0f, 1.0f, 1.0f } };
    lib3dsc_value v;
    begin_material(w, "Brick", brick);
    put_percent(w, LIB3DSC_CHUNK_MAT_SHININESS, 40);
    begin(w, LIB3DSC_CHUNK_MAT_TEXMAP);
    v.u16 = 100;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_INT_PERCENTAGE, &v);
    put_str(w, LIB3DSC_CHUNK_MAT_MAPNAME, "brick.png");
    v.f32 = 2.0f;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MAT_MAP_USCALE, &v);
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MAT_MAP_VSCALE, &v);
    end(w);
    end(w);

    begin_material(w, "Glass", glass);
    put_percent(w, LIB3DSC_CHUNK_MAT_TRANSPARENCY, 50);
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MAT_TWO_SIDE, NULL);
    end(w);
}

/* A unit box centred on the origin: 6 sides of 4 vertices each (so every
 * side has its own UVs), 12 triangles, one smoothing group per side. */
static void write_box(lib3dsc_writer *w)
{
    static const char *const materials[2] = { "Brick", "Glass" };
    /* per side: outward axis and the two in-plane axes */
    static const int side_axes[6][3] = {
        { 0, 1, 2 }, { 0, 2, 1 }, { 1, 2, 0 }, { 1, 0, 2 }, { 2, 0, 1 }, { 2, 1, 0 },
    };
    static const float corner_uv[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    float xyz[24 * 3], uv[24 * 2];
    uint32_t faces[12 * 3], smoothing[12];
    uint16_t face_materials[12];
    static uint32_t scratch[24 + 2 + 65535]; /* lib3dsc_mesh_scratch_size */
    lib3dsc_mesh m;
    int s, c;
    for (s = 0; s < 6; s++) {
        float sign = (s % 2) ? -0.5f : 0.5f;
        for (c = 0; c < 4; c++) {
            float *p = xyz + 3 * (4 * s + c);
            p[side_axes[s][0]] = sign;
            p[side_axes[s][1]] = corner_uv[c][0] - 0.5f;
            p[side_axes[s][2]] = corner_uv[c][1] - 0.5f;
            uv[2 * (4 * s + c)] = corner_uv[c][0];
            uv[2 * (4 * s + c) + 1] = corner_uv[c][1];
        }
        faces[6 * s] = 4u * (uint32_t)s, faces[6 * s + 1] = 4u * (uint32_t)s + 1, faces[6 * s + 2] = 4u * (uint32_t)s + 2;
        faces[6 * s + 3] = 4u * (uint32_t)s, faces[6 * s + 4] = 4u * (uint32_t)s + 2, faces[6 * s + 5] = 4u * (uint32_t)s + 3;
        smoothing[2 * s] = smoothing[2 * s + 1] = 1u << s;
        /* the sides are brick, top and bottom (z) glass */
        face_materials[2 * s] = face_materials[2 * s + 1] = (uint16_t)(s >= 4 ? 1 : 0);
    }
    memset(&m, 0, sizeof m);
    m.name = "Box";
    m.vertex_count = 24, m.vertices = xyz, m.uvs = uv;
    m.face_count = 12, m.faces = faces, m.smoothing = smoothing;
    m.face_materials = face_materials, m.material_names = materials, m.material_count = 2;
    lib3dsc_write_mesh(w, &m, scratch, sizeof scratch);
}

/* Opens a light object (4000 / 4600) with its position and colour; the
 * caller adds a spotlight chunk if any and closes both. */
static void begin_light(lib3dsc_writer *w, const char *name, float x, float y, float z, float r, float g, float b)
{
    lib3dsc_value v;
    begin(w, LIB3DSC_CHUNK_NAMED_OBJECT);
    v.str = name;
    lib3dsc_write_value(w, &v);
    v.light.pos[0] = x, v.light.pos[1] = y, v.light.pos[2] = z;
    begin(w, LIB3DSC_CHUNK_N_DIRECT_LIGHT);
    lib3dsc_write_value(w, &v);
    put_color(w, LIB3DSC_CHUNK_COLOR_F, r, g, b);
}

static void write_camera_and_lights(lib3dsc_writer *w)
{
    lib3dsc_value v;
    begin(w, LIB3DSC_CHUNK_NAMED_OBJECT);
    v.str = "Camera01";
    lib3dsc_write_value(w, &v);
    v.camera.pos[0] = 10, v.camera.pos[1] = -12, v.camera.pos[2] = 8;
    v.camera.target[0] = 0, v.camera.target[1] = 0, v.camera.target[2] = 0;
    v.camera.roll = 0, v.camera.lens = 35;
    begin(w, LIB3DSC_CHUNK_N_CAMERA);
    lib3dsc_write_value(w, &v);
    end(w);
    end(w);

    begin_light(w, "Omni01", 5, 5, 10, 1.0f, 0.875f, 0.75f);
    end(w);
    end(w);

    begin_light(w, "Spot01", -6, 4, 9, 1.0f, 1.0f, 1.0f);
    v.spot.target[0] = 0, v.spot.target[1] = 0, v.spot.target[2] = 0;
    v.spot.hotspot = 30, v.spot.falloff = 45;
    begin(w, LIB3DSC_CHUNK_DL_SPOTLIGHT);
    lib3dsc_write_value(w, &v);
    end(w);
    end(w);
    end(w);
}

static void write_keyframer(lib3dsc_writer *w)
{
    lib3dsc_value v;
    lib3dsc_key keys[3];
    begin(w, LIB3DSC_CHUNK_KFDATA);
    v.kfhdr.revision = 5;
    v.kfhdr.name = "write_scene";
    v.kfhdr.anim_length = FRAMES;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_KFHDR, &v);
    v.kfseg.start = 0, v.kfseg.end = FRAMES;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_KFSEG, &v);
    put_u32(w, LIB3DSC_CHUNK_KFCURTIME, 0);

    /* the box rises and turns a quarter round the z axis */
    begin(w, LIB3DSC_CHUNK_OBJECT_NODE_TAG);
    node_header(w, 0, "Box", 0xFFFF);
    v.vec[0] = v.vec[1] = v.vec[2] = 0;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_PIVOT, &v);
    keys[0] = key(0, 0, 0, 0, 0), keys[1] = key(FRAMES, 0, 0, 2, 0);
    put_track(w, LIB3DSC_CHUNK_POS_TRACK_TAG, keys, 2);
    /* rotation keys: angle (rad) and axis, each relative to the previous key */
    keys[0] = key(0, 0, 0, 0, 1), keys[1] = key(FRAMES, 1.5707964f, 0, 0, 1);
    put_track(w, LIB3DSC_CHUNK_ROT_TRACK_TAG, keys, 2);
    put_one_key(w, LIB3DSC_CHUNK_SCL_TRACK_TAG, key(0, 1, 1, 1, 0));
    end(w);

    /* the camera flies round; its target stays on the box */
    begin(w, LIB3DSC_CHUNK_CAMERA_NODE_TAG);
    node_header(w, 1, "Camera01", 0xFFFF);
    keys[0] = key(0, 10, -12, 8, 0), keys[1] = key(FRAMES / 2, 12, 10, 8, 0), keys[2] = key(FRAMES, -10, 12, 8, 0);
    put_track(w, LIB3DSC_CHUNK_POS_TRACK_TAG, keys, 3);
    put_one_key(w, LIB3DSC_CHUNK_FOV_TRACK_TAG, key(0, 45, 0, 0, 0));
    put_one_key(w, LIB3DSC_CHUNK_ROLL_TRACK_TAG, key(0, 0, 0, 0, 0));
    end(w);
    begin(w, LIB3DSC_CHUNK_TARGET_NODE_TAG);
    node_header(w, 2, "Camera01", 0xFFFF);
    put_one_key(w, LIB3DSC_CHUNK_POS_TRACK_TAG, key(0, 0, 0, 0, 0));
    end(w);
    end(w);
}

static void write_scene(lib3dsc_writer *w)
{
    lib3dsc_value v;
    begin(w, LIB3DSC_CHUNK_M3DMAGIC);
    put_u32(w, LIB3DSC_CHUNK_M3D_VERSION, 3); /* strict readers want 0002 and 3D3E */
    begin(w, LIB3DSC_CHUNK_MDATA);
    put_u32(w, LIB3DSC_CHUNK_MESH_VERSION, 3);
    v.f32 = 1.0f;
    lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MASTER_SCALE, &v);
    write_materials(w);
    write_box(w);
    write_camera_and_lights(w);
    end(w);
    write_keyframer(w);
    end(w);
}

static int discard(void *ctx, const void *data, size_t n)
{
    (void)ctx, (void)data, (void)n;
    return 0;
}

static int to_stdout(void *ctx, const void *data, size_t n)
{
    return fwrite(data, 1, n, (FILE *)ctx) == n ? 0 : -1;
}

int main(void)
{
    static uint32_t plan[256];
    lib3dsc_writer w;
    char msg[256];

    /* pass 1: lengths only */
    lib3dsc_writer_init(&w, discard, NULL, NULL);
    lib3dsc_writer_plan(&w, LIB3DSC_PLAN_RECORD, plan, 256);
    write_scene(&w);
    if (lib3dsc_writer_error(&w)->code != LIB3DSC_OK)
        goto failed;

    /* pass 2: the same calls, into a sink that cannot seek */
    lib3dsc_writer_init(&w, to_stdout, NULL, stdout);
    lib3dsc_writer_plan(&w, LIB3DSC_PLAN_REPLAY, plan, 256);
    write_scene(&w);
    if (lib3dsc_writer_error(&w)->code != LIB3DSC_OK)
        goto failed;
    if (fflush(stdout) != 0) {
        fputs("write_scene: cannot write standard output\n", stderr);
        return 1;
    }
    fprintf(stderr, "write_scene: %lu bytes\n", (unsigned long)lib3dsc_writer_offset(&w));
    return 0;

failed:
    lib3dsc_format_error(lib3dsc_writer_error(&w), msg, sizeof msg);
    fprintf(stderr, "write_scene: %s\n", msg);
    return 1;
}
