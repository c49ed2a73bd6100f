# The 3dsc command-line tool: C on the core alone.  main.c reads the command
# line; a file per command on top of feed.c (input, problems) and json.c;
# convert_exec.c runs 3dsc-gltf or 3dsc-convert (tools/convert) or says how to
# build them.
add_executable(3dsc
  main.c
  info.c
  dump.c
  validate.c
  copy.c
  convert_exec.c
  feed.c
  json.c)
target_link_libraries(3dsc PRIVATE lib3dsc::core)
# feed.c: a second thread reads a regular file ahead of the parser
find_package(Threads REQUIRED)
target_link_libraries(3dsc PRIVATE Threads::Threads)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(3dsc PRIVATE ${LIB3DSC_CORE_WARNINGS})
endif()
# in bin/ with the programs it execs; an installed 3dsc finds a shared core in its own prefix
set_target_properties(3dsc PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS 3dsc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
