# Finding Debian 12's paraview-dev 5.11 without python3-paraview.
#
# python3-paraview cannot be installed next to python3-vtk9 (which libvtk9-dev, needed by the
# plain VTK adapter, depends on): both own dist-packages/vtkmodules. paraview-dev still refers to
# its files in three ways, each handled here:
#  - its CMake export sets list Python-module targets and /usr/bin/pvpython whose files are
#    missing, which makes find_package(ParaView) fail;
#  - the client-server wrapping of a plugin reads the wrapping hierarchy files of ParaView's own
#    modules, which only python3-paraview ships;
#  - pvbatch needs the `paraview` Python package from it.
# So the .deb is unpacked into the build tree (never installed) and the CMake side is patched up.

# Declares every target of the export sets whose files python3-paraview would provide. A
# generated *-targets.cmake returns early when all its targets exist already. Call in the
# directory that calls find_package(ParaView), before it.
function(lib3dsc_pv_predeclare_python_targets pv_dir)
  if(EXISTS "/usr/lib/python3/dist-packages/paraview/simple.py")
    return()  # python3-paraview really is installed
  endif()
  foreach(export_file vtk/VTKPython-targets.cmake ParaViewPython-targets.cmake
                      ParaViewTools-targets.cmake)
    file(STRINGS "${pv_dir}/${export_file}" expected
      REGEX "^foreach\\(_cmake_expected_target IN ITEMS ")
    if(NOT expected)
      message(FATAL_ERROR "${pv_dir}/${export_file}: no target list found (not paraview-dev 5.11?)")
    endif()
    string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1" expected "${expected}")
    separate_arguments(expected)
    foreach(target IN LISTS expected)
      if(TARGET "${target}")
        continue()
      endif()
      # The tools are executables in package paraview (except pvpython); keep them runnable.
      string(REGEX MATCH "^ParaView::(pv[a-z]+)$" tool "${target}")
      if(tool)
        add_executable("${target}" IMPORTED)
        if(EXISTS "/usr/bin/${CMAKE_MATCH_1}")
          set_target_properties("${target}" PROPERTIES IMPORTED_LOCATION "/usr/bin/${CMAKE_MATCH_1}")
        endif()
      else()
        add_library("${target}" INTERFACE IMPORTED)
      endif()
    endforeach()
  endforeach()
endfunction()

# Sets <out> to a root holding usr/lib/python3/dist-packages/paraview and ParaView's wrapping
# hierarchy files: "/" when python3-paraview is installed, LIB3DSC_PYTHON3_PARAVIEW_ROOT when set,
# else the .deb matching the installed paraview, fetched and unpacked into the build tree.
function(lib3dsc_pv_python3_paraview_root out)
  set(probe "usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/vtk/hierarchy/ParaView/vtkCommonCore-hierarchy.txt")
  if(EXISTS "/${probe}" AND EXISTS "/usr/lib/python3/dist-packages/paraview/simple.py")
    set(${out} "/" PARENT_SCOPE)
    return()
  endif()
  if(LIB3DSC_PYTHON3_PARAVIEW_ROOT)
    if(NOT EXISTS "${LIB3DSC_PYTHON3_PARAVIEW_ROOT}/${probe}")
      message(FATAL_ERROR "LIB3DSC_PYTHON3_PARAVIEW_ROOT=${LIB3DSC_PYTHON3_PARAVIEW_ROOT} has no ${probe}")
    endif()
    set(${out} "${LIB3DSC_PYTHON3_PARAVIEW_ROOT}" PARENT_SCOPE)
    return()
  endif()
  set(work "${CMAKE_BINARY_DIR}/python3-paraview")
  set(root "${work}/root")
  if(NOT EXISTS "${root}/${probe}")
    execute_process(COMMAND dpkg-query -W -f=\${Version} paraview
      OUTPUT_VARIABLE version RESULT_VARIABLE rc)
    if(rc OR NOT version)
      message(FATAL_ERROR "package paraview is not installed (scripts/deps.sh paraview)")
    endif()
    file(REMOVE_RECURSE "${work}")
    file(MAKE_DIRECTORY "${work}")
    message(STATUS "Unpacking python3-paraview ${version} into ${root}")
    # apt's _apt user must be able to write the download directory
    file(CHMOD "${work}" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
      GROUP_READ GROUP_WRITE GROUP_EXECUTE WORLD_READ WORLD_WRITE WORLD_EXECUTE)
    execute_process(COMMAND apt-get download -q "python3-paraview=${version}"
      WORKING_DIRECTORY "${work}" RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
    file(GLOB deb "${work}/python3-paraview_*.deb")
    if(rc OR NOT deb)
      message(FATAL_ERROR "apt-get download python3-paraview=${version} failed: ${err}\n"
        "Unpack that .deb yourself (dpkg-deb -x) and pass -DLIB3DSC_PYTHON3_PARAVIEW_ROOT=<dir>.")
    endif()
    execute_process(COMMAND dpkg-deb -x "${deb}" "${root}" RESULT_VARIABLE rc)
    if(rc)
      message(FATAL_ERROR "dpkg-deb -x ${deb} failed (${rc})")
    endif()
    file(REMOVE "${deb}")
  endif()
  set(${out} "${root}" PARENT_SCOPE)
endfunction()

# Points the wrapping hierarchy of every imported ParaView/VTK module whose file is missing at
# the copy under <root>. Call after find_package(ParaView), in the same directory.
function(lib3dsc_pv_redirect_hierarchies root)
  get_directory_property(imported IMPORTED_TARGETS)
  set(redirected 0)
  set(missing "")
  foreach(target IN LISTS imported)
    get_target_property(hierarchy "${target}" INTERFACE_vtk_module_hierarchy)
    if(NOT hierarchy OR EXISTS "${hierarchy}")
      continue()
    endif()
    string(REGEX REPLACE "^/" "" relative "${hierarchy}")
    if(EXISTS "${root}/${relative}")
      set_target_properties("${target}" PROPERTIES INTERFACE_vtk_module_hierarchy "${root}/${relative}")
      math(EXPR redirected "${redirected} + 1")
    else()
      list(APPEND missing "${target}")
    endif()
  endforeach()
  message(STATUS "ParaView plugin: ${redirected} module hierarchy files taken from ${root}")
  if(missing)
    message(STATUS "ParaView plugin: no hierarchy file for ${missing} (fine unless the plugin wraps against them)")
  endif()
endfunction()
