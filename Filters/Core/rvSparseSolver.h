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
 * The shape of one row of a SparseSymmetricMatrix: its entries (columns ascending) in chunks of
 * eight consecutive columns. A column falls in the open chunk when it lies within its eight columns,
 * else it opens a chunk at itself; the chunk's columns without an entry hold stored zeros. Both
 * assembly passes feed a row's columns through a RowShaper, so the counting pass and the RowWriter
 * agree on the layout by construction.
 */
struct RowShape
{
  std::uint32_t Entries = 0;  ///< columns added
  std::uint32_t Chunks = 0;
  std::size_t LastChunk = 0;  ///< first column of the last chunk (valid when Chunks > 0)
  std::size_t LastColumn = 0; ///< largest column added (valid when Entries > 0)

  bool operator==(const RowShape& o) const
  {
    return Entries == o.Entries && Chunks == o.Chunks && LastChunk == o.LastChunk &&
      LastColumn == o.LastColumn;
  }
  bool operator!=(const RowShape& o) const { return !(*this == o); }
};

/// Builds a RowShape from a row's ascending columns (the one rule both passes apply).
class RowShaper
{
public:
  static constexpr std::size_t ChunkColumns = 8;
  static constexpr std::size_t OpensChunk = ~std::size_t(0);

  /// Adds the next column (greater than the previous one); returns its position in the open chunk,
  /// or OpensChunk if it opens a new one (at position 0).
  std::size_t Add(std::size_t column)
  {
    ++this->Shape.Entries;
    this->Shape.LastColumn = column;
    if (this->Shape.Chunks > 0 && column - this->Shape.LastChunk < ChunkColumns)
    {
      return column - this->Shape.LastChunk;
    }
    ++this->Shape.Chunks;
    this->Shape.LastChunk = column;
    return OpensChunk;
  }

  const RowShape& GetShape() const { return this->Shape; }

private:
  RowShape Shape;
};

