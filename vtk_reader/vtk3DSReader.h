// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtk3DSReader
 * @brief   read Autodesk 3D Studio files (.3ds, .prj, .mli) into a partitioned collection
 *
 * One vtkPolyData per drawn mesh (Placement Keyframer, the default, below)
 * or per mesh object in file order (AsStored), each in its own
 * vtkPartitionedDataSet named after it.  The vtkDataAssembly mirrors the
 * keyframer hierarchy when the file has one (AsStored: object nodes hold the
 * meshes of their name; Keyframer: their own partition; the rest go under the
 * root), and lists the meshes flat otherwise.
 *
 * Each polydata holds the mesh's vertices (as stored, or placed) and one
 * triangle per face, plus:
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
 * The material table, in the field data of the collection and (unless
 * MaterialTableInPartitions is off) of every polydata: "MaterialNames",
 * "MaterialAmbient", "MaterialDiffuse", "MaterialSpecular" (RGB 0..1),
 * "MaterialShininess", "MaterialShininessStrength", "MaterialTransparency",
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
 * Appearance, for renderers that do not read the material table (both off
 * by default; on in the ParaView plugin).  MaterialColors adds cell data
 * "MaterialColor" to every partition: each face's diffuse colour, 3 x
 * unsigned char 0..255, (150, 150, 150) for a face without a material or
 * with one the file does not define; the cell data's active scalars, so that
 * ParaView's Show colours by it; shown with scalar mapping off (the plugin's
 * "3DS Materials" representation) it draws the materials.  ResolveTextures adds field data
 * "TextureFile" (one string: the full path of the texture file of the
 * lowest-numbered material of the partition's faces whose texture map is
 * found, else empty) and "TextureMaterial" (that material, or -1) to every
 * partition: map names are looked up as lib3dsc::TextureFinder does (file
 * name only, any case, in the model's folder, then each folder of
 * AddTextureSearchPath in order); one not found is a warning.
 * GetMaterialTextureFiles gives the file found for each material.
 *
 * Placement.  Keyframer (the default) draws the scene as 3D Studio's
 * keyframer shows it (lib3dsc/placement.hpp): one partition per drawn
 * instance, in the Placer's order (every object node naming a mesh, then the
 * meshes no node draws, as stored).  Points go through the node's transform,
 * normals through its inverse transpose, triangles are wound the other way
 * where the transform mirrors; the cells and cell data are shared with the
 * other instances of the mesh.  A node hidden at the time asked for gives an
 * empty partition (the number of partitions never changes).  Each placed
 * partition's field data adds "NodeName", "NodeInstance" (INSTANCE_NAME or
 * empty), "NodeIndex" (-1: drawn as stored) and "NodeMatrix" (16 doubles,
 * row-major, stored vertices to drawn ones); "ObjectName" names the mesh
 * drawn.  A file without keyframer nodes gives what AsStored gives.  AsStored
 * is one partition per mesh, in file order, vertices as stored.
 *
 * Time.  With Keyframer placement and an animated keyframer (a track with
 * keys on more than one frame), RequestInformation publishes TIME_STEPS (the
 * segment's integer frames) and TIME_RANGE, and RequestData places at
 * UPDATE_TIME_STEP (fractional frames interpolate); otherwise at the segment
 * start.  The cameras' and lights' positions, targets, roll, colours and
 * cones in the collection's field data are their nodes' at that time
 * (tracks 0xB020 position, 0xB023 FOV, 0xB024 roll, 0xB025 colour, 0xB027
 * hotspot, 0xB028 falloff), with "CameraLenses" 2400 / FOV where a FOV track
 * exists (3D Studio's rule: 50 mm = 48 degrees), plus "CameraFOVs" (degrees:
 * the FOV track's, else 2400 / lens) and "CameraHidden" / "LightHidden" (1
 * where the camera's or light's node is hidden by its hide track, 0xB029,
 * at that time).  These three come with Keyframer placement on a file with
 * keyframer nodes only.  An update that asks for a time step of an animated
 * file reads the file once and keeps it (its meshes, the keyframer) while
 * its name, mtime, size, Strict and ComputeNormals stay the same: a new time
 * step only re-places.  Any other update (no time step asked, as a script's
 * Update(); or a file that does not animate) keeps nothing: each mesh is
 * placed as the file streams, into its own arrays where it can be, so the
 * output is all the memory the read holds; a later time step reads again.
 *
 * A material library (.mli) gives an empty collection with the material table.
 * A file that cannot be read gives vtkErrorMacro with the parser's message
 * (byte offset and chunk path) and no output.  In parallel, each piece reads
 * only its share of the file (an index pass over the chunk headers, objects
 * given to pieces by size with lib3dsc::assign_ranks, a mesh and its drawings
 * on one piece) and keeps those partitions; a file with morph tracks is read
 * whole, mesh i on piece i % pieces.  The assembly is the same on every
 * piece.  Field data BytesRead (vtkTypeUInt64Array, one value): the bytes
 * this piece's read took, the index pass not counted.
 */
#ifndef vtk3DSReader_h
#define vtk3DSReader_h

#include "vtk3DSReaderExport.h"  // For export macro
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

class vtkStringArray;

#include <string> // For TextureSearchPaths
#include <vector> // For TextureSearchPaths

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

  ///@{
  /**
   * Where vertices go: PLACEMENT_KEYFRAMER (default) places every drawn
   * instance by the keyframer, PLACEMENT_AS_STORED gives the file's vertices.
   */
  enum PlacementModes
  {
    PLACEMENT_KEYFRAMER = 0,
    PLACEMENT_AS_STORED = 1
  };
  vtkSetClampMacro(Placement, int, PLACEMENT_KEYFRAMER, PLACEMENT_AS_STORED);
  vtkGetMacro(Placement, int);
  void SetPlacementToKeyframer() { this->SetPlacement(PLACEMENT_KEYFRAMER); }
  void SetPlacementToAsStored() { this->SetPlacement(PLACEMENT_AS_STORED); }
  ///@}

  ///@{
  /**
   * Threads for reading one piece: 0 (the default) one per core, at most 8,
   * for a file of 16 MB or more, else one; 1 always one; N, N threads.  The
   * objects are split over the threads by size, each thread decoding and
   * converting its own (its byte ranges and the chunks all share); the
   * output is the same bit for bit.  A file with warnings, morph tracks or
   * materials it names but does not define is read in one thread.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 64);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Cell data "MaterialColor": each face's diffuse colour (unsigned char
   * RGB; (150, 150, 150) without a defined material), the cell data's
   * active scalars.  Default off.
   */
  vtkSetMacro(MaterialColors, bool);
  vtkGetMacro(MaterialColors, bool);
  vtkBooleanMacro(MaterialColors, bool);
  ///@}

  ///@{
  /**
   * The material table in every partition's field data as well as in the
   * collection's.  Default on; off in the ParaView plugin, whose data
   * information otherwise looks at the table's 21 arrays once per partition
   * (half of pvbatch's GetDataInformation() on a file of 908 drawings).  Off,
   * a partition's "MaterialIndex" refers to the collection's table, where
   * vtk3DSWriter finds it; a filter that keeps only partition field data
   * (Merge Blocks) then drops it.
   */
  vtkSetMacro(MaterialTableInPartitions, bool);
  vtkGetMacro(MaterialTableInPartitions, bool);
  vtkBooleanMacro(MaterialTableInPartitions, bool);
  ///@}

  ///@{
  /**
   * Field data "TextureFile" and "TextureMaterial" per partition: the
   * texture file found on disk for the partition's (first textured)
   * material.  Default off.
   */
  vtkSetMacro(ResolveTextures, bool);
  vtkGetMacro(ResolveTextures, bool);
  vtkBooleanMacro(ResolveTextures, bool);
  ///@}

  ///@{
  /**
   * Folders searched for texture files after the model's own, in the order
   * added (ResolveTextures).  Empty by default.
   */
  void AddTextureSearchPath(VTK_FILEPATH const char* folder);
  void ClearTextureSearchPaths();
  int GetNumberOfTextureSearchPaths();
  const char* GetTextureSearchPath(int i);
  ///@}

  /**
   * The last update's texture file per material (as "TextureFile"; empty
   * where none was found, or every entry when ResolveTextures is off).  The
   * ParaView plugin publishes it as the information property
   * MaterialTextureFiles: every piece has the whole material table, so a
   * client learns every texture from the first piece alone.
   */
  vtkStringArray* GetMaterialTextureFiles() { return this->MaterialTextureFiles; }

  /**
   * How many times this reader has read its file (a new time step on an
   * unchanged file reads nothing).
   */
  vtkGetMacro(NumberOfFileReads, int);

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
  int ReadOutput(vtkInformationVector* outputVector); // RequestData's work
  // ReadOutput's parts: the file read as stored (streamed) or through the
  // Keyframer cache, each false (error set, output emptied) when it cannot be
  // read; then the output assembled from what either read.
  struct Read;
  bool ReadAsStored(vtkPartitionedDataSetCollection* output, int piece, int pieces, Read& read);
  bool ReadPlaced(vtkInformation* outInfo, vtkPartitionedDataSetCollection* output, int piece, int pieces,
    Read& read);
  // ReadPlaced's one-shot read (no cache), placing while the file streams;
  // false when the index pass cannot place it (read is then to be read again).
  bool ReadPlacedOnce(int piece, int pieces, Read& read);
  bool ReadFailed(vtkPartitionedDataSetCollection* output, const Read& read); // no output, the error
  void AssembleOutput(vtkPartitionedDataSetCollection* output, Read& read);
  vtk3DSReader(const vtk3DSReader&) = delete;
  void operator=(const vtk3DSReader&) = delete;

  struct KeptIndex;
  // RequestInformation's index pass, for the read that follows (once), or null.
  KeptIndex* LastIndex = nullptr;
  struct Cache;
  // The file as read for Keyframer placement, or null; kept across time steps.
  Cache* Cached = nullptr;
  bool UpdateCache(int piece, int pieces);

  char* FileName = nullptr;
  bool MaterialColors = false;
  bool MaterialTableInPartitions = true;
  bool ResolveTextures = false;
  std::vector<std::string> TextureSearchPaths;
  vtkStringArray* MaterialTextureFiles;
  std::string LastTextureWarnings; // the last update's, said once
  bool ComputeNormals = true;
  bool Strict = false;
  int Placement = PLACEMENT_KEYFRAMER;
  int NumberOfThreads = 0;
  int NumberOfFileReads = 0;
  bool Animates = false; // the last RequestInformation published time steps
};

#endif
