// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: what an importer that builds a Scene from another
// format reports (lib3dsc::gltf::import_gltf, lib3dsc::obj::import_obj).
//
// This header is a public, installed API, versioned with the project: it is
// extended, not broken.
#ifndef LIB3DSC_IMPORT_HPP
#define LIB3DSC_IMPORT_HPP

#include <string>
#include <utility>
#include <vector>

namespace lib3dsc {

struct ImportResult {
    bool ok = false;
    std::string message;                                       // why not ok
    std::vector<std::string> warnings;                         // what was changed or left out
    std::vector<std::pair<std::string, std::string>> renames;  // the input's name -> the 3DS name (names.hpp)
    explicit operator bool() const { return ok; }
};

}  // namespace lib3dsc

#endif
