// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSSceneCache.h"

#include "vtk3DSFieldData.h"
#include "vtk3DSMesh.h"

#include "vtkPointData.h"

#include <lib3dsc/index.hpp>

#include <exception>
#include <functional>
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

namespace
{
bool Morphs(const lib3dsc::Keyframer& kf)
{
  for (const lib3dsc::KeyframerNode& n : kf.nodes)
  {
    if (n.track(LIB3DSC_CHUNK_MORPH_TRACK_TAG))
    {
      return true;
    }
  }
  return false;
}

std::vector<lib3dsc::MeshRef> RefsOf(const lib3dsc::FileIndex& index)
{
  std::vector<lib3dsc::MeshRef> refs;
  for (const lib3dsc::IndexedObject& o : index.objects)
  {
    if (o.mesh_index >= 0)
    {
      if (refs.size() <= size_t(o.mesh_index))
      {
        refs.resize(size_t(o.mesh_index) + 1);
      }
      refs[size_t(o.mesh_index)].name = o.name;
      refs[size_t(o.mesh_index)].vertex_count = o.vertices;
    }
  }
  return refs;
}
} // namespace

lib3dsc::ReadResult ReadShare(vtkAlgorithm* self, const char* path, int piece, int pieces,
  lib3dsc::Scene& scene, lib3dsc::ReadOptions opt, Share& share)
{
  share = Share();
  lib3dsc::FileIndex index;
  const std::function<void(lib3dsc::Mesh&)> onMesh = opt.on_mesh;
  if (pieces > 1)
  {
    lib3dsc::ReadOptions io;
    io.strict = opt.strict;
    try
    {
      share.whole = !lib3dsc::index_path(path, index, io) || Morphs(index.keyframer);
    }
    catch (const std::exception&)
    {
      share.whole = true; // the read below says what is wrong
    }
    share.indexBytesRead = index.bytes_read;
  }
  // Each mesh read: its name and reference in file order (a whole read), or at
  // its whole-file index (a share).
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    if (share.whole)
    {
      share.meshNames.push_back(m.name);
      share.refs.push_back(lib3dsc::MeshRef::of(m));
    }
    else if (m.index < share.refs.size())
    {
      share.refs[m.index] = lib3dsc::MeshRef::of(m);
    }
    if (onMesh)
    {
      onMesh(m);
    }
  };
  if (share.whole)
  {
    lib3dsc::ReadResult r = ReadWithProgress(self, path, scene, opt);
    for (size_t m = 0; m < share.meshNames.size(); ++m)
    {
      share.meshPiece.push_back(int32_t(m % size_t(pieces)));
    }
    int64_t mtime = 0, size = 0;
    share.bytesRead = FileStamp(path, mtime, size) ? uint64_t(size) : 0;
    return r;
  }
  const lib3dsc::RankPlan plan = lib3dsc::assign_ranks(index, unsigned(pieces));
  share.refs = RefsOf(index);
  share.meshPiece.assign(share.refs.size(), -1);
  for (size_t o = 0; o < index.objects.size(); ++o)
  {
    if (index.objects[o].mesh_index >= 0)
    {
      share.meshPiece[size_t(index.objects[o].mesh_index)] = int32_t(plan.object_rank[o]);
    }
  }
  for (const lib3dsc::MeshRef& r : share.refs)
  {
    share.meshNames.push_back(r.name);
  }
  double reported = 0.0;
  opt.on_progress = [&](uint64_t done, uint64_t total) { ReportProgress(self, reported, done, total); };
  self->UpdateProgress(0.0);
  lib3dsc::ReadStats stats;
  lib3dsc::ReadResult result;
  try
  {
    result = lib3dsc::read_objects(path, index, plan.objects_of(unsigned(piece)), scene, opt, &stats);
  }
  catch (const std::exception& e)
  {
    result.ok = false;
    result.message = e.what();
  }
  share.bytesRead = stats.bytes_read;
  return result;
}

bool AnimatedFrames(const char* path, bool strict, lib3dsc::FrameRange& frames)
{
  lib3dsc::FileIndex index;
  lib3dsc::ReadOptions opt;
  opt.strict = strict;
  try
  {
    if (!lib3dsc::index_path(path, index, opt))
    {
      return false;
    }
    const lib3dsc::Placer placer(index.keyframer, RefsOf(index));
    frames = placer.frames();
    return placer.is_animated();
  }
  catch (const std::exception&)
  {
    return false;
  }
}

ReadKey KeyOf(const char* path, bool strict, bool withNormals, int piece, int pieces)
{
  ReadKey k;
  k.piece = piece;
  k.pieces = pieces;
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
  lib3dsc::SmoothNormals scratch;
  lib3dsc::ReadOptions opt;
  opt.strict = readKey.strict;
  std::vector<vtkSmartPointer<vtkPolyData>> read;
  std::vector<std::vector<float>> readNormals;
  std::vector<uint32_t> readIndex;
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    vtkSmartPointer<vtkPolyData> pd = MeshToPolyData(m, readKey.withNormals, scratch);
    // The polydata's normals and the vector place_normals reads are one copy.
    std::vector<float> n;
    if (auto* na = vtkFloatArray::SafeDownCast(pd->GetPointData()->GetNormals()))
    {
      n = std::move(scratch.normals);
      na->SetArray(n.data(), vtkIdType(n.size()), 1);
    }
    read.push_back(pd);
    readNormals.push_back(std::move(n));
    readIndex.push_back(uint32_t(m.index));
  };
  c->result = ReadShare(self, readKey.fileName.c_str(), readKey.piece, readKey.pieces, c->scene, opt, c->share);
  if (!c->result)
  {
    c->meshes.clear();
    c->normals.clear();
    return false;
  }
  // Meshes by whole-file index, another piece's left null.
  const size_t count = c->share.refs.size();
  c->meshes.assign(count, nullptr);
  c->normals.assign(count, std::vector<float>());
  for (size_t i = 0; i < read.size(); ++i)
  {
    const size_t at = c->share.whole ? i : readIndex[i];
    if (at < count)
    {
      c->meshes[at] = read[i];
      c->normals[at] = std::move(readNormals[i]); // the vector's buffer moves with it
    }
  }
  c->reversed.resize(c->meshes.size());
  c->materials = MaterialTable(c->scene.materials);
  for (vtkPolyData* pd : c->meshes)
  {
    for (int a = 0; pd && a < c->materials->GetNumberOfArrays(); ++a)
    {
      pd->GetFieldData()->AddArray(c->materials->GetAbstractArray(a));
    }
  }
  c->placer.reset(new lib3dsc::Placer(c->scene.keyframer, c->share.refs));
  c->tree.reset(new lib3dsc::KeyframerTree(c->scene.keyframer));
  return true;
}

} // namespace vtk3ds
