// SPDX-License-Identifier: BSD-3-Clause
// The reader's pipeline: information (time steps), data (which read, which
// placement, the collection put together) and its settings.  Its parts:
// vtk3DSSceneCache (reading, the cache), vtk3DSMesh (mesh to polydata),
// vtk3DSPlacement (Keyframer partitions), vtk3DSAssembly (the node tree),
// vtk3DSFieldData (materials, cameras, lights), vtk3DSAppearance (material
// colours, texture files).
#include "vtk3DSReader.h"
#include "vtk3DSParallel.h"
#include "vtk3DSRangeCache.h"

#include "vtk3DSAppearance.h"
#include "vtk3DSAssembly.h"
#include "vtk3DSFieldData.h"
#include "vtk3DSMesh.h"
#include "vtk3DSPlacement.h"
#include "vtk3DSSceneCache.h"

#include "lib3dsc/text.hpp"

#include "vtkCompositeDataSet.h"
#include "vtkDataAssembly.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTypeUInt64Array.h"

#include <lib3dsc/index.hpp>
#include <lib3dsc/placement.hpp>
#include <lib3dsc/posing.hpp>
#include <lib3dsc/scene.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtk3DSReader);

namespace
{
// The appearance arrays the settings ask for (vtk3DSAppearance.h) on parts,
// each material's texture file in perMaterial; returns the texture lookup's
// warnings.
std::vector<std::string> Dress(const lib3dsc::Scene& scene, std::vector<vtkSmartPointer<vtkPolyData>>& parts,
  bool colors, bool textures, const std::string& fileName, const std::vector<std::string>& searchPath,
  vtkStringArray* perMaterial)
{
  std::vector<vtk3ds::Rgb8> diffuse;
  std::vector<std::string> files, warnings;
  vtk3ds::Appearance look;
  if (colors)
  {
    diffuse = vtk3ds::DiffuseColors(scene.materials);
    look.colors = &diffuse;
  }
  if (textures)
  {
    files = vtk3ds::TextureFiles(scene.materials, fileName, searchPath, &warnings);
    look.textures = &files;
  }
  vtk3ds::AddAppearance(parts, look);
  perMaterial->SetNumberOfValues(vtkIdType(scene.materials.size()));
  for (size_t m = 0; m < scene.materials.size(); ++m)
  {
    perMaterial->SetValue(vtkIdType(m), m < files.size() ? files[m] : std::string());
  }
  return warnings;
}
} // namespace

// The file as read for Keyframer placement (vtk3DSSceneCache.h), kept across updates.
struct vtk3DSReader::Cache : vtk3ds::SceneCache
{
};

// An index pass and the file it is of (name, mtime, size, Strict).
struct vtk3DSReader::KeptIndex
{
  vtk3ds::ReadKey key;
  lib3dsc::FileIndex index;
};

vtk3DSReader::vtk3DSReader()
  : MaterialTextureFiles(vtkStringArray::New())
{
  this->SetNumberOfInputPorts(0);
}

vtk3DSReader::~vtk3DSReader()
{
  this->SetFileName(nullptr);
  delete this->Cached;
  delete this->LastIndex;
  this->MaterialTextureFiles->Delete();
}

int vtk3DSReader::CanReadFile(const char* filename)
{
  if (!filename)
  {
    return 0;
  }
  FILE* f = std::fopen(filename, "rb");
  if (!f)
  {
    return 0;
  }
  unsigned char head[6];
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  return lib3dsc::can_read(head, n) ? 1 : 0;
}

// Reads piece's share of the file into Cached unless Cached already holds
// it; true when it holds a successful read.
bool vtk3DSReader::UpdateCache(int piece, int pieces)
{
  const vtk3ds::ReadKey key =
    vtk3ds::KeyOf(this->FileName, this->Strict, this->ComputeNormals, piece, pieces, this->NumberOfThreads);
  if (this->Cached && key.size >= 0 && this->Cached->key == key)
  {
    return bool(this->Cached->result);
  }
  delete this->Cached;
  this->Cached = new Cache;
  ++this->NumberOfFileReads;
  return this->Cached->Read(key, this);
}

