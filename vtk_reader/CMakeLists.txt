# vtk3DSReader against Debian's VTK 9.1 (libvtk9-dev), as a VTK module with
# Python wrapping, plus its tests and VTK bench harnesses.
# The ParaView plugin compiles the same sources (sources.cmake).
set(LIB3DSC_VTK_COMPONENTS CommonCore CommonDataModel CommonExecutionModel
  IOXML IOParallelXML IOLegacy IOPLY IOGeometry FiltersCore)
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscVTKModule.cmake)
if(LIB3DSC_BUILD_BENCH)
  # VTK's own importer, the benchmark's reference; its mappers need a render module.
  find_package(VTK 9.1 REQUIRED COMPONENTS IOImport RenderingCore RenderingOpenGL2)
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES lib3dsc::VTKReader
  PROVIDES_MODULES lib3dsc_vtk_modules
  ENABLE_TESTS OFF)
# Installed as the component vtk of find_package(lib3dsc), wrapped for Python
# (cmake/lib3dscVTKModule.cmake).
lib3dsc_vtk_module(MODULES ${lib3dsc_vtk_modules} MODULE lib3dsc::VTKReader PACKAGE lib3dscVTK
  COMPONENT vtk DEPENDS_VAR LIB3DSC_VTK_DEPENDS PYTHON_TARGET lib3dsc::VTKReaderPython)
add_library(lib3dsc::vtk ALIAS VTKReader)

# Only lib3dsc/vtk.py, no __init__.py: the VTK tree's lib3dsc is a namespace
# portion, so the pip package (python/, whose __init__.py extends __path__)
# and this one never shadow each other; `import lib3dsc.vtk` works either way.
configure_file(python/lib3dsc_vtk.py "${CMAKE_BINARY_DIR}/${lib3dsc_python_dest}/lib3dsc/vtk.py" COPYONLY)
install(FILES "${CMAKE_BINARY_DIR}/${lib3dsc_python_dest}/lib3dsc/vtk.py"
  DESTINATION "${lib3dsc_python_dest}/lib3dsc")

# ---- benchmark harnesses (bench/run.sh), built here where VTK is found ----
if(LIB3DSC_BUILD_BENCH)
  add_executable(bench_vtk_reader "${PROJECT_SOURCE_DIR}/bench/bench_vtk_reader.cxx")
  target_link_libraries(bench_vtk_reader PRIVATE lib3dsc::VTKReader
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  add_executable(bench_vtk_importer "${PROJECT_SOURCE_DIR}/bench/bench_vtk_importer.cxx")
  target_link_libraries(bench_vtk_importer PRIVATE
    VTK::CommonCore VTK::CommonDataModel VTK::IOImport VTK::RenderingCore VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS bench_vtk_importer MODULES VTK::RenderingOpenGL2)
  foreach(t bench_vtk_reader bench_vtk_importer)
    target_compile_options(${t} PRIVATE ${LIB3DSC_CXX_WARNINGS})
    set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
  endforeach()
  if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)  # gen3ds: bench/, added later
    add_test(NAME bench:vtk-smoke
      COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/bench/check_vtk.py"
              --gen3ds $<TARGET_FILE:gen3ds> --reader $<TARGET_FILE:bench_vtk_reader>
              --importer $<TARGET_FILE:bench_vtk_importer> --workdir "${PROJECT_BINARY_DIR}/bench/vtk-smoke")
    lib3dsc_python_tests(bench:vtk-smoke)
  endif()
endif()

