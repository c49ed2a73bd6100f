# The firmware example: model_stats.c is the part a device runs (no malloc,
# no stdio).  A bare-metal toolchain (CMAKE_SYSTEM_NAME Generic) links it
# into a Cortex-M image; a host build links it into firmware_host and tests
# it on every data file.
add_library(firmware_stats STATIC model_stats.c)
target_link_libraries(firmware_stats PUBLIC lib3dsc::core)
target_include_directories(firmware_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(firmware_stats PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
set(firmware_warnings -pedantic -Wall -Wextra -Wconversion -Werror)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(firmware_stats PRIVATE ${firmware_warnings} -ffreestanding)
endif()

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_executable(firmware_cm4 main_cortexm.c startup_cortexm.c)
  # libgcc after the core: it supplies the division helpers the core calls
  target_link_libraries(firmware_cm4 PRIVATE firmware_stats lib3dsc::core gcc)
  target_compile_options(firmware_cm4 PRIVATE ${firmware_warnings} -ffreestanding)
  # Per-function stack use and the call graph, summed by check_sizes.py.
  set(stack_info -fstack-usage -fcallgraph-info=su)
  target_compile_options(lib3dsc_core PRIVATE ${stack_info})
  target_compile_options(firmware_stats PRIVATE ${stack_info})
  target_compile_options(firmware_cm4 PRIVATE ${stack_info})
  # memcpy's and memset's loops must not be turned back into calls to themselves
  set_source_files_properties(startup_cortexm.c PROPERTIES COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)
  target_link_options(firmware_cm4 PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/cortex-m4.ld
                      -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/firmware_cm4.map)
  set_target_properties(firmware_cm4 PROPERTIES SUFFIX .elf
                        LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m4.ld)
elseif(BUILD_TESTING)
  add_executable(firmware_host main_host.c)
  target_link_libraries(firmware_host PRIVATE firmware_stats)
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(firmware_host PRIVATE -Wall -Wextra -Werror)
  endif()
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(tool_arg)
  if(TARGET 3dsc)
    set(tool_arg $<TARGET_FILE:3dsc>)
  endif()
  add_test(NAME firmware:host
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.py
            $<TARGET_FILE:firmware_host> ${PROJECT_SOURCE_DIR}/data ${tool_arg})
endif()
