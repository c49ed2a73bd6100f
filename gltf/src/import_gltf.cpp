// SPDX-License-Identifier: BSD-3-Clause
// glTF import, the driver: the file read by tinygltf, what this importer
// refuses, then materials, the node tree with its meshes, views and animation.


#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <set>

#include "import_animation.hpp"
#include "import_internal.hpp"
#include "import_views.hpp"

namespace lib3dsc {
namespace gltf {

std::string ImportState::object_name(const std::string &wanted)
{
    std::string name = object_names.take(wanted);
    if (name != wanted)
        result.renames.push_back({wanted, name});
    return name;
}

std::string ImportState::material_name(const std::string &wanted)
{
    std::string name = material_names.take(wanted, material_name_max);
    if (name != wanted)
        result.renames.push_back({wanted, name});
    return name;
}

namespace {

// Images are kept as their file's bytes (written out as they are), never
// decoded.  One in a bufferView is taken from its buffer after the load
// (take_view_images): a .glb's BIN chunk is only filled in then (load_glb).
bool keep_image_bytes(tinygltf::Image *image, const int, std::string *, std::string *, int, int,
                      const unsigned char *bytes, int size, void *)
{
    if (image->bufferView < 0)
        image->image.assign(bytes, bytes + std::max(0, size));
    image->as_is = true;
    return true;
}

void take_view_images(tinygltf::Model &model)
{
    for (tinygltf::Image &im : model.images) {
        if (im.bufferView < 0 || size_t(im.bufferView) >= model.bufferViews.size())
            continue;
        const tinygltf::BufferView &v = model.bufferViews[size_t(im.bufferView)];
        if (v.buffer < 0 || size_t(v.buffer) >= model.buffers.size())
            continue;
        const std::vector<unsigned char> &d = model.buffers[size_t(v.buffer)].data;
        if (v.byteOffset <= d.size() && v.byteLength <= d.size() - v.byteOffset)
            im.image.assign(d.begin() + std::ptrdiff_t(v.byteOffset), d.begin() + std::ptrdiff_t(v.byteOffset + v.byteLength));
    }
}

bool is_glb(const std::string &path)
{
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (!f)
        return false;
    char magic[4] = {0, 0, 0, 0};
    size_t got = std::fread(magic, 1, 4, f);
    std::fclose(f);
    return got == 4 && magic[0] == 'g' && magic[1] == 'l' && magic[2] == 'T' && magic[3] == 'F';
}

bool read_at(int fd, unsigned char *to, size_t n, off_t at)
{
    while (n > 0) {
        ssize_t got = ::pread(fd, to, n, at);
        if (got <= 0)
            return false;
        to += got;
        n -= size_t(got);
        at += got;
    }
    return true;
}

// A .glb with one copy of its BIN chunk in memory, not two.  tinygltf's own
// file loader keeps the whole file while it copies the BIN chunk into
// Buffer::data.  Here it gets the file's header and JSON chunk followed by
// untouched anonymous pages (which read as zeros and take no memory), checks
// and parses it all as usual, and Buffer::data is then filled from the file.
bool load_glb(tinygltf::TinyGLTF &loader, tinygltf::Model &model, std::string &err, std::string &warn,
              const std::string &path)
{
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat info;
    unsigned char head[20];   // magic, version, length; the JSON chunk's length and type
    if (fd < 0 || ::fstat(fd, &info) != 0 || info.st_size < 20 || uint64_t(info.st_size) > 0xffffffffu ||
        !read_at(fd, head, sizeof head, 0)) {
        if (fd >= 0)
            ::close(fd);
        return loader.LoadBinaryFromFile(&model, &err, &warn, path);   // its own message for these
    }
    const size_t size = size_t(info.st_size);
    const uint64_t json_end = 20ull + le32(head + 12);
    // The header, the JSON chunk and the BIN chunk's header, when there is one.
    const size_t prefix = size_t(std::min<uint64_t>(json_end + 8 <= size ? json_end + 8 : json_end, size));
    void *pages = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (pages == MAP_FAILED) {
        ::close(fd);
        return loader.LoadBinaryFromFile(&model, &err, &warn, path);
    }
    auto *bytes = static_cast<unsigned char *>(pages);
    bool ok = read_at(fd, bytes, prefix, 0);
    if (!ok)
        err = "cannot read '" + path + "'";
    const size_t slash = path.find_last_of('/');
    const std::string base_dir = slash == std::string::npos ? std::string() : path.substr(0, slash);
    ok = ok && loader.LoadBinaryFromMemory(&model, &err, &warn, bytes, unsigned(size), base_dir);
    ::munmap(pages, size);
    for (tinygltf::Buffer &b : model.buffers)
        if (ok && b.uri.empty() && !b.data.empty() && !read_at(fd, b.data.data(), b.data.size(), off_t(json_end + 8))) {
            err = "cannot read the BIN chunk of '" + path + "'";
            ok = false;
        }
    ::close(fd);
    return ok;
}

// The extensions this importer reads (or may ignore without changing the drawing).
const std::set<std::string> supported = {"KHR_texture_transform", "KHR_lights_punctual", "KHR_mesh_quantization",
                                         "KHR_materials_emissive_strength"};
const std::set<std::string> compressed = {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                          "KHR_meshopt_compression"};

}  // namespace

ImportResult import_gltf(const std::string &path, Scene &scene, const ImportOptions &opt)
{
    ImportResult result;
    scene = Scene();
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keep_image_bytes, nullptr);
    std::string err, warn;
    std::FILE *probe = std::fopen(path.c_str(), "rb");
    if (!probe) {
        result.message = "cannot open '" + path + "'";
        return result;
    }
    std::fclose(probe);
    bool ok = is_glb(path) ? load_glb(loader, model, err, warn, path)
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (ok)
        take_view_images(model);
    if (!ok) {
        while (!err.empty() && (err.back() == '\n' || err.back() == '\r'))
            err.pop_back();
        result.message = "not a readable glTF file: " + (err.empty() ? std::string("tinygltf refused it") : err);
        return result;
    }
    for (size_t a = 0, b; a < warn.size(); a = b + 1) {
        b = warn.find('\n', a);
        if (b == std::string::npos)
            b = warn.size();
        if (b > a)
            result.warnings.push_back(warn.substr(a, b - a));
    }
    if (model.asset.version.compare(0, 2, "2.") != 0) {
        result.message = "glTF version '" + model.asset.version + "': only glTF 2.0 is read";
        return result;
    }
    for (const std::string &e : model.extensionsRequired) {
        if (compressed.count(e)) {
            result.message = "the file requires " + e + " (compressed meshes), which this importer does not decode";
            return result;
        }
        if (!supported.count(e)) {
            result.message = "the file requires the extension " + e + ", which this importer does not read";
            return result;
        }
    }
    for (const std::string &e : model.extensionsUsed)
        if (compressed.count(e))
            result.warnings.push_back(e + " is used but not required: the uncompressed fallback is read");
    if (!model.skins.empty())
        result.warnings.push_back("skins are not imported: the geometry is the rest pose");

    ImportState st{model, opt, scene, result, {}, {}, {}, {}};
    scene.root = RootKind::model;
    scene.version = 3;
    scene.mesh_version = 3;
    import_materials(st);
    std::vector<ImportedNode> nodes;
    import_tree(st, nodes);

    import_views(model, opt, scene, nodes, result);
    import_animation(model, nodes, opt, scene, result);
    if (!result.message.empty())
        return result;

    scene.mesh_count = uint32_t(scene.meshes.size());
    result.ok = true;
    return result;
}

}  // namespace gltf
}  // namespace lib3dsc
