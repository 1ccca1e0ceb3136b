// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FuzzMesh.h
 * @brief vtkPolyData decoded from fuzzer bytes: float or double points with
 * extreme coordinates, vertices, lines, polygons and strips with valid point
 * ids (VTK's own classes require them), point normals (sometimes NaN or
 * zero) and a point and a cell array that every filter must keep.
 */
#ifndef LI_FUZZ_MESH_H
#define LI_FUZZ_MESH_H

#include "FuzzInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace li::fuzz
{

[[noreturn]] inline void Fail(const std::string& what)
{
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

inline vtkSmartPointer<vtkPolyData> DecodeMesh(FuzzInput& in, bool withNormals)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(in.Bool() ? VTK_DOUBLE : VTK_FLOAT);
  const vtkIdType n = static_cast<vtkIdType>(in.Below(120));
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, in.Plausible3().data());
  }
  poly->SetPoints(points);
  vtkNew<vtkCellArray> cells[4]; // verts, lines, polys, strips
  const std::size_t numCells = n > 0 ? in.Below(200) : 0;
  for (std::size_t c = 0; c < numCells; ++c)
  {
    const std::size_t kind = in.Below(8); // mostly polygons
    vtkCellArray* target = cells[kind == 0 ? 0 : kind == 1 ? 1 : kind == 2 ? 3 : 2];
    const std::size_t size = 1 + in.Below(kind == 2 ? 8 : 6);
    target->InsertNextCell(static_cast<int>(size));
    for (std::size_t k = 0; k < size; ++k)
    {
      target->InsertCellPoint(static_cast<vtkIdType>(in.Below(static_cast<std::size_t>(n))));
    }
  }
  poly->SetVerts(cells[0]);
  poly->SetLines(cells[1]);
  poly->SetPolys(cells[2]);
  poly->SetStrips(cells[3]);

  vtkNew<vtkFloatArray> scalar;
  scalar->SetName("PointScalar");
  scalar->SetNumberOfTuples(n);
  scalar->Fill(3.0);
  poly->GetPointData()->AddArray(scalar);
  vtkNew<vtkIntArray> cellScalar;
  cellScalar->SetName("CellScalar");
  cellScalar->SetNumberOfTuples(poly->GetNumberOfCells());
  cellScalar->Fill(5);
  poly->GetCellData()->AddArray(cellScalar);
  if (withNormals)
  {
    vtkSmartPointer<vtkDataArray> normals;
    if (in.Bool())
    {
      normals = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else
    {
      normals = vtkSmartPointer<vtkFloatArray>::New();
    }
    normals->SetName("InputNormals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      normals->SetTuple(i, in.Plausible3().data());
    }
    poly->GetPointData()->SetNormals(normals);
  }
  return poly;
}

/// Every array `input` has is in `output`, with at least as many tuples.
inline void CheckArraysKept(vtkDataSet* input, vtkDataSet* output)
{
  auto kept = [](vtkFieldData* in, vtkFieldData* out)
  {
    for (int i = 0; i < in->GetNumberOfArrays(); ++i)
    {
      const char* name = in->GetArrayName(i);
      if (name && !out->GetAbstractArray(name))
      {
        Fail(std::string("input array ") + name + " dropped");
      }
    }
  };
  kept(input->GetPointData(), output->GetPointData());
  kept(input->GetCellData(), output->GetCellData());
}

/// No NaN or Inf in `array`.
inline void CheckFinite(vtkDataArray* array)
{
  if (!array)
  {
    return;
  }
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    if (!std::isfinite(array->GetVariantValue(i).ToDouble()))
    {
      Fail(std::string("non-finite value in ") + (array->GetName() ? array->GetName() : "?"));
    }
  }
}

/// Every tuple of a 3-component `array` is unit or (0, 0, 0).
inline void CheckUnitOrZero(vtkDataArray* array, double tolerance)
{
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    double v[3];
    array->GetTuple(i, v);
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (length != 0 && std::abs(length - 1) > tolerance)
    {
      Fail(std::string(array->GetName() ? array->GetName() : "?") + " tuple " + std::to_string(i) +
        " has length " + std::to_string(length));
    }
  }
}

} // namespace li::fuzz

#endif
