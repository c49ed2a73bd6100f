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
  # The board: the toolchain file names the core (cm4: an STM32F4, QEMU's
  # netduinoplus2; cm0: an nRF51, QEMU's microbit).
  set(LIB3DSC_FIRMWARE_CORE cm4 CACHE STRING "Core of the firmware image: cm4 (STM32F4) or cm0 (nRF51)")
  set_property(CACHE LIB3DSC_FIRMWARE_CORE PROPERTY STRINGS cm4 cm0)
  if(LIB3DSC_FIRMWARE_CORE STREQUAL "cm4")
    set(fw_board board_stm32f4.c)
    set(fw_ld ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m4.ld)
  elseif(LIB3DSC_FIRMWARE_CORE STREQUAL "cm0")
    set(fw_board board_nrf51.c)
    set(fw_ld ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m0.ld)
  else()
    message(FATAL_ERROR "LIB3DSC_FIRMWARE_CORE is cm4 or cm0, not ${LIB3DSC_FIRMWARE_CORE}")
  endif()
  # Per-function stack use and the call graph, summed by check_sizes.py.
  set(stack_info -fstack-usage -fcallgraph-info=su)
  target_compile_options(lib3dsc_core PRIVATE ${stack_info})
  target_compile_options(firmware_stats PRIVATE ${stack_info})
  # memcpy's and memset's loops must not be turned back into calls to themselves
  set_source_files_properties(startup_cortexm.c PROPERTIES COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)

  # firmware_image(NAME STATS CORE): NAME.elf, the example over the core library CORE
  function(firmware_image name stats core)
    add_executable(${name} main_cortexm.c startup_cortexm.c ${fw_board})
    # libgcc after the core: it supplies the division helpers the core calls
    target_link_libraries(${name} PRIVATE ${stats} ${core} gcc)
    target_compile_options(${name} PRIVATE ${firmware_warnings} -ffreestanding ${stack_info})
    target_link_options(${name} PRIVATE -T${fw_ld} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
    set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${fw_ld})
  endfunction()
  # The example over the core as configured (LIB3DSC_PROFILE, LIB3DSC_NAMES).
  firmware_image(firmware_${LIB3DSC_FIRMWARE_CORE} firmware_stats lib3dsc::core)

  # The decoder again in each profile, with and without names, for the
  # budgets (check_sizes.py) and the runs under QEMU: firmware_<core>_<variant>.
  set(fw_variants full full_nonames geometry geometry_nonames)
  set(fw_defs_full "")
  set(fw_defs_full_nonames LIB3DSC_NO_NAMES)
  set(fw_defs_geometry LIB3DSC_PROFILE_GEOMETRY)
  set(fw_defs_geometry_nonames LIB3DSC_PROFILE_GEOMETRY LIB3DSC_NO_NAMES)
  set(fw_decoder reader layout table error pull)
  list(TRANSFORM fw_decoder PREPEND ${PROJECT_SOURCE_DIR}/lib3dsc/src/)
  list(TRANSFORM fw_decoder APPEND .c)
  set(fw_images "")
  foreach(v ${fw_variants})
    add_library(lib3dsc_${v} STATIC ${fw_decoder})
    target_include_directories(lib3dsc_${v} PUBLIC ${PROJECT_SOURCE_DIR}/lib3dsc/include)
    target_compile_definitions(lib3dsc_${v} PUBLIC LIB3DSC_STATIC ${fw_defs_${v}})
    target_compile_options(lib3dsc_${v} PRIVATE $<TARGET_PROPERTY:lib3dsc_core,COMPILE_OPTIONS> -ffreestanding)
    set_target_properties(lib3dsc_${v} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                          C_VISIBILITY_PRESET hidden)
    add_library(firmware_stats_${v} STATIC model_stats.c)
    target_link_libraries(firmware_stats_${v} PUBLIC lib3dsc_${v})
    target_include_directories(firmware_stats_${v} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(firmware_stats_${v} PRIVATE ${firmware_warnings} -ffreestanding ${stack_info})
    set_target_properties(firmware_stats_${v} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    firmware_image(firmware_${LIB3DSC_FIRMWARE_CORE}_${v} firmware_stats_${v} lib3dsc_${v})
    list(APPEND fw_images firmware_${LIB3DSC_FIRMWARE_CORE}_${v})
  endforeach()
  add_custom_target(firmware_variants DEPENDS ${fw_images})

  # The budgets of this core (check_sizes.py), and the images run on the
  # emulated board (check_qemu.py, ctest in this build directory).
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME firmware:sizes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes.py ${PROJECT_BINARY_DIR})
  find_program(LIB3DSC_QEMU_SYSTEM_ARM qemu-system-arm)
  set(LIB3DSC_FIRMWARE_REFERENCE "" CACHE FILEPATH
      "firmware_host of a host build: the damaged file's error code and offset must be its")
  if(LIB3DSC_QEMU_SYSTEM_ARM)
    if(LIB3DSC_FIRMWARE_CORE STREQUAL "cm4")
      set(fw_qemu --board netduinoplus2)
      set(fw_unaligned loads)
    else()
      set(fw_qemu --board microbit)
      set(fw_unaligned faults)
    endif()
    set(fw_check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_qemu.py ${fw_qemu})
    set(fw_data ${PROJECT_SOURCE_DIR}/data)
    # The emulator takes a byte per handover between its threads (the
    # STM32's UART holds one byte, the nRF51's six): 3-15 KB/s on a busy
    # 2-core host.  So: the files of expected.jsonl up to 6000 bytes, one
    # large mesh, the small refused inputs and (with the host reference) a
    # damaged file (truncated in a point array by the cut to 16 KiB); fewer
    # for the profiles in between.
    set(fw_full_small 6000)
    # (stall.3ds, 19 KB of mesh, and RotatingCube.3DS, 5 KB mostly keys, give
    # the instructions per byte of the README)
    set(fw_full misc-github/kjetilos_3ds-parser/stall.3ds threejs/portalgun/portalgun.3ds
        invalid/not-3ds/PAM.PRJ invalid/not-3ds/countries.prj invalid/assimp/empty.3ds)
    set(fw_geometry_small 6000)
    set(fw_geometry misc-github/kjetilos_3ds-parser/stall.3ds invalid/not-3ds/PAM.PRJ)
    set(fw_some_small 4000)
    set(fw_some invalid/not-3ds/PAM.PRJ)
    set(fw_ref "")
    if(LIB3DSC_FIRMWARE_REFERENCE)
      set(fw_ref --reference ${LIB3DSC_FIRMWARE_REFERENCE})
      list(APPEND fw_geometry invalid/assimp-history/pyramob@a8a1ca98.3DS@16384)
    else()
      message(STATUS "firmware:qemu tests without LIB3DSC_FIRMWARE_REFERENCE: no damaged file, no host comparison")
    endif()
    set(fw_img ${CMAKE_CURRENT_BINARY_DIR}/firmware_${LIB3DSC_FIRMWARE_CORE})
    foreach(run "full;full;fw_full" "geometry_nonames;geometry;fw_geometry" "full_nonames;full;fw_some"
                "geometry;geometry;fw_some")
      list(GET run 0 v)
      list(GET run 1 profile)
      list(GET run 2 files)
      add_test(NAME firmware:qemu:${v}
        COMMAND ${fw_check} --profile ${profile} ${fw_ref} --json ${CMAKE_CURRENT_BINARY_DIR}/qemu-${v}.json
                --small ${${files}_small} ${fw_img}_${v}.elf ${fw_data} ${${files}})
      set_tests_properties(firmware:qemu:${v} PROPERTIES TIMEOUT 180 LABELS qemu)
    endforeach()
    add_test(NAME firmware:qemu:unaligned
      COMMAND ${fw_check} --unaligned ${fw_unaligned} ${fw_img}.elf)
    set_tests_properties(firmware:qemu:unaligned PROPERTIES TIMEOUT 60 LABELS qemu)
  else()
    message(STATUS "qemu-system-arm not found: no firmware:qemu tests")
  endif()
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
