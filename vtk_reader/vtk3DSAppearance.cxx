// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSAppearance.h"

#include "vtk3DSArrayNames.h"
#include "vtk3DSArrays.h"
#include "vtk3DSParallel.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <lib3dsc/texture.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace vtk3ds
{

std::vector<Rgb8> DiffuseColors(const std::vector<lib3dsc::Material>& mats)
{
  std::vector<Rgb8> colors;
  for (const lib3dsc::Material& m : mats)
  {
    Rgb8 c{ { DefaultFaceColor[0], DefaultFaceColor[1], DefaultFaceColor[2] } };
    if (m.defined)
    {
      for (int k = 0; k < 3; ++k)
      {
        const float v = std::min(1.0f, std::max(0.0f, m.diffuse[size_t(k)]));
        c[size_t(k)] = static_cast<unsigned char>(std::lround(v * 255.0f));
      }
    }
    colors.push_back(c);
  }
  return colors;
}

std::vector<std::string> TextureFiles(const std::vector<lib3dsc::Material>& mats,
  const std::string& modelPath, const std::vector<std::string>& searchPath,
  std::vector<std::string>* warnings)
{
  lib3dsc::TextureFinder finder = lib3dsc::TextureFinder::for_model(modelPath, searchPath);
  std::vector<std::string> files;
  for (const lib3dsc::Material& m : mats)
  {
    const lib3dsc::MapInfo* tex = m.find_map(LIB3DSC_CHUNK_MAT_TEXMAP);
    std::string warning, file;
    if (tex && !tex->file_name.empty())
    {
      file = finder.find(tex->file_name, &warning);
    }
    if (file.empty() && !warning.empty() && warnings)
    {
      warnings->push_back(warning);
    }
    files.push_back(file);
  }
  return files;
}

namespace
{

// Each face's material colour into out (3 per face), over faces [begin, end).
void ColorFaces(const int* m, vtkIdType begin, vtkIdType end, const std::vector<Rgb8>& colors, unsigned char* rgb)
{
  for (vtkIdType f = begin; f < end; ++f)
  {
    const unsigned char* c =
      m[f] >= 0 && size_t(m[f]) < colors.size() ? colors[size_t(m[f])].data() : DefaultFaceColor;
    std::copy(c, c + 3, rgb + 3 * f);
  }
}

// The colours of every index array in indexes (3 per face), into out.
void ColorsOf(const std::vector<vtkIntArray*>& indexes, const std::vector<Rgb8>& colors,
  std::vector<vtkSmartPointer<vtkUnsignedCharArray>>& out)
{
  for (vtkIntArray* index : indexes)
  {
    out.push_back(NewArray<vtkUnsignedCharArray>("MaterialColor", 3, index->GetNumberOfTuples()));
  }
  auto faces = [&](size_t i, vtkIdType begin, vtkIdType end) {
    ColorFaces(indexes[i]->GetPointer(0), begin, end, colors, out[i]->GetPointer(0));
  };
  ForEachBySize(
    indexes.size(), true, [&](size_t i) { return indexes[i]->GetNumberOfTuples(); },
    [&](size_t i) {
      vtkSMPTools::For(0, indexes[i]->GetNumberOfTuples(),
        [&](vtkIdType begin, vtkIdType end) { faces(i, begin, end); });
    },
    [&](size_t i) { faces(i, 0, indexes[i]->GetNumberOfTuples()); });
}

// The lowest-numbered material of the faces with a texture file, or -1.
int TexturedMaterial(vtkIntArray* index, const std::vector<std::string>& textures)
{
  int best = -1;
  const int* m = index ? index->GetPointer(0) : nullptr;
  const vtkIdType n = index ? index->GetNumberOfTuples() : 0;
  for (vtkIdType f = 0; f < n; ++f)
  {
    if (m[f] >= 0 && size_t(m[f]) < textures.size() && !textures[size_t(m[f])].empty() &&
      (best < 0 || m[f] < best))
    {
      best = m[f];
    }
  }
  return best;
}

} // namespace

void AddAppearance(std::vector<vtkSmartPointer<vtkPolyData>>& parts, const Appearance& look)
{
  if (!look.colors && !look.textures)
  {
    return;
  }
  // The colours of each material index array (a mesh drawn twice shares one), all at once.
  std::vector<vtkIntArray*> indexes, partIndex(parts.size(), nullptr);
  std::map<vtkIntArray*, size_t> slot;
  for (size_t p = 0; p < parts.size(); ++p)
  {
    if (!parts[p])
    {
      continue;
    }
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(parts[p]);
    parts[p] = copy;
    vtkIntArray* index = partIndex[p] =
      vtkIntArray::SafeDownCast(copy->GetCellData()->GetArray(vtk3ds::names::MaterialIndex));
    if (look.colors && index && slot.emplace(index, indexes.size()).second)
    {
      indexes.push_back(index);
    }
  }
  std::vector<vtkSmartPointer<vtkUnsignedCharArray>> colors;
  if (look.colors)
  {
    ColorsOf(indexes, *look.colors, colors);
  }
  for (size_t p = 0; p < parts.size(); ++p)
  {
    vtkPolyData* part = parts[p];
    vtkIntArray* index = partIndex[p];
    if (!part)
    {
      continue;
    }
    if (look.colors && index)
    {
      // the active scalars: ParaView's Show (File > Open + Apply) then colours by it
      part->GetCellData()->SetScalars(colors[slot[index]]);
    }
    if (look.textures)
    {
      const int material = TexturedMaterial(index, *look.textures);
      auto file = NewStrings("TextureFile", 1);
      file->SetValue(0, material >= 0 ? (*look.textures)[size_t(material)] : std::string());
      auto owner = NewArray<vtkIntArray>("TextureMaterial", 1, 1);
      owner->SetValue(0, material);
      part->GetFieldData()->AddArray(file);
      part->GetFieldData()->AddArray(owner);
    }
  }
}

} // namespace vtk3ds
