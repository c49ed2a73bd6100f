// SPDX-License-Identifier: BSD-3-Clause
// The builder's record of how the file stored what the model holds (the
// contract is in chunk.hpp): each modelled container's sub-chunk order, the
// chunks it does not name kept whole, the form of each colour and percent.
#include "builder.hpp"
#include "values.hpp"

#include <algorithm>
#include <cstring>

namespace lib3dsc::detail {

namespace {

bool is_node(uint16_t id)
{
    return id >= LIB3DSC_CHUNK_AMBIENT_NODE_TAG && id <= LIB3DSC_CHUNK_SPOTLIGHT_NODE_TAG;
}

bool is_root(uint16_t id)
{
    return id == LIB3DSC_CHUNK_M3DMAGIC || id == LIB3DSC_CHUNK_CMAGIC || id == LIB3DSC_CHUNK_MLIBMAGIC;
}

bool in_range(uint16_t id, uint16_t first, uint16_t last)
{
    return id >= first && id <= last;
}

// The chunks of a light the model names (in N_DIRECT_LIGHT and DL_SPOTLIGHT).
bool light_field(uint16_t id)
{
    switch (id) {
    case LIB3DSC_CHUNK_DL_OFF: case LIB3DSC_CHUNK_DL_ATTENUATE: case LIB3DSC_CHUNK_DL_RAYSHADE:
    case LIB3DSC_CHUNK_DL_SHADOWED: case LIB3DSC_CHUNK_DL_LOCAL_SHADOW2: case LIB3DSC_CHUNK_DL_SEE_CONE:
    case LIB3DSC_CHUNK_DL_SPOT_RECTANGULAR: case LIB3DSC_CHUNK_DL_SPOT_OVERSHOOT:
    case LIB3DSC_CHUNK_DL_SPOT_PROJECTOR: case LIB3DSC_CHUNK_DL_EXCLUDE: case LIB3DSC_CHUNK_DL_SPOT_ROLL:
    case LIB3DSC_CHUNK_DL_SPOT_ASPECT: case LIB3DSC_CHUNK_DL_RAY_BIAS: case LIB3DSC_CHUNK_DL_INNER_RANGE:
    case LIB3DSC_CHUNK_DL_OUTER_RANGE: case LIB3DSC_CHUNK_DL_MULTIPLIER:
        return true;
    default:
        return false;
    }
}

// Whether the model names chunk id inside parent (else it is kept whole).
// Colour and percent chunks never are: their holder settles them at its end.
bool modelled(uint16_t parent, uint16_t id)
{
    if (is_root(parent))
        return id == LIB3DSC_CHUNK_M3D_VERSION || id == LIB3DSC_CHUNK_MDATA || id == LIB3DSC_CHUNK_KFDATA ||
               (parent == LIB3DSC_CHUNK_MLIBMAGIC && (id == LIB3DSC_CHUNK_MAT_ENTRY || id == LIB3DSC_CHUNK_MESH_VERSION));
    if (map_kind_name(parent))
        return id == LIB3DSC_CHUNK_MAT_MAPNAME || in_range(id, LIB3DSC_CHUNK_MAT_MAP_TILING, LIB3DSC_CHUNK_MAT_MAP_BCOL);
    switch (parent) {
    case LIB3DSC_CHUNK_MDATA:
        switch (id) {
        case LIB3DSC_CHUNK_MESH_VERSION: case LIB3DSC_CHUNK_MASTER_SCALE: case LIB3DSC_CHUNK_BIT_MAP:
        case LIB3DSC_CHUNK_USE_BIT_MAP: case LIB3DSC_CHUNK_SOLID_BGND: case LIB3DSC_CHUNK_USE_SOLID_BGND:
        case LIB3DSC_CHUNK_V_GRADIENT: case LIB3DSC_CHUNK_USE_V_GRADIENT: case LIB3DSC_CHUNK_O_CONSTS:
        case LIB3DSC_CHUNK_AMBIENT_LIGHT: case LIB3DSC_CHUNK_FOG: case LIB3DSC_CHUNK_USE_FOG:
        case LIB3DSC_CHUNK_DISTANCE_CUE: case LIB3DSC_CHUNK_USE_DISTANCE_CUE: case LIB3DSC_CHUNK_LAYER_FOG:
        case LIB3DSC_CHUNK_USE_LAYER_FOG: case LIB3DSC_CHUNK_NAMED_OBJECT: case LIB3DSC_CHUNK_MAT_ENTRY:
            return true;
        default:
            return in_range(id, LIB3DSC_CHUNK_LO_SHADOW_BIAS, LIB3DSC_CHUNK_RAYSHADE);
        }
    case LIB3DSC_CHUNK_KFDATA:
        return id == LIB3DSC_CHUNK_KFHDR || id == LIB3DSC_CHUNK_KFSEG || id == LIB3DSC_CHUNK_KFCURTIME || is_node(id);
    case LIB3DSC_CHUNK_NAMED_OBJECT:
        return in_range(id, LIB3DSC_CHUNK_OBJ_HIDDEN, LIB3DSC_CHUNK_OBJ_DONT_RCVSHADOW) ||
               id == LIB3DSC_CHUNK_N_TRI_OBJECT || id == LIB3DSC_CHUNK_N_DIRECT_LIGHT || id == LIB3DSC_CHUNK_N_CAMERA;
    case LIB3DSC_CHUNK_N_TRI_OBJECT:
        return id == LIB3DSC_CHUNK_POINT_ARRAY || id == LIB3DSC_CHUNK_POINT_FLAG_ARRAY ||
               id == LIB3DSC_CHUNK_FACE_ARRAY || id == LIB3DSC_CHUNK_TEX_VERTS || id == LIB3DSC_CHUNK_MESH_MATRIX ||
               id == LIB3DSC_CHUNK_MESH_COLOR;
    case LIB3DSC_CHUNK_FACE_ARRAY:
        return id == LIB3DSC_CHUNK_MSH_MAT_GROUP || id == LIB3DSC_CHUNK_SMOOTH_GROUP;
    case LIB3DSC_CHUNK_N_DIRECT_LIGHT:
        return id == LIB3DSC_CHUNK_DL_SPOTLIGHT || light_field(id);
    case LIB3DSC_CHUNK_DL_SPOTLIGHT:
        return light_field(id);
    case LIB3DSC_CHUNK_N_CAMERA:
        return id == LIB3DSC_CHUNK_CAM_SEE_CONE || id == LIB3DSC_CHUNK_CAM_RANGES;
    case LIB3DSC_CHUNK_MAT_ENTRY:
        return id == LIB3DSC_CHUNK_MAT_NAME || in_range(id, LIB3DSC_CHUNK_MAT_AMBIENT, LIB3DSC_CHUNK_MAT_REFBLUR) ||
               in_range(id, LIB3DSC_CHUNK_MAT_SELF_ILLUM, LIB3DSC_CHUNK_MAT_WIREABS) ||
               id == LIB3DSC_CHUNK_MAT_SHADING || id == LIB3DSC_CHUNK_MAT_USE_XPFALL ||
               id == LIB3DSC_CHUNK_MAT_USE_REFBLUR || map_kind_name(id) != nullptr;
    case LIB3DSC_CHUNK_FOG:
        return id == LIB3DSC_CHUNK_FOG_BGND;
    case LIB3DSC_CHUNK_DISTANCE_CUE:
        return id == LIB3DSC_CHUNK_DCUE_BGND;
    default:
        if (is_node(parent))
            return id == LIB3DSC_CHUNK_NODE_HDR || id == LIB3DSC_CHUNK_INSTANCE_NAME ||
                   in_range(id, LIB3DSC_CHUNK_PIVOT, LIB3DSC_CHUNK_MORPH_SMOOTH) ||
                   in_range(id, LIB3DSC_CHUNK_POS_TRACK_TAG, LIB3DSC_CHUNK_HIDE_TRACK_TAG) ||
                   id == LIB3DSC_CHUNK_NODE_ID;
        return false;
    }
}

// Which chunk ids of a holder are its values: colours or percents.
bool holds_percent(uint16_t holder)
{
    return map_kind_name(holder) != nullptr ||
           in_range(holder, LIB3DSC_CHUNK_MAT_SHININESS, LIB3DSC_CHUNK_MAT_REFBLUR) ||
           holder == LIB3DSC_CHUNK_MAT_SELF_ILPCT;
}

// The value with every byte its layout does not use zeroed (the parser's
// union keeps whatever an earlier chunk left there), so kept Chunks of equal
// chunks compare equal byte for byte.
lib3dsc_value clean_value(uint16_t id, const lib3dsc_value &in)
{
    lib3dsc_value v;
    std::memset(&v, 0, sizeof v);
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    switch (info ? info->layout : 0) {
    case LIB3DSC_LAYOUT_U8: v.u8 = in.u8; break;
    case LIB3DSC_LAYOUT_U16: v.u16 = in.u16; break;
    case LIB3DSC_LAYOUT_U32: v.u32 = in.u32; break;
    case LIB3DSC_LAYOUT_FLOAT: case LIB3DSC_LAYOUT_GRADIENT: v.f32 = in.f32; break;
    case LIB3DSC_LAYOUT_DOUBLE: v.f64 = in.f64; break;
    case LIB3DSC_LAYOUT_COLOR_F: case LIB3DSC_LAYOUT_VECTOR: case LIB3DSC_LAYOUT_LIGHT:
        std::memcpy(v.vec, in.vec, sizeof v.vec);
        break;
    case LIB3DSC_LAYOUT_COLOR_24: std::memcpy(v.color_24, in.color_24, 3); break;
    case LIB3DSC_LAYOUT_RANGE: std::memcpy(v.range, in.range, sizeof v.range); break;
    case LIB3DSC_LAYOUT_BOX: std::memcpy(v.box, in.box, sizeof v.box); break;
    case LIB3DSC_LAYOUT_MATRIX: std::memcpy(v.matrix, in.matrix, sizeof v.matrix); break;
    case LIB3DSC_LAYOUT_FOG: case LIB3DSC_LAYOUT_DCUE: std::memcpy(&v.fog, &in.fog, sizeof v.fog); break;
    case LIB3DSC_LAYOUT_LAYER_FOG: std::memcpy(&v.layer_fog, &in.layer_fog, sizeof v.layer_fog); break;
    case LIB3DSC_LAYOUT_SPOTLIGHT: std::memcpy(&v.spot, &in.spot, sizeof v.spot); break;
    case LIB3DSC_LAYOUT_CAMERA: std::memcpy(&v.camera, &in.camera, sizeof v.camera); break;
    case LIB3DSC_LAYOUT_LOCAL_SHADOW:
        v.shadow.bias = in.shadow.bias;
        v.shadow.filter = in.shadow.filter;
        v.shadow.size = in.shadow.size;
        break;
    case LIB3DSC_LAYOUT_VIEW_LAYOUT: std::memcpy(v.view_layout, in.view_layout, sizeof v.view_layout); break;
    case LIB3DSC_LAYOUT_VIEW_SIZE: std::memcpy(&v.view_size, &in.view_size, sizeof v.view_size); break;
    case LIB3DSC_LAYOUT_VIEW_DATA: {
        const auto &a = in.view_data;
        auto &b = v.view_data;
        b.flags = a.flags, b.axis_lock = a.axis_lock, b.x = a.x, b.y = a.y, b.w = a.w, b.h = a.h;
        b.type = a.type, b.zoom = a.zoom, b.horiz_angle = a.horiz_angle, b.vert_angle = a.vert_angle;
        std::memcpy(b.center, a.center, sizeof b.center);
        std::memcpy(b.camera, a.camera, sizeof b.camera);
        break;
    }
    case LIB3DSC_LAYOUT_VIEW_STD: std::memcpy(&v.view_std, &in.view_std, sizeof v.view_std); break;
    case LIB3DSC_LAYOUT_VIEW_USER: std::memcpy(&v.view_user, &in.view_user, sizeof v.view_user); break;
    case LIB3DSC_LAYOUT_TEXINFO: {
        const auto &a = in.texinfo;
        auto &b = v.texinfo;
        b.map_type = a.map_type;
        std::memcpy(b.tile, a.tile, sizeof b.tile);
        std::memcpy(b.pos, a.pos, sizeof b.pos);
        b.scale = a.scale;
        std::memcpy(b.matrix, a.matrix, sizeof b.matrix);
        std::memcpy(b.planar_size, a.planar_size, sizeof b.planar_size);
        b.cylinder_height = a.cylinder_height;
        break;
    }
    case LIB3DSC_LAYOUT_ACUBIC: std::memcpy(&v.acubic, &in.acubic, sizeof v.acubic); break;
    case LIB3DSC_LAYOUT_KFHDR:
        v.kfhdr.revision = in.kfhdr.revision;
        v.kfhdr.anim_length = in.kfhdr.anim_length;
        break;
    case LIB3DSC_LAYOUT_KFSEG: v.kfseg = in.kfseg; break;
    case LIB3DSC_LAYOUT_NODE_HDR:
        v.node_hdr.flags1 = in.node_hdr.flags1;
        v.node_hdr.flags2 = in.node_hdr.flags2;
        v.node_hdr.parent = in.node_hdr.parent;
        break;
    case LIB3DSC_LAYOUT_MAT_GROUP: v.mat_group.count = in.mat_group.count; break;
    case LIB3DSC_LAYOUT_TRACK:
        v.track.flags = in.track.flags;
        v.track.unknown[0] = in.track.unknown[0];
        v.track.unknown[1] = in.track.unknown[1];
        v.track.count = in.track.count;
        break;
    case LIB3DSC_LAYOUT_POINT_ARRAY: case LIB3DSC_LAYOUT_POINT_FLAGS: case LIB3DSC_LAYOUT_FACE_ARRAY:
    case LIB3DSC_LAYOUT_TEX_VERTS: case LIB3DSC_LAYOUT_SMOOTH_GROUP:
        v.count = in.count;
        break;
    default: break;   // strings only (STRZ, NAMED, BOXMAP): kept in Chunk::strings
    }
    return v;
}

}  // namespace

void SceneBuilder::open_container(const lib3dsc_chunk &c, Frame &f)
{
    const uint16_t id = c.id;
    if (c.depth == 0) {
        f.form = &scene_.stored.root;
        return;
    }
    if (map_kind_name(id) && in_material_) {
        f.holder = &map_.stored;
        return;
    }
    Material::Form &mf = material_.stored;
    switch (id) {
    case LIB3DSC_CHUNK_MDATA: f.form = &scene_.stored.mdata; return;
    case LIB3DSC_CHUNK_KFDATA: f.form = &scene_.keyframer.stored; return;
    case LIB3DSC_CHUNK_NAMED_OBJECT:
        object_form_ = ObjectForm();
        object_form_.position = objects_seen_++;
        f.form = &object_form_.object;
        return;
    case LIB3DSC_CHUNK_N_TRI_OBJECT: f.form = &mesh_.stored.mesh; return;
    case LIB3DSC_CHUNK_FACE_ARRAY: f.form = &mesh_.stored.faces; return;
    case LIB3DSC_CHUNK_N_DIRECT_LIGHT: f.holder = &light_.stored.light; return;
    case LIB3DSC_CHUNK_DL_SPOTLIGHT: f.form = &light_.stored.spot; return;
    case LIB3DSC_CHUNK_N_CAMERA: f.form = &camera_.stored.camera; return;
    case LIB3DSC_CHUNK_MAT_ENTRY: f.form = &mf.entry; return;
    case LIB3DSC_CHUNK_MAT_AMBIENT: f.holder = &mf.ambient; return;
    case LIB3DSC_CHUNK_MAT_DIFFUSE: f.holder = &mf.diffuse; return;
    case LIB3DSC_CHUNK_MAT_SPECULAR: f.holder = &mf.specular; return;
    case LIB3DSC_CHUNK_MAT_SHININESS: f.holder = &mf.shininess; return;
    case LIB3DSC_CHUNK_MAT_SHIN2PCT: f.holder = &mf.shininess_strength; return;
    case LIB3DSC_CHUNK_MAT_SHIN3PCT: f.holder = &mf.shininess_3; return;
    case LIB3DSC_CHUNK_MAT_TRANSPARENCY: f.holder = &mf.transparency; return;
    case LIB3DSC_CHUNK_MAT_XPFALL: f.holder = &mf.transparency_falloff; return;
    case LIB3DSC_CHUNK_MAT_REFBLUR: f.holder = &mf.reflection_blur; return;
    case LIB3DSC_CHUNK_MAT_SELF_ILPCT: f.holder = &mf.self_illum; return;
    case LIB3DSC_CHUNK_AMBIENT_LIGHT: f.holder = &scene_.stored.ambient; return;
    case LIB3DSC_CHUNK_SOLID_BGND: f.holder = &scene_.stored.solid; return;
    case LIB3DSC_CHUNK_V_GRADIENT: f.holder = &scene_.stored.gradient; return;
    case LIB3DSC_CHUNK_FOG: f.holder = &scene_.stored.fog; return;
    case LIB3DSC_CHUNK_LAYER_FOG: f.holder = &scene_.stored.layer_fog; return;
    case LIB3DSC_CHUNK_DISTANCE_CUE: f.form = &scene_.stored.distance_cue; return;
    default:
        if (is_node(id))
            f.form = &node_.stored;
        return;
    }
}

void SceneBuilder::form_begin(const lib3dsc_chunk &c)
{
    Frame f;
    f.id = c.id;
    if (frames_.empty()) {
        open_container(c, f);
    } else {
        Frame &parent = frames_.back();
        ChunkForm *pf = parent.holder ? &parent.holder->chunks : parent.form;
        if (parent.capture) {
            parent.capture->children.emplace_back();
            f.capture = &parent.capture->children.back();
        } else if (pf) {
            pf->order.push_back(c.id);
            const bool beside_faces = parent.id == LIB3DSC_CHUNK_N_TRI_OBJECT && c.info &&
                                      (c.id == LIB3DSC_CHUNK_SMOOTH_GROUP || c.id == LIB3DSC_CHUNK_MSH_MAT_GROUP);
            if (c.info && modelled(parent.id, c.id)) {
                open_container(c, f);
            } else if (beside_faces) {
                // the exporter dialect: the mesh's own list, written back inside its face array
            } else {
                pf->extras.emplace_back();
                f.capture = &pf->extras.back();
            }
        }
        if (f.capture)
            f.capture->id = c.id;
    }
    if (f.holder)
        *f.holder = HolderForm();
    else if (f.form && c.id != LIB3DSC_CHUNK_NAMED_OBJECT)
        *f.form = ChunkForm();
    frames_.push_back(f);
}

void SceneBuilder::form_event(const lib3dsc_event &ev)
{
    if (frames_.empty() || !frames_.back().capture)
        return;
    Chunk &k = *frames_.back().capture;
    switch (ev.type) {
    case LIB3DSC_EV_VALUE: {
        k.has_value = true;
        lib3dsc_value v = ev.u.value;
        for (const char **s : string_members(k.id, v))
            k.strings.emplace_back(*s ? *s : "");
        k.value = clean_value(k.id, v);
        break;
    }
    case LIB3DSC_EV_ARRAY: {
        // what arrived (a damaged chunk's count may promise more)
        const lib3dsc_array &a = ev.u.array;
        k.element_count += a.count;
        if (lib3dsc_chunk_lookup(k.id)->layout == LIB3DSC_LAYOUT_TRACK) {
            for (uint32_t i = 0; i < a.count; ++i)
                k.keys.push_back(Key::from_core(a.data.keys[i]));
            break;
        }
        const uint8_t *p = static_cast<const uint8_t *>(static_cast<const void *>(a.data.u16));
        k.elements.insert(k.elements.end(), p, p + size_t(a.count) * element_bytes(k.id));
        break;
    }
    case LIB3DSC_EV_RAW:
        k.raw.insert(k.raw.end(), ev.u.raw.bytes, ev.u.raw.bytes + ev.u.raw.size);
        break;
    default: break;
    }
}

void SceneBuilder::form_end(const lib3dsc_chunk &c)
{
    if (frames_.empty())
        return;
    Frame f = frames_.back();
    frames_.pop_back();
    if (f.holder)
        settle(c.id, *f.holder);
}

// A holder's values are its colour chunks (the "as edited" ones when it has
// any, else the linear ones) or its percent chunks; a single value is the
// last of them, as the builder's colour and percent rules take it.  The
// others stay Chunks.
void SceneBuilder::settle(uint16_t id, HolderForm &h)
{
    const bool percent = holds_percent(id);
    std::vector<size_t> slot_of_extra;
    size_t extra = 0;
    for (size_t i = 0; i < h.chunks.order.size() && extra < h.chunks.extras.size(); ++i)
        if (!modelled(id, h.chunks.order[i]) && h.chunks.order[i] == h.chunks.extras[extra].id) {
            slot_of_extra.push_back(i);
            ++extra;
        }
    bool any_edited = false;
    for (size_t e = 0; e < slot_of_extra.size(); ++e)
        any_edited = any_edited || (h.chunks.extras[e].has_value && is_edited_color(h.chunks.extras[e].id));
    std::vector<size_t> picks;
    for (size_t e = 0; e < slot_of_extra.size(); ++e) {
        const Chunk &k = h.chunks.extras[e];
        bool candidate = k.has_value && (percent ? is_percent_chunk(k.id)
                                                 : is_color_chunk(k.id) && (!any_edited || is_edited_color(k.id)));
        if (candidate)
            picks.push_back(e);
    }
    if (id == LIB3DSC_CHUNK_V_GRADIENT) {
        if (picks.size() > 3)
            picks.resize(3);
    } else if (picks.size() > 1) {
        picks.erase(picks.begin(), picks.end() - 1);
    }
    for (size_t e : picks) {
        const Chunk &k = h.chunks.extras[e];
        ValueForm v;
        v.chunk_id = k.id;
        v.slot = uint32_t(slot_of_extra[e]);
        v.stored = stored_value(k.id, k.value);
        h.values.push_back(v);
    }
    // The scene's own holders take their values here (materials' and
    // lights' come from the builder's colour and percent rules).
    Background &bg = scene_.background;
    Atmosphere &at = scene_.atmosphere;
    for (size_t n = 0; n < picks.size(); ++n) {
        const Chunk &k = h.chunks.extras[picks[n]];
        Rgb rgb = is_color_chunk(k.id) ? to_rgb(k.id, k.value) : Rgb{{0, 0, 0}};
        switch (id) {
        case LIB3DSC_CHUNK_AMBIENT_LIGHT: scene_.ambient = rgb; break;
        case LIB3DSC_CHUNK_SOLID_BGND: bg.solid = rgb; break;
        case LIB3DSC_CHUNK_V_GRADIENT: bg.gradient[n] = rgb; break;
        case LIB3DSC_CHUNK_FOG: at.fog_color = rgb; break;
        case LIB3DSC_CHUNK_LAYER_FOG: at.layer_color = rgb; break;
        default: break;
        }
    }
    for (auto it = picks.rbegin(); it != picks.rend(); ++it)
        h.chunks.extras.erase(h.chunks.extras.begin() + std::ptrdiff_t(*it));
}

// The object's flags and form, to the mesh, light or camera it held.
template <class T>
void SceneBuilder::adopt_object(T &held)
{
    held.hidden = object_hidden_;
    held.object = object_flags_;
    static_cast<ObjectForm &>(held.stored) = object_form_;
}

// A NAMED_OBJECT's end: its flags and form go to the mesh, light or camera
// it held, or it is kept whole.
void SceneBuilder::finish_object()
{
    switch (object_made_) {
    case Made::mesh:
        // flags after the N_TRI_OBJECT count too (a mesh given to on_mesh has gone)
        if (!opt_.on_mesh && !scene_.meshes.empty())
            adopt_object(scene_.meshes.back());
        break;
    case Made::light: adopt_object(scene_.lights.back()); break;
    case Made::camera: adopt_object(scene_.cameras.back()); break;
    case Made::none: {
        OtherObject o;
        o.position = object_form_.position;
        o.chunk.id = LIB3DSC_CHUNK_NAMED_OBJECT;
        o.chunk.has_value = true;
        std::memset(&o.chunk.value, 0, sizeof o.chunk.value);   // its one field is the name, in strings
        o.chunk.strings.push_back(object_name_);
        size_t extra = 0;
        for (uint16_t id : object_form_.object.order) {
            if (in_range(id, LIB3DSC_CHUNK_OBJ_HIDDEN, LIB3DSC_CHUNK_OBJ_DONT_RCVSHADOW) &&
                (extra >= object_form_.object.extras.size() || object_form_.object.extras[extra].id != id)) {
                Chunk flag;
                flag.id = id;
                o.chunk.children.push_back(flag);
            } else if (extra < object_form_.object.extras.size()) {
                o.chunk.children.push_back(std::move(object_form_.object.extras[extra++]));
            }
        }
        scene_.other_objects.push_back(std::move(o));
        break;
    }
    }
    object_made_ = Made::none;
}

}  // namespace lib3dsc::detail
