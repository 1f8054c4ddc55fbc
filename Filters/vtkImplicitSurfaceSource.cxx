// SPDX-License-Identifier: BSD-3-Clause
#include "vtkImplicitSurfaceSource.h"

#include "rvProjection.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCleanPolyData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkRidgeValleyGuard.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSampleFunction.h"

#include <cmath>
#include <random>

vtkStandardNewMacro(vtkImplicitSurfaceSource);
vtkCxxSetObjectMacro(vtkImplicitSurfaceSource, ImplicitFunction, vtkImplicitFunction);

vtkImplicitSurfaceSource::vtkImplicitSurfaceSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkImplicitSurfaceSource::~vtkImplicitSurfaceSource()
{
  this->SetImplicitFunction(nullptr);
}

vtkMTimeType vtkImplicitSurfaceSource::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ImplicitFunction)
  {
    t = std::max(t, this->ImplicitFunction->GetMTime());
  }
  return t;
}

int vtkImplicitSurfaceSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Pieces are answered (in a distributed run ParaView asks every rank for its piece): piece 0 holds
  // the whole mesh, the others are empty, to be redistributed downstream (RedistributeDataSet).
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

namespace
{
/// The triangles of `in`, each ordered so that its normal agrees with grad F at its centroid
/// (flying edges does not orient them); other cells are dropped.
vtkSmartPointer<vtkCellArray> OrientedTriangles(vtkPolyData* mesh, vtkCellArray* in, vtkImplicitFunction* f)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto it = vtk::TakeSmartPointer(in->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    if (npts != 3)
    {
      continue;
    }
    double a[3], b[3], c[3];
    mesh->GetPoint(pts[0], a);
    mesh->GetPoint(pts[1], b);
    mesh->GetPoint(pts[2], c);
    double n[3] = { (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
      (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
      (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) };
    double centroid[3] = { (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0,
      (a[2] + b[2] + c[2]) / 3.0 };
    double g[3];
    f->FunctionGradient(centroid, g);
    const vtkIdType tri[3] = { pts[0], pts[1], pts[2] };
    const vtkIdType flipped[3] = { pts[0], pts[2], pts[1] };
    polys->InsertNextCell(3, (n[0] * g[0] + n[1] * g[1] + n[2] * g[2]) >= 0.0 ? tri : flipped);
  }
  return polys;
}

/// Every vertex Newton-projected onto F = 0 (h: the sampling grid's spacing); kept where it fails.
void ProjectOntoF(vtkPolyData* mesh, vtkImplicitFunction* f, double h)
{
  rv::JetFunction jet = [f](const double* x, int, rv::Jet& j)
  {
    double p[3] = { x[0], x[1], x[2] };
    j.Value = f->FunctionValue(p);
    f->FunctionGradient(p, j.Gradient.data());
  };
  vtkNew<vtkPoints> onSurface;
  onSurface->SetDataTypeToDouble();
  onSurface->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const rv::ProjectionResult r = rv::ProjectOntoSurface(jet, p, 1e-12 * h, 30, h, 2 * h);
    onSurface->SetPoint(i, r.Converged ? r.Point : p);
  }
  mesh->SetPoints(onSurface);
}
} // namespace

int vtkImplicitSurfaceSource::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkRidgeValleyGuard::Run(
    this, outputVector, [&]() { return this->Process(request, inputVector, outputVector); });
}

int vtkImplicitSurfaceSource::Process(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // not piece 0: empty
  }
  if (!this->ImplicitFunction)
  {
    vtkErrorMacro("No implicit function set.");
    return 1;
  }
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(this->ImplicitFunction);
  sample->SetModelBounds(this->ModelBounds);
  sample->SetSampleDimensions(this->SampleDimensions);
  sample->ComputeNormalsOff();
  sample->SetOutputScalarTypeToDouble();
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(contour->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();

  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(clean->GetOutput()->GetPoints());
  mesh->SetPolys(OrientedTriangles(mesh, clean->GetOutput()->GetPolys(), this->ImplicitFunction));
  if (this->ProjectVertices)
  {
    ProjectOntoF(mesh, this->ImplicitFunction,
      (this->ModelBounds[1] - this->ModelBounds[0]) / this->SampleDimensions[0]);
  }
  AddNoise(mesh, this->NoiseLevel, this->Seed);
  output->ShallowCopy(mesh);
  return 1;
}

void vtkImplicitSurfaceSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ImplicitFunction: " << this->ImplicitFunction << "\n";
  os << indent << "SampleDimensions: " << this->SampleDimensions[0] << " "
     << this->SampleDimensions[1] << " " << this->SampleDimensions[2] << "\n";
  os << indent << "ProjectVertices: " << (this->ProjectVertices ? "On" : "Off") << "\n";
  os << indent << "NoiseLevel: " << this->NoiseLevel << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}

void vtkImplicitSurfaceSource::AddNoise(vtkPolyData* mesh, double level, int seed)
{
  if (!(level > 0.0) || mesh->GetNumberOfPoints() == 0)
  {
    return;
  }
  double bounds[6];
  mesh->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::normal_distribution<double> noise(0.0, level * diagonal);
  vtkNew<vtkPoints> noisy;
  noisy->SetDataTypeToDouble();
  noisy->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    for (double& x : p)
    {
      x += noise(rng);
    }
    noisy->SetPoint(i, p);
  }
  mesh->SetPoints(noisy);
}
