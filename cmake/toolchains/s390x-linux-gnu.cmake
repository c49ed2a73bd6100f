# Cross build for 64-bit big-endian IBM Z with Debian's gcc-s390x-linux-gnu;
# ctest runs the test programs under qemu-user.
#   cmake -B build/s390x -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/s390x-linux-gnu.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR s390x)

set(LIB3DSC_CROSS_PREFIX s390x-linux-gnu-)
set(CMAKE_C_COMPILER ${LIB3DSC_CROSS_PREFIX}gcc)
set(CMAKE_CXX_COMPILER ${LIB3DSC_CROSS_PREFIX}g++)

set(CMAKE_FIND_ROOT_PATH /usr/s390x-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The loader and libc of the cross toolchain's sysroot.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-s390x -L /usr/s390x-linux-gnu)
