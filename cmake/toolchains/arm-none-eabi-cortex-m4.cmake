# Bare-metal Cortex-M4 with Debian's gcc-arm-none-eabi: the core alone (and
# the firmware example), freestanding, size-optimised.
#   cmake -B build/cm4 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi-cortex-m4.cmake \
#         -DCMAKE_BUILD_TYPE=MinSizeRel
set(LIB3DSC_ARM_CPU cortex-m4)
# the board of the firmware example: an STM32F4 (QEMU netduinoplus2)
set(LIB3DSC_ARM_FIRMWARE_CORE cm4)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
