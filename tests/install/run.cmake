# Install the build tree into a scratch prefix, then build and run consumers
# with find_package and with pkg-config.  Args: BUILD, SRC, WORK, DATA, CC.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed")
endif()
foreach(f bin/3dsc include/lib3dsc/lib3dsc.h include/lib3dsc/chunks.h)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/consumer
                -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_C_COMPILER=${CC}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/consumer RESULT_VARIABLE rc OUTPUT_QUIET)
endif()
if(rc)
  message(FATAL_ERROR "find_package(lib3dsc) consumer did not build")
endif()
execute_process(COMMAND ${WORK}/consumer/consumer ${DATA}/assimp/models/3DS/test1.3ds
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(rc OR NOT out STREQUAL "meshes 9\n")
  message(FATAL_ERROR "find_package consumer: rc=${rc} out=${out}")
endif()
# pkg-config (PKG_CONFIG_PATH is set by the test)
execute_process(COMMAND pkg-config --cflags --libs --static lib3dsc
                OUTPUT_VARIABLE flags RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(rc)
  message(FATAL_ERROR "pkg-config lib3dsc failed (PKG_CONFIG_PATH=$ENV{PKG_CONFIG_PATH})")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
execute_process(COMMAND ${CC} ${SRC}/consumer.c ${flags} -o ${WORK}/pc_consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "pkg-config consumer did not build: ${flags}")
endif()
execute_process(COMMAND ${WORK}/pc_consumer ${DATA}/assimp/models/3DS/test1.3ds
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(rc OR NOT out STREQUAL "meshes 9\n")
  message(FATAL_ERROR "pkg-config consumer: rc=${rc} out=${out}")
endif()
message(STATUS "install, find_package and pkg-config: 2 passed, 0 failed")
