// SPDX-License-Identifier: BSD-3-Clause
// _find_texture: the scene layer's texture lookup rule (lib3dsc/texture.hpp)
// for the Python package, so it has no rule of its own.
#include <string>
#include <vector>

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "lib3dsc/scene.hpp"
#include "lib3dsc/texture.hpp"

namespace nb = nanobind;

namespace lib3dsc_py {

namespace {

// (path or None, warning or ""): Python str names are UTF-8, which the rule
// matches as such.
nb::tuple find_texture(const std::string &model_dir, const std::string &stored,
                       const std::vector<std::string> &search_path)
{
    lib3dsc::TextureFinder finder(model_dir, search_path);
    std::string warning;
    const std::string path = finder.find(stored, &warning);
    if (path.empty())
        return nb::make_tuple(nb::none(), to_str(warning));
    return nb::make_tuple(to_str(path), to_str(""));
}

}  // namespace

void add_textures(nb::module_ &m)
{
    m.def("_find_texture", &find_texture, nb::arg("model_dir"), nb::arg("stored"), nb::arg("search_path"));
    m.attr("_NO_MATERIAL_COLOR") = nb::make_tuple(lib3dsc::no_material_color_byte, lib3dsc::no_material_color_byte,
                                                  lib3dsc::no_material_color_byte);
}

}  // namespace lib3dsc_py
