# lib3dsc._lib3dsc, the native module of the Python package (nanobind), with
# the core and the scene layer linked in statically (both PIC).  Built by
# `pip install .` (scikit-build-core, pyproject.toml) or with
# -DLIB3DSC_BUILD_PYTHON=ON in the CMake tree, where the package is laid out
# in ${CMAKE_BINARY_DIR}/python for the python:* tests.
enable_language(CXX)
if(NOT SKBUILD)
  # The venv the tests use (scripts/test.sh makes it); any Python 3.9+ with nanobind otherwise.
  set(LIB3DSC_PYTHON "${PROJECT_SOURCE_DIR}/build/venv/bin/python" CACHE FILEPATH "Python with nanobind for the module and the tests")
  set(Python_EXECUTABLE "${LIB3DSC_PYTHON}")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT RESULT_VARIABLE nb_rc)
if(NOT nb_rc EQUAL 0)
  message(FATAL_ERROR "nanobind not found for ${Python_EXECUTABLE}: pip install nanobind")
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(lib3dsc_python NB_STATIC
  src/module.cpp src/read.cpp src/drawn_scene.cpp src/inspect.cpp src/write.cpp src/scene_items.cpp src/textures.cpp src/keyframer.cpp)
set_target_properties(lib3dsc_python PROPERTIES OUTPUT_NAME _lib3dsc CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(lib3dsc_python PRIVATE lib3dsc::cxx lib3dsc::core)
target_compile_options(lib3dsc_python PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${LIB3DSC_CXX_WARNINGS}>)

set(lib3dsc_py_files __init__.py __init__.pyi _lib3dsc.pyi _scene.py meshio.py trimesh.py keyframer.py shading.py py.typed)
if(SKBUILD)
  install(TARGETS lib3dsc_python LIBRARY DESTINATION lib3dsc COMPONENT python)
else()
  # The package as pip lays it out, in the build tree.
  set(pkg "${CMAKE_BINARY_DIR}/python/lib3dsc")
  set_target_properties(lib3dsc_python PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${pkg}")
  foreach(f ${lib3dsc_py_files})
    configure_file(lib3dsc/${f} "${pkg}/${f}" COPYONLY)
  endforeach()
  if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
    add_executable(python_scene_digest tests/scene_digest.cpp)
    target_link_libraries(python_scene_digest PRIVATE lib3dsc::cxx)
    target_compile_options(python_scene_digest PRIVATE ${LIB3DSC_CXX_WARNINGS})
    add_test(NAME python:pytest
      COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(python:pytest PROPERTIES ENVIRONMENT
      "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;LIB3DSC_DATA=${PROJECT_SOURCE_DIR}/data;LIB3DSC_TOOL=$<TARGET_FILE:3dsc>;LIB3DSC_DIGEST=$<TARGET_FILE:python_scene_digest>")
    # what lib3ds 1.3 and assimp read of files lib3dsc.write wrote (tests/peers' probes)
    if(LIB3DSC_HAVE_PEERS)
      add_test(NAME python:write_peers
        COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/tests/write_peers.py" "${PROJECT_SOURCE_DIR}/data"
                $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp> "${CMAKE_CURRENT_BINARY_DIR}/write_peers")
      set_tests_properties(python:write_peers PROPERTIES LABELS peer
        ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python")
      lib3dsc_python_tests(python:write_peers)
    else()
      lib3dsc_peer_missing(python:write_peers "${LIB3DSC_PEERS_WHAT}")
    endif()
    if(LIB3DSC_BUILD_VTK)
      # Debian's python3 (vtkmodules; its numpy) with both build trees, in both orders.
      set(vtk_tree "${CMAKE_BINARY_DIR}/${lib3dsc_python_dest}")
      set(pip_tree "${CMAKE_BINARY_DIR}/python")
      foreach(order "${pip_tree}:${vtk_tree}" "${vtk_tree}:${pip_tree}")
        string(FIND "${order}" "${pip_tree}" at)
        if(at EQUAL 0)
          set(name python:with-vtk:pip-first)
        else()
          set(name python:with-vtk:vtk-first)
        endif()
        add_test(NAME ${name} COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/tests/both_packages.py"
          "${PROJECT_SOURCE_DIR}/data" "${pip_tree}" "${vtk_tree}")
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${order}")
      endforeach()
    endif()
    add_test(NAME python:pip-install
      COMMAND ${CMAKE_COMMAND} -DPYTHON=/usr/bin/python3 -DSOURCE=${PROJECT_SOURCE_DIR}
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pip-install -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.cmake)
    set_tests_properties(python:pip-install PROPERTIES TIMEOUT 900 RUN_SERIAL ON)
  endif()
endif()
