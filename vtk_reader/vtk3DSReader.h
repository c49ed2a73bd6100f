// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtk3DSReader
 * @brief   read Autodesk 3D Studio files (.3ds, .prj, .mli) into a partitioned collection
 *
 * One vtkPolyData per mesh object, in file order, each in its own
 * vtkPartitionedDataSet named after the object.  The vtkDataAssembly mirrors
 * the keyframer hierarchy when the file has one (meshes no node names go
 * under the root), and lists the meshes flat otherwise.
 *
 * Each polydata holds the file's vertices and one triangle per face, plus:
 * - point data "TCoords" (active texture coordinates) when the file has UVs;
 * - point data "Normals" (active normals) from the smoothing groups: faces
 *   that share a group bit at a vertex share a normal, group 0 is faceted;
 *   vertices are copied where the groups split them (the copies follow the
 *   file's vertices, so bounds are unchanged).  ComputeNormals off keeps the
 *   file's vertices only, without normals;
 * - cell data "MaterialIndex" (into the material table, -1 none),
 *   "SmoothingGroups" (the face's group mask) and "EdgeFlags" (the face's
 *   flag word: bit 0 CA, 1 BC, 2 AB visible, 3/4 U/V wrap);
 * - field data "ObjectName", "MeshMatrix" (12 floats: X, Y, Z axes, origin)
 *   and the material table.
 *
 * The material table, in the field data of every polydata and of the
 * collection: "MaterialNames", "MaterialAmbient", "MaterialDiffuse",
 * "MaterialSpecular" (RGB 0..1), "MaterialShininess",
 * "MaterialShininessStrength", "MaterialTransparency",
 * "MaterialSelfIllumination" (0..1), "MaterialTwoSided", "MaterialShading",
 * "MaterialTextureFile" (the first texture map's file name, or empty); and
 * one row per map: "MapMaterial" (material index), "MapKind" ("texture1",
 * "bump", ...), "MapFileName", "MapAmount", "MapUScale", "MapVScale",
 * "MapUOffset", "MapVOffset", "MapRotation" (degrees), "MapTiling".
 * The collection's field data also holds the lights ("LightNames",
 * "LightPositions", "LightColors", "LightMultipliers", "LightOff",
 * "LightSpot", "LightTargets", "LightHotspots", "LightFalloffs"), the cameras
 * ("CameraNames", "CameraPositions", "CameraTargets", "CameraRolls",
 * "CameraLenses" in mm, "CameraRanges"), "FrameRange" when the file has one,
 * and "Warnings" (what lenient mode survived).
 *
 * A material library (.mli) gives an empty collection with the material table.
 * A file that cannot be read gives vtkErrorMacro with the parser's message
 * (byte offset and chunk path) and no output.  In parallel, partition i is
 * kept on piece i % pieces; the assembly is the same on every piece.
 */
#ifndef vtk3DSReader_h
#define vtk3DSReader_h

#include "vtk3DSReaderExport.h"  // For export macro
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

class VTK3DSREADER_EXPORT vtk3DSReader : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtk3DSReader* New();
  vtkTypeMacro(vtk3DSReader, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read.  No default.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /**
   * Compute smoothing-group normals (and split vertices for them).  Default on.
   */
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  vtkBooleanMacro(ComputeNormals, bool);
  ///@}

  ///@{
  /**
   * Strict mode: every problem lenient mode would survive is an error.  Default off.
   */
  vtkSetMacro(Strict, bool);
  vtkGetMacro(Strict, bool);
  vtkBooleanMacro(Strict, bool);
  ///@}

  /**
   * Whether the file starts with a 3DS, project or material-library root
   * chunk.  Reads 6 bytes; silent.
   */
  static int CanReadFile(VTK_FILEPATH const char* filename);

protected:
  vtk3DSReader();
  ~vtk3DSReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtk3DSReader(const vtk3DSReader&) = delete;
  void operator=(const vtk3DSReader&) = delete;

  char* FileName = nullptr;
  bool ComputeNormals = true;
  bool Strict = false;
};

#endif
