# Install tests: `cmake --install` of this build into a prefix under the build
# directory (install:prefix, a fixture), then consumer projects built against
# that prefix alone in fresh build directories and run on a data file.  The
# consumers get this build's compilers and flags, so they also pass in the
# sanitizer builds.  vtk:install (vtk_reader/) checks the Python package and
# 3dsc convert of the same prefix.
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscInstall.cmake)  # LIB3DSC_INSTALL_TEST_PREFIX
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(run ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
set(sample assimp/models/3DS/test1.3ds)
set(forward "-DGENERATOR=${CMAKE_GENERATOR}" "-DCC=${CMAKE_C_COMPILER}" "-DC_FLAGS=${CMAKE_C_FLAGS}"
  "-DCXX=${CMAKE_CXX_COMPILER}" "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
  "-DLAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}")

add_test(NAME install:prefix
  COMMAND ${CMAKE_COMMAND} -DSTEP=prefix -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${LIB3DSC_INSTALL_TEST_PREFIX}
          -P ${run})
set_tests_properties(install:prefix PROPERTIES FIXTURES_SETUP lib3dsc_prefix)

if(LIB3DSC_BUILD_TOOLS)
  add_test(NAME install:tool
    COMMAND ${CMAKE_COMMAND} -DSTEP=tool -DPREFIX=${LIB3DSC_INSTALL_TEST_PREFIX} -DDATA=${LIB3DSC_DATA}
            -DFILE=${sample} -DFIELDS=meshes,vertices,faces,materials -P ${run})
  set_tests_properties(install:tool PROPERTIES FIXTURES_REQUIRED lib3dsc_prefix)
endif()

# install:consumer:<name>: the project in <name>/ against the prefix.
function(lib3dsc_install_consumer name)
  add_test(NAME install:consumer:${name}
    COMMAND ${CMAKE_COMMAND} -DSTEP=consumer -DPREFIX=${LIB3DSC_INSTALL_TEST_PREFIX}
            -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/${name} -DWORK=${work}/${name}
            -DDATA=${LIB3DSC_DATA} -DLIBDIR=${CMAKE_INSTALL_LIBDIR} ${forward} ${ARGN} -P ${run})
  set_tests_properties(install:consumer:${name} PROPERTIES FIXTURES_REQUIRED lib3dsc_prefix)
endfunction()

find_program(LIB3DSC_PKG_CONFIG pkg-config)
if(LIB3DSC_PKG_CONFIG)
  lib3dsc_install_consumer(c -DFILE=${sample} -DFIELDS=meshes,vertices,faces
    -DPKG=lib3dsc -DSOURCE=consumer.c)
else()
  lib3dsc_test_skipped(install:consumer:c "pkg-config not found")
endif()
include(CheckLanguage)
check_language(CXX)
if(CMAKE_CXX_COMPILER)
  lib3dsc_install_consumer(headers "-DPROJECT_ARGS=-DHEADER_DIR=${LIB3DSC_INSTALL_TEST_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
if(TARGET lib3dsc::cxx AND LIB3DSC_PKG_CONFIG)
  lib3dsc_install_consumer(cxx -DFILE=${sample} -DFIELDS=meshes,vertices,faces,materials
    -DPKG=lib3dsc-cxx -DSOURCE=consumer.cpp)
elseif(TARGET lib3dsc::cxx)
  lib3dsc_test_skipped(install:consumer:cxx "pkg-config not found")
endif()
if(TARGET lib3dsc::vtk)
  lib3dsc_install_consumer(vtk -DFILE=${sample} -DFIELDS=meshes,vertices,faces)
endif()
if(TARGET lib3dsc::vtkimporter)
  lib3dsc_install_consumer(vtkimporter -DFILE=${sample} -DFIELDS=drawn_nodes,cameras,lights)
endif()
if(TARGET lib3dsc::vtkwriter)
  lib3dsc_install_consumer(vtkwriter -DFILE=${sample} -DFIELDS=meshes,vertices,faces)
endif()
if(TARGET lib3dsc::openmesh)
  lib3dsc_install_consumer(openmesh -DFILE=${sample} -DFIELDS=vertices,faces)
endif()

# A prefix installed from a core-only build: the components it lacks are
# reported with the options that build them; the package version.
add_test(NAME install:missing-components
  COMMAND ${CMAKE_COMMAND} -DSTEP=missing -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${work}/missing
          -DVERSION=${PROJECT_VERSION} ${forward} -P ${run})
