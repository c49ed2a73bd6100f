# The steps of the install tests (registered in CMakeLists.txt beside this file):
#   STEP=prefix    cmake --install BUILD into a fresh PREFIX (the fixture the others use)
#   STEP=tool      PREFIX/bin/3dsc info --json DATA/FILE: its FIELDS as in expected.jsonl
#   STEP=consumer  configure and build the project in PROJECT against PREFIX, in a fresh
#                  WORK; with FILE, run WORK/build/consumer DATA/FILE and compare its output
#                  with the FIELDS (comma-separated) of FILE's line in DATA/expected.jsonl; with PKG, build
#                  PROJECT/SOURCE with `pkg-config --cflags --libs PKG` too and run it the same
#   STEP=missing   build and install a core-only lib3dsc from SRC into WORK/prefix, then
#                  run the checks of missing/ (optional, required, version)
# Every configure gets the main build's GENERATOR, CC, CXX, C_FLAGS, CXX_FLAGS, LINK_FLAGS
# and LAUNCHER, so a sanitizer build's consumers link its runtime.
cmake_minimum_required(VERSION 3.19)  # string(JSON)

function(fail)
  string(JOIN "" text ${ARGN})
  message(FATAL_ERROR "${text}")
endfunction()

# configure_build(<source dir> <build dir> [-D...]): fresh configure, then build.
function(configure_build src bin)
  file(REMOVE_RECURSE "${bin}")
  set(args -S "${src}" -B "${bin}" -G "${GENERATOR}" "-DCMAKE_C_COMPILER=${CC}"
    "-DCMAKE_C_FLAGS=${C_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
  if(CXX)
    list(APPEND args "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
  endif()
  if(LAUNCHER)
    list(APPEND args "-DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER}" "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} ${args} ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    fail("configuring ${src} failed:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${bin}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    fail("building ${src} failed:\n${out}\n${err}")
  endif()
endfunction()

# fields_of(<json> <out>): "f1 v1 f2 v2 ..." for the FIELDS of a JSON object.
function(fields_of json out)
  set(text "")
  string(REPLACE "," ";" fields "${FIELDS}")
  foreach(f IN LISTS fields)
    string(JSON v GET "${json}" ${f})
    string(APPEND text "${f} ${v} ")
  endforeach()
  string(STRIP "${text}" text)
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# expected(<out>): fields_of FILE's line in DATA/expected.jsonl, the reference
# counts the other tests check too.
function(expected out)
  file(STRINGS "${DATA}/expected.jsonl" lines)
  foreach(line IN LISTS lines)
    string(JSON name GET "${line}" file)
    if(name STREQUAL FILE)
      fields_of("${line}" want)
      set(${out} "${want}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  fail("${FILE} has no line in ${DATA}/expected.jsonl")
endfunction()

# expect_run(<label> <program>): its output on DATA/FILE is expected()'s line.
function(expect_run label program)
  expected(want)
  execute_process(COMMAND "${program}" "${DATA}/${FILE}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc OR NOT out STREQUAL "${want}\n")
    fail("${label}: exit ${rc}, printed '${out}' (${err}), expected '${want}'")
  endif()
  message(STATUS "${label}: ${want}")
endfunction()

if(STEP STREQUAL "prefix")
  file(REMOVE_RECURSE "${PREFIX}")
  execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    fail("cmake --install ${BUILD} failed:\n${out}\n${err}")
  endif()
  message(STATUS "installed ${BUILD} into ${PREFIX}")

elseif(STEP STREQUAL "tool")
  expected(want)
  execute_process(COMMAND "${PREFIX}/bin/3dsc" info --json "${DATA}/${FILE}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(rc)
    fail("installed 3dsc info --json ${FILE}: exit ${rc}: ${err}")
  endif()
  fields_of("${json}" got)
  if(NOT got STREQUAL want)
    fail("installed 3dsc info --json ${FILE}: '${got}', expected '${want}'")
  endif()
  message(STATUS "installed 3dsc: ${got}")

elseif(STEP STREQUAL "consumer")
  configure_build("${PROJECT}" "${WORK}/build" "-DCMAKE_PREFIX_PATH=${PREFIX}" ${PROJECT_ARGS})
  if(FILE)
    expect_run("find_package consumer ${PROJECT}" "${WORK}/build/consumer")
  endif()
  if(PKG)
    set(ENV{PKG_CONFIG_PATH} "${PREFIX}/${LIBDIR}/pkgconfig")
    execute_process(COMMAND pkg-config --cflags --libs ${PKG}
      OUTPUT_VARIABLE flags RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(rc)
      fail("pkg-config --cflags --libs ${PKG} failed (PKG_CONFIG_PATH=$ENV{PKG_CONFIG_PATH})")
    endif()
    if(SOURCE MATCHES "\\.c$")
      set(compiler ${CC})
      set(lang_flags ${C_FLAGS})
    else()
      set(compiler ${CXX})
      set(lang_flags "${CXX_FLAGS} -std=c++17")
    endif()
    separate_arguments(flags UNIX_COMMAND "${lang_flags} ${PROJECT}/${SOURCE} ${flags} ${LINK_FLAGS}")
    # the rpath only matters when the core is a shared library
    execute_process(COMMAND ${compiler} ${flags} "-Wl,-rpath,${PREFIX}/${LIBDIR}" -o "${WORK}/pkg-consumer"
      RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(rc)
      fail("pkg-config consumer did not build: ${compiler} ${flags}\n${err}")
    endif()
    expect_run("pkg-config ${PKG} consumer" "${WORK}/pkg-consumer")
  endif()

elseif(STEP STREQUAL "missing")
  configure_build("${SRC}" "${WORK}/core-build" -DLIB3DSC_BUILD_TESTS=OFF -DLIB3DSC_BUILD_TOOLS=OFF
    -DLIB3DSC_BUILD_EXAMPLES=OFF)
  file(REMOVE_RECURSE "${WORK}/prefix")
  execute_process(COMMAND ${CMAKE_COMMAND} --install "${WORK}/core-build" --prefix "${WORK}/prefix"
    RESULT_VARIABLE rc OUTPUT_QUIET)
  if(rc)
    fail("installing the core-only build failed")
  endif()
  set(checks "${SRC}/tests/install/missing")
  configure_build("${checks}" "${WORK}/optional" "-DCMAKE_PREFIX_PATH=${WORK}/prefix" -DMODE=optional)
  configure_build("${checks}" "${WORK}/version" "-DCMAKE_PREFIX_PATH=${WORK}/prefix" -DMODE=version
    "-DVERSION=${VERSION}")
  file(REMOVE_RECURSE "${WORK}/required")
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${checks}" -B "${WORK}/required"
      "-DCMAKE_PREFIX_PATH=${WORK}/prefix" -DMODE=required
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  foreach(option LIB3DSC_BUILD_VTK LIB3DSC_BUILD_OPENMESH)
    if(NOT rc OR NOT err MATCHES "-D${option}=ON")
      fail("REQUIRED COMPONENTS vtk openmesh on a core-only prefix: exit ${rc}, no -D${option}=ON in:\n${err}")
    endif()
  endforeach()
  message(STATUS "core-only prefix: components FOUND FALSE with the options named; REQUIRED fails; version checked")

else()
  fail("STEP is prefix, tool, consumer or missing")
endif()
