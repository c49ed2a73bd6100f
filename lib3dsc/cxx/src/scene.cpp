// SPDX-License-Identifier: BSD-3-Clause
// The scene layer: a lib3dsc event handler that assembles meshes, materials,
// lights, cameras and keyframer nodes (see scene.hpp for the contract).
#include "lib3dsc/scene.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <istream>
#include <memory>
#include <stdexcept>

namespace lib3dsc {

static_assert(sizeof(Face) == 8, "Face mirrors the file's four words");

namespace {

constexpr size_t kMaxWarnings = 100;
constexpr size_t kPieceBytes = size_t(1) << 16;   // read and feed size
constexpr size_t kBatchBytes = size_t(1) << 16;   // fewer, larger array batches

std::string format_error(const lib3dsc_error &e)
{
    char buf[256];
    lib3dsc_format_error(&e, buf, sizeof buf);
    return buf;
}

bool is_color(uint16_t id)
{
    return id == LIB3DSC_CHUNK_COLOR_F || id == LIB3DSC_CHUNK_COLOR_24 ||
           id == LIB3DSC_CHUNK_LIN_COLOR_F || id == LIB3DSC_CHUNK_LIN_COLOR_24;
}

bool is_percent(uint16_t id)
{
    return id == LIB3DSC_CHUNK_INT_PERCENTAGE || id == LIB3DSC_CHUNK_FLOAT_PERCENTAGE ||
           id == LIB3DSC_CHUNK_DOUBLE_PERCENTAGE;
}

Rgb to_rgb(uint16_t id, const lib3dsc_value &v)
{
    if (id == LIB3DSC_CHUNK_COLOR_F || id == LIB3DSC_CHUNK_LIN_COLOR_F)
        return {{v.color_f[0], v.color_f[1], v.color_f[2]}};
    return {{v.color_24[0] / 255.0f, v.color_24[1] / 255.0f, v.color_24[2] / 255.0f}};
}

// Writers disagree on the float form's range; above 1 it can only be 0..100.
float to_fraction(uint16_t id, const lib3dsc_value &v)
{
    double x = id == LIB3DSC_CHUNK_INT_PERCENTAGE ? v.u16 / 100.0
             : id == LIB3DSC_CHUNK_FLOAT_PERCENTAGE ? double(v.f32)
             : v.f64;
    if (id != LIB3DSC_CHUNK_INT_PERCENTAGE && x > 1.0)
        x /= 100.0;
    return float(x);
}

// Copy array elements [first, first+count) into dst (n per element), as far
// as dst reaches; returns the end index written.
template <class T, class S>
size_t copy_batch(std::vector<T> &dst, size_t per_element, const lib3dsc_array &a, const S *src)
{
    size_t elements = dst.size() / per_element;
    if (a.first >= elements)
        return 0;
    size_t n = std::min<size_t>(a.count, elements - a.first);
    std::memcpy(dst.data() + size_t(a.first) * per_element, src, n * per_element * sizeof(T));
    return a.first + n;
}

class Builder {
public:
    Builder(Scene &scene, const ReadOptions &opt) : scene_(scene), opt_(opt) {}

    static lib3dsc_action on_event(void *user, const lib3dsc_event *ev)
    {
        Builder *self = static_cast<Builder *>(user);
        try {
            return self->handle(*ev);
        } catch (...) {
            self->failure_ = std::current_exception();  // rethrown after the parse
            return LIB3DSC_STOP;
        }
    }

    std::exception_ptr failure_;

private:
    lib3dsc_action handle(const lib3dsc_event &ev)
    {
        switch (ev.type) {
        case LIB3DSC_EV_BEGIN: begin(*ev.chunk); break;
        case LIB3DSC_EV_END: end(*ev.chunk); break;
        case LIB3DSC_EV_VALUE: value(*ev.chunk, ev.u.value); break;
        case LIB3DSC_EV_ARRAY: array(*ev.chunk, ev.u.array); break;
        case LIB3DSC_EV_WARNING: warning(ev.u.warning); break;
        case LIB3DSC_EV_RAW: break;
        }
        return LIB3DSC_CONTINUE;
    }

