// SPDX-License-Identifier: BSD-3-Clause
// The scene layer's read on a second thread, its meshes handed to a
// MeshSink on the caller's thread as they end.
#ifndef LIB3DSC_OPENMESH_READ_AHEAD_HPP
#define LIB3DSC_OPENMESH_READ_AHEAD_HPP

#include "mesh_sink.hpp"
#include "lib3dsc/scene.hpp"

#include <functional>

namespace lib3dsc::openmesh {

// One read of the scene layer (from a buffer or a stream) with these options.
using ReadFn = std::function<ReadResult(Scene&, const ReadOptions&)>;

// read with each mesh into sink as it ends, the read on a second thread.
// sink's only shared state is the wanted options, read on both.
ReadResult read_ahead(const ReadFn& read, Scene& scene, ReadOptions ro, MeshSink& sink);

}  // namespace lib3dsc::openmesh

#endif
