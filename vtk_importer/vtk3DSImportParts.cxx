// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSImportParts.h"

#include "vtk3DSArrayNames.h" // vtk_common: the reader's array names

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <map>

namespace vtk3ds
{

std::vector<std::pair<int, vtkSmartPointer<vtkPolyData>>> SplitByMaterial(vtkPolyData* poly)
{
  std::vector<std::pair<int, vtkSmartPointer<vtkPolyData>>> parts;
  vtkDataArray* material = poly->GetCellData()->GetArray(vtk3ds::names::MaterialIndex);
  const vtkIdType n = poly->GetNumberOfCells();
  std::map<int, std::vector<vtkIdType>> faces;
  for (vtkIdType f = 0; f < n; ++f)
    faces[material ? int(material->GetTuple1(f)) : -1].push_back(f);
  if (faces.size() <= 1)
  {
    parts.emplace_back(faces.empty() ? -1 : faces.begin()->first, poly);
    return parts;
  }
  vtkCellArray* polys = poly->GetPolys();
  vtkNew<vtkIdList> cell;
  for (const auto& entry : faces)
  {
    auto part = vtkSmartPointer<vtkPolyData>::New();
    part->SetPoints(poly->GetPoints());
    part->GetPointData()->ShallowCopy(poly->GetPointData());
    part->GetFieldData()->ShallowCopy(poly->GetFieldData());
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(vtkIdType(entry.second.size()), 3 * vtkIdType(entry.second.size()));
    vtkCellData* out = part->GetCellData();
    out->CopyAllocate(poly->GetCellData(), vtkIdType(entry.second.size()));
    vtkIdType id = 0;
    for (vtkIdType f : entry.second)
    {
      polys->GetCellAtId(f, cell);
      cells->InsertNextCell(cell);
      out->CopyData(poly->GetCellData(), f, id++);
    }
    part->SetPolys(cells);
    parts.emplace_back(entry.first, part);
  }
  return parts;
}

vtkSmartPointer<vtkPolyData> Rewound(vtkPolyData* poly)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(poly);
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(poly->GetPolys());
  for (vtkIdType f = 0; f < cells->GetNumberOfCells(); ++f)
    cells->ReverseCellAtId(f);
  out->SetPolys(cells);
  return out;
}

} // namespace vtk3ds
