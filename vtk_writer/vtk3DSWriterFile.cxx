// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSWriterFile.h"

#include "lib3dsc/lib3dsc.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace vtk3dsw
{

namespace
{

// The writer's errors are sticky: every call below may fail, WriteFile looks once at the end.
// A leaf chunk whose one field is the member field of lib3dsc_value.
template <class T>
void Put(lib3dsc_writer& w, uint16_t id, T lib3dsc_value::*field, T x)
{
  lib3dsc_value v;
  v.*field = x;
  lib3dsc_write_chunk(&w, id, &v);
}

void PutString(lib3dsc_writer& w, uint16_t id, const std::string& s)
{
  Put(w, id, &lib3dsc_value::str, s.c_str());
}

uint8_t Byte(float x)
{
  const float scaled = std::round(x * 255.0f);
  return scaled >= 255.0f ? 255 : scaled > 0.0f ? uint8_t(scaled) : 0;
}

// COLOR_24, as 3D Studio writes material colours.
void PutColour(lib3dsc_writer& w, uint16_t id, const std::array<float, 3>& rgb)
{
  lib3dsc_value v;
  for (size_t c = 0; c < 3; ++c)
  {
    v.color_24[c] = Byte(rgb[c]);
  }
  lib3dsc_write_begin(&w, id, LIB3DSC_LENGTH_PATCH);
  lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_COLOR_24, &v);
  lib3dsc_write_end(&w);
}

// INT_PERCENTAGE's 0..100 (3D Studio's form) of a fraction 0..1.
uint16_t Percent(float fraction)
{
  const float percent = std::round(fraction * 100.0f);
  return percent >= 65535.0f ? uint16_t(65535) : percent > 0.0f ? uint16_t(percent) : uint16_t(0);
}

void PutPercent(lib3dsc_writer& w, uint16_t id, float fraction)
{
  lib3dsc_write_begin(&w, id, LIB3DSC_LENGTH_PATCH);
  Put<uint16_t>(w, LIB3DSC_CHUNK_INT_PERCENTAGE, &lib3dsc_value::u16, Percent(fraction));
  lib3dsc_write_end(&w);
}

void WriteMap(lib3dsc_writer& w, const OutMap& m)
{
  lib3dsc_write_begin(&w, m.chunkId, LIB3DSC_LENGTH_PATCH);
  Put<uint16_t>(w, LIB3DSC_CHUNK_INT_PERCENTAGE, &lib3dsc_value::u16, Percent(m.amount));
  PutString(w, LIB3DSC_CHUNK_MAT_MAPNAME, m.fileName);
  if (m.tiling)
    Put<uint16_t>(w, LIB3DSC_CHUNK_MAT_MAP_TILING, &lib3dsc_value::u16, m.tiling);
  if (m.uScale != 1.0f)
    Put(w, LIB3DSC_CHUNK_MAT_MAP_USCALE, &lib3dsc_value::f32, m.uScale);
  if (m.vScale != 1.0f)
    Put(w, LIB3DSC_CHUNK_MAT_MAP_VSCALE, &lib3dsc_value::f32, m.vScale);
  if (m.uOffset != 0.0f)
    Put(w, LIB3DSC_CHUNK_MAT_MAP_UOFFSET, &lib3dsc_value::f32, m.uOffset);
  if (m.vOffset != 0.0f)
    Put(w, LIB3DSC_CHUNK_MAT_MAP_VOFFSET, &lib3dsc_value::f32, m.vOffset);
  if (m.rotation != 0.0f)
    Put(w, LIB3DSC_CHUNK_MAT_MAP_ANG, &lib3dsc_value::f32, m.rotation);
  lib3dsc_write_end(&w);
}

void WriteMaterial(lib3dsc_writer& w, const OutMaterial& m)
{
  lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MAT_ENTRY, LIB3DSC_LENGTH_PATCH);
  PutString(w, LIB3DSC_CHUNK_MAT_NAME, m.name);
  PutColour(w, LIB3DSC_CHUNK_MAT_AMBIENT, m.ambient);
  PutColour(w, LIB3DSC_CHUNK_MAT_DIFFUSE, m.diffuse);
  PutColour(w, LIB3DSC_CHUNK_MAT_SPECULAR, m.specular);
  PutPercent(w, LIB3DSC_CHUNK_MAT_SHININESS, m.shininess);
  PutPercent(w, LIB3DSC_CHUNK_MAT_SHIN2PCT, m.shininessStrength);
  PutPercent(w, LIB3DSC_CHUNK_MAT_TRANSPARENCY, m.transparency);
  PutPercent(w, LIB3DSC_CHUNK_MAT_SELF_ILPCT, m.selfIllum);
  if (m.twoSided)
    lib3dsc_write_chunk(&w, LIB3DSC_CHUNK_MAT_TWO_SIDE, nullptr);
  if (m.shading)
    Put<uint16_t>(w, LIB3DSC_CHUNK_MAT_SHADING, &lib3dsc_value::u16, m.shading);
  for (const OutMap& map : m.maps)
    WriteMap(w, map);
  lib3dsc_write_end(&w);
}

