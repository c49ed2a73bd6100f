# A C++ program against an installed lib3dsc's scene layer (components core
# and cxx); run.cmake builds the same source with pkg-config lib3dsc-cxx too.
cmake_minimum_required(VERSION 3.16)
project(lib3dsc_consumer_cxx CXX)
find_package(lib3dsc 0.1 REQUIRED COMPONENTS core cxx)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE lib3dsc::cxx)
