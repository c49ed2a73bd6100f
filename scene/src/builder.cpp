// SPDX-License-Identifier: BSD-3-Clause
// The builder: the core's events into meshes, materials, lights, cameras and
// keyframer nodes (the contract is in scene.hpp, the class in builder.hpp).
#include "builder.hpp"
#include "values.hpp"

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

bool is_track(uint16_t id)
{
    return id >= LIB3DSC_CHUNK_POS_TRACK_TAG && id <= LIB3DSC_CHUNK_HIDE_TRACK_TAG;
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
    case LIB3DSC_EV_BEGIN: begin(*ev.chunk); form_begin(*ev.chunk); break;
    case LIB3DSC_EV_END: form_end(*ev.chunk); end(*ev.chunk); break;
    case LIB3DSC_EV_VALUE: value(*ev.chunk, ev.u.value); break;
    case LIB3DSC_EV_ARRAY: array(*ev.chunk, ev.u.array); break;
    case LIB3DSC_EV_WARNING: note(format_error(ev.u.warning)); break;
    case LIB3DSC_EV_RAW: break;
    }
    if (ev.type == LIB3DSC_EV_VALUE || ev.type == LIB3DSC_EV_ARRAY || ev.type == LIB3DSC_EV_RAW)
        form_event(ev);
    return LIB3DSC_CONTINUE;
}

