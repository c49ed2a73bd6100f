# vtk3DSReader's sources, one definition for the VTK module (vtk_reader/module) and the
# ParaView plugin's module (paraview/plugin/reader), which compile them each
# against their own VTK.  LIB3DSC_VTK_READER_CLASS: the class header (wrapped, installed);
# the other headers are the class's parts, private to it.  It builds on vtk_common
# (vtk_common/sources.cmake), which every VTK adapter shares.
set(_reader_dir "${CMAKE_CURRENT_LIST_DIR}")
set(LIB3DSC_VTK_READER_SOURCES
  "${_reader_dir}/vtk3DSReader.cxx"
  "${_reader_dir}/vtk3DSAppearance.cxx"
  "${_reader_dir}/vtk3DSAssembly.cxx"
  "${_reader_dir}/vtk3DSFieldData.cxx"
  "${_reader_dir}/vtk3DSPlacement.cxx"
  "${_reader_dir}/vtk3DSSceneCache.cxx")
set(LIB3DSC_VTK_READER_CLASS "${_reader_dir}/vtk3DSReader.h")
set(LIB3DSC_VTK_READER_PARTS
  "${_reader_dir}/vtk3DSAppearance.h"
  "${_reader_dir}/vtk3DSAssembly.h"
  "${_reader_dir}/vtk3DSFieldData.h"
  "${_reader_dir}/vtk3DSPlacement.h"
  "${_reader_dir}/vtk3DSSceneCache.h")
unset(_reader_dir)
