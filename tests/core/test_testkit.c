/* SPDX-License-Identifier: BSD-3-Clause */
/* The testkit's own rule: a suite that ran no check fails, one that ran checks
 * and failed none passes. */
#include <stdlib.h>

#include "testkit.h"

int main(void)
{
    int empty = tk_finish("testkit (no checks yet)");
    int failed;
    CHECK_EQ_INT(empty, EXIT_FAILURE);
    /* a failed check fails the suite; the tally is put back after */
    tk_failures++;
    failed = tk_finish("testkit (one failure)");
    tk_failures--;
    CHECK_EQ_INT(failed, EXIT_FAILURE);
    return tk_finish("testkit");
}
