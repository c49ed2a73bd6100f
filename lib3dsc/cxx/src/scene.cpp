// SPDX-License-Identifier: BSD-3-Clause
// The scene model's own queries (declared with the types in scene.hpp).
#include "lib3dsc/scene.hpp"

namespace lib3dsc {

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

}  // namespace lib3dsc
