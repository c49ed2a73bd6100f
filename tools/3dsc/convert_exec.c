/* SPDX-License-Identifier: BSD-3-Clause */
/* `3dsc convert`: runs 3dsc-gltf (built with the scene layer) for an output
 * ending in .gltf or .glb, else 3dsc-convert (built with the VTK adapter), so
 * that 3dsc itself never depends on C++ or VTK.  The tool is looked up next
 * to the running 3dsc first, then on PATH. */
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

/* The tool for these arguments: 3dsc-gltf when the output is .gltf or .glb.
 * The output is the second argument that is neither an option nor an
 * option's value, else the last such (a value missing: the tool says so). */
static const char *tool_for(int argc, char **argv)
{
    const char *out = NULL;
    int k, files = 0;
    for (k = 0; k < argc && files < 2; k++) {
        if (strcmp(argv[k], "--frame") == 0 || strcmp(argv[k], "--texture-path") == 0) {
            k++;
            continue;
        }
        if (argv[k][0] == '-' && argv[k][1] != '\0')
            continue;
        out = argv[k];
        files++;
    }
    return out && (has_extension(out, ".gltf") || has_extension(out, ".glb")) ? GLTF_NAME : CONVERT_NAME;
}

int cmd_convert(const char *argv0, int argc, char **argv)
{
    const char *tool = tool_for(argc, argv);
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
    if (strcmp(tool, GLTF_NAME) == 0)
        fputs("3dsc: convert to glTF needs " GLTF_NAME ", which is built with the scene layer "
              "(cmake -DLIB3DSC_BUILD_CXX=ON); it was found neither next to 3dsc nor on PATH\n",
              stderr);
    else
        fputs("3dsc: convert needs " CONVERT_NAME ", which is built with the VTK adapter "
              "(cmake -DLIB3DSC_BUILD_VTK=ON); it was found neither next to 3dsc nor on PATH\n",
              stderr);
    return EXIT_USAGE;
}
