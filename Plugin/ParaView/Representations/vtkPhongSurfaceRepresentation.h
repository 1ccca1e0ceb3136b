// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongSurfaceRepresentation
 * @brief   ParaView's Surface representation lit by the lecture's Phong model
 *
 * The "Phong Surface" representation: ParaView's surface representation whose
 * mappers (full resolution, LOD, and the back-face pair that Backface
 * Representation uses) are vtkCompositePhongMapper, so the view's lights are
 * rendered with separate ambient, diffuse and specular colours, attenuation,
 * spot exponent, ambient-only lights, global ambient, unbounded shininess and
 * the mirror reflection of the view's environment. The four mappers read one
 * vtkPhongSettings (ParaView sets it through the PhongSettings subproxy, whose
 * properties the representation exposes); back faces take the back-face
 * property's colours as their material. Block colours, opacities and
 * visibilities apply as in ParaView's Surface.
 *
 * @sa vtkCompositePhongMapper vtkPhongSettings vtkGeometryRepresentationWithFaces
 */
#ifndef vtkPhongSurfaceRepresentation_h
#define vtkPhongSurfaceRepresentation_h

#include "LocalIlluminationRepresentationsModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkSmartPointer.h" // for the settings

class vtkPhongSettings;

class LOCALILLUMINATIONREPRESENTATIONS_EXPORT vtkPhongSurfaceRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkPhongSurfaceRepresentation* New();
  vtkTypeMacro(vtkPhongSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The settings every Phong mapper of this representation reads. Default:
   * a vtkPhongSettings with its defaults; nullptr restores such a one.
   */
  void SetPhongSettings(vtkPhongSettings* settings);
  vtkPhongSettings* GetPhongSettings();
  ///@}

protected:
  vtkPhongSurfaceRepresentation();
  ~vtkPhongSurfaceRepresentation() override;

  vtkSmartPointer<vtkPhongSettings> PhongSettings;

private:
  vtkPhongSurfaceRepresentation(const vtkPhongSurfaceRepresentation&) = delete;
  void operator=(const vtkPhongSurfaceRepresentation&) = delete;
};

#endif
