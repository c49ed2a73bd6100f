// SPDX-License-Identifier: BSD-3-Clause
#include "vtk3DSSceneImporter.h"

#include "vtk3DSImportMaterials.h"
#include "vtk3DSImportParts.h"
#include "vtk3DSImportViews.h"
#include "vtk3DSMesh.h"            // vtk_common: MeshToPolyData

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"

#include <lib3dsc/placement.hpp>
#include <lib3dsc/posing.hpp>
#include <lib3dsc/text.hpp>
#include <lib3dsc/texture.hpp>

#include <cmath>
#include <memory>
#include <sstream>

namespace
{
// A mesh's faces of one material, and their mappers (the rewound one made
// when a mirroring instance first needs it).
struct MeshPart
{
  int material = -1;
  vtkSmartPointer<vtkPolyData> poly;
  vtkSmartPointer<vtkPolyDataMapper> mapper, rewound;
};

// One drawn instance (lib3dsc::DrawnInstance): its actors, one per part of
// the mesh it draws.
struct Instance
{
  uint32_t mesh = 0;
  std::vector<vtkSmartPointer<vtkActor>> actors;
};

vtkSmartPointer<vtkPolyDataMapper> MapperOf(vtkPolyData* poly)
{
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff(); // the cell data are indices, not colours
  return mapper;
}
} // namespace

struct vtk3DSSceneImporter::Internals
{
  std::vector<std::string> searchPath;
  std::vector<std::string> warnings;
  lib3dsc::Scene scene; // its meshes dropped once converted
  std::unique_ptr<lib3dsc::Placer> placer;
  std::unique_ptr<lib3dsc::KeyframerTree> tree;
  lib3dsc::CameraLightNodes cameraLightNodes;
  std::vector<std::vector<MeshPart>> parts; // per mesh
  std::vector<vtk3ds::ImportedMaterial> materials;
  vtkSmartPointer<vtkProperty> defaultProperty;
  std::vector<Instance> instances;
  std::vector<vtkSmartPointer<vtkCamera>> cameras;
  std::vector<vtkSmartPointer<vtkLight>> lights;
  vtkIdType activeCamera = 0;
  bool animationEnabled = false;
  vtkRenderer* renderer = nullptr; // the one imported into (not owned)
  vtkSmartPointer<vtkCamera> ownCamera; // the renderer's active camera before a file's

  void Clear()
  {
    if (this->renderer)
    {
      for (Instance& inst : this->instances)
        for (vtkActor* a : inst.actors)
          this->renderer->RemoveActor(a);
      for (vtkLight* l : this->lights)
        this->renderer->RemoveLight(l);
      if (this->ownCamera)
        this->renderer->SetActiveCamera(this->ownCamera);
    }
    this->renderer = nullptr;
    this->ownCamera = nullptr;
    this->warnings.clear();
    this->scene = lib3dsc::Scene();
    this->placer.reset();
    this->tree.reset();
    this->cameraLightNodes = lib3dsc::CameraLightNodes();
    this->parts.clear();
    this->materials.clear();
    this->instances.clear();
    this->cameras.clear();
    this->lights.clear();
  }

  // The actors of instance inst drawing mesh `mesh`: those it has are kept
  // (a morph changes their mapper and material), one per part.
  void MakeActors(Instance& inst, uint32_t mesh)
  {
    const std::vector<MeshPart>& meshParts = this->parts[mesh];
    while (inst.actors.size() > meshParts.size())
    {
      this->renderer->RemoveActor(inst.actors.back());
      inst.actors.pop_back();
    }
    while (inst.actors.size() < meshParts.size())
    {
      inst.actors.push_back(vtkSmartPointer<vtkActor>::New());
      this->renderer->AddActor(inst.actors.back());
    }
    inst.mesh = mesh;
    for (size_t p = 0; p < meshParts.size(); ++p)
    {
      const MeshPart& part = meshParts[p];
      vtkActor* actor = inst.actors[p];
      actor->SetMapper(part.mapper);
      const bool known = part.material >= 0 && size_t(part.material) < this->materials.size();
      const vtk3ds::ImportedMaterial* m = known ? &this->materials[size_t(part.material)] : nullptr;
      if (m && m->texture && part.poly->GetPointData()->GetTCoords())
      {
        actor->SetProperty(m->texturedProperty);
        actor->SetTexture(m->texture);
        vtkNew<vtkInformation> keys;
        keys->Set(vtkProp::GeneralTextureTransform(), m->uvTransform.data(), 16);
        actor->SetPropertyKeys(keys);
      }
      else
      {
        actor->SetProperty(m ? m->property.Get() : this->defaultProperty.Get());
        actor->SetTexture(nullptr);
        actor->SetPropertyKeys(nullptr);
      }
    }
  }

