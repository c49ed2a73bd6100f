// SPDX-License-Identifier: BSD-3-Clause
// The builder: the core's events into meshes, materials, lights, cameras and
// keyframer nodes (the contract is in scene.hpp, the class in builder.hpp).
#include "builder.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace lib3dsc::detail {

static_assert(sizeof(Face) == 8, "Face mirrors the file's four words");

std::string format_error(const lib3dsc_error &e)
{
    char buf[256];
    lib3dsc_format_error(&e, buf, sizeof buf);
    return buf;
}

namespace {
constexpr size_t kMaxWarnings = 100;

bool is_color(uint16_t id)
{
    return id == LIB3DSC_CHUNK_COLOR_F || id == LIB3DSC_CHUNK_COLOR_24 ||
           id == LIB3DSC_CHUNK_LIN_COLOR_F || id == LIB3DSC_CHUNK_LIN_COLOR_24;
}

bool is_track(uint16_t id)
{
    return id >= LIB3DSC_CHUNK_POS_TRACK_TAG && id <= LIB3DSC_CHUNK_HIDE_TRACK_TAG;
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
}  // namespace

lib3dsc_action SceneBuilder::on_event(void *user, const lib3dsc_event *ev)
{
    SceneBuilder *self = static_cast<SceneBuilder *>(user);
    try {
        return self->handle(*ev);
    } catch (...) {
        self->failure_ = std::current_exception();  // rethrown after the parse
        return LIB3DSC_STOP;
    }
}

lib3dsc_action SceneBuilder::handle(const lib3dsc_event &ev)
{
    switch (ev.type) {
    case LIB3DSC_EV_BEGIN: begin(*ev.chunk); break;
    case LIB3DSC_EV_END: end(*ev.chunk); break;
    case LIB3DSC_EV_VALUE: value(*ev.chunk, ev.u.value); break;
    case LIB3DSC_EV_ARRAY: array(*ev.chunk, ev.u.array); break;
    case LIB3DSC_EV_WARNING: note(format_error(ev.u.warning)); break;
    case LIB3DSC_EV_RAW: break;
    }
    return LIB3DSC_CONTINUE;
}

void SceneBuilder::begin(const lib3dsc_chunk &c)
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
        node_ = KeyframerNode();
        node_.chunk_id = c.id;
        break;
    default:
        if (in_node_ && is_track(c.id)) {
            in_track_ = true;
            track_ = Track();
            track_.chunk_id = c.id;
            break;
        }
        if (in_material_ && c.parent_id == LIB3DSC_CHUNK_MAT_ENTRY && map_kind_name(c.id)) {
            in_map_ = true;
            map_ = MapInfo();
            map_.chunk_id = c.id;
            map_.kind = map_kind_name(c.id);
        }
        break;
    }
}

void SceneBuilder::end(const lib3dsc_chunk &c)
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
            finish_node();
        in_node_ = false;
        in_track_ = false;
        break;
    default:
        if (in_track_ && c.id == track_.chunk_id) {
            node_.tracks.push_back(std::move(track_));
            in_track_ = false;
            break;
        }
        if (in_map_ && c.id == map_.chunk_id && c.parent_id == LIB3DSC_CHUNK_MAT_ENTRY) {
            material_.maps.push_back(std::move(map_));
            in_map_ = false;
        }
        break;
    }
}