void WriteObject(lib3dsc_writer& w, const OutObject& o, const std::vector<const char*>& materialNames)
{
  // In lib3dsc_mesh's member order; an empty vector passes NULL (absent).
  auto dataOf = [](const auto& v) { return v.empty() ? nullptr : v.data(); };
  const lib3dsc_mesh mesh = { o.name.c_str(), uint32_t(o.points.size() / 3), o.points.data(),
    dataOf(o.uvs), uint32_t(o.triangles.size() / 3), o.triangles.data(), dataOf(o.edgeFlags),
    dataOf(o.smoothing), dataOf(o.faceMaterials), dataOf(materialNames),
    uint32_t(materialNames.size()), o.hasMatrix ? o.matrix.data() : nullptr };
  std::vector<uint32_t> scratch((lib3dsc_mesh_scratch_size(&mesh) + 3) / 4 + 1);
  lib3dsc_write_mesh(&w, &mesh, scratch.data(), scratch.size() * 4);
}

// The writer's callbacks on a std::ofstream.
int StreamWrite(void* stream, const void* data, size_t n)
{
  auto* out = static_cast<std::ofstream*>(stream);
  out->write(static_cast<const char*>(data), std::streamsize(n));
  return out->good() ? 0 : -1;
}

int StreamSeek(void* stream, uint64_t offset)
{
  auto* out = static_cast<std::ofstream*>(stream);
  if (offset > uint64_t(INT64_MAX))
    return -1;
  out->seekp(std::streamoff(offset));
  return out->good() ? 0 : -1;
}

// Version chunks, the materials, the master scale, every object (split by the core).
void WriteScene(lib3dsc_writer& w, const OutScene& scene)
{
  std::vector<const char*> materialNames;
  for (const OutMaterial& m : scene.materials)
    materialNames.push_back(m.name.c_str());
  lib3dsc_write_begin(&w, LIB3DSC_CHUNK_M3DMAGIC, LIB3DSC_LENGTH_PATCH);
  Put<uint32_t>(w, LIB3DSC_CHUNK_M3D_VERSION, &lib3dsc_value::u32, 3);
  lib3dsc_write_begin(&w, LIB3DSC_CHUNK_MDATA, LIB3DSC_LENGTH_PATCH);
  Put<uint32_t>(w, LIB3DSC_CHUNK_MESH_VERSION, &lib3dsc_value::u32, 3);
  for (const OutMaterial& m : scene.materials)
    WriteMaterial(w, m);
  Put(w, LIB3DSC_CHUNK_MASTER_SCALE, &lib3dsc_value::f32, 1.0f);
  for (const OutObject& o : scene.objects)
    WriteObject(w, o, materialNames);
  lib3dsc_write_end(&w);
  lib3dsc_write_end(&w);
}

} // namespace

bool WriteFile(const OutScene& scene, const std::string& path, std::string& error)
{
  const std::string part = path + ".part";
  std::ofstream out(part, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    error = "cannot open " + part + " for writing: " + std::strerror(errno);
    return false;
  }
  lib3dsc_writer w;
  lib3dsc_writer_init(&w, StreamWrite, StreamSeek, &out);
  WriteScene(w, scene);
  out.close();
  const bool written = !out.fail();
  const lib3dsc_error* e = lib3dsc_writer_error(&w);
  if (e->code != LIB3DSC_OK)
  {
    char message[512];
    lib3dsc_format_error(e, message, sizeof message);
    error = message;
  }
  else if (!written)
  {
    error = "cannot write " + part + ": " + std::strerror(errno);
  }
  else if (std::rename(part.c_str(), path.c_str()) != 0)
  {
    error = "cannot rename " + part + " to " + path + ": " + std::strerror(errno);
  }
  else
  {
    return true;
  }
  std::remove(part.c_str());
  return false;
}

} // namespace vtk3dsw