/**
 * A symmetric matrix stored as its strict upper triangle plus its diagonal: half the entries of full
 * storage, so half the memory and half the memory traffic of a product, which is what a CG
 * iteration costs.
 *
 * Rows as chunks of eight consecutive columns (RowShape): a chunk is its first column (a 32-bit offset
 * from its row block's first row) and eight 16-bit values, 20 bytes, so a product reads x and writes
 * the transposed part's window eight columns at a time with one loop per row (the previous format,
 * one indexed entry at a time, took ~3.5 cycles per entry; variable-length runs instead of chunks
 * mispredicted a branch per run and were no faster). Kernel matrices of a spatially sorted fit level
 * have their entries in contiguous stretches of the centre order: the 5e5-vertex benchmark's finest
 * level holds 78.5 entries per upper row in 15.0 chunks (301 bytes instead of 314 at 4 bytes per
 * entry); one product there took 0.0267 s instead of 0.0424 s on one thread and 0.0122 s instead of
 * 0.0209 s on two (throwaway timers in the CG loop); 2e6 vertices, 2 threads: 0.050 s per finest-level
 * product instead of 0.095-0.11 s.
 * - values as 16-bit fixed point: a_ij in [-M, M] (M = the bound given to Allocate) is stored as
 *   q = round(32767 a_ij / M), clamped to [-32767, 32767] (Quantize), so the rounding is at most M / 65534
 *   (7.6e-6 of a kernel matrix's largest possible entry phi(0) = 1). Measured on the fits of the test
 *   suite (sphere, ellipsoid, Fig. 5 surface at 2e4 and 1e5 vertices, the noisy 2e4 mesh): every
 *   reported accuracy (zero-set distance, normal angle, curvature and e_max errors, ridge precision and
 *   recall) moved in its 4th significant digit or less, both ways.
 * Diagonal and products are double precision.
 *
 * y = (D + U + U^T) x gives the same bits for any thread count and instruction set: the rows are cut
 * into fixed blocks (BlockRows, doubled until the blocks' column windows total at most 4 n); each
 * block computes its rows' D x + U x and scatters U^T x into a private window spanning the columns
 * its entries reach; then every y_j adds, in block order, the windows that hold j. Within a row,
 * position t of every chunk goes to partial sum t, and the eight sums are added in a fixed order
 * (no fused multiply-adds: the file is compiled with -ffp-contract=off; the stored zeros add exact
 * zeros). A block's window ends where its rows' last chunks end (at most at the last row). In a
 * spatially sorted centre order a block's entries reach only a few blocks ahead (measured on the
 * 5e5-vertex benchmark fit: windows of 1.58 n in all for the finest level, 1.0-1.3 n for the
 * coarser ones).
 *
 * Construction, in two passes over the rows (rows may be filled concurrently, each by one thread):
 * @code
 *   RowShaper s; for (j : row r's columns, ascending) s.Add(j); shapes[r] = s.GetShape();
 *   A.Allocate(shapes, M);             // every row's shape; |values| <= M
 *   A.Diagonal[r] = ...;               // sized (zeros) by Allocate
 *   SparseSymmetricMatrix::RowWriter w = A.GetRowWriter(r);
 *   w.Add(j, a_rj);                    // the same columns in the same order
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

  /// Writes one row in the compact form: a plain view (cheap to copy). Add the columns given to
  /// the row's RowShaper, in the same order.
  struct RowWriter
  {
    std::int16_t* Value = nullptr;       ///< the row's chunks' values, eight per chunk
    std::uint32_t* ChunkColumn = nullptr; ///< their first columns - Origin
    std::size_t Origin = 0;              ///< the block's first row
    double Scale = 0.0;                  ///< QuantizationLevels / M
    RowShaper Shaper;
    std::int16_t* Chunk = nullptr;       ///< the open chunk's values

    void Add(std::size_t column, double value)
    {
      std::size_t t = this->Shaper.Add(column);
      if (t == RowShaper::OpensChunk)
      {
        this->Chunk = this->Value;
        this->Value += RowShaper::ChunkColumns;
        std::fill(this->Chunk, this->Value, std::int16_t(0));
        *this->ChunkColumn++ = static_cast<std::uint32_t>(column - this->Origin);
        t = 0;
      }
      this->Chunk[t] = Quantize(value * this->Scale);
    }
  };

  /// A_jj (also the Jacobi preconditioner); Allocate sizes it to the rows, zero-filled.
  std::vector<double> Diagonal;

  /**
   * Sets the structure of an n x n matrix, n = shapes.size() < 2^32: row r's shape (from a RowShaper
   * fed its strict-upper columns, all in (r, n)), values within [-maxMagnitude, maxMagnitude]
   * (maxMagnitude > 0). Allocates the rows (uninitialised: every row must then be written
   * completely, as its shape says) and the product's blocks and windows.
   */
  void Allocate(const std::vector<RowShape>& shapes, double maxMagnitude);

  /// The writer of row r (after Allocate).
  RowWriter GetRowWriter(std::size_t r) const;

  /// The value a is stored as (the fixed-point rounding above).
  double StoredValue(double a) const;

  std::size_t GetNumberOfRows() const { return this->Diagonal.size(); }
  /// Non-zeros of the whole matrix (both triangles and the diagonal): the entries added, not the
  /// zeros filling their chunks.
  std::size_t GetNumberOfNonZeros() const { return this->Diagonal.size() + 2 * this->Entries; }
  /// Chunks of the strict upper triangle (eight stored values each).
  std::size_t GetNumberOfChunks() const { return this->ChunkStart.empty() ? 0 : this->ChunkStart.back(); }
  std::size_t GetMemorySize() const;

  /// y = A x. Uses the matrix's scratch windows: not for concurrent calls on one matrix.
  void Multiply(const ExecutionContext& ctx, const double* x, double* y) const;

private:
  std::vector<std::uint64_t> ChunkStart; ///< size rows + 1: row r's chunks
  BigVector<std::int16_t> Values;        ///< eight per chunk
  BigVector<std::uint32_t> ChunkColumn;  ///< per chunk: first column - its block's first row
  std::size_t Entries = 0;
  double MaximumMagnitude = 1.0;
  std::size_t BlockRows = 0;              ///< 0 until Allocate()
  std::vector<std::size_t> WindowEnd;     ///< per block: one past the last column it reaches
  std::vector<std::size_t> WindowOffset;  ///< per block: its window's start in Scratch
  std::vector<std::size_t> CoverStart;    ///< per block c: Cover[CoverStart[c], CoverStart[c + 1])
  std::vector<std::uint32_t> Cover;       ///< the blocks b <= c whose window reaches block c, ascending
  mutable std::vector<double> Scratch;
};

/// Tests and benchmarks: allow (default) or forbid the AVX-512 product rows, process-wide (the
/// portable rows give the same bits).
void AllowWideMatrixProduct(bool allow);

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
