// SPDX-License-Identifier: BSD-3-Clause
// Output arrays whose memory is reused across executions, for the filters
// that re-execute often with outputs of the same shape (vtkReflectionVectors
// and vtkPhongShading re-run whenever a light or the camera moves).
#ifndef LocalIllumination_ArrayRecycler_h
#define LocalIllumination_ArrayRecycler_h

#include "vtkDataArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <vector>

namespace li
{
namespace vtk
{
namespace detail
{

/**
 * Hands out output arrays, reusing the allocation of an array from an earlier
 * execution when nothing but the recycler uses it any more: neither the array
 * (reference count 1) nor its memory (the vtkBuffer that
 * vtkAOSDataArrayTemplate::ShallowCopy shares). Re-executing then writes into
 * memory that is already mapped, and pays no allocation or first-touch page
 * faults (for 4M points and 8 lights that is 670 MB of fresh pages per
 * execution). An array still used elsewhere (a downstream filter's output, a
 * shallow copy, a user's smart pointer) is never touched.
 *
 * Every element of a handed-out array must be written by its caller: a
 * reused array keeps its old values until then.
 *
 * Arrays handed out in one execution are kept until the end of the next one,
 * so that a downstream filter which still holds them when this filter
 * re-executes (ParaView's representations do) has released them by the
 * execution after. At the end of each execution the recycler drops the free
 * arrays it did not reuse, and keeps the arrays of that execution and those
 * of the previous one still in use elsewhere. The price of reuse: between
 * executions it may keep one set of output arrays that nothing else uses
 * (in ParaView, the set the representation released after the last
 * execution); Clear() releases them.
 */
class ArrayRecycler
{
public:
  /**
   * An array of `dataType` (VTK_FLOAT, VTK_DOUBLE or VTK_UNSIGNED_CHAR) with
   * `components` components and `tuples` tuples, named `name`: a free array of
   * the same type and shape from an earlier execution (renamed, marked
   * modified), else a new one from NewArray (null when the memory cannot be
   * allocated).
   */
  vtkSmartPointer<vtkDataArray> Take(int dataType,
    const char* name,
    int components,
    vtkIdType tuples);

  /**
   * A new array as Take hands out, not kept for reuse: 64-byte aligned (2 MiB
   * aligned with transparent huge pages from 2 MiB up, on Linux). dataType
   * may also be VTK_TYPE_INT64 (vtkTypeInt64Array, e.g. cell connectivity).
   * Null when the memory cannot be allocated.
   */
  static vtkSmartPointer<vtkDataArray> NewArray(int dataType,
    const char* name,
    int components,
    vtkIdType tuples);

  /// The end of an execution: drops the free arrays it did not reuse, and those of
  /// earlier executions than the previous one.
  void EndExecution();

  /// Drops every array (those held elsewhere live on with their holders).
  void Clear() { this->Entries.clear(); }

  /// Arrays reused so far (for tests).
  std::uint64_t GetNumberOfReusedArrays() const { return this->Reused; }

private:
  struct Entry
  {
    vtkSmartPointer<vtkDataArray> array;
    std::uint64_t execution = 0; ///< the execution that last handed it out
  };
  std::vector<Entry> Entries;
  std::uint64_t Execution = 1;
  std::uint64_t Reused = 0;
};

} // namespace detail
} // namespace vtk
} // namespace li

#endif
