// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSReader's parts: what the materials make a partition look like, for
// renderers that do not read the material table: each face's diffuse colour
// as a cell array, and the block's texture file resolved on disk (internal,
// not installed).
#ifndef vtk3DSAppearance_h
#define vtk3DSAppearance_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <lib3dsc/scene.hpp>

#include <array>
#include <string>
#include <vector>

namespace vtk3ds
{

// The colour of faces without a material, or of a material a face list
// names but the file does not define (the scene layer's no_material_color).
constexpr unsigned char DefaultFaceColor[3] = { lib3dsc::no_material_color_byte,
  lib3dsc::no_material_color_byte, lib3dsc::no_material_color_byte };

using Rgb8 = std::array<unsigned char, 3>;

// Each material's diffuse colour in 0..255 (rounded), DefaultFaceColor for
// an undefined one.
std::vector<Rgb8> DiffuseColors(const std::vector<lib3dsc::Material>& mats);

// Each material's texture map (its first, MAT_TEXMAP) as a file on disk:
// the full path lib3dsc::TextureFinder found, or empty (no map, or not
// found: then a line in *warnings).
std::vector<std::string> TextureFiles(const std::vector<lib3dsc::Material>& mats,
  const std::string& modelPath, const std::vector<std::string>& searchPath,
  std::vector<std::string>* warnings);

// What AddAppearance adds; a null pointer adds nothing of that kind.
struct Appearance
{
  const std::vector<Rgb8>* colors = nullptr;        // DiffuseColors
  const std::vector<std::string>* textures = nullptr; // TextureFiles
};

// parts with the appearance arrays: each non-null part is replaced by a
// shallow copy (a part may be a cached mesh, which stays unchanged) with
// cell data "MaterialColor" (3 x unsigned char per face, from
// "MaterialIndex"; the cell data's active scalars) and field data "TextureFile" (one string: the texture of
// the lowest-numbered material of the part's faces that has one found, or
// empty) and "TextureMaterial" (that material's index, or -1).  Parts that
// share their "MaterialIndex" array (instances) share one colour array.
void AddAppearance(std::vector<vtkSmartPointer<vtkPolyData>>& parts, const Appearance& look);

} // namespace vtk3ds

#endif
