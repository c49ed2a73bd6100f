// SPDX-License-Identifier: BSD-3-Clause
// A small JSON document: values built in memory (the glTF arrays fill from
// several places before anything is written), then written in one pass.
// Every string is escaped; numbers are written so that they read back as
// the same float or double; a non-finite number (never produced by the
// exporter, which sanitises first) is written as 0 to keep the text valid.
#ifndef LIB3DSC_GLTF_JSON_HPP
#define LIB3DSC_GLTF_JSON_HPP

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace lib3dsc {
namespace gltf {
namespace json {

class Value {
public:
    enum class Kind { null, boolean, integer, real, real32, string, array, object };

    Value() = default;
    Value(bool b) : kind_(Kind::boolean), int_(b ? 1 : 0) {}
    template <typename T, typename std::enable_if<std::is_integral<T>::value && !std::is_same<T, bool>::value,
                                                  int>::type = 0>
    Value(T i) : kind_(Kind::integer), int_(int64_t(i)) {}
    Value(double d) : kind_(Kind::real), real_(d) {}
    // A float's value, written with the 9 digits that read back as that float.
    Value(float f) : kind_(Kind::real32), real_(double(f)) {}
    Value(const char *s) : kind_(Kind::string), text_(s) {}
    Value(std::string s) : kind_(Kind::string), text_(std::move(s)) {}

    static Value array() { Value v; v.kind_ = Kind::array; return v; }
    static Value object() { Value v; v.kind_ = Kind::object; return v; }
    // An array of the first n numbers at v (doubles: written to 17 digits).
    static Value numbers(const double *v, size_t n)
    {
        Value a = array();
        for (size_t i = 0; i < n; ++i)
            a.push(v[i]);
        return a;
    }
    static Value numbers(std::initializer_list<double> v) { return numbers(v.begin(), v.size()); }
    template <typename T> static Value array_of(const std::vector<T> &items)
    {
        Value v = array();
        for (const T &item : items)
            v.push(Value(item));
        return v;
    }

    Kind kind() const { return kind_; }
    // Arrays (a null becomes one): append; returns the appended element.
    Value &push(Value v);
    // Objects (a null becomes one): the member of that key, appended (null) when absent.
    Value &operator[](const std::string &key);
    // Arrays: element i (i < size()).
    Value &at(size_t i) { return items_[i]; }
    // Arrays: the element count; objects: the member count.
    size_t size() const { return kind_ == Kind::object ? members_.size() : items_.size(); }
    bool empty() const { return size() == 0; }

    void write(std::string &out) const;
    std::string text() const { std::string s; write(s); return s; }

private:
    Kind kind_ = Kind::null;
    int64_t int_ = 0;
    double real_ = 0;
    std::string text_;
    std::vector<Value> items_;
    std::vector<std::pair<std::string, Value>> members_;
};

// s as a JSON string literal, quotes included: '"' and '\\' escaped, control
// characters (below 0x20, and 0x7F) as \u00XX; other bytes as they are (the
// caller passes UTF-8).
void write_string(const std::string &s, std::string &out);

}  // namespace json
}  // namespace gltf
}  // namespace lib3dsc

#endif
