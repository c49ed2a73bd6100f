// SPDX-License-Identifier: BSD-3-Clause
// vtk_common, what the VTK adapters share: VTK arrays made from rows of the scene layer's
// values (internal, not installed).
#ifndef vtk3DSArrays_h
#define vtk3DSArrays_h

#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include "lib3dsc/text.hpp"

#include "vtk3DSArrayMemory.h"

#include <algorithm>
#include <string>
#include <vector>

namespace vtk3ds
{

template <class ArrayT>
inline vtkSmartPointer<ArrayT> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

// The same, its values (not initialised) cut from memory when memory takes
// an array that size (vtk3DSArrayMemory.h); from VTK's allocation otherwise.
template <class ArrayT>
vtkSmartPointer<ArrayT> NewArray(const char* name, int components, vtkIdType tuples, ArrayMemory* memory)
{
  using Value = typename ArrayT::ValueType;
  const size_t values = size_t(components) * size_t(tuples);
  void* p = memory ? memory->Allocate(values * sizeof(Value)) : nullptr;
  if (!p)
  {
    return NewArray<ArrayT>(name, components, tuples);
  }
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetArray(static_cast<Value*>(p), vtkIdType(values), 0, ArrayT::VTK_DATA_ARRAY_USER_DEFINED);
  a->SetArrayFreeFunction(&ArrayMemory::Release);
  return a;
}

inline vtkSmartPointer<vtkStringArray> NewStrings(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkStringArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

// One value per element.
template <class ArrayT, class T>
vtkSmartPointer<ArrayT> ValueColumn(const char* name, const std::vector<T>& values)
{
  auto a = NewArray<ArrayT>(name, 1, vtkIdType(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

// Float tuples from a member of each element, e.g. every material's diffuse colour.
template <class T, class Get>
vtkSmartPointer<vtkFloatArray> FloatColumn(
  const char* name, int components, const std::vector<T>& rows, Get get)
{
  auto a = NewArray<vtkFloatArray>(name, components, vtkIdType(rows.size()));
  float* out = a->GetPointer(0);
  for (const T& row : rows)
  {
    const float* v = get(row);
    out = std::copy(v, v + components, out);
  }
  return a;
}

// Names and file names from the file: UTF-8 by the scene layer's string rule.
template <class T, class Get>
vtkSmartPointer<vtkStringArray> StringColumn(const char* name, const std::vector<T>& rows, Get get)
{
  auto a = NewStrings(name, vtkIdType(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i)
  {
    a->SetValue(vtkIdType(i), lib3dsc::to_utf8(get(rows[i])));
  }
  return a;
}

} // namespace vtk3ds

#endif