int vtk3DSReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  this->Animates = false;
  // Time steps need the keyframer, at the file's end: a read already made
  // has it; otherwise an index pass finds it (chunk headers and the
  // keyframer section only), so that each piece then reads only its share.
  if (this->Placement != PLACEMENT_KEYFRAMER || !this->FileName || !*this->FileName)
  {
    return 1;
  }
  lib3dsc::FrameRange range;
  const vtk3ds::ReadKey key = vtk3ds::KeyOf(this->FileName, this->Strict, this->ComputeNormals, 0, 1, 0);
  if (this->Cached && key.size >= 0 && this->Cached->key.fileName == key.fileName &&
    this->Cached->key.mtimeNs == key.mtimeNs && this->Cached->key.size == key.size && this->Cached->result)
  {
    if (!this->Cached->placer->is_animated())
    {
      return 1;
    }
    range = this->Cached->placer->frames();
  }
  else
  {
    delete this->LastIndex;
    this->LastIndex = new KeptIndex;
    this->LastIndex->key = key;
    if (!vtk3ds::IndexFile(this->FileName, this->Strict != 0, this->LastIndex->index))
    {
      delete this->LastIndex; // the read says what is wrong
      this->LastIndex = nullptr;
      return 1;
    }
    if (!vtk3ds::AnimatedFrames(this->LastIndex->index, range))
    {
      return 1;
    }
  }
  std::vector<double> steps;
  for (double f = range.start; f <= range.end; f += 1.0)
  {
    steps.push_back(f);
  }
  if (steps.empty())
  {
    steps.push_back(range.start);
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), int(steps.size()));
  const double timeRange[2] = { steps.front(), steps.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), timeRange, 2);
  this->Animates = true;
  return 1;
}

int vtk3DSReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  int status = 0;
  vtk3ds::OnEveryCore(this->NumberOfThreads, [&] { status = this->ReadOutput(outputVector); });
  return status;
}

// One update's read: what the as-stored or the Keyframer path hands the
// output's assembly.  Not copyable: scene and share may point into it.
struct vtk3DSReader::Read
{
  Read() = default;
  Read(const Read&) = delete;
  void operator=(const Read&) = delete;

  lib3dsc::Scene streamed; // as stored: the file's scene, its meshes not kept
  const lib3dsc::Scene* scene = &streamed;
  vtk3ds::Share streamedShare;
  const vtk3ds::Share* share = &streamedShare;
  lib3dsc::ReadResult result;
  std::vector<vtkSmartPointer<vtkPolyData>> parts; // per partitioned dataset, null where this piece has none
  std::vector<std::string> names;
  std::vector<std::vector<unsigned>> byNode;
  vtkSmartPointer<vtkFieldData> materials;
  bool isPosed = false; // cameras and lights as the keyframer poses them at the time step
  lib3dsc::PosedCamerasAndLights posed;
};

