# A consumer of an installed lib3dsc: find_package and pkg-config both work.
cmake_minimum_required(VERSION 3.16)
project(lib3dsc_consumer C)
find_package(lib3dsc 0.1 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE lib3dsc::core)
