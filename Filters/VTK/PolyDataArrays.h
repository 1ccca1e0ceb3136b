// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PolyDataArrays.h
 * @brief Internal helpers of vtkSurfaceNormals between vtkPolyData and the
 * core's spans: cell arrays as li::PolygonCells (and what a view of them
 * reads), points as float or double, and the output's point and cell data.
 * Not installed.
 */
#ifndef LI_VTK_POLY_DATA_ARRAYS_H
#define LI_VTK_POLY_DATA_ARRAYS_H

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include "li/PointNormals.h"
#include "li/Types.h"

#include <cstdint>
#include <vector>

class vtkCellArray;
class vtkCellData;
class vtkDataArray;
class vtkPointData;
class vtkPoints;
class vtkPolyData;

namespace li
{
namespace vtk
{
namespace detail
{

/// A vtkCellArray as li::PolygonCells: a view of its 64-bit storage, or a
/// converted copy of its 32-bit storage (in `offsets`, `connectivity`).
li::PolygonCells ViewCells(vtkCellArray* array,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& connectivity);

/// What the topology of a cell array reads: its storage's buffers, by
/// address and size (a buffer reallocated without Modified() differs).
struct StorageKey
{
  const void* offsets = nullptr;
  const void* connectivity = nullptr;
  vtkIdType offsetValues = 0;
  vtkIdType connectivityValues = 0;
  bool is64 = false;
  bool operator==(const StorageKey& o) const
  {
    return this->offsets == o.offsets && this->connectivity == o.connectivity &&
      this->offsetValues == o.offsetValues && this->connectivityValues == o.connectivityValues &&
      this->is64 == o.is64;
  }
};

/// The storage key of a cell array (all zero for none).
StorageKey KeyOf(vtkCellArray* array);

/// A new 64-bit id array holding a copy of `values` (huge pages from 2 MiB),
/// or null when it cannot be allocated.
vtkSmartPointer<vtkDataArray> NewIdArray(li::Span<const std::int64_t> values, unsigned threads);

/// The input's points as float or double xyz: the input's own when they are
/// contiguous float or double, else a double copy.
vtkSmartPointer<vtkPoints> FloatOrDoublePoints(vtkPolyData* input);

/**
 * The point data of the input for the split points: output point i gets
 * input point originalPoint[i]'s tuple of every array. Arrays with a plain
 * memory layout are gathered tuple by tuple with memcpy on `threads`
 * threads; others go through vtkAbstractArray::InsertTuples. Attribute flags
 * (active scalars, normals, ...) and the copy flags follow
 * vtkDataSetAttributes::CopyAllocate.
 */
void GatherPointData(vtkPointData* in,
  vtkPointData* out,
  li::Span<const std::int64_t> originalPoint,
  unsigned threads);

/**
 * The cell data of the output: the input's, each triangle of a strip (output
 * after the polygons, stripOfTriangle[i] its strip) getting its strip's.
 */
void CopyCellData(vtkPolyData* input,
  vtkCellData* outCD,
  const std::vector<vtkIdType>& stripOfTriangle);

} // namespace detail
} // namespace vtk
} // namespace li

#endif
