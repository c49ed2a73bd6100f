// SPDX-License-Identifier: BSD-3-Clause
// The texture lookup rule of texture.hpp.
#include "lib3dsc/texture.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "lib3dsc/names.hpp"
#include "lib3dsc/text.hpp"

namespace lib3dsc {

namespace {

std::string stored_file_part(const std::string &stored)
{
    const size_t cut = stored.find_last_of("/\\:");
    std::string name = cut == std::string::npos ? stored : stored.substr(cut + 1);
    if (name == "." || name == "..")
        name.clear();
    return name;
}

char fold(char c)
{
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool same_folded(const std::string &a, const std::string &b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (fold(a[i]) != fold(b[i]))
            return false;
    return true;
}

std::string join(const std::string &folder, const std::string &name)
{
    if (folder.empty() || folder == ".")
        return name;
    return folder.back() == '/' ? folder + name : folder + "/" + name;
}

}  // namespace

std::string texture_file_name(const std::string &stored)
{
    return to_utf8(stored_file_part(stored));
}

TextureFinder::TextureFinder(std::string model_dir, std::vector<std::string> search_path)
{
    folders_.reserve(search_path.size() + 1);
    folders_.push_back(model_dir.empty() ? std::string(".") : std::move(model_dir));
    for (std::string &f : search_path)
        folders_.push_back(f.empty() ? std::string(".") : std::move(f));
}

TextureFinder TextureFinder::for_model(const std::string &model_path, std::vector<std::string> search_path)
{
    return TextureFinder(std::filesystem::path(model_path).parent_path().string(), std::move(search_path));
}

const std::vector<std::string> &TextureFinder::listing(size_t folder)
{
    auto it = listings_.find(folder);
    if (it != listings_.end())
        return it->second;
    std::vector<std::string> names;
    std::error_code ec;
    for (std::filesystem::directory_iterator d(folders_[folder], ec), end; !ec && d != end; d.increment(ec)) {
        std::error_code type_ec;
        if (d->is_regular_file(type_ec))
            names.push_back(d->path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return listings_.emplace(folder, std::move(names)).first->second;
}

std::string TextureFinder::find(const std::string &stored, std::string *warning)
{
    const std::string raw = stored_file_part(stored);
    if (raw.empty()) {
        if (warning)
            *warning = "texture name '" + to_utf8(stored) + "' names no file";
        return "";
    }
    const std::string utf8 = to_utf8(raw);
    for (size_t f = 0; f < folders_.size(); ++f) {
        const std::vector<std::string> &names = listing(f);
        for (const std::string &n : names)
            if (n == utf8 || n == raw)
                return join(folders_[f], n);
        for (const std::string &n : names)
            if (same_folded(n, utf8) || same_folded(n, raw))
                return join(folders_[f], n);
    }
    if (warning) {
        std::string where;
        for (const std::string &f : folders_)
            where += (where.empty() ? "'" : ", '") + f + "'";
        *warning = "texture '" + utf8 + "' not found in " + where;
    }
    return "";
}

std::string TextureWriter::take_name(const std::string &wanted)
{
    return unique_dos_name(wanted, taken_);
}

std::string TextureWriter::write(const std::string &wanted, const void *data, size_t size, std::string *error)
{
    const std::string name = take_name(wanted);
    const std::string path = (std::filesystem::path(dir_.empty() ? "." : dir_) / name).string();
    std::FILE *f = std::fopen(path.c_str(), "wb");
    bool ok = f && std::fwrite(data, 1, size, f) == size;
    int err = errno;
    if (f && std::fclose(f) != 0 && ok) {
        ok = false;
        err = errno;
    }
    if (!ok) {
        if (error)
            *error = "cannot write '" + path + "': " + std::strerror(err);
        return "";
    }
    return name;
}

std::string TextureWriter::copy(const std::string &source, std::string *error)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path from = fs::weakly_canonical(fs::path(source), ec);
    if (ec)
        from = fs::path(source);
    const auto known = copied_.find(from.string());
    if (known != copied_.end())
        return known->second;
    const std::string name = take_name(from.filename().string());
    if (!dir_.empty()) {
        const fs::path to = fs::path(dir_) / name;
        // the folder may be the source's own, the file already there under that name
        if (!fs::equivalent(from, to, ec) && !fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec)) {
            if (error)
                *error = "texture '" + source + "' not copied to '" + to.string() + "': " + ec.message();
            taken_.erase(name);
            return std::string();
        }
    }
    copied_[from.string()] = name;
    return name;
}

}  // namespace lib3dsc
