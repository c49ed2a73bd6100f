// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSImportMaterials.h"

#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkNew.h"

#include <lib3dsc/text.hpp>

#include <algorithm>

namespace vtk3ds
{

namespace
{
// MAT_MAP_TILING bits (as lib3ds names them): the map is drawn once, or mirrored
// on each repeat; the other bits (negate, summed area, alpha, tint) have no
// vtkTexture counterpart.
constexpr uint16_t TilingDecal = 0x0001;
constexpr uint16_t TilingMirror = 0x0002;
constexpr uint16_t TilingNoTile = 0x0010;
constexpr uint16_t TextureMapChunk = 0xA200; // MAT_TEXMAP, "texture1"

void SetColor(vtkProperty* p, void (vtkProperty::*set)(double, double, double), const lib3dsc::Rgb& c)
{
  (p->*set)(double(c[0]), double(c[1]), double(c[2]));
}
} // namespace

vtkSmartPointer<vtkProperty> MaterialProperty(const lib3dsc::Material& m, bool textured)
{
  auto p = vtkSmartPointer<vtkProperty>::New();
  const lib3dsc::Rgb white{ { 1, 1, 1 } };
  const lib3dsc::Rgb& diffuse = textured ? white : m.diffuse;
  // Self-illumination blends the unlit colour in: ambient term = the diffuse
  // colour at self_illum, lit term at 1 - self_illum.  Without it the file's
  // ambient colour is kept at weight 0 (it answers the scene's ambient light,
  // which VTK's OpenGL2 renderer does not have).
  const double selfIllum = std::min(1.0, std::max(0.0, double(m.self_illum)));
  SetColor(p, &vtkProperty::SetAmbientColor, selfIllum > 0 ? diffuse : m.ambient);
  SetColor(p, &vtkProperty::SetDiffuseColor, diffuse);
  SetColor(p, &vtkProperty::SetSpecularColor, m.specular);
  p->SetAmbient(selfIllum);
  p->SetDiffuse(1.0 - selfIllum);
  p->SetSpecular(double(m.shininess_strength));
  // Shininess 0..1 as OpenGL's exponent range 0..128; at least 1, as an
  // exponent of 0 would light every face fully.
  p->SetSpecularPower(std::max(1.0, 128.0 * double(m.shininess)));
  p->SetOpacity(1.0 - std::min(1.0, std::max(0.0, double(m.transparency))));
  p->SetBackfaceCulling(m.two_sided ? 0 : 1);
  switch (m.shading)
  {
    case 0:
      p->SetRepresentationToWireframe();
      break;
    case 1:
      p->SetInterpolationToFlat();
      break;
    case 2:
      p->SetInterpolationToGouraud();
      break;
    default: // 3 Phong, 4 metal
      p->SetInterpolationToPhong();
      break;
  }
  return p;
}

vtkSmartPointer<vtkProperty> DefaultProperty()
{
  auto p = vtkSmartPointer<vtkProperty>::New();
  const lib3dsc::Rgb& c = lib3dsc::no_material_color; // the reader's MaterialColor for such faces too
  p->SetColor(double(c[0]), double(c[1]), double(c[2]));
  return p;
}

std::array<double, 16> MapTransform(const lib3dsc::MapInfo& map)
{
  const std::array<double, 6> m = lib3dsc::map_uv_transform(map);
  return { { m[0], m[1], 0, m[2], //
    m[3], m[4], 0, m[5],          //
    0, 0, 1, 0,                   //
    0, 0, 0, 1 } };
}

int WrapMode(uint16_t tiling)
{
  if (tiling & (TilingDecal | TilingNoTile))
    return vtkTexture::ClampToEdge;
  if (tiling & TilingMirror)
    return vtkTexture::MirroredRepeat;
  return vtkTexture::Repeat;
}

ImportedMaterial ImportMaterial(
  const lib3dsc::Material& m, lib3dsc::TextureFinder& finder, std::vector<std::string>& warnings)
{
  ImportedMaterial out;
  const lib3dsc::MapInfo* map = m.find_map(TextureMapChunk);
  if (map && !map->file_name.empty())
  {
    std::string warning;
    const std::string path = finder.find(map->file_name, &warning);
    const std::string shown = lib3dsc::to_utf8(map->file_name);
    if (path.empty())
    {
      warnings.push_back("material '" + lib3dsc::to_utf8(m.name) + "': " + warning);
    }
    else
    {
      vtkSmartPointer<vtkImageReader2> reader;
      reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(path.c_str()));
      vtkImageData* image = nullptr;
      if (reader)
      {
        reader->SetFileName(path.c_str());
        reader->Update();
        image = reader->GetOutput();
      }
      if (!image || image->GetNumberOfPoints() == 0)
      {
        warnings.push_back("material '" + lib3dsc::to_utf8(m.name) + "': texture '" + shown +
          "' (" + path + ") cannot be read by VTK");
      }
      else
      {
        out.texture = vtkSmartPointer<vtkTexture>::New();
        out.texture->SetInputData(image);
        out.texture->InterpolateOn();
        out.texture->SetWrap(WrapMode(map->tiling));
        out.uvTransform = MapTransform(*map);
      }
    }
  }
  out.property = MaterialProperty(m, false);
  if (out.texture)
    out.texturedProperty = MaterialProperty(m, true);
  return out;
}

} // namespace vtk3ds