int vtk3DSReader::ReadOutput(vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPartitionedDataSetCollection* output = vtkPartitionedDataSetCollection::GetData(outInfo);
  this->MaterialTextureFiles->SetNumberOfValues(0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "A FileName must be specified.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  int piece = 0, pieces = 1;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    pieces = std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  }
  Read read;
  const bool ok = this->Placement == PLACEMENT_AS_STORED
    ? this->ReadAsStored(output, piece, pieces, read)
    : this->ReadPlaced(outInfo, output, piece, pieces, read);
  if (!ok)
  {
    return 0;
  }
  this->AssembleOutput(output, read);
  this->UpdateProgress(1.0);
  return 1;
}

bool vtk3DSReader::ReadFailed(vtkPartitionedDataSetCollection* output, const Read& read)
{
  output->Initialize();
  vtkErrorMacro(<< "Cannot read " << this->FileName << ": " << read.result.message);
  this->SetErrorCode(read.result.error.code == LIB3DSC_E_IO ? vtkErrorCode::CannotOpenFileError
                                                            : vtkErrorCode::FileFormatError);
  return false;
}

bool vtk3DSReader::ReadAsStored(vtkPartitionedDataSetCollection* output, int piece, int pieces, Read& read)
{
  // Streamed, each mesh converted as it comes and not kept.
  lib3dsc::ReadOptions opt;
  opt.strict = this->Strict;
  vtk3ds::MeshCollector collect(this->ComputeNormals != 0);
  vtk3ds::Share& share = read.streamedShare;
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    const bool kept = pieces == 1 || m.index % unsigned(pieces) == unsigned(piece) || !share.whole;
    collect.Store(m.index, kept ? collect.Convert(m) : nullptr);
  };
  ++this->NumberOfFileReads;
  read.result = vtk3ds::ReadShare(this, this->FileName, piece, pieces, this->NumberOfThreads, read.streamed,
    opt, share, [&] { collect.Meshes().clear(); });
  const std::vector<vtkSmartPointer<vtkPolyData>>& mine = collect.Meshes();
  for (const lib3dsc::MeshRef& ref : share.refs)
  {
    read.names.push_back(lib3dsc::to_utf8(ref.name));
  }
  read.parts.assign(read.names.size(), nullptr);
  for (size_t i = 0; i < mine.size() && i < read.parts.size(); ++i)
  {
    if (share.meshPiece[i] == piece)
    {
      read.parts[i] = mine[i];
    }
  }
  if (!read.result)
  {
    return this->ReadFailed(output, read);
  }
  read.materials = vtk3ds::MaterialTable(read.scene->materials);
  read.byNode = vtk3ds::MeshesByNode(*read.scene, read.names);
  return true;
}

bool vtk3DSReader::ReadPlacedOnce(int piece, int pieces, Read& read)
{
  lib3dsc::FileIndex index;
  const vtk3ds::ReadKey key = vtk3ds::KeyOf(this->FileName, this->Strict, this->ComputeNormals, 0, 1, 0);
  const bool kept = this->LastIndex && key.size >= 0 && this->LastIndex->key == key;
  if (kept)
  {
    index = std::move(this->LastIndex->index); // RequestInformation's pass of this very file
  }
  delete this->LastIndex;
  this->LastIndex = nullptr;
  if (!kept && !vtk3ds::IndexFile(this->FileName, this->Strict != 0, index))
  {
    return false;
  }
  lib3dsc::ReadOptions opt;
  opt.strict = this->Strict;
  const std::vector<lib3dsc::MeshRef> refs = vtk3ds::RefsOf(index);
  const lib3dsc::Placement at = lib3dsc::Placer(index.keyframer, refs).place(); // no time asked: the segment start
  vtk3ds::StreamedPlacement streamed(at, this->ComputeNormals != 0, index.keyframer.nodes.empty());
  vtk3ds::Share& share = read.streamedShare;
  opt.on_mesh = [&](lib3dsc::Mesh& m) {
    if (pieces == 1 || !share.whole || m.index % unsigned(pieces) == unsigned(piece))
    {
      streamed.OnMesh(m);
    }
  };
  ++this->NumberOfFileReads;
  read.result = vtk3ds::ReadShare(this, this->FileName, piece, pieces, this->NumberOfThreads, read.streamed, opt,
    share, [&] { streamed.Restart(); }, &index);
  if (!read.result)
  {
    return true; // the caller reports it
  }
  // The placement came from the index: the read must have found the same
  // nodes and meshes (a damaged file may read otherwise; the cache then reads it).
  const lib3dsc::Scene& scene = read.streamed;
  bool same = scene.keyframer.nodes.size() == index.keyframer.nodes.size() && share.refs.size() == refs.size();
  for (size_t i = 0; same && i < refs.size(); ++i)
  {
    same = share.refs[i].name == refs[i].name && share.refs[i].vertex_count == refs[i].vertex_count;
  }
  for (size_t i = 0; same && i < scene.keyframer.nodes.size(); ++i)
  {
    same = scene.keyframer.nodes[i].name == index.keyframer.nodes[i].name;
  }
  if (!same)
  {
    return false;
  }
  read.materials = vtk3ds::MaterialTable(scene.materials);
  vtk3ds::Partitions placed;
  streamed.Finish(scene, share.refs, placed);
  read.parts = std::move(placed.parts);
  read.names = std::move(placed.names);
  if (scene.keyframer.nodes.empty())
  {
    read.byNode = vtk3ds::MeshesByNode(scene, read.names);
    return true;
  }
  read.byNode = std::move(placed.byNode);
  const lib3dsc::KeyframerTree tree(scene.keyframer);
  read.posed = lib3dsc::pose_cameras_and_lights(scene, lib3dsc::camera_light_nodes(scene), tree.evaluate(at.frame));
  read.isPosed = true;
  for (const std::string& w : at.warnings)
  {
    vtkWarningMacro(<< this->FileName << ": " << w);
  }
  return true;
}

