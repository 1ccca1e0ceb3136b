// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkCompositePhongMapper
 * @brief vtkPhongMapper for composite data (vtkMultiBlockDataSet and
 * friends), as ParaView's representations need.
 *
 * A vtkCompositePolyDataMapper2 whose helpers (one per kind of block) are
 * Phong mappers: they share this mapper's settings and the shader-generation
 * unit of vtkPhongMapper (PhongShaderGenerator), so the generated code, the
 * signature and the rebuild rules are those of vtkPhongMapper. ka and kd
 * always come from VTK's per-fragment colours (Ambient x AmbientColor,
 * Diffuse x DiffuseColor, or the block's colour when a block overrides it).
 * Value settings (Shininess, UseGlobalAmbient, GlobalAmbient, Reflectivity)
 * reach every helper without Modified(). The mirror-reflection term and its
 * environment are vtkPhongMapper's (see there); each helper uploads its own
 * copy of the environment texture.
 *
 * @sa vtkPhongMapper
 */
#ifndef vtkCompositePhongMapper_h
#define vtkCompositePhongMapper_h

#include "LocalIlluminationRenderingModule.h" // for export macro
#include "vtkCompositePolyDataMapper2.h"

#include <memory> // for std::shared_ptr
#include <string> // for std::string

class vtkTexture;

namespace li
{
namespace vtk
{
struct PhongSettings;
struct PhongStatistics;
}
}

class LOCALILLUMINATIONRENDERING_EXPORT vtkCompositePhongMapper : public vtkCompositePolyDataMapper2
{
public:
  static vtkCompositePhongMapper* New();
  vtkTypeMacro(vtkCompositePhongMapper, vtkCompositePolyDataMapper2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Copies the Phong settings too when `mapper` is of this class.
  void ShallowCopy(vtkAbstractMapper* mapper) override;

  enum SpecularModels
  {
    PHONG = 0,      ///< max(0, r.v)^alpha
    BLINN_PHONG = 1 ///< max(0, n.h)^alpha
  };

  enum Interpolations
  {
    PER_FRAGMENT = 0, ///< Phong shading: the model per fragment
    PER_VERTEX = 1    ///< Gouraud shading: per vertex, sums interpolated
  };

  ///@{
  /**
   * Shininess alpha of the specular term, unbounded (vtkProperty clamps
   * SpecularPower to 128). Negative: use vtkProperty::SpecularPower.
   * Default -1. A uniform: does not call Modified().
   */
  void SetShininess(double shininess);
  double GetShininess() const;
  ///@}

  ///@{
  /// PHONG (default) or BLINN_PHONG.
  void SetSpecularModel(int model);
  int GetSpecularModel() const;
  void SetSpecularModelToPhong() { this->SetSpecularModel(PHONG); }
  void SetSpecularModelToBlinnPhong() { this->SetSpecularModel(BLINN_PHONG); }
  ///@}

  ///@{
  /// PER_FRAGMENT (default) or PER_VERTEX.
  void SetInterpolation(int interpolation);
  int GetInterpolation() const;
  void SetInterpolationToPerFragment() { this->SetInterpolation(PER_FRAGMENT); }
  void SetInterpolationToPerVertex() { this->SetInterpolation(PER_VERTEX); }
  ///@}

  ///@{
  /// Clamp the colour to [0, 1] per channel. Default on.
  void SetClamp(bool clamp);
  bool GetClamp() const;
  void ClampOn() { this->SetClamp(true); }
  void ClampOff() { this->SetClamp(false); }
  ///@}

  ///@{
  /**
   * Use GlobalAmbient instead of vtkRenderer::Ambient as the global ambient
   * light G. Default off. GlobalAmbient default (0, 0, 0). Uniforms: no
   * Modified().
   */
  void SetUseGlobalAmbient(bool use);
  bool GetUseGlobalAmbient() const;
  void UseGlobalAmbientOn() { this->SetUseGlobalAmbient(true); }
  void UseGlobalAmbientOff() { this->SetUseGlobalAmbient(false); }
  void SetGlobalAmbient(double r, double g, double b);
  void SetGlobalAmbient(const double rgb[3]) { this->SetGlobalAmbient(rgb[0], rgb[1], rgb[2]); }
  void GetGlobalAmbient(double rgb[3]) const;
  ///@}

  ///@{
  /**
   * Generate code for the scene's lights only (on, default), or one
   * all-features shader for every scene (off; for benchmarks and debugging).
   */
  void SetSpecialization(bool specialize);
  bool GetSpecialization() const;
  void SpecializationOn() { this->SetSpecialization(true); }
  void SpecializationOff() { this->SetSpecialization(false); }

  /// See vtkPhongMapper::SetMaximumNumberOfLights. Default: 64.
  void SetMaximumNumberOfLights(int count);
  int GetMaximumNumberOfLights() const;
  /// The light limit of the last generated shader (0 before the first).
  int GetLightLimit() const;
  ///@}

  ///@{
  /// See vtkPhongMapper::SetReflectivity. Default (0, 0, 0).
  void SetReflectivity(double r, double g, double b);
  void SetReflectivity(const double rgb[3]) { this->SetReflectivity(rgb[0], rgb[1], rgb[2]); }
  void GetReflectivity(double rgb[3]) const;
  /// See vtkPhongMapper::SetEnvironmentTexture. Default nullptr.
  void SetEnvironmentTexture(vtkTexture* texture);
  vtkTexture* GetEnvironmentTexture() const;
  /// See vtkPhongMapper::SetMaximumEnvironmentSize. Default 0.
  void SetMaximumEnvironmentSize(int size);
  int GetMaximumEnvironmentSize() const;
  /// See vtkPhongMapper::GetEnvironmentTextureSize.
  void GetEnvironmentTextureSize(int size[2]) const;
  ///@}

  /// How many times shader sources were generated (every helper and primitive type).
  int GetShaderRebuildCount() const;
  /// The fragment shader source generated last (empty before the first render).
  std::string GetLastFragmentShaderSource() const;
  /// The vertex shader source generated last.
  std::string GetLastVertexShaderSource() const;
  /// The signature of the last generated shader, e.g.
  /// "specialized per-fragment distant=2 point=0 spot=1 attenuation specular=phong clamp".
  std::string GetShaderSignature() const;

protected:
  vtkCompositePhongMapper();
  ~vtkCompositePhongMapper() override;

  /// A Phong mapper helper sharing this mapper's settings and statistics.
  vtkCompositeMapperHelper2* CreateHelper() override;
  /// Draws nothing, with one error naming the block, when a block's point
  /// normals have the wrong size (see vtkPhongMapper::RenderPiece).
  void Render(vtkRenderer* ren, vtkActor* act) override;

  std::shared_ptr<li::vtk::PhongSettings> Settings;
  std::shared_ptr<li::vtk::PhongStatistics> Statistics;

private:
  vtkCompositePhongMapper(const vtkCompositePhongMapper&) = delete;
  void operator=(const vtkCompositePhongMapper&) = delete;
};

#endif
