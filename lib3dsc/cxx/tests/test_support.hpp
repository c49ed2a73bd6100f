// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the C++ adapter tests: counted checks, the reference
// rows of data/expected.jsonl, and a small builder of 3DS bytes.
#ifndef LIB3DSC_TEST_SUPPORT_HPP
#define LIB3DSC_TEST_SUPPORT_HPP

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace t3 {

inline int &failures()
{
    static int n = 0;
    return n;
}
inline int &checks()
{
    static int n = 0;
    return n;
}

inline bool check(bool ok, const std::string &what)
{
    ++checks();
    if (!ok) {
        ++failures();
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

inline int finish(const char *name)
{
    std::printf("%s: %d checks, %d failed\n", name, checks(), failures());
    return failures() == 0 && checks() > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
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

// 3DS bytes, chunk by chunk: open() writes a header whose length close() patches.
class Bytes {
public:
    std::vector<uint8_t> b;
    void u8(uint8_t v) { b.push_back(v); }
    void u16(uint16_t v) { u8(uint8_t(v)); u8(uint8_t(v >> 8)); }
    void u32(uint32_t v) { u16(uint16_t(v)); u16(uint16_t(v >> 16)); }
    void f32(float f)
    {
        uint32_t u;
        std::memcpy(&u, &f, 4);
        u32(u);
    }
    void str(const std::string &s)
    {
        b.insert(b.end(), s.begin(), s.end());
        u8(0);
    }
    void open(uint16_t id)
    {
        starts_.push_back(b.size());
        u16(id);
        u32(0);
    }
    void close()
    {
        size_t at = starts_.back();
        starts_.pop_back();
        uint32_t len = uint32_t(b.size() - at);
        for (int i = 0; i < 4; ++i)
            b[at + 2 + size_t(i)] = uint8_t(len >> (8 * i));
    }

private:
    std::vector<size_t> starts_;
};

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
    Bytes o;
    o.open(0x4D4D);
    o.open(0x0002); o.u32(3); o.close();
    o.open(0x3D3D);
    o.open(0xAFFF);
    o.open(0xA000); o.str("Red"); o.close();
    o.open(0xA020); o.open(0x0011); o.u8(255); o.u8(0); o.u8(0); o.close(); o.close();
    o.close();
    o.open(0x4000); o.str("Cube");
    o.open(0x4100);
    o.open(0x4110); o.u16(8);
    for (auto &p : v)
        for (float x : p)
            o.f32(x);
    o.close();
    o.open(0x4120); o.u16(12);
    for (auto &t : f) {
        o.u16(t[0]); o.u16(t[1]); o.u16(t[2]); o.u16(7);
    }
    o.open(0x4130); o.str("Red"); o.u16(2); o.u16(0); o.u16(1); o.close();
    o.open(0x4150);
    for (int i = 0; i < 12; ++i)
        o.u32(smooth_by_side[i / 2]);
    o.close();
    o.close();  // 4120
    o.close();  // 4100
    o.close();  // 4000
    o.close();  // 3D3D
    o.close();  // 4D4D
    return o.b;
}

}  // namespace t3

#endif