bool vtk3DSReader::ReadPlaced(vtkInformation* outInfo, vtkPartitionedDataSetCollection* output, int piece,
  int pieces, Read& read)
{
  // Only a time step of an animated file keeps the file's meshes, for the
  // next time step to place without reading again.
  const vtk3ds::ReadKey key =
    vtk3ds::KeyOf(this->FileName, this->Strict, this->ComputeNormals, piece, pieces, this->NumberOfThreads);
  const bool cached = this->Cached && key.size >= 0 && this->Cached->key == key;
  const bool timeStep = this->Animates && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  if (!cached && !timeStep)
  {
    delete this->Cached;
    this->Cached = nullptr;
    output->Initialize();
    if (this->ReadPlacedOnce(piece, pieces, read))
    {
      return read.result ? true : this->ReadFailed(output, read);
    }
    read.parts.clear(); // what the read gave cannot be placed by the index: the cache reads it again
    read.streamed = lib3dsc::Scene();
  }
  this->UpdateCache(piece, pieces);
  read.result = this->Cached->result;
  read.share = &this->Cached->share;
  if (!read.result)
  {
    return this->ReadFailed(output, read);
  }
  Cache& c = *this->Cached;
  read.scene = &c.scene;
  read.materials = c.materials;
  lib3dsc::PlaceOptions po;
  if (c.placer->is_animated() && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    po.frame = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  const lib3dsc::Placement at = c.placer->place(po);
  const bool stored = read.scene->keyframer.nodes.empty();
  // The last output's partitions go first, so the arrays only the cache
  // still holds can be written again.
  output->Initialize();
  vtk3ds::Partitions placed;
  vtk3ds::PlacePartitions(c, at, piece, pieces, placed);
  read.parts = std::move(placed.parts);
  read.names = std::move(placed.names);
  read.byNode = std::move(placed.byNode);
  if (!stored)
  {
    const double t = at.frame;
    read.posed = lib3dsc::pose_cameras_and_lights(*read.scene, c.cameraLightNodes, c.tree->evaluate(t));
    read.isPosed = true;
    for (const std::string& w : at.warnings)
    {
      vtkWarningMacro(<< this->FileName << ": " << w);
    }
  }
  else
  {
    read.byNode = vtk3ds::MeshesByNode(*read.scene, read.names);
  }
  return true;
}

void vtk3DSReader::AssembleOutput(vtkPartitionedDataSetCollection* output, Read& read)
{
  const lib3dsc::Scene* scene = read.scene;
  std::vector<vtkSmartPointer<vtkPolyData>>& parts = read.parts; // dressed in place
  const std::vector<std::string> textureWarnings = Dress(*scene, parts, this->MaterialColors,
    this->ResolveTextures, this->FileName, this->TextureSearchPaths, this->MaterialTextureFiles);
  std::string said;
  for (const std::string& w : textureWarnings)
  {
    said += w + "\n";
  }
  if (said != this->LastTextureWarnings) // once, not again each time step
  {
    for (const std::string& w : textureWarnings)
    {
      vtkWarningMacro(<< this->FileName << ": " << w);
    }
    this->LastTextureWarnings = said;
  }
  output->SetNumberOfPartitionedDataSets(unsigned(parts.size()));
  for (size_t i = 0; i < parts.size(); ++i)
  {
    vtkNew<vtkPartitionedDataSet> pds;
    if (parts[i])
    {
      // Both ways: a part may be a kept mesh itself (the cache's, of a file without nodes)
      // that an earlier update gave the table.
      if (this->MaterialTableInPartitions)
      {
        vtk3ds::AddMaterialTable(parts[i]->GetFieldData(), read.materials);
      }
      else
      {
        vtk3ds::RemoveMaterialTable(parts[i]->GetFieldData(), read.materials);
      }
      pds->SetPartition(0, parts[i]);
    }
    output->SetPartitionedDataSet(unsigned(i), pds);
    output->GetMetaData(unsigned(i))->Set(vtkCompositeDataSet::NAME(), read.names[i].c_str());
  }
  vtkNew<vtkDataAssembly> assembly;
  vtk3ds::BuildAssembly(assembly, *scene, read.names, read.byNode);
  output->SetDataAssembly(assembly);

  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(read.materials);
  if (read.isPosed)
  {
    vtk3ds::AddPosedArrays(fd, *scene, read.posed);
  }
  else
  {
    vtk3ds::AddSceneArrays(fd, *scene, scene->lights, scene->cameras);
  }
  // What this piece's read took (an index pass, when there was one, not counted).
  auto bytesRead = vtkSmartPointer<vtkTypeUInt64Array>::New();
  bytesRead->SetName("BytesRead");
  bytesRead->InsertNextValue(read.share->bytesRead);
  fd->AddArray(bytesRead);
  output->SetFieldData(fd);
  // last: the caches hold only while no array changes
  vtk3ds::FillRangeCaches(output);

  if (scene->warning_count)
  {
    vtkWarningMacro(<< this->FileName << ": " << scene->warning_count << " warning(s), the first: "
                    << scene->warnings.front());
  }
}

void vtk3DSReader::AddTextureSearchPath(const char* folder)
{
  if (folder)
  {
    this->TextureSearchPaths.emplace_back(folder);
    this->Modified();
  }
}

void vtk3DSReader::ClearTextureSearchPaths()
{
  if (!this->TextureSearchPaths.empty())
  {
    this->TextureSearchPaths.clear();
    this->Modified();
  }
}

int vtk3DSReader::GetNumberOfTextureSearchPaths()
{
  return int(this->TextureSearchPaths.size());
}

const char* vtk3DSReader::GetTextureSearchPath(int i)
{
  return i >= 0 && size_t(i) < this->TextureSearchPaths.size() ? this->TextureSearchPaths[size_t(i)].c_str()
                                                               : nullptr;
}

void vtk3DSReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "Strict: " << (this->Strict ? "On" : "Off") << "\n";
  os << indent << "Placement: " << (this->Placement == PLACEMENT_AS_STORED ? "AsStored" : "Keyframer")
     << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MaterialColors: " << (this->MaterialColors ? "On" : "Off") << "\n";
  os << indent << "MaterialTableInPartitions: " << (this->MaterialTableInPartitions ? "On" : "Off") << "\n";
  os << indent << "ResolveTextures: " << (this->ResolveTextures ? "On" : "Off") << "\n";
  for (const std::string& folder : this->TextureSearchPaths)
  {
    os << indent << "TextureSearchPath: " << folder << "\n";
  }
}
