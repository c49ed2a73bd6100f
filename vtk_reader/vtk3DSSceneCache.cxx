// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSSceneCache.h"

#include "vtk3DSFieldData.h"
#include "vtk3DSMesh.h"

#include "vtkPointData.h"


#include <algorithm>
#include <exception>
#include <functional>
#include <thread>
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
} // namespace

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
      refs[size_t(o.mesh_index)].matrix = o.matrix;
    }
  }
  return refs;
}

// A whole read split over threads: each decodes its share of the objects
// (the plan of the index for that many threads) and converts them through
// on_mesh at once; the first share runs on the calling thread, which alone
// reports progress.  The scenes then merge into one, as a whole read gives
// it: meshes by index, lights and cameras in file order.  Only for a clean
// file (no warning, every material defined: placeholders are numbered per
// share); false otherwise, and the caller reads it whole.
bool ReadThreaded(vtkAlgorithm* self, const char* path, const lib3dsc::FileIndex& index, unsigned threads,
  lib3dsc::Scene& scene, const lib3dsc::ReadOptions& opt, uint64_t& bytesRead)
{
  const lib3dsc::RankPlan plan = lib3dsc::assign_ranks(index, threads);
  std::vector<lib3dsc::Scene> scenes(threads);
  std::vector<lib3dsc::ReadResult> results(threads);
  std::vector<lib3dsc::ReadStats> stats(threads);
  auto readShare = [&](unsigned t) {
    lib3dsc::ReadOptions o = opt;
    double reported = 0.0; // lives as long as the read that reports into it
    if (t == 0)
    {
      o.on_progress = [&](uint64_t done, uint64_t total) { ReportProgress(self, reported, done, total); };
    }
    try
    {
      results[t] = lib3dsc::read_objects(path, index, plan.objects_of(t), scenes[t], o, &stats[t]);
    }
    catch (const std::exception& e)
    {
      results[t].ok = false;
      results[t].message = e.what();
    }
  };
  self->UpdateProgress(0.0);
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < threads; ++t)
  {
    workers.emplace_back(readShare, t);
  }
  readShare(0);
  for (std::thread& w : workers)
  {
    w.join();
  }
  for (unsigned t = 0; t < threads; ++t)
  {
    if (!results[t] || scenes[t].warning_count || scenes[t].materials.size() != scenes[0].materials.size())
    {
      return false;
    }
    for (const lib3dsc::Material& m : scenes[t].materials)
    {
      if (!m.defined)
      {
        return false;
      }
    }
  }
  bytesRead = 0;
  for (const lib3dsc::ReadStats& st : stats)
  {
    bytesRead += st.bytes_read; // the shared chunks once per thread
  }
  std::vector<std::vector<lib3dsc::Light>> lights(threads);
  std::vector<std::vector<lib3dsc::Camera>> cameras(threads);
  uint32_t meshes = 0;
  for (unsigned t = 0; t < threads; ++t)
  {
    lights[t] = std::move(scenes[t].lights);
    cameras[t] = std::move(scenes[t].cameras);
    meshes += scenes[t].mesh_count;
  }
  scene = std::move(scenes[0]);
  scene.lights.clear();
  scene.cameras.clear();
  scene.mesh_count = meshes;
  std::vector<size_t> nextLight(threads, 0), nextCamera(threads, 0);
  for (size_t o = 0; o < index.objects.size(); ++o)
  {
    const unsigned t = plan.object_rank[o];
    if (index.objects[o].kind == lib3dsc::ObjectKind::light && nextLight[t] < lights[t].size())
    {
      scene.lights.push_back(std::move(lights[t][nextLight[t]++]));
    }
    else if (index.objects[o].kind == lib3dsc::ObjectKind::camera && nextCamera[t] < cameras[t].size())
    {
      scene.cameras.push_back(std::move(cameras[t][nextCamera[t]++]));
    }
  }
  for (unsigned t = 0; t < threads; ++t)
  {
    if (nextLight[t] != lights[t].size() || nextCamera[t] != cameras[t].size())
    {
      return false; // an object gave other than one light or camera: read it whole
    }
  }
  return true;
}

// Threads for a whole read (requested: NumberOfThreads): asked for, or one
// per core (at most 8) for a file of 16 MB or more; 1 for a share (its piece
// is already one of several).
unsigned ThreadsFor(const char* path, int pieces, int requested)
{
  int64_t mtime = 0, size = 0;
  if (pieces > 1)
  {
    return 1;
  }
  if (requested > 0)
  {
    return unsigned(requested);
  }
  if (!FileStamp(path, mtime, size) || size < (int64_t(16) << 20))
  {
    return 1;
  }
  return std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
}

