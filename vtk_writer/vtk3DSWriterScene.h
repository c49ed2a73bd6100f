// SPDX-License-Identifier: BSD-3-Clause
// vtk3DSWriter's parts: what the file will hold, gathered from the input
// (vtk3DSWriterGather) and written by vtk3DSWriterFile (internal, not installed).
#ifndef vtk3DSWriterScene_h
#define vtk3DSWriterScene_h

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vtk3dsw
{

// One map block of a material (MAT_TEXMAP, MAT_BUMPMAP, ...).
struct OutMap
{
  uint16_t chunkId = 0;
  std::string fileName;
  float amount = 1.0f; // 0..1
  float uScale = 1.0f, vScale = 1.0f, uOffset = 0.0f, vOffset = 0.0f, rotation = 0.0f;
  uint16_t tiling = 0;
};

struct OutMaterial
{
  std::string name;
  std::array<float, 3> ambient{ { 0, 0, 0 } }, diffuse{ { 0, 0, 0 } }, specular{ { 0, 0, 0 } };
  float shininess = 0.0f, shininessStrength = 0.0f, transparency = 0.0f, selfIllum = 0.0f; // 0..1
  bool twoSided = false;
  uint16_t shading = 0; // 0 leaves MAT_SHADING out
  std::vector<OutMap> maps;
};

// One mesh: lib3dsc_write_mesh's input (split there when large).
struct OutObject
{
  std::string name;
  std::vector<float> points;           // x y z
  std::vector<float> uvs;              // u v per point, or empty
  std::vector<uint32_t> triangles;     // a b c
  std::vector<uint16_t> faceMaterials; // per triangle, into OutScene::materials; or empty
  std::vector<uint32_t> smoothing;     // per triangle, or empty
  std::vector<uint16_t> edgeFlags;     // per triangle, or empty
  bool hasMatrix = false;
  std::array<float, 12> matrix{ { 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 } };
};

struct OutScene
{
  std::vector<OutObject> objects;
  std::vector<OutMaterial> materials;
  std::vector<std::string> warnings;
};

} // namespace vtk3dsw

#endif
