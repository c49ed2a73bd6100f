// SPDX-License-Identifier: BSD-3-Clause
// _Keyframer: the scene layer's keyframer evaluation (KeyframerTree), mesh
// placement (Placer) and camera/light posing over a Scene already read, so
// Python samples any frame without reading the file again.  Built from the
// plain lists python/lib3dsc/keyframer.py makes of a Scene's nodes, tracks,
// meshes, cameras and lights; every rule stays in the scene layer.  Also
// _rotation_keys (python/lib3dsc/keyframer.py), _smooth_normals and
// _map_uv_transform (python/lib3dsc/shading.py).
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "lib3dsc/placement.hpp"
#include "lib3dsc/posing.hpp"
#include "lib3dsc/scene.hpp"
#include "scene_items.hpp"

namespace nb = nanobind;

namespace lib3dsc_py {
namespace {

void append(std::vector<double> &out, const lib3dsc::Mat4 &m)
{
    out.insert(out.end(), m.begin(), m.end());
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

class Keyframer {
public:
    Keyframer(nb::list nodes, std::optional<std::pair<uint32_t, uint32_t>> segment, nb::list meshes,
              nb::list cameras, nb::list lights)
    {
        lib3dsc::Keyframer &kf = scene_.keyframer;
        for (nb::handle n : nodes)
            kf.nodes.push_back(node_of(n, {}));
        kf.has_segment = segment.has_value();
        if (segment) {
            kf.segment_start = segment->first;
            kf.segment_end = segment->second;
        }
        std::vector<lib3dsc::MeshRef> refs;
        for (nb::handle m : meshes) {
            lib3dsc::MeshRef r;
            r.name = get<std::string>(m, "name");
            r.vertex_count = get<size_t>(m, "vertex_count");
            r.matrix = floats<12>(m, "matrix");
            refs.push_back(std::move(r));
        }
        meshes_ = refs;
        for (nb::handle c : cameras)
            scene_.cameras.push_back(camera_of(c, {}));
        for (nb::handle l : lights)
            scene_.lights.push_back(light_of(l, {}));
        tree_.emplace(kf);
        placer_.emplace(kf, std::move(refs));
        views_ = lib3dsc::camera_light_nodes(scene_);
    }

    size_t size() const { return tree_->size(); }

    nb::dict tree() const
    {
        std::vector<int32_t> parents, ids;
        for (size_t i = 0; i < size(); ++i) {
            parents.push_back(tree_->parent(i));
            ids.push_back(int32_t(tree_->node_id(i)));
        }
        nb::dict d;
        std::vector<uint8_t> objects, dummies;
        for (const lib3dsc::KeyframerNode &n : scene_.keyframer.nodes) {
            objects.push_back(n.chunk_id == LIB3DSC_CHUNK_OBJECT_NODE_TAG);
            dummies.push_back(n.is_dummy());
        }
        d["object_nodes"] = array_of(std::move(objects), 0);
        d["dummies"] = array_of(std::move(dummies), 0);
        d["parents"] = array_of(std::move(parents), 0);
        d["ids"] = array_of(std::move(ids), 0);
        nb::list w;
        for (const std::string &s : placer_->warnings())
            w.append(to_str(s));
        d["warnings"] = w;
        const lib3dsc::FrameRange r = placer_->frames();
        d["frames"] = nb::make_tuple(r.start, r.end);
        d["animated"] = placer_->is_animated();
        std::vector<int32_t> cam, cam_t, light, light_t;
        for (int32_t v : views_.camera) cam.push_back(v);
        for (int32_t v : views_.camera_target) cam_t.push_back(v);
        for (int32_t v : views_.light) light.push_back(v);
        for (int32_t v : views_.light_target) light_t.push_back(v);
        d["camera_nodes"] = array_of(std::move(cam), 0);
        d["camera_target_nodes"] = array_of(std::move(cam_t), 0);
        d["light_nodes"] = array_of(std::move(light), 0);
        d["light_target_nodes"] = array_of(std::move(light_t), 0);
        return d;
    }

    // The mesh's vertices as stored -> its object space, the same for every
    // node drawing it: placement's transform is object matrix * this.
    nb::object mesh_local(size_t mesh) const
    {
        if (mesh >= meshes_.size())
            throw nb::index_error("no such mesh");
        return array_copy(lib3dsc::mesh_vertex_transform(lib3dsc::mat4_identity(), {{0, 0, 0}}, meshes_[mesh].matrix), 4);
    }

    // Every node at each frame: world matrices, the pose's values and the
    // node's object matrix (world * T(-pivot): where its mesh's object space goes).
    nb::dict nodes(const std::vector<double> &frames, bool ease) const
    {
        const size_t n = size(), f = frames.size();
        std::vector<double> world, object, pos, rot, scale, fov, roll, hotspot, falloff, color;
        std::vector<uint8_t> hidden;
        nb::list morph;
        lib3dsc::EvalOptions opt;
        opt.ease = ease;
        const std::array<float, 12> identity{{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}};
        for (double t : frames) {
            nb::list morph_at;
            const std::vector<lib3dsc::NodePose> poses = tree_->evaluate(t, opt);
            for (size_t i = 0; i < n; ++i) {
                const lib3dsc::NodePose &p = poses[i];
                append(world, p.world);
                append(object, lib3dsc::mesh_vertex_transform(p.world, scene_.keyframer.nodes[i].pivot, identity));
                pos.insert(pos.end(), p.position.begin(), p.position.end());
                rot.insert(rot.end(), {p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z});
                scale.insert(scale.end(), p.scale.begin(), p.scale.end());
                hidden.push_back(p.hidden);
                fov.push_back(p.fov.value_or(nan));
                roll.push_back(p.roll.value_or(nan));
                hotspot.push_back(p.hotspot.value_or(nan));
                falloff.push_back(p.falloff.value_or(nan));
                const std::array<double, 3> none{{nan, nan, nan}};
                const std::array<double, 3> c = p.color.value_or(none);
                color.insert(color.end(), c.begin(), c.end());
                morph_at.append(p.morph ? nb::object(to_str(*p.morph)) : nb::none());
            }
            morph.append(morph_at);
        }
        nb::dict d;
        d["world"] = array_shaped(std::move(world), {f, n, 4, 4});
        d["object"] = array_shaped(std::move(object), {f, n, 4, 4});
        d["position"] = array_shaped(std::move(pos), {f, n, 3});
        d["rotation"] = array_shaped(std::move(rot), {f, n, 4});
        d["scale"] = array_shaped(std::move(scale), {f, n, 3});
        d["hidden"] = array_shaped(std::move(hidden), {f, n});
        d["fov"] = array_shaped(std::move(fov), {f, n});
        d["roll"] = array_shaped(std::move(roll), {f, n});
        d["hotspot"] = array_shaped(std::move(hotspot), {f, n});
        d["falloff"] = array_shaped(std::move(falloff), {f, n});
        d["color"] = array_shaped(std::move(color), {f, n, 3});
        d["morph"] = morph;
        return d;
    }

    // Placement at each frame: the drawn list is the same at every time.
    nb::dict drawn(const std::vector<double> &frames, bool ease) const
    {
        std::vector<int32_t> node, node_mesh, mesh;
        std::vector<double> transform;
        std::vector<uint8_t> hidden, mirrors;
        nb::list instance, warnings;
        size_t count = 0;
        for (size_t k = 0; k < frames.size(); ++k) {
            lib3dsc::PlaceOptions po;
            po.frame = frames[k];
            po.ease = ease;
            const lib3dsc::Placement at = placer_->place(po);
            count = at.drawn.size();
            for (const lib3dsc::DrawnInstance &di : at.drawn) {
                if (k == 0) {
                    node.push_back(di.node);
                    node_mesh.push_back(int32_t(di.node_mesh));
                    instance.append(to_str(di.instance));
                }
                mesh.push_back(int32_t(di.mesh));
                append(transform, di.transform);
                hidden.push_back(di.hidden);
                mirrors.push_back(di.mirrors);
            }
            for (const std::string &w : at.warnings)
                warnings.append(to_str(w));
        }
        const size_t f = frames.size();
        nb::dict d;
        d["node"] = array_of(std::move(node), 0);
        d["node_mesh"] = array_of(std::move(node_mesh), 0);
        d["instance"] = instance;
        d["mesh"] = array_shaped(std::move(mesh), {f, count});
        d["transform"] = array_shaped(std::move(transform), {f, count, 4, 4});
        d["hidden"] = array_shaped(std::move(hidden), {f, count});
        d["mirrors"] = array_shaped(std::move(mirrors), {f, count});
        d["warnings"] = warnings;
        return d;
    }

    // Cameras and lights at each frame (posing.hpp), with their frames
    // (camera_frame: right, up, backwards, position).
    nb::dict views(const std::vector<double> &frames, bool ease) const
    {
        const size_t f = frames.size(), nc = scene_.cameras.size(), nl = scene_.lights.size();
        std::vector<double> cpos, ctarget, croll, cfov, clens, cframe, lpos, ltarget, lcolor, lhot, lfall, lframe;
        std::vector<uint8_t> chidden, lhidden;
        lib3dsc::EvalOptions opt;
        opt.ease = ease;
        for (double t : frames) {
            const lib3dsc::PosedCamerasAndLights at =
                lib3dsc::pose_cameras_and_lights(scene_, views_, tree_->evaluate(t, opt));
            for (size_t i = 0; i < nc; ++i) {
                const lib3dsc::Camera &c = at.cameras[i];
                cpos.insert(cpos.end(), c.position.begin(), c.position.end());
                ctarget.insert(ctarget.end(), c.target.begin(), c.target.end());
                croll.push_back(c.roll);
                cfov.push_back(at.camera_fov[i]);
                clens.push_back(c.lens);
                chidden.push_back(at.camera_hidden[i]);
                append(cframe, lib3dsc::camera_frame(c.position, c.target, c.roll));
            }
            for (size_t i = 0; i < nl; ++i) {
                const lib3dsc::Light &l = at.lights[i];
                lpos.insert(lpos.end(), l.position.begin(), l.position.end());
                ltarget.insert(ltarget.end(), l.target.begin(), l.target.end());
                lcolor.insert(lcolor.end(), l.color.begin(), l.color.end());
                lhot.push_back(l.hotspot);
                lfall.push_back(l.falloff);
                lhidden.push_back(at.light_hidden[i]);
                append(lframe, lib3dsc::camera_frame(l.position, l.target, 0));
            }
        }
        nb::dict cams, lights;
        cams["position"] = array_shaped(std::move(cpos), {f, nc, 3});
        cams["target"] = array_shaped(std::move(ctarget), {f, nc, 3});
        cams["roll"] = array_shaped(std::move(croll), {f, nc});
        cams["fov"] = array_shaped(std::move(cfov), {f, nc});
        cams["lens"] = array_shaped(std::move(clens), {f, nc});
        cams["hidden"] = array_shaped(std::move(chidden), {f, nc});
        cams["frame"] = array_shaped(std::move(cframe), {f, nc, 4, 4});
        lights["position"] = array_shaped(std::move(lpos), {f, nl, 3});
        lights["target"] = array_shaped(std::move(ltarget), {f, nl, 3});
        lights["color"] = array_shaped(std::move(lcolor), {f, nl, 3});
        lights["hotspot"] = array_shaped(std::move(lhot), {f, nl});
        lights["falloff"] = array_shaped(std::move(lfall), {f, nl});
        lights["hidden"] = array_shaped(std::move(lhidden), {f, nl});
        lights["frame"] = array_shaped(std::move(lframe), {f, nl, 4, 4});
        nb::dict d;
        d["cameras"] = cams;
        d["lights"] = lights;
        return d;
    }

private:
    lib3dsc::Scene scene_;   // keyframer, cameras and lights only
    std::vector<lib3dsc::MeshRef> meshes_;
    std::optional<lib3dsc::KeyframerTree> tree_;
    std::optional<lib3dsc::Placer> placer_;
    lib3dsc::CameraLightNodes views_;
};

// The scene layer's smoothing-group normals of one mesh (scene.hpp smooth_normals).
using Points = nb::ndarray<const float, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Faces = nb::ndarray<const uint32_t, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Masks = nb::ndarray<const uint32_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

nb::dict smooth_normals(Points points, Faces faces, Masks smoothing)
{
    const size_t nv = points.shape(0), nf = faces.shape(0);
    if (smoothing.shape(0) != nf)
        throw nb::value_error("smoothing needs one mask per face");
    if (nv > 0x10000)
        throw nb::value_error("over 65536 vertices: not a 3DS mesh");
    lib3dsc::Mesh m;
    m.points.assign(points.data(), points.data() + 3 * nv);
    m.smoothing.assign(smoothing.data(), smoothing.data() + nf);
    const uint32_t *f = faces.data();
    m.faces.resize(nf);
    for (size_t i = 0; i < nf; ++i) {
        for (size_t c = 0; c < 3; ++c)
            if (f[3 * i + c] >= nv)
                throw nb::value_error("a face index is not below the vertex count");
        m.faces[i] = {uint16_t(f[3 * i]), uint16_t(f[3 * i + 1]), uint16_t(f[3 * i + 2]), 0};
    }
    lib3dsc::SmoothNormals out;
    {
        nb::gil_scoped_release unlocked;
        lib3dsc::smooth_normals(m, out);
    }
    nb::dict d;
    d["point_source"] = array_of(std::move(out.point_source), 0);
    d["normals"] = array_of(std::move(out.normals), 3);
    d["corners"] = array_of(std::move(out.corners), 3);
    return d;
}

// Absolute rotations (K, 4: w x y z) as ROT_TRACK_TAG key values (keyframer.hpp
// rotation_keys): the keys as stored (float32) and the rotation each gives.
using Rotations = nb::ndarray<const double, nb::shape<-1, 4>, nb::c_contig, nb::device::cpu>;

nb::tuple rotation_keys(Rotations rotations)
{
    std::vector<lib3dsc::Quat> q(rotations.shape(0));
    const double *r = rotations.data();
    for (size_t k = 0; k < q.size(); ++k)
        q[k] = {r[4 * k], r[4 * k + 1], r[4 * k + 2], r[4 * k + 3]};
    std::vector<lib3dsc::Quat> rebuilt;
    const std::vector<std::array<double, 4>> keys = lib3dsc::rotation_keys(q, rebuilt);
    std::vector<float> stored(4 * keys.size());
    std::vector<double> have(4 * keys.size());
    for (size_t k = 0; k < keys.size(); ++k) {
        for (size_t c = 0; c < 4; ++c)
            stored[4 * k + c] = float(keys[k][c]);
        const lib3dsc::Quat &h = rebuilt[k];
        have[4 * k] = h.w, have[4 * k + 1] = h.x, have[4 * k + 2] = h.y, have[4 * k + 3] = h.z;
    }
    return nb::make_tuple(array_of(std::move(stored), 4), array_of(std::move(have), 4));
}

}  // namespace

void add_keyframer(nb::module_ &m)
{
    nb::class_<Keyframer>(m, "_Keyframer")
        .def(nb::init<nb::list, std::optional<std::pair<uint32_t, uint32_t>>, nb::list, nb::list, nb::list>(),
             nb::arg("nodes"), nb::arg("segment").none(), nb::arg("meshes"), nb::arg("cameras"), nb::arg("lights"))
        .def("size", &Keyframer::size)
        .def("tree", &Keyframer::tree)
        .def("mesh_local", &Keyframer::mesh_local)
        .def("nodes", &Keyframer::nodes, nb::arg("frames"), nb::arg("ease"))
        .def("drawn", &Keyframer::drawn, nb::arg("frames"), nb::arg("ease"))
        .def("views", &Keyframer::views, nb::arg("frames"), nb::arg("ease"));
    m.def("_smooth_normals", &smooth_normals, nb::arg("points"), nb::arg("faces"), nb::arg("smoothing"));
    m.def("_rotation_keys", &rotation_keys, nb::arg("rotations"));
    m.def(
        "_map_uv_transform",
        [](float u_scale, float v_scale, float u_offset, float v_offset, float rotation) {
            lib3dsc::MapInfo mi;
            mi.u_scale = u_scale;
            mi.v_scale = v_scale;
            mi.u_offset = u_offset;
            mi.v_offset = v_offset;
            mi.rotation = rotation;
            const std::array<double, 6> t = lib3dsc::map_uv_transform(mi);
            return nb::make_tuple(t[0], t[1], t[2], t[3], t[4], t[5]);
        },
        nb::arg("u_scale"), nb::arg("v_scale"), nb::arg("u_offset"), nb::arg("v_offset"), nb::arg("rotation"));
}

}  // namespace lib3dsc_py
