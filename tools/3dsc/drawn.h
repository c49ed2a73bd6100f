/* SPDX-License-Identifier: BSD-3-Clause */
/* What the keyframer draws at the segment start, counted from the events
 * for 3dsc info: object nodes (0xB002, not $$$DUMMY) whose name is a mesh's
 * (the first mesh of that name) and that are not hidden there, each
 * counting its mesh's vertices and faces (instances count once per node),
 * plus every mesh no object node names, counted as stored.  A file without
 * keyframer nodes draws every mesh.  The scene layer's Placer agrees.
 *
 * Hidden at the segment start: the node's last hide track (0xB029) has an
 * odd number of key frames at or before it (each key toggles; a key on the
 * same frame as the one before it replaces it).  The segment start is KFSEG's
 * as known when the hide track arrives (KFSEG precedes the nodes in files
 * as 3D Studio writes them), else 0.  Morph tracks are not followed: a node
 * counts its own mesh.
 *
 * Memory: one record per mesh and per node (its name and a few counts),
 * grown with realloc; never anything per vertex or face. */
#ifndef LIB3DSC_TOOL_DRAWN_H
#define LIB3DSC_TOOL_DRAWN_H

#include <lib3dsc/lib3dsc.h>

typedef struct drawn_mesh {
    char *name;
    uint64_t vertices, faces;
} drawn_mesh;

typedef struct drawn_node {
    char *name;
    int draws;                  /* an object node, not $$$DUMMY */
    int hidden;                 /* hidden at the segment start */
} drawn_node;

typedef struct drawn {
    drawn_mesh *meshes;
    size_t mesh_count, mesh_room;
    drawn_node *nodes;
    size_t node_count, node_room;
    int failed;                 /* out of memory: the counts are unknown */
    /* while reading */
    char object[LIB3DSC_SCRATCH_SIZE];   /* the last NAMED_OBJECT's name */
    int in_node, in_hide;
    uint32_t segment_start;
    unsigned long toggles;
    int have_last_frame;
    uint32_t last_frame;
    /* KFCURTIME, and the segment's end to read it */
    int has_current, has_segment;
    uint32_t current_raw, segment_end;
} drawn;

typedef struct drawn_totals {
    uint64_t nodes, vertices, faces;
} drawn_totals;

void drawn_init(drawn *d);
void drawn_event(drawn *d, const lib3dsc_event *ev);
/* The totals (0 on failure: check d->failed). */
drawn_totals drawn_count(const drawn *d);
/* KFCURTIME in frames: 3ds Max writes it in ticks (160 per frame), seen as
 * a multiple of 160 past the segment's end (the scene layer's
 * Keyframer::current_frame() reads it the same way).  Returns 0 when the
 * file has none; *ticks says whether it was read as ticks. */
int drawn_current_frame(const drawn *d, double *frame, int *ticks);
void drawn_free(drawn *d);

#endif
