// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSRBFImplicitFunction.h"

#include "rvCSRBFModel.h"
#include "vtkRidgeValleyArrayNames.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

vtkStandardNewMacro(vtkCSRBFImplicitFunction);
vtkInformationKeyMacro(vtkCSRBFImplicitFunction, FITTED_FUNCTION, ObjectBase);

namespace names = vtkRidgeValleyArrayNames;

namespace
{
bool ReadScalar(vtkFieldData* fd, const char* name, double& value)
{
  vtkDataArray* a = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  if (!a || a->GetNumberOfTuples() < 1)
  {
    return false;
  }
  value = a->GetComponent(0, 0);
  return true;
}

void AddScalar(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

vtkCSRBFImplicitFunction::vtkCSRBFImplicitFunction() = default;
vtkCSRBFImplicitFunction::~vtkCSRBFImplicitFunction() = default;

vtkSmartPointer<vtkPolyData> vtkCSRBFImplicitFunction::CreateFitData(const rv::CSRBFModel& model)
{
  const vtkIdType n = static_cast<vtkIdType>(model.GetNumberOfCenters());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName(names::Normals);
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> coefficients;
  coefficients->SetName(names::Coefficient);
  coefficients->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> radii;
  radii->SetName(names::SupportRadius);
  radii->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> levels;
  levels->SetName(names::Level);
  levels->SetNumberOfTuples(n);

  // Level by level into the arrays' memory, in parallel chunks, and the vertex cells as plain offset
  // and connectivity arrays: mostly the first touch of ~260 MB of new arrays at 2e6 vertices (3.1e6
  // centres), 0.49 s on 2 threads for this whole function.
  double* p = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  double* nrm = normals->GetPointer(0);
  double* coef = coefficients->GetPointer(0);
  double* radius = radii->GetPointer(0);
  int* lev = levels->GetPointer(0);
  vtkIdType id = 0;
  for (int k = 0; k < model.GetNumberOfLevels(); ++k)
  {
    const rv::CSRBFLevel& level = model.Levels[k];
    const vtkIdType m = static_cast<vtkIdType>(level.GetNumberOfCenters());
    vtkSMPTools::For(0, m, 65536,
      [&, id, k](vtkIdType i0, vtkIdType i1)
      {
        std::copy(level.Centers.data() + 3 * i0, level.Centers.data() + 3 * i1, p + 3 * (id + i0));
        std::copy(level.Normals.data() + 3 * i0, level.Normals.data() + 3 * i1, nrm + 3 * (id + i0));
        std::copy(level.Coefficients.data() + i0, level.Coefficients.data() + i1, coef + id + i0);
        std::fill(radius + id + i0, radius + id + i1, level.SupportRadius);
        std::fill(lev + id + i0, lev + id + i1, k + 1);
      });
    id += m;
  }
  auto fit = vtkSmartPointer<vtkPolyData>::New();
  fit->SetPoints(points);
  // One vertex cell per centre so that the centres render as points.
  vtkNew<vtkTypeInt64Array> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  vtkTypeInt64* offset = offsets->GetPointer(0);
  vtkTypeInt64* connection = connectivity->GetPointer(0);
  vtkSMPTools::For(0, n + 1, 65536,
    [offset, connection, n](vtkIdType i0, vtkIdType i1)
    {
      std::iota(offset + i0, offset + i1, vtkTypeInt64(i0));
      std::iota(connection + i0, connection + std::min(i1, n), vtkTypeInt64(i0));
    });
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  fit->SetVerts(verts);
  vtkPointData* pd = fit->GetPointData();
  pd->AddArray(normals);
  pd->AddArray(coefficients);
  pd->AddArray(radii);
  pd->AddArray(levels);

  vtkFieldData* fd = fit->GetFieldData();
  AddScalar(fd, names::BaseValue, model.BaseValue);
  AddScalar(fd, names::GradientScale, model.GradientScale);
  AddScalar(fd, names::BlendFloor, model.BlendFloor);
  AddScalar(fd, names::FormatVersion, names::CurrentFormatVersion);
  vtkNew<vtkStringArray> kernel;
  kernel->SetName(names::Kernel);
  kernel->InsertNextValue(names::KernelName);
  fd->AddArray(kernel);
  return fit;
}

void vtkCSRBFImplicitFunction::SetFittedModel(
  std::shared_ptr<const rv::CSRBFModel> model, vtkPolyData* source)
{
  this->Model = std::move(model);
  this->Modified();
  source->GetInformation()->Set(FITTED_FUNCTION(), this);
  this->FitSource = source;
  this->FitSourceTime = source->GetMTime();
}

bool vtkCSRBFImplicitFunction::SetFitData(vtkPolyData* fit)
{
  this->Model.reset();
  this->FitSource = nullptr;
  this->Modified();
  if (!fit)
  {
    return true;
  }
  // The fitter's own output, untouched since it was made: share the fitter's model.
  auto* fitted = vtkCSRBFImplicitFunction::SafeDownCast(fit->GetInformation()->Get(FITTED_FUNCTION()));
  if (fitted && fitted != this && fitted->Model && fitted->FitSource == fit &&
    fitted->FitSourceTime == fit->GetMTime())
  {
    this->Model = fitted->Model;
    return true;
  }
  auto fail = [this](const std::string& why)
  {
    vtkErrorMacro("Not a CS-RBF fit: " << why);
    this->Model.reset();
    return false;
  };
  vtkFieldData* fd = fit->GetFieldData();
  double baseValue = 0.0, gradientScale = 0.0, blendFloor = 0.0, version = 0.0;
  if (!ReadScalar(fd, names::BaseValue, baseValue) ||
    !ReadScalar(fd, names::GradientScale, gradientScale) ||
    !ReadScalar(fd, names::BlendFloor, blendFloor) ||
    !ReadScalar(fd, names::FormatVersion, version))
  {
    return fail(std::string("missing field data ") + names::BaseValue + ", " + names::GradientScale +
      ", " + names::BlendFloor + " or " + names::FormatVersion);
  }
  if (static_cast<int>(version) != names::CurrentFormatVersion)
  {
    return fail("unsupported format version " + std::to_string(version));
  }
  auto* kernel = vtkStringArray::SafeDownCast(fd->GetAbstractArray(names::Kernel));
  if (!kernel || kernel->GetNumberOfValues() < 1 || kernel->GetValue(0) != names::KernelName)
  {
    return fail(std::string("kernel is not ") + names::KernelName);
  }
  if (!(gradientScale > 0.0) || !std::isfinite(gradientScale) || !std::isfinite(baseValue) ||
    !(blendFloor > 0.0) || !std::isfinite(blendFloor))
  {
    return fail("invalid gradient scale, blend floor or base value");
  }
  vtkPointData* pd = fit->GetPointData();
  vtkDataArray* normals = pd->GetArray(names::Normals);
  vtkDataArray* coefficients = pd->GetArray(names::Coefficient);
  vtkDataArray* radii = pd->GetArray(names::SupportRadius);
  vtkDataArray* levels = pd->GetArray(names::Level);
  const vtkIdType n = fit->GetNumberOfPoints();
  if (!normals || !coefficients || !radii || !levels || normals->GetNumberOfComponents() != 3 ||
    normals->GetNumberOfTuples() != n || coefficients->GetNumberOfTuples() != n ||
    radii->GetNumberOfTuples() != n || levels->GetNumberOfTuples() != n)
  {
    return fail("missing or mis-sized point arrays Normals, Coefficient, SupportRadius, Level");
  }

  struct LevelData
  {
    double Radius = 0.0;
    std::vector<double> Centers, Normals, Coefficients;
  };
  std::map<int, LevelData> byLevel;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const int level = static_cast<int>(levels->GetComponent(i, 0));
    const double radius = radii->GetComponent(i, 0);
    LevelData& data = byLevel[level];
    if (data.Coefficients.empty())
    {
      data.Radius = radius;
    }
    else if (radius != data.Radius)
    {
      return fail("support radius differs within level " + std::to_string(level));
    }
    double p[3], nrm[3];
    fit->GetPoint(i, p);
    normals->GetTuple(i, nrm);
    const double lambda = coefficients->GetComponent(i, 0);
    if (!std::isfinite(p[0] + p[1] + p[2] + nrm[0] + nrm[1] + nrm[2] + lambda))
    {
      return fail("non-finite centre, normal or coefficient");
    }
    data.Centers.insert(data.Centers.end(), p, p + 3);
    data.Normals.insert(data.Normals.end(), nrm, nrm + 3);
    data.Coefficients.push_back(lambda);
  }
  int expected = 1;
  for (const auto& entry : byLevel)
  {
    if (entry.first != expected++)
    {
      return fail("levels must be numbered 1..n without gaps");
    }
    if (!(entry.second.Radius > 0.0) || !std::isfinite(entry.second.Radius))
    {
      return fail("invalid support radius in level " + std::to_string(entry.first));
    }
  }

  auto model = std::make_shared<rv::CSRBFModel>();
  model->BaseValue = baseValue;
  model->GradientScale = gradientScale;
  model->BlendFloor = blendFloor;
  for (auto& entry : byLevel)
  {
    LevelData& data = entry.second;
    const rv::BigVector<std::size_t> order = model->AddLevel(data.Radius, data.Centers, data.Normals);
    rv::BigVector<double>& lambda = model->Levels.back().Coefficients;
    for (std::size_t j = 0; j < order.size(); ++j)
    {
      lambda[j] = data.Coefficients[order[j]];
    }
  }
  this->Model = model;
  return true;
}

int vtkCSRBFImplicitFunction::GetNumberOfLevels() const
{
  return this->Model ? this->Model->GetNumberOfLevels() : 0;
}

vtkIdType vtkCSRBFImplicitFunction::GetNumberOfCenters() const
{
  return this->Model ? static_cast<vtkIdType>(this->Model->GetNumberOfCenters()) : 0;
}

int vtkCSRBFImplicitFunction::GetEffectiveEvaluationLevel() const
{
  return this->Model ? this->Model->ClampLevels(this->EvaluationLevel) : 0;
}

double vtkCSRBFImplicitFunction::GetLevelSupportRadius(int level) const
{
  if (!this->Model || level < 1 || level > this->Model->GetNumberOfLevels())
  {
    return 0.0;
  }
  return this->Model->Levels[level - 1].SupportRadius;
}

double vtkCSRBFImplicitFunction::EvaluateFunction(double x[3])
{
  return this->Model ? this->Model->EvaluateValue(x, this->EvaluationLevel) : 1.0;
}

void vtkCSRBFImplicitFunction::EvaluateJet(const double x[3], int order, rv::Jet& jet) const
{
  if (!this->Model)
  {
    jet.Clear();
    jet.Value = 1.0;
    return;
  }
  this->Model->EvaluateJet(x, order, jet, this->EvaluationLevel);
}

void vtkCSRBFImplicitFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EvaluationLevel: " << this->EvaluationLevel << "\n";
  os << indent << "NumberOfLevels: " << this->GetNumberOfLevels() << "\n";
  os << indent << "NumberOfCenters: " << this->GetNumberOfCenters() << "\n";
}
