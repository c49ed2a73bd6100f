# Examples: programs a user can read first.  write_scene writes a scene from
# scratch to a pipe; its output is checked with lib3ds and assimp in tests/.
add_executable(write_scene write_scene.c)
target_link_libraries(write_scene PRIVATE lib3dsc::core)
set_target_properties(write_scene PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(write_scene PRIVATE -pedantic -Wall -Wextra -Wconversion -Werror)
endif()
