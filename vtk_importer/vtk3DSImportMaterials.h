// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSSceneImporter's parts: a material as vtkProperty, its texture map as
// vtkTexture with its U/V transform (internal, not installed).
#ifndef vtk3DSImportMaterials_h
#define vtk3DSImportMaterials_h

#include "vtkProperty.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <lib3dsc/scene.hpp>
#include <lib3dsc/texture.hpp>

#include <array>
#include <string>
#include <vector>

namespace vtk3ds
{

// What a material looks like in VTK (vtk_importer/README.md has the mapping).
struct ImportedMaterial
{
  vtkSmartPointer<vtkProperty> property;         // on faces without texture coordinates
  vtkSmartPointer<vtkProperty> texturedProperty; // with texture; null when untextured
  vtkSmartPointer<vtkTexture> texture;           // null: untextured
  std::array<double, 16> uvTransform{}; // row-major, (u, v, 0, 1) to the texture's; with texture
};

// The vtkProperty of a material; textured: its diffuse (and self-illuminated
// ambient) colour white, so that the texture's colours show as they are.
vtkSmartPointer<vtkProperty> MaterialProperty(const lib3dsc::Material& m, bool textured);

// The property of faces without a material (3D Studio draws them in its default grey).
vtkSmartPointer<vtkProperty> DefaultProperty();

// U/V scale, offset and rotation of a map as a row-major matrix on (u, v, 0, 1):
// T(offset) * R(rotation) * S(scale).
std::array<double, 16> MapTransform(const lib3dsc::MapInfo& map);

// The wrap mode the tiling flags ask for (vtkTexture::Wrap).
int WrapMode(uint16_t tiling);

// The material with its first texture map (0xA200) found by finder and read
// with vtkImageReader2Factory; a map name found nowhere or unreadable appends
// one line to warnings and leaves the material untextured.
ImportedMaterial ImportMaterial(
  const lib3dsc::Material& m, lib3dsc::TextureFinder& finder, std::vector<std::string>& warnings);

} // namespace vtk3ds

#endif
