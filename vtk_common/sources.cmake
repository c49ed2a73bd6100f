# vtk_common's sources: the parts the VTK adapters share (the reader's arrays,
# meshes as polydata and range caches, which the importer makes too; the array
# names the writer and importer read back; the writer's input walk, which the
# ParaView plugin's parallel writer also takes).  One definition for the static
# library against the system VTK (vtk_common/CMakeLists.txt) and the ParaView
# plugin's module (paraview/plugin/reader), which compiles them against its own VTK.
set(_common_dir "${CMAKE_CURRENT_LIST_DIR}")
set(LIB3DSC_VTK_COMMON_DIR "${_common_dir}")
set(LIB3DSC_VTK_COMMON_SOURCES
  "${_common_dir}/vtk3DSArrayMemory.cxx"
  "${_common_dir}/vtk3DSLeaves.cxx"
  "${_common_dir}/vtk3DSMesh.cxx"
  "${_common_dir}/vtk3DSPoints.cxx"
  "${_common_dir}/vtk3DSRangeCache.cxx")
set(LIB3DSC_VTK_COMMON_HEADERS
  "${_common_dir}/vtk3DSArrayMemory.h"
  "${_common_dir}/vtk3DSArrayNames.h"
  "${_common_dir}/vtk3DSArrays.h"
  "${_common_dir}/vtk3DSLeaves.h"
  "${_common_dir}/vtk3DSMesh.h"
  "${_common_dir}/vtk3DSParallel.h"
  "${_common_dir}/vtk3DSPoints.h"
  "${_common_dir}/vtk3DSRangeCache.h")
unset(_common_dir)
