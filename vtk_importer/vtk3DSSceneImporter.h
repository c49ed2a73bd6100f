// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtk3DSSceneImporter
 * @brief   import an Autodesk 3D Studio scene (.3ds, .prj) into a renderer
 *
 * The scene as the artist made it: placed by the keyframer, lit by the
 * file's lights, seen through its cameras, textured.  (VTK's own
 * vtk3DSImporter, in IOImport, ignores the keyframer, the texture
 * coordinates and the lens; this class is distinct from it.)
 *
 * - Actors: one per drawn instance (lib3dsc::Placer: every object node that
 *   draws a mesh, then each mesh no node draws) and material part of its
 *   mesh, UserMatrix = the instance's transform (stored vertices to drawn
 *   ones).  The mappers are per mesh and material, shared by every instance;
 *   an instance whose transform mirrors gets the part's mapper with the
 *   triangles wound the other way (one per part, made once).
 * - vtkProperty per material (vtk_importer/README.md has the mapping),
 *   textures found by lib3dsc::TextureFinder in the model's folder and the
 *   texture search path, read with vtkImageReader2Factory; a texture missing
 *   or unreadable is a warning (vtkWarningMacro and GetWarning).
 * - Cameras (GetNumberOfCameras, GetCameraName, SetCamera; the first camera
 *   is active by default) and lights (vtkLight scene lights).
 * - Animation: one (index 0) when the keyframer animates.  Frames are
 *   seconds at FrameRate (default 30, 3ds Max's); UpdateTimeStep re-places
 *   the actors, cameras and lights when the animation is enabled.
 * Names (GetCameraName, GetOutputsDescription) are UTF-8 (lib3dsc::to_utf8).
 */
#ifndef vtk3DSSceneImporter_h
#define vtk3DSSceneImporter_h

#include "lib3dscVTKImporterModule.h" // For export macro
#include "vtkImporter.h"

#include <string> // for std::string

class vtkCamera;

class LIB3DSCVTKIMPORTER_EXPORT vtk3DSSceneImporter : public vtkImporter
{
public:
  static vtk3DSSceneImporter* New();
  vtkTypeMacro(vtk3DSSceneImporter, vtkImporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to import.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /// Folders searched for textures after the model's own folder, in order.
  void AddTextureSearchPath(const char* folder);
  void ClearTextureSearchPaths();
  int GetNumberOfTextureSearchPaths();
  const char* GetTextureSearchPath(int index);
  ///@}

  ///@{
  /// Frames per second of the file's keyframer time (a 3DS file stores no
  /// rate; 30 is 3ds Max's default).  Frame f is at f / FrameRate seconds.
  vtkSetClampMacro(FrameRate, double, 1e-6, 1e6);
  vtkGetMacro(FrameRate, double);
  ///@}

  /// The warnings of the last Read (textures missing or unreadable, the
  /// file's lenient-mode warnings, the keyframer's and the first placement's),
  /// one line each, UTF-8.
  int GetNumberOfWarnings();
  const char* GetWarning(int index);

  /// The file's camera `index` (posed at the current time), or nullptr.
  vtkCamera* GetFileCamera(vtkIdType index);

  /// The keyframer frame the scene is placed at.
  vtkGetMacro(CurrentFrame, double);

  std::string GetOutputsDescription() override;
  vtkIdType GetNumberOfAnimations() override;
  std::string GetAnimationName(vtkIdType animationIndex) override;
  void EnableAnimation(vtkIdType animationIndex) override;
  void DisableAnimation(vtkIdType animationIndex) override;
  bool IsAnimationEnabled(vtkIdType animationIndex) override;
  vtkIdType GetNumberOfCameras() override;
  std::string GetCameraName(vtkIdType cameraIndex) override;
  /// Makes the file's camera the renderer's active one; negative: keep the
  /// renderer's own.  Applies at once after Read, else at Read.
  void SetCamera(vtkIdType cameraIndex) override;
  /// The keyframer's segment in seconds; timeSteps at frameRate from its start
  /// (the segment's integer frames when frameRate <= 0).
  bool GetTemporalInformation(vtkIdType animationIndex, double frameRate, int& nbTimeSteps,
    double timeRange[2], vtkDoubleArray* timeSteps) override;
  /// Places the scene at timeStep seconds (frame timeStep * FrameRate) when
  /// the animation is enabled; otherwise nothing changes.
  void UpdateTimeStep(double timeStep) override;

protected:
  vtk3DSSceneImporter();
  ~vtk3DSSceneImporter() override;

  int ImportBegin() override;
  void ImportActors(vtkRenderer* renderer) override;
  void ImportCameras(vtkRenderer* renderer) override;
  void ImportLights(vtkRenderer* renderer) override;
  void ImportEnd() override;

  char* FileName = nullptr;
  double FrameRate = 30.0;
  double CurrentFrame = 0.0;

private:
  vtk3DSSceneImporter(const vtk3DSSceneImporter&) = delete;
  void operator=(const vtk3DSSceneImporter&) = delete;

  struct Internals;
  Internals* Internal;
};

#endif
