/* SPDX-License-Identifier: BSD-3-Clause */
/* The chunk table, generated from LIB3DSC_CHUNK_LIST. */
#include "internal.h"

enum {
#define X_INDEX(name, id, layout, parents) LIB3DSC_IDX_##name,
    LIB3DSC_CHUNK_LIST(X_INDEX)
#undef X_INDEX
    LIB3DSC_IDX_COUNT_
};

static const lib3dsc_chunk_info lib3dsc__table[] = {
#define X_ENTRY(name, id, layout, parents) \
    { id, LIB3DSC_LAYOUT_##layout, LIB3DSC_PARENTS_##parents, #name },
    LIB3DSC_CHUNK_LIST(X_ENTRY)
#undef X_ENTRY
};

uint16_t lib3dsc__lookup_index(uint16_t id)
{
    /* A switch lets the compiler pick a jump table or a binary search. */
    switch (id) {
#define X_CASE(name, cid, layout, parents) case cid: return LIB3DSC_IDX_##name;
    LIB3DSC_CHUNK_LIST(X_CASE)
#undef X_CASE
    default: return LIB3DSC_NO_INFO;
    }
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

const char *lib3dsc_chunk_name(uint16_t id)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    return info ? info->name : "UNKNOWN";
}

const char *lib3dsc_map_kind(uint16_t id)
{
    switch (id) {
#define X_MAP(name, kind) case LIB3DSC_CHUNK_##name: return kind;
    LIB3DSC_MAP_LIST(X_MAP)
#undef X_MAP
    default: return NULL;
    }
}

static int is_map_chunk(uint16_t id)
{
    return lib3dsc_map_kind(id) != NULL;
}

int lib3dsc__parent_ok(unsigned set, uint16_t parent)
{
    switch (set) {
    case LIB3DSC_PARENTS_ROOT: return parent == 0;
    case LIB3DSC_PARENTS_ANY: return parent != 0;
    case LIB3DSC_PARENTS_PRJ: return parent == 0xC23D;
    case LIB3DSC_PARENTS_SCALE: return parent == 0x3D3D || parent == 0x2D2D || parent == 0x2D3D;
    case LIB3DSC_PARENTS_SHAPER: return parent == 0x2D2D;
    case LIB3DSC_PARENTS_LOFTER: return parent == 0x2D3D;
    case LIB3DSC_PARENTS_MAIN: return parent == 0x4D4D;
    case LIB3DSC_PARENTS_MAIN_PRJ: return parent == 0x4D4D || parent == 0xC23D;
    case LIB3DSC_PARENTS_MDATA: return parent == 0x3D3D;
    case LIB3DSC_PARENTS_MDATA_MLIB: return parent == 0x3D3D || parent == 0x3DAA;
    case LIB3DSC_PARENTS_COLOR:
        switch (parent) {
        case 0x1200: case 0x1300: case 0x2100: case 0x2200: case 0x2302:
        case 0x4600: case 0xA010: case 0xA020: case 0xA030:
            return 1;
        default:
            return 0;
        }
    case LIB3DSC_PARENTS_PERCENT:
        switch (parent) {
        case 0xA040: case 0xA041: case 0xA042: case 0xA050: case 0xA052:
        case 0xA053: case 0xA084:
            return 1;
        default:
            return is_map_chunk(parent);
        }
    case LIB3DSC_PARENTS_FOG: return parent == 0x2200 || parent == 0x2302;
    case LIB3DSC_PARENTS_DCUE: return parent == 0x2300;
    case LIB3DSC_PARENTS_DEFVIEW: return parent == 0x3000;
    case LIB3DSC_PARENTS_OBJECT: return parent == 0x4000;
    case LIB3DSC_PARENTS_OBJ_MESH: return parent == 0x4000 || parent == 0x4100;
    case LIB3DSC_PARENTS_MESH: return parent == 0x4100;
    case LIB3DSC_PARENTS_FACES: return parent == 0x4120;
    case LIB3DSC_PARENTS_FACES_MESH: return parent == 0x4120 || parent == 0x4100;
    case LIB3DSC_PARENTS_LIGHT: return parent == 0x4600;
    case LIB3DSC_PARENTS_LIGHT_SPOT: return parent == 0x4600 || parent == 0x4610;
    case LIB3DSC_PARENTS_CAMERA: return parent == 0x4700;
    case LIB3DSC_PARENTS_VIEWPORT:
        return parent == 0x3D3D || parent == 0xB000 || parent == 0x2D2D || parent == 0x2D3D;
    case LIB3DSC_PARENTS_MATLIB: return parent == 0x3D3D || parent == 0x3DAA || parent == 0x3DFF;
    case LIB3DSC_PARENTS_LAYOUT: return parent == 0x7001;
    case LIB3DSC_PARENTS_MAT: return parent == 0xAFFF;
    case LIB3DSC_PARENTS_MAT_BUMP: return parent == 0xAFFF || parent == 0xA230;
    case LIB3DSC_PARENTS_MAT_MAP: return parent == 0xAFFF || is_map_chunk(parent);
    case LIB3DSC_PARENTS_MAP: return is_map_chunk(parent);
    case LIB3DSC_PARENTS_KF: return parent == 0xB000;
    case LIB3DSC_PARENTS_NODE: return parent >= 0xB001 && parent <= 0xB007;
    default: return 0;
    }
}

int lib3dsc_chunk_allowed_in(uint16_t id, uint16_t parent_id)
{
    const lib3dsc_chunk_info *info = lib3dsc_chunk_lookup(id);
    return info != NULL && lib3dsc__parent_ok(info->parents, parent_id);
}
