// SPDX-License-Identifier: BSD-3-Clause
// Scene items from the dicts python/lib3dsc/_scene.py makes of them
// (item_dict: the dataclass's fields, arrays of their element types, and
// "origin"), for the writer (write.cpp) and the keyframer (keyframer.cpp).
// Each starts from `base`: the read's item (its forms and unexposed fields)
// or a default one, and takes the fields Python exposes.
#ifndef LIB3DSC_PY_SCENE_ITEMS_HPP
#define LIB3DSC_PY_SCENE_ITEMS_HPP

#include <array>
#include <string>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "lib3dsc/scene.hpp"

namespace lib3dsc_py {

template <class T>
T get(nanobind::handle d, const char *key)
{
    return nanobind::cast<T>(d[key]);
}

template <size_t N>
std::array<float, N> floats(nanobind::handle d, const char *key)
{
    const std::vector<float> v = get<std::vector<float>>(d, key);
    if (v.size() != N)
        throw nanobind::value_error((std::string(key) + ": " + std::to_string(N) + " numbers expected").c_str());
    std::array<float, N> a{};
    std::copy(v.begin(), v.end(), a.begin());
    return a;
}

// The array under key, all its elements in order (none: an empty vector).
template <class T>
std::vector<T> array(nanobind::handle d, const char *key)
{
    nanobind::object o = d[key];
    if (o.is_none())
        return {};
    auto a = nanobind::cast<nanobind::ndarray<const T, nanobind::c_contig, nanobind::device::cpu>>(o);
    return std::vector<T>(a.data(), a.data() + a.size());
}

// The item's index in the read's list, -1 for an item made in Python.
inline int origin_of(nanobind::handle d)
{
    return get<int>(d, "origin");
}

// The item of a read's list at origin (its forms), or a default one.
template <class T>
T start(const std::vector<T> *read, int origin)
{
    if (read && origin >= 0 && size_t(origin) < read->size())
        return (*read)[size_t(origin)];
    return T{};
}

// An object's flag chunks (ObjectFlags) as the names Python uses, a frozenset
// of "lofter_visible", "no_cast", "matte", "fast", "procedural", "frozen",
// "no_receive"; and back from the item's "object_flags" (an unknown name
// raises ValueError).
nanobind::object object_flag_names(const lib3dsc::ObjectFlags &flags);
lib3dsc::ObjectFlags object_flags_of(nanobind::handle d);

lib3dsc::Track track_of(nanobind::handle d, lib3dsc::Track base);
lib3dsc::KeyframerNode node_of(nanobind::handle d, lib3dsc::KeyframerNode base);   // tracks from base's
lib3dsc::Light light_of(nanobind::handle d, lib3dsc::Light base);
lib3dsc::Camera camera_of(nanobind::handle d, lib3dsc::Camera base);

}  // namespace lib3dsc_py

#endif
