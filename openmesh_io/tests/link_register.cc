// SPDX-License-Identifier: BSD-3-Clause
// test_om_link's prepare step for a static build: the explicit register call.
#include "lib3dsc/openmesh.hpp"

extern "C" int lib3dsc_om_test_prepare(void)
{
    return lib3dsc::openmesh::register_io() ? 1 : 0;
}
