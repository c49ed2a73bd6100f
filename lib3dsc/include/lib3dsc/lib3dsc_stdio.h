/* SPDX-License-Identifier: BSD-3-Clause */
/* File helpers for hosted builds: the only part of lib3dsc that uses stdio. */
#ifndef LIB3DSC_STDIO_H
#define LIB3DSC_STDIO_H

#include <stdio.h>

#include "lib3dsc/lib3dsc.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Feed the rest of f (read in 64 KiB pieces) and finish.  A suspension is
 * resumed at once.  Returns LIB3DSC_OK, an error, or LIB3DSC_E_IO. */
LIB3DSC_API lib3dsc_status lib3dsc_parse_file(lib3dsc_parser *p, FILE *f);

/* Open path ("-" is stdin), parse it with lib3dsc_parse_file, close it. */
LIB3DSC_API lib3dsc_status lib3dsc_parse_path(lib3dsc_parser *p, const char *path);

#ifdef __cplusplus
}
#endif

#endif
