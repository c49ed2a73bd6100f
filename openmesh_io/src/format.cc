// SPDX-License-Identifier: BSD-3-Clause
#include "format.hpp"

#include <algorithm>
#include <cctype>

namespace lib3dsc::openmesh {

bool has_3ds_extension(const std::string& filename)
{
    const std::string::size_type dot = filename.rfind('.');
    std::string ext = dot == std::string::npos ? filename : filename.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == format_extension;
}

}  // namespace lib3dsc::openmesh
