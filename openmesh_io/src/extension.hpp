// SPDX-License-Identifier: BSD-3-Clause
// The extension test the reader and the writer share.
#ifndef LIB3DSC_OPENMESH_EXTENSION_HPP
#define LIB3DSC_OPENMESH_EXTENSION_HPP

#include <string>

namespace lib3dsc::openmesh {

// Whether the text after the last dot (all of it without a dot) is "3ds" in
// any case: "x.3DS" and "3ds" pass, "x.ds" and "x.3ds.bak" do not.
bool has_3ds_extension(const std::string& filename);

}  // namespace lib3dsc::openmesh

#endif
