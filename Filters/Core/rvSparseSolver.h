// RidgeValley numerical core (no VTK): sparse symmetric positive definite matrices and Jacobi-PCG.
#ifndef rvSparseSolver_h
#define rvSparseSolver_h

#include "rvExecution.h"
#include "rvUninitializedAllocator.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv
{

/**
 * A symmetric matrix stored as its strict upper triangle in CSR rows (columns > row, in any order
 * within a row) plus its diagonal: half the entries of full storage, so half the memory and half the
 * memory traffic of a product, which is what a CG iteration costs. Values are single precision (the
 * relative rounding, 6e-8, is far below the regularisation's effect); products accumulate in double.
 *
 * y = (D + U + U^T) x gives the same bits for any thread count: the rows are cut into fixed blocks
 * (BlockRows, doubled until the blocks' column windows total at most 4 n); each block computes its
 * rows' D x + U x and scatters U^T x into a private window spanning the columns its entries reach;
 * then every y_j adds, in block order, the windows that hold j. In a spatially sorted centre order a
 * block's entries reach only a few blocks ahead (measured on the 5e5-vertex benchmark fit: windows of
 * 1.58 n in all for the finest level, 1.0-1.3 n for the coarser ones).
 *
 * Fill RowStart, Columns, Values and Diagonal, then call Finalize() once before Multiply().
 */
struct SparseSymmetricMatrix
{
  std::vector<std::uint64_t> RowStart; ///< size rows + 1
  BigVector<std::uint32_t> Columns; ///< all > their row
  BigVector<float> Values;
  std::vector<double> Diagonal; ///< A_jj (also the Jacobi preconditioner)

  std::size_t GetNumberOfRows() const { return this->Diagonal.size(); }
  /// Non-zeros of the whole matrix (both triangles and the diagonal).
  std::size_t GetNumberOfNonZeros() const { return this->Diagonal.size() + 2 * this->Values.size(); }
  std::size_t GetMemorySize() const;

  /// Prepares the product's blocks and windows (after the entries are filled).
  void Finalize(const ExecutionContext& ctx);

  /// y = A x. Uses the matrix's scratch windows: not for concurrent calls on one matrix.
  void Multiply(const ExecutionContext& ctx, const double* x, double* y) const;

private:
  std::size_t BlockRows = 0;              ///< 0 until Finalize()
  std::vector<std::size_t> WindowEnd;     ///< per block: one past the last column it reaches
  std::vector<std::size_t> WindowOffset;  ///< per block: its window's start in Scratch
  std::vector<std::size_t> CoverStart;    ///< per block c: Cover[CoverStart[c], CoverStart[c + 1])
  std::vector<std::uint32_t> Cover;       ///< the blocks b <= c whose window reaches block c, ascending
  mutable std::vector<double> Scratch;
};

struct ConjugateGradientReport
{
  int Iterations = 0;
  double RelativeResidual = 0.0; ///< |b - A x| / |b| at exit (0 when b = 0)
  bool Converged = false;
  bool Aborted = false;
};

/**
 * Solves A x = b by conjugate gradients with the Jacobi (diagonal) preconditioner, starting from x = 0,
 * until |b - A x| <= tolerance |b| or maxIterations. Reductions are deterministic (DeterministicSum).
 * ctx.AbortRequested is polled once per iteration, and ctx.Progress receives the fraction of the
 * residual reduction achieved so far, log(|r| / |b|) / log(tolerance), once per iteration.
 */
ConjugateGradientReport SolveJacobiPCG(const ExecutionContext& ctx, const SparseSymmetricMatrix& A,
  const std::vector<double>& b, std::vector<double>& x, double tolerance, int maxIterations);

} // namespace rv

#endif
