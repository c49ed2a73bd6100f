// SPDX-License-Identifier: BSD-3-Clause
// _write: meshes (lib3dsc_write_mesh splits any over 65535) and materials
// into the bytes of a .3ds file.  Written twice, a length plan recorded and
// then replayed (the core's writer), so no seek is needed.
#include <string>
#include <vector>

#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "lib3dsc/chunks.h"
#include "lib3dsc/lib3dsc.h"

namespace nb = nanobind;

namespace lib3dsc_py {
namespace {

template <class T>
using Array = nb::ndarray<const T, nb::c_contig, nb::device::cpu>;

struct MeshIn {
    std::string name;
    Array<float> points, uv;
    Array<uint32_t> faces, smoothing;
    Array<int32_t> face_material;
    Array<uint16_t> edge_flags;
    Array<float> matrix;        // 12 floats, or none
};

struct MapIn {
    uint16_t chunk_id;
    std::string file_name;
    float amount, u_scale, v_scale, u_offset, v_offset, rotation;
};

struct MaterialIn {
    std::string name;
    float colors[3][3];         // ambient, diffuse, specular
    float shininess, shininess_strength, transparency;
    bool two_sided;
    std::vector<MapIn> maps;
};

template <class T>
const T *data_or_null(const Array<T> &a)
{
    return a.is_valid() ? a.data() : nullptr;
}

class SceneWriter {
public:
    SceneWriter(const std::vector<MeshIn> &meshes, const std::vector<MaterialIn> &materials)
        : meshes_(meshes), materials_(materials)
    {
        for (const MaterialIn &m : materials_)
            names_.push_back(m.name.c_str());
    }

    // Both passes; the file's bytes, or the writer's error.
    bool run(std::string &out, lib3dsc_error &err)
    {
        std::vector<uint32_t> plan(64 + 16 * materials_.size());
        for (unsigned mode : {LIB3DSC_PLAN_RECORD, LIB3DSC_PLAN_REPLAY}) {
            out.clear();
            lib3dsc_writer w;
            lib3dsc_writer_init(&w, mode == LIB3DSC_PLAN_RECORD ? discard : append, nullptr, &out);
            lib3dsc_writer_plan(&w, mode, plan.data(), static_cast<uint32_t>(plan.size()));
            if (pass(&w) < 0) {
                err = *lib3dsc_writer_error(&w);
                return false;
            }
        }
        return true;
    }

private:
    static int discard(void *, const void *, size_t) { return 0; }
    static int append(void *ctx, const void *data, size_t n)
    {
        static_cast<std::string *>(ctx)->append(static_cast<const char *>(data), n);
        return 0;
    }

    lib3dsc_status pass(lib3dsc_writer *w)
    {
        lib3dsc_value v{};
        lib3dsc_write_begin(w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
        v.u32 = 3;
        lib3dsc_write_chunk(w, LIB3DSC_CHUNK_M3D_VERSION, &v);
        lib3dsc_write_begin(w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
        v.u32 = 3;
        lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MESH_VERSION, &v);
        for (const MaterialIn &m : materials_)
            material(w, m);
        std::vector<uint16_t> mats;
        std::vector<uint32_t> scratch;
        for (const MeshIn &m : meshes_) {
            lib3dsc_mesh mesh{};
            mesh.name = m.name.c_str();
            mesh.vertex_count = static_cast<uint32_t>(m.points.shape(0));
            mesh.vertices = m.points.data();
            mesh.uvs = data_or_null(m.uv);
            mesh.face_count = static_cast<uint32_t>(m.faces.shape(0));
            mesh.faces = m.faces.data();
            mesh.face_flags = data_or_null(m.edge_flags);
            mesh.smoothing = data_or_null(m.smoothing);
            if (m.face_material.is_valid()) {
                mats.resize(mesh.face_count);
                for (size_t i = 0; i < mats.size(); ++i) {
                    const int32_t k = m.face_material.data()[i];
                    mats[i] = k < 0 ? uint16_t(LIB3DSC_NO_MATERIAL) : static_cast<uint16_t>(k);
                }
                mesh.face_materials = mats.data();
            }
            mesh.material_names = names_.data();
            mesh.material_count = static_cast<uint32_t>(names_.size());
            mesh.matrix = data_or_null(m.matrix);
            scratch.resize(lib3dsc_mesh_scratch_size(&mesh) / 4 + 1);
            lib3dsc_write_mesh(w, &mesh, scratch.data(), scratch.size() * 4);
        }
        lib3dsc_write_end(w);   // MDATA
        return lib3dsc_write_end(w);   // the root; the status is sticky
    }

    static void color(lib3dsc_writer *w, uint16_t id, const float rgb[3])
    {
        lib3dsc_value v{};
        v.color_f[0] = rgb[0], v.color_f[1] = rgb[1], v.color_f[2] = rgb[2];
        lib3dsc_write_begin(w, id, LIB3DSC_LENGTH_PATCH);
        lib3dsc_write_chunk(w, LIB3DSC_CHUNK_COLOR_F, &v);
        lib3dsc_write_end(w);
    }

    // A fraction 0..1 as FLOAT_PERCENTAGE, which the scene layer reads back as it is.
    static void fraction(lib3dsc_writer *w, uint16_t id, float f)
    {
        lib3dsc_value v{};
        v.f32 = f;
        lib3dsc_write_begin(w, id, LIB3DSC_LENGTH_PATCH);
        lib3dsc_write_chunk(w, LIB3DSC_CHUNK_FLOAT_PERCENTAGE, &v);
        lib3dsc_write_end(w);
    }

    static void material(lib3dsc_writer *w, const MaterialIn &m)
    {
        static const uint16_t ids[3] = {LIB3DSC_CHUNK_MAT_AMBIENT, LIB3DSC_CHUNK_MAT_DIFFUSE,
                                        LIB3DSC_CHUNK_MAT_SPECULAR};
        lib3dsc_value v{};
        lib3dsc_write_begin(w, LIB3DSC_CHUNK_MAT_ENTRY, LIB3DSC_LENGTH_PATCH);
        v.str = m.name.c_str();
        lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MAT_NAME, &v);
        for (int i = 0; i < 3; ++i)
            color(w, ids[i], m.colors[i]);
        fraction(w, LIB3DSC_CHUNK_MAT_SHININESS, m.shininess);
        fraction(w, LIB3DSC_CHUNK_MAT_SHIN2PCT, m.shininess_strength);
        fraction(w, LIB3DSC_CHUNK_MAT_TRANSPARENCY, m.transparency);
        if (m.two_sided)
            lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MAT_TWO_SIDE, nullptr);
        for (const MapIn &map : m.maps) {
            lib3dsc_write_begin(w, map.chunk_id, LIB3DSC_LENGTH_PATCH);
            v.f32 = map.amount;
            lib3dsc_write_chunk(w, LIB3DSC_CHUNK_FLOAT_PERCENTAGE, &v);
            v.str = map.file_name.c_str();
            lib3dsc_write_chunk(w, LIB3DSC_CHUNK_MAT_MAPNAME, &v);
            const std::pair<uint16_t, float> fields[] = {
                {LIB3DSC_CHUNK_MAT_MAP_USCALE, map.u_scale}, {LIB3DSC_CHUNK_MAT_MAP_VSCALE, map.v_scale},
                {LIB3DSC_CHUNK_MAT_MAP_UOFFSET, map.u_offset}, {LIB3DSC_CHUNK_MAT_MAP_VOFFSET, map.v_offset},
                {LIB3DSC_CHUNK_MAT_MAP_ANG, map.rotation}};
            for (const auto &f : fields) {
                v.f32 = f.second;
                lib3dsc_write_chunk(w, f.first, &v);
            }
            lib3dsc_write_end(w);
        }
        lib3dsc_write_end(w);
    }