  // Actors, cameras and lights where the keyframer has them at frame; the
  // placement's warnings (morph targets refused).
  std::vector<std::string> PlaceAt(double frame)
  {
    lib3dsc::PlaceOptions opt;
    opt.frame = frame;
    const lib3dsc::Placement at = this->placer->place(opt);
    this->instances.resize(at.drawn.size());
    for (size_t i = 0; i < at.drawn.size(); ++i)
    {
      const lib3dsc::DrawnInstance& d = at.drawn[i];
      Instance& inst = this->instances[i];
      if (inst.actors.empty() || inst.mesh != d.mesh)
        this->MakeActors(inst, d.mesh);
      vtkNew<vtkMatrix4x4> matrix;
      matrix->DeepCopy(d.transform.data());
      std::vector<MeshPart>& meshParts = this->parts[d.mesh];
      for (size_t p = 0; p < meshParts.size(); ++p)
      {
        MeshPart& part = meshParts[p];
        if (d.mirrors && !part.rewound)
          part.rewound = MapperOf(vtk3ds::Rewound(part.poly));
        vtkActor* actor = inst.actors[p];
        actor->SetMapper(d.mirrors ? part.rewound : part.mapper);
        actor->SetUserMatrix(matrix);
        actor->SetVisibility(d.hidden ? 0 : 1);
      }
    }
    const lib3dsc::PosedCamerasAndLights posed =
      lib3dsc::pose_cameras_and_lights(this->scene, this->cameraLightNodes, this->tree->evaluate(frame));
    for (size_t c = 0; c < this->cameras.size(); ++c)
      // The FOV track's angle, else 2400 / lens: the reader's rule (vtk_importer/README.md).
      vtk3ds::SetCamera(this->cameras[c], posed.cameras[c], posed.camera_fov[c]);
    for (size_t l = 0; l < this->lights.size(); ++l)
      vtk3ds::SetLight(this->lights[l], posed.lights[l], posed.light_hidden[l]);
    return at.warnings;
  }

  // The file's camera activeCamera, or (negative) the renderer's own again.
  void UseCamera()
  {
    if (!this->renderer)
      return;
    if (!this->ownCamera)
      this->ownCamera = this->renderer->GetActiveCamera();
    if (this->activeCamera >= 0 && size_t(this->activeCamera) < this->cameras.size())
      this->renderer->SetActiveCamera(this->cameras[size_t(this->activeCamera)]);
    else
      this->renderer->SetActiveCamera(this->ownCamera);
  }
};

vtkStandardNewMacro(vtk3DSSceneImporter);

vtk3DSSceneImporter::vtk3DSSceneImporter()
  : Internal(new Internals)
{
}

vtk3DSSceneImporter::~vtk3DSSceneImporter()
{
  this->SetFileName(nullptr);
  delete this->Internal;
}

void vtk3DSSceneImporter::AddTextureSearchPath(const char* folder)
{
  if (folder)
  {
    this->Internal->searchPath.emplace_back(folder);
    this->Modified();
  }
}

void vtk3DSSceneImporter::ClearTextureSearchPaths()
{
  this->Internal->searchPath.clear();
  this->Modified();
}

int vtk3DSSceneImporter::GetNumberOfTextureSearchPaths()
{
  return int(this->Internal->searchPath.size());
}

const char* vtk3DSSceneImporter::GetTextureSearchPath(int index)
{
  const auto& p = this->Internal->searchPath;
  return index >= 0 && size_t(index) < p.size() ? p[size_t(index)].c_str() : nullptr;
}

