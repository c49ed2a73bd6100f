/* SPDX-License-Identifier: BSD-3-Clause */
/* 3dsc: inspect and copy 3D Studio files with lib3dsc.  This file reads
 * the command line and hands over to the command (commands.h). */
#include <stdio.h>
#include <string.h>

#include "commands.h"

static const char usage_text[] =
    "usage: 3dsc [--chunk-size N] COMMAND [OPTIONS] FILE...\n"
    "  info [--json] FILE           summary of the file\n"
    "  dump FILE                    chunk tree with decoded values\n"
    "  validate [--strict] FILE...  check files; exit 1 if any is invalid\n"
    "  copy [--strict] IN OUT       IN into OUT byte for byte, if the parser takes\n"
    "                               it (IN and OUT may be -)\n"
    "  repair [--patch] IN OUT      re-encode IN into OUT through the writer (OUT\n"
    "                               may be -); a damaged IN is repaired (OUT must\n"
    "                               then be a file); also copy --repair\n"
    "  convert [--no-normals] [--strict] [--frame F | --as-stored] IN OUT\n"
    "                               write IN with VTK's writers, chosen by OUT's\n"
    "                               extension (runs 3dsc-convert, built with VTK);\n"
    "                               placed by the keyframer (at frame F) unless\n"
    "                               --as-stored\n"
    "  convert [--frame F] [--strict] [--texture-path DIR]... IN OUT.gltf|OUT.glb\n"
    "                               write IN as glTF 2.0 (runs 3dsc-gltf, built with\n"
    "                               the scene layer): node tree, instances,\n"
    "                               materials, textures, cameras, lights, animation\n"
    "  convert [OPTIONS] IN.obj|IN.gltf|IN.glb OUT.3ds\n"
    "                               make a 3DS file: .obj runs 3dsc-obj, .gltf and\n"
    "                               .glb 3dsc-gltf (3dsc-obj --help for its options)\n"
    "FILE may be - for standard input.  --chunk-size N sets the size of the\n"
    "pieces fed to the parser (default 65536); the output does not depend on it.\n";

static int usage(void)
{
    fputs(usage_text, stderr);
    return EXIT_USAGE;
}

/* --chunk-size N or --chunk-size=N at argv[*i]: 1 when taken (*i moved past
 * it), 0 when argv[*i] is something else, -1 when its value is bad. */
static int take_chunk_size(int argc, char **argv, int *i, size_t *size)
{
    static const char name[] = "--chunk-size";
    const char *arg = argv[*i];
    if (strcmp(arg, name) == 0 && *i + 1 < argc) {
        *i += 2;
        return parse_chunk_size(argv[*i - 1], size) == 0 ? 1 : -1;
    }
    if (strncmp(arg, name, sizeof name - 1) == 0 && arg[sizeof name - 1] == '=') {
        *i += 1;
        return parse_chunk_size(arg + sizeof name, size) == 0 ? 1 : -1;
    }
    return 0;
}

/* Options after the command, before and among the files; the files are
 * gathered at the front of argv + i.  Returns the file count, or -1. */
static int command_options(const char *cmd, int argc, char **argv, int i, feed_options *opt,
                           int *json, int *patch, int *repair)
{
    int copying = strcmp(cmd, "copy") == 0, repairing = strcmp(cmd, "repair") == 0;
    int nfiles = 0;
    char **files = argv + i;
    while (i < argc) {
        int taken = take_chunk_size(argc, argv, &i, &opt->chunk_size);
        if (taken < 0)
            return -1;
        if (taken)
            continue;
        if (strcmp(argv[i], "--json") == 0 && strcmp(cmd, "info") == 0)
            *json = 1;
        else if (strcmp(argv[i], "--strict") == 0 && (strcmp(cmd, "validate") == 0 || copying))
            opt->strict = 1;
        else if (strcmp(argv[i], "--patch") == 0 && (copying || repairing))
            *patch = 1;
        else if (strcmp(argv[i], "--repair") == 0 && copying)
            *repair = 1;
        else if (argv[i][0] == '-' && argv[i][1] != 0)
            return -1;
        else
            files[nfiles++] = argv[i];
        i++;
    }
    return nfiles;
}

int main(int argc, char **argv)
{
    feed_options opt;
    int i = 1, json = 0, patch = 0, repair = 0, nfiles, taken;
    const char *cmd;
    char **files;
    opt.chunk_size = FEED_DEFAULT_CHUNK_SIZE;
    opt.strict = 0;
    opt.tap = NULL;
    opt.tap_ctx = NULL;
    while (i < argc && (taken = take_chunk_size(argc, argv, &i, &opt.chunk_size)) != 0)
        if (taken < 0)
            return usage();
    if (i >= argc)
        return usage();
    cmd = argv[i++];
    if (strcmp(cmd, "convert") == 0)
        return cmd_convert(argv[0], argc - i, argv + i);
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) {
        fputs(usage_text, stdout);
        return 0;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("3dsc %d.%d.%d\n", LIB3DSC_VERSION_MAJOR, LIB3DSC_VERSION_MINOR, LIB3DSC_VERSION_PATCH);
        return 0;
    }
    files = argv + i;
    nfiles = command_options(cmd, argc, argv, i, &opt, &json, &patch, &repair);
    if (strcmp(cmd, "info") == 0 && nfiles == 1)
        return cmd_info(&opt, json, files[0]);
    if (strcmp(cmd, "dump") == 0 && nfiles == 1)
        return cmd_dump(&opt, files[0]);
    if (strcmp(cmd, "validate") == 0 && nfiles >= 1)
        return cmd_validate(&opt, nfiles, files);
    repair = repair || strcmp(cmd, "repair") == 0;
    if ((strcmp(cmd, "copy") == 0 || strcmp(cmd, "repair") == 0) && nfiles == 2 && !(repair && opt.strict) &&
        (repair || !patch))
        return repair ? cmd_repair(&opt, patch, files[0], files[1]) : cmd_copy(&opt, files[0], files[1]);
    return usage();
}
