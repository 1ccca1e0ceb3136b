// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSurfaceRepresentation.h"

#include "vtkCompositePhongMapper.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPhongSurfaceRepresentation);

namespace
{
/// Applies `set` to both mappers of the representation.
template<typename Setter>
void ForBothMappers(vtkMapper* mapper, vtkMapper* lodMapper, Setter set)
{
  for (vtkMapper* m : { mapper, lodMapper })
  {
    if (auto* phong = vtkCompositePhongMapper::SafeDownCast(m))
    {
      set(phong);
    }
  }
}
} // namespace

vtkPhongSurfaceRepresentation::vtkPhongSurfaceRepresentation()
{
  // Replace the superclass's mappers. ParaView hands its mappers composite
  // data, so these are composite mappers (a plain vtkOpenGLPolyDataMapper
  // renders black).
  this->Mapper->Delete();
  this->LODMapper->Delete();
  auto* mapper = vtkCompositePhongMapper::New();
  auto* lodMapper = vtkCompositePhongMapper::New();
  for (vtkCompositePhongMapper* m : { mapper, lodMapper })
  {
    // As vtkGeometryRepresentation sets on its own mappers, for selection.
    m->SetProcessIdArrayName("vtkProcessId");
    m->SetCompositeIdArrayName("vtkCompositeIndex");
  }
  this->Mapper = mapper;
  this->LODMapper = lodMapper;
  this->SetArrayIdNames(nullptr, nullptr); // point and cell id arrays: the defaults
  this->SetupDefaults();
}

void vtkPhongSurfaceRepresentation::SetPhongShininess(double shininess)
{
  ForBothMappers(
    this->Mapper, this->LODMapper, [&](vtkCompositePhongMapper* m) { m->SetShininess(shininess); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::SetSpecularModel(int model)
{
  ForBothMappers(
    this->Mapper, this->LODMapper, [&](vtkCompositePhongMapper* m) { m->SetSpecularModel(model); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::SetPhongInterpolation(int interpolation)
{
  ForBothMappers(this->Mapper,
    this->LODMapper,
    [&](vtkCompositePhongMapper* m) { m->SetInterpolation(interpolation); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::SetClamp(bool clamp)
{
  ForBothMappers(
    this->Mapper, this->LODMapper, [&](vtkCompositePhongMapper* m) { m->SetClamp(clamp); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::SetUseGlobalAmbient(bool use)
{
  ForBothMappers(this->Mapper,
    this->LODMapper,
    [&](vtkCompositePhongMapper* m) { m->SetUseGlobalAmbient(use); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::SetGlobalAmbient(double r, double g, double b)
{
  ForBothMappers(this->Mapper,
    this->LODMapper,
    [&](vtkCompositePhongMapper* m) { m->SetGlobalAmbient(r, g, b); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::SetSpecialization(bool specialize)
{
  ForBothMappers(this->Mapper,
    this->LODMapper,
    [&](vtkCompositePhongMapper* m) { m->SetSpecialization(specialize); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::SetReflectivity(double r, double g, double b)
{
  ForBothMappers(this->Mapper,
    this->LODMapper,
    [&](vtkCompositePhongMapper* m) { m->SetReflectivity(r, g, b); });
  this->Modified();
}

void vtkPhongSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
