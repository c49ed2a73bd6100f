/* SPDX-License-Identifier: BSD-3-Clause */
/* The chunk table and the placement checks, generated from chunks.h:
 * LIB3DSC_CHUNK_LIST, LIB3DSC_MAP_LIST and the parent lists, less what the
 * profile leaves out (internal.h). */
#include "internal.h"

/* The chunks the profile keeps, each as X(name, id, layout, parents). */
#define KEEP_CHUNK(name, id, layout, parents) LIB3DSC__IF_KEPT(CHUNK, name, X_KEPT)(name, id, layout, parents)
#define KEPT_CHUNKS() LIB3DSC_CHUNK_LIST(KEEP_CHUNK)

enum {
#define X_KEPT(name, id, layout, parents) LIB3DSC_IDX_##name,
    KEPT_CHUNKS()
#undef X_KEPT
    LIB3DSC_IDX_COUNT_
};

#ifdef LIB3DSC_NO_NAMES
/* the id in hex: "0x4D4D" + 2 */
#define ENTRY_NAME(name, id) (&#id[2])
#else
#define ENTRY_NAME(name, id) #name
#endif

static const lib3dsc_chunk_info lib3dsc__table[] = {
#define X_KEPT(name, id, layout, parents) \
    { id, LIB3DSC_LAYOUT_##layout, LIB3DSC_PARENTS_##parents, ENTRY_NAME(name, id) },
    KEPT_CHUNKS()
#undef X_KEPT
};

/* Every chunk of LIB3DSC_CHUNK_LIST by increasing id, each as X(previous,
 * name), for the binary search.  The enums below fail to compile when an
 * entry is out of order, listed twice, or missing. */
#define BY_ID(X) \
    X(NULL_CHUNK, NULL_CHUNK) X(NULL_CHUNK, M3D_VERSION) X(M3D_VERSION, M3D_KFVERSION) \
    X(M3D_KFVERSION, COLOR_F) X(COLOR_F, COLOR_24) X(COLOR_24, LIN_COLOR_24) \
    X(LIN_COLOR_24, LIN_COLOR_F) X(LIN_COLOR_F, INT_PERCENTAGE) X(INT_PERCENTAGE, FLOAT_PERCENTAGE) \
    X(FLOAT_PERCENTAGE, DOUBLE_PERCENTAGE) X(DOUBLE_PERCENTAGE, MASTER_SCALE) \
    X(MASTER_SCALE, BIT_MAP) X(BIT_MAP, USE_BIT_MAP) X(USE_BIT_MAP, SOLID_BGND) \
    X(SOLID_BGND, USE_SOLID_BGND) X(USE_SOLID_BGND, V_GRADIENT) X(V_GRADIENT, USE_V_GRADIENT) \
    X(USE_V_GRADIENT, LO_SHADOW_BIAS) X(LO_SHADOW_BIAS, HI_SHADOW_BIAS) \
    X(HI_SHADOW_BIAS, SHADOW_MAP_SIZE) X(SHADOW_MAP_SIZE, SHADOW_SAMPLES) \
    X(SHADOW_SAMPLES, SHADOW_RANGE) X(SHADOW_RANGE, SHADOW_FILTER) X(SHADOW_FILTER, RAY_BIAS) \
    X(RAY_BIAS, RAYSHADE) X(RAYSHADE, O_CONSTS) X(O_CONSTS, AMBIENT_LIGHT) X(AMBIENT_LIGHT, FOG) \
    X(FOG, USE_FOG) X(USE_FOG, FOG_BGND) X(FOG_BGND, DISTANCE_CUE) \
    X(DISTANCE_CUE, USE_DISTANCE_CUE) X(USE_DISTANCE_CUE, LAYER_FOG) X(LAYER_FOG, USE_LAYER_FOG) \
    X(USE_LAYER_FOG, DCUE_BGND) X(DCUE_BGND, SMAGIC) X(SMAGIC, LMAGIC) X(LMAGIC, DEFAULT_VIEW) \
    X(DEFAULT_VIEW, VIEW_TOP) X(VIEW_TOP, VIEW_BOTTOM) X(VIEW_BOTTOM, VIEW_LEFT) \
    X(VIEW_LEFT, VIEW_RIGHT) X(VIEW_RIGHT, VIEW_FRONT) X(VIEW_FRONT, VIEW_BACK) \
    X(VIEW_BACK, VIEW_USER) X(VIEW_USER, VIEW_CAMERA) X(VIEW_CAMERA, VIEW_WINDOW) \
    X(VIEW_WINDOW, MDATA) X(MDATA, MESH_VERSION) X(MESH_VERSION, MLIBMAGIC) X(MLIBMAGIC, MATMAGIC) \
    X(MATMAGIC, NAMED_OBJECT) X(NAMED_OBJECT, OBJ_HIDDEN) X(OBJ_HIDDEN, OBJ_VIS_LOFTER) \
    X(OBJ_VIS_LOFTER, OBJ_DOESNT_CAST) X(OBJ_DOESNT_CAST, OBJ_MATTE) X(OBJ_MATTE, OBJ_FAST) \
    X(OBJ_FAST, OBJ_PROCEDURAL) X(OBJ_PROCEDURAL, OBJ_FROZEN) X(OBJ_FROZEN, OBJ_DONT_RCVSHADOW) \
    X(OBJ_DONT_RCVSHADOW, N_TRI_OBJECT) X(N_TRI_OBJECT, POINT_ARRAY) \
    X(POINT_ARRAY, POINT_FLAG_ARRAY) X(POINT_FLAG_ARRAY, FACE_ARRAY) X(FACE_ARRAY, MSH_MAT_GROUP) \
    X(MSH_MAT_GROUP, TEX_VERTS) X(TEX_VERTS, SMOOTH_GROUP) X(SMOOTH_GROUP, MESH_MATRIX) \
    X(MESH_MATRIX, MESH_COLOR) X(MESH_COLOR, MESH_TEXTURE_INFO) X(MESH_TEXTURE_INFO, PROC_NAME) \
    X(PROC_NAME, PROC_DATA) X(PROC_DATA, MSH_BOXMAP) X(MSH_BOXMAP, N_DIRECT_LIGHT) \
    X(N_DIRECT_LIGHT, DL_SPOTLIGHT) X(DL_SPOTLIGHT, DL_OFF) X(DL_OFF, DL_ATTENUATE) \
    X(DL_ATTENUATE, DL_RAYSHADE) X(DL_RAYSHADE, DL_SHADOWED) X(DL_SHADOWED, DL_LOCAL_SHADOW) \
    X(DL_LOCAL_SHADOW, DL_LOCAL_SHADOW2) X(DL_LOCAL_SHADOW2, DL_SEE_CONE) \
    X(DL_SEE_CONE, DL_SPOT_RECTANGULAR) X(DL_SPOT_RECTANGULAR, DL_SPOT_OVERSHOOT) \
    X(DL_SPOT_OVERSHOOT, DL_SPOT_PROJECTOR) X(DL_SPOT_PROJECTOR, DL_EXCLUDE) \
    X(DL_EXCLUDE, DL_RANGE) X(DL_RANGE, DL_SPOT_ROLL) X(DL_SPOT_ROLL, DL_SPOT_ASPECT) \
    X(DL_SPOT_ASPECT, DL_RAY_BIAS) X(DL_RAY_BIAS, DL_INNER_RANGE) X(DL_INNER_RANGE, DL_OUTER_RANGE) \
    X(DL_OUTER_RANGE, DL_MULTIPLIER) X(DL_MULTIPLIER, N_AMBIENT_LIGHT) X(N_AMBIENT_LIGHT, N_CAMERA) \
    X(N_CAMERA, CAM_SEE_CONE) X(CAM_SEE_CONE, CAM_RANGES) X(CAM_RANGES, M3DMAGIC) \
    X(M3DMAGIC, HIERARCHY) X(HIERARCHY, PARENT_OBJECT) X(PARENT_OBJECT, POLY_2D) \
    X(POLY_2D, SHAPE_OK) X(SHAPE_OK, SHAPE_NOT_OK) X(SHAPE_NOT_OK, SHAPE_HOOK) \
    X(SHAPE_HOOK, PATH_3D) X(PATH_3D, PATH_MATRIX) X(PATH_MATRIX, SHAPE_2D) X(SHAPE_2D, M_SCALE) \
    X(M_SCALE, M_TWIST) X(M_TWIST, M_TEETER) X(M_TEETER, M_FIT) X(M_FIT, M_BEVEL) \
    X(M_BEVEL, XZ_CURVE) X(XZ_CURVE, YZ_CURVE) X(YZ_CURVE, INTERPCT) X(INTERPCT, DEFORM_LIMIT) \
    X(DEFORM_LIMIT, USE_CONTOUR) X(USE_CONTOUR, USE_TWEEN) X(USE_TWEEN, USE_SCALE) \
    X(USE_SCALE, USE_TWIST) X(USE_TWIST, USE_TEETER) X(USE_TEETER, USE_FIT) X(USE_FIT, USE_BEVEL) \
    X(USE_BEVEL, VIEWPORT_LAYOUT_OLD) X(VIEWPORT_LAYOUT_OLD, VIEWPORT_LAYOUT) \
    X(VIEWPORT_LAYOUT, VIEWPORT_DATA_OLD) X(VIEWPORT_DATA_OLD, VIEWPORT_DATA) \
    X(VIEWPORT_DATA, VIEWPORT_DATA_3) X(VIEWPORT_DATA_3, VIEWPORT_SIZE) \
    X(VIEWPORT_SIZE, NETWORK_VIEW) X(NETWORK_VIEW, NODE_PARENT_PATH) X(NODE_PARENT_PATH, MAT_NAME) \
    X(MAT_NAME, MAT_AMBIENT) X(MAT_AMBIENT, MAT_DIFFUSE) X(MAT_DIFFUSE, MAT_SPECULAR) \
    X(MAT_SPECULAR, MAT_SHININESS) X(MAT_SHININESS, MAT_SHIN2PCT) X(MAT_SHIN2PCT, MAT_SHIN3PCT) \
    X(MAT_SHIN3PCT, MAT_TRANSPARENCY) X(MAT_TRANSPARENCY, MAT_XPFALL) X(MAT_XPFALL, MAT_REFBLUR) \
    X(MAT_REFBLUR, MAT_SELF_ILLUM) X(MAT_SELF_ILLUM, MAT_TWO_SIDE) X(MAT_TWO_SIDE, MAT_DECAL) \
    X(MAT_DECAL, MAT_ADDITIVE) X(MAT_ADDITIVE, MAT_SELF_ILPCT) X(MAT_SELF_ILPCT, MAT_WIRE) \
    X(MAT_WIRE, MAT_WIRE_SIZE) X(MAT_WIRE_SIZE, MAT_FACEMAP) X(MAT_FACEMAP, MAT_XPFALLIN) \
    X(MAT_XPFALLIN, MAT_PHONGSOFT) X(MAT_PHONGSOFT, MAT_WIREABS) X(MAT_WIREABS, MAT_SHADING) \
    X(MAT_SHADING, MAT_TEXMAP) X(MAT_TEXMAP, MAT_SPECMAP) X(MAT_SPECMAP, MAT_OPACMAP) \
    X(MAT_OPACMAP, MAT_REFLMAP) X(MAT_REFLMAP, MAT_BUMPMAP) X(MAT_BUMPMAP, MAT_USE_XPFALL) \
    X(MAT_USE_XPFALL, MAT_USE_REFBLUR) X(MAT_USE_REFBLUR, MAT_BUMP_PERCENT) \
    X(MAT_BUMP_PERCENT, MAT_MAPNAME) X(MAT_MAPNAME, MAT_ACUBIC) X(MAT_ACUBIC, MAT_SXP_TEXT_DATA) \
    X(MAT_SXP_TEXT_DATA, MAT_SXP_TEXT2_DATA) X(MAT_SXP_TEXT2_DATA, MAT_SXP_OPAC_DATA) \
    X(MAT_SXP_OPAC_DATA, MAT_SXP_BUMP_DATA) X(MAT_SXP_BUMP_DATA, MAT_SXP_SPEC_DATA) \
    X(MAT_SXP_SPEC_DATA, MAT_SXP_SHIN_DATA) X(MAT_SXP_SHIN_DATA, MAT_SXP_SELFI_DATA) \
    X(MAT_SXP_SELFI_DATA, MAT_SXP_TEXTMASK_DATA) X(MAT_SXP_TEXTMASK_DATA, MAT_SXP_TEXT2MASK_DATA) \
    X(MAT_SXP_TEXT2MASK_DATA, MAT_SXP_OPACMASK_DATA) \
    X(MAT_SXP_OPACMASK_DATA, MAT_SXP_BUMPMASK_DATA) X(MAT_SXP_BUMPMASK_DATA, MAT_SXP_SPECMASK_DATA) \
    X(MAT_SXP_SPECMASK_DATA, MAT_SXP_SHINMASK_DATA) \
    X(MAT_SXP_SHINMASK_DATA, MAT_SXP_SELFIMASK_DATA) \
    X(MAT_SXP_SELFIMASK_DATA, MAT_SXP_REFLMASK_DATA) X(MAT_SXP_REFLMASK_DATA, MAT_TEX2MAP) \
    X(MAT_TEX2MAP, MAT_SHINMAP) X(MAT_SHINMAP, MAT_SELFIMAP) X(MAT_SELFIMAP, MAT_TEXMASK) \
    X(MAT_TEXMASK, MAT_TEX2MASK) X(MAT_TEX2MASK, MAT_OPACMASK) X(MAT_OPACMASK, MAT_BUMPMASK) \
    X(MAT_BUMPMASK, MAT_SHINMASK) X(MAT_SHINMASK, MAT_SPECMASK) X(MAT_SPECMASK, MAT_SELFIMASK) \
    X(MAT_SELFIMASK, MAT_REFLMASK) X(MAT_REFLMASK, MAT_MAP_TILING) \
    X(MAT_MAP_TILING, MAT_MAP_TEXBLUR) X(MAT_MAP_TEXBLUR, MAT_MAP_USCALE) \
    X(MAT_MAP_USCALE, MAT_MAP_VSCALE) X(MAT_MAP_VSCALE, MAT_MAP_UOFFSET) \
    X(MAT_MAP_UOFFSET, MAT_MAP_VOFFSET) X(MAT_MAP_VOFFSET, MAT_MAP_ANG) \
    X(MAT_MAP_ANG, MAT_MAP_COL1) X(MAT_MAP_COL1, MAT_MAP_COL2) X(MAT_MAP_COL2, MAT_MAP_RCOL) \
    X(MAT_MAP_RCOL, MAT_MAP_GCOL) X(MAT_MAP_GCOL, MAT_MAP_BCOL) X(MAT_MAP_BCOL, MAT_ENTRY) \
    X(MAT_ENTRY, KFDATA) X(KFDATA, AMBIENT_NODE_TAG) X(AMBIENT_NODE_TAG, OBJECT_NODE_TAG) \
    X(OBJECT_NODE_TAG, CAMERA_NODE_TAG) X(CAMERA_NODE_TAG, TARGET_NODE_TAG) \
    X(TARGET_NODE_TAG, LIGHT_NODE_TAG) X(LIGHT_NODE_TAG, L_TARGET_NODE_TAG) \
    X(L_TARGET_NODE_TAG, SPOTLIGHT_NODE_TAG) X(SPOTLIGHT_NODE_TAG, KFSEG) X(KFSEG, KFCURTIME) \
    X(KFCURTIME, KFHDR) X(KFHDR, NODE_HDR) X(NODE_HDR, INSTANCE_NAME) X(INSTANCE_NAME, PRESCALE) \
    X(PRESCALE, PIVOT) X(PIVOT, BOUNDBOX) X(BOUNDBOX, MORPH_SMOOTH) X(MORPH_SMOOTH, POS_TRACK_TAG) \
    X(POS_TRACK_TAG, ROT_TRACK_TAG) X(ROT_TRACK_TAG, SCL_TRACK_TAG) X(SCL_TRACK_TAG, FOV_TRACK_TAG) \
    X(FOV_TRACK_TAG, ROLL_TRACK_TAG) X(ROLL_TRACK_TAG, COL_TRACK_TAG) \
    X(COL_TRACK_TAG, MORPH_TRACK_TAG) X(MORPH_TRACK_TAG, HOT_TRACK_TAG) \
    X(HOT_TRACK_TAG, FALL_TRACK_TAG) X(FALL_TRACK_TAG, HIDE_TRACK_TAG) X(HIDE_TRACK_TAG, NODE_ID) \
    X(NODE_ID, CMAGIC)

#define X_ORDER(prev, name) LIB3DSC_ORDER_##name = 1 / (LIB3DSC_CHUNK_##prev < LIB3DSC_CHUNK_##name || \
                                                       LIB3DSC_CHUNK_##name == 0),
enum { BY_ID(X_ORDER) LIB3DSC_ORDER_DONE_ };
#undef X_ORDER
#define X_COUNT(prev, name) +1
#define X_ALL(name, id, layout, parents) +1
enum { LIB3DSC_BY_ID_COMPLETE_ = 1 / (0 BY_ID(X_COUNT) == 0 LIB3DSC_CHUNK_LIST(X_ALL)) };
#undef X_COUNT
#undef X_ALL

#define KEEP_BY_ID(prev, name) LIB3DSC__IF_KEPT(CHUNK, name, X_SORTED)(name)
static const uint8_t lib3dsc__by_id[] = {
#define X_SORTED(name) LIB3DSC_IDX_##name,
    BY_ID(KEEP_BY_ID)
#undef X_SORTED
};
typedef char lib3dsc__by_id_fits_[(sizeof lib3dsc__by_id == LIB3DSC_IDX_COUNT_ && LIB3DSC_IDX_COUNT_ <= 255) ? 1 : -1];

uint16_t lib3dsc__lookup_index(uint16_t id)
{
    unsigned lo = 0, hi = LIB3DSC_IDX_COUNT_;
    while (lo < hi) {
        unsigned mid = (lo + hi) / 2u, index = lib3dsc__by_id[mid];
        uint16_t at = lib3dsc__table[index].id;
        if (at == id)
            return (uint16_t)index;
        if (at < id)
            lo = mid + 1u;
        else
            hi = mid;
    }
    return LIB3DSC_NO_INFO;
}

const lib3dsc_chunk_info *lib3dsc__info_at(uint16_t index)
{
    return index < LIB3DSC_IDX_COUNT_ ? &lib3dsc__table[index] : NULL;
}

const lib3dsc_chunk_info *lib3dsc_chunk_lookup(uint16_t id)
{
    return lib3dsc__info_at(lib3dsc__lookup_index(id));
}

const lib3dsc_chunk_info *lib3dsc_chunk_table(size_t *count)
{
    if (count)
        *count = LIB3DSC_IDX_COUNT_;
    return lib3dsc__table;
}

unsigned lib3dsc_config(void)
{
    return LIB3DSC_CONFIG;
}

const char *lib3dsc_chunk_name(uint16_t id)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    return info ? info->name : "UNKNOWN";
}

