// SPDX-License-Identifier: BSD-3-Clause
// _info (the record `3dsc info --json` prints: the core's lib3dsc_info) and
// _ChunkWalker (the core's parser fed piece by piece; each chunk with its
// decoded fields, for lib3dsc.iter_chunks).
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <nanobind/stl/string.h>

#include "bindings.hpp"
#include "lib3dsc/lib3dsc.h"
#include "lib3dsc/lib3dsc_stdio.h"

namespace nb = nanobind;

namespace lib3dsc_py {
namespace {

std::string format_error(const lib3dsc_error &e)
{
    char line[512];
    lib3dsc_format_error(&e, line, sizeof line);
    return line;
}

// The info record's memory (lib3dsc_grow_fn).
void *grow_memory(void *, void *p, size_t size)
{
    if (size == 0) {
        std::free(p);
        return nullptr;
    }
    return std::realloc(p, size);
}

lib3dsc_action info_event(void *user, const lib3dsc_event *ev)
{
    return lib3dsc_info_event(static_cast<lib3dsc_info *>(user), ev);
}

nb::object root_name(uint16_t id)
{
    const char *name = lib3dsc_root_name(id);
    return name ? nb::object(nb::str(name)) : nb::none();
}

nb::dict info(const std::string &path, bool strict)
{
    // the record and the parser are large: on the heap, not the thread's stack
    struct Info {
        lib3dsc_info record;
        lib3dsc_parser parser;
        ~Info() { lib3dsc_info_free(&record); }
    };
    auto state = std::make_unique<Info>();
    lib3dsc_info &in = state->record;
    lib3dsc_parser &p = state->parser;
    lib3dsc_info_init(&in, grow_memory, nullptr);
    lib3dsc_options opt{};
    opt.flags = strict ? LIB3DSC_STRICT : 0u;
    lib3dsc_init(&p, &opt, info_event, &in);
    lib3dsc_status status;
    {
        nb::gil_scoped_release unlocked;
        status = lib3dsc_parse_path(&p, path.c_str());
        lib3dsc_info_end(&in);
    }
    const lib3dsc_summary &s = in.summary;
    nb::dict d;
    d["file"] = path;
    d["ok"] = status >= 0;
    d["root"] = root_name(s.root);
    d["version"] = s.has_version ? nb::object(nb::int_(s.version)) : nb::none();
    d["mesh_version"] = s.has_mesh_version ? nb::object(nb::int_(s.mesh_version)) : nb::none();
    d["objects"] = s.objects;
    d["meshes"] = s.meshes;
    d["vertices"] = s.vertices;
    d["faces"] = s.faces;
    d["texcoords"] = s.texcoords;
    d["materials"] = s.materials;
    d["maps"] = s.maps;
    d["cameras"] = s.cameras;
    d["lights"] = s.lights;
    d["spotlights"] = s.spotlights;
    d["kf_nodes"] = s.kf_nodes;
    d["kf_keys"] = s.kf_keys;
    d["frames"] = s.has_frames ? nb::object(nb::make_tuple(s.frames[0], s.frames[1])) : nb::none();
    d["bbox"] = s.has_bbox ? nb::object(nb::make_tuple(s.bbox[0], s.bbox[1], s.bbox[2], s.bbox[3], s.bbox[4],
                                                       s.bbox[5]))
                           : nb::none();
    if (!in.drawn_known) {
        d["drawn_nodes"] = d["drawn_vertices"] = d["drawn_faces"] = nb::none();
    } else {
        d["drawn_nodes"] = in.drawn_nodes;
        d["drawn_vertices"] = in.drawn_vertices;
        d["drawn_faces"] = in.drawn_faces;
    }
    if (in.has_current_frame) {
        d["current_frame"] = in.current_frame;
        d["current_frame_raw"] = in.current_frame_raw;
        d["current_frame_in_ticks"] = bool(in.current_frame_in_ticks);
    } else {
        d["current_frame"] = d["current_frame_raw"] = nb::none();
        d["current_frame_in_ticks"] = false;
    }
    d["chunks"] = s.chunks;
    d["unknown_chunks"] = s.unknown_chunks;
    d["warning_count"] = s.warnings;
    nb::list warnings;
    for (size_t i = 0; i < in.warnings_kept; i++)
        warnings.append(to_str(lib3dsc_info_warning(&in, i)));
    d["warnings"] = warnings;
    if (status < 0) {
        const lib3dsc_error *e = lib3dsc_last_error(&p);
        d["error"] = to_str(format_error(*e));
        d["error_detail"] = error_dict(*e);
    }
    return d;
}

// ---- the chunk walker ----

template <size_t N>
nb::tuple floats(const float (&a)[N])
{
    nb::list l;
    for (float f : a)
        l.append(f);
    return nb::tuple(l);
}

// The fields of a VALUE event by its chunk's layout (chunks.h).
nb::object decode(uint8_t layout, const lib3dsc_value &v)
{
    switch (layout) {
    case LIB3DSC_LAYOUT_U8: return nb::int_(v.u8);
    case LIB3DSC_LAYOUT_U16: return nb::int_(v.u16);
    case LIB3DSC_LAYOUT_U32: return nb::int_(v.u32);
    case LIB3DSC_LAYOUT_FLOAT: return nb::float_(v.f32);
    case LIB3DSC_LAYOUT_DOUBLE: return nb::float_(v.f64);
    case LIB3DSC_LAYOUT_STRZ:
    case LIB3DSC_LAYOUT_NAMED: return to_str(v.str);
    case LIB3DSC_LAYOUT_COLOR_F:
    case LIB3DSC_LAYOUT_VECTOR: return floats(v.vec);
    case LIB3DSC_LAYOUT_COLOR_24: return nb::make_tuple(v.color_24[0], v.color_24[1], v.color_24[2]);
    case LIB3DSC_LAYOUT_RANGE: return floats(v.range);
    case LIB3DSC_LAYOUT_BOX: return floats(v.box);
    case LIB3DSC_LAYOUT_MATRIX: return floats(v.matrix);
    case LIB3DSC_LAYOUT_GRADIENT: return nb::float_(v.gradient);
    case LIB3DSC_LAYOUT_FOG:
        return nb::make_tuple(v.fog.near_plane, v.fog.near_density, v.fog.far_plane, v.fog.far_density);
    case LIB3DSC_LAYOUT_DCUE:
        return nb::make_tuple(v.dcue.near_plane, v.dcue.near_dim, v.dcue.far_plane, v.dcue.far_dim);
    case LIB3DSC_LAYOUT_LAYER_FOG:
        return nb::make_tuple(v.layer_fog.near_y, v.layer_fog.far_y, v.layer_fog.density, v.layer_fog.flags);
    case LIB3DSC_LAYOUT_LIGHT: return floats(v.light.pos);
    case LIB3DSC_LAYOUT_SPOTLIGHT: {
        nb::dict d;
        d["target"] = floats(v.spot.target);
        d["hotspot"] = v.spot.hotspot;
        d["falloff"] = v.spot.falloff;
        return d;
    }
    case LIB3DSC_LAYOUT_CAMERA: {
        nb::dict d;
        d["position"] = floats(v.camera.pos);
        d["target"] = floats(v.camera.target);
        d["roll"] = v.camera.roll;
        d["lens"] = v.camera.lens;
        return d;
    }
    case LIB3DSC_LAYOUT_LOCAL_SHADOW: return nb::make_tuple(v.shadow.bias, v.shadow.filter, v.shadow.size);
    case LIB3DSC_LAYOUT_VIEW_LAYOUT: {
        nb::list l;
        for (uint16_t w : v.view_layout)
            l.append(w);
        return nb::tuple(l);
    }
    case LIB3DSC_LAYOUT_VIEW_SIZE:
        return nb::make_tuple(v.view_size.x, v.view_size.y, v.view_size.w, v.view_size.h);
    case LIB3DSC_LAYOUT_VIEW_DATA: {
        const auto &vd = v.view_data;
        nb::dict d;
        d["flags"] = vd.flags;
        d["axis_lock"] = vd.axis_lock;
        d["rect"] = nb::make_tuple(vd.x, vd.y, vd.w, vd.h);
        d["type"] = vd.type;
        d["zoom"] = vd.zoom;
        d["center"] = floats(vd.center);
        d["horiz_angle"] = vd.horiz_angle;
        d["vert_angle"] = vd.vert_angle;
        d["camera"] = to_str(vd.camera);
        return d;
    }
    case LIB3DSC_LAYOUT_VIEW_STD: return nb::make_tuple(floats(v.view_std.target), v.view_std.width);
    case LIB3DSC_LAYOUT_VIEW_USER: {
        const auto &vu = v.view_user;
        return nb::make_tuple(floats(vu.target), vu.width, vu.horiz_angle, vu.vert_angle, vu.roll_angle);
    }
    case LIB3DSC_LAYOUT_TEXINFO: {
        const auto &t = v.texinfo;
        nb::dict d;
        d["map_type"] = t.map_type;
        d["tile"] = floats(t.tile);
        d["pos"] = floats(t.pos);
        d["scale"] = t.scale;
        d["matrix"] = floats(t.matrix);
        d["planar_size"] = floats(t.planar_size);
        d["cylinder_height"] = t.cylinder_height;
        return d;
    }
    case LIB3DSC_LAYOUT_BOXMAP: {
        nb::list l;
        for (const char *s : v.boxmap)
            l.append(to_str(s));
        return nb::tuple(l);
    }
    case LIB3DSC_LAYOUT_ACUBIC:
        return nb::make_tuple(v.acubic.shade, v.acubic.antialias, v.acubic.flags, v.acubic.size,
                              v.acubic.frame_step);
    case LIB3DSC_LAYOUT_KFHDR:
        return nb::make_tuple(v.kfhdr.revision, to_str(v.kfhdr.name), v.kfhdr.anim_length);
    case LIB3DSC_LAYOUT_KFSEG: return nb::make_tuple(v.kfseg.start, v.kfseg.end);
    case LIB3DSC_LAYOUT_NODE_HDR:
        return nb::make_tuple(to_str(v.node_hdr.name), v.node_hdr.flags1, v.node_hdr.flags2, v.node_hdr.parent);
    case LIB3DSC_LAYOUT_MAT_GROUP: return nb::make_tuple(to_str(v.mat_group.name), v.mat_group.count);
    case LIB3DSC_LAYOUT_TRACK: return nb::make_tuple(v.track.flags, v.track.count);
    case LIB3DSC_LAYOUT_POINT_ARRAY:
    case LIB3DSC_LAYOUT_POINT_FLAGS:
    case LIB3DSC_LAYOUT_FACE_ARRAY:
    case LIB3DSC_LAYOUT_TEX_VERTS:
    case LIB3DSC_LAYOUT_SMOOTH_GROUP: return nb::int_(v.count);   // elements that follow
    default: return nb::none();
    }
}

// Feeds the parser and collects one record per chunk begun, in file order.
class ChunkWalker {
public:
    explicit ChunkWalker(bool strict)
    {
        lib3dsc_options opt{};
        opt.flags = strict ? LIB3DSC_STRICT : 0u;
        lib3dsc_init(&parser_, &opt, &ChunkWalker::on_event, this);
        pending_.reset();
    }

