// SPDX-License-Identifier: BSD-3-Clause
// Filling the range caches of the reader's arrays.
//
// vtkDataArray keeps the ranges it computed in its information (per
// component, finite per component, L2 norm, finite L2 norm) and trusts them
// until the array is modified.  ParaView asks for all of them for every
// array of every partition (the Information panel, every representation);
// computed there one array and one kind at a time they cost many times the
// read.  The reader fills them in one pass per array, right after the array
// is complete, with the values VTK itself would compute.
#ifndef vtk3DSRangeCache_h
#define vtk3DSRangeCache_h

class vtkDataArray;
class vtkDataObject;

namespace vtk3ds
{
// Fill a's four range caches (no-op for an array whose caches are current).
// Call after the last change to a's values: a later Modified() drops them.
// parallel: over vtkSMPTools' threads; false for a caller that is already
// one of several threads.
void FillRangeCaches(vtkDataArray* a, bool parallel = true);

// Every data array of a data set or composite data set: points, point,
// cell and field data, of every leaf.
void FillRangeCaches(vtkDataObject* output, bool parallel = true);

// Whether a's four range caches are filled and no change came after them.
bool RangeCachesCurrent(vtkDataArray* a);
}

#endif
