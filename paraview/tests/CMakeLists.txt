# ParaView's own clients load the plugin: pvbatch (serial, MPI, under Xvfb) and the installed tree.
# pvbatch needs the `paraview` Python package of the unpacked python3-paraview (see ../cmake).
set(pv_data "${PROJECT_SOURCE_DIR}/data")
set(pv_expected "${pv_data}/expected.jsonl")
set(pv_scripts "${CMAKE_CURRENT_SOURCE_DIR}")
set(pv_plugin "$<TARGET_FILE:lib3dsc>")
set(pv_pvbatch "$<TARGET_FILE:ParaView::pvbatch>")
set(pv_pythonpath "${LIB3DSC_PV_PYTHON_ROOT}/usr/lib/python3/dist-packages")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(LIB3DSC_XVFB Xvfb REQUIRED)
find_program(LIB3DSC_MPIEXEC NAMES mpiexec mpirun REQUIRED)
find_program(LIB3DSC_READELF NAMES readelf llvm-readelf REQUIRED)
find_program(LIB3DSC_PARAVIEW_GUI paraview REQUIRED)
# Debian's ParaView renders through GLX only, so pictures need an X server: a private Xvfb.
set(pv_xvfb "${Python3_EXECUTABLE}" "${pv_scripts}/with_xvfb.py")

# Every data file through File > Open's machinery, against data/expected.jsonl, then every
# damaged or foreign file: no output and the parser's message.
file(GLOB_RECURSE pv_good RELATIVE "${pv_data}" "${pv_data}/*.3ds" "${pv_data}/*.3DS"
  "${pv_data}/*.prj" "${pv_data}/*.PRJ")
list(FILTER pv_good EXCLUDE REGEX "^invalid/")
file(GLOB_RECURSE pv_bad RELATIVE "${pv_data}" "${pv_data}/invalid/*")
list(SORT pv_good)
list(SORT pv_bad)
list(TRANSFORM pv_good PREPEND "${pv_data}/")
list(TRANSFORM pv_bad PREPEND "${pv_data}/")
add_test(NAME paraview:read
  COMMAND "${pv_pvbatch}" "${pv_scripts}/pv_read.py" "${pv_plugin}" "${pv_data}" "${pv_expected}"
          ${pv_good} --invalid ${pv_bad})

# No LoadPlugin: PV_PLUGIN_PATH alone makes pvbatch load it at start-up.
add_test(NAME paraview:plugin-path
  COMMAND "${pv_pvbatch}" "${pv_scripts}/pv_read.py" - "${pv_data}" "${pv_expected}"
          "${pv_data}/assimp/models/3DS/test1.3ds" "${pv_data}/secondreality/3DS/UUSALKU.PRJ")
set_tests_properties(paraview:plugin-path PROPERTIES
  ENVIRONMENT_MODIFICATION "PV_PLUGIN_PATH=set:$<TARGET_FILE_DIR:lib3dsc>")

