// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtk3DSParallelWriter
 * @brief   vtk3DSWriter in a parallel ParaView session: one .3ds file on rank 0
 *
 * ParaView's vtkParallelSerialWriter gathers each rank's data to rank 0 and
 * runs the serial writer (here vtk3DSWriter) there, but it writes every block
 * of a composite input to a file of its own.  This subclass first turns each
 * rank's input into one vtkPartitionedDataSet, a partition per non-empty
 * dataset, each named (field data "ObjectName") by the writer's rule
 * (assembly node, block name, else its own ObjectName) and numbered by its
 * place among the input's datasets (the same on every rank).  Rank 0 puts
 * the gathered partitions back in that order, and vtk3DSWriter writes them
 * as one file: every rank's objects, in the order of a serial save.  Serial
 * sessions take the same path with one rank.  The input's lights and
 * cameras (vtk3DSReader's collection field data) ride along on each rank's
 * first partition; rank 0 hands the first ones to vtk3DSWriter.  Only
 * vtk_common's public parts (vtk3DSLeaves.h, vtk3DSArrayNames.h) and the
 * writer's class are used: naming and writing are vtk3DSWriter's, through
 * the scene layer's write_scene.
 */
#ifndef vtk3DSParallelWriter_h
#define vtk3DSParallelWriter_h

#include "lib3dscPVReaderModule.h" // For export macro
#include "vtkParallelSerialWriter.h"

class LIB3DSCPVREADER_EXPORT vtk3DSParallelWriter : public vtkParallelSerialWriter
{
public:
  static vtk3DSParallelWriter* New();
  vtkTypeMacro(vtk3DSParallelWriter, vtkParallelSerialWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtk3DSParallelWriter();
  ~vtk3DSParallelWriter() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtk3DSParallelWriter(const vtk3DSParallelWriter&) = delete;
  void operator=(const vtk3DSParallelWriter&) = delete;
};

#endif
