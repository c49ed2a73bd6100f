/* SPDX-License-Identifier: BSD-3-Clause */
/* The 3dsc commands, one file each, called by main.c.  Each returns the
 * exit status: 0, EXIT_INVALID or EXIT_USAGE (feed.h). */
#ifndef LIB3DSC_TOOL_COMMANDS_H
#define LIB3DSC_TOOL_COMMANDS_H

#include "feed.h"

int cmd_info(const feed_options *opt, int json, const char *path);
int cmd_dump(const feed_options *opt, const char *path);
int cmd_validate(const feed_options *opt, int count, char **paths);
/* IN into OUT byte for byte, parsed on the way (copy.c). */
int cmd_copy(const feed_options *opt, const char *in, const char *out);
/* IN written again through the writer, repaired (copy.c). */
int cmd_repair(const feed_options *opt, int patch, const char *in, const char *out);
/* Runs 3dsc-convert with argv (the arguments after "convert"). */
int cmd_convert(const char *argv0, int argc, char **argv);

#endif
