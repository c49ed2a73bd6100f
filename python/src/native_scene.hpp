// SPDX-License-Identifier: BSD-3-Clause
// _NativeScene: the scene layer's Scene of one read, held behind a Python
// Scene (its `_native`), so a write starts from every item's stored form,
// raw chunks and unexposed fields.  For an as_stored read its meshes' big
// vectors were moved into numpy (the forms, names and flags stay); for a
// keyframer-placed read its stored meshes are kept whole (they are what a
// write without flatten writes) and unchanged: the drawn meshes' read-only
// arrays view some of their vectors, each array keeping this alive, and the
// block of the arrays the drawings do not share with them.
#ifndef LIB3DSC_PY_NATIVE_SCENE_HPP
#define LIB3DSC_PY_NATIVE_SCENE_HPP

#include <cstddef>
#include <memory>
#include <vector>

#include "drawn_scene.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc_py {

struct NativeScene {
    lib3dsc::Scene scene;
    // each stored mesh's vertex count as read (an as_stored read emptied its points): a
    // mesh that keeps it keeps its point flags, even where they do not match it
    std::vector<size_t> vertex_counts;
    // keyframer: the drawings' placed points, faces and edge flags (their arrays view it)
    std::unique_ptr<Block> block;
};

}  // namespace lib3dsc_py

#endif
