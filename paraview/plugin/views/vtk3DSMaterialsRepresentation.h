// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtk3DSMaterialsRepresentation
 * @brief   ParaView surface representation that draws colour arrays as colours
 *
 * The "3DS Materials" representation type of GeometryRepresentation (the
 * plugin's lib3dsc_representations.xml), which the reader's XML hints make
 * the default for its output: a surface whose colour array (the reader's
 * MaterialColor, its cell data's active scalars, which Show colours by) is
 * used directly as colours, as with Map Scalars off.  ParaView 5.11 turns
 * Map Scalars on for every new representation and has no per-source default
 * for it, so this type ignores the property; the "Surface" type maps the
 * same array through a colour map as usual.
 */
#ifndef vtk3DSMaterialsRepresentation_h
#define vtk3DSMaterialsRepresentation_h

#include "lib3dscPVViewsModule.h"
#include "vtkGeometryRepresentationWithFaces.h"

class LIB3DSCPVVIEWS_EXPORT vtk3DSMaterialsRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtk3DSMaterialsRepresentation* New();
  vtkTypeMacro(vtk3DSMaterialsRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Ignored: colours are always direct (VTK_COLOR_MODE_DIRECT_SCALARS).
   */
  void SetMapScalars(int) override;

protected:
  vtk3DSMaterialsRepresentation();
  ~vtk3DSMaterialsRepresentation() override = default;

private:
  vtk3DSMaterialsRepresentation(const vtk3DSMaterialsRepresentation&) = delete;
  void operator=(const vtk3DSMaterialsRepresentation&) = delete;
};

#endif
