// SPDX-License-Identifier: BSD-3-Clause (this file; it links GPL MeshLab, see ../README.md)
// The built plugin loaded as MeshLab 2020.09 loads it (QPluginLoader, then
// qobject_cast to its IO interface), for the tests that drive it directly.
#ifndef LIB3DSC_MESHLAB_LOAD_PLUGIN_HPP
#define LIB3DSC_MESHLAB_LOAD_PLUGIN_HPP

#include <common/interfaces.h>

#include <QPluginLoader>

#include <cstdio>

namespace ml_test {

// The plugin's IO interface, or nullptr (said on stderr) when the file is
// not a 2020.09 IO plugin; iid_ok: its metadata names MeshLab 2020.09's IID.
inline MeshIOInterface *load_plugin(QPluginLoader &loader, bool &iid_ok)
{
    iid_ok = loader.metaData().value("IID").toString() == "vcg.meshlab.MeshIOInterface/1.0";
    MeshIOInterface *io = qobject_cast<MeshIOInterface *>(loader.instance());
    if (!io)
        std::fprintf(stderr, "%s: not a MeshLab 2020.09 IO plugin: %s\n", qUtf8Printable(loader.fileName()),
                     qUtf8Printable(loader.errorString()));
    return io;
}

}  // namespace ml_test

#endif
