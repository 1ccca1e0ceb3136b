// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VtkCompatibility.h
 * @brief What differs between the VTK versions the project builds against
 * (9.1, 9.2, 9.3 and later), behind one name each, so that no other source
 * tests a VTK version. The switches are decided at configure time
 * (CMake/LocalIlluminationVtkCompatibility.cmake). Not installed.
 */
#ifndef LI_VTK_COMPATIBILITY_H
#define LI_VTK_COMPATIBILITY_H

#include "vtkAlgorithm.h"

#include "li/SharpEdges.h"

namespace li
{
namespace vtk
{

/**
 * Whether the user asked `algorithm` to stop: vtkAlgorithm::CheckAbort()
 * where VTK has it (it also honours the pipeline's abort flag and invokes
 * the abort event), else the AbortExecute flag (VTK 9.1).
 */
inline bool CheckAbort(vtkAlgorithm* algorithm)
{
#if LOCALILLUMINATION_VTK_HAS_CHECK_ABORT
  return algorithm->CheckAbort();
#else
  return algorithm->GetAbortExecute() != 0;
#endif
}

/**
 * The region order (li::RegionOrder) in which this VTK's vtkPolyDataNormals
 * numbers the points it splits off: it walks a point's cells in the order of
 * vtkPolyData's cell links, descending ids with the vtkStaticCellLinks of
 * VTK 9.3 and later, ascending with the vtkCellLinks before.
 */
constexpr li::RegionOrder PolyDataNormalsRegionOrder() noexcept
{
#if LOCALILLUMINATION_VTK_STATIC_CELL_LINKS
  return li::RegionOrder::HighestCellFirst;
#else
  return li::RegionOrder::LowestCellFirst;
#endif
}

} // namespace vtk
} // namespace li

#endif
