// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: an OutScene written through lib3dsc's writer (internal).
#ifndef vtk3DSWriterFile_h
#define vtk3DSWriterFile_h

#include "vtk3DSWriterScene.h"

#include <string>

namespace vtk3dsw
{

// Writes scene to path.part and renames it to path when complete; on any
// error removes what it wrote and returns false with error set (lib3dsc's
// message with offset and chunk path where the writer refused).
bool WriteFile(const OutScene& scene, const std::string& path, std::string& error);

} // namespace vtk3dsw

#endif