    void begin(const lib3dsc_chunk &c)
    {
        switch (c.id) {
        case LIB3DSC_CHUNK_M3DMAGIC: case LIB3DSC_CHUNK_CMAGIC: case LIB3DSC_CHUNK_MLIBMAGIC:
            if (c.depth == 0)
                scene_.root = c.id == LIB3DSC_CHUNK_M3DMAGIC ? RootKind::model
                            : c.id == LIB3DSC_CHUNK_CMAGIC ? RootKind::project : RootKind::library;
            break;
        case LIB3DSC_CHUNK_NAMED_OBJECT:
            object_name_.clear();
            object_hidden_ = false;
            break;
        case LIB3DSC_CHUNK_OBJ_HIDDEN:
            object_hidden_ = true;
            break;
        case LIB3DSC_CHUNK_N_TRI_OBJECT:
            start_mesh();
            break;
        case LIB3DSC_CHUNK_N_DIRECT_LIGHT:
            in_light_ = true;
            light_ = Light();
            light_.name = object_name_;
            edited_color_ = false;
            break;
        case LIB3DSC_CHUNK_DL_OFF:
            light_.off = true;
            break;
        case LIB3DSC_CHUNK_N_CAMERA:
            in_camera_ = true;
            camera_ = Camera();
            camera_.name = object_name_;
            break;
        case LIB3DSC_CHUNK_MAT_ENTRY:
            in_material_ = true;
            material_ = Material();
            material_.defined = true;
            break;
        case LIB3DSC_CHUNK_MAT_AMBIENT: case LIB3DSC_CHUNK_MAT_DIFFUSE: case LIB3DSC_CHUNK_MAT_SPECULAR:
            edited_color_ = false;
            break;
        case LIB3DSC_CHUNK_MAT_TWO_SIDE:
            material_.two_sided = true;
            break;
        case LIB3DSC_CHUNK_AMBIENT_NODE_TAG: case LIB3DSC_CHUNK_OBJECT_NODE_TAG:
        case LIB3DSC_CHUNK_CAMERA_NODE_TAG: case LIB3DSC_CHUNK_TARGET_NODE_TAG:
        case LIB3DSC_CHUNK_LIGHT_NODE_TAG: case LIB3DSC_CHUNK_L_TARGET_NODE_TAG:
        case LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG:
            in_node_ = true;
            node_ = Node();
            node_.chunk_id = c.id;
            break;
        default:
            if (in_material_ && c.parent_id == LIB3DSC_CHUNK_MAT_ENTRY && map_kind_name(c.id)) {
                in_map_ = true;
                map_ = MapInfo();
                map_.chunk_id = c.id;
                map_.kind = map_kind_name(c.id);
            }
            break;
        }
    }

    void end(const lib3dsc_chunk &c)
    {
        switch (c.id) {
        case LIB3DSC_CHUNK_N_TRI_OBJECT:
            if (in_mesh_)
                finish_mesh();
            break;
        case LIB3DSC_CHUNK_N_DIRECT_LIGHT:
            if (in_light_)
                scene_.lights.push_back(std::move(light_));
            in_light_ = false;
            break;
        case LIB3DSC_CHUNK_N_CAMERA:
            if (in_camera_)
                scene_.cameras.push_back(std::move(camera_));
            in_camera_ = false;
            break;
        case LIB3DSC_CHUNK_MAT_ENTRY:
            if (in_material_)
                commit_material();
            in_material_ = false;
            in_map_ = false;
            break;
        case LIB3DSC_CHUNK_AMBIENT_NODE_TAG: case LIB3DSC_CHUNK_OBJECT_NODE_TAG:
        case LIB3DSC_CHUNK_CAMERA_NODE_TAG: case LIB3DSC_CHUNK_TARGET_NODE_TAG:
        case LIB3DSC_CHUNK_LIGHT_NODE_TAG: case LIB3DSC_CHUNK_L_TARGET_NODE_TAG:
        case LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG:
            if (in_node_)
                scene_.nodes.push_back(std::move(node_));
            in_node_ = false;
            break;
        default:
            if (in_map_ && c.id == map_.chunk_id && c.parent_id == LIB3DSC_CHUNK_MAT_ENTRY) {
                material_.maps.push_back(std::move(map_));
                in_map_ = false;
            }
            break;
        }
    }

