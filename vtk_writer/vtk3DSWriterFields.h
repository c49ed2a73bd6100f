// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: reading values back from field data arrays such as
// vtk3DSReader's (the material table, cameras, lights), with a fallback where
// an array is missing or short (internal, header only).
#ifndef vtk3DSWriterFields_h
#define vtk3DSWriterFields_h

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"

#include "lib3dsc/scene.hpp"

#include <string>

namespace vtk3dsw
{

// Value i of a string field array, or empty.
inline std::string FieldString(vtkFieldData* fd, const char* name, vtkIdType i = 0)
{
  auto* a = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return a && i < a->GetNumberOfValues() ? a->GetValue(i) : std::string();
}

// Component c of tuple i of a numeric field array, or fallback.
inline double FieldValue(vtkFieldData* fd, const char* name, vtkIdType i, int c, double fallback)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && i < a->GetNumberOfTuples() && c < a->GetNumberOfComponents() ? a->GetComponent(i, c)
                                                                          : fallback;
}

// Three components of tuple i (a colour or a position), each fallback where missing.
inline std::array<float, 3> FieldTriple(vtkFieldData* fd, const char* name, vtkIdType i, double fallback = 0)
{
  return { { float(FieldValue(fd, name, i, 0, fallback)), float(FieldValue(fd, name, i, 1, fallback)),
    float(FieldValue(fd, name, i, 2, fallback)) } };
}

} // namespace vtk3dsw

#endif
