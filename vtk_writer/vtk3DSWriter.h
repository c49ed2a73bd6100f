// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtk3DSWriter
 * @brief   write polydata and composite datasets as an Autodesk 3D Studio file (.3ds)
 *
 * Input: a vtkPolyData, vtkPartitionedDataSet, vtkPartitionedDataSetCollection
 * or vtkMultiBlockDataSet.  Each polydata (partition or leaf) becomes one
 * 3DS mesh object; other dataset types are skipped with a warning.
 * Polygons are triangulated (vtkPolygon's ear cut, a fan where that fails),
 * strips split into their triangles (degenerate ones dropped); vertices
 * and lines are dropped with a warning.  Points are written as floats,
 * point data "TCoords" (or the active texture coordinates) as TEX_VERTS,
 * cell data "SmoothingGroups" and "EdgeFlags" (vtk3DSReader's) when present.
 *
 * The gathered meshes, materials, lights and cameras (the reader's field
 * data arrays, when the input carries them) go into a lib3dsc::Scene that
 * the scene layer's lib3dsc::write_path writes (lib3dsc/write.hpp).
 *
 * Names: the vtkDataAssembly node holding the partition ("label" attribute
 * as vtk3DSReader sets it, else the node name), else the block's NAME
 * metadata, else field data "ObjectName", else object1, object2, ...
 * They follow the scene layer's one rule (lib3dsc/names.hpp): control
 * bytes become '_', objects are cut to 10 bytes and materials to 16 (never
 * inside a UTF-8 sequence), and names are made unique ignoring ASCII case
 * (a repeated name ends in ~2, ~3, ... within the limit).  LongNames
 * leaves the 3DS limit for 63 bytes (lib3ds 1.3's buffers).  A mesh over
 * 65535 vertices or faces is written as objects "name.1", "name.2", ...,
 * its name cut first so that the parts' names fit the limit too.
 *
 * Materials: a block with vtk3DSReader's material table (field data
 * "MaterialNames" ... and map rows) and cell data "MaterialIndex" keeps
 * its materials by name (the first table naming a material defines it);
 * else a cell colour array (unsigned char, 3 or 4 components: the array
 * ColorArrayName names, else the active cell scalars) gives one material
 * per colour ("color_RRGGBB"); else the block's faces get one grey
 * material, "default".
 *
 * Errors (vtkErrorMacro, nothing left at FileName): no file name, an
 * input of another type, more than 65535 materials, an index over 32
 * bits, a file that cannot be written, and anything lib3dsc's writer
 * refuses (its message, offset and chunk path).  The file is written to
 * FileName.part beside it and renamed when complete.
 */
#ifndef vtk3DSWriter_h
#define vtk3DSWriter_h

#include "vtk3DSWriterExport.h" // For export macro
#include "vtkWriter.h"

class VTK3DSWRITER_EXPORT vtk3DSWriter : public vtkWriter
{
public:
  static vtk3DSWriter* New();
  vtkTypeMacro(vtk3DSWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write.  No default.
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /**
   * Keep names up to 63 bytes instead of 3D Studio's 10 (objects) and 16
   * (materials): leaves the 3DS limit (3D Studio itself cuts them; lib3ds
   * 1.3 keeps 63).  Default off.
   */
  vtkSetMacro(LongNames, bool);
  vtkGetMacro(LongNames, bool);
  vtkBooleanMacro(LongNames, bool);
  ///@}

  ///@{
  /**
   * Write map file names (MapFileName) in their DOS 8.3 form, the only one
   * 3D Studio (DOS) opens: folders dropped, stem and extension cut to 8 and
   * 3 characters, upper case (lib3dsc::dos_file_name).  Default off: as
   * given, with a warning for each name that is not 8.3 (unless LongNames).
   */
  vtkSetMacro(DosTextureNames, bool);
  vtkGetMacro(DosTextureNames, bool);
  vtkBooleanMacro(DosTextureNames, bool);
  ///@}

  ///@{
  /**
   * The cell array of unsigned char colours that gives the materials of a
   * block without a material table.  Empty (the default): the active cell
   * scalars, when they are unsigned char with 3 or 4 components.
   */
  vtkSetStringMacro(ColorArrayName);
  vtkGetStringMacro(ColorArrayName);
  ///@}

protected:
  vtk3DSWriter();
  ~vtk3DSWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtk3DSWriter(const vtk3DSWriter&) = delete;
  void operator=(const vtk3DSWriter&) = delete;

  char* FileName = nullptr;
  char* ColorArrayName = nullptr;
  bool LongNames = false;
  bool DosTextureNames = false;
};

#endif
