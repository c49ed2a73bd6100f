# The fuzz targets: the reader and the writer round trip.  Every build
# compiles both with a plain main() (fuzz_replay) and replays the seed
# corpus and the regression files through both; with LIB3DSC_BUILD_FUZZ=ON
# and clang each is also linked against libFuzzer, with an instrumented core.
add_library(lib3dsc_fuzz_targets STATIC fuzz_reader.c fuzz_writer.c fuzz_digest.c)
target_link_libraries(lib3dsc_fuzz_targets PUBLIC lib3dsc::core)
target_include_directories(lib3dsc_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lib3dsc_fuzz_targets PRIVATE LIB3DSC_FUZZ_LIBRARY)
set_target_properties(lib3dsc_fuzz_targets PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)

add_executable(fuzz_replay replay.c)
target_link_libraries(fuzz_replay PRIVATE lib3dsc_fuzz_targets)

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(lib3dsc_fuzz_targets PRIVATE -Wall -Wextra -Werror)
  target_compile_options(fuzz_replay PRIVATE -Wall -Wextra -Werror)
endif()

# merged.tar.gz and merged-writer.tar.gz: what the long runs of the reader
# and the writer target found, minimised (libFuzzer -merge=1, inputs up to
# 1 KiB); unpacked here, into one directory, and replayed with the seeds.
set(LIB3DSC_FUZZ_MERGED ${CMAKE_CURRENT_BINARY_DIR}/merged)
file(REMOVE_RECURSE ${LIB3DSC_FUZZ_MERGED})
file(MAKE_DIRECTORY ${LIB3DSC_FUZZ_MERGED})
foreach(archive merged.tar.gz merged-writer.tar.gz)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${archive})
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf ${CMAKE_CURRENT_SOURCE_DIR}/${archive}
                  WORKING_DIRECTORY ${LIB3DSC_FUZZ_MERGED} RESULT_VARIABLE untar)
  if(untar)
    message(FATAL_ERROR "cannot unpack tests/fuzz/${archive}: ${untar}")
  endif()
endforeach()

if(BUILD_TESTING)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  # The targets tell warnings apart by their texts: not without names.  The
  # regressions' recorded outcomes and the dictionary are the full profile's.
  if(LIB3DSC_NAMES)
    add_test(NAME fuzz:corpus COMMAND fuzz_replay ${dir}/corpus ${LIB3DSC_FUZZ_MERGED})
  endif()
  if(LIB3DSC_NAMES AND LIB3DSC_PROFILE STREQUAL "full")
    add_test(NAME fuzz:regressions COMMAND fuzz_replay --expect ${dir}/regressions/expected.txt)
    add_test(NAME fuzz:dict COMMAND fuzz_replay --check-dict ${dir}/3ds.dict)
  elseif(LIB3DSC_NAMES)
    add_test(NAME fuzz:regressions COMMAND fuzz_replay ${dir}/regressions)  # the invariants only
  endif()
endif()

# The scene layer's round trip (fuzz_scene.cpp: read, write_scene, read
# again, the same scene, a fixed point), where the scene layer is built:
# replayed over the seeds, both minimised corpora and the regressions of the
# core's targets and of cxx:write (the data files are cxx:write's).
if(TARGET lib3dsc_cxx)
  enable_language(CXX)
  add_executable(fuzz_scene_replay replay_scene.cpp fuzz_scene.cpp)
  target_link_libraries(fuzz_scene_replay PRIVATE lib3dsc::cxx lib3dsc_test_support)
  target_compile_options(fuzz_scene_replay PRIVATE ${LIB3DSC_CXX_WARNINGS})
  if(BUILD_TESTING)
    add_test(NAME fuzz:scene:corpus COMMAND fuzz_scene_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus
             ${LIB3DSC_FUZZ_MERGED})
    add_test(NAME fuzz:scene:regressions COMMAND fuzz_scene_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions
             ${PROJECT_SOURCE_DIR}/scene/tests/write_regressions)
  endif()
