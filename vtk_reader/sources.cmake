# vtk3DSReader's sources, one definition for the VTK module (vtk_reader/module) and the
# ParaView plugin's module (paraview/plugin/reader), which compile them each
# against their own VTK.  LIB3DSC_VTK_READER_CLASS: the class header (wrapped, installed);
# the other headers are the class's parts, private to it.
set(_reader_dir "${CMAKE_CURRENT_LIST_DIR}")
set(LIB3DSC_VTK_READER_SOURCES
  "${_reader_dir}/vtk3DSReader.cxx"
  "${_reader_dir}/vtk3DSAppearance.cxx"
  "${_reader_dir}/vtk3DSArrayMemory.cxx"
  "${_reader_dir}/vtk3DSAssembly.cxx"
  "${_reader_dir}/vtk3DSFieldData.cxx"
  "${_reader_dir}/vtk3DSMesh.cxx"
  "${_reader_dir}/vtk3DSPlacement.cxx"
  "${_reader_dir}/vtk3DSPoints.cxx"
  "${_reader_dir}/vtk3DSRangeCache.cxx"
  "${_reader_dir}/vtk3DSSceneCache.cxx")
set(LIB3DSC_VTK_READER_CLASS "${_reader_dir}/vtk3DSReader.h")
set(LIB3DSC_VTK_READER_PARTS
  "${_reader_dir}/vtk3DSAppearance.h"
  "${_reader_dir}/vtk3DSArrayMemory.h"
  "${_reader_dir}/vtk3DSArrayNames.h"
  "${_reader_dir}/vtk3DSArrays.h"
  "${_reader_dir}/vtk3DSAssembly.h"
  "${_reader_dir}/vtk3DSFieldData.h"
  "${_reader_dir}/vtk3DSMesh.h"
  "${_reader_dir}/vtk3DSParallel.h"
  "${_reader_dir}/vtk3DSPlacement.h"
  "${_reader_dir}/vtk3DSPoints.h"
  "${_reader_dir}/vtk3DSRangeCache.h"
  "${_reader_dir}/vtk3DSSceneCache.h")
unset(_reader_dir)