int vtk3DSSceneImporter::GetNumberOfWarnings()
{
  return int(this->Internal->warnings.size());
}

const char* vtk3DSSceneImporter::GetWarning(int index)
{
  const auto& w = this->Internal->warnings;
  return index >= 0 && size_t(index) < w.size() ? w[size_t(index)].c_str() : nullptr;
}

vtkCamera* vtk3DSSceneImporter::GetFileCamera(vtkIdType index)
{
  const auto& c = this->Internal->cameras;
  return index >= 0 && size_t(index) < c.size() ? c[size_t(index)].Get() : nullptr;
}

int vtk3DSSceneImporter::ImportBegin()
{
  Internals& in = *this->Internal;
  in.Clear();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName");
    return 0;
  }
  lib3dsc::ReadResult r = lib3dsc::read_path(this->FileName, in.scene);
  if (!r)
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << r.message);
    in.scene = lib3dsc::Scene();
    return 0;
  }
  for (const std::string& w : in.scene.warnings)
    in.warnings.push_back(lib3dsc::to_utf8(w));
  in.placer.reset(new lib3dsc::Placer(in.scene));
  in.tree.reset(new lib3dsc::KeyframerTree(in.scene.keyframer));
  in.cameraLightNodes = lib3dsc::camera_light_nodes(in.scene);
  for (const std::string& w : in.placer->warnings())
    in.warnings.push_back(lib3dsc::to_utf8(w));
  lib3dsc::SmoothNormals sn;
  in.parts.resize(in.scene.meshes.size());
  for (size_t i = 0; i < in.scene.meshes.size(); ++i)
  {
    vtkSmartPointer<vtkPolyData> poly = vtk3ds::MeshToPolyData(in.scene.meshes[i], true, sn);
    for (auto& part : vtk3ds::SplitByMaterial(poly))
    {
      MeshPart mp;
      mp.material = part.first;
      mp.poly = part.second;
      mp.mapper = MapperOf(mp.poly);
      in.parts[i].push_back(mp);
    }
  }
  in.scene.meshes.clear(); // the Placer keeps what it needs; the polydata hold the geometry
  in.scene.meshes.shrink_to_fit();
  lib3dsc::TextureFinder finder = lib3dsc::TextureFinder::for_model(this->FileName, in.searchPath);
  for (const lib3dsc::Material& m : in.scene.materials)
    in.materials.push_back(vtk3ds::ImportMaterial(m, finder, in.warnings));
  in.defaultProperty = vtk3ds::DefaultProperty();
  for (const std::string& w : in.warnings)
    vtkWarningMacro(<< this->FileName << ": " << w);
  in.renderer = this->Renderer;
  this->CurrentFrame = in.placer->frames().start;
  return 1;
}

void vtk3DSSceneImporter::ImportActors(vtkRenderer*)
{
  // Placed with the cameras and lights in ImportEnd, once those exist.
}

void vtk3DSSceneImporter::ImportCameras(vtkRenderer*)
{
  Internals& in = *this->Internal;
  for (size_t c = 0; c < in.scene.cameras.size(); ++c)
    in.cameras.push_back(vtkSmartPointer<vtkCamera>::New());
}

void vtk3DSSceneImporter::ImportLights(vtkRenderer* renderer)
{
  Internals& in = *this->Internal;
  for (size_t l = 0; l < in.scene.lights.size(); ++l)
  {
    in.lights.push_back(vtkSmartPointer<vtkLight>::New());
    renderer->AddLight(in.lights.back());
  }
}

void vtk3DSSceneImporter::ImportEnd()
{
  Internals& in = *this->Internal;
  for (const std::string& w : in.PlaceAt(this->CurrentFrame))
  {
    in.warnings.push_back(lib3dsc::to_utf8(w));
    vtkWarningMacro(<< this->FileName << ": " << in.warnings.back());
  }
  in.UseCamera();
  if (in.renderer)
    in.renderer->ResetCameraClippingRange();
}

vtkIdType vtk3DSSceneImporter::GetNumberOfAnimations()
{
  return this->Internal->placer && this->Internal->placer->is_animated() ? 1 : 0;
}