endif()

if(LIB3DSC_BUILD_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LIB3DSC_BUILD_FUZZ needs clang (libFuzzer): configure a new build "
                        "directory with CC=clang, or turn LIB3DSC_BUILD_FUZZ off")
  endif()
  include(CheckCSourceCompiles)
  unset(LIB3DSC_HAVE_LIBFUZZER CACHE)  # asked again each time: the runtime may have been installed since
  set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
  check_c_source_compiles([[
    #include <stddef.h>
    #include <stdint.h>
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { (void)data; (void)size; return 0; }
  ]] LIB3DSC_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT LIB3DSC_HAVE_LIBFUZZER)
    message(FATAL_ERROR "LIB3DSC_BUILD_FUZZ: ${CMAKE_C_COMPILER} cannot link -fsanitize=fuzzer; "
                        "libFuzzer's runtime is missing (Debian: libclang-rt-14-dev, scripts/deps.sh test)")
  endif()
  if(NOT CMAKE_C_FLAGS MATCHES "sanitize=")
    message(WARNING "LIB3DSC_BUILD_FUZZ without a sanitizer in CMAKE_C_FLAGS: "
                    "only the target's own checks will catch memory errors")
  endif()
  # Coverage feedback from the core itself, not just from the target, from a copy of the
  # core that only the fuzz targets link: instrumented code needs libFuzzer's runtime,
  # which 3dsc, the tests and the examples do not link.
  get_target_property(core_dir lib3dsc_core SOURCE_DIR)
  get_target_property(core_sources lib3dsc_core SOURCES)
  list(TRANSFORM core_sources PREPEND "${core_dir}/" REGEX "^[^/]")
  add_library(lib3dsc_core_fuzz STATIC ${core_sources})
  target_include_directories(lib3dsc_core_fuzz PUBLIC $<TARGET_PROPERTY:lib3dsc_core,INCLUDE_DIRECTORIES>)
  target_compile_definitions(lib3dsc_core_fuzz PUBLIC LIB3DSC_STATIC
                             $<TARGET_PROPERTY:lib3dsc_core,COMPILE_DEFINITIONS>)
  target_compile_options(lib3dsc_core_fuzz PRIVATE $<TARGET_PROPERTY:lib3dsc_core,COMPILE_OPTIONS>
                         -fsanitize=fuzzer-no-link)
  set_target_properties(lib3dsc_core_fuzz PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                        C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden)
  foreach(target fuzz_reader fuzz_writer)
    add_executable(${target} ${target}.c fuzz_digest.c)
    target_link_libraries(${target} PRIVATE lib3dsc_core_fuzz)
    set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer -Wall -Wextra -Werror)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  # fuzz_scene: the scene layer compiled with coverage too, on the instrumented core.
  if(TARGET lib3dsc_cxx)
    get_target_property(cxx_dir lib3dsc_cxx SOURCE_DIR)
    get_target_property(cxx_sources lib3dsc_cxx SOURCES)
    list(TRANSFORM cxx_sources PREPEND "${cxx_dir}/" REGEX "^[^/]")
    add_library(lib3dsc_cxx_fuzz STATIC ${cxx_sources})
    target_include_directories(lib3dsc_cxx_fuzz PUBLIC $<TARGET_PROPERTY:lib3dsc_cxx,INCLUDE_DIRECTORIES>)
    target_link_libraries(lib3dsc_cxx_fuzz PUBLIC lib3dsc_core_fuzz)
    target_compile_options(lib3dsc_cxx_fuzz PRIVATE -fsanitize=fuzzer-no-link)
    set_target_properties(lib3dsc_cxx_fuzz PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    add_executable(fuzz_scene fuzz_scene.cpp)
    target_link_libraries(fuzz_scene PRIVATE lib3dsc_cxx_fuzz lib3dsc_test_support)
    set_target_properties(fuzz_scene PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer ${LIB3DSC_CXX_WARNINGS})
    target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  endif()
endif()
