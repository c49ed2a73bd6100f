# A VTK program against an installed lib3dsc: the component vtkimporter brings
# VTK 9.1, the component vtk it builds on, and lib3dsc::vtkimporter.
cmake_minimum_required(VERSION 3.16)
project(lib3dsc_consumer_vtkimporter CXX)
find_package(lib3dsc 0.1 REQUIRED COMPONENTS vtkimporter)
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingCore RenderingOpenGL2)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE lib3dsc::vtkimporter VTK::CommonCore VTK::RenderingCore
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS consumer MODULES lib3dsc::VTKImporter VTK::RenderingOpenGL2)
