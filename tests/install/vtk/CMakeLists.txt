# A VTK program against an installed lib3dsc: the component vtk brings VTK 9.1
# (the one lib3dsc was built against) and lib3dsc::vtk.
cmake_minimum_required(VERSION 3.16)
project(lib3dsc_consumer_vtk CXX)
find_package(lib3dsc 0.1 REQUIRED COMPONENTS vtk)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE lib3dsc::vtk VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS consumer MODULES lib3dsc::VTKReader VTK::CommonDataModel)
