// SPDX-License-Identifier: BSD-3-Clause
// lib3dsc._lib3dsc: the native half of the Python package (python/lib3dsc
// wraps it).  Names become str by the scene layer's string rule (text.hpp).
#include <cstring>
#include <string>

#include <Python.h>

#include "bindings.hpp"
#include "lib3dsc/text.hpp"

namespace nb = nanobind;

namespace lib3dsc_py {

nb::str to_str(const char *bytes)
{
    // lib3dsc::to_utf8 always gives valid UTF-8, so this decode cannot fail.
    const std::string utf8 = lib3dsc::to_utf8(bytes);
    PyObject *s = PyUnicode_DecodeUTF8(utf8.data(), static_cast<Py_ssize_t>(utf8.size()), "strict");
    if (!s)
        throw nb::python_error();
    return nb::steal<nb::str>(s);
}

nb::str to_str(const std::string &bytes)
{
    return to_str(bytes.c_str());
}

nb::dict error_dict(const lib3dsc_error &e, const std::string &message)
{
    char line[512];
    if (message.empty())
        lib3dsc_format_error(&e, line, sizeof line);
    nb::dict d;
    d["message"] = message.empty() ? to_str(line) : to_str(message);
    d["code"] = int(e.code);
    d["offset"] = e.offset;
    nb::list path;
    for (uint16_t i = 0; i < e.depth && i <= LIB3DSC_MAX_DEPTH; ++i)
        path.append(e.path[i]);
    d["chunk_path"] = nb::tuple(path);
    return d;
}

}  // namespace lib3dsc_py

NB_MODULE(_lib3dsc, m)
{
    m.doc() = "lib3dsc's native module: use the lib3dsc package, not this.";
    // the package's version: the core's, compiled in
    const std::string version = std::to_string(LIB3DSC_VERSION_MAJOR) + "." +
                                std::to_string(LIB3DSC_VERSION_MINOR) + "." + std::to_string(LIB3DSC_VERSION_PATCH);
    m.attr("__version__") = nb::str(version.c_str());
    lib3dsc_py::add_read(m);
    lib3dsc_py::add_inspect(m);
    lib3dsc_py::add_write(m);
    lib3dsc_py::add_textures(m);
    lib3dsc_py::add_keyframer(m);
}
