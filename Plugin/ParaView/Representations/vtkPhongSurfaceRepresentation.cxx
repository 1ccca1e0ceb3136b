// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSurfaceRepresentation.h"

#include "vtkCompositePhongMapper.h"
#include "vtkObjectFactory.h"
#include "vtkPhongSettings.h"

vtkStandardNewMacro(vtkPhongSurfaceRepresentation);

namespace
{
/**
 * A Phong mapper in place of `mapper` (one of the superclass's composite
 * mappers, which is deleted). Its block attributes (Block Colors, Opacities,
 * visibility) come from SetupDefaults, as the superclass's mappers' do.
 */
vtkCompositePhongMapper* ReplaceMapper(vtkMapper* mapper)
{
  auto* phong = vtkCompositePhongMapper::New();
  // As vtkGeometryRepresentation sets on its own mappers, for selection.
  phong->SetProcessIdArrayName("vtkProcessId");
  phong->SetCompositeIdArrayName("vtkCompositeIndex");
  mapper->Delete();
  return phong;
}
} // namespace

vtkPhongSurfaceRepresentation::vtkPhongSurfaceRepresentation()
  : PhongSettings(vtkSmartPointer<vtkPhongSettings>::New())
{
  // Replace the superclass's mappers. ParaView hands its mappers composite
  // data, so these are composite mappers (a plain vtkOpenGLPolyDataMapper
  // renders black).
  this->Mapper = ReplaceMapper(this->Mapper);
  this->LODMapper = ReplaceMapper(this->LODMapper);
  this->BackfaceMapper = ReplaceMapper(this->BackfaceMapper);
  this->LODBackfaceMapper = ReplaceMapper(this->LODBackfaceMapper);
  this->SetPhongSettings(this->PhongSettings);
  this->SetArrayIdNames(nullptr, nullptr); // point and cell id arrays: the defaults
  // Connects the new mappers to the actors and gives them block attributes.
  this->SetupDefaults();
}

vtkPhongSurfaceRepresentation::~vtkPhongSurfaceRepresentation() = default;

void vtkPhongSurfaceRepresentation::SetPhongSettings(vtkPhongSettings* settings)
{
  this->PhongSettings = settings ? settings : vtkSmartPointer<vtkPhongSettings>::New().Get();
  for (vtkMapper* mapper :
    { this->Mapper, this->LODMapper, this->BackfaceMapper, this->LODBackfaceMapper })
  {
    if (auto* phong = vtkCompositePhongMapper::SafeDownCast(mapper))
    {
      phong->SetSettings(this->PhongSettings);
    }
  }
  this->Modified();
}

vtkPhongSettings* vtkPhongSurfaceRepresentation::GetPhongSettings()
{
  return this->PhongSettings;
}

void vtkPhongSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PhongSettings: " << this->PhongSettings.Get() << "\n";
}