# ---- tests ----
if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  set(lib3dsc_data "${PROJECT_SOURCE_DIR}/data")
  set(lib3dsc_vtk_work "${CMAKE_CURRENT_BINARY_DIR}/test-work")
  file(MAKE_DIRECTORY "${lib3dsc_vtk_work}")

  add_executable(test_vtk3ds_reader tests/test_vtk3ds_reader.cxx)
  target_link_libraries(test_vtk3ds_reader PRIVATE lib3dsc_test_support
    lib3dsc::VTKReader lib3dsc::cxx VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  target_compile_options(test_vtk3ds_reader PRIVATE ${LIB3DSC_CXX_WARNINGS})
  vtk_module_autoinit(TARGETS test_vtk3ds_reader MODULES VTK::CommonDataModel VTK::CommonExecutionModel)
  add_test(NAME vtk:reader COMMAND test_vtk3ds_reader "${lib3dsc_data}" "${lib3dsc_vtk_work}")
  # "adapter": scripts/test.sh runs these C++ tests again under valgrind.
  set_tests_properties(vtk:reader PROPERTIES LABELS adapter)

  # The range caches on every array the reader outputs (what spares ParaView
  # recomputing them), against VTK's own computation.
  add_executable(test_range_cache tests/test_range_cache.cxx)
  target_link_libraries(test_range_cache PRIVATE lib3dsc_test_support lib3dsc::vtk_common
    lib3dsc::VTKReader VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  target_compile_options(test_range_cache PRIVATE ${LIB3DSC_CXX_WARNINGS})
  vtk_module_autoinit(TARGETS test_range_cache MODULES VTK::CommonDataModel VTK::CommonExecutionModel)
  add_test(NAME vtk:range-cache COMMAND test_range_cache "${lib3dsc_data}"
    "${lib3dsc_data}/secondreality/VISU/C/FLY.3DS")
  set_tests_properties(vtk:range-cache PROPERTIES LABELS adapter)

  # The slab memory of the reader's large arrays (vtk_common).
  find_package(Threads REQUIRED)
  add_executable(test_array_memory tests/test_array_memory.cxx)
  target_link_libraries(test_array_memory PRIVATE lib3dsc_test_support
    lib3dsc::vtk_common lib3dsc::cxx VTK::CommonCore Threads::Threads)
  target_compile_options(test_array_memory PRIVATE ${LIB3DSC_CXX_WARNINGS})
  add_test(NAME vtk:array-memory COMMAND test_array_memory)
  set_tests_properties(vtk:array-memory PROPERTIES LABELS adapter)

  # Each damaged file: the core's message (offset and chunk path), no output, no crash.
  file(GLOB_RECURSE lib3dsc_invalid RELATIVE "${lib3dsc_data}" "${lib3dsc_data}/invalid/*")
  foreach(f ${lib3dsc_invalid})
    add_test(NAME vtk:reject:${f} COMMAND test_vtk3ds_reader --reject "${lib3dsc_data}/${f}")
    set_tests_properties(vtk:reject:${f} PROPERTIES
      LABELS adapter
      PASS_REGULAR_EXPRESSION "Cannot read [^\n]+: offset [0-9]+ \\(0x[0-9A-F]+\\): [-0-9A-F/]+: [^\n]+.*rejected with no output")
  endforeach()

  # `3dsc convert` for each output format, read back with VTK's readers.
  add_executable(check_convert tests/check_convert.cxx)
  target_link_libraries(check_convert PRIVATE lib3dsc_test_support lib3dsc::VTKReader
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
    VTK::IOXML VTK::IOParallelXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry)
  target_compile_options(check_convert PRIVATE ${LIB3DSC_CXX_WARNINGS})
  vtk_module_autoinit(TARGETS check_convert MODULES VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML)
  if(TARGET 3dsc)
    foreach(ext vtpc vtm vtp vtk ply stl obj)
      file(MAKE_DIRECTORY "${lib3dsc_vtk_work}/convert-${ext}")
      add_test(NAME vtk:convert:${ext}
        COMMAND check_convert $<TARGET_FILE:3dsc> "${lib3dsc_data}/misc-github/kjetilos_3ds-parser/frigate.3ds"
                "${lib3dsc_vtk_work}/convert-${ext}" ${ext})
      set_tests_properties(vtk:convert:${ext} PROPERTIES REQUIRED_FILES $<TARGET_FILE:3dsc-convert>)
    endforeach()
    add_test(NAME vtk:convert:errors
      COMMAND check_convert $<TARGET_FILE:3dsc> --errors "${lib3dsc_data}" "${lib3dsc_vtk_work}")
    file(MAKE_DIRECTORY "${lib3dsc_vtk_work}/convert-placement")
    add_test(NAME vtk:convert:placement
      COMMAND check_convert $<TARGET_FILE:3dsc> --placement "${lib3dsc_data}" "${lib3dsc_vtk_work}/convert-placement")
  endif()

  # The Python wrapping, from the build tree and from an installed tree.
  add_test(NAME vtk:python
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_python.py" "${lib3dsc_data}")
  set_tests_properties(vtk:python PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${lib3dsc_python_dest}")
  lib3dsc_python_tests(vtk:python)
  # The prefix is the install tests' (tests/install: install:prefix, and the C++ consumer
  # install:consumer:vtk).
  add_test(NAME vtk:install
    COMMAND ${CMAKE_COMMAND} -DPREFIX=${LIB3DSC_INSTALL_TEST_PREFIX} -DWORK=${lib3dsc_vtk_work}/install
            -DPYTHON=${Python3_EXECUTABLE} -DPYDEST=${lib3dsc_python_dest} -DDATA=${lib3dsc_data}
            -DTEST=${CMAKE_CURRENT_SOURCE_DIR}/tests/test_python.py -DSUPPORT=${LIB3DSC_TEST_SUPPORT_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.cmake)
  set_tests_properties(vtk:install PROPERTIES FIXTURES_REQUIRED lib3dsc_prefix)
endif()
