// SPDX-License-Identifier: BSD-3-Clause
// The mapping decisions of gltf.hpp: lens to field of view, spot cones,
// texture transforms, materials, camera orientation.
#include "lib3dsc/gltf.hpp"
#include "lib3dsc/posing.hpp"

#include <algorithm>
#include <cmath>

namespace lib3dsc {
namespace gltf {

namespace {
constexpr double pi = 3.14159265358979323846;
double radians(double deg) { return deg * pi / 180.0; }
// glTF needs an angle where a camera has none (posing.hpp's NaN fov, a lens of 0 or less).
constexpr double fallback_hfov_deg = 45.0;
double clamp01(double x) { return std::isfinite(x) ? std::min(1.0, std::max(0.0, x)) : 0.0; }
}  // namespace

double horizontal_fov_deg(double lens_mm)
{
    if (!(lens_mm > 0) || !std::isfinite(lens_mm))
        return fallback_hfov_deg;
    return camera_fov_of_lens(lens_mm);  // the scene layer's rule
}

double yfov_from_horizontal(double hfov_deg)
{
    double h = std::min(179.0, std::max(0.01, std::isfinite(hfov_deg) ? hfov_deg : fallback_hfov_deg));
    return 2.0 * std::atan(std::tan(radians(h) / 2.0) / camera_aspect);
}

SpotCone spot_cone(double hotspot_deg, double falloff_deg)
{
    // glTF's outer angle is at most pi/2 (a hemisphere) and must exceed the
    // inner one; a degenerate falloff keeps a thin cone rather than none.
    const double min_outer = 1e-4, max_outer = pi / 2;
    SpotCone c;
    double fall = std::isfinite(falloff_deg) ? falloff_deg : 0.0;
    double hot = std::isfinite(hotspot_deg) ? hotspot_deg : 0.0;
    c.outer = std::min(max_outer, std::max(min_outer, radians(fall) / 2.0));
    c.inner = std::max(0.0, std::min(radians(hot) / 2.0, c.outer * 0.999));
    return c;
}

TextureTransform texture_transform(const MapInfo &map)
{
    // 3DS (the scene layer's map_uv_transform): t' = R(theta) S t + o in its
    // bottom-left space; in glTF's flipped
    // space (y = 1 - v) that is R(-theta) S y + offset, and glTF's rotation
    // r turns by -r, so r = theta and offset = (0,1) + (ou, -ov) - R(-theta) (0, sv).
    TextureTransform t;
    double theta = std::isfinite(map.rotation) ? radians(map.rotation) : 0.0;
    double su = std::isfinite(map.u_scale) ? map.u_scale : 1.0;
    double sv = std::isfinite(map.v_scale) ? map.v_scale : 1.0;
    double ou = std::isfinite(map.u_offset) ? map.u_offset : 0.0;
    double ov = std::isfinite(map.v_offset) ? map.v_offset : 0.0;
    t.scale = {{su, sv}};
    t.rotation = theta;
    t.offset = {{ou - sv * std::sin(theta), 1.0 - ov - sv * std::cos(theta)}};
    if (theta == 0 && su == 1 && sv == 1 && ou == 0 && ov == 0)
        t = TextureTransform();
    return t;
}

PbrMaterial pbr_material(const Material &m)
{
    PbrMaterial p;
    for (size_t i = 0; i < 3; ++i) {
        p.base_color[i] = clamp01(m.diffuse[i]);
        p.emissive[i] = clamp01(m.diffuse[i] * m.self_illum);
    }
    p.base_color[3] = clamp01(1.0 - m.transparency);
    p.blend = p.base_color[3] < 1.0;
    p.metallic = 0;
    p.roughness = clamp01(1.0 - m.shininess);
    p.double_sided = m.two_sided;
    return p;
}

namespace {
using V3 = std::array<double, 3>;
V3 sub(const V3 &a, const V3 &b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
V3 cross(const V3 &a, const V3 &b)
{
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
double length(const V3 &a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
V3 scaled(const V3 &a, double s) { return {{a[0] * s, a[1] * s, a[2] * s}}; }
}  // namespace

Mat4 look_at(const V3 &eye, const V3 &target, double roll_deg)
{
    V3 f = sub(target, eye);
    double fl = length(f);
    f = fl > 0 && std::isfinite(fl) ? scaled(f, 1.0 / fl) : V3{{0, 1, 0}};   // 3DS's front view looks along +Y
    V3 up_ref = view_up(f);  // the scene layer's rule (lib3dsc/posing.hpp)
    V3 r = cross(f, up_ref);
    r = scaled(r, 1.0 / length(r));
    V3 u = cross(r, f);
    double a = std::isfinite(roll_deg) ? radians(roll_deg) : 0.0, c = std::cos(a), s = std::sin(a);
    // u towards -r (the camera's left) for a positive roll
    V3 r2 = {{r[0] * c + u[0] * s, r[1] * c + u[1] * s, r[2] * c + u[2] * s}};
    V3 u2 = {{u[0] * c - r[0] * s, u[1] * c - r[1] * s, u[2] * c - r[2] * s}};
    Mat4 m = mat4_identity();
    for (size_t row = 0; row < 3; ++row) {
        m[row * 4 + 0] = r2[row];
        m[row * 4 + 1] = u2[row];
        m[row * 4 + 2] = -f[row];
        m[row * 4 + 3] = std::isfinite(eye[row]) ? eye[row] : 0.0;
    }
    return m;
}

Quat matrix_rotation(const Mat4 &m)
{
    auto at = [&](int r, int c) { return m[size_t(r * 4 + c)]; };
    Quat q;
    double tr = at(0, 0) + at(1, 1) + at(2, 2);
    if (tr > 0) {
        double s = std::sqrt(tr + 1.0) * 2;
        q.w = 0.25 * s;
        q.x = (at(2, 1) - at(1, 2)) / s;
        q.y = (at(0, 2) - at(2, 0)) / s;
        q.z = (at(1, 0) - at(0, 1)) / s;
    } else if (at(0, 0) > at(1, 1) && at(0, 0) > at(2, 2)) {
        double s = std::sqrt(1.0 + at(0, 0) - at(1, 1) - at(2, 2)) * 2;
        q.w = (at(2, 1) - at(1, 2)) / s;
        q.x = 0.25 * s;
        q.y = (at(0, 1) + at(1, 0)) / s;
        q.z = (at(0, 2) + at(2, 0)) / s;
    } else if (at(1, 1) > at(2, 2)) {
        double s = std::sqrt(1.0 + at(1, 1) - at(0, 0) - at(2, 2)) * 2;
        q.w = (at(0, 2) - at(2, 0)) / s;
        q.x = (at(0, 1) + at(1, 0)) / s;
        q.y = 0.25 * s;
        q.z = (at(1, 2) + at(2, 1)) / s;
    } else {
        double s = std::sqrt(1.0 + at(2, 2) - at(0, 0) - at(1, 1)) * 2;
        q.w = (at(1, 0) - at(0, 1)) / s;
        q.x = (at(0, 2) + at(2, 0)) / s;
        q.y = (at(1, 2) + at(2, 1)) / s;
        q.z = 0.25 * s;
    }
    double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!(n > 0) || !std::isfinite(n))
        return Quat();
    q.w /= n, q.x /= n, q.y /= n, q.z /= n;
    return q;
}

}  // namespace gltf
}  // namespace lib3dsc
