# A VTK program against an installed lib3dsc: the components vtk and vtkwriter bring VTK 9.1
# (the one lib3dsc was built against), lib3dsc::vtk and lib3dsc::vtkwriter.  The vtk
# consumer's program, writing the file and reading it back (LIB3DSC_CONSUMER_WRITER).
cmake_minimum_required(VERSION 3.16)
project(lib3dsc_consumer_vtkwriter CXX)
find_package(lib3dsc 0.1 REQUIRED COMPONENTS vtk vtkwriter)
add_executable(consumer ../vtk/consumer.cxx)
target_compile_definitions(consumer PRIVATE LIB3DSC_CONSUMER_WRITER)
target_link_libraries(consumer PRIVATE lib3dsc::vtk lib3dsc::vtkwriter VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS consumer MODULES lib3dsc::VTKReader lib3dsc::VTKWriter VTK::CommonDataModel)
