/* SPDX-License-Identifier: BSD-3-Clause */
/* 3dsc info: the library's info record (lib3dsc_info: the summary, the
 * drawn counts, the first warnings' texts) as text or JSON. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "json.h"

static lib3dsc_action info_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_info_event((lib3dsc_info *)user, ev);
}

static void print_json(const lib3dsc_info *in, const char *path, int ok, const char *err)
{
    const lib3dsc_summary *s = &in->summary;
    size_t i;
    printf("{\"file\": ");
    json_string(path);
    printf(", \"ok\": %s, \"root\": ", ok ? "true" : "false");
    if (lib3dsc_root_name(s->root))
        json_string(lib3dsc_root_name(s->root));
    else
        printf("null");
    if (s->has_version) printf(", \"version\": %lu", (unsigned long)s->version);
    else printf(", \"version\": null");
    if (s->has_mesh_version) printf(", \"mesh_version\": %lu", (unsigned long)s->mesh_version);
    else printf(", \"mesh_version\": null");
    printf(", \"objects\": %llu, \"meshes\": %llu, \"vertices\": %llu, \"faces\": %llu, "
           "\"texcoords\": %llu, \"materials\": %llu, \"maps\": %llu, \"cameras\": %llu, "
           "\"lights\": %llu, \"spotlights\": %llu, \"kf_nodes\": %llu, \"kf_keys\": %llu",
           (unsigned long long)s->objects, (unsigned long long)s->meshes,
           (unsigned long long)s->vertices, (unsigned long long)s->faces,
           (unsigned long long)s->texcoords, (unsigned long long)s->materials,
           (unsigned long long)s->maps, (unsigned long long)s->cameras,
           (unsigned long long)s->lights, (unsigned long long)s->spotlights,
           (unsigned long long)s->kf_nodes, (unsigned long long)s->kf_keys);
    if (s->has_frames) printf(", \"frames\": [%lu, %lu]", (unsigned long)s->frames[0], (unsigned long)s->frames[1]);
    else printf(", \"frames\": null");
    if (s->has_bbox)
        printf(", \"bbox\": [%.9g, %.9g, %.9g, %.9g, %.9g, %.9g]", s->bbox[0], s->bbox[1],
               s->bbox[2], s->bbox[3], s->bbox[4], s->bbox[5]);
    else
        printf(", \"bbox\": null");
    if (!in->drawn_known)
        printf(", \"drawn_nodes\": null, \"drawn_vertices\": null, \"drawn_faces\": null");
    else
        printf(", \"drawn_nodes\": %llu, \"drawn_vertices\": %llu, \"drawn_faces\": %llu",
               (unsigned long long)in->drawn_nodes, (unsigned long long)in->drawn_vertices,
               (unsigned long long)in->drawn_faces);
    if (in->has_current_frame)
        printf(", \"current_frame\": %.9g, \"current_frame_raw\": %lu, \"current_frame_in_ticks\": %s",
               in->current_frame, (unsigned long)in->current_frame_raw,
               in->current_frame_in_ticks ? "true" : "false");
    else
        printf(", \"current_frame\": null, \"current_frame_raw\": null, \"current_frame_in_ticks\": false");
    printf(", \"chunks\": %llu, \"unknown_chunks\": %llu, \"warning_count\": %llu, \"warnings\": [",
           (unsigned long long)s->chunks, (unsigned long long)s->unknown_chunks,
           (unsigned long long)s->warnings);
    for (i = 0; i < in->warnings_kept; i++) {
        if (i)
            printf(", ");
        json_string(lib3dsc_info_warning(in, i));
    }
    printf("]");
    if (err) {
        printf(", \"error\": ");
        json_string(err);
    }
    printf("}\n");
}

static void print_text(const lib3dsc_info *in, const char *path)
{
    const lib3dsc_summary *s = &in->summary;
    size_t i;
    printf("file:        %s\n", path);
    printf("root:        %s\n", lib3dsc_root_name(s->root) ? lib3dsc_root_name(s->root) : "-");
    if (s->has_version) printf("version:     %lu\n", (unsigned long)s->version);
    if (s->has_mesh_version) printf("mesh version: %lu\n", (unsigned long)s->mesh_version);
    printf("objects:     %llu (%llu meshes, %llu cameras, %llu lights, %llu spotlights)\n",
           (unsigned long long)s->objects, (unsigned long long)s->meshes,
           (unsigned long long)s->cameras, (unsigned long long)s->lights,
           (unsigned long long)s->spotlights);
    printf("geometry:    %llu vertices, %llu faces, %llu texture coordinates\n",
           (unsigned long long)s->vertices, (unsigned long long)s->faces,
           (unsigned long long)s->texcoords);
    printf("materials:   %llu (%llu maps)\n", (unsigned long long)s->materials,
           (unsigned long long)s->maps);
    printf("keyframer:   %llu nodes, %llu keys", (unsigned long long)s->kf_nodes,
           (unsigned long long)s->kf_keys);
    if (s->has_frames)
        printf(", frames %lu..%lu", (unsigned long)s->frames[0], (unsigned long)s->frames[1]);
    if (in->has_current_frame)
        printf(", current frame %.9g (stored %lu%s)", in->current_frame, (unsigned long)in->current_frame_raw,
               in->current_frame_in_ticks ? ", in ticks" : "");
    printf("\n");
    if (!in->drawn_known)
        printf("drawn:       unknown (out of memory)\n");
    else
        printf("drawn:       %llu nodes, %llu vertices, %llu faces (at the segment start)\n",
               (unsigned long long)in->drawn_nodes, (unsigned long long)in->drawn_vertices,
               (unsigned long long)in->drawn_faces);
    if (s->has_bbox)
        printf("bbox:        %.9g %.9g %.9g .. %.9g %.9g %.9g\n", s->bbox[0], s->bbox[1],
               s->bbox[2], s->bbox[3], s->bbox[4], s->bbox[5]);
    printf("chunks:      %llu (%llu unknown)\n", (unsigned long long)s->chunks,
           (unsigned long long)s->unknown_chunks);
    for (i = 0; i < in->warnings_kept; i++)
        printf("warning:     %s\n", lib3dsc_info_warning(in, i));
    if (s->warnings > in->warnings_kept)
        printf("warning:     ... %llu more\n", (unsigned long long)(s->warnings - in->warnings_kept));
}

int cmd_info(const feed_options *opt, int json, const char *path)
{
    lib3dsc_info in;
    lib3dsc_parser p;
    lib3dsc_status status;
    char err[PROBLEM_MAX];
    int rc;
    lib3dsc_info_init(&in, grow_memory, NULL);
    rc = feed_path(opt, path, info_event, &in, &p, &status);
    if (rc) {
        lib3dsc_info_free(&in);
        return rc;
    }
    lib3dsc_info_end(&in);
    if (status < 0)
        problem_text(lib3dsc_last_error(&p), err);
    if (json)
        print_json(&in, path, status >= 0, status < 0 ? err : NULL);
    else
        print_text(&in, path);
    if (status < 0)
        fprintf(stderr, "3dsc: %s: %s\n", path, err);
    lib3dsc_info_free(&in);
    return status < 0 ? EXIT_INVALID : 0;
}
