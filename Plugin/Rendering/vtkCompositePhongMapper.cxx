// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCompositePhongMapper.h"

#include "PhongMapperCore.h"
#include "PhongOverrides.h"
#include "vtkPhongSettings.h"

#if LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
#include "vtkOpenGLBatchedPolyDataMapper.h"
#include "vtkOpenGLCompositePolyDataMapperDelegator.h"
#else
// vtkCompositeMapperHelper2.h uses vtkHardwareSelector and OpenGL types
// without including their headers (VTK 9.2): include them first.
#include "vtkHardwareSelector.h"
#include "vtk_glew.h"

#include "vtkCompositeMapperHelper2.h"
#endif

#include "vtkObjectFactory.h"
#include "vtkOpenGLVertexBufferObject.h"

namespace
{

/**
 * The mapper of a group of blocks: VTK's (`Base`: vtkCompositeMapperHelper2
 * on VTK 9.2, vtkOpenGLBatchedPolyDataMapper on VTK 9.3 and later) with
 * vtkPhongMapper's overrides, reading the settings of the composite mapper
 * that made it.
 */
template<typename Base>
class PhongBlockMapper : public Base
{
public:
  static PhongBlockMapper* New()
  {
    auto* mapper = new PhongBlockMapper;
    mapper->InitializeObjectBase();
    return mapper;
  }
  vtkTypeMacro(PhongBlockMapper, Base);

  /// The composite mapper whose settings and statistics this one uses; it
  /// owns this mapper and outlives it.
  void SetOwner(vtkCompositePhongMapper* owner,
    const std::shared_ptr<li::vtk::PhongStatistics>& statistics)
  {
    this->Owner = owner;
    this->Statistics = statistics;
    this->Core.reset(new li::vtk::PhongMapperCore(*statistics));
  }

protected:
  PhongBlockMapper() = default;
  ~PhongBlockMapper() override = default;

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override
  {
    // Blocks may override the colour: ka and kd always come from VTK's
    // per-fragment colours.
    return li::vtk::PhongOverrides::GetNeedToRebuildShaders(this,
      *this->Core,
      this->Owner->GetSettings(),
      true,
      cellBO,
      ren,
      actor,
      [&] { return this->Base::GetNeedToRebuildShaders(cellBO, ren, actor); });
  }

  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* actor) override
  {
    this->Base::ReplaceShaderValues(shaders, ren, actor);
    li::vtk::PhongOverrides::ShadersBuilt(this, *this->Core, shaders);
  }

  void ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* actor) override
  {
    li::vtk::PhongOverrides::ReplaceShaderLight(
      this, *this->Core, shaders, [&] { this->Base::ReplaceShaderLight(shaders, ren, actor); });
  }

  void SetLightingShaderParameters(vtkOpenGLHelper& cellBO,
    vtkRenderer* ren,
    vtkActor* actor) override
  {
    li::vtk::PhongOverrides::SetLightingShaderParameters(
      *this->Core, cellBO, [&] { this->Base::SetLightingShaderParameters(cellBO, ren, actor); });
  }

  void RenderPieceFinish(vtkRenderer* ren, vtkActor* actor) override
  {
    this->Core->Finish();
    this->Base::RenderPieceFinish(ren, actor);
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    this->Core->ReleaseGraphicsResources(window);
    this->Base::ReleaseGraphicsResources(window);
  }

  vtkCompositePhongMapper* Owner = nullptr;
  std::shared_ptr<li::vtk::PhongStatistics> Statistics;
  std::unique_ptr<li::vtk::PhongMapperCore> Core;

private:
  friend struct li::vtk::PhongOverrides;
  PhongBlockMapper(const PhongBlockMapper&) = delete;
  void operator=(const PhongBlockMapper&) = delete;
};

#if LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
using PhongBatchedMapper = PhongBlockMapper<vtkOpenGLBatchedPolyDataMapper>;

/// VTK's OpenGL delegator with a PhongBatchedMapper as its delegate.
class PhongDelegator : public vtkOpenGLCompositePolyDataMapperDelegator
{
public:
  static PhongDelegator* New();
  vtkTypeMacro(PhongDelegator, vtkOpenGLCompositePolyDataMapperDelegator);

