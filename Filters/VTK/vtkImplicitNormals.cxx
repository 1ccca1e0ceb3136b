// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImplicitNormals.h"

#include "NormalsOutput.h"
#include "VtkCompatibility.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include "li/ImplicitNormal.h"

#include <algorithm>
#include <array>

vtkStandardNewMacro(vtkImplicitNormals);
vtkCxxSetObjectMacro(vtkImplicitNormals, ImplicitFunction, vtkImplicitFunction);

vtkImplicitNormals::vtkImplicitNormals() = default;

vtkImplicitNormals::~vtkImplicitNormals()
{
  this->SetImplicitFunction(nullptr);
}

vtkMTimeType vtkImplicitNormals::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  if (this->ImplicitFunction)
  {
    mtime = std::max(mtime, this->ImplicitFunction->GetMTime());
  }
  return mtime;
}

namespace
{
template<typename ArrayT>
vtkIdType FillNormals(vtkDataSet* input,
  vtkImplicitFunction* function,
  bool flip,
  ArrayT* normals,
  vtkUnsignedCharArray* mask,
  vtkImplicitNormals* self)
{
  using ValueT = typename ArrayT::ValueType;
  const vtkIdType n = input->GetNumberOfPoints();
  const vtkIdType progressStride = std::max<vtkIdType>(n / 20, 1024);
  const double sign = flip ? -1.0 : 1.0;
  vtkIdType invalid = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (i % progressStride == 0)
    {
      self->UpdateProgress(static_cast<double>(i) / n);
      if (li::vtk::CheckAbort(self))
      {
        break;
      }
    }
    double x[3];
    input->GetPoint(i, x);
    glm::dvec3 g(0.0);
    if (li::IsFinite(glm::dvec3(x[0], x[1], x[2])))
    {
      function->FunctionGradient(x, &g.x);
    }
    const li::NormalResult<double> r = li::ImplicitNormal(g);
    const glm::dvec3 v = sign * r.normal;
    normals->SetTypedTuple(
      i, std::array<ValueT, 3>{ ValueT(v.x), ValueT(v.y), ValueT(v.z) }.data());
    if (!r.Ok())
    {
      ++invalid;
    }
    if (mask)
    {
      mask->SetValue(i, r.Ok() ? 0 : 1);
    }
  }
  return invalid;
}
} // namespace

int vtkImplicitNormals::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  this->NumberOfInvalidPoints = 0;
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSet.");
    return 0;
  }
  if (!this->ImplicitFunction)
  {
    vtkErrorMacro("No ImplicitFunction set: call SetImplicitFunction() with a vtkSphere, vtkPlane, "
                  "vtkQuadric, ... whose gradient gives the normals.");
    return 0;
  }
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();

  bool useDouble = this->OutputPrecision == DOUBLE_PRECISION;
  if (this->OutputPrecision == DEFAULT_PRECISION)
  {
    vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
    useDouble =
      pointSet && pointSet->GetPoints() && pointSet->GetPoints()->GetDataType() == VTK_DOUBLE;
  }
  vtkSmartPointer<vtkUnsignedCharArray> mask;
  if (this->ReportInvalid)
  {
    mask = vtkSmartPointer<vtkUnsignedCharArray>::New();
    mask->SetName("InvalidNormals");
    mask->SetNumberOfTuples(n);
  }
  vtkSmartPointer<vtkDataArray> normals;
  if (useDouble)
  {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(n);
    this->NumberOfInvalidPoints =
      FillNormals(input, this->ImplicitFunction, this->FlipNormals, array.Get(), mask.Get(), this);
    normals = array;
  }
  else
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(n);
    this->NumberOfInvalidPoints =
      FillNormals(input, this->ImplicitFunction, this->FlipNormals, array.Get(), mask.Get(), this);
    normals = array;
  }
  if (li::vtk::CheckAbort(this))
  {
    return 1;
  }
  normals->SetName("Normals");
  li::vtk::detail::SetNormalsKeepingPrevious(output->GetPointData(), normals);
  if (mask)
  {
    output->GetPointData()->AddArray(mask);
  }
  if (this->NumberOfInvalidPoints > 0)
  {
    vtkWarningMacro(<< this->NumberOfInvalidPoints << " of " << n
                    << " points have a zero or non-finite gradient and no normal; they were given "
                       "(0, 0, 0)"
                    << (this->ReportInvalid ? " and flagged in \"InvalidNormals\"." : "."));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkImplicitNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImplicitFunction: " << this->ImplicitFunction << "\n";
  os << indent << "FlipNormals: " << this->FlipNormals << "\n";
  os << indent << "ReportInvalid: " << this->ReportInvalid << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
  os << indent << "NumberOfInvalidPoints: " << this->NumberOfInvalidPoints << "\n";
}
