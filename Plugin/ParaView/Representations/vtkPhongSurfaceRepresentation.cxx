// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPhongSurfaceRepresentation.h"

#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePhongMapper.h"
#include "vtkObjectFactory.h"
#include "vtkPhongSettings.h"

vtkStandardNewMacro(vtkPhongSurfaceRepresentation);

namespace
{
/**
 * A Phong mapper in place of `mapper` (one of the superclass's composite
 * mappers, which is deleted), keeping its block attributes: ParaView 5.11's
 * vtkGeometryRepresentation gives them to its mappers in its constructor,
 * and applies Block Colors, Opacities and visibility through them.
 */
vtkCompositePhongMapper* ReplaceMapper(vtkMapper* mapper)
{
  auto* phong = vtkCompositePhongMapper::New();
  if (auto* composite = vtkCompositePhongMapper::Superclass::SafeDownCast(mapper))
  {
    phong->SetCompositeDataDisplayAttributes(composite->GetCompositeDataDisplayAttributes());
  }
  if (!phong->GetCompositeDataDisplayAttributes())
  {
    vtkNew<vtkCompositeDataDisplayAttributes> attributes;
    phong->SetCompositeDataDisplayAttributes(attributes);
  }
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
  // Connects the new mappers to the actors (and, in ParaView 5.13, gives
  // them fresh block attributes, as to its own).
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
