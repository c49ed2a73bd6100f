// SPDX-License-Identifier: BSD-3-Clause
// Decoding a share of a file: the chosen objects and the shared chunks,
// each from its own byte range, into one Scene.
#include "lib3dsc/index.hpp"

#include "builder.hpp"
#include "seekable_file.hpp"

#include <algorithm>

namespace lib3dsc {

namespace {

// One byte range to parse: a shared chunk or an object.
struct Range {
    uint32_t offset, length, depth;
    int32_t mesh_index;  // of an object with a mesh, else -1
};

}  // namespace

ReadResult read_objects(const std::string &path, const FileIndex &index, const std::vector<uint32_t> &objects,
                        Scene &scene, const ReadOptions &opt, ReadStats *stats)
{
    scene = Scene();
    if (stats)
        *stats = ReadStats();
    std::vector<Range> ranges;
    std::vector<bool> chosen(index.objects.size(), false);
    for (uint32_t o : objects) {
        if (o >= index.objects.size() || chosen[o])
            return detail::failed_read(LIB3DSC_E_ARG, "read_objects: object " + std::to_string(o) +
                                              (o >= index.objects.size() ? " is not in the index" : " given twice"));
        chosen[o] = true;
        const IndexedObject &ob = index.objects[o];
        ranges.push_back(Range{ob.offset, ob.length, 2, ob.mesh_index});
    }
    for (const SharedChunk &s : index.shared)
        ranges.push_back(Range{s.offset, s.length, s.depth, -1});
    std::sort(ranges.begin(), ranges.end(), [](const Range &a, const Range &b) { return a.offset < b.offset; });

    scene.root = index.root.id == LIB3DSC_CHUNK_M3DMAGIC ? RootKind::model
               : index.root.id == LIB3DSC_CHUNK_CMAGIC   ? RootKind::project
               : index.root.id == LIB3DSC_CHUNK_MLIBMAGIC ? RootKind::library
                                                          : RootKind::unknown;
    detail::SeekableFile file;
    std::string error;
    if (!file.open(path, error))
        return detail::failed_read(LIB3DSC_E_IO, error);

    // meshes keep the index the whole file gives them
    int32_t mesh_index = -1;
    ReadOptions build_opt;
    build_opt.strict = opt.strict;
    build_opt.on_mesh = [&](Mesh &m) {
        if (mesh_index >= 0)
            m.index = uint32_t(mesh_index++);
        if (opt.on_mesh)
            opt.on_mesh(m);
        else
            scene.meshes.push_back(std::move(m));
    };
    detail::SceneBuilder builder(scene, build_opt);
    std::unique_ptr<uint64_t[]> batch(new uint64_t[detail::kBatchBytes / sizeof(uint64_t)]);
    const lib3dsc_options o = detail::parser_options(opt.strict, batch.get());
    uint64_t total = 0;
    for (const Range &r : ranges)
        total += r.length;
    const lib3dsc_span path_to[2] = {index.root, index.mdata};
    for (const Range &r : ranges) {
        lib3dsc_parser parser;
        lib3dsc_init(&parser, &o, &detail::SceneBuilder::on_event, &builder);
        mesh_index = r.mesh_index;
        lib3dsc_status st = lib3dsc_start_inside(&parser, path_to, r.depth, r.offset);
        if (st == LIB3DSC_OK)
            st = file.parse(&parser, r.offset, uint64_t(r.offset) + r.length);
        builder.rethrow();
        if (stats) {
            stats->bytes_read = file.bytes_read();
            ++stats->chunks;
        }
        if (opt.on_progress)
            opt.on_progress(file.bytes_read(), total);
        if (st != LIB3DSC_OK) {
            if (file.failed())
                return detail::failed_read(LIB3DSC_E_IO, file.failure());
            ReadResult bad;
            bad.error = *lib3dsc_last_error(&parser);
            bad.message = detail::format_error(bad.error);
            return bad;
        }
    }
    ReadResult ok;
    ok.ok = true;
    ok.error.message = lib3dsc_strerror(LIB3DSC_OK);
    return ok;
}

}  // namespace lib3dsc
