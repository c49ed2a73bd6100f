/* SPDX-License-Identifier: BSD-3-Clause */
/* `3dsc convert`: runs 3dsc-convert, the C++ tool built with the VTK adapter,
 * so that 3dsc itself never depends on VTK.  It is looked up next to the
 * running 3dsc first, then on PATH. */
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

int cmd_convert(const char *argv0, int argc, char **argv)
{
#ifdef LIB3DSC_HAVE_EXEC
    char path[4096];
    char **args = (char **)calloc((size_t)argc + 2, sizeof *args);
    size_t dir;
    int k;
    if (!args)
        return EXIT_USAGE;
    args[0] = (char *)CONVERT_NAME;
    for (k = 0; k < argc; k++)
        args[k + 1] = argv[k];
    dir = own_dir(argv0, path, sizeof path);
    if (dir > 0 && dir + sizeof CONVERT_NAME <= sizeof path) {
        memcpy(path + dir, CONVERT_NAME, sizeof CONVERT_NAME);
        if (access(path, X_OK) == 0)
            execv(path, args);
    }
    execvp(CONVERT_NAME, args);
    free(args);
#else
    (void)argc;
    (void)argv;
#endif
    (void)argv0;
    fputs("3dsc: convert needs " CONVERT_NAME ", which is built with the VTK adapter "
          "(cmake -DLIB3DSC_BUILD_VTK=ON); it was found neither next to 3dsc nor on PATH\n",
          stderr);
    return EXIT_USAGE;
}
