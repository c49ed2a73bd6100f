// SPDX-License-Identifier: BSD-3-Clause
// numpy arrays that take over a vector's buffer or view one kept alive by
// its owner (no element copied).
#ifndef LIB3DSC_PY_ARRAYS_HPP
#define LIB3DSC_PY_ARRAYS_HPP

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

namespace lib3dsc_py {

// Writable, or read-only for good: the buffer numpy gets is exported read-only,
// so numpy refuses `flags.writeable = True` as well as writes.
enum class Access { writable, read_only };

// A numpy array over data, of shape[0..ndim), kept alive by owner.
template <Access access, class T>
nanobind::object numpy_over(const T *data, const size_t *shape, size_t ndim, nanobind::handle owner)
{
    using Element = std::conditional_t<access == Access::read_only, const T, T>;
    static const T no_elements[1] = {};   // a valid data pointer for an empty array
    Element *at = const_cast<Element *>(data ? data : no_elements);
    return nanobind::ndarray<nanobind::numpy, Element>(at, ndim, shape, owner).cast();
}

// count elements as rows x cols (cols 0: 1-D)
struct Rows {
    size_t shape[2];
    size_t ndim;
    Rows(size_t count, size_t cols) : shape{cols ? count / cols : count, cols}, ndim(cols ? 2 : 1) {}
};

// A numpy array owning the vector's buffer, of the given shape (its product
// must be v.size()).
template <Access access = Access::writable, class T, class A>
nanobind::object array_shaped(std::vector<T, A> &&v, const size_t *shape, size_t ndim)
{
    using Held = std::vector<T, A>;
    auto *held = new Held(std::move(v));
    nanobind::capsule owner(held, [](void *p) noexcept { delete static_cast<Held *>(p); });
    return numpy_over<access>(held->data(), shape, ndim, owner);
}

template <Access access = Access::writable, class T, class A>
nanobind::object array_shaped(std::vector<T, A> &&v, std::initializer_list<size_t> shape)
{
    return array_shaped<access>(std::move(v), shape.begin(), shape.size());
}

// rows x cols (cols 0: a 1-D array of all elements).
template <Access access = Access::writable, class T, class A>
nanobind::object array_of(std::vector<T, A> &&v, size_t cols)
{
    const Rows r(v.size(), cols);
    return array_shaped<access>(std::move(v), r.shape, r.ndim);
}

// A read-only view of v (rows x cols, cols 0: 1-D), which owner keeps alive and unchanged.
template <class T>
nanobind::object view_of(const std::vector<T> &v, size_t cols, nanobind::handle owner)
{
    const Rows r(v.size(), cols);
    return numpy_over<Access::read_only>(v.data(), r.shape, r.ndim, owner);
}

template <Access access = Access::writable, class T, size_t N>
nanobind::object array_copy(const std::array<T, N> &a, size_t cols)
{
    return array_of<access>(std::vector<T>(a.begin(), a.end()), cols);
}

}  // namespace lib3dsc_py

#endif
