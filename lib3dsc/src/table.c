/* SPDX-License-Identifier: BSD-3-Clause */
/* The chunk table and the placement checks, generated from chunks.h:
 * LIB3DSC_CHUNK_LIST, LIB3DSC_MAP_LIST and the parent lists. */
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

/* How each rule of LIB3DSC_PARENT_SET_LIST answers for a parent that no
 * row of LIB3DSC_PARENT_LIST names for the set (0: no parent). */
#define RULE_TOP(parent) ((parent) == 0)
#define RULE_ANY(parent) ((parent) != 0)
#define RULE_LISTED(parent) 0
#define RULE_LISTED_MAPS(parent) is_map_chunk(parent)

/* One case per (set, parent) row: the compiler sorts them into a search,
 * and a row listed twice does not compile. */
#define PAIR(set, parent) (((uint32_t)(set) << 16) | (uint32_t)(parent))

int lib3dsc__parent_ok(unsigned set, uint16_t parent)
{
    switch (PAIR(set, parent)) {
#define X_PAIR(set, parent) case PAIR(LIB3DSC_PARENTS_##set, LIB3DSC_CHUNK_##parent):
    LIB3DSC_PARENT_LIST(X_PAIR)
#undef X_PAIR
        return 1;
    default:
        break;
    }
    switch (set) {
#define X_RULE(set, rule) case LIB3DSC_PARENTS_##set: return RULE_##rule(parent);
    LIB3DSC_PARENT_SET_LIST(X_RULE)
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