    void value(const lib3dsc_chunk &c, const lib3dsc_value &v)
    {
        const uint16_t id = c.id;
        if (is_color(id)) {
            color(c, v);
            return;
        }
        if (is_percent(id)) {
            percent(c, v);
            return;
        }
        switch (id) {
        case LIB3DSC_CHUNK_M3D_VERSION: scene_.version = v.u32; break;
        case LIB3DSC_CHUNK_MESH_VERSION: scene_.mesh_version = v.u32; break;
        case LIB3DSC_CHUNK_MASTER_SCALE: scene_.master_scale = v.f32; break;
        case LIB3DSC_CHUNK_NAMED_OBJECT: object_name_ = v.str; break;
        case LIB3DSC_CHUNK_POINT_ARRAY:
            if (in_mesh_) {
                mesh_.points.assign(size_t(v.count) * 3, 0.0f);
                points_filled_ = 0;
            }
            break;
        case LIB3DSC_CHUNK_TEX_VERTS:
            if (in_mesh_) {
                mesh_.uvs.assign(size_t(v.count) * 2, 0.0f);
                uvs_filled_ = 0;
            }
            break;
        case LIB3DSC_CHUNK_FACE_ARRAY:
            if (in_mesh_) {
                mesh_.faces.assign(v.count, Face{0, 0, 0, 0});
                mesh_.smoothing.assign(v.count, 0u);
                mesh_.face_material.assign(v.count, -1);
                faces_filled_ = 0;
            }
            break;
        case LIB3DSC_CHUNK_MSH_MAT_GROUP:
            group_material_ = material_index(v.mat_group.name);
            break;
        case LIB3DSC_CHUNK_SMOOTH_GROUP:
            mesh_.has_smoothing = true;
            break;
        case LIB3DSC_CHUNK_MESH_MATRIX:
            if (in_mesh_) {
                std::copy(v.matrix, v.matrix + 12, mesh_.matrix.begin());
                mesh_.has_matrix = true;
            }
            break;
        case LIB3DSC_CHUNK_N_DIRECT_LIGHT:
            std::copy(v.light.pos, v.light.pos + 3, light_.position.begin());
            break;
        case LIB3DSC_CHUNK_DL_SPOTLIGHT:
            light_.spot = true;
            std::copy(v.spot.target, v.spot.target + 3, light_.target.begin());
            light_.hotspot = v.spot.hotspot;
            light_.falloff = v.spot.falloff;
            break;
        case LIB3DSC_CHUNK_DL_MULTIPLIER: light_.multiplier = v.f32; break;
        case LIB3DSC_CHUNK_N_CAMERA:
            std::copy(v.camera.pos, v.camera.pos + 3, camera_.position.begin());
            std::copy(v.camera.target, v.camera.target + 3, camera_.target.begin());
            camera_.roll = v.camera.roll;
            camera_.lens = v.camera.lens;
            break;
        case LIB3DSC_CHUNK_CAM_RANGES:
            camera_.near_range = v.range[0];
            camera_.far_range = v.range[1];
            break;
        case LIB3DSC_CHUNK_MAT_NAME: material_.name = v.str; break;
        case LIB3DSC_CHUNK_MAT_SHADING: material_.shading = v.u16; break;
        case LIB3DSC_CHUNK_MAT_MAPNAME: if (in_map_) map_.file_name = v.str; break;
        case LIB3DSC_CHUNK_MAT_MAP_TILING: if (in_map_) map_.tiling = v.u16; break;
        case LIB3DSC_CHUNK_MAT_MAP_USCALE: if (in_map_) map_.u_scale = v.f32; break;
        case LIB3DSC_CHUNK_MAT_MAP_VSCALE: if (in_map_) map_.v_scale = v.f32; break;
        case LIB3DSC_CHUNK_MAT_MAP_UOFFSET: if (in_map_) map_.u_offset = v.f32; break;
        case LIB3DSC_CHUNK_MAT_MAP_VOFFSET: if (in_map_) map_.v_offset = v.f32; break;
        case LIB3DSC_CHUNK_MAT_MAP_ANG: if (in_map_) map_.rotation = v.f32; break;
        case LIB3DSC_CHUNK_KFSEG:
            scene_.has_frames = true;
            scene_.frame_start = v.kfseg.start;
            scene_.frame_end = v.kfseg.end;
            break;
        case LIB3DSC_CHUNK_NODE_HDR:
            node_.name = v.node_hdr.name;
            node_.flags1 = v.node_hdr.flags1;
            node_.flags2 = v.node_hdr.flags2;
            node_.parent = v.node_hdr.parent == 0xFFFF ? -1 : int32_t(v.node_hdr.parent);
            break;
        case LIB3DSC_CHUNK_INSTANCE_NAME: node_.instance = v.str; break;
        case LIB3DSC_CHUNK_NODE_ID: node_.id = v.u16; break;
        case LIB3DSC_CHUNK_PIVOT: std::copy(v.vec, v.vec + 3, node_.pivot.begin()); break;
        default: break;
        }
    }

