// SPDX-License-Identifier: BSD-3-Clause
// The .3ds reader: Reader3DS's entry points, a file mapped or a stream
// read by the scene layer, each mesh into the importer (mesh_sink.hpp).
#include "format.hpp"
#include "lib3dsc/index.hpp"
#include "lib3dsc/openmesh.hpp"
#include "lib3dsc/placement.hpp"
#include "lib3dsc/scene.hpp"
#include "mapped_file.hpp"
#include "mesh_sink.hpp"
#include "read_ahead.hpp"

#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <exception>
#include <fstream>
#include <istream>
#include <string>
#include <utility>

namespace lib3dsc::openmesh {

namespace {

const char log_prefix[] = "[3DSReader] : ";
constexpr size_t max_logged_warnings = 10;

void log_warnings(const Scene& scene)
{
    const size_t shown = std::min(scene.warnings.size(), max_logged_warnings);
    for (size_t i = 0; i < shown; ++i)
        omlog() << log_prefix << "warning: " << scene.warnings[i] << "\n";
    if (scene.warning_count > shown)
        omlog() << log_prefix << (scene.warning_count - shown) << " more warnings\n";
}

void log_faces(const MeshSink& sink)
{
    if (sink.degenerate)
        omlog() << log_prefix << sink.degenerate
                << " degenerate faces (a vertex repeated) were not added\n";
    if (sink.non_manifold)
        omlog() << log_prefix << sink.non_manifold
                << " non-manifold faces were added on copies of their vertices\n";
}

// The whole file's vertices and faces from its chunk headers (the index
// pass seeks over the arrays), for one reserve; false if it cannot tell.
bool file_totals(const std::string& filename, size_t& vertices, size_t& faces)
{
    FileIndex index;
    try {
        if (!index_path(filename, index))
            return false;  // the read reports it
    } catch (const std::exception&) {
        return false;  // the read reports it
    }
    vertices = faces = 0;
    for (const IndexedObject& o : index.objects) {
        vertices += o.vertices;
        faces += o.faces;
    }
    return true;
}

ReadFn from_stream(std::istream& in)
{
    return [&in](Scene& scene, const ReadOptions& ro) { return read_stream(in, scene, ro); };
}

// The shared body of both read() overloads: read runs the scene layer's
// read; name prefixes the messages; totals (vertices, faces), when known,
// are reserved up front.
bool read_from(const ReadFn& read, const std::string& name, BaseImporter& importer,
               Options& opt, const PlaceSettings& place,
               const std::pair<size_t, size_t>* totals = nullptr)
{
    const Options wanted = opt;
    opt.clear();

    Scene scene;
    MeshSink sink(importer, wanted, scene);
    ReadOptions ro;
    ReadResult result;
    // Placement needs the keyframer, at the file's end: keep the meshes.
    if (!place.by_keyframer) {
        if (totals)
            sink.reserve_total(totals->first, totals->second);
        result = read_ahead(read, scene, ro, sink);
    } else {
        ro.on_progress = [&sink](uint64_t done, uint64_t total) { sink.progress(done, total); };
        result = read(scene, ro);
    }
    if (!result) {
        omerr() << log_prefix << name << result.message << "\n";
        return false;
    }
    if (place.by_keyframer) {
        PlaceOptions po;
        po.frame = place.frame;
        po.ease = place.ease;
        const Placement at = Placer(scene).place(po);
        const MaterialColours colours = sink.wants_colours() ? material_colours(scene) : MaterialColours();
        for (const DrawnInstance& d : at.drawn)
            if (!d.hidden)
                sink.add(scene.meshes[d.mesh], colours, &d.transform, d.mirrors);
        for (const std::string& w : at.warnings)
            omlog() << log_prefix << "warning: " << w << "\n";
    }
    sink.finish();
    log_warnings(scene);
    log_faces(sink);
    opt = sink.read_options();
    return true;
}

}  // namespace

// The format's facts are format.hpp's, shared with the writer.
std::string Reader3DS::get_description() const { return format_description; }
std::string Reader3DS::get_extensions() const { return format_extension; }
std::string Reader3DS::get_magic() const { return "MM"; }  // 0x4D4D, the main chunk's id
bool Reader3DS::can_u_read(const std::string& filename) const { return has_3ds_extension(filename); }

bool Reader3DS::read(const std::string& filename, BaseImporter& importer, Options& opt)
{
    const std::string name = filename + ": ";
    MappedFile map(filename);
    if (map.data()) {
        // The index pass's totals reserve the mesh once (a placed read adds
        // the drawn meshes, not the file's).  Progress comes per MiB from a
        // buffer, too coarse for the stream's guess from bytes read.
        std::pair<size_t, size_t> totals;
        const bool counted =
            !placement_.by_keyframer && file_totals(filename, totals.first, totals.second);
        const ReadFn read = [&map](Scene& scene, const ReadOptions& ro) {
            ReadOptions releasing = ro;
            releasing.on_progress = [&map, &ro](uint64_t done, uint64_t total) {
                ro.on_progress(done, total);
                map.release_before(done);
            };
            return read_buffer(map.data(), map.size(), scene, releasing);
        };
        return read_from(read, name, importer, opt, placement_, counted ? &totals : nullptr);
    }
    // Not mappable (empty, not a regular file): read it as a stream, once.
    std::ifstream in(filename, std::ios::in | std::ios::binary);
    if (!in) {
        omerr() << log_prefix << "cannot open " << filename << "\n";
        opt.clear();
        return false;
    }
    return read_from(from_stream(in), name, importer, opt, placement_);
}

bool Reader3DS::read(std::istream& in, BaseImporter& importer, Options& opt)
{
    return read_from(from_stream(in), std::string(), importer, opt, placement_);
}

}  // namespace lib3dsc::openmesh
