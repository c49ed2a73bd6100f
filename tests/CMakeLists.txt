# Tests of the core and the 3dsc tool.  Data files live in ${PROJECT_SOURCE_DIR}/data.
set(LIB3DSC_DATA ${PROJECT_SOURCE_DIR}/data)
find_package(Python3 COMPONENTS Interpreter REQUIRED)

add_library(lib3dsc_testkit STATIC core/testkit.c)
target_link_libraries(lib3dsc_testkit PUBLIC lib3dsc::core)
target_include_directories(lib3dsc_testkit PUBLIC core)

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

# Feed-size and suspend equivalence, one test per file.
lib3dsc_core_test(test_feed)
foreach(f ${LIB3DSC_ALL_DATA})
  add_test(NAME feed:${f} COMMAND test_feed ${LIB3DSC_DATA}/${f})
endforeach()

# Parses that start inside chunks or seek over skipped bytes, against the
# whole parse of every file; the refused starts.
lib3dsc_core_test(test_partial)
set(LIB3DSC_ALL_PATHS ${LIB3DSC_ALL_DATA})
list(TRANSFORM LIB3DSC_ALL_PATHS PREPEND ${LIB3DSC_DATA}/)
add_test(NAME core:test_partial COMMAND test_partial ${LIB3DSC_ALL_PATHS})

# The writer: refusals, the splitter, and a byte-exact round trip of every
# well-formed file under each length strategy.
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

foreach(t test_chunks test_malformed test_api test_placement)
  lib3dsc_core_test(${t})
  add_test(NAME core:${t} COMMAND ${t})
endforeach()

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
endif()

# The core's objects need nothing from a C library but memcpy, and hold no
# writable globals.  Sanitizer builds add runtime imports of their own.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND NOT BUILD_SHARED_LIBS
   AND NOT CMAKE_C_FLAGS MATCHES "sanitize")
  find_program(LIB3DSC_NM NAMES nm llvm-nm)
  if(LIB3DSC_NM)
    add_test(NAME core:symbols
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.py
              ${LIB3DSC_NM} $<TARGET_FILE:lib3dsc_core>)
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

# Peer readers (test-only): lib3ds 1.3 and assimp check the files we write.
find_path(LIB3DSC_PEER_LIB3DS_INCLUDE lib3ds/file.h)
find_library(LIB3DSC_PEER_LIB3DS NAMES 3ds)
find_path(LIB3DSC_PEER_ASSIMP_INCLUDE assimp/cimport.h)
find_library(LIB3DSC_PEER_ASSIMP NAMES assimp)
if(LIB3DSC_PEER_LIB3DS AND LIB3DSC_PEER_LIB3DS_INCLUDE AND LIB3DSC_PEER_ASSIMP AND LIB3DSC_PEER_ASSIMP_INCLUDE)
  add_executable(probe_lib3ds peers/probe_lib3ds.c)
  target_include_directories(probe_lib3ds SYSTEM PRIVATE ${LIB3DSC_PEER_LIB3DS_INCLUDE})
  target_link_libraries(probe_lib3ds PRIVATE ${LIB3DSC_PEER_LIB3DS})
  add_executable(probe_assimp peers/probe_assimp.c)
  target_include_directories(probe_assimp SYSTEM PRIVATE ${LIB3DSC_PEER_ASSIMP_INCLUDE})
  target_link_libraries(probe_assimp PRIVATE ${LIB3DSC_PEER_ASSIMP})
  set(LIB3DSC_HAVE_PEERS ON)
elseif(LIB3DSC_REQUIRE_PEERS)
  message(FATAL_ERROR "lib3ds and assimp are needed for the peer tests (Debian: scripts/deps.sh bench)")
endif()

# The scene layer's keyframer against lib3ds 1.3's evaluation (test-only peer).
if(LIB3DSC_HAVE_PEERS AND TARGET lib3dsc_cxx)
  add_executable(probe_lib3ds_eval peers/probe_lib3ds_eval.c)
  target_include_directories(probe_lib3ds_eval SYSTEM PRIVATE ${LIB3DSC_PEER_LIB3DS_INCLUDE})
  target_link_libraries(probe_lib3ds_eval PRIVATE ${LIB3DSC_PEER_LIB3DS} m)
  add_executable(test_keyframer_peer ${PROJECT_SOURCE_DIR}/scene/tests/test_keyframer_peer.cpp)
  target_link_libraries(test_keyframer_peer PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_keyframer_peer PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:keyframer_lib3ds COMMAND test_keyframer_peer $<TARGET_FILE:probe_lib3ds_eval> ${LIB3DSC_DATA})
  set_tests_properties(cxx:keyframer_lib3ds PROPERTIES LABELS peer)
  # What lib3ds and assimp read of files write_scene wrote.
  add_executable(test_write_peers ${PROJECT_SOURCE_DIR}/scene/tests/test_write_peers.cpp)
  target_link_libraries(test_write_peers PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_write_peers PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:write_peers COMMAND test_write_peers $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp>
           ${LIB3DSC_DATA} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cxx:write_peers PROPERTIES LABELS peer)
endif()

# data/dialects/ is what tests/make_dialects.py makes from its origins.
add_test(NAME data:dialects
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_dialects.py --check ${LIB3DSC_DATA})
# data/keyframed/ is what tests/make_keyframed.py makes from its origins.
add_test(NAME data:keyframed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_keyframed.py --check ${LIB3DSC_DATA})

if(LIB3DSC_BUILD_TOOLS)
  # 3dsc copy and repair: byte-identical copies, repairs (read back by lib3ds), refusals.
  add_test(NAME tool:copy
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_copy.py
            $<TARGET_FILE:3dsc> ${LIB3DSC_DATA} ${CMAKE_CURRENT_BINARY_DIR}/copy-work
            $<$<BOOL:${LIB3DSC_HAVE_PEERS}>:$<TARGET_FILE:probe_lib3ds>>)
endif()
if(LIB3DSC_BUILD_TOOLS AND LIB3DSC_HAVE_PEERS)
  # Damaged data files, repaired: strict-valid, and read by lib3ds and assimp
  # with the counts 3dsc info gives.
  add_test(NAME tool:repair_peers
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_repair_peers.py
            $<TARGET_FILE:3dsc> $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp>
            ${LIB3DSC_DATA} ${CMAKE_CURRENT_BINARY_DIR}/repair-peers-work)
  set_tests_properties(tool:repair_peers PROPERTIES LABELS peer)
endif()
if(LIB3DSC_BUILD_EXAMPLES AND LIB3DSC_BUILD_TOOLS AND LIB3DSC_HAVE_PEERS)
  add_test(NAME example:write_scene
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py
            $<TARGET_FILE:write_scene> $<TARGET_FILE:3dsc> $<TARGET_FILE:probe_lib3ds>
            $<TARGET_FILE:probe_assimp> ${CMAKE_CURRENT_BINARY_DIR}/example-work)
endif()