void SceneBuilder::begin(const lib3dsc_chunk &c)
{
    if (!c.info && c.depth > 0)
        return;   // unknown, or known where it may not stand: kept whole (forms.cpp), not modelled
    switch (c.id) {
    case LIB3DSC_CHUNK_M3DMAGIC: case LIB3DSC_CHUNK_CMAGIC: case LIB3DSC_CHUNK_MLIBMAGIC:
        if (c.depth == 0)
            scene_.root = c.id == LIB3DSC_CHUNK_M3DMAGIC ? RootKind::model
                        : c.id == LIB3DSC_CHUNK_CMAGIC ? RootKind::project : RootKind::library;
        break;
    case LIB3DSC_CHUNK_NAMED_OBJECT:
        object_name_.clear();
        object_hidden_ = false;
        object_flags_ = ObjectFlags();
        object_made_ = Made::none;
        break;
    case LIB3DSC_CHUNK_OBJ_VIS_LOFTER: object_flags_.lofter_visible = true; break;
    case LIB3DSC_CHUNK_OBJ_DOESNT_CAST: object_flags_.no_cast = true; break;
    case LIB3DSC_CHUNK_OBJ_MATTE: object_flags_.matte = true; break;
    case LIB3DSC_CHUNK_OBJ_FAST: object_flags_.fast = true; break;
    case LIB3DSC_CHUNK_OBJ_PROCEDURAL: object_flags_.procedural = true; break;
    case LIB3DSC_CHUNK_OBJ_FROZEN: object_flags_.frozen = true; break;
    case LIB3DSC_CHUNK_OBJ_DONT_RCVSHADOW: object_flags_.no_receive = true; break;
    case LIB3DSC_CHUNK_DL_ATTENUATE: light_.attenuate = true; break;
    case LIB3DSC_CHUNK_DL_RAYSHADE: light_.ray_shade = true; break;
    case LIB3DSC_CHUNK_DL_SHADOWED: light_.shadowed = true; break;
    case LIB3DSC_CHUNK_DL_SEE_CONE: light_.see_cone = true; break;
    case LIB3DSC_CHUNK_DL_SPOT_RECTANGULAR: light_.rectangular = true; break;
    case LIB3DSC_CHUNK_DL_SPOT_OVERSHOOT: light_.overshoot = true; break;
    case LIB3DSC_CHUNK_CAM_SEE_CONE: camera_.see_cone = true; break;
    case LIB3DSC_CHUNK_MAT_SELF_ILLUM: material_.self_illum_flag = true; break;
    case LIB3DSC_CHUNK_MAT_DECAL: material_.decal = true; break;
    case LIB3DSC_CHUNK_MAT_ADDITIVE: material_.additive = true; break;
    case LIB3DSC_CHUNK_MAT_WIRE: material_.wire = true; break;
    case LIB3DSC_CHUNK_MAT_FACEMAP: material_.face_map = true; break;
    case LIB3DSC_CHUNK_MAT_XPFALLIN: material_.falloff_in = true; break;
    case LIB3DSC_CHUNK_MAT_PHONGSOFT: material_.soften = true; break;
    case LIB3DSC_CHUNK_MAT_WIREABS: material_.wire_absolute = true; break;
    case LIB3DSC_CHUNK_MAT_USE_XPFALL: material_.use_falloff = true; break;
    case LIB3DSC_CHUNK_MAT_USE_REFBLUR: material_.use_blur = true; break;
    case LIB3DSC_CHUNK_USE_BIT_MAP: scene_.background.use_bitmap = true; break;
    case LIB3DSC_CHUNK_USE_SOLID_BGND: scene_.background.use_solid = true; break;
    case LIB3DSC_CHUNK_USE_V_GRADIENT: scene_.background.use_gradient = true; break;
    case LIB3DSC_CHUNK_SOLID_BGND: scene_.background.has_solid = true; break;
    case LIB3DSC_CHUNK_AMBIENT_LIGHT: scene_.has_ambient = true; break;
    case LIB3DSC_CHUNK_USE_FOG: scene_.atmosphere.use_fog = true; break;
    case LIB3DSC_CHUNK_FOG_BGND: scene_.atmosphere.fog_background = true; break;
    case LIB3DSC_CHUNK_USE_LAYER_FOG: scene_.atmosphere.use_layer_fog = true; break;
    case LIB3DSC_CHUNK_USE_DISTANCE_CUE: scene_.atmosphere.use_distance_cue = true; break;
    case LIB3DSC_CHUNK_DCUE_BGND: scene_.atmosphere.cue_background = true; break;
    case LIB3DSC_CHUNK_RAYSHADE: scene_.shadows.ray_shade = true; break;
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
    if (!c.info && c.depth > 0)
        return;
    switch (c.id) {
    case LIB3DSC_CHUNK_NAMED_OBJECT:
        if (c.parent_id == LIB3DSC_CHUNK_MDATA)
            finish_object();
        break;
    case LIB3DSC_CHUNK_N_TRI_OBJECT:
        if (in_mesh_)
            finish_mesh();
        break;
    case LIB3DSC_CHUNK_N_DIRECT_LIGHT:
        if (in_light_) {
            scene_.lights.push_back(std::move(light_));
            object_made_ = Made::light;
        }
        in_light_ = false;
        break;
    case LIB3DSC_CHUNK_N_CAMERA:
        if (in_camera_) {
            scene_.cameras.push_back(std::move(camera_));
            object_made_ = Made::camera;
        }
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
    if (is_color_chunk(id)) {
        color(c, v);
        return;
    }
    if (is_percent_chunk(id)) {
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
        if (in_mesh_) {
            mesh_.stored.groups.push_back(group_material_);
            group_faces_.emplace_back();
        }
        break;
    case LIB3DSC_CHUNK_SMOOTH_GROUP:
        mesh_.has_smoothing = true;
        break;
    case LIB3DSC_CHUNK_POINT_FLAG_ARRAY:
        if (in_mesh_)
            mesh_.point_flags.assign(v.count, 0);
        break;
    case LIB3DSC_CHUNK_MESH_COLOR:
        if (in_mesh_) {
            mesh_.has_color = true;
            mesh_.color = v.u8;
        }
        break;
    case LIB3DSC_CHUNK_DL_LOCAL_SHADOW2:
        light_.has_local_shadow = true;
        light_.shadow_bias = v.shadow.bias;
        light_.shadow_filter = v.shadow.filter;
        light_.shadow_map_size = v.shadow.size;
        break;
    case LIB3DSC_CHUNK_DL_SPOT_PROJECTOR: light_.projector = v.str; break;
    case LIB3DSC_CHUNK_DL_EXCLUDE: light_.excludes.push_back(v.str); break;
    case LIB3DSC_CHUNK_DL_SPOT_ROLL: light_.spot_roll = v.f32; break;
    case LIB3DSC_CHUNK_DL_SPOT_ASPECT: light_.spot_aspect = v.f32; break;
    case LIB3DSC_CHUNK_DL_RAY_BIAS: light_.ray_bias = v.f32; break;
    case LIB3DSC_CHUNK_DL_INNER_RANGE: light_.inner_range = v.f32; break;
    case LIB3DSC_CHUNK_DL_OUTER_RANGE: light_.outer_range = v.f32; break;
    case LIB3DSC_CHUNK_MAT_WIRE_SIZE: material_.wire_size = v.f32; break;
    case LIB3DSC_CHUNK_MAT_MAP_TEXBLUR: if (in_map_) map_.blur = v.f32; break;
    case LIB3DSC_CHUNK_MAT_MAP_COL1: if (in_map_) std::copy(v.color_24, v.color_24 + 3, map_.tint_1.begin()); break;
    case LIB3DSC_CHUNK_MAT_MAP_COL2: if (in_map_) std::copy(v.color_24, v.color_24 + 3, map_.tint_2.begin()); break;
    case LIB3DSC_CHUNK_MAT_MAP_RCOL: if (in_map_) std::copy(v.color_24, v.color_24 + 3, map_.red_tint.begin()); break;
    case LIB3DSC_CHUNK_MAT_MAP_GCOL: if (in_map_) std::copy(v.color_24, v.color_24 + 3, map_.green_tint.begin()); break;
    case LIB3DSC_CHUNK_MAT_MAP_BCOL: if (in_map_) std::copy(v.color_24, v.color_24 + 3, map_.blue_tint.begin()); break;
    case LIB3DSC_CHUNK_BIT_MAP: scene_.background.bitmap = v.str; break;
    case LIB3DSC_CHUNK_V_GRADIENT:
        scene_.background.has_gradient = true;
        scene_.background.gradient_position = v.gradient;
        break;
    case LIB3DSC_CHUNK_FOG: {
        Atmosphere &a = scene_.atmosphere;
        a.has_fog = true;
        a.fog_near_plane = v.fog.near_plane;
        a.fog_near_density = v.fog.near_density;
        a.fog_far_plane = v.fog.far_plane;
        a.fog_far_density = v.fog.far_density;
        break;
    }
    case LIB3DSC_CHUNK_LAYER_FOG: {
        Atmosphere &a = scene_.atmosphere;
        a.has_layer_fog = true;
        a.layer_near_y = v.layer_fog.near_y;
        a.layer_far_y = v.layer_fog.far_y;
        a.layer_density = v.layer_fog.density;
        a.layer_flags = v.layer_fog.flags;
        break;
    }
    case LIB3DSC_CHUNK_DISTANCE_CUE: {
        Atmosphere &a = scene_.atmosphere;
        a.has_distance_cue = true;
        a.cue_near_plane = v.dcue.near_plane;
        a.cue_near_dim = v.dcue.near_dim;
        a.cue_far_plane = v.dcue.far_plane;
        a.cue_far_dim = v.dcue.far_dim;
        break;
    }
    case LIB3DSC_CHUNK_LO_SHADOW_BIAS: scene_.shadows.low_bias = v.f32; break;
    case LIB3DSC_CHUNK_HI_SHADOW_BIAS: scene_.shadows.high_bias = v.f32; break;
    case LIB3DSC_CHUNK_SHADOW_MAP_SIZE: scene_.shadows.map_size = v.u16; break;
    case LIB3DSC_CHUNK_SHADOW_SAMPLES: scene_.shadows.samples = v.u16; break;
    case LIB3DSC_CHUNK_SHADOW_RANGE: scene_.shadows.range = v.u32; break;
    case LIB3DSC_CHUNK_SHADOW_FILTER: scene_.shadows.filter = v.f32; break;
    case LIB3DSC_CHUNK_RAY_BIAS: scene_.shadows.ray_bias = v.f32; break;
    case LIB3DSC_CHUNK_O_CONSTS:
        scene_.has_o_consts = true;
        std::copy(v.vec, v.vec + 3, scene_.o_consts.begin());
        break;
    case LIB3DSC_CHUNK_KFHDR:
        scene_.keyframer.has_header = true;
        scene_.keyframer.header_revision = v.kfhdr.revision;
        scene_.keyframer.header_name = v.kfhdr.name;
        scene_.keyframer.header_length = v.kfhdr.anim_length;
        break;
    case LIB3DSC_CHUNK_MORPH_SMOOTH: if (in_node_) node_.morph_smooth = v.f32; break;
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
        camera_.has_ranges = true;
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
        if (in_track_ && id == track_.chunk_id) {
            track_.flags = v.track.flags;
            track_.header_words = {{v.track.unknown[0], v.track.unknown[1]}};
        }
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
    case LIB3DSC_CHUNK_MAT_SHIN3PCT: material_.shininess_3 = f; break;
    case LIB3DSC_CHUNK_MAT_XPFALL: material_.transparency_falloff = f; break;
    case LIB3DSC_CHUNK_MAT_REFBLUR: material_.reflection_blur = f; break;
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
    case LIB3DSC_CHUNK_POINT_FLAG_ARRAY:
        copy_batch(mesh_.point_flags, 1, a, a.data.u16);
        break;
    case LIB3DSC_CHUNK_MSH_MAT_GROUP:
        if (!group_faces_.empty())
            group_faces_.back().insert(group_faces_.back().end(), a.data.u16, a.data.u16 + a.count);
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
    group_faces_.clear();
}

// Keep only what arrived whole and consistent; a damaged file must not
// hand out faces that point past the vertices.
void SceneBuilder::finish_mesh()
{
    in_mesh_ = false;
    Mesh &m = mesh_;
    m.index = scene_.mesh_count++;
    m.hidden = object_hidden_;
    m.object = object_flags_;
    static_cast<ObjectForm &>(m.stored) = object_form_;   // completed at the object's end
    object_made_ = Made::mesh;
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
    if (kept == m.faces.size())
        keep_irregular_groups(m);
    group_faces_.clear();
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

// The face lists as stored, when write_scene's form (each list's faces
// rising, each face in one list) would not give them back.
void SceneBuilder::keep_irregular_groups(Mesh &m)
{
    std::vector<uint8_t> listed(m.faces.size(), 0);
    bool irregular = false;
    for (const std::vector<uint16_t> &list : group_faces_)
        for (size_t i = 0; i < list.size() && !irregular; ++i) {
            irregular = (i > 0 && list[i] <= list[i - 1]) || list[i] >= listed.size() || listed[list[i]];
            if (!irregular)
                listed[list[i]] = 1;
        }
    if (irregular)
        m.stored.group_faces = group_faces_;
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