std::string vtk3DSSceneImporter::GetAnimationName(vtkIdType animationIndex)
{
  return animationIndex == 0 && this->GetNumberOfAnimations() == 1 ? "Keyframer" : "";
}

void vtk3DSSceneImporter::EnableAnimation(vtkIdType animationIndex)
{
  if (animationIndex == 0)
    this->Internal->animationEnabled = true;
}

void vtk3DSSceneImporter::DisableAnimation(vtkIdType animationIndex)
{
  if (animationIndex == 0)
    this->Internal->animationEnabled = false;
}

bool vtk3DSSceneImporter::IsAnimationEnabled(vtkIdType animationIndex)
{
  return animationIndex == 0 && this->Internal->animationEnabled;
}

vtkIdType vtk3DSSceneImporter::GetNumberOfCameras()
{
  return vtkIdType(this->Internal->scene.cameras.size());
}

std::string vtk3DSSceneImporter::GetCameraName(vtkIdType cameraIndex)
{
  const auto& c = this->Internal->scene.cameras;
  return cameraIndex >= 0 && size_t(cameraIndex) < c.size() ? lib3dsc::to_utf8(c[size_t(cameraIndex)].name)
                                                             : std::string();
}

void vtk3DSSceneImporter::SetCamera(vtkIdType cameraIndex)
{
  this->Internal->activeCamera = cameraIndex;
  this->Internal->UseCamera();
}

bool vtk3DSSceneImporter::GetTemporalInformation(vtkIdType animationIndex, double frameRate,
  int& nbTimeSteps, double timeRange[2], vtkDoubleArray* timeSteps)
{
  if (animationIndex != 0 || this->GetNumberOfAnimations() != 1)
    return false;
  const lib3dsc::FrameRange frames = this->Internal->placer->frames();
  timeRange[0] = frames.start / this->FrameRate;
  timeRange[1] = frames.end / this->FrameRate;
  std::vector<double> steps;
  if (frameRate > 0)
  {
    const double duration = timeRange[1] - timeRange[0];
    const long n = long(std::floor(duration * frameRate + 1e-9)) + 1;
    for (long i = 0; i < n; ++i)
      steps.push_back(timeRange[0] + double(i) / frameRate);
  }
  else
  {
    for (double f = frames.start; f <= frames.end; f += 1)
      steps.push_back(f / this->FrameRate);
  }
  nbTimeSteps = int(steps.size());
  if (timeSteps)
  {
    timeSteps->SetNumberOfComponents(1);
    timeSteps->SetNumberOfTuples(vtkIdType(steps.size()));
    for (size_t i = 0; i < steps.size(); ++i)
      timeSteps->SetValue(vtkIdType(i), steps[i]);
  }
  return true;
}

void vtk3DSSceneImporter::UpdateTimeStep(double timeStep)
{
  Internals& in = *this->Internal;
  if (!in.placer || !in.animationEnabled || !in.renderer)
    return;
  this->CurrentFrame = timeStep * this->FrameRate;
  in.PlaceAt(this->CurrentFrame);
  in.renderer->ResetCameraClippingRange();
}

std::string vtk3DSSceneImporter::GetOutputsDescription()
{
  const Internals& in = *this->Internal;
  std::ostringstream out;
  size_t actors = 0;
  for (const Instance& inst : in.instances)
    actors += inst.actors.size();
  out << in.instances.size() << " drawn instances (" << actors << " actors), " << in.cameras.size()
      << " cameras, " << in.lights.size() << " lights, " << in.materials.size() << " materials\n";
  for (const lib3dsc::Camera& c : in.scene.cameras)
    out << "camera " << lib3dsc::to_utf8(c.name) << "\n";
  for (const lib3dsc::Light& l : in.scene.lights)
    out << (l.spot ? "spot " : "omni ") << lib3dsc::to_utf8(l.name) << "\n";
  for (const lib3dsc::Material& m : in.scene.materials)
    out << "material " << lib3dsc::to_utf8(m.name) << "\n";
  return out.str();
}

void vtk3DSSceneImporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "CurrentFrame: " << this->CurrentFrame << "\n";
  os << indent << "TextureSearchPaths: " << this->Internal->searchPath.size() << "\n";
}
