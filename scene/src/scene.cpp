// SPDX-License-Identifier: BSD-3-Clause
// The scene model's own queries (declared with the types in scene.hpp).
#include "lib3dsc/scene.hpp"

#include <cmath>
#include <limits>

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

std::array<double, 6> map_uv_transform(const MapInfo &map)
{
    const double a = double(map.rotation) * std::acos(-1.0) / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    const double su = double(map.u_scale), sv = double(map.v_scale);
    return {{c * su, -s * sv, double(map.u_offset), s * su, c * sv, double(map.v_offset)}};
}

double camera_fov_of_lens(double lens_mm)
{
    return lens_mm > 0 ? 2400.0 / lens_mm : std::numeric_limits<double>::quiet_NaN();
}

double camera_lens_of_fov(double fov_degrees)
{
    return camera_fov_of_lens(fov_degrees);  // the relation is its own inverse
}

const char *map_kind_name(uint16_t id)
{
    return lib3dsc_map_kind(id);
}

}  // namespace lib3dsc
