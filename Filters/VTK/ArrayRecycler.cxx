// SPDX-License-Identifier: BSD-3-Clause
#include "ArrayRecycler.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace li
{
namespace vtk
{
namespace detail
{
namespace
{
constexpr std::size_t kHugePage = std::size_t(2) << 20;

/**
 * A new array of `tuples` tuples whose memory starts on a 64-byte boundary
 * (the AVX-512F path of li::ReflectionVectors streams whole cache lines) and,
 * from 2 MiB up, on a 2 MiB boundary with transparent huge pages requested
 * for its whole 2 MiB blocks (Linux): 512 times fewer page faults on first
 * touch and fewer TLB misses over the 10-30 output streams of a pass. On this
 * project's VM, first-touching 256 MB took 650 ms with 4 KiB pages and 23 ms
 * with huge pages. The unused part of an alignment is never touched, so it
 * costs address space, not memory. The array frees the block with free().
 */
template<typename ArrayT>
vtkSmartPointer<vtkDataArray> NewAlignedArray(int components, vtkIdType tuples)
{
  using ValueT = typename ArrayT::ValueType;
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetNumberOfComponents(components);
  const std::size_t values =
    static_cast<std::size_t>(components) * static_cast<std::size_t>(tuples);
  const std::size_t bytes = values * sizeof(ValueT);
  void* block = nullptr;
  if (values == 0 || posix_memalign(&block, bytes >= kHugePage ? kHugePage : 64, bytes) != 0)
  {
    a->SetNumberOfTuples(tuples); // empty, or VTK's allocation reports the failure
    return a;
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kHugePage)
  {
    madvise(block, bytes / kHugePage * kHugePage, MADV_HUGEPAGE); // advice: failure is harmless
  }
#endif
  a->SetArray(static_cast<ValueT*>(block),
    static_cast<vtkIdType>(values),
    /*save=*/0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return a;
}
} // namespace

vtkSmartPointer<vtkDataArray> ArrayRecycler::Take(int dataType,
  const char* name,
  int components,
  vtkIdType tuples)
{
  for (Entry& e : this->Entries)
  {
    vtkDataArray* a = e.array;
    if (e.execution != this->Execution && a->GetReferenceCount() == 1 &&
      a->GetDataType() == dataType && a->GetNumberOfComponents() == components &&
      a->GetNumberOfTuples() == tuples)
    {
      e.execution = this->Execution;
      a->SetName(name);
      a->SetLookupTable(nullptr);
      if (a->HasInformation())
      {
        a->GetInformation()->Clear();
      }
      a->Modified();
      ++this->Reused;
      return a;
    }
  }
  vtkSmartPointer<vtkDataArray> a;
  switch (dataType)
  {
    case VTK_DOUBLE:
      a = NewAlignedArray<vtkDoubleArray>(components, tuples);
      break;
    case VTK_UNSIGNED_CHAR:
      a = NewAlignedArray<vtkUnsignedCharArray>(components, tuples);
      break;
    default:
      a = NewAlignedArray<vtkFloatArray>(components, tuples);
      break;
  }
  a->SetName(name);
  this->Entries.push_back({ a, this->Execution });
  return a;
}

void ArrayRecycler::EndExecution()
{
  const std::uint64_t now = this->Execution;
  this->Entries.erase(std::remove_if(this->Entries.begin(),
                        this->Entries.end(),
                        [now](const Entry& e)
                        {
                          const bool free = e.array->GetReferenceCount() == 1;
                          return (free && e.execution != now) || e.execution + 1 < now;
                        }),
    this->Entries.end());
  ++this->Execution;
}

} // namespace detail
} // namespace vtk
} // namespace li
