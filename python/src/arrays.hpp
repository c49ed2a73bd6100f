// SPDX-License-Identifier: BSD-3-Clause
// numpy arrays that take over a vector's buffer (no element copied).
#ifndef LIB3DSC_PY_ARRAYS_HPP
#define LIB3DSC_PY_ARRAYS_HPP

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

namespace lib3dsc_py {

// A numpy array owning the vector's buffer, of the given shape (its product
// must be v.size()); a 1-element shape list {n} gives a 1-D array.
template <class T>
nanobind::object array_shaped(std::vector<T> &&v, std::initializer_list<size_t> shape)
{
    auto *held = new std::vector<T>(std::move(v));
    if (held->empty())
        held->reserve(1);   // a valid data pointer for an empty array
    nanobind::capsule owner(held, [](void *p) noexcept { delete static_cast<std::vector<T> *>(p); });
    return nanobind::ndarray<nanobind::numpy, T>(held->data(), shape.size(), shape.begin(), owner).cast();
}

// rows x cols (cols 0: a 1-D array of all elements).
template <class T>
nanobind::object array_of(std::vector<T> &&v, size_t cols)
{
    const size_t rows = cols ? v.size() / cols : v.size();
    if (cols)
        return array_shaped(std::move(v), {rows, cols});
    return array_shaped(std::move(v), {rows});
}

template <class T, size_t N>
nanobind::object array_copy(const std::array<T, N> &a, size_t cols)
{
    return array_of(std::vector<T>(a.begin(), a.end()), cols);
}

}  // namespace lib3dsc_py

#endif
