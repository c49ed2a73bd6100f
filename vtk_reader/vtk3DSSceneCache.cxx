// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSSceneCache.h"

#include "vtk3DSFieldData.h"
#include "vtk3DSMesh.h"

#include "vtkPointData.h"

#include <exception>
#include <sys/stat.h>

namespace vtk3ds
{

namespace
{
// mtime (ns) and size, or false when the file cannot be stat'ed.
bool FileStamp(const char* path, int64_t& mtimeNs, int64_t& size)
{
  struct stat st;
  if (stat(path, &st) != 0)
  {
    return false;
  }
  mtimeNs = int64_t(st.st_mtim.tv_sec) * 1000000000 + int64_t(st.st_mtim.tv_nsec);
  size = int64_t(st.st_size);
  return true;
}

void ReportProgress(vtkAlgorithm* self, double& reported, uint64_t done, uint64_t total)
{
  const double f = total ? double(done) / double(total) : 0.0;
  if (f - reported >= 0.01 || (done == total && f > reported))
  {
    reported = f;
    self->UpdateProgress(f);
  }
}

lib3dsc::ReadResult ReadGuarded(const char* path, lib3dsc::Scene& scene, const lib3dsc::ReadOptions& opt)
{
  lib3dsc::ReadResult result;
  try
  {
    result = lib3dsc::read_path(path, scene, opt);
  }
  catch (const std::exception& e)
  {
    result.ok = false;
    result.message = e.what();
  }
  return result;
}
} // namespace

lib3dsc::ReadResult ReadWithProgress(
  vtkAlgorithm* self, const char* path, lib3dsc::Scene& scene, lib3dsc::ReadOptions opt)
{
  double reported = 0.0;
  opt.on_progress = [&](uint64_t done, uint64_t total) { ReportProgress(self, reported, done, total); };
  self->UpdateProgress(0.0);
  return ReadGuarded(path, scene, opt);
}

ReadKey KeyOf(const char* path, bool strict, bool withNormals)
{
  ReadKey k;
  k.fileName = path;
  if (!FileStamp(path, k.mtimeNs, k.size))
  {
    k.mtimeNs = 0;
    k.size = -1;
  }
  k.strict = strict;
  k.withNormals = withNormals;
  return k;
}

bool SceneCache::Read(const ReadKey& readKey, vtkAlgorithm* self)
{
  this->key = readKey;
  SceneCache* c = this;
  std::vector<lib3dsc::MeshRef> refs;
  lib3dsc::SmoothNormals scratch;
  lib3dsc::ReadOptions opt;
  opt.strict = readKey.strict;
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    refs.push_back(lib3dsc::MeshRef::of(m));
    vtkSmartPointer<vtkPolyData> pd = MeshToPolyData(m, readKey.withNormals, scratch);
    // The polydata's normals and the vector place_normals reads are one copy.
    std::vector<float> n;
    if (auto* na = vtkFloatArray::SafeDownCast(pd->GetPointData()->GetNormals()))
    {
      n = std::move(scratch.normals);
      na->SetArray(n.data(), vtkIdType(n.size()), 1);
    }
    c->meshes.push_back(pd);
    c->normals.push_back(std::move(n));
  };
  c->result = ReadWithProgress(self, readKey.fileName.c_str(), c->scene, opt);
  if (!c->result)
  {
    c->meshes.clear();
    c->normals.clear();
    return false;
  }
  c->reversed.resize(c->meshes.size());
  c->materials = MaterialTable(c->scene.materials);
  for (vtkPolyData* pd : c->meshes)
  {
    for (int a = 0; a < c->materials->GetNumberOfArrays(); ++a)
    {
      pd->GetFieldData()->AddArray(c->materials->GetAbstractArray(a));
    }
  }
  c->placer.reset(new lib3dsc::Placer(c->scene.keyframer, std::move(refs)));
  c->tree.reset(new lib3dsc::KeyframerTree(c->scene.keyframer));
  return true;
}

} // namespace vtk3ds
