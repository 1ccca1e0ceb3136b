// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CompositeLeaves.h
 * @brief The one walk over the leaves of a composite dataset, shared by the
 * lighting filters (LightingInputs.cxx) and the Phong mappers' input check
 * (PhongShaderGenerator.cxx). Not installed.
 */
#ifndef LI_VTK_COMPOSITE_LEAVES_H
#define LI_VTK_COMPOSITE_LEAVES_H

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkSmartPointer.h"

namespace li
{
namespace vtk
{
namespace detail
{

/**
 * Calls visit(iterator) for every leaf of `composite` in traversal order
 * (empty leaves skipped, as vtkCompositeDataIterator does by default); the
 * leaf is iterator->GetCurrentDataObject(). Stops at the first visit that
 * returns false, and then returns false; else true.
 */
template<typename Visit>
bool ForEachLeaf(vtkCompositeDataSet* composite, Visit&& visit)
{
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (!visit(it.Get()))
    {
      return false;
    }
  }
  return true;
}

} // namespace detail
} // namespace vtk
} // namespace li

#endif
