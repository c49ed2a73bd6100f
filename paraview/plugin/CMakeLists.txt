# The plugin is named lib3dsc, so it lands in <libdir>/paraview-5.11/plugins/lib3dsc/lib3dsc.so.
paraview_add_plugin(lib3dsc
  VERSION "${PROJECT_VERSION}"
  MODULES lib3dsc::lib3dscPVReader lib3dsc::lib3dscPVViews
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/reader/vtk.module"
               "${CMAKE_CURRENT_SOURCE_DIR}/views/vtk.module"
  SERVER_MANAGER_XML lib3dsc_readers.xml lib3dsc_writers.xml lib3dsc_representations.xml)
# The generated plugin and client-server wrapper sources build warning-free too.
foreach(target lib3dsc lib3dscPVReaderCS lib3dscPVViewsCS)
  target_compile_options(${target} PRIVATE ${LIB3DSC_CXX_WARNINGS})
endforeach()
# The pvpython helper (lib3dsc_paraview.show_scene) sits in python/ below the plugin's folder,
# in the build tree as installed, and finds the plugin above it (load_plugin).  Not beside
# lib3dsc.so: ParaView takes every .py in a PV_PLUGIN_PATH folder for a Python plugin, and
# Debian's pvpython crashes importing one before its own vtkmodules are on sys.path.
set(lib3dsc_pv_plugin_dir "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/lib3dsc")
configure_file(lib3dsc_paraview.py "${CMAKE_BINARY_DIR}/${lib3dsc_pv_plugin_dir}/python/lib3dsc_paraview.py" COPYONLY)
install(FILES lib3dsc_paraview.py DESTINATION "${lib3dsc_pv_plugin_dir}/python")
