# What every bare-metal Cortex-M build shares, with Debian's gcc-arm-none-eabi:
# included by arm-none-eabi-cortex-*.cmake after they set LIB3DSC_ARM_CPU (gcc's
# -mcpu) and LIB3DSC_ARM_FIRMWARE_CORE (the firmware example's board).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "")
# No C library to link a test program against: probe by compiling only.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_C_FLAGS_INIT "-mcpu=${LIB3DSC_ARM_CPU} -mthumb -ffreestanding -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-nostdlib -Wl,--gc-sections")

# A microcontroller has no files: no stdio helpers, no tool, no host tests.
set(LIB3DSC_WITH_STDIO OFF CACHE BOOL "")
set(LIB3DSC_BUILD_TOOLS OFF CACHE BOOL "")
set(LIB3DSC_BUILD_TESTS OFF CACHE BOOL "")
set(LIB3DSC_FIRMWARE_CORE ${LIB3DSC_ARM_FIRMWARE_CORE} CACHE STRING "")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
