// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NormalsOutput.h
 * @brief Internal helper of the normals filters: make a computed array the
 * active normals without losing the input's normals. Not installed.
 */
#ifndef LI_VTK_NORMALS_OUTPUT_H
#define LI_VTK_NORMALS_OUTPUT_H

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkSmartPointer.h"

#include <cstring>

namespace li
{
namespace vtk
{
namespace detail
{

/**
 * Sets `normals` as the active normals of `attributes`. vtkDataSetAttributes
 * removes the array that was active before; here it stays as a plain array
 * unless `normals` has the same name (then it is replaced, as documented).
 */
inline void SetNormalsKeepingPrevious(vtkDataSetAttributes* attributes, vtkDataArray* normals)
{
  vtkSmartPointer<vtkDataArray> previous = attributes->GetNormals();
  attributes->SetNormals(normals);
  const char* was = previous ? previous->GetName() : nullptr;
  const char* now = normals->GetName();
  if (previous && previous != normals && !(was && now && std::strcmp(was, now) == 0))
  {
    attributes->AddArray(previous);
  }
}

} // namespace detail
} // namespace vtk
} // namespace li

#endif
