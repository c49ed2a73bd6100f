// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the C++ adapter tests, on top of the C testkit
// (tests/core/testkit.h): checks with a message, counted on the testkit's
// own tally; the reference rows of data/expected.jsonl; a built cube.
// 3DS bytes are built with the testkit's tk_buf, as in the core's tests.
#ifndef LIB3DSC_TEST_SUPPORT_HPP
#define LIB3DSC_TEST_SUPPORT_HPP

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#if defined(__has_include)
#if __has_include(<valgrind/valgrind.h>)
#include <valgrind/valgrind.h>
#define T3_HAVE_VALGRIND_H 1
#endif
#endif

#include "testkit.h"

namespace t3 {

// Whether the test runs under valgrind (scripts/test.sh's memcheck step):
// there a test may do a smaller share of its work, the native run being
// the full one.
inline bool under_valgrind()
{
#ifdef T3_HAVE_VALGRIND_H
    return RUNNING_ON_VALGRIND != 0;
#else
    return false;
#endif
}

// Counts like the testkit's CHECK, with a message built at run time.
inline bool check(bool ok, const std::string &what)
{
    ++tk_checks;
    if (!ok) {
        ++tk_failures;
        std::fprintf(stderr, "FAIL: %s\n", what.c_str());
    }
    return ok;
}

template <class A, class B>
bool check_eq(const A &got, const B &want, const std::string &what)
{
    std::ostringstream s;
    s << what << ": got " << got << ", want " << want;
    return check(got == static_cast<A>(want), s.str());
}

inline bool check_near(double got, double want, double tol, const std::string &what)
{
    std::ostringstream s;
    s << what << ": got " << got << ", want " << want;
    return check(std::fabs(got - want) <= tol, s.str());
}

// One line of data/expected.jsonl, read by key (numbers, arrays of numbers,
// strings, null).  Enough for the flat objects that file holds.
struct Expected {
    std::string line;

    std::string raw(const std::string &key) const
    {
        std::string tag = "\"" + key + "\": ";
        size_t at = line.find(tag);
        if (at == std::string::npos)
            return "";
        at += tag.size();
        size_t end = at;
        if (line[at] == '[')
            end = line.find(']', at) + 1;
        else if (line[at] == '"')
            end = line.find('"', at + 1) + 1;
        else
            end = line.find_first_of(",}", at);
        return line.substr(at, end - at);
    }
    std::string file() const
    {
        std::string s = raw("file");
        return s.size() >= 2 ? s.substr(1, s.size() - 2) : s;
    }
    long num(const std::string &key) const { return std::strtol(raw(key).c_str(), nullptr, 10); }
    bool is_null(const std::string &key) const { return raw(key) == "null"; }
    std::vector<double> list(const std::string &key) const
    {
        std::vector<double> v;
        std::string s = raw(key);
        if (s.size() < 2 || s[0] != '[')
            return v;
        std::istringstream in(s.substr(1, s.size() - 2));
        std::string item;
        while (std::getline(in, item, ','))
            v.push_back(std::strtod(item.c_str(), nullptr));
        return v;
    }
};

inline std::vector<Expected> read_expected(const std::string &data_dir)
{
    std::vector<Expected> rows;
    std::ifstream in(data_dir + "/expected.jsonl");
    std::string line;
    while (std::getline(in, line))
        if (!line.empty())
            rows.push_back(Expected{line});
    return rows;
}

// A testkit buffer's bytes; the buffer is freed.
inline std::vector<uint8_t> take_bytes(tk_buf &b)
{
    std::vector<uint8_t> bytes(b.data, b.data + b.len);
    tk_free(&b);
    return bytes;
}

// A file's bytes (empty when it cannot be read).
inline std::vector<uint8_t> file_bytes(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A unit cube of 8 shared vertices and 12 faces, two per side.  smooth_by_side
// gives the mask of each side's two faces (0 = faceted); with a material
// "Red" on the first side's faces.
inline std::vector<uint8_t> cube_3ds(const uint32_t smooth_by_side[6])
{
    static const float v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    // Outward winding, side by side: -z, +z, -y, +x, +y, -x.
    static const uint16_t f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                      {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                      {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    static const uint8_t red[3] = {255, 0, 0};
    tk_buf b;
    tk_init(&b);
    tk_begin(&b, LIB3DSC_CHUNK_M3DMAGIC);
    tk_begin(&b, LIB3DSC_CHUNK_M3D_VERSION);
    tk_u32(&b, 3);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_MDATA);
    tk_begin(&b, LIB3DSC_CHUNK_MAT_ENTRY);
    tk_begin(&b, LIB3DSC_CHUNK_MAT_NAME);
    tk_str(&b, "Red");
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_MAT_DIFFUSE);
    tk_begin(&b, LIB3DSC_CHUNK_COLOR_24);
    tk_bytes(&b, red, 3);
    tk_end(&b);
    tk_end(&b);  // MAT_DIFFUSE
    tk_end(&b);  // MAT_ENTRY
    tk_begin(&b, LIB3DSC_CHUNK_NAMED_OBJECT);
    tk_str(&b, "Cube");
    tk_begin(&b, LIB3DSC_CHUNK_N_TRI_OBJECT);
    tk_begin(&b, LIB3DSC_CHUNK_POINT_ARRAY);
    tk_u16(&b, 8);
    for (auto &p : v)
        for (float x : p)
            tk_f32(&b, x);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_FACE_ARRAY);
    tk_u16(&b, 12);
    for (auto &t : f) {
        for (uint16_t corner : t)
            tk_u16(&b, corner);
        tk_u16(&b, 7);  // every edge visible
    }
    tk_begin(&b, LIB3DSC_CHUNK_MSH_MAT_GROUP);
    tk_str(&b, "Red");
    tk_u16(&b, 2);
    tk_u16(&b, 0);
    tk_u16(&b, 1);
    tk_end(&b);
    tk_begin(&b, LIB3DSC_CHUNK_SMOOTH_GROUP);
    for (int i = 0; i < 12; ++i)
        tk_u32(&b, smooth_by_side[i / 2]);
    tk_end(&b);
    tk_end(&b);  // FACE_ARRAY
    tk_end(&b);  // N_TRI_OBJECT
    tk_end(&b);  // NAMED_OBJECT
    tk_end(&b);  // MDATA
    tk_end(&b);  // M3DMAGIC
    return take_bytes(b);
}

}  // namespace t3

#endif
