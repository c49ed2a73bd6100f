# The MeshLab 2020.09 source tree a plugin compiles against (src/ and vcglib/),
# taken from Debian's source package, as Debian has no -dev package for it.
#
#   LIB3DSC_MESHLAB_SOURCE_DIR  an unpacked tree given by hand; when empty the
#                               package is fetched with apt-get source into the
#                               build tree (cached: a rebuild does not fetch again)
#
# The fetch uses a private sources list and private state directories, so it
# changes nothing in /etc/apt or /var/lib/apt and needs no root.
set(LIB3DSC_MESHLAB_SOURCE_DIR "" CACHE PATH
  "Unpacked MeshLab 2020.09 source tree (src/, vcglib/); empty: fetch Debian's source package")
set(LIB3DSC_MESHLAB_DEBIAN_MIRROR "http://deb.debian.org/debian" CACHE STRING
  "Debian mirror for apt-get source meshlab")
set(LIB3DSC_MESHLAB_DEBIAN_SUITE "bookworm" CACHE STRING "Debian suite whose meshlab source matches the installed MeshLab")

function(lib3dsc_meshlab_sources out_dir)
  if(LIB3DSC_MESHLAB_SOURCE_DIR)
    set(tree "${LIB3DSC_MESHLAB_SOURCE_DIR}")
  else()
    set(work "${CMAKE_BINARY_DIR}/meshlab-source")
    set(tree "${work}/tree")
    if(NOT EXISTS "${tree}/src/common/interfaces.h")
      find_program(LIB3DSC_APT_GET apt-get)
      find_program(LIB3DSC_DPKG_SOURCE dpkg-source)
      if(NOT LIB3DSC_APT_GET OR NOT LIB3DSC_DPKG_SOURCE)
        message(FATAL_ERROR "The MeshLab plugin needs MeshLab 2020.09's sources: apt-get and dpkg-source "
          "(Debian: scripts/deps.sh meshlab), or -DLIB3DSC_MESHLAB_SOURCE_DIR=<unpacked tree>")
      endif()
      file(MAKE_DIRECTORY "${work}/lists/partial" "${work}/cache/archives/partial")
      file(WRITE "${work}/sources.list"
        "deb-src ${LIB3DSC_MESHLAB_DEBIAN_MIRROR} ${LIB3DSC_MESHLAB_DEBIAN_SUITE} main\n")
      set(apt_options
        -o "Dir::Etc::SourceList=${work}/sources.list" -o "Dir::Etc::SourceParts=${work}/no-parts"
        -o "Dir::State::Lists=${work}/lists" -o "Dir::Cache=${work}/cache"
        -o "Dir::State::status=/var/lib/dpkg/status" -o "Debug::NoLocking=1")
      message(STATUS "Fetching Debian's meshlab source package (2020.09) into ${work}")
      foreach(step "update" "source;--download-only;meshlab")
        execute_process(COMMAND ${LIB3DSC_APT_GET} -q ${apt_options} ${step}
          WORKING_DIRECTORY "${work}" RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
        if(NOT rc EQUAL 0)
          message(FATAL_ERROR "apt-get ${step} failed (${rc}):\n${log}\n"
            "Get the sources by hand (see meshlab_io/README.md) and pass -DLIB3DSC_MESHLAB_SOURCE_DIR")
        endif()
      endforeach()
      file(GLOB dsc "${work}/meshlab_2020.09*.dsc")
      if(NOT dsc)
        message(FATAL_ERROR "apt-get source gave no meshlab_2020.09*.dsc in ${work} "
          "(the suite's meshlab is another version?): pass -DLIB3DSC_MESHLAB_SOURCE_DIR")
      endif()
      file(REMOVE_RECURSE "${tree}")
      # apt has checked the files against the signed Release file already.
      execute_process(COMMAND ${LIB3DSC_DPKG_SOURCE} --no-check -x "${dsc}" "${tree}"
        WORKING_DIRECTORY "${work}" RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "dpkg-source -x ${dsc} failed (${rc}):\n${log}")
      endif()
    endif()
  endif()
  foreach(needed src/common/interfaces.h vcglib/vcg/complex/complex.h ML_VERSION)
    if(NOT EXISTS "${tree}/${needed}")
      message(FATAL_ERROR "${tree} is not a MeshLab source tree (no ${needed})")
    endif()
  endforeach()
  file(STRINGS "${tree}/ML_VERSION" version LIMIT_COUNT 1)
  if(NOT version STREQUAL "2020.09")
    message(FATAL_ERROR "${tree} is MeshLab ${version}; the plugin is for 2020.09 (Debian 12's)")
  endif()
  set(${out_dir} "${tree}" PARENT_SCOPE)
endfunction()
