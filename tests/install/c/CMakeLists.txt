# A C program against an installed lib3dsc: find_package gives lib3dsc::core
# (run.cmake builds the same source with pkg-config too).
cmake_minimum_required(VERSION 3.16)
project(lib3dsc_consumer_c C)
find_package(lib3dsc 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE lib3dsc::core)