    const std::vector<MeshIn> &meshes_;
    const std::vector<MaterialIn> &materials_;
    std::vector<const char *> names_;
};

template <class T>
Array<T> optional_array(nb::handle h)
{
    return h.is_none() ? Array<T>() : nb::cast<Array<T>>(h);
}

std::vector<MeshIn> meshes_in(nb::list meshes)
{
    std::vector<MeshIn> out;
    for (nb::handle h : meshes) {
        nb::dict d = nb::cast<nb::dict>(h);
        MeshIn m;
        m.name = nb::cast<std::string>(d["name"]);
        m.points = nb::cast<Array<float>>(d["points"]);
        m.faces = nb::cast<Array<uint32_t>>(d["faces"]);
        m.uv = optional_array<float>(d["uv"]);
        m.face_material = optional_array<int32_t>(d["face_material"]);
        m.smoothing = optional_array<uint32_t>(d["smoothing"]);
        m.edge_flags = optional_array<uint16_t>(d["edge_flags"]);
        m.matrix = optional_array<float>(d["matrix"]);
        out.push_back(std::move(m));
    }
    return out;
}

std::vector<MaterialIn> materials_in(nb::list materials)
{
    std::vector<MaterialIn> out;
    for (nb::handle h : materials) {
        nb::dict d = nb::cast<nb::dict>(h);
        MaterialIn m{};
        m.name = nb::cast<std::string>(d["name"]);
        const char *keys[3] = {"ambient", "diffuse", "specular"};
        for (int i = 0; i < 3; ++i) {
            nb::tuple c = nb::tuple(d[keys[i]]);
            for (int j = 0; j < 3; ++j)
                m.colors[i][j] = nb::cast<float>(c[j]);
        }
        m.shininess = nb::cast<float>(d["shininess"]);
        m.shininess_strength = nb::cast<float>(d["shininess_strength"]);
        m.transparency = nb::cast<float>(d["transparency"]);
        m.two_sided = nb::cast<bool>(d["two_sided"]);
        for (nb::handle mh : nb::cast<nb::list>(d["maps"])) {
            nb::dict md = nb::cast<nb::dict>(mh);
            m.maps.push_back(MapIn{nb::cast<uint16_t>(md["chunk_id"]), nb::cast<std::string>(md["file_name"]),
                                   nb::cast<float>(md["amount"]), nb::cast<float>(md["u_scale"]),
                                   nb::cast<float>(md["v_scale"]), nb::cast<float>(md["u_offset"]),
                                   nb::cast<float>(md["v_offset"]), nb::cast<float>(md["rotation"])});
        }
        out.push_back(std::move(m));
    }
    return out;
}

nb::object write(nb::list meshes, nb::list materials)
{
    const std::vector<MeshIn> in = meshes_in(meshes);
    const std::vector<MaterialIn> mats = materials_in(materials);
    std::string out;
    lib3dsc_error err{};
    bool ok;
    {
        nb::gil_scoped_release unlocked;
        ok = SceneWriter(in, mats).run(out, err);
    }
    if (!ok)
        return error_dict(err);
    return nb::bytes(out.data(), out.size());
}

}  // namespace

void add_write(nb::module_ &m)
{
    m.def("_write", &write, nb::arg("meshes"), nb::arg("materials"));
}

}  // namespace lib3dsc_py
