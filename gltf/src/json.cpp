// SPDX-License-Identifier: BSD-3-Clause
#include "json.hpp"

#include <cmath>
#include <cstdio>

namespace lib3dsc {
namespace gltf {
namespace json {

Value &Value::push(Value v)
{
    if (kind_ == Kind::null)
        kind_ = Kind::array;
    items_.push_back(std::move(v));
    return items_.back();
}

Value &Value::operator[](const std::string &key)
{
    if (kind_ == Kind::null)
        kind_ = Kind::object;
    for (auto &m : members_)
        if (m.first == key)
            return m.second;
    members_.emplace_back(key, Value());
    return members_.back().second;
}

void write_string(const std::string &s, std::string &out)
{
    out += '"';
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(c));
            out += buf;
        } else {
            out += char(c);
        }
    }
    out += '"';
}

static void write_number(double d, int digits, std::string &out)
{
    if (!std::isfinite(d))
        d = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, d);
    out += buf;
}

void Value::write(std::string &out) const
{
    switch (kind_) {
    case Kind::null: out += "null"; break;
    case Kind::boolean: out += int_ ? "true" : "false"; break;
    case Kind::integer: out += std::to_string(int_); break;
    case Kind::real: write_number(real_, 17, out); break;
    case Kind::real32: write_number(real_, 9, out); break;
    case Kind::string: write_string(text_, out); break;
    case Kind::array:
        out += '[';
        for (size_t i = 0; i < items_.size(); ++i) {
            if (i)
                out += ',';
            items_[i].write(out);
        }
        out += ']';
        break;
    case Kind::object:
        out += '{';
        for (size_t i = 0; i < members_.size(); ++i) {
            if (i)
                out += ',';
            write_string(members_[i].first, out);
            out += ':';
            members_[i].second.write(out);
        }
        out += '}';
        break;
    }
}

}  // namespace json
}  // namespace gltf
}  // namespace lib3dsc
