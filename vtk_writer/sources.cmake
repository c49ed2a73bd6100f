# vtk3DSWriter's sources, one definition for the VTK module (vtk_writer/module) and the
# ParaView plugin's module (paraview/plugin/reader), which compile them each against
# their own VTK.  LIB3DSC_VTK_WRITER_CLASS: the class header (wrapped, installed); the other
# headers are the class's parts, private to it.
set(_writer_dir "${CMAKE_CURRENT_LIST_DIR}")
set(LIB3DSC_VTK_WRITER_SOURCES
  "${_writer_dir}/vtk3DSWriter.cxx"
  "${_writer_dir}/vtk3DSWriterGather.cxx"
  "${_writer_dir}/vtk3DSWriterLights.cxx")
set(LIB3DSC_VTK_WRITER_CLASS "${_writer_dir}/vtk3DSWriter.h")
set(LIB3DSC_VTK_WRITER_PARTS
  "${_writer_dir}/vtk3DSWriterFields.h"
  "${_writer_dir}/vtk3DSWriterGather.h"
  "${_writer_dir}/vtk3DSWriterLights.h")
unset(_writer_dir)