#ifdef LIB3DSC_NO_NAMES
#define MAP_LABEL(kind) ""
#else
#define MAP_LABEL(kind) kind
#endif

const char *lib3dsc_map_kind(uint16_t id)
{
    switch (id) {
#define X_MAP(name, kind) case LIB3DSC_CHUNK_##name: return MAP_LABEL(kind);
    LIB3DSC_MAP_LIST(X_MAP)
#undef X_MAP
    default: return NULL;
    }
}

/* How each rule of LIB3DSC_PARENT_SET_LIST answers for a parent that no
 * row of LIB3DSC_PARENT_LIST names for the set (0: no parent). */
#define RULE_TOP(parent) ((parent) == 0)
#define RULE_ANY(parent) ((parent) != 0)
#define RULE_LISTED(parent) 0
#define RULE_LISTED_MAPS(parent) (lib3dsc_map_kind(parent) != NULL)

/* One case per (set, parent) row of a set the profile keeps: the compiler
 * sorts them into a search, and a row listed twice does not compile. */
#define PAIR(set, parent) (((uint32_t)(set) << 16) | (uint32_t)(parent))
#define KEEP_PAIR(set, parent) LIB3DSC__IF_KEPT(SET, set, X_PAIR)(set, parent)
#define KEEP_RULE(set, rule) LIB3DSC__IF_KEPT(SET, set, X_RULE)(set, rule)

