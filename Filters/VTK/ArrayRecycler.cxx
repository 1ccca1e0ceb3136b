// SPDX-License-Identifier: BSD-3-Clause
#include "ArrayRecycler.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkBuffer.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkTypeInt64Array.h"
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
 * touch and fewer TLB misses over the 10-30 output streams of a pass (the
 * first execution's cost is in the benchmark's `first ms` column). The
 * unused part of an alignment is never touched, so it costs address space,
 * not memory. The array frees the block with free().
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
/**
 * The number of owners of the memory behind an array of type T.
 * vtkAOSDataArrayTemplate::ShallowCopy shares its vtkBuffer, so an array that
 * only the recycler references may still have its memory in use by a
 * shallow copy elsewhere. The buffer is protected and VTK 9.2 has no
 * accessor; a member pointer named through this derived class reads it.
 */
template<typename T>
struct BufferOwners : vtkAOSDataArrayTemplate<T>
{
  static int Count(vtkDataArray* array)
  {
    auto* a = vtkAOSDataArrayTemplate<T>::FastDownCast(array);
    if (!a)
    {
      return 2; // not an array the recycler made: never reused
    }
    vtkBuffer<T>* vtkAOSDataArrayTemplate<T>::*buffer = &BufferOwners::Buffer;
    return (a->*buffer)->GetReferenceCount();
  }
};

/// True when nothing but the recycler uses the array or its memory.
bool Free(vtkDataArray* a)
{
  if (a->GetReferenceCount() != 1)
  {
    return false;
  }
  switch (a->GetDataType())
  {
    case VTK_FLOAT:
      return BufferOwners<float>::Count(a) == 1;
    case VTK_DOUBLE:
      return BufferOwners<double>::Count(a) == 1;
    case VTK_UNSIGNED_CHAR:
      return BufferOwners<unsigned char>::Count(a) == 1;
    default:
      return false;
  }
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
    if (e.execution != this->Execution && a->GetDataType() == dataType &&
      a->GetNumberOfComponents() == components && a->GetNumberOfTuples() == tuples && Free(a))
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
  vtkSmartPointer<vtkDataArray> a = NewArray(dataType, name, components, tuples);
  if (a)
  {
    this->Entries.push_back({ a, this->Execution });
  }
  return a;
}

vtkSmartPointer<vtkDataArray> ArrayRecycler::NewArray(int dataType,
  const char* name,
  int components,
  vtkIdType tuples)
{
  vtkSmartPointer<vtkDataArray> a;
  switch (dataType)
  {
    case VTK_DOUBLE:
      a = NewAlignedArray<vtkDoubleArray>(components, tuples);
      break;
    case VTK_UNSIGNED_CHAR:
      a = NewAlignedArray<vtkUnsignedCharArray>(components, tuples);
      break;
    case VTK_TYPE_INT64:
      a = NewAlignedArray<vtkTypeInt64Array>(components, tuples);
      break;
    default:
      a = NewAlignedArray<vtkFloatArray>(components, tuples);
      break;
  }
  if (a->GetNumberOfTuples() != tuples)
  {
    return nullptr; // out of memory (VTK has reported it)
  }
  a->SetName(name);
  return a;
}

void ArrayRecycler::EndExecution()
{
  const std::uint64_t now = this->Execution;
  this->Entries.erase(std::remove_if(this->Entries.begin(),
                        this->Entries.end(),
                        [now](const Entry& e)
                        { return (e.execution != now && Free(e.array)) || e.execution + 1 < now; }),
    this->Entries.end());
  ++this->Execution;
}

} // namespace detail
} // namespace vtk
} // namespace li