    // Records completed by these bytes; raises nothing: status < 0 is reported by error().
    nb::list feed(nb::bytes data)
    {
        if (status_ >= 0)
            status_ = lib3dsc_feed(&parser_, data.c_str(), data.size(), nullptr);
        return take();
    }

    nb::list finish()
    {
        if (status_ >= 0)
            status_ = lib3dsc_finish(&parser_);
        flush();
        return take();
    }

    nb::object error() const
    {
        if (status_ >= 0)
            return nb::none();
        return error_dict(*lib3dsc_last_error(&parser_));
    }

private:
    static lib3dsc_action on_event(void *user, const lib3dsc_event *ev)
    {
        auto *w = static_cast<ChunkWalker *>(user);
        if (ev->type == LIB3DSC_EV_BEGIN) {
            w->flush();
            const lib3dsc_chunk &c = *ev->chunk;
            nb::dict d;
            d["id"] = c.id;
            d["name"] = lib3dsc_chunk_name(c.id);
            d["offset"] = c.offset;
            d["length"] = c.length;
            d["depth"] = c.depth;
            d["parent_id"] = c.parent_id;
            d["known"] = c.info != nullptr;
            d["value"] = nb::none();
            w->pending_ = d;
            w->layout_ = c.info ? c.info->layout : uint8_t(LIB3DSC_LAYOUT_OPAQUE);
        } else if (ev->type == LIB3DSC_EV_VALUE && w->pending_.is_valid()) {
            w->pending_["value"] = decode(w->layout_, ev->u.value);
        } else if (ev->type == LIB3DSC_EV_WARNING) {
            w->warnings_.append(to_str(format_error(ev->u.warning)));
        } else {
            w->flush();
        }
        return LIB3DSC_CONTINUE;
    }

    void flush()
    {
        if (pending_.is_valid()) {
            done_.append(pending_);
            pending_.reset();
        }
    }

    nb::list take()
    {
        nb::list out = done_;
        done_ = nb::list();
        return out;
    }

public:
    nb::list warnings_;   // lenient mode's warnings so far, taken by Python

private:
    lib3dsc_parser parser_;
    lib3dsc_status status_ = LIB3DSC_NEED_MORE;
    nb::list done_;
    nb::object pending_;   // the chunk begun last, until its fields came
    uint8_t layout_ = 0;
};

}  // namespace

void add_inspect(nb::module_ &m)
{
    m.def("_info", &info, nb::arg("path"), nb::arg("strict") = false);
    nb::class_<ChunkWalker>(m, "_ChunkWalker")
        .def(nb::init<bool>(), nb::arg("strict"))
        .def("feed", &ChunkWalker::feed)
        .def("finish", &ChunkWalker::finish)
        .def("error", &ChunkWalker::error)
        .def("take_warnings", [](ChunkWalker &w) {
            nb::list out = w.warnings_;
            w.warnings_ = nb::list();
            return out;
        });
}

}  // namespace lib3dsc_py