    // The "as edited" colour wins over the linear one, whatever their order.
    void color(const lib3dsc_chunk &c, const lib3dsc_value &v)
    {
        Rgb *target = nullptr;
        switch (c.parent_id) {
        case LIB3DSC_CHUNK_MAT_AMBIENT: target = in_material_ ? &material_.ambient : nullptr; break;
        case LIB3DSC_CHUNK_MAT_DIFFUSE: target = in_material_ ? &material_.diffuse : nullptr; break;
        case LIB3DSC_CHUNK_MAT_SPECULAR: target = in_material_ ? &material_.specular : nullptr; break;
        case LIB3DSC_CHUNK_N_DIRECT_LIGHT: target = in_light_ ? &light_.color : nullptr; break;
        default: break;
        }
        if (!target)
            return;
        bool edited = c.id == LIB3DSC_CHUNK_COLOR_F || c.id == LIB3DSC_CHUNK_COLOR_24;
        if (edited || !edited_color_)
            *target = to_rgb(c.id, v);
        edited_color_ = edited_color_ || edited;
    }

    void percent(const lib3dsc_chunk &c, const lib3dsc_value &v)
    {
        if (!in_material_)
            return;
        float f = to_fraction(c.id, v);
        switch (c.parent_id) {
        case LIB3DSC_CHUNK_MAT_SHININESS: material_.shininess = f; break;
        case LIB3DSC_CHUNK_MAT_SHIN2PCT: material_.shininess_strength = f; break;
        case LIB3DSC_CHUNK_MAT_TRANSPARENCY: material_.transparency = f; break;
        case LIB3DSC_CHUNK_MAT_SELF_ILPCT: material_.self_illum = f; break;
        default:
            if (in_map_ && c.parent_id == map_.chunk_id)
                map_.amount = f;
            break;
        }
    }

