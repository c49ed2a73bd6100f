/* SPDX-License-Identifier: BSD-3-Clause */
/* 3dsc validate: parse each file, print its warnings and its error. */
#include <stdio.h>

#include "commands.h"

static lib3dsc_action validate_event(void *user, const lib3dsc_event *ev)
{
    const char *path = (const char *)user;
    if (ev->type == LIB3DSC_EV_WARNING) {
        char line[PROBLEM_MAX];
        problem_text(&ev->u.warning, line);
        printf("%s: %s (warning)\n", path, line);
    } else if (ev->type == LIB3DSC_EV_BEGIN && ev->chunk->info == NULL) {
        return LIB3DSC_SKIP;
    }
    return LIB3DSC_CONTINUE;
}

int cmd_validate(const feed_options *opt, int count, char **paths)
{
    int i, worst = 0;
    for (i = 0; i < count; i++) {
        lib3dsc_parser p;
        lib3dsc_status status;
        if (feed_path(opt, paths[i], validate_event, paths[i], &p, &status)) {
            worst = EXIT_USAGE;
            continue;
        }
        if (status < 0) {
            char line[PROBLEM_MAX];
            problem_text(lib3dsc_last_error(&p), line);
            printf("%s: %s\n", paths[i], line);
            if (worst < EXIT_INVALID)
                worst = EXIT_INVALID;
        }
    }
    return worst;
}