void SceneBuilder::value(const lib3dsc_chunk &c, const lib3dsc_value &v)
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
        scene_.has_frames = scene_.keyframer.has_segment = true;
        scene_.frame_start = scene_.keyframer.segment_start = v.kfseg.start;
        scene_.frame_end = scene_.keyframer.segment_end = v.kfseg.end;
        break;
    case LIB3DSC_CHUNK_KFCURTIME:
        scene_.keyframer.has_current_frame = true;
        scene_.keyframer.current_frame_raw = v.u32;
        break;
    case LIB3DSC_CHUNK_NODE_HDR:
        node_.name = v.node_hdr.name;
        node_.flags1 = v.node_hdr.flags1;
        node_.flags2 = v.node_hdr.flags2;
        node_.parent = v.node_hdr.parent;
        break;
    case LIB3DSC_CHUNK_INSTANCE_NAME: node_.instance = v.str; break;
    case LIB3DSC_CHUNK_NODE_ID: node_.id = v.u16; break;
    case LIB3DSC_CHUNK_PIVOT: std::copy(v.vec, v.vec + 3, node_.pivot.begin()); break;
    case LIB3DSC_CHUNK_BOUNDBOX:
        if (in_node_) {
            node_.has_bbox = true;
            std::copy(v.box, v.box + 6, node_.bbox.begin());
        }
        break;
    default:
        if (in_track_ && id == track_.chunk_id)
            track_.flags = v.track.flags;
        break;
    }
}

// The "as edited" colour wins over the linear one, whatever their order.
void SceneBuilder::color(const lib3dsc_chunk &c, const lib3dsc_value &v)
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

void SceneBuilder::percent(const lib3dsc_chunk &c, const lib3dsc_value &v)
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

void SceneBuilder::array(const lib3dsc_chunk &c, const lib3dsc_array &a)
{
    if (in_track_ && c.id == track_.chunk_id) {
        for (uint32_t i = 0; i < a.count; ++i)
            track_.keys.push_back(Key::from_core(a.data.keys[i]));
        return;
    }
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

void SceneBuilder::note(std::string text)
{
    ++scene_.warning_count;
    if (scene_.warnings.size() < kMaxWarnings)
        scene_.warnings.push_back(std::move(text));
}

void SceneBuilder::start_mesh()
{
    in_mesh_ = true;
    recycle_mesh();
    mesh_.name = object_name_;
    points_filled_ = uvs_filled_ = faces_filled_ = 0;
    group_material_ = -1;
}

// Keep only what arrived whole and consistent; a damaged file must not
// hand out faces that point past the vertices.
void SceneBuilder::finish_mesh()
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
    if (opt_.on_mesh) {
        opt_.on_mesh(m);
        recycle_mesh();
    } else {
        scene_.meshes.push_back(std::move(m));
        mesh_ = Mesh();
    }
}

// The next mesh starts with this one's buffers (what on_mesh left of them):
// fresh ones per object would be paged in again, object after object.
void SceneBuilder::recycle_mesh()
{
    Mesh next;
    next.points.swap(mesh_.points);
    next.uvs.swap(mesh_.uvs);
    next.faces.swap(mesh_.faces);
    next.smoothing.swap(mesh_.smoothing);
    next.face_material.swap(mesh_.face_material);
    next.points.clear();
    next.uvs.clear();
    next.faces.clear();
    next.smoothing.clear();
    next.face_material.clear();
    mesh_ = std::move(next);
}

// The keyframer keeps the whole node; Scene::nodes its older, track-less view.
void SceneBuilder::finish_node()
{
    Node n;
    n.chunk_id = node_.chunk_id;
    n.id = node_.id;
    n.parent = node_.parent == 0xFFFF ? -1 : int32_t(node_.parent);
    n.name = node_.name;
    n.instance = node_.instance;
    n.flags1 = node_.flags1;
    n.flags2 = node_.flags2;
    n.pivot = node_.pivot;
    scene_.nodes.push_back(std::move(n));
    scene_.keyframer.nodes.push_back(std::move(node_));
}

int32_t SceneBuilder::material_index(const char *name)
{
    int found = scene_.find_material(name);
    if (found >= 0)
        return found;
    Material placeholder;
    placeholder.name = name;
    scene_.materials.push_back(std::move(placeholder));
    return int32_t(scene_.materials.size() - 1);
}

void SceneBuilder::commit_material()
{
    for (Material &m : scene_.materials)
        if (!m.defined && m.name == material_.name) {
            m = std::move(material_);
            return;
        }
    scene_.materials.push_back(std::move(material_));
}

}  // namespace lib3dsc::detail
