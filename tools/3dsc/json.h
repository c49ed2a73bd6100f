/* SPDX-License-Identifier: BSD-3-Clause */
/* JSON output of 3dsc. */
#ifndef LIB3DSC_TOOL_JSON_H
#define LIB3DSC_TOOL_JSON_H

/* s on stdout as a JSON string: quoted, with '"' and '\' escaped and every
 * byte outside printable ASCII as \u00XX. */
void json_string(const char *s);

#endif
