// SPDX-License-Identifier: BSD-3-Clause
// The keyframer as one glTF animation: every driven node sampled once per
// frame over the segment (LINEAR; visibility as scale 0/1, STEP).
#ifndef LIB3DSC_GLTF_ANIMATION_HPP
#define LIB3DSC_GLTF_ANIMATION_HPP

#include "document.hpp"
#include "pose.hpp"

namespace lib3dsc {
namespace gltf {

// At most this many samples per channel; a longer segment is sampled every
// ceil(frames / max_samples) frames (a warning says so).
constexpr size_t max_samples = 100000;

// Adds the animation when some channel changes over [start, end]; nothing otherwise.
void add_animation(Document &doc, const Poser &poser, const std::vector<Driven> &driven, double start, double end);

}  // namespace gltf
}  // namespace lib3dsc

#endif
