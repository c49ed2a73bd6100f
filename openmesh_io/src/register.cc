// SPDX-License-Identifier: BSD-3-Clause
// The reader's and the writer's one instances and their registration with
// OpenMesh's IOManager.
#include "lib3dsc/openmesh.hpp"

#include <OpenMesh/Core/IO/IOManager.hh>

namespace lib3dsc::openmesh {

Reader3DS& reader()
{
    // A function-local static: ready whenever the first caller needs it,
    // whatever order the program's static constructors run in.
    static Reader3DS instance;
    return instance;
}

Writer3DS& writer()
{
    static Writer3DS instance;
    return instance;
}

bool register_io()
{
    // IOManager keeps a set of module pointers, so registering again is a no-op.
    OpenMesh::IO::IOManager().register_module(&reader());
    OpenMesh::IO::IOManager().register_module(&writer());
    return OpenMesh::IO::IOManager().can_read("3ds") && OpenMesh::IO::IOManager().can_write("3ds");
}

namespace {
// Runs when the shared module is loaded (also through LD_PRELOAD into a
// prebuilt program such as OpenMesh-mconvert).
const bool registered_at_load = register_io();
}  // namespace

}  // namespace lib3dsc::openmesh

extern "C" int lib3dsc_openmesh_register(void)
{
    return lib3dsc::openmesh::register_io() ? 1 : 0;
}
