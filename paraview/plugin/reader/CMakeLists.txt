# The reader's own sources (vtk_reader/), compiled here against ParaView's VTK. The export shim
# vtk3DSReaderExport.h picks this module's generated header when LIB3DSC_VTK_PARAVIEW is set;
# PUBLIC so the client-server wrappers compiled from the header see it too.
# The writer's (vtk_writer/) too, in the same module: File > Save Data offers .3ds, through
# vtk3DSParallelWriter (ParaView's vtkParallelSerialWriter, one file on rank 0; plugin only).
# And vtk_common's, which both build on (the system-VTK build links them as a static library).
set(reader_dir "${PROJECT_SOURCE_DIR}/vtk_reader")
set(writer_dir "${PROJECT_SOURCE_DIR}/vtk_writer")
include("${PROJECT_SOURCE_DIR}/vtk_common/sources.cmake")
include("${reader_dir}/sources.cmake")
include("${writer_dir}/sources.cmake")
vtk_module_add_module(lib3dsc::lib3dscPVReader
  SOURCES ${LIB3DSC_VTK_COMMON_SOURCES} ${LIB3DSC_VTK_READER_SOURCES} ${LIB3DSC_VTK_WRITER_SOURCES}
          vtk3DSParallelWriter.cxx
  HEADERS ${LIB3DSC_VTK_READER_CLASS} ${LIB3DSC_VTK_WRITER_CLASS} vtk3DSParallelWriter.h
  PRIVATE_HEADERS ${LIB3DSC_VTK_COMMON_HEADERS}
                  "${reader_dir}/vtk3DSReaderExport.h" ${LIB3DSC_VTK_READER_PARTS}
                  "${writer_dir}/vtk3DSWriterExport.h" ${LIB3DSC_VTK_WRITER_PARTS})
vtk_module_include(lib3dsc::lib3dscPVReader PUBLIC "$<BUILD_INTERFACE:${reader_dir}>"
  "$<BUILD_INTERFACE:${writer_dir}>" "$<BUILD_INTERFACE:${LIB3DSC_VTK_COMMON_DIR}>")
vtk_module_definitions(lib3dsc::lib3dscPVReader PUBLIC LIB3DSC_VTK_PARAVIEW)
# Static, linked into the module: not part of any export set.
vtk_module_link(lib3dsc::lib3dscPVReader PRIVATE "$<BUILD_INTERFACE:lib3dsc::cxx>")
vtk_module_compile_options(lib3dsc::lib3dscPVReader PRIVATE ${LIB3DSC_CXX_WARNINGS})
