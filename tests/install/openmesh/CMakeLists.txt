# An OpenMesh program against an installed lib3dsc: linking lib3dsc::openmesh
# is all it does for .3ds.
cmake_minimum_required(VERSION 3.16)
project(lib3dsc_consumer_openmesh CXX)
find_package(lib3dsc 0.1 REQUIRED COMPONENTS openmesh)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE lib3dsc::openmesh)  # nothing else, OpenMesh included
