// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSWriter.h"

#include "vtk3DSWriterGather.h"

#include "lib3dsc/write.hpp" // the scene layer's one writer

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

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
  options.dosTextureNames = this->DosTextureNames;
  options.colorArray = this->ColorArrayName ? this->ColorArrayName : "";
  lib3dsc::Scene scene;
  std::vector<std::string> warnings;
  std::string error;
  if (!vtk3dsw::Gather(this->GetInput(), options, scene, warnings, error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  for (const std::string& warning : warnings)
  {
    vtkWarningMacro(<< this->FileName << ": " << warning);
  }
  // Into FileName.part, renamed when complete: a failed write leaves nothing at FileName.
  const std::string path = this->FileName, part = path + ".part";
  lib3dsc::WriteOptions writeOptions;
  writeOptions.dos_texture_names = this->DosTextureNames;
  const lib3dsc::WriteResult written = lib3dsc::write_path(part, scene, writeOptions);
  if (written && std::rename(part.c_str(), path.c_str()) == 0)
  {
    return;
  }
  error = written ? "cannot rename " + part + " to " + path + ": " + std::strerror(errno) : written.message;
  std::remove(part.c_str());
  vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
  this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
}

void vtk3DSWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LongNames: " << this->LongNames << "\n";
  os << indent << "DosTextureNames: " << this->DosTextureNames << "\n";
  os << indent << "ColorArrayName: " << (this->ColorArrayName ? this->ColorArrayName : "(none)")
     << "\n";
}
