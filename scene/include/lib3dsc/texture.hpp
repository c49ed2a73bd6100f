// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc scene layer: where a material's map file is on disk, one rule for
// every adapter.
//
// A map name (MAT_MAPNAME, 0xA300; MapInfo::file_name) is taken as a file
// name, never as a path: everything up to the last '/', '\\' or ':' is
// dropped, and a name that is then empty, "." or ".." names no file.  So a
// file cannot make an adapter open anything outside the folders below.  The
// file is looked for in the model's own folder, then in each folder of the
// search path the user gives, in that order.  Names match ASCII case-
// insensitively (3DS names are DOS 8.3 names, often upper case while the file
// on disk is not); an exact match wins over a case-folded one, and among
// case-folded ones the first in byte order.  A name matches a file by its
// UTF-8 form (text.hpp) or by its stored bytes.
//
//     lib3dsc::TextureFinder finder = lib3dsc::TextureFinder::for_model("a/b.3ds", {"tex"});
//     std::string warning;
//     std::string path = finder.find(map.file_name, &warning);   // "a/test.png", or "" + warning
//
// A file that is found but that the adapter cannot decode (GIF for VTK, say)
// is the adapter's warning to give; the surface then stays untextured.
#ifndef LIB3DSC_TEXTURE_HPP
#define LIB3DSC_TEXTURE_HPP

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace lib3dsc {

// The file-name part of a stored map name, in UTF-8; "" if it names no file.
std::string texture_file_name(const std::string &stored);

// Looks map files up by the rule above.  Each folder is listed once, when
// first needed, and the listing kept: not safe to share between threads.
class TextureFinder {
public:
    // model_dir "" is the current folder.
    explicit TextureFinder(std::string model_dir, std::vector<std::string> search_path = {});
    // The finder for the model at model_path (its folder first).
    static TextureFinder for_model(const std::string &model_path, std::vector<std::string> search_path = {});

    // The path of the file (a folder above joined with the name as it is on
    // disk), or "" with *warning (when given) set to one line saying why:
    // "texture 'TEST.PNG' not found in 'models', 'tex'", or
    // "texture name '..\\' names no file".
    std::string find(const std::string &stored, std::string *warning = nullptr);

    // The folders looked in, in order: the model's, then the search path.
    const std::vector<std::string> &folders() const { return folders_; }

private:
    const std::vector<std::string> &listing(size_t folder);
    std::vector<std::string> folders_;
    std::map<size_t, std::vector<std::string>> listings_;  // by folder index, sorted names
};

// An importer's texture files: each image written into one folder (beside
// the output .3ds) under a unique 8.3 name, which is what the map names then
// hold (3D Studio opens 8.3 names only).  The name is unique_dos_name
// (names.hpp) of the wanted one among this writer's names:
// "STEM~2.EXT", "STEM~3.EXT", ... (the stem cut to leave room).  A file of
// that name already in the folder is replaced.  Not safe to share between
// threads.
class TextureWriter {
public:
    explicit TextureWriter(std::string dir) : dir_(std::move(dir)) {}
    // The name the next write of `wanted` would take (and takes it).
    std::string take_name(const std::string &wanted);
    // Writes size bytes as dir/NAME; returns NAME, or "" with *error (when
    // given) set to one line ("cannot write 'dir/NAME': reason").
    std::string write(const std::string &wanted, const void *data, size_t size, std::string *error = nullptr);
    // Copies the file at source into the folder under the name its file name
    // takes; the same file again gives its name again, copied once.  A folder
    // of "" copies nothing (the names are still handed out); the copy
    // replaces a file of that name unless it is the source itself.  Returns the name, or "" with *error set.
    std::string copy(const std::string &source, std::string *error = nullptr);

private:
    std::string dir_;
    std::set<std::string> taken_;   // upper case
    std::map<std::string, std::string> copied_;   // source file -> its name
};

}  // namespace lib3dsc

#endif  // LIB3DSC_TEXTURE_HPP
