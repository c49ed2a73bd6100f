// SPDX-License-Identifier: BSD-3-Clause
// Texture files copied beside a written .3ds under unique 8.3 names, the
// names its maps then hold.  Not OBJ-specific: any importer that brings
// image files along can use it.
#ifndef LIB3DSC_OBJ_TEXTURE_COPY_HPP
#define LIB3DSC_OBJ_TEXTURE_COPY_HPP

#include <map>
#include <set>
#include <string>

namespace lib3dsc {
namespace obj {

// Names: names.hpp's unique_dos_name, the scene layer's one rule for
// importers' texture files.
class TextureCopies {
public:
    // dir "": nothing copied, names still handed out.
    explicit TextureCopies(std::string dir) : dir_(std::move(dir)) {}
    // The name the map holds for the file at source: the same for the same
    // file.  Copies it into the folder on first use (overwriting a file of
    // that name).  "" and *warning when it cannot be copied.
    std::string place(const std::string &source, std::string *warning);

private:
    std::string dir_;
    std::map<std::string, std::string> by_source_;   // source file -> its name
    std::set<std::string> taken_;
};

}  // namespace obj
}  // namespace lib3dsc

#endif
