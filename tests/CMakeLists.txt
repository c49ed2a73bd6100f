# Tests of the core and the 3dsc tool.  Data files live in ${PROJECT_SOURCE_DIR}/data.
set(LIB3DSC_DATA ${PROJECT_SOURCE_DIR}/data)
find_package(Python3 COMPONENTS Interpreter REQUIRED)

add_library(lib3dsc_testkit STATIC core/testkit.c)
target_link_libraries(lib3dsc_testkit PUBLIC lib3dsc::core)
target_include_directories(lib3dsc_testkit PUBLIC core)
# What the C++ tests of the scene layer and the adapters include beside the
# testkit: checks with messages, data/expected.jsonl, built scenes (support/).
add_library(lib3dsc_test_support INTERFACE)
target_include_directories(lib3dsc_test_support INTERFACE support)
target_link_libraries(lib3dsc_test_support INTERFACE lib3dsc_testkit)

function(lib3dsc_core_test name)
  add_executable(${name} core/${name}.c)
  target_link_libraries(${name} PRIVATE lib3dsc_testkit)
endfunction()

# Every well-formed data file, and the damaged ones.
file(GLOB_RECURSE LIB3DSC_ALL_DATA RELATIVE ${LIB3DSC_DATA}
  ${LIB3DSC_DATA}/*.3ds ${LIB3DSC_DATA}/*.3DS ${LIB3DSC_DATA}/*.prj ${LIB3DSC_DATA}/*.PRJ)
list(SORT LIB3DSC_ALL_DATA)
set(LIB3DSC_GOOD_DATA ${LIB3DSC_ALL_DATA})
list(FILTER LIB3DSC_GOOD_DATA EXCLUDE REGEX "^invalid/")
set(LIB3DSC_BAD_DATA ${LIB3DSC_ALL_DATA})
list(FILTER LIB3DSC_BAD_DATA INCLUDE REGEX "^invalid/")

# The files the feed and partial-parse tests take: every one, except in a
# cross build (s390x, run under qemu-user at some 50x the native time), where
# they take the files up to 300 KB.  Byte order is what that build checks and
# every file below the line exercises it; the four above it are parsed whole
# there too (scripts/test.sh compares 3dsc info and dump on every data file),
# and fed and started inside by every native build.
set(LIB3DSC_FEED_DATA ${LIB3DSC_ALL_DATA})
if(CMAKE_CROSSCOMPILING)
  foreach(f ${LIB3DSC_ALL_DATA})
    file(SIZE ${LIB3DSC_DATA}/${f} size)
    if(size GREATER 300000)
      list(REMOVE_ITEM LIB3DSC_FEED_DATA ${f})
    endif()
  endforeach()
endif()

# Feed-size and suspend equivalence, one test per file.
lib3dsc_core_test(test_feed)
foreach(f ${LIB3DSC_FEED_DATA})
  add_test(NAME feed:${f} COMMAND test_feed ${LIB3DSC_DATA}/${f})
endforeach()

# Parses that start inside chunks or seek over skipped bytes, against the
# whole parse of every file; the refused starts.
lib3dsc_core_test(test_partial)
set(LIB3DSC_ALL_PATHS ${LIB3DSC_ALL_DATA})
list(TRANSFORM LIB3DSC_ALL_PATHS PREPEND ${LIB3DSC_DATA}/)
set(LIB3DSC_FEED_PATHS ${LIB3DSC_FEED_DATA})
list(TRANSFORM LIB3DSC_FEED_PATHS PREPEND ${LIB3DSC_DATA}/)
add_test(NAME core:test_partial COMMAND test_partial ${LIB3DSC_FEED_PATHS})

# The writer: refusals, the splitter, and a byte-exact round trip of every
# well-formed file under each length strategy.
# Under the geometry profile these suites are left out (their cases are of
# materials, cameras, the keyframer ...); test_profiles checks its events
# against the full profile's instead.
set(LIB3DSC_FULL_ONLY "")
if(LIB3DSC_PROFILE STREQUAL "geometry")
  set(LIB3DSC_FULL_ONLY DISABLED)
endif()

lib3dsc_core_test(test_writer)
set(LIB3DSC_GOOD_PATHS ${LIB3DSC_GOOD_DATA})
list(TRANSFORM LIB3DSC_GOOD_PATHS PREPEND ${LIB3DSC_DATA}/)
add_test(NAME core:test_writer COMMAND test_writer ${LIB3DSC_GOOD_PATHS})

# The summary and repair APIs: hand-made bytes, the reference counts of
# data/expected.jsonl, damaged inputs and the APIs' own errors.
lib3dsc_core_test(test_summary)
add_test(NAME core:test_summary COMMAND test_summary ${LIB3DSC_DATA})
lib3dsc_core_test(test_repair)
add_test(NAME core:test_repair COMMAND test_repair ${LIB3DSC_GOOD_PATHS})

foreach(t test_chunks test_malformed test_api test_placement test_testkit)
  lib3dsc_core_test(${t})
  add_test(NAME core:${t} COMMAND ${t})
endforeach()
if(LIB3DSC_FULL_ONLY)
  set_tests_properties(core:test_writer core:test_summary core:test_repair core:test_malformed core:test_api
                       core:test_placement PROPERTIES DISABLED ON)
endif()

# The geometry profile's events against the full profile's, for every data
# file, the fuzz seeds and regressions, whatever the build's profile: the
# test compiles the decoder in both (and without names) itself.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")  # -include; dirent.h
set(LIB3DSC_DECODER_SOURCES reader layout table error pull)
list(TRANSFORM LIB3DSC_DECODER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/lib3dsc/src/)
list(TRANSFORM LIB3DSC_DECODER_SOURCES APPEND .c)
foreach(variant "full;full_" "geometry;geo_;LIB3DSC_PROFILE_GEOMETRY" "nonames;nn_;LIB3DSC_NO_NAMES")
  list(GET variant 0 name)
  list(GET variant 1 prefix)
  set(defs "")
  list(LENGTH variant n)
  if(n GREATER 2)
    list(GET variant 2 defs)
  endif()
  add_library(test_profiles_${name} STATIC ${LIB3DSC_DECODER_SOURCES})
  target_include_directories(test_profiles_${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib3dsc/include)
  target_compile_definitions(test_profiles_${name} PRIVATE LIB3DSC_STATIC TEST_PROFILES_PREFIX=${prefix} ${defs})
  target_compile_options(test_profiles_${name} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/core/test_profiles_rename.h)
  set_target_properties(test_profiles_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
endforeach()
add_executable(test_profiles core/test_profiles.c ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_digest.c)
target_include_directories(test_profiles PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
target_link_libraries(test_profiles PRIVATE test_profiles_full test_profiles_geometry test_profiles_nonames
                      lib3dsc_testkit)
set(LIB3DSC_ALL_AND_FUZZ ${LIB3DSC_ALL_PATHS} ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus
    ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions ${PROJECT_BINARY_DIR}/tests/fuzz/merged)
add_test(NAME core:test_profiles COMMAND test_profiles ${LIB3DSC_ALL_AND_FUZZ})
endif()

# The layouts are internal data: the test builds layout.c in, so it reads
# them whether the core is a static or a shared library.
lib3dsc_core_test(test_layout)
target_sources(test_layout PRIVATE ${PROJECT_SOURCE_DIR}/lib3dsc/src/layout.c)
target_include_directories(test_layout PRIVATE ${PROJECT_SOURCE_DIR}/lib3dsc/src)
add_test(NAME core:test_layout COMMAND test_layout)

if(LIB3DSC_BUILD_TOOLS)
  # 3dsc info --json equals the reference counts and bounds for every file.
  add_test(NAME tool:reference
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.py
            $<TARGET_FILE:3dsc> ${LIB3DSC_DATA})
  add_test(NAME tool:cli
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py
            $<TARGET_FILE:3dsc> ${LIB3DSC_DATA})
  lib3dsc_python_tests(tool:cli)
endif()
# The scripted tests' check tally itself: no checks, or a failed one, fails.
add_test(NAME support:checking COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_checking.py)
lib3dsc_python_tests(support:checking)

# The core's objects need nothing from a C library but memcpy, and hold no
# writable globals.  Sanitizer builds add runtime imports of their own.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND NOT BUILD_SHARED_LIBS
   AND NOT CMAKE_C_FLAGS MATCHES "sanitize")
  find_program(LIB3DSC_NM NAMES nm llvm-nm)
  if(LIB3DSC_NM)
    add_test(NAME core:symbols
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.py
              ${LIB3DSC_NM} $<TARGET_FILE:lib3dsc_core>)
  else()
    lib3dsc_test_skipped(core:symbols "nm (or llvm-nm) not found")
  endif()
endif()

# cmake --install, then consumers of the installed prefix (C, C++, VTK, OpenMesh).
add_subdirectory(install)

# The public header compiles as C++.
include(CheckLanguage)
check_language(CXX)
if(CMAKE_CXX_COMPILER)
  enable_language(CXX)
  add_executable(test_header_cxx core/test_header_cxx.cpp)
  target_link_libraries(test_header_cxx PRIVATE lib3dsc::core)
  set_target_properties(test_header_cxx PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(test_header_cxx PRIVATE -Wall -Wextra -pedantic -Werror)
  endif()
  add_test(NAME core:header_cxx COMMAND test_header_cxx ${LIB3DSC_DATA}/assimp/models/3DS/test1.3ds)
endif()

# Peer readers (test-only, found by cmake/lib3dscTests.cmake): lib3ds 1.3 and
# assimp check the files we write, through these probes.
if(LIB3DSC_HAVE_PEERS)
  add_executable(probe_lib3ds peers/probe_lib3ds.c)
  target_link_libraries(probe_lib3ds PRIVATE lib3dsc::peer_lib3ds)
  add_executable(probe_assimp peers/probe_assimp.c)
  target_link_libraries(probe_assimp PRIVATE lib3dsc::peer_assimp)
endif()
# lib3ds 1.3's keyframer evaluation, the reference of the scene layer's
# (cxx:keyframer_lib3ds, scene/) and of the adapters' animated placement.
if(LIB3DSC_HAVE_PEERS AND TARGET lib3dsc_cxx)
  add_executable(probe_lib3ds_eval peers/probe_lib3ds_eval.c)
  target_link_libraries(probe_lib3ds_eval PRIVATE lib3dsc::peer_lib3ds m)
endif()

# data/dialects/ is what tests/make_dialects.py makes from its origins.
add_test(NAME data:dialects
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_dialects.py --check ${LIB3DSC_DATA})
# data/keyframed/ is what tests/make_keyframed.py makes from its origins.
add_test(NAME data:keyframed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_keyframed.py --check ${LIB3DSC_DATA})
# data/sheared/ is what tests/make_sheared.py makes from its origins.
add_test(NAME data:sheared
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_sheared.py --check ${LIB3DSC_DATA})

if(LIB3DSC_BUILD_TOOLS)
  # 3dsc copy and repair: byte-identical copies, repairs (read back by lib3ds), refusals.
  add_test(NAME tool:copy
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_copy.py
            $<TARGET_FILE:3dsc> ${LIB3DSC_DATA} ${CMAKE_CURRENT_BINARY_DIR}/copy-work
            $<$<BOOL:${LIB3DSC_HAVE_PEERS}>:$<TARGET_FILE:probe_lib3ds>>)
  lib3dsc_python_tests(tool:copy)
endif()
if(LIB3DSC_BUILD_TOOLS AND NOT LIB3DSC_HAVE_PEERS)
  lib3dsc_peer_missing(tool:repair_peers "${LIB3DSC_PEERS_WHAT}")
elseif(LIB3DSC_BUILD_TOOLS)
  # Damaged data files, repaired: strict-valid, and read by lib3ds and assimp
  # with the counts 3dsc info gives.
  add_test(NAME tool:repair_peers
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_repair_peers.py
            $<TARGET_FILE:3dsc> $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp>
            ${LIB3DSC_DATA} ${CMAKE_CURRENT_BINARY_DIR}/repair-peers-work)
  set_tests_properties(tool:repair_peers PROPERTIES LABELS peer)
  lib3dsc_python_tests(tool:repair_peers)
endif()
if(LIB3DSC_BUILD_EXAMPLES AND LIB3DSC_BUILD_TOOLS AND NOT LIB3DSC_HAVE_PEERS)
  lib3dsc_peer_missing(example:write_scene "${LIB3DSC_PEERS_WHAT}")
elseif(LIB3DSC_BUILD_EXAMPLES AND LIB3DSC_BUILD_TOOLS)
  add_test(NAME example:write_scene
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py
            $<TARGET_FILE:write_scene> $<TARGET_FILE:3dsc> $<TARGET_FILE:probe_lib3ds>
            $<TARGET_FILE:probe_assimp> ${CMAKE_CURRENT_BINARY_DIR}/example-work)
  lib3dsc_python_tests(example:write_scene)
endif()

# The include rule of docs/architecture.md over every tracked source file, and
# the check itself on a planted tree (it must find what is planted).
add_test(NAME house:includes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME house:includes:self-test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py --self-test)
