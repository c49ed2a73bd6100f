// SPDX-License-Identifier: BSD-3-Clause
// What the reader and the writer both say about the format: its name, its
// extension and the test of a file name against it.  Each side includes
// this; neither reaches into the other.
#ifndef LIB3DSC_OPENMESH_FORMAT_HPP
#define LIB3DSC_OPENMESH_FORMAT_HPP

#include <string>

namespace lib3dsc::openmesh {

// get_description() and get_extensions() of both the reader and the writer.
inline constexpr char format_description[] = "Autodesk 3D Studio";
inline constexpr char format_extension[] = "3ds";

// Whether the text after the last dot (all of it without a dot) is "3ds" in
// any case: "x.3DS" and "3ds" pass, "x.ds" and "x.3ds.bak" do not.
bool has_3ds_extension(const std::string& filename);

}  // namespace lib3dsc::openmesh

#endif
