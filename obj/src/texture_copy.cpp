// SPDX-License-Identifier: BSD-3-Clause
// Texture files copied under unique 8.3 names (texture_copy.hpp).
#include "texture_copy.hpp"

#include <filesystem>
#include <system_error>

#include "lib3dsc/names.hpp"

namespace fs = std::filesystem;

namespace lib3dsc {
namespace obj {

std::string TextureCopies::place(const std::string &source, std::string *warning)
{
    std::error_code ec;
    fs::path from = fs::weakly_canonical(fs::path(source), ec);
    if (ec)
        from = fs::path(source);
    const auto known = by_source_.find(from.string());
    if (known != by_source_.end())
        return known->second;
    std::string name = unique_dos_name(from.filename().string(), taken_);
    if (!dir_.empty()) {
        const fs::path to = fs::path(dir_) / name;
        // The texture folder may be the OBJ's own, the file already there under that name.
        if (!fs::equivalent(from, to, ec) &&
            !fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec)) {
            if (warning)
                *warning = "texture '" + source + "' not copied to '" + to.string() + "': " + ec.message();
            taken_.erase(name);
            return std::string();
        }
    }
    by_source_[from.string()] = name;
    return name;
}

}  // namespace obj
}  // namespace lib3dsc
