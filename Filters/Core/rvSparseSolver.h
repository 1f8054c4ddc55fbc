// RidgeValley numerical core (no VTK): sparse symmetric positive definite matrices and Jacobi-PCG.
#ifndef rvSparseSolver_h
#define rvSparseSolver_h

#include "rvExecution.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include <sys/mman.h>

namespace rv
{

/**
 * An allocator whose value-less construction leaves elements uninitialised: resize() of a vector of
 * hundreds of millions of matrix entries that are written right after costs no memset (measured 6 %
 * of the fit at 5e5 vertices, plus the page faults of touching the memory twice).
 *
 * Blocks of 64 MiB and more are 2 MiB aligned and advised as transparent huge pages (where the kernel
 * offers them on request, as Debian's default "madvise" mode does): one page fault per 2 MiB instead
 * of per 4 KiB, and fewer TLB misses in the matrix products. Measured on the finest level of the
 * 5e5-vertex benchmark (800 MB of entries, 2 threads): first touch of the memory 1.38 -> 0.63 s,
 * assembly 2.4 -> 1.4 s, fit 10.8 -> 9.2 s.
 */
template <typename T>
struct UninitializedAllocator : std::allocator<T>
{
  template <typename U>
  struct rebind
  {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <typename U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept
  {
  }
  template <typename U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  static constexpr std::size_t HugePage = std::size_t(2) << 20;
  static constexpr std::size_t HugeBlock = std::size_t(64) << 20;

  T* allocate(std::size_t n)
  {
    if (n * sizeof(T) < HugeBlock)
    {
      return std::allocator<T>::allocate(n);
    }
    const std::size_t bytes = (n * sizeof(T) + HugePage - 1) / HugePage * HugePage;
    void* p = nullptr;
    if (posix_memalign(&p, HugePage, bytes) != 0)
    {
      throw std::bad_alloc();
    }
    madvise(p, bytes, MADV_HUGEPAGE); // advice only: without huge pages the block still works
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n)
  {
    if (n * sizeof(T) < HugeBlock)
    {
      std::allocator<T>::deallocate(p, n);
    }
    else
    {
      std::free(p);
    }
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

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
  std::vector<std::uint32_t, UninitializedAllocator<std::uint32_t>> Columns; ///< all > their row
  std::vector<float, UninitializedAllocator<float>> Values;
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
