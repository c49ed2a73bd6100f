// SPDX-License-Identifier: BSD-3-Clause
// _read_path / _read_bytes: a DrawnScene (drawn_scene.cpp, GIL released)
// as plain dicts and numpy arrays; python/lib3dsc/_scene.py makes them
// objects.  The Scene itself goes along as a _NativeScene (native_scene.hpp).
// Arrays take over the vectors or view the native Scene's: no element is
// copied here.
#include <utility>

#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "drawn_scene.hpp"
#include "native_scene.hpp"
#include "scene_items.hpp"

namespace nb = nanobind;

namespace lib3dsc_py {
namespace {

nb::list str_list(const std::vector<std::string> &v)
{
    nb::list out;
    for (const std::string &s : v)
        out.append(to_str(s));
    return out;
}

// A drawn mesh's arrays (keyframer) are read-only for good: those equal to the
// stored mesh's view it (native keeps it alive and a write without flatten
// writes it), the others native's block (faces and edge flags maybe another
// drawing's too), so no edit in place may reach them, nor be lost from a copy.
template <Access access>
void mesh_arrays(OutMesh &m, const lib3dsc::Mesh &stored, nb::handle native, nb::dict &d)
{
    if (m.stored_arrays) {
        const size_t nv = stored.points.size() / 3, nf = stored.faces.size();
        const size_t points_shape[2] = {nv, 3}, faces_shape[2] = {nf, 3};
        d["points"] = m.stored_points ? view_of(stored.points, 3, native)
                                      : numpy_over<Access::read_only>(m.drawn_points, points_shape, 2, native);
        d["faces"] = numpy_over<Access::read_only>(m.drawn_faces, faces_shape, 2, native);
        d["edge_flags"] = numpy_over<Access::read_only>(m.drawn_edge_flags, &nf, 1, native);
        d["uv"] = m.has_uv ? view_of(stored.uvs, 2, native) : nb::none();
        d["face_material"] = view_of(stored.face_material, 0, native);
        d["smoothing"] = view_of(stored.smoothing, 0, native);
    } else {   // as stored: the mesh's own arrays (faces and edge flags its own part of native's block)
        const size_t nf = m.face_count, faces_shape[2] = {nf, 3};
        d["points"] = array_of<access>(std::move(m.points), 3);
        d["faces"] = numpy_over<access>(m.drawn_faces, faces_shape, 2, native);
        d["edge_flags"] = numpy_over<access>(m.drawn_edge_flags, &nf, 1, native);
        d["uv"] = m.has_uv ? array_of<access>(std::move(m.uv), 2) : nb::none();
        d["face_material"] = array_of<access>(std::move(m.face_material), 0);
        d["smoothing"] = array_of<access>(std::move(m.smoothing), 0);
    }
    d["matrix"] = array_copy<access>(m.matrix, 4);
}

nb::dict mesh_dict(OutMesh &m, bool drawn, const lib3dsc::Mesh &stored, nb::handle native)
{
    nb::dict d;
    d["name"] = to_str(m.name);
    d["mesh_index"] = m.mesh_index;
    d["node"] = m.node;
    d["instance"] = to_str(m.instance);
    d["mirrored"] = m.mirrored;
    d["hidden"] = m.hidden;
    d["object_flags"] = object_flag_names(m.object);
    if (drawn)
        mesh_arrays<Access::read_only>(m, stored, native, d);
    else
        mesh_arrays<Access::writable>(m, stored, native, d);
    return d;
}

nb::dict map_dict(const lib3dsc::MapInfo &mi)
{
    nb::dict d;
    d["chunk_id"] = mi.chunk_id;
    d["kind"] = to_str(mi.kind);
    d["file_name"] = to_str(mi.file_name);
    d["amount"] = mi.amount;
    d["u_scale"] = mi.u_scale;
    d["v_scale"] = mi.v_scale;
    d["u_offset"] = mi.u_offset;
    d["v_offset"] = mi.v_offset;
    d["rotation"] = mi.rotation;
    d["tiling"] = mi.tiling;
    return d;
}

nb::tuple rgb(const lib3dsc::Rgb &c)
{
    return nb::make_tuple(c[0], c[1], c[2]);
}

nb::dict material_dict(const lib3dsc::Material &mat)
{
    nb::dict d;
    d["name"] = to_str(mat.name);
    d["defined"] = mat.defined;
    d["ambient"] = rgb(mat.ambient);
    d["diffuse"] = rgb(mat.diffuse);
    d["specular"] = rgb(mat.specular);
    d["shininess"] = mat.shininess;
    d["shininess_strength"] = mat.shininess_strength;
    d["transparency"] = mat.transparency;
    d["self_illum"] = mat.self_illum;
    d["shininess_3"] = mat.shininess_3;
    d["transparency_falloff"] = mat.transparency_falloff;
    d["reflection_blur"] = mat.reflection_blur;
    d["two_sided"] = mat.two_sided;
    d["shading"] = mat.shading;
    nb::list maps;
    for (const lib3dsc::MapInfo &mi : mat.maps)
        maps.append(map_dict(mi));
    d["maps"] = maps;
    return d;
}

nb::dict light_dict(const lib3dsc::Light &l)
{
    nb::dict d;
    d["name"] = to_str(l.name);
    d["position"] = rgb(l.position);
    d["color"] = rgb(l.color);
    d["multiplier"] = l.multiplier;
    d["off"] = l.off;
    d["spot"] = l.spot;
    d["target"] = rgb(l.target);
    d["hotspot"] = l.hotspot;
    d["falloff"] = l.falloff;
    d["attenuate"] = l.attenuate;
    d["inner_range"] = l.inner_range;
    d["outer_range"] = l.outer_range;
    d["hidden"] = l.hidden;
    d["object_flags"] = object_flag_names(l.object);
    return d;
}

nb::dict camera_dict(const lib3dsc::Camera &c)
{
    nb::dict d;
    d["name"] = to_str(c.name);
    d["position"] = rgb(c.position);
    d["target"] = rgb(c.target);
    d["roll"] = c.roll;
    d["lens"] = c.lens;
    d["near_range"] = c.near_range;
    d["far_range"] = c.far_range;
    d["hidden"] = c.hidden;
    d["object_flags"] = object_flag_names(c.object);
    return d;
}

nb::dict track_dict(const lib3dsc::Track &t)
{
    std::vector<uint32_t> frames;
    std::vector<float> values, tcb, ease;
    std::vector<uint16_t> spline_flags;
    nb::list morph;
    const bool morph_track = t.chunk_id == LIB3DSC_CHUNK_MORPH_TRACK_TAG;
    for (const lib3dsc::Key &k : t.keys) {
        frames.push_back(k.frame);
        values.insert(values.end(), k.value.begin(), k.value.end());
        spline_flags.push_back(k.spline_flags);
        tcb.insert(tcb.end(), {k.tension, k.continuity, k.bias});
        ease.insert(ease.end(), {k.ease_to, k.ease_from});
        if (morph_track || !k.morph_name.empty())
            morph.append(to_str(k.morph_name));
    }
    nb::dict d;
    d["chunk_id"] = t.chunk_id;
    d["flags"] = t.flags;
    d["frames"] = array_of(std::move(frames), 0);
    d["values"] = array_of(std::move(values), 4);
    d["morph_names"] = morph;
    d["spline_flags"] = array_of(std::move(spline_flags), 0);
    d["tcb"] = array_of(std::move(tcb), 3);
    d["ease"] = array_of(std::move(ease), 2);
    return d;
}

nb::dict node_dict(const lib3dsc::KeyframerNode &n)
{
    nb::dict d;
    d["chunk_id"] = n.chunk_id;
    d["id"] = n.id;
    d["parent"] = n.parent == 0xFFFF ? -1 : int(n.parent);
    d["name"] = to_str(n.name);
    d["instance"] = to_str(n.instance);
    d["flags1"] = n.flags1;
    d["flags2"] = n.flags2;
    d["pivot"] = rgb(n.pivot);
    d["bbox"] = n.has_bbox ? nb::object(nb::make_tuple(n.bbox[0], n.bbox[1], n.bbox[2], n.bbox[3],
                                                       n.bbox[4], n.bbox[5]))
                           : nb::none();
    nb::list tracks;
    for (const lib3dsc::Track &t : n.tracks)
        tracks.append(track_dict(t));
    d["tracks"] = tracks;
    return d;
}

nb::dict scene_dict(DrawnScene &ds, bool drawn)
{
    // first: the drawn meshes' arrays view its meshes (moving the Scene keeps their buffers)
    auto *owned = new NativeScene{std::move(ds.scene), std::move(ds.vertex_counts), std::move(ds.block)};
    nb::object native = nb::cast(owned, nb::rv_policy::take_ownership);
    const lib3dsc::Scene &s = owned->scene;
    nb::dict d;
    d["ok"] = ds.result.ok;
    d["error"] = ds.result.ok ? nb::object(nb::none()) : nb::object(error_dict(ds.result.error, ds.result.message));
    d["version"] = s.version;
    d["mesh_version"] = s.mesh_version;
    d["master_scale"] = s.master_scale;
    nb::list meshes, materials, lights, cameras, nodes;
    for (OutMesh &m : ds.meshes)
        meshes.append(mesh_dict(m, drawn, s.meshes[m.mesh_index], native));
    ds.meshes.clear();
    for (const lib3dsc::Material &mat : s.materials)
        materials.append(material_dict(mat));
    for (const lib3dsc::Light &l : s.lights)
        lights.append(light_dict(l));
    for (const lib3dsc::Camera &c : s.cameras)
        cameras.append(camera_dict(c));
    for (const lib3dsc::KeyframerNode &n : s.keyframer.nodes)
        nodes.append(node_dict(n));
    d["meshes"] = meshes;
    d["materials"] = materials;
    d["lights"] = lights;
    d["cameras"] = cameras;
    d["nodes"] = nodes;
    d["frames"] = s.has_frames ? nb::object(nb::make_tuple(s.frame_start, s.frame_end)) : nb::none();
    d["current_frame"] = s.keyframer.has_current_frame ? nb::object(nb::float_(s.keyframer.current_frame()))
                                                       : nb::none();
    d["frame"] = ds.frame;
    d["warnings"] = str_list(s.warnings);
    d["warning_count"] = s.warning_count;
    d["placement_warnings"] = str_list(ds.placement_warnings);
    d["native"] = native;
    return d;
}

ReadRequest request(bool strict, const std::string &placement, std::optional<double> frame)
{
    ReadRequest req;
    req.strict = strict;
    if (placement == "keyframer")
        req.keyframer = true;
    else if (placement == "as_stored")
        req.keyframer = false;
    else
        throw nb::value_error("placement must be \"keyframer\" or \"as_stored\"");
    if (frame && !req.keyframer)
        throw nb::value_error("frame applies to placement=\"keyframer\" only");
    req.frame = frame;
    return req;
}

}  // namespace

void add_read(nb::module_ &m)
{
    m.def(
        "_read_path",
        [](const std::string &path, bool strict, const std::string &placement, std::optional<double> frame) {
            const ReadRequest req = request(strict, placement, frame);
            DrawnScene ds;
            {
                nb::gil_scoped_release unlocked;
                read_path(path, req, ds);
            }
            return scene_dict(ds, req.keyframer);
        },
        nb::arg("path"), nb::arg("strict"), nb::arg("placement"), nb::arg("frame").none());
    m.def(
        "_read_bytes",
        [](nb::bytes data, bool strict, const std::string &placement, std::optional<double> frame) {
            const ReadRequest req = request(strict, placement, frame);
            DrawnScene ds;
            {
                // data is immutable and referenced by the caller for the whole call
                nb::gil_scoped_release unlocked;
                read_buffer(data.c_str(), data.size(), req, ds);
            }
            return scene_dict(ds, req.keyframer);
        },
        nb::arg("data"), nb::arg("strict"), nb::arg("placement"), nb::arg("frame").none());
}

}  // namespace lib3dsc_py