    void array(const lib3dsc_chunk &c, const lib3dsc_array &a)
    {
        if (!in_mesh_)
            return;
        switch (c.id) {
        case LIB3DSC_CHUNK_POINT_ARRAY:
            points_filled_ = std::max(points_filled_, copy_batch(mesh_.points, 3, a, a.data.f32));
            break;
        case LIB3DSC_CHUNK_TEX_VERTS:
            uvs_filled_ = std::max(uvs_filled_, copy_batch(mesh_.uvs, 2, a, a.data.f32));
            break;
        case LIB3DSC_CHUNK_FACE_ARRAY: {
            size_t n = mesh_.faces.size();
            if (a.first >= n)
                break;
            size_t k = std::min<size_t>(a.count, n - a.first);
            std::memcpy(&mesh_.faces[a.first], a.data.u16, k * sizeof(Face));
            faces_filled_ = std::max(faces_filled_, a.first + k);
            break;
        }
        case LIB3DSC_CHUNK_SMOOTH_GROUP:
            copy_batch(mesh_.smoothing, 1, a, a.data.u32);
            break;
        case LIB3DSC_CHUNK_MSH_MAT_GROUP:
            for (uint32_t i = 0; i < a.count; ++i) {
                uint16_t f = a.data.u16[i];
                if (f < mesh_.face_material.size())
                    mesh_.face_material[f] = group_material_;
            }
            break;
        default: break;
        }
    }

    void warning(const lib3dsc_error &e)
    {
        note(format_error(e));
    }

    void note(std::string text)
    {
        ++scene_.warning_count;
        if (scene_.warnings.size() < kMaxWarnings)
            scene_.warnings.push_back(std::move(text));
    }

    void start_mesh()
    {
        in_mesh_ = true;
        mesh_ = Mesh();
        mesh_.name = object_name_;
        points_filled_ = uvs_filled_ = faces_filled_ = 0;
        group_material_ = -1;
    }

    // Keep only what arrived whole and consistent; a damaged file must not
    // hand out faces that point past the vertices.
    void finish_mesh()
    {
        in_mesh_ = false;
        Mesh &m = mesh_;
        m.index = scene_.mesh_count++;
        m.hidden = object_hidden_;
        m.points.resize(points_filled_ * 3);
        m.faces.resize(faces_filled_);
        m.smoothing.resize(faces_filled_);
        m.face_material.resize(faces_filled_);
        if (uvs_filled_ != points_filled_ && !m.uvs.empty()) {
            note("mesh '" + m.name + "': " + std::to_string(uvs_filled_) + " texture coordinates for " +
                 std::to_string(points_filled_) + " vertices, dropped");
            m.uvs.clear();
        }
        m.uvs.resize(uvs_filled_ == points_filled_ ? uvs_filled_ * 2 : 0);
        const size_t nv = points_filled_;
        size_t kept = 0;
        for (size_t f = 0; f < m.faces.size(); ++f) {
            const Face &fc = m.faces[f];
            if (fc.a >= nv || fc.b >= nv || fc.c >= nv)
                continue;
            m.faces[kept] = fc;
            m.smoothing[kept] = m.smoothing[f];
            m.face_material[kept] = m.face_material[f];
            ++kept;
        }
        if (kept != m.faces.size()) {
            note("mesh '" + m.name + "': " + std::to_string(m.faces.size() - kept) +
                 " faces index missing vertices, dropped");
            m.faces.resize(kept);
            m.smoothing.resize(kept);
            m.face_material.resize(kept);
        }
        if (opt_.on_mesh)
            opt_.on_mesh(m);
        else
            scene_.meshes.push_back(std::move(m));
        mesh_ = Mesh();
    }

    int32_t material_index(const char *name)
    {
        int found = scene_.find_material(name);
        if (found >= 0)
            return found;
        Material placeholder;
        placeholder.name = name;
        scene_.materials.push_back(std::move(placeholder));
        return int32_t(scene_.materials.size() - 1);
    }

    void commit_material()
    {
        for (Material &m : scene_.materials)
            if (!m.defined && m.name == material_.name) {
                m = std::move(material_);
                return;
            }
        scene_.materials.push_back(std::move(material_));
    }

    Scene &scene_;
    const ReadOptions &opt_;

