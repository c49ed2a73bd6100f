// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSImportViews.h"

#include "lib3dsc/posing.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace vtk3ds
{

namespace
{
const double Pi = std::acos(-1.0);
double Radians(double degrees)
{
  return degrees * Pi / 180.0;
}
} // namespace

void SetCamera(vtkCamera* cam, const lib3dsc::Camera& c, double viewAngle)
{
  const double p[3] = { c.position[0], c.position[1], c.position[2] };
  const double t[3] = { c.target[0], c.target[1], c.target[2] };
  const double d[3] = { t[0] - p[0], t[1] - p[1], t[2] - p[2] };
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  cam->SetPosition(p[0], p[1], p[2]);
  // A camera at its target looks down -Z (3D Studio's default direction is undefined there).
  const std::array<double, 3> view = len == 0 ? std::array<double, 3>{ { 0, 0, -1 } }
                                              : std::array<double, 3>{ { d[0], d[1], d[2] } };
  if (len > 0)
    cam->SetFocalPoint(t[0], t[1], t[2]);
  else
    cam->SetFocalPoint(p[0], p[1], p[2] - 1.0);
  const std::array<double, 3> up = lib3dsc::view_up(view); // Z, or Y looking straight up or down
  cam->SetViewUp(up[0], up[1], up[2]);
  cam->OrthogonalizeViewUp();
  // 3DS roll turns the up vector towards the camera's left (lib3ds 1.3's
  // lib3ds_matrix_camera): vtkCamera::Roll turns it the other way.
  cam->Roll(-double(c.roll));
  cam->UseHorizontalViewAngleOn();
  if (std::isfinite(viewAngle) && viewAngle > 0) // a lens of 0 has none: VTK's default stays
    cam->SetViewAngle(viewAngle);
}

double SpotExponent(double hotspot, double falloff)
{
  const double edge = Radians(falloff) / 2;
  const double hot = std::min(Radians(hotspot) / 2, edge);
  if (edge <= 0 || hot >= edge)
    return 0;
  const int samples = 64;
  double best = 0, bestError = -1;
  for (int step = 0; step <= 2560; ++step)
  {
    const double e = step * 0.05; // 0..128 in steps of 0.05
    double error = 0;
    for (int i = 0; i <= samples; ++i)
    {
      const double a = edge * i / samples;
      const double want = a <= hot ? 1.0 : (edge - a) / (edge - hot);
      const double diff = std::pow(std::cos(a), e) - want;
      error += diff * diff;
    }
    if (bestError < 0 || error < bestError)
    {
      bestError = error;
      best = e;
    }
  }
  return best;
}

void SetLight(vtkLight* light, const lib3dsc::Light& l, bool hidden)
{
  light->SetLightTypeToSceneLight();
  light->SetPosition(l.position[0], l.position[1], l.position[2]);
  light->SetPositional(true);
  light->SetColor(l.color[0], l.color[1], l.color[2]);
  light->SetIntensity(double(l.multiplier));
  light->SetSwitch(l.off || hidden ? 0 : 1);
  if (l.spot)
  {
    light->SetFocalPoint(l.target[0], l.target[1], l.target[2]);
    light->SetConeAngle(double(l.falloff) / 2);
    light->SetExponent(SpotExponent(double(l.hotspot), double(l.falloff)));
  }
  else
  {
    // A cone angle of 90 degrees or more is VTK's point light.
    light->SetConeAngle(180);
    light->SetExponent(0);
  }
}

} // namespace vtk3ds