  void SetOwner(vtkCompositePhongMapper* owner,
    const std::shared_ptr<li::vtk::PhongStatistics>& statistics)
  {
    static_cast<PhongBatchedMapper*>(this->GLDelegate)->SetOwner(owner, statistics);
  }

protected:
  PhongDelegator()
  {
    // The superclass made a vtkOpenGLBatchedPolyDataMapper; the smart
    // pointer Delegate owns ours instead.
    auto* phong = PhongBatchedMapper::New();
    this->GLDelegate = phong;
    this->Delegate = vtk::TakeSmartPointer<vtkPolyDataMapper>(phong);
  }
  ~PhongDelegator() override = default;

private:
  PhongDelegator(const PhongDelegator&) = delete;
  void operator=(const PhongDelegator&) = delete;
};

vtkStandardNewMacro(PhongDelegator);
#else
using PhongHelper = PhongBlockMapper<vtkCompositeMapperHelper2>;
#endif

} // namespace

vtkStandardNewMacro(vtkCompositePhongMapper);

vtkCompositePhongMapper::vtkCompositePhongMapper()
  : Settings(vtkSmartPointer<vtkPhongSettings>::New())
  , Statistics(std::make_shared<li::vtk::PhongStatistics>())
{
}

vtkCompositePhongMapper::~vtkCompositePhongMapper() = default;

#if LOCALILLUMINATION_VTK_COMPOSITE_DELEGATORS
vtkCompositePolyDataMapperDelegator* vtkCompositePhongMapper::CreateADelegator()
{
  PhongDelegator* delegator = PhongDelegator::New();
  delegator->SetOwner(this, this->Statistics);
  return delegator;
}
#else
vtkCompositeMapperHelper2* vtkCompositePhongMapper::CreateHelper()
{
  PhongHelper* helper = PhongHelper::New();
  helper->SetOwner(this, this->Statistics);
  return helper;
}
#endif

vtkPhongSettings* vtkCompositePhongMapper::GetSettings()
{
  return this->Settings;
}

void vtkCompositePhongMapper::SetSettings(vtkPhongSettings* settings)
{
  if (settings == this->Settings)
  {
    return;
  }
  this->Settings = settings ? settings : vtkSmartPointer<vtkPhongSettings>::New().Get();
  this->Modified();
}

void vtkCompositePhongMapper::ShallowCopy(vtkAbstractMapper* mapper)
{
  if (auto* other = vtkCompositePhongMapper::SafeDownCast(mapper))
  {
    this->Settings->DeepCopy(other->GetSettings());
  }
  this->Superclass::ShallowCopy(mapper);
}

void vtkCompositePhongMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  const li::vtk::RenderInputCheck check =
    li::vtk::CheckRenderInputs(this->GetInputDataObject(0, 0));
  if (this->Statistics->NewInputError(check.Problem))
  {
    vtkErrorMacro(<< check.Problem);
  }
  if (!check.Problem.empty())
  {
    return;
  }
  if (check.InfiniteBounds &&
    this->GetVBOShiftScaleMethod() != vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE)
  {
    this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  }
  this->Superclass::Render(ren, act);
}

int vtkCompositePhongMapper::GetLightLimit() const
{
  return this->Statistics->LightLimit;
}

void vtkCompositePhongMapper::GetEnvironmentTextureSize(int size[2]) const
{
  size[0] = this->Statistics->EnvironmentTextureSize[0];
  size[1] = this->Statistics->EnvironmentTextureSize[1];
}

int vtkCompositePhongMapper::GetShaderRebuildCount() const
{
  return this->Statistics->RebuildCount;
}

std::string vtkCompositePhongMapper::GetLastFragmentShaderSource() const
{
  return this->Statistics->LastFragmentSource;
}

std::string vtkCompositePhongMapper::GetLastVertexShaderSource() const
{
  return this->Statistics->LastVertexSource;
}

std::string vtkCompositePhongMapper::GetShaderSignature() const
{
  return this->Statistics->LastSignature;
}

void vtkCompositePhongMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Settings:\n";
  this->Settings->PrintSelf(os, indent.GetNextIndent());
  os << indent << "ShaderRebuildCount: " << this->Statistics->RebuildCount << "\n"
     << indent << "ShaderSignature: " << this->Statistics->LastSignature << "\n";
}
