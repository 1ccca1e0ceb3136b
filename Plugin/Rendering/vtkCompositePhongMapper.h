// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkCompositePhongMapper
 * @brief vtkPhongMapper for composite data (vtkMultiBlockDataSet,
 * vtkPartitionedDataSetCollection and friends), as ParaView's representations
 * need.
 *
 * VTK's composite mapper whose per-block mappers light with the Phong model
 * of vtkPhongMapper: the same generated code, signature and rebuild rules
 * (the shared shader-generation units), the same vtkPhongSettings (one
 * object, read by every block's mapper). On VTK 9.3 and later it is a
 * vtkCompositePolyDataMapper whose delegates are vtkOpenGLBatchedPolyDataMapper
 * subclasses; on VTK 9.2 and earlier a vtkCompositePolyDataMapper2 whose
 * helpers are vtkCompositeMapperHelper2 subclasses (the superclass is chosen
 * at configure time from the VTK found). Either way the block attributes of
 * vtkCompositeDataDisplayAttributes apply as in VTK's own composite mapper:
 * ka and kd come from VTK's per-fragment colours (Ambient x AmbientColor,
 * Diffuse x DiffuseColor, or the block's colour when a block overrides it),
 * a block's opacity and visibility are honoured. The mirror-reflection term
 * and its environment are vtkPhongMapper's (see there); each block mapper
 * uploads its own copy of the environment texture.
 *
 * @sa vtkPhongMapper vtkPhongSettings
 */
#ifndef vtkCompositePhongMapper_h
#define vtkCompositePhongMapper_h

#include "LocalIlluminationRenderingConfigure.h" // for LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
#include "LocalIlluminationRenderingModule.h"    // for export macro
#include "vtkSmartPointer.h"                     // for the settings

#if LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
#include "vtkCompositePolyDataMapper.h"
#else
#include "vtkCompositePolyDataMapper2.h"
#endif

#include <memory> // for std::shared_ptr
#include <string> // for std::string

class vtkPhongSettings;

namespace li
{
namespace vtk
{
struct PhongStatistics;
}
}

#if LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
class LOCALILLUMINATIONRENDERING_EXPORT vtkCompositePhongMapper : public vtkCompositePolyDataMapper
#else
class LOCALILLUMINATIONRENDERING_EXPORT vtkCompositePhongMapper : public vtkCompositePolyDataMapper2
#endif
{
public:
  static vtkCompositePhongMapper* New();
#if LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
  vtkTypeMacro(vtkCompositePhongMapper, vtkCompositePolyDataMapper);
#else
  vtkTypeMacro(vtkCompositePhongMapper, vtkCompositePolyDataMapper2);
#endif
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Copies the Phong settings too (into this mapper's settings object) when
  /// `mapper` is of this class.
  void ShallowCopy(vtkAbstractMapper* mapper) override;

  ///@{
  /**
   * The settings, read by every block's mapper (see vtkPhongSettings for each
   * and its default). Each mapper creates its own; giving several mappers one
   * object makes them share it. nullptr gives this mapper a new object with
   * the defaults.
   */
  vtkPhongSettings* GetSettings();
  void SetSettings(vtkPhongSettings* settings);
  ///@}

  ///@{
  /// Diagnostics, as vtkPhongMapper's, over every block's mapper and
  /// primitive type.
  int GetLightLimit() const;
  void GetEnvironmentTextureSize(int size[2]) const;
  int GetShaderRebuildCount() const;
  std::string GetLastFragmentShaderSource() const;
  std::string GetLastVertexShaderSource() const;
  std::string GetShaderSignature() const;
  ///@}

protected:
  vtkCompositePhongMapper();
  ~vtkCompositePhongMapper() override;

#if LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
  /// A delegator whose delegate is a Phong batched mapper.
  vtkCompositePolyDataMapperDelegator* CreateADelegator() override;
#else
  /// A Phong mapper helper reading this mapper's settings.
  vtkCompositeMapperHelper2* CreateHelper() override;
#endif
  /// Draws nothing, with one error naming the block, when a block's point
  /// normals have the wrong size (see vtkPhongMapper::RenderPiece).
  void Render(vtkRenderer* ren, vtkActor* act) override;

  vtkSmartPointer<vtkPhongSettings> Settings;
  std::shared_ptr<li::vtk::PhongStatistics> Statistics;

private:
  vtkCompositePhongMapper(const vtkCompositePhongMapper&) = delete;
  void operator=(const vtkCompositePhongMapper&) = delete;
};

#endif