int lib3dsc__parent_ok(unsigned set, uint16_t parent)
{
    switch (PAIR(set, parent)) {
#define X_PAIR(set, parent) case PAIR(LIB3DSC_PARENTS_##set, LIB3DSC_CHUNK_##parent):
    LIB3DSC_PARENT_LIST(KEEP_PAIR)
#undef X_PAIR
        return 1;
    default:
        break;
    }
    switch (set) {
#define X_RULE(set, rule) case LIB3DSC_PARENTS_##set: return RULE_##rule(parent);
    LIB3DSC_PARENT_SET_LIST(KEEP_RULE)
#undef X_RULE
    default: return 0;
    }
}

int lib3dsc_chunk_allowed_in(uint16_t id, uint16_t parent_id)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    return info != NULL && lib3dsc__parent_ok(info->parents, parent_id);
}

int lib3dsc_is_root_id(uint16_t id)
{
    return lib3dsc_chunk_allowed_in(id, 0);
}

int lib3dsc_start_allowed_in(uint16_t id, uint16_t parent_id)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    const lib3dsc__layout *d;
    if (info == NULL || !lib3dsc__parent_ok(info->parents, parent_id) || id == LIB3DSC_CHUNK_N_TRI_OBJECT)
        return 0;
    d = &lib3dsc__layouts[info->layout];
    return d->children && !d->array;
}

/* The exporter dialect of a smoothing list (4150) or a face-material list
 * (4130) straight under the mesh (4100), after its face array, instead of
 * inside that array (4120).  Such a list is the mesh's own once the mesh's
 * face count is known and, for smoothing, it holds one mask per face (a
 * material list's entries are checked against the face count like any
 * other's).  length is the chunk's, or 0 when not yet known (a writer's
 * patched length). */
int lib3dsc__beside_faces(uint16_t id, uint16_t parent_id, uint32_t mesh_faces, uint32_t length)
{
    if (parent_id != LIB3DSC_CHUNK_N_TRI_OBJECT || mesh_faces == 0xFFFFFFFFu)
        return 0;
    if (id == LIB3DSC_CHUNK_SMOOTH_GROUP)
        return length == 0 || (length >= 6u && (length - 6u) % 4u == 0 && (length - 6u) / 4u == mesh_faces);
    return id == LIB3DSC_CHUNK_MSH_MAT_GROUP;
}
