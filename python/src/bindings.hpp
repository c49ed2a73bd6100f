// SPDX-License-Identifier: BSD-3-Clause
// The parts of the _lib3dsc extension, each adding its functions to it.
#ifndef LIB3DSC_PY_BINDINGS_HPP
#define LIB3DSC_PY_BINDINGS_HPP

#include <string>

#include <nanobind/nanobind.h>

#include "lib3dsc/lib3dsc.h"

namespace lib3dsc_py {

// Names and file names as Python str, by the scene layer's string rule
// (lib3dsc/text.hpp: valid UTF-8 kept, else Windows-1252; never fails).
nanobind::str to_str(const std::string &bytes);
nanobind::str to_str(const char *bytes);

// What lib3dsc.Error is made of: message (lib3dsc_format_error's unless given),
// code, offset, chunk_path.
nanobind::dict error_dict(const lib3dsc_error &e, const std::string &message = {});

void add_read(nanobind::module_ &m);      // read.cpp: _read_path, _read_bytes
void add_inspect(nanobind::module_ &m);   // inspect.cpp: _info, _ChunkWalker
void add_write(nanobind::module_ &m);     // write.cpp: _write
void add_textures(nanobind::module_ &m);  // textures.cpp: _find_texture, _NO_MATERIAL_COLOR
void add_keyframer(nanobind::module_ &m); // keyframer.cpp: _Keyframer, _smooth_normals

}  // namespace lib3dsc_py

#endif
