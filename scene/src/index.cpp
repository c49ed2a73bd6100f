// SPDX-License-Identifier: BSD-3-Clause
// The index pass: chunk headers, object names and counts, the keyframer
// section whole; every other payload seeked over.
#include "lib3dsc/index.hpp"

#include "builder.hpp"
#include "seekable_file.hpp"

#include <algorithm>
#include <map>

namespace lib3dsc {

namespace {

// The pass's callback: what to keep of each event, and SKIP for every
// payload the index does without.
class IndexPass {
public:
    IndexPass(FileIndex &index, const ReadOptions &kf_opt) : index_(index), kf_builder_(kf_scene_, kf_opt) {}

    static lib3dsc_action on_event(void *user, const lib3dsc_event *ev)
    {
        return static_cast<IndexPass *>(user)->handle(*ev);
    }
    void rethrow() const { kf_builder_.rethrow(); }
    // The keyframer into the index; the nodes that draw each object.
    void finish();

private:
    lib3dsc_action handle(const lib3dsc_event &ev);
    lib3dsc_action begin(const lib3dsc_chunk &c);

    FileIndex &index_;
    Scene kf_scene_;
    detail::SceneBuilder kf_builder_;
    bool in_kf_ = false;
    int32_t meshes_ = 0;
};

lib3dsc_action IndexPass::handle(const lib3dsc_event &ev)
{
    if (ev.type == LIB3DSC_EV_WARNING)
        ++index_.warning_count;
    if (ev.type == LIB3DSC_EV_BEGIN && ev.chunk->depth == 1 && ev.chunk->id == LIB3DSC_CHUNK_KFDATA) {
        const lib3dsc_chunk &c = *ev.chunk;
        index_.shared.push_back(SharedChunk{c.id, c.offset, c.length, c.depth});  // every share reads it too
        in_kf_ = true;
    }
    if (in_kf_) {
        const lib3dsc_action a = detail::SceneBuilder::on_event(&kf_builder_, &ev);
        if (ev.type == LIB3DSC_EV_END && ev.chunk->depth == 1)
            in_kf_ = false;
        return a;
    }
    const lib3dsc_chunk *c = ev.chunk;
    switch (ev.type) {
    case LIB3DSC_EV_BEGIN: return begin(*c);
    case LIB3DSC_EV_VALUE:
        if (c->id == LIB3DSC_CHUNK_NAMED_OBJECT && c->depth == 2) {
            index_.objects.back().name = ev.u.value.str;
        } else if (c->id == LIB3DSC_CHUNK_POINT_ARRAY || c->id == LIB3DSC_CHUNK_FACE_ARRAY) {
            IndexedObject &o = index_.objects.back();
            (c->id == LIB3DSC_CHUNK_POINT_ARRAY ? o.vertices : o.faces) = ev.u.value.count;
            return LIB3DSC_SKIP;  // the count is all the index needs
        } else if (c->id == LIB3DSC_CHUNK_MESH_MATRIX) {
            std::copy(ev.u.value.matrix, ev.u.value.matrix + 12, index_.objects.back().matrix.begin());
        }
        return LIB3DSC_CONTINUE;
    default: return LIB3DSC_CONTINUE;
    }
}

lib3dsc_action IndexPass::begin(const lib3dsc_chunk &c)
{
    switch (c.depth) {
    case 0:
        index_.root = lib3dsc_span{c.id, c.offset, c.length};
        return LIB3DSC_CONTINUE;
    case 1:
        if (c.id == LIB3DSC_CHUNK_MDATA && c.info && index_.mdata.id == 0) {
            index_.mdata = lib3dsc_span{c.id, c.offset, c.length};
            return LIB3DSC_CONTINUE;
        }
        break;
    case 2:
        if (c.parent_id != LIB3DSC_CHUNK_MDATA || c.offset < index_.mdata.offset ||
            c.offset >= index_.mdata.offset + index_.mdata.length)
            return LIB3DSC_SKIP;  // inside a second MDATA: read_objects reads its parent whole
        if (c.id == LIB3DSC_CHUNK_NAMED_OBJECT && c.info) {
            IndexedObject o;
            o.offset = c.offset;
            o.length = c.length;
            index_.objects.push_back(std::move(o));
            return LIB3DSC_CONTINUE;
        }
        break;
    default: {
        if (c.depth == 3 && c.parent_id == LIB3DSC_CHUNK_NAMED_OBJECT && c.info) {
            IndexedObject &o = index_.objects.back();
            if (o.kind == ObjectKind::other) {
                if (c.id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
                    o.kind = ObjectKind::mesh;
                    o.mesh_index = meshes_;
                } else if (c.id == LIB3DSC_CHUNK_N_DIRECT_LIGHT) {
                    o.kind = ObjectKind::light;
                } else if (c.id == LIB3DSC_CHUNK_N_CAMERA) {
                    o.kind = ObjectKind::camera;
                }
            }
            if (c.id == LIB3DSC_CHUNK_N_TRI_OBJECT) {
                ++meshes_;  // as the scene builder numbers meshes
                return LIB3DSC_CONTINUE;
            }
            return LIB3DSC_SKIP;
        }
        const bool counted = c.depth == 4 && c.parent_id == LIB3DSC_CHUNK_N_TRI_OBJECT && c.info &&
                             (c.id == LIB3DSC_CHUNK_POINT_ARRAY || c.id == LIB3DSC_CHUNK_FACE_ARRAY ||
                              c.id == LIB3DSC_CHUNK_MESH_MATRIX);
        return counted ? LIB3DSC_CONTINUE : LIB3DSC_SKIP;
    }
    }
    // a chunk that is not an object, at depth 1 or 2: read_objects reads it for every share
    index_.shared.push_back(SharedChunk{c.id, c.offset, c.length, c.depth});
    return LIB3DSC_SKIP;
}

void IndexPass::finish()
{
    index_.nodes = std::move(kf_scene_.nodes);
    index_.keyframer = std::move(kf_scene_.keyframer);
    std::multimap<std::string, uint32_t> by_name;
    for (uint32_t i = 0; i < index_.objects.size(); ++i)
        by_name.emplace(index_.objects[i].name, i);
    for (uint32_t n = 0; n < index_.nodes.size(); ++n) {
        if (index_.nodes[n].chunk_id != LIB3DSC_CHUNK_OBJECT_NODE_TAG)
            continue;
        auto range = by_name.equal_range(index_.nodes[n].name);
        for (auto it = range.first; it != range.second; ++it)
            index_.objects[it->second].nodes.push_back(n);
    }
}

}  // namespace

ReadResult index_path(const std::string &path, FileIndex &index, const ReadOptions &opt)
{
    index = FileIndex();
    ReadResult r;
    detail::SeekableFile file;
    std::string error;
    if (!file.open(path, error))
        return detail::failed_read(LIB3DSC_E_IO, error);
    ReadOptions kf_opt;
    kf_opt.strict = opt.strict;
    IndexPass pass(index, kf_opt);
    std::unique_ptr<uint64_t[]> batch(new uint64_t[detail::kBatchBytes / sizeof(uint64_t)]);
    const lib3dsc_options o = detail::parser_options(opt.strict, batch.get());
    lib3dsc_parser parser;
    lib3dsc_init(&parser, &o, &IndexPass::on_event, &pass);
    const lib3dsc_status st = file.parse(&parser, 0, file.size());
    pass.rethrow();
    pass.finish();
    index.file_size = file.size();
    index.bytes_read = file.bytes_read();
    r.error = *lib3dsc_last_error(&parser);
    r.ok = st == LIB3DSC_OK;
    if (!r.ok)
        r.message = file.failed() ? file.failure() : detail::format_error(r.error);
    return r;
}

}  // namespace lib3dsc