    std::string object_name_;
    bool object_hidden_ = false;
    bool in_mesh_ = false;
    Mesh mesh_;
    size_t points_filled_ = 0, uvs_filled_ = 0, faces_filled_ = 0;
    int32_t group_material_ = -1;
    bool edited_color_ = false;
    bool in_material_ = false, in_map_ = false;
    Material material_;
    MapInfo map_;
    bool in_light_ = false, in_camera_ = false, in_node_ = false;
    Light light_;
    Camera camera_;
    Node node_;
};

// One parse: the parser, its batch buffer and the builder.
class Session {
public:
    Session(Scene &scene, const ReadOptions &opt)
        : batch_(new uint64_t[kBatchBytes / sizeof(uint64_t)]), builder_(scene, opt), opt_(opt)
    {
        scene = Scene();
        lib3dsc_options o{};
        o.flags = opt.strict ? LIB3DSC_STRICT : 0u;
        o.batch_buffer = batch_.get();
        o.batch_buffer_size = kBatchBytes;
        lib3dsc_init(&parser_, &o, &Builder::on_event, &builder_);
    }

    // Feed one piece; false once the parser has failed.
    bool feed(const void *data, size_t n, uint64_t total)
    {
        lib3dsc_status st = lib3dsc_feed(&parser_, data, n, nullptr);
        rethrow();
        done_ += n;
        if (opt_.on_progress)
            opt_.on_progress(done_, total);
        return st >= 0;
    }

    ReadResult finish()
    {
        lib3dsc_status st = lib3dsc_finish(&parser_);
        rethrow();
        ReadResult r;
        r.error = *lib3dsc_last_error(&parser_);
        r.ok = st == LIB3DSC_OK;
        if (!r.ok)
            r.message = format_error(r.error);
        return r;
    }

private:
    void rethrow()
    {
        if (builder_.failure_)
            std::rethrow_exception(builder_.failure_);
    }

    std::unique_ptr<uint64_t[]> batch_;
    Builder builder_;
    const ReadOptions &opt_;
    lib3dsc_parser parser_;
    uint64_t done_ = 0;
};

ReadResult io_failure(const std::string &what)
{
    ReadResult r;
    r.error.code = LIB3DSC_E_IO;
    r.error.message = lib3dsc_strerror(LIB3DSC_E_IO);
    r.message = what;
    return r;
}

}  // namespace

const MapInfo *Material::find_map(uint16_t chunk_id) const
{
    for (const MapInfo &m : maps)
        if (m.chunk_id == chunk_id)
            return &m;
    return nullptr;
}

int Scene::find_material(const std::string &name) const
{
    for (size_t i = 0; i < materials.size(); ++i)
        if (materials[i].name == name)
            return int(i);
    return -1;
}

const char *map_kind_name(uint16_t id)
{
    return lib3dsc_map_kind(id);
}

bool can_read(const void *head, size_t size)
{
    if (size < 6)
        return false;
    const uint8_t *b = static_cast<const uint8_t *>(head);
    uint16_t id = uint16_t(b[0] | b[1] << 8);
    uint32_t len = uint32_t(b[2]) | uint32_t(b[3]) << 8 | uint32_t(b[4]) << 16 | uint32_t(b[5]) << 24;
    return (id == LIB3DSC_CHUNK_M3DMAGIC || id == LIB3DSC_CHUNK_CMAGIC || id == LIB3DSC_CHUNK_MLIBMAGIC) &&
           len >= 6;
}

ReadResult read_buffer(const void *data, size_t size, Scene &scene, const ReadOptions &opt)
{
    Session s(scene, opt);
    const uint8_t *p = static_cast<const uint8_t *>(data);
    // Pieces only so that progress is reported; the events are the same.
    for (size_t at = 0; at < size;) {
        size_t n = std::min(size - at, kPieceBytes * 16);
        if (!s.feed(p + at, n, size))
            break;
        at += n;
    }
    return s.finish();
}

ReadResult read_stream(std::istream &in, Scene &scene, const ReadOptions &opt)
{
    uint64_t total = 0;
    std::istream::pos_type here = in.tellg();
    if (here != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
        std::istream::pos_type end = in.tellg();
        if (end != std::istream::pos_type(-1) && end >= here)
            total = uint64_t(end - here);
        in.seekg(here);
    }
    in.clear();
    Session s(scene, opt);
    std::unique_ptr<char[]> buf(new char[kPieceBytes]);
    while (in) {
        in.read(buf.get(), std::streamsize(kPieceBytes));
        std::streamsize n = in.gcount();
        if (n <= 0)
            break;
        if (!s.feed(buf.get(), size_t(n), total))
            return s.finish();
    }
    if (in.bad())
        return io_failure("read error");
    return s.finish();
}

ReadResult read_path(const std::string &path, Scene &scene, const ReadOptions &opt)
{
    std::unique_ptr<FILE, int (*)(FILE *)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) {
        int err = errno;
        scene = Scene();
        return io_failure("cannot open '" + path + "': " + std::strerror(err));
    }
    uint64_t total = 0;
    if (std::fseek(f.get(), 0, SEEK_END) == 0) {
        long end = std::ftell(f.get());
        total = end > 0 ? uint64_t(end) : 0;
        std::fseek(f.get(), 0, SEEK_SET);
    }
    Session s(scene, opt);
    std::unique_ptr<char[]> buf(new char[kPieceBytes]);
    for (;;) {
        size_t n = std::fread(buf.get(), 1, kPieceBytes, f.get());
        if (n == 0)
            break;
        if (!s.feed(buf.get(), n, total))
            return s.finish();
    }
    if (std::ferror(f.get()))
        return io_failure("read error in '" + path + "'");
    return s.finish();
}

