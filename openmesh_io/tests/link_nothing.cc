// SPDX-License-Identifier: BSD-3-Clause
// test_om_link's prepare step for the shared module: nothing to call.
extern "C" int lib3dsc_om_test_prepare(void)
{
    return 1;
}