# Two and three ranks (oversubscribed on 2 cores): each reads and keeps only its share (the
# index pass, lib3dsc::assign_ranks), the union is every mesh exactly once.
foreach(n 2 3)
  add_test(NAME paraview:mpi${n}
    COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_mpi.py" ${n} "${pv_plugin}" "${pv_data}"
            "${pv_expected}" "${CMAKE_CURRENT_BINARY_DIR}/mpi${n}"
            "${pv_data}/assimp/models/3DS/test1.3ds" "${pv_data}/vtk-data/iflamigm.3ds"
            "${pv_data}/secondreality/VISU/C/CITY.3DS" "${pv_data}/secondreality/3DS/U2CITY10.PRJ"
            -- "${LIB3DSC_MPIEXEC}" --oversubscribe -np ${n} -x PYTHONPATH "${pv_pvbatch}" --symmetric)
  set_tests_properties(paraview:mpi${n} PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()

# The textured scene of the README screenshot, rendered and checked.
set(pv_scene "${pv_data}/assimp/models/3DS/test1.3ds")
set(pv_camera -8 8 8 3 2 -4)
add_test(NAME paraview:render
  COMMAND ${pv_xvfb} "${pv_pvbatch}" "${pv_scripts}/pv_render.py" "${pv_plugin}" "${pv_scene}"
          "${CMAKE_CURRENT_BINARY_DIR}/render.png" --camera ${pv_camera})

# Material colours and textures as lib3dsc_paraview.show_scene draws them (the helper beside the
# plugin), by pixels: each material's diffuse colour from `3dsc dump`, the texels of TEST.PNG.
set(pv_materials "${pv_scripts}/pv_materials.py")
if(TARGET 3dsc)
  add_test(NAME paraview:material-colors
    COMMAND ${pv_xvfb} "${pv_pvbatch}" "${pv_materials}" "$<TARGET_FILE_DIR:lib3dsc>" colors
            $<TARGET_FILE:3dsc> "${pv_data}/assimp/models/3DS/cubes_with_alpha.3DS"
            "${CMAKE_CURRENT_BINARY_DIR}/material-colors.png")
  # the same drawn by two ranks, each reading and splitting its share, the client (rank 0)
  # learning the texture files only
  add_test(NAME paraview:material-colors-mpi2
    COMMAND ${pv_xvfb} "${LIB3DSC_MPIEXEC}" --oversubscribe -np 2 -x PYTHONPATH -x HWLOC_COMPONENTS
            "${pv_pvbatch}" "${pv_materials}" "$<TARGET_FILE_DIR:lib3dsc>" colors
            $<TARGET_FILE:3dsc> "${pv_data}/assimp/models/3DS/cubes_with_alpha.3DS"
            "${CMAKE_CURRENT_BINARY_DIR}/material-colors-mpi2.png")
  set_tests_properties(paraview:material-colors-mpi2 PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # File > Open + Apply without any step of the user's: plain Show picks the reader's hinted
  # "3DS Materials" type colouring by MaterialColor directly; in pvbatch and in the Qt GUI.
  add_test(NAME paraview:show-materials
    COMMAND ${pv_xvfb} "${pv_pvbatch}" "${pv_materials}" "$<TARGET_FILE_DIR:lib3dsc>" show
            $<TARGET_FILE:3dsc> "${pv_data}/assimp/models/3DS/cubes_with_alpha.3DS"
            "${CMAKE_CURRENT_BINARY_DIR}/show-materials.png")
  add_test(NAME paraview:gui-materials
    COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_gui.py" "${LIB3DSC_PARAVIEW_GUI}"
            "--run=${pv_materials}" "$<TARGET_FILE_DIR:lib3dsc>" show $<TARGET_FILE:3dsc>
            "${pv_data}/assimp/models/3DS/cubes_with_alpha.3DS" "${CMAKE_CURRENT_BINARY_DIR}/gui-materials.png")
  set_tests_properties(paraview:gui-materials PROPERTIES
    ENVIRONMENT_MODIFICATION "PV_PLUGIN_PATH=set:$<TARGET_FILE_DIR:lib3dsc>")
  list(APPEND pv_material_tests paraview:material-colors paraview:material-colors-mpi2
    paraview:show-materials paraview:gui-materials)
endif()
add_test(NAME paraview:texture
  COMMAND ${pv_xvfb} "${pv_pvbatch}" "${pv_materials}" "$<TARGET_FILE_DIR:lib3dsc>" texture
          "${pv_data}/assimp/models/3DS/cube_with_diffuse_texture.3DS" "${CMAKE_CURRENT_BINARY_DIR}/texture.png")
list(APPEND pv_material_tests paraview:texture)

# The Qt GUI itself (what File > Open uses), plugin from PV_PLUGIN_PATH.
add_test(NAME paraview:gui
  COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_gui.py" "${LIB3DSC_PARAVIEW_GUI}"
          - "${pv_data}" "${pv_expected}" "${pv_data}/assimp/models/3DS/cube_with_diffuse_texture.3DS"
          "${pv_data}/secondreality/3DS/ALKU2.PRJ" --invalid "${pv_data}/invalid/not-3ds/PAM.PRJ")
set_tests_properties(paraview:gui PROPERTIES
  ENVIRONMENT_MODIFICATION "PV_PLUGIN_PATH=set:$<TARGET_FILE_DIR:lib3dsc>")

# File > Save Data as .3ds (vtk3DSWriter in the plugin), read back through the plugin's reader
# and, with the peers, by lib3ds 1.3 and assimp (their probes are defined later, in tests/).
set(pv_save_peers "")
if(LIB3DSC_HAVE_PEERS)
  set(pv_save_peers --lib3ds $<TARGET_FILE:probe_lib3ds> --assimp $<TARGET_FILE:probe_assimp>)
endif()
add_test(NAME paraview:save
  COMMAND "${pv_pvbatch}" "${pv_scripts}/pv_save.py" "${pv_plugin}" "${CMAKE_CURRENT_BINARY_DIR}/save"
          ${pv_save_peers} "${pv_data}/assimp/models/3DS/test1.3ds" "${pv_data}/secondreality/VISU/C/CITY.3DS"
          "${pv_data}/assimp/models/3DS/cube_with_diffuse_texture.3DS")
# ... and on two ranks (oversubscribed), each holding its share: one file on rank 0 with every
# object once, valid, and read back as the serial save (check_save_mpi.py).
if(TARGET 3dsc)
  add_test(NAME paraview:save-mpi2
    COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_save_mpi.py" 2 "${pv_plugin}" $<TARGET_FILE:3dsc>
            "${CMAKE_CURRENT_BINARY_DIR}/save-mpi2"
            "${pv_data}/assimp/models/3DS/test1.3ds" "${pv_data}/secondreality/VISU/C/CITY.3DS"
            "${pv_data}/assimp/models/3DS/cube_with_diffuse_texture.3DS"
            -- "${LIB3DSC_MPIEXEC}" --oversubscribe -np 2 -x PYTHONPATH -x HWLOC_COMPONENTS "${pv_pvbatch}")
  set_tests_properties(paraview:save-mpi2 PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  set(pv_save_mpi_tests paraview:save-mpi2)
endif()

# Animated files (Keyframer placement): the frames as time steps, stepped through against lib3ds
# 1.3's evaluation (tests/peers/probe_lib3ds_eval, defined later in tests/).
# Client/server: a pvpython client (from the unpacked python3-paraview) of a 2-rank pvserver on
# the loopback address reads the whole scene and saves the serial save's bytes.
if(TARGET 3dsc)
  add_test(NAME paraview:client-server
    COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_client_server.py"
            "${LIB3DSC_PV_PYTHON_ROOT}/usr/bin/pvpython" "${pv_pvbatch}" $<TARGET_FILE:3dsc>
            "${pv_data}/secondreality/VISU/C/CITY.3DS" "${CMAKE_CURRENT_BINARY_DIR}/client-server"
            -- "${LIB3DSC_MPIEXEC}" --oversubscribe -np 2 -x PYTHONPATH -x PV_PLUGIN_PATH
            "$<TARGET_FILE:ParaView::pvserver>")
  set_tests_properties(paraview:client-server PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;PV_PLUGIN_PATH=$<TARGET_FILE_DIR:lib3dsc>")
  set(pv_client_server_tests paraview:client-server)
endif()
set(pv_tests paraview:read paraview:plugin-path paraview:save paraview:mpi2 paraview:mpi3 paraview:render paraview:gui
  ${pv_material_tests} ${pv_save_mpi_tests} ${pv_client_server_tests})
if(NOT LIB3DSC_HAVE_PEERS)
  lib3dsc_peer_missing(paraview:animate "${LIB3DSC_PEERS_WHAT}")
else()
  add_test(NAME paraview:animate
    COMMAND "${pv_pvbatch}" "${pv_scripts}/pv_animate.py" "${pv_plugin}" $<TARGET_FILE:probe_lib3ds_eval>
            "${pv_data}" "${pv_expected}" "${pv_data}/assimp/models/3DS/RotatingCube.3DS"
            "${pv_data}/secondreality/VISU/C/FLY.3DS")
  list(APPEND pv_tests paraview:animate)
endif()
# pvbatch starts Open MPI, whose hwloc probes X displays :0 to :9 for GPUs with full client
# connections, any X server's on the machine (another test's Xvfb, another user's):
# HWLOC_COMPONENTS=-gl keeps it off them.
set(pv_no_x_probe "HWLOC_COMPONENTS=set:-gl")
set_property(TEST ${pv_tests} APPEND PROPERTY ENVIRONMENT_MODIFICATION
  "PYTHONPATH=path_list_prepend:${pv_pythonpath}" "${pv_no_x_probe}")
set_tests_properties(${pv_tests} PROPERTIES TIMEOUT 300)
lib3dsc_python_tests(${pv_tests})

# The plugin and its module libraries link ParaView's VTK (libvtk*-pv5.11) and never the system
# VTK 9.1 (libvtk*-9.1): both define the same classes, so one process must not load both.
add_test(NAME paraview:links
  COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_links.py" "${LIB3DSC_READELF}"
          "${pv_plugin}" "$<TARGET_FILE:lib3dsc::lib3dscPVReader>"
          "$<TARGET_FILE:lib3dsc::lib3dscPVViews>")

# ... and the guard does catch a library that loads the system VTK, where that VTK is installed.
set(pv_system_vtk "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libvtkCommonDataModel-9.1.so.1")
if(EXISTS "${pv_system_vtk}")
  add_test(NAME paraview:links-catches-9.1
    COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_links.py" "${LIB3DSC_READELF}" "${pv_system_vtk}")
  set_tests_properties(paraview:links-catches-9.1 PROPERTIES
    PASS_REGULAR_EXPRESSION "FAIL: [^\n]* loads the system VTK 9\\.1: libvtkCommonCore-9\\.1\\.so")
else()
  lib3dsc_test_skipped(paraview:links-catches-9.1 "the system VTK 9.1 (${pv_system_vtk}) not installed")
endif()

# cmake --install puts the plugin in <prefix>/lib/paraview-5.11/plugins/lib3dsc/, where it finds
# its module library by $ORIGIN and loads through PV_PLUGIN_PATH.  The prefix is the one the
# install tests share (tests/install: install:prefix).
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscInstall.cmake)
set(pv_installed "${LIB3DSC_INSTALL_TEST_PREFIX}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/lib3dsc")
add_test(NAME paraview:installed
  COMMAND "${pv_pvbatch}" "${pv_scripts}/pv_read.py" - "${pv_data}" "${pv_expected}"
          "${pv_data}/threejs/portalgun/portalgun.3ds")
if(TARGET 3dsc)  # the helper as installed, loading the installed plugin beside it
  add_test(NAME paraview:installed-helper
    COMMAND ${pv_xvfb} "${pv_pvbatch}" "${pv_materials}" "${pv_installed}" colors
            $<TARGET_FILE:3dsc> "${pv_data}/assimp/models/3DS/cubes_with_alpha.3DS"
            "${CMAKE_CURRENT_BINARY_DIR}/installed-colors.png")
  set_tests_properties(paraview:installed-helper PROPERTIES FIXTURES_REQUIRED lib3dsc_prefix
    ENVIRONMENT_MODIFICATION "PYTHONPATH=path_list_prepend:${pv_pythonpath};${pv_no_x_probe}")
  lib3dsc_python_tests(paraview:installed-helper)
endif()
add_test(NAME paraview:installed-links
  COMMAND "${Python3_EXECUTABLE}" "${pv_scripts}/check_links.py" "${LIB3DSC_READELF}"
          "${pv_installed}/lib3dsc.so" "${pv_installed}/liblib3dscPVReader.so"
          "${pv_installed}/liblib3dscPVViews.so")
set_tests_properties(paraview:installed paraview:installed-links PROPERTIES FIXTURES_REQUIRED lib3dsc_prefix)
set_tests_properties(paraview:installed PROPERTIES
  ENVIRONMENT_MODIFICATION "PV_PLUGIN_PATH=set:${pv_installed};PYTHONPATH=path_list_prepend:${pv_pythonpath};${pv_no_x_probe}")
lib3dsc_python_tests(paraview:installed)

# The same target for the regenerated README picture: cmake --build <dir> --target pv-screenshot
add_custom_target(pv-screenshot
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${pv_pythonpath}" HWLOC_COMPONENTS=-gl
          ${pv_xvfb} "${pv_pvbatch}" "${pv_scripts}/pv_render.py" "${pv_plugin}" "${pv_scene}"
          "${PROJECT_SOURCE_DIR}/paraview/screenshot.png" --camera ${pv_camera}
          --size 640 480
  DEPENDS lib3dsc
  VERBATIM)
