# python:pip-install: `pip install .` from a copy of the tree (its tracked files,
# as a clean clone has them) into a fresh venv made from Debian's Python, then
# the issue's one-liner (run as two lines: a ';' would split a CMake argument).  pip fetches scikit-build-core, nanobind and numpy from
# the package registry (its cache may serve them).
#   cmake -DPYTHON=/usr/bin/python3 -DSOURCE=<tree> -DWORK=<dir> -P pip_install.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/src")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    WORKING_DIRECTORY "${WORK}/src")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run(sh -c "git -C '${SOURCE}' ls-files -z | (cd '${SOURCE}' && xargs -0 tar -cf -) | tar -xf - -C '${WORK}/src'")
run("${PYTHON}" -m venv "${WORK}/venv")
run("${WORK}/venv/bin/pip" install -q .)
run("${WORK}/venv/bin/python" -c "import lib3dsc\nprint(lib3dsc.read('data/irrlicht/media/room.3ds'))")
message(STATUS "one-liner: ${out}")
if(NOT out MATCHES "^<lib3dsc.Scene: 4 meshes \\(keyframer\\), 116 points, 156 faces")
  message(FATAL_ERROR "unexpected output: ${out}")
endif()
# numpy the only runtime dependency; the module compiled in (no lib3dsc shared library)
run("${WORK}/venv/bin/python" -c "import importlib.metadata as m\nprint(m.requires('lib3dsc'))")
if(NOT out MATCHES "^\\['numpy'\\]")
  message(FATAL_ERROR "requirements: ${out}")
endif()
# the wheel's version (pyproject.toml's, read from lib3dsc.h) is the module's
run("${WORK}/venv/bin/python" -c "import importlib.metadata as m, lib3dsc\nprint(m.version('lib3dsc') == lib3dsc.__version__, lib3dsc.__version__)")
if(NOT out MATCHES "^True [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "the package's version is not the module's: ${out}")
endif()
run("${WORK}/venv/bin/python" -c "import lib3dsc, os\nprint(sorted(os.listdir(os.path.dirname(lib3dsc.__file__))))")
message(STATUS "installed: ${out}")
if(out MATCHES "vtk|\\.a'|include")
  message(FATAL_ERROR "the wheel holds more than the package: ${out}")
endif()
