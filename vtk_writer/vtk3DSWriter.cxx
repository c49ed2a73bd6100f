// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSWriter.h"

#include "vtk3DSWriterFile.h"
#include "vtk3DSWriterGather.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtk3DSWriter);

vtk3DSWriter::vtk3DSWriter() = default;

vtk3DSWriter::~vtk3DSWriter()
{
  this->SetFileName(nullptr);
  this->SetColorArrayName(nullptr);
}

int vtk3DSWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

// Every failure sets the error code, so that Write() returns 0.
void vtk3DSWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName to write to");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtk3dsw::GatherOptions options;
  options.longNames = this->LongNames;
  options.colorArray = this->ColorArrayName ? this->ColorArrayName : "";
  vtk3dsw::OutScene scene;
  std::string error;
  if (!vtk3dsw::Gather(this->GetInput(), options, scene, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  for (const std::string& warning : scene.warnings)
  {
    vtkWarningMacro(<< this->FileName << ": " << warning);
  }
  if (!vtk3dsw::WriteFile(scene, this->FileName, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtk3DSWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LongNames: " << this->LongNames << "\n";
  os << indent << "ColorArrayName: " << (this->ColorArrayName ? this->ColorArrayName : "(none)")
     << "\n";
}
