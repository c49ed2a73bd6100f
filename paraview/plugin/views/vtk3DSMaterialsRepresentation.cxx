// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSMaterialsRepresentation.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtk3DSMaterialsRepresentation);

vtk3DSMaterialsRepresentation::vtk3DSMaterialsRepresentation()
{
  this->Superclass::SetMapScalars(0);
}

void vtk3DSMaterialsRepresentation::SetMapScalars(int)
{
  // the shared MapScalars property of GeometryRepresentation reaches every type; not this one
  this->Superclass::SetMapScalars(0);
}

void vtk3DSMaterialsRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MapScalars: always off (direct colours)\n";
}
