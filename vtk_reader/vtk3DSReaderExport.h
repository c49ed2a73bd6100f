// SPDX-License-Identifier: BSD-3-Clause
// Export macro of vtk3DSReader for the VTK module that compiles it: the
// system-VTK module lib3dsc::VTKReader, or the ParaView plugin's module,
// which defines LIB3DSC_VTK_PARAVIEW.  A plain #if, so VTK's wrappers follow it.
#ifndef vtk3DSReaderExport_h
#define vtk3DSReaderExport_h

#if defined(LIB3DSC_VTK_PARAVIEW)
#include "lib3dscPVReaderModule.h"
#define VTK3DSREADER_EXPORT LIB3DSCPVREADER_EXPORT
#else
#include "lib3dscVTKModule.h"
#define VTK3DSREADER_EXPORT LIB3DSCVTK_EXPORT
#endif

#endif
