# The Python test and 3dsc convert against the tree installed in PREFIX by
# install:prefix (nothing from the build tree on the paths); output in WORK.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
foreach(f "${PYDEST}/lib3dsc/vtk.py" bin/3dsc bin/3dsc-convert)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# a namespace portion: an __init__.py here would shadow the pip package's (python/README.md)
if(EXISTS "${PREFIX}/${PYDEST}/lib3dsc/__init__.py")
  message(FATAL_ERROR "installed: ${PYDEST}/lib3dsc/__init__.py")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH "PYTHONPATH=${PREFIX}/${PYDEST}"
    ${PYTHON} -c "from lib3dsc.vtk import vtk3DSReader, vtk3DSSceneImporter; import lib3dsc.vtk as m; print(m.__file__)"
  RESULT_VARIABLE rc OUTPUT_VARIABLE where ERROR_VARIABLE err)
string(FIND "${where}" "${PREFIX}/" at)
if(rc OR NOT at EQUAL 0)
  message(FATAL_ERROR "import from the install tree failed (${rc}): ${where} ${err}")
endif()
# SUPPORT: the tests' check tally (tests/support), after the install tree
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH "PYTHONPATH=${PREFIX}/${PYDEST}:${SUPPORT}"
    ${PYTHON} "${TEST}" "${DATA}" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "test_python.py against the install tree failed: ${rc}")
endif()
execute_process(COMMAND "${PREFIX}/bin/3dsc" convert "${DATA}/assimp/models/3DS/test1.3ds" "${WORK}/test1.vtp"
  RESULT_VARIABLE rc)
if(rc OR NOT EXISTS "${WORK}/test1.vtp")
  message(FATAL_ERROR "installed 3dsc convert failed: ${rc}")
endif()
message(STATUS "install tree OK: ${where}")
