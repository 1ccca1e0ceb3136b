// SPDX-License-Identifier: BSD-3-Clause
#include "PolyDataArrays.h"

#include "ArrayRecycler.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include "li/Parallel.h"

#include <algorithm>
#include <cstring>

namespace li
{
namespace vtk
{
namespace detail
{
static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit ids");

li::PolygonCells ViewCells(vtkCellArray* array,
  std::vector<std::int64_t>& offsets,
  std::vector<std::int64_t>& connectivity)
{
  offsets.clear();
  connectivity.clear();
  if (!array || array->GetNumberOfCells() == 0)
  {
    return {};
  }
  if (array->IsStorage64Bit())
  {
    vtkTypeInt64Array* o = array->GetOffsetsArray64();
    vtkTypeInt64Array* c = array->GetConnectivityArray64();
    return { { reinterpret_cast<const std::int64_t*>(o->GetPointer(0)),
               static_cast<std::size_t>(o->GetNumberOfValues()) },
      { reinterpret_cast<const std::int64_t*>(c->GetPointer(0)),
        static_cast<std::size_t>(c->GetNumberOfValues()) } };
  }
  vtkTypeInt32Array* o = array->GetOffsetsArray32();
  vtkTypeInt32Array* c = array->GetConnectivityArray32();
  offsets.assign(o->GetPointer(0), o->GetPointer(0) + o->GetNumberOfValues());
  connectivity.assign(c->GetPointer(0), c->GetPointer(0) + c->GetNumberOfValues());
  return { offsets, connectivity };
}

StorageKey KeyOf(vtkCellArray* array)
{
  StorageKey key;
  if (array)
  {
    vtkDataArray* o = array->GetOffsetsArray();
    vtkDataArray* c = array->GetConnectivityArray();
    key.offsets = o->GetVoidPointer(0);
    key.connectivity = c->GetVoidPointer(0);
    key.offsetValues = o->GetNumberOfValues();
    key.connectivityValues = c->GetNumberOfValues();
    key.is64 = array->IsStorage64Bit();
  }
  return key;
}

vtkSmartPointer<vtkDataArray> NewIdArray(li::Span<const std::int64_t> values, unsigned threads)
{
  vtkSmartPointer<vtkDataArray> array = li::vtk::detail::ArrayRecycler::NewArray(
    VTK_TYPE_INT64, nullptr, 1, static_cast<vtkIdType>(values.size()));
  if (!array)
  {
    return nullptr;
  }
  auto* out = static_cast<std::int64_t*>(array->GetVoidPointer(0));
  li::ParallelRanges(values.size(),
    threads,
    [&](unsigned, std::size_t begin, std::size_t end)
    { std::copy(values.begin() + begin, values.begin() + end, out + begin); });
  return array;
}

vtkSmartPointer<vtkPoints> FloatOrDoublePoints(vtkPolyData* input)
{
  vtkSmartPointer<vtkPoints> points = input->GetPoints();
  if (!points || vtkFloatArray::FastDownCast(points->GetData()) ||
    vtkDoubleArray::FastDownCast(points->GetData()))
  {
    return points;
  }
  auto converted = vtkSmartPointer<vtkPoints>::New();
  converted->SetDataTypeToDouble();
  const vtkIdType n = points->GetNumberOfPoints();
  converted->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    converted->SetPoint(i, points->GetPoint(i));
  }
  return converted;
}

void GatherPointData(vtkPointData* in,
  vtkPointData* out,
  li::Span<const std::int64_t> originalPoint,
  unsigned threads)
{
  const auto n = static_cast<vtkIdType>(originalPoint.size());
  out->CopyAllocate(in, n);
  // The id lists of the generic copies, made once when one needs them.
  vtkSmartPointer<vtkIdList> from;
  vtkSmartPointer<vtkIdList> to;
  const auto idLists = [&]
  {
    if (from)
    {
      return;
    }
    from = vtkSmartPointer<vtkIdList>::New();
    to = vtkSmartPointer<vtkIdList>::New();
    from->SetNumberOfIds(n);
    to->SetNumberOfIds(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      from->SetId(i, static_cast<vtkIdType>(originalPoint[static_cast<std::size_t>(i)]));
      to->SetId(i, i);
    }
  };
  for (int a = 0; a < out->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* target = out->GetAbstractArray(a);
    vtkAbstractArray* source =
      target->GetName() ? in->GetAbstractArray(target->GetName()) : nullptr;
    if (!source)
    {
      // An unnamed array cannot be matched: the generic copy for everything.
      out->Initialize();
      out->CopyAllocate(in, n);
      idLists();
      out->CopyData(in, from, to);
      return;
    }
    target->SetNumberOfTuples(n);
    auto* plainSource = vtkDataArray::SafeDownCast(source);
    auto* plainTarget = vtkDataArray::SafeDownCast(target);
    if (plainSource && plainTarget && plainSource->HasStandardMemoryLayout() &&
      plainTarget->HasStandardMemoryLayout() &&
      plainSource->GetDataType() == plainTarget->GetDataType() &&
      plainSource->GetNumberOfComponents() == plainTarget->GetNumberOfComponents())
    {
      const std::size_t bytes = static_cast<std::size_t>(plainSource->GetNumberOfComponents()) *
        static_cast<std::size_t>(plainSource->GetDataTypeSize());
      const auto* src = static_cast<const unsigned char*>(plainSource->GetVoidPointer(0));
      auto* dst = static_cast<unsigned char*>(plainTarget->GetVoidPointer(0));
      li::ParallelRanges(originalPoint.size(),
        li::ResolveThreads(threads, originalPoint.size()),
        [&](unsigned, std::size_t begin, std::size_t end)
        {
          for (std::size_t i = begin; i < end; ++i)
          {
            std::memcpy(
              dst + i * bytes, src + static_cast<std::size_t>(originalPoint[i]) * bytes, bytes);
          }
        });
      continue;
    }
    idLists();
    target->SetNumberOfTuples(0);
    target->InsertTuples(to, from, source);
  }
}

void CopyCellData(vtkPolyData* input,
  vtkCellData* outCD,
  const std::vector<vtkIdType>& stripOfTriangle)
{
  vtkCellData* inCD = input->GetCellData();
  if (input->GetNumberOfStrips() == 0)
  {
    outCD->PassData(inCD);
    return;
  }
  // Verts, lines and polygons keep their ids; each strip triangle copies its strip.
  const vtkIdType firstStrip =
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfPolys();
  const vtkIdType numOutCells = firstStrip + static_cast<vtkIdType>(stripOfTriangle.size());
  outCD->CopyAllocate(inCD, numOutCells);
  vtkNew<vtkIdList> from;
  vtkNew<vtkIdList> to;
  from->SetNumberOfIds(numOutCells);
  to->SetNumberOfIds(numOutCells);
  for (vtkIdType i = 0; i < numOutCells; ++i)
  {
    from->SetId(i,
      i < firstStrip ? i : firstStrip + stripOfTriangle[static_cast<std::size_t>(i - firstStrip)]);
    to->SetId(i, i);
  }
  outCD->CopyData(inCD, from, to);
}

} // namespace detail
} // namespace vtk
} // namespace li
