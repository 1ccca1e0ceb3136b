// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPhongSurfaceRepresentation
 * @brief   ParaView's Surface representation lit by the lecture's Phong model
 *
 * The "Phong Surface" representation: ParaView's surface representation whose
 * mappers are vtkCompositePhongMapper, so the view's lights are rendered with
 * separate ambient, diffuse and specular colours, attenuation, spot exponent,
 * ambient-only lights, global ambient, unbounded shininess and the mirror
 * reflection of the view's environment (Reflectivity). Every setting
 * is forwarded to both the full-resolution and the LOD mapper; each states its
 * default, which is the mapper's.
 *
 * @sa vtkCompositePhongMapper vtkPhongMapper vtkGeometryRepresentationWithFaces
 */
#ifndef vtkPhongSurfaceRepresentation_h
#define vtkPhongSurfaceRepresentation_h

#include "LocalIlluminationRepresentationsModule.h" // for export macro
#include "vtkGeometryRepresentationWithFaces.h"

class LOCALILLUMINATIONREPRESENTATIONS_EXPORT vtkPhongSurfaceRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkPhongSurfaceRepresentation* New();
  vtkTypeMacro(vtkPhongSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Shininess alpha, unbounded; negative uses the property's SpecularPower
   * (which VTK clamps to 128). Default: -1.
   */
  void SetPhongShininess(double shininess);

  /**
   * 0 = Phong max(0, r.v)^alpha (default), 1 = Blinn-Phong max(0, n.h)^alpha.
   */
  void SetSpecularModel(int model);

  /**
   * 0 = per fragment (default), 1 = per vertex (Gouraud).
   */
  void SetPhongInterpolation(int interpolation);

  /**
   * Clamp the colour to [0, 1] per channel. Default: on.
   */
  void SetClamp(bool clamp);

  /**
   * Use GlobalAmbient instead of the renderer's Ambient as the global ambient
   * light G. Default: off (the renderer's Ambient, which ParaView leaves white).
   */
  void SetUseGlobalAmbient(bool use);

  /**
   * Global ambient light G when UseGlobalAmbient is on. Default: (0, 0, 0).
   */
  void SetGlobalAmbient(double r, double g, double b);

  /**
   * Generate only the shader code the scene needs (default), or one
   * all-features shader.
   */
  void SetSpecialization(bool specialize);

  /**
   * Reflectivity kr (per channel, >= 0) of the mirror-reflection term
   * I = Phong + kr E(r_v): the view's environment (the renderer's
   * EnvironmentTexture, which ParaView sets for Background: Skybox and for
   * environment lighting), oriented by Environment North and East, seen along
   * the reflected view vector. Default: (0, 0, 0), no reflection.
   */
  void SetReflectivity(double r, double g, double b);

protected:
  vtkPhongSurfaceRepresentation();
  ~vtkPhongSurfaceRepresentation() override = default;

private:
  vtkPhongSurfaceRepresentation(const vtkPhongSurfaceRepresentation&) = delete;
  void operator=(const vtkPhongSurfaceRepresentation&) = delete;
};

#endif
