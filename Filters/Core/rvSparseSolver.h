// RidgeValley numerical core (no VTK): sparse symmetric positive definite matrices and Jacobi-PCG.
#ifndef rvSparseSolver_h
#define rvSparseSolver_h

#include "rvExecution.h"
#include "rvUninitializedAllocator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv
{

/**
 * A symmetric matrix stored as its strict upper triangle in CSR rows (columns > row, in any order
 * within a row) plus its diagonal: half the entries of full storage, so half the memory and half the
 * memory traffic of a product, which is what a CG iteration costs.
 *
 * Compact entries, 4 bytes each instead of 8 (float value and 32-bit column). Measured, 2 threads:
 * the 5e5-vertex benchmark's fit 7.8-8.2 -> 6.9-7.9 s (finest level's assembly 1.35-1.62 ->
 * 1.11-1.28 s), peak memory 593 -> 435 MB; at 2e6 vertices fit 39.2 -> 35.1 s, peak 2.19 -> 1.69 GB;
 * a product alone (2e6 rows, 95 entries each) 0.13-0.18 -> 0.11-0.14 s. The products gain less than
 * the bytes: the scattered updates, not bandwidth alone, limit them.
 * - values as 16-bit fixed point: a_ij in [-M, M] (M = the bound given to Allocate) is stored as
 *   q = round(32767 a_ij / M), clamped to [-32767, 32767] (Quantize), so the rounding is at most M / 65534
 *   (7.6e-6 of a kernel matrix's largest possible entry phi(0) = 1). Measured on the fits of the test
 *   suite (sphere, ellipsoid, Fig. 5 surface at 2e4 and 1e5 vertices, the noisy 2e4 mesh): every
 *   reported accuracy (zero-set distance, normal angle, curvature and e_max errors, ridge precision and
 *   recall) moved in its 4th significant digit or less, both ways;
 * - columns as offsets from their block's first row (see below): 16-bit where the block's window
 *   spans at most 65,536 rows (every block of a spatially sorted fit level we measured), else 32-bit.
 * Diagonal and products are double precision.
 *
 * y = (D + U + U^T) x gives the same bits for any thread count: the rows are cut into fixed blocks
 * (BlockRows, doubled until the blocks' column windows total at most 4 n); each block computes its
 * rows' D x + U x and scatters U^T x into a private window spanning the columns its entries reach;
 * then every y_j adds, in block order, the windows that hold j. In a spatially sorted centre order a
 * block's entries reach only a few blocks ahead (measured on the 5e5-vertex benchmark fit: windows of
 * 1.58 n in all for the finest level, 1.0-1.3 n for the coarser ones).
 *
 * Construction, in two passes over the rows (rows may be filled concurrently, each by one thread):
 * @code
 *   A.Allocate(counts, reach, M);      // entries per row, one past each row's largest column
 *   A.Diagonal[r] = ...;               // sized (zeros) by Allocate
 *   SparseSymmetricMatrix::RowWriter w = A.GetRowWriter(r);
 *   w.Add(j, a_rj);                    // exactly counts[r] times, r < j < reach[r]
 * @endcode
 */
class SparseSymmetricMatrix
{
public:
  /// Largest stored magnitude code: a = q * M / QuantizationLevels.
  static constexpr double QuantizationLevels = 32767.0;

  /// Round to nearest (halves away from zero), clamped to the code range: a truncating conversion,
  /// one instruction on any x86-64 (std::nearbyint is a libm call without SSE4.1 and made the
  /// finest level's assembly 9 % slower).
  static std::int16_t Quantize(double scaled)
  {
    const double c = std::max(-QuantizationLevels, std::min(QuantizationLevels, scaled));
    return static_cast<std::int16_t>(c + (c < 0.0 ? -0.5 : 0.5));
  }

  /**
   * Every value a with |a| < ZeroCodeBound(M) is stored as code 0 by a matrix of bound M: its scaled
   * magnitude |a| 32767 / M stays below 0.49, short of the half that rounds up even after the
   * rounding of the scaling itself. An assembler may leave such entries out: the products do not
   * change (they would add exact zeros). Wendland kernel matrices: psi(s) < ZeroCodeBound(1) for
   * s > 0.901, about 19 % of the entries of a surface's kernel matrix.
   */
  static double ZeroCodeBound(double maxMagnitude) { return 0.49 * maxMagnitude / QuantizationLevels; }

  /// Writes one row's entries in the compact form (a plain view: cheap to copy, no checks).
  struct RowWriter
  {
    std::int16_t* Value = nullptr;
    std::uint16_t* Narrow = nullptr; ///< the row's 16-bit column offsets, or null
    std::uint32_t* Wide = nullptr;   ///< its 32-bit column offsets when the block is wide
    std::size_t Origin = 0;          ///< the block's first row: offsets are column - Origin
    double Scale = 0.0;              ///< QuantizationLevels / M

    void Add(std::size_t column, double value)
    {
      *this->Value++ = Quantize(value * this->Scale);
      if (this->Narrow)
      {
        *this->Narrow++ = static_cast<std::uint16_t>(column - this->Origin);
      }
      else
      {
        *this->Wide++ = static_cast<std::uint32_t>(column - this->Origin);
      }
    }
  };

  /// A_jj (also the Jacobi preconditioner); Allocate sizes it to the rows, zero-filled.
  std::vector<double> Diagonal;

  /**
   * Sets the structure of an n x n matrix, n = counts.size() = reach.size(): counts[r] strict-upper
   * entries in row r, all with columns in (r, reach[r]) (reach[r] >= r + 1), values within
   * [-maxMagnitude, maxMagnitude] (maxMagnitude > 0). Allocates the entries (uninitialised: every
   * row must then be written completely) and the product's blocks and windows.
   */
  void Allocate(
    const std::vector<std::uint32_t>& counts, const std::vector<std::size_t>& reach, double maxMagnitude);

  /// The writer of row r (after Allocate).
  RowWriter GetRowWriter(std::size_t r) const;

  /// The value a is stored as (the fixed-point rounding above).
  double StoredValue(double a) const;

  std::size_t GetNumberOfRows() const { return this->Diagonal.size(); }
  /// Non-zeros of the whole matrix (both triangles and the diagonal).
  std::size_t GetNumberOfNonZeros() const { return this->Diagonal.size() + 2 * this->Values.size(); }
  /// Stored entries whose columns need 32 bits (their block's window spans more than 65,536 rows).
  std::size_t GetNumberOfWideEntries() const { return this->WideColumns.size(); }
  std::size_t GetMemorySize() const;

  /// y = A x. Uses the matrix's scratch windows: not for concurrent calls on one matrix.
  void Multiply(const ExecutionContext& ctx, const double* x, double* y) const;

private:
  template <typename Offset>
  void MultiplyBlock(std::size_t b, const Offset* columns, const double* x, double* y) const;

  std::vector<std::uint64_t> RowStart; ///< size rows + 1, into Values
  BigVector<std::int16_t> Values;
  BigVector<std::uint16_t> NarrowColumns; ///< the entries of narrow blocks, in entry order
  BigVector<std::uint32_t> WideColumns;   ///< the entries of wide blocks, in entry order
  double MaximumMagnitude = 1.0;
  std::size_t BlockRows = 0;              ///< 0 until Allocate()
  std::vector<std::size_t> WindowEnd;     ///< per block: one past the last column it reaches
  std::vector<std::size_t> WindowOffset;  ///< per block: its window's start in Scratch
  std::vector<std::size_t> ColumnStart;   ///< per block: its first entry in Narrow- or WideColumns
  std::vector<unsigned char> Narrow;      ///< per block: 16-bit column offsets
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
