/* SPDX-License-Identifier: BSD-3-Clause */
/* `3dsc convert`: runs the program for the direction, so that 3dsc itself
 * never depends on C++, VTK or the importers' libraries.  By OUT's extension:
 * .gltf or .glb runs 3dsc-gltf (built with the scene layer); .3ds runs the
 * importer IN's extension names (.gltf or .glb: 3dsc-gltf, .obj: 3dsc-obj,
 * anything else a usage error); every other OUT runs 3dsc-convert (built
 * with the VTK adapter).  The program is looked up next to the running 3dsc
 * first, then on PATH. */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#define LIB3DSC_HAVE_EXEC 1
#endif

#include "commands.h"

#define CONVERT_NAME "3dsc-convert"
#define GLTF_NAME "3dsc-gltf"
#define OBJ_NAME "3dsc-obj"

#ifdef LIB3DSC_HAVE_EXEC
/* The directory of the running program: /proc/self/exe, else argv[0]. */
static size_t own_dir(const char *argv0, char *buf, size_t size)
{
    size_t n = 0;
    char *slash;
#ifdef __linux__
    ssize_t got = readlink("/proc/self/exe", buf, size - 1);
    if (got > 0)
        n = (size_t)got;
#endif
    if (n == 0 && argv0 && strchr(argv0, '/') && strlen(argv0) < size) {
        n = strlen(argv0);
        memcpy(buf, argv0, n);
    }
    buf[n] = '\0';
    slash = strrchr(buf, '/');
    if (!slash)
        return 0;
    slash[1] = '\0';
    return (size_t)(slash + 1 - buf);
}
#endif

/* Whether name ends in ext (with its dot), ASCII-case-insensitively. */
static int has_extension(const char *name, const char *ext)
{
    size_t n = strlen(name), e = strlen(ext), k;
    if (n < e)
        return 0;
    for (k = 0; k < e; k++) {
        char c = name[n - e + k];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != ext[k])
            return 0;
    }
    return 1;
}

/* Whether name is a glTF file by its extension. */
static int is_gltf(const char *name)
{
    return has_extension(name, ".gltf") || has_extension(name, ".glb");
}

/* The tool for these arguments, or NULL when OUT is .3ds and IN no input an
 * importer takes.  IN and OUT are the first two arguments that are neither an
 * option nor an option's value; with one such, it is OUT (a value missing:
 * the tool says so). */
static const char *tool_for(int argc, char **argv)
{
    static const char *const with_value[] = { "--frame", "--texture-path", "--texture-dir", "--up",
                                              "--fps", "--animation" };
    const char *files[2] = { NULL, NULL }, *in, *out;
    int k, n = 0;
    size_t v;
    for (k = 0; k < argc && n < 2; k++) {
        int skip = 0;
        for (v = 0; v < sizeof with_value / sizeof *with_value; v++)
            skip = skip || strcmp(argv[k], with_value[v]) == 0;
        if (skip) {
            k++;
            continue;
        }
        if (argv[k][0] == '-' && argv[k][1] != '\0')
            continue;
        files[n++] = argv[k];
    }
    in = n == 2 ? files[0] : NULL;
    out = n == 2 ? files[1] : files[0];
    if (out && is_gltf(out))
        return GLTF_NAME;
    if (out && has_extension(out, ".3ds")) {
        if (in && is_gltf(in))
            return GLTF_NAME;
        if (in && has_extension(in, ".obj"))
            return OBJ_NAME;
        return NULL;
    }
    return CONVERT_NAME;
}

int cmd_convert(const char *argv0, int argc, char **argv)
{
    const char *tool = tool_for(argc, argv);
    if (!tool) {
        fputs("3dsc: convert to .3ds reads .obj (3dsc-obj) or .gltf and .glb (3dsc-gltf); "
              "IN is none of these\n",
              stderr);
        return EXIT_USAGE;
    }
#ifdef LIB3DSC_HAVE_EXEC
    char path[4096];
    char **args = (char **)calloc((size_t)argc + 2, sizeof *args);
    size_t dir, len = strlen(tool) + 1;
    int k;
    if (!args)
        return EXIT_USAGE;
    args[0] = (char *)tool;
    for (k = 0; k < argc; k++)
        args[k + 1] = argv[k];
    dir = own_dir(argv0, path, sizeof path);
    if (dir > 0 && dir + len <= sizeof path) {
        memcpy(path + dir, tool, len);
        if (access(path, X_OK) == 0)
            execv(path, args);
    }
    execvp(tool, args);
    free(args);
#else
    (void)argc;
    (void)argv;
#endif
    (void)argv0;
    if (strcmp(tool, OBJ_NAME) == 0)
        fputs("3dsc: convert from OBJ needs " OBJ_NAME ", which is built with the scene layer "
              "and tinyobjloader (cmake -DLIB3DSC_BUILD_CXX=ON -DLIB3DSC_BUILD_OBJ=ON); it was found "
              "neither next to 3dsc nor on PATH\n",
              stderr);
    else if (strcmp(tool, GLTF_NAME) == 0)
        fputs("3dsc: convert to or from glTF needs " GLTF_NAME ", which is built with the scene layer "
              "(cmake -DLIB3DSC_BUILD_CXX=ON); it was found neither next to 3dsc nor on PATH\n",
              stderr);
    else
        fputs("3dsc: convert needs " CONVERT_NAME ", which is built with the VTK adapter "
              "(cmake -DLIB3DSC_BUILD_VTK=ON); it was found neither next to 3dsc nor on PATH\n",
              stderr);
    return EXIT_USAGE;
}
