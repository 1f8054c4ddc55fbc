// SPDX-License-Identifier: BSD-3-Clause
// ridgevalley-solvers: the fit's conjugate-gradient solver (rv::SolveDiagonalPCG on the 16-bit
// rv::QuantizedSymmetricMatrix) against Eigen's ConjugateGradient (double CSR, diagonal
// preconditioner) on the same matrix: the finest level of the default fit of the Fig. 5 surface,
// Phi + rho I with the fit's kernel, support radius and rho. One thread each (Eigen's CG runs
// single-threaded without OpenMP). Writes a Markdown table; Documentation/performance.md quotes it.
#include "rvCSRBFModel.h"
#include "rvSparseSolver.h"
#include "rvWendland.h"
#include "vtkAnalyticSurfaceFunction.h"
#include "vtkAnalyticSurfaceMeshes.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
double Seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Compare(double size)
{
  vtkNew<vtkAnalyticSurfaceFunction> surface;
  surface->SetSurfaceByName("fig5");
  vtkSmartPointer<vtkPolyData> mesh =
    vtkAnalyticSurfaceMeshes::MakeMesh(surface, static_cast<vtkIdType>(size), vtkAnalyticSurfaceMeshes::GRID);
  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(mesh);
  fitter->Update();
  const std::shared_ptr<const rv::CSRBFModel> model = fitter->GetImplicitFunction()->GetModel();
  if (!model || model->Levels.empty())
  {
    std::cerr << "ridgevalley-solvers: the fit failed\n";
    std::exit(1);
  }
  const rv::CSRBFLevel& level = model->Levels.back();
  const std::size_t n = level.GetNumberOfCenters();
  const double sigma = level.SupportRadius, rho = fitter->GetRegularization();
  const std::vector<double> centers(level.Centers.begin(), level.Centers.end());
  // The strict upper triangle, row by row in the level's (grid) order, columns ascending.
  std::vector<std::vector<std::pair<std::size_t, double>>> rows(n);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType r = first; r < last; ++r)
      {
        const std::size_t i = static_cast<std::size_t>(r);
        level.Grid.ForEachNearbyPoint(centers, &centers[3 * i],
          [&](std::size_t j, double d2)
          {
            if (j > i && d2 < sigma * sigma)
            {
              rows[i].emplace_back(j, rv::WendlandC4::Value(std::sqrt(d2) / sigma));
            }
          });
        std::sort(rows[i].begin(), rows[i].end());
      }
    });
  std::size_t upper = 0;
  for (const auto& row : rows)
  {
    upper += row.size();
  }
  // Ours.
  auto t0 = std::chrono::steady_clock::now();
  rv::QuantizedSymmetricMatrix A;
  A.Assemble(rv::ExecutionContext(), n, 1.0,
    [&rows](std::size_t r0, std::size_t r1, rv::QuantizedSymmetricMatrix::RowWriter& w)
    {
      for (std::size_t r = r0; r < r1; ++r)
      {
        w.BeginRow(r);
        for (const auto& e : rows[r])
        {
          w.Add(e.first, e.second);
        }
      }
    });
  for (std::size_t r = 0; r < n; ++r)
  {
    A.Diagonal[r] = 1.0 + rho;
  }
  const double oursAssembly = Seconds(t0);
  // Eigen: the same entries (unquantised) as a symmetric matrix stored by its upper triangle.
  t0 = std::chrono::steady_clock::now();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(upper + n);
  for (std::size_t r = 0; r < n; ++r)
  {
    triplets.emplace_back(static_cast<int>(r), static_cast<int>(r), 1.0 + rho);
    for (const auto& e : rows[r])
    {
      triplets.emplace_back(static_cast<int>(r), static_cast<int>(e.first), e.second);
    }
  }
  Eigen::SparseMatrix<double, Eigen::RowMajor> E(static_cast<int>(n), static_cast<int>(n));
  E.setFromTriplets(triplets.begin(), triplets.end());
  triplets = std::vector<Eigen::Triplet<double>>();
  const double eigenAssembly = Seconds(t0);
  // b = A x_true, x_true deterministic, in double (Eigen's full-precision product).
  Eigen::VectorXd xTrue(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    xTrue[i] = std::sin(0.37 * static_cast<double>(i)) + 0.5;
  }
  const Eigen::VectorXd b = E.selfadjointView<Eigen::Upper>() * xTrue;
  const double tolerance = fitter->GetSolverTolerance();
  const int maxIterations = fitter->GetMaximumIterations();
  std::vector<double> bb(b.data(), b.data() + n), x;
  t0 = std::chrono::steady_clock::now();
  const rv::ConjugateGradientReport ours = rv::SolveDiagonalPCG(
    rv::ExecutionContext(), A, bb, x, tolerance, maxIterations, rv::DiagonalPreconditioner::RowSums);
  const double oursSolve = Seconds(t0);
  Eigen::Map<const Eigen::VectorXd> xOurs(x.data(), static_cast<Eigen::Index>(n));
  t0 = std::chrono::steady_clock::now();
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double, Eigen::RowMajor>, Eigen::Upper,
    Eigen::DiagonalPreconditioner<double>>
    cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(maxIterations);
  cg.compute(E);
  const Eigen::VectorXd xEigen = cg.solve(b);
  const double eigenSolve = Seconds(t0);
  const double oursError = (xOurs - xTrue).norm() / xTrue.norm();
  const double eigenError = (xEigen - xTrue).norm() / xTrue.norm();
  const double oursBytes = static_cast<double>(A.GetMemorySize());
  const double eigenBytes = static_cast<double>(E.nonZeros()) * (sizeof(double) + sizeof(int)) +
    static_cast<double>(n + 1) * sizeof(int);
  std::cout << std::setprecision(3) << "| " << mesh->GetNumberOfPoints() << " | " << n << " | "
            << std::fixed << std::setprecision(1) << 2.0 * upper / n + 1 << " | "
            << std::setprecision(0) << oursBytes / n << " / " << eigenBytes / n << " | "
            << ours.Iterations << " / " << cg.iterations() << " | " << std::setprecision(3)
            << oursAssembly << " / " << eigenAssembly << " | " << oursSolve << " / " << eigenSolve
            << " | " << std::defaultfloat << std::setprecision(2) << oursError << " / " << eigenError
            << " |" << std::endl;
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<double> sizes = { 1e5, 5e5 };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--sizes" && i + 1 < argc)
    {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ','))
      {
        sizes.push_back(std::atof(item.c_str()));
      }
    }
    else
    {
      std::cerr << "usage: ridgevalley-solvers [--sizes N,N,...]\n";
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  vtkSMPTools::Initialize(1);
  std::cout << "| vertices | finest-level centres | entries per row | bytes per row (ours / Eigen) | "
               "CG iterations (ours / Eigen) | assembly s (ours / Eigen) | solve s (ours / Eigen) | "
               "error of x (ours / Eigen) |\n|---|---|---|---|---|---|---|---|\n";
  for (double s : sizes)
  {
    Compare(s);
  }
  return 0;
}
