// SPDX-License-Identifier: BSD-3-Clause
// The string rule (text.hpp) and the texture lookup rule (texture.hpp), on
// bytes and on a folder tree this test makes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "lib3dsc/text.hpp"
#include "lib3dsc/texture.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

std::string hex(const std::string &s)
{
    std::string out;
    char b[4];
    for (char c : s) {
        std::snprintf(b, sizeof b, "%02X", static_cast<unsigned char>(c));
        out += b;
    }
    return out;
}

void check_utf8(const std::string &in, const std::string &want_hex, const std::string &what)
{
    t3::check_eq(hex(lib3dsc::to_utf8(in)), want_hex, what);
}

// Decodes UTF-8 that to_utf8 made (1..3 bytes a character) back to code points.
std::vector<uint32_t> code_points(const std::string &s)
{
    std::vector<uint32_t> cps;
    for (size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        size_t len = b < 0x80 ? 1 : b < 0xE0 ? 2 : 3;
        uint32_t cp = len == 1 ? b : len == 2 ? (b & 0x1Fu) : (b & 0x0Fu);
        for (size_t k = 1; k < len; ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3Fu);
        cps.push_back(cp);
        i += len;
    }
    return cps;
}

void test_strings()
{
    check_utf8("BOX01", "424F583031", "ASCII unchanged");
    check_utf8("caf\xC3\xA9", "636166C3A9", "valid UTF-8 kept");
    check_utf8("caf\xE9", "636166C3A9", "Latin-1 e-acute");
    check_utf8("\x80", "E282AC", "0x80 is the euro sign");
    check_utf8("\x81", "C281", "undefined 0x81 as U+0081");
    check_utf8("\x9F", "C5B8", "0x9F is Y-diaeresis");
    check_utf8("\xC0\xAF", "C380C2AF", "overlong form read as Windows-1252");
    check_utf8("\xED\xA0\x80", "C3ADC2A0E282AC", "surrogate read as Windows-1252");
    check_utf8("\xF4\x90\x80\x80", "C3B4C290E282ACE282AC", "above U+10FFFF read as Windows-1252");
    check_utf8("\xE2\x82", "C3A2E2809A", "cut-short sequence read as Windows-1252");
    check_utf8("\xF0\x9F\x98\x80", "F09F9880", "4-byte UTF-8 kept");
    t3::check(lib3dsc::is_valid_utf8(""), "empty is valid");
    t3::check(!lib3dsc::is_valid_utf8("\xFF"), "0xFF is not UTF-8");
    // Every byte 0x80..0xFF (never valid alone) gives one character, a
    // different one for each byte: nothing is dropped or merged.
    std::vector<uint32_t> seen;
    for (int b = 0x80; b <= 0xFF; ++b) {
        const std::vector<uint32_t> cps = code_points(lib3dsc::to_utf8(std::string(1, static_cast<char>(b))));
        if (!t3::check_eq(cps.size(), 1u, "one character for byte " + std::to_string(b)))
            continue;
        for (uint32_t s : seen)
            t3::check(s != cps[0], "byte " + std::to_string(b) + " has a character of its own");
        seen.push_back(cps[0]);
        if (b >= 0xA0)
            t3::check_eq(cps[0], static_cast<uint32_t>(b), "byte " + std::to_string(b) + " is Latin-1");
    }
}

void touch(const fs::path &p)
{
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
}

void test_textures(const fs::path &root)
{
    fs::remove_all(root);
    touch(root / "model" / "test.png");
    touch(root / "model" / "A.png");
    touch(root / "model" / "a.png");
    touch(root / "model" / "caf\xC3\xA9.jpg");
    fs::create_directories(root / "model" / "folder.png");  // a folder is not a texture
    touch(root / "tex" / "wall.JPG");
    touch(root / "tex" / "folder.png");
    touch(root / "secret.png");  // outside both folders: never reachable

    const std::string model = (root / "model").string(), tex = (root / "tex").string();
    lib3dsc::TextureFinder finder = lib3dsc::TextureFinder::for_model(model + "/scene.3ds", {tex});
    t3::check_eq(finder.folders().size(), 2u, "model folder and one search folder");
    std::string w;
    t3::check_eq(finder.find("TEST.PNG", &w), model + "/test.png", "upper-case name, lower-case file");
    t3::check_eq(finder.find("C:\\MAPS\\TEST.PNG"), model + "/test.png", "DOS path: its file name only");
    t3::check_eq(finder.find("../test.png"), model + "/test.png", "../ stripped, looked up in the model folder");
    t3::check_eq(finder.find("A.png"), model + "/A.png", "exact match wins");
    t3::check_eq(finder.find("a.PNG"), model + "/A.png", "first case-folded match in byte order");
    t3::check_eq(finder.find("wall.jpg"), tex + "/wall.JPG", "found on the search path");
    t3::check_eq(finder.find("FOLDER.PNG"), tex + "/folder.png", "a folder of that name is skipped");
    t3::check_eq(finder.find("caf\xE9.jpg"), model + "/caf\xC3\xA9.jpg", "Latin-1 name matches its UTF-8 file");
    t3::check_eq(lib3dsc::texture_file_name("C:\\MAPS\\caf\xE9.jpg"), std::string("caf\xC3\xA9.jpg"),
                 "file name part in UTF-8");
    t3::check_eq(lib3dsc::texture_file_name("dir/sub:x.tga"), std::string("x.tga"), "colon is a separator");
    t3::check_eq(lib3dsc::texture_file_name(".."), std::string(""), ".. names no file");

    w.clear();
    t3::check_eq(finder.find("../secret.png", &w), std::string(""), "nothing outside the folders");
    t3::check_eq(w, "texture 'secret.png' not found in '" + model + "', '" + tex + "'", "not-found warning");
    w.clear();
    t3::check_eq(finder.find("maps\\..", &w), std::string(""), "a name without a file");
    t3::check_eq(w, std::string("texture name 'maps\\..' names no file"), "no-file warning");

    // The listing is taken once: a file added later is not seen by this finder.
    touch(root / "model" / "late.png");
    t3::check_eq(finder.find("late.png"), std::string(""), "listing cached");
    lib3dsc::TextureFinder fresh(model);
    t3::check_eq(fresh.find("LATE.PNG"), model + "/late.png", "a new finder lists again");
    lib3dsc::TextureFinder here("");
    t3::check_eq(here.folders()[0], std::string("."), "empty model folder is the current one");
    fs::remove_all(root);
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: test_text WORK-DIR\n");
        return 2;
    }
    test_strings();
    test_textures(fs::path(argv[1]) / "texture-lookup");
    return tk_finish("cxx:text");
}
