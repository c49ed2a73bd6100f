// SPDX-License-Identifier: BSD-3-Clause
// Reads a file with an installed vtk3DSReader and prints its totals.  Built with
// LIB3DSC_CONSUMER_WRITER (tests/install/vtkwriter): reads it as stored, writes it with the
// installed vtk3DSWriter beside the program, and prints the totals of that file read back.
#include "vtk3DSReader.h"
#ifdef LIB3DSC_CONSUMER_WRITER
#include "vtk3DSWriter.h"
#endif

#include <vtkDataObjectTreeIterator.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <string>

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    vtkNew<vtk3DSReader> reader;
    reader->SetFileName(argv[1]);
    reader->ComputeNormalsOff();  // the file's vertices, no copies where smoothing groups split
#ifdef LIB3DSC_CONSUMER_WRITER
    const std::string written = std::string(argv[0]) + "-out.3ds";
    reader->SetPlacementToAsStored();
    vtkNew<vtk3DSWriter> writer;
    writer->SetFileName(written.c_str());
    writer->SetInputConnection(reader->GetOutputPort());
    if (writer->Write() != 1)
        return 1;
    reader->SetFileName(written.c_str());
#endif
    reader->Update();
    vtkPartitionedDataSetCollection *out = reader->GetOutput();
    if (out == nullptr || out->GetNumberOfPartitionedDataSets() == 0)
        return 1;
    vtkIdType points = 0, cells = 0;
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(out->NewTreeIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
        if (vtkPolyData *pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject())) {
            points += pd->GetNumberOfPoints();
            cells += pd->GetNumberOfCells();
        }
    }
    std::printf("meshes %u vertices %lld faces %lld\n", out->GetNumberOfPartitionedDataSets(),
                static_cast<long long>(points), static_cast<long long>(cells));
    return 0;
}