// ---- smoothing-group normals ----------------------------------------------

namespace {

// Groups of the corners at one vertex; buffers reused from vertex to vertex.
struct VertexGroups {
    std::vector<uint32_t> mask;    // union of the members' masks (0: a faceted face)
    std::vector<uint32_t> merged;  // representative group
    std::vector<float> sum;        // 3 per group
    std::vector<uint32_t> of_corner;
    std::vector<uint32_t> point;   // output point per representative

    uint32_t root(uint32_t g) const
    {
        while (merged[g] != g)
            g = merged[g];
        return g;
    }

    uint32_t add(uint32_t m, const float *n)
    {
        uint32_t g = uint32_t(mask.size());
        mask.push_back(m);
        merged.push_back(g);
        sum.insert(sum.end(), n, n + 3);
        return g;
    }
};

uint32_t face_mask(const Mesh &m, size_t face)
{
    return face < m.smoothing.size() ? m.smoothing[face] : 0u;
}

// dst = s / |s|, or left 0 for a degenerate sum.
void set_unit(float *dst, const float *s)
{
    float len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (len > 0.0f) {
        dst[0] = s[0] / len;
        dst[1] = s[1] / len;
        dst[2] = s[2] / len;
    }
}

}  // namespace

void smooth_normals(const Mesh &mesh, SmoothNormals &out)
{
    const size_t nv = mesh.vertex_count();
    const size_t nf = mesh.faces.size();
    const float *p = mesh.points.data();
    out.point_source.resize(nv);
    for (size_t v = 0; v < nv; ++v)
        out.point_source[v] = uint32_t(v);
    out.normals.assign(nv * 3, 0.0f);
    out.corners.resize(nf * 3);

    // Unnormalised face normals: twice the area, so larger faces weigh more.
    std::vector<float> fn(nf * 3);
    std::vector<uint32_t> start(nv + 1, 0);
    for (size_t f = 0; f < nf; ++f) {
        const Face &fc = mesh.faces[f];
        if (fc.a >= nv || fc.b >= nv || fc.c >= nv)
            throw std::invalid_argument("smooth_normals: face index past the vertices");
        const float *a = p + 3 * fc.a, *b = p + 3 * fc.b, *c = p + 3 * fc.c;
        float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        fn[3 * f + 0] = e1[1] * e2[2] - e1[2] * e2[1];
        fn[3 * f + 1] = e1[2] * e2[0] - e1[0] * e2[2];
        fn[3 * f + 2] = e1[0] * e2[1] - e1[1] * e2[0];
        ++start[fc.a + 1];
        ++start[fc.b + 1];
        ++start[fc.c + 1];
    }
    // Corners by vertex (counting sort).
    for (size_t v = 0; v < nv; ++v)
        start[v + 1] += start[v];
    std::vector<uint32_t> by_vertex(nf * 3);
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (size_t f = 0; f < nf; ++f) {
            const Face &fc = mesh.faces[f];
            by_vertex[fill[fc.a]++] = uint32_t(3 * f + 0);
            by_vertex[fill[fc.b]++] = uint32_t(3 * f + 1);
            by_vertex[fill[fc.c]++] = uint32_t(3 * f + 2);
        }
    }

    VertexGroups g;
    for (size_t v = 0; v < nv; ++v) {
        const uint32_t first = start[v], last = start[v + 1];
        if (first == last)
            continue;
        // Most vertices sit inside one smoothing group: one normal, no split.
        const uint32_t m0 = face_mask(mesh, by_vertex[first] / 3);
        bool one_group = m0 != 0;
        for (uint32_t k = first + 1; k < last && one_group; ++k)
            one_group = face_mask(mesh, by_vertex[k] / 3) == m0;
        if (one_group) {
            float s[3] = {0, 0, 0};
            for (uint32_t k = first; k < last; ++k) {
                const float *n = &fn[3 * size_t(by_vertex[k] / 3)];
                s[0] += n[0];
                s[1] += n[1];
                s[2] += n[2];
                out.corners[by_vertex[k]] = uint32_t(v);
            }
            set_unit(&out.normals[3 * v], s);
            continue;
        }
        g.mask.clear();
        g.merged.clear();
        g.sum.clear();
        g.of_corner.clear();
        g.point.clear();
        for (uint32_t k = first; k < last; ++k) {
            const uint32_t face = by_vertex[k] / 3;
            const uint32_t m = face_mask(mesh, face);
            const float *n = &fn[3 * size_t(face)];
            uint32_t target = UINT32_MAX;
            if (m != 0) {
                // Live smoothing groups have disjoint masks, so at most 32.
                for (uint32_t h = 0; h < g.mask.size(); ++h) {
                    if (g.merged[h] != h || !(g.mask[h] & m))
                        continue;
                    if (target == UINT32_MAX) {
                        target = h;
                        continue;
                    }
                    g.merged[h] = target;
                    g.mask[target] |= g.mask[h];
                    for (int i = 0; i < 3; ++i)
                        g.sum[3 * target + i] += g.sum[3 * h + i];
                }
            }
            if (target == UINT32_MAX) {
                target = g.add(m, n);
            } else {
                g.mask[target] |= m;
                for (int i = 0; i < 3; ++i)
                    g.sum[3 * target + i] += n[i];
            }
            g.of_corner.push_back(target);
        }
        g.point.assign(g.mask.size(), UINT32_MAX);
        for (uint32_t k = first; k < last; ++k) {
            const uint32_t r = g.root(g.of_corner[k - first]);
            if (g.point[r] == UINT32_MAX) {
                // The first group at a vertex keeps its index; the others are copies.
                uint32_t pt = uint32_t(v);
                if (k != first) {
                    pt = uint32_t(out.point_source.size());
                    out.point_source.push_back(uint32_t(v));
                    out.normals.insert(out.normals.end(), 3, 0.0f);
                }
                g.point[r] = pt;
                set_unit(&out.normals[3 * size_t(pt)], &g.sum[3 * r]);
            }
            out.corners[by_vertex[k]] = g.point[r];
        }
    }
}

}  // namespace lib3dsc
