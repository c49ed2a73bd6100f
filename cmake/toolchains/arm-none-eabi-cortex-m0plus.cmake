# Bare-metal Cortex-M0+ (ARMv6-M) with Debian's gcc-arm-none-eabi: the core
# alone (and the firmware example), freestanding, size-optimised.
#   cmake -B build/cm0 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi-cortex-m0plus.cmake \
#         -DCMAKE_BUILD_TYPE=MinSizeRel
set(LIB3DSC_ARM_CPU cortex-m0plus)
# the board of the firmware example: an nRF51 (QEMU microbit)
set(LIB3DSC_ARM_FIRMWARE_CORE cm0)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
