// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: vtkSurfaceNormals with every option decoded from the
// input, on polydata decoded from the input (FuzzMesh.h). Checks: no crash,
// no NaN or Inf in the normals, every normal unit or (0, 0, 0), every input
// array kept, and 1 and 2 threads give bit-identical normals.
#include "FuzzMesh.h"

#include "vtkSurfaceNormals.h"

#include <cstring>

namespace
{
using namespace li::fuzz;

vtkSmartPointer<vtkPolyData> Normals(vtkPolyData* input, FuzzInput options, int threads)
{
  vtkNew<vtkSurfaceNormals> filter;
  filter->SetGlobalWarningDisplay(false);
  filter->SetInputData(input);
  filter->SetWeightingMode(static_cast<int>(options.Below(4)));
  filter->SetComputePointNormals(options.Byte() < 230);
  filter->SetComputeCellNormals(options.Bool());
  filter->SetSplitting(options.Bool());
  filter->SetFeatureAngle(static_cast<double>(options.Below(181)));
  filter->SetConsistency(options.Bool());
  filter->SetAutoOrientNormals(options.Bool());
  filter->SetFlipNormals(options.Bool());
  filter->SetNonManifoldTraversal(options.Bool());
  filter->SetOutputPrecision(static_cast<int>(options.Below(3)));
  filter->SetReportInvalid(options.Bool());
  filter->SetNumberOfThreads(threads);
  filter->Update();
  return filter->GetOutput();
}

std::string Bytes(vtkDataArray* a)
{
  if (!a)
  {
    return {};
  }
  return std::string(static_cast<const char*>(a->GetVoidPointer(0)),
    static_cast<std::size_t>(a->GetNumberOfValues() * a->GetDataTypeSize()));
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 16)
  {
    return 0;
  }
  // The first 16 bytes choose the options, the rest is the mesh.
  FuzzInput options(data, 16);
  FuzzInput in(data + 16, size - 16);
  vtkSmartPointer<vtkPolyData> input = DecodeMesh(in, false);
  vtkSmartPointer<vtkPolyData> one = Normals(input, options, 1);
  vtkSmartPointer<vtkPolyData> two = Normals(input, options, 2);
  CheckArraysKept(input, one);
  for (vtkDataArray* normals :
    { one->GetPointData()->GetNormals(), one->GetCellData()->GetNormals() })
  {
    if (normals)
    {
      CheckFinite(normals);
      CheckUnitOrZero(normals, 1e-5);
    }
  }
  if (Bytes(one->GetPointData()->GetNormals()) != Bytes(two->GetPointData()->GetNormals()) ||
    Bytes(one->GetCellData()->GetNormals()) != Bytes(two->GetCellData()->GetNormals()) ||
    one->GetNumberOfPoints() != two->GetNumberOfPoints())
  {
    Fail("1 and 2 threads differ");
  }
  return 0;
}
