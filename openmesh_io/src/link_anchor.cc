// SPDX-License-Identifier: BSD-3-Clause
// Linked into every program that links lib3dsc::openmesh: the target's
// interface asks the linker for this symbol (--undefined), which pulls this
// object in.  Its reference to the module keeps the shared module in the
// program's dependencies under --as-needed (Debian's default), and its
// constructor registers the module, so a static build works as well.
extern "C" int lib3dsc_openmesh_register(void);

extern "C" {
extern const int lib3dsc_openmesh_link_anchor;
const int lib3dsc_openmesh_link_anchor = lib3dsc_openmesh_register();
}