lib3dsc::ReadResult ReadShare(vtkAlgorithm* self, const char* path, int piece, int pieces, int requested,
  lib3dsc::Scene& scene, lib3dsc::ReadOptions opt, Share& share, const std::function<void()>& restart,
  const lib3dsc::FileIndex* known)
{
  share = Share();
  lib3dsc::FileIndex index;
  // The index, made here unless known; false when the file cannot be indexed.
  auto indexed = [&](const lib3dsc::ReadOptions& io) -> bool {
    if (known)
    {
      index = *known;
      return true;
    }
    return bool(lib3dsc::index_path(path, index, io));
  };
  const std::function<void(lib3dsc::Mesh&)> onMesh = opt.on_mesh;
  if (pieces > 1)
  {
    lib3dsc::ReadOptions io;
    io.strict = opt.strict;
    try
    {
      share.whole = !indexed(io) || Morphs(index.keyframer);
    }
    catch (const std::exception&)
    {
      share.whole = true; // the read below says what is wrong
    }
  }
  // A whole read in one thread names the meshes as they come; a share or a
  // threaded read knows them from the index (each mesh its own slot, so
  // threads never write the same one).
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    if (share.whole && share.refs.size() == m.index)
    {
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
    lib3dsc::ReadResult r;
    const unsigned threads = ThreadsFor(path, pieces, requested);
    bool done = false;
    if (threads > 1 && indexed(lib3dsc::ReadOptions{}) && !Morphs(index.keyframer))
    {
      // meshes come in share order: references by whole-file index
      share.refs = RefsOf(index);
      done = ReadThreaded(self, path, index, threads, scene, opt, share.bytesRead);
      if (!done && restart)
      {
        restart(); // what on_mesh kept of the attempt goes: the whole read delivers it again
      }
    }
    if (done)
    {
      r.ok = true;
    }
    else
    {
      share.refs.clear();
      r = ReadWithProgress(self, path, scene, opt);
    }
    for (size_t m = 0; m < share.refs.size(); ++m)
    {
      share.meshPiece.push_back(int32_t(m % size_t(pieces)));
    }
    int64_t mtime = 0, size = 0;
    if (!done)
    {
      share.bytesRead = FileStamp(path, mtime, size) ? uint64_t(size) : 0;
    }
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

bool IndexFile(const char* path, bool strict, lib3dsc::FileIndex& index)
{
  lib3dsc::ReadOptions opt;
  opt.strict = strict;
  try
  {
    return bool(lib3dsc::index_path(path, index, opt));
  }
  catch (const std::exception&)
  {
    return false;
  }
}

bool AnimatedFrames(const lib3dsc::FileIndex& index, lib3dsc::FrameRange& frames)
{
  const lib3dsc::Placer placer(index.keyframer, RefsOf(index));
  frames = placer.frames();
  return placer.is_animated();
}

ReadKey KeyOf(const char* path, bool strict, bool withNormals, int piece, int pieces, int threads)
{
  ReadKey k;
  k.threads = threads;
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
  lib3dsc::ReadOptions opt;
  opt.strict = readKey.strict;
  MeshCollector collect(readKey.withNormals);
  opt.on_mesh = [&](lib3dsc::Mesh& m) { collect.Store(m.index, collect.Convert(m)); };
  c->result = ReadShare(self, readKey.fileName.c_str(), readKey.piece, readKey.pieces, readKey.threads, c->scene,
    opt, c->share, [&] { collect.Meshes().clear(); });
  const std::vector<vtkSmartPointer<vtkPolyData>>& read = collect.Meshes();
  if (!c->result)
  {
    c->meshes.clear();
    return false;
  }
  // Meshes by whole-file index, another piece's left null.
  const size_t count = c->share.refs.size();
  c->meshes.assign(count, nullptr);
  for (size_t i = 0; i < read.size() && i < count; ++i)
  {
    c->meshes[i] = read[i];
  }
  c->reversed.resize(c->meshes.size());
  c->materials = MaterialTable(c->scene.materials);
  c->placer.reset(new lib3dsc::Placer(c->scene.keyframer, c->share.refs));
  c->tree.reset(new lib3dsc::KeyframerTree(c->scene.keyframer));
  c->cameraLightNodes = lib3dsc::camera_light_nodes(c->scene);
  return true;
}

} // namespace vtk3ds
