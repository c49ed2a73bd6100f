# ParaView-only rendering pieces of the plugin: the "3DS Materials" representation type
# (lib3dsc_representations.xml), which draws MaterialColor as the colours themselves.
vtk_module_add_module(lib3dsc::lib3dscPVViews
  CLASSES vtk3DSMaterialsRepresentation)
vtk_module_compile_options(lib3dsc::lib3dscPVViews PRIVATE ${LIB3DSC_CXX_WARNINGS})
