/* SPDX-License-Identifier: BSD-3-Clause */
/* probe_lib3ds_eval: lib3ds 1.3's keyframer evaluation of a file, for the
 * differential test of the scene layer's keyframer (test-only peer).
 *
 *   probe_lib3ds_eval FILE FRAME...
 *
 * For each frame, after lib3ds_file_eval, one line per node:
 *   node FRAME ID TYPE m00 m01 m02 m03 m10 ... m33 NAME
 * (the node matrix row by row; NAME is the rest of the line); for a camera
 * node its FOV and roll, for a light node (omni or spot) its colour, hotspot
 * and falloff, as lib3ds evaluates their tracks (0 for a track it lacks):
 *   camera FRAME ID fov roll NAME
 *   light FRAME ID r g b hotspot falloff NAME
 * and, for an
 * object node whether lib3ds hides it (its hide track):
 *   hide FRAME ID 0|1 NAME
 * and, for one that names a mesh, the bounds of its vertices drawn at
 * node matrix * T(-pivot) * inverse(mesh matrix), as 3dsplay draws them (the
 * morph track's object instead, where lib3ds's evaluation names a mesh of
 * the same vertex count):
 *   draw FRAME ID VERTICES minx miny minz maxx maxy maxz NAME
 * then one line for the whole drawn scene: the object nodes that draw a mesh
 * and are not hidden, plus every mesh no object node names (as stored), with
 * their vertex and face counts and the bounds of all their drawn vertices:
 *   scene FRAME NODES VERTICES FACES minx miny minz maxx maxy maxz
 * (bounds 0 when nothing is drawn). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lib3ds/file.h>
#include <lib3ds/matrix.h>
#include <lib3ds/mesh.h>
#include <lib3ds/node.h>
#include <lib3ds/vector.h>

/* What the scene line sums up. */
typedef struct {
    unsigned long nodes, vertices, faces;
    Lib3dsVector lo, hi;
} Drawn;

static void drawn_add(Drawn *d, const Lib3dsVector p)
{
    int k;
    for (k = 0; k < 3; k++) {
        if (d->vertices == 0 || p[k] < d->lo[k])
            d->lo[k] = p[k];
        if (d->vertices == 0 || p[k] > d->hi[k])
            d->hi[k] = p[k];
    }
}

static void print_draw(Lib3dsFile *f, Lib3dsNode *n, double frame, Drawn *d)
{
    Lib3dsMesh *mesh;
    Lib3dsMatrix inv, m;
    Lib3dsVector lo = {0, 0, 0}, hi = {0, 0, 0}, p;
    Lib3dsDword i;
    int k;
    if (n->type != LIB3DS_OBJECT_NODE || strcmp(n->name, "$$$DUMMY") == 0)
        return;
    mesh = lib3ds_file_mesh_by_name(f, n->name);
    printf("hide %.9g %u %d %s\n", frame, (unsigned)n->node_id, n->data.object.hide ? 1 : 0, n->name);
    /* The morph track's object, where lib3ds's evaluation names one of the
     * node's vertex count (the drawing rule of lib3dsc/placement.hpp). */
    if (mesh && n->data.object.morph[0]) {
        Lib3dsMesh *target = lib3ds_file_mesh_by_name(f, n->data.object.morph);
        if (target && target->points == mesh->points)
            mesh = target;
    }
    if (mesh && !n->data.object.hide) {
        d->nodes++;
        d->faces += mesh->faces;
    }
    if (!mesh || mesh->points == 0)
        return;
    lib3ds_matrix_copy(inv, mesh->matrix);
    lib3ds_matrix_inv(inv);
    lib3ds_matrix_copy(m, n->matrix);
    lib3ds_matrix_translate_xyz(m, -n->data.object.pivot[0], -n->data.object.pivot[1], -n->data.object.pivot[2]);
    lib3ds_matrix_mult(m, inv);
    for (i = 0; i < mesh->points; i++) {
        lib3ds_vector_transform(p, m, mesh->pointL[i].pos);
        if (!n->data.object.hide) {
            drawn_add(d, p);
            d->vertices++;
        }
        for (k = 0; k < 3; k++) {
            if (i == 0 || p[k] < lo[k])
                lo[k] = p[k];
            if (i == 0 || p[k] > hi[k])
                hi[k] = p[k];
        }
    }
    printf("draw %.9g %u %lu %.9g %.9g %.9g %.9g %.9g %.9g %s\n", frame, (unsigned)n->node_id,
           (unsigned long)mesh->points, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], n->name);
}

/* Whether an object node anywhere in the tree names the mesh. */
static int named_by_node(Lib3dsNode *n, const char *name)
{
    for (; n; n = n->next)
        if ((n->type == LIB3DS_OBJECT_NODE && strcmp(n->name, name) == 0) || named_by_node(n->childs, name))
            return 1;
    return 0;
}

static void print_scene(Lib3dsFile *f, double frame, Drawn *d)
{
    Lib3dsMesh *mesh;
    Lib3dsDword i;
    for (mesh = f->meshes; mesh; mesh = mesh->next) {
        if (named_by_node(f->nodes, mesh->name))
            continue;
        for (i = 0; i < mesh->points; i++) {
            drawn_add(d, mesh->pointL[i].pos);
            d->vertices++;
        }
        d->faces += mesh->faces;
    }
    printf("scene %.9g %lu %lu %lu %.9g %.9g %.9g %.9g %.9g %.9g\n", frame, d->nodes, d->vertices, d->faces,
           d->lo[0], d->lo[1], d->lo[2], d->hi[0], d->hi[1], d->hi[2]);
}

static void print_nodes(Lib3dsFile *f, Lib3dsNode *n, double frame, Drawn *d)
{
    int r, c;
    for (; n; n = n->next) {
        printf("node %.9g %u %d", frame, (unsigned)n->node_id, (int)n->type);
        for (r = 0; r < 4; r++)
            for (c = 0; c < 4; c++)
                printf(" %.9g", n->matrix[c][r]);   /* lib3ds: matrix[column][row] */
        printf(" %s\n", n->name);
        if (n->type == LIB3DS_CAMERA_NODE)
            printf("camera %.9g %u %.9g %.9g %s\n", frame, (unsigned)n->node_id, n->data.camera.fov,
                   n->data.camera.roll, n->name);
        if (n->type == LIB3DS_LIGHT_NODE)
            printf("light %.9g %u %.9g %.9g %.9g %.9g %.9g %s\n", frame, (unsigned)n->node_id, n->data.light.col[0],
                   n->data.light.col[1], n->data.light.col[2], n->data.light.hotspot, n->data.light.falloff, n->name);
        print_draw(f, n, frame, d);
        print_nodes(f, n->childs, frame, d);
    }
}

int main(int argc, char **argv)
{
    Lib3dsFile *f;
    int i;
    if (argc < 3) {
        fputs("usage: probe_lib3ds_eval FILE FRAME...\n", stderr);
        return 2;
    }
    if (!(f = lib3ds_file_load(argv[1]))) {
        fprintf(stderr, "probe_lib3ds_eval: %s: lib3ds_file_load failed\n", argv[1]);
        return 1;
    }
    for (i = 2; i < argc; i++) {
        double frame = atof(argv[i]);
        Drawn d;
        memset(&d, 0, sizeof d);
        lib3ds_file_eval(f, (Lib3dsFloat)frame);
        print_nodes(f, f->nodes, frame, &d);
        print_scene(f, frame, &d);
    }
    lib3ds_file_free(f);
    return 0;
}
