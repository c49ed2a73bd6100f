// SPDX-License-Identifier: BSD-3-Clause
// Export macro of vtk3DSWriter for the VTK module that compiles it: the
// system-VTK module lib3dsc::VTKWriter, or the ParaView plugin's module
// (LIB3DSC_VTK_PARAVIEW, as for the reader).  A plain #if, so VTK's wrappers follow it.
#ifndef vtk3DSWriterExport_h
#define vtk3DSWriterExport_h

#if defined(LIB3DSC_VTK_PARAVIEW)
#include "lib3dscPVReaderModule.h"
#define VTK3DSWRITER_EXPORT LIB3DSCPVREADER_EXPORT
#else
#include "lib3dscVTKWriterModule.h"
#define VTK3DSWRITER_EXPORT LIB3DSCVTKWRITER_EXPORT
#endif

#endif
